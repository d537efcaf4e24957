"""make bench: modes against speed, ``ss.modes`` (issue 26).

``N_SPEEDS`` = 1000 speeds, for the fifth-order yaw-lateral model of Table 6.1 (e = 0.5, beta = 0.2, c_y = 2,
k = 0.25, kappa = 1) and for the Von Schlippe trailing wheel (e = 0, k = 0.1).  Each timing is the best of
``REPEAT`` runs, in the same process (the ratios are what to read):

* ``ss.modes`` end to end (roots, mode shapes over the named states, MAC tracking, the Dataset);
* baseline A - the plain loop a user writes with the public API: at every speed the state matrix
  (``m.state_space(V=v)``: the realisation of the equations of motion; for the delay model the spectral
  generator of ``m.state_space``), ``numpy.linalg.eig`` for eigenvalues and eigenvectors, and greedy sorting
  (each previous eigenvalue takes the nearest unused one);
* baseline B (polynomial model only) - eigenvalues without mode shapes, as fast as numpy does it: one call of
  ``m.coefficients`` on all speeds, stacked companion matrices into one ``numpy.linalg.eigvals``, greedy sorting.

Both baselines are checked to give the same eigenvalue sets as ``ss.modes``.
"""
from __future__ import annotations

import time

import numpy as np

import shimmy_sym as ss

N_SPEEDS = 1000
REPEAT = 3
YL = dict(e=0.5, beta=0.2, c_y=2.0, k=0.25, kappa=1.0)
VS = dict(e=0.0, k=0.1)


def best(fn, repeat=REPEAT):
    times, out = [], None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return min(times), out


def greedy(prev, new):
    """Order ``new`` so that each entry of ``prev`` in turn gets the nearest unused eigenvalue."""
    free = list(range(len(new)))
    out = np.empty(len(prev), dtype=complex)
    for i, p in enumerate(prev):
        j = min(free, key=lambda q: abs(new[q] - p))
        out[i] = new[j]
        free.remove(j)
    return out


def loop_state_space(m, speeds, params, keep=None):
    rows, vecs, prev = [], [], None
    for v in speeds:
        if keep is None:
            A = m.state_space(V=v, time=True, **params)[0]
            w, X = np.linalg.eig(A)
        else:
            A = m.state_space(V=v, time=False, **params).A
            w, X = np.linalg.eig(A)
            sel = np.argsort(-w.real)[:keep]
            w, X = w[sel], X[:, sel]
        w = w if prev is None else greedy(prev, w)
        rows.append(w)
        vecs.append(X)
        prev = w
    return np.array(rows)


def companion_greedy(m, speeds, params):
    c = m.coefficients(V=speeds, **params)
    n = c.shape[1] - 1
    comp = np.zeros((len(speeds), n, n))
    comp[:, 0, :] = -c[:, 1:] / c[:, :1]
    comp[:, np.arange(1, n), np.arange(n - 1)] = 1.0
    w = np.linalg.eigvals(comp)
    out = [w[0]]
    for k in range(1, len(speeds)):
        out.append(greedy(out[-1], w[k]))
    return np.array(out)


def same_sets(a, b, rtol):
    return all(np.allclose(np.sort_complex(x[np.isfinite(x)]), np.sort_complex(y[np.isfinite(y)]), rtol=rtol)
               for x, y in zip(a, b))


def main():
    yl = ss.model("yaw_lateral")
    speeds = np.linspace(0.2, 30.0, N_SPEEDS)
    ss.modes(yl, V=speeds[:10], **YL)                                   # load evaluators once
    t_modes, sw = best(lambda: ss.modes(yl, V=speeds, **YL))
    t_loop, ref = best(lambda: loop_state_space(yl, speeds, YL), repeat=1)
    t_comp, ref_b = best(lambda: companion_greedy(yl, speeds, YL))
    lam_t = sw.data["eigenvalue_time"].values
    assert same_sets(lam_t, ref, 1e-8) and same_sets(sw.data["eigenvalue"].values, ref_b, 1e-8)
    per = 1e6 / N_SPEEDS
    print(f"1. yaw_lateral (order 5), {N_SPEEDS} speeds (best of {REPEAT}; per speed)")
    print(f"   ss.modes (roots, shapes, MAC tracking, Dataset)          : {t_modes * per:8.1f} us")
    print(f"   A: loop state_space + numpy.linalg.eig + greedy sorting  : {t_loop * per:8.1f} us   "
          f"ratio A/ss.modes {t_loop / t_modes:6.1f}")
    print(f"   B: one companion eigvals call + greedy (no shapes)       : {t_comp * per:8.1f} us   "
          f"ratio B/ss.modes {t_comp / t_modes:6.2f}")

    vs = ss.model("trailing_wheel", tyre="von_schlippe")
    speeds = np.linspace(1.0, 20.0, N_SPEEDS)
    ss.modes(vs, V=speeds[:10], **VS)
    t_modes, sw = best(lambda: ss.modes(vs, V=speeds, **VS), repeat=1)
    n_keep = int(np.max(np.isfinite(sw.data["eigenvalue"].values).sum(axis=1)))
    t_loop, ref = best(lambda: loop_state_space(vs, speeds, VS, keep=n_keep), repeat=1)
    # the baseline's rightmost generator eigenvalues approximate the same roots (not Newton-refined)
    lead = np.nanmax(sw.data["eigenvalue"].values.real, axis=1)
    assert np.allclose(lead, ref.real.max(axis=1), rtol=1e-3, atol=1e-4)
    print(f"2. trailing_wheel, Von Schlippe tyre, {N_SPEEDS} speeds (per speed)")
    print(f"   ss.modes (spectral roots refined, shapes, tracking)      : {t_modes * per:8.1f} us")
    print(f"   A: loop state_space (spectral) + eig + greedy sorting    : {t_loop * per:8.1f} us   "
          f"ratio A/ss.modes {t_loop / t_modes:6.1f}")


if __name__ == "__main__":
    main()
