"""Soft and hard segments of oscillatory boundaries and the codimension-two points, drawn over a chart.

The boundaries come from ``ss.trace(..., criticality=True)`` (or a chart's ``criticality=True``): soft
(supercritical) segments under a solid band (:data:`SOFT_STYLE`), hard (subcritical) ones under a dashed band in
another colour (:data:`HARD_STYLE`),
with legend entries; Bautin, double-Hopf, zero-Hopf and Bogdanov-Takens points marked (:data:`MARKERS`).
"""
from __future__ import annotations

import numpy as np

from shimmy_sym.plotting.style import HARD_COLOR, SOFT_COLOR, SPECIAL_POINT_COLORS  # the colour language

__all__ = ["draw_criticality", "SOFT_STYLE", "HARD_STYLE", "MARKERS", "SOFT_LABEL", "HARD_LABEL"]

SOFT_LABEL = "soft (supercritical)"
HARD_LABEL = "hard (subcritical)"
#: line style of the soft segments: a wide translucent band under the boundary line (whose colour keeps naming
#: its level)
SOFT_STYLE = dict(color=SOFT_COLOR, linestyle="-", linewidth=5.0, alpha=0.45, zorder=1.9, solid_capstyle="butt")
#: line style of the hard segments: a dashed band in another colour (not the red of a divergent area)
HARD_STYLE = dict(color=HARD_COLOR, linestyle=(0, (2.0, 1.2)), linewidth=5.0, alpha=0.6, zorder=1.9,
                  dash_capstyle="butt")
#: marker and legend label per kind of special point
MARKERS = {"bautin": dict(marker="o", color=SPECIAL_POINT_COLORS["bautin"], label="Bautin point (criticality changes)"),
           "double_hopf": dict(marker="s", color=SPECIAL_POINT_COLORS["double_hopf"], label="double-Hopf point"),
           "zero_hopf": dict(marker="D", color=SPECIAL_POINT_COLORS["zero_hopf"], label="zero-Hopf point"),
           "bogdanov_takens": dict(marker="^", color=SPECIAL_POINT_COLORS["bogdanov_takens"],
                                   label="Bogdanov-Takens point")}


def _runs(soft):
    """Index runs [i0, i1] of equal classification (NaN-free mask given as 0/1, -1 undefined)."""
    runs, start = [], 0
    for i in range(1, len(soft) + 1):
        if i == len(soft) or soft[i] != soft[start]:
            runs.append((start, i - 1, soft[start]))
            start = i
    return runs


def draw_criticality(ax, curves, special_points=None, legend=True):
    """Overlay soft/hard segments of the oscillatory boundaries and mark the special points; return the Axes.

    Parameters
    ----------
    ax : matplotlib Axes
        The chart (e.g. from :func:`shimmy_sym.stability_chart`).
    curves : list of Boundary
        Traced with ``criticality=True`` (curves without criticality are skipped).
    special_points : list of SpecialPoint, optional
        Default: ``curves.special_points`` when present.
    legend : bool
        Redraw the chart legend (:func:`~shimmy_sym.plotting.draw.chart_legend`) with the new entries.
    """
    from shimmy_sym.plotting.draw import chart_legend

    have = set(ax.get_legend_handles_labels()[1])

    def label(text):
        if text in have:
            return None
        have.add(text)
        return text

    for b in curves:
        if getattr(b, "criticality", None) is None or b.kind != "oscillatory":
            continue
        cls = np.where(np.isfinite(b.criticality), b.soft.astype(int), -1)
        x, y = np.asarray(b.x), np.asarray(b.y)
        runs = _runs(cls)
        for j, (i0, i1, c) in enumerate(runs):
            if c < 0:
                continue
            # join a run to the next one at the midpoint of the segment between them (the Bautin point lies
            # there, to the bisection's accuracy, and is marked)
            xs, ys = list(x[i0:i1 + 1]), list(y[i0:i1 + 1])
            if i0 > 0:
                xs.insert(0, 0.5 * (x[i0 - 1] + x[i0]))
                ys.insert(0, 0.5 * (y[i0 - 1] + y[i0]))
            if i1 < len(x) - 1:
                xs.append(0.5 * (x[i1] + x[i1 + 1]))
                ys.append(0.5 * (y[i1] + y[i1 + 1]))
            style = SOFT_STYLE if c == 1 else HARD_STYLE
            ax.plot(xs, ys, label=label(SOFT_LABEL if c == 1 else HARD_LABEL), **style)
    points = special_points if special_points is not None else getattr(curves, "special_points", [])
    for p in points:
        m = MARKERS[p.kind]
        ax.plot([p.x], [p.y], linestyle="none", marker=m["marker"], markersize=7, markerfacecolor=m["color"],
                markeredgecolor="k", zorder=6, label=label(m["label"]))
    if legend:
        chart_legend(ax)
    return ax
