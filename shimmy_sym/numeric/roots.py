"""Bracketed scalar root finding, vectorised over many brackets at once (numpy only).

The lowest numeric layer: the harmonic balance of :mod:`shimmy_sym.nonlinear` refines its limit-cycle
amplitudes and frequencies here, and the boundary tracer of :mod:`shimmy_sym.stability` can refine its
grid-edge sign changes the same way.
"""
from __future__ import annotations

import numpy as np

__all__ = ["illinois"]


def illinois(f, lo, hi, flo, fhi, iters=40, rtol=1e-13):
    """Roots of ``f`` in many brackets at once by the Illinois method (modified regula falsi).

    Each step takes the secant point ``x = (lo f(hi) - hi f(lo)) / (f(hi) - f(lo))`` of every bracket
    (the midpoint where that is not finite) and keeps the sub-bracket with the sign change; a function
    value kept twice in a row is halved (the Illinois modification), which makes the convergence
    superlinear also where plain regula falsi would stall on one side.

    Parameters
    ----------
    f : callable
        Vectorised function: an array of abscissae (the shape of ``lo``) to an array of values.
    lo, hi : ndarray
        Bracket ends (same shape; ``lo`` and ``hi`` may be in either order).
    flo, fhi : ndarray
        ``f(lo)`` and ``f(hi)``, of opposite signs in every bracket.
    iters : int
        Maximum number of steps.
    rtol : float
        Stop when every bracket satisfies ``|hi - lo| <= rtol |hi|``.

    Returns
    -------
    ndarray
        Per bracket the end with the smaller ``|f|`` (shape of ``lo``).
    """
    side = np.zeros(lo.shape)
    for _ in range(iters):
        with np.errstate(invalid="ignore", divide="ignore"):     # 0/0 on a collapsed bracket: the midpoint
            x = (lo * fhi - hi * flo) / (fhi - flo)
        x = np.where(np.isfinite(x), x, 0.5 * (lo + hi))
        fx = f(x)
        left = np.sign(fx) == np.sign(flo)
        # an exact zero is the root: the bracket collapses onto it (else every later secant point is that end
        # again, the other end never moves, and the bracket never meets the tolerance)
        exact = fx == 0
        # Illinois: halve the function value kept twice in a row
        flo_new = np.where(left | exact, fx, np.where(side == -1, flo * 0.5, flo))
        fhi_new = np.where(~left, fx, np.where(side == 1, fhi * 0.5, fhi))
        lo, hi = np.where(left | exact, x, lo), np.where(left, hi, x)
        flo, fhi = flo_new, fhi_new
        side = np.where(left, 1, -1)
        if np.all(np.abs(hi - lo) <= rtol * np.abs(hi)):
            break
    return np.where(np.abs(flo) < np.abs(fhi), lo, hi)
