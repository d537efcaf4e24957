"""Where the generated files and the compilation cache live (no sympy, no casadi)."""
from __future__ import annotations

import os
from pathlib import Path

__all__ = ["generated_dir", "cache_dir", "read_generated_text"]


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
