"""Reader of Magic Formula tyre property files (``.tir``, the MF-Tyre / MF-Swift / ADAMS format).

A ``.tir`` file is a list of sections ``[NAME]`` holding ``KEY = value`` lines.  Real files are messy;
this reader accepts, without guessing:

* ``$`` and ``!`` comments, whole-line or after a value (kept as the key's comment);
* quoted (``'meter'``, ``"meter"``) and unquoted (``MASS = kg``) strings, numbers with ``e``/``E`` or
  Fortran ``D`` exponents, empty values (``INFLPRES =``);
* keys and section names in any case (stored upper case), CRLF or CR line endings, UTF-8 or Latin-1 text;
* table lines of sections we do not use (``{radial width}`` headers and rows of numbers in ``[SHAPE]``).

Anything else (a line that is neither a comment, a section, a key nor a table row) is a ``ValueError``
naming the file and the line.  Reading is bounded (:data:`MAX_BYTES`, :data:`MAX_LINE`,
:data:`MAX_LINES`) and never executes anything.

The ``[UNITS]`` section is applied to the keys whose dimension the format defines (:data:`KEY_DIMENSIONS`:
loads, lengths, stiffnesses, pressures, angle ranges); :meth:`TirFile.value` returns SI.  The Magic Formula
coefficients (``P*``, ``Q*``, ``R*``, ``S*``, ``L*`` scaling factors) are dimensionless by the format's
definition and are taken as written.

No sympy here.
"""
from __future__ import annotations

import math
import re
import threading
import warnings
from dataclasses import dataclass
from pathlib import Path

__all__ = ["MAX_BYTES", "MAX_LINE", "MAX_LINES", "FITTYP_VERSIONS", "UNIT_FACTORS", "KEY_DIMENSIONS",
           "TirEntry", "TirFile", "read_tir"]

#: largest file read [bytes]
MAX_BYTES = 4 * 2 ** 20
#: longest line accepted [characters]
MAX_LINE = 4096
#: most lines accepted
MAX_LINES = 100_000

#: FITTYP -> Magic Formula version (MF-Tyre convention; MFeval reads the same codes)
FITTYP_VERSIONS = {6: "5.2", 21: "5.2", 61: "6.1", 62: "6.2"}

#: [UNITS] keys -> accepted spellings -> factor to SI
UNIT_FACTORS = {
    "LENGTH": {"meter": 1.0, "metre": 1.0, "m": 1.0, "millimeter": 1e-3, "millimetre": 1e-3, "mm": 1e-3,
               "centimeter": 1e-2, "centimetre": 1e-2, "cm": 1e-2, "inch": 0.0254, "in": 0.0254,
               "foot": 0.3048, "ft": 0.3048},
    "FORCE": {"newton": 1.0, "n": 1.0, "kilonewton": 1e3, "kn": 1e3, "pound_force": 4.4482216152605,
              "lbf": 4.4482216152605},
    "ANGLE": {"radian": 1.0, "radians": 1.0, "rad": 1.0, "degree": math.pi / 180, "degrees": math.pi / 180,
              "deg": math.pi / 180},
    "MASS": {"kilogram": 1.0, "kg": 1.0, "gram": 1e-3, "g": 1e-3, "pound_mass": 0.45359237, "lbm": 0.45359237},
    "TIME": {"second": 1.0, "sec": 1.0, "s": 1.0, "millisecond": 1e-3, "ms": 1e-3},
    # not in every file: without it pressures are in FORCE/LENGTH^2 (pascal for newton and meter)
    "PRESSURE": {"pascal": 1.0, "pa": 1.0, "kilopascal": 1e3, "kpa": 1e3, "bar": 1e5, "megapascal": 1e6,
                 "mpa": 1e6, "psi": 6894.757293168361},
}

#: keys converted by [UNITS]: key -> {base unit: power}
KEY_DIMENSIONS = {
    "FNOMIN": {"FORCE": 1}, "FZMIN": {"FORCE": 1}, "FZMAX": {"FORCE": 1},
    "UNLOADED_RADIUS": {"LENGTH": 1}, "WIDTH": {"LENGTH": 1}, "RIM_RADIUS": {"LENGTH": 1},
    "RIM_WIDTH": {"LENGTH": 1}, "BOTTOM_OFFST": {"LENGTH": 1},
    "VERTICAL_STIFFNESS": {"FORCE": 1, "LENGTH": -1}, "LATERAL_STIFFNESS": {"FORCE": 1, "LENGTH": -1},
    "LONGITUDINAL_STIFFNESS": {"FORCE": 1, "LENGTH": -1}, "BOTTOM_STIFF": {"FORCE": 1, "LENGTH": -1},
    "VERTICAL_DAMPING": {"FORCE": 1, "TIME": 1, "LENGTH": -1},
    "NOMPRES": {"PRESSURE": 1}, "INFLPRES": {"PRESSURE": 1}, "PRESMIN": {"PRESSURE": 1},
    "PRESMAX": {"PRESSURE": 1},
    "MASS": {"MASS": 1}, "LONGVL": {"LENGTH": 1, "TIME": -1}, "VXLOW": {"LENGTH": 1, "TIME": -1},
    "ALPMIN": {"ANGLE": 1}, "ALPMAX": {"ANGLE": 1}, "CAMMIN": {"ANGLE": 1}, "CAMMAX": {"ANGLE": 1},
}

_KEY = re.compile(r"([A-Za-z_][A-Za-z0-9_]*)\s*=(.*)")
_SECTION = re.compile(r"\[\s*([A-Za-z0-9_ ]+?)\s*\](.*)")
_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eEdD][-+]?\d+)?")
_ROW = re.compile(r"(?:\s*[-+]?(?:\d+\.?\d*|\.\d+)(?:[eEdD][-+]?\d+)?[\s,]*)+")


@dataclass(frozen=True)
class TirEntry:
    """One ``KEY = value`` line of a ``.tir`` file.

    Attributes
    ----------
    key : str
        Upper-case key.
    value : float, str or None
        The number, the string (quotes removed) or ``None`` for an empty value, as written (not converted).
    comment : str
        The comment after the value (``$`` or ``!``), stripped.
    section : str
        Upper-case section name.
    line : int
        1-based line number.
    """

    key: str
    value: object
    comment: str
    section: str
    line: int


def _split_comment(text: str):
    """(value text, comment) of what follows ``=``; quotes protect ``$`` and ``!``."""
    s = text.strip()
    if s[:1] in ("'", '"'):
        end = s.find(s[0], 1)
        if end < 0:
            return None, None                       # unterminated quote: reported by the caller
        rest = s[end + 1:].strip()
        if rest and rest[0] not in "$!":
            return None, None
        return ("q", s[1:end]), rest[1:].strip()
    cut = min([i for i in (s.find("$"), s.find("!")) if i >= 0], default=len(s))
    return ("u", s[:cut].strip()), s[cut + 1:].strip()


def _number(text: str):
    if _NUMBER.fullmatch(text):
        return float(text.replace("d", "e").replace("D", "e"))
    return None


class TirFile:
    """A parsed Magic Formula tyre property file (:func:`read_tir` builds it).

    Attributes
    ----------
    path : str
        The file read.
    sections : dict
        Section name -> {key: :class:`TirEntry`} in file order.
    tables : dict
        Section name -> list of ``(line, text)`` table lines (``{...}`` headers, rows of numbers).
    fittyp : int
        The ``FITTYP`` of ``[MODEL]``.
    mf_version : str
        ``"5.2"``, ``"6.1"`` or ``"6.2"`` (:data:`FITTYP_VERSIONS`).
    units : dict
        ``[UNITS]`` key -> factor to SI (LENGTH, FORCE, ANGLE, MASS, TIME, PRESSURE).
    encoding : str
        ``"utf-8"`` or ``"latin-1"``.
    """

    def __init__(self, path, sections, tables, encoding):
        self.path = str(path)
        self.sections = sections
        self.tables = tables
        self.encoding = encoding
        self._index = {}
        for sec, entries in sections.items():
            for key, entry in entries.items():
                self._index.setdefault(key, []).append(entry)
        self.units = self._read_units()
        fit = self.entry("FITTYP")
        code = self._numeric(fit)
        if code != int(code) or int(code) not in FITTYP_VERSIONS:
            raise ValueError(f"{self.path}:{fit.line}: FITTYP = {fit.value!r} is not supported; supported: "
                             + ", ".join(f"{k} (MF {v})" for k, v in FITTYP_VERSIONS.items()))
        self.fittyp = int(code)
        self.mf_version = FITTYP_VERSIONS[self.fittyp]
        self._warned = set()
        self._lock = threading.Lock()
        self._evaluators = {}

    def __repr__(self):
        return f"TirFile({self.path!r}, MF {self.mf_version}, FITTYP {self.fittyp})"

    # ------------------------------------------------------------------ look-up
    def __contains__(self, key):
        return str(key).upper() in self._index

    def keys(self):
        """All keys of the file (upper case, file order).

        Returns
        -------
        list of str
        """
        return list(self._index)

    def entry(self, key: str) -> TirEntry:
        """The :class:`TirEntry` of ``key`` (any case).

        Parameters
        ----------
        key : str

        Raises
        ------
        ValueError
            The key is missing, or it appears in two sections with different values.
        """
        k = str(key).upper()
        found = self._index.get(k)
        if not found:
            raise ValueError(f"{self.path}: key {k!r} is missing (needed for the Magic Formula "
                             f"{getattr(self, 'mf_version', '')} evaluation)".replace(" )", ")"))
        if len({repr(e.value) for e in found}) > 1:
            where = ", ".join(f"line {e.line} [{e.section}]" for e in found)
            raise ValueError(f"{self.path}: key {k!r} is given twice with different values ({where})")
        return found[0]

    def comment(self, key: str) -> str:
        """The comment written after ``key``'s value.

        Parameters
        ----------
        key : str
        """
        return self.entry(key).comment

    def _numeric(self, entry: TirEntry) -> float:
        if entry.value is None:
            raise ValueError(f"{self.path}:{entry.line}: key {entry.key!r} is empty; a number is needed")
        if not isinstance(entry.value, float):
            raise ValueError(f"{self.path}:{entry.line}: key {entry.key!r} = {entry.value!r} is not a number")
        if not math.isfinite(entry.value):
            raise ValueError(f"{self.path}:{entry.line}: key {entry.key!r} = {entry.value!r} is not finite")
        return entry.value

    def raw(self, key: str):
        """The value of ``key`` as written (number, string or ``None``), no unit conversion.

        Parameters
        ----------
        key : str
        """
        return self.entry(key).value

    def value(self, key: str, default=None) -> float:
        """The value of ``key`` in SI (``[UNITS]`` applied for the keys of :data:`KEY_DIMENSIONS`).

        Parameters
        ----------
        key : str
        default : float, optional
            Returned when the key is absent (an empty or non-numeric value is still an error).

        Raises
        ------
        ValueError
            Missing (and no default), empty or not a number: names the key, the file and the line.
        """
        k = str(key).upper()
        if default is not None and k not in self._index:
            return float(default)
        entry = self.entry(k)
        v = self._numeric(entry)
        return v * self.factor(k)

    def has_value(self, key: str) -> bool:
        """Whether ``key`` is present with a non-empty value.

        Parameters
        ----------
        key : str
        """
        k = str(key).upper()
        return k in self._index and self.entry(k).value is not None

    def factor(self, key: str) -> float:
        """Factor from the file's units of ``key`` to SI (1 for dimensionless keys).

        Parameters
        ----------
        key : str
        """
        dims = KEY_DIMENSIONS.get(str(key).upper(), {})
        f = 1.0
        for base, power in dims.items():
            f *= self.units[base] ** power
        return f

    def _read_units(self) -> dict:
        out = {base: 1.0 for base in UNIT_FACTORS}
        given = self.sections.get("UNITS", {})
        for key, entry in given.items():
            if key not in UNIT_FACTORS:
                raise ValueError(f"{self.path}:{entry.line}: [UNITS] key {key!r} is not known; known: "
                                 f"{sorted(UNIT_FACTORS)}")
            name = str(entry.value or "").strip().lower()
            if name not in UNIT_FACTORS[key]:
                raise ValueError(f"{self.path}:{entry.line}: [UNITS] {key} = {entry.value!r} is not a unit of "
                                 f"{key.lower()}; accepted: {sorted(UNIT_FACTORS[key])}")
            out[key] = UNIT_FACTORS[key][name]
        if "PRESSURE" not in given:                     # derived: FORCE / LENGTH^2
            out["PRESSURE"] = out["FORCE"] / out["LENGTH"] ** 2
        return out

    def warn_once(self, kind: str, message: str) -> None:
        """Issue ``message`` as a ``UserWarning`` the first time ``kind`` is reported for this file.

        Parameters
        ----------
        kind : str
        message : str
        """
        with self._lock:
            if kind in self._warned:
                return
            self._warned.add(kind)
        warnings.warn(message, UserWarning, stacklevel=5)   # the caller of TirFile.linear

    # ------------------------------------------------------------------ the tyre
    def linear(self, Fz, pressure=None, camber=0.0):
        """Linearised tyre parameters of the chapter at wheel load ``Fz`` (pure side slip, alpha = 0).

        Parameters
        ----------
        Fz : float or array_like
            Vertical wheel load [N], > 0.
        pressure : float or array_like, optional
            Inflation pressure [Pa] (default: ``INFLPRES``, else ``NOMPRES``); MF 6.1/6.2 only.
        camber : float or array_like
            Inclination angle [rad].

        Returns
        -------
        TyreLinear
            See :class:`shimmy_sym.tyres.linear.TyreLinear`.
        """
        from shimmy_sym.tyres.linear import linearise
        return linearise(self, Fz, pressure, camber)

    def forces(self, alpha, Fz, pressure=None, camber=0.0):
        """Pure side-slip side force F_y0 [N] and aligning moment M_z0 [N m] (MF signs, ISO-W axes).

        Evaluated in numpy from the same Magic Formula expressions as :meth:`linear` (complex ``alpha``
        is accepted, for complex-step checks).

        Parameters
        ----------
        alpha : float or array_like
            Slip angle [rad].
        Fz : float or array_like
            Vertical load [N].
        pressure : float or array_like, optional
            Inflation pressure [Pa] (default as in :meth:`linear`).
        camber : float or array_like
            Inclination angle [rad].

        Returns
        -------
        (numpy.ndarray, numpy.ndarray)
            ``(F_y0, M_z0)`` broadcast over the inputs.
        """
        from shimmy_sym.tyres.linear import curves
        return curves(self, alpha, Fz, pressure, camber)


def _decode(raw: bytes) -> tuple[str, str]:
    try:
        return raw.decode("utf-8"), "utf-8"
    except UnicodeDecodeError:
        return raw.decode("latin-1"), "latin-1"


def read_tir(path) -> TirFile:
    """Read a Magic Formula tyre property file (``.tir``).

    Parameters
    ----------
    path : str or Path
        The file.

    Returns
    -------
    TirFile
        Sections, keys with their comments, ``fittyp``, ``mf_version`` and ``[UNITS]``.

    Raises
    ------
    ValueError
        The file is missing, a folder, larger than :data:`MAX_BYTES`, has a line longer than
        :data:`MAX_LINE` or more than :data:`MAX_LINES` lines, a line that is not a comment, section, key or
        table row, a key twice in one section, an unknown ``[UNITS]`` spelling, or no supported ``FITTYP``;
        the message names the file and the line.

    Examples
    --------
    >>> tir = read_tir("examples/tyres/passenger_205_55R16.tir")      # doctest: +SKIP
    >>> tir.mf_version
    '6.1'
    """
    p = Path(path)
    try:
        size = p.stat().st_size
    except FileNotFoundError:
        raise ValueError(f"tyre file {str(p)!r} not found") from None
    except OSError as exc:
        raise ValueError(f"tyre file {str(p)!r} cannot be read: {exc.strerror or exc}") from None
    if p.is_dir():
        raise ValueError(f"tyre file {str(p)!r} is a folder, not a .tir file")
    if size > MAX_BYTES:
        raise ValueError(f"tyre file {str(p)!r} has {size} bytes, more than MAX_BYTES = {MAX_BYTES}")
    try:
        with open(p, "rb") as fh:
            raw = fh.read(MAX_BYTES + 1)
    except OSError as exc:
        raise ValueError(f"tyre file {str(p)!r} cannot be read: {exc.strerror or exc}") from None
    if len(raw) > MAX_BYTES:
        raise ValueError(f"tyre file {str(p)!r} is larger than MAX_BYTES = {MAX_BYTES}")
    nul = raw.find(bytes(1))
    if nul >= 0:
        raise ValueError(f"tyre file {str(p)!r} is binary (NUL byte at offset {nul}), not a .tir file")
    text, encoding = _decode(raw)
    lines = text.splitlines()
    if len(lines) > MAX_LINES:
        raise ValueError(f"{p}: {len(lines)} lines, more than MAX_LINES = {MAX_LINES}")
    sections, tables, current = {}, {}, None
    for number, line in enumerate(lines, 1):
        if len(line) > MAX_LINE:
            raise ValueError(f"{p}:{number}: line of {len(line)} characters, longer than MAX_LINE = {MAX_LINE}")
        s = line.strip().lstrip("\ufeff")
        if not s or s[0] in "$!":
            continue
        m = _SECTION.fullmatch(s)
        if m and (not m.group(2).strip() or m.group(2).strip()[0] in "$!"):
            current = m.group(1).strip().upper().replace(" ", "_")
            sections.setdefault(current, {})
            continue
        m = _KEY.fullmatch(s)
        if m:
            if current is None:
                raise ValueError(f"{p}:{number}: key {m.group(1)!r} before the first [SECTION]")
            key = m.group(1).upper()
            value, comment = _split_comment(m.group(2))
            if value is None:
                raise ValueError(f"{p}:{number}: key {key!r}: cannot read the value {m.group(2).strip()!r} "
                                 "(unterminated quote or text after the closing quote)")
            kind, body = value
            if kind == "q":
                parsed = body
            elif body == "":
                parsed = None
            else:
                num = _number(body)
                parsed = num if num is not None else body
            if key in sections[current]:
                raise ValueError(f"{p}:{number}: key {key!r} is given twice in [{current}] (first on line "
                                 f"{sections[current][key].line})")
            sections[current][key] = TirEntry(key, parsed, comment, current, number)
            continue
        if current is not None and (s.startswith("{") or _ROW.fullmatch(s)):
            tables.setdefault(current, []).append((number, s))
            continue
        raise ValueError(f"{p}:{number}: cannot read {s[:60]!r}: not a comment ($ or !), a [SECTION], "
                         "KEY = value or a table row")
    if "FITTYP" not in {k for sec in sections.values() for k in sec}:
        raise ValueError(f"{p}: key 'FITTYP' is missing (section [MODEL]); supported: "
                         + ", ".join(f"{k} (MF {v})" for k, v in FITTYP_VERSIONS.items()))
    return TirFile(p, sections, tables, encoding)
