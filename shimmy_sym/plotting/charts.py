"""Stability charts like the chapter's Figs 6.2-6.17: shaded unstable areas, traced boundaries,
path-frequency labels along the oscillatory boundaries.

A chart is a computed map drawn in one call: :func:`stability_chart` is
``stability_map(...).plot(ax)`` (:mod:`shimmy_sym.plotting.maps` computes, :mod:`shimmy_sym.plotting.draw`
draws).  Matplotlib is imported by the plotting package only; the rest of the package does not need it.
"""
from __future__ import annotations

import numpy as np

from shimmy_sym.plotting.draw import DIVERGENT_COLOR, OSCILLATORY_COLOR, chart_legend, level_colors
from shimmy_sym.plotting.maps import (FREQUENCY_UNITS, SPEED_UNITS, StabilityMap, axis_label, check_units,
                                      dimensional_map, stability_map)

__all__ = ["stability_chart", "dimensional_chart", "stability_map", "dimensional_map", "StabilityMap", "axis_label",
           "chart_legend", "level_colors", "unit_options", "SPEED_UNITS", "FREQUENCY_UNITS", "OSCILLATORY_COLOR",
           "DIVERGENT_COLOR"]


def stability_chart(model, x, y, ax=None, *, shade=True, resolution=160, color=None, linestyle="-",
                    label=None, frequency_labels=True, frequency=None, n_labels=3, seed_grid=(41, 41),
                    progress=False, level_labels=True, legend=True, criticality=False, cycles=False,
                    frequency_unit=None, **fixed):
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
        Shade unstable areas: grey (several levels: the level's colour) where only oscillatory modes are
        unstable, red where a real root is in the right half plane (divergent); darker
        with more unstable modes.  Levels overlay with transparency, so nested
        areas (e.g. decreasing damping) get darker.
    resolution : int
        Grid nodes per axis of the shading (boundaries are traced, not gridded).
    color : str, optional
        Matplotlib colour of all boundary lines; default black for one level, one colour per level (from a
        perceptually ordered colormap, each with a legend entry) for several.
    linestyle : str
        Line style of the oscillatory boundaries (divergent ones in bold dashes when this is solid; curves that only
        separate unstable regions are thin dotted).
    label : str, optional
        Legend label of the boundary lines (e.g. the tyre model), with a handle in their line style.
    frequency_labels : bool
        Write the frequency of the crossing pair at a few points along each
        oscillatory boundary, as in Figs 6.2-6.3.
    frequency : {"path", "time"}, optional
        Which frequency to write: path frequency ``ω_s`` ((6.22), the default for the book's non-dimensional
        models) or time frequency ``ω`` (Table 6.1; the default for a model in SI, e.g. a user model with
        physical units, whose labels are in ``frequency_unit``).
    frequency_unit : {"Hz", "rad/s"}, optional
        Unit of the time-frequency labels of a model in SI (default Hz); refused for non-dimensional models.
    n_labels : int
        Frequency labels per curve.
    seed_grid : (int, int)
        Seed grid of the tracer.
    progress : bool
        Show a progress bar (tqdm) over the levels.
    level_labels : bool
        Write the level value next to each level's boundaries (where there is room: labels never overlap).
    legend : bool
        Draw the legend outside the axes on the right (redraw it after overlays with :func:`chart_legend`).
    criticality : bool
        Draw the soft (supercritical) and hard (subcritical) segments of the oscillatory boundaries of the
        non-linear system and mark the Bautin, double-Hopf and zero-Hopf points
        (:func:`shimmy_sym.plotting.criticality.draw_criticality`); the non-linear parameters
        (``alpha_sl``, ``characteristic``, ``K``, ``delta``) go among ``**fixed``.
    cycles : bool
        Also shade the bistable region - locally stable straight running (the linear model stable, or dry
        friction K > 0 holding the centre), but a stable limit cycle exists ("shimmy after a large
        disturbance") - bounded by the fold-of-cycles curves, which are drawn
        (:func:`~shimmy_sym.plotting.cycle_chart.overlay_bistable`); the non-linear trailing wheel only,
        with ``alpha_sl`` / ``K`` / ``characteristic`` / ``epsilon`` in ``fixed``, one level.  The Axes gets
        ``cycle_folds`` (its ``separatrix(x, y)`` gives the unstable cycle's amplitude at any point).
    **fixed
        Other parameters.  One of them may be a list of levels, e.g.
        ``k=[0, 0.1, 0.2]``: one set of boundaries per level, each labelled.

    Returns
    -------
    matplotlib.axes.Axes
        With attribute ``boundaries``: dict level value (or None) -> list of
        :class:`~shimmy_sym.stability.tracing.Boundary`.
    """
    if frequency not in (None, "path", "time"):   # before the (long) computation
        raise ValueError(f"frequency must be 'path' or 'time', got {frequency!r}")
    if not isinstance(criticality, bool):
        raise ValueError(f"criticality must be True or False, got {criticality!r}")
    if not isinstance(cycles, bool):
        raise ValueError(f"cycles must be True or False, got {cycles!r}")
    names = set()
    if criticality:
        from shimmy_sym.nonlinear.criticality import NONLINEAR_NAMES
        names |= set(NONLINEAR_NAMES)
    if cycles:
        from shimmy_sym.plotting.cycle_chart import NONLINEAR_KEYWORDS
        names |= set(NONLINEAR_KEYWORDS)
    nonlinear = {k: fixed.pop(k) for k in list(fixed) if k in names}
    if cycles:
        if not nonlinear.get("alpha_sl") and not nonlinear.get("K"):
            raise ValueError("cycles=True needs a non-linear element: alpha_sl (degressive tyre) and/or K (friction)")
        listed = [k for k, v in fixed.items() if isinstance(v, (list, tuple, np.ndarray))]
        if listed:
            raise ValueError(f"cycles=True draws one level; {listed[0]!r} has several values")
    result = stability_map(model, x, y, shade=shade, resolution=resolution, seed_grid=seed_grid, progress=progress,
                           frequency_unit=frequency_unit, **fixed)
    if criticality:
        from shimmy_sym.nonlinear.criticality import annotate
        options = {k: v for k, v in nonlinear.items() if k in NONLINEAR_NAMES}
        result.curves[:] = [annotate(model, curves, **options) for curves in result.curves]
    ax = result.plot(ax, shade=shade, color=color, linestyle=linestyle, label=label,
                     frequency_labels=frequency_labels, frequency=frequency, n_labels=n_labels,
                     level_labels=level_labels, legend=legend)
    if criticality:
        from shimmy_sym.plotting.criticality import draw_criticality
        for curves in result.curves:
            draw_criticality(ax, curves, legend=legend)
    if cycles:
        from shimmy_sym.plotting.cycle_chart import overlay_bistable
        overlay_bistable(ax, model, x, y, {k: v for k, v in nonlinear.items() if k in NONLINEAR_KEYWORDS}, fixed)
        if legend:
            chart_legend(ax)
    return ax


def dimensional_chart(params, model, x, y, ax=None, *, tyre=None, shade=True, resolution=160, color=None,
                      linestyle="-", label=None, frequency_labels=True, frequency="time", n_labels=3,
                      seed_grid=(41, 41), progress=False, level_labels=True, legend=True, speed_unit="m/s",
                      frequency_unit="Hz", **fixed):
    """Stability chart of a dimensional configuration with SI axes; labels are frequencies with their unit.

    The one-call form of ``dimensional_map(params, model, x, y, ...).plot(ax, ...)``
    (:func:`~shimmy_sym.plotting.maps.dimensional_map`).

    Parameters
    ----------
    params, model, x, y, tyre, **fixed
        The configuration, ``"trailing_wheel"`` or ``"yaw_lateral"``, the axes in physical quantities (SI, or
        strings with unit such as ``"120 km/h"``), the tyre model and the replaced quantities (one may be a
        list of levels), as for :func:`~shimmy_sym.plotting.maps.dimensional_map`; with a ``[tir]`` set an axis,
        fixed value or level list may be the tyre's ``load`` or ``pressure`` (drawn in kN and bar).
    ax, shade, resolution, color, linestyle, label, frequency_labels, n_labels, seed_grid, progress
        As for :func:`stability_chart`.
    frequency : {"time", "path"}
        Time frequency (in ``frequency_unit``, default) or path frequency [rad/m] along the boundaries.
    level_labels, legend
        As for :func:`stability_chart`.
    speed_unit : {"m/s", "km/h"}
        Unit of a speed axis (limits, data and label; numbers given without unit are m/s).
    frequency_unit : {"Hz", "rad/s"}
        Unit of the time-frequency labels.

    Returns
    -------
    matplotlib.axes.Axes
        With ``boundaries``: dict level -> list of :class:`~shimmy_sym.dimensional.DimensionalBoundary`.

    Examples
    --------
    >>> ax = ss.dimensional_chart(params, "trailing_wheel", x=("V", "5 km/h", "150 km/h"), y=("e", -0.1, 0.5),
    ...                           speed_unit="km/h")                                  # doctest: +SKIP
    """
    check_units(speed_unit, frequency_unit)
    if frequency not in ("path", "time"):
        raise ValueError(f"frequency must be 'path' or 'time', got {frequency!r}")
    result = dimensional_map(params, model, x, y, tyre=tyre, shade=shade, resolution=resolution,
                             seed_grid=seed_grid, progress=progress, speed_unit=speed_unit,
                             frequency_unit=frequency_unit, **fixed)
    return result.plot(ax, shade=shade, color=color, linestyle=linestyle, label=label,
                       frequency_labels=frequency_labels, frequency=frequency, n_labels=n_labels,
                       level_labels=level_labels, legend=legend)


def unit_options(args) -> dict:
    """The unit keywords of :func:`dimensional_chart` from parsed command-line options (the CLI's side).

    Parameters
    ----------
    args : argparse.Namespace
        With optional attributes ``speed_unit`` and ``frequency_unit`` (``--speed-unit``,
        ``--frequency-unit``); missing or None ones are left at their defaults.

    Returns
    -------
    dict
        ``{"speed_unit": ..., "frequency_unit": ...}`` for the keywords given; checked.
    """
    out = {k: getattr(args, k) for k in ("speed_unit", "frequency_unit") if getattr(args, k, None) is not None}
    check_units(**out)
    return out
