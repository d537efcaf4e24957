"""Describing functions of the non-linear elements (Krylov-Bogoljubov / Magnus), (6.84)-(6.87).

The first harmonic of an element's output on a harmonic input, divided by the input amplitude: the
equivalent total aligning stiffness ``C*`` of the degressive tyre (6.84), and the equivalent damping and
stiffness ``(k*, c*)`` of dry friction with play (6.85)-(6.87).  ``derivations/check_nonlinear.py``
derives them symbolically and checks these numbers.
"""
from __future__ import annotations

import math

import numpy as np

from shimmy_sym.nonlinear._checks import real
from shimmy_sym.nonlinear.elements import NUMPY, check_alpha_sl, check_characteristic, steer_moment

__all__ = ["first_harmonic", "describing_tyre", "describing_friction"]

# Gauss-Legendre nodes for the first-harmonic integrals (exact for the piecewise polynomials of the brush model)
_GL_X, _GL_W = np.polynomial.legendre.leggauss(48)


def first_harmonic(fun, amp, brk):
    """``(1/(pi amp)) int_0^2pi fun(amp sin tau) sin tau dtau`` of an odd ``fun``, as ``(4/(pi amp)) int_0^{pi/2}``.

    Vectorised over amplitudes; Gauss-Legendre (48 nodes) on each smooth piece ``[0, brk]`` and
    ``[brk, pi/2]``.

    Parameters
    ----------
    fun : callable
        Odd element law, vectorised (numpy arrays).
    amp : ndarray
        Input amplitudes (1-D), > 0.
    brk : ndarray
        Per amplitude the phase in ``(0, pi/2]`` where the integrand has a kink (``pi/2``: none).

    Returns
    -------
    ndarray
        The describing function at each amplitude.
    """
    total = np.zeros(amp.shape)
    for lo, hi in ((np.zeros_like(brk), brk), (brk, np.full_like(brk, math.pi / 2))):
        half = 0.5 * (hi - lo)
        tau = half[:, None] * _GL_X[None, :] + (0.5 * (hi + lo))[:, None]
        s = np.sin(tau)
        total += half * np.sum(_GL_W[None, :] * fun(amp[:, None] * s) * s, axis=1)
    return 4.0 * total / (math.pi * amp)


def _amplitudes(name, value):
    """``value`` as a float array; a ``TypeError`` naming the argument for strings, None and other non-numbers."""
    if isinstance(value, str) or value is None:
        raise TypeError(f"{name} must be a number or an array of numbers, got {value!r}")
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be a number or an array of numbers, got {type(value).__name__}") from None
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return arr


def describing_tyre(alpha_amplitude, alpha_sl, e=0.0, t=0.5, characteristic="brush"):
    """Equivalent total aligning stiffness ``C*(alpha'_o)`` of (6.84) for ``f*(alpha') = e F_y - M_z``.

    First harmonic of ``f*`` on ``alpha' = alpha'_o sin tau`` (Gauss-Legendre, split where the brush model
    reaches full sliding, so exact to rounding).  Small amplitudes give ``e + t`` (``C_Falpha e + C_Malpha``).

    Parameters
    ----------
    alpha_amplitude : float or array
        alpha'_o [rad], > 0.
    alpha_sl : float
        Sliding slip angle [rad].
    e, t : float
        Caster and pneumatic trail [a_o].
    characteristic : {"brush", "smooth"}
    """
    check_alpha_sl(alpha_sl)
    check_characteristic(characteristic)
    e = real("e", e, what="caster [a_o]")
    t = real("t", t, what="pneumatic trail [a_o]")
    amps = np.atleast_1d(_amplitudes("alpha_amplitude", alpha_amplitude))
    if np.any(~np.isfinite(amps)) or np.any(amps <= 0):
        raise ValueError(f"alpha_amplitude must be finite and > 0, got {alpha_amplitude!r}")

    def f(al):
        return steer_moment(al, alpha_sl, e, t, characteristic, NUMPY)

    flat = amps.ravel()
    brk = np.full(flat.shape, math.pi / 2)
    if characteristic == "brush":
        sliding = flat > alpha_sl
        brk[sliding] = np.arcsin(alpha_sl / flat[sliding])
    out = first_harmonic(f, flat, brk)
    return out.reshape(np.shape(alpha_amplitude)) if np.ndim(alpha_amplitude) else float(out[0])


def describing_friction(psi_amplitude, omega_s, V, K, delta=0.0):
    """Equivalent damping and stiffness of dry friction with play: ``(k*, c*)`` of (6.85)-(6.87).

    ``k* = 4K/(pi omega psi_o) (1 - delta/psi_o)`` (time frequency ``omega = V omega_s``; (6.85) for
    delta = 0), ``c* = 4K/(pi psi_o) sqrt(delta/psi_o (1 - delta/psi_o))``; both 0 for ``psi_o <= delta``
    (the motion stays inside the play).  ``derivations/check_nonlinear.py`` derives them from the
    first-harmonic integrals of the friction element's moment.

    Parameters
    ----------
    psi_amplitude : float
        psi_o [rad], > 0.
    omega_s : float
        Path frequency omega_s [1/a_o], > 0.
    V : float
        Speed V_ (6.10), > 0.
    K : float
        Dry-friction moment (non-dimensional like c_psi), >= 0.
    delta : float
        Half the angle of play [rad], >= 0.
    """
    psi0, w = _amplitudes("psi_amplitude", psi_amplitude), _amplitudes("omega_s", omega_s)
    V = real("V", V, lo=0.0, lo_open=True)
    K = real("K", K, lo=0.0, what="dry-friction moment")
    delta = real("delta", delta, lo=0.0, what="half the angle of play [rad]")
    if np.any(psi0 <= 0) or np.any(w <= 0):
        raise ValueError("psi_amplitude, omega_s and V must be > 0")
    r = np.minimum(delta / psi0, 1.0)
    inside = psi0 <= delta
    k_star = np.where(inside, 0.0, 4 * K / (math.pi * V * w * psi0) * (1 - r))
    c_star = np.where(inside, 0.0, 4 * K / (math.pi * psi0) * np.sqrt(r * (1 - r)))
    if np.ndim(k_star) == 0:
        return float(k_star), float(c_star)
    return k_star, c_star
