"""Branches of limit cycles of the non-linear trailing wheel by pseudo-arclength continuation through folds.

The periodic orbits of :mod:`shimmy_sym.nonlinear.periodic` (single shooting over one period with the
casadi CVODES integrator and its exact forward sensitivities) are followed in one parameter ``mu``:
unknowns ``z = (psi(0), alpha'(0), T, mu)`` with the phase condition ``psi'(0) = 0`` built in (the start
state ``(psi(0), 0, alpha'(0))`` is an extreme yaw angle), three equations ``Phi(x0, T; mu) - x0 = 0`` and
the arclength condition ``tau . (z - z_pred) = 0`` (scaled variables).  Tangent predictor (the null vector
of the 3 x 4 shooting Jacobian), Newton corrector, step control by the corrector's iteration count and the
turn of the tangent; every loop is bounded (:data:`MAX_STEPS`, :data:`MAX_NEWTON`, :data:`MAX_REFINE`).

* Start: by default at the Hopf point of the linearised equations inside the range (the largest real part of
  a complex pair of ``d f/d x`` at ``x = 0`` changes sign; refined by the Illinois method), the first cycle
  from the critical eigenvector at a small amplitude with ``mu`` solved for (no guess needed); or at a given
  parameter value (from harmonic balance + shooting), a :class:`~shimmy_sym.nonlinear.PeriodicOrbit` or a
  :class:`~shimmy_sym.nonlinear.LimitCycle`.
* Folds of cycles: the parameter component of the tangent changes sign; refined along the arc (Illinois)
  to ``|tau_mu| < 1e-9``; there a second Floquet multiplier passes through +1.
* Period doublings: ``det(M + I)`` (``M`` the monodromy matrix) changes sign - a real multiplier through -1.
* Floquet multipliers: eigenvalues of the monodromy ``dPhi/dx0`` (one is 1: the phase), stable when the
  others lie inside the unit circle.

Dry friction is by default the regularised law ``K tanh(psi'/epsilon)`` of
:func:`shimmy_sym.nonlinear.periodic_orbit` (smooth shooting; play: a ``ValueError``); ``method="hybrid"``
is event-segmented shooting with exact stick/slip and gap switching, with play
(:mod:`shimmy_sym.nonlinear.hybrid`).  The yaw amplitude is ``|psi(0)|``: the equations are odd in the
state (odd tyre characteristic and friction law), so the orbit's other extreme is ``-psi(0)``.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field
from typing import Optional

import casadi as ca
import numpy as np

from shimmy_sym.nonlinear._checks import choice, count, real
from shimmy_sym.nonlinear.harmonic_balance import LimitCycle, harmonic_balance_H2, limit_cycles
from shimmy_sym.nonlinear.parameters import split_parameters
from shimmy_sym.nonlinear.periodic import PeriodicOrbit, QuietSolver, ode, parameter_vector, periodic_orbit
from shimmy_sym.nonlinear.hybrid import continue_hybrid
from shimmy_sym.nonlinear.simulation import EPSILON_RANGE
from shimmy_sym.numeric.base import require_model
from shimmy_sym.numeric.roots import illinois

__all__ = ["CycleBranch", "CyclePoint", "continue_cycles", "harmonic_balance_folds", "cycle_folds", "CycleFolds",
           "FoldCurve", "MAX_FOLD_POINTS", "MAX_STEPS", "MAX_NEWTON",
           "MAX_REFINE", "MAX_CHORD", "NONLINEAR_PARAMETERS",
           "RTOL", "RTOL_RANGE", "HYBRID_RTOL"]

#: most continuation steps of one branch direction
MAX_STEPS = 2000
#: most Newton iterations of one corrector
MAX_NEWTON = 12
#: most chord iterations (previous Jacobian, no sensitivities) before a corrector falls back to Newton
MAX_CHORD = 8
#: most Illinois steps refining one fold, period doubling or Hopf point
MAX_REFINE = 40
#: parameters of the non-linear elements that may be continued (besides the linear model's)
NONLINEAR_PARAMETERS = ("alpha_sl", "K")

#: default relative CVODES tolerance of the shooting (absolute: a tenth of it)
RTOL = 1e-11
#: allowed relative tolerances
RTOL_RANGE = (1e-13, 1e-5)
#: default relative LSODA tolerance of method="hybrid" (the event return map)
HYBRID_RTOL = 1e-10
_AMPLITUDE_SCALE = 0.1          # rad: the yaw amplitudes of Sec. 6.5 are O(0.01 - 0.3)
_TOL_G = 1e-5                   # shooting residual (max norm) of a converged point per unit yaw amplitude
                                # (at rtol 1e-9 the integrator's error grows with the period to ~3e-7 at T = 270)
_TOL_STEP = 1e-6                # last Newton step (scaled, max norm) of a converged point at psi_o >= 0.1 rad


@dataclass(frozen=True)
class CyclePoint:
    """A special point of a :class:`CycleBranch`: a fold of cycles, a period doubling or a Hopf point.

    Attributes
    ----------
    kind : {"fold", "period_doubling", "hopf"}
    parameter : float
        The continuation parameter's value.
    amplitude : float
        Yaw amplitude psi_o [rad] (0 at a Hopf point).
    period : float
        Period T [a_o].
    multipliers : ndarray
        Floquet multipliers there.
    index : int
        Its index in the branch's arrays.
    """

    kind: str
    parameter: float
    amplitude: float
    period: float
    multipliers: np.ndarray
    index: int

    def to_dict(self) -> dict:
        """Plain values (multipliers as [re, im] pairs)."""
        return {"kind": self.kind, "parameter": self.parameter, "amplitude": self.amplitude, "period": self.period,
                "multipliers": [[float(m.real), float(m.imag)] for m in self.multipliers], "index": self.index}


@dataclass(frozen=True, eq=False)
class CycleBranch:
    """A branch of limit cycles in one parameter (:func:`continue_cycles`).

    Attributes
    ----------
    name : str
        The continuation parameter.
    parameter, amplitude, alpha0, period : ndarray
        Per point: the parameter's value, the yaw amplitude psi_o = |psi(0)| [rad], alpha'(0) [rad] and the
        period T [a_o].
    multipliers : ndarray
        Floquet multipliers, shape (n_points, 3), complex.
    stable : ndarray
        bool per point: the non-trivial multipliers inside the unit circle.
    folds, period_doublings, hopf : list of CyclePoint
        Refined special points (also points of the arrays, at ``index``).
    status : str
        Why each end of the branch stopped.
    params : dict
        The other parameters passed.
    epsilon : float
        Friction regularisation used (0 with ``method="hybrid"``: the exact law).
    model : Model
        The model (for :meth:`orbit`).
    method : {"tanh", "hybrid"}
        Smooth shooting on the regularised friction law, or event-segmented shooting with exact
        stick/slip/gap switching (:mod:`shimmy_sym.nonlinear.hybrid`).
    section : ndarray or None
        ``method="hybrid"``: per point the state (psi', alpha', phi) where psi passes through 0 upwards
        (the return map's section; phi the friction element, -delta in contact); ``alpha0`` is alpha' there.
    """

    name: str
    parameter: np.ndarray
    amplitude: np.ndarray
    alpha0: np.ndarray
    period: np.ndarray
    multipliers: np.ndarray
    stable: np.ndarray
    folds: list
    period_doublings: list
    hopf: list
    status: str
    params: dict = field(default_factory=dict)
    epsilon: float = 1e-3
    model: object = field(default=None, repr=False)
    method: str = "tanh"
    section: Optional[np.ndarray] = None

    def __len__(self):
        return len(self.parameter)

    @property
    def omega(self) -> np.ndarray:
        """Path frequency 2 pi / T [1/a_o] per point."""
        return 2 * np.pi / self.period

    def amplitudes_at(self, value) -> list:
        """The cycles of the branch at a parameter value, by linear interpolation between its points.

        Parameters
        ----------
        value : float
            The continuation parameter's value.

        Returns
        -------
        list of (float, bool)
            (amplitude psi_o [rad], stable) per crossing of the branch, by increasing amplitude.
        """
        v = real("value", value, what=f"value of {self.name!r}")
        out = []
        for i in range(len(self) - 1):
            a, b = self.parameter[i], self.parameter[i + 1]
            if a == b or not (min(a, b) <= v <= max(a, b)) or (v == b and i + 1 < len(self) - 1):
                continue
            f = (v - a) / (b - a)
            st = bool(self.stable[i]) if f < 0.5 else bool(self.stable[i + 1])
            out.append((float(self.amplitude[i] + f * (self.amplitude[i + 1] - self.amplitude[i])), st))
        return sorted(out)

    def separatrix(self, value) -> Optional[float]:
        """Amplitude of the unstable cycle at a parameter value (the separatrix of Fig. 6.27), or None.

        Parameters
        ----------
        value : float
            The continuation parameter's value.
        """
        unstable = [a for a, st in self.amplitudes_at(value) if not st and a > 0]
        return min(unstable) if unstable else None

    def orbit(self, i):
        """The periodic orbit at point ``i``: re-solved by :func:`~shimmy_sym.nonlinear.periodic_orbit` (a
        :class:`~shimmy_sym.nonlinear.PeriodicOrbit` with its trajectory); with ``method="hybrid"`` one period
        of the event simulation from the section state (a :class:`~shimmy_sym.nonlinear.Trajectory`).

        Parameters
        ----------
        i : int
            Index into the arrays (not a Hopf point of zero amplitude).
        """
        i = count("i", i, lo=-len(self), hi=len(self) - 1, what="point index")
        if self.amplitude[i] <= 0:
            raise ValueError(f"point {i} is a Hopf point (zero amplitude): no orbit to draw")
        if self.method == "hybrid":
            from shimmy_sym.nonlinear.simulation import simulate
            p = {**self.params, self.name: float(self.parameter[i])}
            v, a, phi = self.section[i]
            extra = {"phi0": float(phi)} if split_parameters(self.model, p).delta > 0 else {}
            return simulate(self.model, 0.0, float(self.period[i]), dpsi0=float(v), alpha0=float(a), n_out=2001,
                            **extra, **p)
        guess = {"psi_amplitude": float(self.amplitude[i]), "omega": float(self.omega[i]),
                 "alpha0": float(self.alpha0[i]), "period": float(self.period[i])}
        return periodic_orbit(self.model, guess=guess, epsilon=self.epsilon,
                              **{**self.params, self.name: float(self.parameter[i])})

    def rows(self) -> list:
        """One dict per point: parameter, amplitude, period, omega, stable, |largest non-trivial multiplier|."""
        out = []
        for i in range(len(self)):
            mult = _nontrivial(self.multipliers[i])
            out.append({self.name: float(self.parameter[i]), "amplitude": float(self.amplitude[i]),
                        "period": float(self.period[i]), "omega": float(self.omega[i]), "stable": bool(self.stable[i]),
                        "multiplier": float(np.max(np.abs(mult))) if len(mult) else math.nan})
        return out

    def to_dict(self) -> dict:
        """Plain values for JSON: the arrays as lists, multipliers as [re, im] pairs, the special points."""
        return {"name": self.name, "parameter": self.parameter.tolist(), "amplitude": self.amplitude.tolist(),
                "period": self.period.tolist(), "stable": [bool(s) for s in self.stable],
                "multipliers": [[[float(m.real), float(m.imag)] for m in row] for row in self.multipliers],
                "folds": [f.to_dict() for f in self.folds],
                "period_doublings": [f.to_dict() for f in self.period_doublings],
                "hopf": [f.to_dict() for f in self.hopf], "status": self.status,
                "params": dict(self.params), "epsilon": self.epsilon, "method": self.method}

    def plot(self, ax=None, color="k", label=None, markers=True):
        """Amplitude against the parameter: solid stable, dashed unstable; folds (triangles), period doublings
        (squares) and Hopf points (circles) marked.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            Drawn into (a new figure when omitted).
        color : str
            Line colour.
        label : str, optional
            Legend label of the stable part.
        markers : bool
            Mark the special points.

        Returns
        -------
        matplotlib Axes

        Notes
        -----
        A branch computed with physical units (``ss.continue_cycles(..., params=P)``, :mod:`shimmy_sym.si`)
        is drawn against the parameter in its unit (speeds in the set's speed unit); otherwise against the
        model's parameter, labelled as a non-dimensional group.  Drawn into a figure of its own (``ax``
        omitted) it gets a legend and a title naming the fixed quantities.
        """
        new = ax is None               # a figure of its own gets a title and a legend; a given Axes is the caller's
        if ax is None:
            import matplotlib.pyplot as plt
            _, ax = plt.subplots(figsize=(6, 4))
        units = getattr(self, "units", None)
        x = self.parameter if units is None else units.physical(self.name, self.parameter)
        xp = (lambda v: v) if units is None else (lambda v: float(units.physical(self.name, v)))
        st = np.asarray(self.stable, bool)
        special = {p.index for p in self.folds + self.period_doublings + self.hopf}
        first = {True: True, False: True}
        for i in range(len(self) - 1):
            # a special point's stability is ambiguous: the segment takes its other end's
            s = bool(st[i + 1]) if i in special else bool(st[i]) if i + 1 in special else bool(st[i] and st[i + 1])
            lab = None
            if first[s]:
                lab = (label or "continuation") + (", stable" if s else ", unstable")
                first[s] = False
            ax.plot(x[i:i + 2], self.amplitude[i:i + 2], color=color, ls="-" if s else "--",
                    lw=1.2 if s else 0.9, label=lab)
        if markers:
            for pts, mk, name in ((self.folds, "v", "fold"), (self.period_doublings, "s", "period doubling"),
                                  (self.hopf, "o", "Hopf point")):
                if pts:
                    ax.plot([xp(p.parameter) for p in pts], [p.amplitude for p in pts], mk, mfc="none", mec=color,
                            ms=6, label=f"{name} ({label})" if label else name)
        shown = [k for k in ("V", "k", "e", "c_psi", "K", "delta", "alpha_sl")
                 if k != self.name and k in self.params and np.ndim(self.params[k]) == 0]
        key = getattr(self.model, "key", "the model")
        if units is None:
            ax.set_xlabel(f"{self.name} (non-dimensional group of (6.10))")
            fixed = ", ".join(f"{k} = {float(self.params[k]):.4g}" for k in shown)
        else:
            ax.set_xlabel(units.label(self.name))
            fixed = ", ".join(f"{k} = {float(units.physical(k, self.params[k])):.4g} {units.unit(k)}" for k in shown)
        if new:
            ax.set_title(f"limit cycles of {key}" + (f": {fixed}" if fixed else ""), fontsize=9)
            ax.legend(fontsize=7)
        ax.set_ylabel(r"limit amplitude $\psi_o$ [rad]")
        return ax


def _nontrivial(mult):
    mult = np.asarray(mult)
    return np.delete(mult, np.argmin(np.abs(mult - 1))) if len(mult) else mult


@functools.lru_cache(maxsize=None)
def _functions(tyre_model: str, ch: str, friction: bool, rtol: float):
    """(flow + its sensitivities to psi(0), alpha'(0), mu; right-hand side; linearisation at x = 0) as casadi
    Functions, built once per structure.

    Only three forward-sensitivity directions are integrated: ``d x(T)/dT = f(x(T))`` and the monodromy
    column of psi'(0) follows from ``M f(x0) = f(x(T))`` (exact for an autonomous flow; ``f_0(x0) = psi'(0) = 0``).
    Without friction the equations are not stiff (Adams, functional iteration); the regularised friction
    law is (BDF, Newton).
    """
    x, q, rhs = ode(tyre_model, ch, friction)
    opts = {"abstol": 0.1 * rtol, "reltol": rtol, "max_num_steps": 50000, "show_eval_warnings": False,
            "verbose": False, "print_stats": False, "disable_internal_warnings": True}
    if not friction:
        opts.update(linear_multistep_method="adams", nonlinear_solver_iteration="functional")
    flow = ca.integrator("cycle_flow", "cvodes", {"x": x, "p": q, "ode": rhs}, 0.0, 1.0, opts)
    n = q.shape[0] - 1
    a, b, T, mu = (ca.MX.sym(s) for s in ("psi0", "alpha0", "T", "mu"))
    par0 = ca.MX.sym("par0", n)
    dpar = ca.MX.sym("dpar", n)
    xT = flow(x0=ca.vertcat(a, 0, b), p=ca.vertcat(T, par0 + mu * dpar))["xf"]
    F = ca.Function("cycle_shoot", [a, b, T, mu, par0, dpar], [xT, ca.jacobian(xT, ca.vertcat(a, b, mu))])
    P = ca.Function("cycle_flow", [a, b, T, mu, par0, dpar], [xT])
    f = ca.Function("cycle_rhs", [x, q], [rhs])
    lin = ca.Function("cycle_lin", [x, q], [ca.jacobian(rhs, x)])
    return F, P, f, lin


class _Shooting:
    """The shooting problem of one continuation: ``par(mu) = par_lo + (mu - lo) dpar`` (the groups are affine
    in every parameter)."""

    def __init__(self, model, name, lo, hi, params, epsilon, rtol=RTOL):
        self.model, self.name, self.lo, self.hi, self.epsilon = model, name, lo, hi, epsilon
        self.params = params
        splits = [split_parameters(model, {**params, name: v}) for v in (lo, 0.5 * (lo + hi), hi)]
        _, alpha_sl, K, delta, ch = splits[0]
        if any(s.delta for s in splits):
            raise ValueError("continue_cycles needs a smooth system: play (delta > 0) is not supported "
                             "(use limit_cycles or simulate)")
        self.tyre = "nonlinear" if alpha_sl is not None else "linear"
        self.friction = any(s.K > 0 for s in splits) or name == "K"
        if self.tyre == "linear" and not self.friction:
            raise ValueError(_LINEAR_ONLY)
        self.characteristic = ch
        vecs = [parameter_vector(model, s.linear, s.alpha_sl, s.K, epsilon) for s in splits]
        self.par_lo = vecs[0]
        self.dpar = (vecs[2] - vecs[0]) / (hi - lo)
        if not np.any(self.dpar):
            raise ValueError(f"parameter {name!r} does not enter the equations of motion of {model.key!r}")
        if not np.allclose(vecs[1], 0.5 * (vecs[0] + vecs[2]), rtol=1e-12, atol=1e-14):
            raise ValueError(f"parameter {name!r} enters the equations non-affinely; not supported")
        self.F, self.P, self.f, self.lin = _functions(self.tyre, ch, self.friction, rtol)
        self.evaluations = 0
        self.flows = 0

    def residual(self, z):
        """G = Phi(x0, T) - x0 only (no sensitivities, ~1/5 of :meth:`evaluate`), or None."""
        self.flows += 1
        try:
            with QuietSolver():
                xT = np.array(self.P(z[0], z[1], z[2], z[3] - self.lo, self.par_lo, self.dpar)).ravel()
        except RuntimeError:
            return None
        return xT - np.array([z[0], 0.0, z[1]]) if np.all(np.isfinite(xT)) else None

    def par(self, mu):
        return self.par_lo + (mu - self.lo) * self.dpar

    def evaluate(self, z):
        """(G, Jz (3 x 4), monodromy) at z = (psi0, alpha0, T, mu), or None where the integrator fails."""
        self.evaluations += 1
        try:
            with QuietSolver():
                xT, J = self.F(z[0], z[1], z[2], z[3] - self.lo, self.par_lo, self.dpar)
        except RuntimeError:
            return None
        xT, J = np.array(xT).ravel(), np.array(J)
        if not (np.all(np.isfinite(xT)) and np.all(np.isfinite(J))):
            return None
        x0 = np.array([z[0], 0.0, z[1]])
        q = np.concatenate([[1.0], self.par(z[3])])
        f0, fT = (np.array(self.f(v, q)).ravel() for v in (x0, xT))
        if f0[1] == 0:
            return None
        M = np.column_stack([J[:, 0], (fT - f0[2] * J[:, 1]) / f0[1], J[:, 1]])
        G = xT - x0
        Jz = np.column_stack([J[:, 0] - [1, 0, 0], J[:, 1] - [0, 0, 1], fT, J[:, 2]])
        return G, Jz, M

    def speed(self, mu):
        """V at mu: the time period (6.10) is the path period / V."""
        return float(self.par(mu)[0])

    def jacobian0(self, mu):
        """d f / d x at x = 0 (the linearised equations, path domain)."""
        q = np.concatenate([[1.0], self.par(mu)])
        return np.array(self.lin(np.zeros(3), q))


def _tol(z):
    """Residual tolerance: relative to the yaw amplitude (near a Hopf point the amplitude is sensitive)."""
    return _TOL_G * max(abs(z[0]), 1e-4)


def _tol_step(z):
    """Newton-step tolerance (scaled): relative to the yaw amplitude below 0.1 rad."""
    return _TOL_STEP * min(1.0, max(abs(z[0]) / _AMPLITUDE_SCALE, 1e-3))


def _chord(sh, zp, S, tau, J0):
    """Chord iterations (the Jacobian J0 of the previous point, residuals without sensitivities) from zp on the
    arclength row; the converged z or None."""
    A = np.vstack([J0, tau / S])
    try:
        lu = np.linalg.inv(A)
    except np.linalg.LinAlgError:
        return None
    z = np.array(zp, float)
    prev = math.inf
    for _ in range(MAX_CHORD):
        G = sh.residual(z)
        if G is None:
            return None
        dz = -lu @ np.concatenate([G, [float(tau @ ((z - zp) / S))]])
        size = float(np.max(np.abs(dz / S)))
        if not np.isfinite(size) or size > 0.5 * prev:      # not contracting: leave it to Newton
            return None
        z = z + dz
        prev = size
        if np.max(np.abs(G)) < _tol(z) and size < _tol_step(z):
            return z
    return None


def _correct(sh, zp, S, tau=None, fix=None, J0=None):
    """Corrector from zp: arclength row ``tau . (z - zp)/S = 0`` or ``z[fix[0]] = fix[1]``; with ``J0`` (the
    previous point's Jacobian) chord iterations first, then one evaluation with sensitivities at the result.

    Returns (z, Jz, monodromy, iterations) or None."""
    z = np.array(zp, float)
    if J0 is not None and fix is None:
        zc = _chord(sh, zp, S, tau, J0)
        if zc is not None:
            r = sh.evaluate(zc)
            if r is not None and np.max(np.abs(r[0])) < _tol(zc):
                return zc, r[1], r[2], 1
        # chord failed: full Newton from the predictor
    for it in range(1, MAX_NEWTON + 1):
        r = sh.evaluate(z)
        if r is None:
            return None
        G, Jz, M = r
        if fix is None:
            row, rr = tau / S, float(tau @ ((z - zp) / S))
        else:
            row = np.zeros(4)
            row[fix[0]] = 1.0
            rr = z[fix[0]] - fix[1]
        A = np.vstack([Jz, row])
        try:
            dz = np.linalg.solve(A, -np.concatenate([G, [rr]]))
        except np.linalg.LinAlgError:
            return None
        if not np.all(np.isfinite(dz)):
            return None
        z = z + dz
        if z[2] <= 0 or np.max(np.abs(dz / S)) > 10:
            return None
        if np.max(np.abs(G)) < _tol(z) and np.max(np.abs(dz / S)) < _tol_step(z):
            return z, Jz, M, it      # the last step is below the tolerance: Jacobian and monodromy of z - dz
    return None


def _tangent(Jz, S, orientation):
    """Unit tangent in scaled variables (null vector of Jz S) with ``sign det [Jz S; t] = orientation`` (a sign
    kept through folds; 0: unoriented)."""
    Js = Jz * S
    _, _, vt = np.linalg.svd(Js)
    t = vt[-1]
    if orientation and np.linalg.det(np.vstack([Js, t])) * orientation < 0:
        t = -t
    return t


def _orientation(Jz, S, t):
    """The sign of ``det [Jz S; t]``."""
    return float(np.sign(np.linalg.det(np.vstack([Jz * S, t]))))


def _hopf_points(sh, n=81):
    """Parameter values in [lo, hi] where a complex pair of the linearisation crosses the imaginary axis,
    with the frequency and the eigenvectors there."""
    def g(mu):
        ev = np.linalg.eigvals(sh.jacobian0(float(mu)))
        cx = ev[np.abs(ev.imag) > 1e-12]
        return float(np.max(cx.real)) if len(cx) else math.nan
    mus = np.linspace(sh.lo, sh.hi, n)
    vals = np.array([g(m) for m in mus])
    out = []
    for i in np.nonzero(np.isfinite(vals[:-1]) & np.isfinite(vals[1:]) & (np.sign(vals[:-1]) * np.sign(vals[1:]) < 0))[0]:
        mu = float(illinois(lambda x: np.array([g(v) for v in x]), mus[i:i + 1], mus[i + 1:i + 2], vals[i:i + 1],
                            vals[i + 1:i + 2], iters=MAX_REFINE, rtol=1e-14)[0])
        ev, vec = np.linalg.eig(sh.jacobian0(mu))
        j = int(np.argmax(np.where(ev.imag > 1e-12, -np.abs(ev.real), -np.inf)))
        v = vec[:, j] / vec[0, j]
        out.append((mu, float(ev[j].imag), v, ev, float(np.sign(vals[i + 1] - vals[i]))))
    return out


@dataclass
class _Point:
    z: np.ndarray
    tau: np.ndarray
    M: np.ndarray
    kind: str = ""
    sign: float = 0.0       # orientation of the tangent: sign det [J S; tau]
    J: Optional[np.ndarray] = None


def _mults(M):
    return np.linalg.eigvals(M)


def _pd_test(M):
    return float(np.linalg.det(M + np.eye(3)))


def _refine(sh, a, h, S, fun):
    """Zero of ``fun(point)`` along the arc from point a (step h in scaled arclength); the refined _Point."""
    cache = {}

    def at(s):
        s = float(s)
        if s not in cache:
            r = _correct(sh, a.z + s * S * a.tau, S, tau=a.tau, J0=a.J)
            if r is None:
                cache[s] = None
            else:
                z, Jz, M, _ = r
                cache[s] = _Point(z, _tangent(Jz, S, a.sign), M, sign=a.sign)
        return cache[s]

    def f(arr):
        out = []
        for s in arr:
            p = at(s)
            out.append(math.nan if p is None else fun(p))
        return np.array(out)
    f0, f1 = fun(a), f([h])[0]
    if not (np.isfinite(f1) and f0 * f1 < 0):
        return None
    s = illinois(f, np.array([0.0]), np.array([h]), np.array([f0]), np.array([f1]), iters=MAX_REFINE, rtol=1e-9)[0]
    return at(s)


def _run(sh, start, S, direction, max_steps, h0, h_max, amp_min):
    """Continue from ``start`` (a _Point) along ``direction * start.tau``; (points, status)."""
    pts = [_Point(start.z, direction * start.tau, start.M, sign=direction * start.sign, J=start.J)]
    h = h0
    status = f"max_steps = {max_steps} reached"
    for _ in range(max_steps):
        a = pts[-1]
        r = _correct(sh, a.z + h * S * a.tau, S, tau=a.tau, J0=a.J)
        ok = r is not None
        if ok:
            z, Jz, M, its = r
            t = _tangent(Jz, S, a.sign)
            ok = float(t @ a.tau) > 0.9 and np.max(np.abs((z - a.z) / S)) < 2.5 * h
        if not ok:
            h *= 0.5
            if h < 1e-7:
                status = "step size underflow (corrector fails)"
                break
            continue
        b = _Point(z, t, M, sign=a.sign, J=Jz)
        # leaving the parameter range: the end point on the boundary
        if not (sh.lo <= z[3] <= sh.hi):
            bound = sh.hi if z[3] > sh.hi else sh.lo
            f = (bound - a.z[3]) / (z[3] - a.z[3])
            r = _correct(sh, a.z + f * (z - a.z), S, fix=(3, bound))
            if r is not None:
                pts.append(_Point(r[0], _tangent(r[1], S, a.sign), r[2], sign=a.sign))
            status = f"reached {sh.name} = {bound:g}"
            break
        # special points between a and b
        for kind, fun in (("fold", lambda p: p.tau[3]), ("period_doubling", lambda p: _pd_test(p.M))):
            if fun(a) * fun(b) < 0:
                p = _refine(sh, a, h, S, fun)
                if p is not None and np.max(np.abs((p.z - a.z) / S)) < np.max(np.abs((b.z - a.z) / S)):
                    p.kind = kind
                    pts.append(p)
        pts.append(b)
        back = np.max(np.abs((z - start.z) / S))
        if len(pts) > 4 and back < h and float(t @ pts[0].tau) > 0.9:
            pts.append(_Point(start.z, pts[0].tau, start.M, sign=a.sign, J=start.J))
            status = CLOSED
            break
        if abs(z[0]) < amp_min:
            status = "returned to the trivial solution (amplitude -> 0)"
            break
        if sh.friction and abs(z[0]) * 2 * math.pi / z[2] < 3 * sh.epsilon:
            status = "yaw-rate amplitude below 3 epsilon (the regularised friction law is no longer dry friction)"
            break
        if abs(z[0]) > math.pi / 2:
            status = "amplitude beyond pi/2 rad"
            break
        if z[2] / sh.speed(z[3]) > 8 * start.z[2] / sh.speed(start.z[3]):
            status = "period beyond 8 x its start value (the cycle approaches equilibria: period -> infinity)"
            break
        h = min(h_max, h * 1.6) if its <= 3 else (h * 0.6 if its >= 6 else h)
    return pts, status


#: the status of a branch that returned to its start (a closed curve, an isola of cycles)
CLOSED = "closed branch (returned to its start: an isola of cycles)"


# the linear equations have no isolated cycle (at a Hopf point a continuum of periodic orbits of every amplitude,
# elsewhere none): a 'branch' would be noise of the shooting, where limit_cycles rightly finds none
_LINEAR_ONLY = ("cycles need a non-linear element: give alpha_sl (tyre characteristic) and/or K > 0 (dry "
                "friction); the linear model has no limit cycles")


def _refuse_linear(params, continued) -> None:
    """``ValueError`` when no non-linear element is given nor continued (a bad K is left to the validation)."""
    if set(continued) & {"alpha_sl", "K"} or params.get("alpha_sl") is not None:
        return
    K = params.get("K", 0.0)
    if isinstance(K, (int, float, np.integer, np.floating)) and not isinstance(K, bool) and not K > 0:
        raise ValueError(_LINEAR_ONLY)


def _check_parameter(model, parameter):
    if isinstance(parameter, (str, bytes)) or not hasattr(parameter, "__len__") or len(parameter) != 3:
        raise TypeError(f"parameter must be a tuple (name, lo, hi), got {parameter!r}")
    name, lo, hi = parameter
    allowed = tuple(n for n in model.parameter_specs if n != "C_gyr") + NONLINEAR_PARAMETERS
    if not isinstance(name, str) or name not in allowed:
        raise ValueError(f"parameter name must be one of {', '.join(allowed)}, got {name!r}")
    lo = real("parameter lo", lo, what=f"lower end of the range of {name!r}")
    hi = real("parameter hi", hi, what=f"upper end of the range of {name!r}")
    if not lo < hi:
        raise ValueError(f"parameter range must satisfy lo < hi, got ({lo!r}, {hi!r})")
    return name, lo, hi


def continue_cycles(model, parameter, start=None, epsilon=None, max_steps=400, step=0.1, max_step=0.5,
                    rtol=None, method="tanh", **params) -> CycleBranch:
    """Follow a branch of limit cycles through folds by pseudo-arclength continuation of shooting solutions.

    See the module docstring for the method.  Starting at a Hopf point the branch begins with the Hopf point
    itself (amplitude 0, multipliers ``exp(lambda T)`` of the linearisation); it ends where it leaves the
    parameter range (a point exactly on the boundary), returns to the trivial solution (another Hopf point),
    returns to its start (a closed branch, an isola: ``status`` says so), or after ``max_steps`` steps.

    Parameters
    ----------
    model : Model
        ``ss.model("trailing_wheel")``.
    parameter : (str, float, float)
        The continuation parameter and its range, e.g. ``("k", 0.0, 0.3)``: a linear parameter of the model
        (not C_gyr) or ``"alpha_sl"``, ``"K"``.
    start : None, float, PeriodicOrbit or LimitCycle
        None: the first Hopf point of the linearised equations in the range (``ValueError`` if there is none,
        e.g. with dry friction, whose regularised law makes the centre linearly stable).  A float: a value in
        the range; the largest harmonic-balance cycle there, shot; on a range end the branch goes inward,
        inside it both ways.  A cycle: its parameter value is ``start.value`` (a PeriodicOrbit from
        :func:`~shimmy_sym.nonlinear.continue_orbits`) or ``params[name]``.
    epsilon : float, optional
        Regularisation of the dry friction ``K tanh(psi'/epsilon)`` (default 1e-4; ``method="tanh"`` only), in
        :data:`~shimmy_sym.nonlinear.simulation.EPSILON_RANGE`.  With friction a branch stops where the yaw-rate
        amplitude ``omega psi_o`` falls below ``3 epsilon`` (there the law is a viscous damper, not dry
        friction; with epsilon = 1e-3 the unstable branch of Fig. 6.26 folds back there, an artefact).
    max_steps : int
        Most steps per direction, 1 ... :data:`MAX_STEPS`.
    step, max_step : float
        First and largest step in scaled arclength (amplitude per 0.1 rad, period per its start value,
        parameter per the range), 1e-4 ... 1.
    rtol : float, optional
        Relative tolerance of the integrator (absolute: rtol/10; hybrid: LSODA, absolute rtol/1000), in
        :data:`RTOL_RANGE`; default :data:`RTOL` (tanh), :data:`HYBRID_RTOL` (hybrid).  The tanh default 1e-11
        (periodic_orbit's) gives amplitudes to ~1e-5 relative next to a Hopf point (psi_o = 0.002, where the
        amplitude is ill-conditioned) and ~1e-6 elsewhere; 1e-9 to 1e-4 and 1e-6, and is not faster (the
        corrector meets the integrator's noise; benchmarks/bench_cycles.py).
    method : {"tanh", "hybrid"}
        ``"tanh"`` (default): smooth shooting on the regularised law (CVODES sensitivities, above).
        ``"hybrid"``: event-segmented shooting with exact stick/slip and gap switching - fixed points of the
        event simulation's return map on ``psi = 0, psi' > 0`` (:mod:`shimmy_sym.nonlinear.hybrid`; Jacobian
        and Floquet multipliers by finite differences of the map); needs dry friction ``K > 0``, allows play
        ``delta > 0``, and a ``start`` value or LimitCycle (the exact law has no Hopf point); no ``epsilon``,
        no period doublings or Hopf points on the branch.
    **params
        The other linear and non-linear parameters (``V`` required unless continued): ``alpha_sl``,
        ``K``, ``characteristic``; ``delta`` (play) must be 0 with ``method="tanh"``.

    Returns
    -------
    CycleBranch

    Raises
    ------
    TypeError, ValueError
        Wrong types or values (naming the argument), play, no Hopf point in the range for ``start=None``,
        the continued parameter also given in ``params`` (except with a cycle as ``start``).
    RuntimeError
        The first cycle could not be computed.
    """
    require_model(model)
    name, lo, hi = _check_parameter(model, parameter)
    method = choice("method", method, ("tanh", "hybrid"))
    if method == "hybrid" and epsilon is not None:
        raise ValueError("epsilon is the regularisation of method='tanh'; method='hybrid' uses the exact "
                         "stick/slip law: drop epsilon")
    epsilon = real("epsilon", 1e-4 if epsilon is None else epsilon, lo=EPSILON_RANGE[0], hi=EPSILON_RANGE[1],
                   what="regularisation of the tanh friction law [rad per a_o]")
    max_steps = count("max_steps", max_steps, lo=1, hi=MAX_STEPS, what="continuation steps per direction")
    step = real("step", step, lo=1e-4, hi=1.0, what="first step in scaled arclength")
    max_step = real("max_step", max_step, lo=step, hi=1.0, what="largest step in scaled arclength (>= step)")
    rtol = real("rtol", (RTOL if method == "tanh" else HYBRID_RTOL) if rtol is None else rtol, lo=RTOL_RANGE[0],
                hi=RTOL_RANGE[1], what="relative integrator tolerance")
    if method == "hybrid":
        return _continue_hybrid(model, name, lo, hi, start, params, max_steps, step, max_step, rtol)
    value_given = params.pop(name, None)
    if value_given is not None and not isinstance(start, (PeriodicOrbit, LimitCycle)):
        raise ValueError(f"parameter {name!r} is continued over [{lo:g}, {hi:g}]; do not also pass {name}= "
                         "(only with a cycle as start, to say where it was computed)")
    if name == "alpha_sl" and lo <= 0:
        raise ValueError(f"parameter range of 'alpha_sl' must be positive, got ({lo!r}, {hi!r})")
    sh = _Shooting(model, name, lo, hi, params, epsilon, rtol)
    hopf_all = _hopf_points(sh)
    amp_min = 2e-4
    hopf_pts = []
    if start is None:
        if not hopf_all:
            raise ValueError(f"no Hopf point of the linearised equations for {name} in [{lo:g}, {hi:g}]"
                             + (" (the regularised dry friction makes the centre linearly stable)" if sh.friction
                                else "") + "; give start= (a parameter value or a cycle)")
        mu, w, v, ev, _ = hopf_all[0]
        T = 2 * math.pi / w
        S = np.array([_AMPLITUDE_SCALE, _AMPLITUDE_SCALE, T, hi - lo])
        eps = 2e-3
        r = _correct(sh, np.array([eps, eps * v[2].real, T, mu]), S, fix=(0, eps))
        if r is None:
            raise RuntimeError(f"no small cycle near the Hopf point {name} = {mu:.6g}")
        t = _tangent(r[1], S, 0)
        t = t if t[0] > 0 else -t
        first = _Point(r[0], t, r[2], sign=_orientation(r[1], S, t), J=r[1])
        hopf_pts.append(_Point(np.array([0.0, 0.0, T, mu]), t, np.diag(np.exp(ev * T)), "hopf"))
        directions = (1,)
    else:
        first, S, directions = _start_cycle(model, sh, start, value_given, lo, hi, name, params, epsilon)
    sides = []
    statuses = []
    for d in directions:
        pts, status = _run(sh, first, S, d, max_steps, step, max_step, amp_min)
        sides.append(pts)
        statuses.append(status)
        if status == CLOSED:
            break
    if len(sides) == 2:
        pts = sides[1][::-1][:-1] + sides[0]
    else:
        pts = hopf_pts + sides[0]
    if pts[-1].kind != "hopf" and abs(pts[-1].z[0]) < amp_min and hopf_all:
        mu_end = min(hopf_all, key=lambda hp: abs(hp[0] - pts[-1].z[3]))
        T = 2 * math.pi / mu_end[1]
        pts.append(_Point(np.array([0.0, 0.0, T, mu_end[0]]), pts[-1].tau, np.diag(np.exp(mu_end[3] * T)), "hopf"))
    return _branch(sh, pts, "; ".join(statuses), params, model, epsilon)


def _continue_hybrid(model, name, lo, hi, start, params, max_steps, step, max_step, rtol):
    """continue_cycles(method="hybrid"): the branch of :func:`shimmy_sym.nonlinear.hybrid.continue_hybrid`."""
    if start is None:
        raise ValueError("method='hybrid' needs start= (a parameter value or a LimitCycle): the exact dry-friction "
                         "law has no Hopf point to start from (the friction holds the centre)")
    if isinstance(start, LimitCycle):
        if name not in params:
            raise ValueError(f"start cycle: give {name}= (the value at which it was computed)")
        real(name, params[name], lo=lo, hi=hi, what=f"value of the start cycle within [{lo:g}, {hi:g}]")
    elif isinstance(start, (int, float)) and not isinstance(start, bool):
        if name in params:
            raise ValueError(f"parameter {name!r} is continued over [{lo:g}, {hi:g}]; do not also pass {name}=")
        start = real("start", start, lo=lo, hi=hi, what=f"start value of {name!r} within [{lo:g}, {hi:g}]")
    else:
        raise TypeError(f"start must be a parameter value or a LimitCycle with method='hybrid', got "
                        f"{type(start).__name__}")
    d = continue_hybrid(model, name, lo, hi, start, params, max_steps, step, max_step, rtol)
    mult = d.multipliers
    stable = np.array([bool(np.all(np.abs(_nontrivial(m)) < 1)) for m in mult])
    folds = [CyclePoint("fold", float(d.parameter[i]), float(d.amplitude[i]), float(d.period[i]), mult[i], i)
             for i in d.folds]
    rest = {k: v for k, v in params.items() if k != name}
    return CycleBranch(name=name, parameter=d.parameter, amplitude=d.amplitude, alpha0=d.section[:, 1].copy(),
                       period=d.period, multipliers=mult, stable=stable, folds=folds, period_doublings=[], hopf=[],
                       status=d.status, params=rest, epsilon=0.0, model=model, method="hybrid", section=d.section)


def _start_cycle(model, sh, start, value_given, lo, hi, name, params, epsilon):
    """The first point, scales and directions for a start value or cycle."""
    if isinstance(start, (PeriodicOrbit, LimitCycle)):
        value = start.value if isinstance(start, PeriodicOrbit) and start.value is not None else value_given
        if value is None:
            raise ValueError(f"start cycle: give {name}= (the value at which it was computed)")
        value = real(name, value, lo=lo, hi=hi, what=f"value of the start cycle within [{lo:g}, {hi:g}]")
        orbit = start if isinstance(start, PeriodicOrbit) else \
            periodic_orbit(model, guess=start, epsilon=epsilon, **{**params, name: value})
    elif isinstance(start, (int, float)) and not isinstance(start, bool):
        value = real("start", start, lo=lo, hi=hi, what=f"start value of {name!r} within [{lo:g}, {hi:g}]")
        orbit = periodic_orbit(model, epsilon=epsilon, **{**params, name: value})
    else:
        raise TypeError(f"start must be None, a parameter value, a PeriodicOrbit or a LimitCycle, got "
                        f"{type(start).__name__}")
    S = np.array([_AMPLITUDE_SCALE, _AMPLITUDE_SCALE, orbit.period, hi - lo])
    z0 = np.array([orbit.x0[0], orbit.alpha0, orbit.period, value])
    r = _correct(sh, z0, S, fix=(3, value))
    if r is None:
        raise RuntimeError(f"the start cycle at {name} = {value:g} did not converge")
    t = _tangent(r[1], S, 0)
    if value <= lo:
        t = t if t[3] > 0 else -t
        directions = (1,)
    elif value >= hi:
        t = t if t[3] < 0 else -t
        directions = (1,)
    else:
        t = t if t[3] > 0 else -t
        directions = (1, -1)
    return _Point(r[0], t, r[2], sign=_orientation(r[1], S, t), J=r[1]), S, directions


def _branch(sh, pts, status, params, model, epsilon):
    Z = np.array([p.z for p in pts])
    mult = np.array([_mults(p.M) for p in pts])
    stable = np.array([bool(np.all(np.abs(_nontrivial(m)) < 1)) for m in mult])
    for i, p in enumerate(pts):          # a Hopf point takes the stability of the cycles next to it
        if p.kind == "hopf":
            stable[i] = stable[i + 1] if i + 1 < len(pts) else stable[i - 1]
    special = {"fold": [], "period_doubling": [], "hopf": []}
    for i, p in enumerate(pts):
        if p.kind:
            special[p.kind].append(CyclePoint(p.kind, float(p.z[3]), float(abs(p.z[0])), float(p.z[2]), mult[i], i))
    return CycleBranch(name=sh.name, parameter=Z[:, 3].copy(), amplitude=np.abs(Z[:, 0]), alpha0=Z[:, 1] * np.sign(
        np.where(Z[:, 0] == 0, 1.0, Z[:, 0])), period=Z[:, 2].copy(), multipliers=mult, stable=stable,
        folds=special["fold"], period_doublings=special["period_doubling"], hopf=special["hopf"], status=status,
        params=dict(params), epsilon=epsilon, model=model)


def harmonic_balance_folds(model, parameter, n=41, **params) -> list:
    """Folds of the harmonic-balance cycles in one parameter: ``H_2 = 0`` and ``dH_2/dpsi_o = 0``.

    Where the number of cycles of :func:`~shimmy_sym.nonlinear.limit_cycles` changes by two between
    neighbouring values of a grid, the extremum of ``H_2`` in psi_o between the merging pair is found
    (bounded scalar minimisation in log psi_o) and its value's zero in the parameter refined (Illinois).

    Parameters
    ----------
    model : Model
        ``ss.model("trailing_wheel")``.
    parameter : (str, float, float)
        Name and range.
    n : int
        Grid values, 3 ... 1000.
    **params
        The other parameters.

    Returns
    -------
    list of (float, float)
        (parameter value, amplitude psi_o) per fold.
    """
    from scipy.optimize import minimize_scalar
    require_model(model)
    name, lo, hi = _check_parameter(model, parameter)
    n = count("n", n, lo=3, hi=1000, what="grid values")
    grid = np.linspace(lo, hi, n)
    cyc = [limit_cycles(model, **{**params, name: float(v)}) for v in grid]
    out = []
    for i in range(n - 1):
        A, B = cyc[i], cyc[i + 1]
        if abs(len(A) - len(B)) != 2:
            continue
        more, v_more, v_less = (A, grid[i], grid[i + 1]) if len(A) > len(B) else (B, grid[i + 1], grid[i])
        amps = [c.psi_amplitude for c in more]
        less = [c.psi_amplitude for c in (B if more is A else A)]
        j = min(range(len(amps) - 1), key=lambda j: sum(min((abs(x - y) for y in less), default=0)
                                                         for x in np.delete(amps, [j, j + 1])))
        lo_u, hi_u = math.log(amps[j]) - 0.7, math.log(amps[j + 1]) + 0.7

        def extremum(v):
            p, asl, K, delta, ch = split_parameters(model, {**params, name: float(v)})
            # H_2 rises through a stable cycle (dH_2/dpsi_o > 0): between a smaller stable and a larger unstable
            # cycle H_2 > 0 (its maximum), between a smaller unstable and a larger stable one H_2 < 0 (its
            # minimum); the extremum, signed to be > 0 while both exist, passes through 0 at the fold
            sgn = 1.0 if more[j].stable else -1.0

            def h(u):
                val = harmonic_balance_H2(model, p, asl, K, delta, ch, np.array([math.exp(u)]))[0][0]
                return -sgn * val if np.isfinite(val) else 1e300
            res = minimize_scalar(h, bounds=(lo_u, hi_u), method="bounded", options={"xatol": 1e-10, "maxiter": 200})
            return -res.fun, math.exp(res.x)

        f = np.vectorize(lambda v: extremum(v)[0])
        fa, fb = f(v_more), f(v_less)
        if not fa * fb < 0:
            continue
        v = float(illinois(lambda x: f(x), np.array([v_more]), np.array([v_less]), np.array([fa]), np.array([fb]),
                           iters=MAX_REFINE, rtol=1e-12)[0])
        out.append((v, extremum(v)[1]))
    return out


# ----------------------------------------------------------------------------- folds of cycles in two parameters
#: most points of one fold curve (per direction)
MAX_FOLD_POINTS = 500


@dataclass(frozen=True, eq=False)
class FoldCurve:
    """A curve of folds of cycles in two parameters (:func:`cycle_folds`).

    Attributes
    ----------
    x, y : ndarray
        The two parameters along the curve.
    amplitude, period : ndarray
        Yaw amplitude psi_o [rad] and period T [a_o] of the cycle at the fold.
    status : str
        Why each end stopped.
    """

    x: np.ndarray
    y: np.ndarray
    amplitude: np.ndarray
    period: np.ndarray
    status: str

    def __len__(self):
        return len(self.x)


@dataclass(frozen=True, eq=False)
class CycleFolds:
    """Fold-of-cycles curves in two parameters: the boundary of the region where a stable large cycle and the
    unstable (separatrix) cycle exist together (:func:`cycle_folds`).

    Attributes
    ----------
    x_name, y_name : str
        The two parameters.
    curves : list of FoldCurve
        One per fold followed.
    seed : CycleBranch
        The branch in x (at the seed value of y) whose folds were followed.
    params : dict
        The other parameters.
    epsilon : float
        Friction regularisation.
    model : Model
        The model.
    """

    x_name: str
    y_name: str
    curves: list
    seed: CycleBranch
    params: dict
    epsilon: float = 1e-4
    model: object = field(default=None, repr=False)

    def separatrix(self, x, y) -> Optional[float]:
        """Amplitude [rad] of the smallest unstable cycle at (x, y) (harmonic balance refined by shooting), or
        None where there is none.

        Parameters
        ----------
        x, y : float
            Values of the two parameters.
        """
        p = {**self.params, self.x_name: real(self.x_name, x), self.y_name: real(self.y_name, y)}
        for c in limit_cycles(self.model, **p):
            if not c.stable:
                try:
                    return periodic_orbit(self.model, guess=c, epsilon=self.epsilon, **p).psi_amplitude
                except RuntimeError:
                    return c.psi_amplitude
        return None

    def plot(self, ax=None, color="C3", label="fold of cycles"):
        """The fold curves in the (x, y) plane.

        Parameters
        ----------
        ax : matplotlib Axes, optional
        color : str
        label : str

        Returns
        -------
        matplotlib Axes
        """
        if ax is None:
            import matplotlib.pyplot as plt
            _, ax = plt.subplots(figsize=(6, 4))
        units = getattr(self, "units", None)          # computed in physical units (shimmy_sym.si): drawn in them
        for i, c in enumerate(self.curves):
            x, y = (c.x, c.y) if units is None else (units.physical(self.x_name, c.x), units.physical(self.y_name, c.y))
            ax.plot(x, y, color=color, lw=1.3, ls="-.", label=label if i == 0 else None)
        ax.set_xlabel(self.x_name if units is None else units.label(self.x_name))
        ax.set_ylabel(self.y_name if units is None else units.label(self.y_name))
        return ax


class _TwoShooting:
    """The shooting problem with a second parameter y: ``par = par_x(mu_x) + (y - y_lo) dpar_y`` (affine)."""

    def __init__(self, model, x, y, params, epsilon, rtol):
        (xn, xlo, xhi), (yn, ylo, yhi) = x, y
        self.sh = _Shooting(model, xn, xlo, xhi, {**params, yn: ylo}, epsilon, rtol)
        other = _Shooting(model, xn, xlo, xhi, {**params, yn: yhi}, epsilon, rtol)
        if (other.tyre, other.friction) != (self.sh.tyre, self.sh.friction):
            raise ValueError(f"the structure of the equations changes over {yn} in [{ylo:g}, {yhi:g}]")
        self.base = self.sh.par_lo.copy()
        self.dpy = (other.par_lo - self.base) / (yhi - ylo)
        if not np.allclose(other.dpar, self.sh.dpar, rtol=1e-12, atol=1e-14):
            raise ValueError(f"parameters {xn!r} and {yn!r} enter the equations together (not separably affine)")
        if not np.any(self.dpy):
            raise ValueError(f"parameter {yn!r} does not enter the equations of motion of {model.key!r}")
        self.ylo = ylo

    def _set(self, w):
        self.sh.par_lo = self.base + (w[4] - self.ylo) * self.dpy

    def evaluate(self, w):
        self._set(w)
        return self.sh.evaluate(w[:4])

    def residual(self, w):
        self._set(w)
        return self.sh.residual(w[:4])


def _fold_system(two, w, S):
    """(F (4,), J (4 x 5)) of G = 0 and det of the scaled (psi0, alpha0, T) Jacobian = 0, or None.  The y column of
    G and the gradient of the determinant by finite differences."""
    r = two.evaluate(w)
    if r is None:
        return None
    G, Jz, _ = r

    def det(jz):
        return float(np.linalg.det(jz[:, :3] * S[:3]))
    g = det(Jz)
    J = np.zeros((4, 5))
    J[:3, :4] = Jz
    hy = 1e-6 * S[4]
    Gy = two.residual(w + np.array([0, 0, 0, 0, hy]))
    if Gy is None:
        return None
    J[:3, 4] = (Gy - G) / hy
    for i in range(5):
        h = 1e-6 * S[i]
        r2 = two.evaluate(w + h * np.eye(5)[i])
        if r2 is None:
            return None
        J[3, i] = (det(r2[1]) - g) / h
    return np.concatenate([G, [g]]), J


def _fold_correct(two, wp, S, tau=None, fix=None):
    w = np.array(wp, float)
    for _ in range(MAX_NEWTON):
        r = _fold_system(two, w, S)
        if r is None:
            return None
        F, J = r
        if fix is None:
            row, rr = tau / S, float(tau @ ((w - wp) / S))
        else:
            row = np.zeros(5)
            row[fix[0]] = 1.0
            rr = w[fix[0]] - fix[1]
        try:
            dw = np.linalg.solve(np.vstack([J, row]), -np.concatenate([F, [rr]]))
        except np.linalg.LinAlgError:
            return None
        if not np.all(np.isfinite(dw)) or np.max(np.abs(dw / S)) > 1:
            return None
        w = w + dw
        if w[2] <= 0:
            return None
        if np.max(np.abs(F[:3])) < _tol(w) and np.max(np.abs(dw / S)) < _tol_step(w):
            return w, J
    return None


def _fold_tangent(J, S, prev):
    _, _, vt = np.linalg.svd(J * S)
    t = vt[-1]
    return -t if prev is not None and t @ prev < 0 else t


def _follow_fold(two, w0, J0, S, box, direction, max_points, h0=0.05, h_max=0.2):
    t = direction * _fold_tangent(J0, S, None)
    pts = [w0]
    tau = t
    h = h0
    status = f"max_points = {max_points} reached"
    (xlo, xhi), (ylo, yhi) = box
    for _ in range(4 * max_points):
        if len(pts) > max_points:
            break
        r = _fold_correct(two, pts[-1] + h * S * tau, S, tau=tau)
        ok = r is not None
        if ok:
            w, J = r
            tn = _fold_tangent(J, S, tau)
            ok = float(tn @ tau) > 0.9
        if not ok:
            h *= 0.5
            if h < 1e-5:
                status = "step size underflow (corrector fails)"
                break
            continue
        out = [(3, xlo if w[3] < xlo else xhi)] if not xlo <= w[3] <= xhi else []
        out += [(4, ylo if w[4] < ylo else yhi)] if not ylo <= w[4] <= yhi else []
        if out:
            i, bound = out[0]
            f = (bound - pts[-1][i]) / (w[i] - pts[-1][i])
            rb = _fold_correct(two, pts[-1] + f * (w - pts[-1]), S, fix=(i, bound))
            if rb is not None:
                pts.append(rb[0])
            status = "left the parameter box"
            break
        pts.append(w)
        tau = tn
        if abs(w[0]) < 2e-4:
            status = "fold amplitude -> 0 (the fold meets a Hopf point: a generalised Hopf point)"
            break
        if len(pts) > 4 and np.max(np.abs((w - pts[0]) / S)) < h:
            pts.append(pts[0])
            status = "closed curve"
            break
        h = min(h_max, 1.5 * h)
    return pts, status


def cycle_folds(model, x, y, epsilon=1e-4, max_points=60, rtol=RTOL, **params) -> CycleFolds:
    """Curves of folds of cycles in two parameters, continued from the folds of a branch in ``x``.

    A branch of cycles in x (:func:`continue_cycles` at the seed value of y) gives the folds; each is followed
    in (x, y) by pseudo-arclength continuation of the augmented shooting system: the periodicity conditions
    (3), and the fold condition ``det d(Phi - x0)/d(psi(0), alpha'(0), T) = 0`` (a second Floquet multiplier
    1), unknowns ``(psi(0), alpha'(0), T, x, y)``; the Jacobian row of the determinant and the y column by
    finite differences.  A curve ends on the box, where the fold's amplitude goes to zero (a generalised
    Hopf point: the Hopf bifurcation changes from sub- to supercritical), when it closes, or after
    ``max_points``.

    Parameters
    ----------
    model : Model
        ``ss.model("trailing_wheel")``.
    x, y : (str, float, float)
        The two parameters and their ranges.
    epsilon : float
        Friction regularisation (as :func:`continue_cycles`).
    max_points : int
        Most points per direction of a curve, 1 ... :data:`MAX_FOLD_POINTS`.
    rtol : float
        Integrator tolerance (as :func:`continue_cycles`).
    **params
        The other parameters; ``params[y_name]`` (optional, default the middle of its range) is the seed value
        of y.

    Returns
    -------
    CycleFolds

    Raises
    ------
    TypeError, ValueError
        Bad input (naming the argument), the same parameter twice, a seed branch without a fold.
    """
    require_model(model)
    xn, xlo, xhi = _check_parameter(model, x)
    yn, ylo, yhi = _check_parameter(model, y)
    if xn == yn:
        raise ValueError(f"x and y must be different parameters, got {xn!r} twice")
    if xn in params:
        raise ValueError(f"parameter {xn!r} is the x axis; do not also pass {xn}=")
    max_points = count("max_points", max_points, lo=1, hi=MAX_FOLD_POINTS, what="points per direction of a fold curve")
    epsilon = real("epsilon", epsilon, lo=EPSILON_RANGE[0], hi=EPSILON_RANGE[1],
                   what="regularisation of the tanh friction law [rad per a_o]")
    rtol = real("rtol", rtol, lo=RTOL_RANGE[0], hi=RTOL_RANGE[1], what="relative integrator tolerance")
    _refuse_linear(params, (xn, yn))
    params = dict(params)
    y0 = real(yn, params.pop(yn, 0.5 * (ylo + yhi)), lo=ylo, hi=yhi, what=f"seed value of y within [{ylo:g}, {yhi:g}]")
    seed, errors = None, []
    for start in (None, xlo, xhi):
        try:
            seed = continue_cycles(model, (xn, xlo, xhi), start=start, epsilon=epsilon, rtol=rtol, **{**params, yn: y0})
        except (ValueError, RuntimeError) as exc:
            errors.append(str(exc))
            continue
        if seed.folds:
            break
    if seed is None or not seed.folds:
        raise ValueError(f"no fold of cycles on the branch in {xn} at {yn} = {y0:g}"
                         + (f" ({errors[-1]})" if errors and seed is None else ""))
    two = _TwoShooting(model, (xn, xlo, xhi), (yn, ylo, yhi), params, epsilon, rtol)
    curves, done = [], []
    for fold in seed.folds:
        if any(abs(fold.parameter - d) < 1e-6 * (xhi - xlo) for d in done):
            continue
        done.append(fold.parameter)
        i = fold.index
        w0 = np.array([seed.amplitude[i] * np.sign(seed.alpha0[i] or 1.0), seed.alpha0[i], seed.period[i],
                       fold.parameter, y0])
        w0[0] = abs(w0[0])
        S = np.array([_AMPLITUDE_SCALE, _AMPLITUDE_SCALE, fold.period, xhi - xlo, yhi - ylo])
        r = _fold_correct(two, w0, S, fix=(4, y0))
        if r is None:
            continue
        sides, statuses = [], []
        for d in (1, -1):
            pts, st = _follow_fold(two, r[0], r[1], S, ((xlo, xhi), (ylo, yhi)), d, max_points)
            sides.append(pts)
            statuses.append(st)
            if st == "closed curve":
                break
        pts = sides[1][::-1][:-1] + sides[0] if len(sides) == 2 else sides[0]
        W = np.array(pts)
        curves.append(FoldCurve(x=W[:, 3].copy(), y=W[:, 4].copy(), amplitude=np.abs(W[:, 0]), period=W[:, 2].copy(),
                                status="; ".join(statuses)))
    return CycleFolds(x_name=xn, y_name=yn, curves=curves, seed=seed, params={**params}, epsilon=epsilon, model=model)
