"""Branches of limit cycles of the trailing wheel with exact dry friction and play: event-segmented (hybrid)
shooting, the engine of ``continue_cycles(..., method="hybrid")``.

A periodic orbit is a fixed point of the return map :class:`~shimmy_sym.nonlinear.simulation.EventReturnMap`
of the event-driven simulation (exact stick/slip and gap switching, :func:`~shimmy_sym.nonlinear.simulate`
with ``friction="event"``) on the section ``psi = 0``, ``psi' > 0``.  That section is chosen away from the
switching surfaces: the section ``psi' = 0`` at the largest yaw angle would be the stick/slip surface itself,
where the wheel may stick for a while and the map has a kink; at ``psi = 0`` the wheel moves, the events of
the period (stop, stick, break-away, contact) are transversal and the map is smooth in the section coordinates
``y = (psi', alpha')`` (sliding, the element in contact) or ``y = (psi', alpha', phi)`` (inside the play).

Unknowns ``w = (y, mu)``; equations ``P(y; mu) - y = 0`` and the pseudo-arclength condition
``tau . (w - w_pred) = 0`` (scaled variables).  The Jacobian is by forward finite differences of the map
(step ``1e-5`` of each variable's scale; a fresh one at every Newton iteration); the Floquet multipliers are
the eigenvalues of ``dP/dy`` (plus the trivial 1 of the phase).  Folds: the parameter component of the
tangent changes sign (refined along the arc by the Illinois method).  Every loop is bounded
(:data:`MAX_NEWTON`, :data:`MAX_REFINE`, the caller's ``max_steps``; a return of the map by
:data:`~shimmy_sym.nonlinear.simulation.MAX_SECTION_SWITCHES` switches).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

import numpy as np

from shimmy_sym.nonlinear.harmonic_balance import LimitCycle, limit_cycles
from shimmy_sym.nonlinear.parameters import split_parameters
from shimmy_sym.nonlinear.simulation import EventReturnMap
from shimmy_sym.numeric.roots import illinois

__all__ = ["HybridBranchData", "continue_hybrid", "MAX_NEWTON", "MAX_REFINE", "FD_STEP"]

#: most Newton iterations of one corrector
MAX_NEWTON = 10
#: most Illinois steps refining one fold
MAX_REFINE = 30
#: forward-difference step of the map's Jacobian, relative to each variable's scale
FD_STEP = 1e-5
_TOL_G = 1e-7          # residual of a converged point, relative to the section coordinates' scales
_TOL_STEP = 1e-6       # last Newton step (scaled, max norm)


@dataclass(frozen=True, eq=False)
class HybridBranchData:
    """Raw arrays of a hybrid branch (wrapped into a :class:`~shimmy_sym.nonlinear.CycleBranch` by
    :func:`~shimmy_sym.nonlinear.continue_cycles`).

    Attributes
    ----------
    parameter, amplitude, period : ndarray
        Per point: the parameter, half the peak-to-peak yaw angle [rad], the return distance T [a_o].
    section : ndarray
        Section coordinates per point, (psi', alpha', phi) at ``psi = 0`` upwards (phi = -delta in contact).
    multipliers : ndarray
        Floquet multipliers per point (the trivial 1 first).
    folds : list of int
        Indices of the refined folds.
    mode : str
        The element's mode on the section ("slide+" or "gap").
    status : str
        Why each end stopped.
    evaluations : int
        Return-map evaluations used.
    """

    parameter: np.ndarray
    amplitude: np.ndarray
    period: np.ndarray
    section: np.ndarray
    multipliers: np.ndarray
    folds: list
    mode: str
    status: str
    evaluations: int


@dataclass
class _Pt:
    w: np.ndarray
    tau: np.ndarray
    J: np.ndarray
    T: float
    amp: float
    fold: bool = False


class _Problem:
    """Return maps along the parameter (one EventReturnMap per value, the last few kept)."""

    def __init__(self, model, name, params, rtol):
        self.model, self.name, self.params, self.rtol = model, name, dict(params), rtol
        self.cache = {}
        self.evaluations = 0
        self.mode = "slide+"

    def map(self, mu):
        mu = float(mu)
        if mu not in self.cache:
            if len(self.cache) > 8:
                self.cache.clear()
            self.cache[mu] = EventReturnMap(self.model, rtol=self.rtol, **{**self.params, self.name: mu})
        return self.cache[mu]

    def apply(self, w, mode=None):
        """(G, T, amplitude, mode at return) at w = (y, mu), or None."""
        mode = mode or self.mode
        self.evaluations += 1
        try:
            m = self.map(w[-1])
        except ValueError:          # the parameter left its domain (e.g. k < 0)
            return None
        r = m(w[:-1], mode)
        if r is None or r[1] != mode:
            return None
        y1, _, T, hi, lo = r
        return y1 - w[:-1], T, 0.5 * (hi - lo)

    def jacobian(self, w, G, S):
        n = len(w)
        J = np.zeros((n - 1, n))
        for i in range(n):
            h = FD_STEP * S[i]
            r = self.apply(w + h * np.eye(n)[i])
            if r is None:
                return None
            J[:, i] = (r[0] - G) / h
        return J


def _correct(pb, wp, S, tau=None, fix=None):
    """Newton from wp on the arclength row or with ``w[fix[0]] = fix[1]``; (w, J, T, amplitude, iterations) or None."""
    w = np.array(wp, float)
    n = len(w)
    for it in range(1, MAX_NEWTON + 1):
        r = pb.apply(w)
        if r is None:
            return None
        G, T, amp = r
        J = pb.jacobian(w, G, S)
        if J is None:
            return None
        if fix is None:
            row, rr = tau / S, float(tau @ ((w - wp) / S))
        else:
            row = np.zeros(n)
            row[fix[0]] = 1.0
            rr = w[fix[0]] - fix[1]
        try:
            dw = np.linalg.solve(np.vstack([J, row]), -np.concatenate([G, [rr]]))
        except np.linalg.LinAlgError:
            return None
        if not np.all(np.isfinite(dw)) or np.max(np.abs(dw / S)) > 1.0:
            return None
        w = w + dw
        if np.max(np.abs(G / S[:-1])) < _TOL_G and np.max(np.abs(dw / S)) < _TOL_STEP:
            return w, J, T, amp, it
    return None


def _tangent(J, S, prev=None):
    _, _, vt = np.linalg.svd(J * S)
    t = vt[-1]
    if prev is not None and float(t @ prev) < 0:
        t = -t
    return t


def _guess(pb, value, start):
    """Section coordinates of a first cycle at ``value``: a harmonic-balance cycle (the largest, or ``start``)
    carried to the section (first harmonic of psi and of the lag (6.11)), then one return of the map."""
    p = {**pb.params, pb.name: value}
    if isinstance(start, LimitCycle):
        c = start
    else:
        cycles = limit_cycles(pb.model, **p)
        if not cycles:
            raise RuntimeError(f"no harmonic-balance cycle at {pb.name} = {value:g} to start from")
        c = max(cycles, key=lambda c: c.psi_amplitude)
    m = pb.map(value)
    w_ = m.wheel
    H = (1 + 1j * c.omega * (w_.e - w_.a)) / (1 + 1j * c.omega * w_.sigma)
    y0 = np.array([c.psi_amplitude * c.omega, c.psi_amplitude * H.imag])
    r = m(y0, "slide+")
    if r is None:
        raise RuntimeError(f"the event simulation from the harmonic-balance cycle at {pb.name} = {value:g} "
                           f"(psi_o = {c.psi_amplitude:.4g}) does not return to psi = 0")
    return r[0], r[1], r[2]


def continue_hybrid(model, name, lo, hi, start, params, max_steps, step, max_step, rtol) -> HybridBranchData:
    """Pseudo-arclength continuation of the fixed points of the event return map (see the module docstring).

    Parameters
    ----------
    model : Model
        ``ss.model("trailing_wheel")``.
    name, lo, hi : str, float, float
        The continuation parameter and its range (checked by the caller).
    start : float or LimitCycle
        The start value (the largest harmonic-balance cycle there), or a harmonic-balance cycle computed at
        ``params[name]``.
    params : dict
        The other parameters (``K > 0``).
    max_steps : int
        Most steps per direction.
    step, max_step : float
        First and largest step in scaled arclength.
    rtol : float
        Integrator tolerance of the return map.

    Returns
    -------
    HybridBranchData
    """
    params = dict(params)
    value = params.pop(name, None) if isinstance(start, LimitCycle) else start
    for v in (lo, hi):
        s = split_parameters(model, {**params, name: v})
        if not s.K > 0:
            raise ValueError(f"method='hybrid' is the exact dry-friction law: it needs K > 0 over the range of "
                             f"{name!r} (got K = {s.K:g} at {name} = {v:g}); without friction use method='tanh'")
    if value is None:
        raise ValueError(f"method='hybrid' needs start= (a value of {name!r} or a LimitCycle with {name}=): "
                         "the event law has no Hopf point to start from (dry friction holds the centre)")
    pb = _Problem(model, name, params, rtol)
    y1, mode, T1 = _guess(pb, float(value), start)
    pb.mode = mode
    delta = pb.map(value).delta
    S = np.array([abs(y1[0]), max(abs(y1[1]), abs(y1[0]))] + ([max(delta, 1e-6)] if mode == "gap" else [])
                 + [hi - lo])
    r = _correct(pb, np.concatenate([y1, [value]]), S, fix=(len(S) - 1, float(value)))
    if r is None:
        raise RuntimeError(f"the hybrid cycle at {name} = {value:g} did not converge")
    w, J, T, amp, _ = r
    t = _tangent(J, S)
    directions = (1,) if value <= lo or value >= hi else (1, -1)
    if value >= hi:
        t = t if t[-1] < 0 else -t
    else:
        t = t if t[-1] > 0 else -t
    first = _Pt(w, t, J, T, amp)
    sides, statuses = [], []
    for d in directions:
        pts, st = _run(pb, _Pt(first.w, d * first.tau, first.J, first.T, first.amp), S, lo, hi, max_steps, step,
                       max_step)
        sides.append(pts)
        statuses.append(st)
    pts = sides[1][::-1][:-1] + sides[0] if len(sides) == 2 else sides[0]
    W = np.array([p.w for p in pts])
    n = W.shape[1] - 1
    sec = np.zeros((len(pts), 3))
    sec[:, :n] = W[:, :n]
    if mode == "slide+":
        sec[:, 2] = -delta
    mult = np.array([np.concatenate([[1.0 + 0j], np.linalg.eigvals(p.J[:, :n] + np.eye(n)).astype(complex)])
                     for p in pts])
    return HybridBranchData(parameter=W[:, -1].copy(), amplitude=np.array([p.amp for p in pts]),
                            period=np.array([p.T for p in pts]), section=sec, multipliers=mult,
                            folds=[i for i, p in enumerate(pts) if p.fold], mode=mode,
                            status="; ".join(statuses), evaluations=pb.evaluations)


def _at_arc(pb, a, s, S):
    r = _correct(pb, a.w + s * S * a.tau, S, tau=a.tau)
    if r is None:
        return None
    w, J, T, amp, _ = r
    return _Pt(w, _tangent(J, S, a.tau), J, T, amp)


def _refine_fold(pb, a, h, S) -> Optional[_Pt]:
    cache = {}

    def at(s):
        s = float(s)
        if s not in cache:
            cache[s] = _at_arc(pb, a, s, S)
        return cache[s]

    def f(arr):
        return np.array([math.nan if at(s) is None else at(s).tau[-1] for s in arr])
    f0, f1 = a.tau[-1], f([h])[0]
    if not (np.isfinite(f1) and f0 * f1 < 0):
        return None
    s = illinois(f, np.array([0.0]), np.array([h]), np.array([f0]), np.array([f1]), iters=MAX_REFINE, rtol=1e-9)[0]
    p = at(s)
    if p is not None:
        p.fold = True
    return p


def _run(pb, start, S, lo, hi, max_steps, h0, h_max):
    pts = [start]
    h = h0
    status = f"max_steps = {max_steps} reached"
    for _ in range(max_steps):
        a = pts[-1]
        r = _correct(pb, a.w + h * S * a.tau, S, tau=a.tau)
        ok = r is not None
        if ok:
            w, J, T, amp, its = r
            t = _tangent(J, S, a.tau)
            ok = float(t @ a.tau) > 0.9 and np.max(np.abs((w - a.w) / S)) < 2.5 * h
        if not ok:
            h *= 0.5
            if h < 1e-5:
                status = ("step size underflow (corrector fails: the cycle changes its switching sequence or "
                          "its mode on the section)")
                break
            continue
        b = _Pt(w, t, J, T, amp)
        if not lo <= w[-1] <= hi:
            bound = hi if w[-1] > hi else lo
            f = (bound - a.w[-1]) / (w[-1] - a.w[-1])
            rb = _correct(pb, a.w + f * (w - a.w), S, fix=(len(w) - 1, bound))
            if rb is not None:
                pts.append(_Pt(rb[0], _tangent(rb[1], S, a.tau), rb[1], rb[2], rb[3]))
            status = f"reached {pb.name} = {bound:g}"
            break
        if a.tau[-1] * b.tau[-1] < 0:
            p = _refine_fold(pb, a, h, S)
            if p is not None and np.max(np.abs((p.w - a.w) / S)) < np.max(np.abs((b.w - a.w) / S)):
                pts.append(p)
        pts.append(b)
        if b.T > 8 * start.T:
            status = "period beyond 8 x its start value"
            break
        h = min(h_max, h * 1.6) if its <= 3 else (h * 0.6 if its >= 6 else h)
    return pts, status
