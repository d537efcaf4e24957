"""The sympy-free registry of models: built-in variants from ``generated/``, tyre variants, user models.

One place for what exists: the built-in model names and their tyre variants (read from the manifest
that ``make derive`` writes), the tyre models of chapter 5 that the chapter uses, the force laws of the
tyres with memory, and the user models built at run time (:func:`shimmy_sym.symbolic.define.build`).
:func:`resolve_key` turns a name, tyre and force law into a variant key
(:func:`shimmy_sym.numeric.factory.model` builds the model object).
"""
from __future__ import annotations

import functools
import json
from pathlib import Path

from shimmy_sym.numeric.paths import generated_dir

__all__ = ["POLYNOMIAL_TYRES", "DELAY_TYRES", "TYRE_MODELS", "TYRE_FORCES", "available_keys", "delay_keys",
           "load_metadata", "model_dir", "register_model", "user_definition", "resolve_key", "models"]

#: tyres without memory: a polynomial characteristic equation (straight tangent (5.125-127), single point)
POLYNOMIAL_TYRES = ("straight_tangent", "single_point")
#: tyres with memory (Von Schlippe, exact stretched string): a characteristic quasi-polynomial
DELAY_TYRES = ("von_schlippe", "exact_string")
#: every tyre model of the chapter (frequency responses, zero-energy circles)
TYRE_MODELS = POLYNOMIAL_TYRES + DELAY_TYRES
#: force laws of the tyres with memory: normalised to C_Falpha and t, or the string's own trail
TYRE_FORCES = ("normalised", "string")

#: user models: key -> (metadata, folder of their files, the definition they were built from)
_USER_MODELS: dict = {}


def register_model(key: str, meta: dict, folder, definition=None) -> None:
    """Make a user model's generated files known to the numeric side.

    Parameters
    ----------
    key : str
        Unique key (``name@hash``).
    meta : dict
        Its metadata (the ``<key>.json`` written with the files).
    folder : Path
        Folder of its files (in the user's cache, not ``generated/``).
    definition : object, optional
        The :class:`~shimmy_sym.symbolic.models.ModelDefinition` it was built from (kept opaque here: the
        numeric side never imports sympy); the symbolic attributes of the model derive from it.
    """
    _USER_MODELS[key] = (meta, Path(folder), definition)


def user_definition(key: str):
    """The definition a user model was built from (``None`` for the book's models).

    Parameters
    ----------
    key : str
    """
    entry = _USER_MODELS.get(key)
    return entry[2] if entry else None


def model_dir(key: str) -> Path:
    """Folder with the generated files of a model variant (user cache or ``generated/``).

    Parameters
    ----------
    key : str
    """
    if key in _USER_MODELS:
        return _USER_MODELS[key][1]
    return generated_dir()


def load_metadata(key: str) -> dict:
    """Metadata written by ``make derive`` (or by ``build``) for one model variant.

    Parameters
    ----------
    key : str
        Model variant key.
    """
    if key in _USER_MODELS:
        return _USER_MODELS[key][0]
    return _load_generated_metadata(key)


@functools.lru_cache(maxsize=None)
def _load_generated_metadata(key: str) -> dict:
    path = generated_dir() / f"{key}.json"
    if not path.is_file():
        raise ValueError(f"no generated model {key!r} in {path.parent}")
    return json.loads(path.read_text())


@functools.lru_cache(maxsize=None)
def _manifest() -> dict:
    return json.loads((generated_dir() / "MANIFEST.json").read_text())


def available_keys() -> list[str]:
    """Polynomial model variant keys listed in the manifest."""
    return list(_manifest()["models"])


def delay_keys() -> list[str]:
    """Delay (memory-tyre) model variant keys listed in the manifest."""
    return list(_manifest().get("delay_models", []))


def models() -> list[str]:
    """Names of the built-in models, e.g. ``['rigid_wheel', 'trailing_wheel', 'yaw_lateral']``."""
    return sorted({k.split("-")[0] for k in available_keys()})


def resolve_key(name: str, tyre: str | None = None, tyre_forces: str | None = None) -> str:
    """The variant key of a built-in model, tyre and force law; ``ValueError`` naming the choices.

    Parameters
    ----------
    name : str
        Model name (one of :func:`models`).
    tyre : str, optional
        Tyre variant (default: the model's default tyre).
    tyre_forces : str, optional
        Force law of a tyre with memory (one of :data:`TYRE_FORCES`, default ``"normalised"``).
    """
    names = models()
    if not isinstance(name, str) or name not in names:
        raise ValueError(f"unknown model {name!r}; choose one of {names}")
    if tyre is not None and not isinstance(tyre, str):
        raise ValueError(f"tyre must be a string, got {tyre!r}")
    keys = available_keys()
    tyres = [k.split("-", 1)[1] for k in keys if k.startswith(name + "-")]
    memory = sorted({k.split("-")[1] for k in delay_keys() if k.startswith(name + "-")})
    if tyre in memory:
        forces = "normalised" if tyre_forces is None else tyre_forces
        if forces not in TYRE_FORCES:
            raise ValueError(f"tyre_forces must be one of {list(TYRE_FORCES)}, got {tyre_forces!r}")
        return f"{name}-{tyre}-{forces}"
    if tyre_forces is not None:
        raise ValueError(f"tyre_forces applies to the tyres with memory {list(DELAY_TYRES)} only, got tyre={tyre!r}")
    if tyre == "":
        raise ValueError(f"tyre must be one of {sorted(tyres) + memory} for model {name!r}, got ''")
    if not tyres:
        if tyre is not None:
            if tyre in TYRE_MODELS:
                raise ValueError(f"model {name!r} has no tyre option (got tyre={tyre!r}); the tyre variants "
                                 f"belong to trailing_wheel")
            raise ValueError(f"model {name!r} has no tyre option (got tyre={tyre!r})")
        return name
    tyre = tyre or load_metadata(f"{name}-{tyres[0]}").get("default_tyre", tyres[0])
    if tyre not in tyres:
        raise ValueError(f"tyre must be one of {sorted(tyres) + memory} for model {name!r}, got {tyre!r}")
    return f"{name}-{tyre}"
