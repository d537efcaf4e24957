"""make bench: boundary tracing vs a 400 x 400 eigenvalue grid, Fig. 6.7 configuration.

yaw_lateral with beta_gyr = 0.2, c_y = 2, k = 0.25, kappa* = 1.0 in e in [-1, 5],
V in [0.2, 30].  Measured in one run:

* time to trace every boundary (warm: generated evaluators compiled and loaded),
* time of the baseline: coefficients on a 400 x 400 grid, eigenvalues of all
  160 000 companion matrices (vectorised numpy), contour of the largest real part,
* error of each at the four Table 6.1 crossing speeds (e = 0.5) against a
  reference bisection on ``is_stable`` to 1e-12.

Targets (issue 3): tracing <= 50 ms, >= 100x faster and >= 100x more accurate than the grid.
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # this checkout's package, not another install
import shimmy_sym as ss  # noqa: E402

FIXED = dict(beta=0.2, c_y=2.0, k=0.25, kappa=1.0)
BOX = dict(x=("e", -1.0, 5.0), y=("V", 0.2, 30.0))
E_LINE = 0.5


def best_of(fn, repeat):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return min(times), float(np.median(times)), out


def reference_speeds(m):
    """Stability changes along e = 0.5 by bisection on is_stable to 1e-12 (V)."""
    V = np.linspace(0.2, 30, 6000)
    st = m.is_stable(e=E_LINE, V=V, **FIXED)
    out = []
    for i in np.nonzero(st[:-1] != st[1:])[0]:
        lo, hi = V[i], V[i + 1]
        while hi - lo > 1e-12:
            mid = 0.5 * (lo + hi)
            if m.is_stable(e=E_LINE, V=mid, **FIXED) == st[i]:
                lo = mid
            else:
                hi = mid
        out.append(0.5 * (lo + hi))
    return np.array(out)


def grid_method(m, n=400):
    """Baseline: eigenvalues on an n x n grid, contour of max Re = 0."""
    import contourpy
    e = np.linspace(*BOX["x"][1:], n)
    V = np.linspace(*BOX["y"][1:], n)
    E, VV = np.meshgrid(e, V)
    c = m.coefficients(e=E, V=VV, **FIXED).reshape(-1, m.order + 1)
    comp = np.zeros((c.shape[0], m.order, m.order))
    comp[:, 0, :] = -c[:, 1:] / c[:, :1]
    comp[:, np.arange(1, m.order), np.arange(m.order - 1)] = 1.0
    growth = np.linalg.eigvals(comp).real.max(axis=-1).reshape(E.shape)
    lines = contourpy.contour_generator(E, VV, growth).lines(0.0)
    return lines


def grid_crossings(lines):
    out = []
    for L in lines:
        d = L[:, 0] - E_LINE
        idx = np.nonzero(np.sign(d[:-1]) * np.sign(d[1:]) < 0)[0]
        w = d[idx] / (d[idx] - d[idx + 1])
        out.extend(L[idx, 1] + w * (L[idx + 1, 1] - L[idx, 1]))
    return np.sort(np.array(out))


def traced_crossings(curves):
    return np.sort(np.concatenate([b.crossings("e", E_LINE) for b in curves if b.kind == "oscillatory"]))


def main():
    m = ss.model("yaw_lateral")
    ss.trace(m, **BOX, **FIXED)  # warm-up: compile/load the generated evaluators
    grid_method(m, 20)
    t_trace, t_trace_med, curves = best_of(lambda: ss.trace(m, **BOX, **FIXED), 20)
    t_grid, t_grid_med, lines = best_of(lambda: grid_method(m), 3)
    ref = reference_speeds(m)
    tr = traced_crossings(curves)
    gr = grid_crossings(lines)
    err_trace = np.max(np.abs(tr - ref)) if tr.shape == ref.shape else float("inf")
    err_grid = np.max(np.abs(gr - ref)) if gr.shape == ref.shape else float("inf")
    print("Boundary tracing, Fig. 6.7 configuration (yaw_lateral, beta=0.2, c_y=2, k=0.25, kappa*=1; "
          "e in [-1, 5], V in [0.2, 30])")
    print(f"  traced boundaries: {len(curves)} ({sum(len(b) for b in curves)} points)")
    print(f"  reference crossings at e = 0.5 (bisection 1e-12): {', '.join(f'{v:.6f}' for v in ref)}")
    print(f"  {'method':<34}{'best [ms]':>10}{'median [ms]':>13}{'max error at Table 6.1 speeds':>32}")
    print(f"  {'trace (ss.trace, warm)':<34}{t_trace * 1e3:10.2f}{t_trace_med * 1e3:13.2f}{err_trace:32.2e}")
    print(f"  {'400x400 eigenvalues + contour':<34}{t_grid * 1e3:10.2f}{t_grid_med * 1e3:13.2f}{err_grid:32.2e}")
    print(f"  speed-up: {t_grid / t_trace:.0f}x (target >= 100x, trace <= 50 ms: "
          f"{'met' if t_trace <= 0.05 else 'MISSED'})")
    ratio = err_grid / max(err_trace, 1e-16)
    print(f"  accuracy gain: {ratio:.1e}x (trace error floored at 1e-16; target >= 100x)")


if __name__ == "__main__":
    main()
