"""The SIMD kernels (issue 17, item 1): bit-equal to the casadi Functions, same verdicts as the reference
``is_stable``, thread safe, streamed, cached like every compiled library, and fresh.

Oracles: the casadi virtual machine (the serialised Function of ``generated/``, which never touches the cache
or the kernel), exact rational evaluation of the sympy coefficients, and the reference verdict path
``Model._stable_columns`` (casadi evaluator + Routh), forced with ``SHIMMY_SYM_NO_KERNEL=1``.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
import tracemalloc
from concurrent.futures import ThreadPoolExecutor
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import shimmy_sym as ss
from shimmy_sym.numeric import kernel as K
from shimmy_sym.numeric.loader import KERNEL_CFLAGS, Evaluator, compiler, load_function
from shimmy_sym.numeric.registry import load_metadata, model_dir

ROOT = Path(__file__).resolve().parent.parent
KEYS = ["rigid_wheel", "trailing_wheel-single_point", "trailing_wheel-straight_tangent", "yaw_lateral"]
needs_cc = pytest.mark.skipif(compiler() is None, reason="no C compiler")


def model_of(key):
    name, _, tyre = key.partition("-")
    return ss.model(name, tyre=tyre or None) if tyre else ss.model(name)


def bits(x):
    return np.ascontiguousarray(x, dtype=float).view(np.uint64)


def random_columns(key, rng, N, spread=1.0):
    """Random valid parameter columns (log-uniform over e^-spread..e^spread around 1, signed where allowed)."""
    m = model_of(key)
    cols = []
    for spec in m.parameter_specs.values():
        x = np.exp(rng.uniform(-spread, spread, N))
        if spec.domain not in ("positive", "nonnegative"):
            x = x * rng.choice([-1.0, 1.0], N)
        cols.append(np.ascontiguousarray(x))
    return m, cols


# ----------------------------------------------------------------------------- generated file
@pytest.mark.parametrize("key", KEYS)
def test_generated_kernel_is_fresh(key):
    """The committed kernel equals the one written now from the generated evaluator (regenerate: make derive)."""
    from shimmy_sym.symbolic.kernel import kernel_source
    meta = load_metadata(key)
    path = model_dir(key) / meta["kernel_c_source"]
    fresh = kernel_source(load_function(key, "evaluator"), meta["kernel_name"])
    committed = "".join(line for line in path.read_text().splitlines(keepends=True) if not line.startswith("//"))
    assert committed == fresh
    head = path.read_text()[:300]
    assert "DO NOT EDIT" in head and "casadi" in head and "restrict" in fresh


# ----------------------------------------------------------------------------- kernel == casadi
@needs_cc
@settings(max_examples=25, deadline=None)
@given(key=st.sampled_from(KEYS), seed=st.integers(0, 2**32 - 1), N=st.integers(1, 700),
       spread=st.sampled_from([0.5, 3.0, 30.0]))
def test_kernel_equals_the_casadi_vm_bit_for_bit(key, seed, N, spread):
    """Same operations in the same order, no fast-math, no FMA contraction: identical bits (any N, tails of
    the 256-point blocks included, huge and tiny values included)."""
    m, cols = random_columns(key, np.random.default_rng(seed), N, spread)
    kern = K.kernel_for(key)
    assert kern is not None
    a, h = kern.hurwitz(cols)
    va, vh = Evaluator(key, compiled=False)(cols)
    assert np.array_equal(bits(a), bits(va)) and np.array_equal(bits(h), bits(vh))


@needs_cc
@pytest.mark.parametrize("key", KEYS)
def test_kernel_equals_the_compiled_casadi_function_and_model_hurwitz(key):
    m, cols = random_columns(key, np.random.default_rng(11), 20000)
    ca, ch = Evaluator(key, compiled=True)(cols)
    ka, kh = K.kernel_for(key).hurwitz(cols, threads=2)
    assert np.array_equal(bits(ka), bits(ca)) and np.array_equal(bits(kh), bits(ch))
    params = dict(zip(m.parameter_specs, cols))
    assert np.array_equal(bits(m.hurwitz(**params)), bits(ch))
    assert np.array_equal(bits(m.coefficients(**params)), bits(ca))


@pytest.mark.parametrize("key", ["trailing_wheel-single_point", "rigid_wheel",
                                 pytest.param("yaw_lateral", marks=pytest.mark.slow)])
def test_kernel_coefficients_equal_the_sympy_expressions(key):
    """The coefficients at a few binary-fraction points against exact rational evaluation of the derived sympy
    coefficients: within (terms + factors) ulps of the sum of the absolute terms, the worst-case rounding bound
    of a sum of products in any order and nesting (Higham, Accuracy and Stability, 3.1/4.2)."""
    from shimmy_sym.symbolic.pipeline import derive
    name, _, tyre = key.partition("-")
    d = derive(name, tyre or None)
    m = model_of(key)
    rng = np.random.default_rng(5)
    symbols = d.definition.symbols
    for _ in range(4):
        point = {n: float(rng.integers(1, 64)) / 16 for n in m.parameter_specs}
        got = m.coefficients(**point)
        exact = {symbols[n]: Fraction(v) for n, v in point.items()}
        for c, g in zip(d.coefficients, got):
            expanded = c.expand()
            value = Fraction(str(expanded.subs(exact)))
            terms = expanded.as_ordered_terms()
            size = sum(abs(Fraction(str(term.subs(exact)))) for term in terms)
            factors = max(sum(abs(int(e)) for e in term.as_powers_dict().values()) for term in terms)
            assert abs(Fraction(g) - value) <= (len(terms) + factors) * np.finfo(float).eps * size


# ----------------------------------------------------------------------------- verdicts
def reference_stable(monkeypatch, m, params):
    monkeypatch.setenv("SHIMMY_SYM_NO_KERNEL", "1")
    try:
        assert K.kernel_for(m.key) is None
        return m.is_stable(**params)
    finally:
        monkeypatch.delenv("SHIMMY_SYM_NO_KERNEL")


@needs_cc
@settings(max_examples=20, deadline=None)
@given(key=st.sampled_from(KEYS), seed=st.integers(0, 2**32 - 1), spread=st.sampled_from([0.5, 2.0, 250.0]))
def test_is_stable_kernel_equals_the_reference_path(key, seed, spread):
    """Random points, tiny and huge ones included (spread 250: minors under/overflow, the slow path decides)."""
    m, cols = random_columns(key, np.random.default_rng(seed), 3000, spread)
    params = dict(zip(m.parameter_specs, cols))
    ref = m._stable_columns(cols) if spread < 100 else None
    try:
        got = m.is_stable(**params)
    except ValueError as exc:                    # beyond double range: the same refusal on both paths
        with pytest.raises(ValueError, match="double"):
            m._stable_columns(cols)
        assert "double" in str(exc)
        return
    ref = m._stable_columns(cols) if ref is None else ref
    assert got.dtype == bool and np.array_equal(got, ref)


@needs_cc
def test_flagged_points_are_decided_by_the_slow_path(monkeypatch):
    """Coefficients of order 1e-151 (tests/test_properties.py): H_3 underflows, the kernel flags the points and
    Routh on balanced coefficients decides; the oracle is the sign of the rightmost root."""
    m = ss.model("rigid_wheel")
    tiny = 3.445711087701737e-151
    c_psi = tiny * np.linspace(-3, 3, 61)
    p = dict(I_star=tiny, m_B=2.0, e=tiny, V=1.0, k=0.0, c_y=1.0)
    values, shape = m.validated_values(c_psi=c_psi, **p)
    verdict, flagged = K.kernel_for(m.key).stable(K.StreamedColumns(values, shape))
    assert flagged > 30 and set(np.unique(verdict)) <= {0, 1, 2}
    rightmost = np.max(m.eigenvalues(c_psi=c_psi, **p).real, axis=-1)
    clear = np.abs(rightmost) > 1e-6
    got = m.is_stable(c_psi=c_psi, **p)
    assert np.array_equal(got[clear], rightmost[clear] < 0) and got[clear].any() and not got[clear].all()
    assert np.array_equal(got, reference_stable(monkeypatch, m, dict(c_psi=c_psi, **p)))


@needs_cc
@pytest.mark.parametrize("V", [0.5, 2.0, 8.0])
def test_exact_boundary_points_are_not_stable_on_the_kernel_path(V, monkeypatch):
    """(6.20): e = sigma + a makes H_2 exactly 0 (tests/test_boundary_semantics.py): strict on both paths, and
    the kernel's minors are the exact zeros."""
    m = ss.model("trailing_wheel")
    p = dict(a=1.0, sigma=3.0, t=0.5, k=0.0, kappa=0.0, c_psi=0.0, V=V)
    e = np.array([4.0 - 1e-6, 4.0, 4.0 + 1e-6, -0.5])
    cols, _ = m.validate(e=e, **p)
    assert K.kernel_for(m.key).hurwitz(cols)[1][1, 1] == 0.0
    got = m.is_stable(e=e, **p)
    assert got.tolist() == [False, False, True, False]
    assert np.array_equal(got, reference_stable(monkeypatch, m, dict(e=e, **p)))


@needs_cc
def test_overflow_is_refused_naming_the_point_on_the_kernel_path(monkeypatch):
    """The same refusal (naming the overflowing point, not the first one) as on the reference path."""
    m = ss.model("yaw_lateral")
    params = dict(V=np.array([1.0, 2.0, 3.0]), m=np.array([1.0, 1e200, 1.0]))
    with pytest.raises(ValueError, match=r"overflow at .*V=2, .*m=1e\+200") as kernel_error:
        m.is_stable(**params)
    with pytest.raises(ValueError) as reference_error:
        reference_stable(monkeypatch, m, params)
    assert str(kernel_error.value) == str(reference_error.value)


# ----------------------------------------------------------------------------- streaming, threads
@needs_cc
def test_broadcast_grid_streams_with_memory_of_a_block(monkeypatch):
    """A 1200 x 1500 grid (1.8e6 points, 14 parameters) is never materialised: the peak of Python allocations
    stays near the 1.8 MB output plus a few blocks (the full columns would be 200 MB); results as the
    reference path on a strided subset."""
    m = ss.model("yaw_lateral")
    e = np.linspace(-1, 5, 1200)[:, None]
    V = np.linspace(0.1, 20, 1500)[None, :]
    tracemalloc.start()
    try:
        got = m.is_stable(e=e, V=V, c_y=2.0, beta=0.2, k=0.25, kappa=1.0, threads=2)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert got.shape == (1200, 1500)
    assert peak < 12e6, peak
    rows = np.r_[0:1200:37, 1199]                  # the last row too (the end of the last block)
    ref = reference_stable(monkeypatch, m, dict(e=e[rows], V=V[:, ::41], c_y=2.0, beta=0.2, k=0.25, kappa=1.0))
    assert np.array_equal(got[rows][:, ::41], ref)
    assert 0 < got.mean() < 1


@needs_cc
def test_blocks_cover_every_point_once_in_order():
    for shape in [(), (5,), (70001,), (3, 40000), (300, 300), (2, 3, 17000), (0, 4)]:
        src = K.StreamedColumns([np.zeros(shape)], shape, chunk=1 << 12)
        blocks = src.blocks()
        starts = [b[0] for b in blocks]
        assert starts == sorted(starts)
        assert sum(e - s for s, e, _ in blocks) == int(np.prod(shape))
        assert all(0 < e - s <= 1 << 12 for s, e, _ in blocks)
        assert all(b[1] == c[0] for b, c in zip(blocks, blocks[1:]))
    x = np.arange(6.0)[:, None] * 10 + np.arange(7.0)[None, :]
    src = K.StreamedColumns([np.arange(6.0)[:, None] * 10, np.arange(7.0)[None, :], np.array(3.0), x],
                            (6, 7), chunk=10)
    for s, e, index in src.blocks():
        a, b, c, d = src.columns(s, e, index)
        assert np.array_equal(a + b, x.ravel()[s:e]) and np.array_equal(d, x.ravel()[s:e]) and np.all(c == 3.0)


def _layout(draw_value, rng, shape):
    """A parameter array broadcastable to ``shape`` in a random memory layout: a scalar, a broadcast or full
    array, C or Fortran order, reversed, a strided slice of a larger array, or a field of a record array."""
    own = tuple(n if rng.random() < 0.6 else 1 for n in shape)
    own = own[int(rng.integers(0, len(own) + 1)):] if own else own     # fewer leading axes (broadcasting)
    x = draw_value(own)
    kind = rng.integers(0, 5)
    if kind == 1 and x.ndim >= 2:
        x = np.asfortranarray(x)
    elif kind == 2 and x.ndim >= 1:
        x = np.ascontiguousarray(x[::-1])[::-1]
    elif kind == 3 and x.ndim >= 1:
        big = np.empty(x.shape[:-1] + (3 * x.shape[-1],))
        big[..., ::3] = x
        x = big[..., ::3]
    elif kind == 4:
        rec = np.zeros(x.shape, dtype=[("pad", "i1"), ("value", "f8")])   # packed: a 9-byte stride
        rec["value"] = x
        x = rec["value"]
    return x


@needs_cc
@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), threads=st.sampled_from([1, 2, 3]))
def test_strided_verdict_walks_any_broadcast_layout(seed, threads):
    """The strided verdict kernel reads every parameter through its own strides (broadcast axes, Fortran
    order, reversed, sliced, unaligned record fields; short and long runs along the last axis, several
    tasks): the same verdicts as the reference path on the materialised columns."""
    rng = np.random.default_rng(seed)
    m = ss.model("yaw_lateral")
    ndim = int(rng.integers(0, 4))
    shape = tuple(int(n) for n in rng.choice([1, 2, 5, 33, 300, 1100], size=ndim))
    while int(np.prod(shape)) > 400_000:
        shape = shape[1:]
    params = {}
    for name, spec in m.parameter_specs.items():
        if name == "V" or rng.random() < 0.4:
            lo = 0.1 if spec.domain == "positive" else (0.0 if spec.domain == "nonnegative" else -3.0)
            params[name] = _layout(lambda own: rng.uniform(lo, 3.0, own), rng, shape)
    low, K.THREADS_MIN = K.THREADS_MIN, 1           # several tasks even on small grids
    try:
        got = m.is_stable(threads=threads, **params)
    finally:
        K.THREADS_MIN = low
    values, full = m.validated_values(**params)
    assert got.shape == full
    cols = [np.ascontiguousarray(np.broadcast_to(v, full)).reshape(-1) for v in values]
    ref = m._stable_columns(cols).reshape(full)
    assert np.array_equal(got, ref)


def test_strided_layout_merges_the_axes_every_parameter_walks_contiguously():
    """A full C-order array and scalars walk as one axis; a broadcast along an axis keeps it (stride 0);
    axes of length 1 are dropped; a reversed array keeps its negative strides."""
    full = np.arange(24.0).reshape(2, 3, 4)
    shape, _, strides, _ = K.StreamedColumns([full, np.array(1.0)], (2, 3, 4)).strided()
    assert shape.tolist() == [24] and strides.tolist() == [[1], [0]]
    shape, _, strides, _ = K.StreamedColumns([full, np.ones((1, 3, 1))], (2, 3, 4)).strided()
    assert shape.tolist() == [2, 3, 4] and strides.tolist() == [[12, 4, 1], [0, 1, 0]]
    shape, _, strides, _ = K.StreamedColumns([np.ones((5, 1, 7))], (5, 1, 7)).strided()
    assert shape.tolist() == [35] and strides.tolist() == [[1]]
    shape, _, strides, _ = K.StreamedColumns([np.arange(6.0)[::-1, None], np.ones((6, 2))], (6, 2)).strided()
    assert shape.tolist() == [6, 2] and strides.tolist() == [[-1, 0], [2, 1]]


@needs_cc
def test_many_threads_at_once_give_the_serial_results():
    m = ss.model("yaw_lateral")
    rng = np.random.default_rng(3)
    batches = [dict(V=rng.uniform(0.2, 30, n), e=rng.uniform(-1, 5, n), c_y=2.0)
               for n in rng.choice([10, 3000, 70000], size=24)]
    serial = [(m.is_stable(**b), m.hurwitz(**b)) for b in batches]
    with ThreadPoolExecutor(6) as pool:
        parallel = list(pool.map(lambda b: (m.is_stable(threads=3, **b), m.hurwitz(threads=2, **b)), batches))
    for (s1, h1), (s2, h2) in zip(serial, parallel):
        assert np.array_equal(s1, s2) and np.array_equal(bits(h1), bits(h2))


@pytest.mark.parametrize("bad", [0, -1, K.MAX_THREADS + 1, 1.5, True, "2", 2.0])
def test_threads_are_validated(bad):
    m = ss.model("yaw_lateral")
    with pytest.raises(ValueError, match="threads must be"):
        m.is_stable(V=1.0, threads=bad)
    with pytest.raises(ValueError, match="threads must be"):
        m.hurwitz(V=1.0, threads=bad)


def test_threads_environment_is_validated(monkeypatch):
    m = ss.model("yaw_lateral")
    monkeypatch.setenv("SHIMMY_SYM_THREADS", "many")
    with pytest.raises(ValueError, match="SHIMMY_SYM_THREADS must be an integer"):
        m.is_stable(V=1.0)
    monkeypatch.setenv("SHIMMY_SYM_THREADS", "0")
    with pytest.raises(ValueError, match="SHIMMY_SYM_THREADS must be between 1 and"):
        m.is_stable(V=1.0)
    monkeypatch.setenv("SHIMMY_SYM_THREADS", "2")
    assert K.default_threads() == 2


def test_unstable_count_streams_and_matches_the_roots():
    """unstable_count (eigenvalue path, streamed) equals the count of right-half-plane roots of eigenvalues."""
    m = ss.model("yaw_lateral")
    e = np.linspace(-1, 5, 9)[:, None]
    V = np.linspace(0.1, 20, 11)
    roots = m.eigenvalues(e=e, V=V, c_y=2.0)
    expected = np.sum(roots.real > 1e-10 * np.abs(roots), axis=-1)
    assert np.array_equal(m.unstable_count(e=e, V=V, c_y=2.0), expected)


# ----------------------------------------------------------------------------- the cache
CHILD = textwrap.dedent("""
    import json, warnings, numpy as np
    warnings.simplefilter("always")
    with warnings.catch_warnings(record=True) as caught:
        from shimmy_sym.numeric.kernel import kernel_for
        k = kernel_for("yaw_lateral")
        minors = None
        if k is not None:
            cols = [np.linspace(0.2, 3.0, 300) + i for i in range(k.n_inputs)]
            minors = np.ascontiguousarray(k.hurwitz(cols)[1]).tolist()
    print(json.dumps({"kernel": k is not None, "flags": list(k.flags) if k else None, "minors": minors,
                      "warnings": [str(w.message) for w in caught]}))
""")


def run_child(cache, **env):
    full = {**os.environ, "SHIMMY_SYM_CACHE": str(cache), **env}
    done = subprocess.run([sys.executable, "-c", CHILD], cwd=ROOT, env=full, capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 0, f"child died with {done.returncode}: {done.stderr[-2000:]}"
    return json.loads(done.stdout.strip().splitlines()[-1])


@pytest.fixture(scope="module")
def vm_minors():
    ev = Evaluator("yaw_lateral", compiled=False)
    cols = [np.linspace(0.2, 3.0, 300) + i for i in range(ev.n_inputs)]
    return ev(cols)[1].tolist()


def kernels(cache):
    return sorted(cache.glob("yaw_lateral.kernel-*.so"))


@needs_cc
def test_kernel_is_compiled_native_into_the_private_cache(tmp_path, vm_minors):
    cache = tmp_path / "cache"
    out = run_child(cache)
    assert out["kernel"] and out["minors"] == vm_minors and not out["warnings"]
    assert out["flags"] == list(KERNEL_CFLAGS[0]) and "-ffast-math" not in out["flags"]
    lib, = kernels(cache)
    assert (cache / (lib.name + ".sha256")).is_file()
    assert (cache.stat().st_mode & 0o777) == 0o700


@pytest.mark.slow
@needs_cc
@pytest.mark.parametrize("damage", ["truncated", "garbage", "foreign"])
def test_damaged_kernel_library_is_healed(tmp_path, vm_minors, damage):
    cache = tmp_path / "cache"
    run_child(cache)
    lib, = kernels(cache)
    good = lib.read_bytes()
    if damage == "truncated":
        lib.write_bytes(good[: len(good) // 3])
    elif damage == "garbage":
        lib.write_bytes(os.urandom(len(good)))
    else:                                          # a valid library, but not the one recorded
        other = next(cache.glob("rigid_wheel.kernel-*.so"), None)
        if other is None:
            subprocess.run([sys.executable, "-c", "from shimmy_sym.numeric.loader import kernel_library as k; "
                            "assert k('rigid_wheel')"], cwd=ROOT, env={**os.environ, "SHIMMY_SYM_CACHE": str(cache)},
                           check=True, timeout=300)
            other = next(cache.glob("rigid_wheel.kernel-*.so"))
        lib.write_bytes(other.read_bytes())
    out = run_child(cache)
    assert out["kernel"] and out["minors"] == vm_minors
    assert lib.stat().st_size > 1000 and lib.read_bytes() != b""


@pytest.mark.slow
@needs_cc
def test_planted_kernel_library_is_never_executed(tmp_path, vm_minors):
    cache = tmp_path / "cache"
    run_child(cache)
    lib, = kernels(cache)
    marker = tmp_path / "PLANTED_RAN"
    src = tmp_path / "plant.c"
    src.write_text('#include <stdio.h>\n__attribute__((constructor)) static void run(void) '
                   f'{{ FILE *f = fopen("{marker}", "w"); if (f) fclose(f); }}\n')
    subprocess.run([compiler(), "-shared", "-fPIC", "-o", str(lib), str(src)], check=True)
    out = run_child(cache)
    assert not marker.exists(), "the planted library's constructor ran"
    assert out["kernel"] and out["minors"] == vm_minors


@needs_cc
def test_portable_build_when_the_native_one_fails(tmp_path, vm_minors):
    """A compiler that rejects -march=native (a cross or old compiler): the portable -O2 build is used."""
    wrapper = tmp_path / "cc"
    wrapper.write_text(f'#!/bin/sh\nfor a in "$@"; do [ "$a" = "-march=native" ] && exit 1; done\n'
                       f'exec {compiler()} "$@"\n')
    wrapper.chmod(0o755)
    out = run_child(tmp_path / "cache", CC=str(wrapper))
    assert out["kernel"] and out["flags"] == list(KERNEL_CFLAGS[1]) and out["minors"] == vm_minors
    assert not out["warnings"]


@pytest.mark.slow
def test_no_compiler_or_forced_fallback_uses_the_casadi_path(tmp_path, vm_minors):
    for env in ({"SHIMMY_SYM_NO_COMPILE": "1"}, {"SHIMMY_SYM_NO_KERNEL": "1"}):
        out = run_child(tmp_path / "cache", **env)
        assert not out["kernel"] and out["minors"] is None
        assert not kernels(tmp_path / "cache")


# ----------------------------------------------------------------------------- the numpy fallback
@settings(max_examples=12, deadline=None)
@given(key=st.sampled_from(KEYS), seed=st.integers(0, 2**32 - 1), N=st.integers(1, 20000),
       spread=st.sampled_from([0.5, 30.0]))
def test_numpy_kernel_equals_the_casadi_vm_bit_for_bit(key, seed, N, spread):
    """The instruction list replayed in numpy (blocks of 8192: tails included) gives the VM's bits."""
    m, cols = random_columns(key, np.random.default_rng(seed), N, spread)
    a, h = K.numpy_kernel(key).hurwitz(cols)
    va, vh = Evaluator(key, compiled=False)(cols)
    assert np.array_equal(bits(a), bits(va)) and np.array_equal(bits(h), bits(vh))


def test_without_a_compiler_the_model_uses_the_numpy_kernel(monkeypatch):
    """No kernel and a VM evaluator (what SHIMMY_SYM_NO_COMPILE=1 gives): hurwitz and is_stable run on the
    numpy program, with the VM's bits and the reference verdicts."""
    from shimmy_sym.numeric import polynomial
    calls = []
    real = K.numpy_kernel

    def spy(key):
        calls.append(key)
        return real(key)

    monkeypatch.setattr(polynomial, "kernel_for", lambda key: None)
    monkeypatch.setattr(polynomial, "evaluator", lambda key: Evaluator(key, compiled=False))
    monkeypatch.setattr(polynomial, "numpy_kernel", spy)
    m = ss.model("yaw_lateral")
    p = dict(V=np.linspace(0.1, 20, 3000), e=0.5, c_y=2.0, beta=0.2, k=0.25, kappa=1.0)
    cols, _ = m.validate(**p)
    assert np.array_equal(bits(m.hurwitz(**p)), bits(Evaluator(m.key, compiled=False)(cols)[1]))
    stable = m.is_stable(**p)
    assert calls and 0 < stable.mean() < 1
    calls.clear()
    monkeypatch.setenv("SHIMMY_SYM_NO_KERNEL", "1")              # the casadi VM forced
    assert np.array_equal(m.is_stable(**p), stable) and not calls


def test_scalar_and_empty_inputs_keep_their_shapes():
    m = ss.model("yaw_lateral")
    one = m.is_stable(V=2.0, c_y=2.0, beta=0.2, k=0.25, kappa=1.0)
    assert one.shape == () and one.dtype == bool
    assert m.is_stable(V=[]).shape == (0,) and m.hurwitz(V=[]).shape == (0, 5)
    assert m.is_stable(V=np.ones((0, 3))).shape == (0, 3) and m.unstable_count(V=[]).shape == (0,)
    grid = m.is_stable(V=np.array([[2.0]]), e=np.zeros((1, 1, 1)))
    assert grid.shape == (1, 1, 1) and grid.dtype == bool


@needs_cc
@pytest.mark.slow
def test_user_models_get_a_kernel_equal_to_their_vm(tmp_path, monkeypatch):
    """D.build writes the kernel with the other generated files (shimmy_sym.symbolic.generate.variant_files)."""
    monkeypatch.setenv("SHIMMY_SYM_CACHE", str(tmp_path / "cache"))       # a fresh build, not a cached one
    sys.path.insert(0, str(ROOT / "examples"))
    try:
        from landing_gear import landing_gear
    finally:
        sys.path.remove(str(ROOT / "examples"))
    from shimmy_sym.symbolic import define as D
    m = D.build(landing_gear())
    kern = K.kernel_for(m.key)
    assert m._meta["kernel_c_source"] and kern is not None
    cols = [np.random.default_rng(2).uniform(0.5, 2.0, 1000) for _ in m.parameter_specs]
    a, h = kern.hurwitz(cols)
    va, vh = Evaluator(m.key, compiled=False)(cols)
    assert np.array_equal(bits(a), bits(va)) and np.array_equal(bits(h), bits(vh))


@needs_cc
def test_model_methods_run_on_the_kernel(monkeypatch):
    """With a compiler, is_stable and hurwitz go through the kernel (not silently through the casadi path)."""
    calls = []
    for name in ("walk", "hurwitz"):
        real = getattr(K.Kernel, name)
        monkeypatch.setattr(K.Kernel, name, lambda self, *a, _real=real, _name=name, **kw:
                            calls.append(_name) or _real(self, *a, **kw))
    m = ss.model("yaw_lateral")
    m.is_stable(V=np.linspace(0.1, 20, 50), c_y=2.0)
    m.hurwitz(V=np.linspace(0.1, 20, 50), c_y=2.0)
    m.unstable_count(V=np.linspace(0.1, 20, 50), c_y=2.0)
    assert calls[:3] == ["walk", "hurwitz", "walk"]      # (then hurwitz again for any point the roots count)


def test_a_strided_layout_outside_the_parameter_memory_is_refused_before_the_kernel():
    """The C kernel trusts the strides it is given: a layout reaching past a parameter's memory raises in
    Python instead of reading out of bounds (e.g. the two axes of a 7 x 9 grid merged although e is
    broadcast along the second: its 7 values walked as 63)."""
    e = np.broadcast_to(np.linspace(-1, 5, 7)[:, None], (7, 9))
    K._check_reach(e, [7, 9], [1, 0])                       # the true layout
    K._check_reach(e[::-1], [7, 9], [-1, 0])                # reversed: negative strides reach below the base
    with pytest.raises(RuntimeError, match="leaves its memory"):
        K._check_reach(e, [63], [1])
    with pytest.raises(RuntimeError, match="leaves its memory"):
        K._check_reach(e, [7, 9], [-1, 0])


@needs_cc
def test_a_kernel_library_without_an_entry_point_falls_back_with_a_warning(monkeypatch):
    """A library an older generator wrote (no strided entry point) is not used: a warning names it, and the
    verdicts come from the casadi path, equal to the reference."""
    def old_library(key):
        raise AttributeError(f"undefined symbol: {key}_kernel_stable_strided")
    monkeypatch.setattr(K, "Kernel", old_library)
    monkeypatch.setattr(K, "_CACHE", {})
    m = ss.model("trailing_wheel")
    with pytest.warns(RuntimeWarning, match="lacks an entry point"):
        assert K.kernel_for(m.key) is None
    e = np.linspace(-1, 5, 61)
    with pytest.warns(RuntimeWarning, match="lacks an entry point"):
        got = m.is_stable(e=e, V=4.0)
    monkeypatch.setenv("SHIMMY_SYM_NO_KERNEL", "1")
    assert np.array_equal(got, m.is_stable(e=e, V=4.0))


# ----------------------------------------------------------------------------- issue 28: plan, fused checks
@needs_cc
@settings(max_examples=15, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), threads=st.sampled_from([1, 2]))
def test_planned_walk_equals_the_unplanned_one_and_counts_equal_the_roots(seed, threads):
    """The plan (coefficients on their own broadcast shapes, read through strides) changes no verdict and no
    count: against the walk with every value computed per point, and unstable_count against the roots of the
    materialised columns."""
    rng = np.random.default_rng(seed)
    m = ss.model(str(rng.choice(["yaw_lateral", "trailing_wheel"])))
    shape = tuple(int(n) for n in rng.choice([1, 3, 40, 130], size=int(rng.integers(1, 4))))
    params = {}
    for name, spec in m.parameter_specs.items():
        if name == "V" or rng.random() < 0.4:
            lo = 0.1 if spec.domain == "positive" else (0.0 if spec.domain == "nonnegative" else -3.0)
            params[name] = _layout(lambda own: rng.uniform(lo, 3.0, own), rng, shape)
    low, K.THREADS_MIN = K.THREADS_MIN, 1           # several tasks even on small grids
    try:
        planned = m.is_stable(threads=threads, **params)
        count = m.unstable_count(threads=threads, **params)
        share, K.PLAN_SHARE = K.PLAN_SHARE, -1.0      # no value is planned
        try:
            assert np.array_equal(planned, m.is_stable(threads=threads, **params))
            assert np.array_equal(count, m.unstable_count(threads=threads, **params))
        finally:
            K.PLAN_SHARE = share
    finally:
        K.THREADS_MIN = low
    values, full = m.validated_values(**params)
    cols = dict(zip(m.parameter_specs, [np.ascontiguousarray(np.broadcast_to(v, full)).reshape(-1) for v in values]))
    pairs, real = m.unstable_modes(**cols)
    assert np.array_equal(count.reshape(-1), 2 * pairs + real)


def _walks(kern, fn):
    """The (mode, walked dims) of every C walk ``fn()`` makes."""
    calls = []
    real = kern._call
    kern._call = lambda mode, layout, *a, **kw: calls.append((mode, layout[0].tolist())) or real(mode, layout, *a, **kw)
    try:
        fn()
    finally:
        del kern._call
    return sorted(calls)


@needs_cc
def test_the_plan_evaluates_a_coefficient_on_its_own_shape():
    """On an e column x V row of yaw_lateral, a_0 = m sigma is one value and a_1 (6.42) depends on V, not
    on e: both are evaluated once on their own shapes (mode 2) and read through strides by the walk, which
    computes the rest per point.  The trailing wheel's a_0 = sigma V^2 and a_3 = c_psi + e + t are planned
    shapes too, but cost two operations each: the cost model keeps its fused loop (no plan)."""
    m = ss.model("yaw_lateral")
    kern = K.kernel_for(m.key)
    names = list(m.parameter_specs)
    reads = [{names[j] for j in np.flatnonzero(row)} for row in kern.deps[:m.order + 1]]
    assert reads[0] == {"sigma", "m"} and "V" in reads[1] and "e" not in reads[1]
    e, V = np.linspace(-1, 5, 300)[:, None], np.linspace(0.1, 20, 400)[None, :]
    assert _walks(kern, lambda: m.is_stable(e=e, V=V, c_y=2.0, beta=0.2, k=0.25)) == [(0, [300, 400]), (2, [1]),
                                                                                  (2, [400])]
    tw = ss.model("trailing_wheel")
    reads = [{list(tw.parameter_specs)[j] for j in np.flatnonzero(row)} for row in K.kernel_for(tw.key).deps[:4]]
    assert reads[0] == {"sigma", "V"} and reads[3] == {"c_psi", "e", "t"}
    assert _walks(K.kernel_for(tw.key), lambda: tw.is_stable(e=e, V=V, k=0.1)) == [(0, [300, 400])]


@needs_cc
@pytest.mark.parametrize("threads", [1, 2])
@pytest.mark.parametrize("rows", [3, 700])          # the small path (<= K.SMALL points) and the walk
def test_fused_validation_names_the_parameter_and_the_point(rows, threads):
    """The walk checks every value it reads (finite, domain): the first offending point of the grid, as the
    one-line ValueError of the Python checks, naming the parameter, its value and the broadcast index."""
    m = ss.model("trailing_wheel")
    e = np.linspace(-1, 5, rows)[:, None]
    V = np.linspace(0.1, 20, 400)[None, :].copy()
    V[0, 123] = -2.0
    with pytest.raises(ValueError, match=r"^parameter 'V' must be > 0 .*got -2.0 at broadcast index \(0, 123\)$"):
        m.is_stable(e=e, V=V, threads=threads)
    k = np.full((rows, 400), 0.1)
    k[rows - 1, 17] = np.nan
    with pytest.raises(ValueError, match=rf"^parameter 'k' must be finite \(got nan at broadcast index \({rows - 1}, 17\)\)"):
        m.unstable_count(e=e, V=np.linspace(0.1, 20, 400), k=k, threads=threads)
    t = np.full((rows, 1), 0.5)                # read only by a_3 (planned on the e column when the grid is big)
    t[1, 0] = np.inf
    with pytest.raises(ValueError, match=r"^parameter 't' must be finite \(got inf at broadcast index \(1, 0\)\)"):
        m.is_stable(e=e, V=np.linspace(0.1, 20, 400), t=t, threads=threads)
    with pytest.raises(ValueError, match=r"^parameter 'k' must be >= 0 .*got -1.0$"):
        m.is_stable(e=e, V=np.linspace(0.1, 20, 400), k=-1.0, threads=threads)
    V[0, 123] = 0.0                            # the edge of a positive parameter's domain
    with pytest.raises(ValueError, match=r"^parameter 'V' must be > 0 .*got 0.0 at broadcast index \(0, 123\)$"):
        m.is_stable(e=e, V=V, threads=threads)
    assert m.is_stable(e=e, V=np.linspace(0.1, 20, 400), threads=threads).shape == (rows, 400)


@needs_cc
def test_an_empty_grid_still_checks_its_scalars():
    m = ss.model("trailing_wheel")
    with pytest.raises(ValueError, match="'k' must be >= 0"):
        m.is_stable(V=np.zeros(0), k=-1.0)
    assert m.is_stable(V=np.zeros((0, 3))).shape == (0, 3)


@needs_cc
def test_a_short_last_axis_is_walked_along_the_longest_one():
    """A (draws, 1) x (1, speeds) grid walks along the draws (long runs) and transposes its answer back: the
    same verdicts, counts and first offending point as the walk in C order."""
    m = ss.model("trailing_wheel")
    rng = np.random.default_rng(5)
    draws = dict(e=rng.uniform(-0.5, 2.5, (30000, 1)), k=rng.uniform(0, 0.4, (30000, 1)),
                 sigma=rng.uniform(2, 4, (30000, 1)), V=np.linspace(0.5, 10, 20)[None, :])
    kern = K.kernel_for(m.key)
    assert _walks(kern, lambda: m.is_stable(**draws)) == [(0, [20, 30000])]
    got, count = m.is_stable(**draws), m.unstable_count(**draws)
    bad = {**draws, "k": draws["k"].copy()}
    bad["k"][777, 0] = -1.0
    with pytest.raises(ValueError, match=r"'k' must be >= 0 .*at broadcast index \(777, 0\)$"):
        m.is_stable(**bad)
    run, K.RUN_MIN = K.RUN_MIN, 0
    try:
        assert _walks(kern, lambda: m.is_stable(**draws)) == [(0, [30000, 20])]
        assert np.array_equal(got, m.is_stable(**draws)) and np.array_equal(count, m.unstable_count(**draws))
    finally:
        K.RUN_MIN = run
    assert 0 < got.mean() < 1
