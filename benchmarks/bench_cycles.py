"""make bench: branches of limit cycles (issue 16), pseudo-arclength continuation vs today's method, one run.

1. Fig. 6.26 left (brush tyre alpha_sl = 0.3, V = 6.66, e = 0, kappa* = 0), k = 0.03 ... 0.27:
   today's 31-level harmonic balance (ss.limit_cycles per level) + natural continuation (continue_orbits,
   one shooting per level) vs ss.continue_cycles (the whole branch from the Hopf point, Floquet multipliers
   included).  Accuracy: the branch against periodic_orbit (CVODES 1e-12/1e-11, as the natural continuation)
   at six of its points, and the branch interpolated to the natural-continuation levels.
2. Fig. 6.26 middle (+ dry friction K = 0.001): continue_cycles from k = 0.03 through the fold back to
   k = 0.03 (unstable cycle) vs 31-level harmonic balance (natural continuation stops at the fold: timed too).
"""
from __future__ import annotations

import time

import numpy as np

import shimmy_sym as ss
from shimmy_sym import nonlinear as nl
from shimmy_sym.nonlinear.periodic import continue_orbits, periodic_orbit

BASE = dict(V=6.66, e=0.0, kappa=0.0, alpha_sl=0.3)


def _timed(f):
    t0 = time.perf_counter()
    out = f()
    return out, time.perf_counter() - t0


def main():
    m = ss.model("trailing_wheel")
    nl.continue_cycles(m, ("k", 0.03, 0.32), max_steps=1, **BASE)          # warm-up: casadi functions built
    ks = np.linspace(0.27, 0.03, 31)
    hb, t_hb = _timed(lambda: [nl.limit_cycles(m, k=float(k), **BASE) for k in ks])
    orbs, t_nat = _timed(lambda: continue_orbits(m, "k", ks, **BASE))
    nl.continue_cycles(m, ("k", 0.03, 0.32), max_steps=1, rtol=1e-9, **BASE)
    branch, t_arc = _timed(lambda: nl.continue_cycles(m, ("k", 0.03, 0.32), **BASE))
    loose, t_loose = _timed(lambda: nl.continue_cycles(m, ("k", 0.03, 0.32), rtol=1e-9, **BASE))
    print("Fig. 6.26 left: limit amplitude vs damping, k = 0.27 ... 0.03")
    print(f"  today: harmonic balance 31 levels      {t_hb:7.2f} s")
    print(f"  today: natural continuation {len(orbs)} levels  {t_nat:7.2f} s   (sum {t_hb + t_nat:.2f} s)")
    print(f"  continue_cycles, rtol 1e-11 as periodic_orbit ({len(branch)} points, Hopf to "
          f"{branch.status.split(' (')[0]})  {t_arc:7.2f} s   "
          f"ratio natural/arclength {t_nat / t_arc:.1f}x, (HB + natural)/arclength {(t_hb + t_nat) / t_arc:.1f}x")
    print(f"  continue_cycles, rtol 1e-9 ({len(loose)} points)  {t_loose:7.2f} s   "
          f"ratio natural/arclength {t_nat / t_loose:.1f}x")

    def error(b):
        err = []
        for i in np.linspace(1, len(b) - 1, 6).astype(int):
            o = periodic_orbit(m, guess={"psi_amplitude": b.amplitude[i], "omega": b.omega[i]},
                               **{**BASE, "k": float(b.parameter[i])})
            ref = abs(o.x0[0])           # its psi(0) (the sampled psi_amplitude is 1e-4 low: 201 samples a period)
            err.append(abs(b.amplitude[i] - ref) / ref)
        return err
    err, err_loose = error(branch), error(loose)
    order = np.argsort(branch.parameter)
    interp = np.interp([o.value for o in orbs], branch.parameter[order], branch.amplitude[order])
    d_interp = np.max(np.abs(interp - [o.psi_amplitude for o in orbs]) / [o.psi_amplitude for o in orbs])
    d_hb = max(abs(o.psi_amplitude - h[-1].psi_amplitude) / o.psi_amplitude for o, h in zip(orbs, hb) if h)
    print(f"  accuracy vs periodic_orbit at 6 points, max rel. amplitude error: rtol 1e-11 {max(err):.1e}; rtol 1e-9 "
          f"{max(err_loose):.1e} (first point psi_o = 0.002 {err_loose[0]:.1e}, others <= {max(err_loose[1:]):.1e})")
    print(f"  accuracy: "
          f"branch interpolated to the {len(orbs)} levels vs natural continuation {d_interp:.1e}; "
          f"harmonic balance vs natural continuation up to {d_hb:.3f}")
    if "--quick" in __import__("sys").argv:
        return
    fric = dict(BASE, K=0.001)
    hbf, t_hbf = _timed(lambda: [nl.limit_cycles(m, k=float(k), **fric) for k in ks])
    natf, t_natf = _timed(lambda: continue_orbits(m, "k", ks[::-1], **fric))
    bf, t_bf = _timed(lambda: nl.continue_cycles(m, ("k", 0.03, 0.32), start=0.03, **fric))
    fold = bf.folds[0] if bf.folds else None
    hb_fold = nl.harmonic_balance_folds(m, ("k", 0.1, 0.2), n=11, **fric)
    print("Fig. 6.26 middle (+ dry friction K = 0.001), through the fold")
    print(f"  today: harmonic balance 31 levels      {t_hbf:7.2f} s")
    print(f"  today: natural continuation            {t_natf:7.2f} s   ({len(natf)} levels, up to k = "
          f"{natf[-1].value if natf else float('nan'):.3f}: stops at the fold)")
    print(f"  continue_cycles through the fold ({len(bf)} points)  {t_bf:7.2f} s   "
          f"ratio (HB + natural)/arclength {(t_hbf + t_natf) / t_bf:.1f}x")
    if fold is not None and hb_fold:
        print(f"  fold: continuation k = {fold.parameter:.5f}, psi_o = {fold.amplitude:.5f}; harmonic balance "
              f"k = {hb_fold[0][0]:.5f}, psi_o = {hb_fold[0][1]:.5f}")


if __name__ == "__main__":
    main()
