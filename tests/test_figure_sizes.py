"""Sizes (issue 24, item 7): every figure of the docs is readable at page width (~820 px) - at most 2000 px
wide at 200 dpi (10 in: a 7 pt label is then at least ~8 px on the page) - and written at 200 dpi, including
the landing-gear charts and the probability chart of docs/sweeps.md."""
from pathlib import Path

import pytest
from PIL import Image

ROOT = Path(__file__).resolve().parent.parent
PNGS = sorted((ROOT / "docs" / "figures").glob("*.png")) + [ROOT / "docs" / "shimmy_probability.png"]
MAX_WIDTH = 2000   # px at 200 dpi


@pytest.mark.parametrize("png", PNGS, ids=[p.stem for p in PNGS])
def test_figure_fits_the_page_at_200_dpi(png):
    with Image.open(png) as im:
        width, _ = im.size
        dpi = im.info.get("dpi", (0, 0))
    assert width <= MAX_WIDTH, f"{png.name}: {width} px wide (limit {MAX_WIDTH})"
    assert round(dpi[0]) == 200, f"{png.name}: {dpi[0]:.0f} dpi"
