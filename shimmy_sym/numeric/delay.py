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
    #: options of :meth:`boundary_plane` that :func:`~shimmy_sym.stability.tracing.trace` passes on
    plane_options = ("omega_max", "n_omega")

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

    def _params_matrix(self, params):
        cols, shape = self.validate(**params)
        return np.stack(cols, axis=-1), shape

    def coefficients(self, **params) -> np.ndarray:
        """Quasi-polynomial coefficients ``c_jk`` [..., J+1, K+1] (``Q = sum c_jk p^k e^{-2 a p j}``).

        Parameters
        ----------
        **params
            Parameter values by name (defaults from :attr:`parameters`); arrays broadcast.
        """
        P, shape = self._params_matrix(params)
        return self.coefficient_arrays(P).reshape(shape + self.shape)

    # ------------------------------------------------------------------ the characteristic function
    def _F(self, c, a, p):
        """F(p) = Q(p) / p^m for coefficient sets c (N, J+1, K+1), half lengths a (N,), points p (N, W)."""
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
        """dF/dp (same shapes as :meth:`_F`)."""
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
        P, shape = self._params_matrix(params)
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

    def _counts(self, P):
        """Right-half-plane zero counts and the real-root parity for parameter vectors P (N, n)."""
        P = np.ascontiguousarray(np.atleast_2d(np.asarray(P, dtype=float)))
        if not len(P):
            return np.zeros(0, dtype=int), np.zeros(0, dtype=bool)
        c = self.coefficient_arrays(P)
        a = P[:, list(self.parameter_specs).index("a")]
        omega_tail = self._tail_frequency(c)
        # the delay term e^{-2 a i w} turns once per pi/a in w: sample at least 16 times per turn, so a phase
        # step can never alias a whole turn (the refinement below only splits steps it can see)
        turn = math.pi / np.maximum(a, 1e-300)
        n_lin = np.maximum(401, np.ceil(np.minimum(omega_tail, 40.0) / (turn / 16.0)) + 1)
        with np.errstate(divide="ignore", invalid="ignore"):
            n_geo = np.where(omega_tail > 40.0, np.ceil(np.log(omega_tail / 40.0)
                                                         / -np.log1p(-np.minimum(turn / 16.0 / omega_tail, 0.5))) + 1,
                             0.0)
        # the geometric part keeps its 121 samples where the linear part needs no more than its default (the
        # range the cross-checks against Newton cover); only long delays get the finer sampling there too
        n_geo = np.where(n_lin > 401, np.maximum(121, n_geo), 121)
        need = n_lin + n_geo
        if np.any(need > self.MAX_PHASE_SAMPLES):
            i = int(np.argmax(need))
            raise ValueError(f"parameter 'a' = {a[i]:.6g} (with these coefficients) makes the delay term "
                             f"e^(-2 a p) turn {int(need[i] / 16)} times before the leading term dominates: a "
                             f"reliable root count would need {int(need[i])} phase samples (more than "
                             f"{self.MAX_PHASE_SAMPLES}); allowed range: a * omega_tail <= "
                             f"{self.MAX_PHASE_SAMPLES * math.pi / 16:.0f}")
        n_lin, n_geo = int(n_lin.max()), int(n_geo.max())
        if n_lin == 401 and n_geo == 121:
            return self._counts_on_grid(P, c, a, omega_tail, n_lin, n_geo)
        # long delays: the count is taken on the grid and on one twice as fine; they must agree
        counts, odd = [], []
        step = max(1, 4_000_000 // (2 * (n_lin + n_geo)))   # points per chunk: O(4e6) samples in memory
        for s in range(0, len(P), step):
            sl = slice(s, s + step)
            n, o = self._counts_on_grid(P[sl], c[sl], a[sl], omega_tail[sl], n_lin, n_geo)
            n2, _ = self._counts_on_grid(P[sl], c[sl], a[sl], omega_tail[sl], 2 * n_lin - 1, 2 * n_geo - 1)
            if np.any(n != n2):
                i = s + int(np.argmax(n != n2))
                raise ValueError(f"the root count at a = {a[i]:.6g} does not converge with the phase grid "
                                 f"({n[i - s]} vs {n2[i - s]} roots): a is outside the range where the count is "
                                 "reliable")
            counts.append(n)
            odd.append(o)
        return np.concatenate(counts), np.concatenate(odd)

    def _counts_on_grid(self, P, c, a, omega_tail, n_lin, n_geo):
        """:meth:`_counts` with ``n_lin`` linear samples up to ``min(tail, 40)`` and ``n_geo`` geometric beyond."""
        d = self.order
        K1 = self.shape[1]
        # base grid: fine linear part (delay term period pi/a), geometric beyond
        w_lin = np.linspace(0.0, 1.0, n_lin)[None, :] * np.minimum(omega_tail, 40.0)[:, None]
        ratio = np.maximum(omega_tail / 40.0, 1.0)
        w_geo = 40.0 * ratio[:, None] ** np.linspace(0.0, 1.0, n_geo)[None, 1:]
        w = np.concatenate([w_lin, np.where(omega_tail[:, None] > 40.0, w_geo, w_lin[:, -1:])], axis=1)
        w[:, 0] = 0.0
        F0 = self._F_at_zero(c, a)
        Fw = np.empty(w.shape, dtype=complex)
        Fw[:, 0] = F0
        Fw[:, 1:] = self._F(c, a, 1j * w[:, 1:])
        # phase steps; steps above 0.3 rad are bisected (all points at once) until every piece is small
        darg = np.angle(Fw[:, 1:] / np.where(Fw[:, :-1] == 0, 1e-300, Fw[:, :-1]))
        big = np.abs(darg) > 0.3
        total = np.where(big, 0.0, darg).sum(axis=1)
        pid, col = np.nonzero(big)
        w0, w1, f0, f1 = w[pid, col], w[pid, col + 1], Fw[pid, col], Fw[pid, col + 1]
        for _ in range(48):
            if not len(pid):
                break
            wm = 0.5 * (w0 + w1)
            fm = self._F(c[pid], a[pid], 1j * wm[:, None])[:, 0]
            left = np.angle(fm / np.where(f0 == 0, 1e-300, f0))
            right = np.angle(f1 / np.where(fm == 0, 1e-300, fm))
            done_l, done_r = np.abs(left) <= 0.3, np.abs(right) <= 0.3
            np.add.at(total, pid[done_l], left[done_l])
            np.add.at(total, pid[done_r], right[done_r])
            pid = np.concatenate([pid[~done_l], pid[~done_r]])
            w0, w1 = np.concatenate([w0[~done_l], wm[~done_r]]), np.concatenate([wm[~done_l], w1[~done_r]])
            f0, f1 = np.concatenate([f0[~done_l], fm[~done_r]]), np.concatenate([fm[~done_l], f1[~done_r]])
        if len(pid):   # a zero on the axis to rounding: take the remaining steps as they are
            np.add.at(total, pid, np.angle(f1 / np.where(f0 == 0, 1e-300, f0)))
        # tail: phase of the leading term c_0K (i w)^d at w -> inf, reached within (-pi/2, pi/2)
        lead = c[:, 0, K1 - 1]
        end = np.angle(lead * 1j ** d)
        total = total + np.angle(np.exp(1j * (end - np.angle(Fw[:, -1]))))
        N = d / 2.0 - total / math.pi     # an integer up to rounding unless a zero sits on the axis
        if not np.all(np.isfinite(N)):
            bad = int(np.argmax(~np.isfinite(N)))
            at = ", ".join(f"{n}={v:.6g}" for n, v in zip(self.parameter_specs, P[bad]))
            raise ValueError(f"the root count of {self.key!r} is not defined at {at}: the characteristic function "
                             "overflows there (parameter values outside the range a double can evaluate)")
        counts = np.rint(N).astype(int)
        odd_real = np.sign(F0) != np.sign(lead.real)   # odd number of real positive roots
        return counts, odd_real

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

        Parameters
        ----------
        **params
            Parameter values by name; arrays broadcast.
        """
        return self.unstable_count(**params) == 0

    def boundary_plane(self, x, y, fixed: dict, **options):
        """The D-subdivision plane (``F(0) = 0``; ``Re F(i w) = Im F(i w) = 0``) of two parameters, for the tracer.

        Parameters
        ----------
        x, y : tuple (name, lo, hi)
            Parsed chart axes.
        fixed : dict
            Scalar values of the other parameters.
        **options
            ``omega_max`` (top of the path-frequency sweep [1/a_o], default 30), ``n_omega`` (frequencies
            of the sweep, 160), ``seed_grid`` (Newton starts per axis at each frequency, 9); see
            :class:`~shimmy_sym.numeric.delay_plane.DelayPlane`.

        Returns
        -------
        DelayPlane
        """
        from shimmy_sym.numeric.delay_plane import DelayPlane
        cols, _ = self.validate(**{**fixed, x[0]: x[1], y[0]: y[1]})
        return DelayPlane(self, x, y, [c[0] for c in cols], **options)

    def state_space(self, inputs=None, time: bool = True, control: bool = False, **params):
        """Not available: the characteristic function is a quasi-polynomial (infinitely many roots).

        Parameters
        ----------
        inputs, time, control, **params
            As for :meth:`shimmy_sym.numeric.polynomial.Model.state_space`.
        """
        self._unavailable("state_space", "it has a quasi-polynomial (a delay system: no finite state space)")

    def mode_shapes(self, **params) -> list:
        """Not available: the characteristic function is a quasi-polynomial.

        Parameters
        ----------
        **params
            Scalar parameter values.
        """
        self._unavailable("mode_shapes", "it has a quasi-polynomial (no finite set of eigenvectors); use the "
                          "zero-energy circles of its tyre (zero_energy_circle)")

    def rightmost(self, **params) -> np.ndarray:
        """Characteristic roots right of ``Re p = -1`` (see :meth:`rightmost_roots`).

        Parameters
        ----------
        **params
            Scalar parameter values.
        """
        return self.rightmost_roots(**params)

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
        expected = int(self._counts(P)[0][0])
        near_axis = bool(np.any(np.abs(roots.real) < 1e-6 * scale))   # the count is ambiguous there
        if n_rhp != expected and not near_axis:
            raise RuntimeError(f"rightmost_roots found {n_rhp} right-half-plane roots, the argument principle "
                               f"counts {expected}: increase starts or im_max")
        return roots
