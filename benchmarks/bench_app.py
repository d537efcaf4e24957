"""make bench: server-side time of one explorer update (``shimmy app``), as a dragged slider makes them.

One update (:func:`shimmy_sym.app.session.compute`) is what the page waits for after an input: the stability map
of every level (traced boundaries, the shading grid of the live resolution, the stable-side flags), the critical
speeds (``ss.critical_speed``, 256 speeds) and the damping margin at the operating point (``model.eigenvalues``).
A drag is imitated by ten updates at ten values of the steer damping k.  Measured in one run:

* the update, warm (evaluators compiled and loaded), best and median of the ten;
* drawing it (:func:`~shimmy_sym.app.session.render_chart`, matplotlib PNG at 100 dpi), reported beside it;
* the baseline a user would write by hand for the same picture: eigenvalues of every companion matrix on a
  200 x 200 grid per level (vectorised numpy), the contour of the largest real part, and the critical speed
  by the eigenvalues on the same 256 speeds.

Targets (issue 27): an update <= 50 ms for the trailing wheel (Fig. 6.3's box) and <= 200 ms for the
fifth-order yaw_lateral with 4 levels of c_y (Figs 6.9-6.10's box), on this 2-core machine.
"""
from __future__ import annotations

import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # this checkout's package, not another install
import shimmy_sym as ss  # noqa: E402
from shimmy_sym.app import session  # noqa: E402

DRAG = np.linspace(0.15, 0.35, 10)       # the steer damping k of ten successive updates
TARGETS = {"trailing_wheel": 0.050, "yaw_lateral": 0.200}


def timed(fn, args):
    """Best and median wall time, median CPU time of this process (unaffected by other jobs' load), last output."""
    times, cpu, out = [], [], None
    for a in args:
        t, c = time.perf_counter(), time.process_time()
        out = fn(a)
        times.append(time.perf_counter() - t)
        cpu.append(time.process_time() - c)
    return min(times), float(np.median(times)), float(np.median(cpu)), out


def baseline(m, cfg, n=200):
    """By hand: eigenvalues on an n x n grid per level, contour of max Re = 0, critical speed on 256 speeds."""
    import contourpy
    (xn, x0, x1), (yn, y0, y1) = cfg.x, cfg.y
    X, Y = np.meshgrid(np.linspace(x0, x1, n), np.linspace(y0, y1, n))
    levels = [None] if cfg.levels is None else list(cfg.levels[1])
    speeds = np.linspace(*cfg.V_range, session.CRITICAL_SPEEDS)

    def growth(**p):
        c = m.coefficients(**p).reshape(-1, m.order + 1)
        comp = np.zeros((c.shape[0], m.order, m.order))
        comp[:, 0, :] = -c[:, 1:] / c[:, :1]
        comp[:, np.arange(1, m.order), np.arange(m.order - 1)] = 1.0
        return np.linalg.eigvals(comp).real.max(axis=-1)

    out = []
    for level in levels:
        vals = dict(cfg.values)
        if level is not None:
            vals[cfg.levels[0]] = level
        grid = {k: v for k, v in vals.items() if k not in (xn, yn)}
        g = growth(**{**grid, xn: X, yn: Y}).reshape(X.shape)
        lines = contourpy.contour_generator(X, Y, g).lines(0.0)
        gv = growth(**{**{k: v for k, v in vals.items() if k != "V"}, "V": speeds})
        onset = np.nonzero((gv[:-1] < 0) & (gv[1:] >= 0))[0]
        out.append((lines, speeds[onset[0] + 1] if onset.size else np.nan))
    return out


def main():
    print(f"Explorer updates (shimmy app), server side; {os.cpu_count()} cores, load average "
          f"{os.getloadavg()[0]:.1f} at the start")
    print(f"  {'model':<42}{'update best':>12}{'median':>9}{'CPU':>9}{'draw':>9}{'by hand':>10}{'ratio':>8}  target")
    for name in ("trailing_wheel", "yaw_lateral"):
        m = ss.model(name)
        base = session.default_configuration(m)
        configs = [session.with_values(base, k=float(k)) for k in DRAG]
        session.render_chart(base, session.compute(base))            # warm-up: evaluators, matplotlib
        baseline(m, base, 20)
        best, med, cpu, result = timed(session.compute, configs)
        _, draw, _, _ = timed(lambda c, r=result: session.render_chart(c, r), configs[:3])
        _, hand, _, _ = timed(lambda c, m=m: baseline(m, c), configs[:3])
        levels = "" if base.levels is None else f", {len(base.levels[1])} levels of {base.levels[0]}"
        label = f"{name} (order {m.order}{levels})"
        goal = TARGETS[name]
        print(f"  {label:<42}{best * 1e3:10.1f}ms{med * 1e3:7.1f}ms{cpu * 1e3:7.1f}ms{draw * 1e3:7.0f}ms"
              f"{hand * 1e3:8.0f}ms{hand / med:7.1f}x  <= {goal * 1e3:.0f} ms: wall median "
              f"{'met' if med <= goal else 'MISSED'}, CPU {'met' if cpu <= goal else 'MISSED'}")
    print(f"  load average {os.getloadavg()[0]:.1f} at the end (2 cores: above 2, other jobs share the wall time)")
    print("  update = stability map (traced boundaries, shading "
          f"{session.LIVE_RESOLUTION}) + critical speeds + damping margin; by hand = 200x200 eigenvalue grid per "
          "level + contour + 256-speed eigenvalue scan (coarser boundaries, grid-step critical speed)")


if __name__ == "__main__":
    main()
