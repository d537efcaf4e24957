"""Checks of Sec. 6.2 (trailing wheel): (6.13), (6.15)-(6.22), single-point variant."""
from __future__ import annotations

import sympy as sp

from shimmy_sym.symbolic.pipeline import derive, low_speed_limit, reduced_conditions, special_case

from derivations import printed as P
from derivations._common import Check, equal, print_table

SCRIPT = "derivations/check_trailing_wheel.py"


def re_im(expr):
    """Real and imaginary part of a polynomial in I with real symbols."""
    ex = sp.expand(expr)
    im = ex.coeff(sp.I)
    return sp.expand(ex - sp.I * im), im


def main():
    d = derive("trailing_wheel", "straight_tangent")
    sym = d.definition.symbols
    a, sigma, t, e, V, k, kappa, c_psi = (sym[n] for n in ("a", "sigma", "t", "e", "V", "k", "kappa", "c_psi"))
    coeffs = special_case(d.coefficients, C_gyr=0)
    checks = []
    ok = all(equal(c, p) for c, p in zip(coeffs, P.eq_6_13()))
    checks.append(Check("(6.13)", ok, "coefficients a0..a3 in p (per unit distance s/a_o), C_gyr = 0"))
    checks.append(Check("(6.17)", equal(coeffs[2], P.eq_6_13()[2]), "a2"))
    checks.append(Check("(6.18)", equal(coeffs[3], P.eq_6_13()[3]), "a3"))
    H2 = sp.expand(special_case(d.minors[1], C_gyr=0))
    checks.append(Check("(6.19)", equal(H2, P.eq_6_19()), "H2 = a1 a2 - a0 a3"))
    red = reduced_conditions(coeffs)
    gov = [c.name for c in red if c.status == "governing"]
    always = [c.name for c in red if c.status == "always"]
    checks.append(Check("(6.15)-(6.19) reduction", gov == ["a3", "H2"] and {"a0", "a1"} <= set(always),
                        f"governing {gov}, always satisfied {always}; a2 > 0 implied since a2 = (H2 + a0 a3)/a1"))
    H2u = special_case(H2, k=0, kappa=0)
    checks.append(Check("(6.20)", equal(H2u / V**2, P.eq_6_20()),
                        f"H2/V^2 at k = kappa* = 0; free of V and c_psi: {not sp.cancel(H2u / V**2).has(c_psi, V)}"))
    order, lead = low_speed_limit(H2, V)
    checks.append(Check("(6.21)", order == 0 and equal(lead / (sigma * kappa), P.eq_6_21()),
                        "V -> 0: H2 -> sigma kappa* a2(V=0)"))
    K = sp.Symbol("K")
    quad = sp.expand(P.eq_6_21().subs(kappa, K - sigma * c_psi))
    disc = sp.discriminant(quad, e)
    threshold = sp.solve(sp.Eq(disc, 0), K)[0]
    checks.append(Check("below (6.21)", equal(threshold, P.detachment_threshold()),
                        f"detachment: sigma c_psi + kappa* > {sp.factor(threshold)}"))
    w = sp.Symbol("omega", positive=True)
    Pw = sum(c * (sp.I * w)**(3 - i) for i, c in enumerate(coeffs))
    re_Pw, _ = re_im(Pw)
    # no fallback to a3/a1 (the printed formula under test) when solve finds nothing: the check then fails
    w2_solutions = sp.solve(re_Pw, w**2)
    if w2_solutions:
        w2_derived = w2_solutions[0]
        re_part = sp.expand(re_Pw.subs(w, sp.sqrt(w2_derived)))
        checks.append(Check("(6.22)", equal(w2_derived, P.eq_6_22()) and sp.simplify(re_part) == 0,
                            "omega_s^2 = a3/a1 from Re P(i omega_s) = 0"))
    else:
        checks.append(Check("(6.22)", False, "Re P(i omega_s) = 0 could not be solved for omega_s^2"))
    # Special frequency (text above (6.22)): eliminate D = kV + kappa* from Re and Im parts (c_psi = 0);
    # the V(e) curve is a straight line through (e, V) = (-t, 0) iff 1 - sigma w^2 a = sigma w^2 t.
    Dsym = sp.Symbol("D", real=True)
    c0 = [sp.expand(c.subs({c_psi: 0}).subs(k * V, Dsym - kappa)) for c in coeffs]
    Pw0 = sum(c * (sp.I * w)**(3 - i) for i, c in enumerate(c0))
    re0, im0 = re_im(Pw0)
    Dsol = sp.solve(im0, Dsym)[0]
    curve = sp.factor(sp.expand(re0.subs(Dsym, Dsol)))
    V2 = sp.solve(curve, V**2)[0]  # V^2(e) on the frequency curve
    w_line = sp.solve(sp.Eq(sp.diff(sp.cancel(V2 / (e + t)**2), e), 0), w)
    num = {sigma: 3, t: sp.Rational(1, 2), a: 1}
    w_line = [x for x in w_line if x.subs(num).is_positive]
    val = float(w_line[0].subs({sigma: 3, t: sp.Rational(1, 2), a: 1})) if w_line else float("nan")
    checks.append(Check("above (6.22)", bool(w_line) and equal(w_line[0]**2, 1 / (sigma * (a + t)))
                        and equal(w_line[0].subs(a, 1)**2, 1 / (sigma * (1 + t))),
                        f"straight-line frequency curve at omega_s = 1/sqrt(sigma(a+t)) (printed 1/sqrt(sigma(1+t)), "
                        f"identical for a = 1) = {val:.4f} (text: 0.47)"))
    ds = derive("trailing_wheel", "single_point")
    sp_coeffs = special_case(ds.coefficients, C_gyr=0)
    tangent_sub = [sp.expand(c.subs({a: 0, sigma: sigma + a}, simultaneous=True)) for c in P.eq_6_13()]
    checks.append(Check("(6.13) single point", all(equal(x, y) for x, y in zip(sp_coeffs, tangent_sub)),
                        "single contact point = (6.13) with a = 0 and sigma -> sigma + a (text below (6.11))"))
    return "Sec. 6.2 trailing wheel (derivations/check_trailing_wheel.py)", checks


if __name__ == "__main__":
    print_table(*main())
