"""Tyre models with memory (Pacejka ch. 5, Von Schlippe approximation and exact string; docs/tyre_memory.md): checks of the derived quasi-polynomials.

* tangent limit: the Von Schlippe trailing wheel with its delayed trailing point replaced by the straight
  tangent's ``v2 = v1 (1 + 2a/sigma)`` gives back (6.13) exactly (normalised forces), or (6.13) with the
  string's own trail (string forces);
* steady state: ``F(0)`` of every variant equals ``a_3`` of (6.13), ``e + t + c_psi`` (6.18) (with the
  string trail for the string forces), so the divergent boundary is the same for every tyre model;
* the yaw-lateral system (6.35)-(6.40) with the memory tyres: the same tangent limit gives back the
  straight-tangent fifth-order polynomial of :func:`shimmy_sym.symbolic.models.yaw_lateral` with
  ``s_ = V p`` (coefficient by coefficient: ``c_0k = a_{5-k} V^k``), and ``F(0)`` equals its ``a_5``;
* the string's own trail ``t = a (sigma^2 + a sigma + a^2/3)/(sigma + a)^2`` is 0.771 a at sigma = 3a;
* the characteristic functions are of retarded type (asserted by the derivation).
"""
from __future__ import annotations

import sympy as sp

from shimmy_sym.symbolic.delay import (DELAY_MODELS, DELAY_TYRES, TYRE_FORCES, derive_quasi_polynomial,
                                       quasi_polynomial_of, string_trail)
from shimmy_sym.symbolic.pipeline import derive

from derivations._common import Check, equal, print_table

SCRIPT = "derivations/check_delay.py"


def tangent_limit(tyre_forces: str, model: str = "trailing_wheel"):
    """Quasi-polynomial of the Von Schlippe model with ``v2 = v1 (1 + 2a/sigma)`` (no delay left)."""
    defn = DELAY_MODELS[model]("von_schlippe", tyre_forces)
    v2_eq = next(i for i, (label, _) in enumerate(defn.equations) if label.startswith("v2"))
    v2 = defn.equations[v2_eq][1].lhs
    v1 = next(u for u in defn.unknowns if str(u.func) == "v_1")
    from shimmy_sym.symbolic.models import a_d, sigma_d
    defn.equations[v2_eq] = ("tangent: v2 = v1 (1 + 2a/sigma)", sp.Eq(v2, v1 * (1 + 2 * a_d / sigma_d)))
    return quasi_polynomial_of(defn)


def steady_state(q):
    """F(0) of the entire characteristic function Q / p^m: the p^m Taylor coefficient of Q (E = e^{-2ap})."""
    a = q.definition.symbols["a"]
    m = q.p_power
    return sp.expand(sum(c * (-2 * a * j)**(m - k) / sp.factorial(m - k)
                         for (j, k), c in q.coefficients.items() if k <= m))


def main():
    checks = []
    st = derive("trailing_wheel", "straight_tangent")
    sym = st.definition.symbols
    a, sigma, t, e, c_psi = (sym[n] for n in ("a", "sigma", "t", "e", "c_psi"))
    for forces in TYRE_FORCES:
        q = tangent_limit(forces)
        derived = [q.coefficients.get((0, k), 0) for k in range(q.order, -1, -1)]
        printed = [c if forces == "normalised" else c.subs(t, string_trail(a, sigma)) for c in st.coefficients]
        ok = q.delay_power == 0 and len(derived) == len(printed) and all(equal(d, p) for d, p in zip(derived, printed))
        checks.append(Check(f"(6.13) from Von Schlippe, tangent limit ({forces} forces)", ok,
                            "delayed trailing point replaced by v2 = v1 (1 + 2a/sigma): the polynomial is (6.13)"
                            + ("" if forces == "normalised" else " with the string trail t(sigma, a)")))
    for tyre in DELAY_TYRES:
        for forces in TYRE_FORCES:
            q = derive_quasi_polynomial(tyre, forces)
            trail = t if forces == "normalised" else string_trail(a, sigma)
            checks.append(Check(f"(6.18) steady state, {tyre} ({forces})", equal(steady_state(q), e + trail + c_psi),
                                "F(0) = e + t + c_psi = a_3 of (6.13): the divergent boundary of every tyre model"))
    checks += _yaw_lateral_checks()
    value = float(string_trail(sp.Integer(1), sp.Integer(3)))
    checks.append(Check("string trail t(sigma = 3a)", abs(value - 0.77) < 0.005,
                        f"t = a (sigma^2 + a sigma + a^2/3)/(sigma + a)^2 = {value:.4f} a (docs/tyre_memory.md: ~0.77 a)"))
    title = "Tyre models with memory: Von Schlippe and exact string (Pacejka ch. 5; docs/tyre_memory.md)"
    return title, checks


def _yaw_lateral_checks():
    yl = derive("yaw_lateral")
    sym = yl.definition.symbols
    a, sigma, t, V = (sym[n] for n in ("a", "sigma", "t", "V"))
    n = yl.order
    checks = []
    for forces in TYRE_FORCES:
        trail = t if forces == "normalised" else string_trail(a, sigma)
        printed = [sp.expand(c.subs(t, trail)) for c in yl.coefficients]      # a_0 ... a_5 in s_
        q = tangent_limit(forces, "yaw_lateral")
        derived = [q.coefficients.get((0, k), 0) for k in range(n, -1, -1)]  # c_05 ... c_00 in p
        ok = (q.delay_power == 0 and q.order == n
              and all(equal(d, c * V**(n - i)) for i, (d, c) in enumerate(zip(derived, printed))))
        checks.append(Check(f"yaw-lateral (6.35)-(6.40) from Von Schlippe, tangent limit ({forces} forces)", ok,
                            "v2 = v1 (1 + 2a/sigma): the quasi-polynomial in p is the fifth-order polynomial in "
                            "s_ = V p, c_0k = a_(5-k) V^k" + ("" if forces == "normalised" else
                                                              " (string trail t(sigma, a))")))
        for tyre in DELAY_TYRES:
            q = derive_quasi_polynomial(tyre, forces, model="yaw_lateral")
            checks.append(Check(f"yaw-lateral steady state, {tyre} ({forces})", equal(steady_state(q), printed[-1]),
                                "F(0) = a_5 of the straight-tangent yaw-lateral polynomial: the same divergent "
                                "boundary for every tyre model"))
    return checks


if __name__ == "__main__":
    print_table(*main())
