"""The argument-principle root count of DelayModel as it was before the fast counts (issue 18), for ``make bench``.

A verbatim copy of ``_counts`` / ``_counts_on_grid`` of ``shimmy_sym/numeric/delay.py`` at commit 479b20e
(401 linear + 121 geometric phase samples per point, bisection of large steps): the baseline that
``bench_delay.py`` times in the same run as today's counts.  Not used by the package.
"""
from __future__ import annotations

import math

import numpy as np

from shimmy_sym.numeric.delay import DelayModel

__all__ = ["BaselineDelayModel"]


class BaselineDelayModel(DelayModel):
    """DelayModel with the earlier argument-principle count (``unstable_count`` etc. use it)."""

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

