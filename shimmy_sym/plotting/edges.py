"""Area edges at the model's own crossing points, not at the chart grid (issue 24, item 6).

A shaded area is a filled contour of a 0/1 field on the chart grid; matplotlib puts each edge vertex half
way along the grid edge whose two nodes differ, so an area's edge is a chamfered staircase of the grid.  Its
true place on that grid edge is where the model's own verdict changes (a stability boundary crosses the
edge).  :func:`refine_edges` moves every such vertex there by bisection along its grid edge, with the
verdict evaluated at the bisection points, so the edge follows the traced boundary to a fraction of a
grid cell (``2**-iterations`` of the edge) while the area's topology stays that of the grid (a vertex moves
only along its own grid edge).

Bounded: one vectorised verdict call per bisection step, ``iterations <= MAX_ITERATIONS``.
"""
from __future__ import annotations

import numpy as np

__all__ = ["refine_edges", "DEFAULT_ITERATIONS", "MAX_ITERATIONS"]

DEFAULT_ITERATIONS = 7
"""Bisection steps per crossing: the vertex is placed to 1/256 of its grid edge."""
MAX_ITERATIONS = 30


def _axes_of(X, Y):
    """The rectilinear grid's node coordinates ``xs`` (columns) and ``ys`` (rows)."""
    X, Y = np.asarray(X, dtype=float), np.asarray(Y, dtype=float)
    xs, ys = X[0, :], Y[:, 0]
    if not (np.allclose(X, xs[None, :], rtol=0, atol=0) and np.allclose(Y, ys[:, None], rtol=0, atol=0)):
        raise ValueError("refine_edges needs a rectilinear grid (X, Y from numpy.meshgrid)")
    if np.any(np.diff(xs) <= 0) or np.any(np.diff(ys) <= 0):
        raise ValueError("refine_edges needs grid coordinates increasing along both axes")
    return xs, ys


def _edge_of(v, nodes):
    """For coordinates ``v``: the index of the node they sit on (-1 if none) and of the interval they lie in."""
    tol = 1e-9 * (nodes[-1] - nodes[0])
    i = np.clip(np.searchsorted(nodes, v), 0, len(nodes) - 1)
    below = np.clip(i - 1, 0, len(nodes) - 1)
    on = np.where(np.abs(nodes[i] - v) <= tol, i, np.where(np.abs(nodes[below] - v) <= tol, below, -1))
    interval = np.clip(np.searchsorted(nodes, v) - 1, 0, len(nodes) - 2)
    return on, interval


def _verdict(inside, x, y):
    """``inside(x, y)`` as a bool array; points where the verdict is undefined (the model refuses them) are
    None-valued: returned as a mask of defined points."""
    try:
        got = np.asarray(inside(x, y), dtype=bool)
        return got, np.ones(got.shape, dtype=bool)
    except ValueError:       # e.g. a root on the contour at one point: point by point, the others still move
        got, ok = np.zeros(x.shape, dtype=bool), np.ones(x.shape, dtype=bool)
        for n in range(x.size):
            try:
                got[n] = bool(np.asarray(inside(x[n:n + 1], y[n:n + 1]))[0])
            except ValueError:
                ok[n] = False
        return got, ok


def refine_edges(contours, X, Y, mask, inside, iterations=DEFAULT_ITERATIONS):
    """Move the edge vertices of a contour set of the 0/1 field ``mask`` to the model's crossing points.

    Parameters
    ----------
    contours : matplotlib.contour.ContourSet
        ``ax.contourf(X, Y, mask, levels=[0.5, 1.5])`` or ``ax.contour(X, Y, mask, levels=[0.5])``; its
        paths are changed in place.
    X, Y : ndarray
        The chart grid (``numpy.meshgrid``).
    mask : ndarray of bool
        The area on the grid (a masked array: masked nodes are not moved from).
    inside : callable
        ``inside(x, y) -> bool array``: the verdict at points (1-d arrays of chart coordinates), True inside
        the area; the same verdict that made ``mask``.  A point where it raises ValueError is left unrefined.
    iterations : int
        Bisection steps per crossing (``1 <= iterations <= MAX_ITERATIONS``).

    Returns
    -------
    int
        Number of vertices moved.
    """
    if isinstance(iterations, bool) or not isinstance(iterations, (int, np.integer)) or not (
            1 <= iterations <= MAX_ITERATIONS):
        raise ValueError(f"iterations must be an integer in 1 ... {MAX_ITERATIONS}, got {iterations!r}")
    xs, ys = _axes_of(X, Y)
    valid = ~np.ma.getmaskarray(mask)
    mask = np.ma.getdata(mask).astype(bool)
    if mask.shape != (len(ys), len(xs)):
        raise ValueError(f"mask has shape {mask.shape}, the grid {(len(ys), len(xs))}")
    paths = contours.get_paths()
    verts = [np.array(p.vertices, dtype=float) for p in paths]
    if not verts or sum(len(v) for v in verts) == 0:
        return 0
    allv = np.concatenate(verts)
    on_x, ix = _edge_of(allv[:, 0], xs)
    on_y, iy = _edge_of(allv[:, 1], ys)
    vertical = (on_x >= 0) & (on_y < 0)          # on a grid column, between two rows
    horizontal = (on_y >= 0) & (on_x < 0)
    # the two nodes of each vertex's grid edge, (row, col)
    r0 = np.where(vertical, iy, on_y)
    c0 = np.where(vertical, on_x, ix)
    r1 = np.where(vertical, iy + 1, on_y)
    c1 = np.where(vertical, on_x, ix + 1)
    edge = vertical | horizontal
    r0, c0, r1, c1 = (np.where(edge, a, 0) for a in (r0, c0, r1, c1))
    edge &= valid[r0, c0] & valid[r1, c1] & (mask[r0, c0] != mask[r1, c1])
    if not edge.any():
        return 0
    keys = np.stack([r0, c0, r1, c1], axis=1)[edge]
    uniq, back = np.unique(keys, axis=0, return_inverse=True)
    ra, ca, rb, cb = uniq.T
    a_in = mask[ra, ca]                            # bracket [in, out] along each edge
    p_in = np.where(a_in[:, None], np.stack([xs[ca], ys[ra]], 1), np.stack([xs[cb], ys[rb]], 1))
    p_out = np.where(a_in[:, None], np.stack([xs[cb], ys[rb]], 1), np.stack([xs[ca], ys[ra]], 1))
    live = np.ones(len(uniq), dtype=bool)
    for _ in range(int(iterations)):
        mid = 0.5 * (p_in + p_out)
        got, ok = _verdict(inside, mid[:, 0], mid[:, 1])
        live &= ok
        step_in = live & got
        step_out = live & ~got
        p_in[step_in], p_out[step_out] = mid[step_in], mid[step_out]
    crossing = 0.5 * (p_in + p_out)
    new = allv.copy()
    new[np.nonzero(edge)[0]] = crossing[np.ravel(back)]
    start = 0
    for p, v in zip(paths, verts):
        p.vertices = new[start:start + len(v)]
        start += len(v)
    contours.stale = True
    return int(np.sum(live[np.ravel(back)]))
