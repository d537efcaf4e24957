"""Text that matches the picture (issue 24, item 4): a colour the gallery names for a figure is a colour that
figure draws (read from its SVG), the Parameters lines carry no Python reprs, and counted words match."""
import re
from pathlib import Path

import numpy as np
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
    return next(line for line in LANDING.splitlines() if line.startswith("| " + start.replace("|", "\\|")))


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


# ----------------------------------------------------------------------------- Parameters vs the drawn data
DRAWN = "**Drawn at (read from the figure's charts):** "
TEXT_ALIASES = {"kappa": "kappa*", "beta": "beta_gyr"}
NUMBER = r"-?\d+(?:\.\d+)?"


def _drawn_values(section):
    """The Drawn line of a section (generated from the charts' recorded parameters): name -> set of values,
    the union over its models, axis names -> (lo, hi)."""
    line = next((ln for ln in section.splitlines() if ln.startswith(DRAWN)), None)
    if line is None:
        return None, None
    values, axes = {}, {}
    for part in line[len(DRAWN):].split(" | "):
        fixed, ranges = part.split(": ", 1)[1].rsplit("; axes ", 1)
        for name, vals in re.findall(rf"([A-Za-z_*]+) = ((?:{NUMBER}(?:e[-+]\d+)?(?:, )?)+)(?=, [A-Za-z_*]+ = |$)",
                                     fixed):
            values.setdefault(name, set()).update(float(v) for v in vals.rstrip(", ").split(", "))
        for name, lo, hi in re.findall(rf"([A-Za-z_*]+) = ({NUMBER}) \.\.\. ({NUMBER})", ranges):
            axes[name] = (min(float(lo), axes.get(name, (np.inf,))[0]), max(float(hi), axes.get(name, (0, -np.inf))[1]))
    return values, axes


def _printed_values(line, names):
    """``name = v1, v2 ... vn`` statements of a Parameters line for the given names (chains ``k = kappa* = 0``
    give every name the values; ``c_y/m = 2`` is not ``m = 2``)."""
    pattern = "|".join(sorted((re.escape(n) for n in names), key=len, reverse=True))
    chain = rf"(?<![\w*/])((?:(?:{pattern})\s*=\s*)+)({NUMBER}(?:\s*(?:,|and|\.\.\.)\s*{NUMBER}(?!\d|\.\d))*)"
    out = []
    for names_part, nums in re.findall(chain, line):
        for name in re.findall(rf"({pattern})\s*=", names_part):
            out += [(TEXT_ALIASES.get(name, name), v) for v in re.findall(NUMBER, nums)]
    return out


def _agrees(printed: str, drawn) -> bool:
    decimals = len(printed.split(".")[1]) if "." in printed else 0
    return any(abs(float(printed) - v) <= 0.5 * 10 ** -decimals + 1e-12 for v in drawn)


CHARTED = sorted(n for n, s in SECTIONS.items() if DRAWN in s)


def test_chart_figures_record_what_they_draw():
    """Every stability-chart figure of the gallery has its Drawn line (read from the charts' Axes)."""
    assert {"6.2", "6.3", "6.4", "6.6", "6.7", "6.8", "6.11", "6.12", "6.16"} <= set(CHARTED), CHARTED


@pytest.mark.parametrize("number", CHARTED)
def test_parameters_line_states_the_values_drawn(number):
    """Every value the hand-written Parameters line gives a chart parameter is a value the figure's charts are
    drawn at (to the printed digits): a level, a fixed value or a model default; a value of an axis parameter
    (a place on the chart, e.g. 'below V = 0.13') lies on the axis."""
    values, axes = _drawn_values(SECTIONS[number])
    line = next(ln for ln in SECTIONS[number].splitlines() if ln.startswith("**Parameters:**"))
    names = set(values) | set(axes) | {k for k, v in TEXT_ALIASES.items() if v in values}
    bad = []
    for name, v in _printed_values(line, names):
        if name in axes:
            lo, hi = axes[name]
            if not _agrees(v, {min(max(float(v), lo), hi)}):
                bad.append(f"{name} = {v} (axis {lo} ... {hi})")
            continue
        drawn = values.get(name, set())
        if not _agrees(v, drawn):
            bad.append(f"{name} = {v} (drawn: {sorted(drawn)})")
    assert not bad, f"Fig. {number}: " + "; ".join(bad)


def test_parameters_check_reads_lists_ranges_and_chains():
    """The reader of the Parameters lines itself: lists, '...' ranges, chains, 'c_y/m' and a wrong value."""
    section = ("**Parameters:** a = 1, sigma = 4, k = 0 ... 0.4. k = kappa* = 0; c_y = 1 (c_y/m = 2).\n\n"
               + DRAWN + "m-x: a = 1, sigma = 3, k = 0, 0.2, 0.4, kappa = 0, c_y = 1, m = 0.5; axes V = 0.05 ... 20")
    values, axes = _drawn_values(section)
    assert values["sigma"] == {3.0} and values["k"] == {0.0, 0.2, 0.4} and axes == {"V": (0.05, 20.0)}
    line = section.splitlines()[0]
    printed = _printed_values(line, set(values) | set(axes) | {"kappa*"})
    assert printed == [("a", "1"), ("sigma", "4"), ("k", "0"), ("k", "0.4"), ("k", "0"), ("kappa*", "0"),
                       ("c_y", "1")]
    assert not _agrees("4", values["sigma"]) and _agrees("0.4", values["k"]) and _agrees("0.50", {0.5})


def test_every_check_row_has_four_cells():
    """A '|' inside a cell (|F|, |Re|) is escaped: every row of the check tables has its four cells."""
    bad = [ln[:80] for ln in GALLERY.splitlines()
           if ln.startswith("| ") and not ln.startswith("| checked |")
           and len(re.split(r"(?<!\\)\|", ln)) - 2 != 4]
    assert not bad, bad
