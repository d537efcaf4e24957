"""Shared helpers of the derivation scripts: headers, check records, tables.

The check record is :class:`book.checks.Check`, the one record of the derivations and the figures.
"""
from __future__ import annotations

import os
from pathlib import Path

import sympy as sp

from book.checks import Check

__all__ = ["header", "Check", "print_table", "write_text", "equal"]


def header(script: str, comment: str = "#") -> str:
    """'Do not edit' header naming the script and tool versions (no timestamp)."""
    from shimmy_sym.symbolic.generate import header as _header
    return _header(script, comment)


def write_text(path: Path, text: str) -> Path:
    """Write ``text`` to ``path`` unless it already holds exactly that text (then it is not touched).

    Written atomically (a temporary file in the same folder, renamed over the old one), so an interrupted
    run never leaves a truncated generated file.
    """
    path.parent.mkdir(parents=True, exist_ok=True)
    try:
        if path.read_text() == text:
            return path
    except (OSError, UnicodeDecodeError):
        pass
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    try:
        tmp.write_text(text)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
    return path


def equal(derived, printed) -> bool:
    """Exact symbolic equality: ``derived - printed`` is zero.

    Decided by the cheapest exact test that can prove it: the expanded difference (polynomials), then the
    cancelled difference (rational functions), then ``simplify`` (anything else, e.g. square roots).  Each
    step only ever proves equality; ``False`` comes from ``simplify`` alone, as before.
    """
    diff = sp.sympify(derived) - sp.sympify(printed)
    if sp.expand(diff) == 0:
        return True
    if _nonzero_somewhere(diff):
        return False
    if sp.cancel(sp.together(diff)) == 0:
        return True
    return sp.simplify(diff) == 0


def _nonzero_somewhere(diff) -> bool:
    """True if ``diff`` is provably not identically zero: its exact value at a rational point is not zero.

    The point gives every symbol a distinct positive rational (inside every declared domain here); the value
    is exact (Rational) or an algebraic number evaluated to 50 digits, called non-zero only far above that
    precision.  A point that happens to be a zero, or lies outside the domain, proves nothing (False).
    """
    syms = sorted(diff.free_symbols, key=str)
    for shift in (0, 1):
        point = {s: sp.Rational(3 + 2 * i + shift, 7 + 3 * i) for i, s in enumerate(syms)}
        value = diff.xreplace(point)
        if value.is_Rational:
            if value != 0:
                return True
            continue
        if value.has(sp.zoo, sp.nan, sp.oo, -sp.oo) or value.free_symbols:
            continue
        number = value.evalf(50)
        if number.is_number and number.is_finite and abs(number) > sp.Float("1e-30", 50):
            return True
    return False


def print_table(title: str, checks: list[Check]) -> str:
    """Markdown table ``equation | derived == printed | note``; printed and returned."""
    rows = [f"### {title}", "", "| equation | derived == printed | note |", "|---|---|---|"]
    for c in checks:
        rows.append(f"| {c.equation} | {'yes' if c.ok else '**no** (erratum)'} | {c.note} |")
    text = "\n".join(rows) + "\n"
    print(text)
    return text
