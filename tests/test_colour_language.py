"""One colour language (issue 24, item 3): written down once (shimmy_sym/plotting/style.py, printed in
docs/stability_charts.md), and the same meaning has the same colour in every gallery figure.

The gallery's SVG files are read as drawn: red (the divergent area's colour) appears only as the fill of a
divergent area (and the stroke of that same area's edge); no figure draws a red line, and the red of the old
"Von Schlippe only" cells is gone.  The figure code takes its colours from the language, not from literals
that could drift ("C3", "tab:red", a hex red).
"""
import re
from pathlib import Path

import pytest

from shimmy_sym.plotting.style import COLOUR_LANGUAGE, DIVERGENT_COLOR, markdown_table

ROOT = Path(__file__).resolve().parent.parent
SVGS = sorted((ROOT / "docs" / "figures").glob("*.svg"))
STYLE = re.compile(r'style="([^"]*)"')
REDS = ("#d62728", "#de2d26", "#ff0000", "#e41a1c")     # the divergent red and the reds it was confused with


def test_the_table_is_in_the_charts_page():
    text = (ROOT / "docs" / "stability_charts.md").read_text()
    block = text.split("<!-- colour-language: begin -->\n")[1].split("<!-- colour-language: end -->")[0]
    assert block == markdown_table()
    meanings = [m for m, _, _ in COLOUR_LANGUAGE]
    assert len(set(meanings)) == len(meanings)
    # red is named for one meaning only: divergent (an area, or the divergent cells of a comparison map)
    reds = [(m, c) for m, c, _ in COLOUR_LANGUAGE if "red #" in c]
    assert reds[0][0] == COLOUR_LANGUAGE[1][0]
    assert all(m.startswith("divergent") or "divergent cells red" in c for m, c in reds), reds


@pytest.mark.parametrize("svg", SVGS, ids=[p.stem for p in SVGS])
def test_red_is_only_the_divergent_area(svg):
    """Every SVG element stroked in red also fills in the divergent red (the edge of that area): no red line,
    no red marker, no red cell of another meaning."""
    bad = []
    for style in STYLE.findall(svg.read_text()):
        props = dict(p.split(":", 1) for p in style.replace(" ", "").split(";") if ":" in p)
        fill, stroke = props.get("fill", "").lower(), props.get("stroke", "").lower()
        if stroke in REDS and fill != DIVERGENT_COLOR:
            bad.append(style)
        if fill in REDS and fill != DIVERGENT_COLOR:
            bad.append(style)
    assert not bad, bad[:3]


def test_figure_code_takes_its_colours_from_the_language():
    """No red literal, no colour of matplotlib's cycle ("C0" ... "C9", "tab:...") and no named hue ("g", "blue")
    whose meaning the language does not fix: conditions, modes, special points and rest positions take theirs
    from style.py too (black, white and greys are neutral)."""
    literal = re.compile(r'''(color|colors|mec|mfc|facecolor|edgecolor)\s*=\s*["'](red|r|g|b|c|m|y|green|blue|orange|purple|cyan|magenta)["']|["'](C[0-9]|tab:[a-z]+|#d62728|#de2d26)["']''')
    offenders = []
    for path in [*sorted((ROOT / "book").glob("*.py")), ROOT / "examples" / "landing_gear_study.py",
                 *sorted((ROOT / "shimmy_sym" / "plotting").glob("*.py")),
                 *sorted((ROOT / "shimmy_sym" / "views").glob("*.py"))]:
        if path.name == "style.py":
            continue
        for n, line in enumerate(path.read_text().splitlines(), 1):
            if literal.search(line):
                offenders.append(f"{path.name}:{n}: {line.strip()}")
    assert not offenders, offenders
