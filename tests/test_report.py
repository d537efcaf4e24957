"""ss.report and the CLI subcommands modes, sketch, animate, report (issue 26)."""
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import shimmy_sym as ss
from shimmy_sym.cli import main

CASTER = Path(__file__).resolve().parent.parent / "examples" / "caster_wheel.toml"
needs_pdflatex = pytest.mark.skipif(shutil.which("pdflatex") is None, reason="pdflatex not installed (Debian: "
                                    "apt-get install texlive-latex-base; .ci/run installs it): the PDF report is "
                                    "not compiled")


@pytest.fixture(scope="module")
def caster_report(tmp_path_factory):
    out = tmp_path_factory.mktemp("report") / "report.html"
    facts = ss.report(CASTER, out, nonlinear={"alpha_sl": 0.1}, progress=False)
    return out, out.read_text(encoding="utf-8"), facts


def test_report_is_self_contained(caster_report):
    out, text, _ = caster_report
    assert text.startswith("<!DOCTYPE html>")
    assert not re.search(r"(src|href)=\"(https?:)?//", text)          # nothing fetched from a network
    assert len(re.findall(r'src="data:image/png;base64,', text)) == 3  # sketch, chart, modes embedded
    for section in ("Parameters", "The system", "Stability chart", "Modes against speed", "Soft or hard onset",
                    "Derived stability conditions", "Versions"):
        assert f"<h2>{section}" in text


def test_parameter_table_names_the_file_lines(caster_report):
    _, text, _ = caster_report
    lines = CASTER.read_text().splitlines()
    for key in ("a", "sigma", "t", "I", "C_Falpha", "e", "kappa", "k", "V"):
        n = next(i for i, line in enumerate(lines, 1) if re.match(rf"{key}\s*=", line))
        assert f"<td>{key}</td>" in text and f"caster_wheel.toml, line {n}</td>" in text
    assert "book default of the model (not in the file)" in text        # c_psi, C_gyr


def test_report_numbers_against_independent_ones(caster_report):
    _, text, facts = caster_report
    _, P = ss.load_parameters(CASTER)
    m = ss.model("trailing_wheel")
    nd = P.nondimensional("trailing_wheel")
    # the critical speed by the Hurwitz scan of ss.critical_speed, converted to km/h by (6.10)
    V0 = nd.pop("V")
    cs = ss.critical_speed(m, V=(0.05 * V0, 2.0 * V0), **nd)
    ranges = cs.ranges.item() if hasattr(cs.ranges, "item") else cs.ranges
    edges = sorted(float(x) for r in ranges for x in r if 0.05 * V0 < float(x) < 2.0 * V0)
    assert len(edges) == 1 and np.allclose(facts["critical_speeds"], [3.6 * float(P.speed(v)) for v in edges], rtol=1e-6)
    assert f"<td>{facts['critical_speeds'][0]:.4g}</td>" in text
    # the margin at 120 km/h against the operating point of the dimensional layer
    from shimmy_sym.dimensional import operating_point
    op = operating_point(P, "trailing_wheel")
    zeta = -op["growth"] / np.hypot(op["growth"], op["omega"])
    assert facts["margin"].damping_ratio == pytest.approx(zeta, rel=1e-9)
    assert facts["margin"].stable is op["stable"] is False
    assert "a_{1} &gt; 0,\\quad a_{3} &gt; 0,\\quad H_{2} &gt; 0" in text
    assert f"<td>H2</td><td>{m.hurwitz(V=V0, **nd)[1]:.6g}</td>" in text
    assert facts["onset"][0][2] in ("supercritical", "subcritical", "degenerate")


def test_report_without_nonlinear_element_says_so(tmp_path):
    facts = ss.report(CASTER, tmp_path / "r.html", progress=False)
    assert facts["onset"] == []
    assert "onset not assessed" in (tmp_path / "r.html").read_text()


def test_report_refuses(tmp_path):
    with pytest.raises(ValueError, match="refusing to overwrite"):
        ss.report(CASTER, CASTER, progress=False)
    with pytest.raises(ValueError, match="writes .html, .pdf"):
        ss.report(CASTER, tmp_path / "r.txt", progress=False)
    with pytest.raises(ValueError, match="operating speed V"):
        _, P = ss.load_parameters(CASTER)
        ss.report(ss.Parameters(**{k: v for k, v in P.values.items() if k != "V"}), tmp_path / "r.html",
                  progress=False)


def test_cli_modes_table_csv_nc_png(tmp_path, capsys):
    args = ["modes", "yaw_lateral", "--V", "0.2:30:200", "--set", "e=0.5", "beta=0.2", "c_y=2", "k=0.25", "kappa=1"]
    assert main(args + ["--at", "6"]) == 0
    out = capsys.readouterr().out
    assert "critical speeds: 1.221" in out and "28.46" in out and "smallest damping ratio" in out
    assert main(args + ["-o", str(tmp_path / "m.csv"), "--quiet"]) == 0
    import pandas as pd
    df = pd.read_csv(tmp_path / "m.csv")
    assert len(df) == 200 * 5 and {"V", "name", "damping_ratio", "eigenvalue_re"} <= set(df.columns)
    assert main(args + ["-o", str(tmp_path / "m.nc"), "--quiet"]) == 0
    import xarray as xr
    with xr.open_dataset(tmp_path / "m.nc") as ds:
        assert ds.sizes["V"] == 200 and "mode_shape_re" in ds
    assert main(args + ["-o", str(tmp_path / "m.png"), "--quiet"]) == 0
    assert (tmp_path / "m.png").stat().st_size > 0


def test_cli_sketch_animate_report(tmp_path):
    assert main(["sketch", "trailing_wheel", "--params", str(CASTER), "-o", str(tmp_path / "s.png"), "--quiet"]) == 0
    assert main(["animate", "yaw_lateral", "--V", "0.5:10:50", "--set", "e=0.5", "beta=0.2", "c_y=2", "k=0.25",
                 "kappa=1", "--at", "3", "--mode", "yaw (shimmy)", "--frames", "8", "-o", str(tmp_path / "a.gif"),
                 "--quiet"]) == 0
    assert main(["report", str(CASTER), "-o", str(tmp_path / "r.html"), "--quiet"]) == 0
    assert (tmp_path / "r.html").read_text().count("data:image/png") == 3


@pytest.mark.parametrize("argv, message", [
    (["modes", "yaw_lateral", "--V", "0.2:30", "-o", "x.txt"], "modes writes"),
    (["animate", "yaw_lateral", "--V", "0.2:30", "--at", "3", "--mode", "0", "-o", "x.png"], "animate writes .gif"),
    (["report", str(CASTER), "-o", str(CASTER)], "refusing to overwrite"),
    (["modes", "yaw_lateral", "--V", "0.2:30", "--set", "bogus=1"], "unknown parameter"),
])
def test_cli_errors(argv, message, capsys):
    with pytest.raises(SystemExit) as exc:
        main(argv)
    assert exc.value.code == 2 and message in capsys.readouterr().err


def test_report_names_the_tyre_file_as_source(tmp_path):
    """Quantities from a [tir] Magic Formula file (issue 25) are attributed to it, not to a line."""
    toml = CASTER.parent / "nose_gear_tyre.toml"
    ss.report(toml, tmp_path / "r.html", progress=False)
    text = (tmp_path / "r.html").read_text()
    for key in ("sigma", "t", "C_Falpha"):
        row = re.search(rf"<tr><td>{key}</td>.*?</tr>", text).group(0)
        assert "tyres/nose_gear_5.00-5.tir" in row


# ---------------------------------------------------------------------- the PDF report through pdflatex
@pytest.fixture(scope="module")
def caster_pdf(tmp_path_factory):
    """``shimmy report examples/caster_wheel.toml -o report.pdf``, the command of the docs."""
    out = tmp_path_factory.mktemp("pdf") / "report.pdf"
    assert main(["report", str(CASTER), "-o", str(out), "--quiet"]) == 0
    return out


@needs_pdflatex
def test_pdf_report_compiles_and_fits(caster_pdf, tmp_path):
    data = caster_pdf.read_bytes()
    assert data.startswith(b"%PDF-") and data.rstrip().endswith(b"%%EOF")
    assert len(re.findall(rb"/Subtype\s*/Image", data)) >= 3             # sketch, chart, modes (and their masks)
    # the API says what pdflatex reported: no line more than 1 pt too wide (as tests/test_latex_export.py)
    facts = ss.report(CASTER, tmp_path / "r.pdf", nonlinear={"alpha_sl": 0.1}, progress=False)
    assert all(w <= 1.0 for w in facts["pdf_overfull_pt"]), facts["pdf_overfull_pt"]


@needs_pdflatex
@pytest.mark.skipif(shutil.which("pdftotext") is None, reason="pdftotext not installed (Debian: apt-get install "
                    "poppler-utils; .ci/run installs it): the PDF's text is not read back")
def test_pdf_report_text_is_the_reports(caster_pdf, caster_report):
    """Read back from the PDF: the tables' cells, the critical speed and the derived conditions, no markup."""
    text = subprocess.run(["pdftotext", "-layout", str(caster_pdf), "-"], capture_output=True, text=True,
                          timeout=60, check=True).stdout
    _, html_text, facts = caster_report
    for heading in ("Parameters", "The system (top view to scale)", "Stability chart around the operating point",
                    "Modes against speed", "Soft or hard onset", "Derived stability conditions", "Versions"):
        assert heading in text
    lines = CASTER.read_text().splitlines()
    n = next(i for i, line in enumerate(lines, 1) if re.match(r"C_Falpha\s*=", line))
    assert re.search(rf"C_Falpha\s+70000 N/rad\s+70000 N/rad\s+cornering stiffness C_Falpha\s+caster_wheel\.toml, "
                     rf"line {n}\b", text)                              # one table row, its cells in order
    assert re.search(rf"{facts['critical_speeds'][0]:.4g}\s+yaw \(shimmy\)\s+becomes stable", text)
    assert "Margin at the operating speed: V = 120 km/h: UNSTABLE" in text
    assert "H2" in text and "-3.36169" in text                          # the value printed in the HTML too
    assert "-3.36169" in html_text
    for leak in ("<td>", "<p>", "&gt;", "textbackslash", "\\{", "[U+", "\\quad", "\\textbf"):
        assert leak not in text, leak


def test_latex_text_escapes_once_and_keeps_every_character():
    from shimmy_sym.views.report import _latex_text
    assert _latex_text("a_o & 5 % {x} #1 ^ ~ \\ <b>bold</b> &gt;") == \
        r"a{\ttfamily\char95}o \& 5 \% \{x\} \#1 \^{} \~{} $\backslash$ bold $>$"
    assert _latex_text("ζ = −Re λ/|λ| ×2 °") == r"$\zeta$ = $-$Re $\lambda$/|$\lambda$| $\times$2 $^\circ$"
    assert _latex_text("Ж") == "[U+0416]"                                # shown, not dropped
