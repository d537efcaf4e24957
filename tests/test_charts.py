"""ss.stability_chart: shading, overlays of levels, frequency labels, bad input."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import shimmy_sym as ss  # noqa: E402
from shimmy_sym.plotting.charts import DIVERGENT_COLOR, OSCILLATORY_COLOR  # noqa: E402


def _fill_colors(ax):
    return {matplotlib.colors.to_hex(c.get_facecolor()[0]) for c in ax.collections
            if hasattr(c, "get_facecolor") and len(c.get_facecolor())}


def test_chart_shades_both_kinds_and_draws_traced_curves():
    m = ss.model("trailing_wheel")
    ax = ss.stability_chart(m, x=("V", 0.05, 20), y=("e", -1, 5), k=0.2, resolution=60)
    assert isinstance(ax, matplotlib.axes.Axes)
    colors = _fill_colors(ax)
    assert OSCILLATORY_COLOR in colors and DIVERGENT_COLOR in colors
    curves = ax.boundaries[None]
    assert len(ax.lines) == len(curves) == 3
    labels = [t.get_text() for t in ax.texts]
    assert labels and all(float(s) > 0 for s in labels)  # path frequencies along the oscillatory curves
    assert ax.get_xlabel().startswith("$\\underline{V}$")
    plt.close(ax.figure)


def test_levels_overlay_on_one_axes():
    m = ss.model("trailing_wheel")
    fig, ax = plt.subplots()
    ss.stability_chart(m, x=("V", 0.05, 20), y=("e", -1, 5), ax=ax, k=[0, 0.2, 0.4], resolution=40)
    ss.stability_chart(ss.model("trailing_wheel", "single_point"), x=("V", 0.05, 20), y=("e", -1, 5), ax=ax,
                       k=[0.2], shade=False, color="C0", frequency_labels=False, resolution=40)
    assert set(ax.boundaries) == {0.0, 0.2, 0.4}  # the single point overlay replaced level 0.2's entry
    assert any("underline{k}=0.4" in t.get_text() for t in ax.texts)
    plt.close(fig)


def test_damping_shrinks_the_shaded_area():
    """Fig. 6.2: damping reduces the size of the unstable area."""
    m = ss.model("trailing_wheel")
    V, e = np.meshgrid(np.linspace(0.05, 20, 80), np.linspace(-0.4, 5, 80))
    areas = [np.mean(~m.is_stable(V=V, e=e, k=k)) for k in (0, 0.2, 0.4)]
    assert areas[0] > areas[1] > areas[2] > 0


@pytest.mark.parametrize("kwargs, match", [
    (dict(k=[0, 0.1], kappa=[0, 0.3]), "only one parameter"),
    (dict(k=[]), "empty list"),
    (dict(frequency="wavelength"), "frequency must be"),
    (dict(resolution=1), "resolution"),
    (dict(e=0.0), "given twice"),
])
def test_bad_chart_requests(kwargs, match):
    with pytest.raises(ValueError, match=match):
        ss.stability_chart(ss.model("trailing_wheel"), x=("V", 0.05, 20), y=("e", -1, 5), **kwargs)
