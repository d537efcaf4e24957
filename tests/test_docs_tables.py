"""Every Markdown table of the documentation renders as written: each row has its header's number of cells.

A '|' inside a cell (|F|, `-Re/|root|`, |e|) splits the row in GitHub-flavoured Markdown, code spans included,
unless it is escaped as '\\|'; the gallery and the landing-gear page escape what they generate, the hand-written
pages by hand.
"""
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PAGES = sorted((ROOT / "docs").glob("*.md")) + [ROOT / "README.md", ROOT / "generated" / "ERRATA.md"]


def _cells(line: str) -> int:
    return len(re.split(r"(?<!\\)\|", line.strip())) - 2


def _broken_rows(text: str):
    lines, bad, fenced = text.splitlines(), [], False
    for i, line in enumerate(lines):
        if line.startswith("```"):
            fenced = not fenced
        if fenced or not (i and re.fullmatch(r"\|[-:| ]+\|", line) and lines[i - 1].startswith("|")):
            continue
        n, j = _cells(lines[i - 1]), i + 1
        while j < len(lines) and lines[j].startswith("|"):
            if _cells(lines[j]) != n:
                bad.append(f"line {j + 1}: {_cells(lines[j])} cells, header {n}: {lines[j][:70]}")
            j += 1
    return bad


def test_the_reader_finds_a_split_row():
    assert _broken_rows("| a | b |\n|---|---|\n| x |y| | z |\n") and not _broken_rows("| a | b |\n|---|---|\n| \\|x\\| | z |\n")


@pytest.mark.parametrize("page", PAGES, ids=[p.name for p in PAGES])
def test_table_rows_have_their_header_cells(page):
    bad = _broken_rows(page.read_text())
    assert not bad, f"{page.name}: " + "; ".join(bad[:3])
