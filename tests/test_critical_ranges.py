"""critical_speed on points with two ranges of instability: ``speed`` is the lowest onset (issue 31).

Oracle independent of the crossing conditions and of the Hurwitz verdict: the model's eigenvalues (numpy
roots of the characteristic polynomial), scanned on a fine speed grid and bisected on the sign of the
largest real part.  The points (yaw_lateral, found by a random search) are stable at the lowest speed and
unstable in two separate speed intervals, the second reaching the top of the range or not, so the onset
that supplies ``speed`` is not the only one (the NaN / infinity conventions at the range ends are not used).
"""
from __future__ import annotations

import numpy as np
import pytest

import shimmy_sym as ss

V_RANGE = (0.05, 30.0)
POINTS = [dict(c_y=3.399, beta=0.317, k=0.123, kappa=0.353, c_psi=0.898, f=0.021, e=1.907),
          dict(c_y=0.597, beta=0.513, k=0.172, kappa=0.266, c_psi=1.064, f=-0.265, e=4.46),
          dict(c_y=2.606, beta=0.412, k=0.418, kappa=0.393, c_psi=0.587, f=-0.425, e=3.684)]


def _eigen_changes(m, lo, hi, p, n=3001):
    """Speeds where the largest real part of the eigenvalues changes sign (grid scan + 60 bisections)."""
    def unstable(V):
        return m.eigenvalues(V=V, **p).real.max(axis=-1) > 0

    grid = np.linspace(lo, hi, n)
    u = unstable(grid)
    out = []
    for j in np.nonzero(u[1:] != u[:-1])[0]:
        a, b = grid[j], grid[j + 1]
        for _ in range(60):
            c = 0.5 * (a + b)
            a, b = (c, b) if unstable(np.array([c]))[0] == u[j] else (a, c)
        out.append(0.5 * (a + b))
    return bool(u[0]), bool(u[-1]), np.array(out)


@pytest.fixture(scope="module")
def yaw_lateral():
    return ss.model("yaw_lateral")


def test_speed_is_the_lowest_of_several_onsets(yaw_lateral):
    m = yaw_lateral
    cols = {k: np.array([p[k] for p in POINTS]) for k in POINTS[0]}
    cs = ss.critical_speed(m, V=V_RANGE, **cols)
    for i, p in enumerate(POINTS):
        low_unstable, high_unstable, changes = _eigen_changes(m, *V_RANGE, p)
        assert not low_unstable and len(changes) >= 3           # stable at the bottom, two unstable ranges
        onsets = changes[0::2]
        assert cs.stable_at_low[i]
        assert abs(cs.speed[i] - onsets.min()) < 1e-9 * onsets.min(), (i, cs.speed[i], onsets)
        # every range: its ends are the eigenvalue sign changes (and the top of the range if unstable there)
        ends = np.concatenate([changes, [V_RANGE[1]] if high_unstable else []]).reshape(-1, 2)
        assert cs.ranges[i].shape == ends.shape
        np.testing.assert_allclose(cs.ranges[i], ends, rtol=1e-9)


def test_sensitivity_equals_central_differences_at_scattered_points(yaw_lateral):
    """dV_crit/dp at points of different critical speeds (and either crossing condition where present)
    against central differences of critical_speed itself; h = 1e-6 relative: truncation O(h^2), rounding
    ~1e-14/h of the refined speeds, so 1e-6 relative (plus 1e-7 absolute for derivatives near zero)."""
    m = yaw_lateral
    rng = np.random.default_rng(31)
    n = 8
    point = dict(c_y=rng.uniform(0.5, 4.0, n), beta=rng.uniform(0.0, 0.5, n), k=rng.uniform(0.05, 0.4, n),
                 kappa=rng.uniform(0.0, 1.0, n), c_psi=rng.uniform(0.0, 1.0, n), f=rng.uniform(-0.3, 0.8, n),
                 e=rng.uniform(0.5, 4.0, n))
    s = ss.sensitivity(m, V=V_RANGE, **point)
    cs = ss.critical_speed(m, V=V_RANGE, **point)
    ok = cs.stable_at_low & np.isfinite(cs.speed)              # an onset inside the range
    np.testing.assert_array_equal(s["V_crit"][ok], cs.speed[ok])
    assert ok.sum() >= 5
    speeds = np.sort(s["V_crit"][ok])
    assert np.all(np.diff(speeds) > 0.01 * speeds[:-1]) and speeds[-1] > 1.5 * speeds[0]   # scattered speeds
    for name in point:
        h = 1e-6 * np.maximum(1.0, np.abs(point[name]))
        up = ss.critical_speed(m, V=V_RANGE, **{**point, name: point[name] + h}).speed
        down = ss.critical_speed(m, V=V_RANGE, **{**point, name: point[name] - h}).speed
        fd = (up - down) / (2 * h)
        np.testing.assert_allclose(s[name][ok], fd[ok], rtol=1e-6, atol=1e-7, err_msg=name)
