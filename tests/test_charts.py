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
    # path frequencies along the oscillatory curves, each saying which frequency it is
    prefix = r"$\underline{\omega}_s$="
    assert labels and all(s.startswith(prefix) and float(s[len(prefix):]) > 0 for s in labels)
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


def test_stability_map_computes_without_drawing_and_plots_like_the_chart():
    """ss.stability_map returns the computation; .plot() draws it; stability_chart is map + plot."""
    import subprocess
    import sys
    code = ("import sys, shimmy_sym as ss; sm = ss.stability_map(ss.model('trailing_wheel'), x=('V', 0.05, 20), "
            "y=('e', -1, 5), k=[0, 0.2], resolution=20); assert 'matplotlib' not in sys.modules, 'matplotlib'; "
            "print(type(sm).__name__, sm.levels, sm.unstable[0][0].shape)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.split()[0] == "StabilityMap"
    m = ss.model("trailing_wheel")
    box = dict(x=("V", 0.05, 20), y=("e", -1, 5))
    sm = ss.stability_map(m, **box, k=[0, 0.2], resolution=30)
    assert isinstance(sm, ss.StabilityMap)
    assert sm.swept == "k" and sm.levels == [0.0, 0.2] and sm.x == ("V", 0.05, 20.0)
    assert len(sm.unstable) == 2 and sm.unstable[0][0].shape == (30, 30) == sm.X.shape
    assert sm.unstable[0][0].max() > 0 and sm.unstable[0][1].max() > 0       # oscillatory and divergent
    assert set(sm.boundaries) == {0.0, 0.2} and all(len(c) for c in sm.curves)
    assert sm.level_labels[1] == r"$\underline{k}=0.2$" and sm.x_label.startswith(r"$\underline{V}$")
    osc = next(b for b in sm.curves[0] if b.kind == "oscillatory")
    assert np.array_equal(sm.frequencies(osc), osc.omega_s) and np.array_equal(sm.frequencies(osc, "time"), osc.omega)
    ax = sm.plot()
    assert isinstance(ax, matplotlib.axes.Axes) and set(ax.boundaries) == {0.0, 0.2}
    chart = ss.stability_chart(m, **box, k=[0, 0.2], resolution=30)
    assert set(chart.boundaries) == {0.0, 0.2}
    for level in (0.0, 0.2):   # the chart is the same map drawn: same curves, same artists
        assert [len(b) for b in chart.boundaries[level]] == [len(b) for b in ax.boundaries[level]]
    assert len(chart.lines) == len(ax.lines) and len(chart.texts) == len(ax.texts)
    assert len(chart.collections) == len(ax.collections)
    unshaded = ss.stability_map(m, **box, k=0.2, shade=False)
    assert unshaded.unstable is None and unshaded.swept is None and unshaded.levels == [None]
    with pytest.raises(ValueError, match="without the shading grid"):
        unshaded.plot(shade=True)
    assert not unshaded.plot().collections
    plt.close("all")


def test_dimensional_chart_is_the_si_map_drawn():
    from shimmy_sym.plotting.maps import dimensional_map
    from pathlib import Path
    _, params = ss.load_parameters(Path(__file__).resolve().parent.parent / "examples" / "caster_wheel.toml")
    sm = dimensional_map(params, "trailing_wheel", x=("V", "5 km/h", "150 km/h"), y=("e", -0.1, 0.5), resolution=20,
                         k=[20, 60])
    assert sm.units == "SI" and sm.x[1] == pytest.approx(5 / 3.6) and sm.x_label == "$V$ [m/s]"
    assert sm.swept == "k" and len(sm.unstable) == 2
    osc = [b for c in sm.curves for b in c if b.kind == "oscillatory"]
    assert osc and np.array_equal(sm.frequencies(osc[0]), osc[0].frequency)
    assert sm.frequency_formats["time"].endswith("Hz")
    plt.close(sm.plot().figure)
