"""``shimmy latex`` documents fit the page: every built-in model and tyre variant, and a user model, compiled with
pdflatex without an overfull line (more than 1 pt); long expressions are broken at top-level signs, descriptions
are set in math."""
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from shimmy_sym.cli import _break_math, _prose, _tex_width, _top_level_terms, latex_document, main

ROOT = Path(__file__).resolve().parent.parent
PDFLATEX = shutil.which("pdflatex")
needs_pdflatex = pytest.mark.skipif(PDFLATEX is None, reason="pdflatex not installed (Debian: apt-get install "
                                    "texlive-latex-base; .ci/run installs it): the documents are not compiled")
VARIANTS = [("rigid_wheel", None, None), ("yaw_lateral", None, None), ("trailing_wheel", None, None),
            ("trailing_wheel", "straight_tangent", None), ("trailing_wheel", "single_point", None),
            ("trailing_wheel", "von_schlippe", None), ("trailing_wheel", "von_schlippe", "string"),
            ("trailing_wheel", "exact_string", None), ("trailing_wheel", "exact_string", "string")]


def compile_tex(path: Path):
    """Run pdflatex on ``path``; (returncode, log text, overfull widths in pt)."""
    r = subprocess.run([PDFLATEX, "-interaction=nonstopmode", "-halt-on-error", path.name], cwd=path.parent,
                       capture_output=True, text=True, timeout=180)
    log = path.with_suffix(".log").read_text(errors="replace")
    widths = [float(w) for w in re.findall(r"Overfull \\hbox \(([\d.]+)pt too wide\)", log)]
    return r.returncode, log, widths


def assert_fits(path: Path):
    code, log, widths = compile_tex(path)
    assert code == 0, log[-3000:]
    too_wide = [w for w in widths if w > 1.0]
    context = re.findall(r"Overfull \\hbox.*?\n(?:.*\n){0,3}", log)
    assert not too_wide, f"{path.name}: overfull boxes {too_wide} pt\n" + "\n".join(context[:4])
    assert path.with_suffix(".pdf").is_file()


@needs_pdflatex
@pytest.mark.parametrize("name, tyre, forces", VARIANTS, ids=["-".join(filter(None, v)) for v in VARIANTS])
def test_every_builtin_document_compiles_without_overfull_lines(name, tyre, forces, tmp_path):
    argv = ["latex", name] + (["--tyre", tyre] if tyre else []) + (["--tyre-forces", forces] if forces else [])
    out = tmp_path / "doc.tex"
    assert main(argv + ["-o", str(out), "--quiet"]) == 0
    assert_fits(out)


@pytest.mark.slow
@needs_pdflatex
def test_user_model_document_compiles_without_overfull_lines(tmp_path):
    out = tmp_path / "gear.tex"
    assert main(["latex", str(ROOT / "examples" / "landing_gear.py") + ":landing_gear", "-o", str(out),
                 "--quiet"]) == 0
    assert "a_{7}" in out.read_text()
    assert_fits(out)


def test_overfull_detection_works(tmp_path):
    """The check itself: a line that cannot fit is reported (so a passing test means something)."""
    if PDFLATEX is None:
        pytest.skip("pdflatex not installed")
    doc = tmp_path / "wide.tex"
    doc.write_text("\\documentclass{article}\\begin{document}\\[" + " + ".join(f"x_{{{i}}}" for i in range(90))
                   + "\\]\\end{document}\n")
    code, _, widths = compile_tex(doc)
    assert code == 0 and widths and max(widths) > 100


def test_long_sums_break_at_top_level_signs_only():
    expr = " + ".join(f"\\frac{{a_{{{i}}} + b}}{{c - d}}" for i in range(30)) + " - \\left(x + y\\right) = 0"
    lines = _break_math(expr, 40)
    assert len(lines) > 3
    assert "".join(lines).replace(" ", "") == expr.replace(" ", "")
    for line in lines:
        assert line.count("{") == line.count("}")
        assert line.count("\\left") == line.count("\\right")
        assert _tex_width(line) <= 40 or len(_top_level_terms(line)) == 1
    assert _top_level_terms("- a + b^{-1} = - c") == ["- a", "+ b^{-1}", "= - c"]


def test_a_long_product_breaks_inside_its_parentheses():
    inner = " + ".join(f"x_{{{i}}}" for i in range(60))
    lines = _break_math(f"\\left(a + b\\right) \\left({inner}\\right)", 40)
    assert len(lines) > 2
    text = " ".join(lines)
    assert "\\bigl(" in text and "\\bigr)" in text and text.count("\\left") == text.count("\\right")


def test_descriptions_are_set_in_math():
    text = _prose("s_: non-dimensional time Laplace variable s sqrt(I_z/(C_Falpha a_o)) (6.40)")
    assert text == ("$\\underline{s}$: non-dimensional time Laplace variable "
                    "$s  \\sqrt{I_{z} /(C_{F\\alpha}  a_{o} )}$ (6.40)")
    assert _prose("p: Laplace variable per unit non-dimensional distance s/a_o (6.12)").endswith("$s /a_{o}$ (6.12)")
    document = latex_document("yaw_lateral")
    assert "sqrt(I" not in document and "C\\_Falpha" not in document
    # every parameter with its symbol, description (I_z: the model's own inertia), unit and default
    assert "Parameters:" in document and "\\item $\\underline{c}_{\\psi}$ (\\texttt{c\\_psi})" in document
    assert "speed $V  \\sqrt{I_{z} /(C_{F\\alpha}  a_{o} ^3)}$ (6.10), (6.40) [-], required" in document
