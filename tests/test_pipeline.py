"""The generic pipeline itself: Laplace matrix, Hurwitz matrices, malformed input, variable conversion."""
import numpy as np
import pytest
import sympy as sp

import shimmy_sym as ss
from shimmy_sym.symbolic.models import TIME, definition
from shimmy_sym.symbolic.pipeline import (characteristic_polynomial, coefficient_symbols, generic_hurwitz_minors,
                                          hurwitz_matrix, laplace_matrix)

x = sp.Function("x")(TIME)
y = sp.Function("y")(TIME)
c = sp.Symbol("c")


def test_hurwitz_matrix_layout_6_16_and_6_45():
    a = coefficient_symbols(5)
    H = hurwitz_matrix(a)
    assert H[:2, :2] == sp.Matrix([[a[1], a[0]], [a[3], a[2]]])  # (6.16)
    assert H[:4, :4] == sp.Matrix([[a[1], a[0], 0, 0], [a[3], a[2], a[1], a[0]],
                                   [a[5], a[4], a[3], a[2]], [0, 0, a[5], a[4]]])  # (6.45)
    a3 = coefficient_symbols(3)
    assert sp.expand(generic_hurwitz_minors(3)[1] - (a3[1] * a3[2] - a3[0] * a3[3])) == 0


@pytest.mark.parametrize("order", [3, 4, 5, 6])
def test_generic_minors_last_is_an_times_previous(order):
    H = generic_hurwitz_minors(order)
    a = coefficient_symbols(order)
    assert sp.expand(H[-1] - a[-1] * H[-2]) == 0


def test_laplace_matrix_rejects_nonlinear():
    with pytest.raises(ValueError, match="not linear"):
        laplace_matrix([sp.Eq(x.diff(TIME) + x * y, 0), sp.Eq(y, x)], [x, y])


def test_laplace_matrix_rejects_unknown_function():
    z = sp.Function("z")(TIME)
    with pytest.raises(ValueError, match="not among the unknowns"):
        laplace_matrix([sp.Eq(x.diff(TIME) + z, 0), sp.Eq(y, x)], [x, y])


def test_laplace_matrix_rejects_non_square_and_forcing():
    with pytest.raises(ValueError, match="square"):
        laplace_matrix([sp.Eq(x.diff(TIME), y)], [x, y])
    with pytest.raises(ValueError, match="not homogeneous"):
        laplace_matrix([sp.Eq(x.diff(TIME), 1), sp.Eq(y, x)], [x, y])


def test_laplace_matrix_simple_oscillator():
    M, s = laplace_matrix([sp.Eq(x.diff(TIME, 2) + c * x, 0)], [x])
    assert sp.expand(M[0, 0] - (s**2 + c)) == 0


def test_path_and_time_variables_trailing_wheel():
    """(6.13) is in p per unit distance s/a_o; the time-domain roots are s_ = V p (path_to_time)."""
    defn = definition("trailing_wheel")
    dim, s = characteristic_polynomial(defn, nondimensional=False)
    p = dict(e=0.7, V=3.0, k=0.2, kappa=0.1, c_psi=0.3, C_gyr=0.02)
    full = dict(ss.model("trailing_wheel").parameters, **p)
    subs = {k: v.xreplace({r: 1 for r in defn.references}) for k, v in defn.nondimensional.items()}
    values = {defn.symbols[n]: v for n, v in full.items()}
    num = [complex(cf.xreplace(subs).xreplace({r: 1 for r in defn.references}).xreplace(values)) for cf in dim]
    time_roots = np.sort_complex(np.roots(num))
    path_roots = ss.model("trailing_wheel").eigenvalues(**p)
    np.testing.assert_allclose(np.sort_complex(ss.path_to_time(path_roots, 3.0)), time_roots, rtol=1e-10)
    np.testing.assert_allclose(ss.time_to_path(ss.path_to_time(path_roots, 3.0), 3.0), path_roots)


def test_models_listing_and_parameters():
    assert ss.models() == ["rigid_wheel", "trailing_wheel", "yaw_lateral"]
    yl = ss.model("yaw_lateral").parameters
    assert {k: yl[k] for k in ("a", "sigma", "t", "m", "zeta")} == {"a": 1, "sigma": 3, "t": 0.5, "m": 0.5, "zeta": 1}
    assert all(yl[k] == 0 for k in ("k", "kappa", "c_psi", "beta", "f", "k_y"))
    tw = ss.model("trailing_wheel").parameters
    assert (tw["sigma"], tw["t"], tw["a"], tw["C_gyr"]) == (3, 0.5, 1, 0)
    assert set(ss.model("rigid_wheel").parameters) == {"I_star", "m_B", "e", "V", "k", "c_psi", "c_y"}


def test_single_point_is_tangent_with_a_zero_sigma_plus_a():
    """Text under (6.13): single point = tangent with a = 0 and relaxation length sigma + a."""
    sp_m, tg = ss.model("trailing_wheel", tyre="single_point"), ss.model("trailing_wheel")
    p = dict(e=0.3, V=2.0, k=0.1, kappa=0.2, c_psi=0.4)
    np.testing.assert_allclose(sp_m.coefficients(**p), tg.coefficients(a=0.0, sigma=4.0, **p), rtol=1e-14)


def test_char_poly_is_sympy_poly():
    m = ss.model("trailing_wheel")
    P = m.char_poly
    assert isinstance(P, sp.Poly) and P.degree() == 3 and str(P.gens[0]) == "p"
    assert ss.model("yaw_lateral").char_poly.degree() == 5
