"""User models' LaTeX: parameter and state names mapped to symbols (issue 29, item 12).

``c_psi`` must render as c with subscript psi (not c_p followed by "si"), ``C_Falpha`` as C with subscript
F alpha, and products of Greek-named parameters must not run together ("kappamsigma").  Checked on the
landing-gear user model of ``examples/landing_gear.py``: every symbol is rendered by matplotlib's mathtext
(a real TeX-subset parser: a malformed symbol fails), and compiled with pdflatex where it is installed.
"""
import io
import shutil
import subprocess
from pathlib import Path

import pytest

from shimmy_sym.symbolic.definitions import latex_symbol

ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.parametrize("name, latex", [
    ("c_psi", r"c_{\psi}"), ("C_Falpha", r"C_{F\alpha}"), ("C_Malpha", r"C_{M\alpha}"), ("k_phi", r"k_{\phi}"),
    ("C_kappa", r"C_{\kappa}"), ("I_z", r"I_{z}"), ("sigma", r"\sigma"), ("psi", r"\psi"), ("ybar", r"\bar{y}"),
    ("m", "m"), ("v_1", "v_{1}"), ("Omega", r"\Omega"), ("alpha_sl", r"\alpha_{\mathrm{sl}}"),
    ("mass", r"\mathrm{mass}"), ("zbeta", r"z\beta"),
])
def test_names_map_to_symbols(name, latex):
    assert latex_symbol(name) == latex


@pytest.fixture(scope="module")
def gear():
    from shimmy_sym.symbolic.define import load_factory
    return load_factory(str(ROOT / "examples" / "landing_gear.py") + ":landing_gear")


def _mathtext(tex):
    from matplotlib import mathtext
    buf = io.BytesIO()
    mathtext.math_to_image(f"${tex}$", buf, format="png")
    return buf.getvalue()


def test_landing_gear_symbols_render(gear):
    specs = gear.parameter_specs
    assert specs["c_psi"].latex == r"c_{\psi}" and specs["C_Falpha"].latex == r"C_{F\alpha}"
    assert specs["C_kappa"].latex == r"C_{\kappa}" and specs["sigma"].latex == r"\sigma"
    for spec in specs.values():
        assert _mathtext(spec.latex), spec.name                 # parses and renders
    # c_psi and c_p followed by "si" render differently: the mapping changes what is drawn
    assert _mathtext(r"c_{\psi}") != _mathtext("c_psi")


def test_landing_gear_equations_read_as_products(gear):
    eqs = gear.latex("equations")
    for raw in ("c_psi", "C_Falpha", "k_psi", "C_kappa", "kappa", "sigma"):
        # no raw multi-letter name left: it would render as a run of italic letters
        assert f" {raw} " not in f" {eqs} " and f"{{{raw}}}" not in eqs, raw
    assert r"C_{F\alpha}" in eqs and r"\psi" in eqs and r"\sigma" in eqs
    # the derived coefficients: products of symbols, each a command or a single letter (a_1 holds C_kappa b^2 ...)
    coeffs = " ".join(gear.latex(f"a{i}") for i in range(8))
    assert r"C_{\kappa}" in coeffs and "C_kappa" not in coeffs and "sigma" not in coeffs.replace(r"\sigma", "")


@pytest.mark.skipif(shutil.which("pdflatex") is None, reason="pdflatex not installed (Debian: apt-get install "
                    "texlive-latex-base): the symbols are checked by matplotlib's mathtext only")
def test_landing_gear_symbols_compile_with_pdflatex(gear, tmp_path):
    body = r"\\".join(f"${s.latex}$ & \\texttt{{{s.name.replace('_', '-')}}}" for s in gear.parameter_specs.values())
    doc = tmp_path / "symbols.tex"
    doc.write_text("\\documentclass{article}\\begin{document}\\begin{tabular}{ll}" + body +
                   "\\end{tabular}\\end{document}\n")
    r = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", doc.name], cwd=tmp_path,
                       capture_output=True, text=True, timeout=180)
    assert r.returncode == 0, r.stdout[-2000:]
