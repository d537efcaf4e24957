"""The SIMD kernel's verdict for polynomials with a negative leading coefficient (issue 31, kernel template).

``is_stable`` normalises by ``sign(a_0)``: ``sign(a_0)^(k+1) H_(k+1) > 0``.  Only models whose a_0 can be
negative exercise that (the rigid wheel: a_0 carries I*, a signed inertia group); there the kernel's verdict
must equal the eigenvalue criterion (numpy roots of the characteristic polynomial: every real part < 0),
points within 1e-9 of the boundary left out.
"""
from __future__ import annotations

import numpy as np

import shimmy_sym as ss


def test_kernel_verdict_with_a_negative_leading_coefficient_is_the_eigenvalue_criterion():
    m = ss.model("rigid_wheel")
    rng = np.random.default_rng(31)
    n = 20000
    params = {}
    for name, spec in m.parameter_specs.items():
        x = np.exp(rng.uniform(-0.5, 0.5, n))
        params[name] = x if spec.domain in ("positive", "nonnegative") else x * rng.choice([-1.0, 1.0], n)
    a = m.coefficients(**params)
    neg = a[:, 0] < 0
    got = m.is_stable(**params)
    roots = m.eigenvalues(**params)
    top = roots.real.max(axis=-1) / np.maximum(1.0, np.abs(roots).max(axis=-1))
    clear = np.abs(top) > 1e-9
    want = top < 0
    assert (neg & want & clear).sum() >= 10 and (neg & ~want & clear).sum() >= 100   # both verdicts with a_0 < 0
    np.testing.assert_array_equal(got[clear], want[clear])
