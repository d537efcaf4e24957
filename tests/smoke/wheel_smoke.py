"""Smoke script for an installed wheel, run from a folder outside the repository (tests/test_wheel.py).

Builds a model of each kind, evaluates is_stable, traces a boundary, writes a chart PNG, counts Von Schlippe
roots, finds limit cycles and builds a small user model; prints one line per step.
"""
import os
from pathlib import Path

import numpy as np

import shimmy_sym as ss

here = Path.cwd()
assert "site-packages" in ss.__file__, f"not the installed package: {ss.__file__}"
print("package:", Path(ss.__file__).parent)

tw = ss.model("trailing_wheel")
print("trailing_wheel is_stable(e=0.5, V=5):", bool(tw.is_stable(e=0.5, V=5.0)))
print("single_point is_stable(e=0.5, V=5):", bool(ss.model("trailing_wheel", tyre="single_point").is_stable(e=0.5, V=5.0)))
yl = ss.model("yaw_lateral")
print("yaw_lateral is_stable(V=9, e=0.5, ...):", bool(yl.is_stable(V=9.0, e=0.5, c_y=2, beta=0.2, k=0.25, kappa=1.0)))
rw = ss.model("rigid_wheel")
print("rigid_wheel hurwitz:", np.round(rw.hurwitz(I_star=1, m_B=1, e=0.1, V=1, c_y=1), 6).tolist())

curves = ss.trace(yl, x=("e", -1, 5), y=("V", 0.2, 30), beta=0.2, c_y=2, k=0.25, kappa=1.0)
speeds = sorted(float(v) for b in curves if b.kind == "oscillatory" for v in b.crossings("e", 0.5))
print("Table 6.1 crossings at e = 0.5:", [round(v, 3) for v in speeds])
assert [round(v, 2) for v in speeds] == [1.22, 4.43, 9.61, 28.46], speeds

import matplotlib
matplotlib.use("Agg")
ax = ss.stability_chart(tw, x=("V", 0.05, 20), y=("e", -1, 5), k=0.1)
ax.figure.savefig(here / "chart.png")
print("chart:", (here / "chart.png").stat().st_size, "bytes")

vs = ss.model("trailing_wheel", tyre="von_schlippe")
print("Von Schlippe unstable roots (e = -1, 0.5, 3; V = 5):", vs.unstable_count(e=np.array([-1.0, 0.5, 3.0]), V=5.0).tolist())

cycles = ss.limit_cycles(tw, V=6.66, e=0.0, k=0.15, alpha_sl=0.3)
print("limit cycles (brush, k = 0.15):", [(round(c["psi_amplitude"], 4), bool(c["stable"])) for c in cycles])

import sympy as sp
from shimmy_sym.symbolic import define as D
psi = D.state("psi")
I, k, c, V = D.parameter("I", default=1.0, domain="positive"), D.parameter("k", default=0.1), \
    D.parameter("c", default=1.0), D.parameter("V", domain="positive")
t = D.TIME
eq = sp.Eq(I * psi.diff(t, 2) + k * V * psi.diff(t) + c * psi, 0)
user = D.build(D.define_model("smoke_oscillator", [("E1", eq)], [psi], [I, k, c, V]))
print("user model is_stable(k=0.1, V=1), (k=-0.1):", bool(user.is_stable(V=1.0)), bool(user.is_stable(k=-0.1, V=1.0)))
assert bool(user.is_stable(V=1.0)) and not bool(user.is_stable(k=-0.1, V=1.0))
print("cache:", os.environ.get("SHIMMY_SYM_CACHE"))
print("wheel smoke test: OK")
