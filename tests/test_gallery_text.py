"""Text that matches the picture (issue 24, item 4): a colour the gallery names for a figure is a colour that
figure draws (read from its SVG), the Parameters lines carry no Python reprs, and counted words match."""
import re
from pathlib import Path

import pytest

from shimmy_sym.plotting.style import COLOUR_NAMES

ROOT = Path(__file__).resolve().parent.parent
GALLERY = (ROOT / "docs" / "figures.md").read_text()
SECTIONS = {m.group(1): m.group(0) for m in re.finditer(r"## Fig\. (\S+) - .*?(?=\n## Fig\. |\Z)", GALLERY, re.S)}
WORDS = sorted({w for w in COLOUR_NAMES.values() if " " not in w})


def _drawn_colours(number):
    svg = (ROOT / "docs" / "figures" / f"fig_{number.replace('.', '_')}.svg").read_text().lower()
    return set(re.findall(r"(?:fill|stroke):\s*(#[0-9a-f]{6})", svg))


@pytest.mark.parametrize("number", sorted(SECTIONS))
def test_colour_words_name_drawn_colours(number):
    """Every colour word of the figure's description (Parameters, Chosen) names a colour of the language that
    the figure's SVG draws."""
    text = SECTIONS[number]
    text = "\n".join(line for line in text.splitlines() if line.startswith(("**Parameters:**", "**Chosen")))
    drawn = _drawn_colours(number)
    for word in WORDS:
        if re.search(rf"\b{word}\b", text, re.I):
            hexes = {h.lower() for h, w in COLOUR_NAMES.items() if w == word or w.endswith(" " + word)}
            assert hexes & drawn, f"Fig. {number} says {word!r} but draws none of {sorted(hexes)}"


@pytest.mark.parametrize("number", sorted(SECTIONS))
def test_parameters_lines_have_no_python_reprs(number):
    line = next(line for line in SECTIONS[number].splitlines() if line.startswith("**Parameters:**"))
    assert not re.search(r"\[\[|\bTrue\b|\bFalse\b|array\(", line), line


def test_fig_6_20_heading_counts_its_models():
    svg = (ROOT / "docs" / "figures" / "fig_6_20.svg").read_text()
    heading = next(line for line in SECTIONS["6.20"].splitlines() if line.startswith("## Fig."))
    assert "four tyre models" in heading or "4 tyre models" in heading
    assert svg.count("exact string") >= 1 and svg.count("von schlippe") >= 1


# ----------------------------------------------------------------------------- docs/landing_gear.md
LANDING = (ROOT / "docs" / "landing_gear.md").read_text()


def _row(start):
    return next(line for line in LANDING.splitlines() if line.startswith("| " + start))


def test_landing_gear_rows_cite_the_chart_of_their_case():
    """The |e| = t conclusion is shown by a chart drawn at e = -t, not by the e = -0.05 m one."""
    row = _row("|e| = pneumatic trail")
    assert "landing_gear_cpsi_V_t.png" in row and "landing_gear_cpsi_V_neg.png" not in row


def test_landing_gear_verdicts_are_no_stronger_than_the_evidence():
    """A difference of 0.0017 in zeta_min that reverses by 100 m/s does not reproduce a conclusion (I_z), and
    the c_y conclusion names the chart where c_y x 2 lowers zeta_min at every speed."""
    iz = _row("Small yaw moment of inertia")
    assert "**reproduced**" not in iz and "not decided" in iz
    cy = _row("More lateral stiffness acts like more track width")
    assert "**reproduced**" not in cy and "landing_gear_zeta_neg.png" in cy
