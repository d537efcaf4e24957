"""Derive the trailing wheel and the yaw-lateral system with tyre memory (Von Schlippe, exact string) and write
their evaluators.

Outputs per variant ``<key>`` (``<model>-<tyre>-<tyre_forces>``, model ``trailing_wheel`` or ``yaw_lateral``): ``<key>.quasi.casadi`` (and its C
source ``c/<key>.quasi.c``, compiled at first use)
(casadi Function ``p[P] -> (c, dc)``: the coefficients ``c_jk`` of the quasi-polynomial
``Q = sum c_jk p^k E^j``, ``E = exp(-2 a p)``, flattened row-major over (j, k), and their Jacobian
with respect to the parameters), ``<key>.laplace.casadi`` (the Laplace matrix ``M(p, E)`` before the
determinant, coefficients of ``p^k E^j`` per entry, for the mode shapes) and ``<key>.json`` (metadata); ``latex/<model>_delay.tex``.
The derivation is :func:`shimmy_sym.symbolic.delay.derive_quasi_polynomial`, the code generation
:func:`shimmy_sym.symbolic.generate.delay_variant_files`; this script only orchestrates.
"""
from __future__ import annotations

from pathlib import Path

from shimmy_sym.symbolic.delay import DELAY_TYRES, TYRE_FORCES, derive_delay_matrix, derive_quasi_polynomial
from shimmy_sym.symbolic.generate import delay_variant_files, tex_text

from derivations._common import header, write_text

SCRIPT = "derivations/derive_delay.py"
VARIANTS = [(t, f) for t in DELAY_TYRES for f in TYRE_FORCES]
#: models with memory-tyre variants, in manifest order
MODELS = ("trailing_wheel", "yaw_lateral")
#: every variant key written (the manifest's ``delay_models``)
KEYS = [f"{m}-{t}-{f}" for m in MODELS for t, f in VARIANTS]


def variant_files(tyre: str, forces: str, model: str = "trailing_wheel") -> tuple[dict, dict]:
    return delay_variant_files(derive_quasi_polynomial(tyre, forces, model=model), SCRIPT,
                               matrix=derive_delay_matrix(tyre, forces, model=model))


def main(out: Path) -> list[Path]:
    files = []
    for model in MODELS:
        files += _model_files(out, model)
    return files


def _model_files(out: Path, model: str) -> list[Path]:
    files = []
    what = {"trailing_wheel": "the trailing wheel", "yaw_lateral": "the yaw-lateral system"}[model]
    doc = [header(SCRIPT, "%"), f"% Characteristic quasi-polynomials of {what} with tyre memory.\n"]
    for tyre, forces in VARIANTS:
        texts, meta = variant_files(tyre, forces, model)
        files += [write_text(out / rel, text) for rel, text in texts.items()]
        doc.append(f"\\section*{{{tex_text(meta['title'])}}}\n")
        doc.append("Equations of motion:\n\\begin{gather*}\n" + meta["latex"]["equations"] + "\n\\end{gather*}\n")
        doc.append("Characteristic quasi-polynomial $Q = \\sum_{j,k} c_{jk} p^k E^j = 0$, "
                   "$E = e^{-2\\underline{a} p}$, entire function $Q/p^{%d}$:\n" % meta["p_power"])
        doc.append("\\begin{align*}\n" + " \\\\\n".join(meta["latex"]["coefficients"]) + "\n\\end{align*}\n")
    files.append(write_text(out / "latex" / f"{model}_delay.tex", "".join(doc)))
    return files
