"""Bring your own model: linear equations of motion in sympy -> the same model object as ``ss.model``.

A user writes the equations once, with the helpers here::

    import sympy as sp
    from shimmy_sym.symbolic import define as D

    t = D.TIME
    I, k, c, e, V = (D.parameter(n, unit=u, default=d, domain=dom) for n, u, d, dom in (...))
    psi = D.state("psi", r"\\psi")
    ybar = D.state("ybar", r"\\bar{y}")
    tyre = D.tyre(psi, ybar, V, a=..., sigma=..., C_Falpha=..., C_Malpha=...)   # (6.2)-(6.7)
    eqs = [("1", sp.Eq(I * psi.diff(t, 2) + k * psi.diff(t) + c * psi, -e * tyre.F_y + tyre.M_z)),
           *tyre.equations, ("2", sp.Eq(ybar, -e * psi))]
    m = D.build(D.define_model("my_wheel", eqs, [psi, ybar, *tyre.unknowns], [I, k, c, e, V, ...]))

``build`` runs the unchanged pipeline (Laplace matrix, determinant, nested Hurwitz minors, reduced
conditions), generates the casadi evaluators and their C code into the user's cache
(``shimmy_sym.numeric.loader.cache_dir()/models``, keyed by a hash of the definition, so a second
``build`` of the same model loads in milliseconds) and returns a :class:`~shimmy_sym.numeric.polynomial.Model`:
``coefficients``, ``hurwitz``, ``is_stable``, ``eigenvalues``, ``state_space``, ``char_poly``,
``latex``, ``ss.trace``, ``ss.stability_chart`` all work on it.  The book's models are built by the
same :func:`define_model` (``shimmy_sym.symbolic.models``).
"""
from __future__ import annotations

import dataclasses
import hashlib
import importlib.util
import json
import sys
from dataclasses import dataclass
from pathlib import Path

import casadi
import sympy as sp

from shimmy_sym.numeric.parameters import DOMAINS, ParameterSpec
from shimmy_sym.symbolic.models import LATEX_NAMES, TIME, ModelDefinition, _straight_tangent_tyre, s_time

__all__ = ["TIME", "parameter", "state", "tyre", "TyreBlock", "define_model", "build", "load_factory"]

_ASSUME = {"real": {"real": True}, "positive": {"positive": True}, "nonnegative": {"nonnegative": True, "real": True}}
#: symbol -> its ParameterSpec, for symbols made by :func:`parameter`
_SPECS: dict = {}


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
        LaTeX symbol (default: the name).
    """
    if not isinstance(name, str) or not name.isidentifier():
        raise ValueError(f"parameter name must be a Python identifier, got {name!r}")
    if domain not in DOMAINS:
        raise ValueError(f"parameter {name!r}: domain must be one of {sorted(DOMAINS)}, got {domain!r}")
    if default is not None:
        default = float(default)
    spec = ParameterSpec(name=name, latex=latex or name, description=description or name, unit=unit,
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
    """
    if not isinstance(name, str) or not name.isidentifier():
        raise ValueError(f"state name must be a Python identifier, got {name!r}")
    f = sp.Function(name, real=True)(TIME)
    LATEX_NAMES[f] = latex or name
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
    eqs, unknowns, Fy, Mz = _straight_tangent_tyre(psi, ybar, V, contact_offset=offset, relaxation=relaxation,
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


# ----------------------------------------------------------------------------- build
def _digest(defn: ModelDefinition) -> str:
    from shimmy_sym import __version__
    parts = [defn.name, str(defn.tyre), sp.srepr([eq for _, eq in defn.equations]), sp.srepr(defn.unknowns),
             json.dumps([vars(p) if not hasattr(p, "__dataclass_fields__") else
                         {k: getattr(p, k) for k in p.__dataclass_fields__} for p in defn.parameters], sort_keys=True),
             sp.srepr(defn.variable), sp.srepr(defn.laplace_substitution), sp.srepr(defn.leading_coefficient),
             sp.srepr(sorted((sp.srepr(k), sp.srepr(v)) for k, v in (defn.nondimensional or {}).items())),
             sp.__version__, casadi.__version__, __version__]
    # the generator's own code: a changed pipeline or code generator regenerates cached models
    here = Path(__file__).resolve().parent
    parts += [(here / f).read_text() for f in ("pipeline.py", "codegen.py", "generate.py", "models.py")]
    return hashlib.sha256("\n".join(parts).encode()).hexdigest()[:12]


def build(defn: ModelDefinition, directory=None):
    """Derive a model through the pipeline, generate its evaluators into the user's cache, return the Model.

    Parameters
    ----------
    defn : ModelDefinition
        From :func:`define_model`.
    directory : str or Path, optional
        Where the generated files go (default ``cache_dir()/models/<name>-<hash>``); never the package's
        ``generated/``.

    Returns
    -------
    Model
        The same class as ``ss.model(...)``.
    """
    from shimmy_sym.numeric.paths import cache_dir
    from shimmy_sym.numeric.polynomial import Model
    from shimmy_sym.numeric.registry import register_model
    from shimmy_sym.symbolic.generate import variant_files
    from shimmy_sym.symbolic.pipeline import derive_definition
    if not isinstance(defn, ModelDefinition):
        raise ValueError(f"build() takes the result of define_model(), got {type(defn).__name__}")
    digest = _digest(defn)
    key = f"{defn.key}@{digest}"
    folder = Path(directory) if directory is not None else cache_dir() / "models" / f"{defn.key}-{digest}"
    meta_path = folder / f"{key}.json"
    keyed = dataclasses.replace(defn, unique_key=key)
    if not meta_path.is_file():
        files = variant_files(derive_definition(keyed), "shimmy_sym.symbolic.define.build", job="user model")
        for rel, text in files.items():
            path = folder / rel
            path.parent.mkdir(parents=True, exist_ok=True)
            tmp = path.with_suffix(path.suffix + ".tmp")
            tmp.write_text(text)
            tmp.replace(path)  # atomic: a parallel build never sees half a file
    register_model(key, json.loads(meta_path.read_text()), folder, definition=keyed)
    return Model(key)


def load_factory(spec: str):
    """``"path/to/model.py:factory"`` -> the Model built from the factory's definition.

    The file is executed as Python code (like an import, with the rights of the caller): load only
    model files you trust.  The factory is called without arguments and returns a ModelDefinition
    (or a Model).

    Parameters
    ----------
    spec : str
        ``path/to/model.py:factory``: a Python file and the name of a function in it.

    Raises
    ------
    ValueError
        Naming the file and the problem: the file is missing or not a ``.py`` file, executing it fails
        (a syntax error, a failed import, an exception, ``sys.exit``), the factory is missing, needs
        arguments or raises, or its result is not a model definition.
    """
    import inspect
    if not isinstance(spec, str) or ":" not in spec:
        raise ValueError(f"expected path/to/model.py:factory, got {spec!r}")
    path, func = spec.rsplit(":", 1)
    file = Path(path)
    if not func.isidentifier():
        raise ValueError(f"expected path/to/model.py:factory with a function name after ':', got {spec!r}")
    if not file.exists():
        raise ValueError(f"model file {path!r} not found")
    if not file.is_file():
        raise ValueError(f"model file {path!r} is not a file")
    if file.suffix != ".py":
        raise ValueError(f"model file {path!r} is not a Python file (.py)")
    mod_name = f"shimmy_user_{hashlib.sha256(str(file.resolve()).encode()).hexdigest()[:8]}"
    module_spec = importlib.util.spec_from_file_location(mod_name, file)
    if module_spec is None or module_spec.loader is None:
        raise ValueError(f"model file {path!r} cannot be loaded as a Python module")
    module = importlib.util.module_from_spec(module_spec)
    sys.modules[mod_name] = module
    try:
        module_spec.loader.exec_module(module)
    except SyntaxError as exc:
        sys.modules.pop(mod_name, None)
        raise ValueError(f"{path}: syntax error on line {exc.lineno}: {exc.msg}") from exc
    except ImportError as exc:
        sys.modules.pop(mod_name, None)
        raise ValueError(f"{path}: an import failed while executing the model file: {exc}") from exc
    except SystemExit as exc:
        sys.modules.pop(mod_name, None)
        raise ValueError(f"{path}: the model file called sys.exit({exc.code!r}) while being executed") from exc
    except Exception as exc:
        sys.modules.pop(mod_name, None)
        raise ValueError(f"{path}: executing the model file raised {type(exc).__name__}: {exc}") from exc
    if not hasattr(module, func):
        raise ValueError(f"{path} has no function {func!r}")
    factory = getattr(module, func)
    if not callable(factory):
        raise ValueError(f"{path}: {func!r} is not a function (got {type(factory).__name__})")
    try:
        signature = inspect.signature(factory)
    except (TypeError, ValueError):  # no signature to read (a builtin): the call tells
        signature = None
    if signature is not None:
        try:
            signature.bind()
        except TypeError:
            raise ValueError(f"{path}: {func}{signature} needs arguments; the factory is called without "
                             "arguments") from None
    try:
        out = factory()
    except SystemExit as exc:
        raise ValueError(f"{path}: {func}() called sys.exit({exc.code!r})") from exc
    except Exception as exc:
        raise ValueError(f"{path}: {func}() raised {type(exc).__name__}: {exc}") from exc
    from shimmy_sym.numeric.polynomial import Model
    if isinstance(out, Model):
        return out
    if not isinstance(out, ModelDefinition):
        raise ValueError(f"{path}: {func}() returned {type(out).__name__}, not a model definition "
                         "(shimmy_sym.symbolic.define.define_model(...)) or a Model")
    try:
        return build(out)
    except ValueError as exc:
        raise ValueError(f"{path}:{func}: {exc}") from exc
