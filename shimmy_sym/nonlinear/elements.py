"""The non-linear elements of Sec. 6.5, each law written once for numpy, plain floats and casadi.

Non-dimensional as (6.10): forces per C_Falpha, moments per C_Falpha a_o.

* degressive tyre: side force ``F(alpha')`` and aligning torque ``M(alpha')`` with small-slip stiffnesses
  1 and t, sliding slip angle ``alpha_sl`` [rad] -
  ``"brush"`` (Pacejka ch. 3, brush model with parabolic pressure; docs/nonlinear.md): ``u = alpha'/alpha_sl``,
  ``F = alpha' (1 - |u| + u^2/3)``, ``M = -t alpha' (1 - |u|)^3`` for ``|u| <= 1``, ``F = alpha_sl/3 sgn``,
  ``M = 0`` beyond; ``"smooth"``: ``F = alpha_sl tanh(alpha'/alpha_sl)``,
  ``M = -t alpha' / (1 + u^2)^2`` (odd and analytic at 0, so its describing function starts flat);
  together the total aligning moment about the steer axis ``f*(alpha') = e F - M`` that replaces
  ``(e + t) alpha'`` of (6.11);
* dry friction in the steering, moment ``K sgn(dpsi/dt)`` (K like c_psi, (6.85)), regularised for smooth
  solvers as ``K tanh(rate/epsilon)``; with free play ``+-delta`` [rad] in series it is an event-driven
  element (:func:`shimmy_sym.nonlinear.simulate`), its describing function (6.86)-(6.87) is in
  :mod:`shimmy_sym.nonlinear.describing`.

Each law takes an :class:`ArrayOps` (``NUMPY``; ``SCALAR`` and ``MATH`` for one state of a right-hand
side; ``CASADI`` for symbolic expressions), so simulation, harmonic balance and shooting evaluate the same formula.
"""
from __future__ import annotations

import math
from typing import Callable, NamedTuple

import numpy as np

from shimmy_sym.nonlinear._checks import choice, real

__all__ = ["TYRE_CHARACTERISTICS", "ALPHA_SL_RANGE", "ArrayOps", "NUMPY", "SCALAR", "MATH", "CASADI", "check_alpha_sl",
           "check_characteristic",
           "side_force", "self_aligning_torque", "steer_moment", "friction_moment", "tyre_force", "aligning_torque"]

TYRE_CHARACTERISTICS = ("brush", "smooth")
#: allowed sliding slip angles [rad]: a slip angle is below 90 degrees; below 1e-6 rad the tyre would slide at
#: every disturbance the integrator resolves (and ``(alpha'/alpha_sl)^4`` of the smooth law overflows)
ALPHA_SL_RANGE = (1e-6, math.pi / 2)


class ArrayOps(NamedTuple):
    """The array functions the element laws use, for one array namespace.

    Attributes
    ----------
    abs, sign, tanh : callable
        Elementwise ``|x|``, ``sgn x`` (0 at 0) and ``tanh x``.
    where : callable
        ``where(condition, if_true, if_false)``, elementwise.
    """

    abs: Callable
    sign: Callable
    where: Callable
    tanh: Callable


def _casadi(name):
    def op(*args):
        import casadi as ca
        return getattr(ca, name)(*args)
    op.__name__ = name
    return op


def _math_sign(x):
    return 1.0 if x > 0 else (-1.0 if x < 0 else 0.0)


def _select(condition, if_true, if_false):
    return if_true if condition else if_false


#: numpy arrays (and 0-d arrays)
NUMPY = ArrayOps(abs=np.abs, sign=np.sign, where=np.where, tanh=np.tanh)
#: one number (float or numpy scalar) with numpy's tanh: the same numbers as NUMPY, without the array overhead
#: (the right-hand sides of the time simulation, called once per integrator step)
SCALAR = ArrayOps(abs=abs, sign=_math_sign, where=_select, tanh=np.tanh)
#: one float with the C library's tanh (math.tanh)
MATH = ArrayOps(abs=abs, sign=_math_sign, where=_select, tanh=math.tanh)
#: casadi SX/MX expressions (casadi imported when first used)
CASADI = ArrayOps(abs=_casadi("fabs"), sign=_casadi("sign"), where=_casadi("if_else"), tanh=_casadi("tanh"))


def check_alpha_sl(alpha_sl):
    """The sliding slip angle as a float; ``TypeError``/``ValueError`` naming it unless a number in :data:`ALPHA_SL_RANGE`.

    Parameters
    ----------
    alpha_sl : float
        Sliding slip angle [rad].

    Returns
    -------
    float

    Raises
    ------
    TypeError
        Not a real number (e.g. the string ``"0.3"`` or None).
    ValueError
        NaN, infinite or outside :data:`ALPHA_SL_RANGE`.
    """
    lo, hi = ALPHA_SL_RANGE
    return real("alpha_sl", alpha_sl, lo=lo, hi=hi, what="sliding slip angle [rad]")


def check_characteristic(characteristic):
    """Raise unless ``characteristic`` is one of :data:`TYRE_CHARACTERISTICS`.

    Parameters
    ----------
    characteristic : str

    Raises
    ------
    TypeError
        Not a string.
    ValueError
        Not one of :data:`TYRE_CHARACTERISTICS`.
    """
    choice("characteristic", characteristic, TYRE_CHARACTERISTICS)


# ----------------------------------------------------------------------------- the laws (any namespace)
def side_force(alpha, alpha_sl, characteristic, ops):
    """Degressive side force ``F_y / C_Falpha`` [rad] (brush or smooth law above), no validation.

    Parameters
    ----------
    alpha : array or expression
        Transient slip angle alpha' [rad].
    alpha_sl : float or expression
        Sliding slip angle [rad], > 0.
    characteristic : {"brush", "smooth"}
    ops : ArrayOps
        Namespace of ``alpha`` (:data:`NUMPY`, :data:`SCALAR`, :data:`MATH`, :data:`CASADI`).
    """
    u = alpha / alpha_sl
    if characteristic == "smooth":
        return alpha_sl * ops.tanh(u)
    au = ops.abs(u)
    return ops.where(au <= 1, alpha * (1 - au + u * u / 3), ops.sign(alpha) * alpha_sl / 3)


def self_aligning_torque(alpha, alpha_sl, t, characteristic, ops):
    """Degressive aligning torque ``M_z / (C_Falpha a_o)``, small-slip ``-t alpha'``, no validation.

    Parameters
    ----------
    alpha : array or expression
        Transient slip angle alpha' [rad].
    alpha_sl : float or expression
        Sliding slip angle [rad], > 0.
    t : float or expression
        Pneumatic trail t/a_o at small slip (6.10).
    characteristic : {"brush", "smooth"}
    ops : ArrayOps
        Namespace of ``alpha``.
    """
    u = alpha / alpha_sl
    if characteristic == "smooth":
        return -t * alpha / (1 + u * u) ** 2
    au = ops.abs(u)
    return ops.where(au <= 1, -t * alpha * (1 - au) ** 3, 0.0)


def steer_moment(alpha, alpha_sl, e, t, characteristic, ops):
    """Total aligning moment of the tyre about the steer axis, ``f*(alpha') = e F - M`` (6.84).

    With ``alpha_sl`` None the tyre is linear: ``(e + t) alpha'`` as in (6.11).

    Parameters
    ----------
    alpha : array or expression
        Transient slip angle alpha' [rad].
    alpha_sl : float, expression or None
        Sliding slip angle [rad]; None: linear tyre.
    e, t : float or expression
        Caster and pneumatic trail [a_o].
    characteristic : {"brush", "smooth"}
    ops : ArrayOps
        Namespace of ``alpha``.
    """
    if alpha_sl is None:
        return (e + t) * alpha
    return e * side_force(alpha, alpha_sl, characteristic, ops) - self_aligning_torque(alpha, alpha_sl, t,
                                                                                        characteristic, ops)


def friction_moment(rate, K, epsilon, ops):
    """Dry friction in the steering regularised for smooth solvers, ``K tanh(rate/epsilon)`` ((6.85) as epsilon -> 0).

    Parameters
    ----------
    rate : array or expression
        Steer rate (dpsi/ds, or the time rate with ``epsilon`` scaled accordingly).
    K : float or expression
        Dry-friction moment (non-dimensional like c_psi), >= 0.
    epsilon : float or expression
        Regularisation (rate at which the moment reaches 76 % of K), > 0.
    ops : ArrayOps
        Namespace of ``rate``.
    """
    return K * ops.tanh(rate / epsilon)


# ----------------------------------------------------------------------------- validated numpy front ends
def _slip(alpha, alpha_sl, characteristic):
    check_alpha_sl(alpha_sl)
    check_characteristic(characteristic)
    if isinstance(alpha, str) or alpha is None:
        raise TypeError(f"alpha (transient slip angle [rad]) must be a number or an array of numbers, got {alpha!r}")
    try:
        return np.asarray(alpha, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"alpha (transient slip angle [rad]) must be a number or an array of numbers, "
                        f"got {type(alpha).__name__}") from None


def tyre_force(alpha, alpha_sl, characteristic="brush"):
    """Degressive side force ``F_y / C_Falpha`` [rad] at transient slip angle alpha' [rad].

    Parameters
    ----------
    alpha : float or array
        Transient slip angle alpha' [rad].
    alpha_sl : float
        Sliding slip angle [rad] (brush: full sliding from here on), > 0.
    characteristic : {"brush", "smooth"}
    """
    return side_force(_slip(alpha, alpha_sl, characteristic), alpha_sl, characteristic, NUMPY)


def aligning_torque(alpha, alpha_sl, t=0.5, characteristic="brush"):
    """Degressive aligning torque ``M_z / (C_Falpha a_o)`` (negative for positive slip), small-slip ``-t alpha'``.

    Parameters
    ----------
    alpha : float or array
        Transient slip angle alpha' [rad].
    alpha_sl : float
        Sliding slip angle [rad], > 0.
    t : float
        Pneumatic trail t/a_o at small slip (6.10).
    characteristic : {"brush", "smooth"}
    """
    return self_aligning_torque(_slip(alpha, alpha_sl, characteristic), alpha_sl, t, characteristic, NUMPY)
