"""Tyre models with memory: the trailing wheel (and the yaw-lateral system of Sec. 6.3, :func:`yaw_lateral_delay`)
with the Von Schlippe and the exact stretched-string tyre.

Equations written once, dimensional and in time like the other models (:mod:`.models`), with the
string's memory as delayed arguments (Pacejka ch. 5: the stretched string and the Von Schlippe model;
docs/tyre_memory.md; re-derived here):

* leading contact point: the lag (6.7), ``dv1/ds + v1/sigma = psi - a dpsi/ds - dybar/ds``;
* road position of the leading point ``y1 = ybar + a psi + v1``; the contact points stick to the road,
  so the trailing point is where the leading point was one contact length ``2a`` earlier:
  ``v2(t) = y1(t - 2a/V) - (ybar - a psi)``;
* **Von Schlippe**: straight contact line between the two points.  Forces of the string with free
  parts of length sigma either side, ``F_y = c_c (sigma + a)(v1 + v2)``,
  ``M_z' = c_c (sigma^2 + a sigma + a^2/3)(v1 - v2)``; with ``C_Falpha = 2 c_c (sigma + a)^2`` (steady
  state) ``F_y = C_Falpha (v1 + v2) / (2 (sigma + a))``.  ``tyre_forces="normalised"`` (default) writes
  ``M_z' = C_Malpha (v1 - v2) / (2a)`` so the steady-state trail is the chosen ``t``;
  ``tyre_forces="string"`` keeps the string's own trail ``t = a (sigma^2 + a sigma + a^2/3)/(sigma + a)^2``
  (0.771 a for sigma = 3a) and ``t`` is then not a parameter;
* **exact string** (Stepan 1997): the whole curved contact line,
  ``v(x, t) = y1(t - (a - x)/V) - ybar - x psi``, ``F_y = c_c [sigma (v1 + v2) + int v dx]``,
  ``M_z' = c_c [sigma (sigma + a)(v1 - v2) + int x v dx]`` (a distributed delay); ``"normalised"``
  scales ``M_z'`` by ``t / t_string`` (same steady state as the other models), ``"string"`` does not.

The Laplace transform turns ``f(t - d)`` into ``F e^{-d s}`` (``e^{-2 a s / V}`` is kept as the symbol E
from the start, so the determinant is one of polynomials), so the characteristic equation is the
**quasi-polynomial** ``Q(p) = sum_{j,k} c_jk p^k E^j`` with ``E = e^{-2 a p}`` in the path variable p
of (6.12) (non-dimensional (6.10)).  The exact string's integrals bring ``1/p`` and ``1/p^2``; they are
cleared by multiplying with ``p^m`` (``p_power``), so the entire characteristic function is
``Q(p) / p^m``.  Every model here is of retarded type (``deg_p`` of the delayed terms below that of the
undelayed one), so only finitely many roots lie right of any vertical line.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass

import sympy as sp

from shimmy_sym.numeric.parameters import ParameterSpec
from shimmy_sym.numeric.registry import DELAY_TYRES, TYRE_FORCES
from shimmy_sym.symbolic.ringdet import sparse_det
from shimmy_sym.symbolic.symbols import (
    CFa, CMa, Cgyr_d, I_d, Iz_d, LATEX_NAMES, P_A, P_BETA, P_CGYR, P_CPSI, P_CY, P_E, P_F, P_K, P_KAPPA, P_KY, P_M,
    P_SIGMA, P_T, P_V, P_ZETA, TIME, V_d, a_d, a_o, cpsi_d, cy_d, e_d, f_d, k_d, kappa_d, ky_d, m_d,
    nondimensional_symbol, p_dist, s_time, sigma_d, time_function)

__all__ = ["DELAY_TYRES", "TYRE_FORCES", "DELAY_MODELS", "DelayDefinition", "QuasiPolynomial", "trailing_wheel_delay",
           "yaw_lateral_delay", "memory_tyre",
           "quasi_laplace_matrix", "derive_quasi_polynomial", "quasi_polynomial_of", "string_trail", "delay_symbol",
           "DelayMatrix", "derive_delay_matrix", "delay_matrix_of"]

#: tyre models with memory (the string's contact line remembers the path)
#: force laws: normalised to the chosen C_Falpha and t, or the physical string's own

#: ``E = e^{-2 a p}``: the delay factor of one contact length in the quasi-polynomial
delay_symbol = sp.Symbol("E")
LATEX_NAMES[delay_symbol] = r"e^{-2 \underline{a} p}"

_x = sp.Symbol("x", real=True)  # position along the contact patch, -a <= x <= a


def string_trail(a, sigma):
    """Pneumatic trail of the stretched string with a straight contact line, ``a (sigma^2 + a sigma + a^2/3)/(sigma + a)^2``.

    Steady state of the Von Schlippe and the exact string models (both have a straight contact line at
    constant slip): ``C_Malpha / C_Falpha``.

    Parameters
    ----------
    a, sigma : float or sympy.Expr
        Half contact length and relaxation length (same unit).
    """
    return a * (sigma**2 + a * sigma + a**2 / 3) / (sigma + a)**2


@dataclass
class DelayDefinition:
    """A linear model with delayed arguments, as :func:`derive_quasi_polynomial` consumes it.

    Attributes
    ----------
    name, tyre, tyre_forces, title, citation : str
    equations : list of (str, sympy.Eq)
        Book/notes equation label and dimensional time-domain equation; unknowns may appear
        delayed, ``f(TIME - d)``, or inside ``Integral(g(x) f(TIME - h(x)), (x, lo, hi))``.
    unknowns : list
        Applied functions of :data:`TIME`.
    parameters : list of ParameterSpec
    symbols : dict
        Public parameter name -> symbol.
    nondimensional : dict
        (6.10) solved for the dimensional quantities.
    leading_coefficient : sympy.Expr
        Normalisation: coefficient of the highest power of p in the undelayed part (sigma V^2, as (6.13)).
    """

    name: str
    tyre: str
    tyre_forces: str
    title: str
    equations: list
    unknowns: list
    parameters: list
    symbols: dict
    nondimensional: dict
    leading_coefficient: sp.Expr
    citation: str = ""

    @property
    def key(self) -> str:
        """Registry key, e.g. ``trailing_wheel-von_schlippe-normalised``."""
        return f"{self.name}-{self.tyre}-{self.tyre_forces}"


def _check_variant(tyre, tyre_forces):
    if tyre not in DELAY_TYRES:
        raise ValueError(f"tyre must be one of {DELAY_TYRES}, got {tyre!r}")
    if tyre_forces not in TYRE_FORCES:
        raise ValueError(f"tyre_forces must be one of {TYRE_FORCES}, got {tyre_forces!r}")


def memory_tyre(psi, ybar, tyre: str = "von_schlippe", tyre_forces: str = "normalised"):
    """The tyre with memory as a block of equations: ``(equations, unknowns, F_y, M_z)``.

    The force law ``F_y``, the moment ``M_z`` with the tread-width damping (6.3)-(6.5), the lag of the
    leading point (6.7), the leading point's road position ``y1`` and the trailing point one contact length
    ``2a`` behind in path (module docstring); unknowns ``[F_y, M_z, v_1, v_2, y_1]``.  Used by the trailing
    wheel and by the yaw-lateral system in place of the straight-tangent block (6.2)-(6.7).

    Parameters
    ----------
    psi, ybar : sympy functions of TIME
        Yaw angle of the wheel plane and lateral displacement of the contact centre.
    tyre : {"von_schlippe", "exact_string"}
    tyre_forces : {"normalised", "string"}
    """
    _check_variant(tyre, tyre_forces)
    d = sp.Derivative
    Fy, Mz, v1, v2, y1 = (time_function("F_y", "F_{y}"), time_function("M_z", "M_{z}"), time_function("v_1", "v_{1}"),
                          time_function("v_2", "v_{2}"), time_function("y_1", "y_{1}"))
    c_c = CFa / (2 * (sigma_d + a_d)**2)          # string stiffness per length from C_Falpha (steady state)
    t_string = string_trail(a_d, sigma_d)
    delayed_y1 = y1.func(TIME - 2 * a_d / V_d)   # leading point's road position one contact length ago
    if tyre == "von_schlippe":
        F_law = CFa * (v1 + v2) / (2 * (sigma_d + a_d))
        M_string = c_c * (sigma_d**2 + a_d * sigma_d + a_d**2 / 3) * (v1 - v2)
        M_law = CMa * (v1 - v2) / (2 * a_d) if tyre_forces == "normalised" else M_string
        force_label = "VS"
    else:
        v_x = y1.func(TIME - (a_d - _x) / V_d) - ybar - _x * psi   # deflection inside the patch
        F_law = c_c * (sigma_d * (v1 + v2) + sp.Integral(v_x, (_x, -a_d, a_d)))
        M_string = c_c * (sigma_d * (sigma_d + a_d) * (v1 - v2) + sp.Integral(_x * v_x, (_x, -a_d, a_d)))
        M_law = M_string * CMa / (CFa * t_string) if tyre_forces == "normalised" else M_string
        force_label = "string"
    eqs = [
        (f"F_y ({force_label})", sp.Eq(Fy, F_law)),
        ("6.3-6.5", sp.Eq(Mz, M_law - kappa_d * d(psi, TIME) / V_d)),
        ("6.7", sp.Eq(d(v1, TIME) / V_d + v1 / sigma_d, psi - a_d * d(psi, TIME) / V_d - d(ybar, TIME) / V_d)),
        ("y1", sp.Eq(y1, ybar + a_d * psi + v1)),
        ("v2 (delay 2a)", sp.Eq(v2, delayed_y1 - ybar + a_d * psi)),
    ]
    return eqs, [Fy, Mz, v1, v2, y1], Fy, Mz


def _memory_specs(specs, tyre_forces):
    """``a > 0`` (the delay is 2a); no ``t`` with the string's own force law."""
    p_a = ParameterSpec(P_A.name, P_A.latex, P_A.description, P_A.unit, P_A.default, "positive")
    specs = [p_a if s.name == "a" else s for s in specs]
    return [s for s in specs if s.name != "t"] if tyre_forces == "string" else specs


_TYRE_NAMES = {"von_schlippe": "Von Schlippe", "exact_string": "exact string"}


def trailing_wheel_delay(tyre: str = "von_schlippe", tyre_forces: str = "normalised") -> DelayDefinition:
    """Trailing wheel of Fig. 6.1, (6.1), (6.3)-(6.10), (6.23), with a tyre model that has memory.

    Parameters
    ----------
    tyre : {"von_schlippe", "exact_string"}
    tyre_forces : {"normalised", "string"}
        Force law (see the module docstring).
    """
    _check_variant(tyre, tyre_forces)
    d = sp.Derivative
    psi, ybar, Mgyr = time_function("psi", r"\psi"), time_function("ybar", r"\bar{y}"), time_function("M_gyr", "M_{z,gyr}")
    tyre_eqs, tyre_unknowns, Fy, Mz = memory_tyre(psi, ybar, tyre, tyre_forces)
    eqs = [
        ("6.1", sp.Eq(I_d * d(psi, TIME, 2) + k_d * d(psi, TIME) + cpsi_d * psi, -Fy * e_d + Mz + Mgyr)),
        *tyre_eqs,
        ("6.9", sp.Eq(ybar, -e_d * psi)),
        ("6.23", sp.Eq(Mgyr, -Cgyr_d * V_d * d(Fy, TIME))),
    ]
    specs = _memory_specs([P_A, P_SIGMA, P_T, P_E, P_V, P_K, P_KAPPA, P_CPSI, P_CGYR], tyre_forces)
    sym = {p.name: nondimensional_symbol(p) for p in specs}
    a, sigma, e, V = (nondimensional_symbol(s) for s in (P_A, P_SIGMA, P_E, P_V))
    nondim = {
        a_d: a * a_o, sigma_d: sigma * a_o, e_d: e * a_o, V_d: V * sp.sqrt(CFa * a_o**3 / I_d),
        kappa_d: nondimensional_symbol(P_KAPPA) * CFa * a_o**2, k_d: nondimensional_symbol(P_K) * sp.sqrt(I_d * CFa * a_o),
        cpsi_d: nondimensional_symbol(P_CPSI) * CFa * a_o, Cgyr_d: nondimensional_symbol(P_CGYR) * I_d / (a_o * CFa),
    }
    nondim[CMa] = (nondimensional_symbol(P_T) * a_o * CFa) if tyre_forces == "normalised" else string_trail(a, sigma) * a_o * CFa
    return DelayDefinition(
        name="trailing_wheel", tyre=tyre, tyre_forces=tyre_forces,
        title=f"Trailing wheel with yaw freedom, {_TYRE_NAMES[tyre]} tyre ({tyre_forces} forces) (Sec. 6.2)",
        equations=eqs, unknowns=[psi, ybar, Mgyr, *tyre_unknowns], parameters=specs, symbols=sym,
        nondimensional=nondim, leading_coefficient=sigma * V**2,
        citation="(6.1), (6.3)-(6.10), (6.23); tyre: Pacejka ch. 5 (stretched string), docs/tyre_memory.md")


def yaw_lateral_delay(tyre: str = "von_schlippe", tyre_forces: str = "normalised") -> DelayDefinition:
    """Fifth-order yaw + lateral system of Fig. 6.5, (6.35)-(6.40), with a tyre model that has memory.

    The equations of motion (6.37), (6.38) and the contact-centre displacement (6.39) of
    :func:`shimmy_sym.symbolic.models.yaw_lateral`, with the straight-tangent block (6.2)-(6.7) replaced by
    :func:`memory_tyre` (the side force and aligning torque of the contact line with memory).  The
    quasi-polynomial is in the path variable ``p = s a_o / V`` of (6.12) (so the delay factor is
    ``E = e^{-2 a p}`` as for the trailing wheel); (6.40)'s time variable is ``s_ = V p``.  Normalised so
    the undelayed leading coefficient is ``m sigma V^5`` (the ``a_0 = m sigma`` of the straight-tangent
    polynomial in ``s_``, times ``V^5``).

    Parameters
    ----------
    tyre : {"von_schlippe", "exact_string"}
    tyre_forces : {"normalised", "string"}
        Force law (see the module docstring).
    """
    _check_variant(tyre, tyre_forces)
    d = sp.Derivative
    psi, y, ybar = time_function("psi", r"\psi"), time_function("y", "y"), time_function("ybar", r"\bar{y}")
    beta_s, zeta_s = nondimensional_symbol(P_BETA), nondimensional_symbol(P_ZETA)
    tyre_eqs, tyre_unknowns, Fy, Mz = memory_tyre(psi, ybar, tyre, tyre_forces)
    eqs = [
        ("6.37", sp.Eq(m_d * (d(y, TIME, 2) - f_d * d(psi, TIME, 2)) + ky_d * d(y, TIME) + cy_d * y
                       - m_d * beta_s * V_d * d(psi, TIME), zeta_s * Fy)),
        ("6.38", sp.Eq(Iz_d * d(psi, TIME, 2) + k_d * d(psi, TIME) + cpsi_d * psi
                       + m_d * beta_s * V_d * d(y, TIME) + f_d * ky_d * d(y, TIME) + f_d * cy_d * y,
                       -Fy * (e_d - f_d) + Mz)),
        *tyre_eqs,
        ("6.39", sp.Eq(ybar, zeta_s * y - e_d * psi)),
    ]
    specs = _memory_specs([P_A, P_SIGMA, P_T, P_E, P_V, P_K, P_KAPPA, P_CPSI, P_CY, P_M, P_BETA, P_ZETA, P_F, P_KY],
                          tyre_forces)
    sym = {p.name: nondimensional_symbol(p) for p in specs}
    n = {name: nondimensional_symbol(s) for name, s in
         (("a", P_A), ("sigma", P_SIGMA), ("e", P_E), ("V", P_V), ("m", P_M), ("f", P_F))}
    nondim = {  # (6.40) solved for the dimensional quantities; reference a_o, I_z, C_Falpha
        a_d: n["a"] * a_o, sigma_d: n["sigma"] * a_o, e_d: n["e"] * a_o, f_d: n["f"] * a_o,
        V_d: n["V"] * sp.sqrt(CFa * a_o**3 / Iz_d), kappa_d: nondimensional_symbol(P_KAPPA) * CFa * a_o**2,
        k_d: nondimensional_symbol(P_K) * sp.sqrt(Iz_d * CFa * a_o), cpsi_d: nondimensional_symbol(P_CPSI) * CFa * a_o,
        cy_d: nondimensional_symbol(P_CY) * CFa / a_o, m_d: n["m"] * Iz_d / a_o**2,
        ky_d: nondimensional_symbol(P_KY) * sp.sqrt(Iz_d * CFa * a_o) / a_o**2,
    }
    nondim[CMa] = ((nondimensional_symbol(P_T) * a_o * CFa) if tyre_forces == "normalised"
                   else string_trail(n["a"], n["sigma"]) * a_o * CFa)
    return DelayDefinition(
        name="yaw_lateral", tyre=tyre, tyre_forces=tyre_forces,
        title=f"Yaw and lateral freedom, {_TYRE_NAMES[tyre]} tyre ({tyre_forces} forces), fifth order (Sec. 6.3)",
        equations=eqs, unknowns=[psi, y, ybar, *tyre_unknowns], parameters=specs, symbols=sym,
        nondimensional=nondim, leading_coefficient=n["m"] * n["sigma"] * n["V"]**5,
        citation="(6.35)-(6.43); tyre: Pacejka ch. 5 (stretched string), docs/tyre_memory.md")


#: the models with a memory-tyre variant
DELAY_MODELS = {"trailing_wheel": trailing_wheel_delay, "yaw_lateral": yaw_lateral_delay}


def _transform(expr, unknowns, X, s):
    """Laplace transform (zero initial state) of a linear expression with delayed/distributed unknowns."""
    funcs = {u.func: X[i] for i, u in enumerate(unknowns)}

    def delayed(f_app):
        arg = f_app.args[0]
        lag = sp.simplify(TIME - arg)
        if lag.has(TIME):
            raise ValueError(f"argument of {f_app} is not TIME minus a constant delay")
        return funcs[f_app.func] * sp.exp(-lag * s)

    def apply(e):
        repl = {}
        for dv in sorted(e.atoms(sp.Derivative), key=lambda v: -v.derivative_count):
            if dv.expr not in unknowns:
                raise ValueError(f"derivative {dv} is not of a listed unknown")
            repl[dv] = s**dv.derivative_count * funcs[dv.expr.func]
        e = e.xreplace(repl)
        repl = {}
        for f_app in e.atoms(sp.core.function.AppliedUndef):
            if f_app.func not in funcs:
                raise ValueError(f"unknown function {f_app} not among the unknowns")
            repl[f_app] = funcs[f_app.func] if f_app.args[0] == TIME else delayed(f_app)
        return e.xreplace(repl)

    repl = {}
    for integral in expr.atoms(sp.Integral):
        (var, lo, hi), = integral.limits
        inner = sp.expand(apply(integral.function))
        repl[integral] = sp.integrate(inner, (var, lo, hi), conds="none")
    return sp.expand(apply(expr.xreplace(repl)))


def quasi_laplace_matrix(defn: DelayDefinition, s=s_time):
    """``M(s) X = 0`` of a linear system with delayed arguments (entries contain ``exp(-d s)``).

    Parameters
    ----------
    defn : DelayDefinition
    s : sympy.Symbol
        Time Laplace variable.
    """
    X = [sp.Dummy(f"X{j}") for j in range(len(defn.unknowns))]
    rows = []
    for label, eq in defn.equations:
        expr = _exp_to_delay(_transform(eq.lhs - eq.rhs, defn.unknowns, X, s), 2 * a_d * s / V_d)
        row = [sp.expand(sp.diff(expr, x)) for x in X]
        if any(c.has(*X) for c in row) or sp.expand(expr - sum(c * x for c, x in zip(row, X))) != 0:
            raise ValueError(f"equation ({label}) is not linear and homogeneous in the unknowns")
        rows.append(row)
    return sp.Matrix(rows)


@dataclass
class QuasiPolynomial:
    """Characteristic quasi-polynomial ``Q(p) = sum c_jk p^k E^j``, ``E = e^{-2 a p}``, of a delay model.

    Attributes
    ----------
    definition : DelayDefinition
    coefficients : dict
        ``(j, k) -> c_jk`` (sympy expressions in the non-dimensional parameters).
    p_power : int
        m: the entire characteristic function is ``Q(p) / p^m`` (m > 0 where distributed delays
        brought ``1/p`` terms).
    order : int
        Degree in p of the undelayed part ``j = 0`` (the retarded type's leading degree).
    """

    definition: DelayDefinition
    coefficients: dict
    p_power: int
    order: int

    @property
    def expression(self) -> sp.Expr:
        """``Q(p)`` with ``E`` as a symbol."""
        return sp.Add(*(c * p_dist**k * delay_symbol**j for (j, k), c in sorted(self.coefficients.items())))

    def characteristic_function(self) -> sp.Expr:
        """The entire characteristic function ``Q(p) / p^m`` with ``E = exp(-2 a p)`` written out."""
        a = self.definition.symbols["a"]
        return self.expression.subs(delay_symbol, sp.exp(-2 * a * p_dist)) / p_dist**self.p_power

    @property
    def delay_power(self) -> int:
        """Highest power of E."""
        return max(j for j, _ in self.coefficients)


def _exp_to_delay(expr, unit):
    """Replace ``exp(-j unit)`` (integer j; unit = 2 a s / V) by ``E**j``; fail on any other exponential."""
    repl = {}
    for ex in expr.atoms(sp.exp):
        j = sp.simplify(-ex.args[0] / unit)
        if not j.is_Integer:
            raise ValueError(f"exponential {ex} is not a power of exp(-2 a s / V)")
        repl[ex] = delay_symbol**int(j)
    return expr.xreplace(repl)


@functools.lru_cache(maxsize=None)
def derive_quasi_polynomial(tyre: str = "von_schlippe", tyre_forces: str = "normalised",
                            model: str = "trailing_wheel") -> QuasiPolynomial:
    """Derive the characteristic quasi-polynomial of a model with a memory tyre (trailing wheel by default).

    ``det M(s)`` of the dimensional matrix, (6.10) substituted, ``s = p V / a_o`` (6.12), ``exp(-2ap)``
    replaced by E, denominators cleared, normalised so the undelayed leading coefficient is ``sigma V^2``.

    Parameters
    ----------
    tyre : {"von_schlippe", "exact_string"}
    tyre_forces : {"normalised", "string"}
    model : {"trailing_wheel", "yaw_lateral"}
    """
    if model not in DELAY_MODELS:
        raise ValueError(f"model must be one of {sorted(DELAY_MODELS)}, got {model!r}")
    return _quasi_polynomial(*_variant_forms(tyre, tyre_forces, model))


def quasi_polynomial_of(defn: DelayDefinition) -> QuasiPolynomial:
    """The pipeline of :func:`derive_quasi_polynomial` for any :class:`DelayDefinition` (e.g. a modified one).

    The determinant is taken of the non-dimensional Laplace matrix (:func:`_path_matrix`: ``s = p V / a_o``
    (6.12), (6.10)/(6.40) substituted, reference quantities 1), each row made polynomial by ``p^{m_i}`` and
    the parameter denominators of its entries, division-free (:func:`~shimmy_sym.symbolic.ringdet.sparse_det`) in the sparse polynomial
    ring of the parameters, p and E; ``p^m`` of the entire function ``Q / p^m`` is what the row powers leave after the
    determinant's own power of p.  Row scalings multiply the determinant by a parameter-only factor that the
    normalisation (undelayed leading coefficient = ``defn.leading_coefficient``) removes.

    Parameters
    ----------
    defn : DelayDefinition
    """
    return _quasi_polynomial(defn, *_path_matrix(defn))


def _quasi_polynomial(defn, forms, row_powers) -> QuasiPolynomial:
    rows = []
    for i, row in enumerate(forms):
        entries = [sp.Integer(0) if f is None else sp.expand(f[0].as_expr() * p_dist**(row_powers[i] - f[1]))
                   for f in row]
        # clear the parameter denominators of the row (a factor of the determinant without p or E)
        den = functools.reduce(sp.lcm, (sp.denom(sp.together(c)) for f in row if f is not None
                                        for c in f[0].coeffs()), sp.Integer(1))
        rows.append([sp.expand(sp.cancel(x * den)) for x in entries])
    gens = sorted(set().union(*(x.free_symbols for r in rows for x in r)) - {p_dist, delay_symbol}, key=str)
    ring = sp.QQ[tuple(gens) + (p_dist, delay_symbol)]
    det = sparse_det([[ring.from_sympy(x) for x in r] for r in rows], ring)
    if det == ring.zero:
        raise ValueError(f"{defn.key}: the characteristic determinant vanishes identically")
    n = len(gens)
    grouped = {}
    for monom, coeff in det.items():
        grouped.setdefault((monom[n + 1], monom[n]), {})[monom[:n]] = coeff    # (j: power of E, k: power of p)
    r = min(k for _, k in grouped)
    shift = min(r, sum(row_powers))
    m = sum(row_powers) - shift                       # the entire function is Q / p^m
    base = sp.QQ[tuple(gens)]
    terms = {(j, k - shift): base.ring.from_dict(poly) for (j, k), poly in grouped.items()}
    order = max(k for (j, k) in terms if j == 0)
    if any(k >= order for (j, k) in terms if j > 0):  # noqa: E501 (retarded: delayed terms of lower degree)
        raise ValueError(f"{defn.key}: not of retarded type")
    # normalise: c_jk * leading / c_0,order, reduced by its gcd in the ring before sympy's canonical cancel
    leading = base.ring.from_expr(defn.leading_coefficient)
    allowed = set(defn.symbols.values())
    coeffs = {}
    for key, c in terms.items():
        _, num, den = (c * leading).cofactors(terms[(0, order)])
        c = sp.expand(sp.cancel(base.to_sympy(num) / base.to_sympy(den)))
        extra = c.free_symbols - allowed
        if extra:
            raise ValueError(f"{defn.key}: coefficient {key} depends on {sorted(map(str, extra))}")
        if c != 0:
            coeffs[key] = c
    return QuasiPolynomial(definition=defn, coefficients=coeffs, p_power=m, order=order)


@dataclass
class DelayMatrix:
    """The Laplace matrix of a delay model in the path variable, ``M(p, E) X = 0`` (mode shapes).

    ``p^{m_i}`` times row i of the non-dimensional :func:`quasi_laplace_matrix` (``s = p V / a_o`` (6.12),
    (6.10)/(6.40) substituted, the reference quantities a_o, C_Falpha, I set to 1, so lengths are in
    a_o) is a polynomial in p and ``E = e^{-2 a p}``: ``sum_{j,k} C[i, l, j, k] p^k E^j``.  Multiplying a row
    by ``p^{m_i}`` (the exact string's patch integrals bring ``1/p``, ``1/p^2``) leaves the null vector at a
    root ``p != 0`` unchanged.

    Attributes
    ----------
    definition : DelayDefinition
    coefficients : dict
        ``(i, l, j, k) -> C`` (sympy expressions in the non-dimensional parameters).
    shape : tuple
        ``(rows, cols, J + 1, K + 1)``.
    row_powers : list of int
        ``m_i``.
    degrees : list of int
        Highest power of p in each column of the unscaled matrix (0: an algebraic unknown such as a force),
        as :func:`shimmy_sym.symbolic.pipeline.matrix_polynomial`'s degrees.
    """

    definition: DelayDefinition
    coefficients: dict
    shape: tuple
    row_powers: list
    degrees: list


def _laurent_form(expr):
    """``expr`` (a polynomial in p, 1/p and E) as ``(Poly in (p, E), m)`` with ``expr = poly / p^m``."""
    num, den = sp.fraction(sp.cancel(sp.together(expr)))
    den_poly = sp.Poly(sp.expand(den), p_dist, delay_symbol)
    if len(den_poly.monoms()) != 1 or den_poly.monoms()[0][1] != 0:
        raise ValueError(f"matrix entry {expr} is not a polynomial in p, 1/p and E")
    (m, _), = den_poly.monoms()
    return sp.Poly(sp.expand(num / den_poly.coeffs()[0]), p_dist, delay_symbol), int(m)


def _path_matrix(defn: DelayDefinition):
    """The non-dimensional Laplace matrix in the path variable, entry by entry as ``(Poly in (p, E), m)``.

    ``s = p V / a_o`` (6.12) and (6.10)/(6.40) substituted into :func:`quasi_laplace_matrix`, the reference
    quantities (a_o, C_Falpha, I) set to 1 (lengths in a_o); entry ``(i, l)`` is ``poly / p^m`` (``None`` for
    a zero entry); ``row_powers[i]`` is the largest ``m`` of row i.  Shared by the determinant
    (:func:`quasi_polynomial_of`) and the mode shapes (:func:`delay_matrix_of`).
    """
    M = quasi_laplace_matrix(defn)
    public = set(defn.symbols.values())
    # the reference quantities of (6.10)/(6.40): what the non-dimensional map brings besides the parameters
    refs = set().union(*(sp.sympify(v).free_symbols for v in defn.nondimensional.values())) - public
    ones = {r: 1 for r in refs}
    M = M.xreplace({s_time: p_dist * V_d / a_o}).xreplace(defn.nondimensional).xreplace(ones)
    M = M.applyfunc(lambda x: sp.expand(sp.powsimp(sp.expand(x), force=True)))
    stray = M.free_symbols - public - {p_dist, delay_symbol}
    if stray:
        raise ValueError(f"{defn.key}: the Laplace matrix contains {sorted(map(str, stray))}, which are not "
                         "public parameters")
    forms = [[_laurent_form(M[i, l]) if M[i, l] != 0 else None for l in range(M.cols)] for i in range(M.rows)]
    row_powers = [max((f[1] for f in row if f is not None), default=0) for row in forms]
    return forms, row_powers


@functools.lru_cache(maxsize=None)
def _variant_forms(tyre, tyre_forces, model):
    """``(definition, forms, row_powers)`` of a built-in variant: one Laplace matrix for its determinant and its
    mode shapes (the exact string's patch integrals are the costly part)."""
    defn = DELAY_MODELS[model](tyre, tyre_forces)
    return (defn, *_path_matrix(defn))


@functools.lru_cache(maxsize=None)
def derive_delay_matrix(tyre: str = "von_schlippe", tyre_forces: str = "normalised",
                        model: str = "trailing_wheel") -> DelayMatrix:
    """The non-dimensional Laplace matrix ``M(p, E)`` of a memory-tyre model, before its determinant is taken.

    Parameters
    ----------
    tyre : {"von_schlippe", "exact_string"}
    tyre_forces : {"normalised", "string"}
    model : {"trailing_wheel", "yaw_lateral"}
    """
    if model not in DELAY_MODELS:
        raise ValueError(f"model must be one of {sorted(DELAY_MODELS)}, got {model!r}")
    return _delay_matrix(*_variant_forms(tyre, tyre_forces, model))


def delay_matrix_of(defn: DelayDefinition) -> DelayMatrix:
    """:func:`derive_delay_matrix` for any :class:`DelayDefinition`.

    Parameters
    ----------
    defn : DelayDefinition
    """
    return _delay_matrix(defn, *_path_matrix(defn))


def _delay_matrix(defn, forms, row_powers) -> DelayMatrix:
    rows, cols = len(forms), len(forms[0])
    degrees = [max((forms[i][l][0].degree(p_dist) - forms[i][l][1] for i in range(rows) if forms[i][l] is not None),
                   default=0) for l in range(cols)]
    coeffs = {}
    for i in range(rows):
        for l in range(cols):
            if forms[i][l] is None:
                continue
            poly, m = forms[i][l]
            for (k, j), c in zip(poly.monoms(), poly.coeffs()):
                c = sp.cancel(c)
                if c != 0:
                    coeffs[(i, l, j, k + row_powers[i] - m)] = c
    J = max(j for (_, _, j, _) in coeffs)
    K = max(k for (_, _, _, k) in coeffs)
    return DelayMatrix(definition=defn, coefficients=coeffs, shape=(rows, cols, J + 1, K + 1),
                       row_powers=row_powers, degrees=degrees)
