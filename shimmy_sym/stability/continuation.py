"""One pseudo-arclength continuation engine for k equations in k + 1 box-normalised coordinates.

Both boundary planes reduce to it: the Hurwitz plane (one equation ``a_n = 0`` or ``H_{n-1} = 0`` in
(u, v), (6.18)-(6.19)/(6.44)-(6.45)) and the D-subdivision plane of a delay model (``Re F = Im F / w = 0``
in (u, v, w)).  A plane supplies an :class:`~shimmy_sym.numeric.planes.EquationSystem` per boundary kind;
:func:`trace_branches` seeds, follows and classifies every branch of every kind.

The continuation:

* the tangent is the null vector of the k x (k + 1) Jacobian with the orientation
  ``det [J; t] > 0`` times a sign fixed along the branch (for one equation: the gradient rotated by
  +-90 degrees), so it stays consistent on a regular curve;
* predictor ``z + h t``, corrector Newton on ``G = 0`` in the hyperplane through the predictor normal to
  ``t``, until ``max |G_i| <= tol`` *and* the last Newton step is below the system's ``step_tol``;
* a step is accepted when Newton needs at most 6 iterations, the tangent turns by at most
  ``ANGLE_MAX`` and points forwards, and the step is at most twice the predictor length; else it is
  halved.  A step whose new tangent points backwards has jumped to another arm (a hairpin) and is retried
  shorter - unless the chord passes a singular point (two branches crossing, the null vector -> 0),
  where the curve is followed straight through and the sign rule flips;
* it stops at the box edge (the exit point found by Newton with the crossed coordinate held), when the
  chord passes the start point again (a closed curve), or at a singular point it cannot pass.

Turning points in either parameter are ordinary points in box coordinates.
"""
from __future__ import annotations

import math
import warnings

import numpy as np

from shimmy_sym.numeric.planes import segment_distance

__all__ = ["Continuation", "trace_seeds", "split_valid", "trace_branches"]


# ----------------------------------------------------------------------------- small dense algebra
# The engine works on tuples of floats.  _AlgebraN holds the vector operations for any dimension (numpy for
# the solves); _Algebra3 closed forms for two equations in (u, v, w); _Algebra2 everything for one equation
# in (u, v), written out - the hot path of the Hurwitz plane, with exactly the arithmetic of its former
# dedicated tracer.
class _AlgebraN:
    """Any k, d = k + 1 (null vector from the signed minors: det [J; N] = |N|^2 > 0)."""

    @staticmethod
    def null(J):
        """Oriented null vector N of J and its norm."""
        A = np.array(J, dtype=float)
        k = A.shape[0]
        N = tuple(float((-1) ** (i + k) * np.linalg.det(np.delete(A, i, axis=1))) for i in range(k + 1))
        return N, math.hypot(*N)

    @classmethod
    def tangent(cls, J, sign):
        """Unit tangent sign * N / |N| and |N|."""
        N, nrm = cls.null(J)
        return tuple(sign * ni / nrm for ni in N), nrm

    @staticmethod
    def solve_bordered(G, J, t, c):
        """dz with J dz = -G, t . dz = -c (None if singular)."""
        try:
            return tuple(np.linalg.solve(np.vstack([J, t]), -np.array(list(G) + [c])).tolist())
        except np.linalg.LinAlgError:
            return None

    @classmethod
    def newton_update(cls, G, J, t, z, zp):
        """One corrector step: (z + dz, |dz|_1), or None if the bordered system is singular."""
        c = sum(ti * (zi - pi) for ti, zi, pi in zip(t, z, zp))
        dz = cls.solve_bordered(G, J, t, c)
        if dz is None:
            return None
        return tuple(zi + di for zi, di in zip(z, dz)), sum(abs(di) for di in dz)

    @staticmethod
    def min_norm_step(G, J):
        """dz = J^T (J J^T)^-1 G (the projection moves by -dz), None if J has not full rank."""
        A = np.array(J, dtype=float)
        try:
            lam = np.linalg.solve(A @ A.T, np.array(G, dtype=float))
        except np.linalg.LinAlgError:
            return None
        return tuple((A.T @ lam).tolist())

    @staticmethod
    def square_step(G, J, free):
        """dz (over the coordinates ``free``) with J[:, free] dz = G, None if singular."""
        A = np.array(J, dtype=float)[:, free]
        try:
            return tuple(np.linalg.solve(A, np.array(G, dtype=float)).tolist())
        except np.linalg.LinAlgError:
            return None

    @staticmethod
    def residual(G):
        """max |G_i|; NaN or inf if some G_i is not finite."""
        r = 0.0
        for g in G:
            a = abs(g)
            if not a < math.inf:
                return a
            if a > r:
                r = a
        return r

    @staticmethod
    def advance(z, h, t):
        return tuple(zi + h * ti for zi, ti in zip(z, t))

    @staticmethod
    def dot(a, b):
        return sum(x * y for x, y in zip(a, b))

    @staticmethod
    def dist(a, b):
        return math.hypot(*(x - y for x, y in zip(a, b)))

    @staticmethod
    def inside(z, lower, upper):
        for zi, lo, hi in zip(z, lower, upper):
            if not lo <= zi <= hi:
                return False
        return True

    @staticmethod
    def passes(z, znew, z0):
        """The chord z -> znew passes z0 (within a tenth of its length): the curve has closed."""
        D = tuple(a - b for a, b in zip(znew, z))
        L2 = sum(d * d for d in D)
        s = sum((a - b) * d for a, b, d in zip(z0, z, D)) / L2
        if not 0.0 <= s <= 1.0:
            return False
        return math.hypot(*(b + s * d - a for a, b, d in zip(z0, z, D))) < 0.1 * math.sqrt(L2) + 1e-12


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


class _Algebra3(_AlgebraN):
    """k = 2, d = 3: J = (a, b), null vector a x b; 3 x 3 and 2 x 2 solves by Cramer's rule."""

    @staticmethod
    def null(J):
        N = _cross(J[0], J[1])
        return N, math.hypot(*N)

    @staticmethod
    def solve_bordered(G, J, t, c):
        # rows a, b, t: the inverse has the columns b x t, t x a, a x b over det = t . (a x b)
        a, b = J
        ab = _cross(a, b)
        det = t[0] * ab[0] + t[1] * ab[1] + t[2] * ab[2]
        if det == 0.0:
            return None
        bt, ta = _cross(b, t), _cross(t, a)
        g0, g1 = G
        return tuple(-(g0 * bt[i] + g1 * ta[i] + c * ab[i]) / det for i in range(3))

    @staticmethod
    def min_norm_step(G, J):
        a, b = J
        m00 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2]
        m01 = a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
        m11 = b[0] * b[0] + b[1] * b[1] + b[2] * b[2]
        det = m00 * m11 - m01 * m01
        if det == 0.0:
            return None
        l0 = (m11 * G[0] - m01 * G[1]) / det
        l1 = (m00 * G[1] - m01 * G[0]) / det
        return tuple(l0 * a[i] + l1 * b[i] for i in range(3))

    @staticmethod
    def square_step(G, J, free):
        i, j = free
        a, b = J
        det = a[i] * b[j] - a[j] * b[i]
        if det == 0.0:
            return None
        return (G[0] * b[j] - G[1] * a[j]) / det, (a[i] * G[1] - b[i] * G[0]) / det


class _Algebra2(_AlgebraN):
    """k = 1, d = 2: J = ((gu, gv),), null vector (-gv, gu)."""

    @staticmethod
    def null(J):
        gu, gv = J[0]
        return (-gv, gu), math.hypot(gu, gv)

    @staticmethod
    def tangent(J, sign):
        gu, gv = J[0]
        nrm = math.hypot(gu, gv)
        return (-sign * gv / nrm, sign * gu / nrm), nrm

    @staticmethod
    def newton_update(G, J, t, z, zp):
        g = G[0]
        gu, gv = J[0]
        tu, tv = t
        u, v = z
        c = tu * (u - zp[0]) + tv * (v - zp[1])
        det = gu * tv - gv * tu
        if det == 0.0:
            return None
        du = (-g * tv + c * gv) / det
        dv = (g * tu - gu * c) / det
        return (u + du, v + dv), abs(du) + abs(dv)

    @staticmethod
    def min_norm_step(G, J):
        gu, gv = J[0]
        n2 = gu * gu + gv * gv
        if n2 == 0.0:
            return None
        g = G[0]
        return g * gu / n2, g * gv / n2

    @staticmethod
    def square_step(G, J, free):
        d = J[0][free[0]]
        return None if d == 0.0 else (G[0] / d,)

    @staticmethod
    def residual(G):
        return abs(G[0])

    @staticmethod
    def advance(z, h, t):
        return z[0] + h * t[0], z[1] + h * t[1]

    @staticmethod
    def dot(a, b):
        return a[0] * b[0] + a[1] * b[1]

    @staticmethod
    def dist(a, b):
        return math.hypot(a[0] - b[0], a[1] - b[1])

    @staticmethod
    def inside(z, lower, upper):
        return lower[0] <= z[0] <= upper[0] and lower[1] <= z[1] <= upper[1]

    @staticmethod
    def passes(z, znew, z0):
        du, dv = znew[0] - z[0], znew[1] - z[1]
        L2 = du * du + dv * dv
        s = ((z0[0] - z[0]) * du + (z0[1] - z[1]) * dv) / L2
        if not 0.0 <= s <= 1.0:
            return False
        return math.hypot(z[0] + s * du - z0[0], z[1] + s * dv - z0[1]) < 0.1 * math.sqrt(L2) + 1e-12


def _algebra(dim):
    return {2: _Algebra2, 3: _Algebra3}.get(dim, _AlgebraN)


# ----------------------------------------------------------------------------- the engine
class Continuation:
    """Pseudo-arclength continuation of k equations in k + 1 box coordinates (see the module docstring).

    Parameters
    ----------
    system : EquationSystem
        The equations, their Jacobian and tolerance at a point, the box, the default step.
    h_max : float, optional
        Largest step in box units (default ``system.h_max``).
    """

    H_MIN = 1e-9
    ANGLE_MAX = 0.2     # largest tangent turn per step [rad]: chord sag <= step * 0.025
    MAX_POINTS = 20000
    NEWTON_ITERS = 10

    def __init__(self, system, h_max=None):
        self.system = system
        self.f = system.point
        self.lower, self.upper = tuple(system.lower), tuple(system.upper)
        self.dim = len(self.lower)
        self.h_max = h_max or system.h_max
        self.algebra = _algebra(self.dim)

    def inside(self, z):
        """True if ``z`` lies in the box (bounds included).

        Parameters
        ----------
        z : tuple of float
            A point.
        """
        return self.algebra.inside(z, self.lower, self.upper)

    def newton(self, zp, t):
        """Correct the predictor zp onto G = 0 in the hyperplane through zp normal to t.

        Iterates until ``max |G_i| <= tol`` *and* the last Newton step (1-norm) was below the system's
        ``step_tol`` (1e-7 box units for the Hurwitz plane: quadratic convergence leaves an error ~1e-14,
        so points sit on the curve to rounding even where the residual scale is much larger than the terms
        of G).

        Parameters
        ----------
        zp : tuple of float
            Predictor.
        t : tuple of float
            Unit tangent at the previous point.

        Returns
        -------
        z, iterations, J
            The corrected point and the Jacobian there, or ``(None, iterations, None)``.
        """
        f, step_tol = self.f, self.system.step_tol
        residual, update = self.algebra.residual, self.algebra.newton_update
        z = zp
        last_step = math.inf
        for it in range(self.NEWTON_ITERS):
            G, J, tol = f(z)
            r = residual(G)
            if not r < math.inf:
                return None, it, None
            # converged: residual at tolerance and (Hurwitz plane) the last Newton step so small that the
            # quadratic error left (~ step^2) is at rounding level
            if r <= tol and last_step < step_tol:
                return z, it, J
            new = update(G, J, t, z, zp)
            if new is None:
                return None, it, None
            z, last_step = new
        return None, self.NEWTON_ITERS, None

    def project(self, z):
        """Newton projection of a seed onto the curve (minimal-norm steps); ``(z, J)`` or None.

        Parameters
        ----------
        z : tuple of float
            A seed; the projection must end inside the box.
        """
        f, residual, step_of = self.f, self.algebra.residual, self.algebra.min_norm_step
        for _ in range(20):
            G, J, tol = f(z)
            r = residual(G)
            if not r < math.inf:
                return None
            dz = step_of(G, J)
            if dz is None:
                return None
            if r <= tol:
                if not self.inside(z):
                    return None  # the curve is found from seeds inside the box
                return z, J
            z = tuple(zi - di for zi, di in zip(z, dz))
        return None

    def tangent(self, J, sign):
        """Unit tangent ``sign * N / |N|`` (N: the oriented null vector of J) and ``|N|``.

        Parameters
        ----------
        J : tuple of tuple of float
            Jacobian (k rows of k + 1).
        sign : float
            +1 or -1: the direction along the branch.
        """
        return self.algebra.tangent(J, sign)

    def edge_point(self, z_in, z_out):
        """Where the curve leaves the box between an inside and an outside point (None: keep z_in as end).

        Parameters
        ----------
        z_in, z_out : tuple of float
            The last point inside and the first outside.
        """
        best, coord = None, None
        for k, (a, b) in enumerate(zip(z_in, z_out)):
            for edge in (self.lower[k], self.upper[k]):
                if a != edge and (a - edge) * (b - edge) <= 0:
                    s = (edge - a) / (b - a)
                    if best is None or s < best:
                        best, coord = s, (k, edge)
        if coord is None:  # z_in already lies on the edge it leaves through
            return None
        z = [a + best * (b - a) for a, b in zip(z_in, z_out)]
        k, edge = coord
        z[k] = edge
        free = [q for q in range(self.dim) if q != k]
        for _ in range(40):  # Newton along the edge: the crossed coordinate held
            G, J, tol = self.f(tuple(z))
            r = self.algebra.residual(G)
            if r <= tol:
                return tuple(z) if all(self.lower[q] <= z[q] <= self.upper[q] for q in free) else None
            dz = None if not r < math.inf else self.algebra.square_step(G, J, free)
            if dz is None:
                return None
            for q, d in zip(free, dz):
                z[q] -= d
        return None

    def _through_singular_point(self, z, znew, nrm, nrm_new):
        """True if the chord z -> znew passes a point where the null vector nearly vanishes (branch crossing)."""
        _, J, _ = self.f(tuple(0.5 * (a + b) for a, b in zip(z, znew)))
        return self.algebra.null(J)[1] < 0.2 * min(nrm, nrm_new)

    def branch(self, z0, J0, direction):
        """Continue from z0 in one direction; returns (points, closed).

        Parameters
        ----------
        z0 : tuple of float
            A point on the curve.
        J0 : tuple of tuple of float
            The Jacobian at z0.
        direction : int
            +1 or -1.
        """
        alg = self.algebra
        advance, dot, dist, passes, inside = alg.advance, alg.dot, alg.dist, alg.passes, alg.inside
        lower, upper, newton, tangent = self.lower, self.upper, self.newton, self.tangent
        sign = float(direction)
        t, nrm = tangent(J0, sign)
        pts = [z0]
        z = z0
        h = 0.25 * self.h_max
        arc = 0.0
        while len(pts) < self.MAX_POINTS:
            znew, iters, J_new = newton(advance(z, h, t), t)
            ok = znew is not None and iters <= 6
            if ok:
                tnew, nrm_new = tangent(J_new, sign)
                cos = dot(tnew, t)
                new_sign = sign
                if cos < 0 and self._through_singular_point(z, znew, nrm, nrm_new):
                    new_sign, tnew, cos = -sign, tuple(-ti for ti in tnew), -cos
                turn = math.acos(max(-1.0, min(1.0, cos)))
                step = dist(znew, z)
                ok = cos > 0 and turn <= self.ANGLE_MAX and step <= 2 * h
            if not ok:
                h *= 0.5
                if h < self.H_MIN:
                    return pts, False  # singular point the corrector cannot pass
                continue
            if not inside(znew, lower, upper):
                end = self.edge_point(z, znew)
                if end is not None:
                    pts.append(end)
                return pts, False
            arc += step
            # closure: the new chord passes the start point in the starting direction
            if arc > 2.5 * h and len(pts) > 3 and passes(z, znew, z0):
                pts.append(z0)
                return pts, True
            pts.append(znew)
            z, t, nrm, sign = znew, tnew, nrm_new, new_sign
            if iters <= 3 and turn < 0.3 * self.ANGLE_MAX:
                h = min(1.5 * h, self.h_max)
        warnings.warn(f"a boundary curve was cut at {self.MAX_POINTS} points (it continues beyond); "
                      "increase h_max or narrow the box", RuntimeWarning, stacklevel=2)
        return pts, False


# ----------------------------------------------------------------------------- seeds -> branches
def trace_seeds(engine, seeds, polylines):
    """Follow every branch through the seeds not yet covered by ``polylines`` (which grows).

    Each seed is projected onto the curve; a seed within ``engine.system.cover`` of a traced curve is
    skipped, so every branch is traced once.  A branch is followed forwards and, unless it closed,
    backwards from the projected seed.

    Parameters
    ----------
    engine : Continuation
        The continuation of one boundary kind.
    seeds : ndarray, shape (m, d)
        Starting points (box units).
    polylines : list of ndarray
        Curves already traced; the new ones are appended.

    Returns
    -------
    list of (ndarray, bool)
        The new curves (points (n, d), closed).
    """
    cover = engine.system.cover
    out = []
    remaining = seeds
    if len(remaining) and polylines:
        remaining = remaining[segment_distance(remaining, polylines) >= cover]
    while len(remaining):
        z0 = remaining[0]
        remaining = remaining[1:]
        proj = engine.project(tuple(z0.tolist()))
        if proj is None:
            continue
        z0, J0 = proj
        if polylines and segment_distance(np.array([z0]), polylines)[0] < cover:
            continue
        fwd, closed = engine.branch(z0, J0, +1)
        if closed:
            pts = np.array(fwd)
        else:
            bwd, _ = engine.branch(z0, J0, -1)
            pts = np.array(bwd[::-1] + fwd[1:])
        polylines.append(pts)
        if len(remaining):
            remaining = remaining[segment_distance(remaining, [pts]) >= cover]
        out.append((pts, closed))
    return out


def split_valid(pts, valid, closed):
    """Split a polyline into the runs of valid points (e.g. where the crossing pair is imaginary).

    Parameters
    ----------
    pts : ndarray, shape (n, d)
        The polyline (a closed one repeats its first point at the end).
    valid : ndarray of bool, shape (n,)
        Per point: a true boundary point.
    closed : bool
        The polyline is a closed curve.

    Returns
    -------
    list of (ndarray, bool)
        The pieces and whether each is closed (only an entirely valid closed curve stays closed).
    """
    runs = []
    start = None
    for i, ok in enumerate(valid):
        if ok and start is None:
            start = i
        if not ok and start is not None:
            runs.append((start, i))
            start = None
    if start is not None:
        runs.append((start, len(valid)))
    if closed and len(runs) > 1 and runs[0][0] == 0 and runs[-1][1] == len(valid):
        # a run through the closing point: join its two halves
        first, last = runs.pop(0), runs.pop()
        joined = np.concatenate([pts[last[0]:last[1] - 1], pts[first[0]:first[1]]])
        return [(joined, False)] + [(pts[a:b], False) for a, b in runs]
    if len(runs) == 1 and runs[0] == (0, len(valid)):
        return [(pts, closed)]
    return [(pts[a:b], False) for a, b in runs]


def trace_branches(plane, h_max=None):
    """Seed, trace and split every boundary of a plane, kind by kind (``plane.kinds`` order).

    Per kind: the seeds of ``plane.seeds``, then those of ``plane.more_seeds`` given the curves traced
    so far (a second pass for what the first may miss); every polyline is split into the runs that
    ``plane.valid`` accepts.

    Parameters
    ----------
    plane : HurwitzPlane or DelayPlane
        From ``model.boundary_plane(x, y, fixed)`` (see :mod:`shimmy_sym.numeric.planes`).
    h_max : float, optional
        Largest continuation step in box units (default: the plane's).

    Returns
    -------
    list of (str, ndarray, bool)
        ``(kind, points, closed)`` per curve, points in box units (at least two).
    """
    out = []
    for kind in plane.kinds:
        engine = Continuation(plane.system(kind), h_max)
        polylines = []
        curves = trace_seeds(engine, plane.seeds(kind), polylines)
        # a second pass for what the first may miss (e.g. closed curves smaller than a seed cell)
        curves += trace_seeds(engine, plane.more_seeds(kind, polylines), polylines)
        for pts, closed in curves:
            for piece, is_closed in split_valid(pts, plane.valid(kind, pts), closed):
                if len(piece) >= 2:
                    out.append((kind, piece, is_closed))
    return out
