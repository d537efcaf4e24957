"""Geometry of the lag of the tyres with a first-order relaxation (chapter 5), written once.

The straight-tangent tyre (5.125)-(5.127) takes the lateral deflection at the leading contact point, a
half contact length ``a`` ahead of the contact centre, with relaxation length ``sigma``; the single
contact point (5.130)-(5.132) is the same lag with ``a = 0`` and relaxation length ``sigma + a`` (text
under (6.13)).  Lengths in units of ``a_o`` (non-dimensional, (6.10)).  No sympy here.
"""
from __future__ import annotations

__all__ = ["LAG_TYRES", "lag_geometry"]

#: tyres whose lag is the first-order equation (6.7) with the offset and relaxation length of lag_geometry
LAG_TYRES = ("straight_tangent", "single_point")


def lag_geometry(tyre, a, sigma):
    """``(offset, relaxation)`` of the lag (6.7) of a tyre with half contact length a and relaxation length sigma.

    ``sigma alpha'' + alpha' = psi - offset psi' - ybar'`` (``' = d/ds``): straight tangent
    ``(a, sigma)``; single contact point ``(0, sigma + a)``.

    Parameters
    ----------
    tyre : {"straight_tangent", "single_point"}
    a : float or array
        Half contact length [a_o].
    sigma : float or array
        Relaxation length [a_o].

    Returns
    -------
    offset, relaxation : float or array
        Distance of the lag point ahead of the contact centre and relaxation length of the lag [a_o].
    """
    if tyre == "straight_tangent":
        return a, sigma
    if tyre == "single_point":
        return 0.0, sigma + a
    raise ValueError(f"tyre must be one of {LAG_TYRES}, got {tyre!r}")
