"""What a derivation depends on: its import closure inside the repository, digested for ``make derive``'s
"unchanged inputs, nothing to do" test (the digests are kept in ``generated/MANIFEST.json``).

The closure is found statically (every ``import`` and ``from ... import`` of the repository's own packages,
including those inside functions), so nothing is executed to learn it; the digest covers the text of every
file in it and the sympy/casadi versions named in the generated headers.
"""
from __future__ import annotations

import ast
import functools
import hashlib
from pathlib import Path

__all__ = ["ROOT", "PACKAGES", "import_closure", "inputs_digest", "file_digest"]

ROOT = Path(__file__).resolve().parent.parent
#: the repository's own top-level packages (anything else is a dependency, covered by its version)
PACKAGES = ("shimmy_sym", "derivations", "book")


def _module_file(name: str) -> Path | None:
    path = ROOT.joinpath(*name.split("."))
    for candidate in (path.with_suffix(".py"), path / "__init__.py"):
        if candidate.is_file():
            return candidate
    return None


def _package_of(path: Path) -> str:
    rel = path.relative_to(ROOT).with_suffix("")
    parts = list(rel.parts)
    return ".".join(parts[:-1] if parts[-1] != "__init__" else parts[:-1])


@functools.lru_cache(maxsize=None)
def _imported_names(path: Path) -> frozenset[str]:
    """Absolute dotted names a module imports (candidates: ``from X import Y`` gives X and X.Y)."""
    tree = ast.parse(path.read_text(), filename=str(path))
    package = _package_of(path)       # for a package's __init__.py: the package itself
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".") if package else []
                up = node.level - 1
                base = base[:len(base) - up] if up else base
                module = ".".join(base + ([node.module] if node.module else []))
            else:
                module = node.module or ""
            names.add(module)
            names.update(f"{module}.{alias.name}" for alias in node.names)
    return frozenset(n for n in names if n.split(".")[0] in PACKAGES)


def import_closure(module: str) -> list[str]:
    """Repository files (relative POSIX paths, sorted) that importing ``module`` can execute.

    Parameters
    ----------
    module : str
        Dotted module name inside the repository, e.g. ``"derivations.derive_delay"``.
    """
    seen: dict[Path, None] = {}
    todo = [module]
    while todo:
        name = todo.pop()
        parts = name.split(".")
        # a module's parent packages run first
        for i in range(1, len(parts) + 1):
            path = _module_file(".".join(parts[:i]))
            if path is not None and path not in seen:
                seen[path] = None
                todo.extend(_imported_names(path))
    return sorted(p.relative_to(ROOT).as_posix() for p in seen)


def file_digest(path: Path) -> str:
    """SHA-256 of a file's bytes (hex)."""
    return hashlib.sha256(path.read_bytes()).hexdigest()


def inputs_digest(modules, extra: str = "") -> str:
    """One digest of the closure of ``modules`` (file names and contents), the tool versions and ``extra``.

    Parameters
    ----------
    modules : iterable of str
        Dotted module names (their closures are joined).
    extra : str
        Anything else the result depends on (e.g. the digests of the derivations a check reads).
    """
    import casadi
    import sympy

    files = sorted(set().union(*(import_closure(m) for m in modules)))
    h = hashlib.sha256()
    h.update(f"sympy {sympy.__version__}\ncasadi {casadi.__version__}\n{extra}\n".encode())
    for rel in files:
        h.update(f"{rel}\n{file_digest(ROOT / rel)}\n".encode())
    return h.hexdigest()
