"""Stability boundaries of the delay models by D-subdivision (Figs 6.2-6.3 with the Von Schlippe tyre).

A root of the characteristic function ``F(p) = Q(p)/p^m`` (:class:`~shimmy_sym.numeric.delay.DelayModel`)
crosses the imaginary axis at ``p = i w`` where ``Re F(i w) = 0`` and ``Im F(i w) = 0``.  For two chart
parameters (x, y) these are two real equations in the three unknowns (x, y, w): their solutions are
curves in (x, y, w) whose projections are the D-subdivision curves.  Here

* seeds: for a geometric sweep of w, the two equations are solved for (x, y) by vectorised Newton
  from a grid of starts in the box (the "frequency sweep" of the D-subdivision method);
* each curve is followed by pseudo-arclength continuation in box-normalised (x, y, w), the tangent being
  the null vector of the 2 x 3 Jacobian (generated casadi Jacobians of the coefficients ``c_jk``);
  the second equation is ``Im F / w`` so that the curve can reach ``w -> 0``, where it ends on the
  divergent boundary ``F(0) = 0`` (traced the same way as one equation in (x, y));
* which side is stable: the root count (argument principle) at both sides of every point; points where
  one side has no right-half-plane root are true stability boundaries (``Boundary.stability``), the
  others separate regions with 2 and 4 (or more) unstable roots.

Lengths and frequencies are non-dimensional, (6.10): ``w`` is the path frequency ``omega_s``.
"""
from __future__ import annotations

import math

import numpy as np

from shimmy_sym.stability.tracing import Boundary, _segment_distance, _validate

__all__ = ["trace_delay", "OMEGA_MAX"]

#: default top of the path-frequency range swept for seeds [1/a_o]
OMEGA_MAX = 30.0
TOL = 1e-11        # Newton tolerance on the normalised residual (|F| / sum |c_jk w^(k-m)|)


class _DelayPlane:
    """Residuals of one (x, y) plane in box coordinates z = (u, v[, w]) with w = omega / omega_max."""

    is_delay_plane = True

    def __init__(self, model, x, y, base, omega_max):
        self.model = model
        names = list(model.parameter_specs)
        self.ix, self.iy, self.ia = names.index(x[0]), names.index(y[0]), names.index("a")
        self.x0, self.dx, self.y0, self.dy = x[1], x[2] - x[1], y[1], y[2] - y[1]
        self.base = np.asarray(base, dtype=float)
        self.omega_max = float(omega_max)
        J1, K1 = model.shape
        self.j = np.arange(J1)[:, None]
        self.k = np.arange(K1)[None, :] - model.p_power

    def params(self, z):
        z = np.atleast_2d(z)
        P = np.repeat(self.base[None, :], len(z), axis=0)
        P[:, self.ix] = self.x0 + z[:, 0] * self.dx
        P[:, self.iy] = self.y0 + z[:, 1] * self.dy
        return P

    def oscillatory(self, z):
        """G (N, 2) and dG/dz (N, 2, 3) at points z (N, 3)."""
        z = np.atleast_2d(z)
        P = self.params(z)
        c, dc = self.model._coefficient_arrays(P, jacobian=True)
        w = z[:, 2] * self.omega_max
        p = 1j * w[:, None, None]
        a = P[:, self.ia][:, None, None]
        basis = p ** self.k * np.exp(-2.0 * a * p * self.j)           # p^(k-m) E^j
        scale = np.sum(np.abs(c) * np.abs(basis), axis=(1, 2))
        F = np.sum(c * basis, axis=(1, 2))
        dF = np.einsum("njk,njkq->nq", basis, dc)                       # d/d(parameters)
        dF[:, self.ia] += np.sum(c * basis * (-2.0 * self.j * p), axis=(1, 2))
        dFdw = 1j * np.sum(c * basis * (self.k / p - 2.0 * a * self.j), axis=(1, 2))
        G = np.stack([F.real / scale, F.imag / (w * scale)], axis=-1)
        J = np.empty((len(z), 2, 3))
        for col, d in ((0, dF[:, self.ix] * self.dx), (1, dF[:, self.iy] * self.dy)):
            J[:, 0, col] = d.real / scale
            J[:, 1, col] = d.imag / (w * scale)
        J[:, 0, 2] = dFdw.real / scale * self.omega_max
        J[:, 1, 2] = (dFdw.imag / w - F.imag / w ** 2) / scale * self.omega_max
        return G, J

    def divergent(self, z):
        """G = F(0)/scale (N, 1) and dG/d(u, v) (N, 1, 2) at points z (N, 2)."""
        z = np.atleast_2d(z)
        P = self.params(z)
        c, dc = self.model._coefficient_arrays(P, jacobian=True)
        m = self.model.p_power
        a = P[:, self.ia]
        F = np.zeros(len(z))
        dF = np.zeros((len(z), P.shape[1]))
        scale = np.zeros(len(z))
        for j in range(c.shape[1]):
            for k in range(m + 1):
                r = m - k
                w = (-2.0 * a * j) ** r / math.factorial(r)
                F += c[:, j, k] * w
                scale += np.abs(c[:, j, k] * w)
                dF += dc[:, j, k, :] * w[:, None]
                if r:
                    dF[:, self.ia] += c[:, j, k] * (-2.0 * j) * (-2.0 * a * j) ** (r - 1) / math.factorial(r - 1)
        scale = np.maximum(scale, 1e-300)
        J = np.stack([dF[:, self.ix] * self.dx, dF[:, self.iy] * self.dy], axis=-1)[:, None, :] / scale[:, None, None]
        return (F / scale)[:, None], J

    def to_xy(self, z):
        z = np.atleast_2d(z)
        return self.x0 + z[:, 0] * self.dx, self.y0 + z[:, 1] * self.dy

    def refine(self, along_x, value, guesses, omegas, kind):
        """Crossings of a traced curve with x = value (along_x) or y = value, refined by Newton."""
        guesses = np.asarray(guesses, dtype=float)
        fixed_i, free_i = (0, 1) if along_x else (1, 0)
        lo, span = (self.x0, self.dx) if along_x else (self.y0, self.dy)
        olo, ospan = (self.y0, self.dy) if along_x else (self.x0, self.dx)
        z = np.zeros((len(guesses), 3 if kind == "oscillatory" else 2))
        z[:, fixed_i] = (value - lo) / span
        z[:, free_i] = (guesses - olo) / ospan
        if kind == "oscillatory":
            z[:, 2] = np.asarray(omegas) / self.omega_max
            z, ok = _newton_batch(self.oscillatory, z, [free_i, 2], iters=12)
        else:
            z, ok = _newton_batch(self.divergent, z, [free_i], iters=12)
        return np.where(ok, olo + z[:, free_i] * ospan, guesses)


def _newton_batch(fun, z, free, iters=30):
    """Vectorised Newton on fun(z) = 0 in the coordinates ``free`` (others held); returns z, converged."""
    z = np.array(z, dtype=float)
    for _ in range(iters):
        G, J = fun(z)
        Jf = J[:, :, free]
        with np.errstate(all="ignore"):
            if Jf.shape[1] == Jf.shape[2]:
                step = np.linalg.solve(Jf, -G[..., None])[..., 0]
            else:
                step = (np.linalg.pinv(Jf) @ -G[..., None])[..., 0]
        step = np.where(np.isfinite(step), step, 0.0)
        norm = np.max(np.abs(step), axis=1, keepdims=True)
        step = step * np.minimum(1.0, 0.2 / np.maximum(norm, 1e-300))   # damped: at most 0.2 box units
        z[:, free] += step
    G, _ = fun(z)
    ok = np.all(np.abs(G) < 1e3 * TOL, axis=1) & np.all(np.isfinite(z), axis=1)
    return z, ok


class _Continuation:
    """Pseudo-arclength continuation of k equations in k + 1 box coordinates."""

    H_MAX = 0.02
    ANGLE_MAX = 0.2
    MAX_POINTS = 20000

    def __init__(self, fun, dim, h_max=None):
        self.fun, self.dim = fun, dim
        self.h_max = h_max or self.H_MAX

    def _eval(self, z):
        G, J = self.fun(z[None, :])
        return G[0], J[0]

    @staticmethod
    def _tangent(J, prev=None):
        t = np.linalg.svd(J)[2][-1]
        if prev is not None and t @ prev < 0:
            t = -t
        return t

    def correct(self, zp, t):
        z = zp.copy()
        for it in range(12):
            G, J = self._eval(z)
            if not np.all(np.isfinite(G)):
                return None, it, None
            if np.max(np.abs(G)) < TOL and it > 0:
                return z, it, J
            A = np.vstack([J, t])
            rhs = -np.concatenate([G, [t @ (z - zp)]])
            try:
                z = z + np.linalg.solve(A, rhs)
            except np.linalg.LinAlgError:
                return None, it, None
        return None, 12, None

    def inside(self, z):
        return bool(np.all(z[:2] >= 0.0) and np.all(z[:2] <= 1.0) and (self.dim == 2 or 0.0 < z[2] <= 1.0))

    def branch(self, z0, J0, direction):
        t = direction * self._tangent(J0)
        pts, z, h = [z0], z0, 0.25 * self.h_max
        arc = 0.0
        while len(pts) < self.MAX_POINTS:
            znew, it, Jn = self.correct(z + h * t, t)
            ok = znew is not None and it <= 6
            if ok:
                tn = self._tangent(Jn, t)
                turn = math.acos(max(-1.0, min(1.0, float(tn @ t))))
                step = float(np.linalg.norm(znew - z))
                ok = turn <= self.ANGLE_MAX and step <= 2 * h
            if not ok:
                h *= 0.5
                if h < 1e-9:
                    return pts, False
                continue
            if not self.inside(znew):
                pts.append(self._edge(z, znew))
                return pts, False
            arc += step
            if arc > 3 * h and len(pts) > 3 and np.linalg.norm(znew - z0) < 0.6 * step:
                pts.append(z0)
                return pts, True
            pts.append(znew)
            z, t = znew, tn
            if it <= 3 and turn < 0.3 * self.ANGLE_MAX:
                h = min(1.5 * h, self.h_max)
        return pts, False

    def _edge(self, z_in, z_out):
        """The point where the curve leaves the box (a coordinate fixed at its edge, Newton in the rest)."""
        best, coord = None, None
        lims = [(0.0, 1.0)] * 2 + ([(1e-6, 1.0)] if self.dim == 3 else [])
        for i, (lo, hi) in enumerate(lims):
            for edge in (lo, hi):
                a, b = z_in[i], z_out[i]
                if a != edge and (a - edge) * (b - edge) <= 0:
                    s = (edge - a) / (b - a)
                    if best is None or s < best:
                        best, coord = s, (i, edge)
        if coord is None:
            return z_in
        z = z_in + best * (z_out - z_in)
        i, edge = coord
        z[i] = edge
        free = [q for q in range(self.dim) if q != i]
        zz, ok = _newton_batch(self.fun, z[None, :], free, iters=20)
        return zz[0] if ok[0] else z_in


def _seeds_oscillatory(plane, n_omega, grid):
    w = np.geomspace(2e-3, 1.0, n_omega)
    u = np.linspace(0.0, 1.0, grid)
    U, Vv, W = np.meshgrid(u, u, w, indexing="ij")
    z = np.stack([U.ravel(), Vv.ravel(), W.ravel()], axis=-1)
    z, ok = _newton_batch(plane.oscillatory, z, [0, 1], iters=15)
    z = z[ok & np.all((z[:, :2] >= 0) & (z[:, :2] <= 1), axis=1)]
    return z


def _seeds_divergent(plane, grid=41):
    u = np.linspace(0.0, 1.0, grid)
    U, Vv = np.meshgrid(u, u, indexing="ij")
    g = plane.divergent(np.stack([U.ravel(), Vv.ravel()], -1))[0][:, 0].reshape(grid, grid)
    seeds = []
    for axis in (0, 1):
        s = np.sign(g)
        change = (s[1:, :] * s[:-1, :] < 0) if axis == 0 else (s[:, 1:] * s[:, :-1] < 0)
        for i, j in zip(*np.nonzero(change)):
            seeds.append((u[i], u[j]))
    if not seeds:
        return np.zeros((0, 2))
    z, ok = _newton_batch(plane.divergent, np.array(seeds), [0, 1], iters=30)
    return z[ok & np.all((z >= 0) & (z <= 1), axis=1)]


def _near(points, curves, tol):
    """True for points closer than tol (box units) to a segment of any traced polyline."""
    if not curves:
        return np.zeros(len(points), bool)
    return _segment_distance(points, curves) < tol


def _trace_all(cont, seeds, near_tol):
    """Follow every curve through the seeds not yet covered; returns [(points, closed)]."""
    traced, out = [], []
    remaining = seeds
    while len(remaining):
        z0, remaining = remaining[0], remaining[1:]
        if _near(z0[None, :], traced, near_tol)[0]:
            continue
        _, J = cont._eval(z0)
        fwd, closed = cont.branch(z0, J, +1)
        if closed:
            pts = np.array(fwd)
        else:
            bwd, _ = cont.branch(z0, J, -1)
            pts = np.array(bwd[::-1] + fwd[1:])
        traced.append(pts)
        out.append((pts, closed))
        remaining = remaining[~_near(remaining, [pts], near_tol)]
    return out


def _stability_flags(model, plane, pts2, delta=2e-3):
    """Per point: one side of the curve (offset +-delta box units along the normal) has no unstable root."""
    if len(pts2) < 2:
        return np.zeros(len(pts2), bool)
    d = np.gradient(pts2, axis=0)
    n = np.stack([-d[:, 1], d[:, 0]], axis=-1)
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
    sides = np.concatenate([pts2 + delta * n, pts2 - delta * n])
    sides = np.clip(sides, 0.0, 1.0)
    counts = model._counts(plane.params(sides))[0]
    plus, minus = counts[:len(pts2)], counts[len(pts2):]
    return (np.minimum(plus, minus) == 0) & (np.maximum(plus, minus) > 0)


def trace_delay(model, x, y, omega_max=OMEGA_MAX, n_omega=160, seed_grid=9, h_max=None, **fixed) -> list:
    """D-subdivision boundaries of a :class:`~shimmy_sym.numeric.delay.DelayModel` in a parameter box.

    Parameters
    ----------
    model : DelayModel
        E.g. ``ss.model("trailing_wheel", tyre="von_schlippe")``.
    x, y : tuple (name, lo, hi)
        Chart parameters and ranges (any two parameters, ``a`` included).
    omega_max : float
        Highest path frequency ``omega_s`` [1/a_o] of the seed sweep and of the traced curves
        (a curve reaching it ends there).
    n_omega : int
        Frequencies of the seed sweep (geometric from ``2e-3 omega_max``).
    seed_grid : int
        Newton starts per axis of the box at each seed frequency.  Narrow tongues (e.g. the exact string at
        zero damping and V < 0.2) may need more seeds; the chart shading (argument principle) does not
        depend on them.
    h_max : float, optional
        Largest continuation step in box units (default 0.02).
    **fixed
        Other parameters (scalars).

    Returns
    -------
    list of Boundary
        Divergent (``F(0) = 0``) first, then oscillatory; ``omega_s`` is the crossing path frequency,
        ``omega = V omega_s``; ``stability`` (bool per point) is True where one side of the curve is
        stable (a true stability boundary), False where the curve separates unstable regions.
    """
    if not model.kind == "delay":
        raise ValueError("trace_delay needs a delay model (tyre='von_schlippe' or 'exact_string')")
    if not (math.isfinite(omega_max) and omega_max > 0):
        raise ValueError(f"omega_max must be a finite path frequency > 0, got {omega_max!r}")
    x, y, fixed, base = _validate(model, x, y, fixed)
    plane = _DelayPlane(model, x, y, base, omega_max)
    out = []
    div = _Continuation(plane.divergent, 2, h_max)
    for pts, closed in _trace_all(div, _seeds_divergent(plane), 2e-3):
        out.append(_boundary(model, plane, pts, "divergent", closed, x, y, fixed))
    osc = _Continuation(plane.oscillatory, 3, h_max)
    seeds = _seeds_oscillatory(plane, n_omega, seed_grid)
    for pts, closed in _trace_all(osc, seeds, 4e-3):
        out.append(_boundary(model, plane, pts, "oscillatory", closed, x, y, fixed))
    return out


def _boundary(model, plane, pts, kind, closed, x, y, fixed):
    pts = np.asarray(pts)
    xs, ys = plane.to_xy(pts)
    w = pts[:, 2] * plane.omega_max if kind == "oscillatory" else np.zeros(len(pts))
    if kind == "oscillatory":
        res = np.max(np.abs(plane.oscillatory(pts)[0]))
    else:
        res = np.max(np.abs(plane.divergent(pts)[0]))
    V = plane.params(pts)[:, list(model.parameter_specs).index("V")]
    b = Boundary(kind=kind, x=np.asarray(xs), y=np.asarray(ys), omega=w * V, omega_s=w, closed=bool(closed),
                 x_name=x[0], y_name=y[0], fixed=dict(fixed), residual=float(res),
                 x_range=(x[1], x[2]), y_range=(y[1], y[2]),
                 stability=_stability_flags(model, plane, pts[:, :2]), _plane=plane)
    return b
