"""Reliability of the non-linear layer (issues #14, #15): nothing silently ignored, bounded work, wrong types
named, result types, and a hypothesis search for inputs that crash, hang or return nonsense."""
import json
import math
import time
from unittest import mock

import numpy as np
import pytest
from hypothesis import event, given, settings, strategies as st

import shimmy_sym as ss
from shimmy_sym import nonlinear as nl
from shimmy_sym.nonlinear import simulation as sim
from shimmy_sym.nonlinear.harmonic_balance import MAX_GRID, LimitCycle
from shimmy_sym.nonlinear.periodic import PeriodicOrbit, periodic_orbit

TW = ss.model("trailing_wheel")
YL = ss.model("yaw_lateral")
BASE = dict(V=6.66, e=0.0, kappa=0.0, alpha_sl=0.3)
FIFTH = dict(V=6.0, c_y=4.0, beta=0.2, e=0.0)


# ----------------------------------------------------------------------------- 1. nothing silently ignored
def test_yaw_lateral_honours_alpha0():
    """The initial slip maps onto the lag state v1 = sigma alpha0: psi leaves 0 (it stayed exactly 0 before)."""
    tr = nl.simulate(YL, 0.0, 50.0, alpha0=0.1, n_out=501, alpha_sl=0.3, **FIFTH)
    assert tr.alpha[0] == pytest.approx(0.1, rel=1e-15) and tr.psi[0] == 0.0
    assert np.max(np.abs(tr.psi)) > 1e-3


def test_yaw_lateral_honours_the_unbalance():
    """A linear tyre from rest: the forced response is proportional to the unbalance and zero without it."""
    p = dict(FIFTH, k=0.5)
    one = nl.simulate(YL, 0.0, 60.0, unbalance=1e-3, wheel_radius=5.0, n_out=601, **p)
    two = nl.simulate(YL, 0.0, 60.0, unbalance=2e-3, wheel_radius=5.0, n_out=601, **p)
    assert np.max(np.abs(one.psi)) > 1e-5
    np.testing.assert_allclose(two.psi, 2 * one.psi, rtol=1e-6, atol=1e-12)
    still = nl.simulate(YL, 0.0, 60.0, n_out=601, **p)
    assert np.all(still.psi == 0.0)


def test_yaw_lateral_friction_acts_like_the_steer_damper_with_cg_offset():
    """With f != 0 the steering friction reaches y'' through f like the damper k: at a large epsilon
    K tanh(psi_s/epsilon) is the viscous k = K/(epsilon V) (before, it acted on psi'' only: 1e-3 off)."""
    P = dict(FIFTH, e=0.1, f=0.3, k=0.05)
    K, eps = 1e-2, 1.0
    a = nl.simulate(YL, 1e-3, 200.0, friction="tanh", epsilon=eps, K=K, n_out=2001, **P)
    b = nl.simulate(YL, 1e-3, 200.0, n_out=2001, **{**P, "k": P["k"] + K / (eps * P["V"])})
    assert np.max(np.abs(a.psi - b.psi)) < 1e-7 * np.max(np.abs(b.psi))
    assert np.max(np.abs(a.y - b.y)) < 1e-7 * np.max(np.abs(b.y))


def test_phi0_must_lie_in_the_clearance():
    p = dict(BASE, k=0.1, K=0.001, delta=0.002)
    with pytest.raises(ValueError, match=r"phi0 = 0.5 is outside the play.*\[0.008, 0.012\]"):
        nl.simulate(TW, 0.01, 50.0, phi0=0.5, **p)
    middle = nl.simulate(TW, 0.01, 50.0, n_out=501, **p)
    contact = nl.simulate(TW, 0.01, 50.0, n_out=501, phi0=0.01 - 0.002, **p)     # used: another motion
    assert not np.array_equal(middle.psi, contact.psi)
    with pytest.raises(ValueError, match="without play .* phi0 must equal psi0"):
        nl.simulate(TW, 0.01, 50.0, phi0=0.02, **dict(BASE, k=0.1))
    with pytest.raises(ValueError, match="phi0 must equal psi0"):
        nl.simulate(YL, 0.01, 10.0, phi0=0.3, **FIFTH)


def test_epsilon_only_with_the_tanh_law():
    with pytest.raises(ValueError, match="epsilon is the regularisation of friction='tanh'"):
        nl.simulate(TW, 0.01, 10.0, epsilon=1e-3, K=0.001, **BASE)
    nl.simulate(TW, 0.01, 10.0, friction="tanh", epsilon=1e-3, K=0.001, n_out=11, **BASE)


def test_unbalance_needs_a_radius_and_the_sweep_rejects_yaw_lateral():
    with pytest.raises(ValueError, match="unbalance needs wheel_radius"):
        nl.simulate(YL, 0.01, 10.0, unbalance=1e-3, **FIFTH)
    with pytest.raises(ValueError, match="unbalance_sweep continues the trailing_wheel"):
        nl.unbalance_sweep(YL, [6.0], 1e-3, 5.0, c_y=4.0)


# ----------------------------------------------------------------------------- 2. bounded work
@pytest.mark.parametrize("kwargs, match", [
    (dict(distance=3e5), r"distance must be in \(0, 100000\] \[a_o\]"),
    (dict(distance=1e9), "distance must be in"),
    (dict(n_out=10 ** 7), r"n_out \(output samples\) must be in \[2, 1000000\]"),
    (dict(psi0=1e300), r"psi0 \(initial yaw angle \[rad\]\) must be in \(-1.5708, 1.5708\)"),
    (dict(epsilon=1e-300, friction="tanh", K=0.001), r"epsilon .* must be in \[1e-08, 1\]"),
    (dict(unbalance=1e-3, wheel_radius=1e-300), "forcing period .* wheel_radius must be >="),
    (dict(dpsi0=1e6), r"dpsi0 .* must be in \[-100, 100\]"),
    (dict(unbalance=1e300, wheel_radius=5.0), r"unbalance .* must be in \[-1, 1\]"),
])
def test_simulation_caps_are_quick_value_errors(kwargs, match):
    args = dict(psi0=0.01, distance=100.0)
    args.update(kwargs)
    t0 = time.perf_counter()
    with pytest.raises(ValueError, match=match):
        nl.simulate(TW, **args, k=0.1, **BASE)
    assert time.perf_counter() - t0 < 2.0


def test_integration_work_is_bounded():
    """A fast system (c_psi = 1e6: path frequency ~150/a_o) stops at MAX_RHS_EVALUATIONS with a ValueError."""
    with mock.patch.object(sim, "MAX_RHS_EVALUATIONS", 20000):
        for friction in ("event", "tanh"):
            with pytest.raises(ValueError, match="MAX_RHS_EVALUATIONS = 20000 evaluations"):
                nl.simulate(TW, 0.01, 1e5, n_out=1001, friction=friction, K=0.001, c_psi=1e6, **BASE)
        with pytest.raises(ValueError, match="MAX_RHS_EVALUATIONS"):
            nl.simulate(YL, 0.01, 1e5, n_out=1001, c_psi=1e4, **FIFTH)


def test_limit_cycle_grid_is_capped():
    t0 = time.perf_counter()
    with pytest.raises(ValueError, match=r"n_grid .* must be in \[2, 10000\]"):
        nl.limit_cycles(TW, n_grid=10 ** 6, k=0.1, **BASE)
    with pytest.raises(ValueError, match=r"n_grid .*MAX_GRID_FIFTH.* must be in \[2, 1000\]"):
        nl.limit_cycles(YL, n_grid=10 ** 4, alpha_sl=0.3, **FIFTH)
    with pytest.raises(ValueError, match="PSI_RANGE_LIMITS"):
        nl.limit_cycles(TW, psi_range=(1e-4, 10.0), k=0.1, **BASE)
    assert time.perf_counter() - t0 < 2.0 and MAX_GRID == 10_000


def test_sweeps_are_capped():
    with pytest.raises(ValueError, match="MAX_SWEEP_POINTS"):
        nl.initial_condition_sweep(TW, np.full(sim.MAX_SWEEP_POINTS + 1, 0.01), 10.0, **BASE)
    with pytest.raises(ValueError, match="MAX_SWEEP_POINTS"):
        nl.unbalance_sweep(TW, np.full(sim.MAX_SWEEP_POINTS + 1, 6.0), 1e-3, 5.0)


# ----------------------------------------------------------------------------- 3. wrong types named
@pytest.mark.parametrize("call, exc, match", [
    (lambda: nl.limit_cycles(TW, V=6.66, alpha_sl="0.3"), TypeError, "alpha_sl"),
    (lambda: nl.limit_cycles(TW, V=6.66, K=None), TypeError, "K "),
    (lambda: nl.limit_cycles(TW, V=6.66, delta=float("inf"), K=0.1), ValueError, "delta"),
    (lambda: nl.limit_cycles(TW, V=6.66, n_grid=50.0), TypeError, "n_grid"),
    (lambda: nl.limit_cycles(TW, V=6.66, psi_range="ab"), TypeError, "psi_range"),
    (lambda: nl.limit_cycles(TW, V=6.66, psi_range=(float("nan"), 1.0)), ValueError, r"psi_range\[0\]"),
    (lambda: nl.limit_cycles("trailing_wheel", V=6.66), TypeError, "model must be a model object"),
    (lambda: nl.limit_cycles(TW, V=6.66, characteristic=None), TypeError, "characteristic"),
    (lambda: nl.simulate(TW, 0.01, "a", V=6.66), TypeError, "distance"),
    (lambda: nl.simulate(TW, 0.01, 10.0, n_out=0, V=6.66), ValueError, "n_out"),
    (lambda: nl.simulate(TW, float("nan"), 10.0, V=6.66), ValueError, "psi0"),
    (lambda: nl.simulate(TW, 0.01, float("inf"), V=6.66), ValueError, "distance"),
    (lambda: nl.simulate(TW, 0.01, 10.0, alpha0=float("nan"), V=6.66), ValueError, "alpha0"),
    (lambda: nl.simulate(TW, 0.01, 10.0, friction=1, V=6.66), TypeError, "friction"),
    (lambda: nl.simulate(TW, 0.01, 10.0, unbalance="big", wheel_radius=5.0, V=6.66), TypeError, "unbalance"),
    (lambda: nl.simulate(TW, 0.01, 10.0, unbalance=1e-3, wheel_radius=float("nan"), V=6.66), ValueError,
     "wheel_radius"),
    (lambda: nl.simulate(TW, 0.01, 10.0, V=6.66, K=None), TypeError, "K "),
    (lambda: nl.simulate("yaw_lateral", 0.01, 10.0, V=6.0), TypeError, "model must be a model object"),
    (lambda: nl.simulate(TW, True, 10.0, V=6.66), TypeError, "psi0"),
    (lambda: nl.simulate(TW, 0.01, 10.0, V=1e-300), ValueError, "MIN_POSITIVE"),
    (lambda: nl.simulate(TW, 0.01, 10.0, V=6.66, c_psi=1e300), ValueError, "MAX_MAGNITUDE"),
    (lambda: nl.initial_condition_sweep(TW, "0.1", 10.0, V=6.66), TypeError, "psi0_values"),
    (lambda: nl.describing_friction(0.1, 0.2, "5", 0.01), TypeError, "V must be"),
    (lambda: nl.tyre_force("x", 0.3), TypeError, "alpha"),
    (lambda: periodic_orbit(TW, guess=3.0, V=6.66, k=0.15, alpha_sl=0.3), TypeError, "guess"),
    (lambda: periodic_orbit(TW, epsilon=float("nan"), V=6.66, k=0.15, alpha_sl=0.3), ValueError, "epsilon"),
])
def test_wrong_types_and_values_name_the_argument(call, exc, match):
    with pytest.raises(exc, match=match):
        call()


# ----------------------------------------------------------------------------- 4. result types
def test_limit_cycle_is_a_result_type_with_item_access_kept():
    cycles = nl.limit_cycles(TW, k=0.1, K=0.001, delta=0.002, **BASE)
    assert [type(c) for c in cycles] == [LimitCycle] * 3
    c = cycles[1]
    assert c["psi_amplitude"] == c.psi_amplitude and c["stable"] is c.stable is False
    assert set(c) == set(c.keys()) == {"psi_amplitude", "alpha_amplitude", "omega", "stable", "dH2"}
    d = c.to_dict()
    assert d == dict(c) and c == d and all(type(v) in (float, bool) for v in d.values())
    json.dumps([x.to_dict() for x in cycles])
    assert "np.float64" not in repr(cycles) and repr(c).startswith("LimitCycle(psi_amplitude=0.0")
    with pytest.raises(KeyError):
        c["nope"]
    with pytest.raises(AttributeError):
        c.stable = True                                  # frozen


def test_periodic_orbit_and_trajectory_reprs():
    o = periodic_orbit(TW, k=0.15, **BASE)
    assert isinstance(o, PeriodicOrbit) and o["psi_amplitude"] == o.psi_amplitude and o.get("value") is None
    assert type(o.omega) is float and type(o.to_dict()["multipliers"]) is list
    assert "np.float64" not in repr(o) and "PeriodicOrbit(psi_amplitude=0.07" in repr(o)
    tr = nl.simulate(TW, 0.01, 50.0, n_out=101, k=0.2, **BASE)
    r = repr(tr)
    assert r.startswith("Trajectory(101 samples, s = 0..50") and "np.float64" not in r and len(r) < 300


# ----------------------------------------------------------------------------- 5. hypothesis
HOSTILE = st.sampled_from([float("nan"), float("inf"), -float("inf"), 1e300, -1e300, 1e-300, -1e-300, 0.0, -1.0, 0,
                           10 ** 9, 2.5, True, None, "0.3", [0.1], (), np.float64(0.2), np.array([0.1, 0.2])])
ALLOWED = (TypeError, ValueError)


@st.composite
def _arguments(draw, valid):
    """Valid arguments with up to three of them replaced by hostile values (NaN, inf, huge, tiny, negative,
    wrong types), so that both the checks and the computations behind them are exercised."""
    args = {name: draw(strategy) for name, strategy in valid.items()}
    for name in draw(st.lists(st.sampled_from(sorted(valid)), max_size=3, unique=True)):
        args[name] = draw(st.one_of(HOSTILE, st.floats(allow_nan=True, allow_infinity=True)))
    return args


def _check_cycles(cycles, lo, hi):
    amps = [c.psi_amplitude for c in cycles]
    assert all(isinstance(c, LimitCycle) for c in cycles)
    assert all(math.isfinite(a) and lo <= a <= hi for a in amps) and amps == sorted(amps)
    assert all(math.isfinite(c.omega) and c.omega > 0 and math.isfinite(c.alpha_amplitude) and c.alpha_amplitude > 0
               for c in cycles)
    stab = [c.stable for c in cycles]
    assert all(a != b for a, b in zip(stab, stab[1:])), stab       # stable and unstable alternate


LIMIT_CYCLE_ARGS = dict(k=st.floats(0.0, 0.5), alpha_sl=st.floats(0.05, 1.0), K=st.floats(0.0, 0.01),
                        delta=st.floats(0.0, 0.01), V=st.floats(1.0, 20.0), c_psi=st.floats(0.0, 1.0),
                        lo=st.floats(1e-5, 1e-2), hi=st.floats(0.05, 1.5), n_grid=st.integers(2, 60),
                        characteristic=st.sampled_from(["brush", "smooth"]))


@settings(max_examples=80, deadline=None)
@given(args=_arguments(LIMIT_CYCLE_ARGS))
def test_limit_cycles_robust(args):
    a = dict(args)
    lo, hi = a.pop("lo"), a.pop("hi")
    try:
        cycles = nl.limit_cycles(TW, psi_range=(lo, hi), e=0.0, **a)
    except ALLOWED as exc:
        event(f"rejected ({type(exc).__name__})")
        return
    event(f"{len(cycles)} limit cycles")
    _check_cycles(cycles, lo, hi)


SIMULATE_ARGS = dict(psi0=st.floats(-0.3, 0.3), distance=st.floats(0.5, 30.0), dpsi0=st.floats(-0.1, 0.1),
                     alpha0=st.floats(-0.3, 0.3), friction=st.sampled_from(["event", "tanh"]),
                     epsilon=st.floats(1e-4, 1e-1), n_out=st.integers(50, 300), unbalance=st.floats(-1e-2, 1e-2),
                     wheel_radius=st.floats(1.0, 10.0), K=st.floats(0.0, 0.01), delta=st.floats(0.0, 0.005),
                     alpha_sl=st.floats(0.05, 1.0), V=st.floats(1.0, 20.0), k=st.floats(0.0, 0.5),
                     phi0=st.floats(-1.0, 1.0))


def _consistent(draw_args):
    """Valid draws made consistent (epsilon and no play with the tanh law, play with friction, phi0 in the play);
    the hostile replacements are kept as drawn."""
    a = dict(draw_args)
    valid = {name: isinstance(v, float) and name in SIMULATE_ARGS for name, v in a.items()}
    law = a["friction"] if isinstance(a["friction"], str) else None      # a hostile law (e.g. an array) stays
    if law == "event" and valid["epsilon"]:
        a.pop("epsilon")
    if law == "tanh" and valid["delta"]:
        a["delta"] = 0.0
    if valid["delta"] and valid["K"] and a["delta"] > 0 and a["K"] == 0:
        a["K"] = 1e-3
    if valid["phi0"]:
        if valid["psi0"] and valid["delta"]:
            a["phi0"] = a["psi0"] + a["phi0"] * a["delta"]         # within the play
        else:
            a.pop("phi0")
    return a


@settings(max_examples=80, deadline=None)
@given(args=_arguments(SIMULATE_ARGS))
def test_simulate_robust(args):
    kw = _consistent(args)
    psi0, distance = kw.pop("psi0"), kw.pop("distance")
    with mock.patch.object(sim, "MAX_RHS_EVALUATIONS", 200000):      # a bounded example even if fast or stiff
        try:
            tr = nl.simulate(TW, psi0, distance, **kw)
        except ALLOWED as exc:
            event(f"rejected ({type(exc).__name__})")
            return
    event(f"simulated ({'modes ' + ', '.join(sorted(set(tr.mode)))})")
    assert tr.s[0] == 0.0 and tr.s[-1] == pytest.approx(float(distance), rel=1e-12) and len(tr.s) == kw["n_out"]
    for arr in (tr.psi, tr.dpsi, tr.alpha, tr.friction):
        assert arr.shape == tr.s.shape and np.all(np.isfinite(arr))
    assert np.all(np.diff(tr.s) > 0)


FIFTH_ARGS = dict(psi0=st.floats(-0.3, 0.3), distance=st.floats(0.5, 10.0), alpha0=st.floats(-0.3, 0.3),
                  unbalance=st.floats(-1e-2, 1e-2), K=st.floats(0.0, 0.01), alpha_sl=st.floats(0.05, 1.0),
                  n_grid=st.integers(2, 12))


@pytest.mark.slow
@settings(max_examples=15, deadline=None)
@given(args=_arguments(FIFTH_ARGS))
def test_fifth_order_robust(args):
    a = dict(args)
    n_grid = a.pop("n_grid")
    with mock.patch.object(sim, "MAX_RHS_EVALUATIONS", 20000):
        try:
            tr = nl.simulate(YL, a["psi0"], a["distance"], alpha0=a["alpha0"], unbalance=a["unbalance"],
                             wheel_radius=5.0, K=a["K"], friction="tanh", alpha_sl=a["alpha_sl"], n_out=51, **FIFTH)
        except ALLOWED:
            pass
        else:
            assert np.all(np.isfinite(tr.psi)) and np.all(np.isfinite(tr.y)) and len(tr.s) == 51
    try:
        cycles = nl.limit_cycles(YL, n_grid=n_grid, alpha_sl=a["alpha_sl"], K=a["K"], **FIFTH)
    except ALLOWED:
        return
    _check_cycles(cycles, 1e-4, 1.0)


# ----------------------------------------------------------------------------- issue 30
@pytest.mark.parametrize("call", [
    lambda: nl.continue_cycles(TW, ("k", 0.02, 0.32), V=6.66, e=0.0),
    lambda: nl.continue_cycles(TW, ("k", 0.02, 0.32), start=0.27544, V=6.66, e=0.0),
    lambda: nl.continue_cycles(TW, ("V", 1.0, 10.0), e=0.0, k=0.1, K=0.0),
    lambda: nl.cycle_folds(TW, ("k", 0.02, 0.32), ("V", 5.0, 8.0), e=0.0),
], ids=["hopf-start", "value-start", "K=0", "folds"])
def test_cycles_of_the_linear_model_are_refused(call):
    """Item 5: without alpha_sl or K > 0 the equations are linear: no isolated cycle (limit_cycles finds none);
    the continuation used to return 57 'cycles' at k = 0.27544 with >= 5 'folds' and random stability flags."""
    assert nl.limit_cycles(TW, V=6.66, e=0.0, k=0.27544) == []          # the independent verdict
    with pytest.raises(ValueError, match="non-linear element"):
        call()


def test_cycles_with_a_continued_nonlinear_element_are_not_refused_up_front():
    """Continuing K itself (from 0) or giving alpha_sl passes the check (the message is not over-eager)."""
    from shimmy_sym.nonlinear.cycles import _refuse_linear
    _refuse_linear({"V": 6.66}, ("K", "k"))
    _refuse_linear({"alpha_sl": 0.3}, ("k", "V"))
    _refuse_linear({"K": 0.01}, ("k", "V"))
    with pytest.raises(ValueError, match="non-linear element"):
        _refuse_linear({"K": 0}, ("k", "V"))
