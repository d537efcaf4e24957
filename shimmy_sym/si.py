"""The one conversion layer between physical quantities and a model's parameters (issue 29).

Every public analysis of the package (``ss.trace``, the charts, ``ss.critical_speed``, ``ss.sensitivity``,
``ss.sweep``, ``ss.shimmy_probability``, ``ss.criticality``, ``ss.limit_cycles``, ``ss.simulate``,
``ss.continue_cycles``, ``ss.cycle_folds``, ``ss.mode_phasors``) takes, besides the model's own parameters
(the book's non-dimensional groups of (6.10)/(6.40) for ``trailing_wheel`` and ``yaw_lateral``), a
dimensional configuration: an :class:`~shimmy_sym.units.Parameters` set passed as ``params=P`` (or as the
argument after the model).  Then every other keyword is a physical quantity - a number in SI or a string
with its unit (``k="50 N m s/rad"``, ``K="4 N m"``, ``V=("10 km/h", "150 km/h")``, ``distance="40 m"``) - and
the result carries its units: ``result.units`` (a :class:`Units`) and ``result.si`` (a dict whose keys end in
their unit: ``speed_km_h``, ``omega_rad_s``, ``frequency_hz``, ``psi_amplitude_rad``, ``K_N_m`` ...).  Speeds
are reported in the set's speed unit (the unit its ``V`` was written in; m/s without one), frequencies in
rad/s and Hz, amplitudes in rad, moments in N m.

A user model (``path/to/file.py:factory``) is dimensional already: its parameters declare their units once
(``D.parameter("c_psi", 5e4, "[N m/rad]", ...)``), its time is in seconds.  The same calls accept strings with
units for it (``c_psi="50 kN m/rad"``, converted to the declared unit) and return the same ``.units``/``.si``,
with the scales one (:meth:`Units.for_model`).

The conversion of the groups is :meth:`Parameters.nondimensional` ((6.10), (6.40)) - nothing is converted a
second way here: a group's factor is measured on it (a quantity maps to the group of its name linearly; one
that changes several groups, like ``I`` or ``C_Falpha``, may be fixed or sampled but not be a sweep axis).
A function that takes a model and a parameter set (e.g. a future ``ss.modes``) gets the same behaviour by
``si.analysis(function, roles)`` and, for its results, a converter given to :func:`register`; see
:func:`analysis`.

No sympy here.
"""
from __future__ import annotations

import functools
import math
import re

import numpy as np

from shimmy_sym.dimensional import SPEED_UNITS
from shimmy_sym.nonlinear.parameters import SMALL_ANGLE_LIMIT
from shimmy_sym.units import QUANTITIES, UNITS, Parameters, normalise_unit as _normalise_unit, parse_quantity

__all__ = ["Units", "RUN_QUANTITIES", "SPEED_UNITS", "analysis", "prepare", "si_key", "parse_distribution",
           "SMALL_ANGLE_LIMIT", "warn_large_cycles", "traced", "charted", "register", "attach", "CONVERTERS"]



#: the quantities of a non-linear run or analysis that are not model parameters: name -> (meaning, SI unit, units)
RUN_QUANTITIES = {
    "K": ("dry-friction moment K (Sec. 6.5)", "N m", {"N m": 1.0, "kN m": 1e3, "N mm": 1e-3}),
    "delta": ("half the angle of play delta", "rad", {"rad": 1.0, "deg": math.pi / 180, "mrad": 1e-3}),
    "alpha_sl": ("sliding slip angle alpha_sl", "rad", {"rad": 1.0, "deg": math.pi / 180}),
    "psi0": ("initial yaw angle", "rad", {"rad": 1.0, "deg": math.pi / 180, "mrad": 1e-3}),
    "alpha0": ("initial transient slip angle", "rad", {"rad": 1.0, "deg": math.pi / 180}),
    "phi0": ("initial position of the friction element", "rad", {"rad": 1.0, "deg": math.pi / 180}),
    "distance": ("distance travelled", "m", {"m": 1.0, "km": 1e3}),
    "wheel_radius": ("wheel radius of the unbalance forcing", "m", {"m": 1.0, "mm": 1e-3, "cm": 1e-2}),
    "dpsi0": ("initial yaw angle per distance dpsi/ds", "rad/m", {"rad/m": 1.0, "deg/m": math.pi / 180}),
    "epsilon": ("regularisation of the tanh friction law (yaw angle per distance)", "rad/m",
                {"rad/m": 1.0, "deg/m": math.pi / 180}),
    "unbalance": ("unbalance: yaw moment per speed squared", "kg", {"kg": 1.0, "N m s^2/m^2": 1.0}),
}
#: run quantities measured as multiples of the moment, length, or 1/length scale, or angles (factor 1)
_RUN_SCALE = {"K": "moment", "distance": "length", "wheel_radius": "length", "dpsi0": "per_length",
              "epsilon": "per_length", "unbalance": "unbalance"}
_MODEL_FREE = ("characteristic",)


def si_key(name: str, unit: str) -> str:
    """The key of a value in a result's ``.si`` dict: the name and its unit (``speed_km_h``, ``K_N_m``).

    Parameters
    ----------
    name : str
    unit : str
    """
    u = unit.strip("[] ").replace("km/h", "km_h").replace("/", "_").replace("^", "").replace(" ", "_")
    u = {"Hz": "hz", "-": ""}.get(u, u)
    return f"{name}_{u}" if u else name


def _split_value(text):
    m = re.fullmatch(r"\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*", text)
    if not m:
        raise ValueError(f"cannot read {text!r}; write a number and a unit, e.g. '1 N m'")
    return float(m.group(1)), _normalise_unit(m.group(2))


def _run_value(name, value):
    """SI value of a run quantity (a number in SI, or a string/pair with a unit)."""
    meaning, unit, units = RUN_QUANTITIES[name]
    if isinstance(value, (tuple, list)) and len(value) == 2 and isinstance(value[1], str):
        number, u = float(value[0]), _normalise_unit(value[1])
    elif isinstance(value, str):
        number, u = _split_value(value)
    else:
        return value
    if u not in units:
        raise ValueError(f"{name}: unit {u!r} is not a unit of the {meaning}; expected {unit} "
                         f"(accepted: {', '.join(units)})")
    return number * units[u]


class Units:
    """The scales of one dimensional problem: the model's parameters and results in physical units.

    Built by :meth:`for_parameters` (a built-in model in the groups of (6.10)/(6.40)) or :meth:`for_model`
    (a dimensional model: scales 1).

    Attributes
    ----------
    model : LinearModel
    speed_unit : str
        Unit of reported speeds (a key of :data:`SPEED_UNITS`).
    length, time, speed, moment : float
        Reference length a_o [m], time T [s], speed a_o/T [m/s] and moment C_Falpha a_o [N m] of one model
        unit (1 m, 1 s, 1 m/s, 1 N m for a dimensional model).
    factors : dict
        Per model parameter with an SI quantity of its name: SI value per model unit (V: m/s per V_).
    point : dict
        The model's parameters of the analysis (their model values).
    parameters : Parameters or None
        The dimensional set.
    """

    def __init__(self, model, speed_unit, length, time, moment, factors, point, parameters=None):
        if speed_unit not in SPEED_UNITS:
            raise ValueError(f"speed unit must be one of {list(SPEED_UNITS)}, got {speed_unit!r}")
        self.model, self.speed_unit = model, speed_unit
        self.length, self.time, self.moment = float(length), float(time), float(moment)
        self.speed = self.length / self.time
        self.factors, self.point, self.parameters = factors, point, parameters

    def __repr__(self):
        return (f"<Units of {self.model.key}: a_o = {self.length:.4g} m, T = {self.time:.4g} s, speed scale "
                f"{self.speed:.4g} m/s, moment scale {self.moment:.4g} N m; speeds in {self.speed_unit}>")

    # ------------------------------------------------------------------ construction
    @classmethod
    def for_parameters(cls, model, parameters: Parameters, overrides=None, point=None, speed_unit=None):
        """The scales of a built-in model for a dimensional set (with SI overrides).

        Parameters
        ----------
        model : LinearModel
            ``trailing_wheel`` or ``yaw_lateral``.
        parameters : Parameters
        overrides : dict, optional
            SI values replacing quantities of the set.
        point : dict, optional
            The model's parameters of the analysis.
        speed_unit : str, optional
            Default: the set's (:attr:`Parameters.speed_unit`).
        """
        over = dict(overrides or {})
        scalars = {k: v for k, v in over.items() if np.ndim(v) == 0}
        base = parameters.nondimensional(model.name, scalars)
        scales = parameters.replace(**scalars).scales(model.name, {**parameters.values, **scalars}.get("e", 0.0))
        if np.ndim(scales["time"]) or np.ndim(scales["length"]):
            raise ValueError("the reference scales must be single values")
        factors = {}
        for q in QUANTITIES:
            if q not in model.parameter_specs or q in ("a_ref",):
                continue
            f = _group_factor(parameters, model.name, scalars, base, q)
            if f is not None:
                factors[q] = f
        C = parameters.replace(**scalars).values.get("C_Falpha")
        return cls(model, speed_unit or parameters.speed_unit, scales["length"], scales["time"],
                   C * scales["length"], factors, dict(point or base), parameters)

    @classmethod
    def for_model(cls, model, point=None, speed_unit="m/s"):
        """The (unit) scales of a dimensional model: a user model (declared units, time in seconds) or
        ``rigid_wheel``.

        Parameters
        ----------
        model : LinearModel
        point : dict, optional
        speed_unit : str
        """
        return cls(model, speed_unit, 1.0, 1.0, 1.0, {n: 1.0 for n in model.parameter_specs}, dict(point or {}))

    @property
    def dimensional_model(self) -> bool:
        """True when the model itself is dimensional (scales 1)."""
        return self.parameters is None

    # ------------------------------------------------------------------ units of names
    def unit(self, name: str) -> str:
        """The physical unit of a parameter or run quantity (speeds: :attr:`speed_unit`).

        Parameters
        ----------
        name : str
        """
        if name == "V":
            return self.speed_unit
        if name in RUN_QUANTITIES:
            return RUN_QUANTITIES[name][1]
        if self.parameters is not None and name in QUANTITIES:
            return QUANTITIES[name].unit
        spec = self.model.parameter_specs.get(name)
        return spec.unit.strip("[]") if spec is not None else ""

    def label(self, name: str) -> str:
        """An axis label: the name and its unit, ``"k [N m s/rad]"``.

        Parameters
        ----------
        name : str
        """
        u = self.unit(name)
        return f"{name} [{u}]" if u and u != "-" else name

    # ------------------------------------------------------------------ model values -> physical
    def factor(self, name: str) -> float:
        """Physical value (in :meth:`unit`) per model unit of a parameter or run quantity.

        Parameters
        ----------
        name : str
        """
        if name == "V":
            return self.speed * SPEED_UNITS[self.speed_unit]
        if name in _RUN_SCALE:
            kind = _RUN_SCALE[name]
            if kind == "unbalance":
                return self.moment / self.speed ** 2
            return {"moment": self.moment, "length": self.length, "per_length": 1 / self.length}[kind]
        if name in RUN_QUANTITIES or name in _MODEL_FREE:
            return 1.0
        if name not in self.factors:
            raise ValueError(f"{self.model.key}: {name!r} is a group of several quantities (no single physical "
                             f"quantity of that name); give the quantities it is made of instead")
        return self.factors[name]

    def physical(self, name, value):
        """A parameter's or run quantity's model value in physical units.

        Parameters
        ----------
        name : str
        value : float or array
        """
        return np.asarray(value, dtype=float) * self.factor(name)

    def to_model(self, name, value):
        """A physical value (SI number, speeds in m/s, or a string with unit) as the model's value.

        Parameters
        ----------
        name : str
        value : float, array or str
        """
        si = self.si_value(name, value)
        if name == "V":
            return np.asarray(si) / self.speed
        return np.asarray(si) / self.factor(name)

    def si_value(self, name, value):
        """SI value of a quantity given as a number (SI) or a string/pair with unit.

        Parameters
        ----------
        name : str
        value : float, array, str or (value, unit)
        """
        if name in RUN_QUANTITIES:
            return _run_value(name, value)
        if self.parameters is None:
            return _declared(self.model, name, value)
        if isinstance(value, (str, tuple, dict)) and not (isinstance(value, tuple) and len(value) != 2):
            return parse_quantity(name, value, self.parameters.values.get("a"))
        return value

    def speed_of(self, V):
        """Model speed -> :attr:`speed_unit`.

        Parameters
        ----------
        V : float or array
        """
        return np.asarray(V, dtype=float) * self.speed * SPEED_UNITS[self.speed_unit]

    def omega(self, omega_model):
        """Time frequency of the model's time -> rad/s.

        Parameters
        ----------
        omega_model : float or array
        """
        return np.asarray(omega_model, dtype=float) / self.time

    def path_frequency(self, omega_s_model):
        """Path frequency per model length -> rad/m.

        Parameters
        ----------
        omega_s_model : float or array
        """
        return np.asarray(omega_s_model, dtype=float) / self.length

    def frequencies(self, name, omega_time_model) -> dict:
        """``{name_rad_s, name.replace('omega', 'frequency')_hz}`` of a time frequency of the model.

        Parameters
        ----------
        name : str
        omega_time_model : float or array
        """
        w = self.omega(omega_time_model)
        return {si_key(name, "rad/s"): _out(w), si_key(name.replace("omega", "frequency"), "Hz"): _out(w / (2 * np.pi))}


def _out(x):
    x = np.asarray(x, dtype=float)
    return float(x) if x.ndim == 0 else x


def _group_factor(parameters, model_name, over, base, q):
    """SI value per unit of the group ``q`` when the quantity q maps onto the group of its name alone and
    linearly ((6.10)/(6.40) are products of powers); None otherwise (e.g. ``e`` with ``I = I_z + m e^2``)."""
    try:
        one = parameters.nondimensional(model_name, {**over, q: 1.0})
        two = parameters.nondimensional(model_name, {**over, q: 2.0})
    except ValueError:
        return None
    if q not in one or not np.isfinite(one[q]) or one[q] == 0:
        return None
    others = set(one) | set(two)
    for k in others - {q}:
        if not np.allclose(one.get(k, np.nan), two.get(k, np.nan), rtol=1e-13, equal_nan=True):
            return None
    if not math.isclose(two[q], 2 * one[q], rel_tol=1e-12):
        return None
    return 1.0 / float(one[q])


def _declared(model, name, value):
    """A user model's parameter given with a unit, in its declared unit (the declared spelling, or another
    unit of the same dimension in :data:`~shimmy_sym.units.UNITS`)."""
    if not isinstance(value, (str, tuple)):
        return value
    spec = model.parameter_specs.get(name)
    if spec is None:
        raise ValueError(f"unknown parameter {name!r} for model {model.key!r}; parameters are "
                         f"{list(model.parameter_specs)}")
    declared = _normalise_unit(spec.unit.strip("[] "))
    if isinstance(value, tuple):
        number, unit = float(value[0]), _normalise_unit(str(value[1]))
    else:
        number, unit = _split_value(value)
    if unit == declared or (declared in ("-", "") and unit == ""):
        return number
    for table in UNITS.values():
        if declared in table and unit in table and table[declared] and table[unit]:
            return number * table[unit] / table[declared]
    for _, _, table in RUN_QUANTITIES.values():
        if declared in table and unit in table:
            return number * table[unit] / table[declared]
    raise ValueError(f"parameter {name!r} of {model.key!r} is declared in [{declared}]; cannot convert {value!r}")


# ---------------------------------------------------------------------- distributions in units
class _Scaled:
    """A distribution of a physical quantity seen in the model's units: ``ppf(u) = dist.ppf(u) / factor``."""

    def __init__(self, dist, scale, text):
        self.dist, self.scale, self.text = dist, scale, text

    def ppf(self, u):
        return np.asarray(self.dist.ppf(u)) * self.scale

    def rvs(self, *args, **kwargs):
        return np.asarray(self.dist.rvs(*args, **kwargs)) * self.scale

    def __repr__(self):
        return self.text


_LAWS = {"normal": 2, "uniform": 2, "lognormal": 2, "triangular": 3}


def parse_distribution(name, text, convert):
    """``law(args)`` with arguments carrying units -> a scipy.stats distribution of SI values.

    ``normal(50 N m s/rad, 5 N m s/rad)``: mean and standard deviation; ``uniform(lo, hi)``;
    ``lognormal(median, sigma of the logarithm)`` (the second argument has no unit); ``triangular(lo, mode, hi)``.

    Parameters
    ----------
    name : str
        The quantity (for messages).
    text : str
    convert : callable
        ``convert(name, "50 N m s/rad") -> SI float``.
    """
    from scipy import stats
    m = re.fullmatch(r"\s*([a-z]+)\((.*)\)\s*", text)
    if not m or m.group(1) not in _LAWS:
        raise ValueError(f"{name}: {text!r} is not a distribution; write normal(mean, sd), uniform(lo, hi), "
                         "lognormal(median, sigma), triangular(lo, mode, hi) with units")
    law, args = m.group(1), [a.strip() for a in m.group(2).split(",")]
    if len(args) != _LAWS[law]:
        raise ValueError(f"{name}: {law} takes {_LAWS[law]} arguments, got {len(args)} in {text!r}")

    def si(a):
        try:
            return float(a)
        except ValueError:
            return float(convert(name, a))
    if law == "lognormal":
        median, s = si(args[0]), float(args[1])
        if median <= 0 or s <= 0:
            raise ValueError(f"{name}: lognormal needs median > 0 and sigma > 0, got {text!r}")
        return stats.lognorm(s, scale=median)
    v = [si(a) for a in args]
    if law == "normal":
        if v[1] <= 0:
            raise ValueError(f"{name}: normal needs a standard deviation > 0, got {text!r}")
        return stats.norm(v[0], v[1])
    if law == "uniform":
        if not v[0] < v[1]:
            raise ValueError(f"{name}: uniform needs lo < hi, got {text!r}")
        return stats.uniform(v[0], v[1] - v[0])
    if not v[0] <= v[1] <= v[2] or v[0] == v[2]:
        raise ValueError(f"{name}: triangular needs lo <= mode <= hi, lo < hi, got {text!r}")
    return stats.triang((v[1] - v[0]) / (v[2] - v[0]), loc=v[0], scale=v[2] - v[0])


def _is_distribution(x):
    return callable(getattr(x, "ppf", None)) and callable(getattr(x, "rvs", None))


# ---------------------------------------------------------------------- the model's parameters
def _builtin(model):
    return model.name in ("trailing_wheel", "yaw_lateral")


def prepare(model, parameters, quantities: dict, speed_unit=None):
    """The model's parameters and the :class:`Units` of a call with physical quantities.

    Parameters
    ----------
    model : LinearModel
    parameters : Parameters or None
        The dimensional set (built-in models); None for a dimensional (user) model.
    quantities : dict
        Further quantities: model quantities (SI numbers, strings with unit) overriding the set, run
        quantities (:data:`RUN_QUANTITIES`), ``characteristic``.
    speed_unit : str, optional

    Returns
    -------
    (dict, Units)
        The keyword arguments of the model-unit call and the scales.
    """
    run = {k: v for k, v in quantities.items() if k in RUN_QUANTITIES or k in _MODEL_FREE}
    model_q = {k: v for k, v in quantities.items() if k not in run}
    if parameters is None and _builtin(model):
        raise ValueError(f"values with units for {model.key!r} need its dimensional set: pass params=ss.Parameters(...) "
                         "(or ss.load_parameters(file)); without one the keywords are the groups of (6.10)/(6.40)")
    if parameters is None or not _builtin(model):
        if parameters is not None:
            raise ValueError(f"a Parameters set converts to trailing_wheel or yaw_lateral; {model.key!r} is "
                             "dimensional: give its parameters with units as keywords")
        units = Units.for_model(model, speed_unit=speed_unit or "m/s")
        kw = {k: _declared(model, k, v) for k, v in model_q.items()}
        units.point = dict(kw)
        kw.update({k: _run_value(k, v) if k in RUN_QUANTITIES else v for k, v in run.items()})
        return kw, units
    unknown = sorted(set(model_q) - set(QUANTITIES))
    if unknown:
        raise ValueError(f"unknown quantity {unknown[0]!r} for a dimensional call; quantities are "
                         f"{sorted(QUANTITIES)} and {sorted(RUN_QUANTITIES)}")
    a = parameters.values.get("a")
    over = {k: (parse_quantity(k, v, a) if isinstance(v, (str, tuple, dict)) else v) for k, v in model_q.items()}
    unused = [q for q in parameters.replace(**{k: v for k, v in over.items() if np.ndim(v) == 0}).unused(model.name)]
    if unused:
        raise ValueError(f"quantity {unused[0]!r} of the parameter set does not enter {model.key!r} "
                         f"({QUANTITIES[unused[0]].description}); remove it")
    nd = parameters.nondimensional(model.name, over)
    kw = {k: v for k, v in nd.items() if k in model.parameter_specs}
    units = Units.for_parameters(model, parameters, over, kw, speed_unit)
    for k, v in over.items():          # one set of scales per call: an array may not change them
        if np.ndim(v) and k not in units.factors:
            raise ValueError(f"quantity {k!r} changes the reference scales of (6.10)/(6.40) (time, speed), so it "
                             "takes one value per call here; call once per value, or sample it with "
                             "shimmy_probability (which converts every draw)")
    for k, v in run.items():
        if k in _MODEL_FREE:
            kw[k] = v
        else:
            kw[k] = float(_run_value(k, v)) / units.factor(k)
    return kw, units


# ---------------------------------------------------------------------- results in units
def _attach(obj, units, si):
    try:
        object.__setattr__(obj, "units", units)
        object.__setattr__(obj, "si", si)
    except (AttributeError, TypeError):
        pass
    return obj


def _V(units, values=None):
    """The model speed of the point (or of a continued/swept V)."""
    if values is not None:
        return np.asarray(values, dtype=float)
    return float(units.point["V"]) if "V" in units.point else math.nan


def _cycle_si(units, c, V=None):
    V = _V(units, V)
    omega_time = c.omega * V                                   # path frequency x speed: the time frequency
    si = {"psi_amplitude_rad": c.psi_amplitude, "alpha_amplitude_rad": c.alpha_amplitude,
          "omega_s_rad_m": _out(units.path_frequency(c.omega)),
          "wavelength_m": _out(2 * np.pi / units.path_frequency(c.omega)),
          **units.frequencies("omega", omega_time)}
    si["small_angle"] = bool(c.psi_amplitude <= SMALL_ANGLE_LIMIT)
    return si


def _convert_result(kind, result, units, call):
    """Attach ``units`` and the physical values ``si`` to a result (one place for every analysis)."""
    if kind == "limit_cycles":
        for c in result:
            _attach(c, units, _cycle_si(units, c))
        return result
    if kind == "simulate":
        V = _V(units)
        s_m = units.physical("distance", result.s)
        si = {"distance_m": s_m, "time_s": s_m / (V * units.speed), "psi_rad": result.psi,
              "dpsi_rad_m": units.path_frequency(result.dpsi), "alpha_rad": result.alpha,
              "friction_N_m": units.physical("K", result.friction)}
        return _attach(result, units, si)
    if kind == "criticality":
        V = _V(units)
        si = {"omega_s_rad_m": _out(units.path_frequency(result.frequency)),
              **units.frequencies("omega", result.frequency * V)}
        return _attach(result, units, si)
    if kind == "continue_cycles":
        name = result.name
        V = _V(units, result.parameter if name == "V" else None)
        period_s = np.asarray(result.period) * units.length / (V * units.speed)
        with np.errstate(divide="ignore"):
            si = {si_key(name, units.unit(name)): units.physical(name, result.parameter),
                  "amplitude_rad": np.asarray(result.amplitude), "period_s": period_s,
                  "frequency_hz": 1 / period_s, "omega_rad_s": 2 * np.pi / period_s}
        return _attach(result, units, si)
    if kind == "cycle_folds":
        for c in result.curves:
            _attach(c, units, {si_key(result.x_name, units.unit(result.x_name)): units.physical(result.x_name, c.x),
                               si_key(result.y_name, units.unit(result.y_name)): units.physical(result.y_name, c.y),
                               "amplitude_rad": c.amplitude})
        _convert_result("continue_cycles", result.seed, units, call)
        return _attach(result, units, {})
    if kind == "mode_phasors":
        V = _V(units)
        for p in result:
            lam = p["wavelength"] * units.length
            p["si"] = {"wavelength_m": lam, "eta_m": p["eta"] * units.length,
                       **units.frequencies("omega", 2 * np.pi * V / p["wavelength"])}
        return result
    if kind == "critical_speed":
        if isinstance(result.ranges, list):
            conv = [tuple(float(x) for x in units.speed_of(r)) for r in result.ranges]
        else:
            conv = np.empty(result.ranges.shape, dtype=object)
            for i in np.ndindex(result.ranges.shape):
                conv[i] = units.speed_of(result.ranges[i])
        status = result.status if np.ndim(result.status) else str(result.status)
        si = {si_key("speed", units.speed_unit): _out(units.speed_of(result.speed)),
              si_key("ranges", units.speed_unit): conv, "status": status}
        return _attach(result, units, si)
    if kind == "trace":
        return [_attach(b, units, b.to_dict(speed_unit=units.speed_unit)) for b in result]
    if kind in CONVERTERS:
        return CONVERTERS[kind](result, units)
    return _attach(result, units, {})        # a new analysis without a converter yet: its units still travel


#: converters of further analyses: kind (the function's name) -> ``converter(result, units) -> result`` that
#: attaches ``result.units`` and ``result.si`` (see :func:`register`)
CONVERTERS = {}


def register(kind, converter):
    """Register the physical-units converter of an analysis (e.g. ``modes``): the hook of this layer.

    An analysis ``f(model, ..., **params)`` in the model's units becomes unit-aware with
    ``ss_f = analysis(f)`` (``params=`` a Parameters set, values with units) and, for its results,
    ``register("f", lambda result, units: ...)`` computing the result's physical values from
    :class:`Units` (``units.speed_of``, ``units.omega``, ``units.frequencies``, ``units.physical``) and attaching
    them (``result.units``, ``result.si``).  Without a converter the result carries ``.units`` only.

    Parameters
    ----------
    kind : str
        The analysis function's ``__name__``.
    converter : callable
        ``converter(result, units) -> result``.
    """
    CONVERTERS[kind] = converter


def attach(result, units, si):
    """Attach ``units`` and the dict ``si`` of physical values to a result (for converters); the result.

    Parameters
    ----------
    result : object
    units : Units
    si : dict
    """
    return _attach(result, units, si)


# ---------------------------------------------------------------------- the wrapper
def _axis(units, axis, label):
    if not (isinstance(axis, (tuple, list)) and len(axis) == 3):
        raise ValueError(f"{label} must be (quantity, lo, hi) with physical values, got {axis!r}")
    name, lo, hi = axis
    return (name, float(units.to_model(name, lo)), float(units.to_model(name, hi)))


def _speeds(units, V):
    if not isinstance(V, tuple) or len(V) not in (2, 3):
        raise ValueError(f"V must be a speed range (lo, hi) or (lo, hi, n) of physical speeds (numbers in m/s "
                         f"or strings with unit, e.g. ('10 km/h', '150 km/h')), got {V!r}")
    out = (float(units.to_model("V", V[0])), float(units.to_model("V", V[1])))
    return out + tuple(V[2:])


def _find_parameters(args, kwargs):
    """Remove and return a Parameters passed as ``params=`` or as a positional argument after the model."""
    found = kwargs.pop("params", None)
    if found is not None and not isinstance(found, Parameters):
        raise ValueError(f"params must be an ss.Parameters set (ss.load_parameters or ss.Parameters), got "
                         f"{type(found).__name__}")
    rest = []
    for a in args:
        if isinstance(a, Parameters):
            if found is not None:
                raise ValueError("give one Parameters set")
            found = a
        else:
            rest.append(a)
    return found, rest, kwargs


def _has_units(kwargs):
    """Whether any value (or an item of a tuple, list, dict or object array) is a string carrying a unit."""
    def unitful(v, depth=0):
        if isinstance(v, str):
            return bool(re.search(r"\d\s*[A-Za-z]", v))
        if depth > 2:
            return False
        if isinstance(v, dict):
            return any(unitful(x, depth + 1) for x in v.values())
        if isinstance(v, (tuple, list)) or (isinstance(v, np.ndarray) and v.dtype.kind in "OU"):
            return any(unitful(x, depth + 1) for x in list(v)[:1000])
        return False
    return any(unitful(v) for k, v in kwargs.items() if k != "characteristic")


def warn_large_cycles(cycles):
    """A ``UserWarning`` for limit cycles above :data:`SMALL_ANGLE_LIMIT` (outside the small-angle equations);
    the cycles returned as they are.

    Parameters
    ----------
    cycles : list of LimitCycle
    """
    import warnings
    large = [c.psi_amplitude for c in cycles if c.psi_amplitude > SMALL_ANGLE_LIMIT]
    if large:
        warnings.warn(f"limit cycle(s) of {', '.join(f'{a:.3g}' for a in large)} rad above SMALL_ANGLE_LIMIT = "
                      f"{SMALL_ANGLE_LIMIT:g} rad ({math.degrees(SMALL_ANGLE_LIMIT):.0f} deg): the equations use "
                      "small-angle kinematics, so these amplitudes are outside their validity", UserWarning,
                      stacklevel=3)
    return cycles


_POST = {"limit_cycles": warn_large_cycles}


def analysis(function, roles=(), result=None, speed_unit_kw=False):
    """Make ``function(model, ..., **params)`` accept a dimensional configuration (this module's layer).

    Called without a :class:`Parameters` set and without values carrying units, the wrapped function is the
    original (model units in, model units out).

    Parameters
    ----------
    function : callable
        ``function(model, *args, **kwargs)`` working in the model's units.
    roles : dict
        Keyword arguments that are not model parameters: name -> ``"range_V"`` (a speed range),
        ``"axis"`` (``(quantity, lo, hi)``), ``"speeds"`` (an array of speeds), ``"run"`` (a run quantity),
        ``"start"`` (a value of the ``parameter`` axis), ``"angles"`` (a pair of angles [rad]),
        ``"distributions"``, ``"sweep"`` (sweep axes and fixed values), ``"keep"`` (passed as it is).
    result : str, optional
        The kind of result (see ``_convert_result``); default the function's name.
    speed_unit_kw : bool
        Accept ``speed_unit=`` (the unit of reported speeds).

    Returns
    -------
    callable
        A function with the same signature plus ``params=``.
    """
    roles = dict(roles)
    kind = result or function.__name__
    import inspect
    sig = inspect.signature(function).parameters
    names = [n for n, q in sig.items() if q.kind not in (q.VAR_KEYWORD, q.VAR_POSITIONAL)][1:]

    @functools.wraps(function)
    def wrapper(model, *args, **kwargs):
        parameters, args, kwargs = _find_parameters(args, kwargs)
        post = _POST.get(kind, lambda r: r)
        tyre_axes = [k for k in ("load", "pressure") if k in kwargs]
        if kwargs.get("si") is not None or (tyre_axes and kind in ("sweep", "critical_speed")):
            # a tyre's load/pressure as axes: the tyre-aware SI path of shimmy_sym.sweeps (issue 25; a, sigma,
            # t, C_Falpha follow the tyre file of the set's [tir] table at every point; speeds in m/s)
            if parameters is not None:
                if kwargs.get("si") is not None:
                    raise ValueError("give the Parameters set once (params= or si=)")
                kwargs["si"] = parameters
            return post(function(model, *args, **kwargs))
        speed_unit = kwargs.pop("speed_unit", None)
        model_obj = model
        if parameters is None and not _has_units(kwargs) and speed_unit is None:
            return post(function(model, *args, **kwargs))
        if isinstance(model, str):
            from shimmy_sym.numeric import model as get_model
            model_obj = get_model(model)
        bound = dict(zip(names, args))
        for k in list(kwargs):
            if k in roles or k in names:
                bound[k] = kwargs.pop(k)
        call = {}
        quantities = {}
        for k, v in kwargs.items():
            quantities[k] = v
        special = {k: v for k, v in bound.items() if roles.get(k) not in (None, "keep")}
        call.update({k: v for k, v in bound.items() if k not in special})
        run = {k: v for k, v in special.items() if roles[k] == "run" and v is not None}
        sweep_values = {}
        if "sweep" in roles.values():
            sweep_values = {k: v for k, v in quantities.items()
                            if not (np.ndim(v) == 0 and not isinstance(v, tuple)) or _is_distribution(v)
                            or (isinstance(v, str) and "(" in v)}
            for k in sweep_values:
                quantities.pop(k)
        kw, units = prepare(model_obj, parameters, {**quantities, **run}, speed_unit)
        for k in run:
            call[k] = kw.pop(k)
        for k, role in roles.items():
            if k not in special or special[k] is None:
                continue
            v = special[k]
            if role == "range_V":
                call[k] = _speeds(units, v)
                kw.pop("V", None)                   # the range replaces the set's speed
            elif role == "axis":
                call[k] = _axis(units, v, k)
                kw.pop(call[k][0], None)             # the axis replaces the set's value
            elif role == "angles":
                call[k] = tuple(float(_run_value("psi0", x)) for x in v)
            elif role == "start":
                axis = bound.get("parameter") or call.get("parameter")
                call[k] = float(units.to_model(axis[0], v)) if isinstance(v, (int, float, str)) else v
            elif role == "speeds":
                kw.pop("V", None)
                call[k] = np.array([float(units.to_model("V", s)) for s in np.atleast_1d(np.asarray(v, dtype=object))])
            elif role == "distributions":
                call[k] = v
        if kind == "shimmy_probability":
            return _probability(function, model_obj, parameters, units, call, kw, quantities)
        if kind == "sweep":
            return _sweep(function, model_obj, parameters, units, call, kw, sweep_values)
        if kind == "sensitivity":
            res = function(model_obj, **call, **kw)
            return _sensitivity_si(res, units)
        out = post(function(model_obj, **call, **kw))
        return _convert_result(kind, out, units, call)

    wrapper.__doc__ = (function.__doc__ or "") + _DOC_NOTE
    return wrapper


_DOC_NOTE = """
    Physical units: pass an :class:`~shimmy_sym.units.Parameters` set as ``params=`` (or after the model) and
    give the other values as physical quantities (SI numbers or strings with units); the result then carries
    ``.units`` and ``.si`` (values in physical units: :mod:`shimmy_sym.si`).
"""


def _sensitivity_si(res, units):
    out = {si_key("V_crit", units.speed_unit): units.speed_of(res["V_crit"])}
    for name, d in res.items():
        if name == "V_crit":
            continue
        try:
            f = units.factor(name)
        except ValueError:
            out[f"{name} [{units.speed_unit} per unit of the group {name}_]"] = np.asarray(d) * units.factor("V")
            continue
        out[f"{name} [{units.speed_unit} per {units.unit(name)}]"] = np.asarray(d) * units.factor("V") / f
    return out


def _probability(function, model, parameters, units, call, kw, quantities):
    dists = call.pop("distributions", None)
    if not isinstance(dists, dict) or not dists:
        raise ValueError("distributions must be a non-empty dict: quantity -> distribution (scipy.stats, or a "
                         "string like 'normal(50 N m s/rad, 5 N m s/rad)')")
    si_dists = {}
    for name, d in dists.items():
        if isinstance(d, str):
            d = parse_distribution(name, d, lambda n, text: units.si_value(n, text))
        elif not _is_distribution(d):
            raise ValueError(f"distributions[{name!r}] must be a distribution, got {d!r}")
        if name == "V":
            raise ValueError("distributions: V is the speed axis (speeds=), not a sampled quantity")
        si_dists[name] = d
    speeds_model = call.pop("speeds")
    if parameters is None:                       # a dimensional model: the quantities are its parameters
        ds = function(model, speeds_model, si_dists, **call, **kw)
    else:
        fixed_si = {k: units.si_value(k, v) for k, v in quantities.items()}
        names = list(model.parameter_specs)
        base = parameters.replace(**{k: v for k, v in fixed_si.items() if np.ndim(v) == 0})
        speed_si = units.speed

        def transform(values):
            V = values.pop("V") * speed_si
            nd = base.nondimensional(model.name, {**values, "V": V})
            return {k: v for k, v in nd.items() if k in names}
        ds = function(model, speeds_model, si_dists, transform=transform, **call)
    ds = ds.assign_coords(V=units.speed_of(ds["V"].values))
    ds["V"].attrs.update({"unit": units.speed_unit, "description": "forward speed"})
    ds.attrs["units"] = "physical: V in " + units.speed_unit + "; distributions of SI quantities"
    return ds


def _sweep(function, model, parameters, units, call, kw, sweep_values):
    axes = {}
    for name, v in sweep_values.items():
        if isinstance(v, str):
            v = parse_distribution(name, v, lambda n, text: units.si_value(n, text))
        f = units.factor(name) if name != "V" else units.speed
        if _is_distribution(v):
            axes[name] = _Scaled(v, 1 / f, f"{v!r} in {units.unit(name) if name != 'V' else 'm/s'}")
        elif isinstance(v, tuple):
            lo, hi = (float(units.si_value(name, x)) for x in v[:2])
            axes[name] = (lo / f, hi / f) + tuple(v[2:])
        else:
            axes[name] = np.array([float(units.si_value(name, x)) for x in np.atleast_1d(np.asarray(v, dtype=object))]) / f
    for name in axes:
        kw.pop(name, None)
    ds = function(model, **call, **{**kw, **axes})
    for name in list(ds.coords):
        if name in model.parameter_specs and name in units.factors | {"V": 1}:
            values = ds[name].values
            phys = units.speed_of(values) if name == "V" else units.physical(name, values)
            attrs = dict(ds[name].attrs)
            attrs["unit"] = units.unit(name)
            ds = ds.assign_coords({name: (ds[name].dims, phys, attrs)})
    Vm = ds["V"] / (units.speed * SPEED_UNITS[units.speed_unit]) if model.variable == "p" else 1.0
    if "spectral_abscissa" in ds:       # a rate per distance a_o (p) or per model time (s_): per second
        ds["spectral_abscissa"] = ds["spectral_abscissa"] * Vm / units.time
        ds["spectral_abscissa"].attrs.update({"unit": "1/s", "description": "largest real part of the time roots"})
    if "frequency" in ds:
        w = ds["frequency"] * Vm / units.time
        ds["frequency"] = w
        ds["frequency"].attrs.update({"unit": "rad/s", "description": "time frequency of the least damped mode"})
        ds["frequency_hz"] = w / (2 * np.pi)
        ds["frequency_hz"].attrs.update({"unit": "Hz", "description": "frequency of the least damped mode"})
    ds.attrs["units"] = f"physical: speeds in {units.speed_unit}, other coordinates in SI"
    return ds


def _trace_call(trace, model, x, y, params=None, seed_grid=(41, 41), h_max=None, speed_unit=None, **fixed):
    from shimmy_sym.dimensional import trace_dimensional
    curves = trace_dimensional(params, model, x, y, seed_grid=seed_grid, h_max=h_max, **fixed)
    from shimmy_sym.numeric import LinearModel, model as get_model
    mobj = model if isinstance(model, LinearModel) else get_model(model)
    units = Units.for_parameters(mobj, params, speed_unit=speed_unit)
    return [_attach(b, units, b.to_dict(speed_unit=units.speed_unit)) for b in curves]


def traced(trace):
    """``ss.trace`` accepting ``params=`` (then :func:`~shimmy_sym.dimensional.trace_dimensional`: SI axes).

    Parameters
    ----------
    trace : callable
    """
    @functools.wraps(trace)
    def wrapper(model, *args, **kwargs):
        parameters, args, kwargs = _find_parameters(args, kwargs)
        if parameters is None:
            user = _user_call(model, args, kwargs)
            if user is None:
                return trace(model, *args, **kwargs)
            m, args, kwargs, units = user
            return [_attach(b, units, _boundary_si(b, units)) for b in trace(m, *args, **kwargs)]
        if kwargs.pop("criticality", False):
            raise ValueError("criticality=True traces in the model's groups: call without params")
        return _trace_call(trace, model, *args, params=parameters, **kwargs)
    wrapper.__doc__ = (trace.__doc__ or "") + _DOC_NOTE
    return wrapper


def charted(chart):
    """``ss.stability_chart`` accepting ``params=`` (then :func:`~shimmy_sym.plotting.charts.dimensional_chart`).

    Parameters
    ----------
    chart : callable
    """
    @functools.wraps(chart)
    def wrapper(model, *args, **kwargs):
        parameters, args, kwargs = _find_parameters(args, kwargs)
        if parameters is None:
            user = _user_call(model, args, kwargs)
            if user is None:
                return chart(model, *args, **kwargs)
            m, args, kwargs, _ = user
            return chart(m, *args, **kwargs)
        from shimmy_sym.plotting.charts import dimensional_chart
        kwargs.setdefault("speed_unit", parameters.speed_unit)
        return dimensional_chart(parameters, model, *args, **kwargs)
    wrapper.__doc__ = (chart.__doc__ or "") + _DOC_NOTE
    return wrapper


def _user_call(model, args, kwargs):
    """A trace or chart call on a dimensional (user) model with values carrying units: the call in the
    model's declared units, or None when nothing carries a unit (or the model is a built-in)."""
    axes = [a for a in args[:2]] + [kwargs.get("x"), kwargs.get("y")]
    fixed = {k: v for k, v in kwargs.items() if k not in ("x", "y")}
    axis_units = any(isinstance(a, tuple) and len(a) == 3 and any(isinstance(v, str) for v in a[1:]) for a in axes)
    if not axis_units and not _has_units({k: v for k, v in fixed.items() if not isinstance(v, (list, tuple))}):
        return None
    from shimmy_sym.numeric import LinearModel, model as get_model
    m = model if isinstance(model, LinearModel) else get_model(model)
    if _builtin(m):
        raise ValueError(f"values with units for {m.key!r} need its dimensional set: pass params=ss.Parameters(...)")
    units = Units.for_model(m)

    def axis(a):
        if isinstance(a, tuple) and len(a) == 3:
            return (a[0], float(_declared(m, a[0], a[1])), float(_declared(m, a[0], a[2])))
        return a
    args = tuple(axis(a) for a in args)
    out = {k: (axis(v) if k in ("x", "y") else _declared(m, k, v) if k in m.parameter_specs else v)
           for k, v in kwargs.items()}
    units.point = {k: v for k, v in out.items() if k in m.parameter_specs}
    return m, args, out, units


def _boundary_si(b, units):
    """A user model's boundary in its units: the axes and, for an oscillatory one, rad/s and Hz."""
    out = {"x_name": b.x_name, "y_name": b.y_name, si_key(b.x_name, units.unit(b.x_name)): b.x,
           si_key(b.y_name, units.unit(b.y_name)): b.y}
    if b.kind == "oscillatory" and b.omega is not None:
        out.update(units.frequencies("omega", b.omega))
    return out
