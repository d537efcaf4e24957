"""The ``shimmy`` command line: charts, boundaries as JSON, help texts, clear errors."""
import json
import subprocess
import sys
from importlib.metadata import entry_points

import numpy as np
import pytest

import shimmy_sym as ss
from shimmy_sym.cli import main


def test_console_script_is_declared():
    scripts = {e.name: e.value for e in entry_points(group="console_scripts")}
    assert scripts.get("shimmy") == "shimmy_sym.cli:main"


@pytest.mark.parametrize("argv", [["--help"], ["chart", "--help"], ["boundary", "--help"], ["latex", "--help"],
                                  ["energy", "--help"]])
def test_help_explains_options_with_book_symbols(argv, capsys):
    with pytest.raises(SystemExit) as exc:
        main(argv)
    assert exc.value.code == 0
    out = capsys.readouterr().out
    if argv[0] == "latex":
        assert "MODEL" in out and "--output" in out
        return
    if argv[0] == "energy":
        assert "(6.74)" in out and "--circle" in out and "--wavelength" in out
        return
    assert "(6.10)" in out and "kappa" in out and "c_psi" in out
    if argv[0] != "--help":
        for option in ("--x", "--y", "--set", "--tyre", "--params", "--dimensional", "--quiet"):
            assert option in out


def test_boundary_json_equals_the_tracer(capsys):
    assert main(["boundary", "trailing_wheel", "--x", "V=0.05:20", "--y", "e=-1:5", "--set", "k=0.2", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    curves = ss.trace(ss.model("trailing_wheel"), x=("V", 0.05, 20), y=("e", -1, 5), k=0.2)
    assert [d["kind"] for d in data] == [b.kind for b in curves]
    for d, b in zip(data, curves):
        assert set(d) >= {"kind", "closed", "x", "y", "omega"}
        assert np.allclose(d["x"], b.x) and np.allclose(d["y"], b.y) and np.allclose(d["omega"], b.omega)


def test_chart_writes_an_image_with_levels(tmp_path):
    out = tmp_path / "chart.png"
    assert main(["chart", "yaw_lateral", "--x", "e=-1:5", "--y", "V=0.2:30", "--set", "k=0.25", "kappa=1",
                 "beta=0.2", "c_y=1,2", "-o", str(out), "--resolution", "40"]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_subprocess_entry(tmp_path):
    out = tmp_path / "b.json"
    r = subprocess.run([sys.executable, "-m", "shimmy_sym.cli", "boundary", "trailing_wheel", "--tyre", "single_point",
                        "--x", "V=0.05:20", "--y", "e=-1:5", "--set", "k=0.3", "--json", "-o", str(out)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert all(d["kind"] in ("oscillatory", "divergent") for d in json.loads(out.read_text()))


@pytest.mark.parametrize("argv, message", [
    (["boundary", "trailing_wheel", "--x", "V=0:20", "--y", "e=-1:5"], "V > 0"),
    (["boundary", "trailing_wheel", "--x", "V=5:1", "--y", "e=-1:5"], "lo < hi"),
    (["boundary", "trailing_wheel", "--x", "V=1:5", "--y", "e=-1:5", "--set", "k=1", "k=2"], "set twice"),
    (["boundary", "trailing_wheel", "--x", "V=1:5", "--y", "e=-1:5", "--set", "e=1"], "given twice"),
    (["boundary", "wheel", "--x", "V=1:5", "--y", "e=-1:5"], "unknown model 'wheel'"),
    (["boundary", "trailing_wheel", "--tyre", "slick", "--x", "V=1:5", "--y", "e=-1:5"], "tyre must be one of"),
    (["boundary", "trailing_wheel", "--x", "V=1:5", "--y", "e=-1:5", "--set", "zeta=1"], "unknown parameter"),
    (["boundary", "trailing_wheel", "--x", "V=1:5", "--y", "e=-1:5", "--set", "k=1,2"], "one value per parameter"),
])
def test_bad_input_is_one_clear_line(argv, message, capsys):
    with pytest.raises(SystemExit) as exc:
        main(argv)
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err


def test_malformed_axis_is_an_argparse_error(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["boundary", "trailing_wheel", "--x", "V=1-5", "--y", "e=-1:5"])
    assert exc.value.code == 2
    assert "NAME=LO:HI" in capsys.readouterr().err


ROOT = __import__("pathlib").Path(__file__).resolve().parent.parent


def test_params_file_gives_the_fixed_values(capsys):
    """--params converts the file's quantities to (6.10); the result equals tracing with those values."""
    assert main(["boundary", "trailing_wheel", "--params", str(ROOT / "examples" / "caster_wheel.toml"),
                 "--x", "V=0.05:20", "--y", "e=-1:5", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    curves = ss.trace(ss.model("trailing_wheel"), x=("V", 0.05, 20), y=("e", -1, 5), kappa=0.3,
                      k=57.51 / np.sqrt(5.4 * 70000 * 0.14))
    assert [d["kind"] for d in data] == [b.kind for b in curves]
    assert np.allclose(data[-1]["y"], curves[-1].y)


def test_dimensional_boundary_csv(tmp_path):
    out = tmp_path / "b.csv"
    assert main(["boundary", "yaw_lateral", "--params", str(ROOT / "examples" / "nose_gear.toml"), "--dimensional",
                 "--x", "V=5:100", "--y", "e=-0.05:0.3", "-o", str(out), "--quiet"]) == 0
    lines = out.read_text().splitlines()
    # the coordinates are named after their quantities, with their SI unit (issue 15 item 4)
    assert lines[0] == "curve,kind,closed,V [m/s],e [m],speed_m_s,omega_rad_s,frequency_hz,omega_s_rad_m,wavelength_m"
    assert len(lines) > 10


def _dimensional_boundary(tmp_path, name, *units):
    out = tmp_path / name
    assert main(["boundary", "yaw_lateral", "--params", str(ROOT / "examples" / "nose_gear.toml"), "--dimensional",
                 "--x", "V=5:100", "--y", "e=-0.05:0.3", "-o", str(out), "--quiet", *units]) == 0
    return out


def test_dimensional_boundary_files_in_the_chosen_units(tmp_path):
    """Issue 13 item 3: --speed-unit/--frequency-unit reach the CSV header and the JSON keys, with the values
    converted (compared with the SI run: 1 m/s = 3.6 km/h, 1 Hz = 2 pi rad/s)."""
    import csv
    si = json.loads(_dimensional_boundary(tmp_path, "si.json").read_text())
    kmh = json.loads(_dimensional_boundary(tmp_path, "kmh.json", "--speed-unit", "km/h", "--frequency-unit",
                                           "rad/s").read_text())
    assert len(si) == len(kmh) > 0
    for a, b in zip(si, kmh):
        assert (a["x_unit"], b["x_unit"], b["y_unit"]) == ("m/s", "km/h", "m")
        assert "speed_km_h" in b and "speed_m_s" not in b and "frequency_hz" not in b
        assert np.allclose(np.asarray(b["x"]), 3.6 * np.asarray(a["x"]), rtol=1e-14)
        assert np.allclose(b["speed_km_h"], 3.6 * np.asarray(a["speed_m_s"]), rtol=1e-14)
        assert np.allclose(b["omega_rad_s"], 2 * np.pi * np.asarray(a["frequency_hz"]), rtol=1e-12)
        assert b["y"] == a["y"]
    rows = list(csv.reader(_dimensional_boundary(tmp_path, "hz.csv", "--speed-unit", "km/h", "--frequency-unit",
                                                 "Hz").open()))
    assert rows[0] == ["curve", "kind", "closed", "V [km/h]", "e [m]", "speed_km_h", "frequency_hz", "omega_s_rad_m",
                       "wavelength_m"]
    first = [float(v) for v in rows[1][3:]]
    assert first[0] == pytest.approx(3.6 * si[0]["x"][0], rel=1e-14)
    assert first[3] == pytest.approx(si[0]["frequency_hz"][0], rel=1e-14)


def test_units_of_a_non_dimensional_boundary_are_refused(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["boundary", "trailing_wheel", "--x", "V=1:10", "--y", "e=-0.5:3", "--speed-unit", "km/h"])
    assert exc.value.code == 2 and "--dimensional" in capsys.readouterr().err
    curves = ss.trace(ss.model("trailing_wheel"), x=("V", 1, 10), y=("e", -0.5, 3), k=0.1)
    with pytest.raises(ValueError, match="speed_unit='km/h'.*no physical units"):
        curves[0].to_dict(speed_unit="km/h")


def test_dimensional_chart_with_units_and_levels(tmp_path):
    out = tmp_path / "c.png"
    assert main(["chart", "trailing_wheel", "--params", str(ROOT / "examples" / "caster_wheel.toml"), "--dimensional",
                 "--x", "V=5km/h:150km/h", "--y", "e=-0.1:0.5", "--set", "k=20,60", "-o", str(out),
                 "--resolution", "30", "--quiet"]) == 0
    assert out.read_bytes()[:4] == b"\x89PNG"


def test_latex_document(tmp_path):
    import shutil
    out = tmp_path / "conditions.tex"
    assert main(["latex", "yaw_lateral", "-o", str(out), "--quiet"]) == 0
    text = out.read_text()
    assert text.startswith("\\documentclass") and text.rstrip().endswith("\\end{document}")
    assert "H_{4}" in text and "(6.37)" in text
    # without TeX: braces balance and no math-only character is left in text mode
    assert text.count("{") == text.count("}")
    import re
    prose = re.sub(r"\\begin\{(gather|align)\*\}.*?\\end\{\1\*\}", "", text, flags=re.S)
    prose = re.sub(r"\\\[.*?\\\]", "", prose, flags=re.S)
    prose = re.sub(r"\$[^$]*\$", "", prose)
    prose = "\n".join(line for line in prose.splitlines() if not line.startswith("%"))
    assert not re.search(r"(?<!\\)[_^]", prose), re.findall(r".{20}(?<!\\)[_^].{20}", prose)[:3]
    if shutil.which("pdflatex") is None:
        pytest.skip("pdflatex not installed: compilation not tested")
    r = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", out.name], cwd=tmp_path,
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout[-2000:]
    assert (tmp_path / "conditions.pdf").is_file()


@pytest.mark.parametrize("argv, message", [
    (["boundary", "trailing_wheel", "--params", "nope.toml", "--x", "V=1:5", "--y", "e=-1:5"], "not found"),
    (["boundary", "trailing_wheel", "--params", str(ROOT / "examples" / "nose_gear.toml"), "--x", "V=1:5",
      "--y", "e=-1:5"], "does not match"),
    (["boundary", "trailing_wheel", "--dimensional", "--x", "V=1:5", "--y", "e=-1:5"], "needs --params"),
    (["boundary", "trailing_wheel", "--x", "V=1km/h:5", "--y", "e=-1:5"], "only accepted with --dimensional"),
    (["latex", "wheel"], "unknown model 'wheel'"),
    (["latex"], "give MODEL or a --params file"),
])
def test_file_and_unit_errors(argv, message, capsys):
    with pytest.raises(SystemExit) as exc:
        main(argv)
    assert exc.value.code == 2
    assert message in capsys.readouterr().err


def test_latex_takes_the_model_of_a_parameter_file(capsys):
    assert main(["latex", "--params", str(ROOT / "examples" / "nose_gear.toml")]) == 0
    assert "fifth order" in capsys.readouterr().out


def test_energy_command(capsys):
    assert main(["energy", "yaw_lateral", "--set", "V=6", "c_y=4", "beta=0.2", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert sorted(round(d["wavelength"], 1) for d in data) == [12.6, 57.5]        # Figs 6.22-6.23 at V = 6
    assert main(["energy", "--circle", "straight_tangent", "--wavelength", "12", "--json"]) == 0
    row = json.loads(capsys.readouterr().out)[0]
    xc, yc, r = ss.zero_energy_circle("straight_tangent", 12.0)
    assert (row["x_c"], row["y_c"], row["radius"]) == pytest.approx((xc, yc, r))
    with pytest.raises(SystemExit) as exc:
        main(["energy", "--circle", "straight_tangent"])
    assert exc.value.code == 2 and "needs --wavelength" in capsys.readouterr().err


# ----------------------------------------------------------------------------- issue 15, item 3: CLI gaps
def test_unknown_tyre_lists_the_same_tyres_as_the_library(capsys):
    with pytest.raises(ValueError) as lib:
        ss.model("trailing_wheel", tyre="foo")
    with pytest.raises(SystemExit) as exc:
        main(["boundary", "trailing_wheel", "--tyre", "foo", "--x", "V=1:5", "--y", "e=-1:5"])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert str(lib.value) in err
    for tyre in ("straight_tangent", "single_point", "von_schlippe", "exact_string"):
        assert tyre in err


def test_energy_help_has_no_dimensional_paragraph(capsys):
    with pytest.raises(SystemExit):
        main(["energy", "--help"])
    out = capsys.readouterr().out
    assert "--dimensional" not in out and "(6.74)" in out
    with pytest.raises(SystemExit):
        main(["chart", "--help"])
    assert "with --dimensional, --x/--y/--set take physical quantities" in capsys.readouterr().out


def test_help_describes_yaw_lateral_groups_with_I_z(capsys):
    with pytest.raises(SystemExit):
        main(["chart", "--help"])
    out = capsys.readouterr().out
    trailing, yaw = out.split("  trailing_wheel:")[1].split("  yaw_lateral:")
    yaw = yaw.split("\n\n")[0]
    row = {line.split()[0]: line for line in yaw.splitlines() if line.strip()}
    assert "sqrt(I_z/(C_Falpha a_o^3))" in row["V"] and "sqrt(I_z C_Falpha a_o)" in row["k"]
    assert "sqrt(I/(C_Falpha a_o^3))" in trailing          # the trailing wheel's inertia is I (6.10)


@pytest.mark.parametrize("command", ["limit-cycles", "simulate"])
def test_nonlinear_help_lists_the_models_it_takes(command, capsys):
    with pytest.raises(SystemExit):
        main([command, "--help"])
    out = " ".join(capsys.readouterr().out.split())
    assert "trailing_wheel (third order" in out and "yaw_lateral (fifth order" in out
    assert "notes 5" not in out


@pytest.mark.parametrize("argv, message", [
    (["limit-cycles", "rigid_wheel", "--set", "V=1"], "limit-cycles takes trailing_wheel or yaw_lateral"),
    (["simulate", "rigid_wheel", "--set", "V=1", "--psi0", "0.1"], "simulate takes trailing_wheel or yaw_lateral"),
    (["simulate", "examples/landing_gear.py:landing_gear", "--psi0", "0.1"], "not defined for user models"),
])
def test_nonlinear_commands_name_the_models_they_take(argv, message, capsys):
    with pytest.raises(SystemExit) as exc:
        main(argv)
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert message in err and "third-order trailing_wheel" not in err


def test_limit_cycles_of_a_linear_model_say_that_it_is_linear(capsys):
    assert main(["limit-cycles", "trailing_wheel", "--set", "V=6.66", "k=0.1"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("no limit cycle") and "the model is linear" in out and "alpha_sl" in out


def test_simulate_plot_is_titled_with_its_model(tmp_path, monkeypatch):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.figure
    titles = []
    original = matplotlib.figure.Figure.suptitle
    monkeypatch.setattr(matplotlib.figure.Figure, "suptitle",
                        lambda self, t, *a, **k: titles.append(t) or original(self, t, *a, **k))
    out = tmp_path / "traj.png"
    assert main(["simulate", "yaw_lateral", "--set", "V=6", "c_y=4", "beta=0.2", "alpha_sl=0.3", "--psi0", "0.01",
                 "--distance", "20", "-o", str(out), "--quiet"]) == 0
    assert titles and titles[0].startswith("yaw-lateral system") and "trailing wheel" not in titles[0]


def test_latex_takes_a_tyre_and_a_user_model(tmp_path, capsys):
    assert main(["latex", "trailing_wheel", "--tyre", "single_point"]) == 0
    out = capsys.readouterr().out
    assert "single point tyre" in out and "straight tangent tyre" not in out
    assert main(["latex", "trailing_wheel", "--tyre", "von_schlippe", "--tyre-forces", "string"]) == 0
    out = capsys.readouterr().out
    assert "Von Schlippe tyre (string forces)" in out and "c_{00}" in out
    gear = tmp_path / "gear.tex"
    assert main(["latex", str(ROOT / "examples" / "landing_gear.py") + ":landing_gear", "-o", str(gear),
                 "--quiet"]) == 0
    assert "a_{7}" in gear.read_text()
    with pytest.raises(SystemExit) as exc:
        main(["latex", "yaw_lateral", "--tyre", "single_point"])
    assert exc.value.code == 2 and "has no tyre option" in capsys.readouterr().err


def test_first_build_of_a_user_model_says_so_on_stderr(monkeypatch, capsys):
    import time

    from shimmy_sym import cli
    from shimmy_sym.symbolic import define
    monkeypatch.setattr(cli, "BUILD_NOTICE_AFTER", 0.05)
    monkeypatch.setattr(define, "load_factory", lambda spec: time.sleep(0.5) or ss.model("trailing_wheel"))
    cli._model_of("my/gear.py:gear", None)
    captured = capsys.readouterr()
    assert captured.err.count("\n") == 1 and "building user model gear (first use" in captured.err
    assert captured.out == ""
    cli._model_of("my/gear.py:gear", None, quiet=True)
    assert capsys.readouterr().err == ""
    monkeypatch.setattr(define, "load_factory", lambda spec: ss.model("trailing_wheel"))   # cached: fast, silent
    cli._model_of("my/gear.py:gear", None)
    assert capsys.readouterr().err == ""


def test_latex_takes_the_tyre_of_a_parameter_file(capsys):
    assert main(["latex", "--params", str(ROOT / "examples" / "caster_wheel.toml")]) == 0
    out = capsys.readouterr().out
    assert "straight tangent tyre" in out and "single point tyre" not in out


@pytest.mark.slow
def test_first_build_notice_end_to_end(tmp_path):
    """A fresh cache: the first `shimmy latex` of the landing gear says on stderr that it builds the model (one
    line), --quiet does not; the second run (cached) is silent."""
    import os
    env = dict(os.environ, SHIMMY_SYM_CACHE=str(tmp_path / "cache"))
    spec = str(ROOT / "examples" / "landing_gear.py") + ":landing_gear"
    run = [sys.executable, "-m", "shimmy_sym.cli", "latex", spec, "-o", str(tmp_path / "gear.tex")]
    first = subprocess.run(run, capture_output=True, text=True, env=env, cwd=ROOT)
    assert first.returncode == 0, first.stderr
    assert first.stderr.startswith("building user model landing_gear (first use") and first.stderr.count("\n") == 1
    again = subprocess.run(run, capture_output=True, text=True, env=env, cwd=ROOT)
    assert again.returncode == 0 and again.stderr == ""
    quiet = subprocess.run(run + ["--quiet"], capture_output=True, text=True,
                           env=dict(env, SHIMMY_SYM_CACHE=str(tmp_path / "other")), cwd=ROOT)
    assert quiet.returncode == 0 and quiet.stderr == ""
