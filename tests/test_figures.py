"""The chapter's figures: every number the gallery checks against the text agrees with the model,
except the findings reported as disagreements (with their evidence)."""
from pathlib import Path

import pytest

from book import figures, gallery

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def fresh(tmp_path_factory):
    """A complete fresh build: the figures' files and the gallery page, in a temporary folder."""
    import logging
    import warnings
    out = tmp_path_factory.mktemp("gallery")
    logged = []                        # matplotlib reports some problems (e.g. a limit it ignores) by logging
    handler = logging.Handler(logging.WARNING)
    handler.emit = lambda record: logged.append(f"matplotlib log: {record.getMessage()}")
    logging.getLogger("matplotlib").addHandler(handler)
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            built = gallery.build(out=out / "figures", quiet=True)
    finally:
        logging.getLogger("matplotlib").removeHandler(handler)
    gallery.write_gallery(built, out / "figures.md")
    return out, built, [f"{w.category.__name__}: {w.message} ({w.filename}:{w.lineno})" for w in caught] + logged


@pytest.fixture(scope="module")
def results(fresh):
    return {r.number: r for r in fresh[1]}


@pytest.mark.slow
def test_every_gallery_figure_builds_without_warnings(fresh):
    """Issue 13: the whole gallery regenerates without a warning (numpy, matplotlib, casadi, the library's own)."""
    assert fresh[2] == []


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


@pytest.mark.slow
def test_committed_gallery_is_current(fresh):
    """docs/figures.md and every PNG/SVG in docs/figures equal a fresh build byte for byte (figures are
    written without dates; SVG ids use a fixed salt), so a change to a model or a figure that was not
    followed by `make figures` fails here."""
    out, built, _ = fresh
    stale = [name for r in built for name in (f"fig_{r.number.replace('.', '_')}{ext}" for ext in (".png", ".svg"))
             if (out / "figures" / name).read_bytes() != (ROOT / "docs" / "figures" / name).read_bytes()]
    assert stale == [], f"stale gallery files (run make figures): {stale}"
    assert (out / "figures.md").read_text() == (ROOT / "docs" / "figures.md").read_text()


def test_update_gallery_replaces_only_the_rebuilt_sections(tmp_path):
    """Rebuilding some figures (python -m book.figures 6.x --gallery page) rewrites their sections and the
    totals line, and leaves the rest of the page as it was."""
    from book.checks import quote
    from book.common import FigureResult
    page = tmp_path / "figures.md"
    page.write_text((ROOT / "docs" / "figures.md").read_text())
    gallery.update_gallery([], page)
    assert page.read_text() == (ROOT / "docs" / "figures.md").read_text()        # a no-op round trip
    before = page.read_text()
    total = int(before.split("Checks: ", 1)[1].split(";", 1)[0])
    fake = FigureResult("6.11", "Replaced", "caption", None, "p", checks=[quote("a", "1", "1", True),
                                                                           quote("b", "2", "3", False)])
    gallery.update_gallery([fake], page)
    after = page.read_text()
    section = after.split("## Fig. 6.11 - ", 1)[1].split("\n## Fig. ", 1)[0]
    assert section.startswith("Replaced") and "| b | 2 | 3 | **no** |" in section
    old_rows = before.split("## Fig. 6.11 - ", 1)[1].split("\n## Fig. ", 1)[0].count("| yes |")
    failed = int(before.split("disagreements with the text: ", 1)[1].split(" ", 1)[0])
    assert f"Checks: {total - old_rows + 2}; disagreements with the text: {failed + 1} " in after
    assert after.split("## Fig. 6.12 - ", 1)[1] == before.split("## Fig. 6.12 - ", 1)[1]
    assert after.split("## Fig. 6.11 - ", 1)[0].split("Checks:")[1].split("\n", 1)[1] == \
        before.split("## Fig. 6.11 - ", 1)[0].split("Checks:")[1].split("\n", 1)[1]
    with pytest.raises(ValueError, match="not a gallery page"):
        (tmp_path / "x.md").write_text("# something else\n")
        gallery.update_gallery([fake], tmp_path / "x.md")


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
    assert set(figures.FIGURES) == set(REGISTRY) and len(REGISTRY) == 33     # 29 + 6.2c (criticality) + 6.6m-6.8m (memory tyres)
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


def test_fig_6_17_characteristic_points_come_from_the_model():
    """(6.60)-(6.62) against the points found on the model's a5 and H4 alone (book.sec_6_3.characteristic_points:
    root finding on the generated evaluators, no printed c_psi function), m = 0.4, c_y = 1, sigma = 3, a = 1,
    t = 0.5 (the figure's values); the printed formulas are exact, the numerical points good to ~1e-10."""
    import shimmy_sym as ss
    from book.sec_6_3 import F_E, characteristic_points
    iz2, sa, t, c_y = 1 / F_E["m"], 4.0, 0.5, F_E["c_y"]
    e1, e2, e3 = characteristic_points(ss.model("yaw_lateral"))
    assert e1 == pytest.approx(-iz2 / sa, abs=1e-8)                 # (6.60)
    assert e2 == pytest.approx(t / (c_y * (sa + t)), abs=1e-8)       # (6.61)
    assert e3 == pytest.approx(iz2 / t, abs=1e-8)                    # (6.62)


def _caption_words(text):
    import re
    return set(re.findall(r"[a-z]{4,}", re.sub(r"\\[a-zA-Z]+", " ", text).lower()))


def test_gallery_quotes_every_caption_whole():
    """Issue 13 item 8: each gallery figure quotes the book's caption whole (every word of the seed's caption,
    book/captions.json, appears in the gallery's caption; math is rewritten in plain text, so LaTeX commands
    are not compared)."""
    import json
    seed = json.loads((ROOT / "book" / "captions.json").read_text())["captions"]
    page = (ROOT / "docs" / "figures.md").read_text()
    quoted = {sec.split(" ", 1)[0]: sec.split("> *Book caption:* ", 1)[1].split("\n", 1)[0]
              for sec in page.split("\n## Fig. ")[1:]}
    checked = [n for n in figures.FIGURES if n in seed]
    assert len(checked) >= 25
    missing = {n: sorted(_caption_words(seed[n]["caption"]) - _caption_words(quoted[n])) for n in checked}
    assert {n: w for n, w in missing.items() if w} == {}
