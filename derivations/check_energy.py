"""Energy flow, Sec. 6.4.1: the tyre's periodic response (6.70), the work per cycle (6.71), the
zero-energy circle (6.73)-(6.75) and its fixed points, Exercise 6.2 - derived from the tyre equations.

The straight-tangent tyre (6.2), (6.4), (6.6), (6.7) in the path coordinate (d/dt = V d/ds) is driven by
``psi = a_m sin(theta)``, ``ybar = a_m eta sin(theta + xi)``, ``theta = omega_s s`` (6.67)-(6.68); its
periodic alpha' follows from an ansatz P cos(theta) + Q sin(theta) solved from (6.7), and W from the
integral (6.69).  The numeric ``shimmy_sym.energy`` module is compared with the result.
"""
from __future__ import annotations

import sympy as sp

from shimmy_sym.symbolic.pipeline import derive, special_case

from derivations._common import Check, equal, print_table

SCRIPT = "derivations/check_energy.py"


def main():
    th = sp.Symbol("theta", real=True)
    a, sigma, t, w, eta, xi, am, C = sp.symbols("a sigma t omega_s eta xi a_m C_Falpha", real=True)
    psi = am * sp.sin(th)
    ybar = am * eta * sp.sin(th + xi)
    d = lambda f: w * sp.diff(f, th)  # noqa: E731  d/ds = omega_s d/dtheta
    P, Q = sp.symbols("P Q")
    alpha = P * sp.cos(th) + Q * sp.sin(th)
    # (6.7) with alpha' = v_1/sigma (6.6):  sigma d(alpha')/ds + alpha' = psi - a dpsi/ds - dybar/ds
    residual = sp.expand(sp.expand_trig(sigma * d(alpha) + alpha - (psi - a * d(psi) - d(ybar))))
    eqs = [residual.coeff(sp.cos(th)), residual.coeff(sp.sin(th))]
    sol = sp.solve(eqs, [P, Q], dict=True)[0]
    alpha_derived = alpha.xreplace(sol)
    alpha_printed = am / (1 + sigma**2 * w**2) * (-(sigma + a) * w * sp.cos(th) - eta * w * sp.cos(th + xi)
                                                  + (1 - a * sigma * w**2) * sp.sin(th)
                                                  - eta * sigma * w**2 * sp.sin(th + xi))
    checks = [Check("(6.70)", equal(sp.expand_trig(alpha_derived - alpha_printed), 0),
                    "periodic alpha'(theta) solved from (6.7) for the harmonic motion (6.67)-(6.68)")]
    Fy = C * alpha_derived                    # (6.2)
    Mz = -t * C * alpha_derived               # (6.4), C_Malpha = t C_Falpha
    W = sp.integrate(sp.expand(sp.expand_trig(Fy * sp.diff(ybar, th) + Mz * sp.diff(psi, th))), (th, 0, 2 * sp.pi))
    K = sp.pi * am**2 * C * w / (1 + sigma**2 * w**2)
    W_671 = K * (-eta**2 + (sigma + a) * t + (t - a - sigma) * eta * sp.cos(xi)
                 - (1 / w - (a + t) * sigma * w) * eta * sp.sin(xi))
    checks.append(Check("(6.71)", equal(W, W_671), "W = integral (6.69) of F_y dybar + M_z' dpsi over one cycle"))
    x, y = sp.symbols("x_p y_p", real=True)
    W_673 = -K * (x**2 + y**2 + (sigma + a - t) * x + (1 / w - (a + t) * sigma * w) * y - (sigma + a) * t)
    ok673 = equal(W, W_673.subs({x: eta * sp.cos(xi), y: eta * sp.sin(xi)}))
    checks.append(Check("(6.72)-(6.73)", ok673, "W in x_p = eta cos xi, y_p = eta sin xi: a circle"))
    lam = sp.Symbol("lambda", positive=True)
    circle = sp.expand(-W_673 / K).subs(w, 2 * sp.pi / lam)
    printed_674 = x**2 + y**2 + (sigma + a - t) * x + (lam / (2 * sp.pi) - (a + t) * sigma * 2 * sp.pi / lam) * y \
        - (sigma + a) * t
    checks.append(Check("(6.74)", equal(circle, printed_674), "W = 0 with omega_s = 2 pi / lambda"))
    centre = (-sp.diff(circle, x).subs({x: 0, y: 0}) / 2, -sp.diff(circle, y).subs({x: 0, y: 0}) / 2)
    printed_675 = (-(sigma + a - t) / 2, -(lam / (2 * sp.pi) - (a + t) * sigma * 2 * sp.pi / lam) / 2)
    checks.append(Check("(6.75)", equal(centre[0], printed_675[0]) and equal(centre[1], printed_675[1]),
                        "centre of the zero-energy circle"))
    fixed = [equal(circle.subs({x: -(sigma + a), y: 0}), 0), equal(circle.subs({x: t, y: 0}), 0)]
    checks.append(Check("text under (6.75)", all(fixed),
                        "every circle passes through x_p = -(sigma + a) and x_p = t, independent of lambda"))
    # numeric module against the derivation
    from shimmy_sym.energy import zero_energy_circle
    vals = {a: 1, sigma: 3, t: 0.5}
    worst = 0.0
    for L in (8.0, 12.0, 30.0, 63.0):
        xc, yc, r = zero_energy_circle("straight_tangent", L)
        cx = float(printed_675[0].subs(vals)), float(printed_675[1].subs({**vals, lam: L}))
        r_ex = float(sp.sqrt(cx[0]**2 + cx[1]**2 + (sigma + a) * t).subs(vals))
        worst = max(worst, abs(xc - cx[0]), abs(yc - cx[1]), abs(r - r_ex))
    checks.append(Check("ss.zero_energy_circle", worst < 1e-12,
                        f"numeric centre and radius = (6.75) at lambda = 8, 12, 30, 63 a (max diff {worst:.1e})"))
    # Exercise 6.2: undamped trailing wheel, ybar = -e psi (6.9): eta e^(i xi) = -e
    dm = derive("trailing_wheel")
    S = dm.definition.symbols
    H2 = special_case(dm.minors[1], k=0, kappa=0, C_gyr=0, c_psi=0)
    e = sp.Symbol("e", real=True)
    W_ex = sp.factor(W_673.subs({x: -e, y: 0}))
    to_model = {a: S["a"], sigma: S["sigma"], t: S["t"], e: S["e"]}
    ratio = sp.simplify(W_ex.xreplace(to_model) / H2)
    # W = -(K / V^2) H2 with K > 0: H2 > 0 <=> W < 0 (the mode point lies outside the circle)
    K_model = K.xreplace(to_model)
    ok_ex = equal(ratio, -K_model / S["V"]**2) and bool(K.subs({am: 1, C: 1, w: 1, sigma: 3}) > 0)
    checks.append(Check("Exercise 6.2", ok_ex,
                        f"k = kappa* = 0: W = {sp.factor(W_ex)} = -(K/V^2) H2, K = pi a_m^2 C_Fa w/(1 + sigma^2 w^2)"
                        " > 0, so H2 > 0 <=> W < 0"))
    checks += energy_balance_checks(th, a, sigma, t, w, eta, xi, am, C, alpha_derived, psi, ybar)
    return "Sec. 6.4 energy flow (derivations/check_energy.py)", checks


def energy_balance_checks(th, a, sigma, t, w, eta, xi, am, C, alpha, psi, ybar):
    """Sec. 6.4.2: (6.76)-(6.83) for the straight-tangent tyre, and the claim U = 0 over a cycle."""
    checks = []
    s = sp.Symbol("s", real=True)
    f_psi, f_y, f_a = (sp.Function(n, real=True)(s) for n in ("psi", "ybar", "alpha"))
    F, M = C * f_a, -t * C * f_a                                   # (6.2), (6.4)
    dE = F * f_psi                                                 # (6.80)
    dW = F * f_y.diff(s) + M * f_psi.diff(s)                       # (6.78)
    dU = F * (-f_y.diff(s) + f_psi) - M * f_psi.diff(s) - F * f_a  # (6.79)
    dD = F * f_a                                                   # (6.76)-(6.77)
    checks.append(Check("(6.81)", equal(dE - (dW + dU + dD), 0),
                        "dE = dW + dU + dD holds identically with (6.76), (6.78)-(6.80) (any motion)"))
    alpha0 = sp.Symbol("alpha_0", real=True)
    steady = {f_psi: alpha0, f_a: alpha0, f_y: 0}
    ok683 = equal(dW.subs(steady).doit(), 0) and equal((dE - C * alpha0**2).subs(steady).doit(), 0) \
        and equal((dD - C * alpha0**2).subs(steady), 0)
    checks.append(Check("(6.83)", ok683, "steady side slip psi = alpha' = alpha: W = 0, E = D = F_y^2/C_Falpha s"))
    # the lag (6.7), sigma alpha'' + alpha' = psi - a psi' - ybar', turns (6.79) into
    #   dU/ds = C sigma alpha' alpha'' + C (a + t) alpha' psi'   (not an exact differential)
    lag = {f_y.diff(s): f_psi - a * f_psi.diff(s) - sigma * f_a.diff(s) - f_a}
    dU_lag = sp.expand(dU.subs(lag))
    closed = C * sigma * f_a * f_a.diff(s) + C * (a + t) * f_a * f_psi.diff(s)
    checks.append(Check("(6.79) with the lag (6.7)", equal(dU_lag - closed, 0),
                        "dU/ds = d/ds(C sigma alpha'^2/2) + C (a + t) alpha' dpsi/ds along every motion of the "
                        "straight-tangent tyre"))
    # over one cycle of the harmonic motion (6.67)-(6.68): U = C (a + t) oint alpha' dpsi
    U_cycle = sp.simplify(sp.integrate(sp.expand(sp.expand_trig(C * (a + t) * alpha * sp.diff(psi, th))),
                                       (th, 0, 2 * sp.pi)))
    from shimmy_sym.energy import energy_balance
    import numpy as np
    import shimmy_sym as ss
    m = ss.model("trailing_wheel")
    found = []
    for e_val in (0.0, 2.0, 3.0):
        curves = ss.trace(m, x=("V", 0.05, 20), y=("k", 0.0, 1.0), e=e_val)
        k_b = float(np.concatenate([b.crossings("V", 5.0) for b in curves if b.kind == "oscillatory"])[0])
        co = m.coefficients(V=5.0, e=e_val, k=k_b)
        lam = 2 * np.pi / np.sqrt(co[3] / co[1])
        r = energy_balance(m, 10 * lam, V=5.0, e=e_val, k=k_b)
        i = np.searchsorted(r["s"], 9 * lam)
        E_c, U_c = r["E"][-1] - r["E"][i], r["U"][-1] - r["U"][i]
        found.append(f"e = {e_val:g}, k = {k_b:.4f}: U/E = {U_c / E_c:+.3f}")
    checks.append(Check("text before (6.82): U = 0 over a cycle", equal(U_cycle, 0),
                        "finding: with (6.79) and the straight-tangent tyre the potential term does not vanish over "
                        "a cycle unless alpha' is in phase with psi (or a + t = 0); so E = W + U + D, not (6.82)",
                        printed="U = 0 over one cycle, E = W + D (6.82)",
                        derived=f"U = C (a + t) oint alpha' dpsi = {sp.factor(U_cycle)}",
                        evidence="simulated periodic motions on the stability boundary of the trailing wheel "
                                 "(V = 5, sigma = 3, t = 0.5; energy_balance, quadrature to 1e-12): "
                                 + "; ".join(found) + ". No published number depends on it."))
    return checks


if __name__ == "__main__":
    print_table(*main())

