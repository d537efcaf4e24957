"""Derived results against the printed equations (exact symbolic checks, sympy.simplify(derived - printed) == 0)."""
import pytest

pytestmark = pytest.mark.slow

AGREE = ["(6.13)", "(6.17)", "(6.18)", "(6.19)", "(6.15)-(6.19) reduction", "(6.20)", "(6.21)", "below (6.21)",
         "(6.22)", "above (6.22)", "(6.13) single point",
         "(6.31)", "(6.32)", "(6.33)", "(6.34)",
         "(6.42) a0", "(6.42) a1", "(6.42) a5", "(6.46)", "(6.47)", "(6.48)", "(6.44)-(6.46) reduction", "(6.49)",
         "(6.50)", "(6.51)", "(6.53)", "(6.54)", "(6.55)", "(6.56)", "(6.58)", "(6.59)",
         "(6.60) e1", "(6.61) e2", "(6.62) e3", "Table 6.1",
         # Sec. 6.4.1 energy flow, derived from the tyre equations (derivations/check_energy.py)
         "(6.70)", "(6.71)", "(6.72)-(6.73)", "(6.74)", "(6.75)", "text under (6.75)", "ss.zero_energy_circle",
         "Exercise 6.2",
         # tyres with memory (derivations/check_delay.py)
         "(6.13) from Von Schlippe, tangent limit (normalised forces)",
         "(6.13) from Von Schlippe, tangent limit (string forces)",
         "(6.18) steady state, von_schlippe (normalised)", "(6.18) steady state, von_schlippe (string)",
         "(6.18) steady state, exact_string (normalised)", "(6.18) steady state, exact_string (string)",
         "string trail t(sigma = 3a)",
         # Sec. 6.4.2 energy balance (derivations/check_energy.py)
         "(6.81)", "(6.83)", "(6.79) with the lag (6.7)",
         # Sec. 6.5 describing functions and harmonic balance (derivations/check_nonlinear.py)
         "(6.85)", "(6.86)", "(6.87)", "(6.84) brush tyre, alpha'_o <= alpha_sl",
         "(6.84) smooth tyre: start value e + t, zero slope", "(6.88)", "(6.89)", "(6.90)", "(6.91)"]
# Findings recorded in generated/ERRATA.md: zeta_h^2 where (6.42) prints zeta_h (a2, a4; equal at zeta_h = 1)
# and the sign of the gyroscopic term of a3 (decided by Table 6.1).
# The text's "U = 0 over a cycle" (before (6.82)) does not hold for the straight-tangent tyre (evidence:
# simulated periodic motions, U/E = -0.10 ... -0.18).
# The brush tyre's C*(alpha'_o) does not start with zero slope (text after (6.85)); a smooth one does.
DISAGREE = ["(6.42) a2", "(6.42) a3", "(6.42) a4", "text before (6.82): U = 0 over a cycle",
            "text after (6.85): C* starts with zero slope"]


@pytest.mark.parametrize("label", AGREE)
def test_derived_equals_printed(derivation_checks, label):
    check = derivation_checks[label]
    assert check.ok, check.note


@pytest.mark.parametrize("label", DISAGREE)
def test_disagreements_are_errata(derivation_checks, label):
    check = derivation_checks[label]
    assert not check.ok
    assert check.evidence


def test_zeta_only_errata_vanish_at_zeta_one(derivation_checks):
    for label in ("(6.42) a2", "(6.42) a4"):
        assert "equal at zeta_h = 1" in derivation_checks[label].note


def test_a3_erratum_is_decided_by_table_6_1():
    """Table 6.1 (Fig. 6.7): the printed a3 of (6.42) does not restabilise at V = 28.5; the derived one does."""
    import sympy as sp
    from derivations import printed as P
    from derivations.check_yaw_lateral import table_6_1
    from shimmy_sym.symbolic.pipeline import derive, special_case
    d = derive("yaw_lateral")
    symbols = list(d.definition.symbols.values())
    derived = table_6_1(special_case(d.coefficients, f=0, k_y=0), symbols)
    printed = table_6_1(P.eq_6_42(), symbols)
    assert [round(r[0], 1) for r in derived] == pytest.approx([1.2, 4.4, 9.6, 28.5], abs=0.06)
    assert len(printed) == 3 and abs(printed[2][0] - 9.60) > 0.5


def test_errata_file_lists_every_disagreement():
    from pathlib import Path
    text = (Path(__file__).parent.parent / "generated" / "ERRATA.md").read_text()
    for label in DISAGREE:
        assert f"## {label}" in text
    assert "Table 6.1 decides" in text
