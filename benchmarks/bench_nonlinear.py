"""make bench: non-linear shimmy (Sec. 6.5), measured in one run.

1. Simulation of 200 shimmy cycles of the trailing wheel with the brush tyre and viscous damping
   (V = 6.66, e = 0, k = 0.1, alpha_sl = 0.3; path frequency ~0.06): casadi CVODES integrator (the
   function of shimmy_sym.nonlinear.periodic, compiled expression graph) vs scipy solve_ivp (LSODA, the right-hand
   side of shimmy_sym.nonlinear.simulate: shimmy_sym.nonlinear.simulation.right_hand_side), both rtol 1e-10 /
   atol 1e-12, final state only; the two final states are compared.
2. The limit-amplitude-vs-damping curve of Fig. 6.26 (left, 31 levels k = 0.03 ... 0.27): harmonic balance
   (ss.limit_cycles per level) vs periodic-orbit continuation (shooting + Floquet, continue_orbits), with
   the largest relative difference of their amplitudes.
"""
from __future__ import annotations

import math
import time

import casadi as ca
import numpy as np

import shimmy_sym as ss
from shimmy_sym import nonlinear as nl
from shimmy_sym.nonlinear.periodic import continue_orbits, ode, parameter_vector
from shimmy_sym.nonlinear.simulation import right_hand_side

P = dict(V=6.66, e=0.0, kappa=0.0, k=0.1, alpha_sl=0.3)


def main():
    m = ss.model("trailing_wheel")
    omega = nl.limit_cycles(m, **P)[0]["omega"]
    distance = 200 * 2 * math.pi / omega
    x0 = np.array([0.05, 0.0, 0.0])
    p, asl, K, d, ch = nl.split_parameters(m, P)
    # casadi: an integrator with the benchmark's tolerances
    par = parameter_vector(m, p, asl, K, 1e-3)
    x, q, rhs = ode("nonlinear", ch, False)                     # the equations of shimmy_sym.nonlinear.periodic
    flow_bench = ca.integrator("bench", "cvodes", {"x": x, "p": q, "ode": rhs}, 0.0, 1.0,
                               {"abstol": 1e-12, "reltol": 1e-10, "max_num_steps": 10 ** 7})
    flow_bench(x0=x0, p=np.concatenate([[1.0], par]))           # warm-up
    t0 = time.perf_counter()
    xc = np.array(flow_bench(x0=x0, p=np.concatenate([[distance], par]))["xf"]).ravel()
    t_casadi = time.perf_counter() - t0
    from scipy.integrate import solve_ivp
    rhs = right_hand_side(m, **P)                                 # the equations of shimmy_sym.nonlinear.simulate
    t0 = time.perf_counter()
    sol = solve_ivp(rhs, (0.0, distance), x0, method="LSODA", rtol=1e-10, atol=1e-12)
    t_scipy = time.perf_counter() - t0
    xs = sol.y[:, -1]
    print(f"Simulation of 200 shimmy cycles (distance {distance:.0f} a, Fig. 6.26 configuration, k = 0.1)")
    print(f"  casadi CVODES   {t_casadi * 1e3:9.1f} ms")
    print(f"  scipy LSODA     {t_scipy * 1e3:9.1f} ms   (ratio scipy/casadi {t_scipy / t_casadi:.1f}x)")
    print(f"  final states differ by {np.max(np.abs(xc - xs)):.2e} (psi amplitude ~{nl.limit_cycles(m, **P)[0]['psi_amplitude']:.3f})")
    ks = np.linspace(0.27, 0.03, 31)
    base = {k: v for k, v in P.items() if k != "k"}
    t0 = time.perf_counter()
    hb = [nl.limit_cycles(m, k=float(k), **base) for k in ks]
    t_hb = time.perf_counter() - t0
    t0 = time.perf_counter()
    orbs = continue_orbits(m, "k", ks, **base)
    t_cont = time.perf_counter() - t0
    diffs = [abs(o["psi_amplitude"] - h[0]["psi_amplitude"]) / o["psi_amplitude"] for o, h in zip(orbs, hb) if h]
    print(f"Limit amplitude vs damping, {len(ks)} levels k = 0.27 ... 0.03")
    print(f"  harmonic balance  {t_hb:7.2f} s")
    print(f"  continuation      {t_cont:7.2f} s  ({len(orbs)} orbits, Floquet multipliers included; "
          f"ratio {t_cont / t_hb:.1f}x)")
    print(f"  amplitude difference continuation vs harmonic balance: {min(diffs):.4f} (near the Hopf point) ... "
          f"{max(diffs):.3f} (k = {ks[len(diffs) - 1]:.2f})")


if __name__ == "__main__":
    main()
