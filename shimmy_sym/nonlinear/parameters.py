"""The parameters of a non-linear shimmy problem: the linear model's plus the non-linear elements'.

One place splits ``**params`` into the linear model's parameters (validated by the model, defaults
filled) and the non-linear ones (``alpha_sl``, ``K``, ``delta``, ``characteristic``), and maps the tyre
to the lag of (6.11) (:func:`shimmy_sym.numeric.geometry.lag_geometry`).
"""
from __future__ import annotations

import math
from typing import NamedTuple, Optional

import numpy as np

from shimmy_sym.nonlinear._checks import real
from shimmy_sym.nonlinear.elements import check_alpha_sl, check_characteristic
from shimmy_sym.numeric.base import require_model
from shimmy_sym.numeric.geometry import lag_geometry

__all__ = ["SMALL_ANGLE_LIMIT", "SplitParameters", "split_parameters", "has_memory_counterpart", "MEMORY_TYRES", "lag", "MAX_PLAY", "MIN_PLAY", "MAX_MAGNITUDE", "MIN_POSITIVE"]

#: largest half play delta [rad]: the play is a clearance in the steering, smaller than a quarter turn
MAX_PLAY = math.pi / 2
#: smallest non-zero half play delta [rad]: a clearance below 1e-9 rad is not resolved by the contact events
#: of the simulation (the yaw angle's rounding)
MIN_PLAY = 1e-9
#: largest yaw amplitude [rad] (about 14 deg) the small-angle kinematics of (6.11), (6.35) represent to about 1 %:
#: sin(0.25) = 0.2474 (1.0 % below 0.25), cos(0.25) = 0.969 (3 % below 1); a limit cycle or a motion above it
#: is reported with a warning (its amplitude is outside the validity of the equations)
SMALL_ANGLE_LIMIT = 0.25
#: largest |value| of a linear parameter in a non-linear problem: the groups of (6.10)/(6.40) are O(0.01 - 100);
#: beyond 1e6 the equations overflow or are too stiff for the integrators' tolerances
MAX_MAGNITUDE = 1e6
#: smallest value of a positive parameter (V, sigma, m) in a non-linear problem: V^2 psi'' and the lag's
#: 1/sigma would underflow or be too fast to integrate
MIN_POSITIVE = 1e-6

#: models with a non-linear counterpart: third order (everything) and fifth order (harmonic balance, simulation)
THIRD_ORDER = ("trailing_wheel",)
FIFTH_ORDER = ("trailing_wheel", "yaw_lateral")
#: tyres with memory that have a non-linear counterpart (:mod:`shimmy_sym.nonlinear.delayed`): trailing wheel
MEMORY_TYRES = ("von_schlippe",)


class SplitParameters(NamedTuple):
    """The parameters of a non-linear problem (a tuple: unpacks as ``p, alpha_sl, K, delta, characteristic``).

    Attributes
    ----------
    linear : dict
        Every parameter of the linear model (floats, defaults filled).
    alpha_sl : float or None
        Sliding slip angle [rad]; None: linear tyre.
    K : float
        Dry-friction moment (non-dimensional like c_psi), 0: none.
    delta : float
        Half the angle of play [rad], 0: none.
    characteristic : str
        Tyre characteristic, ``"brush"`` or ``"smooth"``.
    """

    linear: dict
    alpha_sl: Optional[float]
    K: float
    delta: float
    characteristic: str


def _has_nonlinear_counterpart(model, fifth_order, memory=False):
    """A built-in polynomial model (Hurwitz minors: the equivalent system of (6.88)) with the right name; with
    ``memory`` the trailing wheel with the Von Schlippe tyre."""
    if memory:
        return model.name == "trailing_wheel" and getattr(model, "tyre", None) in MEMORY_TYRES
    allowed = FIFTH_ORDER if fifth_order else THIRD_ORDER
    return model.name in allowed and callable(getattr(model, "hurwitz", None))


def has_memory_counterpart(model) -> bool:
    """True for a model whose non-linear counterpart has tyre memory (:mod:`shimmy_sym.nonlinear.delayed`):
    the trailing wheel with the Von Schlippe tyre.

    Parameters
    ----------
    model : LinearModel
    """
    return _has_nonlinear_counterpart(model, False, memory=True)


def split_parameters(model, params, fifth_order=False, memory=False) -> SplitParameters:
    """Validated linear and non-linear parameters of a non-linear shimmy problem.

    Parameters
    ----------
    model : Model
        ``ss.model("trailing_wheel")`` (straight_tangent or single_point tyre); with ``fifth_order`` also
        ``ss.model("yaw_lateral")``.
    params : dict
        Linear parameters (``V`` required) and the non-linear ones: ``alpha_sl`` (sliding slip angle [rad];
        omitted: linear tyre), ``K`` (dry friction, like c_psi), ``delta`` (half the play [rad]),
        ``characteristic`` ("brush" or "smooth").
    fifth_order : bool
        Accept the fifth-order yaw_lateral model (harmonic balance and simulation).
    memory : bool
        Accept (only) the trailing wheel with the Von Schlippe tyre (:mod:`shimmy_sym.nonlinear.delayed`).

    Returns
    -------
    SplitParameters

    Raises
    ------
    TypeError
        ``model`` not a model object, ``params`` not a dict, a non-linear parameter not a number
        (``characteristic`` not a string).
    ValueError
        A model without a non-linear counterpart (e.g. with tyre memory), an invalid or missing value,
        a linear parameter beyond :data:`MAX_MAGNITUDE` (or a positive one below :data:`MIN_POSITIVE`),
        play without friction, C_gyr != 0, play on the yaw_lateral model.
    """
    require_model(model)
    if not isinstance(params, dict):
        raise TypeError(f"params must be a dict of parameter values, got {type(params).__name__}")
    if not _has_nonlinear_counterpart(model, fifth_order, memory):
        raise ValueError(f"non-linear shimmy is implemented for the third-order trailing_wheel (straight_tangent "
                         f"or single_point tyre){' and yaw_lateral (harmonic balance)' if fifth_order else ''}"
                         f"; with tyre memory for the trailing_wheel with the Von Schlippe tyre (tyre='von_schlippe': "
                         f"simulate and limit_cycles), got {model.key!r}")
    p = dict(params)
    characteristic = p.pop("characteristic", "brush")
    check_characteristic(characteristic)
    alpha_sl = p.pop("alpha_sl", None)
    K = real("K", p.pop("K", 0.0), lo=0.0, what="dry-friction moment, non-dimensional like c_psi")
    delta = real("delta", p.pop("delta", 0.0), lo=0.0, hi=MAX_PLAY, what="half the angle of play [rad]")
    if alpha_sl is not None:
        check_alpha_sl(alpha_sl)
    if 0 < delta < MIN_PLAY:
        raise ValueError(f"delta (half the angle of play [rad]) must be 0 or >= MIN_PLAY = {MIN_PLAY:g}, got {delta!r}")
    if delta > 0 and K == 0:
        raise ValueError("delta (play) is in series with the dry friction: it needs K > 0")
    for name, value in p.items():
        if np.ndim(value) != 0:
            raise ValueError(f"parameter {name!r} must be a scalar here, got shape {np.shape(value)}")
    model.validate(**p)      # unknown names, domains, NaN
    full = {n: float(p[n]) if n in p else s.default for n, s in model.parameter_specs.items()}
    if full["V"] is None:
        raise ValueError("parameter 'V' (speed V_ of (6.10)) is required")
    for name, value in full.items():
        spec = model.parameter_specs[name]
        if value is not None and abs(value) > MAX_MAGNITUDE:
            raise ValueError(f"parameter {name!r} ({spec.description}) must be within +-MAX_MAGNITUDE = "
                             f"{MAX_MAGNITUDE:g} for the non-linear problem, got {value!r}")
        if value is not None and spec.domain == "positive" and value < MIN_POSITIVE:
            raise ValueError(f"parameter {name!r} ({spec.description}) must be >= MIN_POSITIVE = {MIN_POSITIVE:g} "
                             f"for the non-linear problem, got {value!r}")
    if full.get("C_gyr", 0.0):
        raise ValueError("non-linear shimmy here covers C_gyr = 0")
    if model.name == "yaw_lateral" and delta > 0:
        raise ValueError("play (delta > 0) is implemented for the trailing_wheel only")
    return SplitParameters(full, (float(alpha_sl) if alpha_sl is not None else None), K, delta, characteristic)


def lag(model, p):
    """``(a, sigma)`` of the lag in (6.11) for the model's tyre (single point: ``a = 0``, ``sigma + a``).

    Parameters
    ----------
    model : Model
        A trailing_wheel model.
    p : dict
        Its parameters (``a``, ``sigma``), e.g. ``split_parameters(...).linear``.
    """
    return lag_geometry(model.tyre, p["a"], p["sigma"])
