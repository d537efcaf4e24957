"""The equations of motion of the non-linear third-order trailing wheel, written once for numpy and casadi.

(6.11) in the path domain (``' = d/ds``, s in a_o) with ``(e + t) alpha'`` replaced by the tyre's total
aligning moment ``f*(alpha') = e F - M`` (:func:`shimmy_sym.nonlinear.elements.steer_moment`) and a
friction moment ``m_f`` added:

    V^2 psi'' = -(k V + kappa*) psi' - c_psi psi - f*(alpha') + m_forcing - m_f,
    sigma alpha'' + alpha' = psi + (e - a) psi'

(the lag, the second equation, is kinematic and stays linear; single contact point: ``a = 0`` and
relaxation length ``sigma + a``).  Only arithmetic, so the same code builds the casadi expression of the
shooting (:mod:`shimmy_sym.nonlinear.periodic`) and evaluates the numpy right-hand sides of the time
simulation (:mod:`shimmy_sym.nonlinear.simulation`).
"""
from __future__ import annotations

from typing import Any, NamedTuple

from shimmy_sym.nonlinear.parameters import lag

__all__ = ["Wheel"]


class Wheel(NamedTuple):
    """The linear part of the third-order trailing wheel (6.11): numbers or casadi symbols.

    Attributes
    ----------
    V, k, kappa, c_psi, e, t : float or expression
        Speed V_, steer damping, tread-width damping kappa*, steer stiffness, caster, pneumatic trail (6.10).
    a, sigma : float or expression
        Offset of the lag point and relaxation length of the lag (:func:`shimmy_sym.numeric.geometry.lag_geometry`).
    """

    V: Any
    k: Any
    kappa: Any
    c_psi: Any
    e: Any
    t: Any
    a: Any
    sigma: Any

    @classmethod
    def of(cls, model, p):
        """The wheel of a trailing_wheel model with linear parameters ``p`` (the model's tyre sets a, sigma).

        Parameters
        ----------
        model : Model
            ``ss.model("trailing_wheel")`` (straight_tangent or single_point tyre).
        p : dict
            Its linear parameters (``split_parameters(...).linear``).
        """
        a, sigma = lag(model, p)
        return cls(p["V"], p["k"], p["kappa"], p["c_psi"], p["e"], p["t"], a, sigma)

    def moment(self, psi, dpsi, fstar, forcing=None):
        """Moment on the wheel without the friction element: ``-(k V + kappa*) psi' - c_psi psi - f* + forcing``.

        Parameters
        ----------
        psi, dpsi : float or expression
            Yaw angle [rad] and dpsi/ds.
        fstar : float or expression
            Total aligning moment of the tyre f*(alpha').
        forcing : float or expression, optional
            External moment (wheel unbalance), added when given.
        """
        m = -(self.k * self.V + self.kappa) * dpsi - self.c_psi * psi - fstar
        return m if forcing is None else m + forcing

    def acceleration(self, moment, friction):
        """``psi'' = (moment - m_f) / V^2``.

        Parameters
        ----------
        moment : float or expression
            :meth:`moment`.
        friction : float or expression
            Moment of the friction element m_f (0: none).
        """
        return (moment - friction) / self.V ** 2

    def lag_rate(self, psi, dpsi, alpha):
        """``alpha'' = (psi + (e - a) psi' - alpha') / sigma``, the lag of (6.11).

        Parameters
        ----------
        psi, dpsi, alpha : float or expression
            Yaw angle [rad], dpsi/ds, transient slip angle alpha' [rad].
        """
        return (psi + (self.e - self.a) * dpsi - alpha) / self.sigma

    def rates(self, psi, dpsi, alpha, fstar, friction=0, forcing=None):
        """``(psi', psi'', alpha'')`` of the state ``(psi, psi', alpha')``.

        Parameters
        ----------
        psi, dpsi, alpha : float or expression
            The state.
        fstar : float or expression
            f*(alpha') of the tyre.
        friction : float or expression
            Friction moment m_f.
        forcing : float or expression, optional
            External moment.
        """
        return (dpsi, self.acceleration(self.moment(psi, dpsi, fstar, forcing), friction),
                self.lag_rate(psi, dpsi, alpha))
