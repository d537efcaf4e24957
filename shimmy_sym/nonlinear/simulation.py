"""Time-domain (path-domain) simulation of the non-linear shimmy, Sec. 6.5: exact stick-slip with play,
wheel unbalance, sweeps over speed and initial conditions.

The equations are those of :mod:`shimmy_sym.nonlinear.equations` with the elements of
:mod:`shimmy_sym.nonlinear.elements`; the dry friction with play is a hybrid element (modes slide+,
slide-, stick, gap) switched by events of the integrator.  The fifth-order yaw_lateral model runs on the
generated mechanism ``generated/yaw_lateral.mechanism.casadi``.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from shimmy_sym.nonlinear.elements import (MATH, NUMPY, SCALAR, friction_moment, self_aligning_torque, side_force,
                                           steer_moment)
from shimmy_sym.nonlinear.equations import Wheel
from shimmy_sym.nonlinear.parameters import split_parameters
from shimmy_sym.progress import progress as _progress

__all__ = ["Trajectory", "simulate", "right_hand_side", "unbalance_sweep", "initial_condition_sweep"]


@dataclass
class Trajectory:
    """A simulated motion of the non-linear trailing wheel (non-dimensional distance s/a_o).

    Attributes
    ----------
    s, psi, dpsi, alpha : ndarray
        Distance, yaw angle [rad], dpsi/ds, transient slip angle alpha' [rad].
    friction : ndarray
        Moment of the dry-friction element on the wheel (non-dimensional like c_psi).
    mode : ndarray of str
        Friction state per sample ("slide+", "slide-", "stick", "gap"; "smooth" with the tanh law).
    params : dict
    """

    s: np.ndarray
    psi: np.ndarray
    dpsi: np.ndarray
    alpha: np.ndarray
    friction: np.ndarray
    mode: np.ndarray
    params: dict

    def amplitude(self, last=0.2) -> float:
        """Half the peak-to-peak yaw angle over the last fraction ``last`` of the run [rad].

        Parameters
        ----------
        last : float
            Fraction of the distance (0 < last <= 1).
        """
        sel = self.s >= self.s[-1] - last * (self.s[-1] - self.s[0])
        return 0.5 * float(np.ptp(self.psi[sel]))


def simulate(model, psi0, distance, dpsi0=0.0, alpha0=0.0, friction="event", epsilon=1e-3, n_out=20001,
             unbalance=0.0, wheel_radius=None, phi0=None, **params) -> Trajectory:
    """Time-domain (path-domain) simulation of the non-linear third-order trailing wheel.

    ``V^2 psi'' = -(k V + kappa*) psi' - c_psi psi - (e F(alpha') - M(alpha')) - m_f``,
    ``sigma alpha'' + alpha' = psi + (e - a) psi'`` (6.11), ``' = d/ds``.  Dry friction ``m_f``:

    * ``friction="event"`` (default): exact stick-slip by events - sliding (``m_f = K sgn psi'``), sticking
      (``psi' = 0`` while the other moments stay within ``+-K``), and with play ``delta`` a gap mode in which
      the friction element rests until the wheel reaches it again;
    * ``friction="tanh"``: ``m_f = K tanh(psi'/epsilon)`` (no play); it approaches the event model as epsilon
      shrinks.

    Parameters
    ----------
    model : Model
        ``ss.model("trailing_wheel")``; or ``ss.model("yaw_lateral")`` (fifth order, (6.35)-(6.40), from the
        generated mechanism ``generated/yaw_lateral.mechanism.casadi``: states psi, psi', y, y', v1 in the
        time of (6.40); dry friction there only with ``friction="tanh"``, no play, no unbalance; the result
        is reported against the distance ``s = V_ t_``).
    psi0 : float
        Initial yaw angle [rad].
    distance : float
        Distance to travel [a_o], > 0.
    dpsi0, alpha0 : float
        Initial dpsi/ds and alpha' [rad].
    friction : {"event", "tanh"}
    epsilon : float
        Regularisation of the tanh law [rad per a_o].
    n_out : int
        Output samples.
    unbalance : float
        Wheel unbalance: a yaw moment ``unbalance * V^2 * sin(s / wheel_radius)`` (centrifugal, rotating
        with the wheel; non-dimensional like c_psi per V^2), 0: none.
    wheel_radius : float, optional
        Wheel radius r/a_o (needed with unbalance): the forcing path frequency is 1/r.
    phi0 : float, optional
        Initial position of the friction element (with play; default: the middle of the clearance).
    **params
        As for :func:`limit_cycles` (linear and non-linear parameters).
    """
    from scipy.integrate import solve_ivp
    if model.name == "yaw_lateral":
        return _simulate_fifth(model, psi0, distance, dpsi0, friction, epsilon, n_out, params)
    p, alpha_sl, K, delta, ch = split_parameters(model, params)
    if unbalance and not (wheel_radius is not None and np.isfinite(wheel_radius) and wheel_radius > 0):
        raise ValueError(f"unbalance needs wheel_radius r/a_o > 0, got {wheel_radius!r}")
    if not np.isfinite(unbalance):
        raise ValueError(f"unbalance must be finite, got {unbalance!r}")
    if not (np.isfinite(distance) and distance > 0):
        raise ValueError(f"distance must be finite and > 0 [a_o], got {distance!r}")
    if friction not in ("event", "tanh"):
        raise ValueError(f"friction must be 'event' or 'tanh', got {friction!r}")
    _check_smooth_law(delta, epsilon, friction)
    wheel = Wheel.of(model, p)
    U = float(unbalance) * p["V"] ** 2
    inv_r = 1.0 / wheel_radius if unbalance else 0.0
    other, lag, clock = _moments(wheel, alpha_sl, ch, U, inv_r)
    s_out = np.linspace(0.0, float(distance), int(n_out))
    if friction == "tanh" or K == 0:
        rhs = _smooth_rhs(wheel, other, lag, clock, K, epsilon)
        sol = solve_ivp(rhs, (0.0, float(distance)), [psi0, dpsi0, alpha0], method="LSODA", rtol=1e-10,
                        atol=1e-13, t_eval=s_out)
        X = sol.y
        mf = friction_moment(X[1], K, epsilon, NUMPY) if K else np.zeros_like(X[1])
        out = Trajectory(sol.t, X[0], X[1], X[2], mf, np.array(["smooth"] * len(sol.t)), dict(params))
        out.final_state = np.array([X[0, -1], X[1, -1], X[2, -1], X[0, -1]])
        return out
    return _simulate_events(wheel, psi0, dpsi0, alpha0, float(distance), s_out, K, delta, other, lag, params,
                            clock, phi0)


def _check_smooth_law(delta, epsilon, friction="tanh"):
    if friction == "tanh" and delta > 0:
        raise ValueError("the tanh friction law has no play: use friction='event' with delta > 0")
    if not (epsilon > 0):
        raise ValueError(f"epsilon must be > 0, got {epsilon!r}")


def _moments(wheel, alpha_sl, ch, U, inv_r):
    """(moment without friction, lag rate, forcing clock) at one state x = (psi, psi', alpha', ...).

    The tyre law is evaluated on one number (``SCALAR``: the numbers of
    :func:`shimmy_sym.nonlinear.tyre_force`); the clock holds the current distance for the unbalance forcing
    ``U sin(s / r)`` (set by the right-hand sides and events).
    """
    clock = [0.0]

    def other(x):
        """Moment on the wheel without friction (V^2 psi'' = other - m_f)."""
        force = U * math.sin(clock[0] * inv_r) if U else 0.0
        return wheel.moment(x[0], x[1], float(steer_moment(x[2], alpha_sl, wheel.e, wheel.t, ch, SCALAR)), force)

    def lag(x):
        return wheel.lag_rate(x[0], x[1], x[2])
    return other, lag, clock


def _smooth_rhs(wheel, other, lag, clock, K, epsilon):
    """Right-hand side of the state (psi, psi', alpha') with the friction law ``K tanh(psi'/epsilon)``."""
    def rhs(s, x):
        clock[0] = s
        mf = friction_moment(x[1], K, epsilon, MATH) if K else 0.0
        return [x[1], wheel.acceleration(other(x), mf), lag(x)]
    return rhs


def right_hand_side(model, epsilon=1e-3, **params):
    """The right-hand side ``f(s, x)`` that :func:`simulate` integrates with ``friction="tanh"`` (no unbalance).

    State ``x = (psi, dpsi/ds, alpha')``; the equations of :class:`shimmy_sym.nonlinear.equations.Wheel`
    with the tyre's ``f*`` and the friction moment ``K tanh(psi'/epsilon)``, in plain floats - e.g. for
    ``scipy.integrate.solve_ivp`` (the benchmark against the casadi integrator of the shooting).

    Parameters
    ----------
    model : Model
        ``ss.model("trailing_wheel")``.
    epsilon : float
        Regularisation of the dry friction [rad per a_o], > 0.
    **params
        As for :func:`shimmy_sym.nonlinear.limit_cycles` (no play: ``delta`` must be 0).

    Returns
    -------
    callable
        ``f(s, x) -> [psi', psi'', alpha'']``.
    """
    p, alpha_sl, K, delta, ch = split_parameters(model, params)
    _check_smooth_law(delta, epsilon)
    wheel = Wheel.of(model, p)
    other, lag, clock = _moments(wheel, alpha_sl, ch, 0.0, 0.0)
    return _smooth_rhs(wheel, other, lag, clock, K, epsilon)


def _simulate_events(wheel, psi0, dpsi0, alpha0, distance, s_out, K, delta, other, lag, params, clock, phi0=None):
    """Hybrid stick-slip simulation; state x = (psi, psi', alpha', phi) with phi the friction element."""
    from scipy.integrate import solve_ivp
    tol = dict(rtol=1e-10, atol=1e-13)
    # with play the friction element starts in the middle of the clearance
    x = np.array([psi0, dpsi0, alpha0, psi0 if phi0 is None else phi0], dtype=float)
    clock[0] = 0.0
    mode = _initial_mode(x, K, delta, other)
    s = 0.0
    segs = []
    n_switch = stalled = 0
    while s < distance and n_switch < 200000:
        rhs, events = _mode_system(mode, K, delta, other, lag, wheel, clock)
        sol = solve_ivp(rhs, (s, distance), x, events=events, dense_output=True, method="LSODA", **tol)
        segs.append((s, sol.t[-1], sol.sol, mode))
        if sol.status != 1:
            break
        which = next(i for i, te in enumerate(sol.t_events) if len(te))
        s_new = float(sol.t_events[which][0])
        stalled = stalled + 1 if s_new <= s else 0
        if stalled > 50:
            raise RuntimeError(f"stick-slip switching does not advance at s = {s:.6g} (mode {mode}): a chattering "
                               "point; try friction='tanh'")
        s = s_new
        x = np.array(sol.y_events[which][0], dtype=float)
        clock[0] = s
        mode, x = _switch(mode, which, x, K, delta, other)
        n_switch += 1
    # sample the pieces
    psi, dpsi, alpha, fr = (np.full(len(s_out), np.nan) for _ in range(4))
    md = np.empty(len(s_out), dtype=object)
    for lo, hi, dense, m in segs:
        sel = (s_out >= lo) & (s_out <= hi)
        if not np.any(sel):
            continue
        X = dense(s_out[sel])
        psi[sel], dpsi[sel], alpha[sel] = X[0], X[1], X[2]
        if m == "stick":
            dpsi[sel] = 0.0
            fr[sel] = [_at(clock, sv, other, X[:, i]) for i, sv in enumerate(s_out[sel])]   # friction carries the rest
        else:
            fr[sel] = {"slide+": K, "slide-": -K, "gap": 0.0}[m]
        md[sel] = m
    keep = s_out <= segs[-1][1]
    out = Trajectory(s_out[keep], psi[keep], dpsi[keep], alpha[keep], fr[keep], md[keep].astype(str), dict(params))
    out.final_state = x            # (psi, psi', alpha', phi) at the end, for continued runs
    return out


def _at(clock, s, f, x):
    clock[0] = s
    return f(x)


def _initial_mode(x, K, delta, other):
    if x[1] > 0:
        return "slide+" if delta == 0 else "gap"
    if x[1] < 0:
        return "slide-" if delta == 0 else "gap"
    m = other(x)
    if delta > 0:
        return "gap"
    if abs(m) <= K:
        return "stick"
    return "slide+" if m > 0 else "slide-"


def _mode_system(mode, K, delta, other, lag, wheel, clock):
    """Right-hand side and terminal events of one friction mode (every function sets the forcing clock)."""
    base = _mode_functions(mode, K, delta, other, lag, wheel)
    rhs, events = base

    def timed(f):
        def g(s, x):
            clock[0] = s
            return f(s, x)
        for attr in ("terminal", "direction"):
            if hasattr(f, attr):
                setattr(g, attr, getattr(f, attr))
        return g
    return timed(rhs), [timed(ev) for ev in events]


def _mode_functions(mode, K, delta, other, lag, wheel):
    if mode == "stick":
        def rhs(s, x):
            return [0.0, 0.0, lag(x), 0.0]

        def up(s, x):
            return other(x) - K
        up.terminal, up.direction = True, 1

        def down(s, x):
            return other(x) + K
        down.terminal, down.direction = True, -1
        evs = [up, down]
        if delta > 0:   # sticking against one side of the play: released when the moment pulls away
            def release(s, x):
                return other(x) * np.sign(x[0] - x[3])
            release.terminal, release.direction = True, -1
            evs.append(release)
        return rhs, evs
    if mode in ("slide+", "slide-"):
        sign = 1.0 if mode == "slide+" else -1.0

        def rhs(s, x):
            return [x[1], wheel.acceleration(other(x), sign * K), lag(x), x[1]]   # the element moves with the wheel

        def stop(s, x):
            return x[1]
        stop.terminal, stop.direction = True, -sign
        return rhs, [stop]
    # gap: no friction moment, the element rests
    def rhs(s, x):
        return [x[1], wheel.acceleration(other(x), 0.0), lag(x), 0.0]

    def hit_up(s, x):
        return x[0] - x[3] - delta
    hit_up.terminal, hit_up.direction = True, 1

    def hit_down(s, x):
        return x[0] - x[3] + delta
    hit_down.terminal, hit_down.direction = True, -1
    return rhs, [hit_up, hit_down]


def _switch(mode, which, x, K, delta, other):
    """The mode after an event (and the state, with the friction element placed exactly at contact)."""
    m = other(x)
    if mode in ("slide+", "slide-"):
        x[1] = 0.0
        if delta > 0:
            # pushing side: the wheel sticks if the moment still pushes into the element within K, else gap
            pushing = 1.0 if mode == "slide+" else -1.0
            if m * pushing > 0 and abs(m) <= K:
                return "stick", x
            return "gap", x
        if abs(m) <= K:
            return "stick", x
        return ("slide+" if m > 0 else "slide-"), x
    if mode == "stick":
        if which == 2:          # released from the contact side into the gap
            return "gap", x
        new = "slide+" if which == 0 else "slide-"
        if delta > 0 and np.sign(x[0] - x[3]) != (1.0 if new == "slide+" else -1.0):
            return "gap", x     # breaking away from the contact: into the play
        return new, x
    # gap -> contact
    side = 1.0 if which == 0 else -1.0
    x[3] = x[0] - side * delta
    if x[1] * side > 0:
        return ("slide+" if side > 0 else "slide-"), x
    if abs(m) <= K and m * side > 0:
        return "stick", x
    return "gap", x


def unbalance_sweep(model, speeds, unbalance, wheel_radius, distance=3000.0, psi0=1e-3, progress=False,
                    **params) -> list:
    """Response to wheel unbalance along a quasi-static speed sweep (Figs 6.30-6.31 analogue).

    Each speed starts from the final state of the previous one (so sweeping up and down shows the
    hysteresis).  Per speed: the envelope of the amplitude over the last third (``psi_max``, ``psi_min``:
    largest and smallest local peak of ``|psi|``) and whether the motion is synchronous (single frequency: the peak amplitudes vary by
    less than 5 %) or a beat (two frequencies).

    Parameters
    ----------
    model : Model
    speeds : array_like
        V_ values in sweep order.
    unbalance : float
        Unbalance coefficient (moment ``unbalance V^2 sin(s/r)``).
    wheel_radius : float
        r/a_o.
    distance : float
        Distance simulated per speed [a_o].
    psi0 : float
        Initial yaw angle of the first run.
    progress : bool
        Show a progress bar (:func:`shimmy_sym.progress.progress`).
    **params
        Linear and non-linear parameters (not V).
    """
    speeds = [float(v) for v in np.asarray(speeds, dtype=float)]
    state = np.array([psi0, 0.0, 0.0, psi0])
    out = []
    for V in _progress(speeds, progress, "unbalance sweep"):
        tr = simulate(model, state[0], distance, dpsi0=state[1], alpha0=state[2], phi0=state[3], n_out=30001,
                      unbalance=unbalance, wheel_radius=wheel_radius, **{**params, "V": V})
        state = tr.final_state
        sel = tr.s >= tr.s[-1] * 2 / 3
        x = np.abs(tr.psi[sel])          # peaks of |psi|: the amplitude, also for a beat
        peaks = x[1:-1][(x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:])]
        if len(peaks) < 2:
            hi = lo = 0.5 * float(np.ptp(x))
        else:
            hi, lo = float(peaks.max()), float(peaks.min())
        out.append({"V": V, "psi_max": hi, "psi_min": lo, "synchronous": bool(hi - lo <= 0.05 * max(hi, 1e-12)),
                    "forcing_omega": 1.0 / wheel_radius})
    return out


@functools.lru_cache(maxsize=None)
def _mechanism():
    """The generated yaw_lateral mechanism (derivations/derive_mechanism.py), loaded once."""
    import casadi as ca
    from shimmy_sym.numeric.paths import generated_dir, read_generated_text
    return ca.Function.deserialize(read_generated_text(generated_dir() / "yaw_lateral.mechanism.casadi"))


def _simulate_fifth(model, psi0, distance, dpsi0, friction, epsilon, n_out, params):
    """Non-linear yaw_lateral: the generated mechanism with the degressive tyre and tanh friction."""
    from scipy.integrate import solve_ivp
    p, alpha_sl, K, delta, ch = split_parameters(model, params, fifth_order=True)
    if K > 0 and friction != "tanh":
        raise ValueError("dry friction in the fifth-order simulation needs friction='tanh' (event-based "
                         "stick-slip is implemented for the trailing_wheel)")
    if not (np.isfinite(distance) and distance > 0):
        raise ValueError(f"distance must be finite and > 0 [a_o], got {distance!r}")
    fn = _mechanism()
    pv = np.array([p[n] for n in model.parameter_specs], dtype=float)
    t = p["t"]
    V = p["V"]

    def tyre(al):
        if alpha_sl is None:
            return al, -t * al
        return float(side_force(al, alpha_sl, ch, SCALAR)), float(self_aligning_torque(al, alpha_sl, t, ch, SCALAR))

    def rhs(_, x):
        al = x[4] / p["sigma"]
        F, M = tyre(al)
        dx = np.array(fn(x, [F, M], pv)[0]).ravel()
        if K:
            dx[1] -= friction_moment(x[1], K, epsilon * V, MATH)      # K tanh(dpsi/ds / epsilon), dpsi/ds = psi'/V
        return dx

    T_end = float(distance) / V                      # s = V_ t_
    tt = np.linspace(0.0, T_end, int(n_out))
    sol = solve_ivp(rhs, (0.0, T_end), [psi0, dpsi0 * V, 0.0, 0.0, 0.0], method="LSODA", rtol=1e-10,
                    atol=1e-13, t_eval=tt)
    X = sol.y
    alpha = X[4] / p["sigma"]
    fr = friction_moment(X[1], K, epsilon * V, NUMPY) if K else np.zeros_like(alpha)
    out = Trajectory(sol.t * V, X[0], X[1] / V, alpha, fr, np.array(["smooth"] * len(sol.t)), dict(params))
    out.final_state = X[:, -1]
    out.y = X[2]
    return out


def initial_condition_sweep(model, psi0_values, distance=3000.0, progress=False, **params) -> list:
    """Settled amplitude from each initial yaw angle: which attractor (rest or which limit cycle) it reaches.

    Parameters
    ----------
    model : Model
    psi0_values : array_like
        Initial yaw angles [rad] (other states zero).
    distance : float
        Distance simulated from each [a_o].
    progress : bool
        Show a progress bar (:func:`shimmy_sym.progress.progress`).
    **params
        As for :func:`simulate`.

    Returns
    -------
    list of dict
        ``psi0``, ``amplitude`` (last 10 % of the run), ``final_mode`` (friction state at the end; "stick" = at
        rest), ``final_psi``.
    """
    values = [float(v) for v in np.atleast_1d(np.asarray(psi0_values, dtype=float))]
    out = []
    for psi0 in _progress(values, progress, "initial conditions"):
        tr = simulate(model, psi0, distance, **params)
        out.append({"psi0": psi0, "amplitude": tr.amplitude(0.1), "final_mode": str(tr.mode[-1]),
                    "final_psi": float(tr.psi[-1])})
    return out
