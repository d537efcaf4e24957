"""A tyre file's load and pressure as axes of a dimensional chart (issue 25, item 3).

The chart traces its boundaries in the (load, V) / (pressure, V) plane with every point mapped through the
tyre file (a, sigma, t, C_Falpha from ``TirFile.linear`` at that load and pressure) and shades the verdict
(the unstable-root count) on a grid mapped the same way.  Oracle: ``ss.critical_speed(..., si=P, load=...)``,
a speed scan of the Hurwitz verdict at each load refined by Illinois iteration on the crossing condition
(shimmy_sym/sweeps.py ``_critical_speed_si``), which maps the tyre through its own path and uses neither the
tracer, its plane transform nor the chart's root counting.  The tyre's MF evaluation itself is shared (it is
checked on its own in tests/test_tir.py).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import shimmy_sym as ss
from shimmy_sym.plotting.maps import dimensional_map
from shimmy_sym.dimensional import trace_dimensional

ROOT = Path(__file__).resolve().parent.parent
CASE = ROOT / "examples" / "caster_wheel_tyre.toml"       # a [tir] set: the 205/55 R16 file at 4 kN, 2.3 bar
PLAIN = ROOT / "examples" / "caster_wheel.toml"           # no [tir]
KMH = 3.6
V_RANGE = ("V", "5 km/h", "250 km/h")
#: relative agreement of a traced boundary's speed with the critical-speed scan: ``Boundary.crossings`` refines
#: the crossing by Newton on H_{n-1} = 0 through the chart's tyre mapping and the scan by Illinois iteration to
#: 1e-14 relative, so both are roots of the same condition to rounding (measured <= 2e-15); 1e-9 leaves room for
#: Newton's stopping rule, not for a different root or a tyre evaluated at the wrong load
TRACE_RTOL = 1e-9


@pytest.fixture(scope="module")
def params():
    return ss.load_parameters(CASE)[1]


@pytest.fixture(scope="module")
def model():
    return ss.model("trailing_wheel", "straight_tangent")


def _crossings(curves, name, value):
    return np.sort(np.concatenate([b.crossings(name, value) for b in curves if b.kind == "oscillatory"]))


def _interior_ends(cs, i):
    """The ends of the unstable speed intervals at point i that are crossings (not the scan range's ends)."""
    lo, hi = cs.V[0], cs.V[1]
    ends = np.asarray(cs.ranges[i], dtype=float).ravel()
    return np.sort(ends[(ends > lo * (1 + 1e-9)) & (ends < hi * (1 - 1e-9))])


@pytest.mark.parametrize("axis, values, unit", [
    ("load", np.array([2000.0, 3000.0, 4500.0, 6000.0, 7500.0]), 1.0),
    ("pressure", np.array([1.7e5, 2.0e5, 2.5e5, 2.9e5]), 1.0),
])
def test_traced_boundary_speeds_equal_the_critical_speed_scan(params, model, axis, values, unit):
    rng = {"load": ("1 kN", "8 kN"), "pressure": ("1.6 bar", "3 bar")}[axis]
    curves = trace_dimensional(params, model, x=(axis, *rng), y=V_RANGE)
    assert curves and all(b.x_name == axis and b.y_name == "V" for b in curves)
    cs = ss.critical_speed(model, V=(5 / KMH, 250 / KMH), si=params, **{axis: values})
    n_compared = 0
    for i, value in enumerate(values):
        traced = _crossings(curves, axis, value)
        scanned = _interior_ends(cs, i)
        assert traced.size == scanned.size, (axis, value, traced, scanned)
        np.testing.assert_allclose(traced, scanned, rtol=TRACE_RTOL)
        n_compared += traced.size
    assert n_compared >= 4                        # the comparison is not vacuous: boundaries cross these lines
    if axis == "load":                            # a light wheel is stable: no boundary at 2 kN on this set
        assert np.isinf(cs.speed[0]) and cs.status[0] == "stable"


def test_shading_grid_agrees_with_the_scan(params, model):
    """The chart's grid verdict (unstable-mode count mapped through the tyre) against the scan's intervals."""
    sm = dimensional_map(params, model, x=("load", "1 kN", "8 kN"), y=V_RANGE, resolution=25,
                            speed_unit="km/h")
    loads_kn, speeds_kmh = sm.X[0], sm.Y[:, 0]
    pairs, real = sm.unstable[0]
    cs = ss.critical_speed(model, V=(5 / KMH, 250 / KMH, 400), si=params, load=loads_kn * 1e3)
    step = (250 - 5) / (len(speeds_kmh) - 1)
    checked = 0
    for j in range(len(loads_kn)):
        ranges = np.asarray(cs.ranges[j], dtype=float).reshape(-1, 2) * KMH
        for i, v in enumerate(speeds_kmh):
            if ranges.size and np.min(np.abs(ranges - v)) < 0.5 * step:   # a node next to a boundary
                continue
            inside = bool(np.any((ranges[:, 0] < v) & (v < ranges[:, 1]))) if ranges.size else False
            assert (pairs[i, j] + real[i, j] > 0) == inside, (loads_kn[j], v)
            checked += 1
    assert checked > 500 and np.any(pairs > 0) and np.any(pairs == 0)


def test_chart_axes_in_kN_and_bar_with_their_labels(params, model):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ax = ss.stability_chart(model, x=("load", "1 kN", "8 kN"), y=V_RANGE, params=params, resolution=20,
                            speed_unit="km/h")
    try:
        assert ax.get_xlabel() == "wheel load $F_z$ [kN]" and ax.get_ylabel() == "$V$ [km/h]"
        assert ax.get_xlim() == pytest.approx((1.0, 8.0))
        curves = ax.boundaries[None]
        # the curve points are drawn in kN and km/h; the underlying boundary stays SI (N, m/s)
        b = max(curves, key=len)
        np.testing.assert_allclose(b.x, b.boundary.x * 1e-3)
        np.testing.assert_allclose(b.y, b.boundary.y * KMH)
    finally:
        plt.close(ax.figure)
    sm = dimensional_map(params, model, x=("pressure", "1.6 bar", "3 bar"), y=V_RANGE, shade=False)
    assert sm.x_label == "inflation pressure $p_i$ [bar]" and sm.x[1:] == pytest.approx((1.6, 3.0))


def test_fixed_load_moves_the_chart_as_the_tyre_says(params, model):
    """A fixed ``load`` in a (e, V) chart: the boundary at e equals the (load, V) chart's at that load."""
    at = trace_dimensional(params, model, x=("e", "0.05 m", "0.25 m"), y=V_RANGE, load="6 kN")
    ref = ss.critical_speed(model, V=(5 / KMH, 250 / KMH), si=params, load=6000.0, e=0.15)
    ends = np.asarray(ref.ranges, dtype=float).ravel()
    ends = np.sort(ends[(ends > ref.V[0] * (1 + 1e-9)) & (ends < ref.V[1] * (1 - 1e-9))])
    assert ends.size >= 1
    np.testing.assert_allclose(_crossings(at, "e", 0.15), ends, rtol=TRACE_RTOL)


@pytest.mark.parametrize("call, message", [
    (lambda P, m: trace_dimensional(P, m, x=("load", "1 kN", "8 kN"), y=V_RANGE),
     r"^x axis 'load' is an axis of a tyre file: the parameter set needs a \[tir\] table"),
    (lambda P, m: ss.dimensional_chart(P, m, x=V_RANGE, y=("pressure", "1.6 bar", "3 bar")),
     r"^y axis 'pressure' is an axis of a tyre file: the parameter set needs a \[tir\] table"),
])
def test_a_set_without_tir_is_refused(model, call, message):
    plain = ss.load_parameters(PLAIN)[1]
    with pytest.raises(ValueError, match=message) as exc:
        call(plain, model)
    assert "\n" not in str(exc.value)


@pytest.mark.parametrize("kwargs, message", [
    (dict(x=("load", "8 kN", "1 kN")), r"x range of 'load' must have 0 < lo < hi"),
    (dict(x=("load", "1 bar", "8 kN")), r"load: unit 'bar' is not accepted"),
    (dict(x=("load", "1 kN", "8 kN"), sigma="0.3 m"), r"sigma is given by the tyre at each load"),
    (dict(x=("load", "1 kN", "8 kN"), load="4 kN"), r"'load' is given twice"),
    (dict(x=("pressure", "1.6 bar", "3 bar"), t="0.02 m"), r"t is given by the tyre at each pressure"),
])
def test_bad_tyre_axes_are_refused(params, model, kwargs, message):
    kwargs = {"y": V_RANGE, **kwargs}
    with pytest.raises(ValueError, match=message):
        trace_dimensional(params, model, **kwargs)


def test_mf52_pressure_axis_is_refused_and_its_load_axis_works():
    """The MF 5.2 nose-gear file has no pressure dependence: a pressure axis is refused by the tyre (one line)."""
    nose = ss.load_parameters(ROOT / "examples" / "nose_gear_tyre.toml")[1]
    with pytest.raises(ValueError, match=r"pressure: .*nose_gear_5\.00-5\.tir is an MF 5\.2 file") as exc:
        trace_dimensional(nose, "yaw_lateral", x=("pressure", "1.6 bar", "3 bar"), y=V_RANGE)
    assert "\n" not in str(exc.value)
    curves = trace_dimensional(nose, "yaw_lateral", x=("load", "1 kN", "6 kN"), y=V_RANGE)
    m = ss.model("yaw_lateral")
    cs = ss.critical_speed(m, V=(5 / KMH, 250 / KMH), si=nose, load=np.array([2000.0, 4000.0]))
    for i, value in enumerate((2000.0, 4000.0)):
        traced = _crossings(curves, "load", value)
        assert traced.size >= 1
        np.testing.assert_allclose(traced, _interior_ends(cs, i), rtol=TRACE_RTOL)


def test_cli_chart_and_boundary_over_load(tmp_path, capsys):
    from shimmy_sym.cli import main
    out = tmp_path / "load.png"
    assert main(["chart", "trailing_wheel", "--params", str(CASE), "--dimensional", "--x", "load=1kN:8kN",
                 "--y", "V=5km/h:250km/h", "--resolution", "30", "--quiet", "-o", str(out)]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert main(["boundary", "trailing_wheel", "--params", str(CASE), "--dimensional", "--x",
                 "pressure=1.6bar:3bar", "--y", "V=5km/h:250km/h", "--quiet"]) == 0
    text = capsys.readouterr().out
    assert "boundaries of trailing_wheel-straight_tangent in (pressure, V)" in text
    assert "pressure in [1.6e+05, 3e+05] Pa" in text
    with pytest.raises(SystemExit) as exc:
        main(["boundary", "trailing_wheel", "--params", str(PLAIN), "--dimensional", "--x", "load=1kN:8kN",
              "--y", "V=5km/h:250km/h", "--quiet"])
    assert exc.value.code == 2
    assert "x axis 'load' is an axis of a tyre file" in capsys.readouterr().err


def test_boundary_frequencies_follow_the_tyre(params, model):
    """The time frequency along a (load, V) boundary: at each traced point, the frequency of the crossing pair
    of the set with the tyre's quantities at that load written in (``operating_point``: no tyre mapping, its
    own scales) - the time scale sqrt(I / (C_Falpha a)) changes with the load along the curve."""
    from shimmy_sym.dimensional import operating_point
    curves = trace_dimensional(params, model, x=("load", "1 kN", "8 kN"), y=V_RANGE)
    b = max(curves, key=len)
    picks = np.linspace(0, len(b) - 1, 6).astype(int)
    for k in picks:
        load, speed = float(b.x[k]), float(b.y[k])
        fixed = {q: float(v) for q, v in params.tyre.quantities(load).items()}
        op = operating_point(params.replace(**fixed), model, V=speed)
        assert abs(op["growth"]) < 1e-6 * op["omega"]              # on the boundary: a pair on the axis
        assert float(b.frequency[k]) == pytest.approx(op["frequency"], rel=1e-6)
    assert np.ptp(b.frequency) > 1.0                               # Hz: the comparison spans a range
