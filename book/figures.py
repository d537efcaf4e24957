"""The chapter's stability figures reproduced from the models (``make figures``).

Each figure function (one module per section of the chapter: :mod:`book.sec_6_2` trailing wheel,
:mod:`book.sec_6_3` yaw and lateral compliance, :mod:`book.sec_6_4` energy and tyre responses,
:mod:`book.sec_6_5` non-linear shimmy) registers itself with ``@figure("6.7")``
(:mod:`book.registry`) and returns a :class:`~book.common.FigureResult`: the matplotlib figure, the
book's caption, the parameters used (with the values the text does not give and this reproduction chose),
and the numbers checked against the text (:class:`~book.checks.Check`).
``python -m book.figures --out docs/figures`` (``make figures``) writes every figure as PNG and SVG and the
gallery page ``docs/figures.md``; this module is that command's entry, the work is in :mod:`book.gallery`.

The book's figures are not in the seed text (captions only), so every curve
here is computed; the checks are the numbers the text quotes.
"""
from __future__ import annotations

from book.gallery import FIGURES, GALLERY_ORDER, build, main, write_gallery

__all__ = ["FIGURES", "GALLERY_ORDER", "build", "write_gallery", "main"]

if __name__ == "__main__":
    raise SystemExit(main())
