"""make bench: the SIMD kernel of yaw_lateral (issue 17, item 1) against hand-written nested numpy and casadi.

Measured in one run, on the same 1e6 random points (all 14 parameters varying):

* the Hurwitz minors H1..H5 with their coefficients: the compiled SIMD kernel on 1 and 2 threads, a
  hand-written nested numpy expression (coefficients factored by hand from (6.42) with f and k_y, the minors
  of a quintic written out in the a_i: the best a user could write in numpy; the baseline), today's casadi
  path (compiled serial map), the casadi VM, and the no-compiler fallback (the same instruction list replayed
  in numpy, :class:`~shimmy_sym.numeric.kernel.NumpyKernel`);
* the verdict kernel alone (what ``is_stable`` streams: no coefficient or minor arrays are written), on the
  1e6 random points and on a 2500 x 4000 design grid (e and V varying, broadcast: the compute-bound case, where
  the 2-thread target applies), against the hand-written numpy verdict of the same grid (1000 x 1000);
* the memory bound of the full-array ``hurwitz``: it moves 200 bytes per point (14 columns read, 11
  written into fresh arrays), so the machine's own stream bandwidth (a numpy copy on 1 and 2 threads) and the
  cost of first-touching fresh output pages, measured in the same run, give its fastest possible time;
* ``Model.is_stable`` end to end (validation included) with the kernel on 1 and 2 threads, and with the
  kernel disabled (``SHIMMY_SYM_NO_KERNEL=1``: the casadi evaluator, streamed);
* the memory of ``is_stable`` on 1e7 points, in a fresh child process (peak RSS ``VmHWM`` of
  ``/proc/self/status``, Python allocations by ``tracemalloc``): a 2500 x 4000 broadcast grid, and 1e7
  points given as a full array; and of ``unstable_count`` (eigenvalues, streamed) on a 1000 x 1000 grid.

Ratios are against the hand-written numpy baseline of the same run.  The machine may be shared: the load
average is printed with the results.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
N = 1_000_000


def best_of(fn, repeat=5):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def cores_obtained(fn, repeat=3):
    """Process CPU time / wall time of ``fn`` (how many cores the run actually got on a shared machine)."""
    ratios = []
    for _ in range(repeat):
        w, c = time.perf_counter(), time.process_time()
        fn()
        ratios.append((time.process_time() - c) / (time.perf_counter() - w))
    return max(ratios)


def hand_nested(a, sigma, t, e, V, k, kappa, c_psi, c_y, m, beta, zeta, f, k_y):
    """yaw_lateral coefficients a_0..a_5 and Hurwitz minors H_1..H_5 in numpy, written by hand (nested)."""
    G = a * (f - e - f * zeta - t) + c_psi * sigma + e * e + e * f * zeta - e * f + e * t + kappa
    bm = beta * m
    a0 = m * sigma
    a1 = V * m * (bm * f * sigma + 1) + sigma * (m * (f * f * k_y + k + kappa / V) + k_y)
    a2 = (V * V * bm * m * (beta * sigma + f)
          + V * (bm * f * k_y * sigma + f * f * k_y * m + k * m + k_y)
          + m * (a * (f - e - t) + c_psi * sigma + c_y * f * f * sigma + e * e - e * f * zeta - e * f + e * t
                 + f * f * zeta - f * t * zeta + kappa)
          + sigma * (c_y + k * k_y) + zeta * zeta + k_y * kappa * sigma / V)
    a3 = (V * V * V * bm * bm + V * V * bm * f * k_y
          + V * (bm * (c_y * f * sigma + zeta * (f - a - t)) + m * (c_psi + c_y * f * f + e - f + t) + c_y + k * k_y)
          + k_y * G + c_y * k * sigma + k * zeta * zeta + kappa * (c_y * sigma + zeta * zeta) / V)
    a4 = (V * V * bm * (c_y * f + zeta) + V * (c_psi * k_y + c_y * k + k_y * (e + f * zeta - f + t)) + c_y * G
          + c_psi * zeta * zeta)
    a5 = V * c_y * (c_psi + e + f * zeta - f + t)
    a0a3 = a0 * a3
    H1 = a1
    H2 = a1 * a2 - a0a3
    H3 = a3 * H2 - a1 * (a1 * a4 - a0 * a5)
    H4 = a4 * H3 - a5 * (a1 * a2 * a2 - a0 * a1 * a4 - a0a3 * a2 + a0 * a0 * a5)
    H5 = a5 * H4
    return (a0, a1, a2, a3, a4, a5), (H1, H2, H3, H4, H5)


MEMORY_CHILD = """
import json, sys, time, tracemalloc
import numpy as np


def hwm():
    # peak RSS of this process image (VmHWM; getrusage's ru_maxrss would include the parent's peak from
    # before the exec on Linux)
    with open("/proc/self/status") as f:
        return next(int(line.split()[1]) for line in f if line.startswith("VmHWM")) / 1024



import shimmy_sym as ss
m = ss.model("yaw_lateral")
case, threads = sys.argv[1], int(sys.argv[2])
m.is_stable(V=np.linspace(0.1, 20, 10), c_y=2.0, beta=0.2, k=0.25, kappa=1.0)        # load the kernel
method = m.is_stable
if case == "grid":
    params = dict(e=np.linspace(-1, 5, 2500)[:, None], V=np.linspace(0.1, 20, 4000)[None, :])
elif case == "count":               # unstable_count (eigenvalues per block) on a 1e6-point grid
    params = dict(e=np.linspace(-1, 5, 1000)[:, None], V=np.linspace(0.1, 20, 1000)[None, :])
    method = lambda threads, **p: m.unstable_count(**p)
else:
    params = dict(V=np.random.default_rng(0).uniform(0.1, 20, 10_000_000), e=0.5)
before = hwm()
tracemalloc.start()
t0 = time.perf_counter()
stable = method(threads=threads, c_y=2.0, beta=0.2, k=0.25, kappa=1.0, **params)
elapsed = time.perf_counter() - t0
traced = tracemalloc.get_traced_memory()[1] / 2**20
tracemalloc.stop()
peak = hwm()
print(json.dumps({"points": int(stable.size), "before": before, "peak": peak, "traced": traced,
                  "seconds": elapsed, "stable": float(stable.mean())}))
"""


def memory(case, threads, env):
    done = subprocess.run([sys.executable, "-c", MEMORY_CHILD, case, str(threads)], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=900, check=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def hand_verdict(a, h):
    """The strict Hurwitz verdict of Model.is_stable from hand-written coefficients and minors (numpy)."""
    sign = np.sign(a[0])
    stable = np.broadcast_to(sign != 0, np.broadcast_shapes(*[np.shape(x) for x in (*a, *h)])).copy()
    for k, column in enumerate(h):
        stable &= (column * sign if k % 2 == 0 else column) > 0
    return stable


def split_run(threads, parts, fn):
    """``fn(part)`` for every part, on ``threads`` threads (numpy releases the GIL in its loops)."""
    if threads == 1:
        for part in parts:
            fn(part)
    else:
        with ThreadPoolExecutor(threads) as pool:
            list(pool.map(fn, parts))


def bandwidth(threads, n=50_000_000):
    """Stream bandwidth [GB/s] of a numpy copy of n doubles split over ``threads`` threads (read + write)."""
    src, dst = np.ones(n), np.zeros(n)
    edges = np.linspace(0, n, 17).astype(int)
    parts = list(zip(edges[:-1], edges[1:]))
    t = best_of(lambda: split_run(threads, parts, lambda se: np.copyto(dst[se[0]:se[1]], src[se[0]:se[1]])))
    return 16 * n / t / 1e9


def first_touch(threads, n=11 * N):
    """Seconds to allocate and write n doubles of fresh memory (what Kernel.hurwitz's outputs cost)."""
    def once():
        def part(_):
            np.empty(n // threads).fill(1.0)
        split_run(threads, list(range(threads)), part)
    return best_of(once)


def main():
    with tempfile.TemporaryDirectory() as cache:
        os.environ["SHIMMY_SYM_CACHE"] = cache
        import shimmy_sym as ss
        from shimmy_sym.numeric.kernel import StreamedColumns, kernel_for, numpy_kernel
        from shimmy_sym.numeric.loader import Evaluator

        yl = ss.model("yaw_lateral")
        names = list(yl.parameter_specs)
        rng = np.random.default_rng(0)
        lo = {"V": 0.1, "sigma": 0.5, "m": 0.1}
        cols = [np.ascontiguousarray(rng.uniform(lo.get(n, 0.0), 3.0, N)) for n in names]
        params = dict(zip(names, cols))
        kern = kernel_for("yaw_lateral")
        if kern is None:
            print("bench_kernel: no C compiler (or SHIMMY_SYM_NO_KERNEL set): nothing to measure")
            return
        compiled = Evaluator("yaw_lateral", compiled=True)
        vm = Evaluator("yaw_lateral", compiled=False)
        kern.hurwitz(cols)
        compiled(cols)

        t_hand = best_of(lambda: hand_nested(*cols))
        t_k1 = best_of(lambda: kern.hurwitz(cols, threads=1))
        t_k2 = best_of(lambda: kern.hurwitz(cols, threads=2))
        t_cas = best_of(lambda: compiled(cols), repeat=3)
        t_vm = best_of(lambda: vm(cols), repeat=1)
        t_np = best_of(lambda: numpy_kernel("yaw_lateral").hurwitz(cols), repeat=2)
        source = StreamedColumns(*yl.validated_values(**params))
        t_v1 = best_of(lambda: kern.stable(source, threads=1))
        t_v2 = best_of(lambda: kern.stable(source, threads=2))
        got_v1 = cores_obtained(lambda: kern.stable(source, threads=1))
        got_v2 = cores_obtained(lambda: kern.stable(source, threads=2))
        grid = dict(e=np.linspace(-1, 5, 2500)[:, None], V=np.linspace(0.1, 20, 4000)[None, :], c_y=2.0, beta=0.2,
                    k=0.25, kappa=1.0)
        grid_source = StreamedColumns(*yl.validated_values(**grid))
        # per point of the grid, in units of the 1e6-point times (ns() divides by N)
        t_g1 = best_of(lambda: kern.stable(grid_source, threads=1)) * N / grid_source.size
        t_g2 = best_of(lambda: kern.stable(grid_source, threads=2)) * N / grid_source.size
        got_g1 = cores_obtained(lambda: kern.stable(grid_source, threads=1))
        got_g2 = cores_obtained(lambda: kern.stable(grid_source, threads=2))
        small = dict(grid, e=np.linspace(-1, 5, 1000)[:, None], V=np.linspace(0.1, 20, 1000)[None, :])
        full = {n: (small[n] if n in small else yl.parameters[n]) for n in names}
        t_hand_grid = best_of(lambda: hand_verdict(*hand_nested(**full)), repeat=3)   # 1e6 points: ns() as is
        same_grid = bool(np.array_equal(hand_verdict(*hand_nested(**full)), yl.is_stable(**small)))
        bw1, bw2 = bandwidth(1), bandwidth(2)
        touch1, touch2 = first_touch(1), first_touch(2)
        t_s1 = best_of(lambda: yl.is_stable(threads=1, **params))
        t_s2 = best_of(lambda: yl.is_stable(threads=2, **params))
        os.environ["SHIMMY_SYM_NO_KERNEL"] = "1"
        t_sref = best_of(lambda: yl.is_stable(**params), repeat=2)
        ref = yl.is_stable(**params)
        del os.environ["SHIMMY_SYM_NO_KERNEL"]
        same_verdict = bool(np.array_equal(ref, yl.is_stable(**params)))

        ka, kh = kern.hurwitz(cols)
        ca, ch = compiled(cols)
        bitwise = bool(np.array_equal(kh.view(np.uint64) if kh.flags.c_contiguous else
                                      np.ascontiguousarray(kh).view(np.uint64), ch.view(np.uint64)))
        _, hh = hand_nested(*cols)
        rel = max(float(np.max(np.abs(kh[:, j] - hh[j]) / np.maximum(np.abs(hh[j]), 1e-300 + np.abs(kh[:, j]))))
                  for j in range(5))

        env = {**os.environ}
        mem = {(case, th): memory(case, th, env) for case in ("grid", "array") for th in (1, 2)}
        count = memory("count", 1, env)

    ns = lambda t: t / N * 1e9
    load = os.getloadavg()
    print(f"SIMD kernel of yaw_lateral: coefficients and Hurwitz minors H1..H5 at {N:.0e} random points "
          f"(best of 5; flags {' '.join(kern.flags)})")
    print(f"  load average at the end: {load[0]:.2f} {load[1]:.2f} {load[2]:.2f} on {os.cpu_count()} cores")
    print(f"  hand-written nested numpy : {ns(t_hand):7.1f} ns/point  (baseline)")
    print(f"  kernel, 1 thread          : {ns(t_k1):7.1f} ns/point  {t_hand / t_k1:5.1f}x faster (target >= 3)")
    print(f"  kernel, 2 threads         : {ns(t_k2):7.1f} ns/point  {t_hand / t_k2:5.1f}x faster, "
          f"{t_k1 / t_k2:.2f}x over 1 thread (target >= 1.8)")
    print(f"  casadi compiled map       : {ns(t_cas):7.1f} ns/point  kernel 1 thread {t_cas / t_k1:.1f}x faster")
    print(f"  casadi VM                 : {ns(t_vm):7.1f} ns/point  {t_vm / t_hand:.1f}x the numpy baseline")
    print(f"  numpy program (no compiler): {ns(t_np):7.1f} ns/point  {t_vm / t_np:.1f}x faster than the VM, "
          f"{t_np / t_hand:.2f}x the numpy baseline's time")
    print(f"  kernel == casadi bit for bit: {bitwise}; max relative difference to hand-written numpy {rel:.1e}")
    print(f"  verdict kernel only (no coefficient/minor arrays written): 1 thread {ns(t_v1):.1f} ns/point "
          f"({t_hand / t_v1:.1f}x the numpy baseline), 2 threads {ns(t_v2):.1f} ns/point ({t_v1 / t_v2:.2f}x)")
    print(f"  cores obtained (process CPU time / wall time) by the verdict kernel: 1 thread {got_v1:.2f}, "
          f"2 threads {got_v2:.2f} (a 2-thread speed-up needs a second idle core)")
    print("  memory bound of the full-array kernel (200 bytes per point: 14 columns read, 11 written fresh):")
    print(f"    stream bandwidth (numpy copy): 1 thread {bw1:.1f} GB/s, 2 threads {bw2:.1f} GB/s ({bw2 / bw1:.2f}x); "
          f"first touch of the 88 MB of fresh output: 1 thread {ns(touch1):.1f} ns/point, 2 threads "
          f"{ns(touch2):.1f} ns/point ({touch1 / touch2:.2f}x)")
    # the traffic at the copy's bandwidth, plus the first touch of the outputs
    bound1, bound2 = ns(200 * N / (bw1 * 1e9) + touch1), ns(200 * N / (bw2 * 1e9) + touch2)
    print(f"    fastest possible full-array kernel: 1 thread {bound1:.1f} ns/point, 2 threads {bound2:.1f} ns/point "
          f"(at most {bound1 / bound2:.2f}x from a second thread); the kernel takes {ns(t_k1) / bound1:.2f} and "
          f"{ns(t_k2) / bound2:.2f} times that")
    print("verdict kernel on a 2500 x 4000 design grid (e, V broadcast; 8 other parameters fixed: compute-bound):")
    print(f"  1 thread {ns(t_g1):.1f} ns/point, 2 threads {ns(t_g2):.1f} ns/point: {t_g1 / t_g2:.2f}x over 1 thread "
          f"(target >= 1.8); cores obtained {got_g1:.2f} / {got_g2:.2f}")
    print(f"  hand-written numpy verdict of a 1000 x 1000 grid (broadcast into full arrays): {ns(t_hand_grid):.1f} "
          f"ns/point; kernel 1 thread {t_hand_grid / t_g1:.1f}x, 2 threads {t_hand_grid / t_g2:.1f}x faster; "
          f"same verdicts as is_stable: {same_grid}")
    print(f"is_stable end to end at {N:.0e} points (validation of 14 full arrays included):")
    print(f"  kernel 1 thread {ns(t_s1):.1f} ns/point, 2 threads {ns(t_s2):.1f} ns/point ({t_s1 / t_s2:.2f}x); "
          f"casadi path (SHIMMY_SYM_NO_KERNEL=1) {ns(t_sref):.1f} ns/point ({t_sref / t_s1:.1f}x slower); "
          f"same verdicts: {same_verdict}")
    print("is_stable memory on 1e7 points (fresh process; RSS after imports and inputs -> peak; Python peak "
          "allocations of the call) (target <= 200 MB peak RSS):")
    for (case, th), r in mem.items():
        what = "2500 x 4000 broadcast grid" if case == "grid" else "V as a full 1e7 array   "
        print(f"  {what}, {th} thread(s): {r['before']:6.0f} MB -> {r['peak']:6.0f} MB RSS, "
              f"call allocations {r['traced']:6.1f} MB, {r['seconds']:.2f} s ({r['stable']:.3f} stable)")
    print(f"unstable_count (eigenvalue path, streamed) on a 1000 x 1000 grid: {count['before']:.0f} MB -> "
          f"{count['peak']:.0f} MB RSS, call allocations {count['traced']:.1f} MB, {count['seconds']:.1f} s")


if __name__ == "__main__":
    main()
