"""Root counts without roots (issue 28, item 3): ``unstable_count`` from Routh's array in the SIMD kernel.

Oracles, independent of the code under test: polynomials built from chosen roots (the count is known), and
numpy's eigenvalues of the companion matrix (``Model.unstable_modes``).  The kernel's count must equal the
known count wherever it does not flag the point, and ``Model.unstable_count`` (which sends flagged points to
the eigenvalues) must equal the eigenvalue count everywhere, for every shipped polynomial model and for
generic polynomials of order 1-10 (the orders of user models).
"""
from __future__ import annotations

import ctypes
import subprocess

import casadi as ca
import numpy as np
import pytest

import shimmy_sym as ss
from shimmy_sym.numeric import kernel as K
from shimmy_sym.numeric.loader import KERNEL_CFLAGS, compiler
from shimmy_sym.symbolic.codegen import to_casadi
from shimmy_sym.symbolic.kernel import kernel_source
from shimmy_sym.symbolic.pipeline import coefficient_symbols, generic_hurwitz_minors

needs_cc = pytest.mark.skipif(compiler() is None, reason="no C compiler")
POLYNOMIAL = [("trailing_wheel", "straight_tangent"), ("trailing_wheel", "single_point"), ("rigid_wheel", None),
              ("yaw_lateral", None)]


def generic_kernel(n: int, folder) -> K.Kernel:
    """The kernel of the generic polynomial of order n: its parameters are its coefficients a_0..a_n."""
    a = [ca.SX.sym(f"a{j}") for j in range(n + 1)]
    minors = [to_casadi(h, dict(zip(coefficient_symbols(n), a)), {}) for h in generic_hurwitz_minors(n)]
    f = ca.Function(f"generic{n}", a, [ca.densify(ca.vertcat(*a)), ca.densify(ca.vertcat(*minors))])
    src, lib = folder / f"generic{n}.c", folder / f"generic{n}.so"
    src.write_text(kernel_source(f, f"generic{n}"))
    subprocess.run([compiler(), *KERNEL_CFLAGS[1], "-o", str(lib), str(src), "-lm"], check=True)
    return K.Kernel.from_library(ctypes.CDLL(str(lib)), f"generic{n}", n + 1, n, key=f"generic{n}")


def from_roots(n: int, N: int, rng):
    """N real polynomials of order n with random roots (pairs and reals, real parts of either sign, at least
    5 % of the root's size off the imaginary axis) and random leading coefficients; their known counts."""
    coeffs, known = np.empty((N, n + 1)), np.empty(N, dtype=int)
    for i in range(N):
        roots, left = [], n
        scale = 10.0 ** rng.uniform(-1, 1)
        while left:
            size = scale * 10.0 ** rng.uniform(-0.7, 0.7)
            real = size * rng.choice([-1, 1]) * rng.uniform(0.05, 1.0)
            if left >= 2 and rng.random() < 0.6:
                imag = np.sqrt(max(size ** 2 - real ** 2, 0.0)) + 0.01 * size
                roots += [complex(real, imag), complex(real, -imag)]
                left -= 2
            else:
                roots.append(complex(real * 1.0 / abs(real) * size, 0.0))
                left -= 1
        roots = np.array(roots)
        known[i] = int(np.sum(roots.real > 0))
        coeffs[i] = np.real(np.poly(roots)) * rng.choice([-1, 1]) * 10.0 ** rng.uniform(-3, 3)
    return coeffs, known


def eigen_count(coeffs):
    """Right-half-plane roots of each row by numpy's eigenvalues (the tolerance of Model.unstable_modes)."""
    n = coeffs.shape[1] - 1
    comp = np.zeros((len(coeffs), n, n))
    comp[:, 0, :] = -coeffs[:, 1:] / coeffs[:, :1]
    comp[:, np.arange(1, n), np.arange(n - 1)] = 1.0
    roots = np.linalg.eigvals(comp)
    return np.sum(roots.real > 1e-10 * np.maximum(np.abs(roots), 1e-300), axis=-1)


@needs_cc
@pytest.mark.parametrize("n", range(1, 11))
def test_routh_count_equals_the_known_root_count(n, tmp_path):
    """Orders 1-10: where the kernel does not flag a point its count is the number of chosen roots in the
    right half plane; it flags few points (those off the axis by 5 % are far from the boundary)."""
    kern = generic_kernel(n, tmp_path)
    rng = np.random.default_rng(n)
    coeffs, known = from_roots(n, 3000, rng)
    cols = [np.ascontiguousarray(coeffs[:, j]) for j in range(n + 1)]
    count, flagged = kern.walk("count", cols, (len(coeffs),))
    ok = count != 255
    assert flagged == np.sum(~ok)
    assert np.array_equal(count[ok], known[ok])
    assert np.mean(~ok) < 0.02, np.mean(~ok)
    # random coefficient vectors (no structure): against the eigenvalues
    coeffs = rng.uniform(-1, 1, (3000, n + 1)) * 10.0 ** rng.uniform(-2, 2, (3000, n + 1))
    cols = [np.ascontiguousarray(coeffs[:, j]) for j in range(n + 1)]
    count, _ = kern.walk("count", cols, (len(coeffs),), threads=2)
    ok = count != 255
    assert np.array_equal(count[ok], eigen_count(coeffs[ok]))
    assert np.mean(~ok) < 0.05, np.mean(~ok)


@needs_cc
@pytest.mark.parametrize("n", [3, 7])
def test_routh_flags_the_boundary_and_zero_entries(n, tmp_path):
    """A pair exactly on the imaginary axis, a root at zero, a zero leading coefficient, non-finite and
    over-/underflowing coefficients: every such point is flagged (the eigenvalues decide it)."""
    kern = generic_kernel(n, tmp_path)
    on_axis = np.real(np.poly(np.r_[1j, -1j, -np.arange(1.0, n - 1)]))
    at_zero = np.real(np.poly(np.r_[0.0, -np.arange(1.0, n)]))
    zero_lead = np.r_[0.0, np.ones(n)]
    huge = np.r_[1.0, np.full(n, 1e300)]
    tiny = np.r_[1.0, np.full(n, 1e-300)]
    nan = np.r_[1.0, np.full(n, np.nan)]
    rows = np.array([on_axis, at_zero, zero_lead, huge, tiny, nan])
    count, flagged = kern.walk("count", [np.ascontiguousarray(rows[:, j]) for j in range(n + 1)], (len(rows),))
    assert list(count) == [255] * len(rows) and flagged == len(rows)


def model_points(m, N, rng):
    """N random points of a model's parameters (positive ones 0.05..3, others -1..3; V 0.05..20)."""
    out = {}
    for name, spec in m.parameter_specs.items():
        lo = 0.05 if spec.domain == "positive" else (0.0 if spec.domain == "nonnegative" else -1.0)
        out[name] = rng.uniform(lo, 20.0 if name == "V" else 3.0, N)
    return out


@needs_cc
@pytest.mark.parametrize("name, tyre", POLYNOMIAL)
def test_unstable_count_equals_the_eigenvalue_count_on_every_model(name, tyre):
    """Model.unstable_count (Routh in the kernel, the roots at flagged points) = the count of the roots
    (unstable_modes) at random points, on flat arrays and on a broadcast grid (the plan's path)."""
    m = ss.model(name, tyre=tyre)
    pts = model_points(m, 20000, np.random.default_rng(7))
    pairs, real = m.unstable_modes(**pts)
    assert np.array_equal(m.unstable_count(**pts), 2 * pairs + real)
    grid = dict(e=np.linspace(-1, 3, 150)[:, None], V=np.linspace(0.05, 20, 120)[None, :], k=0.1, kappa=0.2)
    grid = {**{n: 1.0 for n, s in m.parameter_specs.items() if s.default is None},
            **{k: v for k, v in grid.items() if k in m.parameter_specs}}
    pairs, real = m.unstable_modes(**grid)
    assert np.array_equal(m.unstable_count(threads=2, **grid), 2 * pairs + real)


@needs_cc
def test_unstable_count_on_the_boundary_equals_the_eigenvalue_count():
    """yaw_lateral at its defaults with c_y = 2 has H_2 = 0 exactly (a pair on the imaginary axis at every
    speed): every point is flagged, and the count is the roots' count, as without the kernel."""
    m = ss.model("yaw_lateral")
    V = np.linspace(0.1, 20, 50)
    kern = K.kernel_for(m.key)
    values, shape = m.validated_values(V=V, c_y=2.0)
    _, flagged = kern.walk("count", values, shape)
    assert flagged == V.size
    pairs, real = m.unstable_modes(V=V, c_y=2.0)
    assert np.array_equal(m.unstable_count(V=V, c_y=2.0), 2 * pairs + real)


@needs_cc
@pytest.mark.slow
def test_unstable_count_of_a_seventh_order_user_model(tmp_path, monkeypatch):
    """The landing gear of examples/ (a user model of order 7, SI parameters): Routh's count = the roots'."""
    import sys
    from pathlib import Path
    root = Path(__file__).resolve().parent.parent
    monkeypatch.setenv("SHIMMY_SYM_CACHE", str(tmp_path / "cache"))
    sys.path.insert(0, str(root / "examples"))
    try:
        from landing_gear import landing_gear
    finally:
        sys.path.remove(str(root / "examples"))
    from shimmy_sym.symbolic import define as D
    m = D.build(landing_gear())
    assert m.order == 7
    rng = np.random.default_rng(3)
    pts = {n: s.default * rng.uniform(0.3, 3.0, 5000) if s.default else rng.uniform(5.0, 100.0, 5000)
           for n, s in m.parameter_specs.items()}
    pts["e"] = rng.uniform(-0.2, 0.4, 5000)
    pairs, real = m.unstable_modes(**pts)
    assert np.array_equal(m.unstable_count(**pts), 2 * pairs + real)
