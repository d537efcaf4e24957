"""make bench: D-subdivision tracing of a delay model vs a grid of rightmost-root computations.

Trailing wheel with the Von Schlippe tyre (normalised forces), Fig. 6.2 box (V in [0.05, 20],
e in [-1, 5]), one damping level k = 0.3.  Measured in one run:

* time of ``ss.trace`` (D-subdivision: frequency-sweep seeds, continuation in (V, e, omega_s),
  stable side by the argument principle),
* time of the baseline: the rightmost characteristic root (vectorised Newton from a grid of starts,
  :meth:`DelayModel.rightmost_roots`) at every node of a 40 x 40 grid, contour of its real part,
* error of each at three crossing points (e on the lines V = 2, 8, 15) against a reference bisection
  on the sign of the rightmost root to 1e-11.

Root counts per point (issue 18, item 5), same run: today's argument principle (dominance intervals,
:meth:`DelayModel.unstable_count`), the earlier one (522 phase samples per point,
``benchmarks/_delay_baseline.py``) and the spectral matrix's eigenvalues
(:meth:`DelayModel.spectral_unstable_count`), on the Fig. 6.2 box (100 x 100, k = 0.3) and along e = 3 at
k = 0 (V = 0.05 ... 3, 2000 points); the counts must agree.

D-subdivision seeding: today's defaults (frequency range from the box, count-grid second pass) against the
earlier ones (``omega_max = 30``, 160 frequencies, no second pass), on the Fig. 6.2 box (k = 0.3) and on the
low-speed box V = 0.02 ... 0.3, e = 2 ... 4 (k = 0, exact string): time and crossings of e = 3 found
against the count changes along it.
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # this checkout's package, not another install
import shimmy_sym as ss  # noqa: E402
from _delay_baseline import BaselineDelayModel  # noqa: E402

FIXED = dict(k=0.3)
BOX = dict(x=("V", 0.05, 20.0), y=("e", -1.0, 5.0))
LINES = (2.0, 8.0, 15.0)


def growth(m, V, e):
    r = m.rightmost_roots(V=V, e=e, **FIXED)
    return r[0].real if len(r) else -1.0


def reference(m, V):
    """Oscillatory stability changes along V = const (e), bisection on the rightmost root to 1e-11."""
    e = np.linspace(-0.45, 5, 221)            # above the divergent line e = -t
    g = np.array([growth(m, V, x) for x in e])
    out = []
    for i in np.nonzero(np.sign(g[:-1]) != np.sign(g[1:]))[0]:
        lo, hi = e[i], e[i + 1]
        s_lo = np.sign(g[i])
        while hi - lo > 1e-11:
            mid = 0.5 * (lo + hi)
            if np.sign(growth(m, V, mid)) == s_lo:
                lo = mid
            else:
                hi = mid
        out.append(0.5 * (lo + hi))
    return np.array(out)


def grid_method(m, n=40):
    import contourpy
    V = np.linspace(*BOX["x"][1:], n)
    e = np.linspace(*BOX["y"][1:], n)
    G = np.array([[growth(m, v, x) for v in V] for x in e])
    return contourpy.contour_generator(V, e, G).lines(0.0)


def grid_crossings(lines, V):
    out = []
    for L in lines:
        d = L[:, 0] - V
        idx = np.nonzero(np.sign(d[:-1]) * np.sign(d[1:]) < 0)[0]
        w = d[idx] / (d[idx] - d[idx + 1])
        out.extend(L[idx, 1] + w * (L[idx + 1, 1] - L[idx, 1]))
    return np.sort([x for x in out if x > -0.45])


def _best(fn, repeat=3):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), out


def counts_per_point():
    print("Root counts per point (trailing wheel), microseconds per point, best of 3 (spectral: every 10th point, once)")
    V, e = np.meshgrid(np.linspace(0.05, 20, 100), np.linspace(-1, 5, 100))
    cases = [("Fig. 6.2 box 100x100, k = 0.3", dict(V=V, e=e, k=0.3)),
             ("e = 3, k = 0, V = 0.05-3 (2000)", dict(V=np.linspace(0.05, 3.0, 2000), e=3.0, k=0.0))]
    print(f"  {'tyre / points':<46}{'earlier AP':>12}{'today AP':>10}{'spectral':>10}{'AP gain':>9}{'agree':>7}")
    for tyre in ("von_schlippe", "exact_string"):
        m = ss.model("trailing_wheel", tyre=tyre)
        old = BaselineDelayModel(m.key)
        for label, kw in cases:
            n = np.size(kw["V"]) if np.ndim(kw["V"]) else 1
            m.unstable_count(**kw)       # warm-up: the evaluator's map for this point count
            t_old, c_old = _best(lambda: old.unstable_count(**kw))
            t_new, c_new = _best(lambda: m.unstable_count(**kw))
            # the spectral count on every 10th point (its matrices grow like 1/V: slow at low speed)
            sub = {k: (np.ravel(v)[::10] if np.ndim(v) else v) for k, v in kw.items()}
            n_sub = len(sub["V"])
            t_sp, c_sp = _best(lambda: m.spectral_unstable_count(**sub), repeat=1)
            t_sp *= n / n_sub
            agree = bool(np.array_equal(c_old, c_new) and np.array_equal(np.ravel(c_new)[::10], c_sp))
            print(f"  {tyre + ', ' + label:<46}{t_old / n * 1e6:12.1f}{t_new / n * 1e6:10.1f}{t_sp / n * 1e6:10.1f}"
                  f"{t_old / t_new:8.1f}x{'yes' if agree else 'NO':>7}")


def seeding():
    print("D-subdivision seeding: today's defaults vs the earlier (omega_max = 30, 160 frequencies, one pass)")
    earlier = dict(omega_max=30.0, n_omega=160, count_grid=0)
    print(f"  {'case':<44}{'time [s]':>10}{'crossings of e = 3':>20}")
    for tyre, box, k in (("von_schlippe", dict(x=("V", 0.05, 20.0), y=("e", -1.0, 5.0)), 0.3),
                         ("exact_string", dict(x=("V", 0.02, 0.3), y=("e", 2.0, 4.0)), 0.0)):
        m = ss.model("trailing_wheel", tyre=tyre)
        inv = np.linspace(1 / box["x"][2], 1 / box["x"][1], 20000)
        n = m.unstable_count(V=1 / inv, e=3.0, k=k)
        changes = int(np.sum(np.diff(n) != 0))
        for name, opts in (("today", {}), ("earlier", earlier)):
            t0 = time.perf_counter()
            curves = ss.trace(m, **box, k=k, **opts)
            dt = time.perf_counter() - t0
            found = sum(len(b.crossings("e", 3.0)) for b in curves if b.kind == "oscillatory")
            label = f"{tyre}, V {box['x'][1]:g}-{box['x'][2]:g}, k = {k:g}, {name}"
            print(f"  {label:<44}{dt:10.2f}{f'{found} of {changes}':>20}")


def main():
    counts_per_point()
    seeding()
    m = ss.model("trailing_wheel", tyre="von_schlippe")
    ss.trace(m, **BOX, **FIXED)   # warm-up
    times = []
    for _ in range(3):
        t0 = time.perf_counter()
        curves = ss.trace(m, **BOX, **FIXED)
        times.append(time.perf_counter() - t0)
    t_trace = min(times)
    t0 = time.perf_counter()
    lines = grid_method(m)
    t_grid = time.perf_counter() - t0
    print("D-subdivision, trailing wheel with Von Schlippe tyre, Fig. 6.2 box, k = 0.3")
    print(f"  traced boundaries: {len(curves)} ({sum(len(b) for b in curves)} points)")
    print(f"  {'line':<10}{'reference e (1e-11)':<34}{'trace error':>14}{'grid error':>14}")
    err_t, err_g = [], []
    for V in LINES:
        ref = reference(m, V)
        tr = np.sort(np.concatenate([b.crossings("V", V) for b in curves if b.kind == "oscillatory"]))
        gr = grid_crossings(lines, V)
        et = np.max(np.abs(tr - ref)) if tr.shape == ref.shape else float("inf")
        eg = np.max(np.abs(gr - ref)) if gr.shape == ref.shape else float("inf")
        err_t.append(et)
        if np.isfinite(eg):
            err_g.append(eg)
        grid_text = f"{eg:14.2e}" if np.isfinite(eg) else f"{'found ' + str(len(gr)) + ' of ' + str(len(ref)):>14}"
        print(f"  V = {V:<6g}{', '.join(f'{x:.9f}' for x in ref):<34}{et:14.2e}{grid_text}")
    print(f"  {'method':<44}{'time [s]':>10}")
    print(f"  {'trace (D-subdivision, warm, best of 3)':<44}{t_trace:10.3f}")
    print(f"  {'40 x 40 rightmost roots + contour':<44}{t_grid:10.3f}")
    gain = (f"{max(err_g) / max(max(err_t), 1e-16):.1e}x on the lines where the grid found every crossing"
            if err_g else "n/a (the grid missed crossings on every line)")
    print(f"  speed-up: {t_grid / t_trace:.1f}x; accuracy gain: {gain}")


if __name__ == "__main__":
    main()
