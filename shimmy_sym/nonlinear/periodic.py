"""Periodic orbits (limit cycles) of the non-linear trailing wheel by single shooting with casadi, continued
in a parameter, with Floquet multipliers.

The path-domain equations of :func:`shimmy_sym.nonlinear.simulate` (smooth friction law: viscous damping,
brush or smooth tyre, dry friction regularised as ``K tanh(psi'/epsilon)``) are written as a casadi
expression; over one period T (in a_o) the flow ``Phi(x0, T)`` comes from a CVODES integrator with exact
sensitivities.  Unknowns ``(psi(0), alpha'(0), T)`` with the phase condition ``psi'(0) = 0`` (start at the
largest yaw angle); residual ``Phi(x0, T) - x0``, solved by casadi's Newton rootfinder.  The Floquet
multipliers are the eigenvalues of the monodromy matrix ``dPhi/dx0`` (one is 1: the phase); the orbit is
stable when the others lie inside the unit circle.
"""
from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Mapping
from dataclasses import dataclass, fields
from typing import Optional

import casadi as ca
import numpy as np

from shimmy_sym.nonlinear.elements import CASADI, friction_moment, steer_moment
from shimmy_sym.nonlinear.equations import Wheel
from shimmy_sym.nonlinear.harmonic_balance import limit_cycles
from shimmy_sym.nonlinear._checks import real
from shimmy_sym.nonlinear.parameters import split_parameters
from shimmy_sym.nonlinear.simulation import EPSILON_RANGE, sweep_values
from shimmy_sym.numeric.base import require_model
from shimmy_sym.progress import progress as _progress

__all__ = ["PeriodicOrbit", "periodic_orbit", "continue_orbits", "ode", "ODE_PARAMETERS", "parameter_vector",
           "QuietSolver"]


@dataclass(frozen=True, eq=False, repr=False)
class PeriodicOrbit(Mapping):
    """A limit cycle found by shooting (:func:`periodic_orbit`).

    Item access ``o["psi_amplitude"]`` (and ``o.get``, ``o.keys()``, ``dict(o)``) is kept for compatibility
    with the dict this class was before; new code should use the attributes.

    Attributes
    ----------
    psi_amplitude, alpha_amplitude : float
        Half the peak-to-peak yaw angle and transient slip angle along the orbit [rad].
    omega : float
        Path frequency 2 pi/T [1/a_o].
    period : float
        Period T [a_o].
    multipliers : ndarray
        Floquet multipliers (complex; one is 1, the phase).
    stable : bool
        The other multipliers lie inside the unit circle.
    x0 : ndarray
        Start state (psi, psi' = 0, alpha') at the largest yaw angle.
    alpha0 : float
        alpha'(0).
    params : dict
        The parameters passed.
    residual : float
        Shooting residual (max norm).
    trajectory : ndarray
        psi, psi', alpha' at 201 instants of one period, shape (3, 201).
    value : float or None
        The continuation parameter's value (:func:`continue_orbits`); None for a single orbit.
    """

    psi_amplitude: float
    alpha_amplitude: float
    omega: float
    period: float
    multipliers: np.ndarray
    stable: bool
    x0: np.ndarray
    alpha0: float
    params: dict
    residual: float
    trajectory: np.ndarray
    value: Optional[float] = None

    def to_dict(self) -> dict:
        """The fields as plain Python values (floats, bool, lists; multipliers as complex numbers)."""
        out = {}
        for f in fields(self):
            v = getattr(self, f.name)
            if isinstance(v, np.ndarray):
                v = v.tolist()
            elif isinstance(v, np.generic):
                v = v.item()
            elif isinstance(v, dict):
                v = {k: (x.item() if isinstance(x, np.generic) else x) for k, x in v.items()}
            out[f.name] = v
        return out

    def __getitem__(self, key):
        if key not in _ORBIT_KEYS:
            raise KeyError(key)
        return getattr(self, key)

    def __iter__(self):
        return iter(_ORBIT_KEYS)

    def __len__(self):
        return len(_ORBIT_KEYS)

    def __repr__(self):
        mult = ", ".join(f"{abs(m):.4g}" for m in sorted(self.multipliers, key=abs, reverse=True))
        at = "" if self.value is None else f", value={self.value:.4g}"
        return (f"PeriodicOrbit(psi_amplitude={self.psi_amplitude:.4g}, alpha_amplitude={self.alpha_amplitude:.4g}, "
                f"omega={self.omega:.4g}, period={self.period:.4g}, {'stable' if self.stable else 'unstable'}, "
                f"|multipliers|=[{mult}], residual={self.residual:.2g}{at})")


_ORBIT_KEYS = tuple(f.name for f in fields(PeriodicOrbit))


#: parameters of the cached casadi functions, in order (besides the period T): the fields of
#: :class:`~shimmy_sym.nonlinear.equations.Wheel`, then the non-linear elements'
ODE_PARAMETERS = Wheel._fields + ("alpha_sl", "K", "epsilon")


def ode(tyre_model: str, ch: str, friction: bool):
    """Time-scaled right-hand side ``(x, q, T * f(x))`` with ``q = (T, *ODE_PARAMETERS)`` (the equations of
    :func:`shimmy_sym.nonlinear.simulate`, smooth friction law), as casadi SX.

    Built from the same definitions as the simulation: :class:`~shimmy_sym.nonlinear.equations.Wheel` and
    the element laws of :mod:`shimmy_sym.nonlinear.elements` in the casadi namespace.

    Parameters
    ----------
    tyre_model : {"linear", "nonlinear"}
    ch : {"brush", "smooth"}
        Tyre characteristic (non-linear tyre).
    friction : bool
        Include ``K tanh(psi'/epsilon)``.
    """
    x = ca.SX.sym("x", 3)
    q = ca.SX.sym("q", len(ODE_PARAMETERS) + 1)       # T, then ODE_PARAMETERS
    T = q[0]
    wheel = Wheel(*(q[i + 1] for i in range(len(Wheel._fields))))
    alpha_sl, K, eps = (q[len(Wheel._fields) + 1 + i] for i in range(3))
    psi, dpsi, al = x[0], x[1], x[2]
    fstar = steer_moment(al, None if tyre_model == "linear" else alpha_sl, wheel.e, wheel.t, ch, CASADI)
    mf = friction_moment(dpsi, K, eps, CASADI) if friction else 0
    return x, q, T * ca.vertcat(*wheel.rates(psi, dpsi, al, fstar, mf))


@functools.lru_cache(maxsize=None)
def _functions(tyre_model: str, ch: str, friction: bool):
    """(shooting residual + Jacobian, flow, monodromy) casadi Functions, built once per structure.

    ``tyre_model``: "linear" or "nonlinear"; the numeric parameters are inputs (``ODE_PARAMETERS``), so one set of
    functions serves a whole continuation.
    """
    x, q, rhs = ode(tyre_model, ch, friction)
    opts = {"abstol": 1e-12, "reltol": 1e-11, "max_num_steps": 20000, "show_eval_warnings": False,
            "verbose": False, "print_stats": False, "disable_internal_warnings": True}
    flow = ca.integrator("flow", "cvodes", {"x": x, "p": q, "ode": rhs}, 0.0, 1.0, opts)
    z = ca.MX.sym("z", 3)           # psi(0), alpha'(0), T
    par = ca.MX.sym("par", len(ODE_PARAMETERS))
    x0 = ca.vertcat(z[0], 0, z[1])
    res = flow(x0=x0, p=ca.vertcat(z[2], par))["xf"] - x0
    G = ca.Function("G", [z, par], [res, ca.jacobian(res, z)])
    xm = ca.MX.sym("x0", 3)
    Tm = ca.MX.sym("T")
    xT = flow(x0=xm, p=ca.vertcat(Tm, par))["xf"]
    mono = ca.Function("mono", [xm, Tm, par], [ca.jacobian(xT, xm)])
    return G, flow, mono


def parameter_vector(model, p, alpha_sl, K, epsilon):
    """The numeric parameters ``ODE_PARAMETERS`` of :func:`ode` (without the period T).

    Parameters
    ----------
    model : Model
        ``ss.model("trailing_wheel")`` (its tyre sets the lag's a and sigma).
    p : dict
        Linear parameters (``split_parameters(...).linear``).
    alpha_sl : float or None
        Sliding slip angle [rad] (None: linear tyre, a placeholder 1 is passed).
    K : float
        Dry-friction moment.
    epsilon : float
        Friction regularisation.
    """
    vals = dict(zip(Wheel._fields, Wheel.of(model, p)), alpha_sl=alpha_sl or 1.0, K=K, epsilon=epsilon)
    return np.array([float(vals[n]) for n in ODE_PARAMETERS])


class QuietSolver:
    """Silence the C-level output of a failing CVODES run (the Python exception still reports it)."""

    def __enter__(self):
        import os
        import sys
        sys.stdout.flush()
        sys.stderr.flush()
        self._saved = [os.dup(1), os.dup(2)]
        self._null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(self._null, 1)
        os.dup2(self._null, 2)
        return self

    def __exit__(self, *exc):
        import os
        os.dup2(self._saved[0], 1)
        os.dup2(self._saved[1], 2)
        for fd in (*self._saved, self._null):
            os.close(fd)
        return False


def _damped_newton(G, z, iters=40):
    """Newton on the shooting residual with step halving (period kept positive); (z, residual)."""
    def value(zz):
        try:
            r, J = G(ca.DM(zz))  # G: z -> (residual, Jacobian)
        except RuntimeError:          # the integrator failed (e.g. a blown-up trial step)
            return None, None
        return np.array(r).ravel(), np.array(J)
    r, J = value(z)
    if r is None:
        return None, math.inf
    norm = float(np.max(np.abs(r)))
    for _ in range(iters):
        if norm < 1e-11:
            break
        try:
            step = np.linalg.solve(J, -r)
        except np.linalg.LinAlgError:
            return None, norm
        # trust region: at most 30 % change of the amplitude and the period per step
        lam = min(1.0, 0.3 * abs(z[0]) / max(abs(step[0]), 1e-300), 0.3 * z[2] / max(abs(step[2]), 1e-300))
        while lam > 1e-4:
            trial = z + lam * step
            if trial[2] > 0:
                rt, Jt = value(trial)
                if rt is not None and float(np.max(np.abs(rt))) < (1 - 0.25 * lam) * norm + 1e-14:
                    z, r, J, norm = trial, rt, Jt, float(np.max(np.abs(rt)))
                    break
            lam *= 0.5
        else:
            return z, norm
    return z, norm


def periodic_orbit(model, guess=None, epsilon=1e-3, **params) -> PeriodicOrbit:
    """One limit cycle by shooting, started from ``guess`` or from the largest harmonic-balance cycle.

    Parameters
    ----------
    model : Model
        ``ss.model("trailing_wheel")``.
    guess : dict, optional
        ``psi_amplitude``, ``omega`` (and optionally ``alpha0``, ``period``) of a nearby cycle.
    epsilon : float
        Regularisation of the dry friction ``K tanh(psi'/epsilon)`` (no play: ``delta`` must be 0), within
        :data:`~shimmy_sym.nonlinear.simulation.EPSILON_RANGE`.
    **params
        Linear and non-linear parameters as for :func:`shimmy_sym.nonlinear.limit_cycles`.

    Returns
    -------
    PeriodicOrbit

    Raises
    ------
    TypeError, ValueError
        Wrong types or values (naming the argument), play, no harmonic-balance cycle to start from.
    RuntimeError
        Shooting did not converge.
    """
    p, alpha_sl, K, delta, ch = split_parameters(model, params)
    if delta:
        raise ValueError("periodic_orbit needs a smooth system: play (delta > 0) is not supported, use simulate")
    epsilon = real("epsilon", epsilon, lo=EPSILON_RANGE[0], hi=EPSILON_RANGE[1],
                   what="regularisation of the tanh friction law [rad per a_o]")
    if guess is not None:
        if not isinstance(guess, Mapping):
            raise TypeError(f"guess must be a LimitCycle, PeriodicOrbit or dict, got {type(guess).__name__}")
        for key in ("psi_amplitude", "omega"):
            if key not in guess:
                raise ValueError(f"guess needs {key!r}")
            real(f"guess[{key!r}]", guess[key], lo=0.0, lo_open=True)
        for key in ("alpha0", "period"):
            if guess.get(key) is not None:
                real(f"guess[{key!r}]", guess[key], lo=0.0 if key == "period" else None, lo_open=True)
    wheel = Wheel.of(model, p)
    a, sigma = wheel.a, wheel.sigma
    if guess is None:
        cycles = limit_cycles(model, **params)
        if not cycles:
            raise ValueError("no limit cycle by harmonic balance to start from; give a guess")
        guess = cycles[-1]
    w = guess["omega"]
    H = (1 + (p["e"] - a) * 1j * w) / (1 + sigma * 1j * w)    # alpha'/psi of the harmonic motion, (6.11)
    z0 = [guess["psi_amplitude"], guess.get("alpha0", guess["psi_amplitude"] * H.real),
          guess.get("period", 2 * math.pi / w)]
    G, flow, mono_fn = _functions("nonlinear" if alpha_sl else "linear", ch, bool(K))
    par = parameter_vector(model, p, alpha_sl, K, epsilon)
    with QuietSolver():
        zs, resid = _damped_newton(lambda zz: G(zz, par), np.array(z0, dtype=float))
    if zs is None or resid > 1e-8 or abs(zs[0]) < 1e-3 * abs(z0[0]):    # not the trivial psi = 0
        raise RuntimeError(f"shooting did not converge (residual {resid:.1e}) from psi_o = {z0[0]:.4g}")
    mono = np.array(mono_fn(ca.DM([zs[0], 0.0, zs[1]]), zs[2], par))
    mult = np.linalg.eigvals(mono)
    nontrivial = np.delete(mult, np.argmin(np.abs(mult - 1)))
    traj = _sample(flow, par, zs, 200)   # amplitudes from samples along the orbit
    return PeriodicOrbit(psi_amplitude=0.5 * float(np.ptp(traj[0])), alpha_amplitude=0.5 * float(np.ptp(traj[2])),
                         omega=float(2 * math.pi / zs[2]), period=float(zs[2]), multipliers=mult,
                         stable=bool(np.all(np.abs(nontrivial) < 1)), x0=np.array([zs[0], 0.0, zs[1]]),
                         alpha0=float(zs[1]), params=dict(params), residual=float(resid), trajectory=traj)


def _sample(flow, par, zs, n):
    """States at n + 1 equally spaced instants of one period (n flows over T/n)."""
    xs = [np.array([zs[0], 0.0, zs[1]])]
    q = np.concatenate([[zs[2] / n], par])
    for _ in range(n):
        xs.append(np.array(flow(x0=xs[-1], p=q)["xf"]).ravel())
    return np.array(xs).T


def continue_orbits(model, name, values, epsilon=1e-3, progress=False, **params) -> list:
    """Follow a limit cycle in one parameter (natural continuation with a secant predictor).

    Starts at ``values[0]`` from the largest harmonic-balance cycle there, then uses the previous orbits as
    guesses; stops (with the orbits found so far) when shooting fails, e.g. where the cycle shrinks into the
    Hopf point or folds.

    Parameters
    ----------
    model : Model
    name : str
        The continuation parameter (e.g. ``"k"`` or ``"V"``).
    values : array_like
        Its values, in order (at most :data:`~shimmy_sym.nonlinear.simulation.MAX_SWEEP_POINTS`).
    epsilon : float
        Friction regularisation (see :func:`periodic_orbit`).
    progress : bool
        Show a progress bar (:func:`shimmy_sym.progress.progress`).
    **params
        The other parameters.

    Returns
    -------
    list of PeriodicOrbit
        One per value reached, with ``value``.
    """
    require_model(model)
    if not isinstance(name, str):
        raise TypeError(f"name (the continuation parameter) must be a string, got {type(name).__name__}")
    values = sweep_values("values", values)
    out = []
    for v in _progress(values, progress, f"continuation in {name}"):
        guess = None
        if len(out) >= 2:
            a, b = out[-2], out[-1]
            f = (v - b["value"]) / (b["value"] - a["value"])
            guess = {"psi_amplitude": b["x0"][0] + f * (b["x0"][0] - a["x0"][0]),
                     "alpha0": b["alpha0"] + f * (b["alpha0"] - a["alpha0"]),
                     "period": b["period"] + f * (b["period"] - a["period"]), "omega": b["omega"]}
        # with fewer than two orbits the start is the harmonic-balance cycle (guess None): near the Hopf point a
        # constant predictor would slide onto the trivial solution psi = 0
        try:
            orbit = periodic_orbit(model, guess=guess, epsilon=epsilon, **{**params, name: v})
        except (RuntimeError, ValueError):
            if guess is None:
                break
            try:   # the secant guess failed: restart from harmonic balance
                orbit = periodic_orbit(model, epsilon=epsilon, **{**params, name: v})
            except (RuntimeError, ValueError):
                break
        out.append(dataclasses.replace(orbit, value=float(v)))
    return out
