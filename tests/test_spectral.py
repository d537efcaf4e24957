"""Spectral (infinitesimal-generator) discretisation of the memory-tyre models (issue 18, items 1, 2, 5).

Oracles, all independent of the collocation matrix:

* the characteristic function F = Q / p^m as the generated quasi-polynomial evaluates it (its distributed
  form is checked against it with scipy's adaptive quadrature of the kernel integral);
* the roots of :meth:`DelayModel.rightmost_roots` (vectorised Newton from a grid of starts, no matrix);
* the argument-principle count (:meth:`DelayModel.unstable_count`), and the earlier sampling of that count
  kept in ``benchmarks/_delay_baseline.py`` (401 + 121 phase samples per point);
* the straight-tangent model's polynomial eigenvalues (the limit a -> 0 of the Von Schlippe tyre).
"""
from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import example, given, settings, strategies as st

import shimmy_sym as ss
from shimmy_sym.numeric import spectral

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))

TYRES = ("von_schlippe", "exact_string")


@pytest.fixture(scope="module")
def models():
    return {t: ss.model("trailing_wheel", tyre=t) for t in TYRES}


def _setup(m, **params):
    P, _ = m._params_matrix(params)
    c = m.coefficient_arrays(P)
    return P, c, P[:, list(m.parameter_specs).index("a")]


@pytest.mark.parametrize("tyre", TYRES + ("exact_string-string",))
def test_distributed_form_reproduces_F(tyre):
    """b_jk p^k e^{-j tau p} + int w e^{-p theta} equals Q/p^m (scipy quad of the kernel integral)."""
    from scipy.integrate import quad
    name, _, forces = tyre.partition("-")
    m = ss.model("trailing_wheel", tyre=name, tyre_forces=forces or "normalised")
    P, c, a = _setup(m, V=0.7, e=2.0, k=0.1, a=0.8)
    tau = 2 * a
    b, kernel = spectral.characteristic_dde(c, tau, m.p_power)
    assert b.shape[2] - 1 == m.order
    for p in (0.3 + 1.1j, -0.5 + 4.0j, 2.0 + 0.1j):
        val = sum(b[0, j, k] * p ** k * np.exp(-j * tau[0] * p) for j in range(b.shape[1]) for k in range(b.shape[2]))

        def w(th):
            return sum(kernel[0, j - 1, n - 1] * (j * tau[0] - th) ** (n - 1) / math.factorial(n - 1)
                       for j in range(1, b.shape[1]) if th < j * tau[0] for n in range(1, kernel.shape[2] + 1))
        val += quad(lambda t: (w(t) * np.exp(-p * t)).real, 0, tau[0], epsabs=1e-13)[0]
        val += 1j * quad(lambda t: (w(t) * np.exp(-p * t)).imag, 0, tau[0], epsabs=1e-13)[0]
        ref = m.characteristic_function(p, V=0.7, e=2.0, k=0.1, a=0.8)
        assert abs(val - ref) <= 1e-11 * max(1.0, abs(ref))


def test_wrong_p_power_is_refused(models):
    """Q of the exact string has a double zero at 0, not a triple one: the Laurent terms do not cancel."""
    m = models["exact_string"]
    _, c, a = _setup(m, V=1.0, e=3.0)
    with pytest.raises(ValueError, match="no 3-fold zero at p = 0"):
        spectral.characteristic_dde(c, 2 * a, 3)


@pytest.mark.parametrize("tyre", TYRES)
def test_convergence_with_collocation_points(models, tyre):
    """Error at the rightmost roots (Newton-grid reference) falls geometrically with N, to rounding."""
    m = models[tyre]
    kw = dict(V=0.2, e=3.0, k=0.0)
    ref = m.rightmost_roots(**kw)[:2]
    _, c, a = _setup(m, **kw)
    errs = []
    for N in (10, 20, 40):
        ev = spectral.spectral_eigenvalues(c, 2 * a, m.p_power, n_nodes=N)[0][0]
        errs.append(max(np.min(np.abs(ev - r)) for r in ref))
    assert errs[0] > 1e-4                       # N = 10 does not resolve the 8.3/a_o path frequency
    assert errs[1] < 1e-2 * errs[0]            # spectral: each doubling gains orders of magnitude
    assert errs[2] < 1e-10


def test_default_nodes_resolve_the_region(models):
    """With the default N every root of the Newton grid right of Re = -1 is found, refined to 1e-10."""
    for m in models.values():
        for kw in (dict(V=1.0, e=3.0), dict(V=3.0, e=0.5, k=0.3), dict(V=0.3, e=-0.3, k=0.2)):
            res = m.spectral(**kw)
            ref = m.rightmost_roots(**kw)
            ref = ref[ref.real > -0.9]
            for r in ref:
                assert np.min(np.abs(res.roots - r)) < 1e-9 * max(1.0, abs(r))
            assert res.error < 1e-6
            assert res.order == m.order * (res.n_nodes + 1)


@pytest.mark.slow
@settings(max_examples=12, deadline=None)
# issue 30 item 4: a double root at p = 0 (e = -t, k = 0); the argument principle counted 364 where the spectral
# discretisation finds none (F = Q / p^m evaluated directly near 0).  The sigma = 1 variant (a cluster of Newton
# roots within 1e-5 of the double root) is tests/test_robustness_api.py::test_hypothesis_example_with_a_double_root_at_zero
@example(tyre="exact_string", V=1.0, e=-0.5, k=0.0, sigma=4.0, C_gyr=0.0)
@given(tyre=st.sampled_from(TYRES), V=st.floats(0.05, 5.0), e=st.floats(-1.0, 5.0),
       k=st.one_of(st.just(0.0), st.floats(0.0, 1.0)), sigma=st.floats(0.5, 5.0), C_gyr=st.floats(0.0, 0.5))
def test_spectral_roots_against_newton_and_count(models, tyre, V, e, k, sigma, C_gyr):
    """Random configurations: refined spectral roots = Newton-grid roots; RHP count = argument principle."""
    m = models[tyre]
    kw = dict(V=V, e=e, k=k, sigma=sigma, C_gyr=C_gyr)
    res = m.spectral(re_min=-0.5, **kw)        # raises if its RHP count disagrees with the argument principle
    ref = m.rightmost_roots(re_min=-0.5, **kw)
    for r in ref[ref.real > -0.45]:
        assert np.min(np.abs(res.roots - r)) < 1e-8 * max(1.0, abs(r))
    n_rhp = int(np.sum(np.where(res.roots.imag > 0, 2, 1)[res.roots.real > 0]))
    if not np.any(np.abs(res.roots.real) < 1e-6):   # else a root on the axis: the count is not defined
        assert n_rhp == int(m.unstable_count(**kw))


def test_straight_tangent_limit(models):
    """a -> 0: the Von Schlippe roots approach the straight-tangent eigenvalues, the gap shrinking like a^2."""
    vs, tangent = models["von_schlippe"], ss.model("trailing_wheel")
    gaps = []
    for a in (0.1, 0.05, 0.025):
        kw = dict(a=a, sigma=3.0, t=0.5 * a, e=0.5, V=2.0)
        r = vs.spectral(**kw).roots
        q = tangent.eigenvalues(**kw)
        gaps.append(max(np.min(np.abs(r - x)) for x in q[q.imag >= 0]))
    ratios = [gaps[i] / gaps[i + 1] for i in range(2)]
    assert all(3.5 < x < 4.5 for x in ratios), (gaps, ratios)


def test_state_space_eigenvalues_are_the_rightmost_roots(models):
    """eig(A) contains every refined root (time scaling s_ = V p); order d (N + 1); error estimate small."""
    m = models["exact_string"]
    kw = dict(V=1.5, e=1.0, k=0.1)
    sys_ = m.state_space(**kw)
    assert sys_.order == 3 * (sys_.n_nodes + 1) and sys_.A.shape == (sys_.order, sys_.order)
    ev = np.linalg.eigvals(sys_.A)
    ref = m.rightmost_roots(**kw) * 1.5
    for r in ref[ref.real > -1.0]:
        assert np.min(np.abs(ev - r)) <= 10 * sys_.error * max(1.0, abs(r)) + 1e-12
    assert sys_.error < 1e-8
    path = m.state_space(time=False, **kw)
    assert np.allclose(path.A * 1.5, sys_.A)
    with pytest.raises(ValueError, match="inputs must be None"):
        m.state_space(inputs=["6.1"], **kw)


def test_spectral_count_equals_argument_principle_on_a_grid(models):
    """Fig. 6.2 box, k = 0.3, 8 x 8 grid: the matrix's RHP eigenvalues count what the argument principle counts."""
    V, e = np.meshgrid(np.linspace(0.3, 12.0, 8), np.linspace(-1.0, 5.0, 8))
    for m in models.values():
        assert np.array_equal(m.spectral_unstable_count(V=V, e=e, k=0.3), m.unstable_count(V=V, e=e, k=0.3))


def test_fast_count_equals_the_earlier_sampling(models):
    """The interval argument principle counts what the earlier 522-sample one counted (random configurations)."""
    from _delay_baseline import BaselineDelayModel
    rng = np.random.default_rng(18)
    n = 400
    pars = dict(V=rng.uniform(0.05, 5, n), e=rng.uniform(-1, 5, n), k=rng.choice([0, 1], n) * rng.uniform(0, 1, n),
                sigma=rng.uniform(0.5, 5, n), a=rng.uniform(0.2, 2, n), t=rng.uniform(0.1, 1, n),
                C_gyr=rng.choice([0, 1], n) * rng.uniform(0, 0.5, n))
    for tyre, m in models.items():
        old = BaselineDelayModel(m.key)
        assert np.array_equal(m.unstable_count(**pars), old.unstable_count(**pars))


def test_bad_options(models):
    m = models["von_schlippe"]
    with pytest.raises(ValueError, match="re_min must be"):
        m.spectral(re_min=1.0, V=1.0)
    with pytest.raises(ValueError, match="n_nodes must be an integer"):
        m.spectral(n_nodes=3, V=1.0)
    with pytest.raises(ValueError, match="n_roots must be"):
        m.rightmost_batch(n_roots=0, V=1.0)
    with pytest.raises(ValueError, match="takes scalar parameters"):
        m.spectral(V=[1.0, 2.0])


def test_frequency_range_follows_from_the_box(models):
    """omega_max of the default plane bounds the crossing path frequencies of the box: at V_min = 0.02 the
    large-frequency crossing condition gives omega_s = W / V with W = sqrt(b_01 / b_03 V^2) (Fig. 6.2b check)."""
    m = models["von_schlippe"]
    plane = m.boundary_plane(("V", 0.02, 0.3), ("e", 2.0, 4.0), dict(m.parameters, k=0.0))
    c = m.coefficients(V=1.0, e=3.0)
    W = math.sqrt(c[0, 1] / c[0, 3])
    assert plane.omega_max > W / 0.02 and plane.omega_max <= 5000
    # a box at ordinary speeds keeps today's lower limit
    assert m.boundary_plane(("V", 2.0, 20.0), ("e", -1.0, 5.0), dict(m.parameters, k=0.3)).omega_max == 30.0
    with pytest.raises(ValueError, match="MAX_OMEGA"):
        m.boundary_plane(("V", 1e-4, 0.3), ("e", 2.0, 4.0), dict(m.parameters, k=0.0))


@pytest.mark.slow
@pytest.mark.parametrize("tyre", TYRES)
def test_default_tracer_finds_every_crossing_to_low_speed(models, tyre):
    """k = 0, e = 3, V = 0.02-0.3: every change of the root count (fine 1/V grid) is a traced crossing."""
    m = models[tyre]
    curves = ss.trace(m, x=("V", 0.02, 0.3), y=("e", 2.0, 4.0), k=0.0)
    cr = np.sort(np.concatenate([b.crossings("e", 3.0) for b in curves if b.kind == "oscillatory"]))
    inv = np.linspace(1 / 0.3, 1 / 0.02, 20000)
    n = m.unstable_count(V=1 / inv, e=3.0, k=0.0)
    ch = np.nonzero(np.diff(n))[0]
    ref = np.sort(2.0 / (inv[ch] + inv[ch + 1]))
    assert len(cr) == len(ref) > 40
    np.testing.assert_allclose(cr, ref, rtol=2 * (inv[1] - inv[0]) / inv[0])


def test_generic_order_and_two_delays():
    """A fifth-order retarded quasi-polynomial with delays tau and 2 tau (no model behind it, as yaw_lateral with
    a memory tyre will be): every matrix eigenvalue in the resolved disc refines (Newton on F written out here)
    to a root within the discretisation error; Q = p F (p_power 1) gives the same eigenvalues."""
    rng = np.random.default_rng(5)
    b = np.zeros((1, 3, 6))
    b[0, 0] = [2.0, 3.0, 4.0, 3.0, 2.0, 1.0]
    b[0, 1, :5] = 0.4 * rng.normal(size=5)
    b[0, 2, :5] = 0.2 * rng.normal(size=5)
    tau = np.array([0.7])

    def F(p):
        return sum(b[0, j, k] * p ** k * np.exp(-j * tau[0] * p) for j in range(3) for k in range(6))

    def dF(p):
        return sum(b[0, j, k] * (k * p ** (k - 1) - j * tau[0] * p ** k) * np.exp(-j * tau[0] * p)
                   for j in range(3) for k in range(6))

    # N = 24 resolves these roots (|p| < 2 on a delay interval of 1.4); the default N follows the crude root
    # bound (42 here) and would cost more
    ev, N, R = spectral.spectral_eigenvalues(b, tau, 0, n_nodes=24, re_min=-1.0)
    ev = ev[0][(ev[0].real > -1.0) & (np.abs(ev[0]) <= R[0])]
    assert len(ev) == 6
    for z0 in ev:
        z = z0
        for _ in range(30):
            z = z - F(z) / dF(z)
        assert abs(F(z)) < 1e-10 and abs(z - z0) < 1e-8 * max(1.0, abs(z))
    c = np.concatenate([np.zeros((1, 3, 1)), b], axis=2)          # Q = p F
    ev2 = spectral.spectral_eigenvalues(c, tau, 1, n_nodes=N)[0][0]
    assert all(np.min(np.abs(ev2 - z)) < 1e-9 * max(1.0, abs(z)) for z in ev)
