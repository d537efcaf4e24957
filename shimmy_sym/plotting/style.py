"""The colour language of every chart and gallery figure: one meaning, one colour (and style).

:data:`COLOUR_LANGUAGE` is the table; docs/stability_charts.md prints it (:func:`markdown_table`, checked by
tests/test_colour_language.py), the drawing code (:mod:`shimmy_sym.plotting.draw`, ``criticality``,
``cycle_chart``) and the book's figures (:mod:`book`) take their colours from the names below, so the same
meaning has the same colour everywhere.  Red is reserved for divergent instability (a real root in the right
half plane); grey areas are oscillatory instability (shimmy); levels of a swept parameter take the
perceptually ordered viridis map; auxiliary lines (asymptotes, reference values, iso-lines, shifted axes) are
thin, grey, long-dashed and labelled, never in a boundary's style.
"""
from __future__ import annotations

__all__ = ["COLOUR_LANGUAGE", "OSCILLATORY_COLOR", "DIVERGENT_COLOR", "DIVERGENT_TINT", "BOUNDARY_COLOR", "SOFT_COLOR",
           "HARD_COLOR",
           "BISTABLE_COLOR", "FOLD_COLOR", "AUXILIARY_STYLE", "AUXILIARY_COLOR", "REFERENCE_COLOR", "TYRE_COLORS",
           "STABLE_COLOR", "UNSTABLE_CYCLE_COLOR", "BOTH_UNSTABLE_COLOR", "TANGENT_ONLY_COLOR",
           "MEMORY_ONLY_COLOR", "CONDITION_COLORS", "MODE_COLORS", "SPECIAL_POINT_COLORS", "REST_COLOR", "TYRE_LINESTYLES", "LINESTYLE_NAMES", "COLOUR_NAMES",
           "markdown_table", "write_colour_table"]

OSCILLATORY_COLOR = "#7f7f7f"     # grey: oscillatory instability (shimmy), an area
DIVERGENT_COLOR = "#d62728"       # red: divergent instability (a real root), an area; reserved
DIVERGENT_TINT = "#f1b3b4"        # the same red as drawn at alpha 0.35 on white (for opaque cells, e.g. 6.6m)
BOUNDARY_COLOR = "#000000"        # black: the boundary of a one-level chart
SOFT_COLOR = "#1f77b4"            # blue band: soft (supercritical) onset
HARD_COLOR = "#ff7f0e"            # orange dashed band: hard (subcritical) onset
BISTABLE_COLOR = "#e6a700"        # amber area: bistable (stable straight running and a stable cycle)
FOLD_COLOR = "#b35900"            # brown line: fold of cycles (the bistable region's edge)
AUXILIARY_COLOR = "#737373"       # grey thin long-dashed line: asymptotes, reference values, iso-lines
AUXILIARY_STYLE = dict(color=AUXILIARY_COLOR, linewidth=0.7, linestyle=(0, (6, 3)))
REFERENCE_COLOR = "#000000"       # black markers: the book's printed values, the points checked
STABLE_COLOR = "#0072b2"          # blue: a stable cycle / a decaying motion (Sec. 6.5)
UNSTABLE_CYCLE_COLOR = "#cc79a7"  # reddish purple: an unstable cycle / a growing motion (Sec. 6.5; not red)
TYRE_COLORS = {"straight_tangent": "#000000", "single_point": "#0072b2", "von_schlippe": "#009e73",
               "exact_string": "#cc79a7"}
"""One hue per tyre model where models are compared by colour (Okabe-Ito, colour-blind safe)."""
TYRE_LINESTYLES = {"straight_tangent": "--", "single_point": "-.", "von_schlippe": (0, (6, 1.5, 1, 1.5, 1, 1.5)),
                   "exact_string": (0, (9, 2.5))}
"""One line style per tyre model wherever a model is drawn beside another: over a chart's base model (which
is solid, with its levels' markers and hatched areas) and in the model comparisons (Figs 5.27, 6.20, with the
model's colour).  Solid is the base model's, bold dashes the divergent boundary's, dotted a separating
curve's, thin grey long dashes an auxiliary line's."""
LINESTYLE_NAMES = {"-": "solid", "--": "dashed", "-.": "dash-dot", ":": "dotted",
                   TYRE_LINESTYLES["von_schlippe"]: "dash-dot-dot", TYRE_LINESTYLES["exact_string"]: "long-dashed"}
"""The word a description uses for each line style."""
BOTH_UNSTABLE_COLOR = "#999999"   # tyre-model comparison maps: unstable with both models (grey: oscillatory)
TANGENT_ONLY_COLOR = "#dddddd"    # unstable with the straight tangent only (conservative): light grey
MEMORY_ONLY_COLOR = "#00664a"     # unstable with the memory tyre only (tangent unsafe): dark Von Schlippe green
CONDITION_COLORS = ("#332288", "#44aa99", "#999933", "#aa4499")
"""Lines of closed-form conditions the text prints (e.g. H_2 = 0 (6.47), c_psi2 (6.58)), in the order a figure
draws them: indigo, teal, olive, magenta (Paul Tol's muted scheme, colour-blind safe); none is a colour with
another meaning here (no red, no grey, no viridis level).  A printed condition that is the divergent boundary
(a_n = 0) is drawn as that boundary: black, dashed."""
MODE_COLORS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22")
"""One colour per tracked mode, in mode order (matplotlib's tab10 without its grey and red, which mean the
oscillatory and divergent areas): modes along speed, mode shapes, root loci, animations."""
REST_COLOR = "#117733"           # dark green thick line: rest positions with dry friction (Sec. 6.5, Fig. 6.27)
SPECIAL_POINT_COLORS = {"bautin": "#000000", "double_hopf": "#9467bd", "zero_hopf": "#17becf",
                        "bogdanov_takens": "#2ca02c"}
"""Markers of the special points of the criticality (circle, square, diamond, triangle)."""

COLOUR_NAMES = {OSCILLATORY_COLOR: "grey", DIVERGENT_COLOR: "red", BOUNDARY_COLOR: "black", SOFT_COLOR: "blue",
                HARD_COLOR: "orange", BISTABLE_COLOR: "amber", FOLD_COLOR: "brown", AUXILIARY_COLOR: "grey",
                DIVERGENT_TINT: "red", STABLE_COLOR: "blue", UNSTABLE_CYCLE_COLOR: "purple",
                TYRE_COLORS["von_schlippe"]: "green",
                BOTH_UNSTABLE_COLOR: "grey", TANGENT_ONLY_COLOR: "light grey", MEMORY_ONLY_COLOR: "dark green",
                CONDITION_COLORS[0]: "indigo", CONDITION_COLORS[1]: "teal", CONDITION_COLORS[2]: "olive",
                CONDITION_COLORS[3]: "magenta", REST_COLOR: "dark green"}
"""The word a description uses for each colour of the language."""

COLOUR_LANGUAGE = [
    # (meaning, colour, how it is drawn)
    ("oscillatory instability (shimmy): unstable area, one level", "grey #7f7f7f", "fill, alpha 0.35"),
    ("divergent instability (a real root > 0): unstable area", "red #d62728 (reserved)",
     "fill, alpha 0.35; one area for all levels"),
    ("stability boundary, one level", "black", "solid 1.3 pt; divergent part bold dashes (2.4 pt)"),
    ("levels of a swept parameter", "viridis 0 ... 0.82 (dark to light)",
     "line + marker (o s ^ D v ...) + hatched band inside the level's unstable area"),
    ("curve that only separates unstable regions", "its level's colour", "thin dotted"),
    ("tyre models drawn together", "line style per model: the chart's base model solid; straight tangent dashed, "
     "single point dash-dot, Von Schlippe dash-dot-dot, exact string long-dashed",
     "colour by model (straight tangent black, single point blue #0072b2, Von Schlippe green #009e73, exact "
     "string purple #cc79a7) where models are compared by colour (Figs 5.27, 6.20)"),
    ("tyre-model comparison maps (6.6m-6.8m)", "grey #999999 both, light grey #dddddd tangent only, "
     "dark green #00664a memory tyre only; divergent cells red #f1b3b4 (the red at alpha 0.35)",
     "opaque areas, edges where each model's root count changes"),
    ("soft (supercritical) onset", "blue #1f77b4", "wide band under the boundary"),
    ("hard (subcritical) onset", "orange #ff7f0e", "wide dashed band under the boundary"),
    ("bistable region (stable straight running and a stable cycle)", "amber #e6a700",
     "fill, alpha 0.35; its edge, the fold of cycles, brown #b35900"),
    ("limit-cycle branch by continuation (Figs 6.26, 6.29)", "brown #b35900 (the folds' colour)",
     "solid stable, dashed unstable, triangle: fold"),
    ("stable cycle / decaying motion (Sec. 6.5)", "blue #0072b2", "line or marker"),
    ("unstable cycle / growing motion (Sec. 6.5)", "purple #cc79a7", "line or marker (not red)"),
    ("auxiliary line: asymptote, reference value, iso-line, shifted axis", "grey #737373",
     "thin (0.7 pt) long dashes, always labelled"),
    ("closed-form conditions printed in the text (H_2 = 0, c_psi2, ...)",
     "indigo #332288, teal #44aa99, olive #999933, magenta #aa4499, in drawing order",
     "thin solid line, named with its equation; a printed a_n = 0 is the divergent boundary: black bold dashes"),
    ("modes (along speed, shapes, root loci, animations)", "mode 1 #1f77b4, 2 #ff7f0e, 3 #2ca02c, 4 #9467bd, "
     "5 #8c564b, 6 #e377c2, 7 #17becf, 8 #bcbd22", "line per tracked mode, the same colour in every panel"),
    ("special points of the criticality", "Bautin black, double-Hopf #9467bd, zero-Hopf #17becf, "
     "Bogdanov-Takens #2ca02c", "markers: circle, square, diamond, triangle"),
    ("rest positions with dry friction (abs(f*(psi)) <= K, Sec. 6.5)", "dark green #117733", "thick line"),
    ("the book's printed values, the points checked", "black", "markers (star, circle)"),
    ("frequency and level labels", "the colour of their curve", "text at the curve point it states"),
]
"""The colour language: (meaning, colour, how it is drawn), the table of docs/stability_charts.md."""


def markdown_table() -> str:
    """The colour language as the Markdown table printed in docs/stability_charts.md.

    Returns
    -------
    str
    """
    rows = ["| meaning | colour | drawn as |", "|---|---|---|"]
    rows += [f"| {m} | {c} | {d} |" for m, c, d in COLOUR_LANGUAGE]
    return "\n".join(rows) + "\n"


BEGIN, END = "<!-- colour-language: begin -->\n", "<!-- colour-language: end -->"


def write_colour_table(path):
    """Replace the colour-language table of a Markdown page (between ``<!-- colour-language: begin -->`` and
    ``<!-- colour-language: end -->``) by :func:`markdown_table` (``make docs``: docs/stability_charts.md).

    Parameters
    ----------
    path : str or Path

    Raises
    ------
    ValueError
        If the page lacks the two markers.
    """
    from pathlib import Path
    path = Path(path)
    text = path.read_text()
    if text.count(BEGIN) != 1 or text.count(END) != 1 or text.index(BEGIN) > text.index(END):
        raise ValueError(f"{path}: needs one {BEGIN.strip()!r} line followed by one {END!r} line")
    head, rest = text.split(BEGIN)
    tail = rest.split(END, 1)[1]
    new = head + BEGIN + markdown_table() + END + tail
    if new != text:
        path.write_text(new)


if __name__ == "__main__":   # python -m shimmy_sym.plotting.style: print the table
    print(markdown_table(), end="")
