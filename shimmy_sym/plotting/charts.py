"""Stability charts like the chapter's Figs 6.2-6.17: shaded unstable areas, traced boundaries,
path-frequency labels along the oscillatory boundaries.

A chart is a computed map drawn in one call: :func:`stability_chart` is
``stability_map(...).plot(ax)`` (:mod:`shimmy_sym.plotting.maps` computes, :mod:`shimmy_sym.plotting.draw`
draws).  Matplotlib is imported by the plotting package only; the rest of the package does not need it.
"""
from __future__ import annotations

from shimmy_sym.plotting.draw import DIVERGENT_COLOR, OSCILLATORY_COLOR
from shimmy_sym.plotting.maps import StabilityMap, axis_label, dimensional_map, stability_map

__all__ = ["stability_chart", "dimensional_chart", "stability_map", "dimensional_map", "StabilityMap", "axis_label",
           "OSCILLATORY_COLOR", "DIVERGENT_COLOR"]


def stability_chart(model, x, y, ax=None, *, shade=True, resolution=160, color="k", linestyle="-",
                    label=None, frequency_labels=True, frequency="path", n_labels=3, seed_grid=(41, 41),
                    progress=False, level_labels=True, **fixed):
    """Draw the stability chart of ``model`` in the (x, y) plane; return the matplotlib Axes.

    The one-call form of ``stability_map(model, x, y, ...).plot(ax, ...)``
    (:func:`~shimmy_sym.plotting.maps.stability_map`, :meth:`~shimmy_sym.plotting.maps.StabilityMap.plot`).

    Parameters
    ----------
    model : Model or DelayModel
        A delay model (Von Schlippe, exact string) is traced by D-subdivision and shaded by the
        argument-principle root count; its curves are drawn thick where they bound a stable region
        and thin dotted where they only separate unstable regions.
    x, y : tuple (name, lo, hi)
        Chart parameters and ranges, as for :func:`~shimmy_sym.stability.tracing.trace`.
    ax : matplotlib Axes, optional
        Draw into this Axes (overlay on an existing chart); a new figure otherwise.
    shade : bool
        Shade unstable areas: grey where only oscillatory modes are unstable,
        red where a real root is in the right half plane (divergent); darker
        with more unstable modes.  Levels overlay with transparency, so nested
        areas (e.g. decreasing damping) get darker.
    resolution : int
        Grid nodes per axis of the shading (boundaries are traced, not gridded).
    color : str
        Matplotlib colour of the boundary lines.
    linestyle : str
        Line style of the oscillatory boundaries (divergent ones are dashed when this is solid).
    label : str, optional
        Legend label of the boundary lines (e.g. the tyre model).
    frequency_labels : bool
        Write the frequency of the crossing pair at a few points along each
        oscillatory boundary, as in Figs 6.2-6.3.
    frequency : {"path", "time"}
        Which frequency to write: path frequency ``ω_s`` ((6.22), default)
        or time frequency ``ω`` (Table 6.1).
    n_labels : int
        Frequency labels per curve.
    seed_grid : (int, int)
        Seed grid of the tracer.
    progress : bool
        Show a progress bar (tqdm) over the levels.
    level_labels : bool
        Write the level value next to each level's boundaries.
    **fixed
        Other parameters.  One of them may be a list of levels, e.g.
        ``k=[0, 0.1, 0.2]``: one set of boundaries per level, each labelled.

    Returns
    -------
    matplotlib.axes.Axes
        With attribute ``boundaries``: dict level value (or None) -> list of
        :class:`~shimmy_sym.stability.tracing.Boundary`.
    """
    if frequency not in ("path", "time"):   # before the (long) computation
        raise ValueError(f"frequency must be 'path' or 'time', got {frequency!r}")
    result = stability_map(model, x, y, shade=shade, resolution=resolution, seed_grid=seed_grid, progress=progress,
                           **fixed)
    return result.plot(ax, shade=shade, color=color, linestyle=linestyle, label=label,
                       frequency_labels=frequency_labels, frequency=frequency, n_labels=n_labels,
                       level_labels=level_labels)


def dimensional_chart(params, model, x, y, ax=None, *, tyre=None, shade=True, resolution=160, color="k",
                      linestyle="-", label=None, frequency_labels=True, n_labels=3, seed_grid=(41, 41),
                      progress=False, **fixed):
    """Stability chart of a dimensional configuration with SI axes; labels are frequencies in Hz.

    The one-call form of ``dimensional_map(params, model, x, y, ...).plot(ax, ...)``
    (:func:`~shimmy_sym.plotting.maps.dimensional_map`).

    Parameters
    ----------
    params, model, x, y, tyre, **fixed
        The configuration, ``"trailing_wheel"`` or ``"yaw_lateral"``, the axes in physical quantities (SI, or
        strings with unit such as ``"120 km/h"``), the tyre model and the replaced quantities (one may be a
        list of levels), as for :func:`~shimmy_sym.plotting.maps.dimensional_map`.
    ax, shade, resolution, color, linestyle, label, frequency_labels, n_labels, seed_grid, progress
        As for :func:`stability_chart`.

    Returns
    -------
    matplotlib.axes.Axes
        With ``boundaries``: dict level -> list of :class:`~shimmy_sym.dimensional.DimensionalBoundary`.
    """
    result = dimensional_map(params, model, x, y, tyre=tyre, shade=shade, resolution=resolution,
                             seed_grid=seed_grid, progress=progress, **fixed)
    return result.plot(ax, shade=shade, color=color, linestyle=linestyle, label=label,
                       frequency_labels=frequency_labels, frequency="time", n_labels=n_labels)
