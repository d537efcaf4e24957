"""Where the generated files and the compilation cache live (no sympy, no casadi)."""
from __future__ import annotations

import os
from pathlib import Path

__all__ = ["generated_dir", "cache_dir", "read_generated_text", "read_bounded", "MAX_FILE_BYTES"]


def generated_dir() -> Path:
    """Folder with the generated files.

    ``$SHIMMY_SYM_GENERATED`` if set; else the repository's top-level ``generated/`` (a source checkout or
    an editable install); else the copy packaged into the wheel (``shimmy_sym/_generated``).
    """
    env = os.environ.get("SHIMMY_SYM_GENERATED")
    if env:
        path = Path(env)
    else:
        here = Path(__file__).resolve().parents[1]          # the shimmy_sym package
        path = here.parent / "generated"
        if not (path / "MANIFEST.json").is_file():
            path = here / "_generated"
    if not (path / "MANIFEST.json").is_file():
        raise FileNotFoundError(f"no generated evaluators in {path}: run 'make derive'")
    return path


def cache_dir() -> Path:
    """Compilation cache, outside the repository (``$SHIMMY_SYM_CACHE``, else ``$XDG_CACHE_HOME/shimmy_sym``,
    else ``~/.cache/shimmy_sym``)."""
    env = os.environ.get("SHIMMY_SYM_CACHE")
    if env:
        return Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "shimmy_sym"


def read_generated_text(path: Path) -> str:
    """Text of a generated file without its ``#`` header lines.

    Parameters
    ----------
    path : Path
        A generated file.
    """
    lines = path.read_text().splitlines(keepends=True)
    return "".join(line for line in lines if not line.startswith("#"))


#: largest user file read (a parameter file, a model file): far above any real one, a bound on ``/dev/zero``
MAX_FILE_BYTES = 1 << 20


def read_bounded(path, what: str, limit: int = MAX_FILE_BYTES) -> bytes:
    """The bytes of a user file, read at most ``limit`` (+1, to tell a larger file): never an unbounded read.

    Parameters
    ----------
    path : str or Path
        The file (a pipe or a device is read up to the limit too).
    what : str
        What the file is, for the message (``"parameter file"``).
    limit : int
        Largest accepted size in bytes.

    Raises
    ------
    OSError
        The file cannot be opened or read (the caller words the message).
    ValueError
        The file holds more than ``limit`` bytes.
    """
    with open(path, "rb") as fh:
        data = fh.read(limit + 1)
    if len(data) > limit:
        raise ValueError(f"{what} {str(path)!r} is larger than {limit} bytes (MAX_FILE_BYTES): not a file "
                         "this program reads")
    return data
