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

from shimmy_sym.symbolic.build import build
from shimmy_sym.symbolic.definitions import TIME, TyreBlock, define_model, parameter, state, tyre

__all__ = ["TIME", "parameter", "state", "tyre", "TyreBlock", "define_model", "build", "load_factory"]


def load_factory(spec: str):
    """``"path/to/model.py:factory"`` -> the Model built from the factory's definition.

    The factory is called without arguments and returns a ModelDefinition (or a Model).

    Parameters
    ----------
    spec : str
    """
    if ":" not in spec:
        raise ValueError(f"expected path/to/model.py:factory, got {spec!r}")
    path, func = spec.rsplit(":", 1)
    file = Path(path)
    if not file.is_file():
        raise ValueError(f"model file {path!r} not found")
    mod_name = f"shimmy_user_{hashlib.sha256(str(file.resolve()).encode()).hexdigest()[:8]}"
    module_spec = importlib.util.spec_from_file_location(mod_name, file)
    module = importlib.util.module_from_spec(module_spec)
    sys.modules[mod_name] = module
    module_spec.loader.exec_module(module)
    if not hasattr(module, func):
        raise ValueError(f"{path} has no function {func!r}")
    out = getattr(module, func)()
    from shimmy_sym.numeric.polynomial import Model
    if isinstance(out, Model):
        return out
    return build(out)
