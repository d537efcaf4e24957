"""Stability maps: the computation behind a stability chart, as a result object that draws itself.

:func:`stability_map` traces the boundaries of every level and counts the unstable modes on a grid;
:meth:`StabilityMap.plot` draws the result (:mod:`shimmy_sym.plotting.draw`).  Computing a map imports
no matplotlib; :func:`~shimmy_sym.plotting.charts.stability_chart` is ``stability_map(...).plot(ax)``.
:func:`dimensional_map` is the same map in a plane of two physical quantities, with SI labels.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from shimmy_sym.numeric import LinearModel, model as get_model
from shimmy_sym.progress import progress as _bar
from shimmy_sym.stability.tracing import trace, unstable_modes, validate_plane

__all__ = ["StabilityMap", "stability_map", "dimensional_map", "axis_label", "FREQUENCIES"]

FREQUENCIES = ("path", "time")


def axis_label(model, name: str) -> str:
    r"""Axis label with the book symbol and unit, e.g. ``$\underline{V}$ [-]``.

    Parameters
    ----------
    model : Model
    name : str
        Parameter name.
    """
    spec = model.parameter_specs[name]
    return f"${spec.latex}$ {spec.unit}"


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
        Units of the axes and frequencies.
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

    @property
    def boundaries(self) -> dict:
        """Dict level value (or None) -> list of traced boundaries, as ``ax.boundaries`` of a chart."""
        return dict(zip(self.levels, self.curves))

    @property
    def frequency_formats(self) -> dict:
        """Format of the frequency labels by kind, ``{"path": ..., "time": ...}``."""
        if self.units == "SI":
            return {"path": "{:.3g} rad/m", "time": "{:.3g} Hz"}
        return {"path": "{:.2g}", "time": "{:.2g}"}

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
        if self.units == "SI":
            return curve.omega_s if frequency == "path" else curve.frequency
        return curve.omega_s if frequency == "path" else curve.omega

    def __repr__(self):
        counts = ", ".join(f"{label}: {len(c)} curves" for label, c in zip(self.level_labels, self.curves))
        name = getattr(self.model, "key", self.model)
        return (f"<StabilityMap {name} {self.x[0]} x {self.y[0]} ({self.units}); "
                f"{len(self.levels)} level{'s' if len(self.levels) != 1 else ''}: {counts}>")

    def plot(self, ax=None, *, shade=None, color="k", linestyle="-", label=None, frequency_labels=True,
             frequency=None, n_labels=3, level_labels=True):
        """Draw the map: shaded unstable areas, boundaries, frequency and level labels; return the Axes.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            Draw into this Axes (overlay on an existing chart); a new figure otherwise.
        shade : bool, optional
            Shade unstable areas (grey: oscillatory only, darker with more pairs; red: divergent); levels
            overlay with transparency.  Default: when the map has its shading grid.
        color : str
            Matplotlib colour of the boundary lines.
        linestyle : str
            Line style of the oscillatory boundaries (divergent ones are dashed when this is solid).
        label : str, optional
            Legend label of the boundary lines.
        frequency_labels : bool
            Write the frequency at a few points along each oscillatory boundary.
        frequency : {"path", "time"}, optional
            Which frequency to write (see :meth:`frequencies`).
        n_labels : int
            Frequency labels per curve.
        level_labels : bool
            Write the level value next to each level's boundaries.

        Returns
        -------
        matplotlib.axes.Axes
            With attribute ``boundaries``: dict level value (or None) -> list of traced boundaries
            (merged with those already drawn into ``ax``).
        """
        from shimmy_sym.plotting.draw import draw_map

        return draw_map(self, ax, shade_areas=shade, color=color, linestyle=linestyle, label=label,
                        frequency_labels=frequency_labels, frequency=frequency, n_labels=n_labels,
                        level_labels=level_labels)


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


def _check_resolution(resolution):
    if not isinstance(resolution, (int, np.integer)) or resolution < 2:
        raise ValueError(f"resolution must be an integer >= 2, got {resolution!r}")


def _grid(x, y, resolution):
    return np.meshgrid(np.linspace(x[1], x[2], resolution), np.linspace(y[1], y[2], resolution))


def stability_map(model, x, y, *, shade=True, resolution=160, seed_grid=(41, 41), progress=False,
                  **fixed) -> StabilityMap:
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
    swept, configs = _levels(fixed)
    for cfg in configs:
        x_axis, y_axis, _ = validate_plane(model, x, y, cfg)
    X, Y = _grid(x_axis, y_axis, resolution)
    xn, yn = x_axis[0], y_axis[0]
    levels, curves, unstable = [], [], [] if shade else None
    for cfg in _bar(configs, progress, f"levels of {swept}"):
        if shade:
            unstable.append(unstable_modes(model, **{xn: X, yn: Y}, **cfg))
        curves.append(trace(model, x=x, y=y, seed_grid=seed_grid, **cfg))
        levels.append(cfg.get(swept) if swept else None)
    texts = [f"${model.parameter_specs[swept].latex}={v:g}$" if swept else "" for v in levels]
    return StabilityMap(model, x_axis, y_axis, axis_label(model, xn), axis_label(model, yn), swept, levels, texts,
                        curves, X, Y, unstable)


def dimensional_map(params, model, x, y, *, tyre=None, shade=True, resolution=160, seed_grid=(41, 41),
                    progress=False, **fixed) -> StabilityMap:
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
    **fixed
        Quantities replacing those of ``params``; one may be a list of levels.

    Returns
    -------
    StabilityMap
        With ``units="SI"``; its curves are :class:`~shimmy_sym.dimensional.DimensionalBoundary`.
    """
    from shimmy_sym.dimensional import si_value, trace_dimensional
    from shimmy_sym.units import QUANTITIES

    _check_resolution(resolution)
    m = model if isinstance(model, LinearModel) else get_model(model, tyre)
    swept, configs = _levels(fixed)
    levels, curves, unstable = [], [], [] if shade else None
    for cfg in _bar(configs, progress, f"levels of {swept}"):
        curves.append(trace_dimensional(params, m, x=x, y=y, seed_grid=seed_grid, **cfg))  # validates the axes
        if not levels:
            x_axis, y_axis = ((a[0], si_value(a[0], a[1]), si_value(a[0], a[2])) for a in (x, y))
            X, Y = _grid(x_axis, y_axis, resolution)
        if shade:
            nd = params.nondimensional(m.name, {**{k: si_value(k, v) for k, v in cfg.items()}, x_axis[0]: X, y_axis[0]: Y})
            unstable.append(unstable_modes(m, **{k: v for k, v in nd.items() if k in m.parameter_specs}))
        levels.append(cfg.get(swept) if swept else None)
    texts = [f"{swept} = {v:g} {QUANTITIES[swept].unit}" if swept else "" for v in levels]
    return StabilityMap(m, x_axis, y_axis, *(f"{a[0]} [{QUANTITIES[a[0]].unit}]" for a in (x_axis, y_axis)), swept,
                        levels, texts, curves, X, Y, unstable, units="SI")
