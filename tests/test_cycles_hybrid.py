"""Cycles with exact dry friction and play: continue_cycles(method="hybrid") (issue 16 item 3, event-segmented
shooting on the return map of the event simulation, shimmy_sym.nonlinear.hybrid).

Oracles independent of the return map's Newton/continuation: the long-time event simulation
(:func:`simulate`, friction="event": its settled amplitude, its period from zero crossings and the decay of its
peaks towards the cycle), harmonic balance (describing functions (6.84)-(6.91) and its fold dH_2/dpsi_o = 0),
and the tanh-regularised smooth shooting (CVODES) as epsilon -> 0.
"""
from __future__ import annotations

import numpy as np
import pytest

import shimmy_sym as ss
from shimmy_sym import nonlinear as nl

TW = ss.model("trailing_wheel")
FIG_6_26 = dict(V=6.66, e=0.0, kappa=0.0, alpha_sl=0.3)   # text's V, sigma, e, kappa*; alpha_sl chosen (book)
FRICTION = dict(FIG_6_26, K=0.001)                        # Fig. 6.26 middle panel (K chosen, book/sec_6_5.py)
PLAY = dict(FRICTION, delta=0.002)                        # Fig. 6.26 right panel / Fig. 6.28


def _zero_crossings(tr):
    """Upward zero crossings of psi by linear interpolation between samples."""
    i = np.nonzero((tr.psi[:-1] < 0) & (tr.psi[1:] >= 0))[0]
    return tr.s[i] - tr.psi[i] * (tr.s[i + 1] - tr.s[i]) / (tr.psi[i + 1] - tr.psi[i])


@pytest.mark.slow
def test_hybrid_cycle_is_the_settled_event_simulation():
    """k = 0.1, K = 0.001: the hybrid cycle's amplitude and period equal those of the event simulation settled
    over 1500 a_o (16 periods; multiplier ~0.47 per period: settled to ~1e-5), and the simulation's peaks approach
    the cycle by the hybrid's non-trivial Floquet multiplier per period."""
    b = nl.continue_cycles(TW, ("k", 0.1, 0.2), start=0.1, method="hybrid", max_steps=1, **FRICTION)
    assert b.method == "hybrid" and b.parameter[0] == 0.1 and b.stable[0]
    tr = nl.simulate(TW, 0.15, 1500, n_out=40001, k=0.1, **FRICTION)
    # samples 0.0375 a_o apart on a period of ~92 a_o: the sampled peak is low by < (2 pi 0.0375 / 92)^2 / 8 ~ 1e-6
    assert b.amplitude[0] == pytest.approx(tr.amplitude(0.2), rel=2e-5)
    zc = _zero_crossings(tr)
    assert b.period[0] == pytest.approx(np.mean(np.diff(zc[-4:])), rel=1e-5)
    # decay of the peaks: (A_n+1 - A*) / (A_n - A*) -> the multiplier (periods 3-6: deviations 1e-2 ... 1e-3 of
    # A*, so the ratio holds to a few per cent)
    peaks = np.array([tr.psi[(tr.s >= a) & (tr.s < c)].max() for a, c in zip(zc[:-1], zc[1:])])
    ratio = np.diff(peaks[2:7] - b.amplitude[0])[1:] / np.diff(peaks[2:7] - b.amplitude[0])[:-1]
    m = np.max(np.abs(b.multipliers[0][1:]))
    assert ratio == pytest.approx(np.full(len(ratio), m), rel=0.05)
    # one period of the orbit from the section is the cycle (orbit(i) re-simulates it)
    o = b.orbit(0)
    assert o.psi[-1] == pytest.approx(0.0, abs=1e-7) and o.dpsi[-1] == pytest.approx(b.section[0, 0], rel=1e-5)


@pytest.mark.parametrize("kwargs, exc, match", [
    (dict(start=0.1, epsilon=1e-4), ValueError, "epsilon"),
    (dict(start=None), ValueError, "start="),
    (dict(start="0.1"), TypeError, "start"),
    (dict(start=0.5), ValueError, "start"),
    (dict(start=0.1, method="smooth"), ValueError, "method"),
    (dict(start=0.1, K=0.0), ValueError, "K > 0"),
    (dict(start=0.1, rtol=1e-3), ValueError, "rtol"),
    (dict(start=nl.LimitCycle(0.05, 0.01, 0.07, True, 1.0)), ValueError, "k="),
])
def test_hybrid_bad_input(kwargs, exc, match):
    kw = {"method": "hybrid", **FRICTION, **kwargs}
    with pytest.raises(exc, match=match):
        nl.continue_cycles(TW, ("k", 0.02, 0.32), **kw)


@pytest.fixture(scope="module")
def hybrid_friction_branch():
    """Fig. 6.26 middle by hybrid shooting, from k = 0.02 through the fold back to k = 0.02 (~5 s)."""
    return nl.continue_cycles(TW, ("k", 0.02, 0.32), start=0.02, method="hybrid", max_step=0.15, **FRICTION)


@pytest.mark.slow
def test_hybrid_fold_vs_harmonic_balance_and_tanh_limit(hybrid_friction_branch):
    """The fold of the exact law against harmonic balance's fold (dH_2/dpsi_o = 0) and against the tanh branches
    as epsilon -> 0.  Measured: hybrid k = 0.14657, psi_o = 0.03255; tanh epsilon = 1e-3: dk = 4.5e-3,
    1e-4: dk = 3e-5 (O(epsilon)); harmonic balance: see the assertion's message."""
    b = hybrid_friction_branch
    assert len(b.folds) == 1 and b.parameter[-1] == pytest.approx(0.02, abs=1e-12)
    f = b.folds[0]
    i = f.index
    assert b.stable[i - 1] and not b.stable[i + 1]
    assert abs(abs(b.multipliers[i][1]) - 1) < 1e-3       # a multiplier through +1 at the fold (FD Jacobian)
    hb = nl.harmonic_balance_folds(TW, ("k", 0.1, 0.2), n=11, **FRICTION)
    # the describing function is a first-harmonic approximation: 2 % in k (as the book's Fig. 6.26 check)
    assert f.parameter == pytest.approx(hb[0][0], rel=0.02), (f.parameter, hb)
    dk = [abs(nl.continue_cycles(TW, ("k", 0.02, 0.32), start=0.02, epsilon=eps, **FRICTION).folds[0].parameter
              - f.parameter) for eps in (1e-3, 1e-4)]
    # epsilon 10x smaller: the tanh fold is at least 10x closer (first order in epsilon or better)
    assert dk[1] < 0.1 * dk[0] and dk[1] < 1e-3 * f.parameter, dk


@pytest.mark.slow
def test_play_branch_two_folds_three_cycles_and_simulation():
    """Fig. 6.26 right / Fig. 6.28 (delta = 0.002): the branch from the large stable cycle at k = 0.02 folds
    twice (large stable -> unstable -> small stable): three cycles between the folds, as harmonic balance's
    case 2; the small stable cycle is the event simulation's settled motion."""
    b = nl.continue_cycles(TW, ("k", 0.02, 0.32), start=0.02, method="hybrid", max_step=0.15, **PLAY)
    assert len(b.folds) == 2
    lo_fold, hi_fold = sorted(f.parameter for f in b.folds)
    k = 0.5 * (lo_fold + b.parameter[-1]) if b.parameter[-1] > lo_fold else None
    assert k is not None
    cyc = b.amplitudes_at(k)
    assert [st for _, st in cyc] == [True, False, True]
    assert len(nl.limit_cycles(TW, k=k, **PLAY)) == 3
    # harmonic balance vs hybrid at k = 0.1 (Fig. 6.28): the unstable and the large cycle within 5 % (first-harmonic
    # approximation; measured 1.2 % and 2.4 %).  Harmonic balance's small stable cycle there (0.0028 < 2 delta)
    # is not on the hybrid branch, which ends where the small cycle's amplitude reaches 2 delta (see the docs)
    hb = nl.limit_cycles(TW, k=0.1, **PLAY)
    at = b.amplitudes_at(0.1)
    assert [st for _, st in at] == [False, True] and [c.stable for c in hb] == [True, False, True]
    for (a, _), c in zip(at, hb[1:]):
        assert a == pytest.approx(c.psi_amplitude, rel=0.05)
    # the last point (small stable cycle): event simulation from near it settles onto it (multiplier ~0.86)
    j = len(b) - 1
    tr = nl.simulate(TW, float(b.amplitude[j]), 8000, n_out=80001, k=float(b.parameter[j]), **PLAY)
    assert tr.amplitude(0.1) == pytest.approx(b.amplitude[j], rel=1e-3)
    assert np.mean(np.diff(_zero_crossings(tr)[-5:])) == pytest.approx(b.period[j], rel=1e-3)


def test_event_return_map_bad_input():
    m = nl.simulation.EventReturnMap(TW, k=0.1, **FRICTION)
    with pytest.raises(ValueError, match="mode"):
        m([0.006, -0.02], "stick")
    with pytest.raises(ValueError, match="section coordinates"):
        m([0.006, -0.02, 0.0], "slide+")
    with pytest.raises(ValueError, match="max_distance"):
        m([0.006, -0.02], "slide+", max_distance=-1.0)
    with pytest.raises(ValueError, match="rtol"):
        nl.simulation.EventReturnMap(TW, rtol=0.1, k=0.1, **FRICTION)
    assert m([-0.006, -0.02], "slide+") is None          # psi' < 0: not on the section's side


def test_hybrid_multipliers_are_the_eigenvalues_of_the_return_map_derivative():
    """k = 0.1, K = 0.001 (quick): the cycle's non-trivial Floquet multipliers equal the eigenvalues of the
    return map's derivative at its fixed point, taken here by central differences of EventReturnMap itself
    (independent of continue_cycles' forward-difference Jacobian and its Newton iteration).  Measured 0.4711
    and ~1e-8; the difference steps' error is O(rtol / h) ~ 1e-5."""
    b = nl.continue_cycles(TW, ("k", 0.1, 0.2), start=0.1, method="hybrid", max_steps=1, **FRICTION)
    P = nl.simulation.EventReturnMap(TW, k=0.1, **FRICTION)
    y = np.asarray(b.section[0][:2], float)
    back = P(y, "slide+")
    assert back[1] == "slide+" and np.allclose(back[0], y, rtol=1e-7, atol=1e-10)     # a fixed point
    D = np.empty((2, 2))
    for i in range(2):
        h = 1e-5 * max(abs(y[i]), 1e-3)
        up, down = P(y + h * np.eye(2)[i], "slide+"), P(y - h * np.eye(2)[i], "slide+")
        D[:, i] = (up[0] - down[0]) / (2 * h)
    want = np.sort(np.abs(np.linalg.eigvals(D)))
    got = np.sort(np.abs(b.multipliers[0][1:]))
    assert got[-1] == pytest.approx(want[-1], rel=1e-3) and got[0] == pytest.approx(want[0], abs=1e-3)
    assert 0.3 < want[-1] < 0.7                                    # a stable cycle, multiplier ~0.47


def test_play_return_map_is_the_event_simulation_from_the_section():
    """delta = 0.002 (quick): one return of the section map from the play cycle's section point (sliding, the
    friction element trailing the wheel by the clearance: phi = -delta at psi = 0) equals the event simulation
    started there - the distance to the next upward zero crossing and psi', alpha' at it (samples 0.005 a_o
    apart, linear interpolation of the crossing: ~1e-5)."""
    b = nl.continue_cycles(TW, ("k", 0.1, 0.2), start=0.1, method="hybrid", max_steps=1, **PLAY)
    P = nl.simulation.EventReturnMap(TW, k=0.1, **PLAY)
    y = np.asarray(b.section[0][:2], float)
    y1, mode, T, hi, lo = P(y, "slide+")
    tr = nl.simulate(TW, 0.0, 1.1 * T, dpsi0=float(y[0]), alpha0=float(y[1]), phi0=-PLAY["delta"],
                     n_out=int(1.1 * T / 0.005) + 1, k=0.1, **PLAY)
    up = _zero_crossings(tr)
    up = up[up > 0.5 * T]
    assert up.size == 1 and up[0] == pytest.approx(T, rel=1e-5)
    assert np.interp(up[0], tr.s, tr.dpsi) == pytest.approx(y1[0], rel=1e-3)
    assert tr.psi.max() == pytest.approx(hi, rel=1e-4) and tr.psi.min() == pytest.approx(lo, rel=1e-4)
