"""The one output-path check and the one atomic writer of every ``shimmy`` subcommand (``shimmy sweep`` too).

:func:`check_output_path` runs before anything is computed: ``-o FILE`` must be a file name (not a folder) with
a suffix the subcommand writes, in an existing folder, not one of the input files, and - if it exists - a
regular file: a FIFO, a device node, or a symbolic link to one is refused (replacing it would destroy it; as
root, a link to ``/dev/null`` would replace ``/dev/null``).  :func:`atomic_output` writes into a temporary
file of the same folder and renames it over the target on success (the user's umask for a new file, the old
file's mode kept, fsync first); on any error the temporary is removed and the old file is left as it was.
"""
from __future__ import annotations

import contextlib
import os
import tempfile
from pathlib import Path

__all__ = ["check_output_path", "atomic_output", "same_file"]


def same_file(a: Path, b: Path) -> bool:
    """Whether two paths name the same file (a hard link, another spelling), or resolve to the same path.

    Parameters
    ----------
    a, b : Path
    """
    try:
        if a.exists() and b.exists():
            return os.path.samefile(a, b)
    except OSError:
        pass
    return a.resolve() == b.resolve()


def check_output_path(text: str, allowed, command: str | None, inputs=(), label: str = "-o") -> Path:
    """``-o text`` checked before any work (see the module docstring).

    Parameters
    ----------
    text : str
        The path as given.
    allowed : sequence of str
        Suffixes the subcommand writes (lower case, with the dot).
    command : str or None
        The subcommand (for the message); None for an API call.
    inputs : sequence of path-like
        The files the request reads (never overwritten).
    label : str
        How the path is named in messages: ``"-o"`` for the CLI, the argument's name for an API call.

    Returns
    -------
    Path

    Raises
    ------
    ValueError
        Any of the refusals, one line naming the path.
    """
    listing = ", ".join(allowed)
    path = Path(text)
    for source in inputs:
        if same_file(path, Path(source)):
            raise ValueError(f"{label} {text}: is the input file {source}; refusing to overwrite it")
    if text.endswith(("/", os.sep)) or path.is_dir():
        raise ValueError(f"{label} {text}: is a folder; give a file name ending in {listing}")
    suffix = path.suffix.lower()
    if suffix not in allowed:
        found = f"suffix {path.suffix!r}" if suffix else "a name without suffix"
        raise ValueError(f"{label} {text}: {command + ' ' if command else ''}writes {listing} files, got {found}")
    parent = path.parent
    if not parent.exists():
        raise ValueError(f"{label} {text}: folder {str(parent)!r} does not exist")
    if not parent.is_dir():
        raise ValueError(f"{label} {text}: {str(parent)!r} is not a folder")
    if path.exists() and not path.is_file():
        raise ValueError(f"{label} {text}: exists and is not a regular file")
    return path


@contextlib.contextmanager
def atomic_output(path: Path):
    """Yield a temporary path in the folder of ``path``; on success it replaces ``path`` (``os.replace``), on
    any error it is removed and ``path`` is left as it was.

    Parameters
    ----------
    path : Path
        The output (through a symbolic link: the file it points to is replaced).
    """
    target = Path(os.path.realpath(path))          # through a symlink: replace the file it points to
    try:
        fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=target.suffix)
        os.close(fd)
    except OSError as exc:
        raise OSError(exc.errno, f"cannot write {path}: {exc.strerror or exc}") from exc
    tmp = Path(tmp)
    try:
        yield tmp
        if target.exists():
            os.chmod(tmp, target.stat().st_mode & 0o7777)
        else:
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(tmp, 0o666 & ~umask)
        with open(tmp, "rb") as fh:
            os.fsync(fh.fileno())
        os.replace(tmp, target)
    except OSError as exc:
        with contextlib.suppress(OSError):
            tmp.unlink()
        raise OSError(exc.errno, f"cannot write {path}: {exc.strerror or exc}") from exc
    except BaseException:
        with contextlib.suppress(OSError):
            tmp.unlink()
        raise
