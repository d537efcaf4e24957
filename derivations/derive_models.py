"""Derive every built-in model through the generic pipeline and write its evaluators.

Outputs per model variant ``<key>``: ``<key>.casadi`` (serialised casadi Function,
nested form), ``c/<key>.c`` (C source of its vectorised map), ``c/<key>.kernel.c`` (the SIMD
structure-of-arrays kernel of the same graph, :mod:`shimmy_sym.symbolic.kernel`), ``<key>.json``
(metadata read by the numeric side, LaTeX strings included) and
``latex/<model>.tex`` (every derived condition).
"""
from __future__ import annotations

from pathlib import Path

from shimmy_sym.symbolic.generate import latex_entries, tex, tex_text, variant_files
from shimmy_sym.symbolic.models import TYRES
from shimmy_sym.symbolic.pipeline import derive

from derivations._common import header, write_text

SCRIPT = "derivations/derive_models.py"
VARIANTS = [("trailing_wheel", t) for t in TYRES] + [("rigid_wheel", None), ("yaw_lateral", None)]


def write_variant(name, tyre, out: Path) -> list[Path]:
    files = variant_files(derive(name, tyre), SCRIPT, default_tyre=TYRES[0] if tyre else None)
    return [write_text(out / rel, text) for rel, text in files.items()]


def latex_document(name, variants) -> str:
    parts = [header(SCRIPT, "%"), f"% Derived stability conditions of model {name}.\n"]
    for tyre in variants:
        d = derive(name, tyre)
        L = latex_entries(d)
        parts.append(f"\\section*{{{tex_text(d.definition.title)}}}\n")
        parts.append("Equations of motion:\n\\begin{gather*}\n" + L["equations"] + "\n\\end{gather*}\n")
        parts.append(f"Characteristic equation in ${tex(d.variable)}$ ({tex_text(d.definition.variable_meaning)}):\n"
                     f"\\[ {L['char_poly']} \\]\n\\begin{{align*}}\n")
        parts.append(" \\\\\n".join(f"a_{{{i}}} &= {L[f'a{i}']}" for i in range(d.order + 1)))
        parts.append("\n\\end{align*}\nHurwitz determinants (nested in the $a_i$):\n\\begin{align*}\n")
        parts.append(" \\\\\n".join(f"H_{{{k}}} &= {L[f'H{k}']}" for k in range(1, d.order + 1)))
        parts.append("\n\\end{align*}\n")
        for k in range(1, d.order + 1):
            if f"H{k}_expanded" in L:
                parts.append(f"\\[ H_{{{k}}} = {L[f'H{k}_expanded']} \\]\n")
        parts.append("Governing conditions (Li\\'enard--Chipart, trivially satisfied ones removed):\n"
                     f"\\[ {L['conditions']} \\]\n")
    return "".join(parts)


def main(out: Path) -> list[Path]:
    files = []
    for name, tyre in VARIANTS:
        files += write_variant(name, tyre, out)
    for name in sorted({n for n, _ in VARIANTS}):
        variants = [t for n, t in VARIANTS if n == name]
        files.append(write_text(out / "latex" / f"{name}.tex", latex_document(name, variants)))
    return files
