"""Non-linear trailing wheel with the Von Schlippe contact line: a delayed non-linear system (Sec. 6.5 with
the tyre memory of Sec. 6.2).

The linear model is :func:`shimmy_sym.symbolic.delay.trailing_wheel_delay` (``ss.model("trailing_wheel",
tyre="von_schlippe")``); written here in the path domain (``' = d/ds``, s in a_o, the groups of (6.10)):

* the lag of the leading contact point (6.7) with ``ybar = -e psi`` (6.9): ``v1' = psi + (e - a) psi' - v1/sigma``;
* the leading point's road position ``y1 = (a - e) psi + v1``; the contact points stick to the road, so the
  trailing point is where the leading point was one contact length earlier:
  ``v2(s) = y1(s - 2a) + (e + a) psi(s)`` (the delay 2a in path);
* the straight contact line between them has two angles: its mean deflection angle
  ``alpha_F = (v1 + v2) / (2 (sigma + a))`` (side force) and its slope against the wheel plane
  ``alpha_M = (v2 - v1) / (2a)`` (aligning torque); both equal the slip angle in steady state and the
  transient slip angle ``alpha' = v1/sigma`` in the straight-tangent limit ``v2 = v1 (1 + 2a/sigma)``;
* the non-linear tyre acts on these angles: ``F/C_Falpha = F(alpha_F)``, ``M/(C_Falpha a_o) = M(alpha_M)``
  (:func:`~shimmy_sym.nonlinear.elements.side_force`, :func:`~shimmy_sym.nonlinear.elements.self_aligning_torque`;
  linear: ``alpha_F`` and ``-t alpha_M``, the normalised Von Schlippe forces);
* (6.11)'s moment equation: ``V^2 psi'' = -(k V + kappa*) psi' - c_psi psi - e F + M + forcing``.

With ``tyre_forces="string"`` the trail is the string's own, :func:`string_trail` (the same force law).

:func:`simulate_delayed` integrates this by classical Runge-Kutta on a fixed path step that divides the
delay ``2a`` (so the delayed argument falls on stored steps; the midpoint stages take cubic Hermite
interpolation of the stored ``y1`` and ``y1'``); :func:`limit_cycles_delayed` is harmonic balance with the
delay kept in the frequency response: the describing functions of ``F`` and ``M``
(:func:`~shimmy_sym.nonlinear.describing.describing_tyre`) as gains on the exact Von Schlippe transfer,
and the limit cycles where the critical root of that equivalent quasi-polynomial crosses the imaginary axis.
``ss.simulate`` and ``ss.limit_cycles`` call these for the Von Schlippe trailing wheel.
"""
from __future__ import annotations

import cmath
import math
from typing import NamedTuple

import numpy as np

from shimmy_sym.nonlinear._checks import count, real
from shimmy_sym.nonlinear.describing import describing_tyre
from shimmy_sym.nonlinear.elements import MATH, self_aligning_torque, side_force
from shimmy_sym.nonlinear.parameters import split_parameters

__all__ = ["VonSchlippeWheel", "DelayedRun", "DelayedCycle", "string_trail", "simulate_delayed",
           "limit_cycles_delayed", "DELAY_STEP", "MAX_DELAY_STEPS", "MAX_HB_ITERATIONS", "MAX_GRID_DELAYED"]

#: largest path step of the delayed simulation [a_o] (smaller where the wheel's own scales are shorter)
DELAY_STEP = 0.05
#: most Runge-Kutta steps of one delayed simulation (~30 us each on one core: 2e6 steps ~ 1 min)
MAX_DELAY_STEPS = 2_000_000
#: most fixed-point/Newton iterations per amplitude of the delayed harmonic balance
MAX_HB_ITERATIONS = 60
#: most amplitudes of the delayed harmonic balance (each a bounded Newton fixed point, ~2 ms)
MAX_GRID_DELAYED = 2000


class DelayedRun(NamedTuple):
    """What :func:`simulate_delayed` returns (``ss.simulate`` wraps it in a Trajectory).

    Attributes
    ----------
    s, psi, dpsi, alpha : ndarray
        Distance, yaw angle, dpsi/ds and the leading point's angle ``v1/sigma`` at the output samples.
    final_state : ndarray
        ``(psi, psi', v1)`` at the last step.
    step : float
        The Runge-Kutta path step [a_o].
    """

    s: np.ndarray
    psi: np.ndarray
    dpsi: np.ndarray
    alpha: np.ndarray
    final_state: np.ndarray
    step: float


class DelayedCycle(NamedTuple):
    """A limit cycle of :func:`limit_cycles_delayed` (``ss.limit_cycles`` wraps it in a LimitCycle).

    Attributes
    ----------
    psi_amplitude, alpha_amplitude, omega : float
        Yaw amplitude [rad], amplitude of the contact line's slope alpha_M [rad], path frequency [1/a_o].
    stable : bool
        The critical root's real part decreases with the amplitude.
    slope : float
        ``-d(Re p)/d psi_o`` (> 0: stable).
    """

    psi_amplitude: float
    alpha_amplitude: float
    omega: float
    stable: bool
    slope: float


def string_trail(a, sigma):
    """Pneumatic trail of the stretched string with a straight contact line, ``a (sigma^2 + a sigma + a^2/3)/(sigma + a)^2``.

    (The numeric twin of :func:`shimmy_sym.symbolic.delay.string_trail`, for ``tyre_forces="string"``.)

    Parameters
    ----------
    a, sigma : float
        Half contact length and relaxation length [a_o].
    """
    return a * (sigma ** 2 + a * sigma + a ** 2 / 3) / (sigma + a) ** 2


class VonSchlippeWheel(NamedTuple):
    """The linear part of the trailing wheel with the Von Schlippe contact line (module docstring), path domain.

    Attributes
    ----------
    V, k, kappa, c_psi, e, t, a, sigma : float
        The groups of (6.10); ``t`` the small-slip trail (the string's own with ``tyre_forces="string"``).
    """

    V: float
    k: float
    kappa: float
    c_psi: float
    e: float
    t: float
    a: float
    sigma: float

    @classmethod
    def of(cls, model, p):
        """The wheel of ``ss.model("trailing_wheel", tyre="von_schlippe", ...)`` with parameters ``p``.

        Parameters
        ----------
        model : DelayModel
        p : dict
            Its parameters (``split_parameters(..., memory=True).linear``).
        """
        t = p["t"] if "t" in p else string_trail(p["a"], p["sigma"])
        return cls(p["V"], p["k"], p["kappa"], p["c_psi"], p["e"], t, p["a"], p["sigma"])

    @property
    def delay(self) -> float:
        """The contact length 2a [a_o]: the path delay of the trailing point."""
        return 2.0 * self.a

    def ratios(self, p):
        """``(alpha_F/psi, alpha_M/psi)`` of a motion ``e^{p s}`` (complex p, scalar or array).

        Parameters
        ----------
        p : complex or ndarray
            Path-Laplace variable (6.12).
        """
        p = np.asarray(p, dtype=complex)
        h1 = (1 + (self.e - self.a) * p) / (p + 1 / self.sigma)              # v1 / psi (lag (6.7))
        v2 = np.exp(-self.delay * p) * (self.a - self.e + h1) + self.e + self.a  # v2 / psi (delay 2a)
        return (h1 + v2) / (2 * (self.sigma + self.a)), (v2 - h1) / (2 * self.a)

    def characteristic(self, p, gain_F=1.0, gain_M=1.0):
        """Entire characteristic function of the (equivalent) linear system at complex ``p``.

        ``(sigma p + 1) [V^2 p^2 + (k V + kappa*) p + c_psi + e g_F r_F(p) + t g_M r_M(p)]`` with the ratios of
        :meth:`ratios`; ``g_F = g_M = 1`` is the linear Von Schlippe wheel (the same zeros as
        :meth:`shimmy_sym.numeric.delay.DelayModel.characteristic_function`), other gains the describing
        functions of the harmonic balance.

        Parameters
        ----------
        p : complex or ndarray
        gain_F, gain_M : float
            Describing functions of the side force and the aligning torque (1: linear tyre).
        """
        p = np.asarray(p, dtype=complex)
        rF, rM = self.ratios(p)
        body = self.V ** 2 * p ** 2 + (self.k * self.V + self.kappa) * p + self.c_psi
        return (self.sigma * p + 1) * (body + self.e * gain_F * rF + self.t * gain_M * rM)

    def scale(self) -> float:
        """Fastest rate of the motion [1/a_o]: lag, yaw stiffness over V and damping over V^2 (sets the step)."""
        stiff = abs(self.c_psi) + abs(self.e) + abs(self.t) + abs(self.e) * abs(self.t) / max(self.a, 1e-12)
        return max(1.0 / self.sigma, math.sqrt(stiff) / self.V, abs(self.k * self.V + self.kappa) / self.V ** 2,
                   abs(self.e + self.a) / (2 * self.a * self.V))


def _tyre_laws(wheel, alpha_sl, characteristic):
    """``(F(alpha_F), M(alpha_M))`` in plain floats (linear without alpha_sl)."""
    t = wheel.t
    if alpha_sl is None:
        return (lambda x: x), (lambda x: -t * x)
    return (lambda x: side_force(x, alpha_sl, characteristic, MATH),
            lambda x: self_aligning_torque(x, alpha_sl, t, characteristic, MATH))


def _check_no_friction(K, delta):
    if K or delta:
        raise ValueError("dry friction (K) and play (delta) are not implemented for the Von Schlippe tyre: "
                         "give K = 0 and delta = 0 (or use the straight_tangent trailing wheel)")


def simulate_delayed(model, psi0, distance, dpsi0=0.0, alpha0=0.0, n_out=20001, unbalance=0.0, inv_r=0.0,
                     **params):
    """Path-domain simulation of the non-linear Von Schlippe trailing wheel (module docstring).

    The contact line starts straight, tangent to the free string at the leading point
    (``v2 = v1 (1 + 2a/sigma)``, ``v1 = sigma alpha0``: the shape of steady slip), so the road trace of the
    leading point before ``s = 0`` is the straight line through ``y1(-2a)`` and ``y1(0)``.  Classical
    Runge-Kutta on the fixed step ``h = 2a / M`` (``M`` the smallest integer with ``h <=`` :data:`DELAY_STEP`
    and ``h <= 0.05 /`` :meth:`VonSchlippeWheel.scale`); the delayed ``y1`` at the midpoint stages by cubic
    Hermite interpolation (fourth order, like the steps).  The output is the cubic Hermite interpolant of the
    steps at ``n_out`` equally spaced distances.  ``ss.simulate`` is the checked front end (arguments as there).

    Parameters
    ----------
    model : DelayModel
        ``ss.model("trailing_wheel", tyre="von_schlippe")`` (either ``tyre_forces``).
    psi0, distance, dpsi0, alpha0, n_out : float, float, float, float, int
        As for :func:`shimmy_sym.nonlinear.simulate` (``alpha0``: the angle ``v1/sigma`` of the leading point).
    unbalance : float
        Unbalance moment per V^2 (``unbalance V^2 sin(s inv_r)``).
    inv_r : float
        1 / wheel radius (0: no forcing).
    **params
        Linear parameters (``V`` required), ``alpha_sl``, ``characteristic``; ``K`` and ``delta`` must be 0.

    Returns
    -------
    DelayedRun

    Raises
    ------
    ValueError
        More than :data:`MAX_DELAY_STEPS` steps; ``OverflowError`` when the motion leaves ``|psi| <= 1e6``.
    """
    p, alpha_sl, K, delta, ch = split_parameters(model, params, memory=True)
    _check_no_friction(K, delta)
    psi0 = real("psi0", psi0, lo=-math.pi / 2, hi=math.pi / 2, lo_open=True, hi_open=True, what="initial yaw angle [rad]")
    distance = real("distance", distance, lo=0.0, lo_open=True, unit="[a_o]")
    dpsi0 = real("dpsi0", dpsi0, what="initial dpsi/ds [rad per a_o]")
    alpha0 = real("alpha0", alpha0, lo=-math.pi / 2, hi=math.pi / 2, lo_open=True, hi_open=True,
                  what="initial angle v1/sigma of the leading point [rad]")
    n_out = count("n_out", n_out, lo=2, hi=10 ** 6, what="output samples")
    unbalance, inv_r = real("unbalance", unbalance), real("inv_r", inv_r, lo=0.0, what="1 / wheel radius")
    w = VonSchlippeWheel.of(model, p)
    L = w.delay
    h_max = min(DELAY_STEP, 0.05 / w.scale())
    M = max(1, math.ceil(L / h_max - 1e-12))
    h = L / M
    n_steps = math.ceil(distance / h - 1e-9)
    if n_steps > MAX_DELAY_STEPS:
        raise ValueError(f"distance = {distance:g} a_o needs {n_steps} Runge-Kutta steps of {h:.3g} a_o (more than "
                         f"MAX_DELAY_STEPS = {MAX_DELAY_STEPS}): shorten the distance (at most "
                         f"{MAX_DELAY_STEPS * h:.4g} a_o here)")
    F, Mz = _tyre_laws(w, alpha_sl, ch)
    V2, damp, cpsi, e, a, sigma = w.V ** 2, w.k * w.V + w.kappa, w.c_psi, w.e, w.a, w.sigma
    U = unbalance * w.V ** 2
    two_sa, two_a = 2 * (sigma + a), 2 * a

    def rhs(s, psi, dpsi, v1, y1d):
        """(psi', psi'', v1') with the delayed leading-point position y1d = y1(s - 2a)."""
        dv1 = psi + (e - a) * dpsi - v1 / sigma
        v2 = y1d + (e + a) * psi
        moment = -damp * dpsi - cpsi * psi - e * F((v1 + v2) / two_sa) + Mz((v2 - v1) / two_a)
        if U:
            moment += U * math.sin(s * inv_r)
        return dpsi, moment / V2, dv1

    v10 = sigma * alpha0
    y1_0 = (a - e) * psi0 + v10
    y1_hist0 = v10 * (1 + 2 * a / sigma) - (e + a) * psi0            # y1(-2a) of the straight initial line
    slope = (y1_0 - y1_hist0) / L
    n = n_steps + 1
    X = np.empty((n, 3))
    D = np.empty((n, 3))
    Y = np.empty(n)          # y1 at the steps
    DY = np.empty(n)         # y1' at the steps

    def cell(j):
        """y1 and y1' at both ends of the cell (node j, node j + 1); before s = 0 the straight history line."""
        if j + 1 <= 0:
            return y1_0 + j * h * slope, slope, y1_0 + (j + 1) * h * slope, slope
        return Y[j], DY[j], Y[j + 1], DY[j + 1]

    x = (float(psi0), float(dpsi0), float(v10))
    for i in range(n):
        s = i * h
        j = i - M                                # the delayed argument s - 2a is node j
        y_a = y1_0 + j * h * slope if j < 0 else Y[j]
        k1 = rhs(s, *x, y_a)
        X[i] = x
        D[i] = k1
        Y[i] = (a - e) * x[0] + x[2]
        DY[i] = (a - e) * k1[0] + k1[2]
        if i == n - 1:
            break
        y_a, d_a, y_b, d_b = cell(j)             # node j + 1 <= i is known (M >= 1)
        y_mid = 0.5 * (y_a + y_b) + h * (d_a - d_b) / 8.0
        x2 = tuple(xi + 0.5 * h * ki for xi, ki in zip(x, k1))
        k2 = rhs(s + 0.5 * h, *x2, y_mid)
        x3 = tuple(xi + 0.5 * h * ki for xi, ki in zip(x, k2))
        k3 = rhs(s + 0.5 * h, *x3, y_mid)
        x4 = tuple(xi + h * ki for xi, ki in zip(x, k3))
        k4 = rhs(s + h, *x4, y_b)
        x = tuple(xi + h / 6.0 * (q1 + 2 * q2 + 2 * q3 + q4) for xi, q1, q2, q3, q4 in zip(x, k1, k2, k3, k4))
        if not all(math.isfinite(v) for v in x) or abs(x[0]) > 1e6:
            raise OverflowError(f"the delayed simulation overflows near s = {s:.6g} (|psi| > 1e6 or not finite): "
                                   "an unstable linear motion grew beyond the small-angle kinematics")
    s_grid = np.arange(n) * h
    s_out = np.linspace(0.0, distance, n_out)
    out = _hermite(s_grid, X, D, s_out)
    return DelayedRun(s_out, out[:, 0], out[:, 1], out[:, 2] / sigma, np.array(X[-1]), h)


def _hermite(s, X, D, q):
    """Cubic Hermite interpolation of states X (n, m) with derivatives D at nodes s, at points q."""
    h = s[1] - s[0] if len(s) > 1 else 1.0
    i = np.clip(np.searchsorted(s, q, side="right") - 1, 0, max(len(s) - 2, 0))
    u = ((q - s[i]) / h)[:, None]
    if len(s) == 1:
        return np.repeat(X[:1], len(q), axis=0)
    h00, h10, h01, h11 = 2 * u ** 3 - 3 * u ** 2 + 1, u ** 3 - 2 * u ** 2 + u, -2 * u ** 3 + 3 * u ** 2, u ** 3 - u ** 2
    return h00 * X[i] + h10 * h * D[i] + h01 * X[i + 1] + h11 * h * D[i + 1]


# ----------------------------------------------------------------------------- harmonic balance with the delay
def _gains(w, alpha_sl, ch, amp_F, amp_M):
    """Describing functions ``(N_F, N_M)`` of the side force and the aligning torque at angle amplitudes."""
    if alpha_sl is None:
        return 1.0, 1.0
    nF = describing_tyre(max(amp_F, 1e-300), alpha_sl, e=1.0, t=0.0, characteristic=ch)
    nM = describing_tyre(max(amp_M, 1e-300), alpha_sl, e=0.0, t=w.t, characteristic=ch) / w.t if w.t else 1.0
    return nF, nM


def _newton(w, p, gF, gM, steps=40):
    """Root of the equivalent characteristic function near p (Newton, central-difference derivative)."""
    for _ in range(steps):
        f = complex(w.characteristic(p, gF, gM))
        hstep = 1e-6 * max(1.0, abs(p))
        df = complex(w.characteristic(p + hstep, gF, gM) - w.characteristic(p - hstep, gF, gM)) / (2 * hstep)
        if df == 0 or not cmath.isfinite(df):
            return None
        dp = f / df
        p = p - dp
        if abs(dp) < 1e-13 * max(1.0, abs(p)):
            return p
    return p if abs(complex(w.characteristic(p, gF, gM))) < 1e-8 * max(1.0, abs(p)) ** 4 else None


def _equivalent_root(w, alpha_sl, ch, psi_amp, p_start):
    """The critical root at yaw amplitude psi_amp: fixed point of (gains from the amplitudes at i Im p) and
    (root of the equivalent system with these gains); ``(p, alpha_F amplitude, alpha_M amplitude)``."""
    p = p_start
    for _ in range(MAX_HB_ITERATIONS):
        rF, rM = w.ratios(1j * abs(p.imag))
        aF, aM = abs(complex(rF)) * psi_amp, abs(complex(rM)) * psi_amp
        gF, gM = _gains(w, alpha_sl, ch, aF, aM)
        q = _newton(w, p, gF, gM)
        if q is None:
            return None
        if abs(q - p) < 1e-11 * max(1.0, abs(q)):
            return q, aF, aM
        p = q
    return None


def limit_cycles_delayed(model, psi_range=(1e-4, 1.0), n_grid=100, **params) -> list:
    """Limit cycles of the non-linear Von Schlippe trailing wheel by harmonic balance with the delay.

    On a logarithmic grid of yaw amplitudes psi_o the equivalent linear system is the Von Schlippe wheel with
    the describing functions ``N_F(alpha_F,o)`` and ``N_M(alpha_M,o)`` as gains on the side force and the
    aligning torque (the ``C*`` of (6.84) split into its two parts, each at the amplitude of its own angle of
    the contact line, from the exact delayed transfer at ``p = i omega``); its critical root - continued from
    the rightmost oscillatory root of the linear model at the smallest amplitude - is found by Newton in a
    bounded fixed-point iteration (:data:`MAX_HB_ITERATIONS`).  A limit cycle is where that root's real part
    changes sign (refined by bisection); stable where it decreases with psi_o.  ``ss.limit_cycles`` is the
    front end.

    Parameters
    ----------
    model : DelayModel
        ``ss.model("trailing_wheel", tyre="von_schlippe")``.
    psi_range : (float, float)
        Amplitudes searched [rad].
    n_grid : int
        Grid points (2 ... 2000).
    **params
        Linear parameters (``V`` required), ``alpha_sl`` (required: a linear tyre has no limit cycle),
        ``characteristic``; ``K`` and ``delta`` must be 0.

    Returns
    -------
    list of DelayedCycle
        Sorted by amplitude.
    """
    p, alpha_sl, K, delta, ch = split_parameters(model, params, memory=True)
    _check_no_friction(K, delta)
    psis = _amplitude_grid(psi_range, n_grid)
    if alpha_sl is None:
        return []
    w = VonSchlippeWheel.of(model, p)
    linear = {k: v for k, v in p.items()}
    roots = [r for r in model.rightmost_roots(**linear) if r.imag > 1e-9]
    if not roots:
        return []
    start = complex(max(roots, key=lambda r: r.real))
    branch = []
    prev = start
    for psi in psis:
        got = _equivalent_root(w, alpha_sl, ch, float(psi), prev)
        if got is None:
            branch.append(None)
            continue
        prev = got[0]
        branch.append(got)
    out = []
    for i in range(len(psis) - 1):
        lo, hi = branch[i], branch[i + 1]
        if lo is None or hi is None or (lo[0].real > 0) == (hi[0].real > 0):
            continue
        x0, x1, r0 = math.log(psis[i]), math.log(psis[i + 1]), lo[0].real
        guess = lo[0]
        for _ in range(60):                      # bisection in log amplitude (bounded)
            xm = 0.5 * (x0 + x1)
            got = _equivalent_root(w, alpha_sl, ch, math.exp(xm), guess)
            if got is None:
                break
            if (got[0].real > 0) == (r0 > 0):
                x0, guess = xm, got[0]
            else:
                x1 = xm
            if x1 - x0 < 1e-12:
                break
        psi_c = math.exp(0.5 * (x0 + x1))
        got = _equivalent_root(w, alpha_sl, ch, psi_c, guess)
        if got is None:
            continue
        slope = (hi[0].real - lo[0].real) / (psis[i + 1] - psis[i])
        out.append(DelayedCycle(float(psi_c), float(got[2]), float(got[0].imag), bool(slope < 0), float(-slope)))
    return out


def _amplitude_grid(psi_range, n_grid):
    """The checked logarithmic amplitude grid (limits as for :func:`shimmy_sym.nonlinear.limit_cycles`)."""
    if isinstance(psi_range, (str, bytes)) or not hasattr(psi_range, "__len__") or len(psi_range) != 2:
        raise TypeError(f"psi_range must be a pair (lo, hi) of amplitudes [rad], got {psi_range!r}")
    lo = real("psi_range[0]", psi_range[0], lo=1e-12, what="smallest amplitude [rad]")
    hi = real("psi_range[1]", psi_range[1], hi=math.pi / 2, what="largest amplitude [rad]")
    if not lo < hi:
        raise ValueError(f"psi_range must satisfy 0 < lo < hi, got {psi_range!r}")
    n = count("n_grid", n_grid, lo=2, hi=MAX_GRID_DELAYED, what="grid points; at most MAX_GRID_DELAYED")
    return np.geomspace(lo, hi, n)

