"""Stability charts like the chapter's Figs 6.2-6.17: shaded unstable areas, traced boundaries,
path-frequency labels along the oscillatory boundaries.

Matplotlib is imported here only; the rest of the package does not need it.
"""
from __future__ import annotations

import numpy as np

from shimmy_sym.stability.tracing import trace, unstable_modes, validate_plane

__all__ = ["stability_chart", "dimensional_chart", "axis_label", "OSCILLATORY_COLOR", "DIVERGENT_COLOR"]

OSCILLATORY_COLOR = "#7f7f7f"   # grey: oscillatory instability (shimmy)
DIVERGENT_COLOR = "#d62728"     # red: divergent instability (a real root in the right half plane)


def axis_label(model, name: str) -> str:
    r"""Axis label with the book symbol and unit, e.g. ``$\underline{V}$ [-]``.

    Parameters
    ----------
    model : Model
    name : str
        Parameter name.
    """
    spec = model.parameter_specs[name]
    return f"${spec.latex}$ {spec.unit}"


def _levels(fixed: dict):
    """Split fixed values into one swept parameter (list/array) and scalars."""
    swept = [k for k, v in fixed.items() if np.ndim(v) == 1]
    if len(swept) > 1:
        raise ValueError(f"only one parameter may be given as a list of levels, got {swept}")
    for k, v in fixed.items():
        if np.ndim(v) > 1:
            raise ValueError(f"parameter {k!r} must be a scalar or a 1-D list of levels, got shape {np.shape(v)}")
    if not swept:
        return None, [dict(fixed)]
    name = swept[0]
    values = list(np.asarray(fixed[name], dtype=float))
    if not values:
        raise ValueError(f"parameter {name!r}: empty list of levels")
    return name, [{**fixed, name: v} for v in values]


def _label_positions(b, n_labels):
    """Indices spread by arc length along a traced curve (in box units) for frequency labels."""
    bx = (b.x - b.x_range[0]) / np.ptp(b.x_range)
    by = (b.y - b.y_range[0]) / np.ptp(b.y_range)
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(bx), np.diff(by)))])
    if s[-1] < 0.05:
        return []
    targets = s[-1] * (np.arange(n_labels) + 0.5) / n_labels
    return sorted({int(np.argmin(np.abs(s - t))) for t in targets})


def _shade(ax, X, Y, pairs, real, alpha):
    osc_only = np.where((pairs > 0) & (real == 0), pairs, 0)
    if osc_only.max() > 0:
        ax.contourf(X, Y, osc_only, levels=np.arange(0.5, osc_only.max() + 1), colors=[OSCILLATORY_COLOR],
                    alpha=alpha, antialiased=True)
        if osc_only.max() > 1:  # two or more unstable oscillatory modes: darker again
            ax.contourf(X, Y, osc_only, levels=[1.5, osc_only.max() + 0.5], colors=[OSCILLATORY_COLOR], alpha=alpha)
    if real.max() > 0:
        ax.contourf(X, Y, real, levels=[0.5, real.max() + 0.5], colors=[DIVERGENT_COLOR], alpha=alpha)


def _draw_curves(ax, curves, *, color, linestyle, label, first, frequency_labels, frequency, n_labels, fmt="{:.2g}"):
    for i, b in enumerate(curves):
        style = "--" if b.kind == "divergent" and linestyle == "-" else linestyle
        lab = label if (label and i == 0 and first) else None
        if getattr(b, "stability", None) is None:
            ax.plot(b.x, b.y, color=color, linestyle=style, linewidth=1.2, label=lab)
        else:  # D-subdivision: thick where the curve bounds a stable region, thin dotted elsewhere
            ax.plot(b.x, b.y, color=color, linestyle=":", linewidth=0.5)
            ax.plot(b.x, np.where(b.stability, b.y, np.nan), color=color, linestyle=style, linewidth=1.6, label=lab)
        if b.kind == "oscillatory" and frequency_labels:
            values = b.omega_s if frequency == "path" else b.omega
            for j in _label_positions(b, n_labels):
                ax.annotate(fmt.format(values[j]), (b.x[j], b.y[j]), fontsize=7, color=color,
                            xytext=(2, 2), textcoords="offset points")


def _level_label(ax, curves, text, color, frequency_labels):
    if not curves:
        return
    osc = [c for c in curves if c.kind == "oscillatory"] or curves
    b = max(osc, key=len)
    j = len(b) // 2 if not frequency_labels else max(0, len(b) // 2 - len(b) // 6)
    ax.annotate(text, (b.x[j], b.y[j]), fontsize=8, color=color, xytext=(-4, -10), textcoords="offset points",
                bbox=dict(boxstyle="round,pad=0.1", fc="white", ec="none", alpha=0.7))


def _progress(items, enabled, desc):
    if not enabled or len(items) < 2:
        return items
    from tqdm.auto import tqdm
    return tqdm(items, desc=desc, leave=False)


def stability_chart(model, x, y, ax=None, *, shade=True, resolution=160, color="k", linestyle="-",
                    label=None, frequency_labels=True, frequency="path", n_labels=3, seed_grid=(41, 41),
                    progress=False, level_labels=True, **fixed):
    """Draw the stability chart of ``model`` in the (x, y) plane; return the matplotlib Axes.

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
    import matplotlib.pyplot as plt

    _check_chart_options(frequency, resolution)
    swept, configs = _levels(fixed)
    for cfg in configs:
        validate_plane(model, x, y, cfg)
    (xn, xlo, xhi), (yn, ylo, yhi) = x, y
    if ax is None:
        _, ax = plt.subplots(figsize=(6, 4.5))
    alpha = 0.35 if len(configs) == 1 else max(0.08, 0.5 / len(configs))
    X, Y = np.meshgrid(np.linspace(float(xlo), float(xhi), resolution), np.linspace(float(ylo), float(yhi), resolution))
    found = getattr(ax, "boundaries", {})
    for n, cfg in enumerate(_progress(configs, progress, f"levels of {swept}")):
        level = cfg.get(swept) if swept else None
        if shade:
            _shade(ax, X, Y, *unstable_modes(model, **{xn: X, yn: Y}, **cfg), alpha)
        curves = trace(model, x=x, y=y, seed_grid=seed_grid, **cfg)
        found[level] = curves
        _draw_curves(ax, curves, color=color, linestyle=linestyle, label=label, first=n == 0,
                     frequency_labels=frequency_labels, frequency=frequency, n_labels=n_labels)
        if swept and level_labels:
            _level_label(ax, curves, f"${model.parameter_specs[swept].latex}={level:g}$", color, frequency_labels)
    ax.boundaries = found
    ax.set_xlim(float(xlo), float(xhi))
    ax.set_ylim(float(ylo), float(yhi))
    ax.set_xlabel(axis_label(model, xn))
    ax.set_ylabel(axis_label(model, yn))
    return ax


def _check_chart_options(frequency, resolution):
    if frequency not in ("path", "time"):
        raise ValueError(f"frequency must be 'path' or 'time', got {frequency!r}")
    if not isinstance(resolution, (int, np.integer)) or resolution < 2:
        raise ValueError(f"resolution must be an integer >= 2, got {resolution!r}")


def dimensional_chart(params, model, x, y, ax=None, *, tyre=None, shade=True, resolution=160, color="k",
                      linestyle="-", label=None, frequency_labels=True, n_labels=3, seed_grid=(41, 41),
                      progress=False, **fixed):
    """Stability chart of a dimensional configuration with SI axes; labels are frequencies in Hz.

    Parameters
    ----------
    params : Parameters
        The configuration (:class:`~shimmy_sym.units.Parameters`).
    model : str or Model
        ``"trailing_wheel"`` or ``"yaw_lateral"``.
    x, y : tuple (quantity, lo, hi)
        Axes in physical quantities (SI, or strings with unit such as ``"120 km/h"``).
    ax, shade, resolution, color, linestyle, label, frequency_labels, n_labels, seed_grid, progress
        As for :func:`stability_chart`.
    tyre : str, optional
        Tyre model of ``trailing_wheel``.
    **fixed
        Quantities replacing those of ``params``; one may be a list of levels.

    Returns
    -------
    matplotlib.axes.Axes
        With ``boundaries``: dict level -> list of :class:`~shimmy_sym.dimensional.DimensionalBoundary`.
    """
    import matplotlib.pyplot as plt

    from shimmy_sym.dimensional import dimensional_model, parse_si_axis, trace_dimensional
    from shimmy_sym.units import QUANTITIES
    _check_chart_options("path", resolution)
    m = dimensional_model(model, tyre)
    swept, configs = _levels(fixed)
    x, y = parse_si_axis(x, "x"), parse_si_axis(y, "y")
    if ax is None:
        _, ax = plt.subplots(figsize=(6, 4.5))
    alpha = 0.35 if len(configs) == 1 else max(0.08, 0.5 / len(configs))
    X, Y = np.meshgrid(np.linspace(x[1], x[2], resolution), np.linspace(y[1], y[2], resolution))
    found = getattr(ax, "boundaries", {})
    for n, cfg in enumerate(_progress(configs, progress, f"levels of {swept}")):
        level = cfg.get(swept) if swept else None
        curves = trace_dimensional(params, m, x=x, y=y, seed_grid=seed_grid, **cfg)
        if shade:
            from shimmy_sym.dimensional import si_value
            nd = params.nondimensional(m.name, {**{k: si_value(k, v) for k, v in cfg.items()}, x[0]: X, y[0]: Y})
            nd = {k: v for k, v in nd.items() if k in m.parameter_specs}
            _shade(ax, X, Y, *unstable_modes(m, **nd), alpha)
        found[level] = curves
        _draw_curves(ax, [_HzView(b) for b in curves], color=color, linestyle=linestyle, label=label, first=n == 0,
                     frequency_labels=frequency_labels, frequency="path", n_labels=n_labels, fmt="{:.3g} Hz")
        if swept:
            _level_label(ax, curves, f"{swept} = {level:g} {QUANTITIES[swept].unit}", color, frequency_labels)
    ax.boundaries = found
    ax.set_xlim(x[1], x[2])
    ax.set_ylim(y[1], y[2])
    ax.set_xlabel(f"{x[0]} [{QUANTITIES[x[0]].unit}]")
    ax.set_ylabel(f"{y[0]} [{QUANTITIES[y[0]].unit}]")
    return ax


class _HzView:
    """A DimensionalBoundary seen by the label code: 'omega_s' holds the frequency in Hz."""

    def __init__(self, b):
        self.kind, self.x, self.y, self.omega_s, self.omega = b.kind, b.x, b.y, b.frequency, b.omega
        self.x_range = (float(np.min(b.boundary.x_range)), float(np.max(b.boundary.x_range)))
        self.y_range = (float(np.min(b.boundary.y_range)), float(np.max(b.boundary.y_range)))

    def __len__(self):
        return len(self.x)
