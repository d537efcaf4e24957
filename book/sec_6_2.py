"""Sec. 6.2: the trailing wheel (Figs 6.2-6.4), with the low-speed detail 6.2b of the exact string."""
from __future__ import annotations

import math

import numpy as np

from book.checks import quote
from book.findings import KAPPA_THRESHOLD_6_2
from book.common import FigureResult, crossings, pyplot, record_chart, within
from book.registry import figure
from book.settings import TW_BOX
from shimmy_sym.numeric import model
from shimmy_sym.plotting.charts import chart_legend, stability_chart
from shimmy_sym.plotting.draw import level_colors, shade
from shimmy_sym.plotting.style import (AUXILIARY_STYLE, COLOUR_NAMES, DIVERGENT_COLOR, LINESTYLE_NAMES,
                                     OSCILLATORY_COLOR, TYRE_COLORS, TYRE_LINESTYLES)
from shimmy_sym.stability.tracing import trace, unstable_count

__all__ = ["fig_6_2", "fig_6_3", "fig_6_4", "fig_6_2_low_speed"]


KAPPA_STYLE = (0, (4, 1, 4, 4))
"""The straight tangent with tread-width damping kappa* = 0.3 (Fig. 6.2): dashes in pairs, of the tangent's dashed
family, in its level's colour."""
STYLE_NAMES = {**LINESTYLE_NAMES, KAPPA_STYLE: "double-dashed"}
"""The language's line-style words and this figure's own."""


@figure("6.2")
def fig_6_2():
    plt = pyplot()
    st, sp = model("trailing_wheel"), model("trailing_wheel", "single_point")
    vs = model("trailing_wheel", tyre="von_schlippe")
    fig, ax = plt.subplots(figsize=(7, 5))
    levels = [0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6]
    # as in the book: the Von Schlippe areas shaded, the approximations as lines
    # one colour per damping level (legend), one line style per tyre model; the Von Schlippe areas hatched
    stability_chart(vs, ax=ax, k=levels, label="Von Schlippe (D-subdivision), areas hatched", resolution=90,
                    frequency_labels=False, level_labels=False, **TW_BOX)
    stability_chart(st, ax=ax, k=levels, shade=False, linestyle=TYRE_LINESTYLES["straight_tangent"],
                    label="straight tangent", n_labels=2,
                    level_labels=False, **TW_BOX)
    stability_chart(sp, ax=ax, k=levels, shade=False, linestyle=TYRE_LINESTYLES["single_point"],
                    frequency_labels=False, level_labels=False,
                    label="single point", **TW_BOX)
    stability_chart(st, ax=ax, k=0.5, kappa=0.3, shade=False, color=level_colors(len(levels))[levels.index(0.5)],
                    linestyle=KAPPA_STYLE,
                    frequency_labels=False,
                    label=r"straight tangent, $\underline{k}=0.5$, $\underline{\kappa}^*=0.3$", **TW_BOX)
    # iso path-frequency lines (text under Fig. 6.2): through each (V, e) passes the boundary of one damping
    # level k*; its frequency there is omega_s^2 = a3/a1 (6.22).  H2 is quadratic in k: k* from 3 evaluations.
    V, e = np.meshgrid(np.linspace(0.05, 20, 300), np.linspace(-1, 5, 300))
    H = np.stack([st.hurwitz(V=V, e=e, k=k)[..., 1] for k in (0.0, 1.0, 2.0)])
    c0, c2 = H[0], (H[2] - 2 * H[1] + H[0]) / 2
    c1 = H[1] - H[0] - c2
    with np.errstate(invalid="ignore", divide="ignore"):
        disc = np.sqrt(c1 ** 2 - 4 * c2 * c0)
        roots = np.stack([(-c1 - disc) / (2 * c2), (-c1 + disc) / (2 * c2)])
    roots = np.where(roots >= 0, roots, np.inf)
    kstar = np.min(roots, axis=0)
    a = st.coefficients(V=V, e=e, k=np.where(np.isfinite(kstar), kstar, 0.0))
    w = np.where(np.isfinite(kstar), np.sqrt(np.clip(a[..., 3] / a[..., 1], 0, None)), np.nan)
    special = 1 / math.sqrt(3 * (1 + 0.5))
    cs = ax.contour(V, e, w, levels=[0.1, 0.2, 0.3, special, 0.7], colors=AUXILIARY_STYLE["color"],
                    linewidths=AUXILIARY_STYLE["linewidth"], linestyles=[AUXILIARY_STYLE["linestyle"]])
    ax.clabel(cs, fmt=lambda v: f"{v:.2f}", fontsize=6)
    ax.plot([], [], **AUXILIARY_STYLE, label=r"iso path frequency $\underline{\omega}_s$ [-] (6.22)")
    chart_legend(ax)
    ax.set_title(r"Fig. 6.2: trailing wheel, $\underline{c}_\psi = 0$, levels of $\underline{k}$; frequencies: "
                 r"$\underline{\omega}_s$ of the straight tangent")
    checks = []
    sp6 = [b for b in trace(sp, k=0.6, **TW_BOX) if b.kind == "oscillatory"]
    vmax = max((b.x.max() for b in sp6), default=0.0)
    checks.append(quote("single point, k = 0.6: unstable area", "vanishes all together",
                        f"{len(sp6)} oscillatory boundary, area up to V = {vmax:.2f}", len(sp6) == 0,
                        "not with kappa* = 0 (text under (6.13): a = 0, sigma = 4): the area shrinks to the "
                        "V -> 0 sliver -t < e < 0 of (6.21) only at k = 0.66 (V < 0.4); it vanishes for kappa* >= "
                        f"{KAPPA_THRESHOLD_6_2} (next row; finding fig6.2-single-point-k0.6: holds conditionally)",
                        known_disagreement=True))
    checks.append(_single_point_kappa_range(sp))
    st6 = [b for b in trace(st, k=0.6, **TW_BOX) if b.kind == "oscillatory"]
    checks.append(quote("straight tangent, k = 0.6", "still unstable ('on the safe side')",
                        f"{len(st6)} oscillatory boundaries", len(st6) > 0))
    # the 0.47 line: points with a2/a0 = 1/(sigma (a + t)) lie on a straight line through (0, -t)
    seg = cs.allsegs[3]
    pts = np.concatenate(seg) if seg else np.zeros((0, 2))
    slope, icpt = np.polyfit(pts[:, 0], pts[:, 1], 1)
    resid = float(np.max(np.abs(pts[:, 1] - (slope * pts[:, 0] + icpt))))
    checks.append(quote("iso-frequency curve 1/sqrt(sigma(1 + t))", "0.47, straight line from (0, -t)",
                        f"{special:.4f}; fitted e = {slope:.4f} V {icpt:+.4f}, max deviation {resid:.1e}",
                        within(special, 0.47, abs_=0.005) and abs(icpt + 0.5) < 0.01 and resid < 0.01,
                        "contour of a 300 x 300 grid (e step 0.02): straightness to 0.01"))
    checks += _von_schlippe_checks(st, sp, vs)
    return FigureResult(
        "6.2", "Trailing wheel: tyre models and steer damping",
        "Areas of instability for the trailing wheel system of Fig.6.1 without steer stiffness at different "
        "levels of viscous steer damping. Consequences of using different tyre models can be observed.",
        fig, f"a = 1, sigma = 3, t = 0.5, c_psi = 0, kappa* = 0 (and 0.3 for the {STYLE_NAMES[KAPPA_STYLE]} "
        "curve), "
        f"k = {', '.join(f'{v:g}' for v in levels)}, each level in its colour (viridis, dark to light) with its "
        "marker; Von Schlippe model (normalised forces, D-subdivision): solid lines and a hatched band along the "
        "inside of each level's unstable area (thin dotted where a curve only separates unstable regions); "
        f"straight tangent: {LINESTYLE_NAMES[TYRE_LINESTYLES['straight_tangent']]}, with its path frequencies; "
        f"single point: {LINESTYLE_NAMES[TYRE_LINESTYLES['single_point']]}; straight tangent with "
        f"kappa* = 0.3 at k = 0.5: {STYLE_NAMES[KAPPA_STYLE]} in the k = 0.5 colour; "
        f"{COLOUR_NAMES[DIVERGENT_COLOR]}: divergent area; thin {COLOUR_NAMES[AUXILIARY_STYLE['color']]} long "
        "dashes: iso path-frequency curves omega_s = sqrt(a2/a0) (damping free, (6.22)).",
        "Damping levels k = 0, 0.1, ..., 0.6 (the text names 0.5 and 0.6); Von Schlippe with the normalised "
        "force law (C_Falpha, t = 0.5 as the approximations).",
        checks)


def _single_point_kappa_range(sp):
    """For which tread-width damping kappa* the single point's unstable area at k = 0.6 vanishes (in the box)."""
    V, e = np.meshgrid(np.linspace(0.05, 20, 240), np.linspace(-1, 5, 240))

    def area(kap):
        pairs, real = sp.unstable_modes(V=V, e=e, k=0.6, kappa=kap)
        return float(np.mean((pairs > 0) & (real == 0)))

    lo, hi = 0.0, 1.0          # area(lo) > 0 = area(hi)
    for _ in range(16):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if area(mid) > 0 else (lo, mid)
    above = [b for b in trace(sp, k=0.6, kappa=hi + 0.005, **TW_BOX) if b.kind == "oscillatory"]
    below = [b for b in trace(sp, k=0.6, kappa=max(lo - 0.005, 0.0), **TW_BOX) if b.kind == "oscillatory"]
    return quote("single point, k = 0.6: for which kappa* the unstable area vanishes",
                 "vanishes all together (kappa* not stated for this sentence)",
                 f"vanishes for kappa* >= {hi:.3f} (traced at {hi + 0.005:.3f}: {len(above)} oscillatory boundaries); "
                 f"remains for 0 <= kappa* < {hi:.3f} (at {max(lo - 0.005, 0):.3f}: {len(below)}; at 0: area up to "
                 f"V = 3.3); the finding's threshold {KAPPA_THRESHOLD_6_2}",
                 not above and bool(below) and abs(hi - KAPPA_THRESHOLD_6_2) < 0.002,
                 "the statement holds with some tread-width damping: the Example's kappa* = 0.125 and 0.3 both give "
                 "no unstable area; without it (kappa* = 0, the text under (6.13)) a small area remains (finding above)")


VS_GRID = dict(V=np.linspace(0.05, 20, 100)[None, :], e=np.linspace(-1, 5, 100)[:, None])


def _unstable_area(m, **p):
    """Fraction of the Fig. 6.2 box (100 x 100 grid) that is unstable."""
    return float(np.mean(unstable_count(m, **VS_GRID, **p) > 0))


def _von_schlippe_checks(st, sp, vs):
    """The text's comparison of the tyre models (below Fig. 6.2), measured on the unstable areas."""
    checks = []
    for k in (0.1, 0.3, 0.5):
        A_st, A_vs, A_sp = (_unstable_area(m, k=k) for m in (st, vs, sp))
        checks.append(quote(f"unstable area at k = {k}: straight tangent vs Von Schlippe",
                            "tangent 'somewhat too strong'", f"box fractions {A_st:.3f} / {A_vs:.3f}", A_st > A_vs))
        ok = A_vs > A_sp
        checks.append(quote(f"unstable area at k = {k}: single point vs Von Schlippe", "single point 'too stable'",
                            f"box fractions {A_sp:.3f} / {A_vs:.3f}", ok,
                            "" if ok else f"not at this light damping: the single point's area is larger by "
                            f"{A_sp - A_vs:.3f} of the box; 'too stable' holds from k = 0.3 on (finding "
                            "fig6.2-single-point-too-stable-k0.1)",
                            known_disagreement=not ok))
    # deviations are appreciable at low speed (high path frequency), small at high speed
    dev = {}
    for V in (1.0, 15.0):
        e = np.linspace(-1, 5, 6001)
        # verdicts, not counts: the grid holds e = -t, where a root sits at p = 0 and the count is undefined
        s_st, s_vs = ~st.is_stable(V=V, e=e, k=0.3), ~vs.is_stable(V=V, e=e, k=0.3)
        dev[V] = float(np.mean(s_st != s_vs) * 6.0)
    checks.append(quote("tangent vs Von Schlippe, k = 0.3: e-range where the verdicts differ",
                        "appreciable deviations at low V", f"V = 1: {dev[1.0]:.3f} a, V = 15: {dev[15.0]:.3f} a",
                        dev[1.0] > 3 * dev[15.0]))
    # kappa* = 0.3 improves the straight tangent model (k = 0.5)
    ref = unstable_count(vs, **VS_GRID, k=0.5) > 0
    miss = [float(np.mean((unstable_count(st, **VS_GRID, k=0.5, kappa=kap) > 0) != ref)) for kap in (0.0, 0.3)]
    checks.append(quote("k = 0.5: straight tangent with kappa* = 0.3 vs Von Schlippe", "'a better result'",
                        f"box fraction where the verdict differs from Von Schlippe: kappa* = 0: {miss[0]:.3f}, "
                        f"0.3: {miss[1]:.3f}", miss[1] < miss[0]))
    return checks


@figure("6.3")
def fig_6_3():
    plt = pyplot()
    st = model("trailing_wheel")
    fig, ax = plt.subplots(figsize=(7, 5))
    stability_chart(st, ax=ax, k=0, shade=False, color=AUXILIARY_STYLE["color"],
                    linestyle=AUXILIARY_STYLE["linestyle"], frequency_labels=False,
                    label=r"straight tangent, $\underline{\kappa}^*=0$, $\underline{k}=0$", **TW_BOX)
    st_levels = [0, 0.1, 0.2, 0.25, 0.3]
    stability_chart(st, ax=ax, kappa=0.3, k=st_levels,
                    label=r"straight tangent, $\underline{\kappa}^*=0.3$ (hatched areas, $\underline{\omega}_s$ [-])",
                    n_labels=2, **TW_BOX)
    vs = model("trailing_wheel", tyre="von_schlippe")
    for k in (0.1, 0.2, 0.3):     # each in the colour of its level (the straight tangent's levels above)
        stability_chart(vs, ax=ax, k=k, shade=False, color=level_colors(len(st_levels))[st_levels.index(k)],
                        linestyle=TYRE_LINESTYLES["von_schlippe"], frequency_labels=False, level_labels=False,
                        label=(r"Von Schlippe, $\underline{\kappa}^*=0$, $\underline{k}$ = 0.1, 0.2, 0.3 "
                               "(colour of the level)") if k == 0.1 else None, **TW_BOX)
    ax.plot([5.6], [0.0], "k*", ms=8, ls="none", label=r"Example: $\underline{V}$ = 5.6, $\underline{e}$ = 0")
    chart_legend(ax)
    ax.set_title(r"Fig. 6.3: tread-width damping $\underline{\kappa}^* = 0.3$, levels of $\underline{k}$")
    checks = _example_checks(st)
    lo = trace(st, x=("V", 1e-4, 20), y=("e", -1, 5), kappa=0.3, k=0.1)
    ends = crossings(lo, "V", 1e-4)
    expected = np.sort(np.roots([1, -0.5, 0.3 - 0.5]))
    checks.append(quote("(6.21) boundary at V -> 0, kappa* = 0.3",
                        "roots of kappa* + (e + t)(e - a) = 0: " + ", ".join(f"{x:.3f}" for x in expected),
                        ", ".join(f"{x:.3f}" for x in ends), len(ends) == 2 and np.allclose(ends, expected, atol=2e-3)))
    # not a claim of the text (which names k = 0.5 only, checked in Fig. 6.2): measured and reported
    found = []
    for k in (0.1, 0.2, 0.3):
        ref = unstable_count(vs, **VS_GRID, k=k) > 0
        miss = [float(np.mean((unstable_count(st, **VS_GRID, k=k, kappa=kap) > 0) != ref)) for kap in (0.0, 0.3)]
        found.append(f"k = {k}: {miss[0]:.3f} -> {miss[1]:.3f}")
    return FigureResult(
        "6.3", "Trailing wheel: tread-width damping",
        "Areas of instability for the trailing wheel system of Fig. 6.1 without steer stiffness. Influence of "
        "tread width damping at different levels of viscous steer damping.",
        fig, "a = 1, sigma = 3, t = 0.5, c_psi = 0, kappa* = 0.3, k = "
        f"{', '.join(f'{v:g}' for v in st_levels)} (each level in its colour and marker, hatched bands inside "
        f"its unstable area; thin {COLOUR_NAMES[AUXILIARY_STYLE['color']]} long dashes: the reference kappa* = "
        f"k = 0); {LINESTYLE_NAMES[TYRE_LINESTYLES['von_schlippe']]}: Von Schlippe model (kappa* = 0) "
        "at k = 0.1, 0.2, 0.3 in the colour of the same level.",
        "kappa* = 0.3 (the value of the Example and of Fig. 6.2's improved curve); k levels chosen. Measured: "
        "the box fraction where the straight tangent's verdict differs from Von Schlippe's (kappa* = 0 -> 0.3 in "
        "the tangent model) is " + ", ".join(found) + ": at these light damping levels kappa* = 0.3 does not "
        "improve the tangent model (at k = 0.5 it does, Fig. 6.2).", checks,
        notes="**Note on the Example's tread-width damping.** The Example after Fig. 6.4 lists the parameters as "
        "\"$a = a_0 = 0.14$ m, $\\underline{t} = 0.5, \\underline{\\sigma} = 3, \\underline{e} = 0$, $I = 5.4$ "
        "kgm$^2$, $C_{F\\alpha} = 70000$ N/rad, $\\underline{\\kappa}^* = 0.25 \\, \\underline{t} = 0.125$.\" "
        "while its last sentence reads \"This would be the case at the boundary of stability where "
        "$\\underline{k}\\approx 0.25$ with $\\underline{\\kappa}^*=0.3$.\" The two values differ; the checks "
        "here (and the tests) use 0.3, the value of the sentence that quotes the result (k ~ 0.25, omega_s ~ 0.12, "
        "read from Fig. 6.3, whose curves are drawn for kappa* = 0.3).")


def _boundary_damping(st, V, e, **fixed):
    """k on the stability boundary at (V, e) by bisection on H2 (the Example's 'k = 0.25')."""
    lo, hi = 0.0, 2.0
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        if st.is_stable(V=V, e=e, k=mid, **fixed):
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def _example_checks(st):
    checks = []
    k = _boundary_damping(st, 5.6, 0.0, kappa=0.3)
    a = st.coefficients(V=5.6, e=0.0, k=k, kappa=0.3)
    ws = math.sqrt(a[3] / a[1])
    checks.append(quote("Example: boundary damping at V = 5.6, e = 0, kappa* = 0.3", "k ~ 0.25", f"{k:.3f}",
                        within(k, 0.25, abs_=0.025), "read from a chart in the book: 10 %"))
    checks.append(quote("Example: path frequency there", "omega_s ~ 0.12", f"{ws:.3f}", within(ws, 0.12, abs_=0.005)))
    return checks


@figure("6.4")
def fig_6_4():
    plt = pyplot()
    st = model("trailing_wheel")
    box = dict(x=("V", 0.05, 20), y=("e", -2, 5))
    fig, ax = plt.subplots(figsize=(7, 5))
    stability_chart(st, ax=ax, c_psi=1, k=[0, 0.1, 0.2, 0.25, 0.3, 0.4], **box)
    ax.plot([5.6], [0.0], "k*", ms=8, ls="none", label=r"Example: $\underline{V}$ = 5.6, $\underline{e}$ = 0")
    chart_legend(ax)
    ax.set_title(r"Fig. 6.4: steer stiffness $\underline{c}_\psi = 1$, levels of $\underline{k}$")
    checks = []
    a = st.coefficients(V=5.6, e=0.0, k=0.25, c_psi=1)
    ws = math.sqrt(a[3] / a[1])
    stable = bool(st.is_stable(V=5.6, e=0.0, k=0.25, c_psi=1))
    checks.append(quote("Example: c_psi = 1, k = 0.25 at about the same point", "omega_s ~ 0.2",
                        f"{ws:.3f} (point {'stable' if stable else 'unstable'})", within(ws, 0.2, abs_=0.01)))
    div = [b for b in trace(st, c_psi=1, k=0.2, **box) if b.kind == "divergent"]
    level = float(div[0].y.mean()) if div else float("nan")
    checks.append(quote("divergent boundary", "e = -(t + c_psi) = -1.5", f"{level:.6f}",
                        len(div) == 1 and np.allclose(div[0].y, -1.5, atol=1e-10)))
    und = [b for b in trace(st, c_psi=1, k=0, **box) if b.kind == "oscillatory"]
    ys = sorted(float(np.mean(b.y)) for b in und)
    checks.append(quote("no damping: oscillatory area limited by the lines of (6.20)", "e = sigma + a = 4 (and e = -t)",
                        ", ".join(f"{y:.4f}" for y in ys), len(ys) >= 1 and within(ys[-1], 4.0, abs_=1e-9)))
    return FigureResult(
        "6.4", "Trailing wheel: steer stiffness",
        "Influence of steer stiffness c_psi on shimmy instability and on divergent instability at different "
        "levels of steer damping without tread width damping.",
        fig, "a = 1, sigma = 3, t = 0.5, kappa* = 0, c_psi = 1, k = 0 ... 0.4.",
        "c_psi = 1 (the Example's value) and the damping levels are chosen.", checks)


@figure("6.2b")
def fig_6_2_low_speed():
    from shimmy_sym.stability.dsubdivision import trace_delay
    plt = pyplot()
    ex, vs, st = model("trailing_wheel", tyre="exact_string"), model("trailing_wheel", tyre="von_schlippe"), \
        model("trailing_wheel")
    box = dict(x=("V", 0.1, 2.0), y=("e", -1, 5))
    fig, axs = plt.subplots(2, 1, figsize=(8, 8.5), sharex=True)   # rows: readable at page width
    checks = []
    for ax, k in zip(axs, (0.0, 0.02)):
        X, Y = np.meshgrid(np.linspace(0.1, 2.0, 120), np.linspace(-1, 5, 120))
        # area edges at the root count's own changes along the grid edges (not the grid's staircase)
        shade(ax, X, Y, *ex.unstable_modes(V=X, e=Y, k=k), 0.35,
              modes=lambda x, y, k=k: ex.unstable_modes(V=x, e=y, k=k))
        record_chart(ax, ex, box["x"], box["y"], k=k)
        curves = trace_delay(ex, **box, k=k)        # frequency range from the box, count-grid second seeding
        for b in curves:
            ax.plot(b.x, b.y, color=TYRE_COLORS["exact_string"], lw=0.4, ls=":")
            ax.plot(b.x, np.where(b.stability, b.y, np.nan), color=TYRE_COLORS["exact_string"], lw=1.0)
        ax.set_xlim(0.1, 2.0)
        ax.set_ylim(-1, 5)
        ax.set_xlabel(r"$\underline{V}$ [-]")
        ax.set_ylabel(r"$\underline{e}$ [-]")
        ax.set_title(rf"exact string, $\underline{{k}}$ = {k:g} ({COLOUR_NAMES[OSCILLATORY_COLOR]}: unstable)",
                     fontsize=9)
        V = np.linspace(0.1, 2.0, 4000)
        stable = {name: unstable_count(m, V=V, e=3.0, k=k) == 0 for name, m in (("exact", ex), ("VS", vs), ("tangent", st))}
        windows = {n: int(np.sum(np.diff(s.astype(int)) == 1) + int(s[0])) for n, s in stable.items()}
        text = ", ".join(f"{n}: {w}" for n, w in windows.items())
        if k == 0.0:
            checks.append(quote("k = 0, e = 3, V = 0.1-2: stable speed ranges", "alternating stable and unstable "
                                "ranges with the exact theory (Stepan 1997); none for the tangent model (6.20)",
                                text + " (counts cut off at V = 0.1, see the next rows)",
                                windows["exact"] >= 5 and windows["tangent"] == 0,
                                "Von Schlippe shows the same alternation"))
            checks += _low_speed_window_checks(ex, vs)
        else:
            cr = np.sort(np.concatenate([b.crossings("e", 3.0) for b in curves if b.kind == "oscillatory"]))
            ch = V[:-1][np.diff(unstable_count(ex, V=V, e=3.0, k=k)) != 0]
            ok = len(cr) == len(ch) and np.allclose(cr, ch, atol=2 * (V[1] - V[0]))
            checks.append(quote(f"k = {k}: stable speed ranges along e = 3", "fewer with a little damping", text,
                                windows["exact"] < 5))
            checks.append(quote("D-subdivision crossings vs root counts along e = 3", "the same speeds",
                                f"{len(cr)} traced, {len(ch)} count changes", ok))
    fig.suptitle(r"Fig. 6.2b: low speed ($\underline{V}$ < 2): exact stretched string, unstable areas and "
                 "D-subdivision boundaries")
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    from shimmy_sym.plotting.draw import DIVERGENT_AREA_LABEL, OSCILLATORY_AREA_LABEL, TWO_MODES_AREA_LABEL
    fig.legend([Patch(facecolor=OSCILLATORY_COLOR, alpha=0.35), Patch(facecolor=OSCILLATORY_COLOR, alpha=1 - 0.65 ** 2),
                Patch(facecolor=DIVERGENT_COLOR, alpha=0.35),
                Line2D([], [], color=TYRE_COLORS["exact_string"], lw=1.0),
                Line2D([], [], color=TYRE_COLORS["exact_string"], lw=0.7, ls=":")],
               [OSCILLATORY_AREA_LABEL, TWO_MODES_AREA_LABEL, DIVERGENT_AREA_LABEL,
                "stability boundary (D-subdivision, exact string)", "separates unstable regions only"],
               loc="lower center", ncol=3, fontsize=7, frameon=False)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    return FigureResult(
        "6.2b", "Low-speed detail of Fig. 6.2 with the exact string",
        "The text under Fig. 6.2: at small values of V (< ca. 2), at very low damping, alternative stable and "
        "unstable ranges appear to arise when the exact theory is applied (Stepan 1997).", fig,
        "a = 1, sigma = 3, t = 0.5 (exact string with the moment normalised to t), c_psi = kappa* = 0; "
        f"k = 0 and 0.02; shading by the argument-principle root count ({COLOUR_NAMES[OSCILLATORY_COLOR]}: "
        f"oscillatory, {COLOUR_NAMES[DIVERGENT_COLOR]}: divergent), {COLOUR_NAMES[TYRE_COLORS['exact_string']]} "
        "lines: D-subdivision stability boundaries (thin dotted where they only separate unstable regions); area "
        "edges where the root count changes along each edge of the 120 x 120 shading grid, so a strip narrower than "
        "a grid cell (below V = 0.13, near crossings) shows white gaps: the traced boundaries are the figure's "
        "evidence there.",
        "Damping levels and the line e = 3 chosen; the window counts extend to V = 0.02 (below the chart).", checks)


def _low_speed_window_checks(ex, vs):
    """k = 0, e = 3: the stable windows repeat without end as V -> 0 (issue 18, item 4).

    Large-frequency form of the crossing condition: with F = sum b_jk p^k E^j (+ vanishing distributed
    terms) at k = 0, a root p = i w with w -> infinity as V -> 0 needs Im F = 0: b_03 w^3 = b_01 w + O(1),
    b_03 = sigma V^2, so V w -> W = sqrt(b_01 V^2 / b_03); and Re F = 0: b_02 w^2 - b_00 = b_10 cos(2 a w),
    b_02 = V^2, so cos(2 a w) -> C = (W^2 - b_00) / b_10.  Hence the crossings
    1/V_n = (2 pi n +- arccos C) / (2 a W), one window per pi / (a W) in 1/V.
    """
    from shimmy_sym.numeric.spectral import characteristic_dde
    checks = []
    inv = np.linspace(0.5, 50.0, 40000)                 # V = 2 ... 0.02
    V = 1.0 / inv
    edges, pred, npred = {}, {}, {}
    for name, m in (("exact", ex), ("VS", vs)):
        n = unstable_count(m, V=V, e=3.0, k=0.0)
        ch = np.nonzero(np.diff(n))[0]
        edges[name] = 0.5 * (inv[ch] + inv[ch + 1])
        P, _ = m._params_matrix(dict(V=1.0, e=3.0, k=0.0))
        b, _ = characteristic_dde(m.coefficient_arrays(P), 2 * P[:, 0], m.p_power)
        b = b[0] / b[0, 0, 3]                            # V = 1: b_03 = sigma V^2 / sigma -> V^2 = 1
        W = math.sqrt(b[0, 1])
        C = (W ** 2 * b[0, 2] - b[0, 0]) / b[1, 0]
        a = float(P[0, 0])
        th = math.acos(C)
        n_max = int(inv[-1] * 2 * a * W / (2 * math.pi)) + 2
        cand = np.sort(np.concatenate([(2 * math.pi * np.arange(n_max) + th), (2 * math.pi * np.arange(1, n_max) - th)]))
        pred[name] = cand / (2 * a * W)
        npred[name] = math.pi / (a * W)
        stable = n == 0
        windows = int(np.sum(np.diff(stable.astype(int)) == 1) + int(stable[0]))
        low = edges[name][edges[name] > 20.0]            # V < 0.05
        spacing = float(np.mean(np.diff(low[::2])))
        near = np.array([np.min(np.abs(pred[name] - x)) for x in low])
        checks.append(quote(f"{name}, k = 0, e = 3: stable windows V = 0.02-2",
                            "repeat as V -> 0: one per pi/(a W) in 1/V (large-frequency crossing condition, "
                            f"W = V omega_s -> {W:.4f}: {npred[name]:.4f})",
                            f"{windows} windows ({len(edges[name])} crossings); spacing below V = 0.05: {spacing:.4f}; "
                            f"crossings off the predicted 1/V_n by <= {near.max() / npred[name]:.3f} of a period",
                            abs(spacing / npred[name] - 1) < 0.01 and near.max() < 0.05 * npred[name]
                            and windows >= 20))
    k_ = min(len(edges["exact"]), len(edges["VS"]))
    dev = float(np.max(np.abs(edges["exact"][:k_] - edges["VS"][:k_])) / npred["VS"])
    checks.append(quote("exact string vs Von Schlippe windows, V = 0.02-2", "match one to one within a few per cent",
                        f"{len(edges['exact'])} and {len(edges['VS'])} crossings; largest difference {dev:.3f} of a "
                        "period in 1/V", len(edges["exact"]) == len(edges["VS"]) and dev < 0.05))
    # the spectral discretisation's own count at the middle of every window above V = 0.05
    mids = 0.5 * (edges["exact"][:-1] + edges["exact"][1:])
    mids = np.concatenate([[0.5 * (inv[0] + edges["exact"][0])], mids])
    mids = mids[mids < 20.0]
    spec = ex.spectral_unstable_count(V=1.0 / mids, e=3.0, k=0.0)
    arg = unstable_count(ex, V=1.0 / mids, e=3.0, k=0.0)
    checks.append(quote("spectral root count in every window, V = 0.05-2", "the argument-principle count",
                        f"{int(np.sum(spec == arg))} of {len(mids)} windows agree ({int(np.sum(spec == 0))} stable)",
                        bool(np.all(spec == arg))))
    # the tracer with default settings down to V = 0.02
    from shimmy_sym.stability.dsubdivision import trace_delay
    curves = trace_delay(ex, x=("V", 0.02, 0.3), y=("e", 2.0, 4.0), k=0.0)
    cr = np.sort(np.concatenate([b.crossings("e", 3.0) for b in curves if b.kind == "oscillatory"]))
    ref = 1.0 / edges["exact"][(edges["exact"] > 1 / 0.3) & (edges["exact"] < 1 / 0.02)][::-1]
    ok = len(cr) == len(ref) and np.allclose(cr, ref, rtol=2e-3)
    checks.append(quote("D-subdivision with default settings, V = 0.02-0.3, e = 3", "every crossing of the count",
                        f"{len(cr)} traced, {len(ref)} count changes (omega_max {curves[0].plane.omega_max:.0f} from "
                        "the box)", ok))
    return checks

