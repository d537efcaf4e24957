"""The model-definition API: parameters, unknowns, the tyre block (6.2)-(6.7) and :func:`define_model`.

The book's models (:mod:`shimmy_sym.symbolic.models`) and user models are written through these same
functions; :mod:`shimmy_sym.symbolic.define` is the public facade (with ``build`` and ``load_factory``).
"""
from __future__ import annotations

import keyword

from dataclasses import dataclass

import sympy as sp

from shimmy_sym.numeric.parameters import DOMAINS, ParameterSpec
from shimmy_sym.symbolic.symbols import LATEX_NAMES, TIME, ModelDefinition, s_time
from shimmy_sym.symbolic.tyres import straight_tangent_tyre

__all__ = ["TIME", "parameter", "state", "tyre", "TyreBlock", "define_model", "RESERVED_PARAMETER_NAMES",
           "latex_symbol", "GREEK"]

_ASSUME = {"real": {"real": True}, "positive": {"positive": True}, "nonnegative": {"nonnegative": True, "real": True}}
#: symbol -> its ParameterSpec, for symbols made by :func:`parameter`
_SPECS: dict = {}

#: keywords the numeric model methods take besides the parameters (``is_stable(threads=...)``,
#: ``state_space(inputs=..., time=..., control=...)``): a parameter of that name could not be passed
RESERVED_PARAMETER_NAMES = frozenset({"threads", "inputs", "time", "control", "self"})


#: Greek letters a name may spell (``psi`` -> ``\psi``, ``Omega`` -> ``\Omega``); ``varphi`` etc. as LaTeX has them
GREEK = ("alpha", "beta", "gamma", "delta", "epsilon", "varepsilon", "zeta", "eta", "theta", "vartheta", "iota",
         "kappa", "lambda", "mu", "nu", "xi", "pi", "rho", "varrho", "sigma", "tau", "upsilon", "phi", "varphi",
         "chi", "psi", "omega", "Gamma", "Delta", "Theta", "Lambda", "Xi", "Pi", "Sigma", "Upsilon", "Phi", "Psi",
         "Omega")
_GREEK_BY_LENGTH = sorted(GREEK, key=len, reverse=True)
_ACCENTS = {"bar": r"\bar", "dot": r"\dot", "hat": r"\hat", "tilde": r"\tilde"}


def _latex_part(text: str) -> str:
    r"""One part of a name: a Greek letter, letters ending in one (``Falpha`` -> ``F\alpha``), a single letter
    or digits as they are, a longer word upright (``\mathrm{wheel}``)."""
    if text in GREEK:
        return "\\" + text
    if not text:
        return text
    for g in _GREEK_BY_LENGTH:           # a prefix and a Greek letter: C_Falpha -> F\alpha
        if text.endswith(g) and len(text) > len(g) and text[:-len(g)].isalpha() and len(text[:-len(g)]) <= 2:
            return text[:-len(g)] + "\\" + g
    if len(text) == 1 or text.isdigit():
        return text
    if len(text) <= 3 and text[0].isalpha() and text[1:].isdigit():
        return text
    return f"\\mathrm{{{text}}}"


def latex_symbol(name: str) -> str:
    r"""The LaTeX symbol of a parameter or state name: Greek names as letters, the parts after ``_`` as a
    subscript (``c_psi`` -> ``c_{\psi}``, ``C_Falpha`` -> ``C_{F\alpha}``, ``k_phi`` -> ``k_{\phi}``,
    ``I_z`` -> ``I_{z}``, ``sigma`` -> ``\sigma``, ``ybar`` -> ``\bar{y}``), longer words upright.

    The default of :func:`parameter` and :func:`state` (issue 29): a name's LaTeX is then a symbol, so the
    products of the derived expressions read as products (``\kappa m \sigma``, not ``kappamsigma``).

    Parameters
    ----------
    name : str
        A Python identifier.
    """
    head, *subs = [p for p in name.split("_") if p != ""] or [name]
    base = None
    for suffix, accent in _ACCENTS.items():
        if head.endswith(suffix) and len(head) > len(suffix):
            base = f"{accent}{{{_latex_part(head[:-len(suffix)])}}}"
            break
    if base is None:
        base = _latex_part(head)
    if not subs:
        return base
    return f"{base}_{{{','.join(_latex_part(p) for p in subs)}}}"


def parameter(name: str, default: float | None = None, unit: str = "[-]", description: str = "",
              domain: str = "real", latex: str | None = None) -> sp.Symbol:
    """A model parameter: a sympy symbol that carries its unit, default and allowed domain.

    Parameters
    ----------
    name : str
        Public name (keyword argument of the numeric methods); a Python identifier.
    default : float, optional
        Default value; ``None`` makes the parameter required.
    unit : str
        Unit in brackets, e.g. ``"[N m/rad]"``.
    description : str
        Meaning (shown in errors and help).
    domain : {"real", "positive", "nonnegative"}
        Allowed values (checked on input; also the sympy assumption).
    latex : str, optional
        LaTeX symbol (default: :func:`latex_symbol` of the name, e.g. ``c_{\\psi}`` for ``c_psi``).
    """
    if not isinstance(name, str) or not name.isidentifier() or keyword.iskeyword(name):
        raise ValueError(f"parameter name must be a Python identifier (not a keyword), got {name!r}")
    if name in RESERVED_PARAMETER_NAMES:
        raise ValueError(f"parameter name {name!r} is reserved: the model methods take it as a keyword "
                         f"(reserved: {sorted(RESERVED_PARAMETER_NAMES)}); choose another name")
    if domain not in DOMAINS:
        raise ValueError(f"parameter {name!r}: domain must be one of {sorted(DOMAINS)}, got {domain!r}")
    if default is not None:
        default = float(default)
    spec = ParameterSpec(name=name, latex=latex or latex_symbol(name), description=description or name, unit=unit,
                         default=default, domain=domain)
    symbol = sp.Symbol(name, **_ASSUME[domain])
    # sympy symbols are identified by name and assumptions: the spec of the latest parameter() call is the
    # one define_model() uses, so declare a model's parameters and define it in one go (as a factory does)
    _SPECS[symbol] = spec
    LATEX_NAMES[symbol] = spec.latex
    return symbol


def state(name: str, latex: str | None = None):
    """An unknown of the equations: a function of :data:`TIME` (motion variable, deflection or force).

    Parameters
    ----------
    name : str
    latex : str, optional
        LaTeX symbol (default: :func:`latex_symbol` of the name).
    """
    if not isinstance(name, str) or not name.isidentifier():
        raise ValueError(f"state name must be a Python identifier, got {name!r}")
    f = sp.Function(name, real=True)(TIME)
    LATEX_NAMES[f] = latex or latex_symbol(name)
    return f


@dataclass
class TyreBlock:
    """Equations of a massless tyre with first-order lag, to attach to a model.

    Attributes
    ----------
    equations : list of (str, sympy.Eq)
        (6.2)-(6.7).
    unknowns : list
        F_y, M_z, alpha', v_1 (add them to the model's unknowns).
    F_y, M_z : sympy expressions
        Side force and aligning torque to put in the equations of motion.
    """

    equations: list
    unknowns: list
    F_y: object
    M_z: object


def tyre(psi, ybar, V, *, a, sigma, C_Falpha, C_Malpha, kappa=0, kind: str = "straight_tangent") -> TyreBlock:
    """Attach a tyre model: the equations (6.2)-(6.7) in the yaw angle and contact-centre displacement.

    Parameters
    ----------
    psi : sympy function of TIME
        Yaw (steer) angle of the wheel plane.
    ybar : sympy function of TIME
        Lateral displacement of the contact centre (a state with its own equation, e.g. (6.9), (6.39)).
    V : sympy.Symbol
        Forward speed.
    a, sigma : sympy expressions
        Half contact length and relaxation length.
    C_Falpha, C_Malpha : sympy expressions
        Cornering and aligning stiffness.
    kappa : sympy expression
        Tread-width damping kappa* (6.5).
    kind : {"straight_tangent", "single_point"}
        Straight tangent (5.125-127) or single contact point (a = 0, relaxation length sigma + a).
    """
    if kind == "straight_tangent":
        offset, relaxation = a, sigma
    elif kind == "single_point":
        offset, relaxation = sp.Integer(0), sigma + a
    else:
        raise ValueError(f"tyre kind must be 'straight_tangent' or 'single_point', got {kind!r}")
    eqs, unknowns, Fy, Mz = straight_tangent_tyre(psi, ybar, V, contact_offset=offset, relaxation=relaxation,
                                                   kappa=kappa, C_F=C_Falpha, C_M=C_Malpha)
    return TyreBlock(eqs, unknowns, Fy, Mz)


def _functions(expr):
    return {f for f in expr.atoms(sp.Function) if f.args == (TIME,)}


def define_model(name: str, equations, unknowns, parameters, *, title: str = "", citation: str = "",
                 tyre: str | None = None, variable=None, variable_meaning: str = "",
                 nondimensional: dict | None = None, laplace_substitution=None, leading_coefficient=None,
                 references=(), auxiliary=(), symbols: dict | None = None) -> ModelDefinition:
    """Check a linear model and return its :class:`~shimmy_sym.symbolic.models.ModelDefinition`.

    Parameters
    ----------
    name : str
        Model name (identifier).
    equations : list of sympy.Eq or (label, sympy.Eq)
        Linear, homogeneous equations in the unknowns and their time derivatives (``TIME``).
    unknowns : list
        The states and internal forces (from :func:`state`), one equation each.
    parameters : list of sympy.Symbol or ParameterSpec
        Symbols made by :func:`parameter`, or ParameterSpecs with ``symbols`` (the book's models).
    title, citation : str
        Description and the equations implemented.
    tyre : str, optional
        Variant name (the book's trailing wheel has two).
    variable : sympy.Symbol, optional
        Variable of the characteristic polynomial (default: the time Laplace variable ``s``).
    variable_meaning : str
        What it measures.
    nondimensional : dict, optional
        Dimensional symbol -> expression in the public parameters and ``references`` ((6.10), (6.40)).
    laplace_substitution : sympy.Expr, optional
        The time Laplace variable in terms of ``variable`` (default ``s`` itself).
    leading_coefficient : sympy.Expr, optional
        Normalise the polynomial so that ``a_0`` equals this (default: the determinant as it is).
    references : list of sympy.Symbol
        Reference quantities of the non-dimensionalisation (must cancel).
    auxiliary : list of sympy.Symbol
        Symbols allowed in the equations that must drop out of the characteristic polynomial.
    symbols : dict, optional
        Parameter name -> symbol, when ``parameters`` are ParameterSpecs.

    Raises
    ------
    ValueError
        Naming the problem: a symbol that is not a declared parameter, a function that is not an
        unknown, an unknown without equation, duplicate names, a non-linear or inhomogeneous equation.
    """
    if not isinstance(name, str) or not name.isidentifier():
        raise ValueError(f"model name must be an identifier, got {name!r}")
    labelled = []
    for i, eq in enumerate(equations):
        label, eq = (eq if isinstance(eq, tuple) else (str(i + 1), eq))
        if not isinstance(eq, sp.Eq):
            raise ValueError(f"equation ({label}) must be a sympy.Eq, got {type(eq).__name__}")
        labelled.append((str(label), eq))
    unknowns = list(unknowns)
    for u in unknowns:
        if not (isinstance(u, sp.Function) or (hasattr(u, "func") and isinstance(u, sp.core.function.AppliedUndef))) \
                or u.args != (TIME,):
            raise ValueError(f"unknown {u} must be a function of shimmy_sym.symbolic.define.TIME (use state())")
    names = [str(u.func) for u in unknowns]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise ValueError(f"unknown(s) {dup} listed twice")
    # parameters and their symbols
    if symbols is None:
        specs, symbols = [], {}
        for p in parameters:
            if not isinstance(p, sp.Symbol) or p not in _SPECS:
                raise ValueError(f"parameter {p!r} was not made by shimmy_sym.symbolic.define.parameter()")
            specs.append(_SPECS[p])
            symbols[_SPECS[p].name] = p
    else:
        specs = list(parameters)
        missing = [s.name for s in specs if s.name not in symbols]
        if missing:
            raise ValueError(f"no symbol for parameter(s) {missing}")
    pnames = [s.name for s in specs]
    dup = sorted({n for n in pnames if pnames.count(n) > 1})
    if dup:
        raise ValueError(f"parameter name(s) {dup} declared twice")
    # symbols and functions used by the equations
    allowed = {TIME, *symbols.values(), *references, *auxiliary, *(nondimensional or {})}
    used_functions = set()
    for label, eq in labelled:
        expr = eq.lhs - eq.rhs
        stray = sorted(str(s) for s in expr.free_symbols - allowed)
        if stray:
            raise ValueError(f"equation ({label}) uses symbol(s) {stray} that are not declared parameters "
                             f"(declared: {pnames})")
        funcs = _functions(expr)
        unknown_funcs = sorted(str(f.func) for f in funcs - set(unknowns))
        if unknown_funcs:
            raise ValueError(f"equation ({label}) uses function(s) {unknown_funcs} that are not listed unknowns")
        used_functions |= funcs
    unused = [str(u.func) for u in unknowns if u not in used_functions]
    if unused:
        raise ValueError(f"unknown(s) {unused} appear in no equation")
    if len(labelled) != len(unknowns):
        raise ValueError(f"{len(labelled)} equations for {len(unknowns)} unknowns {names}: every state needs "
                         "exactly one equation (a state without an equation, or an equation too many)")
    variable = s_time if variable is None else variable
    return ModelDefinition(
        name=name, tyre=tyre, title=title or name, equations=labelled, unknowns=unknowns, parameters=specs,
        symbols=symbols, nondimensional=nondimensional,
        laplace_substitution=s_time if laplace_substitution is None else laplace_substitution,
        variable=variable, variable_meaning=variable_meaning or f"{variable}: time Laplace variable [rad/s]",
        leading_coefficient=leading_coefficient, references=list(references), citation=citation)


