"""Derived results against the printed equations (exact symbolic checks, sympy.simplify(derived - printed) == 0).

Split by check script: the records of the quick scripts (trailing wheel, rigid wheel, energy, non-linear; a few
seconds each, run once per session) are checked in the quick tier; those of the yaw-lateral and delay scripts
(~25 s each) are marked slow.  A label must come from the script it is listed under (checked below), so the
split cannot hide a check.
"""
import pytest

from tests.conftest import FAST_CHECK_SCRIPTS, SLOW_CHECK_SCRIPTS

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
         # the yaw-lateral system with the memory tyres (derivations/check_delay.py, issue 18 item 3)
         "yaw-lateral (6.35)-(6.40) from Von Schlippe, tangent limit (normalised forces)",
         "yaw-lateral (6.35)-(6.40) from Von Schlippe, tangent limit (string forces)",
         "yaw-lateral steady state, von_schlippe (normalised)", "yaw-lateral steady state, von_schlippe (string)",
         "yaw-lateral steady state, exact_string (normalised)", "yaw-lateral steady state, exact_string (string)",
         "string trail t(sigma = 3a)",
         # Sec. 6.4.2 energy balance (derivations/check_energy.py)
         "(6.81)", "(6.83)", "(6.79) with the lag (6.7)",
         # Sec. 6.5 describing functions and harmonic balance (derivations/check_nonlinear.py)
         "(6.85)", "(6.86)", "(6.87)", "(6.84) brush tyre, alpha'_o <= alpha_sl",
         "(6.84) smooth tyre: start value e + t, zero slope", "(6.88)", "(6.89)", "(6.90)", "(6.91)",
         "text after (6.85): C* starts with zero slope (characteristics analytic at zero slip)"]
# Findings recorded in generated/ERRATA.md: zeta_h^2 where (6.42) prints zeta_h (a2, a4; equal at zeta_h = 1)
# and the sign of the gyroscopic term of a3 (decided by Table 6.1).
# The text's "U = 0 over a cycle" (before (6.82)) does not hold for the straight-tangent tyre (evidence:
# simulated periodic motions, U/E = -0.10 ... -0.18).
# The brush tyre's C*(alpha'_o) does not start with zero slope (text after (6.85)): a property of that
# characteristic, recorded with the agreeing check for characteristics analytic at zero (tests/test_nonlinear.py
# checks the brush slope's value).
DISAGREE = ["(6.42) a2", "(6.42) a3", "(6.42) a4", "text before (6.82): U = 0 over a cycle"]



def script_of(label):
    """The check script that produces a label (yaw-lateral: (6.42)-(6.62), Table 6.1; delay: the memory tyres)."""
    if label.startswith("(6.42)") or label == "Table 6.1" or label[:5] in ("(6.44", "(6.46", "(6.47", "(6.48",
                                                                          "(6.49", "(6.50", "(6.51", "(6.53",
                                                                          "(6.54", "(6.55", "(6.56", "(6.58",
                                                                          "(6.59", "(6.60", "(6.61", "(6.62"):
        return "check_yaw_lateral"
    if "Von Schlippe" in label or "steady state" in label or label.startswith("string trail"):
        return "check_delay"
    if label[:5] in ("(6.31", "(6.32", "(6.33", "(6.34"):
        return "check_rigid_wheel"
    if label[:5] in ("(6.84", "(6.85", "(6.86", "(6.87", "(6.88", "(6.89", "(6.90", "(6.91") or "(6.85)" in label:
        return "check_nonlinear"
    if label[:5] in ("(6.70", "(6.71", "(6.72", "(6.74", "(6.75", "(6.79", "(6.81", "(6.83") or \
            label.startswith(("text under (6.75)", "ss.", "Exercise", "text before (6.82)")):
        return "check_energy"
    return "check_trailing_wheel"


def _param(label):
    marks = [pytest.mark.slow] if script_of(label) in SLOW_CHECK_SCRIPTS else []
    return pytest.param(label, marks=marks, id=label)


@pytest.mark.parametrize("label", [_param(x) for x in AGREE])
def test_derived_equals_printed(check_script, label):
    check = check_script(script_of(label))[label]
    assert check.ok, check.note


@pytest.mark.parametrize("label", [_param(x) for x in DISAGREE])
def test_disagreements_are_errata(check_script, label):
    check = check_script(script_of(label))[label]
    assert not check.ok
    assert check.evidence


@pytest.mark.parametrize("script", [pytest.param(s, marks=[pytest.mark.slow] if s in SLOW_CHECK_SCRIPTS else [])
                                    for s in FAST_CHECK_SCRIPTS + SLOW_CHECK_SCRIPTS])
def test_every_record_of_a_script_is_listed(check_script, script):
    """Each record is listed in AGREE or DISAGREE under the script that makes it (no check left unasserted)."""
    labels = set(check_script(script))
    listed = {x for x in AGREE + DISAGREE if script_of(x) == script}
    assert labels == listed, (labels - listed, listed - labels)


@pytest.mark.slow
def test_zeta_only_errata_vanish_at_zeta_one(check_script):
    for label in ("(6.42) a2", "(6.42) a4"):
        assert "equal at zeta_h = 1" in check_script("check_yaw_lateral")[label].note


def test_a3_erratum_is_decided_by_table_6_1():
    """Table 6.1 (Fig. 6.7): the printed a3 of (6.42) does not restabilise at V = 28.5; the derived one does."""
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
