"""Laws that must hold everywhere (hypothesis): Hurwitz = eigenvalues, generated = sympy, broadcasting."""
import numpy as np
import pytest
import sympy as sp
from hypothesis import assume, given, settings, strategies as st

import shimmy_sym as ss
from shimmy_sym.symbolic.pipeline import derive

# subnormal floats carry fewer than 53 significant bits: no evaluator can agree with 30-digit sympy to 1e-12
# there, so the laws are stated for normal floats (tiny normal values such as 3e-151 stay in the domain)
finite = dict(allow_nan=False, allow_infinity=False, allow_subnormal=False)
RANGES = {"e": (-3, 8), "V": (0.05, 30), "k": (0, 2), "kappa": (0, 2), "c_psi": (-1, 4), "c_y": (0, 6),
          "beta": (-0.5, 0.5), "f": (-1, 3), "k_y": (0, 1), "C_gyr": (-0.05, 0.1), "zeta": (0.5, 1.5),
          "m": (0.1, 3), "sigma": (0.5, 6), "t": (0, 1), "a": (0, 1.5),
          "I_star": (-1, 5), "m_B": (0, 20)}
RIGID = {"e": (-1, 1), "V": (0.5, 40), "k": (0, 50), "c_psi": (-100, 1e4), "c_y": (1, 1e5)}
VARIANTS = [("trailing_wheel", "straight_tangent"), ("trailing_wheel", "single_point"),
            ("rigid_wheel", None), ("yaw_lateral", None)]


def params_for(m, draw):
    ranges = RIGID if m.name == "rigid_wheel" else RANGES
    return {n: draw(st.floats(*(ranges.get(n) or RANGES[n]), **finite)) for n in m.parameters}


@pytest.mark.parametrize("name,tyre", VARIANTS)
@settings(max_examples=150, deadline=None)
@given(data=st.data())
def test_hurwitz_verdict_equals_eigenvalue_verdict(name, tyre, data):
    m = ss.model(name, tyre)
    p = params_for(m, data.draw)
    coeffs = m.coefficients(**p)
    assume(abs(coeffs[0]) > 1e-9 * np.max(np.abs(coeffs)))  # a_0 = 0: order drop, eigenvalues undefined
    roots = m.eigenvalues(**p)
    scale = max(1.0, np.max(np.abs(roots)))
    margin = np.max(roots.real) / scale
    if abs(margin) < 1e-7:  # too close to the boundary for either verdict to be trusted
        return
    assert bool(m.is_stable(**p)) == bool(margin < 0)


@pytest.mark.parametrize("name,tyre", VARIANTS)
@settings(max_examples=60, deadline=None)
@given(data=st.data())
def test_generated_evaluator_equals_sympy(name, tyre, data):
    m = ss.model(name, tyre)
    d = derive(name, tyre)
    p = params_for(m, data.draw)
    subs = {d.definition.symbols[n]: sp.Float(v, 30) for n, v in p.items()}
    coeffs = [float(c.xreplace(subs)) for c in d.coefficients]
    minors = [float(sp.expand(h.xreplace(subs))) for h in d.minors]
    got_c, got_h = m.coefficients(**p), m.hurwitz(**p)
    scale_c = max(abs(x) for x in coeffs)
    np.testing.assert_allclose(got_c, coeffs, rtol=1e-12, atol=1e-12 * scale_c)
    # minors: tolerance relative to the size of their terms (products of coefficients), not of their value
    for k, (g, h) in enumerate(zip(got_h, minors), start=1):
        term_scale = scale_c ** k
        assert abs(g - h) <= 1e-12 * max(abs(h), term_scale)


def test_broadcasting_shapes():
    m = ss.model("trailing_wheel")
    e = np.linspace(-1, 5, 601)[:, None]
    V = np.linspace(0.1, 20, 400)
    assert m.is_stable(e=e, V=V).shape == (601, 400)
    assert m.coefficients(e=e, V=V).shape == (601, 400, 4)
    assert m.hurwitz(e=e, V=V, k=0.1).shape == (601, 400, 3)
    assert m.eigenvalues(e=e[:5], V=V[:3]).shape == (5, 3, 3)
    assert m.is_stable(e=0.5, V=2.0).shape == ()
    # the broadcast result equals point-wise evaluation
    grid = m.hurwitz(e=e[::100], V=V[::100])
    assert np.array_equal(grid[2, 3], m.hurwitz(e=float(e[200, 0]), V=float(V[300])))


def test_block_padding_edge_sizes():
    """Results do not depend on how points fall into the evaluator's blocks."""
    from shimmy_sym.numeric.loader import evaluator
    m = ss.model("yaw_lateral")
    ev = evaluator(m.key)
    B, SB = ev.block, ev.small_block
    V = np.linspace(0.1, 30, 2 * B + 7)
    full = m.hurwitz(V=V, e=0.5, c_y=2, beta=0.2)
    for n in (1, SB - 1, SB, SB + 1, B - 1, B, B + 1, B + SB + 3):
        np.testing.assert_array_equal(m.hurwitz(V=V[:n], e=0.5, c_y=2, beta=0.2), full[:n])


@pytest.mark.parametrize("name,tyre", VARIANTS)
@settings(max_examples=40, deadline=None)
@given(data=st.data())
def test_boundary_gradients_equal_sympy_derivatives(name, tyre, data):
    """The tracer's generated g = [a_n, H_{n-1}] and their gradients equal sympy's (nested, differentiated)."""
    from shimmy_sym.numeric.loader import boundary_evaluator
    m = ss.model(name, tyre)
    d = derive(name, tyre)
    p = params_for(m, data.draw)
    ev = boundary_evaluator(m.key)
    ev.point[:] = [p[n] for n in m.parameter_specs]
    ev()
    syms = [d.definition.symbols[n] for n in m.parameter_specs]
    subs = {s: sp.Float(p[n], 30) for s, n in zip(syms, m.parameter_specs)}
    g_exprs = [d.coefficients[-1], d.minors[-2]]
    scale = max(abs(float(c.xreplace(subs))) for c in d.coefficients)
    for i, (expr, deg) in enumerate(zip(g_exprs, (1, d.order - 1))):
        assert abs(ev.g[i] - float(expr.xreplace(subs))) <= 1e-11 * scale ** deg
        for j, s in enumerate(syms):
            exact = float(sp.diff(expr, s).xreplace(subs))
            # derivative terms: products of coefficients and coefficient derivatives
            assert abs(ev.dg[i, j] - exact) <= 1e-10 * max(1.0, abs(exact), scale ** deg)
    a = [abs(float(c.xreplace(subs))) for c in d.coefficients]
    assume(a[0] > 1e-9 * max(a))  # a_0 = 0: order drop, no root scale
    n = d.order
    rho = max((a[i] / a[0]) ** (1 / i) for i in range(1, n + 1))
    assert ev.scale[0] == pytest.approx(a[0] * rho ** n, rel=1e-12)
    assert ev.scale[1] == pytest.approx(a[0] ** (n - 1) * rho ** (n * (n - 1) / 2), rel=1e-12)


def test_hurwitz_verdict_survives_underflow_of_the_minors():
    """Found by the property test above: I* = e = c_psi = 3.4e-151 gives coefficients ~1e-151, whose H_3
    underflows to 0 (it is of degree 3 in the a_i); the polynomial itself is fine and its roots
    (-0.12 +- 0.74i, -1.75) are stable.  The verdict must follow the roots, not the underflow."""
    m = ss.model("rigid_wheel")
    tiny = 3.445711087701737e-151
    p = dict(I_star=tiny, m_B=2.0, e=tiny, V=1.0, k=0.0, c_psi=tiny, c_y=1.0)
    assert m.hurwitz(**p)[-1] == 0.0                      # the underflow this guards against
    assert np.max(m.eigenvalues(**p).real) < -0.1
    assert bool(m.is_stable(**p))
    # and an unstable polynomial of the same scale stays unstable (c_psi < 0: divergent)
    q = {**p, "c_psi": -tiny * 10}
    assert np.max(m.eigenvalues(**q).real) > 0 and not bool(m.is_stable(**q))


# ----------------------------------------------------------------------------- independent oracles (issue 19)
# The generated evaluators above are compared with the sympy output they were generated from; the laws below
# use the hand-written numeric Laplace matrices of tests/test_oracles.py (the printed equations with numbers)
# as the oracle instead.  With the references C_Falpha = a_o = I (I_z) = 1 the groups of (6.10)/(6.40) are the
# values themselves and the time Laplace variable is s_; the trailing wheel's p = s_ / V_.
@pytest.mark.parametrize("name,tyre", [v for v in VARIANTS if v[0] != "rigid_wheel"] + [("rigid_wheel", None)])
@settings(max_examples=60, deadline=None)
@given(data=st.data())
def test_polynomial_equals_hand_determinant(name, tyre, data):
    from tests.test_oracles import rigid_wheel_matrix, trailing_wheel_matrix, yaw_lateral_matrix
    m = ss.model(name, tyre)
    p = params_for(m, data.draw)
    s = np.array([complex(data.draw(st.floats(-3, 3, **finite)), data.draw(st.floats(0.1, 3, **finite)))
                  for _ in range(4)])
    coeffs = m.coefficients(**p)
    assume(abs(coeffs[0]) > 1e-6 * np.max(np.abs(coeffs)))
    assume(1e-100 < np.max(np.abs(coeffs)) < 1e100)   # subnormal determinants (I* = 1e-308, found by hypothesis)
    if name == "trailing_wheel":
        hand = dict(I=1.0, C_F=1.0, C_M=p["t"], **{k: v for k, v in p.items() if k != "t"})
        dets = [np.linalg.det(trailing_wheel_matrix(x, tyre=tyre, **hand)) for x in s]
        poly = np.polyval(coeffs, s / p["V"])
    elif name == "yaw_lateral":
        hand = dict(I_z=1.0, C_F=1.0, C_M=p["t"], **{k: v for k, v in p.items() if k != "t"})
        dets = [np.linalg.det(yaw_lateral_matrix(x, **hand)) for x in s]
        poly = np.polyval(coeffs, s)
    else:
        dets = [np.linalg.det(rigid_wheel_matrix(x, m_A=1.5, **p)) for x in s]
        poly = np.polyval(coeffs, s)
    # a zero of either at a sample point would make the ratio meaningless
    size = np.max(np.abs(coeffs)) * np.maximum(1, np.abs(s / (p["V"] if name == "trailing_wheel" else 1))) ** m.order
    assume(np.all(np.abs(poly) > 1e-6 * size))
    ratio = np.array(dets) / poly
    # rounding: |P| is >= 1e-6 of its term size, the determinant's rounding ~1e-15 of the same: 1e-7 spread
    assert np.max(np.abs(ratio - ratio[0])) <= 1e-7 * abs(ratio[0])


DELAY_VARIANTS = [("von_schlippe", "normalised"), ("von_schlippe", "string"), ("exact_string", "normalised"),
                  ("exact_string", "string")]


@pytest.mark.parametrize("tyre,forces", DELAY_VARIANTS)
@settings(max_examples=25, deadline=None)
@given(data=st.data())
def test_delay_models_argument_principle_equals_newton_roots(tyre, forces, data):
    """Extends tests/test_delay.py (Von Schlippe, normalised forces, V >= 0.1 only) to the exact string, the
    string force law, and V down to 0.05: the argument-principle count (is_stable) and the Newton roots
    (rightmost_roots, which raises when its right-half-plane roots disagree with the count) agree."""
    m = ss.model("trailing_wheel", tyre=tyre, tyre_forces=forces)
    ranges = dict(V=(0.05, 20), e=(-1, 5), k=(0, 0.6), kappa=(0, 0.4), c_psi=(0, 1), sigma=(1, 5), a=(0.3, 1.5),
                  t=(0, 1))
    p = {n: data.draw(st.floats(*ranges[n], **finite)) for n in m.parameters if n in ranges}
    # a_n = 0 (6.18): a root exactly at p = 0, which rightmost_roots leaves out (|p| > 1e-9) and the count on
    # the axis is ambiguous (found by this test: e = t = c_psi = 0; reported in issue 19)
    assume(forces == "string" or abs(p["e"] + p["t"] + p["c_psi"]) > 1e-6)
    roots = m.rightmost_roots(**p)
    if len(roots) and abs(roots[0].real) < 1e-6:       # on the boundary to rounding: either verdict
        return
    assert bool(m.is_stable(**p)) == bool(len(roots) == 0 or roots[0].real < 0)
