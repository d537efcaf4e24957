"""Sec. 6.5: non-linear shimmy (Figs 6.25-6.30).

The text prints V = 6.66, sigma = 3, e = 0, kappa* = 0 (Figs 6.26-6.27) and K = 0.0035 (Fig. 6.27); the
tyre's sliding slip angle, the damping levels, the play and the unbalance are not printed and are chosen
(stated in each figure's parameters): brush tyre with alpha_sl = 0.3 rad (about 17 deg).
"""
from __future__ import annotations

import numpy as np

from book.checks import quote
from book.common import FigureResult, equivalent_h2, pyplot
from book.registry import figure
from book.settings import ALPHA_SL, BASE, K_627, TW_BOX, YL_BOX
from shimmy_sym.numeric import model
from shimmy_sym.plotting.draw import level_colors   # K levels: the level colours
from shimmy_sym.plotting.style import AUXILIARY_STYLE, FOLD_COLOR, REST_COLOR, STABLE_COLOR, UNSTABLE_CYCLE_COLOR
from shimmy_sym.nonlinear import aligning_torque, limit_cycles, simulate, unbalance_sweep

__all__ = ["fig_6_25", "fig_6_26", "fig_6_27", "fig_6_28", "fig_6_29", "fig_6_30", "fig_6_2_criticality"]


def _hb_branches(m, ks, **p):
    """Limit amplitudes along damping levels: list of (k, amplitude, stable)."""
    rows = []
    for k in ks:
        for c in limit_cycles(m, k=float(k), **p):
            rows.append((float(k), c["psi_amplitude"], c["stable"]))
    return np.array(rows) if rows else np.zeros((0, 3))


CONNECTOR_STYLE = dict(lw=0.6, ls=(0, (3, 1, 1, 1, 1, 1)))
"""A fold between two harmonic-balance levels: thin dash-dot-dot (not dotted: dotted is a separating curve)."""
CONNECTOR_LABEL = "harmonic balance: fold within this step (connector, not a branch)"


def join_branches(ax, rows, color, lw=0.9, grid=None):
    """Join limit-cycle points (x, amplitude, stable) along the parameter x into branches: neighbouring levels
    with the same number of cycles are joined rank by rank (by amplitude); where two cycles disappear between
    levels (a fold), the adjacent stable/unstable pair is joined at the last level by a thin dash-dot-dot
    connector (:data:`CONNECTOR_STYLE`: the nose of the fold lies somewhere in the step, a jump, not a traced
    branch).  Solid: stable branch, dashed: unstable.  Returns True if a connector was drawn (the caller names
    it in the legend)."""
    drew = False
    if not len(rows):
        return drew
    xs = np.unique(rows[:, 0]) if grid is None else np.asarray(grid, float)   # grid: levels without cycles too
    sets = [rows[rows[:, 0] == x][np.argsort(rows[rows[:, 0] == x][:, 1])] for x in xs]

    def seg(p, q):
        style = "-" if p[2] and q[2] else ("--" if not p[2] and not q[2] else "-")
        ax.plot([p[0], q[0]], [p[1], q[1]], color=color, lw=lw if style == "-" else 0.8 * lw, ls=style)

    for A, B in zip(sets[:-1], sets[1:]):
        if len(A) == len(B):
            pairs = list(zip(A, B))
        elif abs(len(A) - len(B)) == 2:
            big, small, forward = (A, B, True) if len(A) > len(B) else (B, A, False)
            best = min(range(len(big) - 1), key=lambda i: np.sum(np.abs(np.delete(big[:, 1], [i, i + 1]) - small[:, 1]))
                       if len(small) else 0.0)
            # the fold's nose lies between the two levels, not on a vertical line at one of them: a thin dotted
            # connector says "these two cycles meet somewhere in this step" (a jump, not a traced branch)
            ax.plot([big[best][0], big[best + 1][0]], [big[best][1], big[best + 1][1]], color=color, **CONNECTOR_STYLE)
            drew = True
            rest = np.delete(big, [best, best + 1], axis=0)
            pairs = list(zip(rest, small)) if forward else list(zip(small, rest))
        else:
            continue
        for p, q in pairs:
            seg(p, q)
    return drew


def _k_crit(m, V, e, **fixed):
    from shimmy_sym.stability.tracing import trace
    curves = trace(m, x=("V", 0.05, 25.0), y=("k", 0.0, 1.5), e=e, **fixed)
    return float(np.concatenate([b.crossings("V", V) for b in curves if b.kind == "oscillatory"])[0])


@figure("6.25")
def fig_6_25():
    plt = pyplot()
    m = model("trailing_wheel")
    psis = np.geomspace(1e-3, 0.6, 120)
    cases = [("linear", dict(k=0.15)), ("non-linear tyre", dict(k=0.15, alpha_sl=ALPHA_SL)),
             ("+ dry friction", dict(k=0.0, alpha_sl=ALPHA_SL, K=K_627)),
             ("+ play", dict(k=0.1, alpha_sl=ALPHA_SL, K=0.001, delta=0.002))]
    fig, axs = plt.subplots(2, 2, figsize=(9, 6), sharex=True)
    checks, expected = [], {"linear": [], "non-linear tyre": [True], "+ dry friction": [False, True],
                            "+ play": [True, False, True]}
    for ax, (name, extra) in zip(axs.ravel(), cases):
        H = equivalent_h2(m, psis, {**BASE, **extra})
        ax.semilogx(psis, np.sign(H) * np.log10(1 + np.abs(H)), "k-", lw=1)
        ax.axhline(0, color="0.6", lw=0.6)
        cyc = limit_cycles(m, **BASE, **extra)
        for c in cyc:
            col = STABLE_COLOR if c["stable"] else UNSTABLE_CYCLE_COLOR      # the language's cycle colours
            ax.plot(c["psi_amplitude"], 0, "o", mfc=col if c["stable"] else "white", mec=col, ms=7)
        ax.set_title(f"{name}: " + (", ".join(("stable" if c["stable"] else "unstable") + f" {c['psi_amplitude']:.3g}"
                                              for c in cyc) or "no limit cycle"), fontsize=8)
        ax.set_ylabel(r"sign$(H_2)\,\log_{10}(1+|H_2|)$ [-]")
        stab = [c["stable"] for c in cyc]
        checks.append(quote(f"{name}: limit cycles by harmonic balance", "linear: none; tyre: one stable; friction: "
                            "stable centre, unstable + stable cycle; play: three", str(stab), stab == expected[name]))
    for ax in axs[1]:
        ax.set_xlabel(r"yaw amplitude $\psi_o$ [rad]")
    fig.suptitle("Fig. 6.25: four systems - $H_2$ of the equivalent linear system vs amplitude (H_2 > 0: decays; "
                 "zeros: limit cycles, filled = stable)", fontsize=9)
    fig.tight_layout()
    return FigureResult("6.25", "Four cases: stability and limit cycles",
                        "Linear and non-linear systems considered and their autonomous motion properties in terms of "
                        "stability and possible limit-cycles.", fig,
                        "V = 6.66, sigma = 3, e = 0, kappa* = 0; brush tyre alpha_sl = 0.3; k = 0.15 (linear, tyre), "
                        "k = 0, K = 0.0035 (friction), k = 0.1, K = 0.001, delta = 0.002 (play).",
                        "alpha_sl, the damping levels and the play are chosen (not printed).", checks)


@figure("6.26")
def fig_6_26():
    plt = pyplot()
    from shimmy_sym.nonlinear import continue_cycles, harmonic_balance_folds
    m = model("trailing_wheel")
    kc = _k_crit(m, 6.66, 0.0)
    ks = np.linspace(0.02, 0.32, 31)
    panels = [("non-linear tyre", dict(alpha_sl=ALPHA_SL)), ("+ dry friction K = 0.001", dict(alpha_sl=ALPHA_SL, K=0.001)),
              ("+ play delta = 0.002", dict(alpha_sl=ALPHA_SL, K=0.001, delta=0.002))]
    fig, axs = plt.subplots(3, 1, figsize=(8, 10), sharex=True)
    checks = []
    for ax, (name, extra) in zip(axs, panels):
        rows = _hb_branches(m, ks, **BASE, **extra)
        if extra.get("delta"):
            # play: harmonic balance sampled and joined; the branch by hybrid (event-segmented) shooting with exact
            # stick/slip/gap switching from the large cycle at k = 0.02 through both folds
            joined = join_branches(ax, rows, "0.65", lw=0.7, grid=ks)
            play_branch = continue_cycles(m, ("k", 0.02, 0.32), start=0.02, method="hybrid", max_step=0.15,
                                          **BASE, **extra)
            play_branch.plot(ax, color=FOLD_COLOR, label="hybrid continuation")
            for stable, style in ((True, "o"), (False, "x")):
                sel = rows[:, 2] == stable if len(rows) else []
                if len(rows):
                    ax.plot(rows[sel, 0], rows[sel, 1], style, color="k" if stable else UNSTABLE_CYCLE_COLOR, ms=3,
                            label=f"harmonic balance, {'stable' if stable else 'unstable'}")
        else:
            joined = join_branches(ax, rows, "0.65", lw=0.7, grid=ks)
            ax.plot([], [], color="0.65", lw=0.7, label="harmonic balance (31 levels)")
            branch = continue_cycles(m, ("k", 0.02, 0.32), start=None if not extra.get("K") else 0.02, max_step=0.15,
                                     **BASE, **extra)
            branch.plot(ax, color=FOLD_COLOR, label="continuation")
        if joined:
            ax.plot([], [], color="0.65", **CONNECTOR_STYLE, label=CONNECTOR_LABEL)
        ax.axvline(kc, **AUXILIARY_STYLE, label=r"linear $\underline{k}_{crit}$")
        ax.set_title(name, fontsize=9)
        ax.set_xlabel(r"steer damping $\underline{k}$ [-]")
        ax.set_ylabel(r"limit amplitude $\psi_o$ [rad]")
        if "play" not in name:
            sims = [(k, simulate(m, 0.15, 6000, k=k, **BASE, **extra).amplitude(0.1)) for k in (0.05, 0.1, 0.15, 0.2, 0.25)]
            ax.plot(*zip(*sims), "s", mfc="none", mec=STABLE_COLOR, ms=6, label="simulation (settled)")
        if not extra.get("K"):
            sim_err = [abs(a - next(r[1] for r in rows if abs(r[0] - k) < 1e-9)) / a for k, a in sims if k >= 0.15
                       if any(abs(r[0] - k) < 1e-9 for r in rows)]
            small = [r for r in rows if r[0] > kc - 0.02]
            hopf = branch.hopf[0].parameter if branch.hopf else float("nan")
            checks.append(quote("non-linear tyre: limit amplitude -> 0 at the linear boundary", f"k_crit = {kc:.4f} "
                                "(linear analysis)", f"continuation starts at its Hopf point k = {hopf:.4f}, stable; "
                                f"harmonic balance: largest k with a cycle {rows[:, 0].max():.3f}, its amplitude "
                                f"{min(r[1] for r in small):.2e}" if small else "none",
                                len(small) > 0 and rows[:, 0].max() < kc and abs(hopf - kc) < 1e-6 and
                                bool(branch.stable[1])))
            checks.append(quote("harmonic balance vs simulation, k >= 0.15 (weakly non-linear)", "within a few percent",
                                "max " + f"{max(sim_err):.3f}" if sim_err else "n/a", bool(sim_err) and max(sim_err) < 0.05))
            diff = [(k, (a - limit_cycles(m, k=float(k), **BASE, **extra)[0]["psi_amplitude"]) / a)
                    for k, a in zip(branch.parameter[1::4], branch.amplitude[1::4])]
            at_015 = min(diff, key=lambda d: abs(d[0] - 0.15))
            checks.append(quote("continuation vs harmonic balance", "stated difference",
                                f"relative difference {min(d[1] for d in diff):.4f} near the Hopf point, {at_015[1]:.3f} at "
                                f"k = {at_015[0]:.3f}, {diff[-1][1]:.3f} at k = {diff[-1][0]:.3f} (the branch ends at "
                                f"k = {branch.parameter[-1]:.4f}: the period grows without bound)",
                                max(abs(d[1]) for d in diff) < 0.35))
        elif not extra.get("delta"):
            centre = []
            for k in ks:
                centre.append(float(equivalent_h2(m, np.array([1e-4]), {**BASE, **extra, "k": float(k)})[0]))
            checks.append(quote("dry friction: centre position stable", "a finite disturbance is needed",
                                f"H_2 > 0 at psi_o = 1e-4 for all {len(ks)} damping levels: {min(centre) > 0}; "
                                f"unstable branch present: {bool(np.any(rows[:, 2] == 0))}",
                                min(centre) > 0 and bool(np.any(rows[:, 2] == 0))))
            hb_fold = harmonic_balance_folds(m, ("k", 0.1, 0.2), n=11, **BASE, **extra)
            fold = branch.folds[0] if branch.folds else None
            checks.append(quote("dry friction: stable and unstable cycle meet in a fold (the 'nose')",
                                "harmonic balance fold (dH_2/dpsi_o = 0), stated difference",
                                (f"continuation fold k = {fold.parameter:.4f}, psi_o = {fold.amplitude:.4f}; harmonic "
                                 f"balance k = {hb_fold[0][0]:.4f}, psi_o = {hb_fold[0][1]:.4f}") if fold and hb_fold
                                else "no fold", bool(fold and hb_fold) and abs(fold.parameter - hb_fold[0][0]) < 0.02 *
                                hb_fold[0][0] and not branch.stable[-1]))
        else:
            n3 = max((int(np.sum(rows[:, 0] == k)) for k in ks), default=0)
            checks.append(quote("play: up to three limit cycles", "small stable, unstable, large stable (case 2)",
                                f"max {n3} cycles at one damping level", n3 == 3))
            pf = sorted((f.parameter, f.amplitude) for f in play_branch.folds)
            checks.append(quote("play: the continued branch folds twice (three cycles between the folds)",
                                "large stable -> unstable -> small stable",
                                "folds at " + ", ".join(f"k = {k:.4f} (psi_o = {a:.4f})" for k, a in pf)
                                + f"; the branch ends at k = {play_branch.parameter[-1]:.4f}, psi_o = "
                                f"{play_branch.amplitude[-1]:.4f} ~ 2 delta ({play_branch.status})",
                                len(pf) == 2 and bool(play_branch.stable[0]) and bool(play_branch.stable[-1])))
    for ax in axs:
        ax.legend(fontsize=7)
    fig.suptitle(r"Fig. 6.26: limit amplitudes vs damping ($\underline{V}$ = 6.66, $\underline{\sigma}$ = 3, $\underline{e}$ = 0, "
                 r"$\underline{\kappa}^*$ = 0)" "\n" r"grey long dashes: linear $\underline{k}_{crit}$; continued branches: solid stable, "
                 "dashed unstable, triangle: fold", fontsize=9)
    fig.tight_layout()
    return FigureResult("6.26", "Limit amplitude vs damping",
                        "Limit amplitudes as a function of damping for increasing number of non-linear elements: "
                        "non-linear tyre, dry friction and play (V = 6.66, sigma = 3, e = 0, kappa* = 0).", fig,
                        "brush tyre alpha_sl = 0.3; K = 0.001 (middle), the same with delta = 0.002 (right); "
                        "branches by pseudo-arclength continuation of shooting solutions (continue_cycles; friction "
                        "K tanh(psi'/1e-4)), through the fold; play: hybrid shooting (exact stick/slip/gap "
                        "switching, continue_cycles(method='hybrid')) through both folds, harmonic balance markers; "
                        "Fig. 6.27's K = 0.0035 leaves a stable cycle only below k = 0.03 here.",
                        "alpha_sl, K and delta are chosen.", checks)


@figure("6.27")
def fig_6_27():
    plt = pyplot()
    from shimmy_sym.nonlinear import continue_cycles
    m = model("trailing_wheel")
    p = dict(**BASE, k=0.0, alpha_sl=ALPHA_SL, K=K_627)
    cyc = limit_cycles(m, **p)
    # the branch in k from the stable cycle at k = 0 through its fold back to k = 0: the unstable (separatrix) cycle
    branch = continue_cycles(m, ("k", 0.0, 0.06), start=0.0, **{n: v for n, v in p.items() if n != "k"})
    at = {"stable": 0, "unstable": len(branch) - 1}
    fig = plt.figure(figsize=(9.5, 8))   # readable at page width (<= 2000 px at 200 dpi)
    ax = fig.add_subplot(2, 2, 1, projection="3d")
    proj = [fig.add_subplot(2, 2, i) for i in (2, 3, 4)]
    pairs = ((0, 1), (0, 2), (1, 2))            # (psi, dpsi/ds), (psi, alpha'), (dpsi/ds, alpha')
    names = (r"$\psi$ [rad]", r"$d\psi/d\underline{s}$ [rad]", r"$\alpha'$ [rad]")

    def draw(data, **kw):
        label = kw.pop("label", None)
        ax.plot(*data, **kw)
        for pa, (i, j) in zip(proj, pairs):
            pa.plot(data[i], data[j], **kw, label=label if pa is proj[0] else None)

    small = float(branch.amplitude[at["unstable"]])
    ends = []
    for n, (psi0, col) in enumerate(((0.7 * small, STABLE_COLOR), (0.9 * small, STABLE_COLOR), (1.2 * small, UNSTABLE_CYCLE_COLOR),
                                     (2.0 * small, UNSTABLE_CYCLE_COLOR))):
        tr = simulate(m, psi0, 3000, n_out=6001, **p)
        lab = (r"start inside the tube $\rightarrow$ rest" if n == 0 else
               r"start outside the tube $\rightarrow$ stable cycle" if n == 2 else None)
        draw((tr.psi, tr.dpsi, tr.alpha), color=col, lw=0.5, alpha=0.8, label=lab)
        ends.append((psi0, tr.mode[-1], tr.amplitude(0.1)))
    orbits = {}
    for key, style, lab in (("unstable", "--", "unstable limit cycle (the tube's rim, continued)"),
                            ("stable", "-", "stable limit cycle")):
        orbits[key] = branch.orbit(at[key])
        X = orbits[key].trajectory
        draw((X[0], X[1], X[2]), color="k", ls=style, lw=1.6, label=lab)
    # rest positions: alpha' = psi (the lag at rest) and |f*(psi)| <= K
    psi = np.linspace(-0.05, 0.05, 2001)
    fstar = -(aligning_torque(psi, ALPHA_SL, 0.5))
    rest = psi[np.abs(fstar) <= K_627]
    draw((rest, 0 * rest, rest), color=REST_COLOR, lw=3, label=r"rest positions ($|f^*(\psi)| \leq K$)")
    ax.view_init(elev=22, azim=-58)
    ax.set_xlabel(names[0])
    ax.set_ylabel(names[1])
    ax.set_zlabel(names[2])
    ax.set_title("3D view", fontsize=9)
    for pa, (i, j) in zip(proj, pairs):
        pa.set_xlabel(names[i])
        pa.set_ylabel(names[j])
        pa.set_title("projection", fontsize=8)
    handles, labels = proj[0].get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=7, loc="lower center", ncol=3, frameon=False)   # off the data
    fig.suptitle(r"Fig. 6.27: trajectories with dry friction ($K$ = 0.0035, $\underline{k}$ = 0): inside the "
                 "tube of the unstable cycle to rest, outside to the stable cycle", fontsize=10)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    checks = [quote("start inside the unstable cycle (tube)", "a rest position is attained",
                    f"psi0 = {ends[0][0]:.4f}, {ends[1][0]:.4f}: final modes {ends[0][1]}, {ends[1][1]}",
                    ends[0][1] == "stick" and ends[1][1] == "stick"),
              quote("start outside the tube", "the stable limit cycle is reached",
                    f"amplitudes {ends[2][2]:.4f}, {ends[3][2]:.4f} (continuation {orbits['stable'].psi_amplitude:.4f}, "
                    f"harmonic balance {cyc[1]['psi_amplitude']:.4f})",
                    abs(ends[2][2] - ends[3][2]) < 1e-3 * ends[3][2] and ends[2][2] > 0),
              quote("the separatrix: unstable cycle continued from the stable one through the fold",
                    "unstable limit cycle on the tube", f"fold at k = {branch.folds[0].parameter:.4f} (psi_o = "
                    f"{branch.folds[0].amplitude:.4f}); at k = 0 psi_o = {small:.4f}, unstable "
                    f"(harmonic balance {cyc[0]['psi_amplitude']:.4f})" if branch.folds else "no fold",
                    bool(branch.folds) and not branch.stable[-1] and branch.parameter[-1] == 0.0),
              quote("rest positions", "a line piece around the centre", f"|psi| <= {rest.max():.4f} rad",
                    0 < rest.max() < small)]
    return FigureResult("6.27", "Trajectories with dry friction: the separatrix tube",
                        "Solutions in the three-dimensional state space. System with non-linear tyre and dry friction "
                        "(V = 6.66, sigma = 3, e = 0, kappa* = k = delta = 0, K = 0.0035). Line piece for possible rest "
                        "positions, unstable and stable limit-cycle. Tube shaped separatrix separating space of "
                        "trajectories leading to a rest position from the space of solution curves leading to the "
                        "stable limit-cycle.", fig,
                        "brush tyre alpha_sl = 0.3; event-based stick-slip; limit cycles by continuation of shooting "
                        "solutions in k (tanh, eps = 1e-4) from the stable cycle at k = 0 through the fold to the "
                        "unstable one.",
                        "alpha_sl chosen; initial yaw angles 0.7, 0.9, 1.2 and 2 x the unstable amplitude.", checks)


@figure("6.28")
def fig_6_28():
    plt = pyplot()
    m = model("trailing_wheel")
    p = dict(**BASE, k=0.1, alpha_sl=ALPHA_SL, K=0.001, delta=0.002)
    cyc = limit_cycles(m, **p)
    fig, ax = plt.subplots(figsize=(7, 5))
    amps = []
    starts = ((0.004, STABLE_COLOR), (0.008, STABLE_COLOR), (0.012, UNSTABLE_CYCLE_COLOR), (0.1, UNSTABLE_CYCLE_COLOR))
    for psi0, col in starts:
        tr = simulate(m, psi0, 5000, n_out=20001, **p)
        ax.plot(tr.psi, tr.dpsi, color=col, lw=0.4)
        amps.append(tr.amplitude(0.1))
    th = np.linspace(0, 2 * np.pi, 200)
    for c in cyc:
        ax.plot(c["psi_amplitude"] * np.sin(th), c["psi_amplitude"] * c["omega"] * np.cos(th), "k--" if not c["stable"]
                else "k-", lw=1)
    from matplotlib.lines import Line2D
    ax.legend([Line2D([], [], color=STABLE_COLOR, lw=0.8), Line2D([], [], color=UNSTABLE_CYCLE_COLOR, lw=0.8),
               Line2D([], [], color="k", lw=1), Line2D([], [], color="k", lw=1, ls="--")],
              ["simulated from inside the unstable cycle (psi_0 = "
               + ", ".join(f"{p0:g}" for p0, c in starts if c == STABLE_COLOR) + "): to the small cycle",
               "simulated from outside it (psi_0 = " + ", ".join(f"{p0:g}" for p0, c in starts if c != STABLE_COLOR)
               + "): to the large cycle",
               "stable cycle (harmonic balance)", "unstable cycle (harmonic balance)"],
              loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=1, fontsize=7, frameon=False)
    ax.set_xlabel(r"$\psi$ [rad]")
    ax.set_ylabel(r"$d\psi/d\underline{s}$ [rad]")
    ax.set_title("Fig. 6.28: three limit cycles with play (black: harmonic balance, dashed unstable)", fontsize=9)
    stab = [c["stable"] for c in cyc]
    checks = [quote("limit cycles with play (case 2)", "small stable, unstable, large stable", str(stab),
                    stab == [True, False, True]),
              quote("simulation from inside / outside the unstable cycle", "small cycle reached automatically; a "
                    "disturbance over the 'nose' reaches the large one", ", ".join(f"{a:.4f}" for a in amps),
                    amps[0] < cyc[1]["psi_amplitude"] < amps[3] and abs(amps[0] - amps[1]) < 0.1 * amps[0])]
    hb, sim = cyc[2]["psi_amplitude"], amps[3]
    checks.append(quote("large cycle: harmonic balance inside the simulated one", "(not in the text)",
                        f"harmonic balance {hb:.4f}, simulation (peak of the settled cycle) {sim:.4f}: "
                        f"{(sim - hb) / sim:+.1%}", 0 < sim - hb < 0.1 * sim,
                        "harmonic balance keeps the first harmonic only; the play and friction make the simulated "
                        "cycle non-sinusoidal, and its peak includes the higher harmonics: the drawn ellipse lies "
                        "inside the simulated orbit by this much (expected, not an error)"))
    return FigureResult("6.28", "Three limit cycles with play",
                        "Limit-cycles and trajectories for the system with non-linear tyre, dry friction and play in "
                        "the wheel bearings (Case 2 of Fig.6.26).", fig,
                        "V = 6.66, sigma = 3, e = 0, kappa* = 0, k = 0.1, K = 0.001, delta = 0.002, alpha_sl = 0.3.",
                        "Case 2's values are not printed: chosen so that three cycles exist.", checks)


@figure("6.29")
def fig_6_29():
    plt = pyplot()
    from shimmy_sym.stability.tracing import trace
    from shimmy_sym.nonlinear import continue_cycles
    m = model("trailing_wheel")
    speeds = np.linspace(0.3, 20, 28)
    branches = {}
    connectors = False
    fig, axs = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    checks = []
    for ax, e in zip(axs, (0.0, 3.0)):
        curves = trace(m, x=("V", 0.05, 25), y=("e", -1, 5), k=0.1, kappa=0.3)
        bounds = np.sort(np.concatenate([b.crossings("e", e) for b in curves if b.kind == "oscillatory"]))
        for K, col in zip((0.0, 0.002), level_colors(2)):
            rows = [(V, c["psi_amplitude"], c["stable"]) for V in speeds
                    for c in limit_cycles(m, V=float(V), e=e, k=0.1, kappa=0.3, alpha_sl=ALPHA_SL, K=K)]
            if rows:
                R = np.array(rows)
                connectors |= join_branches(ax, R, col, lw=0.5, grid=speeds)   # harmonic balance, thin
            # the continued branch: from the Hopf point (viscous); with friction (no Hopf point: the centre is
            # linearly stable) from the largest harmonic-balance cycle at V = 0.3 (e = 0) or V = 10 (e = 3)
            br = continue_cycles(m, ("V", 0.3, 20.0), start=None if K == 0 else (0.3 if e == 0 else 10.0), e=e, k=0.1,
                                 kappa=0.3, alpha_sl=ALPHA_SL, K=K, max_step=0.15)      # small steps: smooth lines
            branches[(e, K)] = br
            br.plot(ax, color=col, label=f"$K$ = {K:g}" if e == 3.0 else None, markers=True)
            if K == 0:
                visc = np.array(rows) if rows else np.zeros((0, 3))
            else:
                fric = np.array(rows) if rows else np.zeros((0, 3))
        for n, b in enumerate(bounds):
            ax.axvline(b, **AUXILIARY_STYLE, label="linear boundaries" if n == 0 and e == 3.0 else None)
        ax.set_title(rf"$\underline{{e}}$ = {e:g}, $\underline{{k}}$ = 0.1, $\underline{{\kappa}}^*$ = 0.3", fontsize=9)
        ax.set_xlabel(r"$\underline{V}$ [-]")
        # just inside each linear boundary (1e-3 of V) the harmonic-balance amplitude is small
        inside = []
        for b in bounds:
            for dV in (1e-3, -1e-3):
                cyc = limit_cycles(m, V=float(b + dV), e=e, k=0.1, kappa=0.3, alpha_sl=ALPHA_SL, psi_range=(1e-7, 1.0))
                inside += [c["psi_amplitude"] for c in cyc if c["stable"]]
        hopf = [h.parameter for h in branches[(e, 0.0)].hopf]
        checks.append(quote(f"e = {e:g}: viscous limit amplitude at the linear boundaries",
                            "shimmy arises beyond the critical speed / dies out at the higher boundary",
                            f"boundaries V = {', '.join(f'{b:.3f}' for b in bounds)}; amplitude 1e-3 inside: "
                            + ", ".join(f"{a:.4f}" for a in inside) + "; continued branch starts at the Hopf point V = "
                            + ", ".join(f"{h:.3f}" for h in hopf), bool(inside) and max(inside) < 0.01 and
                            len(hopf) == 1 and min(abs(hopf[0] - b) for b in bounds) < 1e-5))
        if len(fric):
            stable_speeds = fric[fric[:, 2] == 1, 0]
            bv, bf = branches[(e, 0.0)], branches[(e, 0.002)]
            checks.append(quote(f"e = {e:g}: dry friction", "smaller area of self-excitation",
                                f"harmonic balance: stable cycles up to V = {stable_speeds.max():.2f} (viscous only: "
                                f"{visc[visc[:, 2] == 1, 0].max():.2f}); continuation: stable V = "
                                f"{bf.parameter[bf.stable].min():.2f} ... {bf.parameter[bf.stable].max():.2f}, folds at V = "
                                + ", ".join(f"{f.parameter:.3f}" for f in bf.folds) + " (viscous: "
                                f"{bv.parameter[bv.stable].min():.2f} ... {bv.parameter[bv.stable].max():.2f}; "
                                f"{bv.status.split(' (')[0]})",
                                stable_speeds.max() <= visc[visc[:, 2] == 1, 0].max() and
                                np.ptp(bf.parameter[bf.stable]) < np.ptp(bv.parameter[bv.stable])))
    axs[0].set_ylabel(r"limit amplitude $\psi_o$ [rad]")
    axs[1].plot([], [], color="0.3", lw=0.5, label="harmonic balance (thin)")
    if connectors:
        axs[1].plot([], [], color="0.3", **CONNECTOR_STYLE, label=CONNECTOR_LABEL)
    axs[1].legend(fontsize=7)
    fig.suptitle(r"Fig. 6.29: limit amplitudes vs speed, viscous damping and dry friction ($\underline{\sigma}$ = 3, cf. Fig. 6.3)",
                 fontsize=9)
    fig.tight_layout()
    return FigureResult("6.29", "Limit amplitude vs speed",
                        "Boundary of area of self-excitation representing the course of limit-amplitudes of steer "
                        "angle psi as function of speed for system with non-linear tyre and viscous damping (left and "
                        "right) and dry friction (right) (sigma = 3, cf. Fig.6.3).", fig,
                        "k = 0.1, kappa* = 0.3 (Fig. 6.3), e = 0 and 3, alpha_sl = 0.3, K = 0 and 0.002; branches "
                        "by pseudo-arclength continuation of shooting solutions through their folds (thin: harmonic "
                        "balance at 28 speeds); friction K tanh(psi'/1e-4).",
                        "e, K, alpha_sl chosen.", checks)


#: Fig. 6.30's speed grid: step 0.125 so that the beat band is resolved (each speed starts from the previous
#: final state, so the smaller step also shortens the transients)
FIG_6_30_SPEEDS = np.linspace(1.0, 6.0, 41)
FIG_6_30_DISTANCE = 1000.0


def _has_stable_cycle(m, V, **p):
    return any(c["stable"] for c in limit_cycles(m, V=float(V), **p))


def _self_excitation_edge(m, inside, outside, **p):
    """Speed where a stable free limit cycle stops existing, by bisection (harmonic balance, 12 halvings:
    the edge to 2.5e-4 of the initial bracket); returns the last speed found inside."""
    for _ in range(12):
        mid = 0.5 * (inside + outside)
        inside, outside = (mid, outside) if _has_stable_cycle(m, mid, **p) else (inside, mid)
    return inside


@figure("6.30")
def fig_6_30():
    plt = pyplot()
    m = model("trailing_wheel")
    p = dict(e=0.0, k=0.1, kappa=0.3, alpha_sl=ALPHA_SL, K=0.002)
    speeds = FIG_6_30_SPEEDS
    up = unbalance_sweep(m, speeds, 2e-3, 5.0, distance=FIG_6_30_DISTANCE, **p)
    down = unbalance_sweep(m, speeds[::-1], 2e-3, 5.0, distance=FIG_6_30_DISTANCE, psi0=0.0, **p)
    # the area of self-excitation of the autonomous system (text after Fig. 6.29): amplitudes that grow, between
    # the unstable free limit cycle (or zero where straight running is unstable) and the stable one (harmonic
    # balance); its upper speed edge bisected
    grid = np.linspace(0.25, 6.0, 24)

    def amplitudes(V):
        cs = limit_cycles(m, V=float(V), **p)
        stable = [c["psi_amplitude"] for c in cs if c["stable"]]
        if not stable:
            return None
        below = [c["psi_amplitude"] for c in cs if not c["stable"] and c["psi_amplitude"] < max(stable)]
        return float(V), max(below, default=0.0), max(stable)

    area = [row for row in map(amplitudes, grid) if row is not None]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    edges = []
    if area:
        i_hi = int(np.searchsorted(grid, area[-1][0]))
        if i_hi + 1 < len(grid):        # close the area at its bisected speed edge
            area.append(amplitudes(_self_excitation_edge(m, area[-1][0], grid[i_hi + 1], **p)))
        Va, lo_a, hi_a = (np.array(col) for col in zip(*area))
        edges = [float(Va.min()), float(Va.max())]
        ax.fill_between(Va, lo_a, hi_a, color="0.82", lw=0, zorder=0,
                        label="area of self-excitation (autonomous system, harmonic balance)")
        ax.plot(Va, hi_a, "k-", lw=0.8, label="stable free limit cycle")
        ax.plot(Va, lo_a, "k--", lw=0.8, label="unstable free limit cycle")
    for rows, col, lab, dx in ((up, "0.0", "speed up", -0.02), (down, "0.55", "speed down", 0.02)):
        beat = [r for r in rows if not r["synchronous"]]
        sync = [r for r in rows if r["synchronous"]]
        # a vertical bar per speed: the beat envelope (largest and smallest peak) at that speed
        ax.vlines([r["V"] + dx for r in beat], [r["psi_min"] for r in beat], [r["psi_max"] for r in beat],
                  color=col, lw=2.2, alpha=0.75, label=f"{lab}: beat, envelope of the amplitude")
        ax.plot([r["V"] + dx for r in sync], [r["psi_max"] for r in sync], "s", mfc="none", mec=col, ms=4,
                label=f"{lab}: synchronous (single frequency)")
    ax.set_xlabel(r"$\underline{V}$ [-]")
    ax.set_ylabel(r"yaw amplitude $\psi$ [rad]")
    ax.set_xlim(0.0, 6.2)
    ax.legend(fontsize=6.5, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2, frameon=False)  # below the frame
    ax.set_ylim(0.0, 0.3)
    ax.set_title("Fig. 6.30 (analogue): third-order wheel, non-linear tyre, dry friction, wheel unbalance", fontsize=9)
    sync = [r["V"] for r in up if r["synchronous"] and r["psi_max"] > 0.02]
    beat = [r["V"] for r in up if not r["synchronous"]]
    diff = max(abs(u["psi_max"] - d["psi_max"]) for u, d in zip(up, down[::-1]))

    def ranges(vs):
        step = speeds[1] - speeds[0]
        out, start = [], None
        for a, b in zip([None] + vs, vs + [None]):
            if start is None:
                start = b
            elif b is None or b - a > 1.5 * step:
                out.append(f"{start:g}-{a:g}" if a != start else f"{start:g}")
                start = b
        return ", ".join(out)

    checks = [quote("synchronous range", "single frequency (the wheel's) near the free shimmy frequency",
                    f"V = {ranges(sync)} (step {speeds[1] - speeds[0]:g})", len(sync) >= 2),
              quote("beat range", "two frequencies when detuned", f"V = {ranges(beat)}", len(beat) >= 2),
              quote("hysteresis", "up and down sweeps differ", f"max difference of the upper envelope {diff:.3f} rad",
                    diff > 0.01)]
    if edges:
        checks.append(quote("area of self-excitation", "shown in the figure (free shimmy without unbalance)",
                            f"stable free limit cycle from V = {edges[0]:g} (grid start) to {edges[1]:.3f}; "
                            f"synchronous response within its speed range: "
                            f"{sum(edges[0] <= v <= edges[1] for v in sync)} of {len(sync)} synchronous speeds (the speeds, "
                            "not the amplitudes: the synchronous amplitudes are drawn where they are)", bool(sync) and edges[0] <= min(sync) <= edges[1]))
    return FigureResult("6.30", "Response to wheel unbalance (third-order analogue)",
                        "The response of the tenth-order system, representing a light truck with non-linear tyre and "
                        "dry friction, to wheel unbalance moment. The area of self-excitation of the autonomous "
                        "system has been indicated. At nearly 75km/h violent shimmy develops. Then a range of speed "
                        "with so-called synchronous oscillations occur. When the system is detuned too much, combined "
                        "oscillations (beats) show up. (Here: the third-order trailing wheel.)", fig,
                        "e = 0, k = 0.1, kappa* = 0.3, alpha_sl = 0.3, K = 0.002; unbalance moment 2e-3 V^2 sin(s/r), "
                        f"r = 5 a; speeds 1 to 6 in steps of {speeds[1] - speeds[0]:g}, each speed "
                        f"{FIG_6_30_DISTANCE:g} a from the previous final state; shaded: the area of self-excitation "
                        "(amplitudes between the unstable and the stable free limit cycle grow, harmonic balance).",
                        "The book's 10th-order truck model is not given; the unbalance, radius and speeds are chosen.",
                        checks,
                        notes="Between V = 3.6 and 4.5 the response jumps from speed to speed between a small "
                              "forced motion (psi about 0.07) and beats with the free shimmy (up to 0.2): the two "
                              "coexist, and the state carried from the previous speed decides which one is reached "
                              "(3000 a per speed instead of 1000 changes which speeds jump, not the two levels), so "
                              "the band there is drawn per speed rather than as one smooth area.")


@figure("6.2c")
def fig_6_2_criticality():
    """Soft and hard onset along the boundaries of Figs 6.2 and 6.7 with the brush tyre (issue 16)."""
    plt = pyplot()
    from shimmy_sym.nonlinear.criticality import criticality
    from shimmy_sym.plotting.charts import stability_chart
    from shimmy_sym.stability.tracing import trace
    tw, yl = model("trailing_wheel"), model("yaw_lateral")
    nl = dict(alpha_sl=ALPHA_SL, characteristic="brush")
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 10.5), layout="constrained")
    stability_chart(tw, ax=a1, k=[0.1, 0.3], criticality=True, resolution=90, n_labels=2, **nl, **TW_BOX)
    a1.set_title(r"trailing wheel (Fig. 6.2), brush tyre: soft everywhere", fontsize=9)
    gyro = dict(k=0.0, kappa=0.0, beta=0.2, c_y=1.0)
    stability_chart(yl, ax=a2, criticality=True, resolution=90, n_labels=2, **gyro, **nl, **YL_BOX)
    a2.set_title(r"yaw + lateral, undamped ($\underline{k} = \underline{\kappa}^* = 0$; Fig. 6.7's "
                 r"$\beta_{gyr}$ = 0.2; $\underline{c}_y$ = 1), brush tyre", fontsize=9)
    fig.suptitle("Fig. 6.2c: soft (supercritical) and hard (subcritical) onset of shimmy along the oscillatory "
                 "boundaries; Bautin, double-Hopf and zero-Hopf points", fontsize=9)
    checks = []
    for k in (0.1, 0.3):
        curves = trace(tw, k=k, criticality=True, **nl, **TW_BOX)
        osc = [b for b in curves if b.kind == "oscillatory"]
        n_soft = sum(int(b.soft.sum()) for b in osc)
        n = sum(len(b) for b in osc)
        cmax = max(float(np.max(b.criticality)) for b in osc)
        checks.append(quote(f"Fig. 6.2, k = {k}: criticality along the boundaries (brush, alpha_sl = {ALPHA_SL})",
                            "degressive tyre: self-excitation grows less than dissipation (text below (6.91)): soft",
                            f"{n_soft}/{n} traced points soft, c <= {cmax:.3g}, {len(curves.special_points)} Bautin "
                            f"points", n_soft == n and not curves.special_points,
                            "c of dA/ds = Re(lambda_s) A + c A^2 by the describing function at A = 0+"))
    # the red strip at the left edge of the left panel: the unstable pair of the low-speed region turns into two
    # real roots there (still unstable, no boundary crossed)
    Vs = np.linspace(TW_BOX["x"][1], 1.0, 2000)
    pairs, real = tw.unstable_modes(V=Vs, e=0.0, k=0.1)
    split = Vs[real >= 2]
    checks.append(quote("trailing wheel, k = 0.1, e = 0, lowest speeds: the red strip at the left edge",
                        "not in the text (computed)",
                        f"two real roots in the right half-plane for V <= {split.max():.3g} (box edge V = "
                        f"{Vs[0]:g}), one unstable pair above: the low-speed unstable mode turns aperiodic inside "
                        "the unstable region; no boundary is crossed",
                        split.size > 0 and real[0] == 2 and bool(np.all(pairs[real >= 2] == 0))
                        and bool(np.all(pairs + real > 0))))
    kc = _k_crit(tw, 6.66, 0.0)
    soft = criticality(tw, k=kc, **nl, **BASE)
    dk = 2e-3
    r = np.roots(tw.coefficients(k=kc - dk, **BASE))
    re = float(max(r[r.imag > 0].real))
    hb = limit_cycles(tw, k=kc - dk, **nl, **BASE)
    A = soft.predicted_amplitude(re)
    checks.append(quote(f"e = 0, V = 6.66 (Fig. 6.26 left), k = k_crit - {dk}: onset", "shimmy after a minute "
                        "disturbance, growing to the limit amplitude (soft)",
                        f"{soft.kind}, order {soft.order}; cycle {hb[0].psi_amplitude:.4g} rad (harmonic balance) vs "
                        f"{A:.4g} from the amplitude equation" if hb else soft.kind,
                        soft.kind == "supercritical" and len(hb) == 1 and abs(hb[0].psi_amplitude / A - 1) < 2 * dk / kc,
                        "amplitude proportional to the distance; agreement to O(distance)"))
    hard = criticality(tw, k=kc, K=K_627, **nl, **BASE)
    checks.append(quote(f"same point with dry friction K = {K_627} (Fig. 6.27)", "centre position stable; a finite "
                        "disturbance is needed (hard)", f"{hard.kind}, order {hard.order}, c = {hard.coefficient:.3g}",
                        hard.kind == "subcritical"))
    gc = trace(yl, criticality=True, **gyro, **nl, **YL_BOX)
    pts = "; ".join(f"{p.kind} (V = {p.x:.4g}, e = {p.y:.4g})" for p in gc.special_points)
    hard_pts = sum(int((~b.soft).sum()) for b in gc if b.soft is not None)
    checks.append(quote("yaw + lateral, gyroscopic: special points", "not in the text (computed)", pts,
                        hard_pts > 0 and any(p.kind == "bautin" for p in gc.special_points),
                        f"{hard_pts} traced points hard"))
    return FigureResult("6.2c", "Soft and hard onset along the stability boundaries (brush tyre)",
                        "Not a figure of the book: the boundaries of Fig. 6.2 (k = 0.1, 0.3) and of a Fig. 6.7-type "
                        "chart with the criticality of the non-linear system (Sec. 6.5).", fig,
                        f"trailing wheel: sigma = 3, kappa* = 0, k = 0.1, 0.3; yaw + lateral: beta_gyr = 0.2, "
                        f"c_y = 1, k = kappa* = 0; brush tyre alpha_sl = {ALPHA_SL}.",
                        "alpha_sl (its value only scales c; the sign does not depend on it), the yaw + lateral case.",
                        checks)
