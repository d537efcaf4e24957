"""Shared helpers of the derivation scripts: headers, check records, tables.

The check record is :class:`book.checks.Check`, the one record of the derivations and the figures.
"""
from __future__ import annotations

from pathlib import Path

import sympy as sp

from book.checks import Check

__all__ = ["header", "Check", "print_table", "write_text", "equal"]


def header(script: str, comment: str = "#") -> str:
    """'Do not edit' header naming the script and tool versions (no timestamp)."""
    from shimmy_sym.symbolic.generate import header as _header
    return _header(script, comment)


def write_text(path: Path, text: str) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path


def equal(derived, printed) -> bool:
    """Exact symbolic equality: ``simplify(derived - printed) == 0``."""
    return sp.simplify(sp.sympify(derived) - sp.sympify(printed)) == 0


def print_table(title: str, checks: list[Check]) -> str:
    """Markdown table ``equation | derived == printed | note``; printed and returned."""
    rows = [f"### {title}", "", "| equation | derived == printed | note |", "|---|---|---|"]
    for c in checks:
        rows.append(f"| {c.equation} | {'yes' if c.ok else '**no** (erratum)'} | {c.note} |")
    text = "\n".join(rows) + "\n"
    print(text)
    return text
