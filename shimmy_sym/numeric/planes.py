"""Boundary planes: the equations of the stability boundaries in a box of two parameters, for the tracer.

A *plane* (:class:`~shimmy_sym.numeric.hurwitz_plane.HurwitzPlane` of a polynomial model,
:class:`~shimmy_sym.numeric.delay_plane.DelayPlane` of a delay model; built by
``model.boundary_plane(x, y, fixed)``) maps the chart box to the unit square and offers, per boundary
kind (``"divergent"``, ``"oscillatory"``), everything the continuation engine of
:mod:`shimmy_sym.stability` needs and nothing it has to know about the model:

* ``system(kind)`` - an :class:`EquationSystem`: k equations ``G(z) = 0`` in k + 1 box coordinates
  with their Jacobian and residual tolerance at one point, the box bounds, the default step and the
  distance within which a seed belongs to a traced curve;
* ``seeds(kind)`` and ``more_seeds(kind, polylines)`` - starting points (a first pass, then any that a
  first pass may have missed, e.g. small closed curves);
* ``valid(kind, z)`` - where a solution of the equations is a true boundary point;
* ``curve(kind, z)`` - the chart data of traced points (coordinates, crossing frequencies, residual);
* ``refine(along_x, value, guesses, omegas, kind, reach)`` - crossings with a chart line, to rounding.

This module holds what both planes share.  No sympy and nothing from the stability layer is imported.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

__all__ = ["EquationSystem", "grid_size", "segment_distance", "newton_batch"]


@dataclass(frozen=True)
class EquationSystem:
    """k equations ``G(z) = 0`` in k + 1 box-normalised coordinates ``z``, as the continuation engine sees them.

    Attributes
    ----------
    point : callable
        ``point(z) -> (G, J, tol)`` at one point ``z`` (tuple of k + 1 floats): residuals ``G`` (tuple of
        k floats), Jacobian ``J`` (tuple of k rows of k + 1 floats) and the tolerance on ``max |G_i|``.
    step_tol : float
        Newton has converged when ``max |G_i| <= tol`` and its last step (1-norm, box units) was below
        ``step_tol`` (``inf``: after at least one step, the residual alone decides).
    lower, upper : tuple of float
        The box: ``lower[i] <= z[i] <= upper[i]``.
    h_max : float
        Default largest continuation step (box units).
    cover : float
        Seeds closer than this (box units) to a traced curve belong to it.
    """

    point: Callable
    step_tol: float
    lower: tuple
    upper: tuple
    h_max: float
    cover: float


#: largest seed grid per axis (the default is 41; memory and time of seeding grow with the node count)
MAX_SEED_NODES = 1001


def grid_size(seed_grid):
    """Nodes per axis ``(nx, ny)`` of a seed grid given as an int or a pair of ints (at least 3 each).

    Parameters
    ----------
    seed_grid : int or (int, int)
        Nodes of the coarse seed grid per axis.

    Raises
    ------
    ValueError
        Not an int or a pair of ints, or fewer than 3 nodes on an axis.
    """
    try:
        nx, ny = (int(seed_grid), int(seed_grid)) if np.isscalar(seed_grid) else map(int, seed_grid)
    except (TypeError, ValueError):
        raise ValueError(f"seed_grid must be an int or a pair of ints, got {seed_grid!r}") from None
    if nx < 3 or ny < 3:
        raise ValueError(f"seed_grid must have at least 3 nodes per axis, got {seed_grid!r}")
    if nx > MAX_SEED_NODES or ny > MAX_SEED_NODES:
        raise ValueError(f"seed_grid {seed_grid!r} is too fine: allowed range 3 <= nodes <= {MAX_SEED_NODES} per "
                         "axis (the refinement pass already finds closed curves smaller than a cell)")
    return nx, ny


def segment_distance(points, polylines):
    """Distance of each point to the nearest segment of any polyline (one vectorised pass, any dimension).

    Parameters
    ----------
    points : ndarray, shape (m, d)
        The points.
    polylines : list of ndarray, shape (n_i, d)
        The polylines (a single point counts as a segment of length zero).

    Returns
    -------
    ndarray, shape (m,)
    """
    segs = [(P[:-1], P[1:]) if len(P) > 1 else (P, P) for P in polylines]
    A = np.concatenate([a for a, _ in segs])
    D = np.concatenate([b for _, b in segs]) - A
    L2 = np.maximum(np.sum(D * D, axis=1), 1e-300)
    # per coordinate on (m, segments) arrays: no (m, segments, d) temporaries
    dot = sum((points[:, k:k + 1] - A[:, k]) * D[:, k] for k in range(points.shape[1]))
    s = np.clip(dot / L2, 0.0, 1.0)
    d2 = sum((points[:, k:k + 1] - (A[:, k] + s * D[:, k])) ** 2 for k in range(points.shape[1]))
    return np.sqrt(np.min(d2, axis=1))


def newton_batch(fun, z, free, tol, iters=30):
    """Vectorised, damped Newton on ``fun(z) = 0`` in the coordinates ``free`` (the others held).

    Parameters
    ----------
    fun : callable
        ``fun(z) -> (G, J)`` for points ``z`` (N, d): residuals (N, k) and Jacobians (N, k, d).
    z : array_like, shape (N, d)
        Starting points.
    free : list of int
        The coordinates Newton moves (``len(free) == k``: square solve, else least squares).
    tol : float
        A point has converged when every ``|G_i| < 1e3 tol`` after the last step.
    iters : int
        Newton steps (each at most 0.2 box units in every coordinate).

    Returns
    -------
    z : ndarray, shape (N, d)
    converged : ndarray of bool, shape (N,)
    """
    z = np.array(z, dtype=float)
    for _ in range(iters):
        G, J = fun(z)
        Jf = J[:, :, free]
        with np.errstate(all="ignore"):
            if Jf.shape[1] == Jf.shape[2]:
                step = np.linalg.solve(Jf, -G[..., None])[..., 0]
            else:
                step = (np.linalg.pinv(Jf) @ -G[..., None])[..., 0]
        step = np.where(np.isfinite(step), step, 0.0)
        norm = np.max(np.abs(step), axis=1, keepdims=True)
        step = step * np.minimum(1.0, 0.2 / np.maximum(norm, 1e-300))   # damped: at most 0.2 box units
        z[:, free] += step
    G, _ = fun(z)
    ok = np.all(np.abs(G) < 1e3 * tol, axis=1) & np.all(np.isfinite(z), axis=1)
    return z, ok
