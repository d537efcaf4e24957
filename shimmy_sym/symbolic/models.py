"""Equations of motion of the chapter's systems, written once as dimensional sympy models.

Every model is a small factory function returning a :class:`ModelDefinition`:
time-domain equations (book numbers cited), the unknown motion variables, the
dimensional parameters, the non-dimensionalisation (6.10)/(6.40) as a symbolic
substitution, and the printed normalisation of the characteristic polynomial.
The generic pipeline (:mod:`shimmy_sym.symbolic.pipeline`) derives everything
else from these definitions; no model has a derivation of its own.

Conventions (Pacejka, *Tyre and Vehicle Dynamics*, ch. 6): ``s = V t`` (6.8) is
the travelled distance, ``d/ds = (1/V) d/dt``; yaw angle ``psi``; lateral
contact-centre displacement ``ybar``; leading-edge tyre deflection ``v1``;
transient slip angle ``alpha' = v1/sigma`` (6.6).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from shimmy_sym.numeric.parameters import ParameterSpec
from shimmy_sym.numeric.registry import POLYNOMIAL_TYRES

__all__ = [
    "ModelDefinition",
    "LATEX_NAMES",
    "TIME",
    "trailing_wheel",
    "rigid_wheel",
    "yaw_lateral",
    "definition",
    "TYRES",
    "parameter_symbol",
    "NONDIMENSIONAL_SPECS",
]

#: time symbol of the equations of motion (named so it cannot clash with the trail ``t``)
TIME = sp.Symbol("tau", real=True)

#: LaTeX names of all symbols created here (dimensional plain, non-dimensional underlined)
LATEX_NAMES: dict[sp.Symbol, str] = {TIME: "t"}

_ASSUMPTIONS = {"real": {"real": True}, "positive": {"positive": True},
                "nonnegative": {"nonnegative": True, "real": True}}


def _sym(name: str, latex: str, domain: str = "real") -> sp.Symbol:
    symbol = sp.Symbol(name, **_ASSUMPTIONS[domain])
    LATEX_NAMES[symbol] = latex
    return symbol


def _fun(name: str, latex: str):
    f = sp.Function(name, real=True)(TIME)
    LATEX_NAMES[f] = latex
    return f


@dataclass
class ModelDefinition:
    """A linear model as the pipeline consumes it.

    Attributes
    ----------
    name, tyre : str
        Registry name and tyre model (``None`` when the model has no choice).
    title : str
        One-line description with the book section.
    equations : list of (str, sympy.Eq)
        Book equation number and the dimensional time-domain equation.
    unknowns : list of sympy applied functions of :data:`TIME`
        Motion variables and internal forces; the pipeline Laplace-transforms
        the equations in these unknowns.
    parameters : list of ParameterSpec
        Public parameters (non-dimensional unless ``dimensional``).
    symbols : dict
        Public parameter name -> sympy symbol used in the derived results.
    nondimensional : dict or None
        Dimensional symbol -> expression in the public (non-dimensional)
        symbols and reference quantities, i.e. (6.10) or (6.40) solved for the
        dimensional quantities. ``None`` for dimensional models.
    laplace_substitution : sympy.Expr
        Expression of the time-Laplace variable ``s`` [rad/s] in terms of the
        polynomial's variable (``p`` per unit non-dimensional distance, (6.12);
        non-dimensional time ``s_``, (6.40)).
    variable : sympy.Symbol
        Variable of the characteristic polynomial.
    variable_meaning : str
        What the variable measures.
    leading_coefficient : sympy.Expr
        Printed normalisation: the polynomial is scaled so that ``a_0`` equals
        this expression ((6.13): sigma V^2, (6.42): m sigma, (6.31): I* + m_B e^2).
    references : list of sympy.Symbol
        Reference quantities that must cancel from the non-dimensional result.
    citation : str
        Book equations implemented.
    unique_key : str or None
        Key of a user model built by :func:`~shimmy_sym.symbolic.define.build` (name and definition hash).
    """

    name: str
    tyre: str | None
    title: str
    equations: list
    unknowns: list
    parameters: list
    symbols: dict
    nondimensional: dict | None
    laplace_substitution: sp.Expr
    variable: sp.Symbol
    variable_meaning: str
    leading_coefficient: sp.Expr
    references: list = field(default_factory=list)
    citation: str = ""
    unique_key: str | None = None

    @property
    def key(self) -> str:
        """Registry key, e.g. ``trailing_wheel-single_point`` (user models: ``name@hash``)."""
        if self.unique_key:
            return self.unique_key
        return self.name if self.tyre is None else f"{self.name}-{self.tyre}"


# --------------------------------------------------------------------------- symbols
# Dimensional quantities (plain book symbols).
I_d = _sym("I_dim", "I", "positive")
Iz_d = _sym("I_z_dim", "I_z", "positive")
m_d = _sym("m_dim", "m", "positive")
k_d = _sym("k_dim", "k", "nonnegative")
kappa_d = _sym("kappa_dim", r"\kappa^{*}", "nonnegative")
cpsi_d = _sym("c_psi_dim", r"c_{\psi}")
cy_d = _sym("c_y_dim", "c_{y}")
ky_d = _sym("k_y_dim", "k_{y}", "nonnegative")
CFa = _sym("C_Falpha", r"C_{F\alpha}", "positive")
CMa = _sym("C_Malpha", r"C_{M\alpha}")
sigma_d = _sym("sigma_dim", r"\sigma", "positive")
a_d = _sym("a_dim", "a", "nonnegative")
e_d = _sym("e_dim", "e")
f_d = _sym("f_dim", "f")
V_d = _sym("V_dim", "V", "positive")
Cgyr_d = _sym("C_gyr_dim", r"C_{gyr}")
a_o = _sym("a_o", "a_{o}", "positive")
s_time = _sym("s", "s")  # time Laplace variable [rad/s]

# Non-dimensional groups of (6.10) / (6.40): the public parameter symbols.
_ND = {}


def _nd(spec: ParameterSpec) -> sp.Symbol:
    if spec.name not in _ND:
        _ND[spec.name] = _sym(spec.name, spec.latex, spec.domain)
    return _ND[spec.name]


def _spec(name, latex, description, default=None, domain="real", unit="[-]"):
    return ParameterSpec(name, latex, description, unit, default, domain)


P_A = _spec("a", r"\underline{a}", "half contact length a/a_o (6.10)", 1.0, "nonnegative")
P_SIGMA = _spec("sigma", r"\underline{\sigma}", "relaxation length sigma/a_o (6.10)", 3.0, "positive")
P_T = _spec("t", r"\underline{t}", "pneumatic trail C_Malpha/(a_o C_Falpha) (6.10)", 0.5)
P_E = _spec("e", r"\underline{e}", "mechanical trail (caster length) e/a_o (6.10)", 0.0)
P_V = _spec("V", r"\underline{V}", "speed V sqrt(I/(C_Falpha a_o^3)) (6.10), (6.40)", None, "positive")
P_K = _spec("k", r"\underline{k}", "steer damping k/sqrt(I C_Falpha a_o) (6.10)", 0.0, "nonnegative")
P_KAPPA = _spec("kappa", r"\underline{\kappa}^{*}", "tread-width damping kappa*/(C_Falpha a_o^2) (6.5), (6.10)", 0.0, "nonnegative")
P_CPSI = _spec("c_psi", r"\underline{c}_{\psi}", "steer stiffness c_psi/(C_Falpha a_o) (6.10)", 0.0)
P_CGYR = _spec("C_gyr", r"\underline{C}_{gyr}", "tyre gyroscopic coefficient (6.24)", 0.0)
P_CY = _spec("c_y", r"\underline{c}_{y}", "lateral stiffness c_y a_o/C_Falpha (6.40)", 0.0)
P_M = _spec("m", r"\underline{m}", "mass m a_o^2/I_z = 1/i_z^2 (6.40)", 0.5, "positive")
P_BETA = _spec("beta", r"\beta_{gyr}", "gyroscopic coupling I_p/(m r h) (6.35)", 0.0)
P_ZETA = _spec("zeta", r"\zeta_{h}", "camber torsion ratio h/(h - r) (6.36)", 1.0)
P_F = _spec("f", r"\underline{f}", "c.g. distance behind the steer axis f/a_o (6.40)", 0.0)
P_KY = _spec("k_y", r"\underline{k}_{y}", "lateral damping k_y sqrt(a_o^3/(I_z C_Falpha)) (6.37)", 0.0, "nonnegative")

# rigid_wheel is dimensional (6.31): SI units.
P_ISTAR = _spec("I_star", "I^{*}", "residual yaw moment of inertia (6.25)-(6.26)", None, "real", "[kg m^2]")
P_MB = _spec("m_B", "m_{B}", "point mass on the steer axis (6.25)", None, "nonnegative", "[kg]")
P_E_DIM = _spec("e", "e", "mechanical trail (6.26)", None, "real", "[m]")
P_V_DIM = _spec("V", "V", "speed of travel (6.8)", None, "positive", "[m/s]")
P_K_DIM = _spec("k", "k", "steer damping (6.26)", 0.0, "nonnegative", "[N m s/rad]")
P_CPSI_DIM = _spec("c_psi", r"c_{\psi}", "steer stiffness (6.26)", 0.0, "real", "[N m/rad]")
P_CY_DIM = _spec("c_y", "c_{y}", "lateral suspension stiffness (6.25)", None, "real", "[N/m]")

#: non-dimensional parameter specs by name; their symbols are created once, here
NONDIMENSIONAL_SPECS = {s.name: s for s in (P_A, P_SIGMA, P_T, P_E, P_V, P_K, P_KAPPA, P_CPSI, P_CGYR,
                                            P_CY, P_M, P_BETA, P_ZETA, P_F, P_KY)}
for _s in NONDIMENSIONAL_SPECS.values():
    _nd(_s)


def parameter_symbol(name: str) -> sp.Symbol:
    """The sympy symbol of a non-dimensional parameter by its public name (e.g. ``"sigma"``).

    Parameters
    ----------
    name : str
        Public parameter name.
    """
    if name not in _ND:
        raise ValueError(f"unknown non-dimensional parameter {name!r}; known: {sorted(_ND)}")
    return _ND[name]


p_dist = _sym("p", "p")      # Laplace variable per unit non-dimensional distance (6.12)
s_nd = _sym("s_", r"\underline{s}")  # non-dimensional time Laplace variable (6.40)

#: tyre models available for the trailing wheel
TYRES = POLYNOMIAL_TYRES


# --------------------------------------------------------------------------- tyre
def _straight_tangent_tyre(psi, ybar, V, *, contact_offset, relaxation, kappa, C_F, C_M):
    """Massless tyre with first-order lag: (6.2)-(6.7).

    ``contact_offset`` is the lag point's distance ahead of the contact centre
    (``a`` for the straight tangent, 0 for the single contact point) and
    ``relaxation`` the relaxation length (``sigma``, or ``sigma + a`` for the
    single point).  Returns (equations, unknowns, F_y, M_z).
    """
    Fy, Mz, alpha, v1 = (_fun("F_y", "F_{y}"), _fun("M_z", "M_{z}"),
                         _fun("alpha_t", r"\alpha'"), _fun("v_1", "v_{1}"))
    d = sp.Derivative
    eqs = [
        ("6.2", sp.Eq(Fy, C_F * alpha)),
        ("6.3-6.5", sp.Eq(Mz, -C_M * alpha - kappa * d(psi, TIME) / V)),
        ("6.6", sp.Eq(alpha, v1 / relaxation)),
        ("6.7", sp.Eq(d(v1, TIME) / V + v1 / relaxation,
                      psi - contact_offset * d(psi, TIME) / V - d(ybar, TIME) / V)),
    ]
    return eqs, [Fy, Mz, alpha, v1], Fy, Mz


def _tyre_geometry(tyre):
    if tyre == "straight_tangent":
        return a_d, sigma_d
    if tyre == "single_point":
        # Text under (6.13): a = 0 and relaxation length sigma + a.
        return sp.Integer(0), sigma_d + a_d
    raise ValueError(f"tyre must be one of {TYRES}, got {tyre!r}")


# --------------------------------------------------------------------------- models
def trailing_wheel(tyre: str = "straight_tangent") -> ModelDefinition:
    """Simple trailing wheel with yaw freedom, Fig. 6.1, (6.1)-(6.9).

    Optional tyre gyroscopic couple of Exercise 6.1, (6.23)-(6.24):
    ``M_z,gyr = -C_gyr V^2 dF_y/ds`` added to the moment about the steer axis.

    Parameters
    ----------
    tyre : {"straight_tangent", "single_point"}
        Straight-tangent approximation (5.125-127) or single contact point
        (5.130-132: a = 0, relaxation length sigma + a).
    """
    offset, relaxation = _tyre_geometry(tyre)
    psi, ybar, Mgyr = _fun("psi", r"\psi"), _fun("ybar", r"\bar{y}"), _fun("M_gyr", "M_{z,gyr}")
    d = sp.Derivative
    tyre_eqs, tyre_unknowns, Fy, Mz = _straight_tangent_tyre(
        psi, ybar, V_d, contact_offset=offset, relaxation=relaxation,
        kappa=kappa_d, C_F=CFa, C_M=CMa)
    eqs = [
        ("6.1", sp.Eq(I_d * d(psi, TIME, 2) + k_d * d(psi, TIME) + cpsi_d * psi,
                      -Fy * e_d + Mz + Mgyr)),
        *tyre_eqs,
        ("6.9", sp.Eq(ybar, -e_d * psi)),
        # d/ds = (1/V) d/dt, so -C_gyr V^2 dF_y/ds = -C_gyr V dF_y/dt.
        ("6.23", sp.Eq(Mgyr, -Cgyr_d * V_d * d(Fy, TIME))),
    ]
    specs = [P_A, P_SIGMA, P_T, P_E, P_V, P_K, P_KAPPA, P_CPSI, P_CGYR]
    sym = {p.name: _nd(p) for p in specs}
    a, sigma, t, e, V, k, kappa, c_psi, C_gyr = (sym[n] for n in
        ("a", "sigma", "t", "e", "V", "k", "kappa", "c_psi", "C_gyr"))
    nondim = {  # (6.10) solved for the dimensional quantities; reference a_o, I, C_Falpha
        a_d: a * a_o, sigma_d: sigma * a_o, e_d: e * a_o, CMa: t * a_o * CFa,
        V_d: V * sp.sqrt(CFa * a_o**3 / I_d), kappa_d: kappa * CFa * a_o**2,
        k_d: k * sp.sqrt(I_d * CFa * a_o), cpsi_d: c_psi * CFa * a_o,
        Cgyr_d: C_gyr * I_d / (a_o * CFa),  # (6.24)
    }
    sigma_r = sigma if tyre == "straight_tangent" else sigma + a
    from shimmy_sym.symbolic.define import define_model  # the public API: the book's models take no private shortcut
    return define_model(
        name="trailing_wheel", tyre=tyre,
        title=f"Trailing wheel with yaw freedom, {tyre.replace('_', ' ')} tyre (Sec. 6.2)",
        equations=eqs, unknowns=[psi, ybar, Mgyr, *tyre_unknowns],
        parameters=specs, symbols=sym, nondimensional=nondim,
        # e^{p s_} with s_ = s/a_o = V t/a_o:  s = p V / a_o.
        laplace_substitution=p_dist * V_d / a_o, variable=p_dist,
        variable_meaning="p: Laplace variable per unit non-dimensional distance s/a_o (6.12)",
        leading_coefficient=sigma_r * V**2, references=[I_d, CFa, a_o],
        citation="(6.1)-(6.10), (6.23)-(6.24)")


def rigid_wheel() -> ModelDefinition:
    """Yaw and lateral freedom with a rigid wheel, Fig. 6.5, (6.25)-(6.34).

    Dimensional third-order system: the rigid disc cannot slip laterally, the
    non-holonomic constraint (6.29), with ``M_z = 0`` and ``a = 0`` (6.30).
    The point mass ``m_A`` on the wheel axis is eliminated by the derivation
    (it does not appear in (6.31)).
    """
    psi, y, Fy = _fun("psi", r"\psi"), _fun("y", "y"), _fun("F_y", "F_{y}")
    m_A = _sym("m_A", "m_{A}", "nonnegative")
    specs = [P_ISTAR, P_MB, P_E_DIM, P_V_DIM, P_K_DIM, P_CPSI_DIM, P_CY_DIM]
    sym = {}
    for p in specs:
        sym[p.name] = _sym(p.name + "_rigid", p.latex, p.domain)
    I_star, m_B, e, V, k, c_psi, c_y = (sym[n] for n in
        ("I_star", "m_B", "e", "V", "k", "c_psi", "c_y"))
    d = sp.Derivative
    eqs = [
        ("6.25", sp.Eq(-m_A * (e * d(psi, TIME, 2) - d(y, TIME, 2)) + m_B * d(y, TIME, 2) + c_y * y, Fy)),
        ("6.26", sp.Eq(m_A * e * (e * d(psi, TIME, 2) - d(y, TIME, 2)) + I_star * d(psi, TIME, 2)
                       + k * d(psi, TIME) + c_psi * psi, -Fy * e)),  # M_z = 0 (6.30)
        ("6.29", sp.Eq(psi - (d(y, TIME) - e * d(psi, TIME)) / V, 0)),
    ]
    from shimmy_sym.symbolic.define import define_model  # the public API: the book's models take no private shortcut
    return define_model(
        name="rigid_wheel", tyre=None,
        title="Yaw and lateral freedom with rigid wheel/tyre, third order (Sec. 6.3)",
        equations=eqs, unknowns=[psi, y, Fy], parameters=specs, symbols=sym,
        nondimensional=None, laplace_substitution=s_time, variable=s_time,
        variable_meaning="s: time Laplace variable [rad/s] (6.31)",
        leading_coefficient=I_star + m_B * e**2, references=[], auxiliary=[m_A],
        citation="(6.25)-(6.34)")


def yaw_lateral() -> ModelDefinition:
    """Fifth-order yaw + lateral system, Fig. 6.5, (6.35)-(6.40).

    Lateral compliance ``c_y`` (and damping ``k_y``) of the king-pin, gyroscopic
    coupling ``beta_gyr`` (6.35), camber-torsion ratio ``zeta_h`` (6.36), c.g.
    a distance ``f`` behind the steer axis, straight-tangent tyre.  The tyre
    sees the contact-centre lateral displacement ``ybar = zeta_h y - e psi``,
    which makes the lag (6.7) read as (6.39).
    """
    psi, y, ybar = _fun("psi", r"\psi"), _fun("y", "y"), _fun("ybar", r"\bar{y}")
    beta_s, zeta_s = _nd(P_BETA), _nd(P_ZETA)
    d = sp.Derivative
    tyre_eqs, tyre_unknowns, Fy, Mz = _straight_tangent_tyre(
        psi, ybar, V_d, contact_offset=a_d, relaxation=sigma_d,
        kappa=kappa_d, C_F=CFa, C_M=CMa)
    eqs = [
        ("6.37", sp.Eq(m_d * (d(y, TIME, 2) - f_d * d(psi, TIME, 2)) + ky_d * d(y, TIME) + cy_d * y
                       - m_d * beta_s * V_d * d(psi, TIME), zeta_s * Fy)),
        ("6.38", sp.Eq(Iz_d * d(psi, TIME, 2) + k_d * d(psi, TIME) + cpsi_d * psi
                       + m_d * beta_s * V_d * d(y, TIME) + f_d * ky_d * d(y, TIME) + f_d * cy_d * y,
                       -Fy * (e_d - f_d) + Mz)),
        *tyre_eqs,
        ("6.39", sp.Eq(ybar, zeta_s * y - e_d * psi)),
    ]
    specs = [P_A, P_SIGMA, P_T, P_E, P_V, P_K, P_KAPPA, P_CPSI, P_CY, P_M, P_BETA, P_ZETA, P_F, P_KY]
    sym = {p.name: _nd(p) for p in specs}
    a, sigma, t, e, V, k, kappa, c_psi, c_y, m, f, k_y = (sym[n] for n in
        ("a", "sigma", "t", "e", "V", "k", "kappa", "c_psi", "c_y", "m", "f", "k_y"))
    T = sp.sqrt(Iz_d / (CFa * a_o))  # time unit of (6.40): s_ = s T
    nondim = {  # (6.40) solved for the dimensional quantities; reference a_o, I_z, C_Falpha
        a_d: a * a_o, sigma_d: sigma * a_o, e_d: e * a_o, f_d: f * a_o, CMa: t * a_o * CFa,
        V_d: V * sp.sqrt(CFa * a_o**3 / Iz_d), kappa_d: kappa * CFa * a_o**2,
        k_d: k * sp.sqrt(Iz_d * CFa * a_o), cpsi_d: c_psi * CFa * a_o,
        cy_d: c_y * CFa / a_o, m_d: m * Iz_d / a_o**2,
        ky_d: k_y * sp.sqrt(Iz_d * CFa * a_o) / a_o**2,
    }
    from shimmy_sym.symbolic.define import define_model  # the public API: the book's models take no private shortcut
    return define_model(
        name="yaw_lateral", tyre=None,
        title="Yaw and lateral freedom, elastic tyre, fifth order (Sec. 6.3)",
        equations=eqs, unknowns=[psi, y, ybar, *tyre_unknowns],
        parameters=specs, symbols=sym, nondimensional=nondim,
        laplace_substitution=s_nd / T, variable=s_nd,
        variable_meaning="s_: non-dimensional time Laplace variable s sqrt(I_z/(C_Falpha a_o)) (6.40)",
        leading_coefficient=m * sigma, references=[Iz_d, CFa, a_o],
        citation="(6.35)-(6.43)")


_FACTORIES = {"trailing_wheel": trailing_wheel, "rigid_wheel": rigid_wheel, "yaw_lateral": yaw_lateral}


def definition(name: str, tyre: str | None = None) -> ModelDefinition:
    """Model definition by registry name (``tyre`` only for ``trailing_wheel``).

    Parameters
    ----------
    name : {"trailing_wheel", "rigid_wheel", "yaw_lateral"}
    tyre : str, optional
        Tyre model of ``trailing_wheel``.
    """
    if name not in _FACTORIES:
        raise ValueError(f"unknown model {name!r}; choose one of {sorted(_FACTORIES)}")
    if name == "trailing_wheel":
        return trailing_wheel(tyre or "straight_tangent")
    if tyre is not None:
        raise ValueError(f"model {name!r} has no tyre option (got tyre={tyre!r})")
    return _FACTORIES[name]()
