"""Limit cycles by harmonic balance (Krylov-Bogoljubov / Magnus), (6.84)-(6.91), third and fifth order.

The equivalent linear system is the linear model with the describing functions of
:mod:`shimmy_sym.nonlinear.describing` in place of the non-linear elements: ``C*`` in place of ``e + t``
(so ``t_eq = C* - e``), ``c_psi + c*`` and ``k + k*`` - evaluated by the model's own generated coefficients
and Hurwitz minors.  The limit cycles are the zeros of ``H_2`` in the amplitude psi_o, with the frequency
from ``p = i omega_s`` (6.90) and the ratio (6.91); stable where ``dH_2/dpsi_o > 0``.  The fifth-order
yaw_lateral model works the same way with ``H_4`` (see :func:`limit_cycles`).  Each cycle is a
:class:`LimitCycle` (item access ``c["psi_amplitude"]`` kept for compatibility).  The work is bounded:
at most :data:`MAX_GRID` (:data:`MAX_GRID_FIFTH`) amplitudes, each refined by a bounded number of
Illinois steps.
"""
from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, fields

import numpy as np

from shimmy_sym.nonlinear._checks import count, real
from shimmy_sym.nonlinear.delayed import limit_cycles_delayed
from shimmy_sym.nonlinear.describing import describing_friction, describing_tyre
from shimmy_sym.nonlinear.parameters import SMALL_ANGLE_LIMIT, has_memory_counterpart, lag, split_parameters
from shimmy_sym.numeric.base import require_model
from shimmy_sym.numeric.roots import illinois

__all__ = ["LimitCycle", "limit_cycles", "equivalent_system", "equivalent_parameters_fifth", "harmonic_balance_H2", "MAX_GRID", "MAX_GRID_FIFTH",
           "PSI_RANGE_LIMITS"]

#: most grid points of :func:`limit_cycles` for the third order (vectorised, ~1 ms a point on one core)
MAX_GRID = 10_000
#: most grid points for the fifth-order yaw_lateral (a fixed-point iteration with mode shapes per point,
#: ~40 ms a point)
MAX_GRID_FIFTH = 1_000
#: the amplitudes psi_range may span [rad]: above pi/2 the small-angle kinematics of (6.11) mean nothing,
#: below 1e-12 rad the equivalent system is the linear one to rounding
PSI_RANGE_LIMITS = (1e-12, math.pi / 2)


@dataclass(frozen=True, eq=False, repr=False)
class LimitCycle(Mapping):
    """A limit cycle by harmonic balance (one entry of :func:`limit_cycles`).

    Item access ``c["psi_amplitude"]`` (and ``dict(c)``, ``c.keys()``, ``c.get(...)``, equality with a dict) is
    kept for compatibility with the plain dicts :func:`limit_cycles` returned before; new code should use
    the attributes.

    Attributes
    ----------
    psi_amplitude : float
        Yaw amplitude psi_o [rad].
    alpha_amplitude : float
        Amplitude alpha'_o of the transient slip angle [rad].
    omega : float
        Path frequency omega_s [1/a_o].
    stable : bool
        Stable cycle (``dH2 > 0``).
    dH2 : float
        Slope of the last Hurwitz determinant (``H_2``; ``H_4`` for yaw_lateral) in psi_o.
    """

    psi_amplitude: float
    alpha_amplitude: float
    omega: float
    stable: bool
    dH2: float

    def to_dict(self) -> dict:
        """The fields as a plain dict (floats and a bool: ready for ``json.dumps``)."""
        return {f.name: getattr(self, f.name) for f in fields(self)}

    @property
    def small_angle(self) -> bool:
        """True when the amplitude is within :data:`~shimmy_sym.nonlinear.parameters.SMALL_ANGLE_LIMIT` (the
        small-angle kinematics of (6.11), (6.35) hold to about 1 %)."""
        return self.psi_amplitude <= SMALL_ANGLE_LIMIT

    def __getitem__(self, key):
        if key not in _LIMIT_CYCLE_KEYS:
            raise KeyError(key)
        return getattr(self, key)

    def __iter__(self):
        return iter(_LIMIT_CYCLE_KEYS)

    def __len__(self):
        return len(_LIMIT_CYCLE_KEYS)

    def __repr__(self):
        return (f"LimitCycle(psi_amplitude={self.psi_amplitude:.4g}, alpha_amplitude={self.alpha_amplitude:.4g}, "
                f"omega={self.omega:.4g}, {'stable' if self.stable else 'unstable'}, dH2={self.dH2:.4g})")


_LIMIT_CYCLE_KEYS = tuple(f.name for f in fields(LimitCycle))


def _search_range(model, psi_range, n_grid, fifth):
    """The checked amplitude grid of :func:`limit_cycles`."""
    if isinstance(psi_range, (str, bytes)) or not hasattr(psi_range, "__len__") or len(psi_range) != 2:
        raise TypeError(f"psi_range must be a pair (lo, hi) of amplitudes [rad], got {psi_range!r}")
    lo = real("psi_range[0]", psi_range[0], what="smallest amplitude [rad]")
    hi = real("psi_range[1]", psi_range[1], what="largest amplitude [rad]")
    if not (0 < lo < hi):
        raise ValueError(f"psi_range must satisfy 0 < lo < hi, got {psi_range!r}")
    if lo < PSI_RANGE_LIMITS[0] or hi > PSI_RANGE_LIMITS[1]:
        raise ValueError(f"psi_range must lie within PSI_RANGE_LIMITS = [{PSI_RANGE_LIMITS[0]:g}, "
                         f"{PSI_RANGE_LIMITS[1]:.6g}] rad, got {psi_range!r}")
    cap = MAX_GRID_FIFTH if fifth else MAX_GRID
    n = count("n_grid", n_grid, lo=2, hi=cap, what=f"grid points; at most {'MAX_GRID_FIFTH' if fifth else 'MAX_GRID'}"
              f" for {model.name}")
    return np.geomspace(lo, hi, n)


def equivalent_system(model, p, alpha_sl, K, delta, characteristic, psi0, omega):
    """Coefficients and Hurwitz minors of the equivalent linear system (6.88), and alpha'_o, at (psi_o, omega_s).

    The amplitude ratio alpha'_o/psi_o of the lag is (6.91); the tyre enters as ``t -> C*(alpha'_o) - e``
    (6.84), the dry friction with play as ``k -> k + k*``, ``c_psi -> c_psi + c*`` (6.85)-(6.87).

    Parameters
    ----------
    model : Model
        The third-order ``trailing_wheel``.
    p : dict
        Its linear parameters (``split_parameters(...).linear``).
    alpha_sl : float or None
        Sliding slip angle [rad]; None: linear tyre.
    K, delta : float
        Dry-friction moment and half the play [rad].
    characteristic : {"brush", "smooth"}
    psi0 : ndarray
        Yaw amplitudes psi_o [rad].
    omega : ndarray
        Path frequencies omega_s [1/a_o] (broadcast with psi0).

    Returns
    -------
    coefficients : ndarray
        ``a_0..a_3`` [..., 4] of the equivalent system.
    minors : ndarray
        ``H_1..H_3`` [..., 3].
    alpha0 : ndarray
        alpha'_o [rad].
    """
    a, sigma = lag(model, p)
    ratio = np.sqrt((1 + (a - p["e"]) ** 2 * omega ** 2) / (1 + sigma ** 2 * omega ** 2))   # (6.91)
    alpha0 = ratio * psi0
    C = describing_tyre(alpha0, alpha_sl, p["e"], p["t"], characteristic) if alpha_sl else p["e"] + p["t"] + 0 * psi0
    k_star, c_star = describing_friction(psi0, omega, p["V"], K, delta) if K > 0 else (0.0, 0.0)
    q = dict(p)
    q.update(t=C - p["e"], c_psi=p["c_psi"] + c_star, k=p["k"] + k_star)
    return model.coefficients(**q), model.hurwitz(**q), alpha0




def _frequency(model, p, alpha_sl, K, delta, characteristic, psi0):
    """omega_s with omega^2 a_1 = a_3 ((6.90): p = i omega_s in the equivalent (6.88)), vectorised."""
    psi0 = np.asarray(psi0, dtype=float)

    def g(w):
        c, _, _ = equivalent_system(model, p, alpha_sl, K, delta, characteristic, psi0, w)
        return w * w * c[..., 1] - c[..., 3]

    lo = np.full(psi0.shape, 1e-8)
    hi = np.full(psi0.shape, 1.0)
    glo, ghi = g(lo), g(hi)
    for _ in range(40):                      # bracket
        need = np.sign(ghi) == np.sign(glo)
        if not np.any(need):
            break
        hi = np.where(need, 2 * hi, hi)
        ghi = np.where(need, g(hi), ghi)
    ok = np.sign(ghi) != np.sign(glo)
    w = illinois(g, lo, hi, glo, np.where(ok, ghi, -glo))
    return np.where(ok, w, np.nan)


def harmonic_balance_H2(model, p, alpha_sl, K, delta, ch, psi0):
    """``H_2`` (sign-normalised by ``a_0``), omega_s and alpha'_o of the equivalent system at amplitudes psi_o.

    The frequency solves (6.90) (``omega^2 a_1 = a_3``) per amplitude; ``H_2 = 0`` is a limit cycle.

    Parameters
    ----------
    model : Model
        The third-order ``trailing_wheel``.
    p : dict
        Its linear parameters (``split_parameters(...).linear``).
    alpha_sl : float or None
        Sliding slip angle [rad]; None: linear tyre.
    K, delta : float
        Dry-friction moment and half the play [rad].
    ch : {"brush", "smooth"}
        Tyre characteristic.
    psi0 : ndarray
        Yaw amplitudes psi_o [rad].

    Returns
    -------
    H2, omega, alpha0 : ndarray
        NaN where (6.90) has no positive root.
    """
    w = _frequency(model, p, alpha_sl, K, delta, ch, psi0)
    good = np.isfinite(w)
    wf = np.where(good, w, 1.0)
    c, H, alpha0 = equivalent_system(model, p, alpha_sl, K, delta, ch, psi0, wf)
    return np.where(good, H[..., 1] * np.sign(c[..., 0]), np.nan), w, alpha0


def limit_cycles(model, psi_range=(1e-4, 1.0), n_grid=200, **params) -> list:
    """Every limit cycle of the non-linear trailing wheel by harmonic balance, (6.84)-(6.91).

    For each amplitude psi_o on a logarithmic grid the frequency follows from (6.90) and the amplitude ratio
    from (6.91); the limit cycles are the sign changes of the last Hurwitz determinant ``H_2`` of the
    equivalent linear system (the model's generated evaluator with ``t -> C* - e``, ``c_psi -> c_psi + c*``,
    ``k -> k + k*``), refined by the Illinois method (:func:`shimmy_sym.numeric.roots.illinois`).  A cycle is
    stable where ``dH_2/dpsi_o > 0`` (text under (6.91)).

    The fifth-order ``yaw_lateral`` model (6.35)-(6.40) works the same way with ``H_4``: its tyre force and
    moment get separate describing functions ``N_F``, ``N_M`` (equivalent ``C_Falpha N_F``, ``C_Malpha N_M``,
    so the groups of (6.40) are rescaled: ``V/sqrt(N_F)``, ``t N_M/N_F``, ``c/N_F``, ``k/sqrt(N_F)``), and
    alpha'_o/psi_o comes from the eigenvector of the equivalent system at the crossing pair (fixed-point
    iteration); ``omega`` is then the path frequency ``omega_ / V``.  Dry friction ``K`` acts on the yaw rate;
    play is not available there.

    Parameters
    ----------
    model : Model
        ``ss.model("trailing_wheel")`` (or ``tyre="single_point"``), or ``ss.model("yaw_lateral")``; or the
        Von Schlippe trailing wheel ``ss.model("trailing_wheel", tyre="von_schlippe")``: harmonic balance
        with the delay in the frequency response
        (:func:`shimmy_sym.nonlinear.delayed.limit_cycles_delayed`; no dry friction there).
    psi_range : (float, float)
        Amplitudes searched [rad], ``0 < lo < hi`` within :data:`PSI_RANGE_LIMITS`.
    n_grid : int
        Grid points over psi_range, 2 ... :data:`MAX_GRID` (yaw_lateral: :data:`MAX_GRID_FIFTH`).
    **params
        Linear parameters (``V`` required) and the non-linear ones: ``alpha_sl`` (sliding slip angle [rad];
        omitted: linear tyre), ``K`` (dry friction, like c_psi), ``delta`` (half the play [rad]),
        ``characteristic`` ("brush" or "smooth").

    Returns
    -------
    list of LimitCycle
        Sorted by amplitude: ``psi_amplitude`` [rad], ``alpha_amplitude`` [rad], ``omega`` (path frequency
        omega_s, 1/a_o), ``stable`` (bool), ``dH2`` (slope); item access ``c["psi_amplitude"]`` still works.
        ``ss.limit_cycles`` warns (``UserWarning``) of a cycle above
        :data:`~shimmy_sym.nonlinear.parameters.SMALL_ANGLE_LIMIT` (:attr:`LimitCycle.small_angle` False):
        outside the small-angle kinematics the equations are written in.

    Raises
    ------
    TypeError
        ``model`` not a model object; an argument or parameter of the wrong type.
    ValueError
        A value NaN, infinite or outside its documented range (``n_grid`` above the cap, ``psi_range``
        outside :data:`PSI_RANGE_LIMITS`), a model without a non-linear counterpart.
    """
    require_model(model)
    if has_memory_counterpart(model):
        return [LimitCycle(psi_amplitude=c.psi_amplitude, alpha_amplitude=c.alpha_amplitude, omega=c.omega,
                           stable=c.stable, dH2=c.slope)
                for c in limit_cycles_delayed(model, psi_range, n_grid, **params)]
    if model.name == "yaw_lateral":
        return _limit_cycles_fifth(model, psi_range, n_grid, params)
    p, alpha_sl, K, delta, ch = split_parameters(model, params)
    psis = _search_range(model, psi_range, n_grid, False)
    vals, _, _ = harmonic_balance_H2(model, p, alpha_sl, K, delta, ch, psis)
    idx = np.nonzero(np.isfinite(vals[:-1]) & np.isfinite(vals[1:]) & (np.sign(vals[:-1]) != np.sign(vals[1:])))[0]
    out = []
    if not len(idx):
        return out
    def f(logpsi):
        return harmonic_balance_H2(model, p, alpha_sl, K, delta, ch, np.exp(logpsi))[0]
    psi0 = np.exp(illinois(f, np.log(psis[idx]), np.log(psis[idx + 1]), vals[idx], vals[idx + 1]))
    _, w, alpha0 = harmonic_balance_H2(model, p, alpha_sl, K, delta, ch, psi0)
    h = 1e-4 * psi0
    slope = (harmonic_balance_H2(model, p, alpha_sl, K, delta, ch, psi0 + h)[0] - harmonic_balance_H2(model, p, alpha_sl, K, delta, ch, psi0 - h)[0]) / (2 * h)
    for i in range(len(psi0)):
        out.append(LimitCycle(psi_amplitude=float(psi0[i]), alpha_amplitude=float(alpha0[i]), omega=float(w[i]),
                              stable=bool(slope[i] > 0), dH2=float(slope[i])))
    return out


def _fifth_equivalent(model, p, alpha_sl, K, ch, psi0, alpha0, omega):
    """Equivalent linear yaw_lateral parameters at amplitudes (psi0, alpha0) and time frequency omega_."""
    NF = describing_tyre(alpha0, alpha_sl, e=1.0, t=0.0, characteristic=ch) if alpha_sl else 1.0
    NM = describing_tyre(alpha0, alpha_sl, e=0.0, t=1.0, characteristic=ch) if alpha_sl else 1.0
    k_star = 4 * K / (math.pi * omega * psi0) if K > 0 else 0.0      # (6.85), non-dimensional time (6.40)
    r = math.sqrt(NF)
    q = dict(p)
    q.update(V=p["V"] / r, t=p["t"] * NM / NF, c_psi=p["c_psi"] / NF, c_y=p["c_y"] / NF, kappa=p["kappa"] / NF,
             k=(p["k"] + k_star) / r, k_y=p["k_y"] / r)
    return q, r


def equivalent_parameters_fifth(model, p, alpha_sl, K, ch, psi0, alpha0, omega):
    """Equivalent linear yaw_lateral parameters and the time scale ``r = sqrt(N_F)`` (see :func:`limit_cycles`).

    Parameters
    ----------
    model : Model
        ``ss.model("yaw_lateral")``.
    p : dict
        Its linear parameters (``split_parameters(..., fifth_order=True).linear``).
    alpha_sl : float or None
        Sliding slip angle [rad]; None: linear tyre.
    K : float
        Dry-friction moment.
    ch : {"brush", "smooth"}
    psi0, alpha0 : float
        Yaw and slip-angle amplitudes [rad].
    omega : float
        Time frequency omega_ of (6.40) (for the friction's k*).

    Returns
    -------
    q : dict
        Parameters of the equivalent system (its time is the original one divided by r).
    r : float
    """
    return _fifth_equivalent(model, p, alpha_sl, K, ch, psi0, alpha0, omega)


def _fifth_H4(model, p, alpha_sl, K, ch, psi0):
    """H_4 (sign-normalised) of the equivalent system, path frequency and alpha'_o at amplitude psi0."""
    from shimmy_sym.numeric.hurwitz_plane import crossing_frequency
    alpha0, omega = psi0, None
    n = model.order
    for _ in range(30):          # fixed point: alpha'_o from the mode shape of the equivalent system
        w_guess = omega if omega else 0.5
        q, r = _fifth_equivalent(model, p, alpha_sl, K, ch, psi0, alpha0, w_guess)
        a, H = model.coefficients(**q), model.hurwitz(**q)
        w2 = float(crossing_frequency(a, H))
        if not w2 > 0:
            return math.nan, math.nan, alpha0
        omega_eq = math.sqrt(w2)
        omega_new = omega_eq * r                        # back to the original time unit of (6.40)
        modes = model.mode_shapes(**q)
        best = min(modes, key=lambda md: abs(md["root"] - 1j * omega_eq))
        sh = best["shape"]
        ratio = abs(sh["alpha_t"] / sh["psi"]) if abs(sh["psi"]) > 0 else math.nan
        new = ratio * psi0
        done = omega is not None and abs(new - alpha0) <= 1e-12 * max(alpha0, 1e-300) and \
            abs(omega_new - omega) <= 1e-12 * omega_new
        alpha0, omega = new, omega_new
        if done or not math.isfinite(alpha0):
            break
    q, r = _fifth_equivalent(model, p, alpha_sl, K, ch, psi0, alpha0, omega)
    a, H = model.coefficients(**q), model.hurwitz(**q)
    return float(H[n - 2] * np.sign(a[0]) ** (n - 1)), omega / p["V"], alpha0


def _limit_cycles_fifth(model, psi_range, n_grid, params):
    p, alpha_sl, K, delta, ch = split_parameters(model, params, fifth_order=True)
    psis = _search_range(model, psi_range, n_grid, True)
    vals = np.array([_fifth_H4(model, p, alpha_sl, K, ch, x)[0] for x in psis])
    out = []
    for i in np.nonzero(np.isfinite(vals[:-1]) & np.isfinite(vals[1:]) & (np.sign(vals[:-1]) != np.sign(vals[1:])))[0]:
        def f(logpsi):
            return np.array([_fifth_H4(model, p, alpha_sl, K, ch, math.exp(x))[0] for x in np.atleast_1d(logpsi)])
        x = float(np.exp(illinois(f, np.log(psis[i:i + 1]), np.log(psis[i + 1:i + 2]), vals[i:i + 1],
                                   vals[i + 1:i + 2], iters=30, rtol=1e-10))[0])
        _, w, alpha0 = _fifth_H4(model, p, alpha_sl, K, ch, x)
        h = 1e-4 * x
        slope = (_fifth_H4(model, p, alpha_sl, K, ch, x + h)[0] - _fifth_H4(model, p, alpha_sl, K, ch, x - h)[0]) / (2 * h)
        out.append(LimitCycle(psi_amplitude=x, alpha_amplitude=float(alpha0), omega=float(w), stable=bool(slope > 0),
                              dH2=float(slope)))
    return out


