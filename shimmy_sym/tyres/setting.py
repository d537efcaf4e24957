"""A tyre file at an operating point: the ``[tir]`` table of a parameter file, ``--load``/``--pressure``.

:class:`TyreSetting` ties a :class:`~shimmy_sym.tyres.tir.TirFile` to a wheel load, an inflation pressure and
a camber angle and gives the chapter's quantities (a, sigma, t, C_Falpha) there or on arrays of loads and
pressures (the sweepable axes ``load`` and ``pressure``).  :func:`parse_load`, :func:`parse_pressure`,
:func:`parse_camber` read ``"4.2 kN"``, ``"2.4 bar"``, ``"1 deg"`` (with or without the space).

No sympy here.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path

from shimmy_sym.tyres.linear import CHAPTER_QUANTITIES, TyreLinear
from shimmy_sym.tyres.tir import TirFile, read_tir

__all__ = ["LOAD_UNITS", "PRESSURE_UNITS", "CAMBER_UNITS", "parse_load", "parse_pressure", "parse_camber",
           "TyreSetting", "tyre_setting"]

#: accepted units of a wheel load -> factor to N
LOAD_UNITS = {"N": 1.0, "kN": 1e3, "daN": 10.0, "lbf": 4.4482216152605}
#: accepted units of an inflation pressure -> factor to Pa
PRESSURE_UNITS = {"Pa": 1.0, "kPa": 1e3, "MPa": 1e6, "bar": 1e5, "psi": 6894.757293168361}
#: accepted units of a camber angle -> factor to rad
CAMBER_UNITS = {"rad": 1.0, "deg": math.pi / 180}

_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def _parse(what: str, text, units: dict, positive: bool) -> float:
    if isinstance(text, bool) or not isinstance(text, str):
        raise ValueError(f"{what}: write a number and a unit as a string, e.g. '1 {next(iter(units))}' "
                         f"(accepted: {', '.join(units)}), got {text!r}")
    m = re.fullmatch(rf"\s*({_NUMBER})\s*([A-Za-z]*)\s*", text)
    if not m or not m.group(2):
        raise ValueError(f"{what}: cannot read {text!r}; write a number and a unit, e.g. '1 {next(iter(units))}' "
                         f"(accepted: {', '.join(units)})")
    if m.group(2) not in units:
        raise ValueError(f"{what}: unit {m.group(2)!r} is not accepted; accepted: {', '.join(units)}")
    value = float(m.group(1)) * units[m.group(2)]
    if not math.isfinite(value) or (positive and value <= 0):
        raise ValueError(f"{what}: must be {'> 0' if positive else 'finite'}, got {text!r}")
    return value


def parse_load(text) -> float:
    """A wheel load ``"4.2 kN"`` / ``"4200N"`` in N.

    Parameters
    ----------
    text : str
        Number and unit (:data:`LOAD_UNITS`).

    Raises
    ------
    ValueError
        No unit, an unknown unit, not > 0.
    """
    return _parse("load", text, LOAD_UNITS, True)


def parse_pressure(text) -> float:
    """An inflation pressure ``"2.4 bar"`` / ``"240kPa"`` in Pa.

    Parameters
    ----------
    text : str
        Number and unit (:data:`PRESSURE_UNITS`).

    Raises
    ------
    ValueError
        No unit, an unknown unit, not > 0.
    """
    return _parse("pressure", text, PRESSURE_UNITS, True)


def parse_camber(text) -> float:
    """A camber (inclination) angle ``"1 deg"`` in rad.

    Parameters
    ----------
    text : str
        Number and unit (:data:`CAMBER_UNITS`).

    Raises
    ------
    ValueError
        No unit or an unknown unit.
    """
    return _parse("camber", text, CAMBER_UNITS, False)


@dataclass(frozen=True)
class TyreSetting:
    """A tyre file at a load, pressure and camber: where a parameter set's tyre quantities come from.

    Attributes
    ----------
    tir : TirFile
    load : float
        Wheel load [N].
    pressure : float or None
        Inflation pressure [Pa] (``None``: the file's INFLPRES or NOMPRES; MF 5.2: none).
    camber : float
        Inclination angle [rad].
    override : tuple of str
        Quantities the parameter file gives itself although the tyre gives them too.
    """

    tir: TirFile
    load: float
    pressure: object = None
    camber: float = 0.0
    override: tuple = field(default_factory=tuple)

    def linear(self, load=None, pressure=None) -> TyreLinear:
        """The linearised tyre at this setting, or at other loads / pressures (arrays broadcast).

        Parameters
        ----------
        load : float or array_like, optional
            Wheel load [N] (default: this setting's).
        pressure : float or array_like, optional
            Inflation pressure [Pa] (default: this setting's).
        """
        return self.tir.linear(self.load if load is None else load,
                               self.pressure if pressure is None else pressure, self.camber)

    def quantities(self, load=None, pressure=None) -> dict:
        """The chapter's quantities (a, sigma, t, C_Falpha; SI) the tyre gives, less the overridden ones.

        Parameters
        ----------
        load : float or array_like, optional
            Wheel load [N].
        pressure : float or array_like, optional
            Inflation pressure [Pa].

        Returns
        -------
        dict
        """
        q = self.linear(load, pressure).quantities()
        return {k: v for k, v in q.items() if k not in self.override}

    def describe(self) -> str:
        """``"tyre <file> at Fz = 4200 N, p = 240000 Pa"`` (the source of the quantities it gives).

        Returns
        -------
        str
        """
        lin = self.linear()
        p = "" if lin.pressure is None else f", p = {float(lin.pressure):g} Pa"
        g = f", camber = {self.camber:g} rad" if self.camber else ""
        return f"tyre {Path(self.tir.path).name} at Fz = {self.load:g} N{p}{g}"


def tyre_setting(table: dict, base: Path, parameters: dict, where: str) -> TyreSetting:
    """The :class:`TyreSetting` of a ``[tir]`` table of a parameter file (checked key by key).

    Parameters
    ----------
    table : dict
        ``file`` (relative to ``base``), ``load``, optional ``pressure``, ``camber``, ``override``.
    base : Path
        Folder of the parameter file.
    parameters : dict
        The file's ``[parameters]`` (for the conflict check).
    where : str
        The parameter file (for messages).

    Raises
    ------
    ValueError
        An unknown key, a missing ``file`` or ``load``, a bad value, a quantity given by both the tyre and
        ``[parameters]`` and not in ``override``, an ``override`` entry that overrides nothing.
    """
    if not isinstance(table, dict):
        raise ValueError(f"{where}: [tir] must be a table with file = ..., load = ...")
    known = {"file", "load", "pressure", "camber", "override"}
    unknown = sorted(set(table) - known)
    if unknown:
        raise ValueError(f"{where}: [tir] has unknown key(s) {unknown}; allowed: {sorted(known)}")
    for key in ("file", "load"):
        if key not in table:
            raise ValueError(f"{where}: [tir] needs key {key!r}")
    if not isinstance(table["file"], str) or not table["file"].strip():
        raise ValueError(f"{where}: [tir] key 'file' must be a path string, got {table['file']!r}")
    override = table.get("override", [])
    if not isinstance(override, list) or not all(isinstance(k, str) for k in override):
        raise ValueError(f"{where}: [tir] key 'override' must be a list of quantity names, got {override!r}")
    bad = sorted(set(override) - set(CHAPTER_QUANTITIES))
    if bad:
        raise ValueError(f"{where}: [tir] override {bad}: the tyre gives only {list(CHAPTER_QUANTITIES)}")
    try:
        load = parse_load(table["load"])
        pressure = parse_pressure(table["pressure"]) if "pressure" in table else None
        camber = parse_camber(table["camber"]) if "camber" in table else 0.0
    except ValueError as exc:
        raise ValueError(f"{where}: [tir] {exc}") from None
    path = Path(table["file"])
    path = path if path.is_absolute() else base / path
    try:
        setting = TyreSetting(read_tir(path), load, pressure, camber, tuple(override))
        given = setting.linear().quantities()
    except ValueError as exc:
        raise ValueError(f"{where}: [tir] {exc}") from None
    clash = {"t": "C_Malpha"}          # a parameter set takes t or C_Malpha: the tyre's t clashes with both
    for k in given:
        for name in (k, clash.get(k)):
            if name in parameters and k not in override:
                raise ValueError(f"{where}: key {name!r} is given in [parameters] and by the tyre file "
                                 f"{table['file']} ([tir]); remove it from one, or write override = [\"{k}\"] "
                                 "in [tir] to keep the [parameters] value")
    for k in override:
        if k not in given:
            raise ValueError(f"{where}: [tir] override {k!r}: the tyre file gives no {k} "
                             f"({setting.linear().missing.get(k, 'not a tyre quantity')})")
        if k not in parameters and not (k == "t" and "C_Malpha" in parameters):
            raise ValueError(f"{where}: [tir] override {k!r}: [parameters] gives no {k} to override with")
    return setting
