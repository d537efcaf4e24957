"""Stated limits of a request: its memory is estimated before the work starts and refused above a limit.

Sizes that the API allows (a sweep axis of 2e9 values, ``n = 2**33`` samples, a chart of 100000 nodes per
axis, ``is_stable`` on a 2^40-point broadcast view) would otherwise end in a ``MemoryError`` traceback after
minutes of work, or in the machine swapping.  Every such entry point estimates the bytes it will hold at once
(its answer and its largest temporaries) and calls :func:`check_memory` first: above :func:`max_memory` the
request is a one-line ``ValueError`` naming the size, the estimate and the limit.

The limit is ``$SHIMMY_SYM_MAX_MEMORY`` (bytes, or with a suffix ``K``, ``M``, ``G``, ``T``: ``16G``), else
:data:`DEFAULT_MAX_MEMORY`: half the physical memory (at most 64 GiB; 8 GiB where it cannot be read).
Streaming paths (``sweep(chunks=...)``, the blocks of ``is_stable``) hold O(block) and are not limited by the
number of points beyond the answer itself.
"""
from __future__ import annotations

import os
import re

__all__ = ["DEFAULT_MAX_MEMORY", "max_memory", "check_memory", "format_bytes"]


def _physical_memory() -> int | None:
    try:
        return int(os.sysconf("SC_PAGE_SIZE")) * int(os.sysconf("SC_PHYS_PAGES"))
    except (ValueError, OSError, AttributeError):
        return None


#: the limit without ``$SHIMMY_SYM_MAX_MEMORY``: half the physical memory, at most 64 GiB (8 GiB if unknown)
DEFAULT_MAX_MEMORY = min(64 << 30, (_physical_memory() or (16 << 30)) // 2)

_UNITS = {"": 1, "K": 1 << 10, "M": 1 << 20, "G": 1 << 30, "T": 1 << 40}


def max_memory() -> int:
    """The memory limit of one request in bytes (``$SHIMMY_SYM_MAX_MEMORY``, else :data:`DEFAULT_MAX_MEMORY`).

    Raises
    ------
    ValueError
        ``$SHIMMY_SYM_MAX_MEMORY`` is not a positive size.
    """
    text = os.environ.get("SHIMMY_SYM_MAX_MEMORY", "").strip()
    if not text:
        return DEFAULT_MAX_MEMORY
    m = re.fullmatch(r"(\d+(?:\.\d*)?)\s*([KMGT]?)i?B?", text, flags=re.IGNORECASE)
    if not m or float(m.group(1)) <= 0:
        raise ValueError(f"SHIMMY_SYM_MAX_MEMORY must be a positive size in bytes (suffix K, M, G or T allowed), "
                         f"got {text!r}")
    return int(float(m.group(1)) * _UNITS[m.group(2).upper()])


def format_bytes(n: float) -> str:
    """``n`` bytes as a short text (``"16 GiB"``).

    Parameters
    ----------
    n : float
        Bytes.
    """
    for unit, size in (("TiB", 1 << 40), ("GiB", 1 << 30), ("MiB", 1 << 20), ("KiB", 1 << 10)):
        if n >= size:
            return f"{n / size:.3g} {unit}"
    return f"{int(n)} B"


def check_memory(what: str, nbytes: float) -> None:
    """Refuse a request whose estimated memory exceeds :func:`max_memory`.

    Parameters
    ----------
    what : str
        The request and its size, e.g. ``"sweep of 8589934592 points"``.
    nbytes : float
        The estimated bytes held at once.

    Raises
    ------
    ValueError
        The estimate exceeds the limit (the message names the size, the estimate and the limit).
    """
    limit = max_memory()
    if nbytes > limit:
        raise ValueError(f"{what} needs about {format_bytes(nbytes)} of memory, more than the limit "
                         f"{format_bytes(limit)} (SHIMMY_SYM_MAX_MEMORY): make it smaller, or raise the limit")
