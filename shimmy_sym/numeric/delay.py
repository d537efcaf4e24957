"""Models with tyre memory (Von Schlippe, exact string; trailing wheel and yaw-lateral): quasi-polynomial numerics, no sympy.

``make derive`` (``derivations/derive_delay.py``) writes, per variant, the coefficients ``c_jk`` of the
characteristic quasi-polynomial ``Q(p) = sum_jk c_jk p^k E^j``, ``E = e^{-2 a p}`` (path variable p of
(6.12)), as a casadi Function of the parameters with its Jacobian.  The entire characteristic function
is ``F(p) = Q(p) / p^m`` (``m = p_power``).  Here:

* :meth:`DelayModel.characteristic_function` - ``F`` at any complex p;
* :meth:`DelayModel.unstable_count` - right-half-plane zeros by the argument principle along the
  imaginary axis: for a retarded quasi-polynomial of leading degree ``d`` without zeros on the axis,
  ``N = d/2 - (1/pi) [arg F(i w)]_{w=0}^{inf}`` (the large right half circle adds ``d pi``); the phase
  is followed on an adaptively refined grid up to a frequency beyond which the leading term dominates
  (then the rest of the phase is known), and N must come out an integer;
* :meth:`DelayModel.rightmost_roots` - roots right of a vertical line by vectorised Newton from a grid
  of starting points, checked against the argument-principle count (an independent reference for the
  D-subdivision boundaries of :func:`shimmy_sym.stability.dsubdivision.trace_delay`).
"""
from __future__ import annotations

import math
import threading

import numpy as np

from shimmy_sym.numeric.base import LinearModel
from shimmy_sym.numeric.loader import load_function
from shimmy_sym.numeric.registry import load_metadata
from shimmy_sym.numeric.spectral import (MAX_NODES, DelayStateSpace, SpectralApproximation, characteristic_dde,
                                         generator_matrix, nodes_for, root_bound)

__all__ = ["DelayModel"]


class DelayModel(LinearModel):
    """Trailing wheel or yaw-lateral system with the Von Schlippe or exact-string tyre: a quasi-polynomial.

    Parameters are those of the straight-tangent trailing wheel (``a > 0`` here; no ``t`` with
    ``tyre_forces="string"``); arrays broadcast.  Roots are path-Laplace roots p (6.12).

    Attributes
    ----------
    key, name, tyre, tyre_forces : str
    order : int
        Leading degree d of the entire characteristic function ``Q / p^m``.
    variable : str
        ``"p"``.
    """

    kind = "delay"
    #: SI charts (:func:`shimmy_sym.dimensional.trace_dimensional`) through :meth:`mapped_boundary_plane`
    si_tracing = True
    #: options of :meth:`boundary_plane` that :func:`~shimmy_sym.stability.tracing.trace` passes on
    plane_options = ("omega_max", "n_omega", "count_grid")

    def __init__(self, key: str):
        meta = load_metadata(key)
        self._init_metadata(key, meta)
        self.tyre_forces = meta["tyre_forces"]
        self.variable = "p"
        self.shape = tuple(meta["shape"])           # (J + 1, K + 1)
        self.p_power = int(meta["p_power"])
        self.order = int(meta["order"]) - self.p_power
        # compiled C, else the casadi VM; one map buffer per point count and thread (buffers are not shareable)
        self._fn = load_function(key, "quasi", meta.get("c_name"))
        self._local = threading.local()

    def __repr__(self):
        return f"<shimmy_sym delay model {self.key!r}: quasi-polynomial, leading degree {self.order} in p>"

    # ------------------------------------------------------------------ coefficients
    def coefficient_arrays(self, P, jacobian=False):
        """Quasi-polynomial coefficients ``c`` (N, J+1, K+1) [and their Jacobian ``dc`` (N, J+1, K+1, P)].

        The raw, unbroadcast form of :meth:`coefficients` for the tracer's Newton steps.

        Parameters
        ----------
        P : array_like, shape (N, P)
            Parameter vectors in :attr:`parameter_specs` order.
        jacobian : bool
            Also return the Jacobian with respect to the parameters.
        """
        P = np.ascontiguousarray(np.atleast_2d(np.asarray(P, dtype=float)))
        N, n_par = P.shape
        J1, K1 = self.shape
        if N == 0:
            c = np.zeros((0, J1, K1))
            return (c, np.zeros((0, J1, K1, n_par))) if jacobian else c
        maps = getattr(self._local, "maps", None)
        if maps is None:
            maps = self._local.maps = {}
        if N not in maps:
            if len(maps) > 32:
                maps.clear()
            maps[N] = self._fn.map(N).buffer()
        buf, trigger = maps[N]
        # casadi buffers are column-major: (n_par, N) input is P row by row; outputs likewise
        c = np.empty((N, J1 * K1))
        dc = np.empty((N, n_par, J1 * K1))
        buf.set_arg(0, memoryview(P))
        buf.set_res(0, memoryview(c))
        buf.set_res(1, memoryview(dc))
        trigger()
        if not np.all(np.isfinite(c)):
            bad = int(np.argmax(~np.all(np.isfinite(c), axis=1)))
            at = ", ".join(f"{n}={v:.6g}" for n, v in zip(self.parameter_specs, P[bad]))
            raise ValueError(f"the quasi-polynomial coefficients of {self.key!r} overflow at {at}: the parameter "
                             "values are outside the range a double can evaluate")
        c = c.reshape(N, J1, K1)
        if not jacobian:
            return c
        return c, dc.transpose(0, 2, 1).reshape(N, J1, K1, n_par)

    def _params_matrix(self, params, speeds: bool = True):
        """(points x parameters matrix, shape); ``speeds``: refuse speeds outside the verified range (verdicts,
        counts, roots; not for plain evaluations of the coefficients)."""
        cols, shape = self.validate(**params)
        if speeds:
            self._check_speeds(cols)
        return np.stack(cols, axis=-1), shape

    def coefficients(self, **params) -> np.ndarray:
        """Quasi-polynomial coefficients ``c_jk`` [..., J+1, K+1] (``Q = sum c_jk p^k e^{-2 a p j}``).

        Parameters
        ----------
        **params
            Parameter values by name (defaults from :attr:`parameters`); arrays broadcast.
        """
        P, shape = self._params_matrix(params, speeds=False)
        return self.coefficient_arrays(P).reshape(shape + self.shape)

    # ------------------------------------------------------------------ the characteristic function
    #: terms of F's Taylor series at p = 0, used where |2 a J p| <= 1 (remainder below 1/SERIES_TERMS!)
    SERIES_TERMS = 28

    def _series(self, c, a, n_terms=None):
        """Taylor coefficients ``f_n`` (N, n_terms) of ``F = Q / p^m`` at 0: the coefficient of ``p^(m+n)`` of
        ``Q = sum_jk c_jk p^k E^j``, ``E^j = sum_r (-2 a j p)^r / r!`` (the singularity at 0 is removable)."""
        n_terms = self.SERIES_TERMS if n_terms is None else n_terms
        # the Newton steps of rightmost_roots ask for the same few rows again and again: remember the last
        # small request of this thread (per-thread, so evaluators stay thread-safe; read-only result)
        key = None
        if c.shape[0] <= 16:
            key = (n_terms, c.shape, c.dtype.str, c.tobytes(), a.dtype.str, np.asarray(a).tobytes())
            last = getattr(self._local, "series", None)
            if last is not None and last[0] == key:
                return last[1]
        out = self._series_terms(c, a, n_terms)
        if key is not None:
            out.setflags(write=False)
            self._local.series = (key, out)
        return out

    def _series_terms(self, c, a, n_terms):
        """The Taylor coefficients of :meth:`_series`, computed."""
        J1, K1 = self.shape
        m = self.p_power
        out = np.zeros((c.shape[0], n_terms))
        # all n at once for each (j, k), in the same (j, k) order and with the same operations per entry as
        # the scalar recurrence out[:, n] += c_jk * x^r / r!  (r = m + n - k): bit-identical, n_terms x fewer
        # numpy calls (this sat inside every Newton step of rightmost_roots)
        r_max = m + n_terms - 1
        fact = np.array([math.factorial(r) for r in range(r_max + 1)], dtype=float)
        for j in range(J1):
            x = -2.0 * a * j
            if j:
                powers = np.stack([x ** r for r in range(r_max + 1)], axis=1)          # (N, r_max + 1)
            else:
                powers = np.broadcast_to(np.array([float(r == 0) for r in range(r_max + 1)]),
                                         (c.shape[0], r_max + 1))
            for k in range(K1):
                n0 = max(k - m, 0)                     # k <= m + n
                if n0 >= n_terms:
                    continue
                r = np.arange(m + n0 - k, m + n_terms - k)
                out[:, n0:] += c[:, j, k][:, None] * powers[:, r] / fact[r]
        return out

    def _near_zero(self, a, p):
        """Where ``F`` is evaluated by its series: ``|2 a J p| <= 1`` (direct evaluation cancels there:
        ``Q(p) ~ F(0) p^m`` is a sum of much larger terms)."""
        J = max(self.shape[0] - 1, 1)
        return np.abs(p) * (2.0 * J * np.maximum(a, 1e-300))[:, None] <= 1.0

    def _F_small(self, c, a, p, mask):
        """``F(p)`` by its series at the entries ``mask`` of ``p`` (N, W); other entries 0."""
        out = np.zeros(p.shape, dtype=complex)
        rows = np.flatnonzero(mask.any(axis=1))
        if not len(rows):
            return out
        f = self._series(c[rows], a[rows])
        pr = np.where(mask[rows], p[rows], 0.0)
        acc = np.zeros(pr.shape, dtype=complex)
        for n in range(f.shape[1] - 1, -1, -1):             # Horner
            acc = acc * pr + f[:, n][:, None]
        out[rows] = np.where(mask[rows], acc, 0.0)
        return out

    def _F(self, c, a, p):
        """F(p) = Q(p) / p^m for coefficient sets c (N, J+1, K+1), half lengths a (N,), points p (N, W).

        Near ``p = 0`` (:meth:`_near_zero`) by its Taylor series: the singularity of ``Q / p^m`` is removable
        and the direct quotient loses all precision there (``F(0)`` was NaN, ``F(1e-8)`` wrong in the first
        digit)."""
        p = np.asarray(p, dtype=complex)
        small = self._near_zero(a, p)
        with np.errstate(all="ignore"):
            direct = self._F_direct(c, a, p)
        return np.where(small, self._F_small(c, a, p, small), direct) if small.any() else direct

    def _F_direct(self, c, a, p):
        """``Q(p) / p^m`` as written (exact away from 0)."""
        J1, K1 = self.shape
        p = np.asarray(p, dtype=complex)
        out = np.zeros(p.shape, dtype=complex)
        E = np.exp(-2.0 * a[:, None] * p)
        Ej = np.ones_like(p)
        for j in range(J1):
            poly = np.zeros_like(p)
            for k in range(K1 - 1, -1, -1):
                poly = poly * p + c[:, j, k][:, None]
            out += poly * Ej
            Ej = Ej * E
        return out / p ** self.p_power if self.p_power else out

    def _dF(self, c, a, p):
        """dF/dp (same shapes as :meth:`_F`); near 0 from the series (:meth:`_F`)."""
        p = np.asarray(p, dtype=complex)
        small = self._near_zero(a, p)
        with np.errstate(all="ignore"):
            direct = self._dF_direct(c, a, p)
        if not small.any():
            return direct
        out = np.zeros(p.shape, dtype=complex)
        rows = np.flatnonzero(small.any(axis=1))
        f = self._series(c[rows], a[rows])
        pr = np.where(small[rows], p[rows], 0.0)
        acc = np.zeros(pr.shape, dtype=complex)
        for n in range(f.shape[1] - 1, 0, -1):              # Horner on sum n f_n p^(n-1)
            acc = acc * pr + n * f[:, n][:, None]
        out[rows] = acc
        return np.where(small, out, direct)

    def _dF_direct(self, c, a, p):
        """dF/dp as written (exact away from 0)."""
        J1, K1 = self.shape
        p = np.asarray(p, dtype=complex)
        m = self.p_power
        out = np.zeros(p.shape, dtype=complex)
        E = np.exp(-2.0 * a[:, None] * p)
        for j in range(J1):
            Ej = E ** j
            for k in range(K1):
                ck = c[:, j, k][:, None]
                if not np.any(ck):
                    continue
                out += ck * Ej * p ** (k - m) * ((k - m) / p - 2.0 * a[:, None] * j)
        return out

    def _F_at_zero(self, c, a):
        """F(0) = coefficient of p^m in Q's Taylor series (E = sum (-2 a j p)^r / r!)."""
        m = self.p_power
        J1, _ = self.shape
        out = np.zeros(c.shape[0])
        for j in range(J1):
            for k in range(m + 1):
                r = m - k
                out += c[:, j, k] * (-2.0 * a * j) ** r / math.factorial(r)
        return out

    def characteristic_function(self, p, **params) -> np.ndarray:
        """``F(p) = Q(p) / p^m`` at complex ``p`` for one parameter set (zeros = characteristic roots).

        Parameters
        ----------
        p : complex or array
            Path-Laplace variable (6.12).
        **params
            Scalar parameter values.
        """
        P, shape = self._params_matrix(params, speeds=False)
        if shape != ():
            raise ValueError("characteristic_function takes scalar parameters")
        c = self.coefficient_arrays(P)
        a = P[:, list(self.parameter_specs).index("a")]
        pp = np.asarray(p, dtype=complex)
        return self._F(c, a, pp.reshape(1, -1)).reshape(pp.shape)

    # ------------------------------------------------------------------ argument principle
    def _tail_frequency(self, c):
        """Omega beyond which the leading term dominates: |rest| <= |lead|/2 for w >= Omega."""
        J1, K1 = self.shape
        lead = np.abs(c[:, 0, K1 - 1])
        rest = np.abs(c).sum(axis=(1, 2)) - lead
        return 2.0 * np.maximum(1.0, rest / lead)

    #: most phase samples per parameter point of the argument-principle count (memory and time stay bounded)
    MAX_PHASE_SAMPLES = 200_000

    #: geometric intervals of ``[R 1e-5, R]`` on which the dominance of the undelayed part is tested
    N_INTERVALS = 8
    #: fewest phase steps per interval where the delayed terms may dominate
    MIN_STEPS = 3

    def _counts(self, P, mark: bool = False):
        """Right-half-plane zero counts and the real-root parity for parameter vectors P (N, n).

        The argument principle along the imaginary axis, vectorised over points and intervals.  With the
        characteristic DDE of :func:`~shimmy_sym.numeric.spectral.characteristic_dde`,
        ``F = P_0(p) (1 + r(p))``: ``P_0`` the undelayed polynomial (its roots by a batched companion
        eigenvalue problem), ``r`` the delayed and distributed terms over ``P_0``.  ``[0, R]`` (R the root
        bound of :func:`~shimmy_sym.numeric.spectral.root_bound`; beyond it ``|r| < 1/2`` and the leading
        term fixes the rest of the phase) is cut into ``[0, 1e-3 R]`` and :attr:`N_INTERVALS` geometric
        intervals.  On each, a rigorous bound ``|r| <= sum |b_jk| w_hi^k + int |w| / (|b_0d| prod dist(r_i,
        interval))`` is taken: where it is below 1/2, ``1 + r`` cannot wind, so the phase change is that of
        ``P_0`` (exact, from its roots) plus the principal change of ``F/P_0`` between the interval's ends;
        elsewhere the phase of F is followed on 16 samples per turn of the delay term (at least
        :attr:`MIN_STEPS` per interval), steps above 0.3 rad bisected.  ``N = d/2 - (1/pi) [arg F]_0^inf`` must come out an integer.

        A root on the contour leaves the count undefined (``F(0) = 0`` to rounding, or ``N`` more than 1/4
        from an integer): a ``ValueError`` naming the point, or with ``mark`` a negative count there
        (-1: a root at p = 0, -2: elsewhere on the axis).
        """
        P = np.ascontiguousarray(np.atleast_2d(np.asarray(P, dtype=float)))
        if not len(P):
            return np.zeros(0, dtype=int), np.zeros(0, dtype=bool)
        counts = np.empty(len(P), dtype=int)
        odd = np.empty(len(P), dtype=bool)
        reason = np.empty(len(P), dtype=int)
        step = 20000
        for s in range(0, len(P), step):
            sl = slice(s, s + step)
            counts[sl], odd[sl], reason[sl] = self._counts_block(P[sl])
        if np.any(reason):
            if not mark:
                i = int(np.argmax(reason != 0))
                at = ", ".join(f"{n}={v:.6g}" for n, v in zip(self.parameter_specs, P[i]))
                where = "at p = 0 (F(0) = 0)" if reason[i] == 1 else "on or next to the imaginary axis"
                raise ValueError(f"the root count of {self.key!r} is not defined at {at}: a characteristic root lies "
                                 f"{where}, on the contour of the argument principle (the point is not "
                                 "asymptotically stable: is_stable is False there)")
            counts = np.where(reason != 0, -reason, counts)
        return counts, odd

    def _check_dde(self, P, b, R):
        """ValueError naming the point where the leading coefficient vanishes or the root bound overflows."""
        lead = b[:, 0, -1]
        bad = ~(np.isfinite(R) & (np.abs(lead) > 1e-300) & np.isfinite(lead))
        if np.any(bad):
            i = int(np.argmax(bad))
            at = ", ".join(f"{n}={v:.6g}" for n, v in zip(self.parameter_specs, P[i]))
            raise ValueError(f"the characteristic function of {self.key!r} degenerates at {at}: its leading "
                             f"coefficient is {lead[i]:.3g} (the root bound {R[i]:.3g}); the parameter values are "
                             "outside the range a double can evaluate (e.g. V too small)")

    def _axis_phase_values(self, c, tau, w):
        """``G(w) = Q(i w) (-i)^m`` (same phase as ``F(i w)`` for w > 0) in real arithmetic: ``(re, im)``.

        ``c`` (M, J+1, K+1), ``tau`` (M,), ``w`` (M, W) real.
        """
        J1, K1 = self.shape
        w2 = w * w
        re = np.zeros_like(w)
        im = np.zeros_like(w)
        for j in range(J1):
            A = np.zeros_like(w)
            B = np.zeros_like(w)
            for k in range((K1 - 1) // 2 * 2, -1, -2):          # even powers: (i w)^k = (-1)^(k/2) w^k
                A = A * w2 + ((-1) ** (k // 2)) * c[:, j, k][:, None]
            for k in range((K1 - 2) // 2 * 2 + 1, 0, -2):       # odd powers: i (-1)^((k-1)/2) w^k
                B = B * w2 + ((-1) ** ((k - 1) // 2)) * c[:, j, k][:, None]
            B = B * w
            if j == 0:
                re += A
                im += B
            else:
                th = j * tau[:, None] * w
                cs, sn = np.cos(th), np.sin(th)
                re += A * cs + B * sn
                im += B * cs - A * sn
        m = self.p_power % 4
        if m == 1:
            re, im = im, -re
        elif m == 2:
            re, im = -re, -im
        elif m == 3:
            re, im = -im, re
        small = self._near_zero(0.5 * tau, w)
        if self.p_power and small.any():     # G = w^m F(i w): F from its series where Q cancels
            G = self._F_small(c, 0.5 * tau, 1j * w, small) * np.where(small, w, 1.0) ** self.p_power
            re, im = np.where(small, G.real, re), np.where(small, G.imag, im)
        return re, im

    def _counts_block(self, P):
        """:meth:`_counts` for one block of points."""
        c = self.coefficient_arrays(P)
        a = P[:, list(self.parameter_specs).index("a")]
        tau = 2.0 * a
        b, kernel = characteristic_dde(c, tau, self.p_power)
        with np.errstate(all="ignore"):
            R = root_bound(b, kernel, tau, 0.0)
        self._check_dde(P, b, R)
        N, J1, d1 = b.shape
        d = d1 - 1
        J = max(J1 - 1, 1)
        lead = b[:, 0, d]
        # roots of the undelayed polynomial P_0 (companion matrices, batched)
        r0 = _polynomial_roots(b[:, 0, :])                                           # (N, d)
        edges = np.concatenate([np.zeros((N, 1)), R[:, None] * np.geomspace(1e-3, 1.0, self.N_INTERVALS + 1)[None, :]],
                               axis=1)                                               # (N, n_int + 2)
        lo, hi = edges[:, :-1], edges[:, 1:]
        # bound of |r| on every interval
        num = np.zeros_like(hi)
        for j in range(1, J1):
            for k in range(d):
                num += np.abs(b[:, j, k])[:, None] * hi ** k
        if kernel.shape[1] and kernel.shape[2]:
            jt = tau[:, None] * np.arange(1, J1)[None, :]
            n = np.arange(1, kernel.shape[2] + 1)
            fact = np.array([math.factorial(int(q)) for q in n], dtype=float)
            num += (np.abs(kernel) * jt[:, :, None] ** n[None, None, :] / fact).sum(axis=(1, 2))[:, None]
        den = np.abs(lead)[:, None] * np.ones_like(hi)
        for i in range(d):
            x, y = r0[:, i].real[:, None], r0[:, i].imag[:, None]
            den = den * np.hypot(x, y - np.minimum(np.maximum(y, lo), hi))
        with np.errstate(divide="ignore", invalid="ignore"):
            dense = ~(num < 0.5 * den)
        dense[:, 0] = True                                   # [0, 1e-3 R] always sampled (F(0) from its series)
        F0 = self._F_at_zero(c, a)
        total = np.zeros(N)
        with np.errstate(all="ignore"):
            gr, gi = self._axis_phase_values(c, tau, edges)
            Ge = gr + 1j * gi
            Ge[:, 0] = F0
            # intervals where 1 + r cannot wind: P_0's exact phase change plus the principal change of F / P_0
            # (over the whole (N, intervals) array: cheaper than gathering the few dense ones out)
            Zr = 1j * edges[:, :, None] - r0[:, None, :]                                # (N, E, d)
            dp = np.angle(Zr[:, 1:, :] / Zr[:, :-1, :]).sum(axis=2)
            g = Ge / Zr.prod(axis=2)
            smooth = dp + np.angle(g[:, 1:] / g[:, :-1])
            total += np.where(dense, 0.0, smooth).sum(axis=1)
            # dense intervals: samples, 16 per turn of e^{-i w J tau}, at least MIN_STEPS steps
            qi, qk = np.nonzero(dense)
            length = hi[qi, qk] - lo[qi, qk]
            steps = np.maximum(self.MIN_STEPS, np.ceil(16.0 * length * J * tau[qi] / (2 * math.pi))).astype(np.int64)
            if np.any(steps > self.MAX_PHASE_SAMPLES):
                i = qi[int(np.argmax(steps))]
                raise ValueError(f"parameter 'a' = {a[i]:.6g} (with these coefficients) makes the delay term "
                                 f"e^(-2 a p) turn {int(steps.max() / 16)} times where the delayed terms matter: a "
                                 f"reliable root count would need more than {self.MAX_PHASE_SAMPLES} phase samples; "
                                 f"allowed range: a * root bound <= {self.MAX_PHASE_SAMPLES * math.pi / 16 / J:.0f}")
            # interior samples only (the ends are the edges): owner interval of every interior sample
            inner = steps - 1
            owner = np.repeat(np.arange(len(qi)), inner)
            first = np.repeat(np.cumsum(inner) - inner, inner)
            frac = (np.arange(len(owner)) - first + 1) / steps[owner]
            pid = qi[owner]
            ws = lo[qi, qk][owner] + frac * length[owner]
            sr, si = self._axis_phase_values(c[pid], tau[pid], ws[:, None])
            # the sequence per interval: left edge, interior samples, right edge
            seq_len = steps + 1
            pos = np.cumsum(seq_len) - seq_len
            vals = np.empty(int(seq_len.sum()), dtype=complex)
            wv = np.empty(len(vals))
            vals[pos] = Ge[qi, qk]
            wv[pos] = lo[qi, qk]
            vals[pos + steps] = Ge[qi, qk + 1]
            wv[pos + steps] = hi[qi, qk]
            mid = np.ones(len(vals), dtype=bool)
            mid[pos] = False
            mid[pos + steps] = False
            vals[mid] = sr[:, 0] + 1j * si[:, 0]
            wv[mid] = ws
            owner_all = np.repeat(np.arange(len(qi)), seq_len)
            same = owner_all[1:] == owner_all[:-1]
            f0, f1 = vals[:-1][same], vals[1:][same]
            w0, w1 = wv[:-1][same], wv[1:][same]
            pid = qi[owner_all[:-1][same]]
            for _ in range(48):
                darg = np.angle(f1 / np.where(f0 == 0, 1e-300, f0))
                done = np.abs(darg) <= 0.3
                total += np.bincount(pid[done], darg[done], minlength=N)
                pid, w0, w1, f0, f1 = pid[~done], w0[~done], w1[~done], f0[~done], f1[~done]
                if not len(pid):
                    break
                wm = 0.5 * (w0 + w1)
                mr, mi = self._axis_phase_values(c[pid], tau[pid], wm[:, None])
                fm = mr[:, 0] + 1j * mi[:, 0]
                pid = np.concatenate([pid, pid])
                w0, w1 = np.concatenate([w0, wm]), np.concatenate([wm, w1])
                f0, f1 = np.concatenate([f0, fm]), np.concatenate([fm, f1])
            if len(pid):   # a zero on the axis to rounding: take the remaining steps as they are
                total += np.bincount(pid, np.angle(f1 / np.where(f0 == 0, 1e-300, f0)), minlength=N)
        # tail beyond R: phase of the leading term b_0d (i w)^d at w -> inf, reached within (-pi/2, pi/2)
        end = np.angle(lead * 1j ** d)
        total = total + np.angle(np.exp(1j * (end - np.angle(Ge[:, -1]))))
        Nr = d / 2.0 - total / math.pi     # an integer up to rounding unless a zero sits on the axis
        if not np.all(np.isfinite(Nr)):
            bad = int(np.argmax(~np.isfinite(Nr)))
            at = ", ".join(f"{n}={v:.6g}" for n, v in zip(self.parameter_specs, P[bad]))
            raise ValueError(f"the root count of {self.key!r} is not defined at {at}: the characteristic function "
                             "overflows there (parameter values outside the range a double can evaluate)")
        counts = np.rint(Nr).astype(int)
        odd_real = np.sign(F0) != np.sign(lead.real)   # odd number of real positive roots
        # a root on the contour (the imaginary axis) leaves the count undefined: at p = 0 (F(0) = 0 to
        # rounding, against the size of the terms that make it), or anywhere (N far from an integer)
        m = self.p_power
        scale0 = np.zeros(N)
        for j in range(J1):
            for k in range(min(m, c.shape[2] - 1) + 1):
                r = m - k
                scale0 += np.abs(c[:, j, k]) * (np.abs(2.0 * a * j) ** r if j else float(r == 0)) / math.factorial(r)
        reason = np.where(np.abs(F0) <= 1e-12 * scale0, 1, np.where(np.abs(Nr - counts) > 0.25, 2, 0))
        return counts, odd_real, reason

    def unstable_count(self, **params) -> np.ndarray:
        """Number of characteristic roots with positive real part, int [...] (argument principle).

        Parameters
        ----------
        **params
            Parameter values by name; arrays broadcast.
        """
        P, shape = self._params_matrix(params)
        return self._counts(P)[0].reshape(shape)

    def unstable_modes(self, **params):
        """``(oscillatory_pairs, real_roots)`` estimates for chart shading, int arrays [...].

        ``real_roots`` is 1 where the number of real positive roots is odd (``F(0)`` and the leading
        coefficient differ in sign: a divergent instability), else 0.

        Parameters
        ----------
        **params
            Parameter values by name; arrays broadcast.
        """
        P, shape = self._params_matrix(params)
        n, odd = self._counts(P)
        real = odd.astype(int)
        return ((n - real) // 2).reshape(shape), real.reshape(shape)

    def is_stable(self, **params) -> np.ndarray:
        """True where no characteristic root lies in the closed right half plane, bool [...].

        A root at ``p = 0`` (``F(0) = 0``, e.g. ``e = -t``) is on the boundary: not stable, although the
        count of roots with ``Re p > 0`` is not defined there.

        Parameters
        ----------
        **params
            Parameter values by name; arrays broadcast.
        """
        P, shape = self._params_matrix(params)
        counts = self._counts(P, mark=True)[0]
        if np.any(counts == -2):
            self._counts(P[counts == -2])          # raises, naming the point
        return (counts == 0).reshape(shape)

    def boundary_plane(self, x, y, fixed: dict, **options):
        """The D-subdivision plane (``F(0) = 0``; ``Re F(i w) = Im F(i w) = 0``) of two parameters, for the tracer.

        Parameters
        ----------
        x, y : tuple (name, lo, hi)
            Parsed chart axes.
        fixed : dict
            Scalar values of the other parameters.
        **options
            ``omega_max`` (top of the path-frequency sweep [1/a_o], default from the box), ``n_omega``
            (frequencies of the sweep), ``seed_grid`` (Newton starts per axis at each frequency, 9),
            ``count_grid`` (root-count grid of the second seeding pass, 41); see
            :class:`~shimmy_sym.numeric.delay_plane.DelayPlane`.

        Returns
        -------
        DelayPlane
        """
        from shimmy_sym.numeric.delay_plane import DelayPlane
        cols, _ = self.validate(**{**fixed, x[0]: x[1], y[0]: y[1]})
        return DelayPlane(self, x, y, [c[0] for c in cols], **options)

    def mapped_boundary_plane(self, x, y, base, transform, **options):
        """The D-subdivision plane in coordinates ``(X, Y)`` that ``transform`` maps onto parameter vectors.

        Used by SI tracing (:func:`shimmy_sym.dimensional.trace_dimensional`); the Jacobian with respect to
        the chart coordinates by central differences of ``transform``.

        Parameters
        ----------
        x, y : tuple (name, lo, hi)
            The axes (SI quantities).
        base : ndarray
            A parameter vector of the plane (at the box corner).
        transform : callable
            ``transform(X, Y) -> parameter vectors (..., P)``.
        **options
            As for :meth:`boundary_plane`; ``seed_grid`` given as the Hurwitz seed grid (a pair) is ignored.
        """
        from shimmy_sym.numeric.delay_plane import DelayPlane
        if not isinstance(options.get("seed_grid", 9), (int, np.integer)):
            options.pop("seed_grid")
        return DelayPlane(self, x, y, np.asarray(base, dtype=float), transform=transform, **options)

    # ------------------------------------------------------------------ spectral discretisation
    def _spectral_setup(self, params, name):
        P, shape = self._params_matrix(params)
        if shape != ():
            raise ValueError(f"{name} takes scalar parameters")
        c = self.coefficient_arrays(P)
        a = P[:, list(self.parameter_specs).index("a")]
        return P, c, a

    def _refine(self, c, a, z, iterations=40):
        """Newton on the exact F from the points z (N, W): (refined z, converged bool)."""
        z = np.array(z, dtype=complex)
        with np.errstate(all="ignore"):
            for _ in range(iterations):
                step = self._F(c, a, z) / self._dF(c, a, z)
                step = np.where(np.isfinite(step), step, 0.0)
                z = z - step
                if np.all(np.abs(step) <= 1e-14 * np.maximum(1.0, np.abs(z))):
                    break
            res = np.abs(self._F(c, a, z))
            ok = np.isfinite(z) & (np.abs(step) <= 1e-10 * np.maximum(1.0, np.abs(z)))
        return z, ok & np.isfinite(res)

    def spectral(self, re_min: float = -1.0, n_nodes=None, **params) -> SpectralApproximation:
        """Rightmost characteristic roots by the spectral (infinitesimal-generator) discretisation, refined.

        The collocated generator of :mod:`shimmy_sym.numeric.spectral` (Chebyshev nodes on the delay
        interval ``[-J 2a, 0]``, the ``p^m`` factor removed exactly, patch integrals by Gauss-Legendre
        quadrature) gives a matrix whose eigenvalues in the disc ``|p| <= R`` (no root with
        ``Re p >= re_min`` lies outside it) approximate the characteristic roots there; each is refined by
        Newton on the exact ``F = Q / p^m``.  The number of roots with ``Re p > 0`` is checked against the
        argument principle (:meth:`unstable_count`): a disagreement raises ``RuntimeError``.

        Parameters
        ----------
        re_min : float
            Roots with ``Re p > re_min`` are returned (``<= 0``).
        n_nodes : int, optional
            Chebyshev collocation degree N (default from the root bound, see
            :func:`~shimmy_sym.numeric.spectral.nodes_for`).
        **params
            Scalar parameter values.

        Returns
        -------
        SpectralApproximation
        """
        if not (isinstance(re_min, (int, float)) and math.isfinite(re_min) and -50.0 <= re_min <= 0.0):
            raise ValueError(f"re_min must be a real number in [-50, 0], got {re_min!r}")
        P, c, a = self._spectral_setup(params, "spectral")
        tau = 2.0 * a
        b, kernel = characteristic_dde(c, tau, self.p_power)
        with np.errstate(all="ignore"):
            Rv = root_bound(b, kernel, tau, re_min)
        self._check_dde(P, b, Rv)
        R = float(Rv[0])
        J = max(self.shape[0] - 1, 1)
        if n_nodes is None:
            n_nodes = nodes_for(R, J * float(tau[0]))
            if n_nodes > MAX_NODES:
                raise ValueError(f"the roots right of Re p = {re_min} reach |p| = {R:.4g}: resolving them needs "
                                 f"{n_nodes} Chebyshev nodes, more than MAX_NODES = {MAX_NODES}; allowed range: "
                                 f"a larger re_min or a higher speed V")
        A = generator_matrix(b, kernel, tau, n_nodes)[0]
        eig = np.linalg.eigvals(A)
        cand = eig[(eig.real > re_min - 0.5) & (np.abs(eig) <= 1.05 * R) & (eig.imag >= -1e-9 * np.abs(eig))]
        z, ok = self._refine(c, a, cand[None, :])
        z, ok = z[0], ok[0]
        keep = ok & (np.abs(z - cand) <= 1e-2 * np.maximum(1.0, np.abs(cand))) & (z.real > re_min)
        approx, roots = cand[keep], z[keep]
        roots = np.where(np.abs(roots.imag) < 1e-10 * np.maximum(1.0, np.abs(roots)), roots.real + 0j, roots)
        order = np.argsort(-roots.real)
        approx, roots = approx[order], roots[order]
        uniq = []
        for i, r in enumerate(roots):
            if all(abs(r - roots[q]) > 1e-8 * max(1.0, abs(r)) for q in uniq):
                uniq.append(i)
        approx, roots = approx[uniq], roots[uniq]
        scale = np.maximum(1.0, np.abs(roots))
        n_rhp = int(np.sum(np.where(roots.imag > 0, 2, 1)[roots.real > 1e-9 * scale]))
        expected = int(self._counts(P, mark=True)[0][0])        # < 0: a root on the axis, not defined
        near_axis = bool(np.any(np.abs(roots.real) < 1e-6 * scale)) or expected < 0
        if n_rhp != expected and not near_axis:
            raise RuntimeError(f"the spectral discretisation (N = {n_nodes}) finds {n_rhp} right-half-plane roots, "
                               f"the argument principle counts {expected}: increase n_nodes")
        error = float(np.max(np.abs(approx - roots) / scale)) if len(roots) else 0.0
        return SpectralApproximation(matrix=A, n_nodes=int(n_nodes), eigenvalues=eig, roots=roots,
                                     approximations=approx, error=error, root_bound=R, re_min=float(re_min),
                                     delay=J * float(tau[0]))

    def rightmost_batch(self, re_min: float = -1.0, n_roots: int = 8, **params) -> np.ndarray:
        """The ``n_roots`` rightmost characteristic roots at many points, conjugates included, complex [..., n_roots].

        Eigenvalues of the spectral discretisation (stacked matrices, one node count per batch) in the
        region ``Re p > re_min``, refined by Newton on F; slots without a root hold ``-inf``.  What
        :func:`shimmy_sym.sweeps.sweep` uses for the spectral abscissa, damping ratio and frequency.

        Parameters
        ----------
        re_min : float
            Left edge of the region (``<= 0``).
        n_roots : int
            Roots kept per point (1 to 64).
        **params
            Parameter values by name; arrays broadcast.
        """
        if isinstance(n_roots, bool) or not isinstance(n_roots, (int, np.integer)) or not 1 <= n_roots <= 64:
            raise ValueError(f"n_roots must be an integer in [1, 64], got {n_roots!r}")
        if not (isinstance(re_min, (int, float)) and math.isfinite(re_min) and -50.0 <= re_min <= 0.0):
            raise ValueError(f"re_min must be a real number in [-50, 0], got {re_min!r}")
        P, shape = self._params_matrix(params)
        out = np.full((len(P), n_roots), -np.inf + 0j)
        if not len(P):
            return out.reshape(shape + (n_roots,))
        c = self.coefficient_arrays(P)
        a = P[:, list(self.parameter_specs).index("a")]
        tau = 2.0 * a
        b, kernel = characteristic_dde(c, tau, self.p_power)
        with np.errstate(all="ignore"):
            R = root_bound(b, kernel, tau, re_min)
        self._check_dde(P, b, R)
        J = max(self.shape[0] - 1, 1)
        need = np.array([nodes_for(r, J * t) for r, t in zip(R, tau)])
        if np.any(need > MAX_NODES):
            i = int(np.argmax(need))
            raise ValueError(f"at V = {P[i, list(self.parameter_specs).index('V')]:.4g} the roots right of "
                             f"Re p = {re_min} reach |p| = {R[i]:.4g}: more than MAX_NODES = {MAX_NODES} "
                             "Chebyshev nodes; allowed range: a larger re_min or a higher V")
        group = np.ceil(need / 8.0).astype(int)
        for g in np.unique(group):
            idx = np.nonzero(group == g)[0]
            N = int(need[idx].max())
            step = max(1, 2_000_000 // (self.order * (N + 1)) ** 2)
            for s in range(0, len(idx), step):
                sl = idx[s:s + step]
                eig = np.linalg.eigvals(generator_matrix(b[sl], kernel[sl], tau[sl], N))
                inside = (eig.real > re_min) & (np.abs(eig) <= 1.05 * R[sl, None])
                z, ok = self._refine(c[sl], a[sl], np.where(inside, eig, 0.0))
                good = inside & ok & (np.abs(z - eig) <= 1e-2 * np.maximum(1.0, np.abs(eig)))
                z = np.where(good, z, -np.inf + 0j)
                z = np.take_along_axis(z, np.argsort(-z.real, axis=1), axis=1)[:, :n_roots]
                out[sl, :z.shape[1]] = z
        return out.reshape(shape + (n_roots,))

    def spectral_unstable_count(self, n_nodes=None, **params) -> np.ndarray:
        """Right-half-plane roots counted among the spectral matrix's eigenvalues, int [...] (batched).

        The independent check of :meth:`unstable_count` (argument principle): eigenvalues of the
        collocated generator with ``Re > 0`` inside the root bound, without refinement.

        Parameters
        ----------
        n_nodes : int, optional
            Collocation degree (default: per point from its root bound, points grouped by it).
        **params
            Parameter values by name; arrays broadcast.
        """
        P, shape = self._params_matrix(params)
        if not len(P):
            return np.zeros(shape, dtype=int)
        c = self.coefficient_arrays(P)
        a = P[:, list(self.parameter_specs).index("a")]
        tau = 2.0 * a
        b, kernel = characteristic_dde(c, tau, self.p_power)
        with np.errstate(all="ignore"):
            R = root_bound(b, kernel, tau, 0.0)
        self._check_dde(P, b, R)
        J = max(self.shape[0] - 1, 1)
        if n_nodes is None:
            need = np.array([nodes_for(r, J * t) for r, t in zip(R, tau)])
            if np.any(need > MAX_NODES):
                i = int(np.argmax(need))
                raise ValueError(f"at V = {P[i, list(self.parameter_specs).index('V')]:.4g} the right-half-plane "
                                 f"roots may reach |p| = {R[i]:.4g}: more than MAX_NODES = {MAX_NODES} Chebyshev "
                                 "nodes; allowed range: a higher V")
        else:
            need = np.full(len(P), int(n_nodes))
        counts = np.empty(len(P), dtype=int)
        group = np.ceil(need / 8.0).astype(int)            # one node count per group (its largest)
        for g in np.unique(group):
            idx = np.nonzero(group == g)[0]
            N = int(need[idx].max())
            step = max(1, 2_000_000 // (self.order * (N + 1)) ** 2)
            for s in range(0, len(idx), step):
                sl = idx[s:s + step]
                eig = np.linalg.eigvals(generator_matrix(b[sl], kernel[sl], tau[sl], N))
                counts[sl] = np.sum((eig.real > 0) & (np.abs(eig) <= 1.05 * R[sl, None]), axis=1)
        return counts.reshape(shape)

    def state_space(self, inputs=None, time: bool = True, control: bool = False, n_nodes=None,
                    **params) -> DelayStateSpace:
        """A finite-dimensional approximation ``x' = A x``: the spectrally collocated generator.

        The state is the characteristic DDE's ``(x, x', ..., x^(d-1))`` at the ``N + 1`` Chebyshev nodes of
        the delay interval (order ``d (N + 1)``); its eigenvalues in the resolved disc approximate the
        rightmost roots (:meth:`spectral`), the others are artefacts of the discretisation.  The result
        states the order and the error estimate (largest relative distance of the matrix's rightmost
        eigenvalues from the Newton-refined roots).

        Parameters
        ----------
        inputs : None
            Only ``None``: the state belongs to the characteristic equation, not to the mechanism's
            equations, so there are no physical inputs.
        time : bool
            ``True``: derivatives in non-dimensional time (6.40) (``A`` scaled by V, roots ``s_ = V p``);
            ``False``: in the path ``s/a_o`` (roots p, (6.12)).
        control : bool
            Return a python-control ``StateSpace`` (no inputs, output ``x``); a ``ValueError`` where the
            installed python-control cannot represent a system without inputs (0.10).
        n_nodes : int, optional
            Collocation degree N.
        **params
            Scalar parameter values.

        Returns
        -------
        DelayStateSpace (or ``control.StateSpace``)
        """
        if inputs is not None:
            raise ValueError("inputs must be None for a delay model: the approximation's state is that of the "
                             "characteristic equation, with no physical inputs")
        approx = self.spectral(n_nodes=n_nodes, **params)
        V = float(self._params_matrix(params)[0][0, list(self.parameter_specs).index("V")])
        scale = V if time else 1.0
        A = approx.matrix * scale
        result = DelayStateSpace(A=A, order=A.shape[0], n_nodes=approx.n_nodes, roots=approx.roots * scale,
                                 error=approx.error, time=bool(time), characteristic_order=self.order)
        if control:
            try:
                import control as ct
            except ImportError:
                raise ValueError("control=True needs python-control: pip install 'shimmy_sym[control]'") from None
            n = A.shape[0]
            C = np.zeros((1, n))
            C[0, 0] = 1.0
            try:
                return ct.ss(A, np.zeros((n, 0)), C, np.zeros((1, 0)))
            except Exception as exc:      # python-control 0.10 has no system without inputs (ControlDimension)
                raise ValueError(f"control=True: python-control {getattr(ct, '__version__', '?')} cannot represent "
                                 "a system without inputs (the approximation's state has none); use the returned "
                                 f"DelayStateSpace (control=False) and its A ({type(exc).__name__}: "
                                 f"{str(exc).splitlines()[0] if str(exc) else ''})") from None
        return result

    def laplace_matrix(self, p, **params) -> np.ndarray:
        """The model's own Laplace matrix ``M(p)`` (rows scaled by ``p^{m_i}``) at a complex path variable p.

        Generated by ``make derive`` from the equations before the determinant is taken
        (:func:`shimmy_sym.symbolic.delay.derive_delay_matrix`): ``p^{m_i} M_il = sum_jk C_iljk p^k E^j``,
        ``E = e^{-2 a p}``; the columns are the unknowns of ``laplace_names()["unknowns"]`` (lengths in a_o,
        forces per C_Falpha), the rows the equations.  ``det M`` vanishes at the characteristic roots.

        Parameters
        ----------
        p : complex
            Path-Laplace variable (6.12).
        **params
            Scalar parameter values.
        """
        P, shape = self._params_matrix(params, speeds=False)
        if shape != ():
            raise ValueError("laplace_matrix takes scalar parameters")
        pc = complex(p)
        if not (math.isfinite(pc.real) and math.isfinite(pc.imag)):
            raise ValueError(f"p must be a finite complex number, got {p!r}")
        return self._matrix_at(self._matrix_coefficients(P[0]), float(P[0, list(self.parameter_specs).index("a")]), pc)

    def laplace_names(self) -> dict:
        """Unknowns (columns), equations (rows) and column degrees in p of :meth:`laplace_matrix`."""
        info = self._laplace_info()
        return {"unknowns": list(info["unknowns"]), "equations": list(info["equations"]),
                "degrees": list(info["degrees"])}

    def _laplace_info(self) -> dict:
        info = self._meta.get("laplace")
        if not info:
            self._unavailable("mode_shapes", "its generated files hold no Laplace matrix (run make derive)")
        return info

    def _matrix_coefficients(self, vec) -> np.ndarray:
        """Coefficients ``C`` (rows, cols, J+1, K+1) of the Laplace matrix at one parameter vector."""
        info = self._laplace_info()
        fn = getattr(self, "_laplace_fn", None)
        if fn is None:
            fn = self._laplace_fn = load_function(self.key, "laplace")
        C = np.array(fn(np.asarray(vec, dtype=float)).full(), dtype=float).reshape(tuple(info["shape"]))
        if not np.all(np.isfinite(C)):
            raise ValueError(f"the Laplace matrix of {self.key!r} overflows at these parameter values")
        return C

    @staticmethod
    def _matrix_at(C, a, p):
        """``sum_jk C[:, :, j, k] p^k E^j`` with ``E = e^{-2 a p}``."""
        powers_p = p ** np.arange(C.shape[3])
        powers_E = np.exp(-2.0 * a * p) ** np.arange(C.shape[2])
        return np.einsum("iljk,j,k->il", C, powers_E, powers_p)

    def mode_shapes(self, re_min: float = -1.0, **params) -> list:
        """Characteristic roots with their mode shapes (null vectors of the model's own Laplace matrix).

        For every root ``p`` of :meth:`spectral` (``Re p > re_min``, ``Im p >= 0``, decreasing real part;
        the modes of the conjugate roots are the conjugate shapes) the null vector of :meth:`laplace_matrix`
        gives the complex amplitudes of all unknowns, scaled so that the largest motion variable (a column
        of degree >= 1 in p) has amplitude 1 and phase 0, as
        :meth:`shimmy_sym.numeric.polynomial.Model.mode_shapes` (same keys, so
        :func:`shimmy_sym.energy.mode_phasors` takes delay models).  Where ``p = 0`` is a root (``F(0) = 0``,
        e.g. ``c_psi = c_y = 0`` in yaw_lateral: a double root, which the spectral roots resolve only to
        ~1e-5 for the exact string), the roots with ``|p| < 1e-4`` are that root, reported once as ``p = 0``
        (last), or not at all where a row was scaled by a power of p (the exact string's patch integrals).

        Parameters
        ----------
        re_min : float
            Modes of the roots with ``Re p > re_min`` (``<= 0``).
        **params
            Scalar parameter values.

        Returns
        -------
        list of dict
            ``{"root": complex, "shape": {unknown: complex}}``.
        """
        info = self._laplace_info()
        P, shape = self._params_matrix(params)
        if shape != ():
            raise ValueError("mode_shapes takes scalar parameters")
        roots = self.spectral(re_min=re_min, **params).roots
        C = self._matrix_coefficients(P[0])
        a = float(P[0, list(self.parameter_specs).index("a")])
        motion = [j for j, d in enumerate(info["degrees"]) if d >= 1]
        scaled_rows = any(info["row_powers"])
        out = []
        c = self.coefficient_arrays(P)
        at_origin = abs(float(self._F_at_zero(c, np.array([a]))[0])) <= 1e-12 * float(np.abs(c).sum())
        if at_origin:   # a (multiple) root at p = 0: its numerical splinters near it are the origin
            roots = [x for x in roots if abs(x) >= 1e-4] + ([] if scaled_rows else [0j])
        for x in roots:
            Mx = self._matrix_at(C, a, complex(x))
            _, sv, vh = np.linalg.svd(Mx)
            if not sv[-1] <= 1e-6 * sv[0]:
                raise RuntimeError(f"the Laplace matrix of {self.key!r} is not singular at the root {complex(x):.6g} "
                                   f"(smallest singular value {sv[-1] / sv[0]:.3g} of the largest)")
            v = vh[-1].conj()
            v = v / v[motion][np.argmax(np.abs(v[motion]))]
            out.append({"root": complex(x), "shape": {info["unknowns"][j]: complex(v[j]) for j in range(len(v))}})
        return out

    def modal_roots(self, re_min: float = -1.0, n_roots: int = 16, **params) -> dict:
        """Rightmost roots at many parameter points with the null vectors of the Laplace matrix.

        Roots of :meth:`rightmost_batch` (spectral discretisation refined by Newton, conjugates included);
        for each the null vector of :meth:`laplace_matrix` gives the amplitudes of the unknowns.  The named
        states are the motion variables (columns of degree ``d >= 1`` in p) and their time derivatives up to
        order ``d - 1``.

        Parameters
        ----------
        re_min : float
            Roots with ``Re p > re_min`` (``<= 0``).
        n_roots : int
            Most roots per point (1 to 64).
        **params
            Parameter values by name; arrays broadcast (flattened to N points).

        Returns
        -------
        dict
            ``roots`` (N, n_roots) path roots p (NaN: empty slot); ``amplitudes`` (N, n_roots, U) over
            ``unknowns``; ``states`` ``[(unknown, order), ...]``; ``state_names``; ``strip``: ``re_min`` (the
            roots are those of a strip, not all).
        """
        P, _ = self._params_matrix(params)
        roots = self.rightmost_batch(re_min=re_min, n_roots=n_roots, **dict(zip(self.parameter_specs, P.T)))
        roots = np.where(np.isfinite(roots), roots, np.nan + 0j).reshape(len(P), -1)
        info = self._laplace_info()
        ia = list(self.parameter_specs).index("a")
        amps = np.full(roots.shape + (len(info["unknowns"]),), np.nan + 0j)
        for k in range(len(P)):
            present = np.flatnonzero(np.isfinite(roots[k]))
            if not len(present):
                continue
            C = self._matrix_coefficients(P[k])
            M = np.stack([self._matrix_at(C, float(P[k, ia]), complex(x)) for x in roots[k, present]])
            amps[k, present] = np.linalg.svd(M)[2][:, -1, :].conj()
        states = [(u, i) for u, d in zip(info["unknowns"], info["degrees"]) if d >= 1 for i in range(d)]
        names = [u if i == 0 else (f"d{u}/dt" if i == 1 else f"d{i}{u}/dt{i}") for u, i in states]
        return {"roots": roots, "amplitudes": amps, "unknowns": list(info["unknowns"]), "states": states,
                "state_names": names, "strip": float(re_min)}

    def rightmost(self, **params) -> np.ndarray:
        """Characteristic roots right of ``Re p = -1``, decreasing real part, ``Im >= 0`` (see :meth:`spectral`).

        Parameters
        ----------
        **params
            Scalar parameter values.
        """
        return self.spectral(**params).roots

    # ------------------------------------------------------------------ roots
    def rightmost_roots(self, re_min=-1.0, im_max=None, starts=(24, 80), **params) -> np.ndarray:
        """Characteristic roots with ``Re p > re_min`` and ``Im p >= 0``, sorted by decreasing real part.

        Vectorised Newton on F from a grid of starting points in the rectangle
        ``[re_min, R] x [0, im_max]`` (R, im_max from the root bound of the leading term); roots closer
        than 1e-7 are merged.  The count of roots with Re p > 0 is checked against
        :meth:`unstable_count` (``RuntimeError`` if they differ, so a miss cannot pass silently; not
        checked when a root lies within 1e-6 of the imaginary axis, where the count is ambiguous).

        Parameters
        ----------
        re_min : float
            Left edge of the search rectangle.
        im_max : float, optional
            Top of the rectangle (default: the tail frequency where the leading term dominates).
        starts : (int, int)
            Starting points along the real and imaginary directions.
        **params
            Scalar parameter values.
        """
        P, shape = self._params_matrix(params)
        if shape != ():
            raise ValueError("rightmost_roots takes scalar parameters")
        c = self.coefficient_arrays(P)
        a = P[:, list(self.parameter_specs).index("a")]
        bound = float(self._tail_frequency(c)[0])
        top = float(im_max) if im_max is not None else bound
        re = np.linspace(re_min, bound, starts[0])
        im = np.concatenate([np.linspace(0.0, min(top, 40.0), starts[1]),
                             np.geomspace(40.0, top, 20)[1:] if top > 40.0 else []])
        z = (re[:, None] + 1j * im[None, :]).ravel()[None, :]
        with np.errstate(all="ignore"):
            active = np.arange(z.shape[1])
            for _ in range(60):   # Newton on the starts still moving
                za = z[:, active]
                step = self._F(c, a, za) / self._dF(c, a, za)
                step = np.where(np.isfinite(step), step, 0.0)
                z[:, active] = za - step
                moving = np.abs(step[0]) > 1e-13 * np.maximum(1.0, np.abs(za[0]))
                active = active[moving & (np.abs(za[0]) < 1e6)]
                if not len(active):
                    break
            ok = np.isfinite(z) & (np.abs(self._F(c, a, z)) <= 1e-9 * np.maximum(1.0, np.abs(z) ** self.order)
                                   * np.abs(c).max())
        z = z[ok]
        z = z[(z.real > re_min) & (z.imag > -1e-9) & (np.abs(z) > 1e-9)]
        z = np.where(np.abs(z.imag) < 1e-9, z.real + 0j, z)
        roots = []
        for r in z[np.argsort(-z.real)]:
            if all(abs(r - q) > 1e-7 * max(1.0, abs(q)) for q in roots):
                roots.append(r)
        roots = np.array(roots, dtype=complex)
        if not len(roots):
            return roots
        scale = np.maximum(1.0, np.abs(roots))
        n_rhp = int(np.sum(np.where(roots.imag > 0, 2, 1)[roots.real > 1e-9 * scale]))
        expected = int(self._counts(P, mark=True)[0][0])        # < 0: a root on the axis, not defined
        near_axis = bool(np.any(np.abs(roots.real) < 1e-6 * scale)) or expected < 0   # the count is ambiguous there
        if n_rhp != expected and not near_axis:
            raise RuntimeError(f"rightmost_roots found {n_rhp} right-half-plane roots, the argument principle "
                               f"counts {expected}: increase starts or im_max")
        return roots


def _polynomial_roots(coef):
    """Roots (N, d) of the polynomials ``sum_k coef[:, k] p^k`` (N, d+1), leading coefficient nonzero.

    Cubics in closed form (Cardano, vectorised) polished by two Newton steps; other degrees by the
    eigenvalues of stacked companion matrices.
    """
    N, d1 = coef.shape
    d = d1 - 1
    mon = coef[:, :d] / coef[:, d:d + 1]                   # monic: p^d + sum_{k<d} mon_k p^k
    if d == 1:
        return -mon[:, :1].astype(complex)
    if d != 3:
        comp = np.zeros((N, d, d))
        comp[:, 0, :] = -mon[:, ::-1]
        comp[:, np.arange(1, d), np.arange(d - 1)] = 1.0
        return np.linalg.eigvals(comp)
    A, B, C = mon[:, 2], mon[:, 1], mon[:, 0]
    Q = (3.0 * B - A * A) / 9.0
    R = (9.0 * A * B - 27.0 * C - 2.0 * A ** 3) / 54.0
    sq = np.sqrt((Q ** 3 + R * R).astype(complex))
    big = np.where(np.abs(R + sq) >= np.abs(R - sq), R + sq, R - sq)
    S = big ** (1.0 / 3.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        T = np.where(S != 0, -Q / S, 0.0)
    h = 0.5j * math.sqrt(3.0) * (S - T)
    x = np.stack([S + T, -0.5 * (S + T) + h, -0.5 * (S + T) - h], axis=1) - A[:, None] / 3.0
    with np.errstate(all="ignore"):
        for _ in range(2):                                 # Newton polish on the monic cubic
            f = ((x + A[:, None]) * x + B[:, None]) * x + C[:, None]
            df = (3.0 * x + 2.0 * A[:, None]) * x + B[:, None]
            step = np.where(df != 0, f / df, 0.0)
            x = np.where(np.isfinite(step), x - step, x)
        # Vieta's relations must hold to rounding; where they do not (cancellation), the companion matrix
        e1, e2, e3 = x.sum(axis=1), x[:, 0] * x[:, 1] + x[:, 0] * x[:, 2] + x[:, 1] * x[:, 2], x.prod(axis=1)
        m1, m2 = np.abs(x).sum(axis=1), np.abs(x[:, 0] * x[:, 1]) + np.abs(x[:, 0] * x[:, 2]) + np.abs(x[:, 1] * x[:, 2])
        bad = ~((np.abs(e1 + A) <= 1e-10 * (np.abs(A) + m1)) & (np.abs(e2 - B) <= 1e-10 * (np.abs(B) + m2))
                & (np.abs(e3 + C) <= 1e-10 * (np.abs(C) + np.abs(x).prod(axis=1))))
    if np.any(bad):
        comp = np.zeros((int(bad.sum()), 3, 3))
        comp[:, 0, :] = -mon[bad, ::-1]
        comp[:, [1, 2], [0, 1]] = 1.0
        x[bad] = np.linalg.eigvals(comp)
    return x
