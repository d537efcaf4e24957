"""Branches of limit cycles by pseudo-arclength continuation (shimmy_sym.nonlinear.cycles, issue 16 items 3, 5).

Oracles independent of the continuation: the linear stability boundary by the tracer (generated Hurwitz
minors) and the crossing frequency (6.22); harmonic balance (describing functions, (6.84)-(6.91)); the time
simulation (scipy event integration, not casadi) for the decay per period; periodic_orbit's own sampled
trajectory for the amplitude.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

import shimmy_sym as ss
from shimmy_sym import nonlinear as nl

TW = ss.model("trailing_wheel")
FIG_6_26 = dict(V=6.66, e=0.0, kappa=0.0)       # the text's V, sigma (default 3), e, kappa* of Figs 6.26-6.27
ALPHA_SL = 0.3                                  # book/settings.py: chosen (not printed)


@pytest.fixture(scope="module")
def k_crit():
    curves = ss.trace(TW, x=("V", 1.0, 20.0), y=("k", 0.0, 1.0), e=0.0)
    return float(np.concatenate([b.crossings("V", 6.66) for b in curves if b.kind == "oscillatory"])[0])


@pytest.fixture(scope="module")
def tyre_branch():
    """Fig. 6.26 left: brush tyre, no friction, from the Hopf point down in k (~1.5 s)."""
    return nl.continue_cycles(TW, ("k", 0.02, 0.32), alpha_sl=ALPHA_SL, **FIG_6_26)


@pytest.fixture(scope="module")
def short_branch():
    """The first 8 steps of the same branch (quick tier)."""
    return nl.continue_cycles(TW, ("k", 0.02, 0.32), max_steps=8, alpha_sl=ALPHA_SL, **FIG_6_26)


def test_hopf_start_is_the_linear_boundary(k_crit):
    """The branch starts at the tracer's k_crit (V = 6.66, e = 0) with the crossing frequency (6.22)."""
    b = nl.continue_cycles(TW, ("k", 0.02, 0.32), max_steps=2, alpha_sl=ALPHA_SL, **FIG_6_26)
    assert len(b.hopf) == 1 and b.hopf[0].index == 0 and b.amplitude[0] == 0.0
    assert b.hopf[0].parameter == pytest.approx(k_crit, rel=1e-8)
    a = TW.coefficients(V=6.66, e=0.0, k=k_crit)
    assert 2 * math.pi / b.hopf[0].period == pytest.approx(math.sqrt(a[3] / a[1]), rel=1e-8)


def test_brush_soft_onset_amplitude_grows_linearly_from_zero(k_crit):
    """Sec. 6.5 at e = 0, V = 6.66: soft onset - a stable cycle grows from zero amplitude at the linear boundary,
    below k_crit; with the brush tyre's alpha|alpha| term the amplitude is proportional to the distance (not to
    its square root): amplitude / (k_crit - k) tends to a constant."""
    b = nl.continue_cycles(TW, ("k", 0.02, 0.32), max_steps=4, alpha_sl=ALPHA_SL, **FIG_6_26)
    assert np.all(b.stable[:5])
    assert np.all(b.parameter[1:] < k_crit) and np.all(np.diff(b.amplitude) > 0)
    slope = b.amplitude[1:4] / (k_crit - b.parameter[1:4])
    sqrt_law = b.amplitude[1:4] / np.sqrt(k_crit - b.parameter[1:4])
    # linear law: the ratio changes by a few per cent over a 5x range of amplitude, the square-root law by > 2x
    assert np.ptp(slope) < 0.1 * slope.mean() and np.ptp(sqrt_law) > 0.5 * sqrt_law.mean()


def test_amplitude_is_half_the_peak_to_peak_yaw(short_branch):
    """|psi(0)| equals half the peak-to-peak psi of the orbit sampled over one period (odd equations); the orbit
    re-solved by periodic_orbit (CVODES 1e-12/1e-11) has the continuation's period to its tolerance (1e-9
    relative over T ~ 100: measured 2e-6 at T = 238)."""
    i = len(short_branch) - 1
    orbit = short_branch.orbit(i)
    assert orbit.psi_amplitude == pytest.approx(short_branch.amplitude[i], rel=1e-5)   # 201 samples: peak to 1e-5
    assert orbit.period == pytest.approx(short_branch.period[i], rel=1e-5)
    # Floquet multipliers: periodic_orbit's from its full three-direction monodromy (BDF) vs the continuation's
    # (two directions + the column of psi'(0) from M f(x0) = f(x(T)))
    def largest(m):
        return np.max(np.abs(np.delete(m, np.argmin(np.abs(m - 1)))))
    assert largest(short_branch.multipliers[i]) == pytest.approx(largest(orbit.multipliers), rel=1e-4)


@pytest.mark.slow
def test_harmonic_balance_vs_continuation_along_the_branch(tyre_branch):
    """Measured (brush tyre, alpha_sl = 0.3): harmonic balance below the continuation by 0.04 % at psi_o = 0.002,
    0.6 % at 0.03, 3.6 % at 0.105, 21 % at 0.23 (k = 0.041) and 28 % at the branch's end (k = 0.038,
    psi_o = 0.257, where the period grows without bound); exact at the Hopf point, as the describing function is."""
    rel = []
    for k, a in zip(tyre_branch.parameter[1:], tyre_branch.amplitude[1:]):
        hb = nl.limit_cycles(TW, k=float(k), alpha_sl=ALPHA_SL, **FIG_6_26)
        assert len(hb) == 1 and hb[0].stable
        rel.append((a - hb[0].psi_amplitude) / a)
    rel = np.array(rel)
    amp = tyre_branch.amplitude[1:]
    assert np.all(rel > 0) and np.all(np.diff(rel) > 0)            # grows monotonically away from the Hopf point
    assert np.max(rel[amp < 0.02]) < 0.005                         # -> 0 at the onset (first-harmonic exactness)
    assert 0.15 < rel[-1] < 0.4                                    # the stated 28 % at the end
    assert "period" in tyre_branch.status


@pytest.mark.slow
def test_floquet_multiplier_vs_simulated_decay_per_period(tyre_branch):
    """The largest non-trivial multiplier equals the decay ratio of the yaw peaks of a simulated motion started
    5 % outside the cycle (successive peak differences shrink by m per period); simulation by scipy events."""
    i = int(np.argmin(np.abs(tyre_branch.parameter - 0.15)))
    k, amp = float(tyre_branch.parameter[i]), float(tyre_branch.amplitude[i])
    m = np.max(np.abs(np.delete(tyre_branch.multipliers[i], np.argmin(np.abs(tyre_branch.multipliers[i] - 1)))))
    tr = nl.simulate(TW, 1.05 * amp, 1200, n_out=120001, k=k, alpha_sl=ALPHA_SL, **FIG_6_26)
    psi = tr.psi
    j = np.nonzero((psi[1:-1] > psi[:-2]) & (psi[1:-1] >= psi[2:]))[0] + 1
    y0, y1, y2 = psi[j - 1], psi[j], psi[j + 1]
    peaks = y1 - 0.125 * (y2 - y0) ** 2 / (y0 - 2 * y1 + y2)       # parabola through three samples
    d = np.diff(peaks)
    ratios = d[1:7] / d[:6]
    assert ratios[-1] == pytest.approx(m, rel=5e-3)
    assert np.max(np.abs(ratios[2:] - m)) < 0.02


@pytest.fixture(scope="module")
def friction_branch():
    """Fig. 6.26 middle: + dry friction K = 0.001, from k = 0.02 (the large stable cycle) through the fold
    back to k = 0.02 on the unstable (separatrix) cycle (~6 s)."""
    return nl.continue_cycles(TW, ("k", 0.02, 0.32), start=0.02, alpha_sl=ALPHA_SL, K=0.001, **FIG_6_26)


@pytest.mark.slow
def test_fold_of_cycles_vs_harmonic_balance_fold(friction_branch):
    """Measured: continuation fold k = 0.14660, psi_o = 0.03252 (epsilon = 1e-4); harmonic balance
    (H_2 = dH_2/dpsi_o = 0) k = 0.14559, psi_o = 0.03224 - 0.7 % and 0.9 % apart.  At the fold a second
    Floquet multiplier is 1 and the stability changes."""
    assert len(friction_branch.folds) == 1
    fold = friction_branch.folds[0]
    hb = nl.harmonic_balance_folds(TW, ("k", 0.1, 0.2), n=11, alpha_sl=ALPHA_SL, K=0.001, **FIG_6_26)
    assert len(hb) == 1
    assert fold.parameter == pytest.approx(hb[0][0], rel=0.02)
    assert fold.amplitude == pytest.approx(hb[0][1], rel=0.03)
    assert np.sort(np.abs(fold.multipliers - 1))[1] < 1e-3
    i = fold.index
    assert friction_branch.stable[i - 1] and not friction_branch.stable[i + 1]
    # the branch ends on the range boundary on the unstable cycle, below the harmonic-balance one
    assert friction_branch.parameter[-1] == pytest.approx(0.02, abs=1e-12)
    hb_small = nl.limit_cycles(TW, k=0.02, alpha_sl=ALPHA_SL, K=0.001, **FIG_6_26)[0]
    assert not hb_small.stable and friction_branch.separatrix(0.02) == pytest.approx(hb_small.psi_amplitude, rel=0.2)


def test_plot_and_table(short_branch):
    import matplotlib
    matplotlib.use("Agg")
    ax = short_branch.plot(label="tyre")
    assert ax.get_xlabel() == "k (non-dimensional group of (6.10))" and len(ax.lines) >= 2
    assert ax.get_legend() is not None and ax.get_title().startswith("limit cycles of trailing_wheel")
    rows = short_branch.rows()
    assert len(rows) == len(short_branch) and rows[0]["amplitude"] == 0.0
    d = short_branch.to_dict()
    assert len(d["parameter"]) == len(short_branch) and d["hopf"][0]["kind"] == "hopf"


@pytest.mark.parametrize("kwargs, match", [
    (dict(parameter=("q", 0, 1)), "parameter name"),
    (dict(parameter=("k", 0.3, 0.1)), "lo < hi"),
    (dict(parameter=("k", 0.0, float("nan"))), "parameter hi"),
    (dict(parameter=("k", 0.0, 0.3), max_steps=0), "max_steps"),
    (dict(parameter=("k", 0.0, 0.3), epsilon=0.0), "epsilon"),
    (dict(parameter=("k", 0.0, 0.3), start=0.5), "start"),
    (dict(parameter=("k", 0.0, 0.3), k=0.1), "do not also pass"),
    (dict(parameter=("k", 0.0, 0.3), K=0.001, delta=0.002), "play"),
    (dict(parameter=("k", 0.0, 0.3), K=0.001), "no Hopf point"),
    (dict(parameter=("k", 0.3, 0.5)), "no Hopf point"),
])
def test_bad_input_names_the_argument(kwargs, match):
    with pytest.raises(ValueError, match=match):
        nl.continue_cycles(TW, **{**dict(alpha_sl=ALPHA_SL, **FIG_6_26), **kwargs})


def test_bad_start_type():
    with pytest.raises(TypeError, match="start"):
        nl.continue_cycles(TW, ("k", 0.0, 0.3), start="hopf", alpha_sl=ALPHA_SL, **FIG_6_26)


CLI = ["cycles", "trailing_wheel", "--continue", "k=0.02:0.32", "--set", "V=6.66", "alpha_sl=0.3", "--max-steps", "3"]


def test_cli_table_csv_and_json(tmp_path, capsys):
    import csv
    import json

    from shimmy_sym.cli import main
    assert main(CLI) == 0
    out = capsys.readouterr().out
    assert "Hopf point: k = 0.27544" in out and "stable" in out
    f = tmp_path / "b.csv"
    assert main(CLI + ["-o", str(f), "--quiet"]) == 0
    rows = list(csv.DictReader(open(f)))
    assert len(rows) == 5 and float(rows[0]["amplitude"]) == 0.0 and float(rows[1]["amplitude"]) == pytest.approx(2e-3)
    assert main(CLI + ["--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["name"] == "k" and len(d["parameter"]) == 5


@pytest.mark.parametrize("extra, message", [
    (["K=0.001"], "no Hopf point"),              # (appended to --set's list below)
    (["--plot", "x.txt"], "--plot x.txt: --plot writes"),
    (["-o", "x.png"], "cycles writes .csv, .json files"),
    (["--start", "0.5"], "start"),
])
def test_cli_errors_are_one_line(extra, message, capsys):
    from shimmy_sym.cli import main
    argv = CLI[:7] + extra + CLI[7:] if extra[0].startswith("K=") else CLI + extra
    with pytest.raises(SystemExit) as exc:
        main(argv)
    err = capsys.readouterr().err
    assert exc.value.code == 2 and message in err and "Traceback" not in err and len(err.strip().splitlines()) == 1


@pytest.mark.slow
def test_fold_curve_points_are_folds_of_one_parameter_branches():
    """A point of the (k, K) fold curve (augmented system with the determinant condition) is the fold that
    continue_cycles finds (tangent condition, refined along the arc) in k at that point's K; at K = 0.001 the
    curve passes the fold of Fig. 6.26 (k = 0.1466)."""
    cf = nl.cycle_folds(TW, x=("k", 0.02, 0.32), y=("K", 0.0005, 0.004), K=0.001, max_points=12, alpha_sl=ALPHA_SL,
                        **FIG_6_26)
    assert len(cf.curves) == 1 and len(cf.curves[0]) > 5
    c = cf.curves[0]
    j = int(np.argmin(np.abs(c.y - 0.0025)))
    b = nl.continue_cycles(TW, ("k", 0.02, 0.32), start=0.02, alpha_sl=ALPHA_SL, K=float(c.y[j]), **FIG_6_26)
    assert len(b.folds) == 1
    assert b.folds[0].parameter == pytest.approx(c.x[j], abs=1e-5)
    assert b.folds[0].amplitude == pytest.approx(c.amplitude[j], rel=1e-4)
    i = int(np.argmin(np.abs(c.y - 0.001)))
    assert c.y[i] == pytest.approx(0.001, abs=1e-9) and c.x[i] == pytest.approx(0.1466, abs=1e-4)
    # the separatrix at a point inside: the unstable cycle, below the stable one
    sep = cf.separatrix(0.05, 0.002)
    stable = [a for a, st in nl.continue_cycles(TW, ("k", 0.02, 0.32), start=0.02, max_steps=3, alpha_sl=ALPHA_SL,
                                                 K=0.002, **FIG_6_26).amplitudes_at(0.02) if st]
    assert sep is not None and 0 < sep < stable[0]


@pytest.mark.slow
def test_chart_with_cycles_shades_the_region_left_of_the_fold_curve():
    """Chart (V, k), e = 0, kappa* = 0.3, K = 0.002 (Fig. 6.29's friction case): the region where a stable cycle
    exists although dry friction holds the centre ends on the fold curve, which at k = 0.1 is Fig. 6.29's fold
    (V = 4.461 by continue_cycles in V)."""
    import matplotlib
    matplotlib.use("Agg")
    p = dict(e=0.0, kappa=0.3, alpha_sl=ALPHA_SL, K=0.002)
    ax = ss.stability_chart(TW, x=("V", 0.3, 20.0), y=("k", 0.02, 0.3), resolution=40, cycles=True, **p)
    cf = ax.cycle_folds
    assert cf is not None and len(cf.curves) == 1
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert any("large disturbance" in t for t in labels) and "fold of cycles" in labels
    c = cf.curves[0]
    j = int(np.argmin(np.abs(c.y - 0.1)))
    b = nl.continue_cycles(TW, ("V", 0.3, 20.0), start=0.3, k=float(c.y[j]), **p)
    assert b.folds and b.folds[0].parameter == pytest.approx(c.x[j], abs=1e-4)


@pytest.mark.parametrize("kwargs, match", [
    (dict(x=("k", 0, 0.3), y=("k", 0, 1)), "different parameters"),
    (dict(x=("k", 0, 0.3), y=("K", 0, 1), k=0.1), "do not also pass"),
    (dict(x=("k", 0, 0.3), y=("K", 0, 1), max_points=0), "max_points"),
    (dict(x=("k", 0, 0.3), y=("K", 0.001, 0.002), K=0.5), "seed value"),
])
def test_cycle_folds_bad_input(kwargs, match):
    with pytest.raises(ValueError, match=match):
        nl.cycle_folds(TW, **{**dict(alpha_sl=ALPHA_SL, **FIG_6_26), **kwargs})


def test_chart_cycles_needs_a_nonlinear_element():
    with pytest.raises(ValueError, match="non-linear element"):
        ss.stability_chart(TW, x=("V", 1, 10), y=("k", 0, 0.3), cycles=True, e=0.0)
