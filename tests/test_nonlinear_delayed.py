"""Non-linear trailing wheel with the Von Schlippe contact line (shimmy_sym.nonlinear.delayed): the delayed
simulation and the harmonic balance with the delay in the frequency response (issue 18, item 2).

Oracles: the linear Von Schlippe DelayModel (characteristic function and rightmost roots, from the sympy
pipeline - independent of the hand-written transfer of VonSchlippeWheel and of the Runge-Kutta steps), the
existing straight-tangent non-linear model (small contact-length limit), and the two non-linear methods
against each other."""
import math

import numpy as np
import pytest

import shimmy_sym as ss
from shimmy_sym.nonlinear import delayed
from shimmy_sym.nonlinear.delayed import VonSchlippeWheel
from shimmy_sym.nonlinear.parameters import split_parameters

VS = ss.model("trailing_wheel", tyre="von_schlippe")
ST = ss.model("trailing_wheel")
FIG_6_26 = dict(V=6.66, e=0.0, kappa=0.0)      # the non-linear section's case (sigma = 3, a = 1 defaults)
ALPHA_SL = 0.3


def _peaks(s, x):
    """Positions and heights of the local maxima of x (parabola through each sampled maximum)."""
    i = np.nonzero((x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:]))[0] + 1
    y0, y1, y2 = x[i - 1], x[i], x[i + 1]
    d = 0.5 * (y0 - y2) / (y0 - 2 * y1 + y2)
    h = s[1] - s[0]
    return s[i] + d * h, y1 - 0.25 * (y0 - y2) * d


@pytest.mark.parametrize("forces", ["normalised", "string"])
def test_hand_written_transfer_is_the_derived_quasi_polynomial(forces):
    """VonSchlippeWheel.characteristic (written by hand from the equations in the module docstring) and the
    DelayModel's F(p) (sympy pipeline, generated evaluator) agree at random complex points: constant ratio
    (here 1: both are normalised to the leading sigma V^2 p^3), to rounding."""
    model = ss.model("trailing_wheel", tyre="von_schlippe", tyre_forces=forces)
    rng = np.random.default_rng(3)
    for _ in range(4):
        P = dict(V=rng.uniform(0.5, 10), e=rng.uniform(-1, 4), k=rng.uniform(0, 1), kappa=rng.uniform(0, 1),
                 c_psi=rng.uniform(0, 2), a=rng.uniform(0.2, 1.5), sigma=rng.uniform(1, 4))
        if forces == "normalised":
            P["t"] = rng.uniform(0.1, 1)
        w = VonSchlippeWheel.of(model, split_parameters(model, P, memory=True).linear)
        z = rng.uniform(-1, 1, 6) + 1j * rng.uniform(-3, 3, 6)
        ratio = w.characteristic(z) / model.characteristic_function(z, **P)
        assert np.allclose(ratio, ratio[0], rtol=1e-10) and abs(ratio[0] - 1) < 1e-10


def test_linearised_simulation_grows_at_the_rightmost_root():
    """Linear tyre (no alpha_sl), unstable point V = 3, e = 0, k = 0: the yaw peaks grow at Re p and repeat at
    2 pi / Im p of the DelayModel's rightmost root (measured 6e-4 / 5e-4 relative; tolerance 3e-3 for the
    peak fit over 200 a_o)."""
    P = dict(V=3.0, e=0.0, kappa=0.0, k=0.0)
    root = VS.rightmost_roots(**P)[0]
    assert root.real > 0.02                                          # an oscillatory instability
    tr = ss.simulate(VS, 1e-3, 200, n_out=8001, **P)
    s, y = _peaks(tr.s, tr.psi)
    late = s > 40                                                    # past the start-up of the contact line
    growth = np.polyfit(s[late], np.log(y[late]), 1)[0]
    assert growth == pytest.approx(root.real, rel=3e-3)
    assert 2 * math.pi / np.mean(np.diff(s[late])) == pytest.approx(root.imag, rel=3e-3)


def test_the_step_is_converged(monkeypatch):
    """Halving the Runge-Kutta step changes the trajectory by < 1e-8 rad (fourth order with the Hermite
    history): the delayed integration is resolved."""
    P = dict(V=3.0, e=0.0, kappa=0.0, k=0.0, alpha_sl=ALPHA_SL)
    a = ss.simulate(VS, 0.01, 60, n_out=601, **P)
    monkeypatch.setattr(delayed, "DELAY_STEP", delayed.DELAY_STEP / 2)
    b = ss.simulate(VS, 0.01, 60, n_out=601, **P)
    assert np.max(np.abs(a.psi - b.psi)) < 1e-8 and np.max(np.abs(a.psi)) > 0.01


@pytest.mark.slow
@pytest.mark.parametrize("k, tol", [(0.25, 0.01), (0.15, 0.03)])
def test_harmonic_balance_with_delay_vs_delayed_simulation(k, tol):
    """Limit-cycle amplitude: harmonic balance with the delayed transfer vs the delayed simulation (brush tyre,
    alpha_sl = 0.3).  Measured: 0.5 % at k = 0.25, 1.2 % at k = 0.15 (harmonic balance keeps only the first
    harmonic; the difference grows with the amplitude, as for the straight tangent)."""
    hb = ss.limit_cycles(VS, k=k, alpha_sl=ALPHA_SL, **FIG_6_26)
    assert len(hb) == 1 and hb[0].stable
    tr = ss.simulate(VS, 0.01, 3000, k=k, alpha_sl=ALPHA_SL, **FIG_6_26)
    assert tr.amplitude(0.1) == pytest.approx(hb[0].psi_amplitude, rel=tol)
    s, _ = _peaks(tr.s[tr.s > 2500], tr.psi[tr.s > 2500])
    assert 2 * math.pi / np.mean(np.diff(s)) == pytest.approx(hb[0].omega, rel=tol)


@pytest.mark.slow
def test_small_amplitude_limit_is_the_linear_crossing():
    """Near the linear boundary the harmonic-balance cycle is small and its frequency that of the crossing
    root of the DelayModel (k found by bisection on the root's real part)."""
    lo, hi = 0.15, 0.5                       # unstable at k = 0.15, stable at 0.5 (linear VS)
    for _ in range(25):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if VS.rightmost_roots(k=mid, **FIG_6_26)[0].real > 0 else (lo, mid)
    k_crit = 0.5 * (lo + hi)
    cycles = ss.limit_cycles(VS, k=k_crit - 1e-3, alpha_sl=ALPHA_SL, n_grid=40, **FIG_6_26)
    assert len(cycles) == 1 and cycles[0].stable and cycles[0].psi_amplitude < 5e-3
    crossing = VS.rightmost_roots(k=k_crit, **FIG_6_26)[0]
    assert cycles[0].omega == pytest.approx(crossing.imag, rel=2e-3)
    assert ss.limit_cycles(VS, k=k_crit + 1e-3, alpha_sl=ALPHA_SL, n_grid=40, **FIG_6_26) == []


@pytest.mark.slow
def test_small_contact_length_limit_is_the_straight_tangent_model():
    """As a -> 0 the Von Schlippe limit cycle tends to the straight-tangent one (harmonic balance, k = 0.15):
    measured difference -0.56 % at a = 0.2, -0.34 % at 0.1, -0.18 % at 0.05 - first order in a (the
    tangent's contact line differs from the delayed one by O(a) in its slope), so the difference halves
    with a (ratio 1.6 ... 2.4 allowed) and is below 0.3 % at a = 0.05."""
    diff = []
    for a in (0.1, 0.05):
        P = dict(k=0.15, a=a, alpha_sl=ALPHA_SL, n_grid=60, **FIG_6_26)
        vs, st = ss.limit_cycles(VS, **P), ss.limit_cycles(ST, **P)
        assert len(vs) == len(st) == 1
        diff.append(vs[0].psi_amplitude / st[0].psi_amplitude - 1)
        assert vs[0].omega == pytest.approx(st[0].omega, rel=1e-3)
    assert abs(diff[1]) < 3e-3 and 1.6 < diff[0] / diff[1] < 2.4
    # the simulations agree likewise (a = 0.05: Von Schlippe vs the straight-tangent integrator)
    P = dict(k=0.15, a=0.05, alpha_sl=ALPHA_SL, **FIG_6_26)
    vs = ss.simulate(VS, 0.01, 2000, **P).amplitude(0.1)
    st = ss.simulate(ST, 0.01, 2000, **P).amplitude(0.1)
    assert vs == pytest.approx(st, rel=3e-3)


@pytest.mark.parametrize("kwargs, match", [
    (dict(K=0.001), "dry friction"), (dict(friction="tanh"), "friction and epsilon"),
    (dict(epsilon=1e-3), "friction and epsilon"), (dict(distance=1e9), "distance"),
    (dict(psi0=2.0), "psi0"), (dict(n_out=1), "n_out"), (dict(bogus=1.0), "unknown parameter"),
])
def test_simulation_rejects_what_it_cannot_honour(kwargs, match):
    args = dict(psi0=0.01, distance=10.0, V=3.0)
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        ss.simulate(VS, **args)


def test_limits_and_other_memory_tyres():
    with pytest.raises(ValueError, match="Runge-Kutta steps"):
        ss.simulate(VS, 0.01, 9e4, V=3.0, a=0.01)                 # > MAX_DELAY_STEPS
    with pytest.raises(ValueError, match="n_grid"):
        ss.limit_cycles(VS, V=3.0, alpha_sl=ALPHA_SL, n_grid=10 ** 6)
    with pytest.raises(ValueError, match="psi_range"):
        ss.limit_cycles(VS, V=3.0, alpha_sl=ALPHA_SL, psi_range=(0.1, 0.01))
    with pytest.raises(ValueError, match="Von Schlippe"):
        ss.limit_cycles(ss.model("trailing_wheel", tyre="exact_string"), V=3.0, alpha_sl=ALPHA_SL)
    with pytest.raises(ValueError, match="distance"):
        delayed.simulate_delayed(VS, 0.01, -1.0, V=3.0)              # the module's own entry checks too
    assert ss.limit_cycles(VS, V=3.0) == []                        # linear tyre: no limit cycle
    assert ss.simulate(VS, 0.0, 5.0, V=3.0).amplitude() == 0.0     # at rest it stays at rest
