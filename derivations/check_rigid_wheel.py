"""Checks of the rigid-wheel third-order system: (6.31)-(6.34)."""
from __future__ import annotations

import sympy as sp

from shimmy_sym.symbolic.pipeline import derive, special_case

from derivations._common import Check, equal, print_table

SCRIPT = "derivations/check_rigid_wheel.py"


def main():
    d = derive("rigid_wheel")
    S = d.definition.symbols
    I, mB, e, V, k, cpsi, cy = (S[n] for n in ("I_star", "m_B", "e", "V", "k", "c_psi", "c_y"))
    printed = [I + mB * e**2, k + mB * e * V, cpsi + cy * e**2, cy * e * V]
    checks = [Check("(6.31)", all(equal(x, y) for x, y in zip(d.coefficients, printed)),
                    "derived from (6.25), (6.26), (6.29), (6.30); m_A drops out")]
    checks.append(Check("(6.32)", equal(d.coefficients[3] / (cy * V), e), "a3 = c_y e V > 0 <=> e > 0 (c_y, V > 0)"))
    H2 = sp.expand(d.minors[1])
    printed_633 = (k + mB * e * V) * (cpsi + cy * e**2) - (I + mB * e**2) * cy * e * V
    checks.append(Check("(6.33)", equal(H2, printed_633), "H2 > 0"))
    H2u = special_case(H2, k=0)
    checks.append(Check("(6.34)", equal(H2u / (e * V), mB * cpsi - I * cy), "k = 0: H2 = e V (m_B c_psi - I* c_y)"))
    return "Sec. 6.3 rigid wheel (derivations/check_rigid_wheel.py)", checks


if __name__ == "__main__":
    print_table(*main())
