"""Magic Formula pure side slip: F_y0 and M_z0 of MF 5.2, 6.1 and 6.2, written once.

The expressions follow Pacejka, *Tyre and Vehicle Dynamics* (2nd/3rd ed.), sec. 4.3.2, equations
(4.E19)-(4.E30) for the side force and (4.E31)-(4.E47) for the aligning moment (the MF-Tyre 6.1/6.2
equation manual uses the same set; MF 5.2 as in the MF-Tyre 5.2 / ADAMS PAC2002 manuals), for free rolling
(kappa = 0), no turn slip (all zeta = 1), forward speed (sgn V_cx = 1, cos' alpha = cos alpha) and the
speed-independent friction (LMUV = 0).  Signs are those of the file (ISO-W / TYDEX W axes: a normal tyre
has PKY1 < 0, so F_y0 falls with alpha).

:func:`pure_side_slip` takes an *operations* namespace (:data:`NUMPY_OPS` or :func:`casadi_ops`), so the
same code gives numpy values (also for complex alpha: complex-step checks) and casadi expressions
(algorithmic differentiation: the exact slopes of :mod:`shimmy_sym.tyres.linear`).

No sympy here.
"""
from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np

__all__ = ["COEFFICIENTS", "CAMBER_ONLY", "SCALING", "NUMPY_OPS", "casadi_ops", "pure_side_slip", "EPS"]

#: the epsilon of the manuals that keeps B = K/(C D) finite at D = 0
EPS = 1e-6

#: the coefficients each version's pure side-slip F_y0, M_z0 need (the file must give them)
COEFFICIENTS = {
    "5.2": ("PCY1", "PDY1", "PDY2", "PDY3", "PEY1", "PEY2", "PEY3", "PEY4", "PKY1", "PKY2", "PKY3",
            "PHY1", "PHY2", "PHY3", "PVY1", "PVY2", "PVY3", "PVY4",
            "QBZ1", "QBZ2", "QBZ3", "QBZ4", "QBZ5", "QBZ9", "QBZ10", "QCZ1", "QDZ1", "QDZ2", "QDZ3", "QDZ4",
            "QDZ6", "QDZ7", "QDZ8", "QDZ9", "QEZ1", "QEZ2", "QEZ3", "QEZ4", "QEZ5", "QHZ1", "QHZ2", "QHZ3",
            "QHZ4"),
    "6.1": ("PCY1", "PDY1", "PDY2", "PDY3", "PEY1", "PEY2", "PEY3", "PEY4", "PEY5", "PKY1", "PKY2", "PKY3",
            "PKY4", "PKY5", "PKY6", "PKY7", "PHY1", "PHY2", "PVY1", "PVY2", "PVY3", "PVY4",
            "PPY1", "PPY2", "PPY3", "PPY4", "PPY5",
            "QBZ1", "QBZ2", "QBZ3", "QBZ5", "QBZ6", "QBZ9", "QBZ10", "QCZ1", "QDZ1", "QDZ2", "QDZ3", "QDZ4",
            "QDZ6", "QDZ7", "QDZ8", "QDZ9", "QDZ10", "QDZ11", "QEZ1", "QEZ2", "QEZ3", "QEZ4", "QEZ5",
            "QHZ1", "QHZ2", "QHZ3", "QHZ4", "PPZ1", "PPZ2"),
}
COEFFICIENTS["6.2"] = COEFFICIENTS["6.1"]

#: the coefficients that only multiply the camber angle: at zero camber they do not enter F_y0, M_z0, so a file
#: without them (real MF 6.1/6.2 files often lack QBZ6) still gives the straight-running tyre
CAMBER_ONLY = {
    "5.2": ("PDY3", "PEY4", "PKY3", "PHY3", "PVY3", "PVY4", "QBZ4", "QBZ5", "QDZ3", "QDZ4", "QDZ8", "QDZ9", "QEZ5",
            "QHZ3", "QHZ4"),
    "6.1": ("PDY3", "PEY4", "PEY5", "PKY3", "PKY5", "PKY6", "PKY7", "PVY3", "PVY4", "PPY5", "QBZ5", "QBZ6", "QDZ3",
            "QDZ4", "QDZ8", "QDZ9", "QDZ10", "QDZ11", "QEZ5", "QHZ3", "QHZ4", "PPZ2"),
}
CAMBER_ONLY["6.2"] = CAMBER_ONLY["6.1"]

#: scaling factors each version uses (absent from a file: 1, the format's neutral value; reported as defaults)
SCALING = {"5.2": ("LFZO", "LCY", "LMUY", "LEY", "LKY", "LHY", "LVY", "LTR", "LRES", "LGAY", "LGAZ"),
           "6.1": ("LFZO", "LCY", "LMUY", "LEY", "LKY", "LHY", "LVY", "LTR", "LRES", "LKYC", "LKZC")}
SCALING["6.2"] = SCALING["6.1"]

#: numpy operations (complex-safe: the sign of a shifted slip is taken on its real part)
NUMPY_OPS = SimpleNamespace(
    sin=np.sin, cos=np.cos, atan=np.arctan, tan=np.tan, sqrt=np.sqrt, fabs=np.abs,
    sign=lambda x: np.sign(np.real(x)),
    min1=lambda x: np.where(np.real(x) > 1.0, 1.0, x),
)


def casadi_ops():
    """The operations namespace for casadi SX expressions.

    Returns
    -------
    types.SimpleNamespace
    """
    import casadi as ca
    return SimpleNamespace(sin=ca.sin, cos=ca.cos, atan=ca.atan, tan=ca.tan, sqrt=ca.sqrt, fabs=ca.fabs,
                           sign=ca.sign, min1=lambda x: ca.fmin(x, 1.0))


def pure_side_slip(c: dict, version: str, alpha, Fz, dpi, gamma, ops=None) -> dict:
    """F_y0, M_z0 and their parts for pure side slip (equation numbers of Pacejka sec. 4.3.2).

    Parameters
    ----------
    c : dict
        Coefficients (:data:`COEFFICIENTS`, :data:`SCALING` of the version) and ``FNOMIN`` [N], ``UNLOADED_RADIUS`` [m]
        (``R0``), in SI.
    version : {"5.2", "6.1", "6.2"}
        Magic Formula version.
    alpha : float, array or casadi SX
        Slip angle [rad] (ISO-W sign).
    Fz : float, array or SX
        Vertical load [N].
    dpi : float, array or SX
        Normalised pressure increment (p - NOMPRES)/NOMPRES (4.E2b); ignored by MF 5.2.
    gamma : float, array or SX
        Inclination angle [rad].
    ops : namespace, optional
        :data:`NUMPY_OPS` (default) or :func:`casadi_ops`.

    Returns
    -------
    dict
        ``Fy0``, ``Mz0``, ``Kya`` (cornering stiffness B C D, (4.E25)), ``By``, ``Cy``, ``Dy``, ``Ey``,
        ``SHy``, ``SVy``, ``t0`` (pneumatic trail, (4.E32)), ``Mzr0`` (residual torque, (4.E34)).
    """
    o = NUMPY_OPS if ops is None else ops
    Fz0p = c["FNOMIN"] * c["LFZO"]                                     # (4.E1)
    dfz = (Fz - Fz0p) / Fz0p                                           # (4.E2a)
    R0 = c["UNLOADED_RADIUS"]
    LMUY = c["LMUY"]                                                   # LMUY* = LMUY (LMUV = 0); LMUY' too
    if version == "5.2":
        a_s = alpha
        gy = gamma * c["LGAY"]
        gz = gamma * c["LGAZ"]
        Kya = (c["PKY1"] * c["FNOMIN"] * o.sin(2 * o.atan(Fz / (c["PKY2"] * Fz0p))) * (1 - c["PKY3"] * o.fabs(gy))
               * c["LFZO"] * c["LKY"])
        SHy = (c["PHY1"] + c["PHY2"] * dfz) * c["LHY"] + c["PHY3"] * gy
        SVy = Fz * ((c["PVY1"] + c["PVY2"] * dfz) * c["LVY"] + (c["PVY3"] + c["PVY4"] * dfz) * gy) * LMUY
        mu_y = (c["PDY1"] + c["PDY2"] * dfz) * (1 - c["PDY3"] * gy ** 2) * LMUY
        a_y = a_s + SHy
        Ey = (c["PEY1"] + c["PEY2"] * dfz) * (1 - (c["PEY3"] + c["PEY4"] * gy) * o.sign(a_y)) * c["LEY"]
    else:
        a_s = o.tan(alpha)                                             # (4.E3) alpha*
        gs = o.sin(gamma)                                              # (4.E4) gamma*
        Kya = (c["PKY1"] * Fz0p * (1 + c["PPY1"] * dpi) * (1 - c["PKY3"] * o.fabs(gs))     # (4.E25)
               * o.sin(c["PKY4"] * o.atan((Fz / Fz0p) / ((c["PKY2"] + c["PKY5"] * gs ** 2) * (1 + c["PPY2"] * dpi))))
               * c["LKY"])
        SVyg = Fz * (c["PVY3"] + c["PVY4"] * dfz) * gs * c["LKYC"] * LMUY                 # (4.E28)
        Kyg0 = Fz * (c["PKY6"] + c["PKY7"] * dfz) * (1 + c["PPY5"] * dpi) * c["LKYC"]     # (4.E30)
        Kya_eps = Kya + EPS * _sgn(Kya, o)
        SHy = (c["PHY1"] + c["PHY2"] * dfz) * c["LHY"] + (Kyg0 * gs - SVyg) / Kya_eps      # (4.E27)
        SVy = Fz * (c["PVY1"] + c["PVY2"] * dfz) * c["LVY"] * LMUY + SVyg                 # (4.E29)
        mu_y = ((c["PDY1"] + c["PDY2"] * dfz) * (1 + c["PPY3"] * dpi + c["PPY4"] * dpi ** 2)  # (4.E23)
                * (1 - c["PDY3"] * gs ** 2) * LMUY)
        a_y = a_s + SHy                                                                    # (4.E20)
        Ey = ((c["PEY1"] + c["PEY2"] * dfz)                                                # (4.E24)
              * (1 + c["PEY5"] * gs ** 2 - (c["PEY3"] + c["PEY4"] * gs) * o.sign(a_y)) * c["LEY"])
    Ey = o.min1(Ey)                                                    # E <= 1
    Cy = c["PCY1"] * c["LCY"]                                          # (4.E21)
    Dy = mu_y * Fz                                                     # (4.E22)
    By = Kya / (Cy * Dy + EPS * _sgn(Cy * Dy, o))                      # (4.E26)
    Bx = By * a_y
    Fy0 = Dy * o.sin(Cy * o.atan(Bx - Ey * (Bx - o.atan(Bx)))) + SVy   # (4.E19)

    cos_a = o.cos(alpha)                                               # cos' alpha = V_cx / V_c
    Kya_eps = Kya + EPS * _sgn(Kya, o)
    SHf = SHy + SVy / Kya_eps                                          # (4.E37)
    a_r = a_s + SHf                                                    # (4.E36)
    if version == "5.2":
        SHt = c["QHZ1"] + c["QHZ2"] * dfz + (c["QHZ3"] + c["QHZ4"] * dfz) * gz
        Bt = ((c["QBZ1"] + c["QBZ2"] * dfz + c["QBZ3"] * dfz ** 2) * (1 + c["QBZ4"] * gz + c["QBZ5"] * o.fabs(gz))
              * c["LKY"] / LMUY)
        Dt = Fz * (c["QDZ1"] + c["QDZ2"] * dfz) * (1 + c["QDZ3"] * gz + c["QDZ4"] * gz ** 2) * (R0 / Fz0p) * c["LTR"]
        g_e = gz
        Br = c["QBZ9"] * c["LKY"] / LMUY + c["QBZ10"] * By * Cy
        Dr = Fz * ((c["QDZ6"] + c["QDZ7"] * dfz) * c["LRES"] + (c["QDZ8"] + c["QDZ9"] * dfz) * gz) * R0 * LMUY
    else:
        SHt = c["QHZ1"] + c["QHZ2"] * dfz + (c["QHZ3"] + c["QHZ4"] * dfz) * gs            # (4.E35)
        Bt = ((c["QBZ1"] + c["QBZ2"] * dfz + c["QBZ3"] * dfz ** 2)                         # (4.E40)
              * (1 + c["QBZ5"] * o.fabs(gs) + c["QBZ6"] * gs ** 2) * c["LKY"] / LMUY)
        Dt0 = Fz * (R0 / Fz0p) * (c["QDZ1"] + c["QDZ2"] * dfz) * (1 - c["PPZ1"] * dpi) * c["LTR"]   # (4.E42)
        Dt = Dt0 * (1 + c["QDZ3"] * o.fabs(gs) + c["QDZ4"] * gs ** 2)                      # (4.E43)
        g_e = gs
        Br = c["QBZ9"] * c["LKY"] / LMUY + c["QBZ10"] * By * Cy                            # (4.E45)
        Dr = Fz * R0 * ((c["QDZ6"] + c["QDZ7"] * dfz) * c["LRES"]                          # (4.E47)
                        + ((c["QDZ8"] + c["QDZ9"] * dfz) * (1 + c["PPZ2"] * dpi)
                           + (c["QDZ10"] + c["QDZ11"] * dfz) * o.fabs(gs)) * gs * c["LKZC"]) * LMUY
    a_t = a_s + SHt                                                    # (4.E34)
    Ct = c["QCZ1"]                                                     # (4.E41)
    Et = o.min1((c["QEZ1"] + c["QEZ2"] * dfz + c["QEZ3"] * dfz ** 2)   # (4.E44)
                * (1 + (c["QEZ4"] + c["QEZ5"] * g_e) * (2 / math.pi) * o.atan(Bt * Ct * a_t)))
    Btx = Bt * a_t
    t0 = Dt * o.cos(Ct * o.atan(Btx - Et * (Btx - o.atan(Btx)))) * cos_a    # (4.E32)
    Mzr0 = Dr * o.cos(o.atan(Br * a_r)) * cos_a                        # (4.E33), C_r = zeta_7 = 1
    Mz0 = -t0 * Fy0 + Mzr0                                             # (4.E31)
    return {"Fy0": Fy0, "Mz0": Mz0, "Kya": Kya, "By": By, "Cy": Cy, "Dy": Dy, "Ey": Ey, "SHy": SHy, "SVy": SVy,
            "t0": t0, "Mzr0": Mzr0}


def _sgn(x, o):
    """sign(x) with sign(0) = 1 (the manuals' epsilon must not cancel at zero)."""
    return (o.sign(x) >= 0) * 2 - 1
