"""Findings live once (issue 24, item 5): one record each in book/findings.py, with its condition and
evidence, and README.md, docs/stability_charts.md, the gallery docs/figures.md and generated/ERRATA.md carry
the same text; the Fig. 6.2 tread-width damping threshold is recomputed here from the growth rates."""
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import minimize

import shimmy_sym as ss
from book.findings import BEGIN, END, FINDINGS, KAPPA_THRESHOLD_6_2, markdown, write_blocks

ROOT = Path(__file__).resolve().parent.parent
PAGES = ["README.md", "docs/stability_charts.md", "docs/figures.md", "generated/ERRATA.md"]


@pytest.mark.parametrize("page", PAGES)
def test_every_page_quotes_the_records(page):
    text = (ROOT / page).read_text()
    assert text.count(BEGIN) == 1 and text.count(END) == 1
    block = text.split(BEGIN + "\n")[1].split(END)[0]
    assert block == markdown()
    for f in FINDINGS:
        assert f.sentence() in block


def test_records_state_condition_and_evidence():
    keys = [f.key for f in FINDINGS]
    assert len(set(keys)) == len(keys)
    for f in FINDINGS:
        assert f.kind in ("conditional", "disagreement", "disagreement at light damping", "new result", "not decided")
        assert f.text and f.finding and f.evidence
    # the counts the README once repeated by hand (and let lag behind the gallery) are not restated
    readme = (ROOT / "README.md").read_text()
    assert "41 numbers" not in readme and "(it collapses only at k = 0.66)." not in readme


def test_write_blocks_refuses_a_page_without_markers(tmp_path):
    page = tmp_path / "x.md"
    page.write_text("no block\n")
    with pytest.raises(ValueError, match="no findings block"):
        write_blocks([page])
    page.write_text(f"a\n{BEGIN}\nold\n{END}\nb\n")
    assert write_blocks([page]) == [page] and page.read_text() == f"a\n{BEGIN}\n{markdown()}{END}\nb\n"


def _largest_oscillatory_growth(kappa, k=0.6):
    """Largest real part of a complex root of the single-point trailing wheel over the Fig. 6.2 box (grid,
    then Nelder-Mead from the five best nodes): > 0 while an oscillatory unstable area remains."""
    sp = ss.model("trailing_wheel", "single_point")
    V, e = np.meshgrid(np.linspace(0.05, 20, 160), np.linspace(-1, 5, 160))

    def growth(V, e):
        lam = sp.eigenvalues(V=V, e=e, k=k, kappa=kappa)
        return np.where(np.abs(lam.imag) > 1e-9, lam.real, -np.inf).max(axis=-1)
    g = growth(V, e)
    best = g.max()
    for i in np.argsort(g.ravel())[-5:]:
        r = minimize(lambda z: -growth(np.clip(z[0], 0.05, 20), np.clip(z[1], -1, 5)),
                     [V.ravel()[i], e.ravel()[i]], method="Nelder-Mead", options=dict(xatol=1e-6, fatol=1e-12))
        best = max(best, -r.fun)
    return best


def test_fig_6_2_kappa_threshold():
    """The record's threshold: an oscillatory unstable area remains 3 % below it and none 3 % above (the
    record states it to 3 significant figures: 0.0752)."""
    assert _largest_oscillatory_growth(0.97 * KAPPA_THRESHOLD_6_2) > 0
    assert _largest_oscillatory_growth(1.03 * KAPPA_THRESHOLD_6_2) < 0
