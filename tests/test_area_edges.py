"""Area edges at the crossing points, not on the grid's staircase (issue 24, item 6).

Oracles independent of the bisection: an analytic circle, and the boundaries traced by continuation of
the Hurwitz conditions (:func:`~shimmy_sym.stability.tracing.trace`), which never look at the shading grid.
"""
import re
from pathlib import Path

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import shimmy_sym as ss  # noqa: E402
from shimmy_sym.plotting.edges import refine_edges  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent


def _vertices(cs):
    return np.concatenate([p.vertices for p in cs.get_paths() if len(p.vertices)])


@pytest.mark.parametrize("kind", ["contourf", "contour"])
def test_circle_edges_land_on_the_circle(kind):
    """A disc of radius 0.6 on a 21 x 17 grid: half-way vertices are up to 0.05 off, refined ones within 2^-8 of
    an edge (at most 0.125 / 256 on the longer edges)."""
    X, Y = np.meshgrid(np.linspace(-1, 1, 21), np.linspace(-1, 1, 17))

    def inside(x, y):
        return x ** 2 + y ** 2 < 0.36

    mask = inside(X, Y)
    fig, ax = plt.subplots()
    cs = (ax.contourf(X, Y, mask.astype(float), levels=[0.5, 1.5]) if kind == "contourf"
          else ax.contour(X, Y, mask.astype(float), levels=[0.5]))
    before = np.abs(np.hypot(*_vertices(cs).T) - 0.6).max()
    moved = refine_edges(cs, X, Y, mask, inside)
    after = np.abs(np.hypot(*_vertices(cs).T) - 0.6).max()
    plt.close(fig)
    assert before > 0.01
    assert moved > 30
    assert after < 0.125 / 256 + 1e-12


def _distance_to_curves(points, curves, box):
    (_, x0, x1), (_, y0, y1) = box
    scale = np.array([x1 - x0, y1 - y0])
    dense = []
    for b in curves:
        xy = np.column_stack([b.x, b.y]) / scale
        t = np.linspace(0, 1, 20)[:-1]
        seg = xy[:-1, None, :] + (xy[1:] - xy[:-1])[:, None, :] * t[None, :, None]
        dense.append(np.concatenate([seg.reshape(-1, 2), xy[-1:]]))
    dense = np.concatenate(dense)
    from scipy.spatial import cKDTree
    return cKDTree(dense).query(points / scale)[0]


def test_chart_shading_follows_the_traced_boundary():
    """The trailing wheel's grey area on a 40 x 40 grid: every edge vertex inside the box lies on a traced
    boundary to 0.3 % of the box (the grid cell is 2.6 %); without the refinement they lie up to half a cell
    off (the test's own check that it can fail).  The box starts at V = 0.2: below V = 0.114 the unstable
    pair turns into two unstable real roots (Fig. 6.2c's red strip), an area edge that is no boundary."""
    box = dict(x=("V", 0.2, 20.0), y=("e", -1.0, 5.0))
    m = ss.model("trailing_wheel")
    sm = ss.stability_map(m, **box, k=0.1, resolution=40)
    curves = ss.trace(m, **box, k=0.1)
    dist = {}
    for refine in (True, False):
        if not refine:
            sm.modes_at = None
        fig, ax = plt.subplots()
        sm.plot(ax, frequency_labels=False, legend=False)
        grey = [c for c in ax.collections if hasattr(c, "levels") and c.get_paths()]
        v = np.concatenate([_vertices(c) for c in grey])
        inner = ((v[:, 0] > 0.2 + 1e-9) & (v[:, 0] < 20 - 1e-9) & (v[:, 1] > -1 + 1e-9) & (v[:, 1] < 5 - 1e-9))
        X, Y = sm.X, sm.Y
        on_node = np.isin(v[:, 0], X[0]) & np.isin(v[:, 1], Y[:, 0])
        dist[refine] = _distance_to_curves(v[inner & ~on_node], curves, (box["x"], box["y"]))
        plt.close(fig)
    assert dist[True].size > 50
    assert dist[True].max() < 3e-3, dist[True].max()
    assert dist[False].max() > 5e-3


def test_refine_edges_refuses_bad_input():
    X, Y = np.meshgrid(np.linspace(0, 1, 5), np.linspace(0, 1, 5))
    fig, ax = plt.subplots()
    mask = X > 0.5
    cs = ax.contourf(X, Y, mask.astype(float), levels=[0.5, 1.5])
    with pytest.raises(ValueError, match="iterations"):
        refine_edges(cs, X, Y, mask, lambda x, y: x > 0.5, iterations=0)
    with pytest.raises(ValueError, match="rectilinear"):
        refine_edges(cs, X + 0.1 * Y, Y, mask, lambda x, y: x > 0.5)
    with pytest.raises(ValueError, match="shape"):
        refine_edges(cs, X, Y, mask[:-1], lambda x, y: x > 0.5)
    plt.close(fig)


def test_a_point_the_verdict_refuses_stays_unrefined():
    """A verdict that raises ValueError at some points: the others still move, those stay in their bracket."""
    X, Y = np.meshgrid(np.linspace(-1, 1, 11), np.linspace(-1, 1, 11))
    mask = X > 0.33

    def inside(x, y):
        if np.any(y > 0.5):
            raise ValueError("undefined here")
        return x > 0.33

    fig, ax = plt.subplots()
    cs = ax.contourf(X, Y, mask.astype(float), levels=[0.5, 1.5])
    refine_edges(cs, X, Y, mask, inside)
    v = _vertices(cs)
    crossing = v[(v[:, 0] > 0.2) & (v[:, 0] < 0.4)]
    low, high = crossing[crossing[:, 1] <= 0.5], crossing[crossing[:, 1] > 0.5]
    assert np.allclose(low[:, 0], 0.33, atol=0.2 / 128)
    assert np.allclose(high[:, 0], 0.3)        # half way between the nodes 0.2 and 0.4: not moved
    plt.close(fig)


@pytest.mark.parametrize("number", ["6.8", "6.6m", "6.7m", "6.8m", "6.2b"])
def test_gallery_areas_are_vector_areas(number):
    """The committed gallery SVGs of the staircase figures hold no raster image (no pcolormesh cells)."""
    svg = (ROOT / "docs" / "figures" / f"fig_{number.replace('.', '_')}.svg").read_text()
    assert not re.search(r"<image\b", svg)


def test_a_chart_records_what_it_is_drawn_at():
    """Text about a figure is generated from the data it is drawn from (issue 24, item 4): every map drawn
    records its model, the levels, the fixed values, the model's defaults (the book's a = 1, sigma = 3,
    t = 0.5) and the axes on its Axes; the gallery's Drawn line is made from that record."""
    from book.common import drawn_parameters
    m = ss.model("trailing_wheel")
    ax = ss.stability_chart(m, x=("V", 0.05, 20), y=("e", -1, 5), k=[0.1, 0.3], c_psi=1, resolution=20,
                            frequency_labels=False)
    rec = ax.shimmy_maps[-1]
    v = rec["values"]
    assert rec["model"] == m.key and set(rec["axes"]) == {"V", "e"}
    assert v["k"] == [0.1, 0.3] and v["c_psi"] == [1.0] and v["V"] == [0.05, 20.0] and v["e"] == [-1.0, 5.0]
    assert (v["a"], v["sigma"], v["t"], v["kappa"]) == ([1.0], [3.0], [0.5], [0.0])
    text = drawn_parameters(ax.figure)
    assert "k = 0.1, 0.3" in text and "c_psi = 1" in text and "kappa* = 0" in text and "V = 0.05 ... 20" in text
    plt.close(ax.figure)
