"""Stability charts like the chapter's Figs 6.2-6.17: shaded unstable areas, traced boundaries,
path-frequency labels along the oscillatory boundaries.

Matplotlib is imported here only; the rest of the package does not need it.
"""
from __future__ import annotations

import numpy as np

from .tracing import trace, unstable_modes, validate_plane

__all__ = ["stability_chart", "axis_label", "OSCILLATORY_COLOR", "DIVERGENT_COLOR"]

OSCILLATORY_COLOR = "#7f7f7f"   # grey: oscillatory instability (shimmy)
DIVERGENT_COLOR = "#d62728"     # red: divergent instability (a real root in the right half plane)


def axis_label(model, name: str) -> str:
    """Axis label with the book symbol and unit, e.g. ``$\\underline{V}$ [-]``."""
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


def stability_chart(model, x, y, ax=None, *, shade=True, resolution=160, color="k", linestyle="-",
                    label=None, frequency_labels=True, frequency="path", n_labels=3, seed_grid=(41, 41),
                    **fixed):
    """Draw the stability chart of ``model`` in the (x, y) plane; return the matplotlib Axes.

    Parameters
    ----------
    model : Model
    x, y : tuple (name, lo, hi)
        Chart parameters and ranges, as for :func:`~shimmy_sym.tracing.trace`.
    ax : matplotlib Axes, optional
        Draw into this Axes (overlay on an existing chart); a new figure otherwise.
    shade : bool
        Shade unstable areas: grey where only oscillatory modes are unstable,
        red where a real root is in the right half plane (divergent); darker
        with more unstable modes.  Levels overlay with transparency, so nested
        areas (e.g. decreasing damping) get darker.
    resolution : int
        Grid nodes per axis of the shading (boundaries are traced, not gridded).
    color, linestyle : matplotlib styles of the boundary lines.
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
    **fixed
        Other parameters.  One of them may be a list of levels, e.g.
        ``k=[0, 0.1, 0.2]``: one set of boundaries per level, each labelled.

    Returns
    -------
    matplotlib.axes.Axes
        With attribute ``boundaries``: dict level value (or None) -> list of
        :class:`~shimmy_sym.tracing.Boundary`.
    """
    import matplotlib.pyplot as plt

    if frequency not in ("path", "time"):
        raise ValueError(f"frequency must be 'path' or 'time', got {frequency!r}")
    if not isinstance(resolution, (int, np.integer)) or resolution < 2:
        raise ValueError(f"resolution must be an integer >= 2, got {resolution!r}")
    swept, configs = _levels(fixed)
    for cfg in configs:
        validate_plane(model, x, y, cfg)
    (xn, xlo, xhi), (yn, ylo, yhi) = x, y
    if ax is None:
        _, ax = plt.subplots(figsize=(6, 4.5))
    alpha = 0.35 if len(configs) == 1 else max(0.08, 0.5 / len(configs))
    xs = np.linspace(float(xlo), float(xhi), resolution)
    ys = np.linspace(float(ylo), float(yhi), resolution)
    X, Y = np.meshgrid(xs, ys)
    found = getattr(ax, "boundaries", {})
    for cfg in configs:
        level = cfg.get(swept) if swept else None
        if shade:
            pairs, real = unstable_modes(model, **{xn: X, yn: Y}, **cfg)
            osc_only = np.where((pairs > 0) & (real == 0), pairs, 0)
            if osc_only.max() > 0:
                ax.contourf(X, Y, osc_only, levels=np.arange(0.5, osc_only.max() + 1), colors=[OSCILLATORY_COLOR],
                            alpha=alpha, antialiased=True)
                if osc_only.max() > 1:  # two or more unstable oscillatory modes: darker again
                    ax.contourf(X, Y, osc_only, levels=[1.5, osc_only.max() + 0.5], colors=[OSCILLATORY_COLOR],
                                alpha=alpha)
            if real.max() > 0:
                ax.contourf(X, Y, real, levels=[0.5, real.max() + 0.5], colors=[DIVERGENT_COLOR], alpha=alpha)
        curves = trace(model, x=x, y=y, seed_grid=seed_grid, **cfg)
        found[level] = curves
        for i, b in enumerate(curves):
            style = "--" if b.kind == "divergent" and linestyle == "-" else linestyle
            ax.plot(b.x, b.y, color=color, linestyle=style, linewidth=1.2,
                    label=label if (label and i == 0 and level == configs[0].get(swept)) else None)
            if b.kind == "oscillatory" and frequency_labels:
                values = b.omega_s if frequency == "path" else b.omega
                for j in _label_positions(b, n_labels):
                    ax.annotate(f"{values[j]:.2g}", (b.x[j], b.y[j]), fontsize=7, color=color,
                                xytext=(2, 2), textcoords="offset points")
        if swept and curves:
            osc = [c for c in curves if c.kind == "oscillatory"] or curves
            b = max(osc, key=len)
            j = len(b) // 2 if not frequency_labels else max(0, len(b) // 2 - len(b) // 6)
            spec = model.parameter_specs[swept]
            ax.annotate(f"${spec.latex}={level:g}$", (b.x[j], b.y[j]), fontsize=8, color=color,
                        xytext=(-4, -10), textcoords="offset points",
                        bbox=dict(boxstyle="round,pad=0.1", fc="white", ec="none", alpha=0.7))
    ax.boundaries = found
    ax.set_xlim(float(xlo), float(xhi))
    ax.set_ylim(float(ylo), float(yhi))
    ax.set_xlabel(axis_label(model, xn))
    ax.set_ylabel(axis_label(model, yn))
    return ax
