"""The registry of reproduced figures: each figure function registers itself with ``@figure("6.7")``."""
from __future__ import annotations

__all__ = ["REGISTRY", "figure"]

REGISTRY: dict = {}
"""Figure number -> function returning a :class:`~book.common.FigureResult` (in registration order)."""


def figure(number: str):
    """Decorator: register the decorated function as the reproduction of book figure ``number``.

    Parameters
    ----------
    number : str
        The book's figure number, e.g. ``"6.7"`` (``"6.2b"`` for a detail not numbered in the book).

    Returns
    -------
    callable
        The decorator; it returns the function unchanged.
    """
    def register(fn):
        if number in REGISTRY:
            raise ValueError(f"figure {number!r} is registered twice ({REGISTRY[number].__name__}, {fn.__name__})")
        REGISTRY[number] = fn
        return fn
    return register
