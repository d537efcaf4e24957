"""Time-domain (path-domain) simulation of the non-linear shimmy, Sec. 6.5: exact stick-slip with play,
wheel unbalance, sweeps over speed and initial conditions.

The equations are those of :mod:`shimmy_sym.nonlinear.equations` with the elements of
:mod:`shimmy_sym.nonlinear.elements`; the dry friction with play is a hybrid element (modes slide+,
slide-, stick, gap) switched by events of the integrator.  The fifth-order yaw_lateral model runs on the
generated mechanism ``generated/yaw_lateral.mechanism.casadi``.

Every argument of :func:`simulate` is used or rejected, and the work of one run is bounded
(:data:`MAX_DISTANCE`, :data:`MAX_SAMPLES`, :data:`MAX_RHS_EVALUATIONS`); values outside the documented
ranges give a ``ValueError`` (wrong types a ``TypeError``) naming the argument.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple, Optional

import numpy as np

from shimmy_sym.nonlinear._checks import choice, count, real
from shimmy_sym.nonlinear.delayed import simulate_delayed
from shimmy_sym.nonlinear.elements import (MATH, NUMPY, SCALAR, friction_moment, self_aligning_torque, side_force,
                                           steer_moment)
from shimmy_sym.nonlinear.equations import Wheel
from shimmy_sym.nonlinear.parameters import has_memory_counterpart, split_parameters
from shimmy_sym.numeric.base import require_model
from shimmy_sym.progress import progress as _progress

__all__ = ["Trajectory", "IntegrationError", "simulate", "SETTLED_TOL", "yaw_lateral_mechanism", "right_hand_side", "unbalance_sweep", "initial_condition_sweep", "MAX_DISTANCE",
           "MAX_SAMPLES", "MAX_RHS_EVALUATIONS", "MAX_YAW", "MAX_YAW_RATE", "EPSILON_RANGE", "MAX_UNBALANCE",
           "MIN_SAMPLES_PER_FORCING_PERIOD", "PHI_SLACK", "MAX_SWEEP_POINTS", "EventReturnMap", "MAX_SECTION_SWITCHES"]


#: largest distance of one run [a_o]: cost and memory grow linearly (the event law keeps the interpolant of
#: every step: about 3 kB and 0.2 ms per a_o; 1e5 a_o is ~0.3 GB and ~30 s on one core for the trailing wheel)
MAX_DISTANCE = 1e5
#: most output samples (n_out) of one run: ~1e6 samples are ~50 MB of arrays
MAX_SAMPLES = 10 ** 6
#: most evaluations of the right-hand side in one run (the integrator's work: ~8 per a_o for the trailing
#: wheel, ~35 for yaw_lateral at the book's parameters; a fast or stiff system needs more and stops here;
#: ~15 s for the trailing wheel, ~3 min for yaw_lateral's casadi mechanism on one core)
MAX_RHS_EVALUATIONS = 10 ** 6
#: bound of the initial yaw angle and slip angle [rad], exclusive: the small-angle kinematics of (6.11)
MAX_YAW = math.pi / 2
#: :meth:`Trajectory.settling`: the envelope has settled when its yaw peaks change by at most this per cycle
SETTLED_TOL = 1e-3
#: bound of the initial dpsi/ds [rad per a_o]: a quarter turn within 1/60 of the contact half-length
MAX_YAW_RATE = 100.0
#: allowed regularisation epsilon of the tanh friction law [rad per a_o]: below 1e-8 the law is a step the
#: integrator cannot resolve, above 1 it is a viscous damper rather than dry friction
EPSILON_RANGE = (1e-8, 1.0)
#: largest |unbalance| (moment per V^2, like c_psi): far beyond any real wheel (the book's example is 2e-3)
MAX_UNBALANCE = 1.0
#: fewest output samples per forcing period 2 pi r of the unbalance
MIN_SAMPLES_PER_FORCING_PERIOD = 8
#: rounding allowed when phi0 is checked against the clearance [rad]
PHI_SLACK = 1e-9
#: most points of unbalance_sweep and initial_condition_sweep (each is one simulate run)
MAX_SWEEP_POINTS = 1000


def _short(x):
    """A number in 4 significant digits for a repr (plain float, no ``np.float64(...)``)."""
    return f"{float(x):.4g}"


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
    final_state : ndarray or None
        The state at the end, to continue a run (trailing_wheel: psi, psi', alpha', phi; yaw_lateral: psi,
        psi', y, y', v1 in the time of (6.40)).
    y : ndarray or None
        yaw_lateral: the lateral displacement y of (6.40); None for the trailing wheel.
    """

    s: np.ndarray
    psi: np.ndarray
    dpsi: np.ndarray
    alpha: np.ndarray
    friction: np.ndarray
    mode: np.ndarray
    params: dict
    final_state: Optional[np.ndarray] = None
    y: Optional[np.ndarray] = None

    def amplitude(self, last=0.2) -> float:
        """Half the peak-to-peak yaw angle over the last fraction ``last`` of the run [rad].

        Parameters
        ----------
        last : float
            Fraction of the distance (0 < last <= 1).
        """
        last = real("last", last, lo=0.0, lo_open=True, hi=1.0, what="fraction of the distance")
        sel = self.s >= self.s[-1] - last * (self.s[-1] - self.s[0])
        return 0.5 * float(np.ptp(self.psi[sel]))

    def settling(self, last=0.1, tol=SETTLED_TOL) -> dict:
        """Whether the yaw oscillation has settled at the end of the run, and its trend per cycle.

        The envelope is the sequence of yaw peaks (the largest ``|psi|`` of each whole half-wave between zero
        crossings).  Its change per cycle is ``(P_end / P_start)^(1/n) - 1`` between two peaks of the same
        sign n cycles apart, over the half-waves in the last fraction ``last`` of the distance (at least the
        last five half-waves).  The motion has *settled* when that change is within ``tol`` in magnitude
        (0.1 % per cycle by default); otherwise it is ``"growing"`` or ``"decaying"``; ``"undetermined"``
        with fewer than three half-waves in the whole run (e.g. a sticking or non-oscillating wheel, whose
        amplitude is then the half peak-to-peak of :meth:`amplitude`).

        Parameters
        ----------
        last : float
            Fraction of the distance (0 < last <= 1).
        tol : float
            Largest |relative change per cycle| still counted as settled (> 0).

        Returns
        -------
        dict
            ``state`` ("settled", "growing", "decaying", "undetermined"), ``amplitude`` (the last peak
            [rad], or half the peak-to-peak without peaks), ``change_per_cycle`` (relative, NaN when
            undetermined), ``peaks`` (number of half-waves used), ``criterion`` (a sentence).
        """
        last = real("last", last, lo=0.0, lo_open=True, hi=1.0, what="fraction of the distance")
        tol = real("tol", tol, lo=0.0, lo_open=True, what="relative change per cycle")
        psi, s = np.asarray(self.psi, dtype=float), np.asarray(self.s, dtype=float)
        sign = np.signbit(psi)
        cuts = np.nonzero(sign[1:] != sign[:-1])[0] + 1
        bounds = list(zip(np.r_[0, cuts][1:-1], cuts[1:])) if cuts.size >= 2 else []   # whole half-waves only
        peaks = np.array([np.max(np.abs(psi[i:j])) for i, j in bounds])
        ends = np.array([s[j - 1] for _, j in bounds])
        window = ends >= s[-1] - last * (s[-1] - s[0])
        if window.sum() < 5:
            window = np.arange(len(peaks)) >= len(peaks) - 5
        peaks = peaks[window]
        crit = (f"|change of the yaw peaks per cycle| <= {tol:.2g} over the last {max(len(peaks), 0)} half-waves "
                f"(at least the last {last:.0%} of the distance)")
        if len(peaks) < 3 or np.min(peaks) <= 0:
            return {"state": "undetermined", "amplitude": self.amplitude(last), "change_per_cycle": math.nan,
                    "peaks": int(len(peaks)), "criterion": crit}
        cycles = (len(peaks) - 1) // 2             # compare half-waves of the same sign: whole cycles apart
        per_cycle = float((peaks[-1] / peaks[-1 - 2 * cycles]) ** (1.0 / cycles) - 1.0)
        state = "settled" if abs(per_cycle) <= tol else ("growing" if per_cycle > 0 else "decaying")
        return {"state": state, "amplitude": float(peaks[-1]), "change_per_cycle": per_cycle,
                "peaks": int(len(peaks)), "criterion": crit}

    def __repr__(self):
        if len(self.s) == 0:
            return "Trajectory(empty)"
        modes = ", ".join(sorted(set(str(m) for m in self.mode)))
        params = ", ".join(f"{k}={_short(v) if isinstance(v, (int, float, np.number)) else repr(v)}"
                           for k, v in self.params.items())
        return (f"Trajectory({len(self.s)} samples, s = {_short(self.s[0])}..{_short(self.s[-1])}, "
                f"psi amplitude (last 20 %) = {_short(self.amplitude())} rad, modes {{{modes}}}, params {{{params}}})")


def simulate(model, psi0, distance, dpsi0=0.0, alpha0=0.0, friction="event", epsilon=None, n_out=20001,
             unbalance=0.0, wheel_radius=None, phi0=None, **params) -> Trajectory:
    """Time-domain (path-domain) simulation of the non-linear third-order trailing wheel (or fifth-order yaw_lateral).

    ``V^2 psi'' = -(k V + kappa*) psi' - c_psi psi - (e F(alpha') - M(alpha')) - m_f``,
    ``sigma alpha'' + alpha' = psi + (e - a) psi'`` (6.11), ``' = d/ds``.  Dry friction ``m_f``:

    * ``friction="event"`` (default): exact stick-slip by events - sliding (``m_f = K sgn psi'``), sticking
      (``psi' = 0`` while the other moments stay within ``+-K``), and with play ``delta`` a gap mode in which
      the friction element rests until the wheel reaches it again;
    * ``friction="tanh"``: ``m_f = K tanh(psi'/epsilon)`` (no play); it approaches the event model as epsilon
      shrinks.

    Every argument is used or rejected: nothing is silently ignored.  The work is bounded: at most
    :data:`MAX_DISTANCE` a_o, :data:`MAX_SAMPLES` output samples and :data:`MAX_RHS_EVALUATIONS` evaluations
    of the right-hand side per run (a ``ValueError`` naming ``distance`` above them).

    Parameters
    ----------
    model : Model
        ``ss.model("trailing_wheel")``; or ``ss.model("yaw_lateral")`` (fifth order, (6.35)-(6.40), from the
        generated mechanism ``generated/yaw_lateral.mechanism.casadi``: states psi, psi', y, y', v1 in the
        time of (6.40), started from ``y = y' = 0``, ``v1 = sigma alpha0``; dry friction there only with
        ``friction="tanh"``, no play; the unbalance moment acts on the wheel like the tyre's aligning moment;
        the result is reported against the distance ``s = V_ t_``); or the Von Schlippe trailing wheel
        ``ss.model("trailing_wheel", tyre="von_schlippe")`` (the delayed system of
        :mod:`shimmy_sym.nonlinear.delayed`: Runge-Kutta on a step dividing the contact length 2a, the
        tyre's non-linearity only - no dry friction, play, ``friction`` or ``epsilon``; ``alpha`` is ``v1/sigma``).
    psi0 : float
        Initial yaw angle [rad], ``|psi0| <`` :data:`MAX_YAW` (pi/2: the equations use the small-angle
        kinematics of (6.11); at a quarter turn the wheel would roll sideways).
    distance : float
        Distance to travel [a_o], ``0 < distance <=`` :data:`MAX_DISTANCE`.
    dpsi0 : float
        Initial dpsi/ds [rad per a_o], ``|dpsi0| <=`` :data:`MAX_YAW_RATE`.
    alpha0 : float
        Initial transient slip angle alpha' [rad] (the lag's state; yaw_lateral: ``v1 = sigma alpha0``),
        ``|alpha0| <`` :data:`MAX_YAW`.
    friction : {"event", "tanh"}
    epsilon : float, optional
        Regularisation of the tanh law [rad per a_o], within :data:`EPSILON_RANGE` (default 1e-3); only with
        ``friction="tanh"`` (the event law is exact: giving epsilon there is an error).
    n_out : int
        Output samples, 2 ... :data:`MAX_SAMPLES`.
    unbalance : float
        Wheel unbalance: a yaw moment ``unbalance * V^2 * sin(s / wheel_radius)`` (centrifugal, rotating
        with the wheel; non-dimensional like c_psi per V^2), ``|unbalance| <=`` :data:`MAX_UNBALANCE`, 0: none.
    wheel_radius : float, optional
        Wheel radius r/a_o (needed with unbalance): the forcing path frequency is 1/r.  Its period ``2 pi r``
        must span at least :data:`MIN_SAMPLES_PER_FORCING_PERIOD` output samples (``distance / (n_out - 1)``
        apart), else the forcing is not resolved.  With ``unbalance=0`` it is checked but has no effect (so a
        sweep may pass it for every run).
    phi0 : float, optional
        Initial position of the friction element [rad] (with play; default: ``psi0``, the middle of the
        clearance).  The element is within the clearance: ``psi0 - delta <= phi0 <= psi0 + delta``; without
        play (delta = 0, the tanh law, yaw_lateral) it moves with the wheel and phi0 must equal psi0.
    **params
        As for :func:`shimmy_sym.nonlinear.limit_cycles` (linear and non-linear parameters).

    Returns
    -------
    Trajectory

    Raises
    ------
    TypeError
        ``model`` not a model object, an argument of the wrong type (e.g. ``distance="a"``).
    ValueError
        A value NaN, infinite or outside its documented range; a keyword the model cannot honour; more than
        :data:`MAX_RHS_EVALUATIONS` right-hand-side evaluations; :class:`IntegrationError` (a ValueError) when
        the integrator fails, the state is not finite or the stick-slip switching stops advancing (a
        chattering point).
    """
    require_model(model)
    if has_memory_counterpart(model):
        return _simulate_memory(model, psi0, distance, dpsi0, alpha0, friction, epsilon, n_out, unbalance,
                                wheel_radius, phi0, params)
    fifth = model.name == "yaw_lateral"
    p, alpha_sl, K, delta, ch = split_parameters(model, params, fifth_order=fifth)
    run = _run_arguments(psi0, distance, dpsi0, alpha0, friction, epsilon, n_out, unbalance, wheel_radius, phi0,
                         K, delta)
    budget = _Budget(run.distance)
    try:
        if fifth:
            return _simulate_fifth(model, p, alpha_sl, K, ch, run, budget, params)
        return _simulate_third(model, p, alpha_sl, K, delta, ch, run, budget, params)
    except _OverBudget:
        raise ValueError(f"distance = {run.distance:g} a_o needs more than MAX_RHS_EVALUATIONS = "
                         f"{MAX_RHS_EVALUATIONS} evaluations of the right-hand side (stopped at s = "
                         f"{budget.s * budget.scale:.6g}): the motion is too fast or stiff for this distance; shorten it") from None


def _simulate_memory(model, psi0, distance, dpsi0, alpha0, friction, epsilon, n_out, unbalance, wheel_radius, phi0,
                     params):
    """:func:`simulate` of the Von Schlippe trailing wheel (:func:`shimmy_sym.nonlinear.delayed.simulate_delayed`)."""
    _, _, K, delta, _ = split_parameters(model, params, memory=True)
    if K or delta:
        raise ValueError("dry friction (K) and play (delta) are not implemented for the Von Schlippe tyre: "
                         "give K = 0 and delta = 0 (or use the straight_tangent trailing wheel)")
    if friction != "event" or epsilon is not None:
        raise ValueError("friction and epsilon set the dry-friction law, which the Von Schlippe tyre does not have "
                         "(K = 0): drop them")
    run = _run_arguments(psi0, distance, dpsi0, alpha0, friction, epsilon, n_out, unbalance, wheel_radius, phi0,
                         K, delta)
    try:
        r = simulate_delayed(model, run.psi0, run.distance, run.dpsi0, run.alpha0, run.n_out, run.unbalance,
                             run.inv_r, **params)
    except OverflowError as exc:
        raise IntegrationError(str(exc)) from None
    return Trajectory(r.s, r.psi, r.dpsi, r.alpha, np.zeros(len(r.s)), np.array(["smooth"] * len(r.s)), dict(params),
                      final_state=r.final_state)


class _Run(NamedTuple):
    psi0: float
    distance: float
    dpsi0: float
    alpha0: float
    friction: str
    epsilon: float
    n_out: int
    unbalance: float
    inv_r: float
    phi0: float


def _run_arguments(psi0, distance, dpsi0, alpha0, friction, epsilon, n_out, unbalance, wheel_radius, phi0, K, delta):
    """The checked arguments of :func:`simulate` (documented ranges; every keyword used or rejected)."""
    psi0 = real("psi0", psi0, lo=-MAX_YAW, hi=MAX_YAW, lo_open=True, hi_open=True, what="initial yaw angle [rad]")
    distance = real("distance", distance, lo=0.0, lo_open=True, hi=MAX_DISTANCE, unit="[a_o]")
    dpsi0 = real("dpsi0", dpsi0, lo=-MAX_YAW_RATE, hi=MAX_YAW_RATE, what="initial dpsi/ds [rad per a_o]")
    alpha0 = real("alpha0", alpha0, lo=-MAX_YAW, hi=MAX_YAW, lo_open=True, hi_open=True,
                  what="initial transient slip angle [rad]")
    friction = choice("friction", friction, ("event", "tanh"))
    if epsilon is None:
        epsilon = 1e-3
    elif friction == "event":
        raise ValueError("epsilon is the regularisation of friction='tanh'; the event law (friction='event') is "
                         "exact and has none: drop epsilon or use friction='tanh'")
    else:
        epsilon = real("epsilon", epsilon, lo=EPSILON_RANGE[0], hi=EPSILON_RANGE[1],
                       what="regularisation of the tanh friction law [rad per a_o]")
    if friction == "tanh" and delta > 0:
        raise ValueError("the tanh friction law has no play: use friction='event' with delta > 0")
    n_out = count("n_out", n_out, lo=2, hi=MAX_SAMPLES, what="output samples")
    unbalance = real("unbalance", unbalance, lo=-MAX_UNBALANCE, hi=MAX_UNBALANCE,
                     what="wheel unbalance, moment unbalance V^2 sin(s/r)")
    inv_r = 0.0
    if wheel_radius is not None or unbalance:
        if wheel_radius is None:
            raise ValueError(f"unbalance needs wheel_radius r/a_o > 0, got {wheel_radius!r}")
        r = real("wheel_radius", wheel_radius, lo=0.0, lo_open=True, what="wheel radius r/a_o")
        spacing = distance / (n_out - 1)
        if 2 * math.pi * r < MIN_SAMPLES_PER_FORCING_PERIOD * spacing:
            raise ValueError(f"wheel_radius = {r:g}: the forcing period 2 pi r = {2 * math.pi * r:.3g} a_o spans "
                             f"fewer than {MIN_SAMPLES_PER_FORCING_PERIOD} output samples ({spacing:.3g} a_o apart): "
                             f"wheel_radius must be >= {MIN_SAMPLES_PER_FORCING_PERIOD * spacing / (2 * math.pi):.3g}"
                             f" for distance {distance:g} and n_out {n_out} (raise n_out)")
        inv_r = 1.0 / wheel_radius if unbalance else 0.0
    if phi0 is None:
        phi0 = psi0
    else:
        phi0 = real("phi0", phi0, what="initial position of the friction element [rad]")
        if abs(phi0 - psi0) > delta + PHI_SLACK:
            if delta == 0:
                raise ValueError(f"phi0 = {phi0!r}: without play (delta = 0) the friction element moves with the "
                                 f"wheel, so phi0 must equal psi0 = {psi0!r} (or be omitted)")
            raise ValueError(f"phi0 = {phi0!r} is outside the play: the friction element lies within the "
                             f"clearance, psi0 - delta <= phi0 <= psi0 + delta = [{psi0 - delta:.6g}, "
                             f"{psi0 + delta:.6g}]")
    return _Run(psi0, distance, dpsi0, alpha0, friction, epsilon, n_out, unbalance, inv_r, phi0)


class IntegrationError(ValueError):
    """The integrator failed or produced a non-finite state: the inputs are beyond what it resolves (a
    ``ValueError``, so hostile inputs give one documented exception type).

    Parameters
    ----------
    *args, **kwargs
        As for ``ValueError``.
    """


def _solved(sol, scale):
    """``sol.y`` of a finished solve_ivp run; :class:`IntegrationError` if it failed or is not finite."""
    if sol.status < 0 or not np.all(np.isfinite(sol.y)):
        bad = ~np.all(np.isfinite(sol.y), axis=0)
        # a run that fails before the first output point has no outputs at all (sol.t empty)
        where = sol.t[np.argmax(bad)] if np.any(bad) else (sol.t[-1] if len(sol.t) else 0.0)
        why = "non-finite state" if np.any(bad) else sol.message.strip().rstrip(".")
        raise IntegrationError(f"the integration failed near s = {where * scale:.6g} ({why}): the inputs are beyond "
                               "what the integrator resolves (e.g. subnormal initial states or an overflowing motion)")
    return sol.y


class _OverBudget(Exception):
    """More than MAX_RHS_EVALUATIONS evaluations of a right-hand side."""


class _Budget:
    """Counts the evaluations of the right-hand sides of one run (and the distance reached)."""

    def __init__(self, distance):
        self.left = MAX_RHS_EVALUATIONS
        self.s = 0.0           # where it stopped, in the integrator's variable
        self.scale = 1.0       # distance per unit of that variable (yaw_lateral: V, time of (6.40))

    def wrap(self, f):
        def counted(s, x):
            self.left -= 1
            if self.left < 0:
                self.s = s
                raise _OverBudget
            return f(s, x)
        return counted


def _simulate_third(model, p, alpha_sl, K, delta, ch, run, budget, params):
    from scipy.integrate import solve_ivp
    wheel = Wheel.of(model, p)
    U = run.unbalance * p["V"] ** 2
    other, lag, clock = _moments(wheel, alpha_sl, ch, U, run.inv_r)
    distance = run.distance
    s_out = np.linspace(0.0, distance, run.n_out)
    if run.friction == "tanh" or K == 0:
        rhs = _smooth_rhs(wheel, other, lag, clock, K, run.epsilon)
        sol = solve_ivp(budget.wrap(rhs), (0.0, distance), [run.psi0, run.dpsi0, run.alpha0], method="LSODA",
                        rtol=1e-10, atol=1e-13, t_eval=s_out)
        X = _solved(sol, 1.0)
        mf = friction_moment(X[1], K, run.epsilon, NUMPY) if K else np.zeros_like(X[1])
        return Trajectory(sol.t, X[0], X[1], X[2], mf, np.array(["smooth"] * len(sol.t)), dict(params),
                          final_state=np.array([X[0, -1], X[1, -1], X[2, -1], X[0, -1]]))
    return _simulate_events(wheel, run.psi0, run.dpsi0, run.alpha0, distance, s_out, K, delta, other, lag, params,
                            clock, run.phi0, budget)


def _check_smooth_law(delta, epsilon):
    if delta > 0:
        raise ValueError("the tanh friction law has no play: use friction='event' with delta > 0")
    return real("epsilon", epsilon, lo=EPSILON_RANGE[0], hi=EPSILON_RANGE[1],
                what="regularisation of the tanh friction law [rad per a_o]")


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
    epsilon = _check_smooth_law(delta, epsilon)
    wheel = Wheel.of(model, p)
    other, lag, clock = _moments(wheel, alpha_sl, ch, 0.0, 0.0)
    return _smooth_rhs(wheel, other, lag, clock, K, epsilon)


def _simulate_events(wheel, psi0, dpsi0, alpha0, distance, s_out, K, delta, other, lag, params, clock, phi0, budget):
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
        sol = solve_ivp(budget.wrap(rhs), (s, distance), x, events=events, dense_output=True, method="LSODA", **tol)
        _solved(sol, 1.0)
        segs.append((s, sol.t[-1], sol.sol, mode))
        if sol.status != 1:
            break
        which = next(i for i, te in enumerate(sol.t_events) if len(te))
        s_new = float(sol.t_events[which][0])
        stalled = stalled + 1 if s_new <= s else 0
        if stalled > 50:
            raise IntegrationError(f"stick-slip switching does not advance at s = {s:.6g} (mode {mode}): a "
                                   "chattering point; try friction='tanh'")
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
    # final_state: (psi, psi', alpha', phi) at the end, for continued runs
    return Trajectory(s_out[keep], psi[keep], dpsi[keep], alpha[keep], fr[keep], md[keep].astype(str), dict(params),
                      final_state=x)


def _at(clock, s, f, x):
    clock[0] = s
    return f(x)


def _initial_mode(x, K, delta, other):
    if delta > 0 and x[1] == 0 and abs(x[0] - x[3]) >= delta * (1 - 1e-9):
        # at rest at the contact side of the play (phi0 = psi0 -+ delta) where the gap mode would re-detect the
        # contact at s = 0 for ever: pushed through the element it slides; with no moment at all it leaves the
        # contact (the element placed 1e-9 delta inside).  Other contact starts take the gap -> contact event.
        side = 1.0 if x[0] > x[3] else -1.0
        m = other(x)
        if m * side > K:
            x[3] = x[0] - side * delta
            return "slide+" if side > 0 else "slide-"
        if m == 0:
            x[3] = x[0] - side * delta * (1 - 1e-9)
            return "gap"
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


def sweep_values(name, values) -> list:
    """The values of a sweep as floats: a number or a 1-D array_like of finite real numbers, at most
    :data:`MAX_SWEEP_POINTS` of them (each is one :func:`simulate` run).

    Parameters
    ----------
    name : str
        The argument's name, for the message.
    values : float or array_like

    Returns
    -------
    list of float

    Raises
    ------
    TypeError
        Strings, None or other non-numbers.
    ValueError
        NaN, inf, more than one dimension or too many values.
    """
    if isinstance(values, str) or values is None:
        raise TypeError(f"{name} must be a number or an array of numbers, got {values!r}")
    arr = np.asarray(values, dtype=object)
    if arr.ndim > 1:
        raise ValueError(f"{name} must be one-dimensional, got shape {arr.shape}")
    items = list(np.atleast_1d(arr))
    if len(items) > MAX_SWEEP_POINTS:
        raise ValueError(f"{name} has {len(items)} values, at most MAX_SWEEP_POINTS = {MAX_SWEEP_POINTS} "
                         "(each is one simulate run)")
    return [real(f"{name}[{i}]", v) for i, v in enumerate(items)]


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
        ``ss.model("trailing_wheel")`` (the state carried from speed to speed is the trailing wheel's).
    speeds : array_like
        V_ values in sweep order, at most :data:`MAX_SWEEP_POINTS`.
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

    Returns
    -------
    list of dict
        Per speed: ``V``, ``psi_max``, ``psi_min``, ``synchronous``, ``forcing_omega`` (1/r), plain floats.

    Raises
    ------
    TypeError, ValueError
        As for :func:`simulate`; yaw_lateral; more than :data:`MAX_SWEEP_POINTS` speeds.
    """
    require_model(model)
    if model.name == "yaw_lateral":
        raise ValueError("unbalance_sweep continues the trailing_wheel's state (psi, psi', alpha', phi) from speed "
                         "to speed; for yaw_lateral call simulate(..., unbalance=..., wheel_radius=...) per speed")
    speeds = sweep_values("speeds", speeds)
    if psi0 is None:
        raise TypeError("psi0 must be a real number, got None")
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
                    "forcing_omega": 1.0 / float(wheel_radius)})
    return out


def yaw_lateral_mechanism():
    """The generated yaw_lateral mechanism ``(x[5], tyre[2] = (F, M), p[14]) -> (dx[5], alpha)`` (a casadi Function).

    States psi, psi', y, y', v1 in the time of (6.40); parameters in the order of the model's
    ``parameter_specs`` (derivations/derive_mechanism.py).
    """
    return _mechanism()


def _mechanism():
    """The generated yaw_lateral mechanism (derivations/derive_mechanism.py), through the one loader (loaded once)."""
    from shimmy_sym.numeric.loader import load_generated_function
    from shimmy_sym.numeric.paths import generated_dir
    return load_generated_function(generated_dir() / "yaw_lateral.mechanism.casadi")


def _simulate_fifth(model, p, alpha_sl, K, ch, run, budget, params):
    """Non-linear yaw_lateral: the generated mechanism with the degressive tyre, tanh friction and unbalance."""
    from scipy.integrate import solve_ivp
    if K > 0 and run.friction != "tanh":
        raise ValueError("dry friction in the fifth-order simulation needs friction='tanh' (event-based "
                         "stick-slip is implemented for the trailing_wheel)")
    fn = _mechanism()
    pv = np.array([p[n] for n in model.parameter_specs], dtype=float)
    t = p["t"]
    V = p["V"]
    epsilon = run.epsilon
    U = run.unbalance * V ** 2                  # the moment of the third order, U sin(s/r) with s = V t
    omega_t = V * run.inv_r
    # the rates' response to a unit moment on the wheel about the steer axis: the mechanism's column of the
    # tyre moment input (the equations are linear in the inputs).  Friction and unbalance act there like the
    # steer damper k (rows psi'' and, with the c.g. offset f, y''); f = 0: the column is exactly (0, 1, 0, 0, 0)
    zero = np.zeros(5)
    moment_column = np.array(fn(zero, [0.0, 1.0], pv)[0]).ravel() - np.array(fn(zero, [0.0, 0.0], pv)[0]).ravel()

    def tyre(al):
        if alpha_sl is None:
            return al, -t * al
        return float(side_force(al, alpha_sl, ch, SCALAR)), float(self_aligning_torque(al, alpha_sl, t, ch, SCALAR))

    def rhs(time, x):
        al = x[4] / p["sigma"]
        F, M = tyre(al)
        dx = np.array(fn(x, [F, M], pv)[0]).ravel()
        if K:        # K tanh(dpsi/ds / epsilon), dpsi/ds = psi'/V
            dx -= moment_column * friction_moment(x[1], K, epsilon * V, MATH)
        if U:
            dx += moment_column * (U * math.sin(omega_t * time))
        return dx

    T_end = run.distance / V                      # s = V_ t_
    budget.scale = V
    tt = np.linspace(0.0, T_end, run.n_out)
    sol = solve_ivp(budget.wrap(rhs), (0.0, T_end), [run.psi0, run.dpsi0 * V, 0.0, 0.0, run.alpha0 * p["sigma"]],
                    method="LSODA", rtol=1e-10, atol=1e-13, t_eval=tt)
    X = _solved(sol, V)
    alpha = X[4] / p["sigma"]
    fr = friction_moment(X[1], K, epsilon * V, NUMPY) if K else np.zeros_like(alpha)
    return Trajectory(sol.t * V, X[0], X[1] / V, alpha, fr, np.array(["smooth"] * len(sol.t)), dict(params),
                      final_state=X[:, -1], y=X[2])


def initial_condition_sweep(model, psi0_values, distance=3000.0, progress=False, **params) -> list:
    """Settled amplitude from each initial yaw angle: which attractor (rest or which limit cycle) it reaches.

    Parameters
    ----------
    model : Model
    psi0_values : array_like
        Initial yaw angles [rad] (other states zero), at most :data:`MAX_SWEEP_POINTS`.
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

    Raises
    ------
    TypeError, ValueError
        As for :func:`simulate`; more than :data:`MAX_SWEEP_POINTS` values.
    """
    values = sweep_values("psi0_values", psi0_values)
    out = []
    for psi0 in _progress(values, progress, "initial conditions"):
        tr = simulate(model, psi0, distance, **params)
        out.append({"psi0": psi0, "amplitude": tr.amplitude(0.1), "final_mode": str(tr.mode[-1]),
                    "final_psi": float(tr.psi[-1])})
    return out


# ----------------------------------------------------------------------------- return map of the event model
#: most mode switches on one return to the section (a period of Sec. 6.5's cycles has 2 - 8)
MAX_SECTION_SWITCHES = 200


class EventReturnMap:
    """The return map of the event-driven (exact stick/slip/gap) trailing wheel on the section ``psi = 0``,
    ``psi' > 0`` (the yaw angle passing through zero upwards).

    The section lies away from every switching surface of the hybrid element: there the wheel moves
    (``psi' > 0``, not the stick/slip surface ``psi' = 0`` of the extreme yaw angle) and is either sliding
    with the element in contact (``slide+``; with play ``phi = psi - delta``) or inside the clearance
    (``gap``, ``|psi - phi| < delta``).  On the section the hybrid state is ``y = (psi', alpha')`` in
    ``slide+`` and ``y = (psi', alpha', phi)`` in ``gap``; the flow from one crossing to the next is smooth in
    ``y`` as long as the switching events stay transversal, so the map can be differentiated by finite
    differences.

    Parameters
    ----------
    model : Model
        ``ss.model("trailing_wheel")`` (straight_tangent or single_point tyre).
    rtol : float
        Relative tolerance of the LSODA integration (absolute: ``rtol / 1000``), 1e-13 ... 1e-5.
    **params
        Linear and non-linear parameters, as for :func:`simulate`.

    Notes
    -----
    An instance keeps the forcing clock of its moments: use one instance per thread
    (:func:`~shimmy_sym.nonlinear.continue_cycles` builds its own).
    """

    def __init__(self, model, rtol=1e-10, **params):
        require_model(model)
        if has_memory_counterpart(model) or model.name == "yaw_lateral":
            raise ValueError("EventReturnMap is the third-order trailing_wheel's (straight_tangent or single_point "
                             "tyre)")
        p, alpha_sl, K, delta, ch = split_parameters(model, params)
        self.rtol = real("rtol", rtol, lo=1e-13, hi=1e-5, what="relative integrator tolerance")
        self.K, self.delta = K, delta
        self.wheel = Wheel.of(model, p)
        self.other, self.lag, self.clock = _moments(self.wheel, alpha_sl, ch, 0.0, 0.0)

    def dimension(self, mode) -> int:
        """Unknowns on the section in ``mode``: 2 in ``slide+`` (psi', alpha'), 3 in ``gap`` (+ phi).

        Parameters
        ----------
        mode : {"slide+", "gap"}
            The element's mode on the section.
        """
        return {"slide+": 2, "gap": 3}[choice("mode", mode, ("slide+", "gap"))]

    def state(self, y, mode) -> np.ndarray:
        """The full state (psi, psi', alpha', phi) of section coordinates ``y`` in ``mode``.

        Parameters
        ----------
        y : array_like
            Section coordinates (:meth:`dimension` of them).
        mode : {"slide+", "gap"}
            The element's mode on the section.
        """
        if mode == "slide+":
            return np.array([0.0, y[0], y[1], -self.delta])
        return np.array([0.0, y[0], y[1], y[2]])

    def __call__(self, y, mode, max_distance=2000.0):
        """One return to the section.

        Parameters
        ----------
        y : array_like
            Section coordinates (``psi' > 0``; in gap mode ``|phi| < delta``).
        mode : {"slide+", "gap"}
        max_distance : float
            Longest return [a_o], 0 < ... <= :data:`MAX_DISTANCE`.

        Returns
        -------
        tuple or None
            ``(y_next, mode_next, distance, psi_max, psi_min)`` - the next crossing's coordinates (in
            ``mode_next``'s layout), the return distance and the extreme yaw angles on the way; None when the
            motion does not come back (it sticks for good, leaves ``|psi| < pi/2``, or needs more than
            :data:`MAX_SECTION_SWITCHES` switches or ``max_distance``).
        """
        from scipy.integrate import solve_ivp
        mode = choice("mode", mode, ("slide+", "gap"))
        max_distance = real("max_distance", max_distance, lo=0.0, lo_open=True, hi=MAX_DISTANCE, unit="[a_o]")
        y = np.asarray(y, float)
        if y.shape != (self.dimension(mode),) or not np.all(np.isfinite(y)):
            raise ValueError(f"y must be {self.dimension(mode)} finite section coordinates in mode {mode!r}, "
                             f"got {y!r}")
        x = self.state(y, mode)
        if not x[1] > 0 or (mode == "gap" and not abs(x[3]) < self.delta):
            return None
        K, delta, other, lag, wheel, clock = self.K, self.delta, self.other, self.lag, self.wheel, self.clock
        s, stage, ext = 0.0, 0, [0.0]
        for _ in range(MAX_SECTION_SWITCHES):
            rhs, events = _mode_system(mode, K, delta, other, lag, wheel, clock)

            def section(t, z):
                return z[0]
            section.terminal, section.direction = True, (-1 if stage == 0 else 1)
            evs = events + [section]
            if mode == "gap":       # a turn inside the clearance (an extreme yaw angle without an event)
                def turn(t, z):
                    return z[1]
                moving = x[1] if x[1] != 0 else wheel.acceleration(other(x), 0.0)
                turn.direction = -1.0 if moving > 0 else 1.0    # not the start itself (psi' = 0 entering the gap)
                evs.append(turn)
            sol = solve_ivp(rhs, (s, max_distance), x, events=evs, method="LSODA", rtol=self.rtol,
                            atol=1e-3 * self.rtol)
            if sol.status < 0 or not np.all(np.isfinite(sol.y)) or np.max(np.abs(sol.y[0])) > MAX_YAW:
                return None
            if mode == "gap" and len(sol.t_events[-1]):
                ext.extend(sol.y_events[-1][:, 0].tolist())
            if sol.status != 1:
                return None
            hits = [(float(te[0]), i) for i, te in enumerate(sol.t_events[:len(events) + 1]) if len(te)]
            s, which = min(hits)
            x = np.array(sol.y_events[which][0], dtype=float)
            ext.append(float(x[0]))
            if which == len(events):           # the section
                if stage == 0:
                    stage = 1
                    continue
                if x[1] <= 0:
                    return None
                x[0] = 0.0
                if mode == "slide+":
                    return np.array([x[1], x[2]]), mode, s, max(ext), min(ext)
                if mode == "gap":
                    return np.array([x[1], x[2], x[3]]), mode, s, max(ext), min(ext)
                return None
            clock[0] = s
            mode, x = _switch(mode, which, x, K, delta, other)
            if mode == "stick" and lag(x) == 0 and abs(other(x)) < K:
                return None                   # at rest for good
        return None
