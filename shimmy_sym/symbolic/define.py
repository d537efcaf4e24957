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
(``shimmy_sym.numeric.paths.cache_dir()/models``, keyed by a hash of the definition, so a second
``build`` of the same model loads in milliseconds) and returns a :class:`~shimmy_sym.numeric.polynomial.Model`:
``coefficients``, ``hurwitz``, ``is_stable``, ``eigenvalues``, ``state_space``, ``char_poly``,
``latex``, ``ss.trace``, ``ss.stability_chart`` all work on it.  The book's models are built by the
same :func:`define_model` (``shimmy_sym.symbolic.models``).
"""
from __future__ import annotations

import hashlib
import importlib.util
import sys
from pathlib import Path

from shimmy_sym.numeric.paths import MAX_FILE_BYTES
from shimmy_sym.numeric.polynomial import Model
from shimmy_sym.symbolic.build import build
from shimmy_sym.symbolic.definitions import TIME, TyreBlock, define_model, parameter, state, tyre
from shimmy_sym.symbolic.symbols import ModelDefinition

__all__ = ["TIME", "parameter", "state", "tyre", "TyreBlock", "define_model", "build", "load_factory"]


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
    if file.stat().st_size > MAX_FILE_BYTES:
        raise ValueError(f"model file {path!r} is larger than {MAX_FILE_BYTES} bytes (MAX_FILE_BYTES): not a "
                         "model file this program reads")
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
    if isinstance(out, Model):
        return out
    if not isinstance(out, ModelDefinition):
        raise ValueError(f"{path}: {func}() returned {type(out).__name__}, not a model definition "
                         "(shimmy_sym.symbolic.define.define_model(...)) or a Model")
    try:
        return build(out)
    except ValueError as exc:
        raise ValueError(f"{path}:{func}: {exc}") from exc
