"""sympy -> casadi translation and generation of the evaluator files in ``generated/``.

Evaluators are built in *nested* form: the coefficients ``a_i(params)`` are
casadi expressions of the parameters, and the Hurwitz minors are the generic
minors of :func:`~shimmy_sym.symbolic.pipeline.generic_hurwitz_minors`
evaluated on those coefficient expressions (never expanded in the parameters).
"""
from __future__ import annotations

import casadi as ca
import sympy as sp

from shimmy_sym.symbolic.pipeline import DerivedModel, coefficient_symbols, generic_hurwitz_minors

__all__ = ["to_casadi", "quasi_function", "delay_matrix_function", "evaluator_function", "boundary_function", "laplace_function", "mapped_function", "c_source", "BLOCK",
           "SMALL_BLOCK"]

#: points per call of the mapped (vectorised) evaluator
BLOCK = 8192
#: block of the second map, used for the remainder and small batches (tracer seeds), so
#: a short call costs at most SMALL_BLOCK - 1 padded points instead of BLOCK - 1
SMALL_BLOCK = 128


def to_casadi(expr, symbols: dict, cache: dict | None = None):
    """Translate a sympy expression into a casadi SX expression.

    Parameters
    ----------
    expr : sympy.Expr
        Built from Add, Mul, Pow, numbers and the symbols in ``symbols``.
    symbols : dict
        sympy Symbol -> casadi SX.
    cache : dict, optional
        Memo of already translated sub-expressions (shared structure stays shared).
    """
    cache = {} if cache is None else cache
    if expr in cache:
        return cache[expr]
    if expr.is_Symbol:
        if expr not in symbols:
            raise ValueError(f"symbol {expr} has no casadi counterpart")
        out = symbols[expr]
    elif expr.is_Integer or expr.is_Rational or expr.is_Float:
        out = ca.SX(float(expr))
    elif expr.is_Add:
        out = ca.SX(0)
        for arg in expr.args:
            out = out + to_casadi(arg, symbols, cache)
    elif expr.is_Mul:
        out = ca.SX(1)
        for arg in expr.args:
            out = out * to_casadi(arg, symbols, cache)
    elif expr.is_Pow:
        base, ex = expr.args
        b = to_casadi(base, symbols, cache)
        if ex.is_Integer:
            k = int(ex)
            out = ca.constpow(b, abs(k)) if abs(k) > 1 else b
            out = 1 / out if k < 0 else out
        else:
            out = ca.power(b, to_casadi(ex, symbols, cache))
    else:
        raise ValueError(f"cannot translate {type(expr).__name__} ({expr}) to casadi")
    cache[expr] = out
    return out


def evaluator_function(derived: DerivedModel, name: str) -> ca.Function:
    """Scalar casadi Function ``(params...) -> (coefficients[n+1], hurwitz[n])``, nested form.

    Parameters
    ----------
    derived : DerivedModel
    name : str
        Name of the casadi Function.
    """
    defn = derived.definition
    names = [p.name for p in defn.parameters]
    inputs = [ca.SX.sym(n) for n in names]
    symbols = {defn.symbols[n]: x for n, x in zip(names, inputs)}
    cache: dict = {}
    coeffs = [to_casadi(c, symbols, cache) for c in derived.coefficients]
    a = coefficient_symbols(derived.order)
    a_map = dict(zip(a, coeffs))
    minors = [to_casadi(h, a_map, {}) for h in generic_hurwitz_minors(derived.order)]
    return ca.Function(name, inputs, [ca.densify(ca.vertcat(*coeffs)), ca.densify(ca.vertcat(*minors))],
                       names, ["coefficients", "hurwitz"])


def _vector_input(derived: DerivedModel):
    """One casadi vector input ``p`` holding every parameter, and the sympy -> casadi symbol map."""
    names = [p.name for p in derived.definition.parameters]
    x = ca.SX.sym("p", len(names))
    return x, {derived.definition.symbols[n]: x[i] for i, n in enumerate(names)}


def boundary_function(derived: DerivedModel, name: str) -> ca.Function:
    """Scalar casadi Function for boundary tracing, ``p[P] -> (coefficients, g, dg, scale)``.

    ``g = [a_n, H_{n-1}]`` are the divergent and oscillatory boundary functions
    (:func:`~shimmy_sym.symbolic.pipeline.hurwitz_minors`, nested form) and
    ``dg`` (2 x P) their gradients with respect to every parameter, by casadi's
    algorithmic differentiation of the nested expression graph; ``scale`` are
    their residual scales ``|a_0| rho^n`` and ``|a_0|^(n-1) rho^(n(n-1)/2)`` with
    the root scale ``rho = max_i |a_i/a_0|^(1/i)``.  One vector
    input keeps the zero-copy call of a single point to one ``set_arg``.

    Parameters
    ----------
    derived : DerivedModel
    name : str
        Name of the casadi Function.
    """
    x, symbols = _vector_input(derived)
    cache: dict = {}
    coeffs = [to_casadi(c, symbols, cache) for c in derived.coefficients]
    n = derived.order
    a_map = dict(zip(coefficient_symbols(n), coeffs))
    h_last = to_casadi(generic_hurwitz_minors(n)[n - 2], a_map, {})
    g = ca.vertcat(coeffs[n], h_last)
    # Residual scales from the root scale rho = max_i |a_i/a_0|^(1/i): with a_i = a_0 rho^i b_i (|b_i| <= 1),
    # a_n = a_0 rho^n b_n and H_k(a) = a_0^k rho^(k(k+1)/2) H_k(b), so g / scale is O(1) however the
    # polynomial is scaled (SI units, rad/s roots).
    a0 = ca.fmax(ca.fabs(coeffs[0]), 1e-300)
    rho = ca.mmax(ca.vertcat(*[(ca.fabs(coeffs[i]) / a0) ** (1.0 / i) for i in range(1, n + 1)]))
    rho = ca.fmax(rho, 1e-300)
    scale = ca.vertcat(a0 * rho ** n, a0 ** (n - 1) * rho ** ((n - 1) * n / 2))
    # densify: the buffer interface writes only structural non-zeros
    return ca.Function(name, [x], [ca.densify(ca.vertcat(*coeffs)), ca.densify(g), ca.densify(ca.jacobian(g, x)),
                                   ca.densify(scale)],
                       ["p"], ["coefficients", "g", "dg", "scale"])


def laplace_function(derived: DerivedModel, name: str):
    """casadi Function ``p[P] -> (M_0, ..., M_d)`` of the model's matrix polynomial, and its column degrees.

    See :func:`~shimmy_sym.symbolic.pipeline.matrix_polynomial`.

    Parameters
    ----------
    derived : DerivedModel
    name : str
        Name of the casadi Function.
    """
    from shimmy_sym.symbolic.pipeline import matrix_polynomial
    x, symbols = _vector_input(derived)
    mats, degrees = matrix_polynomial(derived.definition)
    cache: dict = {}
    outs = []
    for M in mats:
        rows = [ca.horzcat(*[to_casadi(M[i, j], symbols, cache) for j in range(M.cols)]) for i in range(M.rows)]
        outs.append(ca.densify(ca.vertcat(*rows)))
    return ca.Function(name, [x], outs, ["p"], [f"M{k}" for k in range(len(mats))]), degrees


def mapped_function(f: ca.Function, block: int = BLOCK) -> ca.Function:
    """Serial map of ``f`` over ``block`` points (inputs 1 x block, outputs k x block).

    Parameters
    ----------
    f : casadi.Function
    block : int
        Points per call.
    """
    return f.map(f"{f.name()}_map", "serial", block, [], [])


def c_source(f: ca.Function, *more: ca.Function) -> str:
    """C source of one or more casadi Functions in one file (casadi's code generator, no header file).

    Parameters
    ----------
    f : casadi.Function
    *more : casadi.Function
        Further functions in the same file.
    """
    cg = ca.CodeGenerator(f.name() + ".c", {"with_header": False, "verbose": False})
    for fn in (f, *more):
        cg.add(fn)
    return cg.dump()


def quasi_function(q, name: str) -> tuple[ca.Function, tuple[int, int]]:
    """casadi Function ``p[P] -> (c[(J+1)(K+1)], dc[(J+1)(K+1), P])`` of a QuasiPolynomial, and its shape.

    The coefficients ``c_jk`` of ``Q = sum c_jk p^k E^j`` (``E = e^{-2 a p}``), flattened row-major over
    (j, k), with their Jacobian with respect to the parameters (for the D-subdivision Newton steps).

    Parameters
    ----------
    q : QuasiPolynomial
        From :func:`shimmy_sym.symbolic.delay.derive_quasi_polynomial`.
    name : str
        Name of the Function.
    """
    defn = q.definition
    names = [p.name for p in defn.parameters]
    x = ca.SX.sym("p", len(names))
    symbols = {defn.symbols[n]: x[i] for i, n in enumerate(names)}
    J, K = q.delay_power, q.order
    cache: dict = {}
    entries = [to_casadi(q.coefficients.get((j, k), sp.Integer(0)), symbols, cache)
               for j in range(J + 1) for k in range(K + 1)]
    c = ca.densify(ca.vertcat(*entries))
    return ca.Function(name, [x], [c, ca.densify(ca.jacobian(c, x))], ["p"], ["c", "dc"]), (J + 1, K + 1)


def delay_matrix_function(dm, name: str) -> ca.Function:
    """casadi Function ``p[P] -> C[rows cols (J+1) (K+1)]`` of a delay model's Laplace matrix ``M(p, E)``.

    The coefficients ``C[i, l, j, k]`` of ``p^{m_i} M_il = sum_jk C p^k E^j`` (``E = e^{-2 a p}``),
    flattened row-major over (i, l, j, k) (see :class:`shimmy_sym.symbolic.delay.DelayMatrix`).

    Parameters
    ----------
    dm : DelayMatrix
        From :func:`shimmy_sym.symbolic.delay.derive_delay_matrix`.
    name : str
        Name of the Function.
    """
    defn = dm.definition
    names = [p.name for p in defn.parameters]
    x = ca.SX.sym("p", len(names))
    symbols = {defn.symbols[n]: x[i] for i, n in enumerate(names)}
    rows, cols, J1, K1 = dm.shape
    cache: dict = {}
    entries = [to_casadi(dm.coefficients.get((i, l, j, k), sp.Integer(0)), symbols, cache)
               for i in range(rows) for l in range(cols) for j in range(J1) for k in range(K1)]
    return ca.Function(name, [x], [ca.densify(ca.vertcat(*entries))], ["p"], ["C"])
