"""The ``shimmy sweep`` subcommand: :func:`shimmy_sym.sweeps.sweep` from the command line, NetCDF or CSV out.

Examples
--------
::

    shimmy sweep trailing_wheel --axis e=-1:5:61 --axis V=0.1:20:50 --set k=0.1 -o chart.nc
    shimmy sweep trailing_wheel --axis V=1:30:300 --sample k=uniform(0,0.3) --sample c_psi=normal(1,0.1) \\
        -n 4096 --seed 1 -o result.nc

The CLI module wires it with :func:`add_sweep_parser` (``subparsers`` of its parser); the parsed arguments
carry ``sweep_command`` as ``args.command_function``.
"""
from __future__ import annotations

import re
import sys
import time
from pathlib import Path

import numpy as np

from shimmy_sym.limits import check_memory
from shimmy_sym.numeric import model as build_model
from shimmy_sym.outputs import atomic_output, check_output_path
from shimmy_sym.sweeps import VARIABLES

__all__ = ["add_sweep_parser", "sweep_command", "parse_axis", "parse_sample", "DISTRIBUTIONS", "MAX_CSV_ROWS"]

#: distributions of ``--sample NAME=law(args)``: law -> (number of arguments, meaning)
DISTRIBUTIONS = {
    "normal": (2, "normal(mean, standard deviation)"),
    "uniform": (2, "uniform(lo, hi)"),
    "lognormal": (2, "lognormal(median, sigma of the logarithm)"),
    "triangular": (3, "triangular(lo, mode, hi)"),
}
#: largest result written as CSV (one row per point); larger results need NetCDF
MAX_CSV_ROWS = 1_000_000

_NAME = r"[A-Za-z_][A-Za-z_0-9]*"


def parse_axis(text: str):
    """``NAME=lo:hi:n`` (a range of n values) or ``NAME=v1,v2,...`` -> ``(name, values)``.

    Parameters
    ----------
    text : str
        The argument of ``--axis``.
    """
    m = re.fullmatch(rf"\s*({_NAME})\s*=\s*(.+)", text)
    if not m:
        raise ValueError(f"--axis {text!r}: expected NAME=lo:hi:n or NAME=v1,v2,...")
    name, spec = m.group(1), m.group(2)
    try:
        if ":" in spec:
            parts = spec.split(":")
            if len(parts) != 3:
                raise ValueError
            lo, hi, n = float(parts[0]), float(parts[1]), int(parts[2])
            if n < 1:
                raise ValueError
        else:
            return name, np.array([float(v) for v in spec.split(",")])
    except ValueError:
        raise ValueError(f"--axis {text!r}: expected NAME=lo:hi:n (n an integer >= 1) or NAME=v1,v2,... "
                         "with numbers") from None
    check_memory(f"--axis {text!r} ({n} values)", 8 * n)     # before linspace allocates them
    return name, np.linspace(lo, hi, n)


def parse_sample(text: str):
    """``NAME=law(args)`` -> ``(name, frozen scipy.stats distribution)``; laws: :data:`DISTRIBUTIONS`.

    Parameters
    ----------
    text : str
        The argument of ``--sample``, e.g. ``c_psi=normal(1,0.1)``.
    """
    from scipy import stats
    m = re.fullmatch(rf"\s*({_NAME})\s*=\s*([a-z]+)\((.*)\)\s*", text)
    laws = ", ".join(v[1] for v in DISTRIBUTIONS.values())
    if not m or m.group(2) not in DISTRIBUTIONS:
        raise ValueError(f"--sample {text!r}: expected NAME=law(args) with law one of {laws}")
    name, law = m.group(1), m.group(2)
    try:
        args = [float(v) for v in m.group(3).split(",")]
    except ValueError:
        raise ValueError(f"--sample {text!r}: the arguments must be numbers ({DISTRIBUTIONS[law][1]})") from None
    if len(args) != DISTRIBUTIONS[law][0] or not all(np.isfinite(args)):
        raise ValueError(f"--sample {text!r}: {law} takes {DISTRIBUTIONS[law][1]}")
    if law == "normal":
        if args[1] <= 0:
            raise ValueError(f"--sample {text!r}: the standard deviation must be > 0")
        return name, stats.norm(args[0], args[1])
    if law == "uniform":
        if args[1] <= args[0]:
            raise ValueError(f"--sample {text!r}: uniform(lo, hi) needs lo < hi")
        return name, stats.uniform(args[0], args[1] - args[0])
    if law == "lognormal":
        if args[0] <= 0 or args[1] <= 0:
            raise ValueError(f"--sample {text!r}: lognormal(median, sigma) needs median > 0 and sigma > 0")
        return name, stats.lognorm(args[1], scale=args[0])
    lo, mode, hi = args
    if not lo <= mode <= hi or hi <= lo:
        raise ValueError(f"--sample {text!r}: triangular(lo, mode, hi) needs lo <= mode <= hi, lo < hi")
    return name, stats.triang((mode - lo) / (hi - lo), loc=lo, scale=hi - lo)


def _unique(option: str, pairs) -> dict:
    """``{name: value}`` of repeated options, refusing a name given twice (the last one used to win silently)."""
    out = {}
    for name, value in pairs:
        if name in out:
            raise ValueError(f"parameter {name!r} is given twice with {option}")
        out[name] = value
    return out


def _parse_set(items, units=False):
    pairs = []
    for text in items or []:
        m = re.fullmatch(rf"\s*({_NAME})\s*=\s*(\S+)\s*" if not units else rf"\s*({_NAME})\s*=\s*(.+?)\s*", text)
        try:
            if not m:
                raise ValueError
            try:
                pairs.append((m.group(1), float(m.group(2))))
            except ValueError:
                if not units:
                    raise
                pairs.append((m.group(1), m.group(2)))     # a value with its unit (--params, user models)
        except ValueError:
            raise ValueError(f"--set {text!r}: expected NAME=number" + (" or NAME='value unit'" if units else "")) \
                from None
    return _unique("--set", pairs)


def _parse_axis_units(text: str):
    """``NAME=lo:hi:n`` or ``NAME=v1,v2,...`` whose values may carry units -> ``(name, values or (lo, hi, n))``."""
    m = re.fullmatch(rf"\s*({_NAME})\s*=\s*(.+)", text)
    if not m:
        raise ValueError(f"--axis {text!r}: expected NAME=lo:hi:n or NAME=v1,v2,...")
    name, spec = m.group(1), m.group(2)
    if ":" in spec:
        parts = [p.strip() for p in spec.split(":")]
        try:
            if len(parts) != 3 or int(parts[2]) < 1:
                raise ValueError
            n = int(parts[2])
        except ValueError:
            raise ValueError(f"--axis {text!r}: expected NAME=lo:hi:n (n an integer >= 1)") from None
        return name, (parts[0], parts[1], n)
    return name, np.array([v.strip() for v in spec.split(",")], dtype=object)


def _parse_sample_units(text: str):
    """``NAME=law(args)`` whose arguments may carry units: kept as text for the conversion layer."""
    m = re.fullmatch(rf"\s*({_NAME})\s*=\s*([a-z]+\(.*\))\s*", text)
    if not m:
        laws = ", ".join(v[1] for v in DISTRIBUTIONS.values())
        raise ValueError(f"--sample {text!r}: expected NAME=law(args) with law one of {laws}")
    return m.group(1), m.group(2)


def add_sweep_parser(subparsers):
    """Add the ``sweep`` subcommand to an ``argparse`` subparsers object.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        What ``parser.add_subparsers()`` returned.

    Returns
    -------
    argparse.ArgumentParser
        The subcommand's parser (its parsed arguments carry ``command_function = sweep_command``).
    """
    p = subparsers.add_parser(
        "sweep", help="stability over a parameter grid or sample (NetCDF or CSV)",
        description="Evaluate stable, unstable_count, spectral_abscissa, damping_ratio and frequency over a grid "
                    "(--axis) or a Monte Carlo / Sobol sample (--sample) of the model's parameters.")
    p.add_argument("model", metavar="MODEL", help="built-in model (trailing_wheel, rigid_wheel, yaw_lateral) or a "
                   "user model path/to/file.py:factory")
    p.add_argument("--params", metavar="FILE", default=None,
                   help="a dimensional configuration (TOML, docs/user_guide.md) of trailing_wheel or yaw_lateral: "
                        "--axis, --sample and --set are then physical quantities with units, e.g. "
                        "--axis 'k=20 N m s/rad:80 N m s/rad:7' --sample 'k=normal(50 N m s/rad, 5 N m s/rad)'; "
                        "the result's coordinates are in SI (speeds in the file's speed unit), frequencies in "
                        "rad/s and Hz.  A user model takes values with units without --params")
    p.add_argument("--tyre", default=None, help="tyre model of trailing_wheel")
    p.add_argument("--tyre-forces", default=None, choices=["normalised", "string"],
                   help="force law of a tyre with memory")
    p.add_argument("--axis", action="append", default=[], metavar="NAME=lo:hi:n",
                   help="a grid dimension: NAME=lo:hi:n or NAME=v1,v2,... (repeat for more)")
    p.add_argument("--sample", action="append", default=[], metavar="NAME=law(args)",
                   help="a sampled parameter: " + ", ".join(v[1] for v in DISTRIBUTIONS.values()))
    p.add_argument("--set", nargs="+", action="extend", default=[], metavar="NAME=VALUE", help="fixed parameter values")
    p.add_argument("--method", choices=["grid", "monte_carlo", "sobol"], default=None,
                   help="default: grid without --sample, monte_carlo with it")
    p.add_argument("-n", type=int, default=None, help="number of samples (monte_carlo, sobol)")
    p.add_argument("--seed", type=int, default=None, help="seed of the sample")
    p.add_argument("--variables", nargs="+", default=None, choices=list(VARIABLES), help="default: all")
    p.add_argument("-o", "--output", default=None, type=Path,
                   help="result file: .nc (NetCDF) or .csv (at most %d points); default: a summary" % MAX_CSV_ROWS)
    p.add_argument("--quiet", action="store_true", help="no progress and no message after writing")
    p.set_defaults(command_function=sweep_command)
    return p


def _write_atomic(path: Path, write) -> None:
    """``write(tmp)`` then replace ``path`` by rename: the CLI's one writer (:func:`shimmy_sym.outputs.atomic_output`: the
    user's umask for a new file, the old file's mode kept, fsync, nothing left on failure)."""
    with atomic_output(path) as tmp:
        write(tmp)


def sweep_command(args) -> int:
    """Run ``shimmy sweep`` for parsed arguments (:func:`add_sweep_parser`).

    Parameters
    ----------
    args : argparse.Namespace

    Returns
    -------
    int
        Exit status 0; bad input raises ``ValueError`` (the CLI's usage error), a failed write ``OSError``.
    """
    header, params = {}, None
    if getattr(args, "params", None):
        from shimmy_sym.units import load_parameters
        header, params = load_parameters(args.params)
    user = ":" in args.model and ".py" in args.model
    physical = params is not None or user
    axes = _unique("--axis", [(_parse_axis_units if physical else parse_axis)(a) for a in args.axis])
    samples = _unique("--sample", [(_parse_sample_units if physical else parse_sample)(s) for s in args.sample])
    fixed = _parse_set(args.set, units=physical)
    twice = sorted((set(axes) & set(samples)) | (set(axes) & set(fixed)) | (set(samples) & set(fixed)))
    if twice:
        raise ValueError(f"parameter(s) {twice} given more than once (--axis, --sample, --set)")
    method = args.method or ("monte_carlo" if samples else "grid")
    if method == "grid" and samples:
        raise ValueError("--sample needs --method monte_carlo or sobol")
    if method != "grid" and args.n is None:
        raise ValueError(f"--method {method} needs -n (the number of samples)")
    # the one output check of every subcommand (shimmy_sym.outputs), before anything is computed; never over an input
    inputs = [f for f in (getattr(args, "params", None), args.model.rsplit(":", 1)[0] if user else None) if f]
    output = None if args.output is None else check_output_path(str(args.output), (".nc", ".csv"), "sweep", inputs)
    if user:
        if args.tyre or args.tyre_forces:
            raise ValueError("--tyre/--tyre-forces apply to the built-in models; a user model chooses its tyre "
                             "inside the factory")
        if params is not None:
            raise ValueError("--params converts to trailing_wheel or yaw_lateral; a user model is dimensional "
                             "already: give values with units in --axis/--sample/--set")
        from shimmy_sym.symbolic.define import load_factory
        if not args.quiet:
            print(f"loading user model {args.model} (built and cached on first use)", file=sys.stderr)
        m = load_factory(args.model)
    else:
        if header.get("model") and header["model"] != args.model:
            raise ValueError(f"{args.params}: model {header['model']!r} does not match {args.model!r}")
        tyre = args.tyre if args.tyre is not None else header.get("tyre")
        m = build_model(args.model, tyre, args.tyre_forces)
    kwargs = {"n": args.n, "seed": args.seed} if method != "grid" else {}
    if params is not None:
        kwargs["params"] = params
    import shimmy_sym as ss
    if not args.quiet:
        print(f"sweeping {m.key} ...", file=sys.stderr)
    started = time.perf_counter()
    ds = ss.sweep(m, method=method, variables=args.variables, progress=not args.quiet, **kwargs, **axes, **samples,
                  **fixed)
    if not args.quiet:
        total = int(np.prod(list(ds.sizes.values())))
        print(f"swept {total} points in {time.perf_counter() - started:.1f} s", file=sys.stderr)
    if output is None:
        stable = ds["stable"].values if "stable" in ds else None
        dims = " x ".join(f"{d} {n}" for d, n in ds.sizes.items())
        total = int(np.prod(list(ds.sizes.values())))
        print(f"{m.key}: {dims} = {total} points" + (f", {np.mean(stable):.1%} stable" if stable is not None else ""))
        return 0
    if output.suffix.lower() == ".csv":
        rows = int(np.prod(list(ds.sizes.values())))
        if rows > MAX_CSV_ROWS:
            raise ValueError(f"-o {output}: {rows} points are more than MAX_CSV_ROWS = {MAX_CSV_ROWS} for CSV; "
                             "write .nc (NetCDF)")
        frame = ds.to_dataframe()
        _write_atomic(output, lambda tmp: frame.to_csv(tmp))
    else:
        _write_atomic(output, lambda tmp: ds.to_netcdf(tmp))
    if not args.quiet:
        print(f"wrote {output}")
    return 0
