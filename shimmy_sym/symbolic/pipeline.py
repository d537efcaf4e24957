"""The one generic derivation pipeline: equations -> polynomial -> Hurwitz minors -> conditions.

Steps, each a function that works for any :class:`ModelDefinition`:

1. :func:`laplace_matrix` - Laplace transform of the linear time-domain
   equations (zero initial conditions) into ``M(s) X = 0``.
2. :func:`characteristic_polynomial` - ``det M(s) = 0``, the non-dimensional
   substitution (6.10)/(6.40) and the change to the polynomial's variable,
   normalised so that ``a_0`` is the printed leading coefficient.
3. :func:`hurwitz_matrix`, :func:`generic_hurwitz_minors` - the Hurwitz minors
   ``H_1..H_n`` as polynomials in the coefficient symbols ``a_0..a_n``,
   computed once per order and reused (nested evaluation: coefficients first,
   then minors in terms of the coefficients).
4. :func:`reduced_conditions` - the Lienard-Chipart subset of the Hurwitz
   conditions, with the conditions that hold identically on the parameter
   domain removed: the text's "if the last two are satisfied, the first one is
   satisfied automatically" (below (6.19)) and (6.44)-(6.46).
5. Special cases: :func:`special_case` (e.g. zero damping), :func:`low_speed_limit`
   (V -> 0, (6.21)), :func:`stiff_tyre_limit` (rigid-wheel limit, (6.49)).
"""
from __future__ import annotations

import functools
from dataclasses import dataclass

import sympy as sp

from shimmy_sym.symbolic.ringdet import leading_principal_minors, polynomial_det

from shimmy_sym.symbolic.symbols import TIME, ModelDefinition

__all__ = [
    "MAX_MODEL_ORDER",
    "DerivedModel",
    "laplace_matrix",
    "characteristic_polynomial",
    "coefficient_symbols",
    "hurwitz_matrix",
    "generic_hurwitz_minors",
    "hurwitz_minors",
    "Condition",
    "reduced_conditions",
    "special_case",
    "low_speed_limit",
    "stiff_tyre_limit",
    "derive",
    "derive_definition",
    "matrix_polynomial",
]


def laplace_matrix(equations, unknowns, time=TIME, s=None):
    """Laplace-transform linear homogeneous ODE/algebraic equations.

    Parameters
    ----------
    equations : list of sympy.Eq or (label, sympy.Eq)
        Linear equations in the ``unknowns`` and their time derivatives.
    unknowns : list of applied sympy functions of ``time``
    time : sympy.Symbol
    s : sympy.Symbol, optional
        Laplace variable; a fresh symbol ``s`` if omitted.

    Returns
    -------
    M : sympy.Matrix
        ``M[i, j]`` is the coefficient of the transform of ``unknowns[j]`` in
        equation ``i`` (a polynomial in ``s``).
    s : sympy.Symbol

    Raises
    ------
    ValueError
        If an equation is non-linear in the unknowns, contains an unknown
        function not listed, is inhomogeneous, or the system is not square.
    """
    s = s if s is not None else sp.Symbol("s")
    eqs = [e[1] if isinstance(e, tuple) else e for e in equations]
    labels = [e[0] if isinstance(e, tuple) else str(i) for i, e in enumerate(equations)]
    if len(eqs) != len(unknowns):
        raise ValueError(f"{len(eqs)} equations for {len(unknowns)} unknowns: the system must be square")
    X = [sp.Dummy(f"X{j}") for j in range(len(unknowns))]
    rows = []
    for label, eq in zip(labels, eqs):
        expr = sp.expand(eq.lhs - eq.rhs)
        derivs = sorted(expr.atoms(sp.Derivative), key=lambda dv: -dv.derivative_count)
        repl = {}
        for dv in derivs:
            if dv.expr not in unknowns or set(v for v, _ in dv.variable_count) != {time}:
                raise ValueError(f"equation ({label}): derivative {dv} is not of a listed unknown w.r.t. time")
            repl[dv] = s**dv.derivative_count * X[unknowns.index(dv.expr)]
        expr = expr.xreplace(repl).xreplace(dict(zip(unknowns, X)))
        stray = [f for f in expr.atoms(sp.Function) if f.has(time)]
        if stray or expr.has(time):
            raise ValueError(f"equation ({label}): unknown function(s) {stray or [time]} not among the unknowns")
        row = [sp.expand(sp.diff(expr, x)) for x in X]
        if any(c.has(*X) for c in row):
            raise ValueError(f"equation ({label}) is not linear in the unknowns")
        if sp.expand(expr - sum(c * x for c, x in zip(row, X))) != 0:
            raise ValueError(f"equation ({label}) is not homogeneous (has a forcing term)")
        rows.append(row)
    return sp.Matrix(rows), s


def characteristic_polynomial(defn: ModelDefinition, nondimensional: bool = True):
    """Characteristic polynomial of a model, normalised as printed.

    Parameters
    ----------
    defn : ModelDefinition
    nondimensional : bool
        Apply the non-dimensional substitution (6.10)/(6.40) and change to the
        model's variable (``p`` or ``s_``).  ``False`` returns the dimensional
        polynomial in the time Laplace variable ``s`` [rad/s] (monic-free,
        unnormalised determinant).

    Returns
    -------
    coefficients : list of sympy.Expr
        ``[a_0, ..., a_n]``, highest power first.
    variable : sympy.Symbol
    """
    from shimmy_sym.symbolic.symbols import s_time
    M, s = laplace_matrix(defn.equations, defn.unknowns, s=s_time)
    # The determinant is taken on the dimensional matrix (polynomial entries, fast);
    # only its coefficients see the square roots of the non-dimensional substitution.
    # sparse rows (algebraic relations): the memoised expansion in the polynomial ring, Berkowitz otherwise
    det = polynomial_det(M)
    num, _ = sp.fraction(sp.together(sp.expand(M.det(method="berkowitz") if det is None else det)))
    dim_coeffs = sp.Poly(sp.expand(num), s).all_coeffs()
    if not nondimensional:
        return dim_coeffs, s
    if defn.nondimensional is None:
        return _normalise(dim_coeffs, defn), s
    n = len(dim_coeffs) - 1
    var = defn.variable
    scale = defn.laplace_substitution.xreplace(defn.nondimensional) / var  # s = scale * var
    coeffs = [sp.powsimp(sp.expand(c.xreplace(defn.nondimensional) * scale**(n - i)), force=True)
              for i, c in enumerate(dim_coeffs)]
    return _normalise(coeffs, defn), var


def _normalise(coeffs, defn):
    """Scale so that a_0 equals the printed leading coefficient; check what is left."""
    if defn.leading_coefficient is None:  # user models: the determinant as it is
        factor = sp.Integer(1)
    else:
        factor = sp.cancel(coeffs[0] / defn.leading_coefficient)
    if factor == 0 or factor.has(defn.variable):
        raise ValueError(f"{defn.key}: cannot normalise to a_0 = {defn.leading_coefficient}")
    # The sign of det M is a matter of how the equations are arranged; dividing by
    # the factor (whatever its sign) makes a_0 exactly the printed leading coefficient.
    out = [sp.expand(sp.cancel(sp.powsimp(sp.expand(c / factor), force=True))) for c in coeffs]
    allowed = set(defn.symbols.values())
    for i, c in enumerate(out):
        extra = c.free_symbols - allowed
        if extra:
            raise ValueError(f"{defn.key}: coefficient a_{i} depends on {sorted(map(str, extra))}, "
                             "which are not model parameters (do the reference quantities cancel?)")
    return out


def coefficient_symbols(n: int):
    """Symbols ``a_0 .. a_n`` of a generic n-th order polynomial.

    Parameters
    ----------
    n : int
        Order.
    """
    return sp.symbols(f"a_0:{n + 1}", real=True)


def hurwitz_matrix(coefficients):
    """Hurwitz matrix ``H[i, j] = a_{2i - j}`` (1-based, zero outside 0..n), cf. (6.16), (6.45).

    Parameters
    ----------
    coefficients : list of sympy.Expr
        ``a_0..a_n``.
    """
    n = len(coefficients) - 1

    def el(i, j):
        idx = 2 * (i + 1) - (j + 1)
        return coefficients[idx] if 0 <= idx <= n else sp.Integer(0)

    return sp.Matrix(n, n, el)


#: the largest order of a characteristic polynomial the pipeline derives (the book's models are of order 3-6, the
#: landing gear example 7).  Why: the generic Hurwitz minors H_1..H_(n-1) in a_0..a_n are expanded polynomials
#: growing about 8x per two orders (H_(n-1): 549 terms at n = 10, 4605 at 12, 43166 at 14).  Their derivation
#: scales (the memoised expansion of :mod:`shimmy_sym.symbolic.ringdet`: 0.4 s at n = 12), the generated C does
#: not: a first use takes ~25 s at n = 10 (22 s compiling), and at n = 12 the C compilation did not finish in
#: 4 minutes (docs/user_models.md).  Above it the build is refused at once.
MAX_MODEL_ORDER = 10


def check_model_order(name: str, n: int) -> None:
    """Refuse a characteristic polynomial of order above :data:`MAX_MODEL_ORDER` (before the minors are built).

    Parameters
    ----------
    name : str
        The model (for the message).
    n : int
        Its order.

    Raises
    ------
    ValueError
        ``n > MAX_MODEL_ORDER``, naming the order, the limit and why.
    """
    if n > MAX_MODEL_ORDER:
        raise ValueError(f"model {name!r}: its characteristic polynomial has order {n}, more than MAX_MODEL_ORDER = "
                         f"{MAX_MODEL_ORDER}: the Hurwitz minors of that order grow beyond what builds in minutes "
                         "(reduce the model: fewer states or lower derivative orders)")


@functools.lru_cache(maxsize=None)
def generic_hurwitz_minors(n: int):
    """Leading principal minors H_1..H_n in terms of ``a_0..a_n`` (computed once per order).

    Division-free Laplace expansion of the (banded) Hurwitz matrix over the polynomial ring ZZ[a_0..a_n] with
    memoised sub-minors, shared by all the leading minors
    (:func:`~shimmy_sym.symbolic.ringdet.leading_principal_minors`): n = 10 in 0.04 s, 12 in 0.4 s
    (fraction-free Bareiss took 3.6 s at n = 10, its exact multivariate divisions dominating).

    Parameters
    ----------
    n : int
        Order (>= 1).
    """
    if int(n) != n or n < 1:
        raise ValueError(f"order must be a positive integer, got {n!r}")
    check_model_order(f"order {n}", n)
    syms = coefficient_symbols(n)
    ring, *gens = sp.ring([str(x) for x in syms], sp.ZZ)

    def el(i, j):
        idx = 2 * (i + 1) - (j + 1)
        return gens[idx] if 0 <= idx <= n else ring(0)

    minors = leading_principal_minors([[el(i, j) for j in range(n)] for i in range(n)], ring)
    return tuple(p.as_expr(*syms) for p in minors)


def hurwitz_minors(coefficients, expand: bool = False):
    """Hurwitz minors of a concrete coefficient list.

    ``expand=False`` (default) substitutes the coefficient expressions into the
    generic minors without expanding (nested form); ``expand=True`` multiplies
    everything out in the parameters (only for comparison: ~85x more terms for H4
    of the fifth-order model).

    Parameters
    ----------
    coefficients : list of sympy.Expr
        ``a_0..a_n``.
    expand : bool
        Multiply the minors out in the parameters (slow, large) instead of the nested form.
    """
    n = len(coefficients) - 1
    a = coefficient_symbols(n)
    subs = dict(zip(a, coefficients))
    minors = [h.xreplace(subs) for h in generic_hurwitz_minors(n)]
    return [sp.expand(h) for h in minors] if expand else minors


@dataclass
class Condition:
    """One stability condition ``expr > 0``.

    ``status`` is ``"governing"`` (must be checked), ``"always"`` (holds on the
    whole parameter domain, proved from the symbol assumptions) or ``"implied"``
    (follows from the governing ones, see ``reason``).

    Attributes
    ----------
    name : str
        ``"a3"``, ``"H2"``, ...
    expr : sympy.Expr
        The expression that must be positive.
    status : {"governing", "always", "implied"}
    reason : str
        Why a condition is not governing.
    """

    name: str
    expr: sp.Expr
    status: str
    reason: str = ""


def _provably_positive(expr) -> bool:
    """Sufficient test: every term of the expanded numerator and denominator is positive."""
    num, den = sp.fraction(sp.together(sp.expand(expr)))
    return all(bool(sp.expand(part).is_positive) for part in (num, den))


def reduced_conditions(coefficients):
    """Governing stability conditions of a polynomial with positive ``a_0``.

    Lienard-Chipart: a polynomial with ``a_0 > 0`` is Hurwitz stable iff
    ``a_n, a_{n-2}, ... > 0`` and ``H_{n-1}, H_{n-3}, ... > 0``; all other
    Hurwitz conditions (the remaining ``a_i > 0``, ``H_n = a_n H_{n-1}``...) are
    then implied.  Conditions that hold identically under the symbols'
    assumptions (e.g. a_1 of (6.13)) are marked ``"always"``.


    Parameters
    ----------
    coefficients : list of sympy.Expr
        ``a_0..a_n`` with ``a_0 > 0``.

    Returns
    -------
    list of Condition
    """
    n = len(coefficients) - 1
    minors = hurwitz_minors(coefficients)
    out = []
    lc_coeffs = set(range(n, -1, -2))
    lc_minors = set(range(n - 1, 0, -2))
    for i, c in enumerate(coefficients):
        if i in lc_coeffs or i == 0:
            status = "always" if _provably_positive(c) else "governing"
            out.append(Condition(f"a{i}", c, status, "positive on the parameter domain" if status == "always" else ""))
        else:
            out.append(Condition(f"a{i}", c, "implied", "Lienard-Chipart: implied by the governing conditions"))
    for k, h in enumerate(minors, start=1):
        if k in lc_minors:
            # Minors beyond H_1 = a_1 are products of sums: not provable term by term.
            status = "always" if k == 1 and _provably_positive(h) else "governing"
            out.append(Condition(f"H{k}", h, status))
        else:
            reason = "H_n = a_n H_{n-1}" if k == n else "Lienard-Chipart: implied by the governing conditions"
            out.append(Condition(f"H{k}", h, "implied", reason))
    return out


def special_case(exprs, subs=None, **values):
    """Substitute parameter values, e.g. zero damping ``special_case(coeffs, k=0, kappa=0)``.

    Keyword names match a symbol's public name (``"k"`` also matches the
    dimensional rigid-wheel symbol ``k_rigid``); ``subs`` maps symbols directly.

    Parameters
    ----------
    exprs : list of sympy.Expr
    subs : dict, optional
        Symbol -> value.
    **values
        Parameter name -> value.
    """
    def public(sym):
        return sym.name[:-len("_rigid")] if sym.name.endswith("_rigid") else sym.name

    def sub(e):
        repl = {s: sp.sympify(values[public(s)]) for s in e.free_symbols if public(s) in values}
        repl.update(subs or {})
        return sp.expand(sp.cancel(e.xreplace(repl)))
    return [sub(e) for e in exprs] if isinstance(exprs, (list, tuple)) else sub(exprs)


def low_speed_limit(expr, V):
    """Leading term of ``expr`` as ``V -> 0+`` (the limit condition (6.21)).

    Returns ``(order, coefficient)`` with ``expr ~ coefficient * V**order``.

    Parameters
    ----------
    expr : sympy.Expr
    V : sympy.Symbol
        The speed.
    """
    expr = sp.expand(sp.cancel(expr))
    num, den = sp.fraction(sp.together(expr))
    pn, pd = sp.Poly(sp.expand(num), V), sp.Poly(sp.expand(den), V)
    on = min(m[0] for m in pn.monoms())
    od = min(m[0] for m in pd.monoms())
    lead = sp.cancel(pn.coeff_monomial(V**on) / pd.coeff_monomial(V**od))
    return on - od, lead


def stiff_tyre_limit(coefficients, stiffness, **zeros):
    """Rigid-wheel limit ``C_Falpha -> oo`` of a dimensional polynomial (6.49).

    Sets the tyre lengths given in ``zeros`` to zero and keeps the leading
    coefficient in ``stiffness`` of each polynomial coefficient.

    Parameters
    ----------
    coefficients : list of sympy.Expr
        Dimensional coefficients.
    stiffness : sympy.Symbol
        The cornering stiffness C_Falpha.
    **zeros
        Symbols set to zero in the limit (e.g. a, sigma, t).
    """
    coeffs = [sp.expand(c.subs(zeros)) for c in coefficients]
    degree = max(sp.Poly(c, stiffness).degree() for c in coeffs if c != 0)
    return [sp.expand(sp.Poly(c, stiffness).coeff_monomial(stiffness**degree)) for c in coeffs]


@dataclass
class DerivedModel:
    """Everything the pipeline derives for one model definition.

    Attributes
    ----------
    definition : ModelDefinition
    coefficients : list of sympy.Expr
        ``a_0..a_n`` normalised as printed.
    variable : sympy.Symbol
        Variable of the polynomial.
    minors : list of sympy.Expr
        Hurwitz minors (nested form).
    conditions : list of Condition
    """

    definition: ModelDefinition
    coefficients: list
    variable: sp.Symbol
    minors: list
    conditions: list

    @property
    def order(self) -> int:
        return len(self.coefficients) - 1

    @property
    def char_poly(self) -> sp.Poly:
        """Characteristic polynomial as a sympy Poly in the model's variable."""
        v = self.variable
        n = self.order
        return sp.Poly(sum(c * v**(n - i) for i, c in enumerate(self.coefficients)), v)


@functools.lru_cache(maxsize=None)
def derive(name: str, tyre: str | None = None) -> DerivedModel:
    """Run the whole pipeline for a registered model (cached).

    Parameters
    ----------
    name : str
        Model name.
    tyre : str, optional
        Tyre model of ``trailing_wheel``.
    """
    from shimmy_sym.symbolic.models import definition
    return derive_definition(definition(name, tyre))


def derive_definition(defn: ModelDefinition) -> DerivedModel:
    """Run the whole pipeline on a model definition (the book's or a user's, same path).

    Parameters
    ----------
    defn : ModelDefinition
    """
    coeffs, var = characteristic_polynomial(defn)
    if len(coeffs) < 2:
        raise ValueError(f"model {defn.name!r}: the characteristic polynomial has degree 0 (no dynamics)")
    check_model_order(defn.name, len(coeffs) - 1)
    return DerivedModel(defn, coeffs, var, hurwitz_minors(coeffs), reduced_conditions(coeffs))


def matrix_polynomial(defn: ModelDefinition):
    """The model's Laplace matrix in its own variable as ``M(x) = sum_k M_k x^k`` (non-dimensional).

    The dimensional matrix gets the substitution (6.10)/(6.40) with the
    reference quantities set to one (rows and columns of the non-dimensional
    system), and the time Laplace variable replaced by the model's variable
    (``p`` or ``s_``).  This is the input of the state-space form
    (:meth:`shimmy_sym.numeric.polynomial.Model.state_space`).


    Parameters
    ----------
    defn : ModelDefinition

    Returns
    -------
    matrices : list of sympy.Matrix
        ``[M_0, ..., M_d]``.
    degrees : list of int
        Highest power of the variable in each column (0: an algebraic unknown such as a force).

    Raises
    ------
    ValueError
        If the matrix contains symbols other than the public parameters (e.g.
        ``rigid_wheel``'s m_A, eliminated only from the determinant).
    """
    from shimmy_sym.symbolic.symbols import s_time
    M, s = laplace_matrix(defn.equations, defn.unknowns, s=s_time)
    var = defn.variable
    if defn.nondimensional is not None:
        ones = {r: 1 for r in defn.references}
        # s first (its substitution is written in dimensional symbols), then (6.10)/(6.40)
        M = M.subs(s, defn.laplace_substitution).xreplace(defn.nondimensional).xreplace(ones)
    else:
        M = M.subs(s, var)
    M = M.applyfunc(lambda x: sp.expand(x))
    stray = M.free_symbols - set(defn.symbols.values()) - {var}
    if stray:
        raise ValueError(f"model {defn.key!r}: the Laplace matrix contains {sorted(map(str, stray))}, which are not "
                         "public parameters (eliminated only from the characteristic polynomial)")
    d = max(sp.Poly(x, var).degree() if x != 0 else 0 for x in M)
    mats = [M.applyfunc(lambda x, k=k: sp.Poly(x, var).coeff_monomial(var**k) if x != 0 else 0) for k in range(d + 1)]
    degrees = [max((sp.Poly(M[i, j], var).degree() if M[i, j] != 0 else 0) for i in range(M.rows))
               for j in range(M.cols)]
    return mats, degrees
