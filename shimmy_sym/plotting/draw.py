"""Drawing of stability maps into matplotlib Axes: shaded unstable areas, boundary lines, frequency and
level labels.

Only Axes methods are used here; :mod:`matplotlib.pyplot` is imported by :func:`new_axes` alone, when no
Axes is given.  The computation is in :mod:`shimmy_sym.plotting.maps`.
"""
from __future__ import annotations

import numpy as np

__all__ = ["shade", "draw_curves", "draw_level_label", "draw_map", "new_axes", "OSCILLATORY_COLOR",
           "DIVERGENT_COLOR"]

OSCILLATORY_COLOR = "#7f7f7f"   # grey: oscillatory instability (shimmy)
DIVERGENT_COLOR = "#d62728"     # red: divergent instability (a real root in the right half plane)


def new_axes():
    """A new figure with one Axes of the charts' default size.

    Returns
    -------
    matplotlib.axes.Axes
    """
    import matplotlib.pyplot as plt

    _, ax = plt.subplots(figsize=(6, 4.5))
    return ax


def shade(ax, X, Y, pairs, real, alpha):
    """Shade unstable areas: grey where only oscillatory modes are unstable (darker with two or more
    pairs), red where a real root is in the right half plane.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    X, Y : ndarray
        Grid of the chart coordinates.
    pairs, real : ndarray of int
        Unstable oscillatory pairs and real roots at the grid nodes
        (:func:`~shimmy_sym.stability.tracing.unstable_modes`).
    alpha : float
        Transparency of each shaded layer.
    """
    osc_only = np.where((pairs > 0) & (real == 0), pairs, 0)
    if osc_only.max() > 0:
        ax.contourf(X, Y, osc_only, levels=np.arange(0.5, osc_only.max() + 1), colors=[OSCILLATORY_COLOR],
                    alpha=alpha, antialiased=True)
        if osc_only.max() > 1:  # two or more unstable oscillatory modes: darker again
            ax.contourf(X, Y, osc_only, levels=[1.5, osc_only.max() + 0.5], colors=[OSCILLATORY_COLOR], alpha=alpha)
    if real.max() > 0:
        ax.contourf(X, Y, real, levels=[0.5, real.max() + 0.5], colors=[DIVERGENT_COLOR], alpha=alpha)


def _label_positions(b, x, y, n_labels):
    """Indices spread by arc length along a traced curve (in units of the chart box) for frequency labels."""
    bx = (b.x - x[1]) / np.ptp(x[1:])
    by = (b.y - y[1]) / np.ptp(y[1:])
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(bx), np.diff(by)))])
    if s[-1] < 0.05:
        return []
    targets = s[-1] * (np.arange(n_labels) + 0.5) / n_labels
    return sorted({int(np.argmin(np.abs(s - t))) for t in targets})


def draw_curves(ax, curves, values, *, x, y, color="k", linestyle="-", label=None, frequency_labels=True,
                n_labels=3, fmt="{:.2g}"):
    """Draw traced boundaries; write the frequency at a few points along each oscillatory one.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    curves : list of Boundary or DimensionalBoundary
        D-subdivision curves (with ``stability`` flags) are drawn thick where they bound a stable region
        and thin dotted elsewhere.
    values : callable
        ``values(curve)``: the frequencies written along an oscillatory curve.
    x, y : tuple (name, lo, hi)
        The chart box (label positions are spread by arc length in box units).
    color, linestyle : str
        Line colour and style of the oscillatory boundaries (divergent ones are dashed when solid).
    label : str, optional
        Legend label, given to the first curve.
    frequency_labels : bool
        Write the frequencies.
    n_labels : int
        Frequency labels per curve.
    fmt : str
        Format of a frequency label.
    """
    for i, b in enumerate(curves):
        style = "--" if b.kind == "divergent" and linestyle == "-" else linestyle
        lab = label if (label and i == 0) else None
        if getattr(b, "stability", None) is None:
            ax.plot(b.x, b.y, color=color, linestyle=style, linewidth=1.2, label=lab)
        else:  # D-subdivision: thick where the curve bounds a stable region, thin dotted elsewhere
            ax.plot(b.x, b.y, color=color, linestyle=":", linewidth=0.5)
            ax.plot(b.x, np.where(b.stability, b.y, np.nan), color=color, linestyle=style, linewidth=1.6, label=lab)
        if b.kind == "oscillatory" and frequency_labels:
            freq = values(b)
            for j in _label_positions(b, x, y, n_labels):
                ax.annotate(fmt.format(freq[j]), (b.x[j], b.y[j]), fontsize=7, color=color,
                            xytext=(2, 2), textcoords="offset points")


def draw_level_label(ax, curves, text, color, frequency_labels):
    """Write a level's value beside the longest of its (oscillatory) boundaries.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    curves : list of Boundary or DimensionalBoundary
        The level's boundaries (nothing is written without one).
    text : str
        The label.
    color : str
        Text colour.
    frequency_labels : bool
        Whether frequency labels are written too (the level label then moves off their positions).
    """
    if not curves:
        return
    osc = [c for c in curves if c.kind == "oscillatory"] or curves
    b = max(osc, key=len)
    j = len(b) // 2 if not frequency_labels else max(0, len(b) // 2 - len(b) // 6)
    ax.annotate(text, (b.x[j], b.y[j]), fontsize=8, color=color, xytext=(-4, -10), textcoords="offset points",
                bbox=dict(boxstyle="round,pad=0.1", fc="white", ec="none", alpha=0.7))


def draw_map(result, ax=None, *, shade_areas=None, color="k", linestyle="-", label=None, frequency_labels=True,
             frequency=None, n_labels=3, level_labels=True):
    """Draw a :class:`~shimmy_sym.plotting.maps.StabilityMap` level by level; return the Axes.

    Parameters
    ----------
    result : StabilityMap
    ax, shade_areas, color, linestyle, label, frequency_labels, frequency, n_labels, level_labels
        As for :meth:`StabilityMap.plot <shimmy_sym.plotting.maps.StabilityMap.plot>` (``shade_areas`` is
        its ``shade``).

    Returns
    -------
    matplotlib.axes.Axes
        With ``boundaries`` updated by the map's (dict level -> list of curves).
    """
    frequency = result.check_frequency(frequency)
    if shade_areas and result.unstable is None:
        raise ValueError("this map was computed without the shading grid (shade=False)")
    shade_areas = result.unstable is not None if shade_areas is None else shade_areas
    if ax is None:
        ax = new_axes()
    alpha = 0.35 if len(result.levels) == 1 else max(0.08, 0.5 / len(result.levels))
    found = getattr(ax, "boundaries", {})
    fmt = result.frequency_formats[frequency]
    for n, (level, curves) in enumerate(zip(result.levels, result.curves)):
        if shade_areas:
            shade(ax, result.X, result.Y, *result.unstable[n], alpha)
        found[level] = curves
        draw_curves(ax, curves, lambda b: result.frequencies(b, frequency), x=result.x, y=result.y, color=color,
                    linestyle=linestyle, label=label if n == 0 else None, frequency_labels=frequency_labels,
                    n_labels=n_labels, fmt=fmt)
        if result.swept and level_labels:
            draw_level_label(ax, curves, result.level_labels[n], color, frequency_labels)
    ax.boundaries = found
    ax.set_xlim(result.x[1], result.x[2])
    ax.set_ylim(result.y[1], result.y[2])
    ax.set_xlabel(result.x_label)
    ax.set_ylabel(result.y_label)
    return ax
