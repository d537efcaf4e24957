"""Dimensional parameter sets: SI quantities with units <-> the non-dimensional groups (6.10), (6.40).

An engineer's configuration (a caster wheel, a nose gear) is given in physical
units; the models are written in the book's non-dimensional groups.
:class:`Parameters` holds the physical quantities (in SI after parsing),
converts them to the parameters of a model and converts results back
(speeds in m/s and km/h, frequencies in rad/s and Hz, path frequencies in
rad/m, wavelengths in m).

Reference quantities: the reference length ``a_o`` (``a_ref``, default the
half contact length ``a``), the cornering stiffness ``C_Falpha`` and the yaw
moment of inertia ``I`` (trailing wheel, (6.10)) or ``I_z`` (fifth order,
(6.40)).  With ``inertia_includes_caster=True`` the trailing wheel's ``I`` is
``I_z + m e^2`` (text after Fig. 6.4): it then changes with the caster, and so
do the scales of V and k (see :meth:`Parameters.scales`).

No sympy here.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

__all__ = ["QUANTITIES", "UNITS", "UNIT_ALIASES", "normalise_unit", "FILE_KEYS", "key_table", "write_key_table", "Quantity", "Parameters", "parse_quantity", "load_parameters"]


@dataclass(frozen=True)
class Quantity:
    """A physical quantity of a configuration: meaning, SI unit, dimension key, allowed range.

    Attributes
    ----------
    name : str
        Key in files and keyword arguments.
    description : str
    unit : str
        SI unit.
    dimension : str
        Key of :data:`UNITS` (the accepted units).
    positive : bool
        Must be > 0.
    """

    name: str
    description: str
    unit: str
    dimension: str
    positive: bool = False


#: accepted units per dimension: unit string -> factor to SI ("a": multiples of the half contact length)
UNITS = {
    "length": {"m": 1.0, "mm": 1e-3, "cm": 1e-2, "a": None},
    "speed": {"m/s": 1.0, "km/h": 1 / 3.6, "mph": 0.44704, "kn": 1852 / 3600},
    "force/angle": {"N/rad": 1.0, "kN/rad": 1e3, "N/deg": 180 / math.pi, "kN/deg": 180e3 / math.pi},
    "moment/angle": {"N m/rad": 1.0, "kN m/rad": 1e3, "N m/deg": 180 / math.pi},
    "inertia": {"kg m^2": 1.0},
    "mass": {"kg": 1.0},
    "rot. damping": {"N m s/rad": 1.0},
    "tread damping": {"N m^2/rad": 1.0},
    "force/length": {"N/m": 1.0, "N/mm": 1e3, "kN/m": 1e3},
    "lat. damping": {"N s/m": 1.0},
    "time^2": {"s^2": 1.0},
}

_Q = [
    Quantity("a", "half contact length (reference length a_o unless a_ref is given)", "m", "length", True),
    Quantity("a_ref", "reference length a_o of (6.10)/(6.40) (default: a)", "m", "length", True),
    Quantity("sigma", "relaxation length sigma", "m", "length", True),
    Quantity("C_Falpha", "cornering stiffness C_Falpha", "N/rad", "force/angle", True),
    Quantity("C_Malpha", "aligning stiffness C_Malpha (alternative to t)", "N m/rad", "moment/angle"),
    Quantity("t", "pneumatic trail t = C_Malpha/C_Falpha (alternative to C_Malpha)", "m", "length"),
    Quantity("I", "yaw moment of inertia about the steer axis, (6.1)", "kg m^2", "inertia", True),
    Quantity("I_z", "yaw moment of inertia, (6.37)-(6.38); with inertia_includes_caster the wheel's own", "kg m^2",
             "inertia", True),
    Quantity("m", "mass of the swivelling part / of the suspension, (6.37)", "kg", "mass", True),
    Quantity("e", "caster length (mechanical trail) e", "m", "length"),
    Quantity("f", "c.g. distance behind the steer axis, (6.37)", "m", "length"),
    Quantity("k", "steer damping k", "N m s/rad", "rot. damping"),
    Quantity("c_psi", "steer (yaw) stiffness c_psi", "N m/rad", "moment/angle"),
    Quantity("kappa", "tread-width damping kappa*, (6.5)", "N m^2/rad", "tread damping"),
    Quantity("c_y", "lateral suspension stiffness c_y, (6.25)/(6.37)", "N/m", "force/length"),
    Quantity("k_y", "lateral suspension damping k_y, (6.37)", "N s/m", "lat. damping"),
    Quantity("I_p", "polar moment of inertia of the wheel, (6.35)", "kg m^2", "inertia"),
    Quantity("r", "wheel radius, (6.35)-(6.36)", "m", "length", True),
    Quantity("h", "height of the camber (torsion) axis above the ground, (6.35)-(6.36)", "m", "length", True),
    Quantity("C_gyr", "tyre gyroscopic coefficient of (6.23)-(6.24)", "s^2", "time^2"),
    Quantity("V", "forward speed", "m/s", "speed", True),
]
#: quantity name -> :class:`Quantity`
QUANTITIES = {q.name: q for q in _Q}

_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"

#: common spellings of units, each read as the written-out unit (``Nm`` -> ``N m``; ``kph`` -> ``km/h``)
UNIT_ALIASES = {"Nm": "N m", "kNm": "kN m", "Nms": "N m s", "kNms": "kN m s", "Ns": "N s", "kgm^2": "kg m^2",
                "Nm^2": "N m^2", "kph": "km/h", "kmh": "km/h", "kmph": "km/h", "knots": "kn", "knot": "kn",
                "kt": "kn", "kts": "kn", "mi/h": "mph", "m/sec": "m/s", "sec^2": "s^2", "radian": "rad",
                "radians": "rad", "degree": "deg", "degrees": "deg", "°": "deg"}


def _normalise_unit(unit: str) -> str:
    u = unit.strip().replace("·", " ").replace("*", " ").replace("²", "^2").replace("  ", " ")
    u = re.sub(r"\s+", " ", u)
    u = re.sub(r"\^\s*", "^", u)
    u = re.sub(r"(?<=[a-zA-Z])2\b", "^2", u)   # kg m2 -> kg m^2
    if u in UNIT_ALIASES:
        return UNIT_ALIASES[u]
    parts = [" ".join(UNIT_ALIASES.get(t, t) for t in side.split(" ")) for side in u.split("/")]
    return "/".join(parts)


_ALIAS_HINT = "Nm, Nms/rad, kgm^2, kph, knots"


def normalise_unit(unit: str) -> str:
    """A unit as the tables spell it: spaces between factors, ``^2`` for squares, common spellings read
    (:data:`UNIT_ALIASES`: ``"Nms/rad"`` -> ``"N m s/rad"``).

    Parameters
    ----------
    unit : str
    """
    return _normalise_unit(unit)


def parse_quantity(name: str, value, a: float | None = None) -> float:
    """SI value of one quantity given as ``"70000 N/rad"``, ``{value = 70000, unit = "N/rad"}`` or a
    ``(value, unit)`` pair.

    Parameters
    ----------
    name : str
        Quantity name (a key of :data:`QUANTITIES`).
    value : str, dict, tuple or number
        A bare number is taken as SI only when the quantity is dimensionless
        in SI terms (none are): the unit must be written.
    a : float, optional
        Half contact length [m], needed for lengths given in multiples of ``a``.

    Raises
    ------
    ValueError
        Naming the key, the unit found and the units expected.
    """
    if name not in QUANTITIES:
        raise ValueError(f"unknown quantity {name!r}; known: {sorted(QUANTITIES)}")
    q = QUANTITIES[name]
    allowed = UNITS[q.dimension]
    expected = ", ".join(allowed)
    if isinstance(value, dict):
        if set(value) != {"value", "unit"}:
            raise ValueError(f"key {name!r}: a table needs exactly 'value' and 'unit', got {sorted(value)}")
        number, unit = value["value"], value["unit"]
    elif isinstance(value, (tuple, list)) and len(value) == 2:
        number, unit = value
    elif isinstance(value, str):
        m = re.fullmatch(rf"\s*({_NUMBER})\s*(.*?)\s*", value)
        if not m:
            raise ValueError(f"key {name!r}: cannot read {value!r}; write a number and a unit, e.g. '1 {q.unit}'")
        number, unit = m.group(1), m.group(2)
    elif isinstance(value, (int, float)) and not isinstance(value, bool):
        raise ValueError(f"key {name!r}: {value!r} has no unit; write it with its unit, e.g. '{value} {q.unit}' "
                         f"(accepted: {expected})")
    else:
        raise ValueError(f"key {name!r}: cannot read {value!r}; write e.g. '1 {q.unit}'")
    try:
        number = float(number)
    except (TypeError, ValueError):
        raise ValueError(f"key {name!r}: {number!r} is not a number") from None
    if not math.isfinite(number):
        raise ValueError(f"key {name!r}: value must be finite, got {number}")
    unit = _normalise_unit(str(unit))
    if not unit:
        raise ValueError(f"key {name!r}: missing unit; expected {q.unit} (accepted: {expected})")
    if unit not in allowed:
        raise ValueError(f"key {name!r}: unit {unit!r} is not a unit of {q.description}; expected {q.unit} "
                         f"(accepted: {expected}; also spelled {_ALIAS_HINT})")
    factor = allowed[unit]
    if factor is None:  # multiples of the half contact length
        if a is None:
            raise ValueError(f"key {name!r}: a length in units of 'a' needs the half contact length a")
        factor = a
    si = number * factor
    if q.positive and si <= 0:
        raise ValueError(f"key {name!r}: {q.description} must be > 0, got {value!r}")
    return si


def _given_unit(value) -> str:
    """The unit a quantity was written with ("" for a plain number)."""
    if isinstance(value, dict):
        return _normalise_unit(str(value.get("unit", "")))
    if isinstance(value, (tuple, list)) and len(value) == 2:
        return _normalise_unit(str(value[1]))
    if isinstance(value, str):
        m = re.fullmatch(rf"\s*({_NUMBER})\s*(.*?)\s*", value)
        return _normalise_unit(m.group(2)) if m else ""
    return ""


def _plain(values: dict) -> dict:
    """Scalars as plain floats (a dict meant for people and keyword arguments), arrays as they are."""
    return {k: (float(v) if np.ndim(v) == 0 else v) for k, v in values.items()}


class Parameters:
    """A dimensional configuration (SI) and its conversion to the book's non-dimensional groups.

    Parameters
    ----------
    inertia_includes_caster : bool, optional
        Trailing wheel only: take ``I = I_z + m e^2`` (text after Fig. 6.4)
        instead of a given ``I``.
    name : str, optional
        Label of the configuration.
    **quantities
        Quantities of :data:`QUANTITIES` as strings with unit (``"70000 N/rad"``),
        ``(value, unit)`` pairs, ``{"value": .., "unit": ..}`` tables, or plain
        floats *in SI units* (keyword use from Python only).

    Examples
    --------
    >>> p = Parameters(a="0.14 m", sigma="3 a", t="0.5 a", I="5.4 kg m^2", C_Falpha="70000 N/rad")
    >>> round(p.speed(1.0), 2)          # V = 6 V_ m/s, Example after Fig. 6.4
    5.96
    """

    def __init__(self, inertia_includes_caster: bool = False, name: str = "", **quantities):
        if not isinstance(inertia_includes_caster, (bool, np.bool_)):   # bool("false") is True: no guessing
            raise ValueError(f"inertia_includes_caster must be True or False, got {inertia_includes_caster!r}")
        if not isinstance(name, str):
            raise ValueError(f"name must be a string, got {name!r}")
        self.name = name
        self.inertia_includes_caster = bool(inertia_includes_caster)
        unknown = sorted(set(quantities) - set(QUANTITIES))
        if unknown:
            raise ValueError(f"unknown quantity {unknown}; known: {sorted(QUANTITIES)}")
        si = {}
        a_raw = quantities.get("a")
        a = self._si("a", a_raw) if a_raw is not None else None
        for key, value in quantities.items():
            si[key] = self._si(key, value, a)
        if "t" in si and "C_Malpha" in si:
            raise ValueError("give either t or C_Malpha, not both")
        self.values = si
        #: quantity -> where its value came from (:meth:`listing`); a [tir] table adds the tyre's
        self.sources = {k: "given" for k in si}
        #: the tyre file and operating point of a [tir] table (a :class:`shimmy_sym.tyres.setting.TyreSetting`)
        self.tyre = None
        #: the unit each quantity was written in (strings, pairs, tables; SI floats: none)
        self.given_units = {k: u for k, u in ((k, _given_unit(v)) for k, v in quantities.items()) if u}

    @property
    def speed_unit(self) -> str:
        """The unit the set's speed ``V`` was written in (``"km/h"``, ``"mph"``, ``"kn"``; else ``"m/s"``):
        the unit speeds are reported in by the analyses (:mod:`shimmy_sym.si`)."""
        u = self.given_units.get("V", "m/s")
        return u if u in UNITS["speed"] else "m/s"

    @staticmethod
    def _si(key, value, a=None):
        if isinstance(value, (int, float, np.floating)) and not isinstance(value, bool):
            value = float(value)
            if not math.isfinite(value):
                raise ValueError(f"key {key!r}: value must be finite, got {value}")
            if QUANTITIES[key].positive and value <= 0:
                raise ValueError(f"key {key!r}: {QUANTITIES[key].description} must be > 0, got {value}")
            return value
        return parse_quantity(key, value, a)

    def __repr__(self):
        body = ", ".join(f"{k}={v:g} {QUANTITIES[k].unit}" for k, v in self.values.items())
        return f"Parameters({body})"

    def __getitem__(self, key):
        return self.values[key]

    def replace(self, **quantities) -> "Parameters":
        """A copy with some quantities changed (same input forms as the constructor).

        Parameters
        ----------
        **quantities
            Quantities to change.
        """
        merged = dict(self.values)
        merged.update(quantities)
        out = Parameters(self.inertia_includes_caster, self.name, **merged)
        out.given_units = {**{k: u for k, u in self.given_units.items() if k not in quantities}, **out.given_units}
        out.sources.update({k: v for k, v in self.sources.items() if k not in quantities})
        out.tyre = self.tyre
        return out

    def listing(self) -> str:
        """One line per quantity: name, SI value, unit and where the value came from.

        Returns
        -------
        str
        """
        return "\n".join(f"{k:<9} = {v:<14.8g} {QUANTITIES[k].unit:<9} ({self.sources.get(k, 'given')})"
                         for k, v in self.values.items())

    # ------------------------------------------------------------------ references
    def _need(self, *keys):
        missing = [k for k in keys if k not in self.values]
        if missing:
            q = QUANTITIES[missing[0]]
            raise ValueError(f"missing quantity {missing[0]!r} ({q.description}) [{q.unit}]")
        return [self.values[k] for k in keys]

    @property
    def a_ref(self) -> float:
        """Reference length a_o [m] (``a_ref`` or ``a``)."""
        if "a_ref" in self.values:
            return self.values["a_ref"]
        return self._need("a")[0]

    def inertia(self, model: str = "trailing_wheel", e=None):
        """Yaw inertia of the non-dimensionalisation [kg m^2]: I (6.10) or I_z (6.40); I_z + m e^2 if chosen.

        Parameters
        ----------
        model : {"trailing_wheel", "yaw_lateral"}
        e : float or array, optional
            Caster [m] for ``I = I_z + m e^2`` (default: the set's ``e``).
        """
        if model == "yaw_lateral":
            return self._need("I_z")[0]
        if self.inertia_includes_caster:
            I_z, m = self._need("I_z", "m")
            e = self.values.get("e", 0.0) if e is None else e
            return I_z + m * np.asarray(e) ** 2
        return self._need("I")[0]

    def scales(self, model: str = "trailing_wheel", e=None) -> dict:
        """Reference scales: length a_o [m], speed a_o/T [m/s], time T = sqrt(I/(C_Falpha a_o)) [s].

        ``V = V_ * speed``, ``omega = omega_ / T``, ``omega_s = omega_s_ / a_o``.

        Parameters
        ----------
        model : {"trailing_wheel", "yaw_lateral"}
        e : float or array, optional
            Caster [m], used when the inertia includes the caster.
        """
        C, = self._need("C_Falpha")
        a = self.a_ref
        I = self.inertia(model, e)
        T = np.sqrt(I / (C * a))
        return {"length": a, "time": T, "speed": a / T}

    # ------------------------------------------------------------------ conversions of results
    def speed(self, V_nd, model="trailing_wheel", e=None):
        """Speed [m/s] of a non-dimensional V_ ((6.10): V = V_ sqrt(C_Falpha a^3 / I)).

        Parameters
        ----------
        V_nd : array_like
            Non-dimensional speed.
        model : {"trailing_wheel", "yaw_lateral"}
        e : float or array, optional
            Caster [m] (inertia including the caster).
        """
        return np.asarray(V_nd) * self.scales(model, e)["speed"]

    def speed_kmh(self, V_nd, model="trailing_wheel", e=None):
        """Speed [km/h] of a non-dimensional V_.

        Parameters
        ----------
        V_nd : array_like
        model : {"trailing_wheel", "yaw_lateral"}
        e : float or array, optional
        """
        return 3.6 * self.speed(V_nd, model, e)

    def path_frequency(self, omega_s_nd):
        """Path frequency omega_s [rad/m] of omega_s_ = a_o omega_s.

        Parameters
        ----------
        omega_s_nd : array_like
            Non-dimensional path frequency.
        """
        return np.asarray(omega_s_nd) / self.a_ref

    def wavelength(self, omega_s_nd):
        """Wavelength lambda = 2 pi / omega_s [m].

        Parameters
        ----------
        omega_s_nd : array_like
            Non-dimensional path frequency.
        """
        return 2 * np.pi / self.path_frequency(omega_s_nd)

    def time_frequency(self, omega_nd, model="trailing_wheel", e=None):
        """Time frequency omega [rad/s] of a non-dimensional omega_ ((6.40)).

        Parameters
        ----------
        omega_nd : array_like
            Non-dimensional time frequency.
        model : {"trailing_wheel", "yaw_lateral"}
        e : float or array, optional
        """
        return np.asarray(omega_nd) / self.scales(model, e)["time"]

    def hz(self, omega_nd, model="trailing_wheel", e=None):
        """Frequency n = omega / (2 pi) [Hz] of a non-dimensional omega_.

        Parameters
        ----------
        omega_nd : array_like
        model : {"trailing_wheel", "yaw_lateral"}
        e : float or array, optional
        """
        return self.time_frequency(omega_nd, model, e) / (2 * np.pi)

    # ------------------------------------------------------------------ to the model's parameters
    def nondimensional(self, model: str, overrides: dict | None = None) -> dict:
        """The model's non-dimensional parameters ((6.10) trailing_wheel, (6.40) yaw_lateral).

        Quantities not given are left out (the model's book defaults apply);
        ``rigid_wheel`` is dimensional and takes I_star, m_B directly from the
        model API, not from here.

        Parameters
        ----------
        model : {"trailing_wheel", "yaw_lateral"}
        overrides : dict, optional
            SI values replacing quantities of this set (used for chart axes); arrays broadcast.
        """
        v = dict(self.values)
        v.update(overrides or {})
        C = v.get("C_Falpha")
        if C is None:
            raise ValueError("missing quantity 'C_Falpha' (cornering stiffness C_Falpha) [N/rad]")
        a_o = v.get("a_ref", v.get("a"))
        if a_o is None:
            raise ValueError("missing quantity 'a' (half contact length) [m]")
        t = v["t"] if "t" in v else (v["C_Malpha"] / C if "C_Malpha" in v else None)
        if model == "trailing_wheel":
            if self.inertia_includes_caster:
                for key in ("I_z", "m"):
                    if key not in v:
                        raise ValueError(f"missing quantity {key!r} ({QUANTITIES[key].description}) "
                                         f"[{QUANTITIES[key].unit}] for I = I_z + m e^2")
                I = v["I_z"] + v["m"] * np.asarray(v.get("e", 0.0)) ** 2
            else:
                if "I" not in v:
                    raise ValueError("missing quantity 'I' (yaw moment of inertia about the steer axis) [kg m^2]")
                I = v["I"]
        elif model == "yaw_lateral":
            if "I_z" not in v:
                raise ValueError("missing quantity 'I_z' (yaw moment of inertia) [kg m^2]")
            I = v["I_z"]
        else:
            raise ValueError(f"model must be 'trailing_wheel' or 'yaw_lateral' for a dimensional set, got {model!r}")
        out = {}
        if "a" in v:
            out["a"] = np.asarray(v["a"]) / a_o
        if "sigma" in v:
            out["sigma"] = np.asarray(v["sigma"]) / a_o
        if t is not None:
            out["t"] = np.asarray(t) / a_o
        for key in ("e", "f"):
            if key in v and (model == "yaw_lateral" or key == "e"):
                out[key] = np.asarray(v[key]) / a_o
        if "V" in v:
            out["V"] = np.asarray(v["V"]) * np.sqrt(I / (C * a_o ** 3))
        if "k" in v:
            out["k"] = np.asarray(v["k"]) / np.sqrt(I * C * a_o)
        if "kappa" in v:
            out["kappa"] = np.asarray(v["kappa"]) / (C * a_o ** 2)
        if "c_psi" in v:
            out["c_psi"] = np.asarray(v["c_psi"]) / (C * a_o)
        if model == "trailing_wheel":
            if "C_gyr" in v:
                # (6.24) with the reference length: the model's M_gyr is scaled by C_Falpha a_o like every moment
                out["C_gyr"] = np.asarray(v["C_gyr"]) * a_o * C / I
            return _plain(out)
        if "c_y" in v:
            out["c_y"] = np.asarray(v["c_y"]) * a_o / C
        if "m" in v:
            out["m"] = np.asarray(v["m"]) * a_o ** 2 / I
        if "k_y" in v:
            out["k_y"] = np.asarray(v["k_y"]) * np.sqrt(a_o ** 3 / (I * C))
        if all(key in v for key in ("I_p", "m", "r", "h")):
            out["beta"] = v["I_p"] / (v["m"] * v["r"] * v["h"])           # (6.35)
        if all(key in v for key in ("r", "h")):
            out["zeta"] = v["h"] / (v["h"] - v["r"])                       # (6.36)
        return _plain(out)

    def unused(self, model: str) -> list:
        """Quantities of this set that :meth:`nondimensional` does not use for ``model`` (sorted).

        A quantity of the wrong model (``c_y`` for the trailing wheel), ``I`` next to
        ``inertia_includes_caster`` or ``I_p`` without ``m``, ``r`` and ``h`` would otherwise be
        ignored without a word.

        Parameters
        ----------
        model : {"trailing_wheel", "yaw_lateral"}

        Returns
        -------
        list of str
        """
        used = {"a", "a_ref", "sigma", "C_Falpha", "C_Malpha", "t", "e", "V", "k", "kappa", "c_psi"}
        if model == "trailing_wheel":
            used |= {"C_gyr"} | ({"I_z", "m"} if self.inertia_includes_caster else {"I"})
        elif model == "yaw_lateral":
            used |= {"f", "c_y", "m", "k_y", "I_z", "r", "h"}
            if all(key in self.values for key in ("m", "r", "h")):
                used.add("I_p")
        else:
            raise ValueError(f"model must be 'trailing_wheel' or 'yaw_lateral' for a dimensional set, got {model!r}")
        return sorted(set(self.values) - used)

    @classmethod
    def from_nondimensional(cls, model: str, values: dict, *, a_ref: float, C_Falpha: float, inertia: float,
                            **extra) -> "Parameters":
        """Inverse of :meth:`nondimensional`: SI quantities from non-dimensional groups and the references.

        Parameters
        ----------
        model : {"trailing_wheel", "yaw_lateral"}
        values : dict
            Non-dimensional parameters of the model (``beta``, ``zeta`` are not inverted:
            they need I_p, r, h; pass those in ``extra``).
        a_ref, C_Falpha, inertia : float
            a_o [m], C_Falpha [N/rad], I or I_z [kg m^2].
        **extra
            Further SI quantities copied as they are.
        """
        if model not in ("trailing_wheel", "yaw_lateral"):
            raise ValueError(f"model must be 'trailing_wheel' or 'yaw_lateral', got {model!r}")
        a, C, I = float(a_ref), float(C_Falpha), float(inertia)
        out = {"a_ref": a, "C_Falpha": C, ("I" if model == "trailing_wheel" else "I_z"): I}
        conv = {"a": a, "sigma": a, "t": a, "e": a, "f": a, "V": 1 / math.sqrt(I / (C * a ** 3)),
                "k": math.sqrt(I * C * a), "kappa": C * a ** 2, "c_psi": C * a, "c_y": C / a,
                "m": I / a ** 2, "k_y": math.sqrt(I * C / a ** 3)}
        for key, value in values.items():
            if key in ("beta", "zeta"):
                continue
            if key == "C_gyr":
                out["C_gyr"] = value * I / (a * C)
                continue
            if key not in conv:
                raise ValueError(f"no dimensional counterpart for {key!r}")
            out[key] = value * conv[key]
        out.update(extra)
        return cls(**out)


#: the top-level keys of a parameter file: key -> (TOML type, meaning) (:func:`load_parameters`)
FILE_KEYS = {
    "name": ("string", "label of the configuration (default: the file name)"),
    "description": ("string", "free text"),
    "model": ("string", "the model the file is for: trailing_wheel or yaw_lateral (checked against MODEL)"),
    "tyre": ("string", "tyre variant of that model, e.g. single_point (the CLI uses it unless --tyre is given)"),
    "inertia_includes_caster": ("boolean", "trailing wheel: I = I_z + m e^2 (text after Fig. 6.4) instead of I"),
    "parameters": ("table", "the quantities below, each a string with its unit or {value = .., unit = ..}"),
    "tir": ("table", "a Magic Formula tyre file and its operating point (docs/tyre_files.md): the tyre's "
                     "C_Falpha, t, sigma (and a) at that load, pressure and camber"),
}

_TABLE_BEGIN = "<!-- BEGIN parameter-file keys: generated from shimmy_sym.units (make docs); do not edit -->"
_TABLE_END = "<!-- END parameter-file keys -->"


def key_table() -> str:
    """The keys of a parameter file as Markdown: the top-level keys and every quantity of ``[parameters]``
    with its SI unit, the units accepted and its meaning - generated from :data:`FILE_KEYS`,
    :data:`QUANTITIES` and :data:`UNITS` (the tables the code checks against)."""
    lines = ["| top-level key | TOML type | meaning |", "|---|---|---|"]
    lines += [f"| `{k}` | {t} | {m} |" for k, (t, m) in FILE_KEYS.items()]
    lines += ["", "| `[parameters]` key | SI unit | units accepted | meaning |", "|---|---|---|---|"]
    for q in QUANTITIES.values():
        accepted = ", ".join(f"`{u}`" if u != "a" else "`a` (multiples of the half contact length)"
                             for u in UNITS[q.dimension])
        lines.append(f"| `{q.name}` | {q.unit} | {accepted} | {q.description}{'; > 0' if q.positive else ''} |")
    aliases = ", ".join(f"`{k}` = `{v}`" for k, v in UNIT_ALIASES.items())
    lines += ["", f"Common spellings are read as the units above: {aliases}."]
    return "\n".join(lines)


def write_key_table(path) -> bool:
    """Replace the generated key table between its markers in a Markdown file; True if it changed.

    Parameters
    ----------
    path : str or Path
        The page (docs/user_guide.md) holding the markers.
    """
    path = Path(path)
    text = path.read_text()
    if _TABLE_BEGIN not in text or _TABLE_END not in text:
        raise ValueError(f"{path}: no generated key table (markers {_TABLE_BEGIN!r} ... {_TABLE_END!r})")
    head, rest = text.split(_TABLE_BEGIN, 1)
    _, tail = rest.split(_TABLE_END, 1)
    new = f"{head}{_TABLE_BEGIN}\n{key_table()}\n{_TABLE_END}{tail}"
    if new != text:
        path.write_text(new)
    return new != text


#: the models a dimensional set converts to (:meth:`Parameters.nondimensional`)
_DIMENSIONAL_MODELS = ("trailing_wheel", "yaw_lateral")


def _check_tyre(path, model, tyre) -> None:
    """The ``tyre`` key of a file: a tyre model of the chapter and, with ``model``, a variant of that model."""
    from shimmy_sym.numeric.registry import TYRE_MODELS, resolve_key
    if tyre not in TYRE_MODELS:
        raise ValueError(f"{path}: key 'tyre': unknown tyre {tyre!r}; choose one of {list(TYRE_MODELS)}")
    if model is None:
        return                      # checked against the model it is used with (the CLI's MODEL)
    try:
        resolve_key(model, tyre)
    except ValueError as exc:
        raise ValueError(f"{path}: key 'tyre': {exc}") from None
    except OSError:                 # generated files missing: the tyre is checked again when the model is built
        pass


def load_parameters(path) -> tuple[dict, Parameters]:
    """Read a TOML configuration: ``(header, Parameters)``.

    The file has optional top-level keys ``name``, ``description`` (strings), ``model``
    (``"trailing_wheel"`` or ``"yaw_lateral"``), ``tyre`` (a tyre variant of that model, e.g.
    ``"single_point"``; the CLI uses it unless ``--tyre`` is given), ``inertia_includes_caster`` (a
    TOML boolean ``true``/``false``, trailing wheel only) and a table ``[parameters]`` whose values
    carry their units, e.g. ``C_Falpha = "70000 N/rad"`` or ``V = {value = 120, unit = "km/h"}``.
    Every key is used or rejected; the TOML types are strict (``"false"`` in quotes is a string, not a
    boolean).  Errors name the file, the key and what is expected.

    An optional table ``[tir]`` takes ``a``, ``sigma``, ``t`` and ``C_Falpha`` from a Magic Formula tyre
    file: ``file`` (relative to the TOML file), ``load = "4.2 kN"``, optional ``pressure = "2.4 bar"``,
    ``camber = "0 deg"`` and ``override = ["sigma"]`` (keep a ``[parameters]`` value the tyre also gives;
    without it a quantity given twice is an error naming the key).  ``params.sources`` and
    ``params.listing()`` say where each value came from; ``params.tyre`` keeps the tyre for sweeps over
    ``load`` and ``pressure`` (docs/tyre_files.md).

    Parameters
    ----------
    path : str or Path
        The TOML file.

    Returns
    -------
    header : dict
        The keys ``name``, ``model``, ``tyre``, ``description`` found in the file.
    params : Parameters
        The quantities of ``[parameters]`` in SI.

    Raises
    ------
    ValueError
        The file is missing, unreadable, not UTF-8 TOML, or a key or value is wrong; the message
        names the file.
    """
    import tomllib
    from shimmy_sym.numeric.paths import read_bounded
    path = Path(path)
    try:
        raw = read_bounded(path, "parameter file")       # bounded: --params /dev/zero read without end
    except FileNotFoundError:
        raise ValueError(f"parameter file {str(path)!r} not found") from None
    except IsADirectoryError:
        raise ValueError(f"parameter file {str(path)!r} is a folder, not a TOML file") from None
    except OSError as exc:
        raise ValueError(f"parameter file {str(path)!r} cannot be read: {exc.strerror or exc}") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ValueError(f"{path}: not a TOML file (not UTF-8 text: byte {raw[exc.start]:#04x} at offset "
                         f"{exc.start})") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"{path}: not valid TOML: {exc}") from None
    known = set(FILE_KEYS)
    unknown = sorted(set(data) - known)
    if unknown:
        raise ValueError(f"{path}: unknown top-level key(s) {unknown}; allowed: {sorted(known)}")
    if "parameters" not in data or not isinstance(data["parameters"], dict):
        raise ValueError(f"{path}: missing table [parameters]")
    for key in ("name", "model", "tyre", "description"):
        if key in data and not isinstance(data[key], str):
            raise ValueError(f"{path}: key {key!r} must be a string, got {data[key]!r}")
    includes_caster = data.get("inertia_includes_caster", False)
    if not isinstance(includes_caster, bool):
        raise ValueError(f"{path}: key 'inertia_includes_caster' must be a TOML boolean (true or false, without "
                         f"quotes), got {includes_caster!r}")
    model = data.get("model")
    if model is not None and model not in _DIMENSIONAL_MODELS:
        raise ValueError(f"{path}: key 'model': {model!r} takes no dimensional parameter set; choose one of "
                         f"{list(_DIMENSIONAL_MODELS)}")
    if includes_caster and model not in (None, "trailing_wheel"):
        raise ValueError(f"{path}: key 'inertia_includes_caster' applies to trailing_wheel only (model is "
                         f"{model!r})")
    if "tyre" in data:
        _check_tyre(path, model, data["tyre"])
    header = {k: data[k] for k in ("name", "model", "tyre", "description") if k in data}
    for key, value in data["parameters"].items():
        if isinstance(value, (int, float)) and not isinstance(value, bool) and key in QUANTITIES:
            q = QUANTITIES[key]
            raise ValueError(f"{path}: key {key!r}: {value!r} has no unit; write it with its unit, e.g. "
                             f"{key} = \"{value} {q.unit}\" (accepted: {', '.join(UNITS[q.dimension])})")
    setting, from_tyre = _tir_table(path, data)
    try:
        params = Parameters(includes_caster, data.get("name", path.stem), **data["parameters"], **from_tyre)
    except ValueError as exc:
        raise ValueError(f"{path}: {exc}") from None
    _tir_sources(path, params, setting, from_tyre)
    return header, params


# ---------------------------------------------------------------------- [tir]: a tyre file (issue 25)
def _tir_table(path: Path, data: dict):
    """The ``[tir]`` table: (TyreSetting or None, the quantities it gives in SI)."""
    if "tir" not in data:
        return None, {}
    from shimmy_sym.tyres.setting import tyre_setting
    setting = tyre_setting(data["tir"], path.parent, data["parameters"], str(path))
    return setting, {k: float(v) for k, v in setting.quantities().items()}


def _tir_sources(path: Path, params: Parameters, setting, from_tyre: dict) -> None:
    """Where each value came from: the file's [parameters], the tyre, or [parameters] overriding the tyre."""
    for k in params.values:
        params.sources[k] = f"{path.name} [parameters]"
    if setting is None:
        return
    where = setting.describe()
    for k in from_tyre:
        params.sources[k] = where
    for k in setting.override:
        name = "C_Malpha" if k == "t" and "C_Malpha" in params.values else k
        params.sources[name] = f"{path.name} [parameters], overriding the {where}"
    params.tyre = setting
