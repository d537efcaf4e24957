"""Quick-tier fold of cycles (issue 31): the continuation's fold test signals the fold harmonic balance predicts.

Fig. 6.26 middle (brush tyre, dry friction K = 0.001, V = 6.66, e = 0): the large stable cycle and the unstable
(separatrix) cycle merge at a fold in k.  Oracles independent of the shooting continuation:

* harmonic balance (describing functions, (6.84)-(6.91)): its fold ``H_2 = dH_2/dpsi_o = 0`` at
  k = 0.14559, psi_o = 0.03224; the continuation's fold lies 0.7 % and 0.9 % from it (measured in the slow
  tests/test_cycles.py::test_fold_of_cycles_vs_harmonic_balance_fold on the whole branch, epsilon = 1e-4), so
  2 % and 3 % are asserted, as there;
* Floquet theory: at a fold of cycles a second multiplier is 1 (besides the trivial one), and the stability
  changes there.

Kept quick by a short range next to the fold and integrator tolerance 1e-8 (the fold moves by 1e-5 relative
against the default 1e-11: measured).
"""
from __future__ import annotations

import numpy as np
import pytest

import shimmy_sym as ss
from shimmy_sym import nonlinear as nl

TW = ss.model("trailing_wheel")
FIG_6_26 = dict(V=6.66, e=0.0, kappa=0.0, alpha_sl=0.3, K=0.001)   # alpha_sl: book/settings.py (chosen)


def test_fold_of_a_short_branch_is_the_harmonic_balance_fold():
    hb = nl.harmonic_balance_folds(TW, ("k", 0.144, 0.148), n=3, **FIG_6_26)
    assert len(hb) == 1
    b = nl.continue_cycles(TW, ("k", 0.1455, 0.147), start=0.1455, rtol=1e-8, step=0.5, max_step=1.0, max_steps=60,
                           **FIG_6_26)
    assert len(b.folds) == 1, (b.status, b.parameter)
    fold = b.folds[0]
    assert fold.parameter == pytest.approx(hb[0][0], rel=0.02)
    assert fold.amplitude == pytest.approx(hb[0][1], rel=0.03)
    assert np.sort(np.abs(fold.multipliers - 1))[1] < 1e-3            # a second multiplier at 1
    i = fold.index
    assert b.stable[i - 1] and not b.stable[i + 1]                     # stable large cycle -> separatrix
    # a turn in k: the fold is the branch's largest k (to the refinement's 1e-9 in arclength), and it goes back
    assert b.parameter.max() == pytest.approx(fold.parameter, rel=1e-5) and b.parameter[-1] < fold.parameter - 5e-4
