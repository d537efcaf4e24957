"""Numbers quoted in the text, reproduced with the generated evaluators."""
import numpy as np
import pytest
from scipy.optimize import brentq

import shimmy_sym as ss


def boundary_speeds(m, lo, hi, n=4000, **p):
    """Speeds where is_stable changes, refined by bisection on the rightmost root."""
    V = np.linspace(lo, hi, n)
    st = m.is_stable(V=V, **p)
    out = []
    for i in np.nonzero(st[1:] != st[:-1])[0]:
        out.append(brentq(lambda v: m.eigenvalues(V=v, **p)[0].real, V[i], V[i + 1], xtol=1e-12))
    return out


def test_special_path_frequency_0_47():
    """Above (6.22): on the line from (e, V) = (-t, 0) the boundary frequency is 1/sqrt(sigma(1 + t)) = 0.47."""
    m = ss.model("trailing_wheel")
    sigma, t, a = 3.0, 0.5, 1.0
    w = 1 / np.sqrt(sigma * (a + t))
    assert w == pytest.approx(0.47, abs=0.005)
    for e in (0.0, 0.7, 2.0, 3.5):
        V = (e + t) / (w * np.sqrt((a + t) * (1 + sigma**2 * w**2)))
        D = sigma * V**2 * w**2 - (e + t) * (e - a)  # total damping k V + kappa* on the curve
        roots = m.eigenvalues(e=e, V=V, k=D / V)
        assert np.min(np.abs(roots - 1j * w)) < 1e-9


def test_example_after_fig_6_4():
    """Example: V = 5.6, e = 0, kappa* = 0.3 lies on the boundary for k ~ 0.25 with omega_s ~ 0.12;
    with c_psi = 1 and k = 0.25 omega_s ~ 0.2."""
    m = ss.model("trailing_wheel")
    k_b = brentq(lambda k: m.hurwitz(V=5.6, e=0.0, kappa=0.3, k=k)[1], 0.0, 2.0)
    # Fig. 6.3 draws k = 0.2 and 0.3; "k ~ 0.25" places the point between them.
    assert 0.2 < k_b < 0.3
    c = m.coefficients(V=5.6, e=0.0, kappa=0.3, k=k_b)
    assert np.sqrt(c[3] / c[1]) == pytest.approx(0.12, abs=0.005)  # (6.22), printed to 2 decimals
    pair = m.eigenvalues(V=5.6, e=0.0, c_psi=1.0, k=0.25)[:2]
    assert abs(pair[0].imag) == pytest.approx(0.2, abs=0.01)


FIG_6_7 = dict(c_y=2.0, beta=0.2, e=0.5, k=0.25, kappa=1.0)  # damping not printed: k = 0.25, kappa* = 1.0
TABLE_6_1 = [(1.24, 0.50, 0.45), (4.45, 0.84, 0.14), (9.60, 2.40, 2.51), (28.50, 4.50, 1.64)]


def test_table_6_1_speeds_frequencies_and_mode_ratio():
    """Table 6.1: boundary speeds within 2 %, omega within 1 %, |ybar/(a psi)| within 1 % or half a unit
    in the printed last digit (0.14 is printed with two significant digits)."""
    from derivations._numeric import mode_ratio
    m = ss.model("yaw_lateral")
    speeds = boundary_speeds(m, 0.2, 40.0, **FIG_6_7)
    assert len(speeds) == 4
    params = dict(ss.model("yaw_lateral").parameters, **FIG_6_7)
    for V, (V_b, w_b, r_b) in zip(speeds, TABLE_6_1):
        assert V == pytest.approx(V_b, rel=0.02)
        root = m.eigenvalues(V=V, **FIG_6_7)[0]
        assert abs(root.imag) == pytest.approx(w_b, rel=0.01)
        ratio = abs(mode_ratio("yaw_lateral", dict(params, V=V), 1j * abs(root.imag)))
        assert ratio == pytest.approx(r_b, abs=max(0.01 * r_b, 0.005))


def test_undamped_tangent_boundaries_are_lines():
    """(6.20): without damping the oscillatory boundaries are e = sigma + a and e = -t at every speed."""
    m = ss.model("trailing_wheel")
    e = np.array([-0.6, -0.4, 0.0, 3.9, 4.1])
    for V in (0.5, 3.0, 12.0):
        assert m.is_stable(e=e, V=V).tolist() == [False, False, False, False, True]
        assert m.hurwitz(e=-0.5, V=V)[1] == pytest.approx(0, abs=1e-12)
        assert m.hurwitz(e=4.0, V=V)[1] == pytest.approx(0, abs=1e-12)


def test_rigid_wheel_undamped_condition_6_34():
    """(6.34): with k = 0 and e > 0 stable iff m_B c_psi > I* c_y."""
    m = ss.model("rigid_wheel")
    base = dict(I_star=2.0, m_B=10.0, e=0.3, V=10.0, c_y=1e4)
    crit = base["I_star"] * base["c_y"] / base["m_B"]
    assert m.is_stable(c_psi=1.01 * crit, **base)
    assert not m.is_stable(c_psi=0.99 * crit, **base)
    assert m.is_stable(c_psi=0.0, **dict(base, I_star=-0.1))  # negative residual inertia stabilises
