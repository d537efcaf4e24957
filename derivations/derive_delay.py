"""Derive the trailing wheel with tyre memory (Von Schlippe, exact string) and write its evaluators.

Outputs per variant ``<key>`` (``trailing_wheel-<tyre>-<tyre_forces>``): ``<key>.quasi.casadi`` (and its C
source ``c/<key>.quasi.c``, compiled at first use)
(casadi Function ``p[P] -> (c, dc)``: the coefficients ``c_jk`` of the quasi-polynomial
``Q = sum c_jk p^k E^j``, ``E = exp(-2 a p)``, flattened row-major over (j, k), and their Jacobian
with respect to the parameters) and ``<key>.json`` (metadata); ``latex/trailing_wheel_delay.tex``.
"""
from __future__ import annotations

import json
from dataclasses import asdict
from pathlib import Path

import casadi as ca
import sympy as sp

from shimmy_sym.symbolic.codegen import c_source, to_casadi
from shimmy_sym.symbolic.delay import DELAY_TYRES, TYRE_FORCES, delay_symbol, derive_quasi_polynomial
from shimmy_sym.symbolic.generate import tex, tex_text
from shimmy_sym.symbolic.models import p_dist

from derivations._common import header, write_text

SCRIPT = "derivations/derive_delay.py"
VARIANTS = [(t, f) for t in DELAY_TYRES for f in TYRE_FORCES]


def quasi_function(q, name: str) -> tuple[ca.Function, tuple[int, int]]:
    """casadi Function ``p[P] -> (c[(J+1)(K+1)], dc[(J+1)(K+1), P])`` of a QuasiPolynomial."""
    defn = q.definition
    names = [p.name for p in defn.parameters]
    x = ca.SX.sym("p", len(names))
    symbols = {defn.symbols[n]: x[i] for i, n in enumerate(names)}
    J, K = q.delay_power, q.order
    cache: dict = {}
    entries = [to_casadi(q.coefficients.get((j, k), sp.Integer(0)), symbols, cache)
               for j in range(J + 1) for k in range(K + 1)]
    c = ca.densify(ca.vertcat(*entries))
    return ca.Function(name, [x], [c, ca.densify(ca.jacobian(c, x))], ["p"], ["c", "dc"]), (J + 1, K + 1)


def variant_files(tyre: str, forces: str) -> dict:
    q = derive_quasi_polynomial(tyre, forces)
    defn = q.definition
    key = defn.key
    fn, shape = quasi_function(q, key.replace("-", "_") + "_quasi")
    latex_q = " + ".join(
        f"\\left({tex(c)}\\right) {tex(p_dist**k)}{(' ' + tex(delay_symbol**j)) if j else ''}"
        for (j, k), c in sorted(q.coefficients.items(), key=lambda kv: (kv[0][0], -kv[0][1])))
    meta = {
        "_header": header(SCRIPT, "").strip(),
        "key": key, "name": defn.name, "tyre": tyre, "tyre_forces": forces, "title": defn.title,
        "citation": defn.citation, "variable": "p",
        "variable_meaning": "p: Laplace variable per unit non-dimensional distance s/a_o (6.12)",
        "parameters": [asdict(p) for p in defn.parameters],
        "function": f"{key}.quasi.casadi", "c_source": f"c/{key}.quasi.c", "c_name": fn.name(),
        "shape": list(shape), "order": q.order, "p_power": q.p_power,
        "delay": "E = exp(-2 a p)",
        "coefficients": {f"{j},{k}": str(c) for (j, k), c in sorted(q.coefficients.items())},
        "latex": {"quasi_polynomial": latex_q + " = 0",
                  "coefficients": [f"c_{{{j}{k}}} &= {tex(c)}" for (j, k), c in sorted(q.coefficients.items())],
                  "equations": r" \\ ".join(f"{tex(eq.lhs)} = {tex(eq.rhs)} \\quad (\\text{{{tex_text(num)}}})"
                                            for num, eq in defn.equations)},
    }
    return {f"{key}.quasi.casadi": header(SCRIPT) + fn.serialize() + "\n",
            f"c/{key}.quasi.c": header(SCRIPT, "//") + c_source(fn),
            f"{key}.json": json.dumps(meta, indent=1, sort_keys=True) + "\n"}, meta


def main(out: Path) -> list[Path]:
    files = []
    doc = [header(SCRIPT, "%"), "% Characteristic quasi-polynomials of the trailing wheel with tyre memory.\n"]
    for tyre, forces in VARIANTS:
        texts, meta = variant_files(tyre, forces)
        files += [write_text(out / rel, text) for rel, text in texts.items()]
        doc.append(f"\\section*{{{tex_text(meta['title'])}}}\n")
        doc.append("Equations of motion:\n\\begin{gather*}\n" + meta["latex"]["equations"] + "\n\\end{gather*}\n")
        doc.append("Characteristic quasi-polynomial $Q = \\sum_{j,k} c_{jk} p^k E^j = 0$, "
                   "$E = e^{-2\\underline{a} p}$, entire function $Q/p^{%d}$:\n" % meta["p_power"])
        doc.append("\\begin{align*}\n" + " \\\\\n".join(meta["latex"]["coefficients"]) + "\n\\end{align*}\n")
    files.append(write_text(out / "latex" / "trailing_wheel_delay.tex", "".join(doc)))
    return files
