"""Derive every built-in model through the generic pipeline and write its evaluators.

Outputs per model variant ``<key>``: ``<key>.casadi`` (serialised casadi Function,
nested form), ``c/<key>.c`` (C source of its vectorised map), ``<key>.json``
(metadata read by the numeric side, LaTeX strings included) and
``latex/<model>.tex`` (every derived condition).
"""
from __future__ import annotations

import json
from dataclasses import asdict
from pathlib import Path

import sympy as sp

from shimmy_sym.symbolic.codegen import BLOCK, SMALL_BLOCK, boundary_function, laplace_function, c_source, evaluator_function, mapped_function
from shimmy_sym.symbolic.models import LATEX_NAMES, TYRES
from shimmy_sym.symbolic.pipeline import derive, generic_hurwitz_minors, coefficient_symbols

from ._common import header, write_text

SCRIPT = "derivations/derive_models.py"
VARIANTS = [("trailing_wheel", t) for t in TYRES] + [("rigid_wheel", None), ("yaw_lateral", None)]


def tex(expr) -> str:
    return sp.latex(expr, symbol_names=LATEX_NAMES)


def latex_entries(d) -> dict:
    """LaTeX of the polynomial, coefficients, minors and governing conditions."""
    v = d.variable
    n = d.order
    a = coefficient_symbols(n)
    names = {ai: f"a_{{{i}}}" for i, ai in enumerate(a)}
    out = {"char_poly": " + ".join(f"a_{{{i}}} {tex(v**(n - i)) if n - i else ''}".strip()
                                   for i in range(n + 1)) + " = 0"}
    for i, c in enumerate(d.coefficients):
        out[f"a{i}"] = tex(c)
    for k, h in enumerate(generic_hurwitz_minors(n), start=1):
        out[f"H{k}"] = sp.latex(h, symbol_names=names)
        if n <= 3:  # expanded forms are only readable for low order
            out[f"H{k}_expanded"] = tex(sp.factor(sp.expand(h.xreplace(dict(zip(a, d.coefficients))))))
    out["equations"] = r" \\ ".join(f"{tex(eq.lhs)} = {tex(eq.rhs)} \\quad ({num})"
                                    for num, eq in d.definition.equations)
    gov = [c for c in d.conditions if c.status == "governing"]
    out["conditions"] = r",\quad ".join(
        (f"{c.name[0]}_{{{c.name[1:]}}} > 0") for c in gov)
    return out


def write_variant(name, tyre, out: Path) -> list[Path]:
    d = derive(name, tyre)
    key = d.definition.key
    fn = evaluator_function(d, key.replace("-", "_"))
    mapped = mapped_function(fn, BLOCK)
    small = fn.map(f"{fn.name()}_map{SMALL_BLOCK}", "serial", SMALL_BLOCK, [], [])
    files = [
        write_text(out / f"{key}.casadi", header(SCRIPT) + fn.serialize() + "\n"),
        write_text(out / "c" / f"{key}.c", header(SCRIPT, "//") + c_source(mapped, small)),
    ]
    bfn = boundary_function(d, key.replace("-", "_") + "_boundary")
    files += [
        write_text(out / f"{key}.boundary.casadi", header(SCRIPT) + bfn.serialize() + "\n"),
        write_text(out / "c" / f"{key}.boundary.c", header(SCRIPT, "//") + c_source(bfn)),
    ]
    laplace = None
    if name != "rigid_wheel":  # its matrix keeps m_A, eliminated only from the determinant (6.29)-(6.31)
        lfn, degrees = laplace_function(d, key.replace("-", "_") + "_laplace")
        files.append(write_text(out / f"{key}.laplace.casadi", header(SCRIPT) + lfn.serialize() + "\n"))
        laplace = {"function": f"{key}.laplace.casadi", "degrees": degrees,
                   "unknowns": [str(u.func) for u in d.definition.unknowns],
                   "equations": [num for num, _ in d.definition.equations]}
    meta = {
        "_header": header(SCRIPT, "").strip(),
        "key": key, "name": name, "tyre": tyre, "default_tyre": TYRES[0] if tyre else None,
        "title": d.definition.title, "citation": d.definition.citation,
        "order": d.order, "variable": str(d.variable), "variable_meaning": d.definition.variable_meaning,
        "parameters": [asdict(p) for p in d.definition.parameters],
        "function": f"{key}.casadi", "c_source": f"c/{key}.c",
        "mapped_name": mapped.name(), "block": BLOCK,
        "small_mapped_name": small.name(), "small_block": SMALL_BLOCK,
        "boundary_function": f"{key}.boundary.casadi", "boundary_c_source": f"c/{key}.boundary.c",
        "boundary_name": bfn.name(),
        "laplace": laplace,
        "coefficients": [str(c) for c in d.coefficients],
        "conditions": [{"name": c.name, "status": c.status, "reason": c.reason} for c in d.conditions],
        "latex": latex_entries(d),
    }
    files.append(write_text(out / f"{key}.json", json.dumps(meta, indent=1, sort_keys=True) + "\n"))
    return files


def tex_text(text: str) -> str:
    """Plain text for LaTeX text mode (escape the characters that would start math or break the run)."""
    for ch, rep in (("\\", r"\textbackslash{}"), ("_", r"\_"), ("&", r"\&"), ("%", r"\%"), ("#", r"\#"),
                    ("^", r"\^{}"), ("$", r"\$")):
        text = text.replace(ch, rep)
    return text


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
