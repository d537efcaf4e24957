"""Stability maps: the computation behind a stability chart, as a result object that draws itself.

:func:`stability_map` traces the boundaries of every level and counts the unstable modes on a grid;
:meth:`StabilityMap.plot` draws the result (:mod:`shimmy_sym.plotting.draw`).  Computing a map imports
no matplotlib; :func:`~shimmy_sym.plotting.charts.stability_chart` is ``stability_map(...).plot(ax)``.
:func:`dimensional_map` is the same map in a plane of two physical quantities, with SI labels.
"""
from __future__ import annotations

import re
import warnings
from dataclasses import dataclass, field, replace
from functools import partial

import numpy as np

from shimmy_sym.dimensional import FREQUENCY_UNITS, SPEED_UNITS, check_units
from shimmy_sym.limits import check_memory
from shimmy_sym.numeric import LinearModel, model as get_model
from shimmy_sym.progress import progress as _bar
from shimmy_sym.stability.tracing import trace, unstable_modes, validate_plane

__all__ = ["StabilityMap", "stability_map", "dimensional_map", "drawn_values", "si_model", "axis_label", "format_levels", "si_symbol",
           "tex_unit", "tex_symbol", "check_units", "FREQUENCIES", "SPEED_UNITS", "FREQUENCY_UNITS", "SI_SYMBOLS"]

FREQUENCIES = ("path", "time")
#: mathtext symbols of the physical quantities (:data:`~shimmy_sym.units.QUANTITIES`)
SI_SYMBOLS = {"a": "a", "a_ref": "a_o", "sigma": r"\sigma", "C_Falpha": r"C_{F\alpha}", "C_Malpha": r"C_{M\alpha}",
              "t": "t", "I": "I", "I_z": "I_z", "m": "m", "e": "e", "f": "f", "k": "k", "c_psi": r"c_\psi",
              "kappa": r"\kappa^*", "c_y": "c_y", "k_y": "k_y", "I_p": "I_p", "r": "r", "h": "h",
              "C_gyr": r"C_{gyr}", "V": "V"}


def si_symbol(name: str) -> str:
    r"""Mathtext symbol of a physical quantity, e.g. ``c_psi`` -> ``c_\psi`` (the name itself if unknown).

    Parameters
    ----------
    name : str
        Quantity name.

    Returns
    -------
    str
    """
    return SI_SYMBOLS.get(name, name.replace("_", r"\_"))


def tex_unit(unit: str) -> str:
    """A unit string for mathtext labels: powers raised (``kg m^2`` -> ``kg m$^2$``), ``deg`` as the degree sign.

    Parameters
    ----------
    unit : str

    Returns
    -------
    str
    """
    out = re.sub(r"\^(-?\d+)", r"$^{\1}$", unit)
    return out.replace("deg", "°")


def format_levels(values) -> list:
    """Level values in one consistent format: ``:g`` when every value reads without exponent, else
    engineering notation (mantissa x 10^(3n)) for all of them.

    Parameters
    ----------
    values : sequence of float

    Returns
    -------
    list of str
        Mathtext-ready strings (no ``$``).
    """
    vals = [float(v) for v in values]
    plain = [f"{v:g}" for v in vals]
    if not any("e" in s for s in plain):
        return plain
    out = []
    for v in vals:
        if v == 0:
            out.append("0")
            continue
        exp = int(np.floor(np.log10(abs(v)) / 3) * 3)
        mant = v / 10 ** exp
        out.append(f"{mant:.3g}" if exp == 0 else f"{mant:.3g}\\times10^{{{exp}}}")
    return out


_GREEK = ("alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "kappa", "lambda", "mu", "nu",
          "xi", "pi", "rho", "sigma", "tau", "phi", "chi", "psi", "omega")


def tex_symbol(latex: str) -> str:
    r"""A parameter's symbol made safe for mathtext: a plain name such as ``c_psi`` (user models without an
    explicit LaTeX form) becomes ``c_{\psi}``, ``C_Falpha`` ``C_{F\alpha}``, ``sigma`` ``\sigma``; a symbol with
    a backslash or braces is returned unchanged.

    Parameters
    ----------
    latex : str

    Returns
    -------
    str
    """
    if "\\" in latex or "{" in latex:
        return latex

    def greek(word):
        for g in sorted(_GREEK, key=len, reverse=True):
            if word.endswith(g) and (word == g or word[-len(g) - 1].isupper() or len(word) > len(g)):
                head = word[: -len(g)]
                return head + ("\\varphi" if g == "phi" else "\\" + g)
        return word

    base, _, sub = latex.partition("_")
    base = greek(base) if base in _GREEK else base
    if not sub:
        return base
    return f"{base}_{{{greek(sub)}}}"


def axis_label(model, name: str) -> str:
    r"""Axis label with the book symbol and unit, e.g. ``$\underline{V}$ [-]``.

    Parameters
    ----------
    model : Model
    name : str
        Parameter name.
    """
    spec = model.parameter_specs[name]
    return f"${tex_symbol(spec.latex)}$ {tex_unit(spec.unit)}"


@dataclass
class StabilityMap:
    """Stability boundaries and unstable-mode counts in a plane of two parameters, per level.

    Made by :func:`stability_map` (non-dimensional) or :func:`dimensional_map` (SI);
    :meth:`plot` draws it.

    Attributes
    ----------
    model : LinearModel
        The model mapped.
    x, y : tuple (name, lo, hi)
        The axes with float limits (SI on a dimensional map).
    x_label, y_label : str
        Axis labels with symbol and unit.
    swept : str or None
        The parameter given as a list of levels.
    levels : list
        Level values (``[None]`` without a swept parameter).
    level_labels : list of str
        Label of each level (``""`` without a swept parameter).
    curves : list of list
        Traced boundaries of each level: :class:`~shimmy_sym.stability.tracing.Boundary`, on a dimensional
        map :class:`~shimmy_sym.dimensional.DimensionalBoundary`.
    X, Y : ndarray
        Grid of the shading, ``resolution x resolution``.
    unstable : list of tuple or None
        Per level ``(oscillatory_pairs, real_roots)`` int arrays on the grid; None when computed with
        ``shade=False``.
    units : {"nondimensional", "SI"}
        Units of the axes and frequencies ("SI": a dimensional map, or a model in SI, :func:`si_model`).
    sides : list of list or None
        Per level, per curve: bool array, True where the curve bounds a stable region (the unstable-mode count
        is zero on one side), False where it only separates unstable regions; None where not computed (a
        D-subdivision curve carries its own ``stability`` flags).
    legend_labels : list of str
        Per level: the parameter's symbol, value and unit, e.g. ``$\\underline{c}_y$ = 4 [-]``.
    speed_unit : {"m/s", "km/h"}
        Unit of a speed axis of a dimensional map (its data too).
    frequency_unit : {"Hz", "rad/s"}
        Unit of the time frequencies of an SI map.
    modes_at : list of callable or None
        Per level: ``modes_at[i](x, y) -> (pairs, real)``, the counts at points of the chart (chart units), so
        that the shading's edges are drawn at the crossing points (:mod:`~shimmy_sym.plotting.edges`); None:
        the shading's edges lie half way between grid nodes.
    fixed : dict
        The scalar parameter values the map is computed at (the levels' parameter excluded; SI quantities on
        a dimensional map); with the model's defaults and the levels, :meth:`drawn_values`.
    """

    model: object
    x: tuple
    y: tuple
    x_label: str
    y_label: str
    swept: str | None
    levels: list
    level_labels: list
    curves: list
    X: np.ndarray
    Y: np.ndarray
    unstable: list | None
    units: str = "nondimensional"
    sides: list | None = None
    legend_labels: list | None = None
    speed_unit: str = "m/s"
    frequency_unit: str = "Hz"
    modes_at: list | None = field(default=None, repr=False, compare=False)
    fixed: dict = field(default_factory=dict, repr=False)

    def drawn_values(self) -> dict:
        """Every parameter value this map is drawn at: the model's defaults, the fixed values, the levels and
        the axis ranges (name -> list of values), as recorded on the Axes it is drawn into
        (``ax.shimmy_maps``), so that text about a figure can be generated from, or checked against, the data
        it is drawn from.

        Returns
        -------
        dict
        """
        defaults = self.units != "SI" or si_model(self.model)   # a dimensional map's fixed values are SI
        return drawn_values(self.model, self.x, self.y, self.fixed, self.swept, self.levels, defaults=defaults)

    @property
    def boundaries(self) -> dict:
        """Dict level value (or None) -> list of traced boundaries, as ``ax.boundaries`` of a chart."""
        return dict(zip(self.levels, self.curves))

    @property
    def frequency_formats(self) -> dict:
        """Format of the frequency labels by kind, ``{"path": ..., "time": ...}``."""
        if self.units == "SI":
            return {"path": "{:.3g} rad/m", "time": "{:.3g} " + self.frequency_unit}
        return {"path": r"$\underline{{\omega}}_s$={:.2g}", "time": r"$\underline{{\omega}}$={:.2g}"}

    @property
    def frequency_label(self) -> dict:
        """What the frequency labels are, by kind, for legends and captions."""
        if self.units == "SI":
            return {"path": "path frequency [rad/m]", "time": f"frequency [{self.frequency_unit}]"}
        return {"path": r"path frequency $\underline{\omega}_s$ [-]", "time": r"frequency $\underline{\omega}$ [-]"}

    def check_frequency(self, frequency=None) -> str:
        """The frequency kind written along the boundaries; ``None``: path frequency on a non-dimensional map,
        time frequency (Hz) on an SI map.

        Parameters
        ----------
        frequency : {"path", "time"}, optional

        Returns
        -------
        str
        """
        if frequency is None:
            return "time" if self.units == "SI" else "path"
        if frequency not in FREQUENCIES:
            raise ValueError(f"frequency must be 'path' or 'time', got {frequency!r}")
        return frequency

    def frequencies(self, curve, frequency=None) -> np.ndarray:
        """The frequencies along an oscillatory boundary of this map.

        Parameters
        ----------
        curve : Boundary or DimensionalBoundary
            One of :attr:`curves`.
        frequency : {"path", "time"}, optional
            Path frequency ``omega_s`` ((6.22); rad/m on an SI map) or time frequency ``omega`` (Table 6.1;
            Hz on an SI map); default as :meth:`check_frequency`.

        Returns
        -------
        ndarray
        """
        frequency = self.check_frequency(frequency)
        if self.units == "SI":   # omega [rad/s], omega_s [rad/m] (dimensional curves, models in SI)
            if frequency == "path":
                return curve.omega_s
            omega = np.asarray(curve.omega)
            return omega / (2 * np.pi) if self.frequency_unit == "Hz" else omega
        return curve.omega_s if frequency == "path" else curve.omega

    def __repr__(self):
        counts = ", ".join(f"{label}: {len(c)} curves" for label, c in zip(self.level_labels, self.curves))
        name = getattr(self.model, "key", self.model)
        return (f"<StabilityMap {name} {self.x[0]} x {self.y[0]} ({self.units}); "
                f"{len(self.levels)} level{'s' if len(self.levels) != 1 else ''}: {counts}>")

    def plot(self, ax=None, *, shade=None, color=None, linestyle="-", label=None, frequency_labels=True,
             frequency=None, n_labels=3, level_labels=True, legend=True):
        """Draw the map: shaded unstable areas, boundaries, frequency and level labels; return the Axes.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            Draw into this Axes (overlay on an existing chart); a new figure otherwise.
        shade : bool, optional
            Shade unstable areas (grey, or the level's colour: oscillatory only, darker with more pairs; red:
            divergent); levels overlay with transparency.  Default: when the map has its shading grid.
        color : str, optional
            Matplotlib colour of all boundary lines; default: black for one level, one colour per level from a
            perceptually ordered colormap for several (with a legend entry each).
        linestyle : str
            Line style of the oscillatory boundaries (divergent ones are drawn in bold dashes when this is solid).
        label : str, optional
            Legend label of the boundary lines.
        frequency_labels : bool
            Write the frequency at a few points along each oscillatory boundary.
        frequency : {"path", "time"}, optional
            Which frequency to write (see :meth:`frequencies`).
        n_labels : int
            Frequency labels per curve.
        level_labels : bool
            Write the level value next to each level's boundaries (where there is room).
        legend : bool
            Draw the legend (levels, line styles, ``label``) outside the axes on the right.

        Returns
        -------
        matplotlib.axes.Axes
            With attribute ``boundaries``: dict level value (or None) -> list of traced boundaries
            (merged with those already drawn into ``ax``).
        """
        from shimmy_sym.plotting.draw import draw_map

        return draw_map(self, ax, shade_areas=shade, color=color, linestyle=linestyle, label=label,
                        frequency_labels=frequency_labels, frequency=frequency, n_labels=n_labels,
                        level_labels=level_labels, legend=legend)


def drawn_values(model, x, y, fixed, swept=None, levels=(), defaults=True) -> dict:
    """The parameter values a chart of ``model`` is drawn at (name -> list of values): the model's defaults
    (with ``defaults``), the scalar ``fixed`` values, the levels of ``swept`` and the axis ranges ``x``, ``y``
    (``(name, lo, hi)``); what :func:`~shimmy_sym.plotting.draw.record_map` records on the Axes.

    Parameters
    ----------
    model : LinearModel
    x, y : tuple (name, lo, hi)
    fixed : dict
    swept : str, optional
    levels : sequence of float
    defaults : bool
        Include ``model.parameters`` (not for a dimensional map, whose fixed values are SI quantities).

    Returns
    -------
    dict
    """
    axes = {x[0]: [float(x[1]), float(x[2])], y[0]: [float(y[1]), float(y[2])]}
    base = dict(getattr(model, "parameters", {})) if defaults else {}
    values = {k: [float(v)] for k, v in {**base, **fixed}.items()
              if v is not None and k not in axes and np.ndim(v) == 0 and not isinstance(v, str)}
    if swept:
        values[swept] = [float(v) for v in levels]
    return {**values, **axes}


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


#: bytes per node of a chart's shading grid held at once (the grids, the counts, the roots and companion
#: matrices of the counting): an estimate for the memory check
NODE_BYTES = 512


def _check_resolution(resolution):
    if isinstance(resolution, bool) or not isinstance(resolution, (int, np.integer)) or resolution < 2:
        raise ValueError(f"resolution must be an integer >= 2, got {resolution!r}")
    check_memory(f"a chart of resolution {int(resolution)} ({int(resolution) ** 2} nodes)",
                 float(resolution) ** 2 * NODE_BYTES)


def _grid(x, y, resolution):
    return np.meshgrid(np.linspace(x[1], x[2], resolution), np.linspace(y[1], y[2], resolution))


def si_model(model) -> bool:
    """True when a model's parameters are physical quantities in SI (time in s: a user model such as the
    landing gear, or ``rigid_wheel``), False for the book's non-dimensional groups (units ``[-]``).

    The speed ``V`` decides when the model has one (``[m/s]``); otherwise any parameter with a unit.

    Parameters
    ----------
    model : Model or DelayModel

    Returns
    -------
    bool
    """
    specs = getattr(model, "parameter_specs", {}) or {}
    if "V" in specs:
        return specs["V"].unit.strip("[] ") == "m/s"
    return any(spec.unit.strip("[] ") not in ("", "-") for spec in specs.values())


def stability_map(model, x, y, *, shade=True, resolution=160, seed_grid=(41, 41), progress=False,
                  frequency_unit=None, **fixed) -> StabilityMap:
    """Compute the stability map of ``model`` in the (x, y) plane: traced boundaries and unstable-mode counts.

    Parameters
    ----------
    model : Model or DelayModel
        A delay model (Von Schlippe, exact string) is traced by D-subdivision and counted by the
        argument principle.
    x, y : tuple (name, lo, hi)
        Chart parameters and ranges, as for :func:`~shimmy_sym.stability.tracing.trace`.
    shade : bool
        Count the unstable modes on the grid (for the shading; ``False`` skips that work).
    resolution : int
        Grid nodes per axis of the counts (boundaries are traced, not gridded).
    seed_grid : (int, int)
        Seed grid of the tracer.
    progress : bool
        Show a progress bar (tqdm) over the levels.
    frequency_unit : {"Hz", "rad/s"}, optional
        Unit of the time frequencies of a model in SI (:func:`si_model`: a user model with physical units);
        default Hz.  Its map has ``units="SI"`` (frequencies labelled in Hz, rad/s or rad/m, not in the book's
        non-dimensional notation).  Refused for the non-dimensional models.
    **fixed
        Other parameters.  One of them may be a list of levels, e.g. ``k=[0, 0.1, 0.2]``: one set of
        boundaries (and counts) per level.

    Returns
    -------
    StabilityMap

    Examples
    --------
    >>> import shimmy_sym as ss
    >>> sm = ss.stability_map(ss.model("trailing_wheel"), x=("V", 0.05, 20), y=("e", -1, 5), k=[0, 0.2])
    ... # doctest: +SKIP
    >>> ax = sm.plot()                                                     # doctest: +SKIP
    """
    _check_resolution(resolution)
    si = si_model(model)
    if frequency_unit is not None and not si:
        raise ValueError(f"frequency_unit={frequency_unit!r} applies to models in SI (a user model with physical "
                         "units) or to dimensional maps; this model's frequencies are non-dimensional")
    if si:
        check_units(frequency_unit=frequency_unit or "Hz")
    swept, configs = _levels(fixed)
    for cfg in configs:
        x_axis, y_axis, _ = validate_plane(model, x, y, cfg)
    X, Y = _grid(x_axis, y_axis, resolution)
    xn, yn = x_axis[0], y_axis[0]
    levels, curves, unstable = [], [], [] if shade else None
    for cfg in _bar(configs, progress, f"levels of {swept}"):
        if shade:
            unstable.append(_modes_where_defined(model, {xn: X, yn: Y}, cfg))
        curves.append(trace(model, x=x, y=y, seed_grid=seed_grid, **cfg))
        levels.append(cfg.get(swept) if swept else None)
    sides = [[_stable_side(model, b, x_axis, y_axis, cfg) for b in level_curves]
             for level_curves, cfg in zip(curves, configs)]
    if swept:
        spec = model.parameter_specs[swept]
        values = format_levels(levels)
        texts = [f"${tex_symbol(spec.latex)}={v}$" for v in values]
        legend = [f"${tex_symbol(spec.latex)}$ = ${v}$ {tex_unit(spec.unit)}" for v in values]
    else:
        texts, legend = [""], [""]
    units = dict(units="SI", frequency_unit=frequency_unit or "Hz") if si else {}
    modes_at = [partial(_modes_at_points, model, xn, yn, cfg) for cfg in configs] if shade else None
    return StabilityMap(model, x_axis, y_axis, axis_label(model, xn), axis_label(model, yn), swept, levels, texts,
                        curves, X, Y, unstable, sides=sides, legend_labels=legend, modes_at=modes_at,
                        fixed={k: v for k, v in configs[0].items() if k != swept}, **units)


def _modes_at_points(model, xn, yn, cfg, x, y):
    """The unstable-mode counts at points ``(x, y)`` of a chart (the shading's verdict, for its edges)."""
    return unstable_modes(model, **{xn: x, yn: y}, **cfg)


def _modes_where_defined(model, grid: dict, cfg: dict):
    """``unstable_modes`` on the chart grid; nodes where the polynomial drops order (``a_0 = 0``: a root at
    infinity, the count undefined) are NaN (left blank and marked by the shading) and counted in one warning,
    instead of failing the whole chart."""
    try:
        return unstable_modes(model, **grid, **cfg)
    except ValueError as exc:
        if "is not defined at" in str(exc):          # a root on the contour (tyre memory): node by node
            return _modes_node_by_node(model, grid, cfg)
        if "drops order" not in str(exc) or not callable(getattr(model, "coefficients", None)):
            raise
    coeffs = np.asarray(model.coefficients(**grid, **cfg))
    undefined = coeffs[..., 0] == 0
    shape = undefined.shape
    pairs, real = np.full(shape, np.nan), np.full(shape, np.nan)
    ok = ~undefined
    flat = {k: np.broadcast_to(v, shape)[ok] for k, v in grid.items()}
    p, r = unstable_modes(model, **flat, **cfg)
    pairs[ok], real[ok] = p, r
    n = int(undefined.sum())
    warnings.warn(f"shimmy_sym: {n} of {undefined.size} chart grid nodes are undefined (a_0 = 0: the "
                  "characteristic polynomial drops order, a root at infinity); they are left unshaded and "
                  "marked", RuntimeWarning, stacklevel=3)
    return pairs, real


def _modes_node_by_node(model, grid: dict, cfg: dict):
    """``unstable_modes`` row by row of the grid, and node by node in the rows where the count is not defined
    (a characteristic root on the imaginary axis, e.g. at p = 0 where e = -t): those nodes are NaN, counted in
    one warning."""
    shape = np.broadcast_shapes(*(np.shape(v) for v in grid.values()))
    flat = {k: np.broadcast_to(v, shape).reshape(-1) for k, v in grid.items()}
    pairs, real = np.full(int(np.prod(shape)), np.nan), np.full(int(np.prod(shape)), np.nan)
    row = shape[-1] if shape else 1
    for s in range(0, pairs.size, row):
        part = {k: v[s:s + row] for k, v in flat.items()}
        try:
            pairs[s:s + row], real[s:s + row] = unstable_modes(model, **part, **cfg)
            continue
        except ValueError as exc:
            if "is not defined at" not in str(exc):
                raise
        for i in range(s, min(s + row, pairs.size)):
            try:
                pairs[i], real[i] = unstable_modes(model, **{k: v[i] for k, v in flat.items()}, **cfg)
            except ValueError as exc:
                if "is not defined at" not in str(exc):
                    raise
    n = int(np.isnan(pairs).sum())
    warnings.warn(f"shimmy_sym: {n} of {pairs.size} chart grid nodes are undefined (a characteristic root on "
                  "the imaginary axis, where the root count is not defined); they are left unshaded and marked",
                  RuntimeWarning, stacklevel=4)
    return pairs.reshape(shape), real.reshape(shape)


SIDE_STEP = 4e-3
"""Offset (in units of the chart box) of the two points either side of a curve whose counts decide its style."""


def _stable_side(model, b, x, y, cfg):
    """True where a traced curve bounds a stable region: the unstable-mode count is zero on one side of it.

    The counts are taken a small step (:data:`SIDE_STEP` of the box) along the normal on either side; a
    D-subdivision curve keeps its own flags (None is returned).
    """
    if getattr(b, "stability", None) is not None or len(b) < 2:
        return None
    sx, sy = np.ptp(x[1:]), np.ptp(y[1:])
    u, v = (np.asarray(b.x) - x[1]) / sx, (np.asarray(b.y) - y[1]) / sy
    tu, tv = np.gradient(u), np.gradient(v)
    norm = np.hypot(tu, tv)
    norm[norm == 0] = 1.0
    nu, nv = -tv / norm, tu / norm
    counts = []
    for sgn in (1.0, -1.0):
        px = np.clip(u + sgn * SIDE_STEP * nu, 0.0, 1.0) * sx + x[1]
        py = np.clip(v + sgn * SIDE_STEP * nv, 0.0, 1.0) * sy + y[1]
        with np.errstate(all="ignore"):
            counts.append(np.asarray(model.unstable_count(**{**cfg, x[0]: px, y[0]: py})))
    stable = (counts[0] == 0) | (counts[1] == 0)
    # a point at a crossing of two curves may see unstable on both sides: keep isolated False points solid
    if stable.size > 2:
        lone = ~stable & np.concatenate([[True], stable[:-1]]) & np.concatenate([stable[1:], [True]])
        stable = stable | lone
    return stable


#: mathtext symbols of a tyre file's axes (the MF notation: F_z the vertical load, p_i the inflation pressure)
TYRE_AXIS_SYMBOLS = {"load": "$F_z$", "pressure": "$p_i$"}
#: axis labels of a tyre file's axes (what the symbol is, as the MF notation is not the chapter's)
TYRE_AXIS_LABELS = {"load": "wheel load $F_z$", "pressure": "inflation pressure $p_i$"}


def dimensional_map(params, model, x, y, *, tyre=None, shade=True, resolution=160, seed_grid=(41, 41),
                    progress=False, speed_unit="m/s", frequency_unit="Hz", **fixed) -> StabilityMap:
    """The stability map of a dimensional configuration in a plane of two physical quantities (SI).

    Every grid node and boundary point is mapped to the model's non-dimensional parameters by
    (6.10)/(6.40) (:func:`~shimmy_sym.dimensional.trace_dimensional`).

    Parameters
    ----------
    params : Parameters
        The configuration (:class:`~shimmy_sym.units.Parameters`).
    model : str or Model
        ``"trailing_wheel"`` or ``"yaw_lateral"``.
    x, y : tuple (quantity, lo, hi)
        Axes in physical quantities (SI, or strings with unit such as ``"120 km/h"``).
    tyre : str, optional
        Tyre model of ``trailing_wheel``.
    shade, resolution, seed_grid, progress
        As for :func:`stability_map`.
    speed_unit : {"m/s", "km/h"}
        Unit of a speed axis: its limits, grid, curve points and label (numbers given without a unit are m/s).
    frequency_unit : {"Hz", "rad/s"}
        Unit of the time frequencies written along the boundaries.
    **fixed
        Quantities replacing those of ``params``; one may be a list of levels.

    An axis (or a fixed value, or the list of levels) may be a ``[tir]`` set's wheel ``load`` [N] or
    ``pressure`` [Pa] (strings with unit: ``"4 kN"``, ``"2.3 bar"``): a, sigma, t and C_Falpha then come from
    the tyre file at every grid node and traced point (:func:`~shimmy_sym.dimensional.model_values`), so the
    boundaries are traced in that plane as in any other.  The chart shows load in kN and pressure in bar (the
    map's axes, grid and curve points are in those units, as a speed axis is in ``speed_unit``).

    Returns
    -------
    StabilityMap
        With ``units="SI"``; its curves are :class:`~shimmy_sym.dimensional.DimensionalBoundary`.
    """
    from shimmy_sym.dimensional import TYRE_AXIS_UNITS, axis_unit, model_values, si_value, trace_dimensional

    _check_resolution(resolution)
    check_units(speed_unit, frequency_unit)
    m = model if isinstance(model, LinearModel) else get_model(model, tyre)
    swept, configs = _levels(fixed)
    levels, curves, unstable = [], [], [] if shade else None
    for cfg in _bar(configs, progress, f"levels of {swept}"):
        curves.append(trace_dimensional(params, m, x=x, y=y, seed_grid=seed_grid, **cfg))  # validates the axes
        if not levels:
            x_axis, y_axis = ((a[0], si_value(a[0], a[1]), si_value(a[0], a[2])) for a in (x, y))
            X, Y = _grid(x_axis, y_axis, resolution)
        if shade:   # the grid through the same map as the tracer (a tyre's load/pressure: through the tyre)
            nd = model_values(params, m, {**{k: si_value(k, v) for k, v in cfg.items()}, x_axis[0]: X, y_axis[0]: Y})
            unstable.append(unstable_modes(m, **{k: v for k, v in nd.items() if k in m.parameter_specs}))
        levels.append(cfg.get(swept) if swept else None)

    def factor(name):     # SI -> the unit on the chart: speed in speed_unit, a tyre's load in kN, pressure in bar
        if name == "V":
            return SPEED_UNITS[speed_unit]
        return TYRE_AXIS_UNITS[name][1] if name in TYRE_AXIS_UNITS else 1.0

    def symbol(name):
        return TYRE_AXIS_SYMBOLS.get(name) or f"${si_symbol(name)}$"

    if swept:
        values = format_levels([si_value(swept, v) * factor(swept) for v in levels])
        texts = [f"{symbol(swept)[:-1]}={v}$" for v in values]
        legend = [f"{symbol(swept)} = ${v}$ [{tex_unit(axis_unit(swept, speed_unit))}]" for v in values]
    else:
        texts, legend = [""], [""]
    labels = [f"{TYRE_AXIS_LABELS.get(a[0], symbol(a[0]))} [{tex_unit(axis_unit(a[0], speed_unit))}]"
              for a in (x_axis, y_axis)]
    fx, fy = factor(x_axis[0]), factor(y_axis[0])
    if (fx, fy) != (1.0, 1.0):   # axes in their chart units: limits, grid and curve points
        x_axis, y_axis = (x_axis[0], x_axis[1] * fx, x_axis[2] * fx), (y_axis[0], y_axis[1] * fy, y_axis[2] * fy)
        X, Y = X * fx, Y * fy
        curves = [[replace(b, x=b.x * fx, y=b.y * fy) for b in level] for level in curves]
    def modes_at(cfg, x, y):   # chart units -> SI -> the model's parameters, as the grid above
        nd = model_values(params, m, {**{k: si_value(k, v) for k, v in cfg.items()}, x_axis[0]: x / fx,
                                      y_axis[0]: y / fy})
        return unstable_modes(m, **{k: v for k, v in nd.items() if k in m.parameter_specs})

    return StabilityMap(m, x_axis, y_axis, *labels, swept, levels, texts, curves, X, Y, unstable, units="SI",
                        legend_labels=legend, speed_unit=speed_unit, frequency_unit=frequency_unit,
                        modes_at=[partial(modes_at, cfg) for cfg in configs] if shade else None,
                        fixed={k: v for k, v in configs[0].items() if k != swept})
