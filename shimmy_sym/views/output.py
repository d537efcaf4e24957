"""Output files of the views (animations, reports): checked before any work, written atomically.

The ``shimmy`` command's ``-o`` check and writer (:mod:`shimmy_sym.outputs`), with the argument's name in the
messages: a file (not a folder) in an existing folder, with a
suffix the writer produces, never one of the input files; written to a temporary file in the same folder and
moved over the target only when complete (an error leaves the target as it was).
"""
from __future__ import annotations

import os
from pathlib import Path

from shimmy_sym.outputs import atomic_output, check_output_path

__all__ = ["check_output", "atomic"]


def check_output(path, suffixes, inputs=(), what: str = "output") -> Path:
    """The output path, checked; ``ValueError`` naming it and what is allowed otherwise.

    Parameters
    ----------
    path : str or Path
        The file to write.
    suffixes : tuple of str
        Allowed suffixes (lower case, with the dot).
    inputs : sequence of str or Path
        Files read by the request (never overwritten).
    what : str
        Name of the argument (for messages).

    Returns
    -------
    Path
    """
    if not isinstance(path, (str, os.PathLike)):
        raise ValueError(f"{what} must be a file path ending in {', '.join(suffixes)}, got {path!r}")
    return check_output_path(os.fspath(path), suffixes, None, inputs, label=what)


def atomic(path):
    """Yield a temporary path beside ``path``; on success it replaces ``path``, on any error it is removed
    (:func:`shimmy_sym.outputs.atomic_output`, the CLI's writer).

    Parameters
    ----------
    path : str or Path
    """
    return atomic_output(Path(path))
