"""Equations of motion of the chapter's systems, written once as dimensional sympy models.

Every model is a small factory function returning a :class:`ModelDefinition`:
time-domain equations (book numbers cited), the unknown motion variables, the
dimensional parameters, the non-dimensionalisation (6.10)/(6.40) as a symbolic
substitution, and the printed normalisation of the characteristic polynomial.
The generic pipeline (:mod:`shimmy_sym.symbolic.pipeline`) derives everything
else from these definitions; no model has a derivation of its own.

Conventions (Pacejka, *Tyre and Vehicle Dynamics*, ch. 6): ``s = V t`` (6.8) is
the travelled distance, ``d/ds = (1/V) d/dt``; yaw angle ``psi``; lateral
contact-centre displacement ``ybar``; leading-edge tyre deflection ``v1``;
transient slip angle ``alpha' = v1/sigma`` (6.6).
"""
from __future__ import annotations

import sympy as sp

from shimmy_sym.numeric.registry import POLYNOMIAL_TYRES
from shimmy_sym.symbolic.definitions import define_model
from shimmy_sym.symbolic.symbols import (CFa, CMa, Cgyr_d, I_d, Iz_d, LATEX_NAMES, ModelDefinition, NONDIMENSIONAL_SPECS, P_A, P_BETA, P_CGYR, P_CPSI, P_CPSI_DIM, P_CY, P_CY_DIM, P_E, P_E_DIM, P_F, P_ISTAR, P_K, P_KAPPA, P_KY, P_K_DIM, P_M, P_MB, P_SIGMA, P_T, P_V, P_V_DIM, P_ZETA, TIME, V_d, a_d, a_o, cpsi_d, cy_d, e_d, f_d, k_d, kappa_d, ky_d, m_d, nondimensional_symbol, p_dist, parameter_symbol, s_nd, s_time, sigma_d, symbol, time_function)
from shimmy_sym.symbolic.tyres import straight_tangent_tyre, tyre_geometry

__all__ = [
    "ModelDefinition",
    "LATEX_NAMES",
    "TIME",
    "trailing_wheel",
    "rigid_wheel",
    "yaw_lateral",
    "definition",
    "TYRES",
    "parameter_symbol",
    "NONDIMENSIONAL_SPECS",
]

#: tyre models available for the trailing wheel
TYRES = POLYNOMIAL_TYRES



# --------------------------------------------------------------------------- models
def trailing_wheel(tyre: str = "straight_tangent") -> ModelDefinition:
    """Simple trailing wheel with yaw freedom, Fig. 6.1, (6.1)-(6.9).

    Optional tyre gyroscopic couple of Exercise 6.1, (6.23)-(6.24):
    ``M_z,gyr = -C_gyr V^2 dF_y/ds`` added to the moment about the steer axis.

    Parameters
    ----------
    tyre : {"straight_tangent", "single_point"}
        Straight-tangent approximation (5.125-127) or single contact point
        (5.130-132: a = 0, relaxation length sigma + a).
    """
    offset, relaxation = tyre_geometry(tyre)
    psi, ybar, Mgyr = time_function("psi", r"\psi"), time_function("ybar", r"\bar{y}"), time_function("M_gyr", "M_{z,gyr}")
    d = sp.Derivative
    tyre_eqs, tyre_unknowns, Fy, Mz = straight_tangent_tyre(
        psi, ybar, V_d, contact_offset=offset, relaxation=relaxation,
        kappa=kappa_d, C_F=CFa, C_M=CMa)
    eqs = [
        ("6.1", sp.Eq(I_d * d(psi, TIME, 2) + k_d * d(psi, TIME) + cpsi_d * psi,
                      -Fy * e_d + Mz + Mgyr)),
        *tyre_eqs,
        ("6.9", sp.Eq(ybar, -e_d * psi)),
        # d/ds = (1/V) d/dt, so -C_gyr V^2 dF_y/ds = -C_gyr V dF_y/dt.
        ("6.23", sp.Eq(Mgyr, -Cgyr_d * V_d * d(Fy, TIME))),
    ]
    specs = [P_A, P_SIGMA, P_T, P_E, P_V, P_K, P_KAPPA, P_CPSI, P_CGYR]
    sym = {p.name: nondimensional_symbol(p) for p in specs}
    a, sigma, t, e, V, k, kappa, c_psi, C_gyr = (sym[n] for n in
        ("a", "sigma", "t", "e", "V", "k", "kappa", "c_psi", "C_gyr"))
    nondim = {  # (6.10) solved for the dimensional quantities; reference a_o, I, C_Falpha
        a_d: a * a_o, sigma_d: sigma * a_o, e_d: e * a_o, CMa: t * a_o * CFa,
        V_d: V * sp.sqrt(CFa * a_o**3 / I_d), kappa_d: kappa * CFa * a_o**2,
        k_d: k * sp.sqrt(I_d * CFa * a_o), cpsi_d: c_psi * CFa * a_o,
        Cgyr_d: C_gyr * I_d / (a_o * CFa),  # (6.24)
    }
    sigma_r = sigma if tyre == "straight_tangent" else sigma + a
    return define_model(
        name="trailing_wheel", tyre=tyre,
        title=f"Trailing wheel with yaw freedom, {tyre.replace('_', ' ')} tyre (Sec. 6.2)",
        equations=eqs, unknowns=[psi, ybar, Mgyr, *tyre_unknowns],
        parameters=specs, symbols=sym, nondimensional=nondim,
        # e^{p s_} with s_ = s/a_o = V t/a_o:  s = p V / a_o.
        laplace_substitution=p_dist * V_d / a_o, variable=p_dist,
        variable_meaning="p: Laplace variable per unit non-dimensional distance s/a_o (6.12)",
        leading_coefficient=sigma_r * V**2, references=[I_d, CFa, a_o],
        citation="(6.1)-(6.10), (6.23)-(6.24)")


def rigid_wheel() -> ModelDefinition:
    """Yaw and lateral freedom with a rigid wheel, Fig. 6.5, (6.25)-(6.34).

    Dimensional third-order system: the rigid disc cannot slip laterally, the
    non-holonomic constraint (6.29), with ``M_z = 0`` and ``a = 0`` (6.30).
    The point mass ``m_A`` on the wheel axis is eliminated by the derivation
    (it does not appear in (6.31)).
    """
    psi, y, Fy = time_function("psi", r"\psi"), time_function("y", "y"), time_function("F_y", "F_{y}")
    m_A = symbol("m_A", "m_{A}", "nonnegative")
    specs = [P_ISTAR, P_MB, P_E_DIM, P_V_DIM, P_K_DIM, P_CPSI_DIM, P_CY_DIM]
    sym = {}
    for p in specs:
        sym[p.name] = symbol(p.name + "_rigid", p.latex, p.domain)
    I_star, m_B, e, V, k, c_psi, c_y = (sym[n] for n in
        ("I_star", "m_B", "e", "V", "k", "c_psi", "c_y"))
    d = sp.Derivative
    eqs = [
        ("6.25", sp.Eq(-m_A * (e * d(psi, TIME, 2) - d(y, TIME, 2)) + m_B * d(y, TIME, 2) + c_y * y, Fy)),
        ("6.26", sp.Eq(m_A * e * (e * d(psi, TIME, 2) - d(y, TIME, 2)) + I_star * d(psi, TIME, 2)
                       + k * d(psi, TIME) + c_psi * psi, -Fy * e)),  # M_z = 0 (6.30)
        ("6.29", sp.Eq(psi - (d(y, TIME) - e * d(psi, TIME)) / V, 0)),
    ]
    return define_model(
        name="rigid_wheel", tyre=None,
        title="Yaw and lateral freedom with rigid wheel/tyre, third order (Sec. 6.3)",
        equations=eqs, unknowns=[psi, y, Fy], parameters=specs, symbols=sym,
        nondimensional=None, laplace_substitution=s_time, variable=s_time,
        variable_meaning="s: time Laplace variable [rad/s] (6.31)",
        leading_coefficient=I_star + m_B * e**2, references=[], auxiliary=[m_A],
        citation="(6.25)-(6.34)")


def yaw_lateral() -> ModelDefinition:
    """Fifth-order yaw + lateral system, Fig. 6.5, (6.35)-(6.40).

    Lateral compliance ``c_y`` (and damping ``k_y``) of the king-pin, gyroscopic
    coupling ``beta_gyr`` (6.35), camber-torsion ratio ``zeta_h`` (6.36), c.g.
    a distance ``f`` behind the steer axis, straight-tangent tyre.  The tyre
    sees the contact-centre lateral displacement ``ybar = zeta_h y - e psi``,
    which makes the lag (6.7) read as (6.39).
    """
    psi, y, ybar = time_function("psi", r"\psi"), time_function("y", "y"), time_function("ybar", r"\bar{y}")
    beta_s, zeta_s = nondimensional_symbol(P_BETA), nondimensional_symbol(P_ZETA)
    d = sp.Derivative
    tyre_eqs, tyre_unknowns, Fy, Mz = straight_tangent_tyre(
        psi, ybar, V_d, contact_offset=a_d, relaxation=sigma_d,
        kappa=kappa_d, C_F=CFa, C_M=CMa)
    eqs = [
        ("6.37", sp.Eq(m_d * (d(y, TIME, 2) - f_d * d(psi, TIME, 2)) + ky_d * d(y, TIME) + cy_d * y
                       - m_d * beta_s * V_d * d(psi, TIME), zeta_s * Fy)),
        ("6.38", sp.Eq(Iz_d * d(psi, TIME, 2) + k_d * d(psi, TIME) + cpsi_d * psi
                       + m_d * beta_s * V_d * d(y, TIME) + f_d * ky_d * d(y, TIME) + f_d * cy_d * y,
                       -Fy * (e_d - f_d) + Mz)),
        *tyre_eqs,
        ("6.39", sp.Eq(ybar, zeta_s * y - e_d * psi)),
    ]
    specs = [P_A, P_SIGMA, P_T, P_E, P_V, P_K, P_KAPPA, P_CPSI, P_CY, P_M, P_BETA, P_ZETA, P_F, P_KY]
    sym = {p.name: nondimensional_symbol(p) for p in specs}
    a, sigma, t, e, V, k, kappa, c_psi, c_y, m, f, k_y = (sym[n] for n in
        ("a", "sigma", "t", "e", "V", "k", "kappa", "c_psi", "c_y", "m", "f", "k_y"))
    T = sp.sqrt(Iz_d / (CFa * a_o))  # time unit of (6.40): s_ = s T
    nondim = {  # (6.40) solved for the dimensional quantities; reference a_o, I_z, C_Falpha
        a_d: a * a_o, sigma_d: sigma * a_o, e_d: e * a_o, f_d: f * a_o, CMa: t * a_o * CFa,
        V_d: V * sp.sqrt(CFa * a_o**3 / Iz_d), kappa_d: kappa * CFa * a_o**2,
        k_d: k * sp.sqrt(Iz_d * CFa * a_o), cpsi_d: c_psi * CFa * a_o,
        cy_d: c_y * CFa / a_o, m_d: m * Iz_d / a_o**2,
        ky_d: k_y * sp.sqrt(Iz_d * CFa * a_o) / a_o**2,
    }
    return define_model(
        name="yaw_lateral", tyre=None,
        title="Yaw and lateral freedom, elastic tyre, fifth order (Sec. 6.3)",
        equations=eqs, unknowns=[psi, y, ybar, *tyre_unknowns],
        parameters=specs, symbols=sym, nondimensional=nondim,
        laplace_substitution=s_nd / T, variable=s_nd,
        variable_meaning="s_: non-dimensional time Laplace variable s sqrt(I_z/(C_Falpha a_o)) (6.40)",
        leading_coefficient=m * sigma, references=[Iz_d, CFa, a_o],
        citation="(6.35)-(6.43)")


_FACTORIES = {"trailing_wheel": trailing_wheel, "rigid_wheel": rigid_wheel, "yaw_lateral": yaw_lateral}


def definition(name: str, tyre: str | None = None) -> ModelDefinition:
    """Model definition by registry name (``tyre`` only for ``trailing_wheel``).

    Parameters
    ----------
    name : {"trailing_wheel", "rigid_wheel", "yaw_lateral"}
    tyre : str, optional
        Tyre model of ``trailing_wheel``.
    """
    if name not in _FACTORIES:
        raise ValueError(f"unknown model {name!r}; choose one of {sorted(_FACTORIES)}")
    if name == "trailing_wheel":
        return trailing_wheel(tyre or "straight_tangent")
    if tyre is not None:
        raise ValueError(f"model {name!r} has no tyre option (got tyre={tyre!r})")
    return _FACTORIES[name]()
