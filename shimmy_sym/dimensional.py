"""Stability boundaries of a dimensional configuration, with SI axes and SI results.

:func:`trace_dimensional` traces in a plane of two *physical* quantities
(e.g. speed in km/h and caster in m) of a :class:`~shimmy_sym.units.Parameters`
set: every point of the SI box is mapped to the model's non-dimensional
parameters by (6.10)/(6.40), so the chart stays exact also when a reference
quantity changes across it (``I = I_z + m e^2``: at constant physical
damping ``k`` the non-dimensional ``k_`` falls with the caster, and the speed
scale changes, the reinterpretation the text describes after Fig. 6.4).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from shimmy_sym.numeric import LinearModel, Model, model as get_model
from shimmy_sym.numeric.planes import grid_size
from shimmy_sym.stability.tracing import Boundary, check_h_max, trace_plane
from shimmy_sym.units import QUANTITIES, Parameters, parse_quantity

__all__ = ["DimensionalBoundary", "trace_dimensional", "operating_point", "si_value", "parse_si_axis",
           "dimensional_model", "check_units", "model_values", "axis_unit", "SPEED_UNITS", "FREQUENCY_UNITS",
           "TYRE_AXIS_UNITS"]

SPEED_UNITS = {"m/s": 1.0, "km/h": 3.6, "mph": 1 / 0.44704, "kn": 3600 / 1852}
"""Speed units of dimensional results (axes, labels, CSV, JSON): unit -> factor from m/s."""
FREQUENCY_UNITS = {"Hz": 1.0 / (2 * np.pi), "rad/s": 1.0}
"""Time-frequency units of dimensional results: unit -> factor from rad/s."""

TYRE_AXIS_UNITS = {"load": ("kN", 1e-3), "pressure": ("bar", 1e-5)}
"""The tyre-file axes of a chart (a set with a ``[tir]`` table): name -> (display unit, factor from SI: N, Pa)."""

#: the per-point keys of :meth:`DimensionalBoundary.to_dict` for each unit
_SPEED_KEYS = {"m/s": "speed_m_s", "km/h": "speed_km_h", "mph": "speed_mph", "kn": "speed_kn"}
_FREQUENCY_KEYS = {"Hz": "frequency_hz", "rad/s": "omega_rad_s"}


def check_units(speed_unit="m/s", frequency_unit="Hz"):
    """Refuse unknown units of dimensional results (before any computation).

    Parameters
    ----------
    speed_unit : str
        One of :data:`SPEED_UNITS`.
    frequency_unit : str
        One of :data:`FREQUENCY_UNITS`.
    """
    if speed_unit not in SPEED_UNITS:
        raise ValueError(f"speed_unit must be one of {list(SPEED_UNITS)}, got {speed_unit!r}")
    if frequency_unit not in FREQUENCY_UNITS:
        raise ValueError(f"frequency_unit must be one of {list(FREQUENCY_UNITS)}, got {frequency_unit!r}")


@dataclass
class DimensionalBoundary:
    """A traced boundary in SI units.

    Attributes
    ----------
    kind : {"oscillatory", "divergent"}
    closed : bool
    x_name, y_name : str
        Quantities of the axes (:data:`~shimmy_sym.units.QUANTITIES`).
    x, y : ndarray
        Points [SI units of the quantities].
    speed : ndarray
        Forward speed along the curve [m/s] (``speed_kmh`` in km/h).
    omega : ndarray
        Time frequency of the crossing pair [rad/s] (``frequency`` in Hz).
    omega_s : ndarray
        Path frequency [rad/m]; ``wavelength = 2 pi / omega_s`` [m].
    boundary : Boundary
        The same curve with the model's non-dimensional frequencies.
    """

    kind: str
    closed: bool
    x_name: str
    y_name: str
    x: np.ndarray
    y: np.ndarray
    speed: np.ndarray
    omega: np.ndarray
    omega_s: np.ndarray
    boundary: Boundary

    @property
    def speed_kmh(self):
        return 3.6 * self.speed

    @property
    def frequency(self):
        return self.omega / (2 * np.pi)

    @property
    def wavelength(self):
        with np.errstate(divide="ignore"):
            return 2 * np.pi / self.omega_s

    def __repr__(self):
        xs, ys = np.asarray(self.x), np.asarray(self.y)
        span = (f", {self.x_name} in [{xs.min():.4g}, {xs.max():.4g}] (SI), {self.y_name} in [{ys.min():.4g}, {ys.max():.4g}]"
                if len(xs) else "")
        return f"<DimensionalBoundary {self.kind}: {len(xs)} points{span}{', closed' if self.closed else ''}>"

    def __len__(self):
        return len(self.x)

    def crossings(self, name: str, value) -> np.ndarray:
        """The other coordinate where the curve crosses ``name = value`` (SI or a string with unit).

        Parameters
        ----------
        name : str
            Axis quantity held fixed.
        value : float or str
            Its value, SI or with unit (``"60 km/h"``).
        """
        return self.boundary.crossings(name, si_value(name, value))

    def to_dict(self, speed_unit=None, frequency_unit=None) -> dict:
        """JSON-ready dict, in SI units unless units are asked for.

        Parameters
        ----------
        speed_unit : {"m/s", "km/h"}, optional
            Unit of a speed axis (``x``/``y`` values and ``x_unit``/``y_unit``) and of the speed column
            (key ``speed_m_s`` or ``speed_km_h``).  Default: m/s.
        frequency_unit : {"Hz", "rad/s"}, optional
            The time frequency of the crossing pair in this unit only (key ``frequency_hz`` or
            ``omega_rad_s``).  Default: both.

        Returns
        -------
        dict
            ``kind, closed, x_name, y_name, x_unit, y_unit, x, y``, the speed, the time frequency,
            ``omega_s_rad_m`` (path frequency [rad/m]) and ``wavelength_m`` [m].
        """
        check_units(speed_unit or "m/s", frequency_unit or "Hz")
        speed_unit = speed_unit or "m/s"
        out = {"kind": self.kind, "closed": bool(self.closed), "x_name": self.x_name, "y_name": self.y_name}
        for axis, name, values in (("x", self.x_name, self.x), ("y", self.y_name, self.y)):
            unit, factor = _si_unit(name), 1.0
            if name == "V":
                unit, factor = speed_unit, SPEED_UNITS[speed_unit]
            out[f"{axis}_unit"] = unit
            out[f"{axis}_values"] = (np.asarray(values) * factor).tolist()
        out["x"], out["y"] = out.pop("x_values"), out.pop("y_values")
        out[_SPEED_KEYS[speed_unit]] = (self.speed * SPEED_UNITS[speed_unit]).tolist()
        for unit in ([frequency_unit] if frequency_unit else ["rad/s", "Hz"]):
            out[_FREQUENCY_KEYS[unit]] = (self.omega * FREQUENCY_UNITS[unit]).tolist()
        out["omega_s_rad_m"] = self.omega_s.tolist()
        out["wavelength_m"] = self.wavelength.tolist()
        return out


def si_value(name, value):
    """An SI value of a quantity: a number as it is, or a string/tuple with a unit parsed by
    :func:`~shimmy_sym.units.parse_quantity` (e.g. ``"150km/h"`` -> 41.67).

    Parameters
    ----------
    name : str
        Quantity name (a key of :data:`~shimmy_sym.units.QUANTITIES`).
    value : float, str or tuple
    """
    if name in TYRE_AXIS_UNITS:               # a tyre file's load [N] / pressure [Pa] ("4 kN", "2.3 bar")
        from shimmy_sym.tyres.setting import parse_load, parse_pressure
        if isinstance(value, str):
            return (parse_load if name == "load" else parse_pressure)(value)
        value = float(value)
        if not np.isfinite(value):
            raise ValueError(f"{name}: must be finite, got {value!r}")
        return value
    if isinstance(value, str) or isinstance(value, (tuple, dict)):
        return parse_quantity(name, value)
    return float(value)


def axis_unit(name: str, speed_unit: str = "m/s") -> str:
    """The unit of a quantity as written on a dimensional chart (``V`` in ``speed_unit``, load in kN,
    pressure in bar, every other quantity in SI).

    Parameters
    ----------
    name : str
        A quantity of :data:`~shimmy_sym.units.QUANTITIES` or a tyre axis (:data:`TYRE_AXIS_UNITS`).
    speed_unit : str
        Unit of the speed.

    Returns
    -------
    str
    """
    if name == "V":
        return speed_unit
    if name in TYRE_AXIS_UNITS:
        return TYRE_AXIS_UNITS[name][0]
    return QUANTITIES[name].unit


def _si_unit(name: str) -> str:
    return {"load": "N", "pressure": "Pa"}.get(name) or QUANTITIES[name].unit


def _need_tyre(params, name, label):
    if getattr(params, "tyre", None) is None:
        raise ValueError(f"{label} {name!r} is an axis of a tyre file: the parameter set needs a [tir] table "
                         "(file = ..., load = ...; docs/tyre_files.md)")


def model_values(params: Parameters, m, values: dict) -> dict:
    """The model's non-dimensional parameters at SI ``values`` (arrays broadcast), through the tyre file.

    ``values`` may hold a ``[tir]`` set's wheel ``load`` [N] and ``pressure`` [Pa]: a, sigma, t and C_Falpha
    then come from :meth:`~shimmy_sym.tyres.setting.TyreSetting.quantities` there (the tyre's
    :meth:`~shimmy_sym.tyres.tir.TirFile.linear`) before (6.10)/(6.40) maps them.

    Parameters
    ----------
    params : Parameters
    m : Model
    values : dict
        SI quantities replacing those of ``params``.

    Returns
    -------
    dict
        Parameter name -> value (those of ``params`` and ``values``; the model's defaults are not added).
    """
    return params.nondimensional(m.name, _si_quantities(params, values))


def _si_quantities(params: Parameters, values: dict) -> dict:
    """``values`` with a tyre's ``load`` / ``pressure`` replaced by the quantities the tyre gives there."""
    if "load" not in values and "pressure" not in values:
        return values
    out = {k: v for k, v in values.items() if k not in TYRE_AXIS_UNITS}
    out.update(params.tyre.quantities(values.get("load"), values.get("pressure")))
    return out


def parse_si_axis(axis, label, params=None):
    """``(quantity, lo, hi)`` with SI bounds, checked: known quantity, ``lo < hi``, positive where required.

    Parameters
    ----------
    axis : tuple (quantity, lo, hi)
        Bounds as numbers (SI) or strings with units.
    label : str
        ``"x"`` or ``"y"`` (for messages).
    params : Parameters, optional
        The set charted: a tyre axis ``load`` / ``pressure`` needs its ``[tir]`` table.
    """
    if not (isinstance(axis, (tuple, list)) and len(axis) == 3):
        raise ValueError(f"{label} must be (quantity, lo, hi), got {axis!r}")
    name, lo, hi = axis
    if name in TYRE_AXIS_UNITS:
        _need_tyre(params, name, f"{label} axis")
        lo, hi = si_value(name, lo), si_value(name, hi)
        if not 0 < lo < hi:
            raise ValueError(f"{label} range of {name!r} must have 0 < lo < hi, got [{lo}, {hi}] "
                             f"({_si_unit(name)})")
        return name, lo, hi
    if name not in QUANTITIES:
        raise ValueError(f"unknown quantity {name!r} for {label}; known: {sorted(QUANTITIES)} and, for a set "
                         f"with a [tir] tyre file, {list(TYRE_AXIS_UNITS)}")
    lo, hi = si_value(name, lo), si_value(name, hi)
    if not lo < hi:
        raise ValueError(f"{label} range of {name!r} must have lo < hi, got [{lo}, {hi}] (SI)")
    if QUANTITIES[name].positive and lo <= 0:
        raise ValueError(f"{label} range of {name!r} must be > 0, got lo = {lo}")
    return name, lo, hi


def dimensional_model(model, tyre):
    """The model a dimensional request works on (a name and tyre, or a model); ``ValueError`` if it cannot.

    Parameters
    ----------
    model : str or LinearModel
    tyre : str or None
    """
    m = model if isinstance(model, LinearModel) else get_model(model, tyre)
    if not m.si_tracing:
        raise ValueError(f"dimensional tracing is not available for the tyre model {m.tyre!r} (D-subdivision works "
                         "in the non-dimensional groups (6.10)): trace it with ss.trace")
    if m.name not in ("trailing_wheel", "yaw_lateral"):
        raise ValueError(f"dimensional tracing supports trailing_wheel and yaw_lateral; {m.name!r} is already "
                         "dimensional (use ss.trace with SI values)")
    return m


def _transform(params: Parameters, m: Model, xname, yname, overrides):
    names = list(m.parameter_specs)
    defaults = m.parameters

    def transform(X, Y):
        nd = model_values(params, m, {**overrides, xname: X, yname: Y})
        cols = []
        for n in names:
            value = nd.get(n, defaults[n])
            if value is None:
                raise ValueError(f"model {m.key!r} needs {n!r}; give the quantity it comes from")
            cols.append(np.broadcast_to(np.asarray(value, dtype=float), X.shape))
        return np.stack(cols, axis=-1)

    return transform


def trace_dimensional(params: Parameters, model, x, y, tyre=None, seed_grid=(41, 41), h_max=None,
                      **overrides) -> list[DimensionalBoundary]:
    """Trace the stability boundaries of a dimensional configuration in a plane of two quantities.

    Parameters
    ----------
    params : Parameters
        The configuration (SI).
    model : str or Model
        ``"trailing_wheel"`` or ``"yaw_lateral"``.
    x, y : tuple (quantity, lo, hi)
        Axes: quantity names of :data:`~shimmy_sym.units.QUANTITIES`, limits in SI or as strings with
        unit (``("V", "10 km/h", "150 km/h")``); for a set with a ``[tir]`` table also the tyre's ``load``
        [N] and ``pressure`` [Pa] (``("load", "1 kN", "8 kN")``): a, sigma, t and C_Falpha then come from the
        tyre file at every traced point (:func:`model_values`), and so do the speed and time scales.
    tyre : str, optional
        Tyre model of ``trailing_wheel``.
    seed_grid, h_max
        As for :func:`~shimmy_sym.stability.tracing.trace`.
    **overrides
        Quantities replacing those of ``params`` (SI or strings with unit); ``load`` / ``pressure`` too.

    Raises
    ------
    ValueError
        An unknown quantity, a bad range, a tyre axis without a ``[tir]`` table, an axis or fixed value of a
        quantity the tyre gives while the tyre is on an axis or fixed, a quantity that does not enter the model.

    Returns
    -------
    list of DimensionalBoundary
    """
    m = dimensional_model(model, tyre)
    x = parse_si_axis(x, "x", params)
    y = parse_si_axis(y, "y", params)
    if x[0] == y[0]:
        raise ValueError(f"x and y must be different quantities, both are {x[0]!r}")
    over = _check_fixed(params, overrides, (x[0], y[0]))
    transform = _transform(params, m, x[0], y[0], over)
    corners = transform(np.array([x[1], x[2], x[1], x[2]]), np.array([y[1], y[1], y[2], y[2]]))
    if x[0] not in _used(m, params, over, x[0]) or y[0] not in _used(m, params, over, y[0]):
        unused = [q for q in (x[0], y[0]) if q not in _used(m, params, over, q)]
        raise ValueError(f"quantity {unused[0]!r} does not enter model {m.key!r}")
    m.validate(**{n: corners[:, i] for i, n in enumerate(m.parameter_specs)})  # domains, e.g. V > 0
    nodes = grid_size(seed_grid)
    check_h_max(h_max)
    plane = m.mapped_boundary_plane(x, y, corners[0], transform, seed_grid=nodes)
    curves = trace_plane(plane, x, y, over, h_max)
    return [_to_si(b, params, m, plane, over) for b in curves]


def _check_fixed(params, fixed: dict, axes=()) -> dict:
    """SI values of the fixed quantities of a dimensional request (a tyre's ``load`` / ``pressure`` too), checked:
    known, not also an axis, not a quantity the tyre gives when the tyre is on an axis or fixed."""
    over = {}
    for k, v in fixed.items():
        if k not in QUANTITIES and k not in TYRE_AXIS_UNITS:
            raise ValueError(f"unknown quantity {k!r}; known: {sorted(QUANTITIES)} and, for a set with a [tir] "
                             f"tyre file, {list(TYRE_AXIS_UNITS)}")
        if k in TYRE_AXIS_UNITS:
            _need_tyre(params, k, "fixed value")
        over[k] = si_value(k, v)
        if k in axes:
            raise ValueError(f"quantity {k!r} is given twice: as an axis and as a fixed value")
    tyre_axes = [k for k in (*axes, *over) if k in TYRE_AXIS_UNITS]
    if tyre_axes:
        given = set(params.tyre.quantities())
        clash = sorted(given & (set(over) | set(axes)))
        if clash:
            raise ValueError(f"{', '.join(clash)} {'is' if len(clash) == 1 else 'are'} given by the tyre at each "
                             f"{' and '.join(tyre_axes)}; do not chart or fix {'it' if len(clash) == 1 else 'them'} "
                             "as well")
    return over


def _used(m, params, over, quantity):
    """Quantities that change the model's parameters (perturbation test)."""
    base = model_values(params, m, over)
    if quantity in TYRE_AXIS_UNITS:
        lin = params.tyre.linear()
        default = lin.Fz if quantity == "load" else lin.pressure
        value = over.get(quantity, float(default) if default is not None else 1.0)
    else:
        value = over.get(quantity, params.values.get(quantity, 1.0))
    bumped = model_values(params, m, {**over, quantity: value * 1.01 + 1e-3})
    changed = set(k for k in set(base) | set(bumped)
                  if not np.allclose(np.asarray(base.get(k, np.nan)), np.asarray(bumped.get(k, np.nan)),
                                     equal_nan=True))
    return {quantity} if changed else set()


def _time_scale(params: Parameters, m, values: dict):
    """The time scale ``T = sqrt(I / (C_Falpha a_o))`` [s] of (6.10)/(6.40) at SI ``values`` (arrays broadcast;
    a tyre's load and pressure give C_Falpha and a there)."""
    q = {**params.values, **_si_quantities(params, values)}
    if "C_Falpha" not in q:
        raise ValueError("missing quantity 'C_Falpha' (cornering stiffness C_Falpha) [N/rad]")
    a_o = q.get("a_ref", q.get("a"))
    if a_o is None:
        raise ValueError("missing quantity 'a' (half contact length) [m]")
    I = params.inertia(m.name, q.get("e", 0.0))
    return np.sqrt(I / (np.asarray(q["C_Falpha"]) * np.asarray(a_o)))


def _to_si(b: Boundary, params: Parameters, m: Model, plane, over) -> DimensionalBoundary:
    quantities = {**params.values, **over, b.x_name: b.x, b.y_name: b.y}
    speed = np.asarray(quantities["V"], dtype=float) * np.ones_like(b.x)
    omega = b.omega / _time_scale(params, m, {**over, b.x_name: b.x, b.y_name: b.y})
    with np.errstate(divide="ignore", invalid="ignore"):
        omega_s = np.where(speed > 0, omega / speed, 0.0)
    return DimensionalBoundary(kind=b.kind, closed=b.closed, x_name=b.x_name, y_name=b.y_name, x=b.x, y=b.y,
                               speed=speed, omega=omega, omega_s=omega_s, boundary=b)


def operating_point(params: Parameters, model, tyre=None, **overrides) -> dict:
    """Eigenvalues of a dimensional operating point, in SI: the least damped oscillatory mode.


    Parameters
    ----------
    params : Parameters
    model : str or Model
        ``"trailing_wheel"`` or ``"yaw_lateral"``.
    tyre : str, optional
    **overrides
        Quantities replacing those of ``params`` (SI or with unit).

    Returns
    -------
    dict
        ``stable`` (bool), ``growth`` (real part [1/s]), ``omega`` [rad/s], ``frequency`` [Hz],
        ``omega_s`` [rad/m], ``wavelength`` [m], ``speed`` [m/s], ``nondimensional`` (the model's parameters).
    """
    m = dimensional_model(model, tyre)
    over = {k: si_value(k, v) for k, v in overrides.items()}
    nd = params.nondimensional(m.name, over)
    nd = {k: float(v) for k, v in nd.items() if k in m.parameter_specs}
    roots = np.asarray(m.rightmost(**nd))   # every root (polynomial); those right of Re p = -1 (delay)
    if m.variable == "p":           # path roots: time roots s_ = V_ p (6.40)
        roots = roots * nd["V"]
    osc = roots[np.abs(roots.imag) > 1e-12 * np.maximum(np.abs(roots), 1e-300)]
    values = {**params.values, **over}
    scales = params.replace(**over).scales(m.name, values.get("e", 0.0))
    V = values["V"]
    lead = osc[np.argmax(osc.real)] if osc.size else roots[0]
    omega = abs(lead.imag) / scales["time"]
    return {"stable": bool(m.is_stable(**nd)), "growth": float(np.max(roots.real) / scales["time"]),
            "omega": float(omega), "frequency": float(omega / (2 * np.pi)), "omega_s": float(omega / V),
            "wavelength": float(2 * np.pi * V / omega) if omega > 0 else float("inf"), "speed": float(V),
            "nondimensional": nd}
