"""The chapter's figures: every number the gallery checks against the text agrees with the model,
except the findings reported as disagreements (with their evidence)."""
from pathlib import Path

import pytest

from book import figures, gallery

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def results():
    return {r.number: r for r in gallery.build(quiet=True)}


@pytest.mark.slow
def test_every_figure_builds_with_its_checks(results):
    assert set(results) == set(figures.FIGURES)
    for number, r in results.items():
        for c in r.checks:
            assert c.ok or c.known_disagreement, (number, c)


@pytest.mark.slow
def test_reported_disagreements_are_the_known_ones(results):
    known = [(n, c.equation) for n, r in results.items() for c in r.checks if c.known_disagreement]
    # Fig. 6.2: the single-point area at k = 0.6 (text: vanishes), and at k = 0.1 the single point is not
    # 'too stable' against Von Schlippe (its area is larger) - see docs/figures.md
    # Fig. 6.7: Table 6.1's phase at the two higher speeds is 18-20 deg more than the text's 'about 90 deg'
    # Fig. 6.8m: undamped, c_y = 8: the memory tyres are unstable where the straight tangent is stable
    # (V < 3, e > 4.2; 2.4 % of the box): the tangent is not on the safe side for the fifth-order system there
    assert known == [("6.2", "single point, k = 0.6: unstable area"),
                     ("6.2", "unstable area at k = 0.1: single point vs Von Schlippe"),
                     ("6.7", "Table 6.1 at V = 9.6: phase lag of ybar behind psi"),
                     ("6.7", "Table 6.1 at V = 28.5: phase lag of ybar behind psi"),
                     ("6.8m", "memory tyres, c_y = 8: straight tangent on the safe side")]
    assert not results["6.2"].checks[0].ok


@pytest.mark.slow
def test_book_numbers_in_figures(results):
    """Table 6.1 (Fig. 6.7), points A/B (Fig. 6.8), the Example (Figs 6.3-6.4) are among the checks."""
    assert sum("Table 6.1" in c.equation for c in results["6.7"].checks) == 12   # speed/frequency, shape, phase
    assert sum("crosses its zero-energy circle" in c.equation for c in results["6.22"].checks
               + results["6.23"].checks) == 2
    assert sum(c.equation.startswith("case ") for c in results["6.9"].checks) >= 10
    assert any("6.10" in c.equation or "triangle" in c.equation for c in results["6.10"].checks)
    assert any("point A" in c.equation for c in results["6.8"].checks)
    assert any("Example" in c.equation for c in results["6.3"].checks + results["6.4"].checks)


def test_gallery_lists_every_figure():
    text = (ROOT / "docs" / "figures.md").read_text()
    for number in figures.FIGURES:
        stem = f"fig_{number.replace('.', '_')}"
        assert f"## Fig. {number} " in text
        assert (ROOT / "docs" / "figures" / f"{stem}.png").is_file()
        assert (ROOT / "docs" / "figures" / f"{stem}.svg").is_file()


def test_unknown_figure_is_a_clear_error():
    with pytest.raises(ValueError, match="unknown figure '6.99'"):
        gallery.build(["6.99"], quiet=True)


def test_every_figure_is_registered_once_in_the_gallery_order():
    from book.registry import REGISTRY, figure
    assert list(figures.FIGURES) == list(figures.GALLERY_ORDER)
    assert set(figures.FIGURES) == set(REGISTRY) and len(REGISTRY) == 32
    with pytest.raises(ValueError, match="registered twice"):
        figure("6.7")(lambda: None)


def test_one_check_record_and_one_damping_setting_for_derivations_and_figures():
    from book.checks import Check, quote
    from book.settings import TABLE_DAMPING
    from derivations import _common, check_yaw_lateral
    assert _common.Check is Check
    assert check_yaw_lateral.TABLE_DAMPING is TABLE_DAMPING
    c = quote("Table 6.1 boundary speed", "V = 1.24", "V = 1.240", True, "2 %")
    assert (c.equation, c.printed, c.derived, c.ok, c.note, c.known_disagreement) == \
        ("Table 6.1 boundary speed", "V = 1.24", "V = 1.240", True, "2 %", False)
