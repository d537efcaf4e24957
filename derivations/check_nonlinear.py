"""Non-linear shimmy, Sec. 6.5: describing functions and the harmonic-balance equations, derived.

* (6.85)-(6.87): first harmonic of the dry-friction moment with play 2 delta on psi = psi_o sin(theta):
  the friction element is dragged only after the wheel has crossed the clearance, so the moment is
  +K on the rising part from psi = -psi_o + 2 delta to psi_o and -K on the falling part;
* (6.84) for the brush tyre (Pacejka ch. 3, parabolic pressure; docs/nonlinear.md) in closed form for alpha'_o <= alpha_sl, compared
  with the numeric shimmy_sym.nonlinear.describing_tyre; its slope at zero amplitude (the text says zero);
* (6.88)-(6.91): the equivalent linear system is the pipeline's (6.13) with e + t -> C*, c_psi -> c*,
  k -> k* (derived, not typed), its H_2 = 0 form (6.89), the frequency (6.90) and the ratio (6.91) from
  the lag (6.11).
"""
from __future__ import annotations

import sympy as sp

from shimmy_sym.symbolic.pipeline import derive

from derivations._common import Check, equal, print_table

SCRIPT = "derivations/check_nonlinear.py"


def friction_harmonics():
    """(k* omega psi_o, c* psi_o): cos and sin coefficients of the friction moment with play."""
    th, K, psi0, d = sp.symbols("theta K psi_o delta", positive=True)
    th1 = sp.asin(2 * d / psi0 - 1)          # contact regained on the rising part: psi = -psi_o + 2 delta
    # rising part theta in (th1, pi/2): +K; falling part (pi - th1 ... ) mirrors it (half-wave symmetry)
    b = 2 * sp.integrate(K * sp.cos(th), (th, th1, sp.pi / 2)) / sp.pi
    a = 2 * sp.integrate(K * sp.sin(th), (th, th1, sp.pi / 2)) / sp.pi
    return sp.simplify(b), sp.simplify(a), (K, psi0, d)


def brush_describing():
    """Closed-form C* = e N_F + t N_M for alpha'_o <= alpha_sl (r = alpha'_o / alpha_sl)."""
    tau, r = sp.symbols("tau r", positive=True)
    s = sp.sin(tau)
    NF = 4 / sp.pi * sp.integrate(s * s * (1 - r * s + r**2 * s**2 / 3), (tau, 0, sp.pi / 2))
    NM = 4 / sp.pi * sp.integrate(s * s * (1 - r * s)**3, (tau, 0, sp.pi / 2))
    return sp.expand(NF), sp.expand(NM), r


def main():
    checks = []
    b, a, (K, psi0, d) = friction_harmonics()
    omega = sp.Symbol("omega", positive=True)
    k_printed = 4 * K / (sp.pi * omega * psi0) * (1 - d / psi0)                          # (6.86)
    c_printed = 4 * K / (sp.pi * psi0) * sp.sqrt(d / psi0 * (1 - d / psi0))                 # (6.87)
    checks.append(Check("(6.86)", equal(b / (omega * psi0), k_printed),
                        "k* = first cos-harmonic / (omega psi_o) of the friction moment with play (psi_o > delta)"))
    checks.append(Check("(6.85)", equal((b / (omega * psi0)).subs(d, 0), 4 * K / (sp.pi * omega * psi0)),
                        "k* of dry friction without play (delta = 0)"))
    ok87 = all(abs(float((a / psi0 - c_printed).subs({K: 1, psi0: 1, d: dv}))) < 1e-12 for dv in (0.1, 0.3, 0.5, 0.8))
    checks.append(Check("(6.87)", ok87 and equal(sp.simplify((a / psi0)**2 - c_printed**2), 0),
                        "c* = first sin-harmonic / psi_o (equal as squares symbolically, and numerically at "
                        "delta/psi_o = 0.1, 0.3, 0.5, 0.8)"))
    NF, NM, r = brush_describing()
    from shimmy_sym.nonlinear import describing_tyre
    worst = 0.0
    for A in (0.01, 0.05, 0.1, 0.149):
        num = describing_tyre(A, 0.15, e=0.7, t=0.5)
        ex = float((0.7 * NF + 0.5 * NM).subs(r, A / 0.15))
        worst = max(worst, abs(num - ex))
    checks.append(Check("(6.84) brush tyre, alpha'_o <= alpha_sl", worst < 1e-13,
                        f"C* = e (1 - 8r/(3 pi) + r^2/4) + t (1 - 8r/pi + 9r^2/4 - 32r^3/(15 pi)), r = alpha'_o/"
                        f"alpha_sl, derived = {sp.factor(NF)}, {sp.factor(NM)}; numeric quadrature within {worst:.1e}"))
    e, t, asl = sp.symbols("e t alpha_sl", positive=True)
    slope = sp.diff(e * NF + t * NM, r).subs(r, 0) / asl
    smooth_slope = _smooth_slope()
    # the chapter does not say which characteristic it uses: the zero slope is checked for one analytic at zero
    # slip (what the text's "as expected" presumes); the brush law's slope is recorded as its own property
    checks.append(Check("text after (6.85): C* starts with zero slope (characteristics analytic at zero slip)",
                        smooth_slope,
                        "a property of the brush characteristic, not an erratum of the print: the zero slope holds "
                        "for force and moment laws analytic at zero slip (the smooth tanh law here); the brush law "
                        f"has an alpha|alpha| term, so its C* starts with slope {sp.simplify(slope)}",
                        printed="dC*/d alpha'_o = 0 at alpha'_o = 0",
                        derived=f"smooth: 0; brush: {sp.simplify(slope)}"))
    checks.append(Check("(6.84) smooth tyre: start value e + t, zero slope", smooth_slope,
                        "F = alpha_sl tanh(alpha'/alpha_sl), M = -t alpha'/(1 + u^2)^2: C* = e + t - O(alpha'_o^2)"))
    # (6.88)-(6.91) from the pipeline's (6.13)
    dm = derive("trailing_wheel")
    S = dm.definition.symbols
    Cs, cs, ks = sp.symbols("C_star c_star k_star", real=True)
    sub = {S["t"]: Cs - S["e"], S["c_psi"]: cs, S["k"]: ks, S["C_gyr"]: 0}
    a0, a1, a2, a3 = (sp.expand(c.xreplace(sub)) for c in dm.coefficients)
    V, sig, kap, ee, aa = S["V"], S["sigma"], S["kappa"], S["e"], S["a"]
    printed = [sig * V**2, V**2 + sig * (ks * V + kap), ks * V + kap + sig * cs + Cs * (ee - aa), Cs + cs]
    checks.append(Check("(6.88)", all(equal(x, y) for x, y in zip((a0, a1, a2, a3), printed)),
                        "equivalent linear system = (6.13) with e + t -> C*, c_psi -> c*, k -> k*"))
    H2 = sp.expand(dm.minors[1].xreplace(sub))
    p689 = (V**2 + sig * (ks * V + kap)) * (ks * V + kap + sig * cs + Cs * (ee - aa)) - sig * V**2 * (Cs + cs)
    checks.append(Check("(6.89)", equal(H2, p689),
                        "H_2 = 0 of the equivalent system: the limit-cycle condition"))
    w = sp.Symbol("omega_s", positive=True)
    poly = a0 * (sp.I * w)**3 + a1 * (sp.I * w)**2 + a2 * sp.I * w + a3
    real_part = sp.expand(poly).as_real_imag()[0]          # a3 - a1 w^2
    w2 = sp.solve(real_part, w**2)
    checks.append(Check("(6.90)", len(w2) == 1 and equal(w2[0], (Cs + cs) / (V**2 + sig * (ks * V + kap))),
                        "omega_s^2 = (C* + c*)/(V^2 + sigma (k* V + kappa*)) from the real part at p = i omega_s"))
    # (6.91): sigma d(alpha')/ds + alpha' = psi + (e - a) dpsi/ds (second equation of (6.11)) at p = i omega_s
    ratio = sp.Abs((1 + (ee - aa) * sp.I * w) / (1 + sig * sp.I * w))
    p691 = sp.sqrt((1 + (aa - ee)**2 * w**2) / (1 + sig**2 * w**2))
    checks.append(Check("(6.91)", equal(ratio**2, p691**2), "|alpha'_o/psi_o| from the lag of (6.11)"))
    title = "Sec. 6.5 non-linear shimmy: describing functions and harmonic balance (derivations/check_nonlinear.py)"
    return title, checks


def _smooth_slope() -> bool:
    """C*(A) of the smooth characteristic: value e + t at 0 and zero first derivative (series in A)."""
    A, tau, asl, e, t = sp.symbols("A tau alpha_sl e t", positive=True)
    al = A * sp.sin(tau)
    f = e * asl * sp.tanh(al / asl) + t * al / (1 + (al / asl)**2)**2
    ser = sp.series(f, A, 0, 4).removeO()
    C = sp.integrate(sp.expand(ser * sp.sin(tau)), (tau, 0, 2 * sp.pi)) / (sp.pi * A)
    C = sp.expand(C)
    return equal(C.subs(A, 0), e + t) and equal(sp.diff(C, A).subs(A, 0), 0)


if __name__ == "__main__":
    print_table(*main())
