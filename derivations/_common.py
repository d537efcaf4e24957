"""Shared helpers of the derivation scripts: headers, check records, tables."""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import casadi
import sympy as sp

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


@dataclass
class Check:
    """One comparison of a derived result with the printed one.

    ``erratum`` holds the evidence when derivation and print disagree:
    printed form, derived form and the published number that decides.
    """

    equation: str
    ok: bool
    note: str = ""
    printed: str = ""
    derived: str = ""
    evidence: str = ""
    extra: dict = field(default_factory=dict)


def print_table(title: str, checks: list[Check]) -> str:
    """Markdown table ``equation | derived == printed | note``; printed and returned."""
    rows = [f"### {title}", "", "| equation | derived == printed | note |", "|---|---|---|"]
    for c in checks:
        rows.append(f"| {c.equation} | {'yes' if c.ok else '**no** (erratum)'} | {c.note} |")
    text = "\n".join(rows) + "\n"
    print(text)
    return text
