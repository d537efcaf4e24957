"""make bench: D-subdivision tracing of a delay model vs a grid of rightmost-root computations.

Trailing wheel with the Von Schlippe tyre (normalised forces), Fig. 6.2 box (V in [0.05, 20],
e in [-1, 5]), one damping level k = 0.3.  Measured in one run:

* time of ``ss.trace`` (D-subdivision: frequency-sweep seeds, continuation in (V, e, omega_s),
  stable side by the argument principle),
* time of the baseline: the rightmost characteristic root (vectorised Newton from a grid of starts,
  :meth:`DelayModel.rightmost_roots`) at every node of a 40 x 40 grid, contour of its real part,
* error of each at three crossing points (e on the lines V = 2, 8, 15) against a reference bisection
  on the sign of the rightmost root to 1e-11.
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # this checkout's package, not another install
import shimmy_sym as ss  # noqa: E402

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


def main():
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
