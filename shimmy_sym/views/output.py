"""Output files of the views (animations, reports): checked before any work, written atomically.

The same rules as the ``shimmy`` command's ``-o`` checks: a file (not a folder) in an existing folder, with a
suffix the writer produces, never one of the input files; written to a temporary file in the same folder and
moved over the target only when complete (an error leaves the target as it was).
"""
from __future__ import annotations

import contextlib
import os
import tempfile
from pathlib import Path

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
    text = os.fspath(path)
    p = Path(text)
    for source in inputs:
        try:
            same = p.exists() and Path(source).exists() and os.path.samefile(p, source)
        except OSError:
            same = False
        if same or p.resolve() == Path(source).resolve():
            raise ValueError(f"{what} {text}: is the input file {source}; refusing to overwrite it")
    if text.endswith(("/", os.sep)) or p.is_dir():
        raise ValueError(f"{what} {text}: is a folder; give a file name ending in {', '.join(suffixes)}")
    if p.suffix.lower() not in suffixes:
        found = f"suffix {p.suffix!r}" if p.suffix else "a name without suffix"
        raise ValueError(f"{what} {text}: writes {', '.join(suffixes)} files, got {found}")
    if not p.parent.exists():
        raise ValueError(f"{what} {text}: folder {str(p.parent)!r} does not exist")
    if not p.parent.is_dir():
        raise ValueError(f"{what} {text}: {str(p.parent)!r} is not a folder")
    if p.exists() and not p.is_file():
        raise ValueError(f"{what} {text}: exists and is not a regular file")
    return p


@contextlib.contextmanager
def atomic(path):
    """Yield a temporary path beside ``path``; on success it replaces ``path``, on any error it is removed.

    Parameters
    ----------
    path : str or Path
    """
    target = Path(os.path.realpath(path))
    fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=target.suffix)
    os.close(fd)
    tmp = Path(tmp)
    try:
        yield tmp
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, target.stat().st_mode & 0o7777 if target.exists() else 0o666 & ~umask)
        os.replace(tmp, target)
    except BaseException:
        with contextlib.suppress(OSError):
            tmp.unlink()
        raise
