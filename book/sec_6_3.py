"""Sec. 6.3: yaw and lateral compliance of the wheel suspension (Figs 6.6-6.19)."""
from __future__ import annotations

import math

import numpy as np

from book.checks import quote
from book.common import FigureResult, crossings, pyplot, record_chart, within
from book.registry import figure
from book.settings import F_E, TABLE_DAMPING, YL_BOX
from shimmy_sym.numeric import model
from shimmy_sym.plotting.charts import DIVERGENT_COLOR, OSCILLATORY_COLOR, chart_legend, level_colors, stability_chart
from shimmy_sym.plotting.draw import DIVERGENT_STYLE, fill_area
from shimmy_sym.plotting.edges import refine_edges
from shimmy_sym.plotting.style import (AUXILIARY_STYLE, BOTH_UNSTABLE_COLOR, BOUNDARY_COLOR, COLOUR_NAMES,
                                     CONDITION_COLORS,
                                     DIVERGENT_TINT, LINESTYLE_NAMES, MEMORY_ONLY_COLOR, MODE_COLORS,
                                     REFERENCE_COLOR, TANGENT_ONLY_COLOR, TYRE_LINESTYLES)
from shimmy_sym.stability.tracing import crossing_frequency, trace

__all__ = ["fig_6_6", "fig_6_7", "fig_6_8", "fig_6_9", "fig_6_10", "fig_6_11", "fig_6_12", "fig_6_13", "fig_6_14",
           "fig_6_15", "fig_6_16", "fig_6_17", "fig_6_18", "fig_6_19", "points_a_b", "fig_6_6m", "fig_6_7m", "fig_6_8m"]


# ----------------------------------------------------------------------------- 6.6 - 6.8
@figure("6.6")
def fig_6_6():
    plt = pyplot()
    yl = model("yaw_lateral")
    fig, (ax, inset) = plt.subplots(2, 1, figsize=(8.5, 9.5), gridspec_kw=dict(height_ratios=[3, 2]),
                                    layout="constrained")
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
        traced = crossings(trace(yl, c_y=cy, **YL_BOX), "V", 5.0)
        traced = traced[traced > 4]
        checks.append(quote(f"(6.50) c_y = {cy:g}: stable caster range above a + sigma",
                            "c_y > m(e + t) + 1/(e - a - sigma): e in " + ", ".join(f"{r:.4f}" for r in roots),
                            ", ".join(f"{r:.4f}" for r in traced),
                            len(traced) == len(roots) and np.allclose(traced, roots, atol=1e-8)))
    e = np.linspace(-1, 6, 701)
    stable = e[yl.is_stable(e=e, V=10.0, c_y=0.01, **TABLE_DAMPING)]
    ok = stable.size > 0 and stable.min() > -0.5 and stable.max() < 0
    checks.append(quote("vanishing lateral stiffness (c_y = 0.01, damped, V = 10)",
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


@figure("6.7")
def fig_6_7():
    plt = pyplot()
    yl = model("yaw_lateral")
    fig, ax = plt.subplots(figsize=(7, 5))
    stability_chart(yl, ax=ax, beta=0.2, c_y=[1, 2, 4, 8], frequency="time", **TABLE_DAMPING, **YL_BOX)
    ax.axhline(0.5, **AUXILIARY_STYLE, label=r"Table 6.1: $\underline{e}$ = 0.5")
    chart_legend(ax)
    curves = trace(yl, beta=0.2, c_y=2, **TABLE_DAMPING, **YL_BOX)
    speeds = crossings(curves, "e", 0.5)
    a = yl.coefficients(e=0.5, V=speeds, beta=0.2, c_y=2, **TABLE_DAMPING)
    omega = np.sqrt(crossing_frequency(a, yl.hurwitz(e=0.5, V=speeds, beta=0.2, c_y=2, **TABLE_DAMPING)))
    for n, (V, w) in enumerate(zip(speeds, omega)):
        ax.plot([V], [0.5], "o", color=REFERENCE_COLOR, ms=4, ls="none",
                label=r"Table 6.1 speeds (traced, $\underline{c}_y$ = 2) and $\underline{\omega}$" if n == 0 else None)
        ax.annotate(f"$\\underline{{\\omega}}$={w:.2f}", (V, 0.5), xytext=(2 if V < 25 else -40, -11),
                    textcoords="offset points",
                    fontsize=7, color=REFERENCE_COLOR, bbox=dict(fc="white", ec="none", pad=0.3))
    chart_legend(ax)
    ax.set_title(r"Fig. 6.7: gyroscopic coupling $\beta_{gyr} = 0.2$ (time frequencies $\underline{\omega}$)")
    table = [(1.24, 0.50), (4.45, 0.84), (9.60, 2.40), (28.50, 4.50)]
    checks = []
    for (Vp, wp), V, w in zip(table, speeds, omega):
        checks.append(quote("Table 6.1 boundary speed / frequency at e = 0.5, c_y = 2", f"V = {Vp}, omega = {wp}",
                            f"V = {V:.3f}, omega = {w:.3f}", within(V, Vp, rel=0.02) and within(w, wp, rel=0.01)))
    checks += _table_6_1_shapes(yl, speeds)
    return FigureResult(
        "6.7", "Yaw and lateral compliance with gyroscopic coupling",
        "Influence of lateral (camber) suspension compliance with gyroscopic coupling. Steer stiffness is equal to "
        "zero. At increasing compliance 1/c_y a new area of oscillatory instability shows up while the original "
        "area shrinks. Frequencies have been indicated for the case c_y = 2 at e = 0.5.",
        fig, "(6.43) with beta_gyr = 0.2, c_psi = 0, f = 0, k = 0.25, kappa* = 1.0, c_y = 1, 2, 4, 8.",
        "Damping not printed: k = 0.25, kappa* = 1.0 reproduces all of Table 6.1 (ERRATA.md: with the printed "
        "a3 no damping does).", checks)


TABLE_6_1 = [  # V, omega, lambda, 1/lambda, |ybar/(a psi)| as printed
    (1.24, 0.50, 15.5, 0.065, 0.45), (4.45, 0.84, 33.3, 0.030, 0.14), (9.60, 2.40, 25.2, 0.040, 2.51),
    (28.50, 4.50, 39.8, 0.025, 1.64)]
PHASE_TOLERANCE = 15.0
"""Degrees within which a phase agrees with the text's 'about 135 deg' / 'about 90 deg'."""


def _table_6_1_shapes(yl, speeds):
    """Table 6.1's other columns at the model's boundary speeds: wavelength, path frequency, amplitude ratio and
    the phase of ybar behind psi (the text: 'about 135 deg' for the two lower speeds, 'about 90 deg' above)."""
    checks = []
    for row, V in zip(TABLE_6_1, speeds):
        Vp, wp, lp, ip, rp = row
        shapes = [m for m in yl.mode_shapes(V=V, e=0.5, beta=0.2, c_y=2, **TABLE_DAMPING) if m["root"].imag > 1e-9]
        mode = min(shapes, key=lambda m: abs(m["root"].real))      # the mode on the boundary
        w = mode["root"].imag
        lam = 2 * math.pi * V / w
        ratio = mode["shape"]["ybar"] / mode["shape"]["psi"]
        lag = -math.degrees(np.angle(ratio))
        checks.append(quote(f"Table 6.1 at V = {Vp}: lambda, 1/lambda, |ybar/(a psi)|",
                            f"{lp}, {ip}, {rp}", f"{lam:.2f}, {1 / lam:.4f}, {abs(ratio):.3f}",
                            within(lam, lp, rel=0.02) and within(1 / lam, ip, abs_=0.0015)
                            and within(abs(ratio), rp, abs_=0.01),
                            "lambda = 2 pi V/omega (2 %), 1/lambda to its printed digit, ratio to 0.01"))
        about = 135.0 if Vp < 5 else 90.0
        ok = abs(lag - about) <= PHASE_TOLERANCE
        checks.append(quote(f"Table 6.1 at V = {Vp}: phase lag of ybar behind psi", f"about {about:g} deg",
                            f"{lag:.1f} deg (difference {lag - about:+.1f} deg)", ok,
                            f"'about' taken as within {PHASE_TOLERANCE:g} deg" + ("" if ok else
                            "; the lag is larger than the text says (with the chosen damping k = 0.25, "
                            "kappa* = 1.0, which reproduces the printed V, omega, lambda and ratio)"),
                            known_disagreement=not ok))
    return checks


@figure("6.8")
def fig_6_8():
    plt = pyplot()
    yl = model("yaw_lateral")
    # small multiples: the four undamped levels overlaid hide each other's stable speed windows at e ~ 0
    fig, axs = plt.subplots(2, 2, figsize=(10, 7.5), sharex=True, sharey=True)
    box = dict(x=("V", 0.5, 30), y=("e", -1, 6))
    colors = level_colors(4)
    for ax, cy, col in zip(axs.flat, (1, 2, 4, 8), colors):
        stability_chart(yl, ax=ax, beta=0.2, c_y=cy, color=col, frequency_labels=False, legend=False, **box)
        ax.set_title(rf"$\underline{{c}}_y$ = {cy} [-]", fontsize=9, color=col)
        ax.axhline(0.0, **AUXILIARY_STYLE)                 # the line of A and B (labelled in the legend)
        ax.label_outer()
    curves = trace(yl, beta=0.2, c_y=4, **box)
    speeds = crossings(curves, "e", 0.0)
    ax4 = axs.flat[2]
    for name, V in zip("AB", speeds):
        ax4.plot([V], [0], "ko", ms=4)
        # below the points, in the stable window: the boundary above A and B stays visible
        ax4.annotate(f"{name}: $\\underline{{V}}$ = {V:.2f}", (V, 0), xytext=(-4 if name == "A" else 4, -12),
                     textcoords="offset points", fontsize=7, ha="right" if name == "A" else "left")
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    fig.legend([Patch(color=OSCILLATORY_COLOR, alpha=0.35), Patch(color=OSCILLATORY_COLOR, alpha=0.6),
                Patch(color=DIVERGENT_COLOR, alpha=0.35), Line2D([], [], color="0.3", **DIVERGENT_STYLE),
                Line2D([], [], color="0.3", ls=":", lw=0.7), Line2D([], [], **AUXILIARY_STYLE)],
               ["unstable: one oscillatory mode", "unstable: two oscillatory modes", "divergent",
                "divergent boundary", "separates unstable regions only", r"$\underline{e}$ = 0 (points A, B)"],
               loc="lower center", ncol=6, fontsize=7, frameon=False)
    fig.suptitle(r"Fig. 6.8: no damping, $\beta_{gyr} = 0.2$, one panel per $\underline{c}_y$; "
                 r"A, B at $\underline{e} = 0$, $\underline{c}_y = 4$ (stable speed window between them)")
    fig.tight_layout(rect=(0, 0.05, 1, 0.96))
    checks = [quote("point A (mode 1 stabilises)", "V = 9.05", f"{speeds[0]:.3f}", within(speeds[0], 9.05, rel=0.005)),
              quote("point B (mode 2 destabilises)", "V = 11.2", f"{speeds[1]:.3f}", within(speeds[1], 11.2, rel=0.005))]
    roots = yl.eigenvalues(e=0, V=6, beta=0.2, c_y=4)
    w = np.sort(np.abs(roots[np.abs(roots.imag) > 0].imag))[::2]
    checks.append(quote("V = 6: frequencies of modes 1 and 2 (Figs 6.22, 6.23)", "omega = 0.66 and 2.99",
                        f"{w[0]:.4f}, {w[1]:.4f}", within(w[0], 0.66, abs_=0.005) and within(w[1], 2.99, abs_=0.005)))
    return FigureResult(
        "6.8", "No damping, gyroscopic coupling: points A and B",
        "Influence of lateral (camber) suspension compliance with gyroscopic coupling. Steer stiffness is equal to "
        "zero. Steer and tread damping equal to zero. Eigenvalues and eigenvectors of points A and B are analysed "
        "in Figs. 6.22, 6.23.",
        fig, "(6.43) with beta_gyr = 0.2, c_psi = 0, f = 0, k = kappa* = 0, c_y = 1, 2, 4, 8.",
        "c_y of points A, B is not printed: c_y = 4 is the level whose boundary passes V = 9.05 at e = 0; "
        "B and the two frequencies are then independent checks.", checks)


# ----------------------------------------------------------------------------- 6.9 - 6.16
# Figs 6.9-6.10: the undamped fifth-order system without gyroscopic coupling, m = 0.5, a = 1, sigma = 3, t = 0.5
_M, _SA, _T = 0.5, 4.0, 0.5          # m, sigma + a, t
_CY_M = 2.0                          # c_y/m of Fig. 6.10's example (c_y = 1)
CASES = {"A": -10.0, "B": -3.0, "C": -1.0, "D": 0.2, "E": 2.0}
"""Cases A-E of Figs 6.9-6.10 as effective yaw stiffness c*_psi (negative: c*_y/m = -c*_psi, (6.54)); chosen to
show what the text says of each (A: stable for large e at large c*_y; B: unstable for all e; C: H4 > 0 with
H2 < 0, stable for e < -t; D: the small stable triangle at small negative e; E: stable for large e)."""


def _h2_parabola(e):
    """(6.47): H2/(m^2 V) = (e + t)(e - a - sigma) + 1/m."""
    return (e + _T) * (e - _SA) + 1 / _M


def _effective_to_model(cstar):
    """(c_y, c_psi) of the model for an effective yaw stiffness c*_psi, Fig. 6.10's example c_y/m = 2:
    right of the shifted axis c_psi = c*_psi + c_y/m with c_y = 1; left of it c_psi = 0, c_y = -m c*_psi."""
    if cstar >= -_CY_M:
        return 1.0, cstar + _CY_M
    return -_M * cstar, 0.0


def _printed_conditions(cstar, e):
    """(6.46)-(6.48) with c*_psi = c_psi - c_y/m."""
    _, cpsi = _effective_to_model(cstar)
    P = _h2_parabola(e)
    return (cpsi + e + _T > 0) & (P > 0) & ((e + _T) * cstar * (P - cstar * (_SA - e)) > 0)


def _ranges(e, mask):
    d = np.diff(np.concatenate([[0], mask.astype(int), [0]]))
    return list(zip(e[np.nonzero(d == 1)[0]], e[np.nonzero(d == -1)[0] - 1]))


def _fmt_ranges(r):
    return ", ".join(f"[{a:.2f}, {b:.2f}]" for a, b in r) or "none"


def _case_checks(yl, e):
    """The text's statements on cases A-E, with the model's verdict along e at each case's stiffnesses."""
    checks = []
    stable = {}
    for name, cstar in CASES.items():
        cy, cpsi = _effective_to_model(cstar)
        st = yl.is_stable(e=e, V=3.0, c_y=cy, c_psi=cpsi)
        pr = _printed_conditions(cstar, e)
        stable[name] = st
        agree = float(np.mean(st == pr))
        checks.append(quote(f"case {name} (c*_psi = {cstar:g}): model vs (6.46)-(6.48) along e",
                            "the printed conditions", f"{agree:.2%} of {e.size} points agree; stable e: "
                            + _fmt_ranges(_ranges(e, st)), agree > 0.998,
                            "disagreements only at the grid point next to a boundary"))
    r = {n: _ranges(e, s) for n, s in stable.items()}
    checks.append(quote("case A (large effective lateral stiffness)", "stability in a large range of e (cf. (6.50))",
                        _fmt_ranges(r["A"]), any(b - a > 1.0 and a > _SA for a, b in r["A"])))
    checks.append(quote("case B", "instability for all values of e", _fmt_ranges(r["B"]), not r["B"]))
    P = _h2_parabola(e)
    cstar = CASES["C"]
    h4 = (e + _T) * cstar * (P - cstar * (_SA - e)) > 0
    both = _ranges(e, h4 & (P < 0))
    checks.append(quote("case C", "a range of e with H4 > 0 but H2 < 0 (unstable); stable at larger negative e "
                        "(e + t < 0, a5 > 0)", f"H4 > 0, H2 < 0 for e in {_fmt_ranges(both)}; stable e: "
                        + _fmt_ranges(r["C"]), bool(both) and all(b < -_T + 1e-9 for _, b in r["C"]) and bool(r["C"])))
    tri = [(a, b) for a, b in r["D"] if -_T <= a and b < 0]
    checks.append(quote("case D", "small negative e: inside the small stable triangle (c*_psi > 0, e + t > 0, "
                        "H2/(m^2 V) > c*_psi (sigma + a - e))", _fmt_ranges(r["D"]), bool(tri)))
    checks.append(quote("cases D and E", "stability for large values of e",
                        f"D: {_fmt_ranges(r['D'])}; E: {_fmt_ranges(r['E'])}",
                        all(any(a > 3.0 and b >= e[-1] - 1e-9 for a, b in r[n]) for n in "DE")))
    return checks


@figure("6.9")
def fig_6_9():
    plt = pyplot()
    yl = model("yaw_lateral")
    e = np.linspace(-3, 7, 1001)
    V = 3.0
    H = yl.hurwitz(e=e, V=V)
    parabola = H[:, 1] / (_M ** 2 * V)  # (6.47): H2 / (m^2 V), from the derived model
    fig, ax = plt.subplots(figsize=(6.8, 5.5))
    ax.plot(e, parabola, "k", lw=1.6, label=r"$\underline{H}_2/(\underline{m}^2\underline{V})$ (6.47), from the model")
    checks = [quote("parabola (6.47) vs the model's H2/(m^2 V)", "(e + t)(e - a - sigma) + 1/m",
                    f"max difference {np.max(np.abs(parabola - _h2_parabola(e))):.1e}",
                    bool(np.max(np.abs(parabola - _h2_parabola(e))) < 1e-9))]
    colors = level_colors(len(CASES))
    for (name, cstar), col in zip(CASES.items(), colors):
        line = cstar * (_SA - e)   # H4 = 0 where H2/(m^2 V) = c*_psi (sigma + a - e), (6.48)
        slope = (rf"$\underline{{c}}^*_\psi$ = {cstar:g}" if cstar > 0 else
                 rf"$\underline{{c}}^*_y/\underline{{m}}$ = {-cstar:g}")
        st = _printed_conditions(cstar, e)
        ax.plot(e, line, color=col, lw=0.8, label=f"{name}: line from $(\\underline{{\\sigma}}+\\underline{{a}}, 0)$, "
                f"slope {slope}; thick: stable $\\underline{{e}}$")
        ax.plot(e, np.where(st, line, np.nan), color=col, lw=3.0, alpha=0.8, solid_capstyle="butt")
        # intersections are the zeros of H4 computed by the model with c_psi - c_y/m = c*
        cy, cpsi = _effective_to_model(cstar)
        roots = np.roots([1, -(_SA - _T) + cstar, -_SA * _T + 1 / _M - _SA * cstar])
        roots = np.sort(roots[np.isreal(roots)].real)
        H4 = yl.hurwitz(e=roots, V=V, c_y=cy, c_psi=cpsi)[:, 3] if len(roots) else np.array([])
        scale = np.abs(yl.coefficients(e=roots, V=V, c_y=cy, c_psi=cpsi)).max(axis=-1) ** 4 if len(roots) else 1
        for r in roots:
            ax.plot([r], [cstar * (_SA - r)], "o", color=col, ms=4)
        checks.append(quote(f"case {name}: parabola x line, c* = {cstar:g}: H4 of the model there", "0 (6.48)",
                            f"max |H4|/scale = {np.max(np.abs(H4) / scale) if len(roots) else 0:.1e}",
                            bool(np.all(np.abs(H4) / scale < 1e-12))))
        # the case letter at the line's end inside the box
        xe = -2.6 if cstar > 0 else min(6.6, _SA + 22 / abs(cstar))
        ax.annotate(name, (xe, cstar * (_SA - xe)), xytext=(0, 5), textcoords="offset points", fontsize=10,
                    color=col, fontweight="bold", ha="center")
    checks += _case_checks(yl, e)
    ax.axhline(0, **AUXILIARY_STYLE)
    for v, lab in ((-_T, r"$-\underline{t}$"), (_SA, r"$\underline{\sigma}+\underline{a}$")):
        ax.axvline(v, **AUXILIARY_STYLE)
        ax.annotate(lab, (v, -7.6), xytext=(2, 0), textcoords="offset points", fontsize=8)
    ax.set_xlim(-3, 7)
    ax.set_ylim(-8, 25)
    ax.set_xlabel(r"$\underline{e}$ [-]")
    ax.set_ylabel(r"$\underline{H}_2/(\underline{m}^2\underline{V})$ and $\underline{c}^*_\psi(\underline{\sigma}+"
                  r"\underline{a}-\underline{e})$ [-]")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    ax.set_title(r"Fig. 6.9: construction of the $\underline{H}_4 = 0$ points, (6.46)-(6.48); "
                 r"$\underline{m}$ = 0.5, cases A-E", fontsize=9)
    return FigureResult(
        "6.9", "Hurwitz parabola construction",
        "Establishing the ranges of stability using the conditions (6.46-48) which hold for the fifth-order system "
        "without damping and gyroscopic coupling. The cases A-E correspond to those indicated in the stability "
        "diagram of Fig.6.10.",
        fig, "(6.43), no damping, beta_gyr = 0, m = 0.5; the parabola is H2/(m^2 V) evaluated from the derived model "
        "at V = 3 (V drops out); lines from (sigma + a, 0) with slope c*_psi (c*_psi > 0, cases D, E) and "
        "c*_y/m (cases A-C); thick: the e-ranges where (6.46)-(6.48) all hold (Fig. 6.10's c_y/m = 2 for a5).",
        "Case stiffnesses chosen to show what the text says of each: c*_psi = " +
        ", ".join(f"{n}: {c:g}" for n, c in CASES.items()) + " (negative: c*_y/m = -c*_psi).", checks)


@figure("6.10")
def fig_6_10():
    plt = pyplot()
    yl = model("yaw_lateral")
    fig, ax = plt.subplots(figsize=(8.5, 5.5))
    cs = np.linspace(-12, 6, 361)
    e = np.linspace(-3, 7, 401)
    C, E = np.meshgrid(cs, e)
    CY = np.where(C >= -_CY_M, 1.0, -_M * C)
    CP = np.where(C >= -_CY_M, C + _CY_M, 0.0)
    st = yl.is_stable(e=E, V=3.0, c_y=CY, c_psi=CP)
    div = yl.unstable_modes(e=E, V=3.0, c_y=CY, c_psi=CP)[1] > 0
    ax.contourf(C, E, (~st & ~div).astype(float), levels=[0.5, 1.5], colors=[OSCILLATORY_COLOR], alpha=0.35)
    ax.contourf(C, E, div.astype(float), levels=[0.5, 1.5], colors=[DIVERGENT_COLOR], alpha=0.35)
    # the boundaries of (6.46)-(6.48)
    P = _h2_parabola(e)
    r2 = np.sort(np.roots([1, -(_SA - _T), -_SA * _T + 1 / _M]).real)
    c_h2, c_et, c_cs, c_48 = CONDITION_COLORS      # the printed conditions, in the language's order
    for r in r2:
        ax.axhline(r, color=c_h2, lw=1.0)
    ax.plot([], [], color=c_h2, lw=1.0, label=r"$\underline{H}_2 = 0$ (6.47)")
    ax.axhline(-_T, color=c_et, lw=1.0, label=r"$\underline{e} + \underline{t} = 0$ (factor of $\underline{H}_4$)")
    ax.axvline(0.0, color=c_cs, lw=1.0, label=r"$\underline{c}^*_\psi = 0$ (factor of $\underline{H}_4$)")
    with np.errstate(divide="ignore", invalid="ignore"):
        cline = np.where(np.abs(_SA - e) > 1e-9, P / (_SA - e), np.nan)
    cline = np.where(np.abs(cline) < 40, cline, np.nan)
    ax.plot(cline, e, color=c_48, lw=1.0, label=r"$\underline{H}_2/(\underline{m}^2\underline{V}) = \underline{c}^*_\psi"
            r"(\underline{\sigma}+\underline{a}-\underline{e})$ (6.48)")
    ca = cs[cs >= -_CY_M]
    ax.plot(ca, -_T - (ca + _CY_M), color="k", **DIVERGENT_STYLE,
            label=r"$\underline{a}_5 = 0$ (6.46): $\underline{e} = -(\underline{c}_\psi + \underline{t})$")
    ax.plot([cs[0], -_CY_M], [-_T, -_T], color="k", **DIVERGENT_STYLE)
    ax.axvline(-_CY_M, **AUXILIARY_STYLE)
    # the note stands left of case B's line (between A and B no line runs), so it hides none
    ax.annotate(r"shifted axis $\underline{c}_\psi = 0$ at $-\underline{c}_y/\underline{m} = -2$;" "\n"
                r"left of it: $\underline{c}^*_y = \underline{c}_y$", (CASES["B"], 2.2), xytext=(-6, 0),
                textcoords="offset points", ha="right", fontsize=7)
    for name, cstar in CASES.items():
        ax.axvline(cstar, **AUXILIARY_STYLE)
        ax.annotate(name, (cstar, 6.4), xytext=(3, 0), textcoords="offset points", fontsize=10, fontweight="bold")
    top = ax.secondary_xaxis("top", functions=(lambda c: c + _CY_M, lambda c: c - _CY_M))
    top.set_xticks([0, 2, 4, 6, 8])   # c_psi >= 0 only: left of the shifted axis c_psi = 0
    top.set_xlabel(r"$\underline{c}_\psi = \underline{c}^*_\psi + \underline{c}_y/\underline{m}$ [-] "
                   r"(right of the shifted axis)")
    ax.set_xlim(cs[0], cs[-1])
    ax.set_ylim(e[0], e[-1])
    ax.set_xlabel(r"$\leftarrow$ $\underline{c}^*_y/\underline{m} = -\underline{c}^*_\psi$ [-]      |      "
                  r"$\underline{c}^*_\psi = \underline{c}_\psi - \underline{c}_y/\underline{m}$ [-] (6.54) $\rightarrow$")
    ax.set_ylabel(r"$\underline{e}$ [-]")
    from matplotlib.patches import Patch
    h, lab = ax.get_legend_handles_labels()
    h += [Patch(color=OSCILLATORY_COLOR, alpha=0.35), Patch(color=DIVERGENT_COLOR, alpha=0.35)]
    lab += ["unstable (oscillatory), model", "divergent, model"]
    ax.legend(h, lab, fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    ax.set_title(r"Fig. 6.10: effective stiffnesses, no damping, no gyro; $\underline{c}_y/\underline{m} = 2$, "
                 r"$\underline{m} = 0.5$", fontsize=9)
    cy = 1.0
    box = dict(x=("c_psi", 0.0, 6.0), y=("e", -3, 7))
    c1 = trace(yl, c_y=cy, V=3.0, **box)
    c2 = trace(yl, c_y=cy, V=12.0, **box)
    same = len(c1) == len(c2) and all(np.allclose(np.sort(a.crossings("c_psi", 1.0)), np.sort(b.crossings("c_psi", 1.0)))
                                      for a, b in zip(sorted(c1, key=len), sorted(c2, key=len)))
    checks = [quote("undamped, no gyro: boundaries independent of speed", "(6.46)-(6.48) contain no V",
                    f"V = 3 and V = 12: {len(c1)} and {len(c2)} curves, same crossings at c_psi = 1", same)]
    vertical = crossings(c1, "e", 2.0)
    checks.append(quote("H4 factor c* = c_psi - c_y/m: a boundary at c_psi = c_y/m", "c_psi = 2",
                        ", ".join(f"{v:.6f}" for v in vertical), bool(np.any(np.abs(vertical - 2.0) < 1e-9))))
    dv = [b for b in c1 if b.kind == "divergent"]
    ok = len(dv) == 1 and np.allclose(dv[0].y, -(dv[0].x + 0.5), atol=1e-9)
    checks.append(quote("divergent boundary (6.46)", "e = -(c_psi + t)", "traced line e + c_psi + 0.5 = 0", ok))
    printed = np.array([_printed_conditions(c, e) for c in cs]).T
    agree = float(np.mean(printed == st))
    checks.append(quote("Fig. 6.10 plane: model verdict vs (6.46)-(6.48)", "the printed conditions",
                        f"{agree:.2%} of {st.size} grid points agree", agree > 0.998,
                        "disagreements only at grid points next to a boundary"))
    tri = st & (C > 0) & (E > -_T) & (E < 0)
    checks.append(quote("the small stable triangle (case D)", "c*_psi > 0, -t < e < 0",
                        f"{int(tri.sum())} stable grid points, c*_psi up to {C[tri].max():.2f}" if tri.any() else "none",
                        bool(tri.any())))
    return FigureResult(
        "6.10", "Effective-stiffness stability diagram",
        "Basic stability diagram according to conditions (6.46-48) for the fifth-order system without damping and "
        "gyroscopic coupling. The cases A-E correspond to those indicated in the stability diagram of Fig.6.9. "
        "The diagram hold in general, the case with c_y/m = 2 is an example, note: m = 0.5.",
        fig, "(6.43), no damping, beta_gyr = 0, m = 0.5; abscissa c*_psi (6.54) to the right, c*_y/m = -c*_psi to the "
        "left; for a5 the example c_y/m = 2: right of the shifted axis c_y = 1, c_psi = c*_psi + 2, left of it "
        "c_psi = 0, c_y = m c*_y/m. Shading: the model's verdict (V = 3; "
        f"{COLOUR_NAMES[OSCILLATORY_COLOR]}: oscillatory, {COLOUR_NAMES[DIVERGENT_COLOR]}: divergent); lines: the "
        "printed conditions in the condition colours, in legend order: "
        + ", ".join(COLOUR_NAMES[c] for c in CONDITION_COLORS)
        + f"; {COLOUR_NAMES[BOUNDARY_COLOR]} bold dashes: a5 = 0 (6.46), the divergent boundary.",
        "Cases A-E at the c*_psi of Fig. 6.9 (chosen).", checks)


def _cpsi_figure(number, beta, damping, title, caption):
    plt = pyplot()
    yl = model("yaw_lateral")
    fig, ax = plt.subplots(figsize=(7, 5))
    box = dict(x=("c_psi", 0.0, 6.0), y=("e", -3, 7))
    speeds = [3.0] if (not damping and beta == 0) else [2.0, 5.0, 10.0]
    stability_chart(yl, ax=ax, c_y=1.0, beta=beta, V=speeds, frequency_labels=False, **damping, **box)
    # c*_psi = 0: a factor of the undamped H4 (Fig. 6.10); where it is a boundary, the traced curve lies on it
    ax.axvline(2.0, **AUXILIARY_STYLE, label=r"$\underline{c}_\psi = \underline{c}_y/\underline{m}$ = 2 "
               r"($\underline{c}^*_\psi = 0$)")
    chart_legend(ax)
    ax.set_title(title)
    d = ", ".join(f"{k} = {v:g}" for k, v in damping.items()) or "no damping"
    checks = []
    if damping:
        # the text: damping makes the high-stiffness part (c_psi > c_y/m) vanish at sufficient damping
        cpsi, e = np.meshgrid(np.linspace(2.5, 6, 60), np.linspace(-0.4, 3.9, 60))
        frac = {V: float(np.mean(~yl.is_stable(c_psi=cpsi, e=e, c_y=1.0, beta=beta, V=V, **damping))) for V in speeds}
        bare = {V: float(np.mean(~yl.is_stable(c_psi=cpsi, e=e, c_y=1.0, beta=beta, V=V))) for V in speeds}
        checks.append(quote("unstable share of c_psi in [2.5, 6], -t < e < sigma + a (60 x 60 grid)",
                            "shrinks with damping (the high-stiffness part vanishes at sufficient damping)",
                            ", ".join(f"V={V:g}: {bare[V]:.1%} undamped -> {frac[V]:.1%}" for V in speeds),
                            all(frac[V] < bare[V] for V in speeds), "area fractions against the same system undamped"))
    if number == "6.11":
        cs = np.linspace(0.0, 6.0, 121)
        e = np.linspace(-3, 7, 201)
        C, E = np.meshgrid(cs, e)
        st = yl.is_stable(c_psi=C, e=E, c_y=1.0, V=3.0)
        printed = np.array([_printed_conditions(c - _CY_M, e) for c in cs]).T
        agree = float(np.mean(st == printed))
        edge = np.zeros_like(printed)          # grid points next to a change of the printed verdict
        for ax_, sl in ((0, (slice(1, None), slice(None))), (1, (slice(None), slice(1, None)))):
            change = np.diff(printed.astype(int), axis=ax_) != 0    # (not ``d``: that names the damping)
            pad = [(0, 0), (0, 0)]
            pad[ax_] = (1, 0)
            edge |= np.pad(change, pad)
            pad[ax_] = (0, 1)
            edge |= np.pad(change, pad)
        from scipy.ndimage import binary_dilation
        edge = binary_dilation(edge, iterations=1)   # within two grid steps of a boundary
        away = int(np.sum((st != printed) & ~edge))
        checks.append(quote("the diagram of Fig. 6.10 repeated with c_psi along the abscissa (c_y = 1)",
                            "(6.46)-(6.48) with c*_psi = c_psi - c_y/m", f"{agree:.2%} of {st.size} grid points agree; "
                            f"{away} disagree away from a boundary", away == 0,
                            "disagreements only within two grid steps of a boundary of the printed conditions"))
    if number == "6.14":
        e = np.linspace(-3, 7, 1001)
        Vs = (1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 15.0, 20.0)
        width = [float(np.mean(~yl.is_stable(e=e, V=V, c_y=1.0, beta=beta, c_psi=1.0)) * 10) for V in Vs]
        i = int(np.argmin(width))
        checks.append(quote("c_psi = 1 < c_y/m: unstable e-range against speed", "an optimum speed where the unstable "
                            "e range becomes smallest", ", ".join(f"V={V:g}: {w:.2f}" for V, w in zip(Vs, width))
                            + f" (minimum at V = {Vs[i]:g})", 0 < i < len(Vs) - 1, "length of the unstable e set in [-3, 7]"))
        cp, E = np.meshgrid(np.linspace(2.5, 6, 50), np.linspace(0, 3.9, 50))
        pos = [float(np.mean(~yl.is_stable(e=E, V=V, c_y=1.0, beta=beta, c_psi=cp))) for V in speeds]
        cp, E = np.meshgrid(np.linspace(2.5, 6, 50), np.linspace(-3, -0.01, 50))
        neg = [float(np.mean(~yl.is_stable(e=E, V=V, c_y=1.0, beta=beta, c_psi=cp))) for V in speeds]
        checks.append(quote("c_psi in [2.5, 6]: unstable share against V = " + ", ".join(f"{V:g}" for V in speeds),
                            "increasing the speed promotes shimmy, except in the negative e range where the opposite "
                            "may occur", "e > 0: " + " -> ".join(f"{f:.1%}" for f in pos) + "; e < 0: "
                            + " -> ".join(f"{f:.1%}" for f in neg),
                            pos == sorted(pos) and neg[-1] < neg[0], "50 x 50 grids"))
    return FigureResult(number, title.split(":")[1].strip() if ":" in title else title, caption, fig,
                        f"(6.43), c_y = 1 (c_y/m = 2), f = 0, beta_gyr = {beta:g}, {d}; "
                        + (f"speeds V = {', '.join(f'{v:g}' for v in speeds)} (levels: colour and marker each)"
                           if len(speeds) > 1 else f"speed V = {speeds[0]:g} (one level: black boundaries)")
                        + f"; thin {COLOUR_NAMES[AUXILIARY_STYLE['color']]} long dashes: the line c_psi = c_y/m = 2 "
                        "(c*_psi = 0, a factor of the undamped H4, Fig. 6.10; where it is a stability boundary "
                        "the traced boundary lies on it).",
                        "c_y and the damping levels are not printed; chosen.", checks)


# Figs 6.11-6.16: the diagram of Fig. 6.10 with c_psi along the abscissa: (beta_gyr, damping, title, caption)
_CPSI_FIGURES = {
    "6.11": (0.0, {}, r"Fig. 6.11: $\underline{c}_\psi$ abscissa, no damping or gyro",
             "Stability diagram according to Fig. 6.10 with steer stiffness along abscissa, at a fixed value of "
             "the lateral stiffness, without damping or gyroscopic coupling."),
    "6.12": (0.0, dict(k=0.1, kappa=0.3), r"Fig. 6.12: some damping, levels of $\underline{V}$",
             "Same as Fig.6.11 but with some damping. Areas of instability at different levels of speed."),
    "6.13": (0.0, dict(k=0.3, kappa=1.0), r"Fig. 6.13: more damping, levels of $\underline{V}$",
             "Same as Fig.6.12 but with more damping."),
    "6.14": (0.2, {}, r"Fig. 6.14: gyroscopic coupling, no damping",
             "Diagram for the case of Fig.6.11 but with gyroscopic coupling. Areas of instability at "
             "different levels of speed."),
    "6.15": (0.2, dict(k=0.1, kappa=0.3), r"Fig. 6.15: gyroscopic coupling, some damping",
             "Same as Fig. 6.14 but with some damping."),
    "6.16": (0.2, dict(k=0.3, kappa=1.0), r"Fig. 6.16: gyroscopic coupling, more damping",
             "Same as Fig. 6.15 but with more damping."),
}


def _register_cpsi_figure(number):
    beta, damping, title, caption = _CPSI_FIGURES[number]

    def build():
        return _cpsi_figure(number, beta, damping, title, caption)

    build.__name__ = build.__qualname__ = "fig_" + number.replace(".", "_")
    return figure(number)(build)


fig_6_11, fig_6_12, fig_6_13, fig_6_14, fig_6_15, fig_6_16 = (_register_cpsi_figure(n) for n in _CPSI_FIGURES)


# ----------------------------------------------------------------------------- 6.17 - 6.19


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


def characteristic_points(yl, V=3.0):
    """The e-coordinates of the characteristic points of Fig. 6.17, (6.60)-(6.62), found on the model alone.

    From the generated coefficients a_i and Hurwitz minors of ``yl`` along f = e (no printed function used):
    e1 where the divergence line a5 = 0 meets H4 = 0 (a 2-D root), e2 where the two H4 = 0 branches cross
    (a saddle of H4 on its zero set: grad H4 = 0, Richardson-extrapolated central differences), e3 where an H4 = 0 branch crosses
    c_psi = 0 at a sign change of H4 (the other crossing near e = 4.05 is the c_psi2 branch; e3 is the one
    where H4 falls from positive to negative with growing e, i.e. where the stable c_psi interval above 0
    closes).  Starting points are fixed, not taken from the printed values.
    """
    from scipy.optimize import brentq, root
    P = dict(V=V, **F_E)

    def a5(e, c):
        return float(yl.coefficients(e=e, f=e, c_psi=c, **P)[-1])

    def H4(e, c):
        return float(yl.hurwitz(e=e, f=e, c_psi=c, **P)[3])

    z1 = root(lambda z: [a5(*z), H4(*z)], [-1.0, 0.0], method="hybr", options={"xtol": 1e-13}).x
    def gradient(z, h=2e-3):        # central differences, Richardson-extrapolated: O(h^4), rounding ~1e-10
        def central(i, step):
            dz = np.eye(2)[i] * step
            return (H4(*(z + dz)) - H4(*(z - dz))) / (2 * step)
        return [(4 * central(i, h / 2) - central(i, h)) / 3 for i in (0, 1)]

    z2 = root(gradient, [0.5, 2.0], method="hybr", options={"xtol": 1e-13}).x
    if max(abs(a5(*z1)), abs(H4(*z1))) > 1e-9 or abs(H4(*z2)) > 1e-8:
        raise RuntimeError(f"characteristic points not converged: {z1}, {z2}")
    grid = np.linspace(0.0, 8.0, 161)
    values = [H4(e, 0.0) for e in grid]
    falls = [(a, b) for a, b, u, w in zip(grid[:-1], grid[1:], values[:-1], values[1:]) if u > 0 >= w]
    e3 = brentq(lambda e: H4(e, 0.0), falls[0][0], falls[0][1] + 1e-9, xtol=1e-14)
    return float(z1[0]), float(z2[0]), float(e3)


@figure("6.17")
def fig_6_17():
    plt = pyplot()
    yl = model("yaw_lateral")
    fig, ax = plt.subplots(figsize=(7, 5))
    # f = e ties two model parameters together, which is not a plane of two independent parameters;
    # the chart is the model's stability verdict on a grid along e = f, compared with the printed functions.
    E, C = np.meshgrid(np.linspace(-1.5, 6, 300), np.linspace(-2, 8, 300))   # the check's grid
    st = yl.is_stable(e=E, f=E, c_psi=C, V=3.0, **F_E)
    Ef, Cf = np.meshgrid(np.linspace(-1.5, 6, 700), np.linspace(-2, 8, 700))  # the drawing's: no visible staircase
    real = yl.unstable_modes(e=Ef, f=Ef, c_psi=Cf, V=3.0, **F_E)[1]
    div = real > 0
    ax.contourf(Ef, Cf, (~yl.is_stable(e=Ef, f=Ef, c_psi=Cf, V=3.0, **F_E) & ~div).astype(float), levels=[0.5, 1.5],
                colors=[OSCILLATORY_COLOR], alpha=0.35)
    ax.contourf(Ef, Cf, div.astype(float), levels=[0.5, 1.5], colors=[DIVERGENT_COLOR], alpha=0.35)
    # above c_psi1 (a5 > 0) the red area continues where two real roots are > 0 (e.g. e = 1, c_psi = -1.3:
    # 0.669 and 0.127): an even number of positive real roots leaves a5's sign unchanged, so that part is not
    # bounded by a5 = 0 but by the two roots merging into a complex pair; hatched to tell it apart
    hatched = ax.contourf(Ef, Cf, (real >= 2).astype(float), levels=[0.5, 1.5], colors="none", hatches=["...."])
    hatched.set_hatchcolor(DIVERGENT_COLOR)
    hatched.set_linewidth(0)
    e = np.linspace(-1.5, 6, 400)
    c1, c2, c3 = _cpsi_functions(e, **F_E)
    # c_psi1 is a_5 = 0, the divergent boundary (black, bold dashes); c_psi2, c_psi3 are printed conditions
    for c, lab, style in ((c1, r"$\underline{c}_{\psi1}$ (6.55): $\underline{a}_5 = 0$", dict(color="k", **DIVERGENT_STYLE)),
                          (c2, r"$\underline{c}_{\psi2}$ (6.58)", dict(color=CONDITION_COLORS[0])),
                          (c3, r"$\underline{c}_{\psi3}$ (6.59)", dict(color=CONDITION_COLORS[1]))):
        ax.plot(e, c, label=lab, **{"linewidth": 1.0, **style})
    iz2 = 1 / 0.4
    e1, e2, e3 = -iz2 / 4, 0.5 / (1.0 * 4.5), iz2 / 0.5
    for name, x in ((r"$\underline{e}_1$", e1), (r"$\underline{e}_2$", e2), (r"$\underline{e}_3$", e3)):
        ax.axvline(x, **AUXILIARY_STYLE)
        ax.annotate(name, (x, -1.9), fontsize=7)
    A, B = points_a_b()
    for name, p in (("A", A), ("B", B)):
        ax.plot([p["e"]], [p["c_psi"]], "ko", ms=4)
        ax.annotate(name, (p["e"], p["c_psi"]), xytext=(3, 3), textcoords="offset points")
    ax.set_xlim(-1.5, 6)
    ax.set_ylim(-2, 8)
    ax.set_xlabel(r"$\underline{e} = \underline{f}$ [-]")
    ax.set_ylabel(r"$\underline{c}_\psi$ [-]")
    from matplotlib.patches import Patch
    h, lab = ax.get_legend_handles_labels()
    ax.legend(h + [Patch(color=OSCILLATORY_COLOR, alpha=0.35), Patch(color=DIVERGENT_COLOR, alpha=0.35),
                   Patch(facecolor="none", edgecolor=DIVERGENT_COLOR, hatch="....", lw=0)],
              lab + ["unstable (oscillatory), model", "divergent (a real root > 0), model",
                     "two real roots > 0 (a5 > 0: above c_psi1)"], fontsize=7, loc="upper left",
              bbox_to_anchor=(1.01, 1.0), frameon=False)
    ax.set_title(r"Fig. 6.17: $\underline{f} = \underline{e}$, no damping or gyro")
    # checks: the model's stability verdict equals the printed conditions (6.55)-(6.57) on the grid
    C1, C2, C3 = _cpsi_functions(E, **F_E)
    printed = (C > C1) & (C > np.minimum(C2, C3)) & (C < np.maximum(C2, C3))
    agree = float(np.mean(printed == st))
    checks = [quote("stable set of the model vs (6.55)-(6.57)", "identical", f"{agree:.2%} of {st.size} grid points agree",
                    agree == 1.0)]
    m1, m2, m3 = characteristic_points(yl)
    checks.append(quote("(6.60) e1 = -i_z^2/(sigma + a)", f"{e1:.4f}",
                        f"{m1:.10f} (model: a5 = 0 meets H4 = 0)", abs(m1 - e1) < 1e-8))
    checks.append(quote("(6.61) e2 = t/(c_y(sigma + a + t))", f"{e2:.4f}",
                        f"{m2:.10f} (model: the two H4 = 0 branches cross)", abs(m2 - e2) < 1e-8))
    checks.append(quote("(6.62) e3 = i_z^2/t", f"{e3:.4f}", f"{m3:.10f} (model: H4 = 0 branch through c_psi = 0)",
                        abs(m3 - e3) < 1e-8))
    checks.append(quote("instability between -t < e < sigma + a", "always an unstable c_psi range",
                        "yes" if all((~st[:, j]).any() for j in range(300) if -0.5 < E[0, j] < 4) else "no",
                        all((~st[:, j]).any() for j in range(300) if -0.5 < E[0, j] < 4)))
    return FigureResult(
        "6.17", "c.g. behind the steer axis, f = e",
        "Basic stability diagram for the case f = e (c.g. distance e behind steer axis). Steer and tread damping are "
        "equal to zero. Gyroscopic coupling is disregarded. The functions c_psi_i(e) are defined by Eqs. (6.55, "
        "6.58, 6.59). Eigenvalues and eigenvectors of points A and B are analysed in Figs. 6.18, 6.19. (From: "
        "Besselink 2000).",
        fig, "(6.43) with f = e, m = 0.4, c_y = 1, k = kappa* = beta_gyr = 0; V = 3 (the conditions are speed "
        f"independent). {COLOUR_NAMES[OSCILLATORY_COLOR]}: oscillatory instability by the model, "
        f"{COLOUR_NAMES[DIVERGENT_COLOR]}: divergent (dotted {COLOUR_NAMES[DIVERGENT_COLOR]}: two real roots > 0); "
        f"lines: the printed functions, c_psi1 (6.55) {COLOUR_NAMES[BOUNDARY_COLOR]} bold dashes (a5 = 0, the divergent "
        f"boundary), c_psi2 (6.58) {COLOUR_NAMES[CONDITION_COLORS[0]]}, c_psi3 (6.59) "
        f"{COLOUR_NAMES[CONDITION_COLORS[1]]}.",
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
    plt = pyplot()
    speeds = np.linspace(0.5, 10, 40)
    rows = _modes_along_speed(point, speeds)
    fig, axs = plt.subplots(2, 2, figsize=(9, 6), sharex=True)
    for mode, style in ((1, MODE_COLORS[0]), (2, MODE_COLORS[1])):
        r = rows[rows[:, 1] == mode]
        axs[0, 0].plot(r[:, 0], -r[:, 2] / np.hypot(r[:, 2], r[:, 3]), color=style, label=f"mode {mode}")
        axs[0, 1].plot(r[:, 0], r[:, 3], color=style)
        axs[1, 0].plot(r[:, 0], r[:, 4], color=style)
        # a real mode shape has phase 0 or 180 deg: unwrap so rounding does not flip it to -180
        axs[1, 1].plot(r[:, 0], np.degrees(np.unwrap(np.radians(r[:, 5]))), color=style)
    axs[0, 0].set_ylabel(r"damping ratio $\zeta$ [-]")
    axs[0, 1].set_ylabel(r"frequency $\underline{\omega}$ [-]")
    axs[1, 0].set_ylabel(r"$|\bar{y}/(a\psi)|$ [-]")
    axs[1, 1].set_ylabel(r"phase of $\bar{y}$ w.r.t. $\psi$ [deg]")
    for ax in axs[1]:
        ax.set_xlabel(r"$\underline{V}$ [-]")
    axs[0, 0].legend(fontsize=7)
    fig.suptitle(f"Fig. {number}: modes along speed, point {name} of Fig. 6.17 "
                 rf"($\underline{{e}} = \underline{{f}}$ = {point['e']:g}, $\underline{{c}}_\psi$ = {point['c_psi']:.3f})")
    fig.tight_layout()
    return fig, rows


def _mode_checks(rows, boundary_mode):
    r = rows[rows[:, 1] == boundary_mode]
    other = rows[rows[:, 1] != boundary_mode]
    return [quote(f"mode {boundary_mode} stays on the boundary as V changes", "damping remains zero",
                  f"max |Re| = {np.max(np.abs(r[:, 2])):.1e}", bool(np.max(np.abs(r[:, 2])) < 1e-6)),
            quote("the other mode", "positive damping, changing with speed",
                  f"Re in [{other[:, 2].min():.3f}, {other[:, 2].max():.3f}]", bool(np.all(other[:, 2] < 0)))]


@figure("6.18")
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
    res.checks.append(quote("A's mode 1 vs B's mode 2", "lower frequency, larger |y/psi|",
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


@figure("6.19")
def fig_6_19():
    _, B = points_a_b()
    fig, rows = _modes_figure_cached()
    return FigureResult("6.19", "Modes along speed, case B", "Natural frequencies, damping and mode shapes for Case B of "
                        "Fig.6.17.", fig, f"Fig. 6.17's system at point B (e = f = 1, c_psi = {B['c_psi']:.4f}), "
                        "V = 0.5 ... 10.", "As Fig. 6.17.", _mode_checks(rows, 2))


# ----------------------------------------------------------------------------- 6.6m - 6.8m: memory tyres
MEMORY_GRID = dict(n=90)
"""Points per axis of the memory-tyre comparison grids over :data:`~book.settings.YL_BOX` (root counts)."""
UNSAFE_TOLERANCE = 0.005
"""Box fraction (half a grid row) below which the tangent's chart counts as 'on the safe side': less than
that is a boundary shift within one grid cell."""
_MEMORY_CASES = {
    "6.6m": ("6.6", dict(beta=0.0, **TABLE_DAMPING), r"$\beta_{gyr} = 0$, damped $\underline{k} = 0.25$, "
             r"$\underline{\kappa}^* = 1$", "(6.43) as Fig. 6.6 (main panel): beta_gyr = 0, k = 0.25, kappa* = 1"),
    "6.7m": ("6.7", dict(beta=0.2, **TABLE_DAMPING), r"$\beta_{gyr} = 0.2$, damped $\underline{k} = 0.25$, "
             r"$\underline{\kappa}^* = 1$", "(6.43) as Fig. 6.7: beta_gyr = 0.2, k = 0.25, kappa* = 1"),
    "6.8m": ("6.8", dict(beta=0.2), r"$\beta_{gyr} = 0.2$, no damping",
             "(6.43) as Fig. 6.8: beta_gyr = 0.2, k = kappa* = 0"),
}


def _memory_masks(fixed, c_y):
    """Unstable masks of the straight tangent, Von Schlippe and exact string on the comparison grid."""
    n = MEMORY_GRID["n"]
    (_, v0, v1), (_, e0, e1) = YL_BOX["x"], YL_BOX["y"]
    V, E = np.meshgrid(np.linspace(v0, v1, n), np.linspace(e0, e1, n))
    masks = {}
    for name, m in (("tangent", model("yaw_lateral")), ("Von Schlippe", model("yaw_lateral", tyre="von_schlippe")),
                    ("exact string", model("yaw_lateral", tyre="exact_string"))):
        masks[name] = m.unstable_count(V=V, e=E, c_y=c_y, **fixed) > 0
    return V, E, masks


MEMORY_ROOT_SAMPLES = 12
"""Memory-only cells per panel whose Von Schlippe rightmost root is computed (evenly spaced; a bound on the
work: Newton from many starts, ~0.06 s each)."""


def _memory_only_roots(V, E, only, p):
    """What the memory-only cells are: the Von Schlippe rightmost root (growth rate per unit path, path
    wavelength) at up to :data:`MEMORY_ROOT_SAMPLES` of them; '' without such cells."""
    idx = np.flatnonzero(only)
    if not idx.size:
        return ""
    vs = model("yaw_lateral", tyre="von_schlippe")
    pick = idx[np.linspace(0, idx.size - 1, min(MEMORY_ROOT_SAMPLES, idx.size)).round().astype(int)]
    roots = np.array([vs.rightmost_roots(V=float(V.flat[i]), e=float(E.flat[i]), **p)[0] for i in pick])
    lam = 2 * math.pi / np.abs(roots.imag)
    return (f"; at {len(pick)} of the {idx.size} memory-only cells Von Schlippe's rightmost root has Re = "
            f"{roots.real.min():.1e} ... {roots.real.max():.1e} (per unit path a), path wavelength "
            f"{lam.min():.2f} ... {lam.max():.2f} a")


def _draw_memory_areas(ax, V, E, masks, p):
    """The comparison map of one panel as opaque areas, later ones over earlier: unstable with the tangent
    (light grey), with Von Schlippe (dark green), with both (grey), a real root (red tint, every model); the
    exact string's boundary long-dashed; returns the tangent's real-root cells.  Each area's edge is placed where
    its model's root count changes along
    the grid edge (:func:`~shimmy_sym.plotting.edges.refine_edges`), not on the grid's staircase."""
    models = {"tangent": model("yaw_lateral"), "Von Schlippe": model("yaw_lateral", tyre="von_schlippe"),
              "exact string": model("yaw_lateral", tyre="exact_string")}

    def unstable(name):
        return lambda x, y: models[name].unstable_count(V=x, e=y, **p) > 0

    (_, v0, v1), (_, e0, e1) = YL_BOX["x"], YL_BOX["y"]
    for m in models.values():
        record_chart(ax, m, ("V", v0, v1), ("e", e0, e1), **p)
    st, vs = unstable("tangent"), unstable("Von Schlippe")
    fill_area(ax, V, E, masks["tangent"], TANGENT_ONLY_COLOR, 1.0, st)
    fill_area(ax, V, E, masks["Von Schlippe"], MEMORY_ONLY_COLOR, 1.0, vs)
    fill_area(ax, V, E, masks["tangent"] & masks["Von Schlippe"], BOTH_UNSTABLE_COLOR, 1.0,
              lambda x, y: st(x, y) & vs(x, y))
    # a real root: divergent, the same for every tyre model (checked in _memory_figure)
    divergent = models["tangent"].unstable_modes(V=V, e=E, **p)[1] > 0
    if divergent.any():
        fill_area(ax, V, E, divergent, DIVERGENT_TINT, 1.0,
                  lambda x, y: models["tangent"].unstable_modes(V=x, e=y, **p)[1] > 0)
    exact = masks["exact string"]
    if exact.any() and not exact.all():
        line = ax.contour(V, E, exact.astype(float), levels=[0.5], colors="k", linewidths=0.7,
                          linestyles=[TYRE_LINESTYLES["exact_string"]])
        refine_edges(line, V, E, exact, unstable("exact string"))
    return divergent


def _memory_figure(number):
    base, fixed, title, params = _MEMORY_CASES[number]
    plt = pyplot()
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    fig, axs = plt.subplots(2, 2, figsize=(10, 7.5), sharex=True, sharey=True)
    checks = []
    rows = []
    for ax, cy in zip(axs.flat, (1, 2, 4, 8)):
        V, E, mk = _memory_masks(fixed, cy)
        st, vs = mk["tangent"], mk["Von Schlippe"]
        div_st = _draw_memory_areas(ax, V, E, mk, dict(c_y=cy, **fixed))   # the tangent's real-root cells
        ax.set_title(rf"$\underline{{c}}_y$ = {cy} [-]", fontsize=9)
        ax.label_outer()
        frac = {n: float(np.mean(m)) for n, m in mk.items()}
        unsafe = {n: float(np.mean(mk[n] & ~st)) for n in ("Von Schlippe", "exact string")}
        conservative = float(np.mean(st & ~vs))
        rows.append((cy, frac, unsafe, conservative))
        ok = max(unsafe.values()) < UNSAFE_TOLERANCE
        checks.append(quote(
            f"memory tyres, c_y = {cy}: straight tangent on the safe side",
            "Sec. 6.2 (trailing wheel): the straight-tangent approximation is on the safe side",
            f"unstable box fractions tangent {frac['tangent']:.3f}, Von Schlippe {frac['Von Schlippe']:.3f}, exact "
            f"string {frac['exact string']:.3f}; unstable only with the memory tyre: VS {unsafe['Von Schlippe']:.4f}, "
            f"exact {unsafe['exact string']:.4f}; only with the tangent: {conservative:.4f}"
            + _memory_only_roots(V, E, vs & ~st, dict(c_y=cy, **fixed)), ok,
            f"safe: memory-only area < {UNSAFE_TOLERANCE} of the box ({MEMORY_GRID['n']}^2 grid)"
            + ("" if ok else "; finding: the fifth-order system is NOT on the safe side here"),
            known_disagreement=not ok))
        # divergence is a steady-state property: all three models share a_5 (derivations/check_delay.py)
        div_vs = model("yaw_lateral", tyre="von_schlippe").unstable_modes(V=V, e=E, c_y=cy, **fixed)[1] > 0
        checks.append(quote(f"memory tyres, c_y = {cy}: divergent area", "the same for every tyre model (F(0) = a_5)",
                            f"cells differing: {int(np.sum(div_st != div_vs))}", bool(np.all(div_st == div_vs))))
    fig.legend([Patch(color=BOTH_UNSTABLE_COLOR), Patch(facecolor=TANGENT_ONLY_COLOR, edgecolor="0.6", lw=0.5),
                Patch(color=MEMORY_ONLY_COLOR), Patch(color=DIVERGENT_TINT),
                Line2D([], [], color="k", ls=TYRE_LINESTYLES["exact_string"], lw=0.7)],
               ["unstable with both", "unstable with the straight tangent only (conservative)",
                "unstable with Von Schlippe only (tangent unsafe)", "unstable: a real root (divergent), every model",
                "exact string: stability boundary"],
               loc="lower center", ncol=2, fontsize=7, frameon=False)
    for ax in axs[-1]:
        ax.set_xlabel(r"$\underline{V}$ [-]", fontsize=9)
    for ax in axs[:, 0]:
        ax.set_ylabel(r"$\underline{e}$ [-]", fontsize=9)
    fig.suptitle(f"Fig. {base} with the tyre memory: {title}; straight tangent vs Von Schlippe (exact string "
                 f"{LINESTYLE_NAMES[TYRE_LINESTYLES['exact_string']]})",
                 fontsize=10)
    fig.tight_layout(rect=(0, 0.07, 1, 0.95))
    if number == "6.7m":
        checks += _table_6_1_memory()
    worst = max(rows, key=lambda r: max(r[2].values()))
    summary = (f"Largest memory-only unstable area at c_y = {worst[0]}: {max(worst[2].values()):.4f} of the box. ")
    notes = ""
    if number == "6.8m":
        pt = dict(V=1.5, e=5.0, c_y=8, **fixed)
        tangent = np.roots(model("yaw_lateral").coefficients(**pt)) / pt["V"]      # s_ = V p (6.40)
        tangent = tangent[np.argsort(-tangent.real)]
        memory = model("yaw_lateral", tyre="von_schlippe").rightmost_roots(**pt)
        same = tangent[np.argmin(np.abs(tangent - memory[0]))]               # the tangent's root of that mode
        notes = ("**Finding (Fig. 6.8m, c_y = 8).** Without damping the memory tyres destabilise a low-speed region "
                 "the straight tangent calls stable (V < 3, e > 4.2). At V = 1.5, e = 5 the mode at path frequency "
                 f"{memory[0].imag:.2f} has the root {memory[0]:.4f} with Von Schlippe (Newton, checked against the "
                 f"argument-principle count) and {same:.4f} with the tangent (whose rightmost root is "
                 f"{tangent[0]:.4f}): a path wavelength 2 pi / {memory[0].imag:.2f} = "
                 f"{2 * math.pi / memory[0].imag:.1f} a, where the tangent "
                 "approximation is poor (Sec. 6.2: appreciable deviations at low speed). With the damping of "
                 "Figs 6.6-6.7 the tangent's chart contains the memory tyres' unstable areas to the grid's resolution.")
    return FigureResult(
        number, f"Fig. {base} recomputed with the Von Schlippe and exact-string tyres",
        f"Not in the book: Fig. {base}'s chart for the fifth-order system (6.35)-(6.40) with the tyre memory of "
        "Sec. 6.2 (ss.model('yaw_lateral', tyre='von_schlippe' / 'exact_string')), compared cell by cell with the "
        "straight-tangent chart.",
        fig, params + f"; c_y = 1, 2, 4, 8; a = 1, sigma = 3, t = 0.5, m = 0.5 (normalised forces); root counts on a "
        f"{MEMORY_GRID['n']} x {MEMORY_GRID['n']} grid over V = 0.2-30, e = -1-6.",
        summary + "The safe-side criterion (memory-only area below half a grid row) is this reproduction's.",
        checks, notes=notes)


def _count_changes(m, V, **p):
    """Speeds where the unstable-root count of ``m`` changes along ``V`` (grid, then bisection to 1e-7)."""
    n = m.unstable_count(V=V, **p)
    out = []
    for i in np.nonzero(np.diff(n) != 0)[0]:
        lo, hi, n_lo = V[i], V[i + 1], n[i]
        for _ in range(30):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if m.unstable_count(V=mid, **p) == n_lo else (lo, mid)
        out.append(0.5 * (lo + hi))
    return np.array(out)


def _table_6_1_memory():
    """Table 6.1's boundary speeds at e = 0.5, c_y = 2, beta = 0.2 with the memory tyres."""
    p = dict(e=0.5, beta=0.2, c_y=2, **TABLE_DAMPING)
    V = np.linspace(0.2, 30.0, 1200)
    models = {"tangent": model("yaw_lateral"), "Von Schlippe": model("yaw_lateral", tyre="von_schlippe"),
              "exact string": model("yaw_lateral", tyre="exact_string")}
    speeds = {name: _count_changes(m, V, **p) for name, m in models.items()}
    unstable = {name: m.unstable_count(V=V, **p) > 0 for name, m in models.items()}
    st = speeds["tangent"]
    table = [row[0] for row in TABLE_6_1]
    ok = len(st) == 4 and all(within(v, t, rel=0.02) for v, t in zip(st, table))
    checks = [quote("Table 6.1 speeds by root counts (straight tangent)", ", ".join(f"{v}" for v in table),
                    ", ".join(f"{v:.3f}" for v in st), ok, "the speeds traced in Fig. 6.7 (2 %)")]
    for name in ("Von Schlippe", "exact string"):
        sp = speeds[name]
        safe = len(sp) == len(st) and not np.any(unstable[name] & ~unstable["tangent"])
        shift = ", ".join(f"{(x / y - 1) * 100:+.1f} %" for x, y in zip(sp, st)) if len(sp) == len(st) else "-"
        checks.append(quote(f"Table 6.1 speeds with the {name} tyre (e = 0.5, c_y = 2)",
                            "straight tangent: " + ", ".join(f"{v:.3f}" for v in st),
                            ", ".join(f"{v:.3f}" for v in sp) + f" (vs tangent {shift})", safe,
                            "safe side: every speed unstable with the memory tyre is unstable with the tangent"))
    return checks


def _register_memory_figure(number):
    @figure(number)
    def build():
        return _memory_figure(number)
    build.__name__ = build.__qualname__ = f"fig_{number.replace('.', '_')}"
    return build


fig_6_6m, fig_6_7m, fig_6_8m = (_register_memory_figure(n) for n in _MEMORY_CASES)
