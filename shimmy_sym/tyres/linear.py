"""The chapter's linear tyre parameters from a Magic Formula file: :class:`TyreLinear`.

At straight running (pure side slip, alpha = 0, F_x = 0, no turn slip) the stability analysis of
chapter 6 needs the cornering stiffness C_Falpha, the aligning stiffness C_Malpha (or the pneumatic trail
t = C_Malpha / C_Falpha of the straight-tangent model, (6.2)-(6.4)), the relaxation length sigma and the
half contact length a.  From a ``.tir`` file:

* ``C_Falpha = -dF_y0/dalpha`` and ``C_Malpha = dM_z0/dalpha`` at alpha = 0 with M_z0 = -t_0 F_y0 + M_zr0
  (:mod:`shimmy_sym.tyres.magic_formula`), differentiated exactly by casadi's algorithmic differentiation
  of the expressions (no finite differences); the minus sign takes the ISO-W side force to the book's
  positive stiffness;
* ``K_yalpha = -B_y C_y D_y`` (4.E25), the MF cornering stiffness at the slip where F_y0 - S_Vy is zero
  (it differs from C_Falpha by the horizontal and vertical shifts);
* ``C_Fy = LATERAL_STIFFNESS (1 + PCFY1 dfz + PCFY2 dfz^2)(1 + PCFY3 dpi)`` and ``sigma = K_yalpha / C_Fy``
  (MF 6.1/6.2); MF 5.2: ``sigma = PTY1 sin(2 atan(F_z / (PTY2 F'_z0))) (1 - PKY3 |gamma|) R0 LFZO LSGAL``;
* ``a = R0 (Q_RA2 F_z/(C_z R0) + Q_RA1 sqrt(F_z/(C_z R0)))``, ``C_z = VERTICAL_STIFFNESS (1 + PFZ1 dpi)``.

A quantity the file cannot give is ``None`` and listed in :attr:`TyreLinear.missing` with the reason.

No sympy here.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from shimmy_sym.tyres.magic_formula import CAMBER_ONLY, COEFFICIENTS, SCALING, casadi_ops, pure_side_slip

__all__ = ["TyreLinear", "CHAPTER_QUANTITIES", "linearise", "curves", "coefficients"]

#: the quantities a tyre gives a parameter set of the chapter (SI: m, m, m, N/rad, N m/rad)
CHAPTER_QUANTITIES = ("a", "sigma", "t", "C_Falpha")

_UNITS = {"Fz": "N", "pressure": "Pa", "camber": "rad", "C_Falpha": "N/rad", "C_Malpha": "N m/rad",
          "K_yalpha": "N/rad", "t": "m", "C_Fy": "N/m", "sigma": "m", "a": "m"}
_DESCRIPTION = {"Fz": "vertical wheel load", "pressure": "inflation pressure", "camber": "inclination angle",
                "C_Falpha": "cornering stiffness -dFy0/dalpha at alpha = 0",
                "C_Malpha": "aligning stiffness dMz0/dalpha at alpha = 0",
                "K_yalpha": "MF cornering stiffness B_y C_y D_y (4.E25)",
                "t": "pneumatic trail C_Malpha / C_Falpha", "C_Fy": "lateral carcass stiffness",
                "sigma": "relaxation length", "a": "half contact length"}


@dataclass(frozen=True)
class TyreLinear:
    """Linearised tyre parameters at one load, pressure and camber (or arrays of them), in SI.

    Attributes
    ----------
    Fz : float or numpy.ndarray
        Vertical load [N].
    pressure : float, numpy.ndarray or None
        Inflation pressure [Pa] (``None`` for an MF 5.2 file, which has no pressure dependence).
    camber : float or numpy.ndarray
        Inclination angle [rad].
    C_Falpha : float or numpy.ndarray
        Cornering stiffness -dF_y0/dalpha at alpha = 0 [N/rad] (book sign: positive).
    C_Malpha : float or numpy.ndarray
        Aligning stiffness dM_z0/dalpha at alpha = 0 [N m/rad].
    K_yalpha : float or numpy.ndarray
        MF cornering stiffness -B_y C_y D_y [N/rad] (book sign).
    t : float or numpy.ndarray
        Pneumatic trail C_Malpha / C_Falpha [m] (straight-tangent model).
    C_Fy : float, numpy.ndarray or None
        Lateral carcass stiffness [N/m].
    sigma : float, numpy.ndarray or None
        Relaxation length [m].
    a : float, numpy.ndarray or None
        Half contact length [m].
    mf_version : str
    source : str
        The ``.tir`` file.
    missing : dict
        Quantity -> why the file cannot give it.
    defaults : tuple
        Scaling factors absent from the file, taken as 1 (the format's neutral value).
    """

    Fz: object
    pressure: object
    camber: object
    C_Falpha: object
    C_Malpha: object
    K_yalpha: object
    t: object
    C_Fy: object
    sigma: object
    a: object
    mf_version: str
    source: str
    missing: dict = field(default_factory=dict)
    defaults: tuple = ()

    def quantities(self) -> dict:
        """The chapter's quantities this tyre gives (``a``, ``sigma``, ``t``, ``C_Falpha``; SI), ``None`` left out.

        Returns
        -------
        dict
        """
        return {k: getattr(self, k) for k in CHAPTER_QUANTITIES if getattr(self, k) is not None}

    def as_dict(self) -> dict:
        """Plain values (floats or lists) with units, for JSON.

        Returns
        -------
        dict
        """
        def plain(v):
            if v is None:
                return None
            return float(v) if np.ndim(v) == 0 else np.asarray(v, dtype=float).tolist()
        out = {"source": self.source, "mf_version": self.mf_version}
        for k in _UNITS:
            out[k] = plain(getattr(self, k))
        out["units"] = dict(_UNITS)
        out["missing"] = dict(self.missing)
        out["defaults"] = list(self.defaults)
        return out

    def table(self) -> str:
        """A text table: quantity, value, unit, meaning (scalar results; arrays print their values).

        Returns
        -------
        str
        """
        rows = [f"tyre file {self.source} (Magic Formula {self.mf_version})"]
        for k, unit in _UNITS.items():
            v = getattr(self, k)
            if v is None:
                text = "-"
            elif np.ndim(v) == 0:
                text = f"{float(v):.6g}"
            else:
                text = np.array2string(np.asarray(v, dtype=float), precision=6, separator=", ")
            rows.append(f"  {k:<9} {text:>14} {unit:<8} {_DESCRIPTION[k]}")
        for k, why in self.missing.items():
            rows.append(f"  missing {k}: {why}")
        if self.defaults:
            rows.append(f"  scaling factors not in the file, taken as 1: {', '.join(self.defaults)}")
        return "\n".join(rows)


def coefficients(tir) -> tuple[dict, tuple]:
    """The coefficients of :func:`~shimmy_sym.tyres.magic_formula.pure_side_slip` from a file (SI).

    Parameters
    ----------
    tir : TirFile

    Returns
    -------
    (dict, tuple)
        Coefficients, and the scaling factors absent from the file (taken as 1).

    Raises
    ------
    ValueError
        A needed coefficient is missing, empty or not a number (naming key, file and line).
    """
    camber_only = CAMBER_ONLY[tir.mf_version]
    c = {k: (tir.value(k) if k not in camber_only or k in tir else 0.0)     # absent camber terms: checked by
         for k in COEFFICIENTS[tir.mf_version] + ("FNOMIN", "UNLOADED_RADIUS")}   # camber_check at camber != 0
    absent = tuple(k for k in SCALING[tir.mf_version] if k not in tir)
    for k in SCALING[tir.mf_version]:
        c[k] = tir.value(k, default=1.0)
    if c["FNOMIN"] * c["LFZO"] <= 0:
        raise ValueError(f"{tir.path}: FNOMIN * LFZO must be > 0, got {c['FNOMIN'] * c['LFZO']}")
    return c, absent


def _evaluator(tir):
    """casadi Function (alpha, Fz, dpi, gamma) -> (dFy0/dalpha, dMz0/dalpha, Kya), built once per file."""
    with tir._lock:
        f = tir._evaluators.get("slopes")
        if f is not None:
            return f
    import casadi as ca
    c, _ = coefficients(tir)
    alpha, Fz, dpi, gamma = (ca.SX.sym(n) for n in ("alpha", "Fz", "dpi", "gamma"))
    r = pure_side_slip(c, tir.mf_version, alpha, Fz, dpi, gamma, casadi_ops())
    f = ca.Function("mf_slopes", [alpha, Fz, dpi, gamma],
                    [ca.jacobian(r["Fy0"], alpha), ca.jacobian(r["Mz0"], alpha), r["Kya"]])
    with tir._lock:
        tir._evaluators.setdefault("slopes", f)
        return tir._evaluators["slopes"]


def _pressure(tir, pressure):
    """(pressure [Pa] or None, dpi) with the file's default and MF 5.2's refusal."""
    if tir.mf_version == "5.2":
        if pressure is not None:
            raise ValueError(f"pressure: {tir.path} is an MF 5.2 file (FITTYP {tir.fittyp}), which has no "
                             "inflation-pressure dependence; give no pressure")
        return None, 0.0
    nom = tir.value("NOMPRES")
    if nom <= 0:
        raise ValueError(f"{tir.path}:{tir.entry('NOMPRES').line}: NOMPRES must be > 0, got {nom}")
    if pressure is None:
        pressure = tir.value("INFLPRES") if tir.has_value("INFLPRES") else nom
    p = np.asarray(pressure, dtype=float)
    if not np.all(np.isfinite(p)) or np.any(p <= 0):
        raise ValueError(f"pressure must be finite and > 0 [Pa], got {pressure!r}")
    return p, (p - nom) / nom


def _span(x, unit):
    lo, hi = float(np.min(x)), float(np.max(x))
    return f"{lo:.6g} {unit}" if lo == hi else f"{lo:.6g}..{hi:.6g} {unit}"


def _check_ranges(tir, Fz, p):
    if "FZMIN" in tir and "FZMAX" in tir and tir.has_value("FZMIN") and tir.has_value("FZMAX"):
        lo, hi = tir.value("FZMIN"), tir.value("FZMAX")
        if np.any(Fz < lo) or np.any(Fz > hi):
            tir.warn_once("load", f"{tir.path}: load {_span(Fz, 'N')} outside FZMIN-FZMAX = "
                                  f"{lo:.6g}-{hi:.6g} N: the Magic Formula fit is extrapolated")
    if p is not None and tir.has_value("PRESMIN") and tir.has_value("PRESMAX"):
        lo, hi = tir.value("PRESMIN"), tir.value("PRESMAX")
        if np.any(p < lo) or np.any(p > hi):
            tir.warn_once("pressure", f"{tir.path}: pressure {_span(p, 'Pa')} outside "
                                      f"PRESMIN-PRESMAX = {lo:.6g}-{hi:.6g} Pa: the Magic Formula fit is "
                                      "extrapolated")


def _camber_check(tir, camber) -> None:
    """A camber angle needs the camber coefficients the file may leave out at straight running."""
    if np.any(np.asarray(camber) != 0):
        absent = [k for k in CAMBER_ONLY[tir.mf_version] if k not in tir]
        if absent:
            raise ValueError(f"{tir.path}: camber != 0 needs {', '.join(absent)} (MF {tir.mf_version} camber "
                             f"coefficients) and the file has no {'such key' if len(absent) == 1 else 'such keys'}")


def _structural(tir, key):
    """SI value of a structural key, or the reason it cannot be used."""
    if key not in tir:
        return None, f"the file has no {key}"
    if not tir.has_value(key):
        return None, f"{key} is empty (line {tir.entry(key).line})"
    return tir.value(key), None


def linearise(tir, Fz, pressure=None, camber=0.0) -> TyreLinear:
    """:meth:`TirFile.linear`: the linearised tyre at load ``Fz``, ``pressure``, ``camber`` (arrays broadcast).

    Parameters
    ----------
    tir : TirFile
    Fz : float or array_like
        Vertical load [N], > 0.
    pressure : float or array_like, optional
        Inflation pressure [Pa].
    camber : float or array_like
        Inclination angle [rad].

    Returns
    -------
    TyreLinear

    Raises
    ------
    ValueError
        A bad load, pressure or camber, a pressure for an MF 5.2 file, a needed coefficient missing.
    """
    Fz_a = np.asarray(Fz, dtype=float)
    if Fz_a.size == 0 or not np.all(np.isfinite(Fz_a)) or np.any(Fz_a <= 0):
        raise ValueError(f"Fz must be finite and > 0 [N], got {Fz!r}")
    g_a = np.asarray(camber, dtype=float)
    if not np.all(np.isfinite(g_a)) or np.any(np.abs(g_a) >= math.pi / 2):
        raise ValueError(f"camber must be finite with |camber| < pi/2 [rad], got {camber!r}")
    p_a, dpi = _pressure(tir, pressure)
    _camber_check(tir, g_a)
    shape = np.broadcast_shapes(Fz_a.shape, g_a.shape, np.shape(dpi))
    Fz_b = np.broadcast_to(Fz_a, shape)
    g_b = np.broadcast_to(g_a, shape)
    dpi_b = np.broadcast_to(np.asarray(dpi, dtype=float), shape)
    _check_ranges(tir, Fz_b, p_a)
    c, absent = coefficients(tir)
    f = _evaluator(tir)
    n = int(np.prod(shape, dtype=np.int64)) if shape else 1
    row = lambda x: np.ascontiguousarray(x, dtype=float).reshape(1, n)
    out = f.map(n)(np.zeros((1, n)), row(Fz_b), row(dpi_b), row(g_b))
    dFy, dMz, Kya = (np.asarray(o, dtype=float).reshape(shape) for o in out)
    C_Falpha, C_Malpha, K_yalpha = -dFy, dMz, -Kya          # ISO-W -> the book's positive stiffnesses
    t = C_Malpha / C_Falpha
    missing = {}
    Fz0p = c["FNOMIN"] * c["LFZO"]
    dfz = (Fz_b - Fz0p) / Fz0p
    R0 = c["UNLOADED_RADIUS"]
    C_Fy = sigma = a = None
    if tir.mf_version == "5.2":
        missing["C_Fy"] = "MF 5.2 gives the relaxation length directly (PTY1, PTY2), not a carcass stiffness"
        if tir.has_value("PTY1") and tir.has_value("PTY2"):
            sigma = (tir.value("PTY1") * np.sin(2 * np.arctan(Fz_b / (tir.value("PTY2") * Fz0p)))
                     * (1 - c["PKY3"] * np.abs(g_b * c["LGAY"])) * R0 * c["LFZO"] * tir.value("LSGAL", 1.0))
        else:
            missing["sigma"] = "the MF 5.2 file has no PTY1, PTY2 (relaxation length)"
    else:
        ky, why = _structural(tir, "LATERAL_STIFFNESS")
        if why is None:
            for k in ("PCFY1", "PCFY2", "PCFY3"):
                if not tir.has_value(k):
                    why = f"the file has no {k} (load/pressure dependence of LATERAL_STIFFNESS)"
                    break
        if why is None:
            C_Fy = ky * (1 + tir.value("PCFY1") * dfz + tir.value("PCFY2") * dfz ** 2) * (1 + tir.value("PCFY3") * dpi_b)
            if np.any(C_Fy <= 0):
                raise ValueError(f"{tir.path}: the lateral carcass stiffness C_Fy is not positive at Fz = {Fz!r} "
                                 "(LATERAL_STIFFNESS, PCFY1-3)")
            sigma = K_yalpha / C_Fy
        else:
            missing["C_Fy"] = why
            missing["sigma"] = f"sigma = K_yalpha / C_Fy needs C_Fy: {why}"
    cz, why = _structural(tir, "VERTICAL_STIFFNESS")
    if why is None:
        q1 = tir.value("Q_RA1", 0.0) if tir.has_value("Q_RA1") or "Q_RA1" not in tir else None
        q2 = tir.value("Q_RA2", 0.0) if tir.has_value("Q_RA2") or "Q_RA2" not in tir else None
        if q1 is None or q2 is None:
            why = "Q_RA1 or Q_RA2 is empty"
        elif q1 == 0 and q2 == 0:
            why = "the file has no contact-length coefficients (Q_RA1 = Q_RA2 = 0 or absent)"
        elif tir.mf_version != "5.2" and not tir.has_value("PFZ1"):
            why = "the file has no PFZ1 (pressure dependence of VERTICAL_STIFFNESS)"
        else:
            Cz = cz * (1 + (tir.value("PFZ1") if tir.mf_version != "5.2" else 0.0) * dpi_b)
            rho = Fz_b / (Cz * R0)
            a = R0 * (q2 * rho + q1 * np.sqrt(rho))
    if why is not None:
        missing["a"] = why
    scalar = lambda v: None if v is None else (float(v) if np.ndim(v) == 0 else np.array(v))
    p_out = None if p_a is None else scalar(np.broadcast_to(p_a, shape) if np.ndim(p_a) else p_a)
    return TyreLinear(Fz=scalar(Fz_b), pressure=p_out, camber=scalar(g_b), C_Falpha=scalar(C_Falpha),
                      C_Malpha=scalar(C_Malpha), K_yalpha=scalar(K_yalpha), t=scalar(t), C_Fy=scalar(C_Fy),
                      sigma=scalar(sigma), a=scalar(a), mf_version=tir.mf_version, source=tir.path,
                      missing=missing, defaults=absent)


def curves(tir, alpha, Fz, pressure=None, camber=0.0):
    """:meth:`TirFile.forces`: F_y0(alpha), M_z0(alpha) in numpy (complex alpha allowed).

    Parameters
    ----------
    tir : TirFile
    alpha : array_like
        Slip angle [rad].
    Fz : array_like
        Vertical load [N].
    pressure : array_like, optional
        Inflation pressure [Pa].
    camber : array_like
        Inclination angle [rad].

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
    """
    c, _ = coefficients(tir)
    _, dpi = _pressure(tir, pressure)
    _camber_check(tir, camber)
    r = pure_side_slip(c, tir.mf_version, np.asarray(alpha), np.asarray(Fz, dtype=float), dpi,
                       np.asarray(camber, dtype=float))
    return r["Fy0"], r["Mz0"]
