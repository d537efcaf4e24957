"""make bench: parameter sweeps (serial, a 2-worker dask LocalCluster) and critical speeds (issue 17).

Trailing wheel, straight tangent tyre.  Measured in one run, each timing the best of ``REPEAT`` runs (the
machine may be shared: the ratios are what to read):

1. ``ss.sweep`` of ``N_MC`` Monte Carlo points (k, e, kappa, sigma sampled, V fixed) - ``stable`` only, and
   all five variables - serially, against the baseline a user writes by hand: draw the sample with numpy, one
   ``m.is_stable`` (or ``m.eigenvalues``) call on all the sampled arrays at once (no blocks, O(N)
   temporaries); then the same
   sweep with ``chunks=`` on a ``distributed.LocalCluster(n_workers=2, threads_per_worker=1)`` (processes),
   and the overhead per chunk from the difference between many small and few large chunks.
2. ``ss.critical_speed`` on ``N_CRIT`` parameter points against the best vectorised bisection on
   ``is_stable`` alone (the same speed grid for the scan, then 50 halvings of every bracket at once), with
   the largest relative difference between the two.

``N_MC`` = 1e7 and ``N_CRIT`` = 1e5, the sizes of issue 17.
"""
from __future__ import annotations

import time

import numpy as np
from scipy import stats

import shimmy_sym as ss

N_MC = 10 ** 7
N_CRIT = 10 ** 5
REPEAT = 2
SAMPLE = dict(k=stats.uniform(0.0, 0.4), e=stats.uniform(-0.5, 3.0), kappa=stats.uniform(0.0, 0.3),
              sigma=stats.uniform(2.0, 2.0))


def best(fn, repeat=REPEAT):
    times, out = [], None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return min(times), out


def samples(m, n, seed=0):
    u = np.random.default_rng(seed).random((n, len(SAMPLE)))
    return {k: d.ppf(np.ascontiguousarray(u[:, j])) for j, (k, d) in enumerate(SAMPLE.items())}


def bench_sweep(m):
    kw = dict(method="monte_carlo", n=N_MC, seed=0, V=5.0, **SAMPLE)
    print(f"1. sweep of {N_MC:.0e} Monte Carlo points (best of {REPEAT}; both sides draw the sample)")
    t_hand, ref = best(lambda: m.is_stable(V=5.0, **samples(m, N_MC)))
    t_ser, ds = best(lambda: ss.sweep(m, variables="stable", **kw))
    assert np.array_equal(ds.stable.values, ref)
    print(f"   stable, hand-written one is_stable call on all points : {t_hand:7.2f} s")
    print(f"   stable, ss.sweep serial (blocks of 2^16)              : {t_ser:7.2f} s   ratio {t_ser / t_hand:5.2f}")
    t_hand_all, _ = best(lambda: m.eigenvalues(V=5.0, **samples(m, N_MC)), repeat=1)
    t_all, full = best(lambda: ss.sweep(m, **kw), repeat=1)
    print(f"   all variables, hand-written eigenvalues on all points : {t_hand_all:7.2f} s")
    print(f"   all variables, ss.sweep serial                        : {t_all:7.2f} s   ratio "
          f"{t_all / t_hand_all:5.2f}")
    try:
        import distributed
    except ImportError:
        print("   (distributed not installed: no cluster timings)")
        return
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, distributed.Client(cluster):
        warm = ss.sweep(m, chunks=N_MC // 2, variables="stable", **kw).compute()   # workers load the library
        assert np.array_equal(warm.stable.values, ds.stable.values)
        t_cl, res = best(lambda: ss.sweep(m, chunks=N_MC // 8, variables="stable", **kw).compute())
        assert np.array_equal(res.stable.values, ds.stable.values)
        t_cl_all, res_all = best(lambda: ss.sweep(m, chunks=N_MC // 8, **kw).compute(), repeat=1)
        same = all(np.array_equal(res_all[v].values, full[v].values, equal_nan=True) for v in full.data_vars)
        few, many = 8, 200
        t_few = t_cl
        t_many, _ = best(lambda: ss.sweep(m, chunks=N_MC // many, variables="stable", **kw).compute())
    print(f"   stable, LocalCluster 2 workers, {few} chunks            : {t_cl:7.2f} s   ratio {t_cl / t_ser:5.2f} "
          "to serial")
    print(f"   all variables, LocalCluster 2 workers, {few} chunks     : {t_cl_all:7.2f} s   ratio "
          f"{t_cl_all / t_all:5.2f} to serial (bit for bit equal: {same})")
    print(f"   overhead per chunk ({many} vs {few} chunks)            : {(t_many - t_few) / (many - few) * 1e3:7.2f} ms")


def bisection_baseline(m, P, lo, hi, nV):
    """Vectorised scan on the same grid, then 50 halvings of every first stable->unstable bracket."""
    grid = np.linspace(lo, hi, nV)
    st = m.is_stable(V=grid, **{k: v[:, None] for k, v in P.items()})
    onset = st[:, :-1] & ~st[:, 1:]
    has = st[:, 0] & onset.any(axis=1)
    j = np.argmax(onset, axis=1)
    a, b = grid[j], grid[j + 1]
    sub = {k: v[has] for k, v in P.items()}
    a, b = a[has], b[has]
    for _ in range(50):
        mid = 0.5 * (a + b)
        s = m.is_stable(V=mid, **sub)
        a, b = np.where(s, mid, a), np.where(s, b, mid)
    out = np.full(len(st), np.nan)
    out[has] = 0.5 * (a + b)
    return out


def bench_critical(m):
    P = samples(m, N_CRIT, seed=1)
    lo, hi, nV = 0.05, 20.0, 256
    print(f"2. critical speed at {N_CRIT:.0e} parameter points, V in [{lo}, {hi}], {nV} grid speeds (best of {REPEAT})")
    t_base, ref = best(lambda: bisection_baseline(m, P, lo, hi, nV))
    t_cs, cs = best(lambda: ss.critical_speed(m, V=(lo, hi, nV), **P))
    onset = cs.status == "onset"           # stable at lo and unstable further on (else speed is lo or inf)
    both = np.isfinite(ref) & onset
    rel = np.max(np.abs(cs.speed[both] - ref[both]) / ref[both]) if both.any() else np.nan
    print(f"   bisection on is_stable (hand-written, vectorised): {t_base:7.2f} s")
    print(f"   ss.critical_speed (scan + Illinois on a_n/H_n-1) : {t_cs:7.2f} s   ratio {t_cs / t_base:5.2f}")
    print(f"   points with a critical speed: {both.sum()} (same set: {np.array_equal(np.isfinite(ref), onset)}), "
          f"largest relative difference {rel:.1e}")
    t_s, _ = best(lambda: ss.sensitivity(m, V=(lo, hi, nV), **P), repeat=1)
    print(f"   ss.sensitivity (critical speed + exact gradients): {t_s:7.2f} s")


def main():
    m = ss.model("trailing_wheel")
    m.is_stable(V=5.0, e=0.0)                  # compile / load before timing
    bench_sweep(m)
    bench_critical(m)


if __name__ == "__main__":
    main()
