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


@pytest.mark.parametrize("argv", [["--help"], ["chart", "--help"], ["boundary", "--help"]])
def test_help_explains_options_with_book_symbols(argv, capsys):
    with pytest.raises(SystemExit) as exc:
        main(argv)
    assert exc.value.code == 0
    out = capsys.readouterr().out
    assert "(6.10)" in out and "kappa" in out and "c_psi" in out
    if argv[0] != "--help":
        for option in ("--x", "--y", "--set", "--tyre"):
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
