"""Build a model object from its name: the one place that chooses the model class."""
from __future__ import annotations

import functools

from shimmy_sym.numeric.delay import DelayModel
from shimmy_sym.numeric.polynomial import Model
from shimmy_sym.numeric.registry import delay_keys, models, resolve_key

__all__ = ["model", "models"]


def model(name: str, tyre: str | None = None, tyre_forces: str | None = None):
    """A built-in model by name.

    Parameters
    ----------
    name : {"trailing_wheel", "rigid_wheel", "yaw_lateral"}
    tyre : {"straight_tangent", "single_point", "von_schlippe", "exact_string"}, optional
        Tyre model of ``trailing_wheel`` (default ``"straight_tangent"``).  The two tyres with memory
        give a :class:`~shimmy_sym.numeric.delay.DelayModel` (characteristic quasi-polynomial with the delay
        ``e^{-2 a p}``; same parameter names), for ``trailing_wheel`` and ``yaw_lateral`` (whose default is
        its straight tangent (6.35)-(6.40)).
    tyre_forces : {"normalised", "string"}, optional
        Force law of the memory tyres (default ``"normalised"``: C_Falpha and t as given; ``"string"``:
        the physical string's own trail, t not a parameter).

    Returns
    -------
    LinearModel
        A :class:`~shimmy_sym.numeric.polynomial.Model` or :class:`~shimmy_sym.numeric.delay.DelayModel`;
        both satisfy :class:`~shimmy_sym.numeric.base.LinearModel`.
    """
    key = resolve_key(name, tyre, tyre_forces)
    return _delay_model(key) if key in delay_keys() else Model(key)


@functools.lru_cache(maxsize=None)
def _delay_model(key: str) -> DelayModel:
    # delay models bind compiled coefficient maps: one object per variant
    return DelayModel(key)
