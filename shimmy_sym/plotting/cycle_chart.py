"""The bistable region on a stability chart: "shimmy after a large disturbance" (issue 16 item 4).

Locally stable straight running, but a stable large limit cycle exists (with the unstable separatrix cycle
between them).  Locally stable: the linear model is stable, or there is dry friction (K > 0), which holds the
centre position for small disturbances everywhere (Fig. 6.26 middle: a finite disturbance is needed).  Its boundaries are the linear stability boundaries already on the chart and the folds of
cycles (:func:`shimmy_sym.nonlinear.cycles.cycle_folds`).  The chart box is rasterised, the curves drawn into
the raster, and each connected region between them (``scipy.ndimage.label``) classified once, at one of its
cells: linearly stable (the model's ``is_stable``) and a stable cycle by harmonic balance refined by shooting
(:func:`shimmy_sym.nonlinear.limit_cycles`, :func:`shimmy_sym.nonlinear.periodic_orbit`).  Bounded: a
``resolution`` x ``resolution`` raster (at most :data:`MAX_RESOLUTION`) and one classification per region.
"""
from __future__ import annotations

import numpy as np

from shimmy_sym.nonlinear import cycle_folds, limit_cycles

__all__ = ["overlay_bistable", "BISTABLE_COLOR", "MAX_RESOLUTION", "NONLINEAR_KEYWORDS"]

from shimmy_sym.plotting.style import BISTABLE_COLOR, FOLD_COLOR  # noqa: E402 (the colour language)
#: largest raster of the region classification
MAX_RESOLUTION = 400
#: keywords of the non-linear elements a chart with ``cycles=True`` takes (the linear chart does not)
NONLINEAR_KEYWORDS = ("alpha_sl", "K", "characteristic", "epsilon")


def _raster_curve(mask, xs, ys, cx, cy):
    """Mark the raster cells a polyline passes through (sampled at a fraction of a cell)."""
    nx, ny = len(xs), len(ys)
    dx, dy = xs[1] - xs[0], ys[1] - ys[0]
    for (x0, y0), (x1, y1) in zip(zip(cx[:-1], cy[:-1]), zip(cx[1:], cy[1:])):
        n = int(max(abs(x1 - x0) / dx, abs(y1 - y0) / dy) * 3) + 2
        for f in np.linspace(0, 1, n):
            i = int(round((x0 + f * (x1 - x0) - xs[0]) / dx))
            j = int(round((y0 + f * (y1 - y0) - ys[0]) / dy))
            if 0 <= i < nx and 0 <= j < ny:
                mask[j, i] = True


def overlay_bistable(ax, model, x, y, nonlinear, fixed, resolution=120, max_points=60):
    """Shade the bistable region and draw the fold-of-cycles curves on a chart of ``model`` in (x, y).

    Parameters
    ----------
    ax : matplotlib Axes
        A chart drawn by :func:`~shimmy_sym.plotting.charts.stability_chart` (its ``boundaries`` are used).
    model : Model
        ``ss.model("trailing_wheel")``.
    x, y : (str, float, float)
        The chart's axes.
    nonlinear : dict
        The non-linear elements: ``alpha_sl``, ``K``, ``characteristic``, ``epsilon``.
    fixed : dict
        The chart's other (linear) parameters, one value each.
    resolution : int
        Raster cells per axis of the region classification, 20 ... :data:`MAX_RESOLUTION`.
    max_points : int
        Most points per direction of a fold curve.

    Returns
    -------
    CycleFolds or None
        The fold curves (with :meth:`~shimmy_sym.nonlinear.cycles.CycleFolds.separatrix` for the unstable
        cycle's amplitude at any point); None when the seed branch has no fold (no region drawn).  Also set as
        ``ax.cycle_folds``.
    """
    from scipy import ndimage
    if not isinstance(resolution, int) or not 20 <= resolution <= MAX_RESOLUTION:
        raise ValueError(f"resolution must be an integer in [20, {MAX_RESOLUTION}], got {resolution!r}")
    eps = nonlinear.get("epsilon", 1e-4)
    elements = {k: v for k, v in nonlinear.items() if k != "epsilon"}
    try:
        folds = cycle_folds(model, x=x, y=y, epsilon=eps, max_points=max_points, **elements, **fixed)
    except ValueError as exc:
        if "no fold of cycles" not in str(exc):
            raise
        ax.cycle_folds = None
        return None
    (xn, xlo, xhi), (yn, ylo, yhi) = x, y
    xs, ys = np.linspace(xlo, xhi, resolution), np.linspace(ylo, yhi, resolution)
    walls = np.zeros((resolution, resolution), bool)
    for curves in getattr(ax, "boundaries", {}).values():
        for b in curves:
            bx, by = (b.x, b.y) if b.x_name == xn else (b.y, b.x)
            _raster_curve(walls, xs, ys, bx, by)
    for c in folds.curves:
        _raster_curve(walls, xs, ys, c.x, c.y)
    labels, n = ndimage.label(~walls)
    region = np.zeros_like(walls)
    for lab in range(1, n + 1):
        cells = np.argwhere(labels == lab)
        if len(cells) < 4:
            continue
        j, i = cells[len(cells) // 2]              # a cell of the region (row y, column x)
        p = {**fixed, xn: float(xs[i]), yn: float(ys[j])}
        if not (elements.get("K", 0) > 0 or bool(model.is_stable(**p))):
            continue
        if any(c.stable for c in limit_cycles(model, **elements, **p)):
            region |= labels == lab
    region |= ndimage.binary_dilation(region) & walls      # close the gaps the walls leave
    if region.any():
        ax.contourf(xs, ys, region.astype(float), levels=[0.5, 1.5], colors=[BISTABLE_COLOR], alpha=0.35, zorder=0)
        ax.fill_between([], [], color=BISTABLE_COLOR, alpha=0.35,
                        label="shimmy after a large disturbance (locally stable + stable cycle)")
    folds.plot(ax, color=FOLD_COLOR, label="fold of cycles")
    ax.cycle_folds = folds
    return folds
