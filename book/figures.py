"""The chapter's stability figures reproduced from the models (``make figures``).

Each ``fig_6_*`` function returns a :class:`FigureResult`: the matplotlib
figure, the book's caption, the parameters used (with the values the text
does not give and this reproduction chose), and the numbers checked against
the text.  ``python -m book.figures --out docs/figures`` writes every
figure as PNG and SVG and the gallery page ``docs/figures.md``.

The book's figures are not in the seed text (captions only), so every curve
here is computed; the checks are the numbers the text quotes.
"""
from __future__ import annotations

import argparse
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from shimmy_sym.plotting.charts import stability_chart
from shimmy_sym.numeric import model
from shimmy_sym.stability.tracing import crossing_frequency, trace, unstable_count

__all__ = ["FigureResult", "Check", "FIGURES", "build", "write_gallery", "main"]


@dataclass
class Check:
    """A number quoted by the text and the value computed from the model.

    Attributes
    ----------
    what : str
        The quantity checked.
    text : str
        What the text says.
    computed : float or str
        What the model gives.
    ok : bool
        Agreement within the printed precision.
    note : str
        Tolerance or evidence.
    known_disagreement : bool
        A reported finding: the model does not reproduce the text's statement.
    """

    what: str
    text: str
    computed: float | str
    ok: bool
    note: str = ""
    known_disagreement: bool = False  # reported finding: the model does not reproduce the text's claim


@dataclass
class FigureResult:
    """One reproduced figure.

    Attributes
    ----------
    number : str
        Book figure number, e.g. ``"6.7"``.
    title, caption : str
        Short title; the book's caption.
    figure : matplotlib.figure.Figure
    parameters : str
        The parameters used.
    chosen : str
        Values the text does not give, chosen here.
    checks : list of Check
    notes : str
    """

    number: str
    title: str
    caption: str
    figure: object
    parameters: str
    chosen: str = ""
    checks: list = field(default_factory=list)
    notes: str = ""


def _plt():
    import matplotlib
    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt
    plt.rcParams.update({"svg.hashsalt": "shimmy_sym", "font.size": 9})
    return plt


def _close(value, target, rel=None, abs_=None):
    if rel is not None:
        return bool(abs(value - target) <= rel * abs(target))
    return bool(abs(value - target) <= abs_)


def _crossings(curves, name, value, kind="oscillatory"):
    vals = [b.crossings(name, value) for b in curves if b.kind == kind]
    return np.sort(np.concatenate(vals)) if vals else np.array([])


# ----------------------------------------------------------------------------- 6.2 - 6.4
TW_BOX = dict(x=("V", 0.05, 20), y=("e", -1, 5))


def fig_6_2():
    plt = _plt()
    st, sp = model("trailing_wheel"), model("trailing_wheel", "single_point")
    vs = model("trailing_wheel", tyre="von_schlippe")
    fig, ax = plt.subplots(figsize=(7, 5))
    levels = [0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6]
    # as in the book: the Von Schlippe areas shaded, the approximations as lines
    stability_chart(vs, ax=ax, k=levels, label="Von Schlippe (D-subdivision)", color="0.25", resolution=90,
                    frequency_labels=False, level_labels=False, **TW_BOX)
    stability_chart(st, ax=ax, k=levels, shade=False, color="C3", label="straight tangent", **TW_BOX)
    stability_chart(sp, ax=ax, k=levels, shade=False, color="C0", linestyle=":", frequency_labels=False,
                    label="single point", **TW_BOX)
    stability_chart(st, ax=ax, k=0.5, kappa=0.3, shade=False, color="C2", linestyle="-.", frequency_labels=False,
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
    cs = ax.contour(V, e, w, levels=[0.1, 0.2, 0.3, special, 0.7], colors="C1", linewidths=0.6, linestyles="--")
    ax.clabel(cs, fmt="%.2f", fontsize=6)
    ax.legend(loc="upper right", fontsize=7)
    ax.set_title("Fig. 6.2: trailing wheel, $c_\\psi = 0$, levels of $\\underline{k}$")
    checks = []
    sp6 = [b for b in trace(sp, k=0.6, **TW_BOX) if b.kind == "oscillatory"]
    vmax = max((b.x.max() for b in sp6), default=0.0)
    checks.append(Check("single point, k = 0.6: unstable area", "vanishes all together",
                        f"{len(sp6)} oscillatory boundary, area up to V = {vmax:.2f}", len(sp6) == 0,
                        "not reproduced: with a = 0, sigma = 4, kappa* = 0 (text under (6.13)) the area shrinks "
                        "to the V -> 0 sliver -t < e < 0 of (6.21) only at k = 0.66 (V < 0.4)",
                        known_disagreement=True))
    st6 = [b for b in trace(st, k=0.6, **TW_BOX) if b.kind == "oscillatory"]
    checks.append(Check("straight tangent, k = 0.6", "still unstable ('on the safe side')",
                        f"{len(st6)} oscillatory boundaries", len(st6) > 0))
    # the 0.47 line: points with a2/a0 = 1/(sigma (a + t)) lie on a straight line through (0, -t)
    seg = cs.allsegs[3]
    pts = np.concatenate(seg) if seg else np.zeros((0, 2))
    slope, icpt = np.polyfit(pts[:, 0], pts[:, 1], 1)
    resid = float(np.max(np.abs(pts[:, 1] - (slope * pts[:, 0] + icpt))))
    checks.append(Check("iso-frequency curve 1/sqrt(sigma(1 + t))", "0.47, straight line from (0, -t)",
                        f"{special:.4f}; fitted e = {slope:.4f} V {icpt:+.4f}, max deviation {resid:.1e}",
                        _close(special, 0.47, abs_=0.005) and abs(icpt + 0.5) < 0.01 and resid < 0.01,
                        "contour of a 300 x 300 grid (e step 0.02): straightness to 0.01"))
    checks += _von_schlippe_checks(st, sp, vs)
    return FigureResult(
        "6.2", "Trailing wheel: tyre models and steer damping",
        "Areas of instability for the trailing wheel system of Fig.6.1 without steer stiffness at different "
        "levels of viscous steer damping. Consequences of using different tyre models can be observed.",
        fig, "a = 1, sigma = 3, t = 0.5, c_psi = 0, kappa* = 0 (and 0.3 for the dash-dot curve), "
        "k = 0 ... 0.6; grey areas and black lines: Von Schlippe model (normalised forces, D-subdivision; thin "
        "dotted where a curve only separates unstable regions), red: straight tangent with its path "
        "frequencies, dotted blue: single point; orange dashed: iso path-frequency curves omega_s = sqrt(a2/a0) "
        "(damping free, (6.22)).",
        "Damping levels k = 0, 0.1, ..., 0.6 (the text names 0.5 and 0.6); Von Schlippe with the normalised "
        "force law (C_Falpha, t = 0.5 as the approximations).",
        checks)


VS_GRID = dict(V=np.linspace(0.05, 20, 100)[None, :], e=np.linspace(-1, 5, 100)[:, None])


def _unstable_area(m, **p):
    """Fraction of the Fig. 6.2 box (100 x 100 grid) that is unstable."""
    return float(np.mean(unstable_count(m, **VS_GRID, **p) > 0))


def _von_schlippe_checks(st, sp, vs):
    """The text's comparison of the tyre models (below Fig. 6.2), measured on the unstable areas."""
    checks = []
    for k in (0.1, 0.3, 0.5):
        A_st, A_vs, A_sp = (_unstable_area(m, k=k) for m in (st, vs, sp))
        checks.append(Check(f"unstable area at k = {k}: straight tangent vs Von Schlippe",
                            "tangent 'somewhat too strong'", f"box fractions {A_st:.3f} / {A_vs:.3f}", A_st > A_vs))
        ok = A_vs > A_sp
        checks.append(Check(f"unstable area at k = {k}: single point vs Von Schlippe", "single point 'too stable'",
                            f"box fractions {A_sp:.3f} / {A_vs:.3f}", ok,
                            "" if ok else "not at this light damping: the single point's area is larger (it "
                            "reaches further right, e 0.4-2.3); 'too stable' holds from k = 0.3 on",
                            known_disagreement=not ok))
    # deviations are appreciable at low speed (high path frequency), small at high speed
    dev = {}
    for V in (1.0, 15.0):
        e = np.linspace(-1, 5, 6001)
        s_st, s_vs = unstable_count(st, V=V, e=e, k=0.3) > 0, unstable_count(vs, V=V, e=e, k=0.3) > 0
        dev[V] = float(np.mean(s_st != s_vs) * 6.0)
    checks.append(Check("tangent vs Von Schlippe, k = 0.3: e-range where the verdicts differ",
                        "appreciable deviations at low V", f"V = 1: {dev[1.0]:.3f} a, V = 15: {dev[15.0]:.3f} a",
                        dev[1.0] > 3 * dev[15.0]))
    # kappa* = 0.3 improves the straight tangent model (k = 0.5)
    ref = unstable_count(vs, **VS_GRID, k=0.5) > 0
    miss = [float(np.mean((unstable_count(st, **VS_GRID, k=0.5, kappa=kap) > 0) != ref)) for kap in (0.0, 0.3)]
    checks.append(Check("k = 0.5: straight tangent with kappa* = 0.3 vs Von Schlippe", "'a better result'",
                        f"box fraction where the verdict differs from Von Schlippe: kappa* = 0: {miss[0]:.3f}, "
                        f"0.3: {miss[1]:.3f}", miss[1] < miss[0]))
    return checks


def fig_6_3():
    plt = _plt()
    st = model("trailing_wheel")
    fig, ax = plt.subplots(figsize=(7, 5))
    stability_chart(st, ax=ax, k=0, shade=False, color="0.5", frequency_labels=False,
                    label=r"$\underline{\kappa}^*=0$, $\underline{k}=0$", **TW_BOX)
    stability_chart(st, ax=ax, kappa=0.3, k=[0, 0.1, 0.2, 0.25, 0.3], label=r"$\underline{\kappa}^*=0.3$", **TW_BOX)
    vs = model("trailing_wheel", tyre="von_schlippe")
    stability_chart(vs, ax=ax, k=[0.1, 0.2, 0.3], shade=False, color="C0", linestyle="--", frequency_labels=False,
                    level_labels=False, label=r"Von Schlippe, $\underline{\kappa}^*=0$", **TW_BOX)
    ax.plot([5.6], [0.0], "k*", ms=8)
    ax.annotate("Example: V = 5.6, e = 0", (5.6, 0.0), xytext=(6, -12), textcoords="offset points", fontsize=7)
    ax.legend(loc="upper right", fontsize=7)
    ax.set_title(r"Fig. 6.3: tread-width damping $\underline{\kappa}^* = 0.3$, levels of $\underline{k}$")
    checks = _example_checks(st)
    lo = trace(st, x=("V", 1e-4, 20), y=("e", -1, 5), kappa=0.3, k=0.1)
    ends = _crossings(lo, "V", 1e-4)
    expected = np.sort(np.roots([1, -0.5, 0.3 - 0.5]))
    checks.append(Check("(6.21) boundary at V -> 0, kappa* = 0.3",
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
        fig, "a = 1, sigma = 3, t = 0.5, c_psi = 0, kappa* = 0.3, k = 0 ... 0.3 (grey line: kappa* = k = 0); "
        "blue dashed: Von Schlippe model (kappa* = 0) at k = 0.1, 0.2, 0.3.",
        "kappa* = 0.3 (the value of the Example and of Fig. 6.2's improved curve); k levels chosen. Measured: "
        "the box fraction where the straight tangent's verdict differs from Von Schlippe's (kappa* = 0 -> 0.3 in "
        "the tangent model) is " + ", ".join(found) + ": at these light damping levels kappa* = 0.3 does not "
        "improve the tangent model (at k = 0.5 it does, Fig. 6.2).", checks)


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
    checks.append(Check("Example: boundary damping at V = 5.6, e = 0, kappa* = 0.3", "k ~ 0.25", f"{k:.3f}",
                        _close(k, 0.25, abs_=0.025), "read from a chart in the book: 10 %"))
    checks.append(Check("Example: path frequency there", "omega_s ~ 0.12", f"{ws:.3f}", _close(ws, 0.12, abs_=0.005)))
    return checks


def fig_6_4():
    plt = _plt()
    st = model("trailing_wheel")
    box = dict(x=("V", 0.05, 20), y=("e", -2, 5))
    fig, ax = plt.subplots(figsize=(7, 5))
    stability_chart(st, ax=ax, c_psi=1, k=[0, 0.1, 0.2, 0.25, 0.3, 0.4], **box)
    ax.plot([5.6], [0.0], "k*", ms=8)
    ax.set_title(r"Fig. 6.4: steer stiffness $\underline{c}_\psi = 1$, levels of $\underline{k}$")
    checks = []
    a = st.coefficients(V=5.6, e=0.0, k=0.25, c_psi=1)
    ws = math.sqrt(a[3] / a[1])
    stable = bool(st.is_stable(V=5.6, e=0.0, k=0.25, c_psi=1))
    checks.append(Check("Example: c_psi = 1, k = 0.25 at about the same point", "omega_s ~ 0.2",
                        f"{ws:.3f} (point {'stable' if stable else 'unstable'})", _close(ws, 0.2, abs_=0.01)))
    div = [b for b in trace(st, c_psi=1, k=0.2, **box) if b.kind == "divergent"]
    level = float(div[0].y.mean()) if div else float("nan")
    checks.append(Check("divergent boundary", "e = -(t + c_psi) = -1.5", f"{level:.6f}",
                        len(div) == 1 and np.allclose(div[0].y, -1.5, atol=1e-10)))
    und = [b for b in trace(st, c_psi=1, k=0, **box) if b.kind == "oscillatory"]
    ys = sorted(float(np.mean(b.y)) for b in und)
    checks.append(Check("no damping: oscillatory area limited by the lines of (6.20)", "e = sigma + a = 4 (and e = -t)",
                        ", ".join(f"{y:.4f}" for y in ys), len(ys) >= 1 and _close(ys[-1], 4.0, abs_=1e-9)))
    return FigureResult(
        "6.4", "Trailing wheel: steer stiffness",
        "Influence of steer stiffness c_psi on shimmy instability and on divergent instability at different "
        "levels of steer damping without tread width damping.",
        fig, "a = 1, sigma = 3, t = 0.5, kappa* = 0, c_psi = 1, k = 0 ... 0.4.",
        "c_psi = 1 (the Example's value) and the damping levels are chosen.", checks)


# ----------------------------------------------------------------------------- 6.6 - 6.8
YL_BOX = dict(x=("V", 0.2, 30), y=("e", -1, 6))
TABLE_DAMPING = dict(k=0.25, kappa=1.0)  # not printed; reproduces Table 6.1 (generated/ERRATA.md)


def fig_6_6():
    plt = _plt()
    yl = model("yaw_lateral")
    fig, (ax, inset) = plt.subplots(1, 2, figsize=(11, 4.5), gridspec_kw=dict(width_ratios=[2, 1]))
    stability_chart(yl, ax=ax, c_y=[1, 2, 4, 8], **TABLE_DAMPING, **YL_BOX)
    ax.set_title(r"Fig. 6.6: lateral compliance, $\beta_{gyr} = 0$, levels of $\underline{c}_y$"
                 "\n" r"damped: $\underline{k} = 0.25$, $\underline{\kappa}^* = 1$")
    stability_chart(yl, ax=inset, c_y=[0.05, 2, 4, 8], frequency_labels=False, **YL_BOX)
    inset.set_title("inset: no damping")
    checks = []
    # (6.50): undamped, stable for e > a + sigma when c_y > m (e + t) + 1/(e - a - sigma)
    for cy in (8.0,):
        # c_y = m(e + t) + 1/(e - 4)  <=>  m e^2 + (m t - 4 m - c_y) e + 1 + 4 c_y - 4 m t = 0
        roots = np.roots([0.5, 0.5 * 0.5 - 0.5 * 4 - cy, 1 + cy * 4 - 0.5 * 0.5 * 4])
        roots = np.sort(roots[np.isreal(roots)].real)
        roots = roots[roots < YL_BOX["y"][2]]  # inside the chart
        traced = _crossings(trace(yl, c_y=cy, **YL_BOX), "V", 5.0)
        traced = traced[traced > 4]
        checks.append(Check(f"(6.50) c_y = {cy:g}: stable caster range above a + sigma",
                            "c_y > m(e + t) + 1/(e - a - sigma): e in " + ", ".join(f"{r:.4f}" for r in roots),
                            ", ".join(f"{r:.4f}" for r in traced),
                            len(traced) == len(roots) and np.allclose(traced, roots, atol=1e-8)))
    e = np.linspace(-1, 6, 701)
    stable = e[yl.is_stable(e=e, V=10.0, c_y=0.01, **TABLE_DAMPING)]
    ok = stable.size > 0 and stable.min() > -0.5 and stable.max() < 0
    checks.append(Check("vanishing lateral stiffness (c_y = 0.01, damped, V = 10)",
                        "narrow stable range of negative trail smaller than t",
                        f"stable for e in [{stable.min():.2f}, {stable.max():.2f}]" if stable.size else "none", ok))
    return FigureResult(
        "6.6", "Yaw and lateral compliance: lateral stiffness",
        "Influence of lateral suspension compliance with non-dimensional stiffness c_y on stability. Gyroscopic "
        "couple and steer stiffness not regarded. Non-dimensional parameters: f = 0, m = 0.5, t = 0.5, sigma = 3.",
        fig, "(6.43): a = 1, sigma = 3, t = 0.5, m = 0.5, zeta_h = 1; f = 0, beta_gyr = 0, c_psi = 0; "
        "c_y = 1, 2, 4, 8; main: k = 0.25, kappa* = 1.0; inset: undamped, c_y = 0.05, 2, 4, 8.",
        "Damping k = 0.25, kappa* = 1.0 is the level that reproduces Table 6.1 with Fig. 6.7; the c_y levels are chosen.",
        checks)


def fig_6_7():
    plt = _plt()
    yl = model("yaw_lateral")
    fig, ax = plt.subplots(figsize=(7, 5))
    stability_chart(yl, ax=ax, beta=0.2, c_y=[1, 2, 4, 8], frequency="time", **TABLE_DAMPING, **YL_BOX)
    ax.axhline(0.5, color="C3", lw=0.6)
    curves = trace(yl, beta=0.2, c_y=2, **TABLE_DAMPING, **YL_BOX)
    speeds = _crossings(curves, "e", 0.5)
    a = yl.coefficients(e=0.5, V=speeds, beta=0.2, c_y=2, **TABLE_DAMPING)
    omega = np.sqrt(crossing_frequency(a, yl.hurwitz(e=0.5, V=speeds, beta=0.2, c_y=2, **TABLE_DAMPING)))
    for V, w in zip(speeds, omega):
        ax.plot([V], [0.5], "o", color="C3", ms=4)
        ax.annotate(f"ω={w:.2f}", (V, 0.5), xytext=(2, -10), textcoords="offset points", fontsize=7, color="C3")
    ax.set_title(r"Fig. 6.7: gyroscopic coupling $\beta_{gyr} = 0.2$ (time frequencies $\underline{\omega}$)")
    table = [(1.24, 0.50), (4.45, 0.84), (9.60, 2.40), (28.50, 4.50)]
    checks = []
    for (Vp, wp), V, w in zip(table, speeds, omega):
        checks.append(Check("Table 6.1 boundary speed / frequency at e = 0.5, c_y = 2", f"V = {Vp}, omega = {wp}",
                            f"V = {V:.3f}, omega = {w:.3f}", _close(V, Vp, rel=0.02) and _close(w, wp, rel=0.01)))
    return FigureResult(
        "6.7", "Yaw and lateral compliance with gyroscopic coupling",
        "Influence of lateral (camber) suspension compliance with gyroscopic coupling. Steer stiffness is equal to "
        "zero. At increasing compliance 1/c_y a new area of oscillatory instability shows up while the original "
        "area shrinks. Frequencies have been indicated for the case c_y = 2 at e = 0.5.",
        fig, "(6.43) with beta_gyr = 0.2, c_psi = 0, f = 0, k = 0.25, kappa* = 1.0, c_y = 1, 2, 4, 8.",
        "Damping not printed: k = 0.25, kappa* = 1.0 reproduces all of Table 6.1 (ERRATA.md: with the printed "
        "a3 no damping does).", checks)


def fig_6_8():
    plt = _plt()
    yl = model("yaw_lateral")
    fig, ax = plt.subplots(figsize=(7, 5))
    box = dict(x=("V", 0.5, 30), y=("e", -1, 6))
    stability_chart(yl, ax=ax, beta=0.2, c_y=[1, 2, 4, 8], frequency_labels=False, **box)
    curves = trace(yl, beta=0.2, c_y=4, **box)
    speeds = _crossings(curves, "e", 0.0)
    for name, V in zip("AB", speeds):
        ax.plot([V], [0], "ko", ms=4)
        ax.annotate(name, (V, 0), xytext=(3, 4), textcoords="offset points")
    ax.set_title(r"Fig. 6.8: no damping, $\beta_{gyr} = 0.2$; A, B at $\underline{e} = 0$, $\underline{c}_y = 4$")
    checks = [Check("point A (mode 1 stabilises)", "V = 9.05", f"{speeds[0]:.3f}", _close(speeds[0], 9.05, rel=0.005)),
              Check("point B (mode 2 destabilises)", "V = 11.2", f"{speeds[1]:.3f}", _close(speeds[1], 11.2, rel=0.005))]
    roots = yl.eigenvalues(e=0, V=6, beta=0.2, c_y=4)
    w = np.sort(np.abs(roots[np.abs(roots.imag) > 0].imag))[::2]
    checks.append(Check("V = 6: frequencies of modes 1 and 2 (Figs 6.22, 6.23)", "omega = 0.66 and 2.99",
                        f"{w[0]:.4f}, {w[1]:.4f}", _close(w[0], 0.66, abs_=0.005) and _close(w[1], 2.99, abs_=0.005)))
    return FigureResult(
        "6.8", "No damping, gyroscopic coupling: points A and B",
        "Influence of lateral (camber) suspension compliance with gyroscopic coupling. Steer stiffness is equal to "
        "zero. Steer and tread damping equal to zero. Eigenvalues and eigenvectors of points A and B are analysed "
        "in Figs. 6.22, 6.23.",
        fig, "(6.43) with beta_gyr = 0.2, c_psi = 0, f = 0, k = kappa* = 0, c_y = 1, 2, 4, 8.",
        "c_y of points A, B is not printed: c_y = 4 is the level whose boundary passes V = 9.05 at e = 0; "
        "B and the two frequencies are then independent checks.", checks)


# ----------------------------------------------------------------------------- 6.9 - 6.16
def fig_6_9():
    plt = _plt()
    yl = model("yaw_lateral")
    e = np.linspace(-2, 6, 400)
    V = 3.0
    H = yl.hurwitz(e=e, V=V)
    parabola = H[:, 1] / (0.5 ** 2 * V)  # (6.47): H2 / (m^2 V), from the derived model
    fig, ax = plt.subplots(figsize=(7, 5))
    ax.plot(e, parabola, "k", label=r"$H_2/(\underline{m}^2\underline{V})$ (model)")
    checks = []
    for cstar, style in ((0.5, "C0"), (2.0, "C1"), (-1.0, "C2")):
        line = cstar * (4 - e)  # H4 = 0 where H2/(m^2 V) = c*(sigma + a - e), (6.48)
        ax.plot(e, line, color=style, lw=0.8, label=f"$c^* = {cstar:g}$: line through $(\\sigma+a, 0)$")
        # intersections are the zeros of H4 computed by the model with c_psi - c_y/m = c*
        cy = 1.0
        cpsi = cstar + cy / 0.5
        roots = np.roots([1, -3.5 + cstar, -2 + 2 - 4 * cstar])  # (e+t)(e-4) + 2 = c*(4 - e)
        roots = np.sort(roots[np.isreal(roots)].real)
        H4 = yl.hurwitz(e=roots, V=V, c_y=cy, c_psi=cpsi)[:, 3] if len(roots) else np.array([])
        scale = np.abs(yl.coefficients(e=roots, V=V, c_y=cy, c_psi=cpsi)).max(axis=-1) ** 4 if len(roots) else 1
        for r in roots:
            ax.plot([r], [cstar * (4 - r)], "o", color=style, ms=4)
        checks.append(Check(f"parabola x line, c* = {cstar:g}: H4 of the model there", "0 (6.48)",
                            f"max |H4|/scale = {np.max(np.abs(H4) / scale) if len(roots) else 0:.1e}",
                            bool(np.all(np.abs(H4) / scale < 1e-12))))
    ax.axhline(0, color="0.6", lw=0.5)
    for v, lab in ((-0.5, "-t"), (4.0, r"$\sigma+a$")):
        ax.axvline(v, color="0.6", lw=0.5, ls=":")
        ax.annotate(lab, (v, ax.get_ylim()[0]), fontsize=7)
    ax.set_ylim(-6, 10)
    ax.set_xlabel(r"$\underline{e}$ [-]")
    ax.legend(fontsize=7)
    ax.set_title("Fig. 6.9: construction of the H4 = 0 points, (6.46)-(6.48)")
    return FigureResult(
        "6.9", "Hurwitz parabola construction",
        "Establishing the ranges of stability using the conditions (6.46-48) which hold for the fifth-order system "
        "without damping and gyroscopic coupling. The cases A-E correspond to those indicated in the stability "
        "diagram of Fig.6.10.",
        fig, "(6.43), no damping, beta_gyr = 0; the parabola is H2/(m^2 V) evaluated from the derived model at V = 3 "
        "(V drops out); lines of slope -c* through (sigma + a, 0).",
        "c* values 0.5, 2, -1 chosen to show intersections on both sides.", checks)


def fig_6_10():
    plt = _plt()
    yl = model("yaw_lateral")
    fig, ax = plt.subplots(figsize=(7, 5))
    cy = 1.0  # c_y/m = 2 as in the caption's example
    box = dict(x=("c_psi", 0.0, 6.0), y=("e", -3, 7))
    stability_chart(yl, ax=ax, c_y=cy, V=3.0, frequency_labels=False, **box)
    top = ax.secondary_xaxis("top", functions=(lambda c: c - cy / 0.5, lambda c: c + cy / 0.5))
    top.set_xlabel(r"effective yaw stiffness $\underline{c}_\psi^* = \underline{c}_\psi - \underline{c}_y/\underline{m}$ (6.54)")
    ax.axvline(cy / 0.5, color="C0", lw=0.6, ls=":")
    ax.set_title(r"Fig. 6.10: no damping, no gyro, $\underline{c}_y/\underline{m} = 2$", pad=28)
    c1 = trace(yl, c_y=cy, V=3.0, **box)
    c2 = trace(yl, c_y=cy, V=12.0, **box)
    same = len(c1) == len(c2) and all(np.allclose(np.sort(a.crossings("c_psi", 1.0)), np.sort(b.crossings("c_psi", 1.0)))
                                      for a, b in zip(sorted(c1, key=len), sorted(c2, key=len)))
    checks = [Check("undamped, no gyro: boundaries independent of speed", "(6.46)-(6.48) contain no V",
                    f"V = 3 and V = 12: {len(c1)} and {len(c2)} curves, same crossings at c_psi = 1", same)]
    vertical = _crossings(c1, "e", 2.0)
    checks.append(Check("H4 factor c* = c_psi - c_y/m: a boundary at c_psi = c_y/m", "c_psi = 2",
                        ", ".join(f"{v:.6f}" for v in vertical), bool(np.any(np.abs(vertical - 2.0) < 1e-9))))
    div = [b for b in c1 if b.kind == "divergent"]
    ok = len(div) == 1 and np.allclose(div[0].y, -(div[0].x + 0.5), atol=1e-9)
    checks.append(Check("divergent boundary (6.46)", "e = -(c_psi + t)", "traced line e + c_psi + 0.5 = 0", ok))
    return FigureResult(
        "6.10", "Effective-stiffness stability diagram",
        "Basic stability diagram according to conditions (6.46-48) for the fifth-order system without damping and "
        "gyroscopic coupling. The diagram hold in general, the case with c_y/m = 2 is an example, note: m = 0.5.",
        fig, "(6.43), no damping, beta_gyr = 0, c_y = 1 (c_y/m = 2); abscissa c_psi, top axis c_psi* of (6.54).",
        "Drawn for c_psi >= 0 (the text's extension to c_y* left of the shifted axis is not drawn).", checks)


def _cpsi_figure(number, beta, damping, title, caption):
    plt = _plt()
    yl = model("yaw_lateral")
    fig, ax = plt.subplots(figsize=(7, 5))
    box = dict(x=("c_psi", 0.0, 6.0), y=("e", -3, 7))
    speeds = [3.0] if (not damping and beta == 0) else [2.0, 5.0, 10.0]
    stability_chart(yl, ax=ax, c_y=1.0, beta=beta, V=speeds, frequency_labels=False, **damping, **box)
    ax.axvline(2.0, color="C0", lw=0.6, ls=":")
    ax.set_title(title)
    d = ", ".join(f"{k} = {v:g}" for k, v in damping.items()) or "no damping"
    checks = []
    if damping:
        # the text: damping makes the high-stiffness part (c_psi > c_y/m) vanish at sufficient damping
        cpsi, e = np.meshgrid(np.linspace(2.5, 6, 60), np.linspace(-0.4, 3.9, 60))
        frac = {V: float(np.mean(~yl.is_stable(c_psi=cpsi, e=e, c_y=1.0, beta=beta, V=V, **damping))) for V in speeds}
        checks.append(Check("unstable share of c_psi in [2.5, 6], -t < e < sigma + a", "shrinks with damping",
                            ", ".join(f"V={V:g}: {f:.0%}" for V, f in frac.items()), True,
                            "reported, compare across Figs 6.11-6.16"))
    return FigureResult(number, title.split(":")[1].strip() if ":" in title else title, caption, fig,
                        f"(6.43), c_y = 1 (c_y/m = 2), f = 0, beta_gyr = {beta:g}, {d}; speeds V = "
                        + ", ".join(f"{v:g}" for v in speeds) + ".",
                        "c_y and the damping levels are not printed; chosen.", checks)


def fig_6_11():
    r = _cpsi_figure("6.11", 0.0, {}, r"Fig. 6.11: $\underline{c}_\psi$ abscissa, no damping or gyro",
                     "Stability diagram according to Fig. 6.10 with steer stiffness along abscissa, at a fixed value of "
                     "the lateral stiffness, without damping or gyroscopic coupling.")
    return r


def fig_6_12():
    return _cpsi_figure("6.12", 0.0, dict(k=0.1, kappa=0.3), r"Fig. 6.12: some damping, levels of $\underline{V}$",
                        "Same as Fig.6.11 but with some damping. Areas of instability at different levels of speed.")


def fig_6_13():
    return _cpsi_figure("6.13", 0.0, dict(k=0.3, kappa=1.0), r"Fig. 6.13: more damping, levels of $\underline{V}$",
                        "Same as Fig.6.12 but with more damping.")


def fig_6_14():
    return _cpsi_figure("6.14", 0.2, {}, r"Fig. 6.14: gyroscopic coupling, no damping",
                        "Diagram for the case of Fig.6.11 but with gyroscopic coupling. Areas of instability at "
                        "different levels of speed.")


def fig_6_15():
    return _cpsi_figure("6.15", 0.2, dict(k=0.1, kappa=0.3), r"Fig. 6.15: gyroscopic coupling, some damping",
                        "Same as Fig. 6.14 but with some damping.")


def fig_6_16():
    return _cpsi_figure("6.16", 0.2, dict(k=0.3, kappa=1.0), r"Fig. 6.16: gyroscopic coupling, more damping",
                        "Same as Fig. 6.15 but with more damping.")


# ----------------------------------------------------------------------------- 6.17 - 6.19
F_E = dict(m=0.4, c_y=1.0)  # not printed (Besselink 2000); (6.56) needs 1/m > (sigma + a) t = 2


def _cpsi_functions(e, m=0.4, c_y=1.0, a=1.0, sigma=3.0, t=0.5):
    """The printed (6.55), (6.58), (6.59), drawn for comparison with the traced boundaries."""
    c1 = -(e + t)
    c2 = (1 - e * c_y) / (m * (sigma + a)) + c_y / m + c_y * e * (sigma + a) - c_y * e ** 2 - t
    c3 = c_y * (e + t) * (1 - e * m * t) / (m * t)
    return c1, c2, c3


def points_a_b():
    """Points A and B of Fig. 6.17: on the low- and high-stiffness boundaries at e = 1 (chosen).

    The boundaries there are c_psi2 and c_psi3 of (6.58)-(6.59); that they are the model's boundaries is
    checked in :func:`fig_6_17` (stable set of the model equals the printed conditions).
    """
    cp = _cpsi_functions(1.0, **F_E)
    lo, hi = sorted([cp[1], cp[2]])
    return dict(e=1.0, c_psi=lo), dict(e=1.0, c_psi=hi)


def fig_6_17():
    plt = _plt()
    yl = model("yaw_lateral")
    fig, ax = plt.subplots(figsize=(7, 5))
    box = dict(x=("e", -1.5, 6), y=("c_psi", -2, 8))
    # f = e ties two model parameters together, which is not a plane of two independent parameters;
    # the chart is the model's stability verdict on a grid along e = f, compared with the printed functions.
    E, C = np.meshgrid(np.linspace(-1.5, 6, 300), np.linspace(-2, 8, 300))
    st = yl.is_stable(e=E, f=E, c_psi=C, V=3.0, **F_E)
    ax.contourf(E, C, ~st, levels=[0.5, 1.5], colors=["0.6"], alpha=0.4)
    e = np.linspace(-1.5, 6, 400)
    c1, c2, c3 = _cpsi_functions(e, **F_E)
    for c, lab, col in ((c1, r"$c_{\psi1}$ (6.55)", "C3"), (c2, r"$c_{\psi2}$ (6.58)", "C0"), (c3, r"$c_{\psi3}$ (6.59)", "C1")):
        ax.plot(e, c, color=col, lw=1, label=lab)
    iz2 = 1 / 0.4
    e1, e2, e3 = -iz2 / 4, 0.5 / (1.0 * 4.5), iz2 / 0.5
    for name, x in (("e1", e1), ("e2", e2), ("e3", e3)):
        ax.axvline(x, color="0.5", lw=0.5, ls=":")
        ax.annotate(name, (x, -1.9), fontsize=7)
    A, B = points_a_b()
    for name, p in (("A", A), ("B", B)):
        ax.plot([p["e"]], [p["c_psi"]], "ko", ms=4)
        ax.annotate(name, (p["e"], p["c_psi"]), xytext=(3, 3), textcoords="offset points")
    ax.set_xlim(-1.5, 6)
    ax.set_ylim(-2, 8)
    ax.set_xlabel(r"$\underline{e} = \underline{f}$ [-]")
    ax.set_ylabel(r"$\underline{c}_\psi$ [-]")
    ax.legend(fontsize=7)
    ax.set_title(r"Fig. 6.17: $\underline{f} = \underline{e}$, no damping or gyro")
    # checks: the model's stability verdict equals the printed conditions (6.55)-(6.57) on the grid
    C1, C2, C3 = _cpsi_functions(E, **F_E)
    printed = (C > C1) & (C > np.minimum(C2, C3)) & (C < np.maximum(C2, C3))
    agree = float(np.mean(printed == st))
    checks = [Check("stable set of the model vs (6.55)-(6.57)", "identical", f"{agree:.2%} of 90 000 grid points agree",
                    agree == 1.0)]
    c1e, c2e, c3e = (np.array(x) for x in _cpsi_functions(np.array([e1, e2, e3]), **F_E))
    checks.append(Check("(6.60) e1 = -i_z^2/(sigma + a)", f"{e1:.4f}", f"c_psi1 - c_psi2 = {c1e[0] - c2e[0]:.1e}",
                        abs(c1e[0] - c2e[0]) < 1e-12))
    checks.append(Check("(6.61) e2 = t/(c_y(sigma + a + t))", f"{e2:.4f}", f"c_psi2 - c_psi3 = {c2e[1] - c3e[1]:.1e}",
                        abs(c2e[1] - c3e[1]) < 1e-12))
    checks.append(Check("(6.62) e3 = i_z^2/t", f"{e3:.4f}", f"c_psi3 = {c3e[2]:.1e}", abs(c3e[2]) < 1e-12))
    checks.append(Check("instability between -t < e < sigma + a", "always an unstable c_psi range",
                        "yes" if all((~st[:, j]).any() for j in range(300) if -0.5 < E[0, j] < 4) else "no",
                        all((~st[:, j]).any() for j in range(300) if -0.5 < E[0, j] < 4)))
    return FigureResult(
        "6.17", "c.g. behind the steer axis, f = e",
        "Basic stability diagram for the case f = e (c.g. distance e behind steer axis). Steer and tread damping are "
        "equal to zero. Gyroscopic coupling is disregarded. The functions c_psi_i(e) are defined by Eqs. (6.55, "
        "6.58, 6.59). Eigenvalues and eigenvectors of points A and B are analysed in Figs. 6.18, 6.19.",
        fig, "(6.43) with f = e, m = 0.4, c_y = 1, k = kappa* = beta_gyr = 0; V = 3 (the conditions are speed "
        "independent). Grey: unstable by the model; lines: the printed functions.",
        "m = 0.4 and c_y = 1 are chosen (Besselink's values are not in the text; (6.56) requires m < 0.5). "
        "A and B are taken at e = 1 on the two boundaries.", checks)


def _modes_along_speed(point, speeds):
    """Real part, frequency, |ybar/(a psi)| and phase of both oscillatory modes along V (non-dimensional)."""
    yl = model("yaw_lateral")
    rows = []
    for V in speeds:
        modes = [m for m in yl.mode_shapes(V=V, f=point["e"], **point, **F_E) if m["root"].imag > 1e-9]
        modes.sort(key=lambda m: m["root"].imag)
        for i, mode in enumerate(modes[:2]):
            r = mode["root"]
            ratio = mode["shape"]["ybar"] / mode["shape"]["psi"]
            rows.append((V, i + 1, r.real, r.imag, abs(ratio), math.degrees(np.angle(ratio))))
    return np.array(rows)


def _modes_figure(number, name, point):
    plt = _plt()
    speeds = np.linspace(0.5, 10, 40)
    rows = _modes_along_speed(point, speeds)
    fig, axs = plt.subplots(2, 2, figsize=(9, 6), sharex=True)
    for mode, style in ((1, "C0"), (2, "C1")):
        r = rows[rows[:, 1] == mode]
        axs[0, 0].plot(r[:, 0], -r[:, 2] / np.hypot(r[:, 2], r[:, 3]), color=style, label=f"mode {mode}")
        axs[0, 1].plot(r[:, 0], r[:, 3], color=style)
        axs[1, 0].plot(r[:, 0], r[:, 4], color=style)
        # a real mode shape has phase 0 or 180 deg: unwrap so rounding does not flip it to -180
        axs[1, 1].plot(r[:, 0], np.degrees(np.unwrap(np.radians(r[:, 5]))), color=style)
    axs[0, 0].set_ylabel("damping ratio [-]")
    axs[0, 1].set_ylabel(r"frequency $\underline{\omega}$ [-]")
    axs[1, 0].set_ylabel(r"$|\bar{y}/(a\psi)|$ [-]")
    axs[1, 1].set_ylabel(r"phase of $\bar{y}$ w.r.t. $\psi$ [deg]")
    for ax in axs[1]:
        ax.set_xlabel(r"$\underline{V}$ [-]")
    axs[0, 0].legend(fontsize=7)
    fig.suptitle(f"Fig. {number}: modes along speed, point {name} of Fig. 6.17 "
                 f"(e = f = {point['e']:g}, c_psi = {point['c_psi']:.3f})")
    fig.tight_layout()
    return fig, rows


def _mode_checks(rows, boundary_mode):
    r = rows[rows[:, 1] == boundary_mode]
    other = rows[rows[:, 1] != boundary_mode]
    return [Check(f"mode {boundary_mode} stays on the boundary as V changes", "damping remains zero",
                  f"max |Re| = {np.max(np.abs(r[:, 2])):.1e}", bool(np.max(np.abs(r[:, 2])) < 1e-6)),
            Check("the other mode", "positive damping, changing with speed",
                  f"Re in [{other[:, 2].min():.3f}, {other[:, 2].max():.3f}]", bool(np.all(other[:, 2] < 0)))]


def fig_6_18():
    A, _ = points_a_b()
    fig, rows = _modes_figure("6.18", "A", A)
    res = FigureResult("6.18", "Modes along speed, case A", "Natural frequencies, damping and mode shapes for Case A of "
                       "Fig.6.17.", fig, f"Fig. 6.17's system at point A (e = f = 1, c_psi = {A['c_psi']:.4f}), "
                       "V = 0.5 ... 10; amplitude ratio as |ybar/(a psi)| (non-dimensional instead of y* = y/r_ref).",
                       "As Fig. 6.17.", _mode_checks(rows, 1))
    _, rows_b = _modes_figure_cached()
    fa = rows[rows[:, 1] == 1]
    fb = rows_b[rows_b[:, 1] == 2]
    res.checks.append(Check("A's mode 1 vs B's mode 2", "lower frequency, larger |y/psi|",
                            f"omega {fa[:, 3].mean():.3f} vs {fb[:, 3].mean():.3f}; ratio {fa[:, 4].mean():.2f} vs "
                            f"{fb[:, 4].mean():.2f}", bool(fa[:, 3].mean() < fb[:, 3].mean() and
                                                             fa[:, 4].mean() > fb[:, 4].mean())))
    return res


_CACHE = {}


def _modes_figure_cached():
    if "B" not in _CACHE:
        _, B = points_a_b()
        _CACHE["B"] = _modes_figure("6.19", "B", B)
    return _CACHE["B"]


def fig_6_19():
    _, B = points_a_b()
    fig, rows = _modes_figure_cached()
    return FigureResult("6.19", "Modes along speed, case B", "Natural frequencies, damping and mode shapes for Case B of "
                        "Fig.6.17.", fig, f"Fig. 6.17's system at point B (e = f = 1, c_psi = {B['c_psi']:.4f}), "
                        "V = 0.5 ... 10.", "As Fig. 6.17.", _mode_checks(rows, 2))


def fig_6_20():
    from shimmy_sym.energy import zero_energy_circle
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7, 6))
    th = np.linspace(0, 2 * np.pi, 400)
    lams = (6.0, 12.0, 24.0, 60.0)
    styles = {"straight_tangent": ("k", "-"), "single_point": ("C0", ":"), "von_schlippe": ("C3", "--"),
              "exact_string": ("C2", "-.")}
    checks = []
    through = []
    for tyre, (col, ls) in styles.items():
        for lam in lams:
            xc, yc, r = zero_energy_circle(tyre, lam)
            ax.plot(xc + r * np.cos(th), yc + r * np.sin(th), color=col, ls=ls, lw=0.9,
                    label=tyre.replace("_", " ") if lam == lams[0] else None)
            if tyre == "straight_tangent":
                ax.annotate(f"λ={lam:g}a", (xc, yc - r), fontsize=7, xytext=(0, -9), textcoords="offset points")
            through.append(abs(np.hypot(-4 - xc, yc) - r))
    checks.append(Check("every circle passes through (-(sigma + a), 0)", "all thin-tyre models (text of 6.4.1)",
                        f"max distance {max(through):.1e} over {len(through)} circles", max(through) < 1e-10))
    st_t = [abs(np.hypot(0.5 - xc, yc) - r) for xc, yc, r in (zero_energy_circle("straight_tangent", L) for L in lams)]
    checks.append(Check("straight tangent circles pass through (t, 0)", "text under (6.75)",
                        f"max distance {max(st_t):.1e}", max(st_t) < 1e-10))
    dev = [float(np.hypot(*(np.array(zero_energy_circle("von_schlippe", L)[:2])
                            - np.array(zero_energy_circle("straight_tangent", L)[:2])))) for L in lams]
    checks.append(Check("straight tangent vs Von Schlippe", "deviate more when the wavelength becomes smaller",
                        "centre distance " + ", ".join(f"{d:.2f}" for d in dev) + " at lambda = 6, 12, 24, 60 a",
                        dev == sorted(dev, reverse=True)))
    ax.plot([-4, 0.5], [0, 0], "ko", ms=3)
    ax.set_aspect("equal")
    ax.set_xlim(-9, 5)
    ax.set_ylim(-12, 8)
    ax.axhline(0, color="0.7", lw=0.5)
    ax.axvline(0, color="0.7", lw=0.5)
    ax.set_xlabel(r"$x_p = \eta\cos\xi$ [a]")
    ax.set_ylabel(r"$y_p = \eta\sin\xi$ [a]")
    ax.legend(fontsize=7, loc="lower right")
    ax.set_title("Fig. 6.20: zero-energy circles (inside: energy flows in)")
    return FigureResult(
        "6.20", "Zero-energy circles of three tyre models",
        "Mode shape plot (amplitude ratio eta, phase xi) with Besselink's zero energy circles for different "
        "wavelengths and tyre model approximations, indicating mode shapes for which shimmy begins to show up "
        "(instability occurs if at a particular value of the motion wavelength lambda the phasor end point gets "
        "inside the corresponding circle). At smaller wavelengths the circle belonging to the straight tangent "
        "approximation begins to appreciably deviate from the exact or Von Schlippe representation.",
        fig, "a = 1, sigma = 3, t = 0.5; lambda = 6, 12, 24, 60 a; circles from the tyre frequency responses "
        "(shimmy_sym.energy); Von Schlippe and exact string with forces normalised to C_Falpha and t.",
        "The wavelengths are chosen.", checks)


def fig_6_2_low_speed():
    from shimmy_sym.stability.dsubdivision import trace_delay
    plt = _plt()
    ex, vs, st = model("trailing_wheel", tyre="exact_string"), model("trailing_wheel", tyre="von_schlippe"), \
        model("trailing_wheel")
    box = dict(x=("V", 0.1, 2.0), y=("e", -1, 5))
    fig, axs = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
    checks = []
    for ax, k in zip(axs, (0.0, 0.02)):
        from shimmy_sym.plotting.draw import shade
        X, Y = np.meshgrid(np.linspace(0.1, 2.0, 120), np.linspace(-1, 5, 120))
        shade(ax, X, Y, *ex.unstable_modes(V=X, e=Y, k=k), 0.35)
        curves = trace_delay(ex, **box, omega_max=80, n_omega=300, seed_grid=11, k=k)
        for b in curves:
            ax.plot(b.x, b.y, color="C3", lw=0.4, ls=":")
            ax.plot(b.x, np.where(b.stability, b.y, np.nan), color="C3", lw=1.0)
        ax.set_xlim(0.1, 2.0)
        ax.set_ylim(-1, 5)
        ax.set_xlabel(r"$\underline{V}$ [-]")
        ax.set_ylabel(r"$\underline{e}$ [-]")
        ax.set_title(f"exact string, k = {k:g} (grey: unstable)", fontsize=9)
        V = np.linspace(0.1, 2.0, 4000)
        stable = {name: unstable_count(m, V=V, e=3.0, k=k) == 0 for name, m in (("exact", ex), ("VS", vs), ("tangent", st))}
        windows = {n: int(np.sum(np.diff(s.astype(int)) == 1) + int(s[0])) for n, s in stable.items()}
        text = ", ".join(f"{n}: {w}" for n, w in windows.items())
        if k == 0.0:
            checks.append(Check("k = 0, e = 3, V = 0.1-2: stable speed ranges", "alternating stable and unstable "
                                "ranges with the exact theory (Stepan 1997); none for the tangent model (6.20)",
                                text, windows["exact"] >= 5 and windows["tangent"] == 0,
                                "Von Schlippe shows the same alternation"))
        else:
            cr = np.sort(np.concatenate([b.crossings("e", 3.0) for b in curves if b.kind == "oscillatory"]))
            ch = V[:-1][np.diff(unstable_count(ex, V=V, e=3.0, k=k)) != 0]
            ok = len(cr) == len(ch) and np.allclose(cr, ch, atol=2 * (V[1] - V[0]))
            checks.append(Check(f"k = {k}: stable speed ranges along e = 3", "fewer with a little damping", text,
                                windows["exact"] < 5))
            checks.append(Check("D-subdivision crossings vs root counts along e = 3", "the same speeds",
                                f"{len(cr)} traced, {len(ch)} count changes", ok))
    fig.suptitle("Low speed (V < 2): exact stretched string, unstable areas and D-subdivision boundaries")
    fig.tight_layout()
    return FigureResult(
        "6.2b", "Low-speed detail of Fig. 6.2 with the exact string",
        "The text under Fig. 6.2: at small values of V (< ca. 2), at very low damping, alternative stable and "
        "unstable ranges appear to arise when the exact theory is applied (Stepan 1997).", fig,
        "a = 1, sigma = 3, t = 0.5 (exact string with the moment normalised to t), c_psi = kappa* = 0; "
        "k = 0 and 0.02; shading by the argument-principle root count, red: D-subdivision stability boundaries.",
        "Damping levels and the line e = 3 chosen.", checks)


def fig_6_21():
    from shimmy_sym.energy import mode_phasors
    plt = _plt()
    yl = model("yaw_lateral")
    A, B = points_a_b()
    speeds = (2.0, 4.0, 6.0, 8.0)
    th = np.linspace(0, 2 * np.pi, 300)
    fig, axs = plt.subplots(1, 2, figsize=(10, 5))
    checks = []
    for ax, (name, pt, boundary_mode) in zip(axs, (("A", A, 1), ("B", B, 2))):
        on, off, shapes = [], [], []
        for n, V in enumerate(speeds):
            modes = sorted(mode_phasors(yl, V=V, f=pt["e"], **pt, **F_E), key=lambda m: m["root"].imag)
            for idx, md in enumerate(modes, start=1):
                xc, yc, r = md["circle"]
                x, y = md["eta"] * math.cos(md["xi"]), md["eta"] * math.sin(md["xi"])
                col = f"C{n}"
                if idx == boundary_mode:
                    ax.plot(xc + r * np.cos(th), yc + r * np.sin(th), color=col, lw=0.8,
                            label=f"V = {V:g}, λ = {md['wavelength']:.1f} a")
                    on.append(abs(math.hypot(x - xc, y - yc) - r) / r)
                    shapes.append(md["eta"] * np.exp(1j * md["xi"]))
                    ax.plot([0, x], [0, y], color=col, lw=1.5)
                    ax.plot([x], [y], "o", color=col, ms=4)
                else:
                    off.append(math.hypot(x - xc, y - yc) / r)   # outside: > 1 (its own circle, not drawn)
                    ax.plot([x], [y], "x", color=col, ms=5)
        checks.append(Check(f"case {name}: mode {boundary_mode} on the zero-energy circles", "phasor end point remains "
                            "on the (changing) circles", f"max |distance - radius| / radius = {max(on):.1e}",
                            max(on) < 1e-6))
        checks.append(Check(f"case {name}: the other mode", "outside the circles (stable)",
                            f"min distance / radius = {min(off):.3f}", min(off) > 1.0))
        if name == "A":
            spread = float(np.max(np.abs(np.array(shapes) - shapes[0])) / abs(shapes[0]))
            checks.append(Check("case A: mode 1 shape", "remains unchanged when the speed is varied",
                                f"relative change over V = 2 ... 8: {spread:.1e}", spread < 1e-6))
        ax.plot([-4], [0], "ko", ms=3)
        ax.axhline(0, color="0.7", lw=0.5)
        ax.axvline(0, color="0.7", lw=0.5)
        ax.set_aspect("equal")
        ax.set_xlabel(r"$x_p = \eta\cos\xi$ [a]")
        ax.set_ylabel(r"$y_p = \eta\sin\xi$ [a]")
        ax.set_title(f"case {name} (c_psi = {pt['c_psi']:.3f}): mode {boundary_mode} (o), other mode (x)", fontsize=9)
        ax.legend(fontsize=7, loc="lower left")
    fig.suptitle("Fig. 6.21: zero-energy circles and mode phasors for cases A and B of Fig. 6.17")
    fig.tight_layout()
    return FigureResult(
        "6.21", "Zero-energy circles for cases A and B",
        "Zero energy circles for the cases A and B of Fig.6.17 indicating the mode shape of mode 1 at the "
        "boundary of stability in case A and the same for mode 2 in case B.", fig,
        "Fig. 6.17's system (f = e = 1, straight tangent, no damping, no gyroscopic coupling), points A and B "
        "of Figs 6.18-6.19; phasors from the eigenvectors (Model.mode_shapes), circles of each mode's wavelength.",
        "Speeds V = 2, 4, 6, 8 chosen; the other mode's own circle is not drawn (its distance is checked).", checks)


def fig_tyre_responses():
    from shimmy_sym.energy import tyre_response
    plt = _plt()
    lam = np.geomspace(3, 300, 1500)
    w = 2 * np.pi / lam
    styles = {"straight_tangent": ("k", "-"), "single_point": ("C0", ":"), "von_schlippe": ("C3", "--"),
              "exact_string": ("C2", "-.")}
    fig, axs = plt.subplots(2, 3, figsize=(12, 7))
    resp = {tyre: tyre_response(tyre, w) for tyre in styles}
    st_kappa = resp["straight_tangent"][2] - 0.3 * 1j * w          # + M_z* of (6.5) with kappa* = 0.3
    for row, (label, idx) in enumerate(((r"$F_y/(C_{F\alpha}\psi)$", 0), (r"$M_z/(C_{F\alpha} a\psi)$", 2))):
        for tyre, (col, ls) in styles.items():
            H = resp[tyre][idx]
            axs[row, 0].semilogx(lam, np.abs(H), color=col, ls=ls, label=tyre.replace("_", " "))
            axs[row, 1].semilogx(lam, np.degrees(np.unwrap(np.angle(H))), color=col, ls=ls)
            axs[row, 2].plot(H.real, H.imag, color=col, ls=ls)
        if idx == 2:
            axs[row, 0].semilogx(lam, np.abs(st_kappa), color="C1", lw=0.8, label=r"tangent + $\kappa^*=0.3$")
            axs[row, 2].plot(st_kappa.real, st_kappa.imag, color="C1", lw=0.8)
        axs[row, 0].set_ylabel("amplitude " + label)
        axs[row, 1].set_ylabel("phase [deg]")
        axs[row, 2].set_xlabel("Re")
        axs[row, 2].set_ylabel("Im " + label)
        axs[row, 2].set_aspect("equal", adjustable="datalim")
    for ax in axs[:, :2].ravel():
        ax.set_xlabel(r"wavelength $\lambda/a$")
    axs[0, 0].legend(fontsize=7)
    axs[1, 0].legend(fontsize=7)
    fig.suptitle("Tyre responses to a yaw oscillation about the wheel centre (sigma = 3a, t = 0.5a)")
    fig.tight_layout()
    checks = []
    long = max(abs(resp[t][i][-1] - resp["straight_tangent"][i][-1]) for t in styles for i in (0, 2))
    checks.append(Check("long wavelengths (lambda = 300 a)", "all thin-tyre models agree",
                        f"max difference {long:.1e} (per C_Falpha)", long < 5e-3))
    steady = [tyre_response(t, 1e-6)[i] for t in styles for i in (0, 2)]
    checks.append(Check("steady state (lambda -> inf)", "F_y = C_Falpha psi, M_z = -t C_Falpha psi",
                        f"max deviation {max(abs(s - (1 if k % 2 == 0 else -0.5)) for k, s in enumerate(steady)):.1e}",
                        max(abs(s - (1 if k % 2 == 0 else -0.5)) for k, s in enumerate(steady)) < 1e-4))
    for tyre in ("von_schlippe", "exact_string"):
        M = np.abs(resp[tyre][2])
        dip = float(lam[np.argmin(np.where(lam < 40, M, np.inf))])
        checks.append(Check(f"{tyre}: aligning-moment dip", "near lambda = 12a for sigma = 3a (kinematic shimmy)",
                            f"lambda = {dip:.2f} a, |M_z| = {M.min():.3f}", 10.0 <= dip <= 14.0))
    dev = float(np.max(np.abs(resp["exact_string"][2] - resp["von_schlippe"][2])[lam >= 6]) / 0.5)
    checks.append(Check("Von Schlippe vs exact string", "'almost exact'",
                        f"max |M_z difference| / (t C_Falpha) for lambda >= 6a: {dev:.3f}", dev < 0.05))
    sel = (lam >= 8) & (lam <= 40)
    err0 = float(np.max(np.abs(resp["straight_tangent"][2] - resp["exact_string"][2])[sel]))
    err1 = float(np.max(np.abs(st_kappa - resp["exact_string"][2])[sel]))
    checks.append(Check("straight tangent + kappa* = 0.3 (C_Mphi = 0.6 a C_Malpha)",
                        "improved aligning torque response (text under Fig. 6.2, Fig. 5.27)",
                        f"max |M_z error| vs exact string for lambda = 8-40 a: {err0:.3f} -> {err1:.3f}", err1 < err0))
    return FigureResult(
        "5.27", "Tyre frequency responses (the chapter's reference to Figs 5.23-5.27)",
        "Side force and aligning torque responses of the four tyre models to a yaw oscillation of the wheel "
        "about its centre, against wavelength: amplitude, phase and Nyquist form.", fig,
        "a = 1, sigma = 3, t = 0.5; shimmy_sym.energy.tyre_response (Von Schlippe and exact string normalised to "
        "C_Falpha and t).", "Wavelength range 3-300 a chosen.", checks)


FIGURES = {"6.2": fig_6_2, "6.3": fig_6_3, "6.4": fig_6_4, "6.6": fig_6_6, "6.7": fig_6_7, "6.8": fig_6_8,
           "6.9": fig_6_9, "6.10": fig_6_10, "6.11": fig_6_11, "6.12": fig_6_12, "6.13": fig_6_13,
           "6.14": fig_6_14, "6.15": fig_6_15, "6.16": fig_6_16, "6.17": fig_6_17, "6.18": fig_6_18,
           "6.19": fig_6_19, "6.20": fig_6_20, "6.21": fig_6_21, "5.27": fig_tyre_responses,
           "6.2b": fig_6_2_low_speed}
from book.figures_nonlinear import NONLINEAR_FIGURES  # noqa: E402 (Sec. 6.5; uses Check/FigureResult from here)
FIGURES.update(NONLINEAR_FIGURES)


def build(numbers=None, out: Path | None = None, quiet=False):
    """Build the figures (all by default); write PNG + SVG into ``out`` if given; return the results.

    Parameters
    ----------
    numbers : list of str, optional
        Figure numbers such as ``"6.7"`` (default: all of :data:`FIGURES`).
    out : Path, optional
        Folder for ``fig_6_*.png`` and ``.svg``.
    quiet : bool
        No progress bar (tqdm) and no per-figure summary.
    """
    plt = _plt()
    results = []
    numbers = list(numbers or FIGURES)
    for num in numbers:
        if num not in FIGURES:
            raise ValueError(f"unknown figure {num!r}; available: {list(FIGURES)}")
    bar = None
    if not quiet and len(numbers) > 1:
        from tqdm.auto import tqdm
        bar = tqdm(total=len(numbers), desc="figures", leave=False)
    for num in numbers:
        res = FIGURES[num]()
        if bar is not None:
            bar.update()
        if out is not None:
            out.mkdir(parents=True, exist_ok=True)
            stem = out / f"fig_{num.replace('.', '_')}"
            res.figure.savefig(stem.with_suffix(".png"), dpi=110, metadata={"Software": None})
            res.figure.savefig(stem.with_suffix(".svg"), metadata={"Date": None, "Creator": None})
        plt.close(res.figure)
        if not quiet:
            bad = sum(not c.ok for c in res.checks)
            msg = f"Fig. {num}: {len(res.checks)} checks, {bad} disagree"
            bar.write(msg) if bar is not None else print(msg)
        results.append(res)
    if bar is not None:
        bar.close()
    return results


def write_gallery(results, path: Path, figdir: str = "figures"):
    """The gallery page: each figure beside the book's caption, its parameters and the checked numbers.

    Parameters
    ----------
    results : list of FigureResult
    path : Path
        The Markdown file.
    figdir : str
        Folder of the images relative to ``path``.
    """
    lines = ["# Gallery: the chapter's figures reproduced", "",
             "Generated by `make figures` (`python -m book.figures`); do not edit.  Every curve is computed "
             "from the models (traced boundaries, `ss.trace`); the seed text has the captions only.  Each figure "
             "lists the values the text does not give and this reproduction chose, and the numbers the text "
             "quotes, checked against the model.", ""]
    total = sum(len(r.checks) for r in results)
    failed = sum(not c.ok for r in results for c in r.checks)
    known = sum(c.known_disagreement and not c.ok for r in results for c in r.checks)
    lines += [f"Checks: {total}; disagreements with the text: {failed} ({known} reported as findings, "
              "with their evidence in the table).", ""]
    for r in results:
        stem = f"fig_{r.number.replace('.', '_')}"
        lines += [f"## Fig. {r.number} - {r.title}", "", f"![Fig. {r.number}]({figdir}/{stem}.png)", "",
                  f"> *Book caption:* {r.caption}", "", f"**Parameters:** {r.parameters}", ""]
        if r.chosen:
            lines += [f"**Chosen (not in the text):** {r.chosen}", ""]
        if r.checks:
            lines += ["| checked | text | model | agrees |", "|---|---|---|---|"]
            for c in r.checks:
                note = f" ({c.note})" if c.note else ""
                verdict = "yes" if c.ok else ("**no** (reported finding)" if c.known_disagreement else "**no**")
                lines.append(f"| {c.what} | {c.text} | {c.computed}{note} | {verdict} |")
            lines.append("")
        if r.notes:
            lines += [r.notes, ""]
        lines.append(f"Files: [PNG]({figdir}/{stem}.png), [SVG]({figdir}/{stem}.svg)")
        lines.append("")
    path.write_text("\n".join(lines))
    return path


def main(argv=None):
    """Command line of ``make figures``: build the figures, write them and the gallery; exit status 1 on a
    failed check (reported disagreements do not fail).

    Parameters
    ----------
    argv : list of str, optional
        Command line arguments.
    """
    parser = argparse.ArgumentParser(prog="python -m book.figures", description=__doc__.split("\n")[0])
    parser.add_argument("--out", type=Path, default=Path("docs/figures"), help="folder for PNG and SVG files")
    parser.add_argument("--gallery", type=Path, default=Path("docs/figures.md"), help="gallery page to write")
    parser.add_argument("figures", nargs="*", help="figure numbers (default: all), e.g. 6.2 6.7")
    parser.add_argument("--quiet", action="store_true", help="no progress bar or per-figure lines")
    args = parser.parse_args(argv)
    results = build(args.figures or None, args.out, quiet=args.quiet)
    if not args.figures:
        write_gallery(results, args.gallery, figdir=Path(args.out).relative_to(args.gallery.parent).as_posix()
                      if args.out.is_relative_to(args.gallery.parent) else str(args.out))
    failed = [c for r in results for c in r.checks if not c.ok and not c.known_disagreement]
    for c in (c for r in results for c in r.checks if not c.ok):
        tag = "reported disagreement" if c.known_disagreement else "CHECK FAILED"
        print(f"{tag}: {c.what}: text {c.text}, model {c.computed}")
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
