"""The D-subdivision plane of a delay model (Figs 6.2-6.3 with the Von Schlippe tyre).

A root of the characteristic function ``F(p) = Q(p)/p^m`` (:class:`~shimmy_sym.numeric.delay.DelayModel`)
crosses the imaginary axis at ``p = i w`` where ``Re F(i w) = 0`` and ``Im F(i w) = 0``.  For two chart
parameters (x, y) these are two real equations in the three unknowns (x, y, w): their solutions are
curves in (x, y, w) whose projections are the D-subdivision curves.  :class:`DelayPlane` gives

* the **oscillatory** system: ``Re F / s = 0`` and ``Im F / (w s) = 0`` in box coordinates
  ``(u, v, w / omega_max)`` (``s = sum |c_jk p^(k-m) E^j|``), with the Jacobian from the generated casadi
  Jacobians of the coefficients ``c_jk``; dividing ``Im F`` by ``w`` lets a curve reach ``w -> 0``,
  where it ends on the divergent boundary;
* the **divergent** system ``F(0) = 0``: one equation in (u, v);
* seeds: for a geometric sweep of w, the two equations are solved for (x, y) by vectorised Newton from a
  grid of starts in the box (the "frequency sweep" of the D-subdivision method); divergent seeds from
  the sign changes of ``F(0)`` on a grid;
* the frequency range follows from the box: a crossing is a root ``i w``, so ``w`` is below the root
  bound R of :func:`~shimmy_sym.numeric.spectral.root_bound` (``|p| <= R`` for every root with
  ``Re p >= 0``); the default ``omega_max`` is 1.1 times the largest R on a 9 x 9 grid of the box (at low
  speed the crossings' path frequencies grow like 1/V: ``V w -> sqrt(c_01 / sigma)`` for the trailing
  wheel), the sweep starts at ``min(0.06, 2e-3 omega_max)`` with 160 frequencies per factor 500;
* a second pass (:meth:`DelayPlane.more_seeds`) cross-checks the seeding with the root count (argument
  principle) on a grid: an edge of the grid across which the count changes but which no traced curve
  crosses gets a seed there (bisection of the count along the edge, frequency from the minima of
  ``|F(i w)|``), so no region larger than the grid spacing is missed;
* which side is stable: the root count (argument principle) at both sides of every point; points where
  one side has no right-half-plane root are true stability boundaries (``Boundary.stability``), the
  others separate regions with 2 and 4 (or more) unstable roots.

Lengths and frequencies are non-dimensional, (6.10): ``w`` is the path frequency ``omega_s``.
Sympy-free; the continuation itself is :mod:`shimmy_sym.stability.continuation`.
"""
from __future__ import annotations

import math

import numpy as np

from shimmy_sym.numeric.planes import EquationSystem, newton_batch

from shimmy_sym.numeric.spectral import characteristic_dde, root_bound

__all__ = ["DelayPlane", "OMEGA_MAX", "MAX_OMEGA", "MAX_N_OMEGA", "TOL", "box_omega_max"]

#: lowest top of the path-frequency range [1/a_o] (a box whose root bound is lower still sweeps to it)
OMEGA_MAX = 30.0
#: highest path frequency a box may need (about V >= 0.002 for the trailing wheel at the defaults)
MAX_OMEGA = 5000.0
#: most seed frequencies of the sweep
MAX_N_OMEGA = 1200
#: nodes per axis of the count grid of the second seeding pass
COUNT_GRID = 41
#: Newton tolerance on the normalised residual (|F| / sum |c_jk w^(k-m)|)
TOL = 1e-11
#: largest continuation step (box units)
H_MAX = 0.02
#: seeds closer than this (box units) to a traced curve belong to it
COVER = {"divergent": 2e-3, "oscillatory": 4e-3}
#: lowest box frequency w / omega_max of the oscillatory curves (they end there, on the divergent boundary)
W_MIN = 1e-6


class DelayPlane:
    """Residuals of one (x, y) plane of a delay model in box coordinates z = (u, v[, w]), w = omega / omega_max.

    Built by :meth:`~shimmy_sym.numeric.delay.DelayModel.boundary_plane`.

    Parameters
    ----------
    model : DelayModel
        A model with a quasi-polynomial.
    x, y : tuple (name, lo, hi)
        Chart axes (parsed; any two parameters, ``a`` included).
    base : array_like, shape (P,)
        The model's full parameter vector (the axis entries are overwritten).
    omega_max : float, optional
        Highest path frequency ``omega_s`` [1/a_o] of the seed sweep and of the traced curves; default
        from the box (:func:`box_omega_max`).
    n_omega : int, optional
        Frequencies of the seed sweep (geometric from ``min(0.06, 2e-3 omega_max)``); default 160 per
        factor 500 of the range.
    seed_grid : int
        Newton starts per axis of the box at each seed frequency.
    transform : callable, optional
        ``transform(X, Y) -> (N, P)`` parameter vectors at chart points (SI charts,
        :func:`shimmy_sym.dimensional.trace_dimensional`); default: the axes are two parameters.
    count_grid : int
        Nodes per axis of the root-count grid of :meth:`more_seeds` (0: no second pass).
    """

    kinds = ("divergent", "oscillatory")

    def __init__(self, model, x, y, base, omega_max=None, n_omega=None, seed_grid=9, transform=None,
                 count_grid=COUNT_GRID):
        self.model = model
        names = list(model.parameter_specs)
        self.ix, self.iy, self.ia = names.index(x[0]) if x[0] in names else -1, \
            names.index(y[0]) if y[0] in names else -1, names.index("a")
        self.iV = names.index("V")
        self.x0, self.dx, self.y0, self.dy = x[1], x[2] - x[1], y[1], y[2] - y[1]
        self.base = np.asarray(base, dtype=float)
        self.names = names
        self.transform = transform
        if transform is None and (self.ix < 0 or self.iy < 0):
            raise ValueError(f"axes {x[0]!r}, {y[0]!r} must be parameters of {model.key!r} (or give a transform)")
        if isinstance(count_grid, bool) or not isinstance(count_grid, (int, np.integer)) or \
                not (count_grid == 0 or 3 <= count_grid <= 401):
            raise ValueError(f"count_grid must be 0 or an integer in [3, 401], got {count_grid!r}")
        self.count_grid = int(count_grid)
        if omega_max is None:
            omega_max = box_omega_max(self)
        if not (isinstance(omega_max, (int, float, np.floating)) and math.isfinite(omega_max)
                and 0 < omega_max <= MAX_OMEGA):
            raise ValueError(f"omega_max must be a finite path frequency in (0, {MAX_OMEGA}], got {omega_max!r}")
        self.omega_max = float(omega_max)
        self.omega_lo = min(0.06, 2e-3 * self.omega_max)
        if n_omega is None:
            n_omega = int(math.ceil(160 * math.log(self.omega_max / self.omega_lo) / math.log(500.0)))
        if isinstance(n_omega, bool) or not isinstance(n_omega, (int, np.integer)) or not 2 <= n_omega <= MAX_N_OMEGA:
            raise ValueError(f"n_omega must be an integer in [2, {MAX_N_OMEGA}], got {n_omega!r}")
        self.n_omega, self.seed_grid = int(n_omega), seed_grid
        J1, K1 = model.shape
        self.j = np.arange(J1)[:, None]
        self.k = np.arange(K1)[None, :] - model.p_power

    # ------------------------------------------------------------------ coordinates
    def params(self, z):
        """Model parameter vectors (N, P) at box points z (N, 2 or 3).

        Parameters
        ----------
        z : array_like, shape (N, 2) or (N, 3)
            Box-normalised points (a frequency coordinate is ignored).
        """
        z = np.atleast_2d(z)
        if self.transform is not None:
            xs, ys = self.x0 + z[:, 0] * self.dx, self.y0 + z[:, 1] * self.dy
            return np.asarray(self.transform(xs, ys), dtype=float).reshape(len(z), -1)
        P = np.repeat(self.base[None, :], len(z), axis=0)
        P[:, self.ix] = self.x0 + z[:, 0] * self.dx
        P[:, self.iy] = self.y0 + z[:, 1] * self.dy
        return P

    def _box_derivatives(self, z, delta=1e-6):
        """dP/du and dP/dv (N, P) at box points z: the axis columns, or central differences of the transform."""
        z = np.atleast_2d(z)
        n = len(z)
        if self.transform is None:
            du = np.zeros((n, len(self.names)))
            dv = np.zeros((n, len(self.names)))
            du[:, self.ix] = self.dx
            dv[:, self.iy] = self.dy
            return du, dv
        zz = np.concatenate([z[:, :2] + [delta, 0], z[:, :2] - [delta, 0], z[:, :2] + [0, delta],
                             z[:, :2] - [0, delta]])
        P = self.params(zz)
        return (P[:n] - P[n:2 * n]) / (2 * delta), (P[2 * n:3 * n] - P[3 * n:]) / (2 * delta)

    def to_xy(self, z):
        """Chart coordinates ``(x, y)`` of box points z (N, 2 or 3).

        Parameters
        ----------
        z : array_like, shape (N, 2) or (N, 3)
            Box-normalised points.
        """
        z = np.atleast_2d(z)
        return self.x0 + z[:, 0] * self.dx, self.y0 + z[:, 1] * self.dy

    # ------------------------------------------------------------------ residuals
    def oscillatory(self, z):
        """G (N, 2) and dG/dz (N, 2, 3) at points z (N, 3).

        Parameters
        ----------
        z : array_like, shape (N, 3)
            Box points ``(u, v, w / omega_max)``.
        """
        z = np.atleast_2d(z)
        P = self.params(z)
        c, dc = self.model.coefficient_arrays(P, jacobian=True)
        w = z[:, 2] * self.omega_max
        p = 1j * w[:, None, None]
        a = P[:, self.ia][:, None, None]
        basis = p ** self.k * np.exp(-2.0 * a * p * self.j)           # p^(k-m) E^j
        scale = np.sum(np.abs(c) * np.abs(basis), axis=(1, 2))
        F = np.sum(c * basis, axis=(1, 2))
        dF = np.einsum("njk,njkq->nq", basis, dc)                       # d/d(parameters)
        dF[:, self.ia] += np.sum(c * basis * (-2.0 * self.j * p), axis=(1, 2))
        # a corrector step may reach w = 0 (where an oscillatory branch meets the divergent one): the residual
        # is then not finite, which the continuation engine rejects as a failed step (no warning wanted)
        with np.errstate(divide="ignore", invalid="ignore"):
            dFdw = 1j * np.sum(c * basis * (self.k / p - 2.0 * a * self.j), axis=(1, 2))
            G = np.stack([F.real / scale, F.imag / (w * scale)], axis=-1)
            J = np.empty((len(z), 2, 3))
            du, dv = self._box_derivatives(z)
            for col, d in ((0, np.sum(dF * du, axis=1)), (1, np.sum(dF * dv, axis=1))):
                J[:, 0, col] = d.real / scale
                J[:, 1, col] = d.imag / (w * scale)
            J[:, 0, 2] = dFdw.real / scale * self.omega_max
            J[:, 1, 2] = (dFdw.imag / w - F.imag / w ** 2) / scale * self.omega_max
        return G, J

    def divergent(self, z):
        """G = F(0)/scale (N, 1) and dG/d(u, v) (N, 1, 2) at points z (N, 2).

        Parameters
        ----------
        z : array_like, shape (N, 2)
            Box points ``(u, v)``.
        """
        z = np.atleast_2d(z)
        P = self.params(z)
        c, dc = self.model.coefficient_arrays(P, jacobian=True)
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
        du, dv = self._box_derivatives(z)
        J = np.stack([np.sum(dF * du, axis=1), np.sum(dF * dv, axis=1)], axis=-1)[:, None, :] / scale[:, None, None]
        return (F / scale)[:, None], J

    def _residuals(self, kind):
        return self.oscillatory if kind == "oscillatory" else self.divergent

    # ------------------------------------------------------------------ the tracer's interface
    def system(self, kind):
        """The equations of one boundary kind for the continuation engine.

        Parameters
        ----------
        kind : {"divergent", "oscillatory"}
            ``F(0) = 0`` in (u, v), or ``Re F(i w) = Im F(i w) / w = 0`` in (u, v, w / omega_max).

        Returns
        -------
        EquationSystem
        """
        fun = self._residuals(kind)

        def f(z):
            G, J = fun(np.array([z]))
            return tuple(G[0].tolist()), tuple(map(tuple, J[0].tolist())), TOL

        if kind == "oscillatory":
            lower, upper = (0.0, 0.0, W_MIN), (1.0, 1.0, 1.0)
        else:
            lower, upper = (0.0, 0.0), (1.0, 1.0)
        # residuals normalised by the size of their terms: the residual alone decides convergence
        return EquationSystem(point=f, step_tol=math.inf, lower=lower, upper=upper, h_max=H_MAX,
                              cover=COVER[kind])

    def seeds(self, kind):
        """Seeds of one kind: the frequency sweep (oscillatory) or the sign changes of ``F(0)`` (divergent).

        Parameters
        ----------
        kind : {"divergent", "oscillatory"}
            Boundary kind.

        Returns
        -------
        ndarray, shape (m, 3) or (m, 2)
            Converged Newton solutions inside the box.
        """
        if kind == "oscillatory":
            w = np.geomspace(self.omega_lo / self.omega_max, 1.0, self.n_omega)
            u = np.linspace(0.0, 1.0, self.seed_grid)
            U, Vv, W = np.meshgrid(u, u, w, indexing="ij")
            z = np.stack([U.ravel(), Vv.ravel(), W.ravel()], axis=-1)
            z, ok = newton_batch(self.oscillatory, z, [0, 1], TOL, iters=15)
            return z[ok & np.all((z[:, :2] >= 0) & (z[:, :2] <= 1), axis=1)]
        grid = 41
        u = np.linspace(0.0, 1.0, grid)
        U, Vv = np.meshgrid(u, u, indexing="ij")
        g = self.divergent(np.stack([U.ravel(), Vv.ravel()], -1))[0][:, 0].reshape(grid, grid)
        seeds = []
        for axis in (0, 1):
            s = np.sign(g)
            change = (s[1:, :] * s[:-1, :] < 0) if axis == 0 else (s[:, 1:] * s[:, :-1] < 0)
            for i, j in zip(*np.nonzero(change)):
                seeds.append((u[i], u[j]))
        if not seeds:
            return np.zeros((0, 2))
        z, ok = newton_batch(self.divergent, np.array(seeds), [0, 1], TOL, iters=30)
        return z[ok & np.all((z >= 0) & (z <= 1), axis=1)]

    def more_seeds(self, kind, polylines):
        """Seeds where the root count changes across an edge of a grid that no traced curve crosses.

        The count (argument principle) on a :attr:`count_grid` x :attr:`count_grid` grid of the box; for
        every grid edge with different counts at its ends and no traced curve (projection on (u, v))
        crossing it, the count is bisected along the edge (12 halvings) and the crossing frequency taken
        from the local minima of ``|F(i w)| / scale`` on ``[0, omega_max]``; Newton on the oscillatory
        equations from there gives the seed.  Divergent boundaries get none (the sign changes of F(0)
        on the seed grid find them).

        Parameters
        ----------
        kind : {"divergent", "oscillatory"}
            Boundary kind.
        polylines : list of ndarray
            The curves traced so far (box units).
        """
        if kind != "oscillatory" or not self.count_grid:
            return np.zeros((0, 3 if kind == "oscillatory" else 2))
        g = self.count_grid
        u = np.linspace(0.0, 1.0, g)
        U, Vv = np.meshgrid(u, u, indexing="ij")
        counts = self._count(np.stack([U.ravel(), Vv.ravel()], -1)).reshape(g, g)
        ends = []
        for i, j in zip(*np.nonzero(counts[1:, :] != counts[:-1, :])):
            ends.append(((u[i], u[j]), (u[i + 1], u[j])))
        for i, j in zip(*np.nonzero(counts[:, 1:] != counts[:, :-1])):
            ends.append(((u[i], u[j]), (u[i], u[j + 1])))
        if not ends:
            self.count_edges = (0, 0)
            return np.zeros((0, 3))
        A = np.array([e[0] for e in ends])
        B = np.array([e[1] for e in ends])
        crossed = _crossed(A, B, polylines)
        self.count_edges = (len(ends), int(np.sum(~crossed)))
        A, B = A[~crossed], B[~crossed]
        if not len(A):
            return np.zeros((0, 3))
        lo, hi = A.copy(), B.copy()
        c_lo = self._count(lo)
        for _ in range(12):
            mid = 0.5 * (lo + hi)
            c_mid = self._count(mid)
            same = c_mid == c_lo
            lo = np.where(same[:, None], mid, lo)
            hi = np.where(same[:, None], hi, mid)
        pts = 0.5 * (lo + hi)
        seeds = []
        free = np.where(np.abs(B[:, 0] - A[:, 0]) > 0, 0, 1)
        for pt, f in zip(pts, free):
            for w in self._frequency_guesses(pt):
                z0 = np.array([[pt[0], pt[1], w / self.omega_max]])
                try:
                    z, ok = newton_batch(self.oscillatory, z0, [int(f), 2], TOL, iters=20)
                except np.linalg.LinAlgError:       # a singular step: this guess gives no seed
                    continue
                if ok[0] and np.all((z[0, :2] >= 0) & (z[0, :2] <= 1)) and 0 < z[0, 2] <= 1:
                    seeds.append(z[0])
        return np.array(seeds) if seeds else np.zeros((0, 3))

    def _count(self, pts2):
        """Counts at box points; -1 where a root sits at p = 0, -2 elsewhere on the axis (undefined there:
        on a boundary, which the seed search only needs to tell apart from its neighbours)."""
        return self._marked_counts(self.params(pts2))

    def _marked_counts(self, P):
        P = np.asarray(P, dtype=float)
        full = self.model.validate(**{name: P[:, i] for i, name in enumerate(self.names)})[0]
        return self.model._counts(np.stack(full, axis=-1), mark=True)[0]

    def _frequency_guesses(self, pt, most=4):
        """Local minima of ``|F(i w)| / scale`` on ``(0, omega_max]`` at a box point (16 samples per delay turn)."""
        P = self.params(pt[None, :])
        c = self.model.coefficient_arrays(P)
        a = P[:, self.ia]
        n = int(min(200_000, max(400, 16 * self.omega_max * 2.0 * a[0] * (c.shape[1] - 1) / (2 * math.pi))))
        w = np.linspace(self.omega_max / n, self.omega_max, n)
        p = 1j * w[:, None, None]
        basis = p ** self.k * np.exp(-2.0 * a[0] * p * self.j)
        r = np.abs(np.sum(c[0] * basis, axis=(1, 2))) / np.sum(np.abs(c[0]) * np.abs(basis), axis=(1, 2))
        i = np.nonzero((r[1:-1] <= r[:-2]) & (r[1:-1] <= r[2:]))[0] + 1
        return w[i[np.argsort(r[i])][:most]]

    def valid(self, kind, z):
        """Every solution of the D-subdivision equations is a boundary point: all True.

        Parameters
        ----------
        kind : {"divergent", "oscillatory"}
            Boundary kind.
        z : ndarray, shape (m, 2) or (m, 3)
            Points on the curve.
        """
        return np.ones(len(z), bool)

    def curve(self, kind, z):
        """Chart data of traced points: ``x, y, omega, omega_s, residual, stability`` (see ``Boundary``).

        ``omega_s`` is the crossing path frequency (zero on divergent curves), ``omega = V omega_s``,
        ``residual`` the largest normalised residual, ``stability`` True where one side has no unstable root.

        Parameters
        ----------
        kind : {"divergent", "oscillatory"}
            Boundary kind.
        z : ndarray, shape (m, 3) or (m, 2)
            Points on the curve (box units).
        """
        z = np.asarray(z)
        xs, ys = self.to_xy(z)
        w = z[:, 2] * self.omega_max if kind == "oscillatory" else np.zeros(len(z))
        res = np.max(np.abs(self._residuals(kind)(z)[0]))
        V = self.params(z)[:, self.iV]
        return dict(x=np.asarray(xs), y=np.asarray(ys), omega=w * V, omega_s=w, residual=float(res),
                    stability=self._stability_flags(z[:, :2]))

    def _stability_flags(self, pts2, delta=2e-3):
        """Per point: one side of the curve (offset +-delta box units along the normal) has no unstable root."""
        if len(pts2) < 2:
            return np.zeros(len(pts2), bool)
        d = np.gradient(pts2, axis=0)
        n = np.stack([-d[:, 1], d[:, 0]], axis=-1)
        n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
        sides = np.concatenate([pts2 + delta * n, pts2 - delta * n])
        sides = np.clip(sides, 0.0, 1.0)
        counts = self._marked_counts(self.params(sides))
        plus, minus = counts[:len(pts2)], counts[len(pts2):]
        return (np.minimum(plus, minus) == 0) & (np.maximum(plus, minus) > 0)

    def refine(self, along_x, value, guesses, omegas, kind, reach):
        """Crossings of a traced curve with x = value (``along_x``) or y = value, by Newton in (other, w).

        Parameters
        ----------
        along_x : bool
            The line fixes x (Newton in y), else y (Newton in x).
        value : float
            The fixed chart coordinate.
        guesses : ndarray
            The other coordinate, interpolated between traced points.
        omegas : ndarray
            Interpolated path frequencies (the start of Newton in w on oscillatory curves).
        kind : {"divergent", "oscillatory"}
            Boundary kind.
        reach : ndarray
            Per guess, one chord of the traced curve (unused: the damped Newton in (other, w) keeps
            to the branch; a guess is kept where it does not converge).

        Returns
        -------
        ndarray
            Refined coordinates, in the order of ``guesses``.
        """
        guesses = np.asarray(guesses, dtype=float)
        fixed_i, free_i = (0, 1) if along_x else (1, 0)
        lo, span = (self.x0, self.dx) if along_x else (self.y0, self.dy)
        olo, ospan = (self.y0, self.dy) if along_x else (self.x0, self.dx)
        z = np.zeros((len(guesses), 3 if kind == "oscillatory" else 2))
        z[:, fixed_i] = (value - lo) / span
        z[:, free_i] = (guesses - olo) / ospan
        if kind == "oscillatory":
            z[:, 2] = np.asarray(omegas) / self.omega_max
            z, ok = newton_batch(self.oscillatory, z, [free_i, 2], TOL, iters=12)
        else:
            z, ok = newton_batch(self.divergent, z, [free_i], TOL, iters=12)
        return np.where(ok, olo + z[:, free_i] * ospan, guesses)


def _crossed(A, B, polylines):
    """Per grid edge A-B (m, 2): does some polyline (projected on (u, v)) cross it?"""
    out = np.zeros(len(A), dtype=bool)
    for L in polylines:
        if len(L) < 2:
            continue
        P0, P1 = L[:-1, :2], L[1:, :2]
        d1 = P1 - P0                                        # (s, 2)
        d2 = B - A                                          # (m, 2)
        den = d2[:, None, 0] * d1[None, :, 1] - d2[:, None, 1] * d1[None, :, 0]
        diff = P0[None, :, :] - A[:, None, :]
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (diff[..., 0] * d1[None, :, 1] - diff[..., 1] * d1[None, :, 0]) / den
            s = (diff[..., 0] * d2[:, None, 1] - diff[..., 1] * d2[:, None, 0]) / den
        hit = (den != 0) & (t >= -1e-9) & (t <= 1 + 1e-9) & (s >= -1e-9) & (s <= 1 + 1e-9)
        out |= hit.any(axis=1)
    return out


def box_omega_max(plane) -> float:
    """Top of the frequency range of a plane: 1.1 x the largest root bound on a 9 x 9 grid of its box.

    No characteristic root with ``Re p >= 0`` has ``|p|`` above the bound R
    (:func:`~shimmy_sym.numeric.spectral.root_bound`), so no crossing ``p = i w`` has ``w > R``; the
    result is at least :data:`OMEGA_MAX`.

    Parameters
    ----------
    plane : DelayPlane
    """
    u = np.linspace(0.0, 1.0, 9)
    U, Vv = np.meshgrid(u, u, indexing="ij")
    P = plane.params(np.stack([U.ravel(), Vv.ravel()], -1))
    c = plane.model.coefficient_arrays(P)
    tau = 2.0 * P[:, plane.ia]
    b, kernel = characteristic_dde(c, tau, plane.model.p_power)
    R = float(np.max(root_bound(b, kernel, tau, 0.0)))
    out = max(OMEGA_MAX, 1.1 * R)
    if out > MAX_OMEGA:
        i = int(np.argmax(root_bound(b, kernel, tau, 0.0)))
        at = ", ".join(f"{n}={v:.4g}" for n, v in zip(plane.names, P[i]))
        raise ValueError(f"the box needs path frequencies up to {out:.4g} (root bound at {at}), more than "
                         f"MAX_OMEGA = {MAX_OMEGA}: allowed range, e.g. a speed V of at least about "
                         f"{P[i, plane.iV] * out / MAX_OMEGA:.3g}")
    return out
