"""The fifth-order yaw-lateral system (6.35)-(6.40) with the memory tyres (issue 18 item 3): the derived
quasi-polynomial against a hand-written Laplace matrix with numbers (the exact string's patch integrals by
Gauss quadrature, not by sympy), its straight-tangent limit as the contact length shrinks, and the root
count against Newton roots."""
import numpy as np
import pytest

import shimmy_sym as ss
from tests.test_oracles import RNG_SEEDS, assert_constant_ratio, nd_yaw_lateral, random_points, si_yaw_lateral

YL = ss.model("yaw_lateral")
YL_VS = ss.model("yaw_lateral", tyre="von_schlippe")
YL_EX = ss.model("yaw_lateral", tyre="exact_string")
TABLE_6_1 = dict(e=0.5, beta=0.2, c_y=2.0, k=0.25, kappa=1.0)    # book/settings TABLE_DAMPING with Fig. 6.7
_GX, _GW = np.polynomial.legendre.leggauss(40)


def test_names_variants_and_order():
    assert YL_VS.key == "yaw_lateral-von_schlippe-normalised" and YL_VS.name == "yaw_lateral"
    assert list(YL_VS.parameters) == list(YL.parameters)          # the same names as the tangent model
    assert YL_VS.order == YL_EX.order == 5 and YL_EX.p_power == 2   # fifth order, entire Q/p^2 for the string
    string = ss.model("yaw_lateral", tyre="exact_string", tyre_forces="string")
    assert "t" not in string.parameters
    with pytest.raises(ValueError, match="'a' must be > 0"):
        YL_VS.unstable_count(V=3.0, a=0.0)
    with pytest.raises(ValueError, match="tyre_forces must be one of"):
        ss.model("yaw_lateral", tyre="von_schlippe", tyre_forces="rubber")


def memory_matrix(s, *, I_z, m, f, k, k_y, c_psi, c_y, beta, zeta, e, C_F, C_M, kappa, sigma, a, V, tyre):
    """(6.37), (6.38), the memory tyre, (6.39) in SI; unknowns [psi, y, ybar, F_y, M_z, v_1, v_2, y_1].

    Tyre (docs/tyre_memory.md): lag (6.7) of the leading point, y_1 = ybar + a psi + v_1, v_2 = y_1 delayed by
    2a/V minus (ybar - a psi); Von Schlippe F = C_F (v_1 + v_2)/(2(sigma + a)), M' = C_M (v_1 - v_2)/(2a); exact
    string F = c [sigma (v_1 + v_2) + int v dx], M' = g c [sigma (sigma + a)(v_1 - v_2) + int x v dx] with
    v(x) = y_1 e^{-(a - x) s/V} - ybar - x psi, c = C_F/(2(sigma + a)^2), g = C_M/(C_F t_string).
    """
    q = s / V
    E = np.exp(-2 * a * q)
    rows = [
        [-m * f * s**2 - m * beta * V * s, m * s**2 + k_y * s + c_y, 0, -zeta, 0, 0, 0, 0],              # (6.37)
        [I_z * s**2 + k * s + c_psi, m * beta * V * s + f * k_y * s + f * c_y, 0, e - f, -1, 0, 0, 0],  # (6.38)
    ]
    if tyre == "von_schlippe":
        cF = C_F / (2 * (sigma + a))
        rows.append([0, 0, 0, 1, 0, -cF, -cF, 0])
        rows.append([kappa * q, 0, 0, 0, 1, -C_M / (2 * a), C_M / (2 * a), 0])
    else:
        x = a * _GX
        wx = a * _GW
        kern = np.exp(-(a - x) * q)
        I0, I1, I2 = np.sum(wx * kern), np.sum(wx * x * kern), np.sum(wx * x * x)   # int 1, x, x^2 with the delay
        c = C_F / (2 * (sigma + a) ** 2)
        t_string = a * (sigma**2 + a * sigma + a**2 / 3) / (sigma + a) ** 2
        g = C_M / (C_F * t_string)
        # F - c [sigma v1 + sigma v2 + I0 y1 - 2a ybar - 0 psi] = 0
        rows.append([0, 0, 2 * a * c, 1, 0, -c * sigma, -c * sigma, -c * I0])
        # M - g c [sigma (sigma + a)(v1 - v2) + I1 y1 - 0 ybar - I2 psi] + kappa psi'/V = 0
        rows.append([kappa * q + g * c * I2, 0, 0, 0, 1, -g * c * sigma * (sigma + a), g * c * sigma * (sigma + a),
                     -g * c * I1])
    rows += [
        [-1 + a * q, 0, q, 0, 0, q + 1 / sigma, 0, 0],        # (6.7)  v1'/V + v1/sigma = psi - a psi'/V - ybar'/V
        [-a, 0, -1, 0, 0, -1, 0, 1],                          # y1 = ybar + a psi + v1
        [-a, 0, 1, 0, 0, 0, 1, -E],                           # v2 = y1(t - 2a/V) - ybar + a psi
        [e, -zeta, 1, 0, 0, 0, 0, 0],                         # (6.39)
    ]
    return np.array(rows, dtype=complex)


@pytest.mark.parametrize("tyre", ["von_schlippe", "exact_string"])
@pytest.mark.parametrize("seed", RNG_SEEDS)
def test_quasi_polynomial_equals_hand_determinant(tyre, seed):
    """det M(s) of the hand-written SI matrix / F(p = s a_o / V) of the generated model is one constant at
    random complex points (tolerance of tests/test_oracles.py: 1e-8 relative spread)."""
    rng = np.random.default_rng(500 + seed)
    p = si_yaw_lateral(rng)
    nd = nd_yaw_lateral(p)
    model = ss.model("yaw_lateral", tyre=tyre)
    T = np.sqrt(p["I_z"] / (p["C_F"] * p["a_o"]))
    s = random_points(rng, 1 / T)
    args = {k: p[k] for k in ("I_z", "m", "f", "k", "k_y", "c_psi", "c_y", "beta", "zeta", "e", "C_F", "C_M",
                              "kappa", "sigma", "a", "V")}
    dets = [np.linalg.det(memory_matrix(x, tyre=tyre, **args)) for x in s]
    assert_constant_ratio(dets, model.characteristic_function(s * p["a_o"] / p["V"], **nd))   # (6.12)


def _tangent_roots(**P):
    """Roots of the straight-tangent yaw_lateral polynomial in s_ (6.40), as path roots p = s_ / V."""
    return np.roots(YL.coefficients(**P)) / P["V"]


def _nearest(roots, target):
    return roots[np.argmin(np.abs(roots - target))]


def test_small_contact_length_gives_the_straight_tangent_roots():
    """As a -> 0 the rightmost roots of the memory-tyre models tend to those of the fifth-order polynomial
    (the tangent approximation differs from the delayed line by O(a)): the distance halves with a (ratio
    1.6 ... 2.4) and is below 1e-4 |p| at a = 0.005 (measured 2.8e-5 for both tyres).  Table 6.1's case at V = 9.6."""
    P = dict(V=9.6, **TABLE_6_1)
    for model in (YL_VS, YL_EX):
        gaps = []
        for a in (0.01, 0.005):
            tangent = _tangent_roots(a=a, **P)
            memory = model.rightmost_roots(a=a, **P)
            lead = memory[memory.imag > 1e-9][:2]
            gaps.append(max(abs(r - _nearest(tangent, r)) / abs(r) for r in lead))
        assert gaps[1] < 1e-4 and 1.6 < gaps[0] / gaps[1] < 2.4, gaps


def test_argument_principle_count_equals_newton_roots_on_random_configurations():
    """The Newton roots right of the axis (with multiplicity of the pairs) and the argument-principle count
    agree on 12 random configurations of the fifth-order system (both tyres, k = 0 included, V down to 0.3)."""
    rng = np.random.default_rng(7)
    for i in range(6):
        P = dict(V=rng.uniform(0.3, 20), e=rng.uniform(-1, 4), c_y=rng.uniform(0.5, 8), beta=rng.uniform(0, 0.3),
                 k=0.0 if i % 2 else rng.uniform(0, 0.5), kappa=rng.uniform(0, 1))
        for model in (YL_VS, YL_EX):
            roots = model.rightmost_roots(**P)
            n = int(np.sum(np.where(roots.imag > 0, 2, 1)[roots.real > 0]))
            assert n == model.unstable_count(**P)


@pytest.mark.slow
def test_traced_boundaries_cross_table_6_1_line_where_the_count_changes():
    """D-subdivision tracing of the fifth-order Von Schlippe model (ss.trace) and the argument-principle count
    along e = 0.5 (bisection of count changes) give the same four speeds (measured 2.2779, 3.7826, 10.655,
    26.314; agreement to 1e-5, the bisection's resolution is 3e-8)."""
    from book.common import crossings
    curves = ss.trace(YL_VS, x=("V", 0.2, 30), y=("e", -1, 6), **{k: v for k, v in TABLE_6_1.items() if k != "e"})
    traced = crossings(curves, "e", 0.5)
    V = np.linspace(0.2, 30.0, 600)
    n = YL_VS.unstable_count(V=V, **TABLE_6_1)
    counted = []
    for i in np.nonzero(np.diff(n) != 0)[0]:
        lo, hi = V[i], V[i + 1]
        for _ in range(30):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if YL_VS.unstable_count(V=mid, **TABLE_6_1) == n[i] else (lo, mid)
        counted.append(0.5 * (lo + hi))
    assert len(traced) == len(counted) == 4
    assert np.allclose(traced, counted, atol=1e-5)
