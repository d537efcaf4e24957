"""The design conclusions quoted under Fig. 6.19 (Besselink 2000), explored with the 7th-order user model.

``python examples/landing_gear_study.py --out docs`` (part of ``make figures``) writes
``docs/landing_gear.md`` and the charts ``docs/figures/landing_gear_*.png``.  Every conclusion is turned into
a measurable statement about the model of ``examples/landing_gear.py`` (illustrative parameters, not
Besselink's), evaluated, and reported as reproduced or not: a conclusion that does not reproduce is reported
as such, not tuned away.

Measures: ``zeta_min(V)``, the smallest damping ratio -Re(lambda)/|lambda| over the modes at speed V (> 0:
stable); the highest caster-independent quantities are read from charts traced by ``ss.trace``.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import EngFormatter  # noqa: E402

import shimmy_sym as ss  # noqa: E402
import shimmy_sym.plotting.draw  # noqa: E402,F401
from shimmy_sym.plotting.style import AUXILIARY_STYLE  # noqa: E402
from landing_gear import landing_gear  # noqa: E402
from shimmy_sym.symbolic.define import build  # noqa: E402

V_HIGH = 80.0          # "high forward velocity" [m/s]
DPI = 200              # as the gallery (book/gallery.py)
SPEEDS = np.linspace(5, 100, 96)


def zeta_min(m, **p):
    roots = m.eigenvalues(**p)
    return np.min(-roots.real / np.maximum(np.abs(roots), 1e-300), axis=-1)


def stable_all_speeds(m, **p):
    return bool(np.all(m.is_stable(V=SPEEDS, **p)))


CPSI_GRID = np.geomspace(1e3, 3e6, 200)


def stable_cpsi(m, **p):
    """Intervals of yaw stiffness (grid 1e3 ... 3e6 N m/rad, log-spaced) with stability at every speed."""
    ok = np.array([stable_all_speeds(m, c_psi=c, **p) for c in CPSI_GRID])
    intervals, start = [], None
    for i, (c, good) in enumerate(zip(CPSI_GRID, ok)):
        if good and start is None:
            start = c
        if not good and start is not None:
            intervals.append((start, CPSI_GRID[i - 1]))      # the last stable stiffness before this one
            start = None
    if start is not None:
        intervals.append((start, CPSI_GRID[-1]))
    return intervals


def log_measure(intervals):
    return sum(np.log10(b / a) for a, b in intervals)


def fmt_intervals(intervals):
    if not intervals:
        return "none"
    return " and ".join(f"[{a:.3g}, {b:.3g}]" + (" (grid end)" if b >= CPSI_GRID[-1] else "") for a, b in intervals)


def verdict(ok):
    if isinstance(ok, str):          # "partly ..." / "not decided ...": the reason is the verdict
        return f"**{ok}**"
    return "**reproduced**" if ok else "**not reproduced**"


HIGH_SPEEDS = (60.0, 80.0, 100.0)   # "high speed": the verdict must hold over this range, not at one speed
MARGIN = 0.005                      # smallest difference in zeta_min read as an effect (the charts' resolution)


def speed_verdict(m, base, variant):
    """Does ``variant`` raise zeta_min over ``base`` at high speed?  Reproduced: by more than MARGIN at V_HIGH
    and at every speed of HIGH_SPEEDS; not reproduced: lower by more than MARGIN at V_HIGH; otherwise not
    decided (a difference below the margin, or one that reverses within HIGH_SPEEDS)."""
    diff = [zeta_min(m, V=V, **variant) - zeta_min(m, V=V, **base) for V in HIGH_SPEEDS]
    at = diff[HIGH_SPEEDS.index(V_HIGH)]
    spread = ", ".join(f"{V:g}: {d:+.4f}" for V, d in zip(HIGH_SPEEDS, diff))
    if at > MARGIN and all(d > 0 for d in diff):
        return True, spread
    if at < -MARGIN:
        return False, spread
    return (f"not decided: difference {at:+.4f} at {V_HIGH:g} m/s (margin {MARGIN}); "
            f"{'reverses' if min(diff) < 0 < max(diff) else 'small'} over {HIGH_SPEEDS[0]:g}-{HIGH_SPEEDS[-1]:g} m/s"), spread


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", type=Path, default=HERE.parent / "docs")
    args = parser.parse_args(argv)
    figdir = args.out / "figures"
    figdir.mkdir(parents=True, exist_ok=True)
    m = build(landing_gear())
    base = {n: s.default for n, s in m.parameter_specs.items() if s.default is not None}
    t_pneu = base["C_Malpha"] / base["C_Falpha"]
    rows = []
    charts = []

    def chart(name, title, **kw):
        fig, ax = plt.subplots(figsize=(6.5, 4.4), layout="constrained")
        ss.stability_chart(m, ax=ax, frequency_labels=False, resolution=120, **kw)
        bx, by = kw["x"][0], kw["y"][0]
        px, py = kw.get(bx, base.get(bx)), kw.get(by, base.get(by))
        if px is not None and py is not None:     # the baseline configuration in this plane
            ax.plot([px], [py], "k*", ms=9, ls="none", label="baseline")
            ss.plotting.draw.chart_legend(ax)
        for axis, (_, lo, hi) in ((ax.xaxis, kw["x"]), (ax.yaxis, kw["y"])):
            if max(abs(lo), abs(hi)) >= 1e4:   # engineering ticks (500k, 1M): no offset text over the title
                axis.set_major_formatter(EngFormatter(sep=""))
        ax.set_title(title, fontsize=9)
        fig.savefig(figdir / f"landing_gear_{name}.png", dpi=DPI, metadata={"Software": None})
        plt.close(fig)
        charts.append((name, title))
        return f"landing_gear_{name}.png"

    def damping_chart(name, title, variations):
        """zeta_min against speed per variation (the verdict table's measure), the baseline marked."""
        fig, ax = plt.subplots(figsize=(7.0, 5.0), layout="constrained")
        colors = ss.plotting.draw.level_colors(max(len(variations) - 1, 2))
        for i, (label, p) in enumerate(variations):
            z = np.array([zeta_min(m, V=V, **p) for V in SPEEDS])
            if i == 0:
                ax.plot(SPEEDS, z, color="k", lw=2.2, label=label + " (baseline)")
            else:   # colour and marker per variation (the levels' two channels, legible in greyscale)
                markers = ss.plotting.draw.LEVEL_MARKERS
                ax.plot(SPEEDS, z, color=colors[i - 1], lw=1.2, label=label, marker=markers[(i - 1) % len(markers)],
                        markevery=(i % 8, 8), markersize=4, markerfacecolor="white")
        ax.axhline(0.0, **AUXILIARY_STYLE, label=r"$\zeta_{min}$ = 0 (stability limit)")
        ax.axvline(V_HIGH, **AUXILIARY_STYLE)
        ax.annotate(f"'high speed' {V_HIGH:g} m/s", (V_HIGH, 1), xycoords=("data", "axes fraction"),
                    xytext=(-3, -12), textcoords="offset points", ha="right", fontsize=7)
        ax.set_xlabel(r"$V$ [m/s]")
        ax.set_ylabel(r"minimum damping ratio $\zeta_{min}$ [-] (< 0: unstable)")
        ax.set_title(title, fontsize=9)
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=3, frameon=False)  # below
        fig.savefig(figdir / f"landing_gear_{name}.png", dpi=DPI, metadata={"Software": None})
        plt.close(fig)
        charts.append((name, title))
        return f"landing_gear_{name}.png"

    # ---------------------------------------------------------------- large positive trail
    E_POS = 0.2
    c0 = chart("e_V", "baseline: caster e against speed (grey: unstable)", x=("V", 5, 100), y=("e", -0.3, 0.5))
    z_e = [zeta_min(m, V=V_HIGH, e=e) for e in (E_POS, 1.5 * E_POS)]
    z_cy = [zeta_min(m, V=V_HIGH, e=E_POS, c_y=base["c_y"] * f) for f in (1.0, 0.5)]
    ok, spread = speed_verdict(m, dict(e=E_POS), dict(e=1.5 * E_POS))
    rows.append(("More mechanical trail improves stability at high speed",
                 f"zeta_min(80 m/s): e = {E_POS} m: {z_e[0]:.4f}, e = {1.5 * E_POS:.2f} m: {z_e[1]:.4f} "
                 f"(difference at V = {spread})", ok, c0))
    c1 = chart("cy_V", f"e = {E_POS} m: lateral stiffness c_y against speed", x=("V", 5, 100), y=("c_y", 2e5, 5e6),
               e=E_POS)
    ok, spread = speed_verdict(m, dict(e=E_POS), dict(e=E_POS, c_y=base["c_y"] / 2))
    rows.append(("Less lateral stiffness improves stability at high speed",
                 f"zeta_min(80 m/s): c_y = {base['c_y']:.2g}: {z_cy[0]:.4f}, c_y / 2: {z_cy[1]:.4f} "
                 f"(difference at V = {spread})", ok, c1))
    damp = dict(k_y=base["k_y"], k_psi=base["k_psi"], k_phi=base["k_phi"])
    nodamp = dict(k_y=0.0, k_psi=0.0, k_phi=0.0)
    z_cp = [zeta_min(m, V=V_HIGH, e=E_POS, c_psi=base["c_psi"] * f, **damp) for f in (1.0, 4.0)]
    z_cp0 = [zeta_min(m, V=V_HIGH, e=E_POS, c_psi=base["c_psi"] * f, **nodamp) for f in (1.0, 4.0)]
    c2 = chart("cpsi_V", f"e = {E_POS} m: yaw stiffness against speed (structural damping present)",
               x=("V", 5, 100), y=("c_psi", 1e4, 1e6), e=E_POS)
    c2b = chart("cpsi_V_undamped", f"e = {E_POS} m: yaw stiffness against speed, no structural damping",
                x=("V", 5, 100), y=("c_psi", 1e4, 1e6), e=E_POS, **nodamp)
    rows.append(("More yaw stiffness improves stability provided some structural damping is present",
                 f"zeta_min(80 m/s), c_psi x1 -> x4: with damping {z_cp[0]:.4f} -> {z_cp[1]:.4f}; "
                 f"without {z_cp0[0]:.4f} -> {z_cp0[1]:.4f}",
                 speed_verdict(m, dict(e=E_POS, **damp), dict(e=E_POS, c_psi=4 * base["c_psi"], **damp))[0],
                 f"{c2}, {c2b}"))
    z_phi = [zeta_min(m, V=V_HIGH, e=E_POS, c_phi=base["c_phi"] * f) for f in (1.0, 0.7, 0.3)]
    c3 = chart("cphi_V", f"e = {E_POS} m: roll stiffness against speed", x=("V", 5, 100), y=("c_phi", 3e5, 6e6),
               e=E_POS)
    rows.append(("A limited reduction of the roll stiffness improves stability at high speed",
                 f"zeta_min(80 m/s): c_phi x1 {z_phi[0]:.4f}, x0.7 {z_phi[1]:.4f}, x0.3 {z_phi[2]:.4f}",
                 speed_verdict(m, dict(e=E_POS), dict(e=E_POS, c_phi=0.7 * base["c_phi"]))[0], c3))
    z_iz = [zeta_min(m, V=V_HIGH, e=E_POS, I_z=base["I_z"] * f) for f in (1.0, 0.5)]
    c4 = chart("Iz_V", f"e = {E_POS} m: yaw moment of inertia against speed", x=("V", 5, 100), y=("I_z", 10, 200),
               e=E_POS)
    ok, spread = speed_verdict(m, dict(e=E_POS), dict(e=E_POS, I_z=base["I_z"] / 2))
    rows.append(("Small yaw moment of inertia at large positive trail",
                 f"zeta_min(80 m/s): I_z = {base['I_z']:g}: {z_iz[0]:.4f}, I_z / 2: {z_iz[1]:.4f} "
                 f"(difference at V = {spread})", ok, c4))

    # ---------------------------------------------------------------- small negative trail
    E_NEG = -0.05
    s0 = stable_cpsi(m, e=E_NEG)
    s_b = stable_cpsi(m, e=E_NEG, b=1.3 * base["b"])
    s_c = stable_cpsi(m, e=E_NEG, c_y=2 * base["c_y"])
    s_t = stable_cpsi(m, e=-t_pneu)
    # V_NEG: a speed where the baseline (b = 0.6 m, c_y = 2e6 N/m) is unstable at negative trail, so that the
    # track-width and lateral-stiffness charts show the bound moving (at 60 m/s the baseline is stable throughout)
    V_NEG = 100.0
    c5 = chart("cpsi_b", f"e = {E_NEG} m, V = {V_NEG:g} m/s: yaw stiffness against track width",
               x=("b", 0.2, 1.5), y=("c_psi", 1e3, 1e6), e=E_NEG, V=V_NEG)
    c6 = chart("cpsi_V_neg", f"e = {E_NEG} m: yaw stiffness against speed", x=("V", 5, 100), y=("c_psi", 1e3, 1e6),
               e=E_NEG)
    bounded_above = bool(s0) and s0[-1][1] < CPSI_GRID[-1]
    rows.append(("Negative trail: an upper bound on the yaw stiffness",
                 f"stable at all speeds 5-100 m/s for c_psi in {fmt_intervals(s0)} N m/rad "
                 f"(baseline c_psi = {base['c_psi']:.3g}: {'stable' if stable_all_speeds(m, e=E_NEG) else 'unstable'})",
                 bounded_above, c6))
    rows.append(("A small increase of track width relaxes the bound considerably",
                 f"b x1.3: stable set {fmt_intervals(s0)} -> {fmt_intervals(s_b)} "
                 f"(log10 measure {log_measure(s0):.2f} -> {log_measure(s_b):.2f})",
                 log_measure(s_b) > log_measure(s0) + 0.1, c5))
    c6t = chart("cpsi_V_t", f"e = -t = {-t_pneu:.2f} m: yaw stiffness against speed", x=("V", 5, 100),
                y=("c_psi", 1e3, 1e6), e=-t_pneu)
    rows.append(("|e| = pneumatic trail: no lower limit of the yaw stiffness",
                 f"e = -t = {-t_pneu:.2f} m: stable c_psi {fmt_intervals(s_t)} (grid from 1e3)",
                 bool(s_t) and s_t[0][0] <= CPSI_GRID[0] * 1.0001, c6t))
    c7 = chart("cpsi_cy", f"e = {E_NEG} m, V = {V_NEG:g} m/s: yaw stiffness against lateral stiffness",
               x=("c_y", 2e5, 8e6), y=("c_psi", 1e3, 1e6), e=E_NEG, V=V_NEG)
    widens = log_measure(s_c) > log_measure(s0) + 0.1 and log_measure(s_b) > log_measure(s0) + 0.1
    lower = [zeta_min(m, V=V, e=E_NEG, c_y=2 * base["c_y"]) < zeta_min(m, V=V, e=E_NEG) for V in SPEEDS]
    cy_ok = widens and not all(lower)
    if widens and all(lower):      # the two measures disagree: say so (the zeta_neg chart shows the second)
        cy_ok = ("partly: the stable c_psi set widens, but zeta_min with c_y x 2 is below the baseline's at every "
                 "speed 5-100 m/s (landing_gear_zeta_neg.png)")
    rows.append(("More lateral stiffness acts like more track width (negative trail)",
                 f"c_y x2: stable set {fmt_intervals(s_c)} (log10 measure {log_measure(s0):.2f} -> "
                 f"{log_measure(s_c):.2f}; track width x1.3: {log_measure(s_b):.2f}); zeta_min below the "
                 f"baseline's at {sum(lower)} of {len(SPEEDS)} speeds",
                 cy_ok, f"{c7}, landing_gear_zeta_neg.png"))

    damping_chart("zeta_pos", f"large positive trail e = {E_POS} m: minimum damping ratio against speed",
                  [(f"$e$ = {E_POS} m", dict(e=E_POS)), (f"$e$ = {1.5 * E_POS:.2f} m", dict(e=1.5 * E_POS)),
                   (r"$c_y$ / 2", dict(e=E_POS, c_y=base["c_y"] / 2)),
                   (r"$c_\psi$ x 4", dict(e=E_POS, c_psi=4 * base["c_psi"])),
                   (r"$c_\psi$ x 4, no structural damping", dict(e=E_POS, c_psi=4 * base["c_psi"], **nodamp)),
                   (r"$c_\varphi$ x 0.7", dict(e=E_POS, c_phi=0.7 * base["c_phi"])),
                   (r"$I_z$ / 2", dict(e=E_POS, I_z=base["I_z"] / 2))])
    damping_chart("zeta_neg", f"small negative trail e = {E_NEG} m: minimum damping ratio against speed",
                  [(f"$e$ = {E_NEG} m", dict(e=E_NEG)), (r"$b$ x 1.3", dict(e=E_NEG, b=1.3 * base["b"])),
                   (r"$c_y$ x 2", dict(e=E_NEG, c_y=2 * base["c_y"])),
                   (rf"$e = -t$ = {-t_pneu:.2f} m", dict(e=-t_pneu)),
                   (r"$c_\psi$ x 4", dict(e=E_NEG, c_psi=4 * base["c_psi"]))])

    lines = ["# Landing gear (7th order): the design conclusions under Fig. 6.19", "",
             "Generated by `python examples/landing_gear_study.py` (`make figures`); do not edit.", "",
             "The user model `examples/landing_gear.py` (axle yaw, strut lateral deflection, axle roll, "
             "straight-tangent tyre; c.g. at f = e; two tyres, track width b; gyroscopic wheel coupling) goes "
             "through the same pipeline as the book's models (`shimmy_sym.symbolic.define`).  The text gives no "
             "parameter values; the set below is illustrative (SI), chosen to be physically sensible for the "
             "main gear of a mid-size aircraft, **not** Besselink's data, so agreement or disagreement says "
             "something about this configuration, not about the published study.", "",
             "| parameter | value | meaning |", "|---|---|---|"]
    for n, s in m.parameter_specs.items():
        lines.append(f"| `{n}` | {'required' if s.default is None else f'{s.default:g}'} {s.unit} | "
                     f"{s.description} |")
    lines += ["", f"Measure: zeta_min(V) = min over the 7 roots of -Re(lambda)/|lambda| (> 0 stable); "
              f"'high speed' = {V_HIGH:g} m/s; 'large positive trail' e = {E_POS} m; 'small negative trail' "
              f"e = {E_NEG} m; 'stable at all speeds' = stable on 96 speeds in 5-100 m/s.", "",
              "| conclusion (Besselink, quoted in the text) | model | verdict | chart |", "|---|---|---|---|"]
    for what, measured, ok, ch in rows:
        links = ", ".join(f"[{c.strip()}](figures/{c.strip()})" for c in ch.split(","))
        cell = (lambda text: str(text).replace("|", "\\|"))     # |e| must not split the row
        lines.append(f"| {cell(what)} | {cell(measured)} | {verdict(ok)} | {links} |")
    n_ok = sum(not isinstance(r[2], str) and bool(r[2]) for r in rows)
    n_open = sum(isinstance(r[2], str) for r in rows)
    lines += ["", f"{n_ok} of {len(rows)} conclusions reproduce with this parameter set, {n_open} only partly or "
              "not decided by the evidence (the verdict column says why).", ""]
    for name, title in charts:
        lines += [f"### {title}", "", f"![{name}](figures/landing_gear_{name}.png)", ""]
    (args.out / "landing_gear.md").write_text("\n".join(lines))
    for what, measured, ok, _ in rows:
        print(f"{'?? ' if isinstance(ok, str) else 'OK ' if ok else 'NO '} {what}: {measured}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
