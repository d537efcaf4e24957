"""The chapter's stability figures reproduced from the models (``make figures``).

Each figure function (one module per section of the chapter: :mod:`book.sec_6_2` trailing wheel,
:mod:`book.sec_6_3` yaw and lateral compliance, :mod:`book.sec_6_4` energy and tyre responses,
:mod:`book.sec_6_5` non-linear shimmy) registers itself with ``@figure("6.7")``
(:mod:`book.registry`) and returns a :class:`~book.common.FigureResult`: the matplotlib figure, the
book's caption, the parameters used (with the values the text does not give and this reproduction chose),
and the numbers checked against the text (:class:`~book.checks.Check`).
``python -m book.figures --out docs/figures`` writes every figure as PNG and SVG and the gallery page
``docs/figures.md`` (:mod:`book.gallery`).

The book's figures are not in the seed text (captions only), so every curve
here is computed; the checks are the numbers the text quotes.
"""
from __future__ import annotations

from book import sec_6_2, sec_6_3, sec_6_4, sec_6_5  # noqa: F401 (importing a section registers its figures)
from book.registry import REGISTRY

__all__ = ["FIGURES", "GALLERY_ORDER"]

GALLERY_ORDER = ("6.2", "6.3", "6.4", "6.6", "6.7", "6.8", "6.9", "6.10", "6.11", "6.12", "6.13", "6.14", "6.15",
                 "6.16", "6.17", "6.18", "6.19", "6.20", "6.21", "5.27", "6.2b", "6.25", "6.26", "6.27", "6.28",
                 "6.29", "6.30")
"""The gallery's order: the linear sections, the two supplements (Fig. 5.27's tyre responses, the low-speed
detail 6.2b), then Sec. 6.5."""

if set(GALLERY_ORDER) != set(REGISTRY) or len(GALLERY_ORDER) != len(REGISTRY):
    raise RuntimeError(f"GALLERY_ORDER {GALLERY_ORDER} does not list the registered figures {list(REGISTRY)}")

FIGURES = {number: REGISTRY[number] for number in GALLERY_ORDER}
"""Figure number -> figure function, in gallery order."""

if __name__ == "__main__":
    from book.gallery import main
    raise SystemExit(main())
