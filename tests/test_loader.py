"""The one loader: thread safety, and a compilation cache that heals and cannot be planted.

Every cache case runs in a child process with its own ``SHIMMY_SYM_CACHE`` (a crash there fails the test
instead of killing the test run); the oracle is the casadi virtual machine (serialised Function from
``generated/``), which never touches the cache.
"""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import textwrap
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

import shimmy_sym as ss
from shimmy_sym.numeric.loader import Evaluator, compiler

ROOT = Path(__file__).resolve().parent.parent
needs_cc = pytest.mark.skipif(compiler() is None, reason="no C compiler")

# evaluates yaw_lateral compiled-if-possible and prints the minors and whether it was compiled, as JSON
CHILD = textwrap.dedent("""
    import json, warnings, numpy as np
    warnings.simplefilter("always")
    with warnings.catch_warnings(record=True) as caught:
        from shimmy_sym.numeric.loader import Evaluator
        ev = Evaluator("yaw_lateral")
        cols = [np.linspace(0.2, 3.0, 300) + i for i in range(ev.n_inputs)]
        coeffs, minors = ev(cols)
    print(json.dumps({"compiled": ev.compiled, "minors": minors.tolist(),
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


# ----------------------------------------------------------------------------- threads
@pytest.mark.parametrize("compiled", [None, False])
def test_evaluator_is_thread_safe(compiled):
    """Many threads on one evaluator give the serial results bit for bit (used to crash: shared buffers)."""
    ev = Evaluator("yaw_lateral", compiled=compiled)
    rng = np.random.default_rng(7)
    batches = [[np.ascontiguousarray(rng.uniform(0.2, 3.0, n)) for _ in range(ev.n_inputs)]
               for n in rng.choice([50, 1000, 9000], size=200)]
    serial = [ev(cols) for cols in batches]
    with ThreadPoolExecutor(4) as pool:
        parallel = list(pool.map(ev, batches))
    for (c1, h1), (c2, h2) in zip(serial, parallel):
        assert np.array_equal(c1, c2) and np.array_equal(h1, h2)


def test_models_are_thread_safe():
    """is_stable of the polynomial and the delay model, and the tracer's boundary evaluator, from 4 threads."""
    yl = ss.model("yaw_lateral")
    vs = ss.model("trailing_wheel", tyre="von_schlippe")
    rng = np.random.default_rng(3)
    speeds = [rng.uniform(0.2, 30, n) for n in rng.choice([50, 1000], size=120)]
    task = lambda V: (yl.is_stable(V=V, c_y=2.0, beta=0.2, k=0.25, kappa=1.0), vs.unstable_count(e=0.5, V=V[:40]))
    serial = [task(V) for V in speeds]
    with ThreadPoolExecutor(4) as pool:
        parallel = list(pool.map(task, speeds))
    for (s1, c1), (s2, c2) in zip(serial, parallel):
        assert np.array_equal(s1, s2) and np.array_equal(c1, c2)
    box = dict(x=("V", 0.2, 30), y=("e", -1, 6), beta=0.2, c_y=2, k=0.25, kappa=1.0)
    reference = [b.x.tolist() for b in ss.trace(yl, **box)]
    with ThreadPoolExecutor(3) as pool:
        traced = list(pool.map(lambda _: [b.x.tolist() for b in ss.trace(yl, **box)], range(6)))
    assert all(t == reference for t in traced)


# ----------------------------------------------------------------------------- the cache
def libraries(cache):
    return sorted(cache.glob("yaw_lateral-*.so"))


@needs_cc
def test_cache_compiles_records_digest_and_is_private(tmp_path, vm_minors):
    cache = tmp_path / "cache"
    out = run_child(cache)
    assert out["compiled"] and out["minors"] == vm_minors and not out["warnings"]
    lib, = libraries(cache)
    assert (cache / (lib.name + ".sha256")).is_file()
    assert (cache.stat().st_mode & 0o777) == 0o700


@needs_cc
@pytest.mark.parametrize("damage", ["truncated", "empty", "garbage", "foreign"])
def test_damaged_library_is_healed(tmp_path, vm_minors, damage):
    """A truncated, empty, garbage or foreign library (digest mismatch) is removed and compiled again."""
    cache = tmp_path / "cache"
    run_child(cache)
    lib, = libraries(cache)
    good = lib.read_bytes()
    if damage == "truncated":
        lib.write_bytes(good[: len(good) // 3])     # used to give a Bus error
    elif damage == "empty":
        lib.write_bytes(b"")
    elif damage == "garbage":
        lib.write_bytes(os.urandom(len(good)))
    else:                                          # a valid library, but not the one recorded
        other = next(cache.glob("yaw_lateral.boundary-*.so"), None) or lib
        lib.write_bytes(other.read_bytes() + b"\0")
    out = run_child(cache)
    assert out["compiled"] and out["minors"] == vm_minors
    assert lib.read_bytes() == good or lib.stat().st_size > 1000     # rebuilt (compilers are deterministic here)


@needs_cc
def test_planted_library_is_never_executed(tmp_path, vm_minors):
    """A library placed at the predictable name without our digest record is refused (its constructor never runs)."""
    cache = tmp_path / "cache"
    run_child(cache)
    lib, = libraries(cache)
    marker = tmp_path / "PLANTED_RAN"
    src = tmp_path / "plant.c"
    src.write_text('#include <stdio.h>\n__attribute__((constructor)) static void run(void) '
                   f'{{ FILE *f = fopen("{marker}", "w"); if (f) fclose(f); }}\n')
    subprocess.run([compiler(), "-shared", "-fPIC", "-o", str(lib), str(src)], check=True)
    out = run_child(cache)
    assert not marker.exists(), "the planted library's constructor ran"
    assert out["compiled"] and out["minors"] == vm_minors


@pytest.mark.parametrize("case", ["file", "uncreatable", "world_writable", "foreign_owner", "cc_true"])
def test_unusable_cache_falls_back_to_the_vm_with_one_warning(tmp_path, vm_minors, case):
    cache, env = tmp_path / "cache", {}
    if case == "file":
        cache.write_text("not a folder")
    elif case == "uncreatable":
        (tmp_path / "f").write_text("x")
        cache = tmp_path / "f" / "cache"
    elif case == "world_writable":
        cache.mkdir()
        cache.chmod(0o777)
    elif case == "foreign_owner":
        if os.getuid() != 0:
            pytest.skip("chown to another user needs root")
        cache.mkdir(mode=0o700)
        os.chown(cache, 65534, 65534)
    else:
        env["CC"] = shutil.which("true")          # exits 0 and writes nothing (used to raise FileNotFoundError)
    out = run_child(cache, **env)
    assert not out["compiled"] and out["minors"] == vm_minors
    assert len(out["warnings"]) == 1 and "virtual machine" in out["warnings"][0], out["warnings"]


def test_no_compiler_is_the_documented_quiet_fallback(tmp_path, vm_minors):
    """Without any C compiler (or SHIMMY_SYM_NO_COMPILE=1) the VM runs, as the README documents, without a warning."""
    for env in ({"CC": str(tmp_path / "no-such-cc"), "PATH": ""}, {"SHIMMY_SYM_NO_COMPILE": "1"}):
        out = run_child(tmp_path / "cache", **env)
        assert not out["compiled"] and out["minors"] == vm_minors and not out["warnings"]
        assert not (tmp_path / "cache").exists()
