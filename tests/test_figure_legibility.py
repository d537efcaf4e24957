"""Figures are read, not decoded: labels never collide, every level has its colour and legend entry, every
frequency label and axis says its unit, and the gallery figures build without warnings."""
import itertools
import warnings
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import shimmy_sym as ss  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent


def _texts(fig):
    """Visible, non-empty texts of the figure's axes (labels, annotations, contour labels) and legends."""
    out = []
    for ax in fig.axes:
        out += [t for t in ax.texts if t.get_visible() and t.get_text().strip()]
        leg = ax.get_legend()
        if leg is not None:
            out += [t for t in leg.get_texts() if t.get_visible() and t.get_text().strip()]
    return out


def overlapping_texts(fig):
    """Pairs of texts whose window boxes overlap, after drawing the figure."""
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    boxes = [(t.get_text(), t.get_window_extent(r)) for t in _texts(fig)]
    return [(a, b) for (a, ba), (b, bb) in itertools.combinations(boxes, 2) if ba.overlaps(bb)]


def readme_chart():
    yl = ss.model("yaw_lateral")
    return ss.stability_chart(yl, x=("V", 0.2, 30), y=("e", -1, 6), beta=0.2, c_y=[1, 2, 4, 8], k=0.25, kappa=1.0,
                              frequency="time")


def test_readme_chart_labels_do_not_overlap():
    ax = readme_chart()
    assert overlapping_texts(ax.figure) == []
    shown = [t.get_text() for t in ax.texts if t.get_visible()]
    assert sum(s.startswith(r"$\underline{\omega}$=") for s in shown) >= 4   # frequencies still written
    plt.close(ax.figure)


def test_readme_chart_levels_have_their_colours_and_legend():
    ax = readme_chart()
    leg = ax.get_legend()
    labels = [t.get_text() for t in leg.get_texts()]
    for v in (1, 2, 4, 8):
        assert rf"$\underline{{c}}_{{y}}$ = ${v}$ [-]" in labels
    colors = {matplotlib.colors.to_hex(h.get_color()) for h, lab in zip(leg.legend_handles, labels)
              if lab.startswith(r"$\underline{c}")}
    assert len(colors) == 4 and "#000000" not in colors
    # the c_y = 1 curve crossing the divergent area only separates unstable regions: dotted, with its entry
    assert "separates unstable regions only" in labels and "divergent boundary" in labels
    styles = {lab: h.get_linestyle() for h, lab in zip(leg.legend_handles, labels)}
    widths = {lab: h.get_linewidth() for h, lab in zip(leg.legend_handles, labels)}
    assert styles["separates unstable regions only"] == ":" and styles["divergent boundary"] == "--"
    assert widths["divergent boundary"] >= 2.0 > widths["separates unstable regions only"]   # bold dashes
    plt.close(ax.figure)


def test_shaded_areas_are_named_in_the_legend():
    """A red (divergent) area has its own legend entry in its colour, drawn once for all levels (Fig. 6.7: four
    levels, one red area at alpha 0.35, not four stacked tints); a one-level chart names its grey oscillatory
    area too; the hard band of the criticality overlay is not the red of a divergent area."""
    from shimmy_sym.plotting.criticality import HARD_STYLE
    from shimmy_sym.plotting.draw import (DIVERGENT_AREA_LABEL, DIVERGENT_COLOR, OSCILLATORY_AREA_LABEL,
                                          OSCILLATORY_COLOR)
    ax = readme_chart()
    leg = ax.get_legend()
    entries = dict(zip([t.get_text() for t in leg.get_texts()], leg.legend_handles))
    patch = entries[DIVERGENT_AREA_LABEL]
    assert matplotlib.colors.to_hex(patch.get_facecolor()) == DIVERGENT_COLOR
    assert patch.get_alpha() == pytest.approx(0.35)
    reds = [c for c in ax.collections if getattr(c, "get_facecolor", None) is not None and len(c.get_facecolor())
            and matplotlib.colors.to_hex(c.get_facecolor()[0]) == DIVERGENT_COLOR]
    assert len(reds) == 1                                  # one red area, not one per level
    assert OSCILLATORY_AREA_LABEL not in entries          # several levels: the level colours name those areas
    plt.close(ax.figure)
    one = ss.stability_chart(ss.model("yaw_lateral"), x=("V", 0.2, 30), y=("e", -1, 6), beta=0.2, c_y=2, k=0.25,
                             kappa=1.0, resolution=40)
    labels = [t.get_text() for t in one.get_legend().get_texts()]
    assert OSCILLATORY_AREA_LABEL in labels and DIVERGENT_AREA_LABEL in labels
    plt.close(one.figure)
    stable_only = ss.stability_chart(ss.model("trailing_wheel"), x=("V", 1, 2), y=("e", 1.0, 1.2), k=0.3,
                                     resolution=20)
    legend = stable_only.get_legend()
    assert legend is None or DIVERGENT_AREA_LABEL not in [t.get_text() for t in legend.get_texts()]
    plt.close(stable_only.figure)
    assert matplotlib.colors.to_hex(HARD_STYLE["color"]) != DIVERGENT_COLOR
    assert matplotlib.colors.to_hex(HARD_STYLE["color"]) != OSCILLATORY_COLOR


def test_one_formatter_for_level_values():
    from shimmy_sym.plotting.maps import format_levels
    assert format_levels([0, 0.1, 0.25]) == ["0", "0.1", "0.25"]
    big = format_levels([3e5, 1e6])
    assert big == [r"300\times10^{3}", r"1\times10^{6}"]


def test_separating_flags_of_a_polynomial_map():
    """Curves inside the divergent area (6.7) are flagged as separating by the counts on both sides."""
    sm = ss.stability_map(ss.model("yaw_lateral"), x=("V", 0.2, 30), y=("e", -1, 6), beta=0.2, c_y=1, k=0.25,
                          kappa=1.0, shade=False)
    flags = [(b, s) for b, s in zip(sm.curves[0], sm.sides[0]) if s is not None]
    inside = [(b.y[~s]) for b, s in flags if (~s).any()]
    assert inside and all(np.all(y < -0.5 + 1e-6) for y in inside)      # only below e = -t (divergent)
    assert all(s.any() for _, s in flags)                                 # every curve bounds a stable region


def _dimensional(**kw):
    _, params = ss.load_parameters(ROOT / "examples" / "caster_wheel.toml")
    return ss.dimensional_chart(params, "trailing_wheel", x=("V", "5 km/h", "150 km/h"), y=("e", -0.1, 0.5),
                                resolution=20, **kw)


@pytest.mark.parametrize("speed_unit, frequency_unit", [("km/h", "Hz"), ("m/s", "rad/s")])
def test_dimensional_chart_units(speed_unit, frequency_unit):
    ax = _dimensional(speed_unit=speed_unit, frequency_unit=frequency_unit)
    assert ax.get_xlabel() == f"$V$ [{speed_unit}]" and ax.get_ylabel() == "$e$ [m]"
    lo, hi = ax.get_xlim()
    factor = 3.6 if speed_unit == "km/h" else 1.0
    assert lo == pytest.approx(5 / 3.6 * factor) and hi == pytest.approx(150 / 3.6 * factor)
    curves = [b for c in ax.boundaries.values() for b in c]
    assert max(np.nanmax(b.x) for b in curves) <= hi + 1e-9 and max(np.nanmax(b.x) for b in curves) > 0.5 * hi
    labels = [t.get_text() for t in ax.texts]
    assert labels and all(s.endswith(" " + frequency_unit) for s in labels)
    assert overlapping_texts(ax.figure) == []
    plt.close(ax.figure)


def test_dimensional_chart_is_exported_and_checks_units():
    from shimmy_sym.plotting.charts import dimensional_chart, unit_options
    assert ss.dimensional_chart is dimensional_chart
    with pytest.raises(ValueError, match="speed_unit"):
        _dimensional(speed_unit="furlong/h")
    with pytest.raises(ValueError, match="frequency_unit"):
        _dimensional(frequency_unit="rpm")
    import argparse
    assert unit_options(argparse.Namespace(speed_unit="km/h", frequency_unit=None)) == {"speed_unit": "km/h"}


@pytest.mark.slow
@pytest.mark.parametrize("number", ["6.2", "6.3", "6.7"])
def test_gallery_figure_labels_do_not_overlap(number):
    from book.gallery import FIGURES
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        res = FIGURES[number]()
    assert overlapping_texts(res.figure) == [], number
    plt.close(res.figure)


@pytest.mark.slow
def test_gallery_figures_build_without_warnings(tmp_path):
    from book.gallery import build
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        results = build(["6.4", "6.8", "6.9", "6.10", "6.20"], tmp_path, quiet=True)
    assert all(r.checks for r in results)
    for r in results:
        assert (tmp_path / f"fig_{r.number.replace('.', '_')}.png").is_file()


# ----------------------------------------------------------------------------- levels a reader can decode
def _lightness(color):
    """CIE L* (0 black ... 100 white) of a colour: sRGB linearised, relative luminance Y (BT.709 weights),
    L* = 116 f(Y) - 16 -- what a greyscale print keeps of it."""
    rgb = np.asarray(matplotlib.colors.to_rgb(color))
    lin = np.where(rgb <= 0.04045, rgb / 12.92, ((rgb + 0.055) / 1.055) ** 2.4)
    Y = float(lin @ [0.2126, 0.7152, 0.0722])
    f = Y ** (1 / 3) if Y > (6 / 29) ** 3 else Y / (3 * (6 / 29) ** 2) + 4 / 29
    return 116 * f - 16


@pytest.mark.parametrize("n", [2, 4, 7, 10])
def test_level_colours_separate_in_greyscale(n):
    """Level colours come from a perceptually ordered map (viridis): their luminance increases monotonically,
    so a greyscale print still orders and separates them (each step at least 5 units of CIE L*, for up to
    ten levels), and each level has its own marker shape as the second channel."""
    from shimmy_sym.plotting.draw import LEVEL_HATCHES, LEVEL_MARKERS, level_colors
    lum = [_lightness(c) for c in level_colors(n)]
    assert np.all(np.diff(lum) > 5.0), lum
    assert len(set(LEVEL_MARKERS[:n])) == n and len(set(LEVEL_HATCHES[:n])) == n


def test_every_level_and_shaded_area_is_in_the_legend():
    """A multi-level chart: one legend entry per level with its own colour, marker and (where it has an
    oscillatory area) the hatch of that area as drawn; the drawn hatch bands are those of the legend; the
    legend entries' greyscale luminances differ; no tinted oscillatory fill is stacked."""
    from shimmy_sym.plotting.draw import LEVEL_HATCHES, LEVEL_MARKERS, level_colors
    ax = ss.stability_chart(ss.model("trailing_wheel"), x=("V", 0.05, 20), y=("e", -2, 5), c_psi=1,
                            k=[0, 0.1, 0.2, 0.3], resolution=60, frequency_labels=False)
    leg = ax.get_legend()
    handles = ax._shimmy_handles
    colors = level_colors(4)
    bands = [c for c in ax.collections if getattr(c, "shimmy_band", False)]
    assert sorted(c.hatches[0] for c in bands) == sorted(LEVEL_HATCHES[:4])
    for i, k in enumerate(["0", "0.1", "0.2", "0.3"]):
        label = rf"$\underline{{k}}$ = ${k}$ [-]"
        assert label in [t.get_text() for t in leg.get_texts()]
        line, area = handles[label]
        assert matplotlib.colors.to_hex(line.get_color()) == colors[i] and line.get_marker() == LEVEL_MARKERS[i]
        assert area.get_hatch() == LEVEL_HATCHES[i]
        band = next(c for c in bands if c.hatches[0] == LEVEL_HATCHES[i])
        assert matplotlib.colors.to_hex(band.get_hatchcolor()) == colors[i]
    lum = sorted(_lightness(c) for c in colors)
    assert min(np.diff(lum)) > 5.0
    fills = [c for c in ax.collections if getattr(c, "filled", False) and not getattr(c, "shimmy_band", False)]
    assert all(matplotlib.colors.to_hex(c.get_facecolor()[0]) == "#d62728" for c in fills if len(c.get_facecolor()))
    plt.close(ax.figure)


def test_divergent_boundary_and_a_dashed_overlay_model_look_different():
    """Issue 24, item 2: on Fig. 6.2 the 'divergent boundary' and the dashed 'straight tangent' legend handles
    were identical.  The divergent boundary is drawn in bold dashes; an overlay keeps its own thin style."""
    box = dict(x=("V", 0.05, 20), y=("e", -1, 5))
    ax = ss.stability_chart(ss.model("trailing_wheel", "single_point"), k=[0.1, 0.3], resolution=30,
                            frequency_labels=False, label="single point", **box)
    ss.stability_chart(ss.model("trailing_wheel"), ax=ax, k=[0.1, 0.3], shade=False, linestyle="--",
                       frequency_labels=False, label="straight tangent", **box)
    leg = ax.get_legend()
    handles = {t.get_text(): h for h, t in zip(leg.legend_handles, leg.get_texts())}
    div, st = handles["divergent boundary"], handles["straight tangent"]
    assert div.get_linewidth() - st.get_linewidth() >= 0.8
    # and as drawn: the overlay's curve along e = -t keeps the overlay's width, the base's is bold
    widths = sorted({round(ln.get_linewidth(), 2) for ln in ax.lines
                     if len(ln.get_ydata()) > 2 and np.allclose(np.asarray(ln.get_ydata(), float), -0.5)})
    assert widths[0] < 2.0 <= widths[-1], widths
    plt.close(ax.figure)
