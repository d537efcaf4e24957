"""The user-facing model object: validated, broadcasting numeric evaluators plus lazy symbolics.

Numeric methods (``coefficients``, ``hurwitz``, ``is_stable``, ``eigenvalues``)
call the generated evaluators and never import sympy.  Where a C compiler is available, ``coefficients``,
``hurwitz`` and ``is_stable`` run the compiled SIMD kernel (:mod:`shimmy_sym.numeric.kernel`; same bits as
the casadi evaluator, ``threads=`` over blocks); ``is_stable`` and ``unstable_count`` stream the points in
blocks (memory O(block), broadcast inputs never materialised to the full grid).  Symbolic attributes
(``char_poly``, ``equations``, ``conditions``) import sympy on first use.
"""
from __future__ import annotations

import re

import numpy as np

from shimmy_sym.numeric.base import LinearModel
from shimmy_sym.numeric.kernel import (
    OutOfDomain,
    StreamedColumns,
    check_threads,
    kernel_enabled,
    kernel_for,
    numpy_kernel,
)
from shimmy_sym.numeric.loader import evaluator, load_function
from shimmy_sym.numeric.registry import load_metadata, user_definition

__all__ = ["Model", "path_to_time", "time_to_path"]


def path_to_time(p, V):
    """Convert a root in ``p`` (per unit non-dimensional distance, (6.12)) to ``s_`` (non-dimensional time, (6.40)).

    ``exp(p s/a_o) = exp(p V t / a_o)`` gives ``s_ = V_ p`` with ``V_`` of (6.10)/(6.40),
    so a path frequency ``omega_s_`` corresponds to the time frequency ``omega_ = V_ omega_s_``.

    Parameters
    ----------
    p : array_like
        Roots or frequencies per unit non-dimensional distance.
    V : array_like
        Non-dimensional speed V_ of (6.10)/(6.40).
    """
    return np.asarray(V) * np.asarray(p)


def time_to_path(s, V):
    """Inverse of :func:`path_to_time`: ``p = s_ / V_``.

    Parameters
    ----------
    s : array_like
        Roots or frequencies in non-dimensional time (6.40).
    V : array_like
        Non-dimensional speed V_.
    """
    return np.asarray(s) / np.asarray(V)


def _routh_stable(coeffs: np.ndarray) -> np.ndarray:
    """Routh's criterion on coefficients balanced to unit root scale: ``(stable, defined)``, bool (M,) each.

    ``b_i = a_i / (a_0 rho^i)`` with ``rho = max_i |a_i / a_0|^(1/i)`` has the roots of the polynomial divided
    by rho, so the verdict is unchanged while every entry of the Routh table is of order one.  Strict: a zero
    in the first column (a root on the imaginary axis) is not stable.  ``defined`` is False where even the
    balanced coefficients leave the range of a double.
    """
    n = coeffs.shape[1] - 1
    with np.errstate(all="ignore"):
        a = coeffs / coeffs[:, :1]
        ratios = np.abs(a[:, 1:]) ** (1.0 / np.arange(1, n + 1))
        rho = np.max(np.where(np.isfinite(ratios), ratios, 0.0), axis=1)
        rho = np.where(rho > 0, rho, 1.0)
        b = a / rho[:, None] ** np.arange(n + 1)
    defined = np.all(np.isfinite(b), axis=1)
    b = np.where(defined[:, None], b, 0.0)
    rows = [b[:, 0::2], b[:, 1::2]]
    width = rows[0].shape[1]
    rows = [np.pad(r, ((0, 0), (0, width - r.shape[1]))) for r in rows]
    ok = np.ones(len(b), dtype=bool)
    for _ in range(n - 1):
        top, below = rows[-2], rows[-1]
        ok &= below[:, 0] > 0
        with np.errstate(all="ignore"):
            new = (below[:, :1] * top[:, 1:] - top[:, :1] * below[:, 1:]) / below[:, :1]
        rows.append(np.pad(np.where(np.isfinite(new), new, 0.0), ((0, 0), (0, 1))))
    return ok & (rows[-1][:, 0] > 0) & (rows[0][:, 0] > 0), defined


def _flagged(codes, flag, step: int = 1 << 15):
    """Flat indices of ``codes == flag``, at most ``step`` at a time (the slow paths stay O(step) in memory
    however many points the kernel flags: a whole grid of exact boundary points, say)."""
    for s in range(0, codes.size, 1 << 20):
        where = np.flatnonzero(codes[s:s + (1 << 20)] == flag) + s
        for k in range(0, where.size, step):
            yield where[k:k + step]


def _take(values, shape, flat_index):
    """Flat columns of the points at ``flat_index`` of the broadcast grid (for the few points of a slow path)."""
    return [np.ascontiguousarray(np.broadcast_to(v, shape).flat[flat_index]) for v in values]


def _state_name(unknown: str, order: int, wrt: str) -> str:
    """``psi``, ``dpsi/dt``, ``d2psi/dt2`` (``wrt`` = ``"t"``: time; ``"s"``: path)."""
    if order == 0:
        return unknown
    return f"d{unknown}/d{wrt}" if order == 1 else f"d{order}{unknown}/d{wrt}{order}"


def _parse_state_name(name: str):
    """Inverse of :func:`_state_name`: ``"d2psi/dt2"`` -> ``("psi", 2)``, ``"v_1"`` -> ``("v_1", 0)``."""
    m = re.match(r"^d(\d*)(.+)/d[ts]\d*$", name)
    return (m.group(2), int(m.group(1) or 1)) if m else (name, 0)


def _null_vectors(M):
    """Unit null vectors (..., U) of matrices M (..., U, U) singular to rounding (at characteristic roots).

    One step of inverse iteration (a batched LU solve, ten times faster than SVDs), accepted where the
    residual ``|M v| <= 1e-10 |M| |v|`` shows it is the null vector; elsewhere (an exactly zero pivot, a double
    root) the last right singular vector.
    """
    U = M.shape[-1]
    b = np.exp(1j * np.arange(1, U + 1))[:, None] * np.ones(M.shape[:-2] + (U, 1))   # not orthogonal to it
    scale = np.linalg.norm(M, axis=(-2, -1))
    # a shift of 1e-13 |M| keeps an exactly singular LU pivot (which would stop the whole batch) finite; it moves
    # the null vector by about 1e-13 / (second smallest singular value), which the residual test below bounds
    shifted = M + (1e-13 * scale)[..., None, None] * np.eye(U)
    try:
        with np.errstate(all="ignore"):
            v = np.linalg.solve(shifted, b)[..., 0]
    except np.linalg.LinAlgError:
        v = np.full(M.shape[:-1], np.nan + 0j)
    with np.errstate(all="ignore"):
        v = v / np.linalg.norm(v, axis=-1, keepdims=True)
        res = np.linalg.norm(np.einsum("...ij,...j->...i", M, v), axis=-1)
    bad = ~(np.all(np.isfinite(v), axis=-1) & (res <= 1e-10 * scale))
    if np.any(bad):
        v[bad] = np.linalg.svd(M[bad])[2][..., -1, :].conj()
    return v


def _minimal_realisation(mats, degrees, unknowns, input_rows):
    """A realisation with physical states of ``sum_k M_k x^k X = E_inputs U`` (``X``: the unknowns).

    States are ``(j, i)`` = the i-th derivative of unknown j for ``i < d_j`` (``d_j`` its highest derivative);
    the highest derivatives and the algebraic unknowns are solved from the equations.  Where that linear
    system is singular, a combination of equations is a constraint among the states (a kinematic relation
    such as (6.9) or (6.39)): one state it contains is eliminated by it (the highest state of the unknown
    with the lowest order, the earliest unknown on ties), and the constraint's derivative replaces one of
    the combined equations.  Returns ``A, B, C`` (outputs: the unknowns with ``d_j >= 1``) and the state list
    ``[(unknown, order), ...]``.
    """
    N = mats[0].shape[0]
    var = [(j, i) for j in range(N) for i in range(degrees[j] + 1)]
    pos = {v: k for k, v in enumerate(var)}
    E = np.zeros((N, len(var)))
    for j in range(N):
        for k in range(degrees[j] + 1):
            E[:, pos[(j, k)]] = mats[k][:, j] if k < len(mats) else 0.0
    Bm = np.zeros((N, len(input_rows)))
    for c, r in enumerate(input_rows):
        Bm[r, c] = 1.0
    states = [v for v in var if v[1] < degrees[v[0]]]
    tops = [(j, degrees[j]) for j in range(N)]
    top_idx = [pos[t] for t in tops]
    combo = {}                                      # eliminated state -> vector over var (remaining states)
    for _ in range(len(states) + 1):               # each pass removes one state: bounded
        # equations in SI units can differ by many orders of magnitude: decide ranks on equilibrated rows
        # and columns (the solution does not change)
        norms = np.max(np.abs(np.hstack([E, Bm])), axis=1)
        norms = np.where(norms > 0, norms, 1.0)
        E, Bm = E / norms[:, None], Bm / norms[:, None]
        scale = 1.0
        RT = E[:, top_idx]
        cols = np.max(np.abs(RT), axis=0)
        u, sv, _ = np.linalg.svd(RT / np.where(cols > 0, cols, 1.0)[None, :])
        rank = int(np.sum(sv > 1e-10 * sv[0]))
        if rank == N:
            break
        nu = u[:, rank]                              # a combination of equations free of the solved variables
        c = nu @ E
        if np.linalg.norm(nu @ Bm) > 1e-9 * scale:
            raise ValueError("state_space: an input enters a kinematic constraint (impulsive response); choose "
                             "other input equations")
        present = [v for v in states if v not in combo and abs(c[pos[v]]) > 1e-10 * scale]
        candidates = [v for v in present if v[1] == degrees[v[0]] - 1]
        if not candidates:
            raise ValueError("state_space: a constraint could not be resolved into a minimal set of states")
        e = min(candidates, key=lambda v: (degrees[v[0]], v[0]))
        ce = c[pos[e]]
        sub = -c / ce
        sub[pos[e]] = 0.0
        # derivative of the constraint: (j, i) -> (j, i + 1), eliminated states by their combinations
        dc = np.zeros(len(var))
        for v in present:
            dv = (v[0], v[1] + 1)
            dc[pos[dv]] += c[pos[v]]
        r_star = int(np.argmax(np.abs(nu)))
        E[r_star] = dc
        Bm[r_star] = 0.0
        for old, vec in combo.items():             # earlier combinations may contain e
            combo[old] = vec + vec[pos[e]] * sub
            combo[old][pos[e]] = 0.0
        combo[e] = sub
        E = E + np.outer(E[:, pos[e]], sub)
        E[:, pos[e]] = 0.0
        for old in combo:                           # rows may mention eliminated states again via dc
            col = E[:, pos[old]].copy()
            if np.any(col):
                E = E + np.outer(col, combo[old])
                E[:, pos[old]] = 0.0
    else:
        raise ValueError("state_space: no minimal realisation found")
    kept = [v for v in states if v not in combo]
    kidx = [pos[v] for v in kept]
    RT = E[:, top_idx]
    RZ = E[:, kidx]
    sol_z = -np.linalg.solve(RT, RZ)                 # tops = sol_z z + sol_u u
    sol_u = np.linalg.solve(RT, Bm)
    top_of = {t: i for i, t in enumerate(tops)}

    def express(v):
        """(row over kept states, row over inputs) of variable v."""
        if v in top_of:
            return sol_z[top_of[v]], sol_u[top_of[v]]
        if v in combo:
            zrow, urow = np.zeros(len(kept)), np.zeros(Bm.shape[1])
            for w in kept:
                zrow[kept.index(w)] += combo[v][pos[w]]
            return zrow, urow
        zrow = np.zeros(len(kept))
        zrow[kept.index(v)] = 1.0
        return zrow, np.zeros(Bm.shape[1])

    A = np.zeros((len(kept), len(kept)))
    B = np.zeros((len(kept), Bm.shape[1]))
    for i, (j, order) in enumerate(kept):
        A[i], B[i] = express((j, order + 1))
    outputs = [j for j in range(N) if degrees[j] >= 1]
    C = np.array([express((j, 0))[0] for j in outputs]).reshape(len(outputs), len(kept))
    return A, B, C, [(unknowns[j], order) for j, order in kept]


def _at(mats, x):
    """The matrix polynomial sum_k M_k x^k at one point."""
    return sum(M * x ** k for k, M in enumerate(mats))


class Model(LinearModel):
    """A linear shimmy model with generated evaluators.

    Use :func:`model` to construct.  All numeric methods take the parameters
    as keyword arguments (defaults from :attr:`parameters`); arrays broadcast
    against each other, e.g.
    ``m.is_stable(e=np.linspace(-1, 5, 601)[:, None], V=np.linspace(0.1, 20, 400))``.

    Attributes
    ----------
    key : str
        Variant key (``"trailing_wheel-single_point"``).
    name, tyre : str
    order : int
        Degree n of the characteristic polynomial.
    variable : str
        Variable of the polynomial: ``"p"`` (per unit non-dimensional distance,
        (6.12)-(6.13)), ``"s_"`` (non-dimensional time, (6.40)-(6.41)) or ``"s"``
        (time [rad/s], (6.31)).
    """

    kind = "polynomial"
    #: options of :meth:`boundary_plane` that :func:`~shimmy_sym.stability.tracing.trace` passes on
    plane_options = ("seed_grid",)
    si_tracing = True

    def __init__(self, key: str):
        self._init_metadata(key, load_metadata(key))
        self.order = int(self._meta["order"])
        self.variable = self._meta["variable"]

    def __repr__(self):
        return f"<shimmy_sym model {self.key!r}: order {self.order} in {self.variable}>"

    def _point_text(self, params, index) -> str:
        """``name=value, ...`` of the parameters at one flat index of a call (for error messages)."""
        cols, _ = self.validate(**params)
        return ", ".join(f"{n}={c[int(index)]:.6g}" for n, c in zip(self.parameter_specs, cols))

    def _columns_text(self, cols, index) -> str:
        """``name=value, ...`` of one point of flat columns (for error messages)."""
        return ", ".join(f"{n}={c[int(index)]:.6g}" for n, c in zip(self.parameter_specs, cols))

    def _evaluate_columns(self, cols, threads=None, kernel=True):
        """Coefficients (N, n+1) and minors (N, n) of flat columns: the kernel if available, else casadi."""
        kern = kernel_for(self.key) if kernel else None
        if kern is not None:
            coeffs, minors = kern.hurwitz(cols, threads)
        else:
            ev = evaluator(self.key)
            # no compiler: the evaluator's graph replayed in numpy (same bits, faster than the casadi VM),
            # unless the casadi path is forced (SHIMMY_SYM_NO_KERNEL=1)
            fast = not ev.compiled and kernel_enabled()
            coeffs, minors = numpy_kernel(self.key).hurwitz(cols) if fast else ev(cols)
        if not np.all(np.isfinite(coeffs)):
            # finite inputs, non-finite coefficients: an overflow, never a silent inf/nan result
            bad = int(np.argmax(~np.all(np.isfinite(coeffs), axis=-1)))
            raise ValueError(f"the characteristic coefficients of {self.key!r} overflow at "
                             f"{self._columns_text(cols, bad)}: the parameter values are outside the range a "
                             "double can evaluate")
        return coeffs, minors

    def _evaluate(self, params, threads=None):
        threads = check_threads(threads)
        cols, shape = self.validate(**params)
        coeffs, minors = self._evaluate_columns(cols, threads)
        return coeffs.reshape(shape + (self.order + 1,)), minors.reshape(shape + (self.order,))

    # ------------------------------------------------------------------ numerics
    def coefficients(self, *, threads=None, **params) -> np.ndarray:
        """Coefficients ``a_0..a_n`` [..., n+1], highest power first, normalised as printed ((6.13), (6.42), (6.31)).

        Parameters
        ----------
        threads : int, optional
            Threads of the SIMD kernel (1..64; default ``$SHIMMY_SYM_THREADS`` or 1).
        **params
            Parameter values by name (defaults from :attr:`parameters`); arrays broadcast.
        """
        return self._evaluate(params, threads)[0]

    def hurwitz(self, *, threads=None, **params) -> np.ndarray:
        """Hurwitz determinants ``H_1..H_n`` [..., n] of (6.16)/(6.45), evaluated nested (a_i first).

        Parameters
        ----------
        threads : int, optional
            Threads of the SIMD kernel (1..64; default ``$SHIMMY_SYM_THREADS`` or 1).
        **params
            Parameter values by name (defaults from :attr:`parameters`); arrays broadcast.
        """
        return self._evaluate(params, threads)[1]

    def is_stable(self, *, threads=None, **params) -> np.ndarray:
        """Asymptotic stability by the Hurwitz criterion, bool [...].

        Stable iff ``a_0 H_1, a_0^2 H_2, ...`` are all positive, i.e. all minors of
        the polynomial scaled to positive ``a_0`` are positive.  ``a_0 = 0`` (a
        root at infinity, order drop) counts as not stable.  Where the minors under- or overflow the point is
        decided by Routh's table on balanced coefficients.  Streamed in blocks (memory O(block) whatever the
        number of points; broadcast inputs are broadcast block by block); the compiled SIMD kernel decides
        the points when a C compiler is available (:mod:`shimmy_sym.numeric.kernel`), the casadi evaluator
        otherwise (or with ``SHIMMY_SYM_NO_KERNEL=1``), with the same verdicts.

        Parameters
        ----------
        threads : int, optional
            Threads over blocks of the SIMD kernel (1..64; default ``$SHIMMY_SYM_THREADS`` or 1).
        **params
            Parameter values by name (defaults from :attr:`parameters`); arrays broadcast.
        """
        threads = check_threads(threads)
        kern = kernel_for(self.key)
        if kern is None:
            values, shape = self.validated_values(**params)
            self._check_speeds(values)
            source = StreamedColumns(values, shape)
            out = np.empty(source.size, dtype=bool)
            for s, e, index in source.blocks():
                out[s:e] = self._stable_columns(source.columns(s, e, index))
            return out.reshape(shape)
        values, shape, verdict, flagged = self._walk(kern, "stable", params, threads)
        if flagged:            # non-finite coefficients or under/overflowing minors: the reference path decides
            for part in _flagged(verdict, 2):
                verdict[part] = self._stable_columns(_take(values, shape, part))
        return verdict.view(bool).reshape(shape)

    def _walk(self, kern, mode, params, threads):
        """Validated values and the kernel's walk of their grid (:meth:`Kernel.walk`), validation fused.

        The parameters the kernel reads are checked in its walk (finite, and the domain), the others here;
        an offending value is the one-line ``ValueError`` of :meth:`validated_values`, naming the parameter,
        its value and the broadcast index of the point.
        """
        fused = kern.__dict__.get("_fused")
        if fused is None:                   # the parameters the walk reads (and so checks)
            fused = kern._fused = frozenset(n for n, r in zip(self.parameter_specs, kern.deps.any(axis=0)) if r)
        values, shape = self._validated(params, fused=fused)
        if 0 in shape:                      # no point is walked: every value is checked here
            values, shape = self.validated_values(**params)
        self._check_speeds(values)          # (values outside V's domain are left to the fused validation)
        domains = [spec.domain for spec in self.parameter_specs.values()]
        try:
            out, flagged = kern.walk(mode, values, shape, domains, threads)
        except OutOfDomain as exc:
            raise self._domain_error(values, exc) from None
        return values, shape, out, flagged

    def _domain_error(self, values, exc) -> ValueError:
        """The one-line error of the first parameter (in :attr:`parameter_specs` order) that breaks its domain
        at the point the kernel's fused validation reported."""
        nd = len(exc.shape)
        index = np.unravel_index(exc.index, exc.shape) if exc.shape else ()
        for (name, spec), v in zip(self.parameter_specs.items(), values):
            own = (1,) * (nd - v.ndim) + v.shape
            if not all(a in (1, b) for a, b in zip(own, exc.shape)):
                continue
            x = float(v.reshape(own)[tuple(i if a != 1 else 0 for i, a in zip(index, own))])
            where = f" at broadcast index {tuple(int(i) for i in index)}" if nd and v.size > 1 else ""
            if not np.isfinite(x):
                return ValueError(f"parameter {name!r} must be finite (got {x}{where}); allowed range: {spec.allowed}")
            if spec.domain == "positive" and x <= 0:
                return ValueError(f"parameter {name!r} must be > 0 ({spec.description}); got {x!r}{where}")
            if spec.domain == "nonnegative" and x < 0:
                return ValueError(f"parameter {name!r} must be >= 0 ({spec.description}); got {x!r}{where}")
        return ValueError(f"a parameter of {self.key!r} is outside its domain at {exc}")   # not reached

    def _stable_columns(self, cols) -> np.ndarray:
        """The reference verdict (casadi evaluator, Routh on balanced coefficients) of flat columns, bool (N,)."""
        coeffs, minors = self._evaluate_columns(cols, kernel=False)
        sign = np.sign(coeffs[..., 0])
        stable = sign != 0
        # H_k is of degree k in the a_i: with tiny (or huge) coefficients the minors under- or overflow although
        # the polynomial is well defined; those points are decided on balanced coefficients instead (the
        # coefficients are finite here: _evaluate refuses overflowing ones).  Column by column: reductions
        # over the short last axis are several times slower than passes over whole columns.
        suspect = np.zeros(stable.shape, dtype=bool)
        with np.errstate(invalid="ignore"):
            for k in range(self.order):
                column = minors[..., k]
                stable &= (column * sign if k % 2 == 0 else column) > 0     # sign(a_0)^(k+1) H_(k+1) > 0
                size = np.abs(column)
                suspect |= ~(size >= 1e-250) | (size == np.inf)
        suspect &= sign != 0
        if np.any(suspect):
            stable = np.array(stable)
            verdict, defined = _routh_stable(coeffs[suspect])
            if not np.all(defined):
                bad = np.flatnonzero(suspect.ravel())[np.argmax(~defined)]
                raise ValueError(f"the stability of {self.key!r} cannot be decided in double precision at "
                                 f"{self._columns_text(cols, bad)}: the coefficients span more than the range of a "
                                 "double (parameter values outside the range it can evaluate)")
            stable[suspect] = verdict
        return stable

    def unstable_count(self, *, threads=None, **params) -> np.ndarray:
        """Number of characteristic roots with positive real part, int [...].

        From Routh's array of the coefficients, in the SIMD kernel's walk alongside the Hurwitz minors (the
        sign changes of its first column, streamed: no roots, memory O(block)).  Where a first-column entry
        vanishes or is not certain to its sign (a point on or near the Hurwitz boundary, or coefficients out
        of range) the point is counted by its roots instead (:meth:`unstable_modes`), which also decides
        every point without a compiler; so the count equals the eigenvalue count.

        Parameters
        ----------
        threads : int, optional
            Threads over blocks of the SIMD kernel (1..64; default ``$SHIMMY_SYM_THREADS`` or 1).
        **params
            Parameter values by name; arrays broadcast.
        """
        threads = check_threads(threads)
        names = list(self.parameter_specs)
        kern = kernel_for(self.key)
        if kern is None:
            values, shape = self.validated_values(**params)
            source = StreamedColumns(values, shape)
            out = np.empty(source.size, dtype=int)
            for s, e, index in source.blocks():
                pairs, real = self.unstable_modes(**dict(zip(names, source.columns(s, e, index))))
                out[s:e] = 2 * pairs + real
            return out.reshape(shape)
        values, shape, count, flagged = self._walk(kern, "count", params, threads)
        out = count.astype(int)
        if flagged:            # on or near the boundary (or out of range): the roots decide these points
            for part in _flagged(count, 255):
                pairs, real = self.unstable_modes(**dict(zip(names, _take(values, shape, part))))
                out[part] = 2 * pairs + real
        return out.reshape(shape)

    def unstable_modes(self, **params):
        """Right-half-plane roots split by kind: ``(oscillatory_pairs, real_roots)``, int arrays [...].

        A root counts as unstable when its real part exceeds ``1e-10 |root|``
        (roots on the imaginary axis to rounding are neutral).

        Parameters
        ----------
        **params
            Parameter values by name; arrays broadcast.
        """
        roots = self.eigenvalues(**params)
        tol = 1e-10 * np.maximum(np.abs(roots), 1e-300)
        rhp = roots.real > tol
        real = np.abs(roots.imag) <= 1e-12 * np.maximum(np.abs(roots), 1e-300)
        return (np.sum(rhp & ~real, axis=-1) // 2).astype(int), np.sum(rhp & real, axis=-1).astype(int)

    def rightmost(self, **params) -> np.ndarray:
        """All roots of the characteristic polynomial, sorted by decreasing real part (see :meth:`eigenvalues`).

        Parameters
        ----------
        **params
            Parameter values by name; arrays broadcast.
        """
        return self.eigenvalues(**params)

    def boundary_plane(self, x, y, fixed: dict, seed_grid=(41, 41)):
        """The Hurwitz boundary plane (``a_n = 0``, ``H_{n-1} = 0``) of two parameters, for the tracer.

        Parameters
        ----------
        x, y : tuple (name, lo, hi)
            Parsed chart axes.
        fixed : dict
            Scalar values of the other parameters.
        seed_grid : int or (int, int)
            Nodes of the coarse seed grid per axis (at least 3).

        Returns
        -------
        HurwitzPlane
        """
        from shimmy_sym.numeric.hurwitz_plane import HurwitzPlane
        cols, _ = self.validate(**{**fixed, x[0]: x[1], y[0]: y[1]})
        return HurwitzPlane(self, x, y, [c[0] for c in cols], seed_grid=seed_grid)

    def mapped_boundary_plane(self, x, y, base, transform, seed_grid=(41, 41)):
        """The Hurwitz plane in coordinates ``(X, Y)`` that ``transform`` maps onto parameter vectors.

        Parameters
        ----------
        x, y : tuple (name, lo, hi)
            The axes (SI quantities).
        base : ndarray
            A parameter vector of the plane (at the box corner).
        transform : callable
            ``transform(X, Y) -> parameter vectors (..., P)``.
        seed_grid : int or (int, int)
            Nodes of the coarse seed grid per axis.

        Returns
        -------
        HurwitzPlane
        """
        from shimmy_sym.numeric.hurwitz_plane import HurwitzPlane
        return HurwitzPlane(self, x, y, base, transform=transform, seed_grid=seed_grid)

    def eigenvalues(self, **params) -> np.ndarray:
        """Roots of the characteristic polynomial, complex [..., n], in :attr:`variable`.

        Sorted by decreasing real part (ties: increasing imaginary part).  For
        ``trailing_wheel`` they are path-Laplace roots ``p``; convert with
        :func:`path_to_time`.

        Parameters
        ----------
        **params
            Parameter values by name (defaults from :attr:`parameters`); arrays broadcast.
        """
        self._check_speeds(self.validated_values(**params)[0])
        coeffs = self.coefficients(**params)
        shape = coeffs.shape[:-1]
        c = coeffs.reshape(-1, self.order + 1)
        if np.any(c[:, 0] == 0):
            raise ValueError(f"leading coefficient a_0 is zero at {self._point_text(params, np.argmax(c[:, 0] == 0))}: "
                             "the polynomial drops order (a root at infinity)")
        n = self.order
        comp = np.zeros((c.shape[0], n, n))
        with np.errstate(all="ignore"):
            comp[:, 0, :] = -c[:, 1:] / c[:, :1]
        if not np.all(np.isfinite(comp[:, 0, :])):
            bad = int(np.argmax(~np.all(np.isfinite(comp[:, 0, :]), axis=-1)))
            raise ValueError(f"the roots of {self.key!r} overflow (coefficient ratios beyond double range) at "
                             f"{self._point_text(params, bad)}: the parameter values are outside the range a double "
                             "can evaluate")
        comp[:, np.arange(1, n), np.arange(n - 1)] = 1.0
        roots = np.linalg.eigvals(comp)
        order = np.lexsort((roots.imag, -roots.real), axis=-1)
        roots = np.take_along_axis(roots, order, axis=-1)
        return roots.reshape(shape + (n,))

    # ------------------------------------------------------------------ state space
    def _matrix_polynomial(self, params):
        info = self._meta.get("laplace")
        if not info:
            raise ValueError(f"state_space is not available for {self.key!r}: its order follows from the "
                             "non-holonomic constraint (6.29) and its matrix keeps m_A (eliminated only from the "
                             "determinant)")
        laplace = load_function(self.key, "laplace")
        for name, value in params.items():
            if np.ndim(value) != 0:
                raise ValueError(f"state_space takes scalar parameters; {name!r} has shape {np.shape(value)}")
        cols, _ = self.validate(**params)
        vec = np.array([c[0] for c in cols])
        return [np.array(M.full()) for M in laplace.call([vec])]

    def state_space(self, inputs=None, time: bool = True, control: bool = False, **params):
        """A minimal state-space realisation ``x' = A x + B u``, ``y = C x + D u`` in the model's own variables.

        Built from the model's equations of motion (the non-dimensional Laplace matrix ``M`` of (6.12);
        (6.37)-(6.39)): the states are the motion variables and their derivatives up to one below the
        highest that occurs (``psi, dpsi/dt, y, dy/dt, v_1`` for yaw_lateral); kinematic constraints such
        as (6.9) or (6.39) eliminate the variables they fix (their derivative replaces them where the tyre lag
        (6.7) needs it), and the algebraic unknowns (tyre force, moment, slip angle) are solved for.  The
        result has exactly ``n = order`` states, so ``eig(A)`` are the characteristic roots, each once, and the
        transfer functions are the model's ``[M^-1]_{j r}``.

        Parameters
        ----------
        inputs : list of str, optional
            Equation numbers (as in :attr:`equations`, e.g. ``"6.1"``) whose
            right-hand side gets an external input (a non-dimensional moment or
            force).  Default: every dynamic equation of the mechanism
            (``(6.1)`` for the trailing wheel, ``(6.37)`` and ``(6.38)`` for yaw_lateral).
        time : bool
            ``True`` (default): derivatives with respect to non-dimensional time
            (6.40).  ``False``: with respect to the model's own variable (path
            ``s/a_o`` for the trailing wheel, (6.12)).
        control : bool
            Return a ``control.StateSpace`` carrying the state, input and output names (python-control
            must be installed: ``pip install 'shimmy_sym[control]'``).
        **params
            Scalar parameter values.

        Returns
        -------
        (A, B, C, D) : tuple of ndarray
            ``n`` states (names: :meth:`state_space_names`), one input per entry of ``inputs``, outputs the
            motion variables.
        """
        info = self._meta.get("laplace") or {}
        mats = self._matrix_polynomial(params)
        labels = info["equations"]
        if inputs is None:
            top = mats[-1]
            inputs = [labels[i] for i in range(top.shape[0]) if np.any(top[i] != 0)]
        if isinstance(inputs, str):
            inputs = [inputs]
        if not isinstance(inputs, (list, tuple)) or not all(isinstance(r, str) for r in inputs):
            raise TypeError(f"inputs must be a list of equation numbers such as {labels[:1]}, got {inputs!r}")
        bad = [r for r in inputs if r not in labels]
        if bad:
            raise ValueError(f"unknown input equation {bad[0]!r}; equations are {labels}")
        rows = [labels.index(r) for r in inputs]
        A, B, C, names = _minimal_realisation(mats, info["degrees"], info["unknowns"], rows)
        if A.shape[0] != self.order:
            raise RuntimeError(f"state_space: {A.shape[0]} states for a polynomial of order {self.order}")
        D = np.zeros((C.shape[0], B.shape[1]))
        wrt = "s"
        if time and self.variable == "p":
            # d/dt_ = V d/ds (6.40): time derivatives as states, x_t = S x with S = diag(V^i)
            Vnd = float(params.get("V"))
            scale = np.array([Vnd ** order for _, order in names])
            A = scale[:, None] * (Vnd * A) / scale[None, :]
            B = scale[:, None] * (Vnd * B)
            C = C / scale[None, :]
            wrt = "t"
        elif self.variable != "p":
            wrt = "t"
        state_names = [_state_name(u, order, wrt) for u, order in names]
        if control:
            try:
                import control as ct
            except ImportError:
                raise ValueError("control=True needs python-control: pip install 'shimmy_sym[control]'") from None
            # python-control signal names may not contain '.': u_6_1 is the input of equation (6.1)
            return ct.ss(A, B, C, D, inputs=["u_" + re.sub(r"\W", "_", str(r)) for r in inputs],
                         outputs=self.state_space_names()["outputs"],
                         states=[re.sub(r"[^\w/]", "_", n) for n in state_names])
        return A, B, C, D

    def mode_shapes(self, **params) -> list:
        """Eigenvalues with their mode shapes (eigenvectors of the model's own Laplace matrix).

        For every root ``x`` of the characteristic polynomial the null vector of
        ``M(x)`` (non-dimensional, as in :meth:`state_space`) gives the complex
        amplitudes of all unknowns; they are scaled so that the largest motion
        variable has amplitude 1 and phase 0.  Ratios such as ``ybar / psi``
        (Table 6.1, Figs 6.18-6.19) follow directly.

        Parameters
        ----------
        **params
            Scalar parameter values.

        Returns
        -------
        list of dict
            In the order of :meth:`eigenvalues`: ``{"root": complex, "shape": {unknown: complex}}``.
        """
        info = self._meta.get("laplace") or {}
        mats = self._matrix_polynomial(params)
        roots = self.eigenvalues(**params)
        motion = [j for j, d in enumerate(info["degrees"]) if d >= 1]
        out = []
        for x in np.atleast_1d(roots):
            Mx = _at(mats, x)
            _, _, vh = np.linalg.svd(Mx)
            v = vh[-1].conj()
            big = v[motion][np.argmax(np.abs(v[motion]))]
            v = v / big
            out.append({"root": complex(x), "shape": {info["unknowns"][j]: complex(v[j]) for j in range(len(v))}})
        return out

    def modal_roots(self, re_min: float = -1.0, n_roots: int = 16, **params) -> dict:
        """Every root at many parameter points, with the null vectors of the Laplace matrix (batched).

        The roots are those of :meth:`eigenvalues` (the characteristic polynomial); for each root ``x`` the null
        vector of ``M(x) = sum_k M_k x^k`` (the equations of motion before the determinant, as in
        :meth:`mode_shapes`) gives the amplitudes of the unknowns.  The Laplace matrices of all points come
        from one mapped call of the generated function, the null vectors from one stacked SVD.

        Parameters
        ----------
        re_min : float
            Not used (every root is returned); accepted for the common interface of delay models.
        n_roots : int
            Not used (all n roots).
        **params
            Parameter values by name; arrays broadcast (flattened to N points).

        Returns
        -------
        dict
            ``roots`` (N, n) in :attr:`variable`; ``amplitudes`` (N, n, U) over ``unknowns`` or ``None``
            (rigid_wheel: no Laplace matrix); ``states`` ``[(unknown, order), ...]`` and ``state_names`` of
            :meth:`state_space_names` (time derivatives); ``strip`` ``None`` (every root).
        """
        cols, _ = self.validate(**params)
        roots = np.asarray(self.eigenvalues(**dict(zip(self.parameter_specs, cols))))
        info = self._meta.get("laplace")
        out = {"roots": roots, "amplitudes": None, "unknowns": [], "states": [], "state_names": [], "strip": None}
        if not info:
            return out
        fn = load_function(self.key, "laplace")
        N = len(cols[0])
        mats = []
        for M in fn.map(N)(np.stack(cols, axis=0)):
            arr = np.array(M.full(), dtype=float)
            mats.append(arr.reshape(arr.shape[0], N, -1).transpose(1, 0, 2))
        x = roots[..., None, None]
        Mx = sum(Mk[:, None, :, :] * x ** k for k, Mk in enumerate(mats))       # (N, n, U, U)
        names = self.state_space_names(time=True)["states"]
        out.update(amplitudes=_null_vectors(Mx), unknowns=list(info["unknowns"]), state_names=names,
                   states=[_parse_state_name(n) for n in names])
        return out

    def state_space_names(self, time: bool = True) -> dict:
        """Names of the states, outputs (motion variables) and equations (possible inputs) of :meth:`state_space`.

        Parameters
        ----------
        time : bool
            As for :meth:`state_space`: state derivatives with respect to time (``dpsi/dt``) or, for the
            trailing wheel with ``time=False``, to the path (``dpsi/ds``).
        """
        info = self._meta.get("laplace")
        if not info:
            raise ValueError(f"state_space is not available for {self.key!r}")
        outputs = [u for u, d in zip(info["unknowns"], info["degrees"]) if d >= 1]
        # which variables the constraints eliminate follows from the structure of the equations: any generic
        # parameter point gives the same names
        generic = {n: (s.default if s.default not in (None, 0.0) else 1.2345) for n, s in self.parameter_specs.items()}
        mats = self._matrix_polynomial(generic)
        _, _, _, names = _minimal_realisation(mats, info["degrees"], info["unknowns"], [])
        wrt = "s" if (self.variable == "p" and not time) else "t"
        return {"states": [_state_name(u, order, wrt) for u, order in names], "outputs": outputs,
                "equations": info["equations"]}

    # ------------------------------------------------------------------ symbolics (lazy)
    def _derived(self):
        if not hasattr(self, "_derived_cache"):
            # the one upward import of the numeric side: symbolic attributes are optional and lazy
            from shimmy_sym.symbolic.pipeline import derive, derive_definition
            user = user_definition(self.key)
            self._derived_cache = derive_definition(user) if user is not None else derive(self.name, self.tyre)
        return self._derived_cache

    @property
    def char_poly(self):
        """Characteristic polynomial (sympy Poly in :attr:`variable`; non-dimensional except rigid_wheel)."""
        return self._derived().char_poly

    @property
    def equations(self):
        """Dimensional equations of motion as ``(book number, sympy.Eq)`` pairs."""
        return self._derived().definition.equations

    @property
    def conditions(self):
        """Stability conditions (:class:`~shimmy_sym.symbolic.pipeline.Condition`), reduced as in the text."""
        return self._derived().conditions
