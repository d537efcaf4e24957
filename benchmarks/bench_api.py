"""make bench: the public API against the few lines a user writes by hand (issue 28), in one run.

Every row times a public call end to end (validation included) against the hand-written numpy baseline of
the same points, measured in the same run (medians of ``REPEAT`` runs; the machine may be shared, the load
average is printed):

1. trailing wheel (6.13), ``is_stable`` on a 400 x 400 broadcast grid (e column x V row, k = 0.1) against the
   closed-form Hurwitz conditions (6.17)-(6.19) in numpy, each term on its own broadcast shape;
2. yaw_lateral, ``is_stable`` and ``hurwitz`` on 1e6 full random arrays (all 14 parameters varying) against
   the hand-nested numpy minors of the same points (coefficients factored by hand, minors in the a_i);
3. yaw_lateral, ``unstable_count`` on 1e6 random points against ``is_stable`` of the same points (target
   <= 3x), and the count's agreement with the eigenvalue count (numpy ``eigvals`` of the companion matrices);
4. trailing wheel, ``unstable_count`` on 160 000 grid points against numpy ``eigvals`` of the companion
   matrices of the same points;
5. ``shimmy_probability`` with 1e5 draws x 20 speeds (no Sobol design) against a numpy Hurwitz Monte Carlo
   (the same draws, the closed-form (6.17)-(6.19) on (N, 1) x (1, 20));
6. one scalar ``is_stable`` call (the fixed cost of the API);
7. peak RSS (``VmHWM``) of ``is_stable`` on a 2500 x 4000 broadcast grid, in a fresh child process.

Rows 1 and 5 are repeated against the same numpy baselines in a child whose glibc malloc keeps freed memory
(``MALLOC_MMAP_THRESHOLD_``/``MALLOC_TRIM_THRESHOLD_`` raised): numpy's full-shape temporaries then cost no
page faults, the fastest the hand-written code gets on this machine (on a loaded VM the default allocator's
page faults make it several times slower).
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from scipy import stats

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_kernel import hand_nested  # the hand-written yaw_lateral minors

import shimmy_sym as ss

ROOT = Path(ss.__file__).resolve().parent.parent       # children import the shimmy_sym measured here
REPEAT = 7
SAMPLE = dict(k=stats.uniform(0.0, 0.4), e=stats.uniform(-0.5, 3.0), kappa=stats.uniform(0.0, 0.3),
              sigma=stats.uniform(2.0, 2.0))


def median_of(fn, repeat=REPEAT):
    times, out = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return float(np.median(times)), out


def tw_closed_form(a=1.0, sigma=3.0, t=0.5, e=0.0, V=1.0, k=0.0, kappa=0.0, c_psi=0.0, C_gyr=0.0):
    """Trailing wheel, straight tangent tyre: (6.13) and the Hurwitz conditions (6.17)-(6.19) by hand.

    a0 = sigma V^2 > 0 always; stable iff a1 > 0, a3 > 0 and H2 = a1 a2 - a0 a3 > 0 (a2 > 0 is implied).
    Each term on the broadcast shape of what it depends on (numpy's own broadcasting).
    """
    V2 = V * V
    a0 = V2 * sigma
    a1 = V2 * (C_gyr * (e - a) + 1.0) + V * (k * sigma) + kappa * sigma
    a2 = C_gyr * V2 + V * k + (e * e + e * t - a * e - a * t + c_psi * sigma + kappa)
    a3 = c_psi + e + t
    return (a1 > 0) & (a3 > 0) & (a1 * a2 - a0 * a3 > 0)


def companion_count(coeffs):
    """Right-half-plane roots of each row of coefficients (N, n+1) from numpy eigvals of the companion matrix."""
    N, n = coeffs.shape[0], coeffs.shape[1] - 1
    comp = np.zeros((N, n, n))
    comp[:, 0, :] = -coeffs[:, 1:] / coeffs[:, :1]
    comp[:, np.arange(1, n), np.arange(n - 1)] = 1.0
    roots = np.linalg.eigvals(comp)
    return np.sum(roots.real > 1e-10 * np.maximum(np.abs(roots), 1e-300), axis=-1)


MEMORY_CHILD = """
import json, sys, time
import numpy as np
def hwm():
    with open("/proc/self/status") as f:
        return next(int(line.split()[1]) for line in f if line.startswith("VmHWM")) / 1024
import shimmy_sym as ss
m = ss.model(sys.argv[1])
m.is_stable(V=np.linspace(0.1, 20, 10))
rows, cols = int(sys.argv[3]), int(sys.argv[4])
e, V = np.linspace(-1, 5, rows)[:, None], np.linspace(0.1, 20, cols)[None, :]
before = hwm()
t0 = time.perf_counter()
fixed = dict(c_y=2.0, beta=0.2, k=0.25, kappa=1.0) if sys.argv[1] == "yaw_lateral" else dict(k=0.1)
out = getattr(m, sys.argv[2])(e=e, V=V, **fixed)
print(json.dumps({"before": before, "peak": hwm(), "seconds": time.perf_counter() - t0, "points": out.size}))
"""


TUNED_CHILD = """
import json, sys, time
sys.path.insert(0, sys.argv[1])
import numpy as np
from bench_api import SAMPLE, tw_closed_form
def median(fn, repeat):
    ts = []
    for _ in range(repeat):
        t0 = time.perf_counter(); fn(); ts.append(time.perf_counter() - t0)
    return float(np.median(ts))
e, V = np.linspace(-1, 5, 400)[:, None], np.linspace(0.05, 20, 400)[None, :]
speeds = np.linspace(0.5, 10, 20)
def mc():
    u = np.random.default_rng(1).random((100_000, len(SAMPLE)))
    s = {k: d.ppf(np.ascontiguousarray(u[:, j]))[:, None] for j, (k, d) in enumerate(SAMPLE.items())}
    return (~tw_closed_form(V=speeds[None, :], **s)).mean(axis=0)
tw_closed_form(e=e, V=V, k=0.1); mc()
print(json.dumps({"grid": median(lambda: tw_closed_form(e=e, V=V, k=0.1), 21), "mc": median(mc, 5)}))
"""


def tuned_baselines():
    """The closed-form baselines in a child whose glibc malloc keeps freed memory (no page faults for the
    temporaries: MALLOC_MMAP_THRESHOLD_ and MALLOC_TRIM_THRESHOLD_ raised), the fastest the hand-written
    numpy gets on this machine."""
    env = {**os.environ, "MALLOC_MMAP_THRESHOLD_": str(1 << 30), "MALLOC_TRIM_THRESHOLD_": str(1 << 31),
           "MALLOC_TOP_PAD_": str(1 << 28)}
    done = subprocess.run([sys.executable, "-c", TUNED_CHILD, str(Path(__file__).resolve().parent)], cwd=ROOT,
                          env=env, capture_output=True, text=True, timeout=900, check=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def memory(key, method, rows=2500, cols=4000):
    done = subprocess.run([sys.executable, "-c", MEMORY_CHILD, key, method, str(rows), str(cols)], cwd=ROOT, capture_output=True,
                          text=True, timeout=900, check=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def main():
    print(f"issue 28: the public API end to end against hand-written numpy (medians of {REPEAT}; "
          f"load average {os.getloadavg()[0]:.2f}, threads {os.environ.get('SHIMMY_SYM_THREADS', '1')})")
    rows = []
    tw, yl = ss.model("trailing_wheel"), ss.model("yaw_lateral")

    # 1. broadcast grid
    e, V = np.linspace(-1, 5, 400)[:, None], np.linspace(0.05, 20, 400)[None, :]
    tw.is_stable(e=e, V=V, k=0.1)
    t_api, got = median_of(lambda: tw.is_stable(e=e, V=V, k=0.1), 21)
    t_hand, ref = median_of(lambda: tw_closed_form(e=e, V=V, k=0.1), 21)
    assert np.array_equal(got, ref), "is_stable differs from the closed form on the grid"
    rows.append(("trailing wheel is_stable, 400 x 400 broadcast grid", t_api, "closed-form (6.17)-(6.19)",
                 t_hand, t_hand / t_api, ">= 1x"))

    # 2. full random arrays
    N = 1_000_000
    names = list(yl.parameter_specs)
    rng = np.random.default_rng(0)
    lo = {"V": 0.1, "sigma": 0.5, "m": 0.1}
    cols = {n: np.ascontiguousarray(rng.uniform(lo.get(n, 0.0), 3.0, N)) for n in names}

    def nested_stable():
        a, h = hand_nested(**cols)
        sign = np.sign(a[0])
        ok = sign != 0
        for k, col in enumerate(h):
            ok &= (col * sign if k % 2 == 0 else col) > 0
        return ok

    yl.is_stable(**cols)
    t_nested, ref = median_of(nested_stable, 5)
    t_api, got = median_of(lambda: yl.is_stable(**cols), 5)
    agree = np.mean(got == ref)
    rows.append(("yaw_lateral is_stable, 1e6 full random arrays", t_api, "hand-nested numpy minors + verdict",
                 t_nested, t_nested / t_api, ">= 3x"))
    t_nested_h, _ = median_of(lambda: hand_nested(**cols), 5)
    t_api_h, _ = median_of(lambda: yl.hurwitz(**cols), 5)
    rows.append(("yaw_lateral hurwitz, 1e6 full random arrays", t_api_h, "hand-nested numpy minors",
                 t_nested_h, t_nested_h / t_api_h, ""))
    t_stable = t_api

    # 3. unstable_count against is_stable, and against the eigenvalues
    t_count, count = median_of(lambda: yl.unstable_count(**cols), 3)
    coeffs = yl.coefficients(**cols)
    eig = companion_count(coeffs)
    count_agree = int(np.sum(count == eig))
    rows.append(("yaw_lateral unstable_count, 1e6 random points", t_count, "is_stable of the same points",
                 t_stable, t_count / t_stable, "<= 3x (time ratio)"))

    # 4. trailing wheel counts on the grid
    e4, V4 = np.linspace(-1, 5, 400)[:, None], np.linspace(0.05, 20, 400)[None, :]
    t_api4, count4 = median_of(lambda: tw.unstable_count(e=e4, V=V4, k=0.1), 5)
    c4 = tw.coefficients(e=e4, V=V4, k=0.1).reshape(-1, 4)
    t_eig4, _ = median_of(lambda: companion_count(tw.coefficients(e=e4, V=V4, k=0.1).reshape(-1, 4)), 5)
    agree4 = int(np.sum(count4.ravel() == companion_count(c4)))
    rows.append(("trailing wheel unstable_count, 160 000 grid points", t_api4, "numpy eigvals of companions",
                 t_eig4, t_eig4 / t_api4, ""))

    # 5. shimmy_probability
    speeds = np.linspace(0.5, 10, 20)
    n_mc = 100_000

    def hand_mc():
        u = np.random.default_rng(1).random((n_mc, len(SAMPLE)))
        s = {k: d.ppf(np.ascontiguousarray(u[:, j]))[:, None] for j, (k, d) in enumerate(SAMPLE.items())}
        return (~tw_closed_form(V=speeds[None, :], **s)).mean(axis=0)

    def api_mc():
        return ss.shimmy_probability(tw, speeds, SAMPLE, n=n_mc, seed=1, n_sobol=None).probability.values

    api_mc()
    t_hand5, p_hand = median_of(hand_mc, 5)
    t_api5, p_api = median_of(api_mc, 5)
    assert np.array_equal(p_hand, p_api), "shimmy_probability differs from the hand-written Monte Carlo"
    rows.append(("shimmy_probability, 1e5 draws x 20 speeds", t_api5, "numpy Hurwitz Monte Carlo", t_hand5,
                 t_hand5 / t_api5, ">= 2x"))

    # 6. one scalar call
    tw.is_stable(V=2.0, e=0.3)
    t_scalar, _ = median_of(lambda: [tw.is_stable(V=2.0, e=0.3) for _ in range(200)], 5)
    t_scalar_np, _ = median_of(lambda: [tw_closed_form(V=2.0, e=0.3) for _ in range(200)], 5)
    cpu = []
    for _ in range(5):                   # CPU time of the same calls (less sensitive to a shared machine)
        c0 = time.process_time()
        for _ in range(200):
            tw.is_stable(V=2.0, e=0.3)
        cpu.append(time.process_time() - c0)
    t_scalar_cpu = float(np.median(cpu))

    tuned = tuned_baselines()
    print("\n| case | shimmy_sym | baseline | baseline time | speed-up (baseline / shimmy_sym) | target |")
    print("|---|---|---|---|---|---|")
    for case, t_a, base, t_b, ratio, target in rows:
        print(f"| {case} | {t_a * 1e3:.2f} ms | {base} | {t_b * 1e3:.2f} ms | {ratio:.2f}x | {target} |")
    print(f"| (same, baseline with glibc malloc tuned: no page faults) trailing wheel grid | {rows[0][1] * 1e3:.2f} ms "
          f"| closed form, tuned malloc | {tuned['grid'] * 1e3:.2f} ms | {tuned['grid'] / rows[0][1]:.2f}x | >= 1x |")
    print(f"| (same) shimmy_probability | {t_api5 * 1e3:.2f} ms | numpy Monte Carlo, tuned malloc | "
          f"{tuned['mc'] * 1e3:.2f} ms | {tuned['mc'] / t_api5:.2f}x | >= 2x |")
    print(f"\nunstable_count / is_stable time ratio (yaw_lateral, 1e6 points): {t_count / t_stable:.2f} (target <= 3)")
    print(f"is_stable agreement with the hand-nested verdict: {agree:.6f}")
    print(f"unstable_count = eigenvalue count: yaw_lateral {count_agree} of {N}; trailing wheel {agree4} of "
          f"{c4.shape[0]}")
    print(f"one scalar is_stable call: {t_scalar / 200 * 1e6:.1f} us wall, {t_scalar_cpu / 200 * 1e6:.1f} us CPU "
          f"(closed-form numpy on scalars: {t_scalar_np / 200 * 1e6:.1f} us)")
    for key in ("trailing_wheel", "yaw_lateral"):
        got = memory(key, "is_stable")
        print(f"peak RSS of {key} is_stable on a 2500 x 4000 broadcast grid (1e7 points): {got['peak']:.0f} MB "
              f"({got['before']:.0f} MB before the call; the full-shape answer is {got['points'] / 2**20:.0f} MB; "
              f"one float64 parameter of the full shape would be {8 * got['points'] / 2**20:.0f} MB), "
              f"{got['seconds'] * 1e3:.0f} ms")
    got = memory("yaw_lateral", "unstable_count", 1000, 1000)
    print(f"peak RSS of yaw_lateral unstable_count on a 1000 x 1000 grid: {got['peak']:.0f} MB "
          f"({got['before']:.0f} MB before), {got['seconds'] * 1e3:.0f} ms")


if __name__ == "__main__":
    main()
