"""What one update of the explorer computes, without any web framework: the configuration, its checks, the
stability map, the critical speeds, the damping margin, and the downloads.

The view (:mod:`shimmy_sym.app.view`) holds one :class:`Configuration` per browser session and calls
:func:`compute` on it; ``benchmarks/bench_app.py`` times the same call.  A configuration is either in the
book's non-dimensional groups (``params is None``: a control per model parameter) or dimensional (a
:class:`~shimmy_sym.units.Parameters` set from ``--params``: a control per SI quantity of the file, charts
with SI axes, speeds in m/s).

Every computation is bounded: the grid of the shading (:data:`LIVE_RESOLUTION`), the tracer's seed grid,
the number of levels (:data:`MAX_LEVELS`) and the speeds of the critical-speed scan are fixed sizes.
"""
from __future__ import annotations

import io
import math
import re
import tempfile
import threading
import time
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

__all__ = ["Configuration", "ViewResult", "Control", "controls", "default_configuration", "compute", "render_chart",
           "configuration_toml", "boundaries_csv", "parse_number", "parse_levels", "check_configuration",
           "damping_margin", "with_values", "tyre_quantities", "modes_against_speed", "render_modes", "render_sketch", "configuration_report", "MODE_SPEEDS", "LIVE_RESOLUTION", "SEED_GRID", "MAX_LEVELS", "CRITICAL_SPEEDS", "BOXES"]

#: nodes per axis of the shading grid of a live update, by characteristic-polynomial order (boundaries are traced,
#: not gridded: the grid only tints the unstable areas)
LIVE_RESOLUTION = {3: 72, 5: 40}
#: seed grid of the tracer on a live update
SEED_GRID = (25, 25)
#: most levels of one parameter on a chart
MAX_LEVELS = 6
#: speeds of the critical-speed scan (:func:`shimmy_sym.sweeps.critical_speed`)
CRITICAL_SPEEDS = 256
#: the chart boxes of the book's figures (book/settings.py: TW_BOX Figs 6.2-6.3, YL_BOX Figs 6.9-6.10) and the
#: values a first view starts from (Fig. 6.3's kappa* = 0.3; Table 6.1's k = 0.25, kappa* = 1 and c_y levels)
BOXES = {
    "trailing_wheel": dict(x=("V", 0.05, 20.0), y=("e", -1.0, 5.0), values=dict(V=5.0, e=1.0, kappa=0.3, k=0.25),
                           levels=None),
    "yaw_lateral": dict(x=("V", 0.2, 30.0), y=("e", -1.0, 6.0), values=dict(V=5.0, e=0.5, k=0.25, kappa=1.0),
                        levels=("c_y", (1.0, 2.0, 4.0, 8.0))),
}


@dataclass(frozen=True)
class Control:
    """One input of the view: a model parameter (non-dimensional) or an SI quantity (dimensional).

    Attributes
    ----------
    name : str
        Keyword of the model (or quantity of :data:`~shimmy_sym.units.QUANTITIES`).
    label : str
        Plain-text label with the unit, e.g. ``"sigma [-]"`` or ``"k [N m s/rad]"``.
    description : str
        Meaning (from the model's parameter specification or the quantity table).
    domain : str
        The allowed range as text (``"> 0"``, ``">= 0"``, ``"a finite real number"``).
    lo, hi : float
        Default range of its slider.
    """

    name: str
    label: str
    description: str
    domain: str
    lo: float
    hi: float


@dataclass
class Configuration:
    """The state of one explorer session.

    Attributes
    ----------
    model : LinearModel
        The model shown.
    values : dict
        Parameter name -> float, or ``None`` where a required value is not given yet (non-dimensional), or
        quantity name -> SI float (dimensional).
    x, y : tuple (name, lo, hi)
        The chart's axes; the values of ``x[0]`` and ``y[0]`` are the operating point marked on the chart.
    levels : tuple (name, tuple of float) or None
        One parameter drawn at several levels.
    V_range : tuple (lo, hi)
        Speeds searched for critical speeds (the model's units of V; m/s when dimensional).
    params : Parameters or None
        The dimensional set this configuration started from (``--params``); None: non-dimensional.
    header : dict
        The file's ``name``, ``model``, ``tyre`` keys (dimensional).
    """

    model: object
    values: dict
    x: tuple
    y: tuple
    levels: tuple | None = None
    V_range: tuple = (0.05, 20.0)
    params: object = None
    header: dict = field(default_factory=dict)

    @property
    def dimensional(self) -> bool:
        """Whether the controls are SI quantities (a ``--params`` file was given)."""
        return self.params is not None


@dataclass
class ViewResult:
    """What one update computed (:func:`compute`).

    Attributes
    ----------
    map : StabilityMap
        Traced boundaries and shading of every level.
    critical : list of dict
        Per level: ``{"level": value or None, "speed": the critical speed (NaN unless ``status`` is
        ``"onset"``), "status": as :class:`shimmy_sym.sweeps.CriticalSpeed` ("onset", "unstable_at_low",
        "stable"; "" without a speed axis), "ranges": [(lo, hi), ...],
        "condition": str}`` in the units of V of the configuration (m/s when dimensional).
    margin : list of dict
        Per level: ``{"level", "zeta": smallest damping ratio at the operating point (NaN: no oscillatory
        root), "rightmost": largest real part of a root, "unstable": int, "nearest": distance from the
        operating speed to the nearest critical speed (NaN: none)}``.
    seconds : float
        Wall time of the computation.
    modes_png : bytes or None
        The modes pane's chart (:func:`render_modes`) when the page asked for it.
    sketch_png : bytes or None
        The sketch pane's picture (:func:`render_sketch`) when the page asked for it.
    """

    map: object
    critical: list
    margin: list
    seconds: float
    modes_png: bytes | None = None
    sketch_png: bytes | None = None


def _model_name(model) -> str:
    return model.name


def controls(config: Configuration) -> list:
    """The controls of a configuration: one per parameter (non-dimensional) or per quantity of the file (SI).

    Parameters
    ----------
    config : Configuration

    Returns
    -------
    list of Control
    """
    out = []
    if config.dimensional:
        from shimmy_sym.units import QUANTITIES
        for name, value in config.values.items():
            q = QUANTITIES[name]
            hi = 2.0 * abs(value) if value else 1.0
            out.append(Control(name, f"{name} [{q.unit}]", q.description, "> 0" if q.positive else
                               "a finite real number", 0.0 if (q.positive or value >= 0) else -hi, hi))
        return out
    box = BOXES.get(_model_name(config.model), {})
    for name, spec in config.model.parameter_specs.items():
        value = config.values.get(name)
        lo, hi = _slider_range(name, spec, value, box)
        out.append(Control(name, f"{name} {spec.unit}", spec.description, spec.allowed, lo, hi))
    return out


def _slider_range(name, spec, value, box):
    for axis in ("x", "y"):
        if box.get(axis) and box[axis][0] == name:
            return float(box[axis][1]), float(box[axis][2])
    base = abs(value) if value else 1.0
    lo = 0.0 if spec.domain in ("positive", "nonnegative") else -2.0 * base
    return lo, max(2.0 * base, 1.0)


def default_configuration(model, params=None, header=None, **values) -> Configuration:
    """The first view of a model: the book's chart box and values where the book has them.

    Parameters
    ----------
    model : LinearModel
    params : Parameters, optional
        A dimensional set (``--params``); its quantities become the controls.
    header : dict, optional
        The file's header (``load_parameters``).
    **values
        Values replacing the defaults (non-dimensional parameters, or SI quantities with ``params``).

    Returns
    -------
    Configuration
    """
    name = _model_name(model)
    box = BOXES.get(name)
    if params is not None:
        from shimmy_sym.units import Parameters
        if values:
            params = params.replace(**values)
        vals = dict(params.values)
        speed = vals.get("V")
        if speed is None:
            raise ValueError("the parameter file needs a speed V (the operating point) for the explorer")
        y_name = "e" if "e" in vals else next(k for k in vals if k != "V")
        y_val = vals[y_name]
        span = abs(y_val) if y_val else 0.1
        x = ("V", 0.02 * speed, 3.0 * speed)
        y = (y_name, y_val - 2.0 * span, y_val + 4.0 * span)
        assert isinstance(params, Parameters)
        return Configuration(model, vals, x, y, None, (x[1], x[2]), params, dict(header or {}))
    vals = {k: s.default for k, s in model.parameter_specs.items()}
    levels = None
    if box is not None:
        vals.update(box["values"])
        x, y = box["x"], box["y"]
        if box["levels"] is not None and box["levels"][0] in vals:
            levels = box["levels"]
        V_range = (x[1], x[2]) if x[0] == "V" else (0.05, 20.0)
    else:
        names = list(model.parameter_specs)
        xn = "V" if "V" in names else names[0]
        yn = "e" if "e" in names and xn != "e" else next(n for n in names if n != xn)
        x = (xn, 0.1, 10.0)
        yv = vals.get(yn)
        span = abs(yv) if yv else 1.0
        y = (yn, (yv or 0.0) - 2.0 * span, (yv or 0.0) + 4.0 * span)
        V_range = (0.1, 10.0)
    unknown = sorted(set(values) - set(model.parameter_specs))
    if unknown:
        raise ValueError(f"{model.key} has no parameter {', '.join(unknown)}; it has {', '.join(model.parameter_specs)}")
    vals.update({k: float(v) for k, v in values.items()})
    if levels is not None and levels[0] in values:
        levels = None
    return Configuration(model, vals, x, y, levels, V_range)


_NUMBER = re.compile(r"\s*[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?\s*")


def parse_number(name: str, text) -> float:
    """A typed value as a finite float; ``ValueError`` naming the field otherwise.

    Parameters
    ----------
    name : str
        The field, for the message.
    text : str or float

    Returns
    -------
    float
    """
    if isinstance(text, (int, float)) and not isinstance(text, bool):
        value = float(text)
    else:
        if not isinstance(text, str) or len(text) > 64 or not _NUMBER.fullmatch(text):
            raise ValueError(f"{name}: {str(text)[:64]!r} is not a number")
        value = float(text)
    if not math.isfinite(value):
        raise ValueError(f"{name}: must be finite, got {value}")
    return value


def parse_levels(name: str, text: str) -> tuple:
    """``"1, 2, 4, 8"`` -> ``(1.0, 2.0, 4.0, 8.0)``: at most :data:`MAX_LEVELS` distinct numbers.

    Parameters
    ----------
    name : str
        The parameter drawn at these levels, for the message.
    text : str

    Returns
    -------
    tuple of float
    """
    if not isinstance(text, str) or len(text) > 400:
        raise ValueError(f"levels of {name}: give up to {MAX_LEVELS} numbers separated by commas")
    parts = [p for p in re.split(r"[,;\s]+", text.strip()) if p]
    if not parts:
        raise ValueError(f"levels of {name}: give at least one number")
    if len(parts) > MAX_LEVELS:
        raise ValueError(f"levels of {name}: at most {MAX_LEVELS} levels, got {len(parts)}")
    values = tuple(parse_number(f"levels of {name}", p) for p in parts)
    if len(set(values)) != len(values):
        raise ValueError(f"levels of {name}: values must be distinct, got {text.strip()!r}")
    return values


def _chart_values(config: Configuration) -> dict:
    """The fixed values of the chart: every value except the two axes, the levels as a list."""
    fixed = {k: v for k, v in config.values.items() if k not in (config.x[0], config.y[0])}
    if config.levels is not None:
        fixed[config.levels[0]] = list(config.levels[1])
    return fixed


def _point_configs(config: Configuration) -> list:
    """Per level, the full set of values at the operating point (axes included)."""
    if config.levels is None:
        return [(None, dict(config.values))]
    name, values = config.levels
    return [(v, {**config.values, name: v}) for v in values]


def check_configuration(config: Configuration) -> None:
    """Refuse, before any work, what cannot be computed: a missing value, a value outside its domain, a bad axis
    or range, levels on an axis.  The messages are one line and name the parameter.

    Parameters
    ----------
    config : Configuration

    Raises
    ------
    ValueError
    """
    # an axis parameter may be unset: the chart needs no value of it (only the operating point and the margin do)
    missing = [k for k, v in config.values.items() if v is None and k not in (config.x[0], config.y[0])]
    if missing:
        raise ValueError(f"give a value for {', '.join(missing)} (the model has no book default)")
    names = set(config.values)
    for axis, label in ((config.x, "x axis"), (config.y, "y axis")):
        if axis[0] not in names:
            raise ValueError(f"{label}: unknown parameter {axis[0]!r}")
        if not (axis[1] < axis[2]):
            raise ValueError(f"{label} {axis[0]}: the range must have lo < hi, got {axis[1]:g} to {axis[2]:g}")
    if config.x[0] == config.y[0]:
        raise ValueError(f"the two axes must differ, both are {config.x[0]!r}")
    if config.levels is not None:
        if config.levels[0] in (config.x[0], config.y[0]):
            raise ValueError(f"levels of {config.levels[0]}: it is an axis of the chart; choose another parameter")
        if config.levels[0] not in names:
            raise ValueError(f"levels: unknown parameter {config.levels[0]!r}")
    lo, hi = config.V_range
    if not (0 < lo < hi):
        raise ValueError(f"critical speeds: the speed range must satisfy 0 < lo < hi, got {lo:g} to {hi:g}")
    inside = {a[0]: 0.5 * (a[1] + a[2]) for a in (config.x, config.y)}   # a point of the chart, to validate with
    for _, point in _point_configs(config):
        _nondimensional(config, {**inside, **_given(point)})   # every value (domains, the file's quantities)


def _given(point: dict) -> dict:
    """The values of a point that are set (an unset axis parameter takes its place on the chart's grid)."""
    return {k: v for k, v in point.items() if v is not None}


def _nondimensional(config: Configuration, point: dict) -> dict:
    """The model's parameters at one point of the configuration (validated)."""
    if config.dimensional:
        p = config.params.replace(**point)
        nd = {k: float(v) for k, v in p.nondimensional(_model_name(config.model)).items()}
        config.model.validate(**nd)
        return nd
    config.model.validate(**point)
    return point


def damping_margin(model, **values) -> dict:
    """The smallest damping ratio of the roots at one point, and the largest real part.

    The damping ratio ``zeta = -Re(lambda)/|lambda|`` is the same in every variable of the characteristic
    equation (the time roots are the path roots times V > 0, (6.12)), so the model's own roots give it.

    Parameters
    ----------
    model : LinearModel
    **values
        Every parameter of the point.

    Returns
    -------
    dict
        ``zeta`` (NaN without an oscillatory root), ``rightmost`` (largest real part), ``unstable`` (roots
        with a positive real part).
    """
    roots = np.asarray(model.eigenvalues(**values)).ravel()
    osc = roots[np.abs(roots.imag) > 1e-9 * np.maximum(1.0, np.abs(roots))]
    zeta = float(np.min(-osc.real / np.abs(osc))) if osc.size else math.nan
    return {"zeta": zeta, "rightmost": float(np.max(roots.real)), "unstable": int(np.sum(roots.real > 0))}


def _critical(config: Configuration, point: dict) -> dict:
    """Critical speeds at one point (the model's units of V; m/s when dimensional)."""
    from shimmy_sym.sweeps import critical_speed
    m = config.model
    lo, hi = config.V_range
    if config.dimensional:
        name = _model_name(m)
        p = config.params.replace(**point)
        nd_lo = p.replace(V=lo).nondimensional(name)["V"]
        nd_hi = p.replace(V=hi).nondimensional(name)["V"]
        nd = {k: v for k, v in p.nondimensional(name).items() if k != "V"}
        cs = critical_speed(m, V=(float(nd_lo), float(nd_hi)), n_speeds=CRITICAL_SPEEDS, **nd)
        e = point.get("e")
        to_si = (lambda v: float(p.speed(v, name, e))) if name else float
    else:
        args = {k: v for k, v in point.items() if k != "V"}
        cs = critical_speed(m, V=(lo, hi), n_speeds=CRITICAL_SPEEDS, **args)
        to_si = float
    ranges = [(to_si(a), to_si(b)) for a, b in cs.ranges]      # a list of pairs for one point
    status = str(cs.status)
    # "speed" is a crossing only where the configuration is stable at the lowest speed ("onset"); the status
    # tells the other two cases apart (unstable already at the lowest speed, stable throughout)
    return {"speed": to_si(float(cs.speed)) if status == "onset" else math.nan, "status": status, "ranges": ranges,
            "condition": str(cs.condition), "stable_at_low": bool(cs.stable_at_low)}


def _crossings(ranges, lo, hi) -> list:
    """The ends of the unstable speed ranges that are crossings (not the ends of the searched range)."""
    out = []
    for a, b in ranges:
        out += [s for s in (a, b) if not (math.isclose(s, lo, rel_tol=1e-12) or math.isclose(s, hi, rel_tol=1e-12))]
    return out


def compute(config: Configuration, *, resolution=None, seed_grid=SEED_GRID) -> ViewResult:
    """One update: the stability map of every level, the critical speeds and the damping margin.

    Parameters
    ----------
    config : Configuration
    resolution : int, optional
        Shading grid per axis (default :data:`LIVE_RESOLUTION` by the model's order).
    seed_grid : (int, int)
        The tracer's seed grid.

    Returns
    -------
    ViewResult

    Raises
    ------
    ValueError
        What :func:`check_configuration` refuses (one line, naming the parameter).
    """
    t0 = time.perf_counter()
    check_configuration(config)
    if resolution is None:
        resolution = LIVE_RESOLUTION.get(config.model.order, 40 if config.model.order > 3 else 72)
    fixed = _chart_values(config)
    if config.dimensional:
        from shimmy_sym.plotting.maps import dimensional_map
        sm = dimensional_map(config.params, config.model, x=config.x, y=config.y, resolution=resolution,
                             seed_grid=seed_grid, **fixed)
    else:
        from shimmy_sym.plotting.maps import stability_map
        sm = stability_map(config.model, x=config.x, y=config.y, resolution=resolution, seed_grid=seed_grid,
                           **fixed)
    critical, margin = [], []
    for level, point in _point_configs(config):
        unset = {k for k, v in point.items() if v is None}
        has_speed = "V" in config.model.parameter_specs and callable(getattr(config.model, "hurwitz", None))
        cs = _critical(config, _given(point)) if has_speed and unset <= {"V"} else {
            "speed": math.nan, "status": "", "ranges": [], "condition": "", "stable_at_low": False}
        cs["level"] = level
        critical.append(cs)
        if unset:                                      # no operating point: no margin
            mg = {"zeta": math.nan, "rightmost": math.nan, "unstable": -1}
        else:
            mg = damping_margin(config.model, **_nondimensional(config, point))
        V = point.get("V")
        crossings = _crossings(cs["ranges"], *config.V_range)
        mg["nearest"] = min((abs(c - V) for c in crossings), default=math.nan) if V is not None else math.nan
        mg["level"] = level
        margin.append(mg)
    return ViewResult(sm, critical, margin, time.perf_counter() - t0)


def render_chart(config: Configuration, result: ViewResult, fmt: str = "png", dpi: int = 100,
                 size=(7.5, 4.6)) -> bytes:
    """The chart of an update as PNG or SVG bytes: the project's stability chart (shading, traced boundaries,
    frequency labels, legend) with the operating point marked.

    Parameters
    ----------
    config : Configuration
    result : ViewResult
    fmt : {"png", "svg"}
    dpi : int
    size : (float, float)
        Figure size in inches.

    Returns
    -------
    bytes
    """
    if fmt not in ("png", "svg"):
        raise ValueError(f"chart format must be 'png' or 'svg', got {fmt!r}")
    fig = _figure(tuple(size), dpi)
    # a fixed layout, room for the legend on the right: a third cheaper to draw than the constrained layout
    fig.subplots_adjust(left=0.1, right=0.66, bottom=0.11, top=0.93)
    ax = fig.add_subplot()
    result.map.plot(ax)
    px, py = config.values[config.x[0]], config.values[config.y[0]]
    if px is not None and py is not None:               # an unset axis value: no operating point to mark
        if config.dimensional and config.x[0] == "V" and result.map.speed_unit == "km/h":
            px = px * 3.6
        ax.plot([px], [py], marker="o", markersize=8, markerfacecolor="white", markeredgecolor="k",
                linestyle="none", zorder=6,
                label=f"operating point ({config.x[0]} = {px:.4g}, {config.y[0]} = {py:.4g})")
    from shimmy_sym.plotting.draw import chart_legend
    chart_legend(ax)
    title = config.header.get("name") or config.model.title
    ax.set_title(title, fontsize=9, loc="left")        # a long title runs to the right, above the legend
    buf = io.BytesIO()
    # the live chart travels over loopback: fast PNG compression (a tenth of the drawing time) beats a small file
    fig.savefig(buf, format=fmt, dpi=dpi, **({"pil_kwargs": {"compress_level": 1}} if fmt == "png" else {}))
    return buf.getvalue()


_FIGURES = threading.local()


def _figure(size, dpi):
    """A cleared Figure of this thread, one per (size, dpi): reusing its canvas keeps matplotlib's text-metrics
    cache (keyed by the renderer), which halves the time to draw a chart.  No pyplot: a server's figures are
    never global state, and each worker thread draws into its own."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    figures = getattr(_FIGURES, "figures", None)
    if figures is None:
        figures = _FIGURES.figures = {}
    fig = figures.get((size, dpi))
    if fig is None:
        if len(figures) >= 4:                       # bounded: a few sizes per thread
            figures.clear()
        fig = figures[(size, dpi)] = Figure(figsize=size, dpi=dpi)
        FigureCanvasAgg(fig)
    fig.clear()
    return fig


#: speeds of the modes pane
MODE_SPEEDS = 160


def modes_against_speed(config: Configuration, n: int = MODE_SPEEDS):
    """The modes tracked across ``n`` speeds of the critical-speed range, at the operating point of the first level.

    :func:`shimmy_sym.views.modes.modes` (eigenvalue continuity and mode shapes, named from the dominant
    state), on the SI set in m/s for a dimensional configuration.

    Parameters
    ----------
    config : Configuration
    n : int
        Number of speeds (2 to 2000).

    Returns
    -------
    ModalSweep
        With ``level`` (the first level's value, or None) as an attribute.
    """
    if not isinstance(n, int) or not 2 <= n <= 2000:
        raise ValueError(f"the number of speeds must be an integer in [2, 2000], got {n!r}")
    check_configuration(config)
    from shimmy_sym.views.modes import modes
    m = config.model
    if "V" not in m.parameter_specs:
        raise ValueError(f"{m.key} has no speed parameter V")
    level, point = _point_configs(config)[0]
    V = np.linspace(*config.V_range, n)
    point = {k: v for k, v in point.items() if k != "V"}
    if config.dimensional:
        sweep = modes(m, config.params.replace(**point), V=V, speed_unit="m/s")
    else:
        sweep = modes(m, V=V, **point)
    sweep.level = level
    return sweep


def render_modes(config: Configuration, sweep, critical: dict, dpi: int = 100, size=(7.5, 3.0)) -> bytes:
    """PNG of the tracked modes' damping ratios against speed (:meth:`ModalSweep.plot`: the modes' critical
    speeds marked and labelled) and the operating speed.

    Parameters
    ----------
    config : Configuration
    sweep : ModalSweep
        Of :func:`modes_against_speed`.
    critical : dict
        The critical speeds of the same level (an entry of :attr:`ViewResult.critical`; unused: the sweep
        refines its own, and tests compare the two).
    dpi : int
    size : (float, float)

    Returns
    -------
    bytes
    """
    fig = _figure(tuple(size), dpi)
    fig.subplots_adjust(left=0.11, right=0.66, bottom=0.17, top=0.9)
    ax = fig.add_subplot()
    sweep.plot(ax=ax)                 # marks and labels the modes' critical speeds itself
    lo, hi = config.V_range
    Vop = config.values.get("V")
    if Vop is not None and lo <= Vop <= hi:
        ax.axvline(Vop, color="k", linewidth=1.2, alpha=0.5, label=f"operating speed V = {Vop:.4g}")
    unit = "[m/s]" if config.dimensional else config.model.parameter_specs["V"].unit
    ax.set_xlabel(f"V {unit}")
    ax.set_xlim(lo, hi)
    level = "" if sweep.level is None else f" ({config.levels[0]} = {sweep.level:g})"
    ax.set_title(f"damping ratio of the tracked modes against speed{level}", fontsize=9)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7, frameon=False, borderaxespad=0.0)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    return buf.getvalue()


def render_sketch(config: Configuration, dpi: int = 100, size=(7.5, 4.2)) -> bytes:
    """PNG of the top view of the configuration to scale (:func:`shimmy_sym.views.sketch.sketch`), at the
    operating point of the first level.

    Parameters
    ----------
    config : Configuration
    dpi : int
    size : (float, float)

    Returns
    -------
    bytes
    """
    check_configuration(config)
    from shimmy_sym.views.sketch import sketch
    _, point = _point_configs(config)[0]
    fig = _figure(tuple(size), dpi)
    ax = fig.add_subplot()
    if config.dimensional:
        sketch(config.model, config.params.replace(**point), ax=ax)
    else:
        sketch(config.model, ax=ax, **point)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, bbox_inches="tight")     # the sketch's notes stand beside it
    return buf.getvalue()


def configuration_report(config: Configuration, path) -> dict:
    """The one-page HTML report (:func:`shimmy_sym.views.report.report`) of a dimensional configuration.

    Parameters
    ----------
    config : Configuration
        A dimensional one (``--params``), at the operating point of its first level.
    path : path-like
        Where the report is written (``.html``).

    Returns
    -------
    dict
        What :func:`~shimmy_sym.views.report.report` returns.
    """
    check_configuration(config)
    if not config.dimensional:
        raise ValueError("the report needs a dimensional configuration: start the app with --params file.toml")
    from shimmy_sym.views.report import report
    _, point = _point_configs(config)[0]
    return report(config.params.replace(**point), path, model=_model_name(config.model), progress=False)


def tyre_quantities(data: bytes, name: str, load: str, pressure: str = "") -> tuple:
    """The chapter's tyre quantities (a, sigma, t, C_Falpha; SI) of an uploaded Magic Formula ``.tir`` file.

    The bytes are parsed as data by :func:`~shimmy_sym.tyres.tir.read_tir` (bounded, never executed) from a
    temporary file the server names itself; ``name`` (the browser's file name) only labels the messages.

    Parameters
    ----------
    data : bytes
        The file's content, at most :data:`~shimmy_sym.tyres.tir.MAX_BYTES`.
    name : str
        The uploaded file's name, for messages.
    load : str
        Wheel load with unit (``"4.2 kN"``).
    pressure : str
        Inflation pressure with unit (``"2.4 bar"``); empty: the file's INFLPRES, else NOMPRES.

    Returns
    -------
    quantities : dict
        ``{"a": .., "sigma": .., "t": .., "C_Falpha": ..}`` (those the file gives).
    source : str
        ``"tyre <name> at Fz = ... N, p = ... Pa"``.
    """
    from shimmy_sym.tyres.setting import parse_load, parse_pressure
    from shimmy_sym.tyres.tir import MAX_BYTES, read_tir
    label = Path(str(name)).name[:100] or "upload.tir"
    if not isinstance(data, (bytes, bytearray)) or not data:
        raise ValueError("tyre file: choose a .tir file")
    if len(data) > MAX_BYTES:
        raise ValueError(f"tyre file {label!r}: {len(data)} bytes, more than {MAX_BYTES}")
    Fz = parse_load(load)
    p = parse_pressure(pressure) if str(pressure).strip() else None
    with tempfile.TemporaryDirectory(prefix="shimmy-tir-") as tmp:
        path = Path(tmp) / "upload.tir"
        path.write_bytes(bytes(data))
        try:
            lin = read_tir(path).linear(Fz, p)
        except ValueError as exc:
            raise ValueError(str(exc).replace(str(path), label)) from None
    q = {k: float(v) for k, v in lin.quantities().items()}
    if not q:
        raise ValueError(f"tyre file {label!r} gives none of a, sigma, t, C_Falpha")
    where = "" if lin.pressure is None else f", p = {float(lin.pressure):g} Pa"
    return q, f"tyre {label} at Fz = {Fz:g} N{where}"


def configuration_toml(config: Configuration) -> str:
    """The configuration as a TOML parameter file that :func:`~shimmy_sym.units.load_parameters` reads back to the
    same values.

    Dimensional: the quantities in SI with their units.  Non-dimensional (trailing_wheel, yaw_lateral): the
    groups written as SI quantities with unit reference quantities ``a_o = 1 m``, ``C_Falpha = 1 N/rad``,
    ``I = 1 kg m^2`` (``I_z`` for yaw_lateral), so that the file's non-dimensional groups (6.10)/(6.40) are the
    values (the file says so in its comment); ``beta`` and ``zeta`` (6.35)-(6.36) of yaw_lateral as
    ``I_p``, ``r = 1 m``, ``h``.

    Parameters
    ----------
    config : Configuration

    Returns
    -------
    str

    Raises
    ------
    ValueError
        A model that takes no parameter file (rigid_wheel, user models), or values it cannot write
        (yaw_lateral with ``zeta <= 1`` and ``beta != 0``, no ``h > r > 0``).
    """
    from shimmy_sym.units import QUANTITIES
    name = _model_name(config.model)
    if name not in ("trailing_wheel", "yaw_lateral"):
        raise ValueError(f"a parameter file holds a trailing_wheel or yaw_lateral configuration; {config.model.key} "
                         "takes none")
    check_configuration(config)
    lines = []
    if config.dimensional:
        title = config.header.get("name", "")
        lines.append("# Written by the shimmy_sym explorer: the configuration shown, SI quantities.")
        si = dict(config.values)
        includes = bool(config.params.inertia_includes_caster)
    else:
        title = f"{config.model.key} (non-dimensional, from the explorer)"
        lines += ["# Written by the shimmy_sym explorer. The model's non-dimensional groups (6.10)/(6.40) are",
                  "# written as SI quantities with unit references a_o = 1 m, C_Falpha = 1 N/rad and",
                  "# I = 1 kg m^2 (I_z for yaw_lateral): read back, the groups are the values shown."]
        si = _unit_reference_quantities(config)
        includes = False
    lines.append(f"name = {_toml_string(title)}")
    lines.append(f"model = {_toml_string(name)}")
    if config.model.tyre:
        lines.append(f"tyre = {_toml_string(config.model.tyre)}")
    if includes:
        lines.append("inertia_includes_caster = true")
    if config.levels is not None:
        lines.append(f"# the chart showed {config.levels[0]} at the levels "
                     f"{', '.join(f'{v:g}' for v in config.levels[1])} (levels are not a key of this file)")
    lines.append("")
    lines.append("[parameters]")
    for key, value in si.items():
        lines.append(f"{key} = \"{float(value)!r} {QUANTITIES[key].unit}\"")
    return "\n".join(lines) + "\n"


def _toml_string(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", " ") + '"'


def _unit_reference_quantities(config: Configuration) -> dict:
    """Non-dimensional values as SI quantities with a_o = 1 m, C_Falpha = 1 N/rad, I (I_z) = 1 kg m^2."""
    name = _model_name(config.model)
    v = dict(config.values)
    beta, zeta = v.pop("beta", None), v.pop("zeta", None)
    out = {"a_ref": 1.0, "C_Falpha": 1.0, ("I" if name == "trailing_wheel" else "I_z"): 1.0}
    for key in ("a", "sigma", "t", "e", "f", "V", "k", "kappa", "c_psi", "c_y", "m", "k_y", "C_gyr"):
        if key in v:
            out[key] = float(v[key])      # every scale of (6.10)/(6.40) is 1 with unit references
    if name == "yaw_lateral":
        if zeta is None or beta is None:
            raise ValueError("yaw_lateral needs beta and zeta")
        if beta == 0 and zeta == 1:
            return out            # the book's defaults: no gyroscopic coupling, r and h need not be written
        if not zeta > 1:
            raise ValueError(f"zeta = h/(h - r) = {zeta:g} cannot be written as a wheel radius r and a height h > r "
                             "> 0 (it needs zeta > 1)")
        r = 1.0
        h = zeta * r / (zeta - 1.0)                       # (6.36) zeta = h/(h - r)
        out.update({"r": r, "h": h, "I_p": beta * out["m"] * r * h})   # (6.35) beta = I_p/(m r h)
    return out


def boundaries_csv(config: Configuration, result: ViewResult) -> str:
    """The traced boundaries of every level as CSV (:func:`~shimmy_sym.stability.boundary.write_boundaries`
    columns; with levels, a first column naming the level's parameter and value).

    Parameters
    ----------
    config : Configuration
    result : ViewResult

    Returns
    -------
    str
    """
    from shimmy_sym.stability.boundary import write_boundaries
    blocks = []
    with tempfile.TemporaryDirectory(prefix="shimmy-app-") as tmp:
        for i, (level, curves) in enumerate(zip(result.map.levels, result.map.curves)):
            path = Path(tmp) / f"level{i}.csv"
            write_boundaries(curves, path)
            text = path.read_text()
            if config.levels is None:
                return text
            rows = text.splitlines()
            head, body = rows[0], rows[1:]
            if not blocks:
                blocks.append(f"{config.levels[0]},{head}")
            blocks += [f"{float(level)!r},{row}" for row in body]
    return "\n".join(blocks) + "\n"


def with_values(config: Configuration, **values) -> Configuration:
    """A copy of a configuration with some values changed (the session's state is never shared).

    Parameters
    ----------
    config : Configuration
    **values
    """
    return replace(config, values={**config.values, **values})
