"""Argument checks of the non-linear layer: a ``TypeError`` or ``ValueError`` naming the argument.

Every public function of :mod:`shimmy_sym.nonlinear` checks its numbers here before numpy, scipy or casadi
see them, so a wrong type, a NaN or a value outside the documented range is reported by name (never as a
traceback from inside an integrator).
"""
from __future__ import annotations

import math
import numbers

import numpy as np


def _describe(value):
    if isinstance(value, str):
        return f"the string {value!r}"
    if value is None:
        return "None"
    return f"{type(value).__name__} {value!r}"


def real(name, value, *, lo=None, hi=None, lo_open=False, hi_open=False, what="", unit=""):
    """``value`` as a float: a real number (not a bool, string, None or array), finite, within [lo, hi].

    Parameters
    ----------
    name : str
        The argument's name, for the message.
    value : object
        What the caller passed.
    lo, hi : float, optional
        Allowed range (inclusive unless ``lo_open`` / ``hi_open``).
    lo_open, hi_open : bool
        Exclude the bound.
    what : str
        What the argument means, for the message (``"name (what) must be ..."``).
    unit : str
        Unit shown after the range (``"name must be in [lo, hi] [unit]"``).

    Returns
    -------
    float

    Raises
    ------
    TypeError
        Not a real number.
    ValueError
        NaN, infinite or out of range.
    """
    label = f"{name} ({what})" if what else name
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value[()]
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError(f"{label} must be a real number, got {_describe(value)}")
    x = float(value)
    if not math.isfinite(x):
        raise ValueError(f"{label} must be finite, got {value!r}")
    below = lo is not None and (x <= lo if lo_open else x < lo)
    above = hi is not None and (x >= hi if hi_open else x > hi)
    if below or above:
        left = "any" if lo is None else f"{'(' if lo_open else '['}{lo:.6g}"
        right = "any" if hi is None else f"{hi:.6g}{')' if hi_open else ']'}"
        if lo is None:
            rng = f"{'<' if hi_open else '<='} {hi:.6g}"
        elif hi is None:
            rng = f"{'>' if lo_open else '>='} {lo:.6g}"
        else:
            rng = f"in {left}, {right}"
        raise ValueError(f"{label} must be {rng}{' ' + unit if unit else ''}, got {value!r}")
    return x


def count(name, value, *, lo, hi, what=""):
    """``value`` as an int: an integer (not a bool or float) within [lo, hi].

    Parameters
    ----------
    name : str
        The argument's name.
    value : object
        What the caller passed.
    lo, hi : int
        Allowed range, inclusive.
    what : str
        What the argument means, for the message.

    Returns
    -------
    int

    Raises
    ------
    TypeError
        Not an integer.
    ValueError
        Out of range.
    """
    label = f"{name} ({what})" if what else name
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value[()]
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{label} must be an integer, got {_describe(value)}")
    n = int(value)
    if not lo <= n <= hi:
        raise ValueError(f"{label} must be in [{lo}, {hi}], got {n}")
    return n


def choice(name, value, allowed):
    """``value`` if it is one of the strings ``allowed``; a ``ValueError`` (``TypeError`` for a non-string) otherwise.

    Parameters
    ----------
    name : str
        The argument's name.
    value : object
        What the caller passed.
    allowed : tuple of str
        The allowed values.
    """
    if not isinstance(value, str):
        raise TypeError(f"{name} must be one of {allowed}, got {_describe(value)}")
    if value not in allowed:
        raise ValueError(f"{name} must be one of {allowed}, got {value!r}")
    return value
