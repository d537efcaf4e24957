"""The findings: statements of the text that the models do not reproduce as printed, or reproduce only under
a condition, and new results - each one record, with its condition and its evidence.

Every page that states a finding quotes it from here (issue 24): README.md and docs/stability_charts.md
between ``<!-- findings: begin -->`` / ``<!-- findings: end -->`` (:func:`write_blocks`, run by
``python -m book.findings``), the gallery docs/figures.md (:func:`markdown`, written with the gallery), and
generated/ERRATA.md (``derivations/errata.py``); tests/test_findings.py checks that the pages carry the same
text.  The numbers are the ones the gallery's checks compute; each figure function compares its computed value
with the record (a drift fails the check), so a record cannot outlive its evidence.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

__all__ = ["Finding", "FINDINGS", "KAPPA_THRESHOLD_6_2", "markdown", "write_blocks", "BEGIN", "END"]

KAPPA_THRESHOLD_6_2 = 0.0752
"""Fig. 6.2, single point, k = 0.6: the tread-width damping kappa* above which no oscillatory unstable area
remains in the gallery's box (bisection on the largest oscillatory growth rate over the box, a 200 x 200 grid
refined by Nelder-Mead: 0.07519; the gallery's own 240 x 240 bisection gives 0.075)."""


@dataclass(frozen=True)
class Finding:
    """One finding.

    Attributes
    ----------
    key : str
        Short identifier (stable; pages and tests refer to it).
    figure : str
        Where it is shown (figure number or page).
    kind : {"conditional", "disagreement", "new result", "not decided"}
        Holds only under the stated condition / not reproduced / a result the book does not state / the
        evidence does not decide.
    text : str
        What the book says.
    finding : str
        What the models show, with the condition and the numbers.
    evidence : str
        Where the numbers come from (the check, the chart).
    """

    key: str
    figure: str
    kind: str
    text: str
    finding: str
    evidence: str

    def sentence(self) -> str:
        """The finding as one Markdown list item (the text every page quotes)."""
        return (f"- **{self.figure}, {self.kind}** ({self.key}). The text: {self.text} The models: {self.finding} "
                f"Evidence: {self.evidence}")


FINDINGS = [
    Finding(
        "fig6.2-single-point-k0.6", "Fig. 6.2", "conditional",
        "with the single-point tyre model the unstable area \"vanishes all together\" at k = 0.6.",
        f"it does when the tread-width damping is kappa* >= {KAPPA_THRESHOLD_6_2} (e.g. the Example's 0.125 or "
        f"0.3); for kappa* < {KAPPA_THRESHOLD_6_2} an area remains (kappa* = 0.05: up to V = 2.73; kappa* = 0, "
        "the text under (6.13): up to V = 3.31, collapsing to the V -> 0 sliver of (6.21) only at k = 0.66). "
        "Condition: single point with a = 1, sigma = 3, t = 0.5 (sigma + a = 4), c_psi = 0, the gallery's box "
        "V 0.05-20, e -1...5.",
        "the gallery's Fig. 6.2 rows \"single point, k = 0.6\" (traced boundaries and a bisection in kappa*); "
        "the threshold recomputed from the growth rates in book/findings.py."),
    Finding(
        "fig6.2-single-point-too-stable-k0.1", "Fig. 6.2", "disagreement at light damping",
        "the single-point model is \"too stable\" compared with Von Schlippe.",
        "from k = 0.3 on its unstable area is smaller (by 2.5 % of the gallery's box); at k = 0.1 it is larger, "
        "by a small margin that depends on the box: 1.2 % of the gallery's box V 0.05-20, e -1...5 (box "
        "fractions 0.697 against 0.686), 3.1 % of V 0.05-10, 2.7 % of e -0.5...3 - and on the Von Schlippe "
        "normalisation this project chose (C_Falpha, t = 0.5 as the approximations). Every k = 0.1 area reaches "
        "the box's right edge V = 20 with all three tyre models, so the single point does not \"reach further "
        "right\".",
        "the gallery's Fig. 6.2 rows \"unstable area at k = ...: single point vs Von Schlippe\" (100 x 100 "
        "grid); the other boxes by the same count."),
    Finding(
        "table6.1-phase-lag", "Table 6.1 / Fig. 6.7", "disagreement",
        "the phase lag of the lateral displacement behind the yaw angle is \"about 90 deg\" at V = 9.6 and 28.5.",
        "107.8 deg and 110.5 deg, with the damping k = 0.25, kappa* = 1.0 chosen here (not printed), which "
        "reproduces the printed speeds, frequencies, wavelengths and amplitude ratios of Table 6.1.",
        "the gallery's Fig. 6.7 rows \"Table 6.1 at V = ...: phase lag\" (mode shapes on the boundary)."),
    Finding(
        "fig6.8m-not-on-the-safe-side", "Fig. 6.8m", "new result",
        "(Sec. 6.2, for the trailing wheel only) the straight-tangent approximation is on the safe side.",
        "for the fifth-order yaw-lateral system with gyroscopic coupling (the Fig. 6.8 parameters, c_y = 8) it "
        "is not: 2.4 % of the box is unstable with Von Schlippe (2.3 % with the exact string) but stable with "
        "the straight tangent (tolerance 0.5 %). The book does not claim the safe side for this system: this is "
        "a result of the reproduction, not an erratum.",
        "the gallery's Fig. 6.8m row \"memory tyres, c_y = 8: straight tangent on the safe side\" (90 x 90 grid)."),
]
"""Every finding, in the order the pages list them."""

BEGIN = "<!-- findings: begin (generated from book/findings.py by python -m book.findings; do not edit) -->"
END = "<!-- findings: end -->"


def markdown() -> str:
    """The findings as a Markdown list, the block every page quotes.

    Returns
    -------
    str
    """
    return "\n".join(f.sentence() for f in FINDINGS) + "\n"


def write_blocks(paths) -> list:
    """Replace the findings block of each page with :func:`markdown` (the page must have the markers).

    Parameters
    ----------
    paths : iterable of Path
        Markdown pages with a ``BEGIN`` ... ``END`` block.

    Returns
    -------
    list of Path
        The pages whose text changed.
    """
    changed = []
    pattern = re.compile(re.escape(BEGIN) + r"\n.*?" + re.escape(END), re.S)
    for path in map(Path, paths):
        text = path.read_text()
        if not pattern.search(text):
            raise ValueError(f"{path}: no findings block ({BEGIN!r} ... {END!r})")
        new = pattern.sub(lambda _: f"{BEGIN}\n{markdown()}{END}", text)
        if new != text:
            path.write_text(new)
            changed.append(path)
    return changed


if __name__ == "__main__":   # python -m book.findings: refresh the README's and the charts page's blocks
    root = Path(__file__).resolve().parent.parent
    for p in write_blocks([root / "README.md", root / "docs" / "stability_charts.md"]):
        print(f"wrote {p}")
