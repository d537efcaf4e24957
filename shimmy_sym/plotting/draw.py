"""Drawing of stability maps into matplotlib Axes: shaded unstable areas, boundary lines, frequency and
level labels, the legend.

One level is drawn in black over grey (oscillatory) and red (divergent) shading.  Several levels each get
their own colour from one perceptually ordered, colour-blind-safe colormap (:func:`level_colors`, viridis)
and their own marker along the boundaries (:data:`LEVEL_MARKERS`: the second channel, legible in greyscale);
each level's oscillatory unstable area is marked by a hatched band (its colour, its own hatch
:data:`LEVEL_HATCHES`) along the inside of the area's edge (no stacked tints), the divergent area is one red area for all levels, and every level has a legend entry
(line, marker and hatch) naming the parameter with its symbol and unit.  The colour language of all charts
is the table in docs/stability_charts.md.  Curves that
only separate unstable regions (the unstable-mode count is positive on both sides) are drawn thin dotted,
with their own legend entry.

Labels never collide: frequency and level labels are placed when the figure is drawn (the layout is then
final) by :class:`LabelLayout`, each at the first candidate position along its curve whose box is free of
other labels, texts and curves; a label without a free position is not shown.  A frequency label is
written where it is drawn: the layout chooses the anchor (a traced point of the curve) first, and the text
is the curve's frequency at that point (``text.shimmy_anchor`` records it).

Only Axes methods are used here; :mod:`matplotlib.pyplot` is imported by :func:`new_axes` alone, when no
Axes is given.  The computation is in :mod:`shimmy_sym.plotting.maps`.
"""
from __future__ import annotations

import numpy as np

__all__ = ["shade", "fill_area", "record_map", "draw_curves", "draw_level_label", "draw_map", "new_axes", "level_colors", "chart_legend",
           "LabelLayout", "OSCILLATORY_COLOR", "DIVERGENT_COLOR", "SEPARATING_STYLE", "DIVERGENT_STYLE",
           "OSCILLATORY_AREA_LABEL", "TWO_MODES_AREA_LABEL",
           "DIVERGENT_AREA_LABEL", "DIVERGENT_SOME_LABEL", "LEVEL_MARKERS", "LEVEL_HATCHES", "FIGSIZE", "DPI"]

from shimmy_sym.plotting.style import DIVERGENT_COLOR, OSCILLATORY_COLOR  # the colour language (style.py)
DIVERGENT_STYLE = dict(linestyle=(0, (3.0, 1.6)), linewidth=2.4)
"""Line style of divergent boundaries (a real root crosses 0) on a chart drawn in solid lines: bold dashes, so
that they differ from a dashed overlay model (e.g. the straight tangent over Von Schlippe, Fig. 6.2)."""
SEPARATING_STYLE = dict(linestyle=":", linewidth=0.7)
"""Line style of curves (or parts) that only separate unstable regions (not stability boundaries)."""
SEPARATING_LABEL = "separates unstable regions only"
DIVERGENT_LABEL = "divergent boundary"
#: grid nodes of a chart where the count is undefined (a_0 = 0: the polynomial drops order)
UNDEFINED_COLOR = "k"
UNDEFINED_LABEL = "undefined: a_0 = 0 (order drop)"
OSCILLATORY_AREA_LABEL = "unstable: oscillatory modes only (shimmy)"
TWO_MODES_AREA_LABEL = "unstable: two or more oscillatory modes (darker)"
DIVERGENT_AREA_LABEL = "unstable: a real root (divergent)"
LEVEL_CMAP = "viridis"
LEVEL_RANGE = (0.0, 0.82)  # the colormap's light (yellow) end is not legible on white
LEVEL_MARKERS = ("o", "s", "^", "D", "v", "P", "X", "*", "<", ">")
"""Second channel of the levels (after the colour): a marker shape along each level's boundaries and in its
legend entry.  Line styles already carry other meanings (the tyre model of an overlay, divergent dashed,
separating dotted), so the level's second channel is its marker; colour and marker survive greyscale."""
LEVEL_HATCHES = ("////", "\\\\", "||||", "----", "++", "xx", "..", "oo", "//\\\\", "|-")
"""Hatch of each level's oscillatory unstable area on a multi-level chart (in the level's colour, no fill)."""
DIVERGENT_SOME_LABEL = "unstable: a real root (divergent) at one level or more"
BAND_NODES = 45.0
"""A level's hatched band runs along the inside of its unstable area's edge, about 1/45 of the box wide
(the smoothing of the grid's unstable mask, in grid nodes per box)."""


FIGSIZE = (9.0, 5.4)
"""Default chart size [in]: room for the legend on the right and for the labels along the curves."""
DPI = 150
"""Default resolution of a new chart's figure (``savefig`` without ``dpi`` writes 1350 x 810 px)."""


def new_axes():
    """A new figure with one Axes of the charts' default size and resolution (:data:`FIGSIZE`, :data:`DPI`;
    constrained layout: room for the legend).

    Returns
    -------
    matplotlib.axes.Axes
    """
    import matplotlib.pyplot as plt

    _, ax = plt.subplots(figsize=FIGSIZE, dpi=DPI, layout="constrained")
    return ax


def level_colors(n, cmap=LEVEL_CMAP):
    """``n`` colours sampled evenly from a perceptually ordered colormap, avoiding its lightest end.

    Parameters
    ----------
    n : int
        Number of levels (one level: black).
    cmap : str
        Matplotlib colormap name.

    Returns
    -------
    list of str
        Hex colours.
    """
    import matplotlib
    from matplotlib.colors import to_hex

    if n <= 1:
        return ["k"] * n
    cm = matplotlib.colormaps[cmap]
    return [to_hex(cm(v)) for v in np.linspace(*LEVEL_RANGE, n)]


def shade(ax, X, Y, pairs, real, alpha, color=None, hatch=None, divergent=True, modes=None):
    """Shade unstable areas: grey (or ``color``) where only oscillatory modes are unstable (darker with two or
    more pairs), red where a real root is in the right half plane.

    With ``hatch`` (a level of a multi-level chart) the oscillatory area is not tinted: a band along the inside
    of its edge is hatched in ``color`` (as the book hatches the unstable side of a boundary), so nested levels
    stay distinct instead of stacking tints that cannot be told apart.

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
    color : str, optional
        Colour of the oscillatory areas (a level's colour on a multi-level chart); default grey.
    hatch : str, optional
        Hatch the oscillatory area in ``color`` (no fill; :data:`LEVEL_HATCHES`).
    divergent : bool
        Shade the divergent area too (a multi-level chart shades it once, for all levels).
    modes : callable, optional
        ``modes(x, y) -> (pairs, real)``: the counts at points of the chart (1-d arrays), the verdict that
        made ``pairs`` and ``real``.  Given, each filled area's edge is placed where the count changes along
        each grid edge (:func:`~shimmy_sym.plotting.edges.refine_edges`, bisection), not half way between
        the grid nodes: the edge follows the traced boundary instead of the grid's staircase.

    Returns
    -------
    dict
        Which areas were shaded: ``{"oscillatory": bool, "divergent": bool}``.
    """
    color = OSCILLATORY_COLOR if color is None else color
    pairs, real = np.asarray(pairs, dtype=float), np.asarray(real, dtype=float)
    undefined = np.isnan(pairs) | np.isnan(real)         # a_0 = 0 nodes (maps._modes_where_defined)
    if undefined.any():
        ax.plot(np.asarray(X)[undefined], np.asarray(Y)[undefined], linestyle="none", marker="x", ms=3,
                color=UNDEFINED_COLOR, label=UNDEFINED_LABEL)
        pairs, real = np.where(undefined, 0.0, pairs), np.where(undefined, 0.0, real)
    osc_only = np.where((pairs > 0) & (real == 0), pairs, 0)
    if undefined.any():                                  # blank there, not 'stable'
        osc_only = np.ma.array(osc_only, mask=undefined)
        real = np.ma.array(real, mask=undefined)
    if osc_only.max() > 0:
        if hatch is not None:   # a hatched band along the inside of the area's edge, as the book hatches
            from scipy.ndimage import gaussian_filter
            # the band runs along the edge of the unstable area (any unstable root), on its oscillatory part:
            # where the area meets a divergent one (a real root, no boundary crossed) there is no band
            unstable = np.ma.filled((osc_only > 0) | (real > 0), False).astype(float)
            blur = gaussian_filter(unstable, sigma=max(1.0, X.shape[0] / BAND_NODES), mode="nearest")
            blur = np.where(np.ma.filled(real > 0, False), 0.0, blur)
            cs = ax.contourf(X, Y, blur, levels=[0.5, 0.88], colors="none", hatches=[hatch])
            cs.set_hatchcolor(color)
            cs.shimmy_band = True      # an obstacle of the label layout (no label over a hatched band)
            cs.set_hatch_linewidth(0.6)
            cs.set_linewidth(0)
        else:   # one layer per count: one oscillatory mode, two or more (darker again)
            for count in (1, 2) if osc_only.max() > 1 else (1,):
                fill_area(ax, X, Y, osc_only >= count, color, alpha, modes and (
                    lambda x, y, c=count: _oscillatory_only(*modes(x, y)) >= c))
    if divergent and real.max() > 0:
        fill_area(ax, X, Y, real > 0, DIVERGENT_COLOR, alpha, modes and (lambda x, y: modes(x, y)[1] > 0))
    return {"oscillatory": bool(osc_only.max() > 0), "divergent": bool(real.max() > 0),
            "two_modes": bool(hatch is None and osc_only.max() > 1)}


def record_map(ax, model_key, values, axes=()):
    """Record on ``ax`` (``ax.shimmy_maps``, a list) that a map of ``model_key`` is drawn there at ``values``
    (parameter name -> list of values, :meth:`StabilityMap.drawn_values
    <shimmy_sym.plotting.maps.StabilityMap.drawn_values>`): the data a text about the figure is made from.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    model_key : str
    values : dict
    axes : tuple of str
        The chart's axis parameters (their values are the axis ranges).
    """
    if not hasattr(ax, "shimmy_maps"):
        ax.shimmy_maps = []
    ax.shimmy_maps.append({"model": model_key, "values": {k: [float(x) for x in v] for k, v in values.items()},
                           "axes": tuple(axes)})


def _oscillatory_only(pairs, real):
    """Unstable oscillatory pairs where no real root is unstable (the grey area's count), else 0."""
    pairs, real = np.asarray(pairs), np.asarray(real)
    return np.where(real == 0, pairs, 0)


def fill_area(ax, X, Y, area, color, alpha, inside=None):
    """Fill the grid area ``area`` (bool, possibly masked) in ``color``; with ``inside`` (the verdict at
    points) its edge is placed at the crossing points (:func:`~shimmy_sym.plotting.edges.refine_edges`).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    X, Y : ndarray
        The chart grid.
    area : ndarray of bool
    color : str
    alpha : float
    inside : callable, optional
        ``inside(x, y) -> bool array`` at points of the chart.

    Returns
    -------
    matplotlib.contour.ContourSet
    """
    from shimmy_sym.plotting.edges import refine_edges
    field = np.ma.array(np.ma.getdata(area).astype(float), mask=np.ma.getmaskarray(area))
    cs = ax.contourf(X, Y, field, levels=[0.5, 1.5], colors=[color], alpha=alpha, antialiased=True)
    if inside is not None:
        refine_edges(cs, X, Y, area, inside)
    return cs


# ----------------------------------------------------------------------------- label layout
class _Occupancy:
    """Pixels of the axes covered by curves and boxes, with O(1) box queries (summed-area table)."""

    def __init__(self, bbox, points):
        self.x0, self.y0 = int(np.floor(bbox.x0)), int(np.floor(bbox.y0))
        self.w, self.h = int(np.ceil(bbox.width)) + 2, int(np.ceil(bbox.height)) + 2
        grid = np.zeros((self.h, self.w), dtype=np.int32)
        if len(points):
            ix = np.round(points[:, 0] - self.x0).astype(int)
            iy = np.round(points[:, 1] - self.y0).astype(int)
            ok = (ix >= 0) & (ix < self.w) & (iy >= 0) & (iy < self.h)
            grid[iy[ok], ix[ok]] = 1
        self.sat = np.zeros((self.h + 1, self.w + 1), dtype=np.int64)
        self.sat[1:, 1:] = grid.cumsum(0).cumsum(1)

    def hits(self, x0, y0, x1, y1):
        a = max(0, int(np.floor(x0 - self.x0)))
        b = min(self.w, int(np.ceil(x1 - self.x0)) + 1)
        c = max(0, int(np.floor(y0 - self.y0)))
        d = min(self.h, int(np.ceil(y1 - self.y0)) + 1)
        if a >= b or c >= d:
            return 0
        s = self.sat
        return int(s[d, b] - s[c, b] - s[d, a] + s[c, a])


def _line_pixels(ax):
    """Display points (densified to ~1 px) of every visible line and contour path of the axes, and of the
    interior of the hatched level bands (every 2 px)."""
    out = []
    paths = []
    for line in ax.lines:
        if line.get_visible() and line.get_linestyle() not in ("None", "none", "") and len(line.get_xdata()) > 1:
            xy = np.column_stack([np.asarray(line.get_xdata(), float), np.asarray(line.get_ydata(), float)])
            paths.append(line.get_transform().transform(xy))
    for coll in ax.collections:  # contour lines (not filled areas)
        if not coll.get_visible() or getattr(coll, "get_linewidths", None) is None:
            continue
        if getattr(coll, "filled", True):
            continue
        for p in coll.get_paths():
            if len(p.vertices) > 1:
                paths.append(coll.get_transform().transform(p.vertices))
    band = [c for c in ax.collections if getattr(c, "shimmy_band", False) and c.get_visible()]
    if band:   # interiors of hatched bands, sampled every 2 px
        box = ax.get_window_extent()
        gx, gy = np.meshgrid(np.arange(box.x0, box.x1, 2.0), np.arange(box.y0, box.y1, 2.0))
        grid = np.column_stack([gx.ravel(), gy.ravel()])
        for coll in band:
            trans = coll.get_transform()
            for p in coll.get_paths():
                if len(p.vertices) > 2:
                    inside = trans.transform_path(p).contains_points(grid)
                    out.append(grid[inside])
    for d in paths:
        finite = np.all(np.isfinite(d), axis=1)
        out.append(d[finite])
        seg = np.hypot(*np.diff(d, axis=0).T)
        keep = np.nonzero(np.isfinite(seg) & (seg > 1.0))[0]
        if not len(keep):
            continue
        n = np.minimum(seg[keep], 4000).astype(int) + 1          # ~1 px steps along every segment
        start = np.repeat(keep, n)
        frac = (np.arange(n.sum()) - np.repeat(np.cumsum(n) - n, n)) / np.repeat(n, n)
        out.append(d[start] + frac[:, None] * (d[start + 1] - d[start]))
    return np.concatenate(out) if out else np.zeros((0, 2))


class LabelLayout:
    """Places the chart's frequency and level labels when the figure is drawn, so that no two labels overlap
    and none covers a curve or another text; labels without a free position are hidden.

    One per Axes (:meth:`of`); added to the Axes as an artist drawn before the texts.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    """

    PAD = 1.5  # px around every box

    def __init__(self, ax):
        from matplotlib.artist import Artist

        class _Hook(Artist):
            def draw(hook, renderer):  # noqa: N805 - the layout runs where the artist is drawn
                self.place(renderer)

        self.ax = ax
        self.entries = []   # (priority, order, text, candidates (k, 2) data coords, group, texts or None)
        self.hook = _Hook()
        self.hook.set_zorder(-10)
        ax.add_artist(self.hook)

    @classmethod
    def of(cls, ax):
        """The layout of ``ax`` (created on first use).

        Parameters
        ----------
        ax : matplotlib.axes.Axes

        Returns
        -------
        LabelLayout
        """
        layout = getattr(ax, "_shimmy_label_layout", None)
        if layout is None:
            layout = cls(ax)
            ax._shimmy_label_layout = layout
        return layout

    def add(self, text, candidates, priority=1, group=None, texts=None):
        """Manage a text: it is moved to the first free candidate anchor (data coordinates) when drawn.

        Parameters
        ----------
        text : matplotlib.text.Text
            Created at the preferred anchor (in data coordinates).
        candidates : ndarray (k, 2)
            Anchor points in data coordinates, best first.
        priority : int
            Lower is placed first (level labels 0, frequency labels 1).
        group : hashable, optional
            Labels of one group keep a distance of a few label heights from each other.
        texts : sequence of str, optional
            The text at each candidate (a frequency label states the value at its anchor): the anchor is
            chosen first, then the text is the one of that anchor.  Default: the text does not depend on it.
        """
        if texts is not None and len(texts) != len(candidates):
            raise ValueError(f"texts: one per candidate ({len(candidates)}), got {len(texts)}")
        self.entries.append((priority, len(self.entries), text, np.asarray(candidates, float), group,
                             None if texts is None else list(texts)))

    def place(self, renderer):
        """Run the layout with ``renderer`` (called by the hook artist when the axes are drawn).

        Parameters
        ----------
        renderer : RendererBase
        """
        ax = self.ax
        managed = {id(e[2]) for e in self.entries}
        axbox = ax.get_window_extent(renderer)
        occ = _Occupancy(axbox, _line_pixels(ax))
        boxes = []
        for t in ax.texts:  # other texts (annotations, contour labels) are obstacles
            if id(t) not in managed and t.get_visible() and t.get_text():
                boxes.append(t.get_window_extent(renderer).padded(self.PAD))
        leg = ax.get_legend()
        if leg is not None and leg.get_visible():   # a legend inside the axes is an obstacle too
            boxes.append(leg.get_window_extent(renderer).padded(self.PAD))
        group_pts = {}
        to_data = ax.transData.inverted()
        for _, _, text, cands, group, texts in sorted(self.entries, key=lambda e: e[:2]):
            text.set_visible(True)
            text.set_horizontalalignment("left")
            text.set_verticalalignment("bottom")
            text.set_position(tuple(cands[0]))
            disp = ax.transData.transform(cands)
            chosen = None
            size = None
            for k, (px, py) in enumerate(disp):
                if not (np.isfinite(px) and np.isfinite(py)):
                    continue
                if texts is not None:        # the text of this anchor (its width may differ)
                    text.set_text(texts[k])
                    size = None
                if size is None:
                    ext = text.get_window_extent(renderer)
                    size = (ext.width, ext.height)
                w, h = size
                if group is not None and any(np.hypot(px - gx, py - gy) < 4 * h for gx, gy in group_pts.get(group, [])):
                    continue
                for dx, dy in ((3, 3), (3, -3 - h), (-3 - w, 3), (-3 - w, -3 - h)):
                    x0, y0 = px + dx, py + dy
                    x1, y1 = x0 + w, y0 + h
                    if x0 < axbox.x0 + 1 or y0 < axbox.y0 + 1 or x1 > axbox.x1 - 1 or y1 > axbox.y1 - 1:
                        continue
                    p = self.PAD
                    if occ.hits(x0 - p, y0 - p, x1 + p, y1 + p):
                        continue
                    if any(b.x0 < x1 + p and b.x1 > x0 - p and b.y0 < y1 + p and b.y1 > y0 - p for b in boxes):
                        continue
                    chosen = (x0, y0, px, py, k)
                    break
                if chosen:
                    break
            if chosen is None:
                text.set_visible(False)
                text.shimmy_anchor = None
                continue
            x0, y0, px, py, k = chosen
            text.set_position(tuple(to_data.transform((x0, y0))))
            text.shimmy_anchor = tuple(cands[k])   # the curve point the label states (its corner is 3 px off)
            from matplotlib.transforms import Bbox
            boxes.append(Bbox([[x0, y0], [x0 + w, y0 + h]]).padded(self.PAD))
            if group is not None:
                group_pts.setdefault(group, []).append((px, py))


def _candidates(b, x, y, target, n=40):
    """Points of a curve ordered by distance (arc length in box units) from the fraction ``target``."""
    bx = (np.asarray(b.x) - x[1]) / np.ptp(x[1:])
    by = (np.asarray(b.y) - y[1]) / np.ptp(y[1:])
    ok = np.isfinite(bx) & np.isfinite(by)
    step = np.hypot(np.diff(bx), np.diff(by))
    s = np.concatenate([[0.0], np.cumsum(np.where(np.isfinite(step), step, 0.0))])
    if s[-1] < 0.05:
        return None
    fr = s / s[-1]
    idx = np.nonzero(ok)[0]
    idx = idx[np.argsort(np.abs(fr[idx] - target), kind="stable")]
    # thin out: every candidate a little apart along the curve
    picked, last = [], []
    for i in idx:
        if all(abs(s[i] - s[j]) > s[-1] / (3 * n) for j in last):
            picked.append(i)
            last.append(i)
        if len(picked) >= n:
            break
    return np.array(picked, dtype=int)


def _label_positions(b, x, y, n_labels):
    """Indices spread by arc length along a traced curve (in units of the chart box) for frequency labels."""
    bx = (b.x - x[1]) / np.ptp(x[1:])
    by = (b.y - y[1]) / np.ptp(y[1:])
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(bx), np.diff(by)))])
    if s[-1] < 0.05:
        return []
    targets = s[-1] * (np.arange(n_labels) + 0.5) / n_labels
    return sorted({int(np.argmin(np.abs(s - t))) for t in targets})


# ----------------------------------------------------------------------------- curves and labels
def _stable_mask(b, sides):
    """Where a curve bounds a stable region: its own D-subdivision flags, else the map's side counts."""
    flags = getattr(b, "stability", None)
    if flags is None:
        flags = sides
    return None if flags is None else np.asarray(flags, bool)


def draw_curves(ax, curves, values, *, x, y, color="k", linestyle="-", label=None, frequency_labels=True,
                n_labels=3, fmt="{:.2g}", sides=None, marker=None):
    """Draw traced boundaries; write the frequency at a few points along each oscillatory one.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    curves : list of Boundary or DimensionalBoundary
        Curves with ``stability`` flags (D-subdivision) or with ``sides`` flags are drawn solid where they bound
        a stable region and thin dotted where they only separate unstable regions.
    values : callable
        ``values(curve)``: the frequencies written along an oscillatory curve.
    x, y : tuple (name, lo, hi)
        The chart box (label positions are spread by arc length in box units).
    color, linestyle : str
        Line colour and style of the oscillatory boundaries (divergent ones in bold dashes when solid).
    label : str, optional
        Legend label of these curves (a legend handle in the oscillatory style, see :func:`chart_legend`).
    frequency_labels : bool
        Write the frequencies.
    n_labels : int
        Frequency labels per curve (fewer where crowded: :class:`LabelLayout`).
    fmt : str
        Format of a frequency label (with its symbol or unit).
    sides : list of (ndarray of bool or None), optional
        Per curve: True where it bounds a stable region (the map's unstable counts on both sides).
    marker : str, optional
        A level's marker, repeated along its boundaries (:data:`LEVEL_MARKERS`).

    Returns
    -------
    dict
        Which styles were drawn: ``{"divergent": bool, "separating": bool}``.
    """
    drawn = {"divergent": False, "separating": False}
    layout = LabelLayout.of(ax)
    for i, b in enumerate(curves):
        divergent = b.kind == "divergent"
        bold = divergent and linestyle == "-"      # an overlay keeps its own style for every curve
        style = DIVERGENT_STYLE["linestyle"] if bold else linestyle
        width = DIVERGENT_STYLE["linewidth"] if bold else None
        drawn["divergent"] |= bold
        mask = _stable_mask(b, sides[i] if sides is not None else None)
        marks = {} if marker is None else dict(marker=marker, markevery=0.12, markersize=3.6,
                                                markerfacecolor="white", markeredgecolor=color,
                                                markeredgewidth=0.9)
        if np.isfinite(np.asarray(b.y, float)).sum() < 2:
            marks = {}
        if mask is None or mask.all():
            ax.plot(b.x, b.y, color=color, linestyle=style, linewidth=width or 1.3, **marks)
        else:   # solid where the curve bounds a stable region, thin dotted elsewhere
            drawn["separating"] = True
            ax.plot(b.x, b.y, color=color, **SEPARATING_STYLE)
            yb = np.where(mask, b.y, np.nan)
            ax.plot(b.x, yb, color=color, linestyle=style, linewidth=width or 1.6,
                    **(marks if np.isfinite(yb).sum() > 1 else {}))   # markevery needs finite points
        if b.kind == "oscillatory" and frequency_labels:
            freq = np.asarray(values(b), float)
            for r in range(n_labels):
                idx = _candidates(b, x, y, (r + 0.5) / n_labels)
                if idx is None:
                    break
                idx = idx[np.isfinite(freq[idx])]
                if not len(idx):
                    break
                # the layout picks the anchor (a traced point); the text is the frequency at that point
                texts = [fmt.format(freq[j]) for j in idx]
                t = ax.text(b.x[idx[0]], b.y[idx[0]], texts[0], fontsize=7, color=color)
                t.shimmy_curve = b
                layout.add(t, np.column_stack([np.asarray(b.x)[idx], np.asarray(b.y)[idx]]), priority=1,
                           group=("freq", id(ax), id(b)), texts=texts)
    if label:
        _handles(ax)[label] = dict(color=color, linestyle=linestyle, linewidth=1.3)
    return drawn


def draw_level_label(ax, curves, text, color, frequency_labels):
    """Write a level's value beside the longest of its (oscillatory) boundaries, where it is free.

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
        Whether frequency labels are written too (the level label is placed before them).
    """
    if not curves:
        return
    osc = [c for c in curves if c.kind == "oscillatory"] or curves
    b = max(osc, key=len)
    box_x = ("x", float(np.nanmin(b.x)), float(np.nanmax(b.x)) + 1e-12)
    box_y = ("y", float(np.nanmin(b.y)), float(np.nanmax(b.y)) + 1e-12)
    idx = _candidates(b, box_x, box_y, 0.5, n=60)
    if idx is None:
        idx = np.array([len(b) // 2])
    j = idx[0]
    t = ax.text(b.x[j], b.y[j], text, fontsize=8, color=color, fontweight="bold")
    LabelLayout.of(ax).add(t, np.column_stack([np.asarray(b.x)[idx], np.asarray(b.y)[idx]]), priority=0)


# ----------------------------------------------------------------------------- legend
def _handles(ax):
    h = getattr(ax, "_shimmy_handles", None)
    if h is None:
        h = {}
        ax._shimmy_handles = h
    return h


def chart_legend(ax, **kwargs):
    """(Re)draw the chart's legend from the handles its maps registered: levels (colour), models (line style),
    the divergent and the separating line styles; plus labelled artists drawn by the caller.

    Placed outside the axes on the right by default (it then never covers a curve or a label).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    **kwargs
        Passed to ``ax.legend`` (e.g. ``loc``, ``fontsize``, ``bbox_to_anchor``, ``ncol``).

    Returns
    -------
    matplotlib.legend.Legend or None
    """
    from matplotlib.lines import Line2D

    handles, labels = [], []
    for lab, style in _handles(ax).items():
        handles.append(style if not isinstance(style, dict) else Line2D([], [], **style))
        labels.append(lab)
    own_h, own_l = ax.get_legend_handles_labels()
    for h, lab in zip(own_h, own_l):
        if lab not in labels:
            handles.append(h)
            labels.append(lab)
    if not handles:
        return None
    opts = dict(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7, borderaxespad=0.0, frameon=False)
    opts.update(kwargs)
    return ax.legend(handles, labels, **opts)


# ----------------------------------------------------------------------------- a whole map
def draw_map(result, ax=None, *, shade_areas=None, color=None, linestyle="-", label=None, frequency_labels=True,
             frequency=None, n_labels=3, level_labels=True, legend=True):
    """Draw a :class:`~shimmy_sym.plotting.maps.StabilityMap` level by level; return the Axes.

    Parameters
    ----------
    result : StabilityMap
    ax, shade_areas, color, linestyle, label, frequency_labels, frequency, n_labels, level_labels, legend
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
    n = len(result.levels)
    colors = level_colors(n) if color is None else [color] * n
    alpha = 0.35 if n == 1 else max(0.08, 0.5 / n)
    found = getattr(ax, "boundaries", {})
    fmt = result.frequency_formats[frequency]
    drawn = {"divergent": False, "separating": False}
    handles = _handles(ax)
    shaded = {"oscillatory": 0, "divergent": 0, "two_modes": 0}   # levels that shaded each kind of area
    levels_coded = n > 1 and color is None              # colour + marker per level, hatched areas
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    real_levels = []
    modes_at = result.modes_at or [None] * n     # the counts at points: area edges at the crossings
    for i, (level, curves) in enumerate(zip(result.levels, result.curves)):
        hatch = LEVEL_HATCHES[i % len(LEVEL_HATCHES)] if levels_coded else None
        # markers on the solid (first) model's curves only: an overlay in its own line style (another tyre
        # model, Fig. 6.2) keeps the level colours without a second set of markers
        marker = LEVEL_MARKERS[i % len(LEVEL_MARKERS)] if levels_coded and linestyle == "-" else None
        got = {"oscillatory": False}
        if shade_areas:
            got = shade(ax, result.X, result.Y, *result.unstable[i], alpha, color=None if n == 1 else colors[i],
                        hatch=hatch, divergent=n == 1, modes=modes_at[i])
            shaded = {k: shaded[k] + got[k] for k in shaded}
            real_levels.append(result.unstable[i][1] > 0)
        found[level] = curves
        sides = result.sides[i] if result.sides is not None else None
        d = draw_curves(ax, curves, lambda b: result.frequencies(b, frequency), x=result.x, y=result.y,
                        color=colors[i], linestyle=linestyle, label=None, frequency_labels=frequency_labels,
                        n_labels=n_labels, fmt=fmt, sides=sides, marker=marker)
        drawn = {k: drawn[k] or d[k] for k in drawn}
        if result.swept:
            if levels_coded:    # the level's line (colour, marker) over its hatched area, if it has one
                line = Line2D([], [], color=colors[i], linestyle="-", linewidth=2.0, marker=marker, markersize=5,
                              markerfacecolor="white", markeredgecolor=colors[i], markeredgewidth=1.0)
                area = Patch(facecolor="none", edgecolor=colors[i], hatch=hatch, linewidth=0)
                handles.setdefault(result.legend_labels[i], (line, area) if got["oscillatory"] else line)
            elif color is None:
                handles.setdefault(result.legend_labels[i], dict(color=colors[i], linestyle="-", linewidth=2.0))
            if level_labels:
                draw_level_label(ax, curves, result.level_labels[i], colors[i], frequency_labels)
    divergent_label = DIVERGENT_AREA_LABEL
    if shade_areas and n > 1 and shaded["divergent"]:   # one red area for all levels (no stacked tints)
        union = np.any(real_levels, axis=0)
        fill_area(ax, result.X, result.Y, union, DIVERGENT_COLOR, 0.35, None if None in modes_at else (
            lambda x, y: np.any([m(x, y)[1] > 0 for m in modes_at], axis=0)))
        if not all(np.array_equal(r, union) for r in real_levels):
            divergent_label = DIVERGENT_SOME_LABEL
    if label:
        handles[label] = dict(color="0.3" if color is None and n > 1 else (color or "k"), linestyle=linestyle,
                              linewidth=1.3)
    if drawn["divergent"]:
        handles.setdefault(DIVERGENT_LABEL, dict(color="0.3", **DIVERGENT_STYLE))
    if drawn["separating"]:
        handles.setdefault(SEPARATING_LABEL, dict(color="0.3", **SEPARATING_STYLE))
    # the shaded areas are named too (a red area is read, not guessed); several levels hatch their oscillatory
    # areas in the level's colour, named by the level's entry (line and hatch).
    if shaded["oscillatory"] and n == 1:
        handles.setdefault(OSCILLATORY_AREA_LABEL, Patch(facecolor=OSCILLATORY_COLOR, alpha=alpha))
    if shaded["two_modes"] and n == 1:        # the darker layer: its own entry, as dark as drawn
        handles.setdefault(TWO_MODES_AREA_LABEL, Patch(facecolor=OSCILLATORY_COLOR, alpha=1 - (1 - alpha) ** 2))
    if shaded["oscillatory"] and n > 1 and not levels_coded:
        handles.setdefault(OSCILLATORY_AREA_LABEL + ", tinted per level", Patch(facecolor=colors[0], alpha=alpha))
    if shaded["divergent"]:
        handles.setdefault(divergent_label, Patch(facecolor=DIVERGENT_COLOR, alpha=alpha if n == 1 else 0.35))
    ax.boundaries = found
    record_map(ax, getattr(result.model, "key", str(result.model)), result.drawn_values(),
               axes=(result.x[0], result.y[0]))
    ax.set_xlim(result.x[1], result.x[2])
    ax.set_ylim(result.y[1], result.y[2])
    ax.set_xlabel(result.x_label)
    ax.set_ylabel(result.y_label)
    if legend and handles:
        chart_legend(ax)
    return ax
