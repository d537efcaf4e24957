"""``shimmy sweep`` (shimmy_sym.sweep_cli), called directly: the files it writes equal ss.sweep's Dataset."""
import argparse

import numpy as np
import pytest

import shimmy_sym as ss

xr = pytest.importorskip("xarray")
from shimmy_sym.sweep_cli import add_sweep_parser, parse_axis, parse_sample  # noqa: E402


def run(argv):
    parser = argparse.ArgumentParser(prog="shimmy")
    add_sweep_parser(parser.add_subparsers(dest="command"))
    args = parser.parse_args(argv)
    return args.command_function(args)


def test_grid_to_netcdf_equals_the_sweep(tmp_path):
    out = tmp_path / "chart.nc"
    assert run(["sweep", "trailing_wheel", "--axis", "e=-1:5:7", "--axis", "V=0.1:20:5", "--set", "k=0.1",
                "-o", str(out), "--quiet"]) == 0
    ref = ss.sweep(ss.model("trailing_wheel"), e=np.linspace(-1, 5, 7), V=np.linspace(0.1, 20, 5), k=0.1)
    got = xr.load_dataset(out)
    assert got.stable.dims == ("e", "V") and got.stable.dtype == bool
    xr.testing.assert_identical(got, ref)


def test_sample_to_csv(tmp_path):
    out = tmp_path / "mc.csv"
    run(["sweep", "trailing_wheel", "--axis", "V=1,5", "--sample", "k=uniform(0,0.3)", "--sample",
         "c_psi=normal(1,0.1)", "-n", "16", "--seed", "1", "--variables", "stable", "-o", str(out), "--quiet"])
    lines = out.read_text().splitlines()
    assert lines[0].split(",")[:3] == ["sample", "V", "stable"] and len(lines) == 1 + 32
    ref = ss.sweep(ss.model("trailing_wheel"), method="monte_carlo", n=16, seed=1, V=np.array([1.0, 5.0]),
                   k=parse_sample("k=uniform(0,0.3)")[1], c_psi=parse_sample("c_psi=normal(1,0.1)")[1],
                   variables="stable")
    assert [l.split(",")[2] == "True" for l in lines[1:]] == list(ref.stable.values.ravel())


def test_summary_without_output(capsys):
    run(["sweep", "yaw_lateral", "--axis", "V=0.5:5:4", "--variables", "stable"])
    assert "yaw_lateral" in capsys.readouterr().out


@pytest.mark.parametrize("argv, message", [
    (["--axis", "e=1:2"], "NAME=lo:hi:n"),
    (["--axis", "V=1:2:3", "--sample", "k=gauss(1,2)"], "law one of"),
    (["--axis", "V=1:2:3", "--sample", "k=normal(1,-2)"], "standard deviation"),
    (["--axis", "V=1:2:3", "--sample", "k=uniform(0,1)"], "needs -n"),
    (["--axis", "V=1:2:3", "--set", "V=2"], "more than once"),
    (["--axis", "V=1:2:3", "--set", "k=-1"], "'k' must be >= 0"),
    (["--axis", "V=1:2:3", "-o", "x.txt"], ".nc"),
])
def test_bad_input_is_a_value_error(argv, message):
    with pytest.raises(ValueError, match=message):
        run(["sweep", "trailing_wheel", *argv])


def test_parse_axis_values():
    assert parse_axis("e=0,1.5")[0] == "e"
    np.testing.assert_array_equal(parse_axis("V=1:2:3")[1], [1.0, 1.5, 2.0])
    assert parse_sample("m=triangular(0,1,2)")[1].mean() == pytest.approx(1.0)
    assert parse_sample("m=lognormal(2,0.1)")[1].median() == pytest.approx(2.0)
