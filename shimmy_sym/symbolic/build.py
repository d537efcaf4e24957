"""Build a user model: derive it through the pipeline, generate its evaluators into the user's cache, register it."""
from __future__ import annotations

import dataclasses
import hashlib
import json
from pathlib import Path

import casadi
import sympy as sp

from shimmy_sym.numeric.paths import cache_dir
from shimmy_sym.numeric.polynomial import Model
from shimmy_sym.numeric.registry import register_model
from shimmy_sym.symbolic.generate import variant_files
from shimmy_sym.symbolic.pipeline import derive_definition
from shimmy_sym.symbolic.symbols import ModelDefinition
from shimmy_sym.version import __version__

__all__ = ["build"]


def _digest(defn: ModelDefinition) -> str:
    parts = [defn.name, str(defn.tyre), sp.srepr([eq for _, eq in defn.equations]), sp.srepr(defn.unknowns),
             json.dumps([vars(p) if not hasattr(p, "__dataclass_fields__") else
                         {k: getattr(p, k) for k in p.__dataclass_fields__} for p in defn.parameters], sort_keys=True),
             sp.srepr(defn.variable), sp.srepr(defn.laplace_substitution), sp.srepr(defn.leading_coefficient),
             sp.srepr(sorted((sp.srepr(k), sp.srepr(v)) for k, v in (defn.nondimensional or {}).items())),
             sp.__version__, casadi.__version__, __version__]
    # the generator's own code: a changed pipeline, code generator or kernel writer regenerates cached models
    parts += [f.read_text() for f in generator_sources()]
    return hashlib.sha256("\n".join(parts).encode()).hexdigest()[:12]


def generator_sources() -> list:
    """The source files whose text keys a built user model: every module of :mod:`shimmy_sym.symbolic`.

    A user model's generated files (evaluators, SIMD kernel, metadata) are cached under a digest of its
    definition and of these files, so a new version of any of them (e.g. a kernel with a new entry point)
    builds the model again instead of loading files an older generator wrote.
    """
    return sorted(Path(__file__).resolve().parent.glob("*.py"))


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
    if not isinstance(defn, ModelDefinition):
        raise ValueError(f"build() takes the result of define_model(), got {type(defn).__name__}")
    digest = _digest(defn)
    key = f"{defn.key}@{digest}"
    folder = Path(directory) if directory is not None else cache_dir() / "models" / f"{defn.key}-{digest}"
    meta_path = folder / f"{key}.json"
    keyed = dataclasses.replace(defn, unique_key=key)
    meta = _cached_metadata(meta_path)
    if meta is None:                  # not built yet, or a damaged cache entry: (re)generate it
        files = variant_files(derive_definition(keyed), "shimmy_sym.symbolic.define.build", job="user model")
        for rel, text in files.items():
            path = folder / rel
            path.parent.mkdir(parents=True, exist_ok=True)
            tmp = path.with_suffix(path.suffix + ".tmp")
            tmp.write_text(text)
            tmp.replace(path)  # atomic: a parallel build never sees half a file
        meta = _cached_metadata(meta_path)
        if meta is None:
            raise ValueError(f"the generated metadata {meta_path} cannot be read back after building {defn.key!r}")
    register_model(key, meta, folder, definition=keyed)
    return Model(key)


def _cached_metadata(path: Path):
    """The metadata of a built user model, or ``None`` when it is missing or damaged (then it is rebuilt)."""
    try:
        meta = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError):
        return None
    needed = ("function", "c_source", "parameters", "order")
    if not isinstance(meta, dict) or any(k not in meta for k in needed):
        return None
    return meta


