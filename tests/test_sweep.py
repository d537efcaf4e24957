"""Sweeps, critical speeds, sensitivities, probability of shimmy (issue 17): against independent oracles."""
import subprocess
import sys
import tracemalloc
from pathlib import Path

import numpy as np
import pytest

import shimmy_sym as ss

xr = pytest.importorskip("xarray")
from scipy import stats  # noqa: E402

import importlib  # noqa: E402
from shimmy_sym.sweeps import (critical_speed, sensitivity, shimmy_probability, sobol_first_order,  # noqa: E402
                              sweep, wilson_interval)

sweep_module = importlib.import_module("shimmy_sym.sweeps")
ROOT = Path(__file__).resolve().parent.parent
E = np.linspace(-1, 5, 13)
V = np.linspace(0.1, 20, 11)


@pytest.fixture(scope="module")
def tw():
    return ss.model("trailing_wheel")


def _oracle(roots):
    """Spectral abscissa, damping ratio and frequency of the least damped mode, point by point."""
    out = []
    for r in roots.reshape(-1, roots.shape[-1]):
        osc = [x for x in r if abs(x.imag) > 1e-12 * abs(x)]
        best = min(osc, key=lambda x: -x.real / abs(x)) if osc else None
        out.append((max(x.real for x in r), np.nan if best is None else -best.real / abs(best),
                    np.nan if best is None else abs(best.imag)))
    return np.array(out).reshape(roots.shape[:-1] + (3,))


# ---------------------------------------------------------------------- sweep
def test_grid_has_the_parameters_as_dimensions_and_matches_the_model(tw):
    ds = sweep(tw, e=E, V=V, k=0.1)
    assert ds.stable.dims == ("e", "V") and ds.stable.dtype == bool
    assert float(ds.k) == 0.1 and float(ds.sigma) == 3.0          # fixed and default parameters as coordinates
    grid = dict(e=E[:, None], V=V, k=0.1)
    np.testing.assert_array_equal(ds.stable.values, tw.is_stable(**grid))
    np.testing.assert_array_equal(ds.unstable_count.values, tw.unstable_count(**grid))
    ref = _oracle(np.linalg.eigvals(np.stack([np.stack([_companion(c) for c in row])
                                              for row in tw.coefficients(**grid)])))
    np.testing.assert_allclose(ds.spectral_abscissa.values, ref[..., 0], rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(ds.damping_ratio.values, ref[..., 1], rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(ds.frequency.values, ref[..., 2], rtol=1e-9, atol=1e-12)
    # stability <=> negative spectral abscissa (Hurwitz against the roots)
    clear = np.abs(ds.spectral_abscissa.values) > 1e-9
    np.testing.assert_array_equal(ds.stable.values[clear], (ds.spectral_abscissa.values < 0)[clear])


def _companion(c):
    n = len(c) - 1
    comp = np.zeros((n, n))
    comp[0] = -np.asarray(c[1:]) / c[0]
    comp[np.arange(1, n), np.arange(n - 1)] = 1.0
    return comp


def test_attributes_carry_units_symbols_and_the_frequency_meaning(tw):
    ds = sweep(tw, e=(0.0, 2.0, 3), V=V)
    np.testing.assert_array_equal(ds.e.values, np.linspace(0, 2, 3))
    spec = tw.parameter_specs["V"]
    assert ds.V.attrs == {"unit": spec.unit, "latex": spec.latex, "description": spec.description}
    assert "path frequency" in ds.frequency.attrs["meaning"]
    yl = sweep(ss.model("yaw_lateral"), V=V, variables=["frequency"])
    assert "time frequency" in yl.frequency.attrs["meaning"] and list(yl.data_vars) == ["frequency"]


def test_monte_carlo_and_sobol_samples_are_reproducible_coordinates(tw):
    dist = {"k": stats.uniform(0, 0.5), "e": stats.norm(1.0, 0.3)}
    a = sweep(tw, method="monte_carlo", n=300, seed=4, V=V, **dist)
    b = sweep(tw, method="monte_carlo", n=300, seed=4, V=V, **dist)
    assert a.stable.dims == ("sample", "V") and a.k.dims == ("sample",)
    xr.testing.assert_identical(a, b)
    u = np.random.default_rng(4).random((300, 2))
    np.testing.assert_array_equal(a.e.values, stats.norm(1.0, 0.3).ppf(u[:, 1]))
    np.testing.assert_array_equal(a.stable.values, tw.is_stable(k=a.k.values[:, None], e=a.e.values[:, None], V=V))
    from scipy.stats import qmc
    s = sweep(tw, method="sobol", n=256, seed=2, k=(0.0, 0.5), V=5.0)
    np.testing.assert_allclose(s.k.values, 0.5 * qmc.Sobol(1, scramble=True, seed=2).random(256)[:, 0], rtol=1e-15)
    assert s.stable.dims == ("sample",) and s.attrs["seed"] == 2 and s.k.attrs["distribution"].startswith("uniform")


def test_delay_models_sweep_every_variable():
    """Delay models: counts by the argument principle, the root variables from the Newton-grid roots (an
    independent root finder: DelayModel.rightmost_roots) at every point."""
    dm = ss.model("trailing_wheel", tyre="von_schlippe")
    e, V = np.array([-0.4, 0.3, 1.0]), np.array([1.0, 4.0])     # (e = -t = -0.5 is the divergent boundary)
    ds = sweep(dm, e=e, V=V, k=0.2)
    np.testing.assert_array_equal(ds.stable.values, dm.is_stable(e=e[:, None], V=V, k=0.2))
    np.testing.assert_array_equal(ds.unstable_count.values == 0, ds.stable.values)
    for i, ee in enumerate(e):
        for j, vv in enumerate(V):
            r = dm.rightmost_roots(e=ee, V=vv, k=0.2)
            assert abs(ds.spectral_abscissa.values[i, j] - r[0].real) < 1e-9
            osc = r[np.abs(r.imag) > 1e-9]
            best = osc[np.argmin(-osc.real / np.abs(osc))]
            assert abs(ds.damping_ratio.values[i, j] + best.real / abs(best)) < 1e-9
            assert abs(ds.frequency.values[i, j] - abs(best.imag)) < 1e-9
    assert "Re p > -1" in ds.damping_ratio.attrs["description"]


def test_blocks_do_not_change_the_result(tw):
    a = sweep(tw, e=E, V=V, k=0.1)
    b = sweep(tw, e=E, V=V, k=0.1, block=7)
    xr.testing.assert_identical(a, b)


def test_stable_streams_in_blocks_of_bounded_memory(tw):
    """2.5e5 points of ``stable`` (tracemalloc is slow; the bound does not depend on N): O(block) temporaries."""
    block = 2 ** 12
    sweep(tw, e=np.linspace(-1, 5, 10), V=np.linspace(0.1, 20, 10), variables="stable", block=block)   # warm up
    tracemalloc.start()
    ds = sweep(tw, e=np.linspace(-1, 5, 500), V=np.linspace(0.1, 20, 500), variables="stable", block=block)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert ds.stable.size == 250_000
    output = ds.stable.nbytes
    assert peak - output < 80 * block * 8, (peak, output)      # ~80 float columns of one block; never O(N)


def test_bad_input_names_the_parameter_and_the_range(tw):
    with pytest.raises(ValueError, match=r"'k' must be >= 0"):
        sweep(tw, k=np.array([-0.1, 0.2]), V=5.0)
    with pytest.raises(ValueError, match=r"'V' must be > 0"):
        sweep(tw, method="monte_carlo", n=10, V=stats.norm(0, 1), seed=0)
    with pytest.raises(ValueError, match="method='monte_carlo' or 'sobol'"):
        sweep(tw, e=stats.norm(0, 1), V=5.0)
    with pytest.raises(ValueError, match="n must be an integer"):
        sweep(tw, method="sobol", e=(0, 1), V=5.0)
    with pytest.raises(ValueError, match="unknown parameter"):
        sweep(tw, q=np.arange(3.0), V=5.0)
    with pytest.raises(ValueError, match="method must be"):
        sweep(tw, method="latin", e=E, V=5.0)
    with pytest.raises(ValueError, match="variables must be"):
        sweep(tw, e=E, V=5.0, variables=["nope"])
    with pytest.raises(ValueError, match="nothing to sweep"):
        sweep(tw, V=5.0)
    with pytest.raises(ValueError, match=r"\(lo, hi, n\)"):
        sweep(tw, e=(0.0, 1.0), V=5.0)


def test_more_than_max_points_is_refused(tw, monkeypatch):
    monkeypatch.setattr(sweep_module, "MAX_POINTS", 100)
    with pytest.raises(ValueError, match="MAX_POINTS"):
        sweep(tw, e=np.linspace(0, 1, 11), V=np.linspace(1, 2, 10))


def test_dask_threads_equal_the_serial_sweep(tw):
    pytest.importorskip("dask.array")
    import dask
    kw = dict(method="monte_carlo", n=500, seed=3, k=stats.uniform(0, 0.5), e=(0, 2), V=V)
    serial = sweep(tw, **kw)
    lazy = sweep(tw, chunks={"sample": 128, "V": 4}, **kw)
    assert lazy.stable.chunks is not None
    with dask.config.set(scheduler="threads"):
        xr.testing.assert_identical(lazy.compute(), serial)


def test_local_cluster_processes_equal_the_serial_sweep_bit_for_bit(tw):
    distributed = pytest.importorskip("distributed")
    kw = dict(e=np.linspace(-1, 5, 40), V=np.linspace(0.1, 20, 30), k=0.1)
    serial = sweep(tw, **kw)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cl, \
            distributed.Client(cl):
        computed = sweep(tw, chunks={"e": 10}, **kw).compute()
        delay = ss.model("trailing_wheel", tyre="von_schlippe")     # rebuilt on the workers by name
        dkw = dict(e=np.array([-0.5, 0.3]), V=np.array([1.0, 4.0]), variables=["stable"])
        dcomputed = sweep(delay, chunks={"e": 1}, **dkw).compute()
    xr.testing.assert_identical(computed, serial)
    xr.testing.assert_identical(dcomputed, sweep(delay, **dkw))


def test_import_shimmy_sym_does_not_import_xarray_and_missing_xarray_names_the_extra():
    code = ("import sys; import shimmy_sym as ss; assert 'xarray' not in sys.modules and 'dask' not in sys.modules;"
            "sys.modules['xarray'] = None; m = ss.model('trailing_wheel')\n"
            "try:\n    ss.sweep(m, e=[0.0, 1.0], V=5.0)\nexcept ImportError as e:\n    print(e)")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    assert "pip install 'shimmy_sym[sweep]'" in out.stdout


def test_ss_sweep_is_the_function_also_after_importing_the_submodule(tw):
    import shimmy_sym.sweeps  # noqa: F401
    assert ss.sweep(tw, e=E[:2], V=5.0).stable.shape == (2,)
    assert ss.critical_speed.__wrapped__ is critical_speed      # through the conversion layer (shimmy_sym.si)


# ---------------------------------------------------------------------- critical speed and sensitivity
def _bisect_oracle(m, lo, hi, **p):
    """The onset speed by bisection on is_stable alone (independent of the crossing conditions)."""
    grid = np.linspace(lo, hi, 2001)
    st = m.is_stable(V=grid, **p)
    j = int(np.argmax(~st))
    a, b = grid[j - 1], grid[j]
    for _ in range(60):
        c = 0.5 * (a + b)
        a, b = (c, b) if m.is_stable(V=c, **p) else (a, c)
    return 0.5 * (a + b)


def test_critical_speed_agrees_with_bisection_on_is_stable(tw):
    e = np.array([2.5, 3.0, 4.0, 0.5])
    cs = critical_speed(tw, V=(0.05, 20), e=e, k=0.1, kappa=0.05)
    assert cs.speed.shape == (4,)
    for i in range(3):
        if np.isfinite(cs.speed[i]):
            ref = _bisect_oracle(tw, 0.05, 20, e=e[i], k=0.1, kappa=0.05)
            assert abs(cs.speed[i] - ref) < 1e-9 * ref
            # just below stable, just above unstable: the eigenvalues agree
            roots = tw.eigenvalues(V=cs.speed[i] * np.array([1 - 1e-6, 1 + 1e-6]), e=e[i], k=0.1, kappa=0.05)
            assert roots[0].real.max() < 0 < roots[1].real.max()
    assert np.isfinite(cs.speed[:2]).all()
    # unstable already at the lowest speed: speed = lo with its own status, never NaN (issue 29, item 2)
    assert not cs.stable_at_low[3] and cs.speed[3] == 0.05 and cs.ranges[3][0, 0] == 0.05
    assert cs.status[3] == "unstable_at_low" and list(cs.status[:2]) == ["onset", "onset"]


def test_critical_speed_ranges_agree_with_a_fine_grid(tw):
    cs = critical_speed(tw, V=(0.05, 20, 64), e=np.linspace(-1, 5, 9)[:, None], k=np.array([0.05, 0.2]), kappa=0.05)
    assert cs.speed.shape == (9, 2)
    fine = np.linspace(0.05, 20, 4001)
    for idx in np.ndindex(9, 2):
        e, k = np.linspace(-1, 5, 9)[idx[0]], [0.05, 0.2][idx[1]]
        unstable = ~tw.is_stable(V=fine, e=e, k=k, kappa=0.05)
        inside = np.zeros(fine.size, dtype=bool)
        for lo, hi in cs.ranges[idx]:
            inside |= (fine >= lo) & (fine <= hi)
        assert np.mean(inside != unstable) < 2e-3, idx          # at most the grid points next to an edge


def test_critical_speed_errors(tw):
    with pytest.raises(ValueError, match="speed range"):
        critical_speed(tw, V=5.0)
    with pytest.raises(ValueError, match="0 < lo < hi"):
        critical_speed(tw, V=(0.0, 5.0))
    with pytest.raises(ValueError, match="grid speeds"):
        critical_speed(tw, V=(0.1, 5.0), n_speeds=1)
    with pytest.raises(ValueError, match="Hurwitz"):
        critical_speed(ss.model("trailing_wheel", tyre="von_schlippe"), V=(0.1, 5.0))
    with pytest.raises(ValueError, match="'k' must be >= 0"):
        critical_speed(tw, V=(0.1, 5.0), k=-1.0)


@pytest.mark.parametrize("key, point, vrange", [
    ("trailing_wheel", dict(e=np.array([2.5, 3.0]), k=0.1, kappa=0.05), (0.05, 20)),
    ("yaw_lateral", dict(e=np.array([1.0, 2.0]), k=0.1, c_y=0.5, kappa=0.05, c_psi=0.1), (0.05, 20)),
])
def test_sensitivity_matches_central_differences(key, point, vrange):
    """Tolerance: central differences with h = 1e-6 have truncation O(h^2) and rounding ~1e-16/h: 1e-6 relative."""
    m = ss.model(key)
    s = sensitivity(m, V=vrange, **point)
    assert np.isfinite(s["V_crit"]).any()
    h = 1e-6
    for name in [n for n in m.parameter_specs if n != "V"]:
        base = point.get(name, m.parameters[name])
        def vc(x):
            return critical_speed(m, V=vrange, **{**point, name: x}).speed
        if m.parameter_specs[name].domain != "real" and base == 0:   # at the edge of the domain: one-sided, O(h^2)
            fd = (-3 * vc(base) + 4 * vc(base + h) - vc(base + 2 * h)) / (2 * h)
        else:
            fd = (vc(base + h) - vc(base - h)) / (2 * h)
        ok = np.isfinite(s["V_crit"])
        np.testing.assert_allclose(s[name][ok], fd[ok], rtol=1e-6, atol=1e-7, err_msg=name)


# ---------------------------------------------------------------------- probability of shimmy
def test_wilson_interval_known_values():
    p, lo, hi = wilson_interval(np.array([0, 5, 10]), 10)
    z = stats.norm.ppf(0.975)
    np.testing.assert_allclose(hi[0], z * z / (10 + z * z), rtol=1e-12)          # k = 0: [0, z^2/(n+z^2)]
    np.testing.assert_allclose([lo[1], hi[1]], [0.2365930905, 0.7634069095], rtol=1e-8)
    assert lo[0] == 0 and p[1] == 0.5
    np.testing.assert_allclose(hi[2], 1.0, rtol=1e-15)
    with pytest.raises(ValueError, match="level"):
        wilson_interval(1, 2, level=1.5)


def _ishigami(x):
    return np.sin(x[..., 0]) + 7 * np.sin(x[..., 1]) ** 2 + 0.1 * x[..., 2] ** 4 * np.sin(x[..., 0])


def test_sobol_first_order_on_the_ishigami_function():
    rng = np.random.default_rng(0)
    N = 2 ** 15
    A, B = rng.uniform(-np.pi, np.pi, (2, N, 3))
    AB = np.stack([np.where(np.arange(3) == i, B, A) for i in range(3)])
    S = sobol_first_order(_ishigami(A), _ishigami(B), _ishigami(AB))
    np.testing.assert_allclose(S, [0.3139, 0.4424, 0.0], atol=0.03)       # analytic values (Ishigami, a=7, b=0.1)


def test_sobol_first_order_equals_salib_on_the_same_samples():
    salib = pytest.importorskip("SALib")  # noqa: F841
    from SALib.analyze import sobol as sa
    from SALib.sample import sobol as ss_sample
    problem = {"num_vars": 3, "names": ["x1", "x2", "x3"], "bounds": [[-np.pi, np.pi]] * 3}
    X = ss_sample.sample(problem, 1024, calc_second_order=False, seed=1)
    Y = _ishigami(X)
    ref = sa.analyze(problem, Y, calc_second_order=False, print_to_console=False, seed=1)["S1"]
    Yr = Y.reshape(-1, 5)                                 # rows per base point: A, AB_1..AB_3, B
    S = sobol_first_order(Yr[:, 0], Yr[:, 4], Yr[:, 1:4].T)
    np.testing.assert_allclose(S, ref, rtol=1e-10, atol=1e-12)


def test_shimmy_probability_matches_the_direct_monte_carlo(tw):
    speeds = np.linspace(0.5, 10, 8)
    dists = {"k": stats.uniform(0.0, 0.4), "e": stats.uniform(1.5, 2.0)}
    ds = shimmy_probability(tw, speeds, dists, n=400, seed=5, n_sobol=256, kappa=0.05)
    u = np.random.default_rng(5).random((400, 2))
    k, e = dists["k"].ppf(u[:, 0]), dists["e"].ppf(u[:, 1])
    direct = np.mean(~tw.is_stable(k=k[:, None], e=e[:, None], V=speeds, kappa=0.05), axis=0)
    np.testing.assert_array_equal(ds.probability.values, direct)
    assert np.all(ds.lower.values <= direct) and np.all(direct <= ds.upper.values)
    assert ds.first_order.dims == ("parameter", "V") and set(ds.attrs["ranking"].split(", ")) == {"k", "e"}


def test_worked_example_runs_and_ranks_the_damper_first():
    sys.path.insert(0, str(ROOT / "examples"))
    try:
        import shimmy_probability as example
    finally:
        sys.path.pop(0)
    ds = example.study(n=400, n_sobol=256, speeds_kmh=np.linspace(20, 200, 10))
    assert ds.probability.values[0] == 1.0 and ds.probability.values[-1] < 0.5
    assert ds.attrs["ranking"].split(", ")[0] == "k"
