"""Symbols of the chapter: time, the dimensional quantities, the non-dimensional groups (6.10)/(6.40), the
Laplace variables, and the :class:`ModelDefinition` record every model (book or user) is written into.

Each symbol records its LaTeX name in :data:`LATEX_NAMES` (dimensional plain, non-dimensional underlined).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from shimmy_sym.numeric.parameters import ParameterSpec

__all__ = ["CFa", "CMa", "Cgyr_d", "I_d", "Iz_d", "LATEX_NAMES", "ModelDefinition", "NONDIMENSIONAL_SPECS", "P_A", "P_BETA", "P_CGYR", "P_CPSI", "P_CPSI_DIM", "P_CY", "P_CY_DIM", "P_E", "P_E_DIM", "P_F", "P_ISTAR", "P_K", "P_KAPPA", "P_KY", "P_K_DIM", "P_M", "P_MB", "P_SIGMA", "P_T", "P_V", "P_V_DIM", "P_ZETA", "TIME", "V_d", "a_d", "a_o", "cpsi_d", "cy_d", "e_d", "f_d", "k_d", "kappa_d", "ky_d", "m_d", "nondimensional_symbol", "p_dist", "parameter_symbol", "s_nd", "s_time", "sigma_d", "spec", "symbol", "time_function"]

#: time symbol of the equations of motion (named so it cannot clash with the trail ``t``)
TIME = sp.Symbol("tau", real=True)

#: LaTeX names of all symbols created here (dimensional plain, non-dimensional underlined)
LATEX_NAMES: dict[sp.Symbol, str] = {TIME: "t"}

_ASSUMPTIONS = {"real": {"real": True}, "positive": {"positive": True},
                "nonnegative": {"nonnegative": True, "real": True}}


def symbol(name: str, latex: str, domain: str = "real") -> sp.Symbol:
    """A sympy symbol with the assumptions of its domain, its LaTeX name recorded in :data:`LATEX_NAMES`.

    Parameters
    ----------
    name : str
    latex : str
    domain : {"real", "positive", "nonnegative"}
    """
    out = sp.Symbol(name, **_ASSUMPTIONS[domain])
    LATEX_NAMES[out] = latex
    return out


def time_function(name: str, latex: str):
    """An unknown ``name(TIME)`` (real), its LaTeX name recorded in :data:`LATEX_NAMES`.

    Parameters
    ----------
    name : str
    latex : str
    """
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
I_d = symbol("I_dim", "I", "positive")
Iz_d = symbol("I_z_dim", "I_z", "positive")
m_d = symbol("m_dim", "m", "positive")
k_d = symbol("k_dim", "k", "nonnegative")
kappa_d = symbol("kappa_dim", r"\kappa^{*}", "nonnegative")
cpsi_d = symbol("c_psi_dim", r"c_{\psi}")
cy_d = symbol("c_y_dim", "c_{y}")
ky_d = symbol("k_y_dim", "k_{y}", "nonnegative")
CFa = symbol("C_Falpha", r"C_{F\alpha}", "positive")
CMa = symbol("C_Malpha", r"C_{M\alpha}")
sigma_d = symbol("sigma_dim", r"\sigma", "positive")
a_d = symbol("a_dim", "a", "nonnegative")
e_d = symbol("e_dim", "e")
f_d = symbol("f_dim", "f")
V_d = symbol("V_dim", "V", "positive")
Cgyr_d = symbol("C_gyr_dim", r"C_{gyr}")
a_o = symbol("a_o", "a_{o}", "positive")
s_time = symbol("s", "s")  # time Laplace variable [rad/s]

# Non-dimensional groups of (6.10) / (6.40): the public parameter symbols.
_ND = {}


def nondimensional_symbol(spec: ParameterSpec) -> sp.Symbol:
    """The (one) sympy symbol of a non-dimensional parameter of (6.10)/(6.40).

    Parameters
    ----------
    spec : ParameterSpec
    """
    if spec.name not in _ND:
        _ND[spec.name] = symbol(spec.name, spec.latex, spec.domain)
    return _ND[spec.name]


def spec(name, latex, description, default=None, domain="real", unit="[-]"):
    """A :class:`~shimmy_sym.numeric.parameters.ParameterSpec` (positional shorthand).

    Parameters
    ----------
    name, latex, description : str
    default : float or None
    domain : str
    unit : str
    """
    return ParameterSpec(name, latex, description, unit, default, domain)


P_A = spec("a", r"\underline{a}", "half contact length a/a_o (6.10)", 1.0, "nonnegative")
P_SIGMA = spec("sigma", r"\underline{\sigma}", "relaxation length sigma/a_o (6.10)", 3.0, "positive")
P_T = spec("t", r"\underline{t}", "pneumatic trail C_Malpha/(a_o C_Falpha) (6.10)", 0.5)
P_E = spec("e", r"\underline{e}", "mechanical trail (caster length) e/a_o (6.10)", 0.0)
P_V = spec("V", r"\underline{V}", "speed V sqrt(I/(C_Falpha a_o^3)) (6.10), (6.40)", None, "positive")
P_K = spec("k", r"\underline{k}", "steer damping k/sqrt(I C_Falpha a_o) (6.10)", 0.0, "nonnegative")
P_KAPPA = spec("kappa", r"\underline{\kappa}^{*}", "tread-width damping kappa*/(C_Falpha a_o^2) (6.5), (6.10)", 0.0, "nonnegative")
P_CPSI = spec("c_psi", r"\underline{c}_{\psi}", "steer stiffness c_psi/(C_Falpha a_o) (6.10)", 0.0)
P_CGYR = spec("C_gyr", r"\underline{C}_{gyr}", "tyre gyroscopic coefficient (6.24)", 0.0)
P_CY = spec("c_y", r"\underline{c}_{y}", "lateral stiffness c_y a_o/C_Falpha (6.40)", 0.0)
P_M = spec("m", r"\underline{m}", "mass m a_o^2/I_z = 1/i_z^2 (6.40)", 0.5, "positive")
P_BETA = spec("beta", r"\beta_{gyr}", "gyroscopic coupling I_p/(m r h) (6.35)", 0.0)
P_ZETA = spec("zeta", r"\zeta_{h}", "camber torsion ratio h/(h - r) (6.36)", 1.0)
P_F = spec("f", r"\underline{f}", "c.g. distance behind the steer axis f/a_o (6.40)", 0.0)
P_KY = spec("k_y", r"\underline{k}_{y}", "lateral damping k_y sqrt(a_o^3/(I_z C_Falpha)) (6.37)", 0.0, "nonnegative")

# rigid_wheel is dimensional (6.31): SI units.
P_ISTAR = spec("I_star", "I^{*}", "residual yaw moment of inertia (6.25)-(6.26)", None, "real", "[kg m^2]")
P_MB = spec("m_B", "m_{B}", "point mass on the steer axis (6.25)", None, "nonnegative", "[kg]")
P_E_DIM = spec("e", "e", "mechanical trail (6.26)", None, "real", "[m]")
P_V_DIM = spec("V", "V", "speed of travel (6.8)", None, "positive", "[m/s]")
P_K_DIM = spec("k", "k", "steer damping (6.26)", 0.0, "nonnegative", "[N m s/rad]")
P_CPSI_DIM = spec("c_psi", r"c_{\psi}", "steer stiffness (6.26)", 0.0, "real", "[N m/rad]")
P_CY_DIM = spec("c_y", "c_{y}", "lateral suspension stiffness (6.25)", None, "real", "[N/m]")

#: non-dimensional parameter specs by name; their symbols are created once, here
NONDIMENSIONAL_SPECS = {s.name: s for s in (P_A, P_SIGMA, P_T, P_E, P_V, P_K, P_KAPPA, P_CPSI, P_CGYR,
                                            P_CY, P_M, P_BETA, P_ZETA, P_F, P_KY)}
for _s in NONDIMENSIONAL_SPECS.values():
    nondimensional_symbol(_s)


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


p_dist = symbol("p", "p")      # Laplace variable per unit non-dimensional distance (6.12)
s_nd = symbol("s_", r"\underline{s}")  # non-dimensional time Laplace variable (6.40)

