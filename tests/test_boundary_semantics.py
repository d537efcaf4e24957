"""A point exactly on a stability boundary is not stable (issue 19, item 3).

The parameter values are chosen so that the boundary function is exactly zero in floating point (binary
fractions whose products are exact), and the test first checks that the evaluator indeed returns 0.0
there - otherwise the point would not be *on* the boundary and the test would prove nothing.
"""
import numpy as np
import pytest

import shimmy_sym as ss
from shimmy_sym.numeric.polynomial import _routh_stable

UNDAMPED = dict(a=1.0, sigma=3.0, t=0.5, k=0.0, kappa=0.0, c_psi=0.0)


@pytest.mark.parametrize("V", [0.5, 2.0, 8.0])
def test_on_the_6_20_line_e_equals_sigma_plus_a(V):
    """(6.20): undamped, the oscillatory boundary is e = sigma + a = 4 at every speed.  There
    a_0 = sigma V^2, a_1 = V^2, a_2 = (e + t)(e - a) = 13.5, a_3 = e + t = 4.5: H_2 = 13.5 V^2 - 3 V^2 4.5 = 0
    exactly for V a power of two times a small integer."""
    m = ss.model("trailing_wheel")
    a = m.coefficients(e=4.0, V=V, **UNDAMPED)
    np.testing.assert_array_equal(a, [3 * V**2, V**2, 13.5, 4.5])     # (6.13) with k = kappa = c_psi = 0
    H = m.hurwitz(e=4.0, V=V, **UNDAMPED)
    assert H[1] == 0.0
    assert not m.is_stable(e=4.0, V=V, **UNDAMPED)
    # the line is a boundary: stable just outside (e > sigma + a), unstable just inside
    assert m.is_stable(e=4.0 + 1e-6, V=V, **UNDAMPED)
    assert not m.is_stable(e=4.0 - 1e-6, V=V, **UNDAMPED)
    # a neutral pair on the imaginary axis (omega_s^2 = a_3/a_1 (6.22)), none to the right
    roots = m.eigenvalues(e=4.0, V=V, **UNDAMPED)
    assert np.max(roots.real) == pytest.approx(0.0, abs=1e-12)
    pairs, real = m.unstable_modes(e=4.0, V=V, **UNDAMPED)
    assert pairs == 0 and real == 0


@pytest.mark.parametrize("V", [0.5, 2.0, 8.0])
def test_on_the_6_20_line_e_equals_minus_t(V):
    """(6.20)/(6.18): e = -t makes a_3 = e + t = 0 (a root at p = 0) and with it a_2 = 0 and H_2 = 0."""
    m = ss.model("trailing_wheel")
    a = m.coefficients(e=-0.5, V=V, **UNDAMPED)
    assert a[3] == 0.0 and a[2] == 0.0
    assert not m.is_stable(e=-0.5, V=V, **UNDAMPED)
    assert not m.is_stable(e=-0.5 - 1e-6, V=V, **UNDAMPED)    # divergent beyond


@pytest.mark.parametrize("k", [0.1, 0.5])
def test_on_a_n_equals_zero_with_damping(k):
    """(6.18): a_3 = e + t + c_psi = 0 at e = -(t + c_psi) = -0.75 (exact in binary).  With damping the other
    conditions hold there (stable just to the right), so only a_n = 0 decides - and a root p = 0 is not
    asymptotically stable."""
    m = ss.model("trailing_wheel")
    p = dict(a=1.0, sigma=3.0, t=0.5, k=k, kappa=0.25, c_psi=0.25, V=2.0)
    a = m.coefficients(e=-0.75, **p)
    assert a[3] == 0.0
    assert np.all(a[:3] > 0)
    assert m.hurwitz(e=-0.75, **p)[2] == 0.0                 # H_3 = a_3 H_2
    assert not m.is_stable(e=-0.75, **p)
    assert m.is_stable(e=-0.75 + 1e-6, **p)
    assert not m.is_stable(e=-0.75 - 1e-6, **p)
    assert np.min(np.abs(m.eigenvalues(e=-0.75, **p))) == pytest.approx(0.0, abs=1e-12)


def test_rigid_wheel_on_6_34_and_6_32():
    """(6.34) undamped: H_2 = e V (m_B c_psi - I* c_y) = 0 at m_B c_psi = I* c_y (I* = 2, c_y = 3, m_B = 3,
    c_psi = 2, e = 0.5, V = 2: a = [2.75, 3, 2.75, 3], H_2 = 3 * 2.75 - 2.75 * 3 = 0 exactly); (6.32):
    e = 0 makes a_3 = c_y e V = 0."""
    m = ss.model("rigid_wheel")
    p = dict(I_star=2.0, m_B=3.0, e=0.5, V=2.0, k=0.0, c_psi=2.0, c_y=3.0)
    np.testing.assert_array_equal(m.coefficients(**p), [2.75, 3.0, 2.75, 3.0])
    assert m.hurwitz(**p)[1] == 0.0
    assert not m.is_stable(**p)
    assert m.is_stable(**{**p, "c_psi": 2.0 + 1e-6})          # m_B c_psi > I* c_y: stable (6.34)
    assert not m.is_stable(**{**p, "c_psi": 2.0 - 1e-6})
    q = {**p, "e": 0.0, "k": 1.0}
    assert m.coefficients(**q)[3] == 0.0 and not m.is_stable(**q)


def test_boundary_points_in_a_broadcast_grid():
    """The strict verdict holds element-wise in arrays too (the chart's grids hit the lines exactly)."""
    m = ss.model("trailing_wheel")
    e = np.array([-0.5, 4.0, 4.25, 2.0])
    st = m.is_stable(e=e[:, None], V=np.array([0.5, 2.0, 8.0]), **UNDAMPED)
    assert st.shape == (4, 3)
    assert not st[:2].any() and st[2].all() and not st[3].any()


@pytest.mark.parametrize("coeffs", [[12.0, 4.0, 13.5, 4.5], [1.0, 1.0, 1.0, 1.0], [1.0, 2.0, 3.0, 0.0],
                                    [1.0, 0.0, 1.0, 0.0, 0.25]])
def test_routh_fallback_is_strict_too(coeffs):
    """The Routh path (used where the minors under/overflow) is strict as well: a zero in the first column
    (a root on the imaginary axis: H_2 = 0, a_n = 0, a_1 = 0) is not stable."""
    assert not _routh_stable(np.array([coeffs]))[0]
    assert _routh_stable(np.array([[1.0, 3.0, 3.0, 1.0]]))[0]     # (p + 1)^3: stable


def test_d_subdivision_finds_the_high_frequency_boundaries_at_low_speed():
    """Text under (6.21): at low speed and low damping the Von Schlippe tyre gives alternating stable and
    unstable ranges (Stepan 1997), with path frequencies up to ~13 here.  Every change of the verdict of the
    argument-principle count (is_stable on a fine e grid, independent of the tracer) must be a traced
    crossing with the stability flag, within half the grid spacing.  (Kills a frequency range cut short.)"""
    from shimmy_sym.stability.dsubdivision import trace_delay
    vs = ss.model("trailing_wheel", tyre="von_schlippe")
    curves = trace_delay(vs, x=("V", 0.1, 0.4), y=("e", -0.3, 3), k=0.02)
    V = 0.15
    e = np.linspace(-0.3, 3, 331)
    st = vs.is_stable(V=V, e=e, k=0.02)
    changes = 0.5 * (e[:-1] + e[1:])[np.diff(st.astype(int)) != 0]
    assert len(changes) >= 5                                  # several alternating ranges
    traced = []
    for b in curves:
        for c in b.crossings("V", V):
            j = np.argmin(np.abs(b.y - c) + np.abs(b.x - V))
            if b.stability[j]:
                traced.append(c)
    traced = np.sort(traced)
    assert len(traced) == len(changes), (traced, changes)
    assert np.all(np.abs(traced - changes) <= 0.5 * (e[1] - e[0]) + 1e-3)
