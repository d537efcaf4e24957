"""The memory-tyre quasi-polynomials of ``make derive`` (shimmy_sym/symbolic/delay.py): the sparse,
division-free determinant of the non-dimensional Laplace matrix gives the same characteristic function as an
independent route - sympy's Berkowitz determinant of the *dimensional* matrix, (6.10) and s = p V / a_o (6.12)
substituted afterwards, normalised by hand in the test."""
import random

import pytest
import sympy as sp

from shimmy_sym.symbolic import delay
from shimmy_sym.symbolic.ringdet import sparse_det
from shimmy_sym.symbolic.symbols import a_o, p_dist, s_time, V_d


def _dimensional_route(defn):
    """Q(p) normalised to the undelayed leading coefficient, the way the derivation did it before (no sharing)."""
    M = delay.quasi_laplace_matrix(defn)
    det = M.det(method="berkowitz").xreplace({s_time: p_dist * V_d / a_o}).xreplace(defn.nondimensional)
    num, _ = sp.fraction(sp.cancel(sp.together(sp.powsimp(sp.expand(det), force=True))))
    poly = sp.Poly(sp.expand(num), p_dist, delay.delay_symbol)
    terms = {(j, k): c for (k, j), c in zip(poly.monoms(), poly.coeffs())}
    low = min(k for _, k in terms)                   # a common power of p is not a root of interest
    terms = {(j, k - low): c for (j, k), c in terms.items()}
    order = max(k for j, k in terms if j == 0)
    lead = terms[(0, order)] / defn.leading_coefficient
    return {key: sp.cancel(c / lead) for key, c in terms.items()}


@pytest.mark.parametrize("tyre, forces", [("von_schlippe", "normalised"),
                                          pytest.param("exact_string", "string", marks=pytest.mark.slow)])
def test_quasi_polynomial_equals_the_dimensional_determinant(tyre, forces):
    defn = delay.trailing_wheel_delay(tyre, forces)
    q = delay.quasi_polynomial_of(defn)
    expected = _dimensional_route(delay.trailing_wheel_delay(tyre, forces))
    # p_power aside (Q / p^m is the entire function), the coefficient sets agree term by term
    shift = min(k for _, k in q.coefficients) - min(k for _, k in expected)
    assert shift == 0
    assert set(q.coefficients) == {key for key, c in expected.items() if c != 0}
    for key, c in q.coefficients.items():
        assert sp.cancel(c - expected[key]) == 0, key
    assert q.p_power == (2 if tyre == "exact_string" else 0)   # the patch integrals bring 1/p and 1/p^2


def test_sparse_determinant_equals_bareiss_on_random_sparse_matrices():
    """Laplace expansion with memoised minors (the code under test) against sympy's fraction-free Bareiss
    elimination (``ddm_idet``, a different algorithm), run on the polynomial ring itself: the same oracle as
    ``Matrix.det(method="bareiss")``, which spent 31 s of the suite (93 s on a loaded machine) on Expr entries."""
    from sympy.polys.matrices import DomainMatrix
    x, y, z = sp.symbols("x y z")
    ring = sp.QQ[x, y, z]
    rng = random.Random(5)
    for n in (1, 2, 3, 5, 7):
        for _ in range(4):
            M = sp.Matrix(n, n, lambda i, j: 0 if rng.random() < 0.5 else
                          rng.randint(-3, 3) * x**rng.randint(0, 2) + rng.randint(-2, 2) * y * z + sp.Rational(1, rng.randint(1, 3)))
            got = sparse_det([[ring.from_sympy(M[i, j]) for j in range(n)] for i in range(n)], ring)
            bareiss = DomainMatrix([[ring.from_sympy(M[i, j]) for j in range(n)] for i in range(n)], (n, n),
                                   ring).to_dense().rep.det()          # DDM.det: ddm_idet, Bareiss
            assert sp.expand(ring.to_sympy(got) - ring.to_sympy(bareiss)) == 0


def test_generic_hurwitz_minors_equal_numeric_determinants():
    """The memoised expansion's H_k in a_0..a_n (orders 3-10) against numpy determinants of the Hurwitz matrix of
    random coefficients (an independent oracle: LU in floating point)."""
    import numpy as np
    from shimmy_sym.symbolic.pipeline import coefficient_symbols, generic_hurwitz_minors
    rng = np.random.default_rng(3)
    for n in range(3, 11):
        a = rng.uniform(0.5, 2.0, n + 1)
        Hm = np.array([[a[2 * (i + 1) - (j + 1)] if 0 <= 2 * (i + 1) - (j + 1) <= n else 0.0 for j in range(n)]
                       for i in range(n)])
        values = dict(zip(coefficient_symbols(n), a))
        for k, h in enumerate(generic_hurwitz_minors(n), start=1):
            want = np.linalg.det(Hm[:k, :k])
            assert float(h.xreplace(values)) == pytest.approx(want, rel=1e-9, abs=1e-12), (n, k)
