"""Hostile but realistic input to the model layer and the tracer (issue 14): a result that passes its own
invariant, or a documented ValueError/TypeError naming the argument - never a traceback from numpy or casadi,
a hang, or an unbounded computation."""
from __future__ import annotations

import json
import warnings

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings, strategies as st

import shimmy_sym as ss
from shimmy_sym.symbolic import define as D

TW = ss.model("trailing_wheel")
VS = ss.model("trailing_wheel", tyre="von_schlippe")
HOSTILE = [None, "5", "abc", np.nan, np.inf, -np.inf, 1e300, -1e300, 1e-320, [], [1.0, None], 1 + 2j,
           np.ma.array([1.0, 2.0], mask=[0, 1]), object()]


def _hostile_id(value):
    """A stable test id (a bare object's repr holds its address, which differs between xdist workers)."""
    return "object()" if type(value) is object else repr(value)


@pytest.mark.parametrize("value", HOSTILE, ids=_hostile_id)
@pytest.mark.parametrize("method", ["coefficients", "hurwitz", "is_stable", "eigenvalues", "unstable_count"])
def test_hostile_speed_gives_a_result_or_a_named_error(method, value):
    try:
        out = getattr(TW, method)(e=0.5, V=value)
    except (ValueError, TypeError) as exc:
        assert "'V'" in str(exc) or "V=" in str(exc), str(exc)      # the message names the parameter
        return
    out = np.asarray(out)
    assert np.all(np.isfinite(out)) if out.dtype.kind in "fc" else True


@pytest.mark.parametrize("value", HOSTILE, ids=_hostile_id)
def test_hostile_speed_on_a_delay_model(value):
    try:
        out = VS.unstable_count(e=0.5, V=value)
    except (ValueError, TypeError) as exc:
        assert "'V'" in str(exc) or "V=" in str(exc), str(exc)
        return
    assert np.asarray(out).dtype.kind == "i"


def test_messages_say_what_is_wrong():
    with pytest.raises(ValueError, match="'V' must be a real number or array, got None"):
        TW.is_stable(V=None)
    with pytest.raises(ValueError, match="masked array"):
        TW.is_stable(V=np.ma.array([1.0, 2.0], mask=[0, 1]))
    with pytest.raises(ValueError, match="overflow at .*V=1e\\+300"):
        TW.coefficients(V=1e300)
    with pytest.raises(ValueError, match="'V' = 1e\\+300 is outside the speed range"):   # issue 30 items 3, 8
        VS.unstable_count(e=0.5, V=1e300)
    assert TW.coefficients(V=[]).shape == (0, 4) and VS.unstable_count(e=0.5, V=[]).shape == (0,)


@pytest.mark.parametrize("call", [ss.trace, ss.unstable_count, ss.mode_phasors, ss.limit_cycles])
def test_a_model_name_instead_of_a_model_is_a_type_error(call):
    kwargs = dict(x=("V", 0.1, 20), y=("e", -1, 5)) if call is ss.trace else dict(V=5.0)
    with pytest.raises(TypeError, match="model must be a model object, got the string 'trailing_wheel'"):
        call("trailing_wheel", **kwargs)


@pytest.mark.parametrize("kwargs, match", [
    (dict(seed_grid=3000), "too fine: allowed range 3 <= nodes <= 1001"),
    (dict(seed_grid=100000), "too fine"),
    (dict(h_max=1e-9), r"h_max must be in \[0.0001, 0.5\]"),
    (dict(h_max="a"), "h_max must be a number"),
])
def test_tracer_work_is_bounded(kwargs, match):
    with pytest.raises(ValueError, match=match):
        ss.trace(TW, x=("V", 0.1, 20), y=("e", -1, 5), k=0.1, **kwargs)


def test_truncated_curve_warns(monkeypatch):
    from shimmy_sym.stability.continuation import Continuation
    monkeypatch.setattr(Continuation, "MAX_POINTS", 5)
    with pytest.warns(RuntimeWarning, match="cut at 5 points"):
        ss.trace(TW, x=("V", 0.1, 20), y=("e", -1, 5), k=0.1)


def _oscillator(name):
    psi = D.state("psi")
    I, k, c = D.parameter("I", default=1.0, domain="positive"), D.parameter("k", default=0.1), \
        D.parameter("c", default=1.0)
    eq = sp.Eq(I * psi.diff(D.TIME, 2) + k * psi.diff(D.TIME) + c * psi, 0)
    return D.define_model(name, [("E1", eq)], [psi], [I, k, c])


def test_user_model_without_a_speed_traces(tmp_path):
    """No parameter V (used to be KeyError: 'V'): the boundaries k = 0 (oscillatory) and c = 0 (divergent)."""
    m = D.build(_oscillator("no_speed"), directory=tmp_path / "m")
    curves = ss.trace(m, x=("k", -1, 1), y=("c", -1, 1))
    osc = [b for b in curves if b.kind == "oscillatory"]
    div = [b for b in curves if b.kind == "divergent"]
    assert osc and div
    assert np.allclose(np.concatenate([b.x for b in osc]), 0.0, atol=1e-10)       # k = 0, c > 0
    assert np.all(np.concatenate([b.y for b in osc]) > 0)
    assert np.allclose(np.concatenate([b.y for b in div]), 0.0, atol=1e-10)       # c = 0


def test_damaged_user_model_metadata_is_rebuilt(tmp_path):
    folder = tmp_path / "m"
    m = D.build(_oscillator("healed"), directory=folder)
    meta = folder / f"{m.key}.json"
    meta.write_bytes(b"\x00not json{")                 # used to give a JSONDecodeError without the file name
    again = D.build(_oscillator("healed"), directory=folder)
    assert json.loads(meta.read_text())["order"] == 2 and bool(again.is_stable())


finite_or_hostile = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.none(),
                              st.sampled_from(["x", [], [1.0, 2.0]]))


@settings(max_examples=120, deadline=None)
@given(e=finite_or_hostile, V=finite_or_hostile, k=finite_or_hostile)
def test_random_hostile_parameters(e, V, k):
    """Either a verdict that agrees with the eigenvalues away from the boundary, or a ValueError/TypeError."""
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")             # no numpy RuntimeWarning escapes either
            stable = TW.is_stable(e=e, V=V, k=k)
            roots = TW.eigenvalues(e=e, V=V, k=k)
    except (ValueError, TypeError):
        return
    roots = np.atleast_2d(roots)
    margin = np.max(roots.real, axis=-1) / np.maximum(1.0, np.max(np.abs(roots), axis=-1))
    clear = np.abs(margin) > 1e-7
    assert np.array_equal(np.ravel(stable)[clear], (margin < 0)[clear])


def test_results_print_readably():
    """Reprs a person can read (issue 15 item 8): no array dumps, no np.float64(...)."""
    curves = ss.trace(TW, x=("V", 0.1, 20), y=("e", -1, 5), k=0.1)
    text = repr(curves[0])
    assert text.startswith("<Boundary ") and "points" in text and "array(" not in text and len(text) < 200
    from shimmy_sym.units import load_parameters
    from pathlib import Path
    _, params = load_parameters(Path(__file__).resolve().parent.parent / "examples" / "caster_wheel.toml")
    nd = params.nondimensional("trailing_wheel")
    assert all(type(v) is float for v in nd.values()) and "np.float64" not in repr(nd)
    smap = ss.stability_map(TW, x=("V", 0.1, 20), y=("e", -1, 5), k=[0.1, 0.3])
    assert repr(smap).startswith("<StabilityMap trailing_wheel") and "2 levels" in repr(smap)


# --- issue 30, item 1: the SIMD kernel's columns are checked before any C call --------------------------------

_KERNEL_KEY = "trailing_wheel-straight_tangent"


def _run_isolated(code: str, timeout: float = 240):
    """Run ``code`` in a fresh interpreter: a crash (a signal) fails the test instead of killing the run."""
    import os
    import subprocess
    import sys
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=timeout,
                          env=dict(os.environ))
    assert proc.returncode >= 0, f"killed by signal {-proc.returncode}: {proc.stderr[-2000:]}"
    return proc


@pytest.mark.parametrize("long_first", [False, True])
def test_kernel_columns_of_different_lengths_are_refused_not_read_out_of_bounds(long_first):
    """The issue's reproducer (2e6-point columns with one of length 1 or 2, either way round) in a subprocess:
    before the fix the C kernel read past the short column (SIGSEGV)."""
    code = f"""
import numpy as np
from shimmy_sym.numeric.kernel import kernel_for
kern = kernel_for({_KERNEL_KEY!r})
if kern is None:
    print("NO KERNEL"); raise SystemExit(0)
short, long = np.array([3.0, 4.0]), np.ones(2_000_000)
cols = [short] * 9 if {long_first} else [long] * 9
cols[4 if not {long_first} else 0] = long if {long_first} else short
try:
    kern.hurwitz(cols)
except ValueError as exc:
    print("REFUSED", exc)
else:
    print("ACCEPTED")
"""
    proc = _run_isolated(code)
    if "NO KERNEL" in proc.stdout:
        pytest.skip("no compiled kernel on this machine")
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "REFUSED" in proc.stdout and "2000000" in proc.stdout and "one length" in proc.stdout, proc.stdout


_layouts = st.sampled_from(["contiguous", "reversed", "strided", "scalar", "list"])


@settings(max_examples=40, deadline=None)
@given(lengths=st.lists(st.sampled_from([1, 2, 3, 7, 300]), min_size=9, max_size=9),
       layouts=st.lists(_layouts, min_size=9, max_size=9), seed=st.integers(0, 2**16))
def test_kernel_columns_any_layout_and_length(lengths, layouts, seed):
    """Hypothesis over column layouts (views with negative or non-unit strides, 0-d, lists) and lengths: one
    common length (length-1 columns broadcast) gives the casadi evaluator's numbers (an independent evaluation
    of the same graph), any other mix a ValueError naming a column - never an out-of-bounds read."""
    from shimmy_sym.numeric.kernel import NumpyKernel, kernel_for
    from shimmy_sym.numeric.loader import evaluator
    rng = np.random.default_rng(seed)
    cols = []
    for n, layout in zip(lengths, layouts):
        base = rng.uniform(0.5, 2.0, size=3 * n)
        col = {"contiguous": base[:n], "reversed": base[:n][::-1], "strided": base[::3][:n],
               "scalar": np.asarray(base[0]), "list": list(base[:n])}[layout]
        cols.append(col)
    sizes = [np.asarray(c).size for c in cols]
    kernels = [k for k in (kernel_for(_KERNEL_KEY), NumpyKernel(_KERNEL_KEY)) if k is not None]
    if len({s for s in sizes if s != 1}) > 1:
        for kern in kernels:
            with pytest.raises(ValueError, match="one length N"):
                kern.hurwitz(cols)
        return
    N = max(sizes)
    flat = [np.broadcast_to(np.asarray(c, dtype=float).reshape(-1), (N,)).copy() for c in cols]
    ref_a, ref_h = evaluator(_KERNEL_KEY)(flat)
    for kern in kernels:
        a, h = kern.hurwitz(cols)
        np.testing.assert_array_equal(a, ref_a)
        np.testing.assert_array_equal(h, ref_h)


@pytest.mark.parametrize("bad, match", [(np.ones((2, 3)), "1-D"), (np.ones(3) + 1j, "real"),
                                        (np.ma.array(np.ones(3), mask=[0, 1, 0]), "unmasked")])
def test_kernel_column_of_the_wrong_kind_is_refused(bad, match):
    from shimmy_sym.numeric.kernel import NumpyKernel, kernel_for
    cols = [np.ones(3)] * 9
    cols[2] = bad
    for kern in (kernel_for(_KERNEL_KEY), NumpyKernel(_KERNEL_KEY)):
        if kern is not None:
            with pytest.raises(ValueError, match=match):
                kern.hurwitz(cols)


# --- issue 30, item 2: a cached library overwritten in place while loaded -------------------------------------

_OVERWRITE_CHILD = """
import glob, os
import numpy as np
import shimmy_sym as ss
m = ss.model("yaw_lateral")
grid = dict(e=np.linspace(-1, 5, 300)[:, None], V=np.linspace(0.1, 20, 200), c_y=2.0, beta=0.2, k=0.25, kappa=1.0)
first, c1 = m.is_stable(**grid), m.coefficients(**grid)
libs = [p for p in glob.glob(os.path.join(os.environ["SHIMMY_SYM_CACHE"], "*.so"))]
assert libs, "nothing compiled"
for lib in libs:                       # write into every cached library in place (same inode: cp, truncation)
    with open(lib, "r+b") as f:
        f.truncate(0)
        f.write(b"\\0" * 4096)
second, c2 = m.is_stable(**grid), m.coefficients(**grid)
assert (first == second).all() and (c1 == c2).all()
print("SAME", int(first.sum()))
"""


def test_cached_library_overwritten_in_place_while_loaded_does_not_crash(tmp_path):
    """Before the fix the next is_stable died of SIGBUS (the process ran code mapped from the cache file).  Now
    the process runs an unlinked private copy of the verified bytes; the next process finds the digest
    mismatch and rebuilds the library (replaced by rename)."""
    from shimmy_sym.numeric.loader import compiler
    if compiler() is None:
        pytest.skip("no C compiler: nothing is cached")
    import os
    env_cache = str(tmp_path / "cache")
    old = os.environ.get("SHIMMY_SYM_CACHE")
    os.environ["SHIMMY_SYM_CACHE"] = env_cache
    try:
        proc = _run_isolated(_OVERWRITE_CHILD, timeout=600)
        assert proc.returncode == 0 and "SAME" in proc.stdout, proc.stderr[-2000:]
        again = _run_isolated(_OVERWRITE_CHILD, timeout=600)       # heals: rebuilt, then overwritten again
        assert again.returncode == 0 and again.stdout == proc.stdout, again.stderr[-2000:]
        assert not list((tmp_path / "cache").glob(".loaded-*")), "a private copy was left behind"
    finally:
        if old is None:
            os.environ.pop("SHIMMY_SYM_CACHE", None)
        else:
            os.environ["SHIMMY_SYM_CACHE"] = old


# --- issue 30, item 6 and 13: shimmy_probability -------------------------------------------------------------

def test_shimmy_probability_refuses_to_sample_or_fix_the_speed_axis():
    """Item 6: a distribution for V was silently replaced by the speeds, yet recorded and ranked."""
    from scipy import stats
    from shimmy_sym.sweeps import shimmy_probability
    dists = {"k": stats.uniform(0.0, 0.2), "V": stats.uniform(10, 10)}
    with pytest.raises(ValueError, match=r"distributions\['V'\].*axis"):
        shimmy_probability(TW, [1.0, 2.0], dists, n=8, n_sobol=None, e=0.5)
    with pytest.raises(ValueError, match="V= .*axis"):
        shimmy_probability(TW, [1.0, 2.0], {"k": stats.uniform(0.0, 0.2)}, n=8, n_sobol=None, e=0.5, V=3.0)


def test_shimmy_probability_takes_a_generator_seed_and_records_the_seed_used():
    """Item 13: seed=np.random.default_rng(1) raised TypeError after all the work; now it gives one integer
    seed, recorded, and that integer reproduces the Dataset."""
    from scipy import stats
    from shimmy_sym.sweeps import shimmy_probability
    dists = {"k": stats.uniform(0.0, 0.2), "e": stats.uniform(0.0, 1.0)}
    ds = shimmy_probability(TW, [1.0, 5.0], dists, n=64, n_sobol=16, seed=np.random.default_rng(1))
    again = shimmy_probability(TW, [1.0, 5.0], dists, n=64, n_sobol=16, seed=ds.attrs["seed"])
    assert isinstance(ds.attrs["seed"], int)
    np.testing.assert_array_equal(ds.probability, again.probability)
    np.testing.assert_array_equal(ds.first_order, again.first_order)
    with pytest.raises(ValueError, match="seed"):
        shimmy_probability(TW, [1.0], dists, n=8, n_sobol=None, seed="x")


# --- issue 30, item 7 (and 13: 10**400): one conversion rule for every entry point ----------------------------

_NOT_REAL = [
    ("masked", np.ma.array([0.5, -999.0], mask=[0, 1]), "masked"),
    ("complex array", np.array([0.5, 1.0]) + 0j, "complex"),
    ("complex in a list", [0.5, 1j], "complex"),
    ("complex scalar", 1 + 0j, "complex"),
    ("numpy complex scalar", np.complex128(0.5), "complex"),
    ("huge int", 10 ** 400, "too large for a double"),
]


@pytest.mark.parametrize("label, value, match", _NOT_REAL, ids=[c[0] for c in _NOT_REAL])
@pytest.mark.parametrize("entry", ["is_stable", "unstable_count", "coefficients", "sweep", "sweep_range"])
def test_not_real_values_are_refused_alike_by_every_entry_point(entry, label, value, match):
    """ss.sweep computed the masked-out e = -999 (is_stable refused it) and kept only the real part of a
    complex array (a ComplexWarning); is_stable(e=10**400) raised OverflowError."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")                   # no ComplexWarning either
        with pytest.raises(ValueError, match=match) as exc:
            if entry == "sweep":
                ss.sweep(TW, V=np.linspace(1, 5, 3), e=value)
            elif entry == "sweep_range":
                if np.ndim(value) != 0:
                    raise ValueError(match)              # a range takes scalars only: covered by the others
                ss.sweep(TW, V=np.linspace(1, 5, 3), e=(value, 1.0, 3))
            else:
                getattr(TW, entry)(V=3.0, e=value)
    assert "'e'" in str(exc.value) or entry == "sweep_range"


# --- issue 30, items 3 and 8: speeds beyond the verified range are refused -------------------------------------

@pytest.mark.parametrize("model, V", [(TW, 1e-170), (TW, 1e-163), (TW, 1e12), (VS, 1e12), (VS, 1e50), (VS, 1e-170)],
                         ids=["tw-1e-170", "tw-1e-163", "tw-1e12", "vs-1e12", "vs-1e50", "vs-1e-170"])
@pytest.mark.parametrize("method", ["is_stable", "unstable_count", "eigenvalues_or_spectral"])
def test_speeds_beyond_the_verified_range_are_refused(model, V, method):
    """V < 1e-162 made a_0 = sigma V^2 underflow to 0 ('not stable'); at V = 1e12 the Von Schlippe count was 0
    with a spectral count of 1, at 1e50 'unstable, 2 roots' where the tangent limit is stable."""
    from shimmy_sym.numeric.base import SPEED_RANGE
    if method == "eigenvalues_or_spectral":
        method = "spectral_unstable_count" if model.kind == "delay" else "eigenvalues"
    with pytest.raises(ValueError, match=r"'V' = .* outside the speed range \[1e-06, 1e\+06\]") as exc:
        getattr(model, method)(V=[1.0, V], e=0.5, k=0.1)
    assert f"{V:g}" in str(exc.value) and SPEED_RANGE == (1e-6, 1e6)


_VERIFY = [(0.5, 0.0), (0.5, 0.1), (2.0, 0.3), (-0.3, 0.05)]


@pytest.mark.parametrize("tyre", [None, "single_point", pytest.param("von_schlippe", marks=pytest.mark.slow),
                                  pytest.param("exact_string", marks=pytest.mark.slow)])
def test_verdicts_and_counts_agree_over_the_verified_speed_range(tyre):
    """The claim behind SPEED_RANGE: over a log grid of the range the verdict is 'no root in the closed right
    half plane' of the count, and for tyre memory the argument-principle count equals the spectral one (an
    independent discretisation).  (Below V ~ 1e-2 the delay models refuse by their own root bound.)"""
    from shimmy_sym.numeric.base import SPEED_RANGE
    m = ss.model("trailing_wheel", **({"tyre": tyre} if tyre else {}))
    lo = SPEED_RANGE[0] if m.kind == "polynomial" else 1e-2
    V = np.logspace(np.log10(lo), np.log10(SPEED_RANGE[1]), 9 if m.kind == "polynomial" else 5)
    for e, k in _VERIFY:
        count = m.unstable_count(V=V, e=e, k=k)
        np.testing.assert_array_equal(m.is_stable(V=V, e=e, k=k), count == 0)
        if m.kind == "delay":
            np.testing.assert_array_equal(m.spectral_unstable_count(V=V, e=e, k=k), count)


# --- issue 30, item 9: one undefined node does not fail a chart -------------------------------------------------

def test_chart_with_an_order_drop_node_draws_the_rest():
    """rigid_wheel with m_B = 0 has a_0 = 0 at I_star = 0 (a root at infinity): the whole chart used to fail.
    Now those nodes are NaN (marked, counted in one warning) and every other node has its own count."""
    import matplotlib.pyplot as plt
    m = ss.model("rigid_wheel")
    p = dict(m_B=0.0, e=0.5, c_y=2.0)
    with pytest.warns(RuntimeWarning, match=r"21 of 441 chart grid nodes are undefined \(a_0 = 0"):
        sm = ss.stability_map(m, x=("I_star", -1, 1), y=("V", 0.5, 20), resolution=21, **p)
    pairs, real = sm.unstable[0]
    undefined = np.isnan(pairs)
    assert np.array_equal(undefined, sm.X == 0) and np.array_equal(undefined, np.isnan(real))
    assert np.all(m.coefficients(I_star=sm.X[undefined], V=sm.Y[undefined], **p)[:, 0] == 0)
    ok = ~undefined
    p_ok, r_ok = m.unstable_modes(I_star=sm.X[ok], V=sm.Y[ok], **p)
    np.testing.assert_array_equal(pairs[ok], p_ok)
    np.testing.assert_array_equal(real[ok], r_ok)
    with pytest.warns(RuntimeWarning, match="undefined"):
        ax = ss.stability_chart(m, x=("I_star", -1, 1), y=("V", 0.5, 20), resolution=21, **p)
    assert "undefined: a_0 = 0 (order drop)" in [t.get_text() for t in ax.get_legend().get_texts()]
    plt.close("all")


# --- issue 30, item 11 (API) and 13 (chunks=0) ------------------------------------------------------------------

@pytest.mark.parametrize("call, size", [
    (lambda: ss.sweep(TW, e=(0, 1, 2 ** 33), V=3.0), "a range of 8589934592 values"),
    (lambda: ss.sweep(TW, method="monte_carlo", n=2 ** 33, e=(0.0, 1.0), V=3.0), "8589934592 samples"),
    (lambda: ss.sweep(TW, e=(0, 1, 2 ** 16), V=(1, 2, 2 ** 16)), "4294967296 points"),
    (lambda: __import__("shimmy_sym.sweeps").sweeps.shimmy_probability(
        TW, [1.0, 2.0], {"k": __import__("scipy.stats").stats.uniform(0, 1)}, n=2 ** 33, n_sobol=None, e=0.5),
     "n = 8589934592"),
    (lambda: __import__("shimmy_sym.sweeps").sweeps.shimmy_probability(
        TW, [1.0, 2.0], {"k": __import__("scipy.stats").stats.uniform(0, 1)}, n=8, n_sobol=2 ** 33, e=0.5),
     "n_sobol = 8589934592"),
    (lambda: TW.is_stable(e=np.broadcast_to(0.5, (2 ** 20, 2 ** 20)), V=3.0), "1099511627776 points"),
], ids=["range", "samples", "grid", "probability-n", "probability-sobol", "broadcast-2^40"])
def test_sizes_beyond_the_memory_limit_are_refused_before_the_work(monkeypatch, call, size):
    """MemoryError tracebacks before (is_stable on a 2^40 broadcast view spent minutes validating first): the
    memory is estimated first and refused above SHIMMY_SYM_MAX_MEMORY, naming the size."""
    import time
    monkeypatch.setenv("SHIMMY_SYM_MAX_MEMORY", "2G")
    t0 = time.perf_counter()
    with pytest.raises(ValueError, match="more than the limit 2 GiB") as exc:
        call()
    assert size in str(exc.value)
    assert time.perf_counter() - t0 < 30          # refused up front (a generous bound on a shared machine)


def test_the_memory_limit_is_configurable_and_checked(monkeypatch):
    from shimmy_sym.limits import DEFAULT_MAX_MEMORY, max_memory
    monkeypatch.delenv("SHIMMY_SYM_MAX_MEMORY", raising=False)
    assert max_memory() == DEFAULT_MAX_MEMORY > 0
    monkeypatch.setenv("SHIMMY_SYM_MAX_MEMORY", "1.5M")
    assert max_memory() == 1572864
    with pytest.raises(ValueError, match="more than the limit 1.5 MiB"):
        TW.is_stable(e=np.linspace(0, 1, 10 ** 6)[:, None], V=np.linspace(1, 2, 3))
    for bad in ("lots", "-1G", "0"):
        monkeypatch.setenv("SHIMMY_SYM_MAX_MEMORY", bad)
        with pytest.raises(ValueError, match="SHIMMY_SYM_MAX_MEMORY must be a positive size"):
            max_memory()


@pytest.mark.parametrize("chunks", [0, -2, (0,), {"e": 0}, 1.5, "x"])
def test_sweep_refuses_bad_chunks(chunks):
    pytest.importorskip("dask")
    with pytest.raises(ValueError, match="chunks must be positive integers"):
        ss.sweep(TW, e=np.linspace(0, 1, 5), V=3.0, chunks=chunks)


def test_delay_state_space_for_python_control_is_a_result_or_a_named_error():
    """Item 13: DelayModel.state_space(control=True) raised python-control's ControlDimension (0.10 has no
    system without inputs); now a StateSpace, or a ValueError saying why and what to use instead."""
    ct = pytest.importorskip("control")
    try:
        sys_ = VS.state_space(control=True, V=3.0, e=0.5)
    except ValueError as exc:
        assert "python-control" in str(exc) and "DelayStateSpace" in str(exc)
    else:
        assert isinstance(sys_, ct.StateSpace) and sys_.ninputs == 0
    assert VS.state_space(V=3.0, e=0.5).A.shape[0] > 0            # the documented alternative works


# --- issue 30, item 4: the removable singularity of F at p = 0, and a root on the contour -----------------------

ES = ss.model("trailing_wheel", tyre="exact_string")


def test_characteristic_function_near_zero_is_its_series():
    """F = Q / p^m was NaN at 0 and wrong in the first digit at p = 1e-8 (0.971 where F(1e-4) = 0.99995).  The
    oracle: Q(p) / p^m from the same coefficients in 80-digit arithmetic (mpmath; at 0 by sympy's limit), with
    the rounding residues of Q's p^0 .. p^(m-1) Taylor terms (zero in exact arithmetic: the singularity is
    removable) subtracted, as the pipeline's exact Q has none."""
    import mpmath
    import sympy as sp
    kw = dict(V=3.0, e=0.5, t=-0.49)
    c = ES.coefficients(**kw)
    m = ES.p_power

    def F_exact(x):
        with mpmath.workdps(80):
            x = mpmath.mpf(x)
            Q = sum(mpmath.mpf(float(c[j, k])) * x ** k * mpmath.exp(-2 * x * j)
                    for j in range(c.shape[0]) for k in range(c.shape[1]))
            # the Taylor terms q_n x^n, n < m, of Q: sum_jk c_jk (-2 j)^(n-k) / (n-k)!
            low = sum(mpmath.mpf(float(c[j, k])) * mpmath.mpf(-2 * j) ** (n - k) / mpmath.factorial(n - k) * x ** n
                      for n in range(m) for j in range(c.shape[0]) for k in range(min(n, c.shape[1] - 1) + 1))
            return complex((Q - low) / x ** m)

    p = sp.Symbol("p")
    Q = sum(sp.Rational(float(c[j, k])) * p ** k * sp.exp(-2 * p * j) for j in range(c.shape[0])
            for k in range(c.shape[1]))
    F0 = sp.series(Q, p, 0, m + 1).removeO().coeff(p, m)
    for x in (0.0, 1e-12, 1e-8, 1e-6, 1e-4, 0.3, 0.6, 2.0):
        exact = complex(F0) if x == 0 else F_exact(x)
        got = complex(ES.characteristic_function(x, **kw))
        assert abs(got - exact) <= 1e-12 * max(1.0, abs(exact)), (x, got, exact)


def test_a_root_at_zero_makes_the_count_undefined_not_29():
    """unstable_count(V=3, e=0.5, t=-0.5) (a double root at p = 0) returned 29 (t = -0.49 gives 2, -0.51 gives
    1): the root sits on the contour, so the count is not defined there - a ValueError naming the point - and
    the point is not stable.  The neighbours agree with the spectral count (an independent discretisation)."""
    with pytest.raises(ValueError, match=r"root count .* is not defined at .*t=-0\.5.*p = 0"):
        ES.unstable_count(V=3.0, e=0.5, t=-0.5)
    np.testing.assert_array_equal(ES.is_stable(V=3.0, e=0.5, t=[-0.5, -0.49, -0.51]), [False, False, False])
    for t in (-0.49, -0.51):
        assert int(ES.unstable_count(V=3.0, e=0.5, t=t)) == int(ES.spectral_unstable_count(V=3.0, e=0.5, t=t))


@pytest.mark.parametrize("sigma", [4.0, 1.0])
def test_hypothesis_example_with_a_double_root_at_zero(sigma):
    """The example that failed test_spectral_roots_against_newton_and_count (exact string, V = 1, e = -0.5 =
    -t, k = 0): the count is undefined (not 364); the spectral roots hold the root at 0 and no right-half-plane
    root; the Newton-grid roots away from 0 match them."""
    kw = dict(V=1.0, e=-0.5, k=0.0, sigma=sigma, C_gyr=0.0)
    with pytest.raises(ValueError, match="not defined"):
        ES.unstable_count(**kw)
    res = ES.spectral(re_min=-0.5, **kw)
    assert not np.any(res.roots.real > 1e-6)                          # no right-half-plane root (not 364)
    assert np.min(np.abs(res.eigenvalues)) < 1e-6                     # the root at 0, in the discretisation
    ref = ES.rightmost_roots(re_min=-0.5, **kw)
    # a double root is conditioned to ~sqrt(eps): the Newton grid leaves a cluster within 1e-5 of 0 (before:
    # 7.6e-5 away with sigma = 1); the other roots match the spectral ones to 1e-8
    near = np.abs(ref) < 1e-5
    far = ref[~near & (ref.real > -0.45)]
    for r in far:
        assert np.min(np.abs(res.roots - r)) < 1e-8 * max(1.0, abs(r))


# --- issue 30, item 15: the order of a model is bounded, refused before the minors are built ------------------

@pytest.mark.slow
def test_model_order_above_the_maximum_is_refused_at_once(tmp_path, monkeypatch):
    """An order-12 user model did not build in 300 s (the time in generic_hurwitz_minors): now a ValueError
    naming the order and MAX_MODEL_ORDER, within seconds (the characteristic polynomial is all it computes)."""
    import time
    from test_user_models import random_model
    from shimmy_sym.symbolic.pipeline import MAX_MODEL_ORDER, generic_hurwitz_minors
    monkeypatch.setenv("SHIMMY_SYM_CACHE", str(tmp_path))
    t0 = time.perf_counter()
    with pytest.raises(ValueError, match=r"order 12, more than MAX_MODEL_ORDER = 10"):
        D.build(random_model(12, seed=1))
    assert time.perf_counter() - t0 < 120             # generous on a shared machine; it took > 300 s before
    with pytest.raises(ValueError, match="MAX_MODEL_ORDER"):
        generic_hurwitz_minors(MAX_MODEL_ORDER + 1)
    assert MAX_MODEL_ORDER == 10


def test_delay_chart_through_a_root_at_zero_draws_the_rest():
    """A grid row at e = -t (a root at p = 0 for tyre memory) used to get arbitrary counts (29 for one such
    point); now its nodes are NaN (one warning) and every other node keeps its count; the tracer still runs."""
    kw = dict(k=0.1)
    with pytest.warns(RuntimeWarning, match=r"9 of 81 chart grid nodes are undefined \(a characteristic root on"):
        sm = ss.stability_map(ES, x=("V", 1, 5), y=("e", -1, 1), resolution=9, **kw)
    pairs, real = sm.unstable[0]
    undefined = np.isnan(pairs)
    assert np.array_equal(undefined, np.isclose(sm.Y, -0.5, atol=1e-12))
    p_ok, r_ok = ES.unstable_modes(V=sm.X[~undefined], e=sm.Y[~undefined], **kw)
    np.testing.assert_array_equal(pairs[~undefined], p_ok)
    np.testing.assert_array_equal(real[~undefined], r_ok)
    assert len(sm.curves[0]) >= 1
