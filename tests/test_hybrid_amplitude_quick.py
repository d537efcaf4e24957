"""Quick-tier amplitude of a hybrid (event) shooting cycle against the event simulation (issue 31).

k = 0.1, K = 0.001 (Fig. 6.26 middle, exact dry friction): the cycle continue_cycles(method="hybrid") reports
(amplitude, period) is compared with :func:`simulate` (friction="event", scipy event integration) started on
the cycle's section point and run over two periods: the simulated motion is settled there (it repeats, the
second period's half peak-to-peak equals the first's), and its half peak-to-peak yaw angle, measured on the
samples, is the amplitude the branch must report.  Samples 0.005 a_o apart on a period of ~92 a_o: the sampled
peak is low by < (2 pi 0.005 / 92)^2 / 2 ~ 6e-8 relative, so 1e-5 (the map's integrator tolerance) is asserted.
The slow tests/test_cycles_hybrid.py::test_hybrid_cycle_is_the_settled_event_simulation settles from outside
the cycle over 1500 a_o.
"""
from __future__ import annotations

import numpy as np
import pytest

import shimmy_sym as ss
from shimmy_sym import nonlinear as nl

TW = ss.model("trailing_wheel")
FRICTION = dict(V=6.66, e=0.0, kappa=0.0, alpha_sl=0.3, K=0.001)  # alpha_sl, K chosen (book/sec_6_5.py)


def test_hybrid_amplitude_is_the_event_simulations_half_peak_to_peak():
    b = nl.continue_cycles(TW, ("k", 0.1, 0.2), start=0.1, method="hybrid", max_steps=1, **FRICTION)
    T = float(b.period[0])
    y = np.asarray(b.section[0], float)
    tr = nl.simulate(TW, 0.0, 2 * T, dpsi0=float(y[0]), alpha0=float(y[1]), n_out=int(2 * T / 0.005) + 1,
                     k=0.1, **FRICTION)
    first, second = tr.s <= T, tr.s >= T
    half = [0.5 * np.ptp(tr.psi[sel]) for sel in (first, second)]
    assert half[1] == pytest.approx(half[0], rel=1e-5)                 # settled: the motion repeats
    assert b.amplitude[0] == pytest.approx(half[1], rel=1e-5)
    assert 0.02 < b.amplitude[0] < 0.2                                 # a finite cycle, not the trivial solution
