"""Where a traced branch is split into valid runs, the runs' ends are true boundary points (issue 31).

The Hurwitz plane traces ``H_{n-1} = 0`` by continuation and keeps the runs where the pair that equation
puts on the axis is imaginary (:func:`shimmy_sym.stability.continuation.split_valid`); where the branch goes
on with a real pair ``±r`` it is no boundary.  Oracles at every point of every run, its two ends included:
the boundary residual ``H_{n-1} / max|a|^{n-1}`` of the coefficients evaluated afresh (``model.hurwitz``),
and the model's eigenvalues (numpy roots of the characteristic polynomial): one pair is ``±i omega``,
``omega > 0``.  A run keeping one point past its end fails the second.
"""
from __future__ import annotations

import numpy as np

import shimmy_sym as ss

#: yaw_lateral with a negative lateral damping factor f: the oscillatory branch crosses the divergent line
#: e = -3 (the pair meets at 0 and goes on real), so it is split there (found by a random search over f < 0)
FIXED = dict(c_y=3.6, beta=0.26, k=0.95, kappa=1.7, c_psi=2.5, f=-1.97)
BOX = dict(x=("e", -5.0, 5.0), y=("V", 0.05, 30.0))


def test_split_runs_end_on_the_boundary_with_an_imaginary_pair():
    m = ss.model("yaw_lateral")
    curves = ss.trace(m, **BOX, **FIXED)
    osc = [b for b in curves if b.kind == "oscillatory"]
    assert osc
    inside_ends = 0
    for b in osc:
        for j in range(len(b.x)):
            on_edge = b.x[j] in (-5.0, 5.0) or b.y[j] in (0.05, 30.0)
            inside_ends += j in (0, len(b.x) - 1) and not on_edge
        a = m.coefficients(e=b.x, V=b.y, **FIXED)
        H = m.hurwitz(e=b.x, V=b.y, **FIXED)
        scale = np.abs(a).max(axis=-1)
        assert np.max(np.abs(H[:, 3]) / scale ** 4) <= 1e-10      # on H_{n-1} = 0
        roots = m.eigenvalues(e=b.x, V=b.y, **FIXED)
        # the pair on the axis, seen from the roots alone: some root has Re ~ 0 and Im clearly away from 0
        # (not compared with b.omega: its ratio a_n H_{n-3} / H_{n-2} loses digits where both minors are
        # small, 1.4e-5 relative at e = 0.01 here)
        on_axis = (np.abs(roots.real) < 1e-7 * np.maximum(1.0, np.abs(roots))) & (np.abs(roots.imag) > 1e-6)
        assert np.all(on_axis.any(axis=-1)), np.nonzero(~on_axis.any(axis=-1))[0]
    assert inside_ends >= 1          # a run ends inside the box: the split is exercised
