"""The default collocation degree delivers its digits at the edge of the box (issue 31, spectral node count).

``nodes_for`` chooses N from the root bound R and the delay interval L (Chebyshev resolution of
``e^{p theta}``, ``|p| <= R``, over a length L: about ``|p| L / 2`` nodes plus a margin; its docstring promises
"several digits at the edge of the disc").  The roots hardest to resolve are the ones far out in the box
``Re p >= re_min``, and how far out they lie grows with the delay and with ``-re_min``.  So the checks run at
several delays and radii, on the unrefined matrix eigenvalues, against references that never see the matrix:

* the scalar DDE ``x' = -b0 x - b1 x(t - tau)``: its characteristic roots are
  ``p = W_k(-b1 tau e^{b0 tau}) / tau - b0`` (Lambert W, scipy, every branch k), Newton-polished on the
  quasi-polynomial ``p + b0 + b1 e^{-tau p}``;
* the Von Schlippe trailing wheel at contact lengths up to 3 a_o: the roots of
  :meth:`DelayModel.rightmost_roots` (vectorised Newton on F from a grid of starts, no matrix).

Asserted: 6 significant digits (the "several"; measured 1e-12 or better at the default N).  A node count
that ignores the delay (``R`` for ``R L``) or halves the Chebyshev degree fails at the long delays.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.special import lambertw

import shimmy_sym as ss
from shimmy_sym.numeric import spectral

DIGITS = 1e-6


def _lambert_roots(b0, b1, tau, re_min):
    """Roots of p + b0 + b1 e^{-tau p} with Re p >= re_min, Im p >= 0 (Lambert W branches, Newton-polished)."""
    out = []
    for k in range(-400, 401):
        p = complex(lambertw(-b1 * tau * math.exp(b0 * tau), k)) / tau - b0
        for _ in range(3):
            p -= (p + b0 + b1 * np.exp(-tau * p)) / (1.0 - tau * b1 * np.exp(-tau * p))
        assert abs(p + b0 + b1 * np.exp(-tau * p)) <= 1e-9 * max(1.0, abs(p))
        if p.real >= re_min and p.imag >= -1e-12:
            out.append(p)
    return np.array(out)


@pytest.mark.parametrize("tau, re_min", [(0.5, -5.0), (2.0, -0.5), (2.0, -1.5), (6.0, -0.3), (6.0, -0.5)])
def test_default_nodes_resolve_the_lambert_roots_at_the_box_edge(tau, re_min):
    b0, b1 = 0.3, 1.5
    c = np.array([[[b0, 1.0], [b1, 0.0]]])          # Q = (b0 + p) + b1 E
    ev, n_nodes, R = spectral.spectral_eigenvalues(c, np.array([tau]), 0, re_min=re_min)
    ref = _lambert_roots(b0, b1, tau, re_min)
    assert len(ref) >= 2                              # the box holds roots beyond the rightmost pair
    assert np.abs(ref).max() > 0.2 * R[0]             # ... out towards its edge
    err = [np.min(np.abs(ev[0] - r)) / abs(r) for r in ref]
    assert max(err) < DIGITS, (n_nodes, R[0], np.abs(ref[np.argmax(err)]), max(err))


@pytest.fixture(scope="module")
def von_schlippe():
    return ss.model("trailing_wheel", tyre="von_schlippe")


@pytest.mark.parametrize("a, re_min", [(0.5, -2.0), (1.5, -1.0), (1.5, -2.0), (3.0, -0.6), (3.0, -1.0)])
def test_default_nodes_resolve_the_trailing_wheel_roots_at_the_box_edge(von_schlippe, a, re_min):
    kw = dict(V=0.4, e=1.0, k=0.1, a=a)
    ref = von_schlippe.rightmost_roots(re_min=re_min, **kw)
    ref = ref[ref.real > re_min + 0.02]               # clear of the box edge (a root on it may fall either side)
    res = von_schlippe.spectral(re_min=re_min, **kw)
    assert len(ref) >= 2
    err = [np.min(np.abs(res.eigenvalues - r)) / max(1.0, abs(r)) for r in ref]
    assert max(err) < DIGITS, (res.n_nodes, res.root_bound, max(err))
    # the batched path (sweeps' spectral abscissa) chooses its N the same way
    batch = von_schlippe.rightmost_batch(re_min=re_min, n_roots=32, **kw)
    for r in ref:
        assert np.min(np.abs(batch - r)) < 1e-9 * max(1.0, abs(r))
