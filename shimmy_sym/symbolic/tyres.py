"""The tyre without memory as a block of equations: (6.2)-(6.7), straight tangent or single contact point."""
from __future__ import annotations

import sympy as sp

from shimmy_sym.numeric.registry import POLYNOMIAL_TYRES
from shimmy_sym.symbolic.symbols import TIME, a_d, sigma_d, time_function

__all__ = ["straight_tangent_tyre", "tyre_geometry"]


def straight_tangent_tyre(psi, ybar, V, *, contact_offset, relaxation, kappa, C_F, C_M):
    """Massless tyre with first-order lag: (6.2)-(6.7).

    ``contact_offset`` is the lag point's distance ahead of the contact centre
    (``a`` for the straight tangent, 0 for the single contact point) and
    ``relaxation`` the relaxation length (``sigma``, or ``sigma + a`` for the
    single point).  Returns (equations, unknowns, F_y, M_z).

    Parameters
    ----------
    psi, ybar : sympy functions of TIME
        Yaw angle and lateral displacement of the contact centre.
    V : sympy expression
        Speed.
    contact_offset, relaxation, kappa, C_F, C_M : sympy expressions
        Lag-point offset, relaxation length, tread-width damping (6.5), cornering and aligning stiffness.
    """
    Fy, Mz, alpha, v1 = (time_function("F_y", "F_{y}"), time_function("M_z", "M_{z}"),
                         time_function("alpha_t", r"\alpha'"), time_function("v_1", "v_{1}"))
    d = sp.Derivative
    eqs = [
        ("6.2", sp.Eq(Fy, C_F * alpha)),
        ("6.3-6.5", sp.Eq(Mz, -C_M * alpha - kappa * d(psi, TIME) / V)),
        ("6.6", sp.Eq(alpha, v1 / relaxation)),
        ("6.7", sp.Eq(d(v1, TIME) / V + v1 / relaxation,
                      psi - contact_offset * d(psi, TIME) / V - d(ybar, TIME) / V)),
    ]
    return eqs, [Fy, Mz, alpha, v1], Fy, Mz


def tyre_geometry(tyre):
    """``(contact offset, relaxation length)`` of a tyre without memory: ``(a, sigma)`` for the straight
    tangent, ``(0, sigma + a)`` for the single contact point (text under (6.13)).

    Parameters
    ----------
    tyre : {"straight_tangent", "single_point"}
    """
    if tyre == "straight_tangent":
        return a_d, sigma_d
    if tyre == "single_point":
        # Text under (6.13): a = 0 and relaxation length sigma + a.
        return sp.Integer(0), sigma_d + a_d
    raise ValueError(f"tyre must be one of {POLYNOMIAL_TYRES}, got {tyre!r}")


