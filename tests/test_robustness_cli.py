"""Robustness of the ``shimmy`` command line (issue #14): output files checked before computing and written
atomically, strict parameter files, one-line errors with the right exit code, finite numbers, wrong types."""
import errno
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

import shimmy_sym.cli as cli
from shimmy_sym.cli import main

ROOT = Path(__file__).resolve().parent.parent
CASTER = ROOT / "examples" / "caster_wheel.toml"
BOUNDARY = ["boundary", "trailing_wheel", "--x", "V=0.05:20", "--y", "e=-1:5"]
CHART = ["chart", "trailing_wheel", "--x", "V=0.05:20", "--y", "e=-1:5", "--resolution", "20"]


def fails(argv, capsys, code=2):
    """Run ``main(argv)``: it must exit with ``code`` and one line ``shimmy: error: ...``; returns that line."""
    with pytest.raises(SystemExit) as exc:
        main(argv)
    assert exc.value.code == code
    err = capsys.readouterr().err
    assert "Traceback" not in err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("shimmy: error: "), err
    return lines[0]


@pytest.fixture
def no_computation(monkeypatch):
    """Fail the test if the request gets as far as loading the model (output paths are checked before)."""
    def computed(args):
        raise AssertionError("the output path must be checked before the model is loaded")
    monkeypatch.setattr(cli, "_load", computed)
    monkeypatch.setattr(cli, "latex_document", computed)
    monkeypatch.setattr(cli, "_nonlinear", computed)


# ----------------------------------------------------------------------------- 1. output files
def test_output_that_is_the_input_file_is_refused(tmp_path, capsys, no_computation):
    params = tmp_path / "my.toml"
    params.write_text(CASTER.read_text())
    before = params.read_bytes()
    line = fails(BOUNDARY + ["--params", str(params), "-o", str(params)], capsys)
    assert "is the input file" in line and "refusing to overwrite it" in line
    # the same file under another spelling, or a hard link, with a suffix boundary writes
    data = tmp_path / "in.json"
    data.write_text(CASTER.read_text())
    other = tmp_path / "sub"
    other.mkdir()
    assert "is the input file" in fails(BOUNDARY + ["--params", str(data), "-o", str(other / ".." / "in.json")],
                                        capsys)
    os.link(data, tmp_path / "link.json")
    assert "is the input file" in fails(BOUNDARY + ["--params", str(data), "-o", str(tmp_path / "link.json")],
                                        capsys)
    assert params.read_bytes() == before and data.read_text() == CASTER.read_text()


def test_output_that_is_the_user_model_file_is_refused(tmp_path, capsys, no_computation):
    model = tmp_path / "gear.py"
    model.write_text("def f():\n    pass\n")
    line = fails(["chart", f"{model}:f", "--x", "V=1:5", "--y", "e=0:1", "-o", str(model)], capsys)
    assert "is the input file" in line
    assert model.read_text() == "def f():\n    pass\n"


@pytest.mark.parametrize("argv, name, message", [
    (BOUNDARY, "b.png", "boundary writes .csv, .json files, got suffix '.png'"),
    (BOUNDARY, "b.txt", "boundary writes .csv, .json files, got suffix '.txt'"),
    (BOUNDARY, "b", "boundary writes .csv, .json files, got a name without suffix"),
    (CHART, "c.csv", "got suffix '.csv'"),
    (CHART, "c", "got a name without suffix"),
    (["latex", "yaw_lateral"], "doc.pdf", "latex writes .tex files, got suffix '.pdf'"),
    (["simulate", "trailing_wheel", "--set", "V=6", "--psi0", "0.01"], "s.json", "simulate writes"),
])
def test_unsupported_output_suffix_names_the_supported_ones(tmp_path, capsys, no_computation, argv, name, message):
    line = fails(argv + ["-o", str(tmp_path / name)], capsys)
    assert message in line
    if argv[0] in ("chart", "simulate"):
        assert ".png" in line and ".svg" in line and ".pdf" in line
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("argv", [CHART, BOUNDARY, ["latex", "yaw_lateral"]])
def test_output_that_is_a_folder_is_refused(tmp_path, capsys, no_computation, argv):
    assert "is a folder" in fails(argv + ["-o", str(tmp_path)], capsys)
    assert "is a folder" in fails(argv + ["-o", str(tmp_path / "dir.csv") + "/"], capsys)
    (tmp_path / "d.png").mkdir()
    (tmp_path / "d.json").mkdir()
    (tmp_path / "d.tex").mkdir()
    assert "is a folder" in fails(argv + ["-o", str(tmp_path / ("d" + {"chart": ".png", "boundary": ".json"}.get(
        argv[0], ".tex")))], capsys)
    assert not (tmp_path.parent / (tmp_path.name + ".png")).exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["d.json", "d.png", "d.tex"]


def test_output_folder_must_exist(tmp_path, capsys, no_computation):
    line = fails(BOUNDARY + ["-o", str(tmp_path / "nonexistent" / "x.csv")], capsys)
    assert "does not exist" in line
    (tmp_path / "file").write_text("")
    assert "is not a folder" in fails(BOUNDARY + ["-o", str(tmp_path / "file" / "x.csv")], capsys)


def test_parameter_file_that_is_a_folder(tmp_path, capsys):
    assert "is a folder, not a TOML file" in fails(BOUNDARY + ["--params", str(tmp_path)], capsys)


def test_files_are_written_whole_with_the_format_of_their_suffix(tmp_path, capsys):
    svg = tmp_path / "c.SVG"
    assert main(CHART + ["-o", str(svg)]) == 0
    assert svg.read_text().lstrip().startswith("<?xml") and "<svg" in svg.read_text()
    assert capsys.readouterr().out.strip().endswith(f"wrote {svg}")
    out = tmp_path / "b.json"
    assert main(BOUNDARY + ["-o", str(out)]) == 0
    assert isinstance(json.loads(out.read_text()), list)
    assert f"wrote {out}" in capsys.readouterr().out
    umask = os.umask(0)
    os.umask(umask)
    assert out.stat().st_mode & 0o777 == 0o666 & ~umask
    assert sorted(p.name for p in tmp_path.iterdir()) == ["b.json", "c.SVG"]        # no temporary file left


def test_a_failed_write_leaves_the_old_file(tmp_path, capsys, monkeypatch):
    out = tmp_path / "b.csv"
    out.write_text("old\n")

    def full(src, dst):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
    monkeypatch.setattr(cli.os, "replace", full)
    line = fails(BOUNDARY + ["-o", str(out), "--quiet"], capsys, code=1)
    assert line == f"shimmy: error: cannot write {out}: No space left on device"
    assert out.read_text() == "old\n" and [p.name for p in tmp_path.iterdir()] == ["b.csv"]


def test_full_stdout_is_one_line_and_exit_1(tmp_path):
    if not os.path.exists("/dev/full"):
        pytest.skip("no /dev/full")
    with open("/dev/full", "w") as full:
        r = subprocess.run([sys.executable, "-m", "shimmy_sym.cli", "latex", "yaw_lateral"], stdout=full,
                           stderr=subprocess.PIPE, text=True, cwd=ROOT)
    assert r.returncode == 1
    assert r.stderr == "shimmy: error: cannot write to standard output: No space left on device\n"


def test_closed_pipe_exits_quietly():
    p = subprocess.Popen([sys.executable, "-m", "shimmy_sym.cli", "latex", "yaw_lateral"], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, cwd=ROOT)
    p.stdout.close()                       # like `| head`: the reader is gone before shimmy writes
    err = p.stderr.read().decode()
    assert p.wait(timeout=120) == 1
    assert err == ""


# ----------------------------------------------------------------------------- 2. parameter files
def write(tmp_path, body, name="p.toml"):
    f = tmp_path / name
    f.write_text(body)
    return f


def test_boolean_as_string_in_a_file_is_an_error(tmp_path, capsys):
    f = write(tmp_path, CASTER.read_text().replace("[parameters]", 'inertia_includes_caster = "false"\n[parameters]'))
    line = fails(BOUNDARY + ["--params", str(f)], capsys)
    assert str(f) in line and "'inertia_includes_caster' must be a TOML boolean" in line


def test_file_tyre_is_checked(tmp_path, capsys):
    f = write(tmp_path, CASTER.read_text().replace('"straight_tangent"', '"nonsense_tyre"'))
    line = fails(BOUNDARY + ["--params", str(f)], capsys)
    assert str(f) in line and "unknown tyre 'nonsense_tyre'" in line
    # without a model key the tyre is checked against MODEL
    g = write(tmp_path, 'tyre = "single_point"\n[parameters]\na = "0.1 m"\n', "g.toml")
    line = fails(["boundary", "yaw_lateral", "--x", "V=1:5", "--y", "e=0:1", "--params", str(g)], capsys)
    assert str(g) in line and "key 'tyre'" in line and "no tyre option" in line


def test_file_tyre_is_used_unless_tyre_is_given(tmp_path, capsys):
    def boundaries(*extra):
        assert main(BOUNDARY + ["--json", *extra]) == 0
        return [(d["kind"], len(d["x"]), round(d["x"][0], 9)) for d in json.loads(capsys.readouterr().out)]
    single = write(tmp_path, CASTER.read_text().replace('"straight_tangent"', '"single_point"'), "single.toml")
    plain = write(tmp_path, CASTER.read_text().replace('tyre = "straight_tangent"\n', ""), "plain.toml")
    from_file = boundaries("--params", str(single))
    assert from_file == boundaries("--params", str(plain), "--tyre", "single_point")
    assert from_file != boundaries("--params", str(plain))
    assert boundaries("--params", str(single), "--tyre", "straight_tangent") == boundaries("--params", str(plain))


def test_binary_parameter_file_is_named(tmp_path, capsys):
    f = tmp_path / "image.toml"
    f.write_bytes(b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR\xff\xfe")
    line = fails(BOUNDARY + ["--params", str(f)], capsys)
    assert str(f) in line and "not a TOML file" in line


@pytest.mark.parametrize("axis", ["V=1:2:3", "V=1:2:", "V=:1:2"])
def test_range_with_three_parts_says_lo_hi(axis, capsys):
    with pytest.raises(SystemExit) as exc:
        main(["boundary", "trailing_wheel", "--x", axis, "--y", "e=-1:5"])
    assert exc.value.code == 2
    message = capsys.readouterr().err.strip().splitlines()[-1]
    assert "expected NAME=LO:HI" in message and "exactly two ends" in message
    assert "units are only accepted" not in message


# ----------------------------------------------------------------------------- 3. one-line errors
@pytest.mark.parametrize("source, message", [
    ("def f(:\n", "syntax error on line 1"),
    ("import shimmy_no_such_module_xyz\n", "an import failed"),
    ("import sys\nsys.exit(0)\n", "called sys.exit(0)"),
    ("def f():\n    return 1 / 0\n", "f() raised ZeroDivisionError"),
    ("def f(n):\n    return n\n", "needs arguments"),
])
def test_user_model_errors_are_one_line(tmp_path, capsys, source, message):
    f = tmp_path / "model.py"
    f.write_text(source)
    line = fails(["boundary", f"{f}:f", "--x", "V=1:5", "--y", "e=0:1"], capsys)
    assert str(f) in line and message in line


def test_non_python_model_file(tmp_path, capsys):
    f = tmp_path / "model.txt"
    f.write_text("def f():\n    pass\n")
    assert "is not a Python file (.py)" in fails(["boundary", f"{f}:f", "--x", "V=1:5", "--y", "e=0:1"], capsys)


@pytest.mark.parametrize("command", ["chart", "boundary"])
def test_help_says_a_model_file_is_executed(command, capsys):
    with pytest.raises(SystemExit) as exc:
        main([command, "--help"])
    assert exc.value.code == 0
    assert "the file is executed as Python code" in " ".join(capsys.readouterr().out.split())


@pytest.mark.parametrize("error, code", [(TypeError("bad\ntype"), 2), (ValueError("bad value"), 2),
                                         (OSError(errno.EACCES, "Permission denied", "/x.csv"), 1),
                                         (FileNotFoundError("no generated evaluators in /x: run 'make derive'"), 1)])
def test_errors_are_one_line_with_exit_code(monkeypatch, capsys, error, code):
    def raise_(args):
        raise error
    monkeypatch.setattr(cli, "_run", raise_)
    line = fails(["latex", "yaw_lateral"], capsys, code=code)
    assert line in ("shimmy: error: bad type", "shimmy: error: bad value", "shimmy: error: Permission denied: /x.csv",
                    "shimmy: error: no generated evaluators in /x: run 'make derive'")


def test_missing_generated_files(tmp_path):
    env = dict(os.environ, SHIMMY_SYM_GENERATED=str(tmp_path))
    run = [sys.executable, "-m", "shimmy_sym.cli"]
    r = subprocess.run(run + ["--help"], capture_output=True, text=True, env=env, cwd=ROOT)
    assert r.returncode == 0 and "not available" in r.stdout and r.stderr == ""
    r = subprocess.run(run + ["chart", "--help"], capture_output=True, text=True, env=env, cwd=ROOT)
    assert r.returncode == 0 and "--params" in r.stdout
    r = subprocess.run(run + BOUNDARY, capture_output=True, text=True, env=env, cwd=ROOT)
    assert r.returncode == 1
    assert r.stderr.count("\n") == 1 and "shimmy: error:" in r.stderr and "make derive" in r.stderr


# ----------------------------------------------------------------------------- 4./5. numbers and types
@pytest.mark.parametrize("argv, message", [
    (["simulate", "trailing_wheel", "--set", "V=6", "--psi0", "nan"], "expected a finite number, got 'nan'"),
    (["simulate", "trailing_wheel", "--set", "V=6", "--psi0", "0.01", "--distance", "inf"], "finite number"),
    (["energy", "--circle", "straight_tangent", "--wavelength", "nan"], "finite number"),
    (BOUNDARY[:4] + ["--y", "e=-1:1e999"], "not a finite number"),
    (BOUNDARY + ["--set", "k=1e400"], "not a finite number"),
    (BOUNDARY + ["--set", "k="], "expected NAME=VALUE"),
    (BOUNDARY + ["--set", "=1"], "expected NAME=VALUE"),
])
def test_cli_numbers_are_finite(argv, message, capsys):
    with pytest.raises(SystemExit) as exc:
        main(argv)
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err and "y0" not in err


@pytest.mark.parametrize("argv, message", [
    (["energy", "--circle", "straight_tangent", "--wavelength", "6", "--set", "a=1,2"], "--set a: give one value"),
    (["energy", "yaw_lateral", "--set", "V=6,7"], "--set V: give one value"),
    (["energy", "yaw_lateral", "--circle", "straight_tangent", "--wavelength", "6"], "either MODEL"),
    (["energy", "--circle", "straight_tangent", "--tyre", "single_point", "--wavelength", "6"], "--tyre is for MODEL"),
    (["energy", "yaw_lateral", "--set", "V=6", "--wavelength", "6"], "--wavelength is for --circle"),
    (["limit-cycles", "trailing_wheel", "--set", "V=6,7"], "--set V: give one value"),
])
def test_wrong_cli_types_are_one_line(argv, message, capsys):
    assert message in fails(argv, capsys)


def test_file_quantities_a_model_does_not_use_are_rejected(tmp_path, capsys):
    f = write(tmp_path, CASTER.read_text() + 'c_y = "1000 N/m"\nI_p = "0.3 kg m^2"\n')
    line = fails(BOUNDARY + ["--params", str(f)], capsys)
    assert str(f) in line and "I_p, c_y are not used by trailing_wheel; remove them" in line
    g = write(tmp_path, CASTER.read_text().replace('I = "5.4 kg m^2"', 'I = "5.4 kg m^2"\nI_z = "5 kg m^2"'), "g.toml")
    assert "I_z is not used by trailing_wheel; remove it" in fails(BOUNDARY + ["--params", str(g)], capsys)
    # the string force law has no trail parameter: the file's t would be dropped
    line = fails(BOUNDARY + ["--params", str(CASTER), "--tyre", "von_schlippe", "--tyre-forces", "string"], capsys)
    assert "trailing_wheel-von_schlippe-string has no parameter t" in line


def test_one_missing_generated_file(tmp_path):
    import shutil
    gen = tmp_path / "generated"
    shutil.copytree(ROOT / "generated", gen)
    (gen / "trailing_wheel-straight_tangent.json").unlink()
    (gen / "latex" / "yaw_lateral.tex").unlink()
    (gen / "yaw_lateral.json").unlink()        # shimmy latex builds its document from the model's metadata
    env = dict(os.environ, SHIMMY_SYM_GENERATED=str(gen))
    run = [sys.executable, "-m", "shimmy_sym.cli"]
    r = subprocess.run(run + ["--help"], capture_output=True, text=True, env=env, cwd=ROOT)
    assert r.returncode == 0 and "not available: no generated model 'trailing_wheel-straight_tangent'" in r.stdout
    for argv in (BOUNDARY, ["latex", "yaw_lateral"]):
        r = subprocess.run(run + argv, capture_output=True, text=True, env=env, cwd=ROOT)
        assert r.returncode in (1, 2) and r.stderr.count("\n") == 1 and r.stderr.startswith("shimmy: error: ")


# ----------------------------------------------------------------------------- issue 30
def test_cycles_of_the_linear_model_are_a_one_line_error(capsys):
    """Item 5: `shimmy cycles` without a non-linear element (it returned 57 'cycles' with folds)."""
    line = fails(["cycles", "trailing_wheel", "--continue", "k=0.02:0.32", "--set", "V=6.66", "e=0"], capsys)
    assert "non-linear element" in line


_SUBCOMMANDS = {
    "sweep": (["sweep", "trailing_wheel", "--axis", "V=1:2:3"], ".nc"),
    "boundary": (BOUNDARY, ".csv"),
    "chart": (CHART, ".png"),
    "latex": (["latex", "trailing_wheel"], ".tex"),
}


@pytest.mark.parametrize("kind", ["fifo", "symlink-to-fifo"])
@pytest.mark.parametrize("command", list(_SUBCOMMANDS))
def test_output_that_is_a_fifo_or_a_link_to_one_is_refused_by_every_subcommand(tmp_path, capsys, no_computation,
                                                                              command, kind):
    """Item 10: `shimmy sweep -o LINK` replaced a FIFO (or, as root, a device node behind a link) with a
    regular file; every subcommand now runs the one output check (the others already refused)."""
    argv, suffix = _SUBCOMMANDS[command]
    fifo = tmp_path / f"pipe{suffix}"
    os.mkfifo(fifo)
    target = fifo
    if kind == "symlink-to-fifo":
        target = tmp_path / f"link{suffix}"
        target.symlink_to(fifo)
    line = fails(argv + ["-o", str(target)], capsys)
    assert "exists and is not a regular file" in line
    assert fifo.exists() and not fifo.is_file() and os.path.islink(target) == (kind == "symlink-to-fifo")


def test_sweep_output_gets_the_users_umask(tmp_path):
    """Item 10: a new sweep output had mode 0600 (mkstemp's); now 0666 & ~umask, as every other output."""
    out = tmp_path / "s.nc"
    old = os.umask(0o022)
    try:
        assert main(["sweep", "trailing_wheel", "--axis", "V=1:2:3", "--set", "e=0.5", "-o", str(out),
                     "--quiet"]) == 0
    finally:
        os.umask(old)
    assert (out.stat().st_mode & 0o777) == 0o644
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]          # no temporary left


# ----------------------------------------------------------------------------- issue 30, item 11 (CLI)
@pytest.mark.parametrize("argv, size", [
    (["sweep", "trailing_wheel", "--axis", "e=-1:5:2000000000", "--set", "V=3"], "2000000000 values"),
    (["sweep", "trailing_wheel", "--sample", "e=uniform(0,1)", "-n", "8589934592", "--set", "V=3", "--quiet"],
     "8589934592"),
    (CHART[:-1] + ["100000", "-o", "OUT.png"], "resolution 100000"),
], ids=["axis", "samples", "chart"])
def test_requests_beyond_the_memory_limit_are_one_line_errors(tmp_path, capsys, monkeypatch, argv, size):
    """Each of these was a MemoryError traceback (after the allocation was tried)."""
    monkeypatch.setenv("SHIMMY_SYM_MAX_MEMORY", "4G")
    argv = [str(tmp_path / a) if a == "OUT.png" else a for a in argv]
    line = fails(argv, capsys)
    assert size in line and "more than the limit 4 GiB (SHIMMY_SYM_MAX_MEMORY)" in line


# ----------------------------------------------------------------------------- issue 30, item 12
def test_params_from_an_endless_file_is_a_bounded_read(capsys):
    """`--params /dev/zero` read without limit (memory grew until killed); now at most MAX_FILE_BYTES + 1.
    In a subprocess with a memory cap, so a regression fails instead of exhausting the machine."""
    code = ("import resource, sys; resource.setrlimit(resource.RLIMIT_AS, (2 << 30, 2 << 30)); "
            "from shimmy_sym.cli import main; sys.exit(main(['boundary', 'trailing_wheel', '--x', 'V=0.05:20', "
            "'--y', 'e=-1:5', '--params', '/dev/zero']))")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2, proc.stderr[-2000:]
    assert proc.stderr.strip().splitlines() == [
        "shimmy: error: parameter file '/dev/zero' is larger than 1048576 bytes (MAX_FILE_BYTES): not a file this "
        "program reads"]


def test_oversized_model_file_is_refused(tmp_path):
    from shimmy_sym.numeric.paths import MAX_FILE_BYTES
    from shimmy_sym.symbolic.define import load_factory
    big = tmp_path / "big.py"
    big.write_text("#" * (MAX_FILE_BYTES + 1) + "\n")
    with pytest.raises(ValueError, match="larger than 1048576 bytes"):
        load_factory(f"{big}:model")


# ----------------------------------------------------------------------------- issue 30, item 13 (CLI)
@pytest.mark.parametrize("argv", [BOUNDARY, ["sweep", "trailing_wheel", "--axis", "V=1:2:3", "--set", "e=0.5",
                                            "--quiet"]], ids=["boundary", "sweep"])
def test_closed_stdout_is_a_one_line_error(argv):
    """`shimmy boundary ... >&-` was an AttributeError traceback (sys.stdout is None); print() would also
    drop the result silently.  Now exit 1 and one line on stderr."""
    cmd = " ".join([f"'{sys.executable}'", "-m", "shimmy_sym.cli", *argv]) + " >&-"
    proc = subprocess.run(["sh", "-c", cmd], capture_output=True, text=True, timeout=300, env=dict(os.environ))
    assert proc.returncode == 1, proc.stderr[-2000:]
    assert proc.stderr.strip().splitlines() == ["shimmy: error: cannot write to standard output: it is closed"]


def test_example_out_that_is_a_file_is_refused_before_the_work(tmp_path):
    """`examples/shimmy_probability.py --out FILE` raised FileExistsError after the whole study."""
    target = tmp_path / "a_file"
    target.write_text("keep me")
    proc = subprocess.run([sys.executable, str(ROOT / "examples" / "shimmy_probability.py"), "--out", str(target),
                           "-n", "10"], capture_output=True, text=True, timeout=120, env=dict(os.environ))
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    assert "exists and is not a folder" in proc.stderr and target.read_text() == "keep me"


# ----------------------------------------------------------------------------- issue 30, item 14
@pytest.mark.parametrize("argv, match", [
    (["sweep", "trailing_wheel", "--axis", "V=1:2:3", "--axis", "V=4:5:3"], "'V' is given twice with --axis"),
    (["sweep", "trailing_wheel", "--axis", "V=1:2:3", "--sample", "k=uniform(0,1)", "--sample", "k=uniform(0,2)",
      "-n", "4"], "'k' is given twice with --sample"),
    (["sweep", "trailing_wheel", "--axis", "V=1:2:3", "--set", "k=0.1", "--set", "k=0.2"], "'k' is given twice with --set"),
    (["sweep", "trailing_wheel", "--axis", "V=1:2:3", "--set", "k=0.1", "k=0.2"], "'k' is given twice with --set"),
    (BOUNDARY + ["--set", "k=0.1", "--set", "k=0.2"], "'k' is set twice in --set"),
    (["cycles", "trailing_wheel", "--continue", "k=0.02:0.32", "--set", "V=6.66", "--set", "V=5"],
     "'V' is set twice in --set"),
], ids=["axis", "sample", "set-repeated", "set-one", "boundary-set-repeated", "cycles-set-repeated"])
def test_a_parameter_given_twice_is_refused(capsys, argv, match):
    """Repeated --axis/--sample/--set of one name took the last silently (and a second --set replaced the
    whole first one)."""
    assert match in fails(argv, capsys)


def test_repeated_set_options_add_up(capsys, tmp_path):
    """Two --set options are both used (the second used to replace the first): the sweep records k and e."""
    out = tmp_path / "s.nc"
    assert main(["sweep", "trailing_wheel", "--axis", "V=1:2:3", "--set", "k=0.1", "--set", "e=0.7", "-o", str(out),
                 "--quiet"]) == 0
    import xarray as xr
    with xr.open_dataset(out) as ds:
        assert float(ds.k) == 0.1 and float(ds.e) == 0.7
