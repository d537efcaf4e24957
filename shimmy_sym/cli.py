"""Command line interface ``shimmy``: stability charts, boundary curves and LaTeX of the models.

Examples
--------
::

    shimmy chart yaw_lateral --x e=-1:5 --y V=0.2:30 --set k=0.25 kappa=1 beta=0.2 c_y=2 -o chart.png
    shimmy chart trailing_wheel --x V=0.05:20 --y e=-1:5 --set k=0,0.1,0.2,0.3 -o fig_6_2.png
    shimmy boundary trailing_wheel --x V=0.05:20 --y e=-1:5 --set k=0.2 --json
    shimmy chart trailing_wheel --params examples/caster_wheel.toml --dimensional \\
        --x V=5km/h:150km/h --y e=-0.1:0.5 -o caster.png
    shimmy latex yaw_lateral -o conditions.tex
    shimmy latex trailing_wheel --tyre von_schlippe -o von_schlippe.tex
    shimmy latex examples/landing_gear.py:landing_gear -o gear.tex
    shimmy limit-cycles yaw_lateral --set V=6 c_y=4 beta=0.2 alpha_sl=0.3
    shimmy energy yaw_lateral --set V=6 c_y=4 beta=0.2
    shimmy energy --circle von_schlippe --wavelength 6 12 60
    shimmy cycles trailing_wheel --continue k=0.02:0.32 --set V=6.66 alpha_sl=0.3 --plot branch.png
"""
from __future__ import annotations

import argparse
import contextlib
import json
import math
import os
import re
import sys
from pathlib import Path

import numpy as np

from shimmy_sym.dimensional import SPEED_UNITS, dimensional_model
from shimmy_sym.nonlinear.parameters import SMALL_ANGLE_LIMIT
from shimmy_sym.numeric import model, models
from shimmy_sym.numeric.registry import load_metadata, resolve_key
from shimmy_sym.outputs import atomic_output as _atomic, check_output_path, same_file as _same_file
from shimmy_sym.sweep_cli import add_sweep_parser

__all__ = ["main", "build_parser", "latex_document"]

SYMBOLS = """\
model parameters (non-dimensional as in (6.10) and (6.40); rigid_wheel is dimensional, SI):
{table}
"""
DIMENSIONAL = """
with --dimensional, --x/--y/--set take physical quantities instead (SI, or a number with its
unit such as 120km/h): {quantities}; with a [tir] tyre file in --params also load (e.g.
--x load=1kN:8kN) and pressure (--x pressure=1.6bar:3bar): a, sigma, t, C_Falpha then follow the tyre
"""

#: the models the non-linear commands (limit-cycles, simulate) take, Sec. 6.5
NONLINEAR_MODELS = ("trailing_wheel", "yaw_lateral")


def _model_names() -> list:
    """Built-in model names, or ``[]`` when the generated files are missing (help texts still work)."""
    try:
        return models()
    except (OSError, ValueError):
        return []


def _parameter_table() -> str:
    try:
        return _parameter_rows()
    except (OSError, ValueError) as exc:   # generated files missing or incomplete: --help still works
        return f"  (not available: {_one_line(exc)})"


def _reference_inertia(descriptions: list) -> list:
    """The descriptions with the model's own reference inertia: where the model's groups are formed with the
    yaw inertia I_z ((6.40)), the shared descriptions' ``I`` reads ``I_z``."""
    if not any("I_z" in d for d in descriptions):
        return descriptions
    return [re.sub(r"(?<![\w*])I(?![\w*])", "I_z", d) for d in descriptions]


def _parameter_rows() -> str:
    rows = []
    for name in models():
        meta = load_metadata(resolve_key(name, None))
        rows.append(f"  {name}:")
        described = _reference_inertia([p["description"] for p in meta["parameters"]])
        for p, description in zip(meta["parameters"], described):
            default = "required" if p["default"] is None else f"default {p['default']:g}"
            rows.append(f"    {p['name']:<7} {description} {p['unit']}, {default}")
    return "\n".join(rows)


def _epilog(dimensional: bool = True) -> str:
    """The parameter table of every model (and, for the commands with ``--dimensional``, its quantities)."""
    text = SYMBOLS.format(table=_parameter_table())
    if dimensional:
        from shimmy_sym.units import QUANTITIES
        text += DIMENSIONAL.format(quantities=", ".join(f"{k} [{v.unit}]" for k, v in QUANTITIES.items()))
    return text


_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def _value(text: str):
    """A finite number, or a number with unit (kept as a string for the dimensional parser)."""
    text = text.strip()
    if re.fullmatch(_NUM, text):
        value = float(text)
        if not math.isfinite(value):
            raise ValueError(f"{text!r} is not a finite number")
        return value
    if re.fullmatch(rf"({_NUM})\s*[^\s:=,\d.+-][^:=,]*", text):
        return text
    raise ValueError(f"{text!r} is not a number (or a number with its unit, e.g. 120km/h)")


def _axis(text: str):
    """``NAME=LO:HI`` -> (name, lo, hi)."""
    usage = f"expected NAME=LO:HI (e.g. V=0.05:20), got {text!r}"
    name, eq, rng = text.partition("=")
    if not eq or not name.strip():
        raise argparse.ArgumentTypeError(usage)
    parts = rng.split(":")
    if len(parts) != 2:
        raise argparse.ArgumentTypeError(f"{usage}: a range has exactly two ends LO:HI, found {len(parts)} "
                                         f"value(s)")
    try:
        return name.strip(), _value(parts[0]), _value(parts[1])
    except ValueError as exc:
        raise argparse.ArgumentTypeError(f"{usage}: {exc}") from None


def _setting(text: str):
    """``NAME=VALUE`` or ``NAME=V1,V2,...`` (levels) -> (name, value or list)."""
    usage = f"expected NAME=VALUE or NAME=V1,V2,... (e.g. k=0.25), got {text!r}"
    name, eq, value = text.partition("=")
    if not eq or not name.strip():
        raise argparse.ArgumentTypeError(usage)
    try:
        values = [_value(v) for v in value.split(",")]
    except ValueError as exc:
        raise argparse.ArgumentTypeError(f"{usage}: {exc}") from None
    return name.strip(), values[0] if len(values) == 1 else values


def _finite(text: str) -> float:
    """A finite float (argparse type of --psi0, --distance, --wavelength)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
    return value


def _fixed(settings) -> dict:
    out = {}
    for name, value in settings or []:
        if name in out:
            raise ValueError(f"parameter {name!r} is set twice in --set")
        out[name] = value
    return out


def _numeric(d: dict, what: str) -> dict:
    for k, v in d.items():
        for item in (v if isinstance(v, list) else [v]):
            if isinstance(item, str):
                raise ValueError(f"{what} {k}={item!r}: units are only accepted with --dimensional")
    return d


def _one_line(exc: BaseException) -> str:
    """The message of an exception on one line (its type name if it has none)."""
    text = str(exc)
    if isinstance(exc, OSError) and exc.strerror:     # without the "[Errno N]" prefix
        text = exc.strerror + (f": {exc.filename}" if exc.filename else "")
    text = " ".join(line.strip() for line in text.splitlines() if line.strip())
    return text or type(exc).__name__


#: suffixes of the ``-o`` files each subcommand writes (images: every format matplotlib can save)
_TEXT_OUTPUTS = {"boundary": (".csv", ".json"), "latex": (".tex",), "cycles": (".csv", ".json")}


def _output_suffixes(command: str) -> tuple:
    if command in _VIEW_OUTPUTS:
        return _view_suffixes(command)
    if command in _TEXT_OUTPUTS:
        return _TEXT_OUTPUTS[command]
    from matplotlib.backend_bases import FigureCanvasBase
    return tuple(sorted("." + k for k in FigureCanvasBase.get_supported_filetypes()))


def _input_files(args) -> list:
    """The files a request reads: --params and a user model's .py file."""
    files = []
    if getattr(args, "params", None):
        files.append(args.params)
    spec = getattr(args, "model", None)
    if spec and (":" in spec or spec.endswith(".py")):
        files.append(spec.rsplit(":", 1)[0] if ":" in spec else spec)
    return files


def _check_output(args) -> Path | None:
    """Check ``-o FILE`` before anything is computed (:func:`shimmy_sym.outputs.check_output_path`, the one check
    of every subcommand): a file (not a folder, FIFO or device) in an existing folder, with a suffix the
    subcommand writes, and not one of the input files."""
    text = getattr(args, "output", None)
    if text is None:
        return None
    return check_output_path(str(text), _output_suffixes(args.command), args.command, _input_files(args))


def _write_text(path: Path, text: str) -> None:
    with _atomic(path) as tmp:
        with open(tmp, "w") as fh:
            fh.write(text)


def _save_figure(fig, path: Path, **kwargs) -> None:
    with _atomic(path) as tmp:
        fig.savefig(tmp, format=path.suffix.lower()[1:], **kwargs)


def _stdout_error(exc: OSError) -> OSError:
    if isinstance(exc.strerror, str) and exc.strerror.startswith("cannot write to standard output"):
        return exc                       # already says so (_ClosedStdout)
    return OSError(exc.errno, f"cannot write to standard output: {exc.strerror or _one_line(exc)}")


def _emit(text: str) -> None:
    """``print`` to stdout; a failing stdout (a full disk) becomes one clear OSError (a closed pipe stays a
    BrokenPipeError, handled quietly by :func:`main`)."""
    try:
        print(text)
    except BrokenPipeError:
        raise
    except OSError as exc:
        raise _stdout_error(exc) from exc


def _wrote(args, path: Path) -> None:
    if not args.quiet:
        _emit(f"wrote {path}")


def _unit_arguments(parser, frequency_what):
    """``--speed-unit`` and ``--frequency-unit`` of the dimensional commands (chart, boundary)."""
    parser.add_argument("--speed-unit", choices=list(SPEED_UNITS), default=None,
                        help="with --dimensional: unit of a speed axis (limits, curve data, label, CSV/JSON "
                             "columns); default the unit of V in the --params file (m/s if it has none)")
    parser.add_argument("--frequency-unit", choices=["Hz", "rad/s"], default=None,
                        help=f"with --dimensional: unit of {frequency_what}; default Hz")


def build_parser() -> argparse.ArgumentParser:
    """The argparse parser of ``shimmy`` (subcommands chart, boundary, energy, latex, limit-cycles, simulate, cycles,
    sweep, app)."""
    fmt = argparse.RawDescriptionHelpFormatter
    parser = argparse.ArgumentParser(
        prog="shimmy", formatter_class=fmt,
        description="Stability charts and boundaries of wheel shimmy models (Pacejka, Tyre and Vehicle "
                    "Dynamics, ch. 6).", epilog=_epilog())
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    def common(p):
        p.add_argument("model", metavar="MODEL",
                       help=f"model name ({', '.join(_model_names()) or 'none found: run make derive'}) or a user "
                            "model path/to/file.py:factory (a function returning "
                            "shimmy_sym.symbolic.define.define_model(...)); the file is executed as Python code, "
                            "so give only files you trust")
        p.add_argument("--tyre", default=None,
                       help="tyre model of trailing_wheel: straight_tangent (default, (5.125-127)), single_point "
                            "(a = 0, relaxation length sigma + a, (5.130-132)), or with memory: von_schlippe, "
                            "exact_string (quasi-polynomial with the delay e^(-2ap); D-subdivision boundaries)")
        p.add_argument("--tyre-forces", default=None, choices=["normalised", "string"],
                       help="force law of von_schlippe/exact_string: normalised to C_Falpha and t (default) or the "
                            "physical string's own trail (t is then not a parameter)")
        p.add_argument("--x", type=_axis, required=True, metavar="NAME=LO:HI",
                       help="abscissa parameter and range, e.g. V=0.05:20 (V_ = V sqrt(I/(C_Fa a^3)), (6.10); "
                            "I_z for yaw_lateral, (6.40))")
        p.add_argument("--y", type=_axis, required=True, metavar="NAME=LO:HI",
                       help="ordinate parameter and range, e.g. e=-1:5 (caster e_ = e/a, (6.10))")
        p.add_argument("--set", type=_setting, nargs="+", action="extend", default=[], metavar="NAME=VALUE",
                       help="values of the other parameters, e.g. k=0.25 kappa=1 (steer damping k_, tread-width "
                            "damping kappa*_, steer stiffness c_psi_, lateral stiffness c_y_, gyroscopic beta_gyr ...);"
                            " unset ones take the book defaults listed below (or the --params file)")
        p.add_argument("--params", metavar="FILE", default=None,
                       help="TOML parameter file with units (see examples/*.toml); its quantities are converted "
                            "to the model's non-dimensional groups (6.10)/(6.40); --set overrides them, --tyre "
                            "overrides its 'tyre' key")
        p.add_argument("--dimensional", action="store_true",
                       help="with --params: --x, --y and --set are physical quantities (SI or value+unit), "
                            "results in m/s, Hz, rad/m, m")
        p.add_argument("--seed-grid", type=int, default=41, metavar="N",
                       help="nodes per axis of the tracer's seed grid (default 41)")
        p.add_argument("--quiet", action="store_true", help="no progress bar or messages")

    chart = sub.add_parser("chart", help="draw a stability chart (shaded unstable areas, traced boundaries)",
                           formatter_class=fmt, epilog=_epilog())
    common(chart)
    chart.add_argument("-o", "--output", required=True, metavar="FILE",
                       help="image file; the format follows the suffix (.png, .svg, .pdf, ...; see the error "
                            "message for the full list)")
    chart.add_argument("--frequency", choices=["path", "time"], default=None,
                       help="frequency written along oscillatory boundaries: path frequency omega_s_ = a omega_s "
                            "((6.22), Figs 6.2-6.3; the default of the book's models) or time frequency omega_ "
                            "(Table 6.1); time in Hz (or --frequency-unit) by default with --dimensional and for "
                            "user models in SI units")
    chart.add_argument("--no-shade", action="store_true", help="do not shade unstable areas")
    chart.add_argument("--cycles", action="store_true",
                       help="non-linear trailing wheel (--set alpha_sl=... and/or K=...): also shade the bistable "
                            "region (locally stable, but a stable limit cycle exists: shimmy after a large "
                            "disturbance) bounded by the fold-of-cycles curves, which are drawn")
    chart.add_argument("--resolution", type=int, default=160, help="grid nodes per axis of the shading")
    chart.add_argument("--title", default=None, help="chart title")
    _unit_arguments(chart, "the frequency labels")
    chart.add_argument("--criticality", action="store_true",
                       help="draw soft (supercritical) and hard (subcritical) segments of the oscillatory boundaries "
                            "of the non-linear system and mark Bautin, double-Hopf and zero-Hopf points (needs "
                            "--alpha-sl and/or --dry-friction; trailing_wheel and yaw_lateral)")
    chart.add_argument("--alpha-sl", type=float, default=None, metavar="RAD",
                       help="with --criticality: sliding slip angle of the degressive tyre [rad]")
    chart.add_argument("--characteristic", choices=["brush", "smooth"], default="brush",
                       help="with --criticality: tyre characteristic (default brush)")
    chart.add_argument("--dry-friction", type=float, default=0.0, metavar="K",
                       help="with --criticality: dry-friction moment K (like c_psi, (6.85))")

    boundary = sub.add_parser("boundary", help="trace the stability boundaries and print or save them",
                              formatter_class=fmt, epilog=_epilog())
    common(boundary)
    boundary.add_argument("--json", action="store_true",
                          help="print JSON: a list of {kind, closed, x, y, omega, omega_s, x_name, y_name} "
                               "(omega: time frequency of the crossing pair, omega_s: path frequency)")
    boundary.add_argument("-o", "--output", default=None, metavar="FILE",
                          help="write to FILE instead of stdout; FILE.csv gives one row per point, FILE.json JSON "
                               "(no other suffix)")
    _unit_arguments(boundary, "the frequency column (CSV, JSON; default: both rad/s and Hz)")

    energy = sub.add_parser("energy", help="zero-energy circles (6.74)-(6.75) and the mode phasors of a model (6.4.1)",
                            description="Energy flow of Sec. 6.4.1: Besselink's zero-energy circles (6.74)-(6.75) "
                                        "in the (x_p, y_p) = eta (cos xi, sin xi) plane of (6.72), and the mode "
                                        "phasors of a model (inside the circle: energy flows in, (6.69)).",
                            formatter_class=fmt, epilog=_epilog(dimensional=False))
    energy.add_argument("model", metavar="MODEL", nargs="?", default=None,
                        help="trailing_wheel or yaw_lateral: print every oscillatory mode's phasor (eta, xi), "
                             "wavelength and whether it lies inside its zero-energy circle")
    energy.add_argument("--tyre", default=None, help="tyre model of trailing_wheel")
    energy.add_argument("--set", type=_setting, nargs="+", action="extend", default=[], metavar="NAME=VALUE",
                        help="model parameters (V is required), e.g. V=6 c_y=4 beta=0.2")
    energy.add_argument("--circle", metavar="TYRE", default=None,
                        help="instead of a model: the circle of straight_tangent, single_point, von_schlippe or "
                             "exact_string")
    energy.add_argument("--wavelength", type=_finite, nargs="+", default=None, metavar="LAMBDA",
                        help="wavelengths lambda [a] for --circle")
    energy.add_argument("--json", action="store_true", help="print JSON")
    energy.add_argument("--quiet", action="store_true", help="no messages")

    latex = sub.add_parser("latex", help="standalone LaTeX document of a model's equations and derived conditions",
                           formatter_class=fmt)
    latex.add_argument("model", metavar="MODEL", nargs="?", default=None,
                       help=f"model name: {', '.join(_model_names()) or 'none found: run make derive'} "
                            "(default: the model of --params), or a user model path/to/file.py:factory")
    latex.add_argument("--tyre", default=None,
                       help="tyre model of trailing_wheel (default: both polynomial ones, straight_tangent and "
                            "single_point); von_schlippe or exact_string give the quasi-polynomial's coefficients")
    latex.add_argument("--tyre-forces", default=None, choices=["normalised", "string"],
                       help="force law of von_schlippe/exact_string (default normalised)")
    latex.add_argument("--params", metavar="FILE", default=None,
                       help="TOML parameter file; its 'model' key names the model when MODEL is omitted, its "
                            "'tyre' key the tyre unless --tyre is given")
    latex.add_argument("-o", "--output", default=None, metavar="FILE", help="the .tex file (default: stdout)")
    latex.add_argument("--quiet", action="store_true", help="no messages")

    nl_help = ("model parameters and the non-linear ones (Sec. 6.5): alpha_sl (sliding slip angle [rad]), K (dry "
               "friction, like c_psi), delta (half the play [rad]); e.g. V=6.66 k=0.1 alpha_sl=0.3 K=0.001")
    nl_models = ("trailing_wheel (third order, (6.11); --tyre straight_tangent or single_point) or yaw_lateral "
                 "(fifth order, (6.35)-(6.40); no play delta)")
    lc = sub.add_parser("limit-cycles", help="limit cycles of the non-linear trailing wheel or yaw_lateral system by "
                        "harmonic balance (6.84)-(6.91)", formatter_class=fmt)
    lc.add_argument("model", metavar="MODEL", help=nl_models)
    lc.add_argument("--tyre", default=None, help="tyre of trailing_wheel: straight_tangent (default) or single_point")
    lc.add_argument("--set", type=_setting, nargs="+", action="extend", default=[], metavar="NAME=VALUE", help=nl_help)
    lc.add_argument("--params", metavar="FILE", default=None,
                       help="a dimensional configuration (TOML, docs/user_guide.md): --set values are then physical "
                            "quantities (SI numbers or value+unit, e.g. K='4 N m' alpha_sl='0.3 rad' V='30 km/h')"
                            "; results in SI "
                            "(speeds in the file's speed unit)")
    lc.add_argument("--characteristic", default="brush", choices=["brush", "smooth"],
                    help="degressive tyre characteristic: brush (Pacejka ch. 3, parabolic pressure; "
                         "docs/nonlinear.md) or smooth (tanh side force, rational aligning torque)")
    lc.add_argument("--json", action="store_true",
                    help="print JSON: [{psi_amplitude, alpha_amplitude, omega, stable}] sorted by amplitude")
    lc.add_argument("--quiet", action="store_true", help="no messages")

    sim = sub.add_parser("simulate", help="simulate the non-linear trailing wheel or yaw_lateral system and plot "
                         "the trajectory", formatter_class=fmt)
    sim.add_argument("model", metavar="MODEL", help=nl_models)
    sim.add_argument("--tyre", default=None, help="tyre of trailing_wheel: straight_tangent (default) or single_point")
    sim.add_argument("--set", type=_setting, nargs="+", action="extend", default=[], metavar="NAME=VALUE", help=nl_help)
    sim.add_argument("--params", metavar="FILE", default=None,
                       help="a dimensional configuration (TOML, docs/user_guide.md): --set values are then physical "
                            "quantities (SI numbers or value+unit, e.g. K='4 N m' alpha_sl='0.3 rad' V='30 km/h')"
                            ", --distance is in m; results in SI "
                            "(speeds in the file's speed unit)")
    sim.add_argument("--characteristic", default="brush", choices=["brush", "smooth"], help="tyre characteristic")
    sim.add_argument("--psi0", type=_finite, required=True, help="initial yaw angle [rad]")
    sim.add_argument("--distance", type=_finite, default=None,
                     help="distance travelled s/a_o (default 3000); with --params in metres (default 3000 a_o)")
    sim.add_argument("--friction", choices=["event", "tanh"], default="event",
                     help="dry friction: exact stick-slip events (default) or K tanh(psi'/epsilon)")
    sim.add_argument("-o", "--output", default=None, metavar="FILE",
                     help="image of psi(s) and the phase portrait (.png, .svg, .pdf); without it a summary is printed")
    sim.add_argument("--json", action="store_true", help="print JSON {s, psi, alpha, amplitude} (every 10th sample)")
    sim.add_argument("--quiet", action="store_true", help="no messages")
    cyc = sub.add_parser("cycles", help="a branch of limit cycles of the non-linear trailing wheel by pseudo-arclength "
                         "continuation (shooting) through folds, with Floquet multipliers", formatter_class=fmt)
    cyc.add_argument("model", metavar="MODEL", help="trailing_wheel (third order, (6.11))")
    cyc.add_argument("--tyre", default=None, help="tyre: straight_tangent (default) or single_point")
    cyc.add_argument("--continue", dest="parameter", type=_axis, required=True, metavar="NAME=LO:HI",
                     help="the continued parameter and its range, e.g. k=0:0.3 (a model parameter, alpha_sl or K)")
    cyc.add_argument("--set", type=_setting, nargs="+", action="extend", default=[], metavar="NAME=VALUE", help=nl_help)
    cyc.add_argument("--params", metavar="FILE", default=None,
                       help="a dimensional configuration (TOML, docs/user_guide.md): --set values are then physical "
                            "quantities (SI numbers or value+unit, e.g. K='4 N m' alpha_sl='0.3 rad' V='30 km/h')"
                            ", --continue/--start in physical units; results in SI "
                            "(speeds in the file's speed unit)")
    cyc.add_argument("--characteristic", default="brush", choices=["brush", "smooth"], help="tyre characteristic")
    cyc.add_argument("--start", type=_finite, default=None, metavar="VALUE",
                     help="start at this value of the continued parameter (largest harmonic-balance cycle there); "
                          "default: the Hopf point of the linearised equations in the range")
    cyc.add_argument("--epsilon", type=_finite, default=1e-4,
                     help="dry friction regularisation K tanh(psi'/epsilon) (default 1e-4)")
    cyc.add_argument("--max-steps", type=int, default=400, help="most continuation steps per direction (default 400)")
    cyc.add_argument("-o", "--output", default=None, metavar="FILE",
                     help="the branch as .csv (one row per point) or .json (arrays, multipliers, folds)")
    cyc.add_argument("--plot", default=None, metavar="FILE", help="image of amplitude vs the parameter (.png, .svg, .pdf)")
    cyc.add_argument("--json", action="store_true", help="print the branch as JSON")
    cyc.add_argument("--quiet", action="store_true", help="no messages")
    add_sweep_parser(sub)               # shimmy sweep: design-space sweeps (shimmy_sym.sweep_cli)
    _add_tyre_parser(sub, fmt)          # shimmy tyre: a Magic Formula .tir file's linear tyre (issue 25)
    _add_app_parser(sub)                # shimmy app: the interactive explorer (shimmy_sym.app)
    _add_view_parsers(sub)              # shimmy modes, sketch, animate, report (shimmy_sym.views)
    return parser


# ---------------------------------------------------------------------- shimmy app (the explorer, shimmy_sym.app)
def _add_app_parser(sub) -> None:
    """``shimmy app [MODEL ...] [--params FILE] [--port N] [--host H]``: serve the explorer."""
    app = sub.add_parser("app", help="serve the interactive explorer in the browser (127.0.0.1; prints the URL)")
    app.add_argument("models", nargs="*", metavar="MODEL",
                     help="user models path/to/file.py:factory offered beside the book's (executed as Python "
                          "code: give only files you trust; the browser can never name a file)")
    app.add_argument("--params", metavar="FILE", default=None,
                     help="TOML parameter file (examples/*.toml): its SI quantities become the controls")
    app.add_argument("--port", type=int, default=5006, help="TCP port (default 5006; 0: a free port)")
    app.add_argument("--host", default="127.0.0.1",
                     help="address to bind (default 127.0.0.1, this machine only; any other warns)")
    app.set_defaults(command_function=_app)


def _app(args) -> int:
    from shimmy_sym import app
    header, params = {}, None
    if args.params:
        from shimmy_sym.units import load_parameters
        header, params = load_parameters(args.params)
    user = {}
    for spec in args.models:
        if not _is_user_model(spec):
            raise ValueError(f"MODEL {spec!r}: the book's models are offered already; give user models as "
                             "path/to/file.py:factory")
        m = _model_of(spec, None)
        user[f"{m.title} ({spec})"] = m
    with contextlib.suppress(KeyboardInterrupt):
        app.serve(user, params, header, host=args.host, port=args.port,
                  show_url=lambda url: print(f"shimmy_sym explorer: {url}", flush=True))
    return 0


# ----------------------------------------------------------------------------- LaTeX export
#: usable width of a display line in the exported document, in "character units" of _tex_width (a4, 2 cm
#: margins, 10 pt: 483 pt; one unit is about 5.6 pt of math); continuation lines are indented
_TEX_LINE = 70
_GREEK = {"alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "kappa", "lambda", "mu", "nu", "xi",
          "pi", "rho", "sigma", "tau", "phi", "chi", "psi", "omega", "Gamma", "Delta", "Theta", "Lambda", "Xi",
          "Pi", "Sigma", "Phi", "Psi", "Omega"}


def _group(s: str, i: int) -> int:
    """Index just after the brace group starting at ``s[i] == "{"``."""
    depth = 0
    for j in range(i, len(s)):
        if s[j] == "{" and (j == 0 or s[j - 1] != "\\"):
            depth += 1
        elif s[j] == "}" and s[j - 1] != "\\":
            depth -= 1
            if depth == 0:
                return j + 1
    return len(s)


def _tex_width(s: str) -> float:
    """Estimated typeset width of a LaTeX math string in character units (a fraction is as wide as the wider
    of its numerator and denominator, scripts count 0.7, operators with their spacing 2)."""
    width, i = 0.0, 0
    while i < len(s):
        c = s[i]
        if s.startswith("\\frac", i):
            j = i + 5
            k = _group(s, j)
            m = _group(s, k)
            width += max(_tex_width(s[j + 1:k - 1]), _tex_width(s[k + 1:m - 1])) + 0.6
            i = m
        elif c in "^_":
            if i + 1 < len(s) and s[i + 1] == "{":
                k = _group(s, i + 1)
                width += 0.7 * _tex_width(s[i + 2:k - 1])
                i = k
            else:
                width += 0.7
                i += 2
        elif c == "\\":
            m = re.match(r"\\([A-Za-z]+|.)", s[i:])
            word = m.group(1)
            i += len(m.group(0))
            if word in ("left", "right", "bigl", "bigr", "underline", "bar", "mathrm", "text", "operatorname"):
                continue
            if word in ("quad",):
                width += 2.0
            elif word in ("qquad",):
                width += 4.0
            elif word in (",", ";", ":", "!", " "):
                width += 0.3
            else:
                width += 1.1
        elif c in "+-=<>":
            width += 2.0
            i += 1
        elif c in "{} ":
            i += 1
        else:
            width += 1.0
            i += 1
    return width


def _top_level_terms(s: str, open_groups: bool = False) -> list:
    """Split a LaTeX math string before every ``+``, ``-`` and ``=`` outside braces and ``\\left..\\right``
    (``open_groups``: also inside top-level ``\\left(..\\right)``, which then become ``\\bigl(..\\bigr)``).
    A sign directly after an operator or at the start is unary and not a split point."""
    terms, cur, brace, paren, i = [], "", 0, 0, 0
    last = ""                      # last non-space character outside groups
    while i < len(s):
        if s.startswith("\\left", i) and brace == 0:
            m = re.match(r"\\left(\\[A-Za-z]+|\\.|.)", s[i:])
            if open_groups and paren == 0:
                cur += "\\bigl" + m.group(1)
                last = "("
            else:
                cur += m.group(0)
                paren += 1
            i += len(m.group(0))
            continue
        if s.startswith("\\right", i) and brace == 0:
            m = re.match(r"\\right(\\[A-Za-z]+|\\.|.)", s[i:])
            if paren == 0:          # closes an opened group
                cur += "\\bigr" + m.group(1)
            else:
                cur += m.group(0)
                paren -= 1
            last = ")"
            i += len(m.group(0))
            continue
        c = s[i]
        if c == "\\":
            m = re.match(r"\\([A-Za-z]+|.)", s[i:])
            cur += m.group(0)
            i += len(m.group(0))
            if brace == 0 and paren == 0:
                last = "x"
            continue
        if c == "{":
            brace += 1
        elif c == "}":
            brace -= 1
        if brace == 0 and paren == 0 and c in "+-=" and last not in ("", "+", "-", "=", "("):
            terms.append(cur)
            cur = ""
        cur += c
        if brace == 0 and paren == 0 and not c.isspace():
            last = c if c in "+-=(" else "x"
        i += 1
    terms.append(cur)
    return [t.strip() for t in terms if t.strip()]


def _break_math(expr: str, width: float = _TEX_LINE) -> list:
    """Lines of at most ``width`` (estimated) that together are ``expr``, broken before top-level ``+``, ``-``,
    ``=``; a term that is wider on its own is broken inside its parentheses. No line breaks a brace group or a
    ``\\left..\\right`` pair, so every line is valid LaTeX on its own."""
    if _tex_width(expr) <= width:
        return [expr]
    terms = []
    for term in _top_level_terms(expr):
        if _tex_width(term) > width:
            inner = _top_level_terms(term, open_groups=True)
            if len(inner) > 1:
                terms += _break_list(inner, width)
                continue
        terms.append(term)
    return _break_list(terms, width)


def _break_list(terms: list, width: float) -> list:
    lines, cur = [], ""
    for term in terms:
        candidate = f"{cur} {term}".strip()
        if cur and _tex_width(candidate) > width:
            lines.append(cur)
            cur = term
        else:
            cur = candidate
    if cur:
        lines.append(cur)
    return lines


def _display(items) -> str:
    """An ``align*`` block of ``(name, expression)`` items (``name=None``: an equation set left-aligned),
    long expressions broken over continuation lines."""
    rows = []
    for name, expr in items:
        head = f"{name} &= " if name else "& "
        lines = _break_math(expr, _TEX_LINE - (_tex_width(name) + 3 if name else 0))
        rows.append(head + lines[0])
        indent = "&\\quad {}" if name else "&\\qquad {}"
        rows += [indent + line for line in lines[1:]]
    return "\\begin{align*}\n" + " \\\\\n".join(rows) + "\n\\end{align*}\n"


def _math_word(word: str) -> str:
    """One word of a plain-text formula (``sqrt(I_z/(C_Falpha a_o))``, ``s_``, ``kappa*``) as LaTeX math."""
    out, i = "", 0
    while i < len(word):
        if word.startswith("sqrt(", i):
            depth, j = 0, i + 4
            for j in range(i + 4, len(word)):
                depth += {"(": 1, ")": -1}.get(word[j], 0)
                if depth == 0:
                    break
            out += "\\sqrt{" + _math_word(word[i + 5:j]) + "}"
            i = j + 1
            continue
        m = re.match(r"[A-Za-z]+(?:_[A-Za-z0-9]*)?\*?", word[i:])
        if m:
            token = m.group(0)
            star = token.endswith("*")
            token = token.rstrip("*")
            base, _, sub = token.partition("_")
            tex = f"\\{base}" if base in _GREEK else base
            if "_" in token and not sub:
                tex = f"\\underline{{{tex}}}"
            elif sub:
                sub_tex = re.sub(r"(alpha|beta|psi|sigma|kappa|omega|phi)", r"\\\1 ", sub).strip()
                tex += f"_{{{sub_tex}}}"
            out += tex + ("^{*}" if star else "") + " "
            i += len(m.group(0))
            continue
        out += {"^": "^", "*": "\\,"}.get(word[i], word[i])
        i += 1
    return out.strip()


def _prose(text: str) -> str:
    """A metadata description for LaTeX text mode: words stay text, formula words (with ``_ / ^ ( *``,
    ``sqrt``, single letters, Greek names) are set in math, equation numbers and units stay text."""
    from shimmy_sym.symbolic.generate import tex_text
    words, out, run = text.split(" "), [], []

    def flush():
        if run:
            out.append("$" + _math_word(" ".join(run)) + "$")
            run.clear()

    for word in words:
        core = word.rstrip(",.;:")
        tail = word[len(core):]
        is_ref = re.fullmatch(r"(?:\(\d+\.\d+[^()\s]*\)(?:-|--|,)?)+|\[[^\]]*\]", core) is not None
        bare = core.strip("()")              # "(caster" and "length)" are words, "(h" and "r)" symbols
        is_math = not is_ref and core and (re.search(r"[_/^*]|sqrt", core) is not None or bare in _GREEK
                                           or re.fullmatch(r"[A-Za-z]\)*", bare) is not None
                                           or (run and not tail and (core in ("-", "+", "=")
                                                                     or re.fullmatch(r"\d+(?:\.\d*)?", core))))
        if is_math:
            run.append(core)
            if tail:
                flush()
                out[-1] += tail
            continue
        flush()
        out.append(tex_text(word))
    flush()
    return " ".join(out)


def _label_as_text(equation: str) -> str:
    """``... \\quad (6.3-6.5)`` -> ``... \\quad \\text{(6.3--6.5)}``: an equation number is not a subtraction."""
    return re.sub(r"\\quad \(([0-9][0-9.,\- ]*)\)$", lambda m: "\\quad \\text{(%s)}" % m.group(1).replace("-", "--"),
                  equation)


def _unit(unit: str) -> str:
    """``[kg m^2]`` -> ``[kg\\,m$^{2}$]`` for text mode."""
    from shimmy_sym.symbolic.generate import tex_text
    body = unit.strip()
    return re.sub(r"\\\^\{\}(-?\d+)", r"$^{\1}$", tex_text(body)).replace(" ", "\\,")


def _parameter_list(meta: dict) -> str:
    """An itemised list: symbol, name, description (formulas in math), unit and default of every parameter."""
    from shimmy_sym.symbolic.generate import tex_text
    params = meta.get("parameters", [])
    if not params:
        return ""
    descriptions = _reference_inertia([p.get("description", "") for p in params])
    items = []
    for p, description in zip(params, descriptions):
        default = "required" if p.get("default") is None else f"default {p['default']:g}"
        symbol = p.get("latex") or tex_text(p["name"])
        unit = f" {_unit(p['unit'])}" if p.get("unit") else ""
        items.append(f"\\item ${symbol}$ (\\texttt{{{tex_text(p['name'])}}}): {_prose(description)}{unit}, {default}")
    return "Parameters:\n\\begin{itemize}\\setlength{\\itemsep}{0pt}\n" + "\n".join(items) + "\n\\end{itemize}\n"


def _variant_section(meta: dict) -> str:
    from shimmy_sym.symbolic.generate import tex_text
    L = meta.get("latex", {})
    var = {"s_": "\\underline{s}"}.get(meta.get("variable"), meta.get("variable", "p"))
    parts = [f"\\section*{{\\raggedright {tex_text(meta['title'])}}}\n"]
    equations = [_label_as_text(e.strip()) for e in re.split(r"\\\\(?![A-Za-z])", L.get("equations", ""))
                 if e.strip()]
    if equations:
        parts.append("Equations of motion:\n" + _display((None, e) for e in equations))
    parts.append(_parameter_list(meta))
    meaning = f" ({_prose(meta['variable_meaning'])})" if meta.get("variable_meaning") else ""
    if "coefficients" in L and "char_poly" not in L:       # quasi-polynomial of a tyre with memory
        parts.append(f"Characteristic quasi-polynomial $Q = \\sum_{{j,k}} c_{{jk}} p^k E^j = 0$, "
                     f"$E = e^{{-2\\underline{{a}} p}}$, entire function $Q/p^{{{meta.get('p_power', 0)}}}$"
                     f"{meaning}:\n")
        parts.append(_display(tuple(x.strip() for x in c.split("&=", 1)) for c in L["coefficients"]))
        return "".join(parts)
    order = int(meta["order"])
    parts.append(f"Characteristic equation in ${var}${meaning}:\n")
    parts.append(_display([(None, L["char_poly"])]))
    parts.append(_display((f"a_{{{i}}}", L[f"a{i}"]) for i in range(order + 1)))
    parts.append("Hurwitz determinants (nested in the $a_i$):\n")
    parts.append(_display((f"H_{{{k}}}", L[f"H{k}"]) for k in range(1, order + 1)))
    expanded = [(f"H_{{{k}}}", L[f"H{k}_expanded"]) for k in range(1, order + 1) if f"H{k}_expanded" in L]
    if expanded:
        parts.append("Expanded in the parameters:\n" + _display(expanded))
    parts.append("Governing conditions (Li\\'enard--Chipart, trivially satisfied ones removed):\n"
                 + _display([(None, L["conditions"])]))
    return "".join(parts)


def latex_document(model, tyre=None, tyre_forces=None) -> str:
    """A standalone LaTeX document (amsmath) of the model's equations, polynomial, minors and conditions.

    Long expressions are broken over lines (before top-level ``+``, ``-``, ``=``) so that the document
    compiles with pdflatex without an overfull line; descriptions are set with their formulas in math.

    Parameters
    ----------
    model : str or Model
        A built-in model name (``"trailing_wheel"`` without ``tyre`` covers both polynomial tyre models) or a
        model object, e.g. a user model from ``load_factory``.
    tyre : str, optional
        Tyre variant of a built-in model, including the tyres with memory (``"von_schlippe"``,
        ``"exact_string"``: their quasi-polynomial coefficients).
    tyre_forces : str, optional
        Force law of a tyre with memory (``"normalised"``, default, or ``"string"``).

    Returns
    -------
    str
        The document, from ``\\documentclass`` to ``\\end{document}``.
    """
    if isinstance(model, str):
        names = models()
        if model not in names:
            raise ValueError(f"unknown model {model!r}; choose one of {names}")
        name = model
        if tyre is None and tyre_forces is None:
            from shimmy_sym.numeric.registry import available_keys
            keys = [k for k in available_keys() if k == name or k.startswith(name + "-")]
        else:
            keys = [resolve_key(name, tyre, tyre_forces)]
        metas = [load_metadata(k) for k in keys]
    else:
        if tyre is not None or tyre_forces is not None:
            raise ValueError("--tyre/--tyre-forces apply to built-in models; choose the tyre inside the factory")
        name, metas = model.name, [load_metadata(model.key)]
    body = "".join(_variant_section(meta) for meta in metas)
    return ("\\documentclass[a4paper,10pt]{article}\n\\usepackage[margin=2cm]{geometry}\n"
            "\\usepackage{amsmath,amssymb}\n\\allowdisplaybreaks\n"
            f"\\title{{shimmy\\_sym: derived stability conditions of \\texttt{{{name.replace('_', '-')}}}}}\n"
            "\\date{}\n\\begin{document}\n\\maketitle\n" + body + "\n\\end{document}\n")


def _is_user_model(spec: str) -> bool:
    return ":" in spec or spec.endswith(".py")


#: seconds a user model may take to load before the CLI says that it is being built (a cached one loads in
#: about 0.3 s, a first build takes 12-40 s)
BUILD_NOTICE_AFTER = 2.0


def _model_of(spec: str, tyre, tyre_forces=None, quiet: bool = False):
    """A built-in model name, or ``path/to/file.py:factory`` for a user model.

    The first use of a user model derives, generates and compiles it (~2 s at order 5, ~25 s at order 10);
    unless ``quiet``, one line on stderr
    says so when loading takes longer than :data:`BUILD_NOTICE_AFTER` seconds.
    """
    if _is_user_model(spec):
        if tyre is not None or tyre_forces is not None:
            raise ValueError("--tyre/--tyre-forces apply to built-in models; choose the tyre inside the factory")
        from shimmy_sym.symbolic import define
        from shimmy_sym.symbolic.pipeline import MAX_MODEL_ORDER
        if quiet:
            return define.load_factory(spec)
        import threading
        factory = spec.rsplit(":", 1)[1] if ":" in spec else Path(spec).stem

        def notice():
            with contextlib.suppress(OSError, ValueError):
                print(f"building user model {factory} (first use, derivation and C compilation: ~2 s at order 5, "
                      f"~4 s at order 7, ~25 s at order {MAX_MODEL_ORDER}, the most allowed; later runs use the "
                      "cache)...",
                      file=sys.stderr, flush=True)
        timer = threading.Timer(BUILD_NOTICE_AFTER, notice)
        timer.daemon = True
        timer.start()
        try:
            return define.load_factory(spec)
        finally:
            timer.cancel()
    return model(spec, tyre, tyre_forces)


def _criticality_options(args) -> dict:
    """Keywords of ``stability_chart(criticality=True, ...)`` from ``--criticality`` and its options."""
    given = args.alpha_sl is not None or args.dry_friction or args.characteristic != "brush"
    if not args.criticality:
        if given:
            raise ValueError("--alpha-sl, --characteristic and --dry-friction apply with --criticality only")
        return {}
    if args.alpha_sl is None and not args.dry_friction:
        raise ValueError("--criticality needs a non-linear element: --alpha-sl RAD and/or --dry-friction K")
    out = {"criticality": True, "characteristic": args.characteristic}
    if args.alpha_sl is not None:
        out["alpha_sl"] = args.alpha_sl
    if args.dry_friction:
        out["K"] = args.dry_friction
    return out


def _load(args):
    """Model, fixed values and (optional) Parameters of a chart/boundary request."""
    header, params = {}, None
    if args.params:
        from shimmy_sym.units import load_parameters
        header, params = load_parameters(args.params)
    if args.tyre is None and header.get("tyre") is not None:     # the file's tyre unless --tyre is given
        if _is_user_model(args.model):
            raise ValueError(f"{args.params}: key 'tyre' applies to the built-in models; a user model chooses "
                             "its tyre inside the factory")
        try:
            m = model(args.model, header["tyre"], args.tyre_forces)
        except ValueError as exc:
            raise ValueError(f"{args.params}: key 'tyre': {exc}") from None
    else:
        m = _model_of(args.model, args.tyre, args.tyre_forces, quiet=args.quiet)
    fixed = _fixed(args.set)
    if params is not None:
        if header.get("model") and header["model"] != m.name:
            raise ValueError(f"{args.params}: model {header['model']!r} does not match {m.name!r}")
        if m.name in ("trailing_wheel", "yaw_lateral"):      # every quantity of the file is used or rejected
            unused = params.unused(m.name)
            if unused:
                raise ValueError(f"{args.params}: {', '.join(unused)} {'is' if len(unused) == 1 else 'are'} not "
                                 f"used by {m.name}"
                                 f"{' with inertia_includes_caster' if params.inertia_includes_caster else ''}; "
                                 f"remove {'it' if len(unused) == 1 else 'them'} from [parameters]")
    if args.dimensional:
        if params is None:
            raise ValueError("--dimensional needs --params FILE (the reference quantities a, C_Falpha, I)")
        dimensional_model(m, None)        # refuses, before any work, what SI tracing cannot do
        return m, fixed, params
    _numeric(fixed, "--set")
    _numeric({args.x[0]: [args.x[1], args.x[2]], args.y[0]: [args.y[1], args.y[2]]}, "--x/--y")
    if params is not None:
        if m.name == "rigid_wheel":
            raise ValueError("rigid_wheel is dimensional already; give its SI values with --set")
        nd = {k: float(v) for k, v in params.nondimensional(m.name).items()}
        dropped = sorted(set(nd) - set(m.parameter_specs))
        if dropped:
            raise ValueError(f"{args.params}: {m.key} has no parameter {', '.join(dropped)} (from the file's "
                             "quantities); leave the quantities it comes from out of [parameters]")
        for k in (args.x[0], args.y[0]):
            nd.pop(k, None)
        nd.update(fixed)
        fixed = nd
    return m, fixed, None


def _single_values(fixed: dict, why: str) -> dict:
    for name, value in fixed.items():
        if isinstance(value, list):
            raise ValueError(f"--set {name}: give one value ({why})")
    return fixed


def _energy(args) -> int:
    from shimmy_sym.energy import mode_phasors, zero_energy_circle
    if args.circle:
        if args.model is not None:
            raise ValueError(f"give either MODEL ({args.model!r}) or --circle TYRE, not both")
        if args.tyre is not None:
            raise ValueError("--tyre is for MODEL; --circle names its tyre itself")
        if not args.wavelength:
            raise ValueError("--circle needs --wavelength LAMBDA [LAMBDA ...] (in units of a)")
        fixed = _single_values(_numeric(_fixed(args.set), "--set"), "give several wavelengths with --wavelength")
        lengths = {k: fixed.pop(k) for k in ("a", "sigma", "t") if k in fixed}
        if fixed:
            raise ValueError(f"--circle takes only a, sigma, t in --set, got {sorted(fixed)}")
        rows = []
        for lam in args.wavelength:
            xc, yc, r = zero_energy_circle(args.circle, lam, **lengths)
            rows.append({"wavelength": lam, "x_c": float(xc), "y_c": float(yc), "radius": float(r)})
        if args.json:
            _emit(json.dumps(rows))
        else:
            for row in rows:
                _emit(f"lambda = {row['wavelength']:g} a: centre ({row['x_c']:.4f}, {row['y_c']:.4f}) a, "
                      f"radius {row['radius']:.4f} a")
        return 0
    if args.model is None:
        raise ValueError("give MODEL (with --set V=...) or --circle TYRE --wavelength ...")
    if args.wavelength:
        raise ValueError("--wavelength is for --circle; MODEL gives the wavelengths of its modes")
    m = model(args.model, args.tyre)
    fixed = _single_values(_numeric(_fixed(args.set), "--set"), "the phasors are for one operating point")
    phasors = mode_phasors(m, **fixed)
    if args.json:
        _emit(json.dumps([{"root": [p["root"].real, p["root"].imag], "eta": p["eta"], "xi": p["xi"],
                           "wavelength": p["wavelength"], "inside": p["inside"], "energy_inflow": p["energy_inflow"],
                           "circle": list(p["circle"])} for p in phasors]))
    else:
        for p in phasors:
            _emit(f"root {p['root']:.4f}: eta = {p['eta']:.4f} a, xi = {np.degrees(p['xi']):.1f} deg, "
                  f"lambda = {p['wavelength']:.2f} a, {'inside' if p['inside'] else 'outside'} its circle, "
                  f"energy {'flows in' if p['energy_inflow'] else 'flows out'}")
    return 0


def _nonlinear_setup(args):
    """Model, --set values and the dimensional set of a non-linear request (limit-cycles, simulate, cycles)."""
    header, params = {}, None
    if getattr(args, "params", None):
        from shimmy_sym.units import load_parameters
        header, params = load_parameters(args.params)
        if header.get("model") and header["model"] != args.model:
            raise ValueError(f"{args.params}: model {header['model']!r} does not match {args.model!r}")
    tyre = args.tyre if args.tyre is not None else header.get("tyre")
    m = model(args.model, tyre)
    fixed = _single_values(_fixed(args.set), "one value per parameter here")
    if params is None:
        _numeric(fixed, "--set")
    return m, fixed, params


def _si_cycle_line(c) -> str:
    si = c.si
    return (f"psi_o = {si['psi_amplitude_rad']:.5f} rad ({math.degrees(si['psi_amplitude_rad']):.2f} deg), "
            f"alpha'_o = {si['alpha_amplitude_rad']:.5f} rad, f = {si['frequency_hz']:.4g} Hz "
            f"(omega = {si['omega_rad_s']:.4g} rad/s), wavelength {si['wavelength_m']:.4g} m, "
            f"{'stable' if c.stable else 'unstable'}")


def _nonlinear(args) -> int:
    import shimmy_sym as ss
    if args.model not in NONLINEAR_MODELS:
        if _is_user_model(args.model):
            raise ValueError(f"{args.command} takes a built-in model ({' or '.join(NONLINEAR_MODELS)}); the "
                             "non-linear elements of Sec. 6.5 are not defined for user models")
        if args.model in _model_names():
            raise ValueError(f"{args.command} takes {' or '.join(NONLINEAR_MODELS)} (the non-linear shimmy "
                             f"models of Sec. 6.5), got {args.model!r}")
    m, fixed, params = _nonlinear_setup(args)
    extra = {} if params is None else {"params": params}
    if args.command == "limit-cycles":
        import warnings
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)      # said below, next to the cycle
            cycles = ss.limit_cycles(m, characteristic=args.characteristic, **extra, **fixed)
        linear = all(not fixed.get(k) for k in ("alpha_sl", "K", "delta"))
        if args.json:
            rows = []
            for c in cycles:
                row = {k: c[k] for k in ("psi_amplitude", "alpha_amplitude", "omega", "stable")}
                row["small_angle"] = c.small_angle
                if params is not None:
                    row.update({k: v for k, v in c.si.items() if k != "small_angle"})
                rows.append(row)
            _emit(json.dumps(rows))
        elif not cycles and linear:
            _emit("no limit cycle: without alpha_sl, K or delta the model is linear (oscillations grow or decay "
                  "exponentially, at no particular amplitude); set alpha_sl (degressive tyre), K (dry friction) "
                  "and/or delta (play), e.g. --set alpha_sl=0.3")
        elif not cycles:
            _emit("no limit cycle (harmonic balance) in psi_o = 1e-4 ... 1 rad")
        else:
            for c in cycles:
                if params is not None:
                    _emit(_si_cycle_line(c))
                else:
                    _emit(f"psi_o = {c['psi_amplitude']:.5f} rad, alpha'_o = {c['alpha_amplitude']:.5f} rad, "
                          f"omega_s = {c['omega']:.5f} (lambda = {2 * np.pi / c['omega']:.1f} a), "
                          f"{'stable' if c['stable'] else 'unstable'}")
                if not c.small_angle:
                    _emit("  " + _small_angle_note(c.psi_amplitude))
        return 0
    distance = args.distance
    if distance is None:                    # 3000 a_o; with --params the distance is in metres
        distance = 3000.0 if params is None else 3000.0 * params.a_ref
    if params is not None:
        tr = ss.simulate(m, args.psi0, distance, friction=args.friction, characteristic=args.characteristic,
                         params=params, **fixed)
    else:
        tr = ss.simulate(m, args.psi0, distance, friction=args.friction, characteristic=args.characteristic, **fixed)
    si_units = getattr(tr, "units", None)
    amp = tr.amplitude(0.1)
    if args.json:
        out = {"s": tr.s[::10].tolist(), "psi": tr.psi[::10].tolist(), "alpha": tr.alpha[::10].tolist(),
               "amplitude": amp, "settling": tr.settling(0.1)}
        if si_units is not None:
            out.update({"distance_m": tr.si["distance_m"][::10].tolist(), "time_s": tr.si["time_s"][::10].tolist()})
        _emit(json.dumps(out))
    if args.output:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
        if si_units is not None:
            a1.plot(tr.si["distance_m"], tr.psi, lw=0.6)
            a1.set_xlabel("distance s [m]")
            a2.plot(tr.psi, tr.si["dpsi_rad_m"], lw=0.5)
            a2.set_ylabel("dpsi/ds [rad/m]")
            shown = ", ".join(f"{k}={v}" for k, v in fixed.items())
        else:
            a1.plot(tr.s, tr.psi, lw=0.6)
            a1.set_xlabel("s/a_o")
            a2.plot(tr.psi, tr.dpsi, lw=0.5)
            a2.set_ylabel("dpsi/ds [rad per a_o]")
            shown = " ".join(f"{k}={v:g}" for k, v in fixed.items())
        a1.set_ylabel("psi [rad]")
        a2.set_xlabel("psi [rad]")
        label = {"trailing_wheel": "trailing wheel", "yaw_lateral": "yaw-lateral system (fifth order)"}[m.name]
        fig.suptitle(f"{label}, {shown}, psi0 = {args.psi0:g} rad")
        fig.tight_layout()
        try:
            _save_figure(fig, Path(args.output))
        finally:
            plt.close(fig)
        _wrote(args, Path(args.output))
    if not args.json and not args.quiet:
        _emit(_settling_line(tr, si_units) + f"; final friction state: {tr.mode[-1]}")
    return 0


def _settling_line(tr, units=None) -> str:
    """What the end of a run says: a settled amplitude only when the envelope has settled (issue 29)."""
    st = tr.settling(0.1)
    amp = f"{st['amplitude']:.5f} rad"
    if st["state"] == "settled":
        text = f"settled amplitude: {amp} (envelope settled: {st['criterion']})"
    elif st["state"] == "undetermined":
        text = (f"amplitude (half peak-to-peak, last 10 %): {amp}; not oscillating there (fewer than 3 half-waves): "
                "settling not determined")
    else:
        text = (f"not settled: the motion is still {st['state']} by {100 * abs(st['change_per_cycle']):.2g} % per "
                f"cycle (last peak {amp}; settled means {st['criterion']}); run a longer --distance")
    if st["amplitude"] > SMALL_ANGLE_LIMIT:
        text += "\n" + _small_angle_note(st["amplitude"])
    return text


def _small_angle_note(amplitude) -> str:
    return (f"warning: amplitude {amplitude:.3g} rad ({math.degrees(amplitude):.0f} deg) exceeds SMALL_ANGLE_LIMIT = "
            f"{SMALL_ANGLE_LIMIT:g} rad ({math.degrees(SMALL_ANGLE_LIMIT):.0f} deg): the equations of Sec. 6.5 use "
            "small-angle kinematics, so this amplitude is outside their validity")


def _cycles(args, output) -> int:
    """``shimmy cycles``: continue_cycles, a table / CSV / JSON and an optional plot."""
    from shimmy_sym.nonlinear import continue_cycles
    if args.model != "trailing_wheel":
        raise ValueError(f"cycles takes trailing_wheel (the third-order non-linear wheel of Sec. 6.5), got {args.model!r}")
    plot = None
    if args.plot is not None:
        try:
            plot = _check_output(argparse.Namespace(command="cycles-plot", output=args.plot, model=args.model))
        except ValueError as exc:
            raise ValueError(str(exc).replace("-o ", "--plot ", 1).replace("cycles-plot writes", "--plot writes")) \
                from None
        if output is not None and _same_file(plot, output):
            raise ValueError(f"--plot {args.plot}: the same file as -o")
    import shimmy_sym as ss
    m, fixed, params = _nonlinear_setup(args)
    name, lo, hi = args.parameter
    if params is None:
        _numeric({name: [lo, hi]}, "--continue")
        branch = continue_cycles(m, (name, lo, hi), start=args.start, epsilon=args.epsilon,
                                 max_steps=args.max_steps, characteristic=args.characteristic, **fixed)
        rows = branch.rows()
    else:
        epsilon = args.epsilon / params.a_ref     # the regularisation is per a_o: in rad/m
        branch = ss.continue_cycles(m, (name, lo, hi), start=args.start, epsilon=epsilon, max_steps=args.max_steps,
                                    characteristic=args.characteristic, params=params, **fixed)
        si = branch.si
        key = next(k for k in si if k.startswith(name + "_") or k == name)
        rows = [{key: float(si[key][i]), "amplitude_rad": float(branch.amplitude[i]),
                 "period_s": float(si["period_s"][i]), "frequency_hz": float(si["frequency_hz"][i]),
                 "multiplier": r["multiplier"], "stable": r["stable"]} for i, r in enumerate(branch.rows())]
    if output is not None and output.suffix.lower() == ".csv":
        import csv
        with _atomic(output) as tmp:
            with open(tmp, "w", newline="") as fh:
                w = csv.DictWriter(fh, fieldnames=list(rows[0]))
                w.writeheader()
                w.writerows(rows)
        _wrote(args, output)
    elif output is not None:
        _write_text(output, json.dumps(branch.to_dict()) + "\n")
        _wrote(args, output)
    if plot is not None:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        ax = branch.plot()
        ax.legend(fontsize=7)
        if params is None:
            ax.set_title(f"{m.key}: {', '.join(f'{k}={v:g}' for k, v in fixed.items())}", fontsize=9)
        try:
            _save_figure(ax.figure, plot, dpi=120, bbox_inches="tight")
        finally:
            plt.close(ax.figure)
        _wrote(args, plot)
    if args.json:
        _emit(json.dumps(branch.to_dict()))
    elif not args.quiet or (output is None and plot is None):
        shown = branch.parameter if params is None else branch.si[key]
        unit = "" if params is None else f" {branch.units.unit(name)}"
        lines = [f"{len(branch)} points, {name} in [{shown.min():.5g}, {shown.max():.5g}]{unit}; "
                 f"{branch.status}"]
        for kind, pts in (("Hopf point", branch.hopf), ("fold", branch.folds), ("period doubling",
                                                                                  branch.period_doublings)):
            for p in pts:
                if params is None:
                    lines.append(f"  {kind}: {name} = {p.parameter:.6g}, psi_o = {p.amplitude:.5g} rad, "
                                 f"T = {p.period:.5g}")
                else:
                    u = branch.units
                    T = p.period * u.length / (float(branch.params.get("V", p.parameter if name == "V" else 1.0))
                                               * u.speed)
                    lines.append(f"  {kind}: {name} = {float(u.physical(name, p.parameter)):.6g}{unit}, "
                                 f"psi_o = {p.amplitude:.5g} rad, T = {T:.5g} s")
        if output is None and plot is None and params is not None:
            lines.append(f"{key:>14} {'psi_o [rad]':>11} {'T [s]':>10} {'f [Hz]':>9} {'|m|max':>9}  stable")
            for r in rows:
                lines.append(f"{r[key]:14.5g} {r['amplitude_rad']:11.5g} {r['period_s']:10.5g} "
                             f"{r['frequency_hz']:9.5g} {r['multiplier']:9.4g}  {'yes' if r['stable'] else 'no'}")
        elif output is None and plot is None:
            lines.append(f"{name:>10} {'psi_o':>10} {'T':>10} {'omega_s':>9} {'|m|max':>9}  stable")
            for r in rows:
                lines.append(f"{r[name]:10.5g} {r['amplitude']:10.5g} {r['period']:10.5g} {r['omega']:9.5g} "
                             f"{r['multiplier']:9.4g}  {'yes' if r['stable'] else 'no'}")
        _emit("\n".join(lines))
    return 0

# ----------------------------------------------------------------------------- modes, sketch, animate, report
# (issue 26: thin subcommands over shimmy_sym.views; the output paths go through _check_output like the others)
#: suffixes of the ``-o`` files of these subcommands (None: every image format matplotlib writes)
_VIEW_OUTPUTS = {"modes": (".csv", ".nc"), "sketch": (), "animate": (".gif", ".mp4"), "report": (".html", ".pdf")}


def _view_suffixes(command: str) -> tuple:
    extra = _VIEW_OUTPUTS[command]
    if command in ("animate", "report"):
        return extra
    from matplotlib.backend_bases import FigureCanvasBase
    return tuple(sorted("." + k for k in FigureCanvasBase.get_supported_filetypes())) + extra


def _speed_range(text: str):
    """``LO:HI`` or ``LO:HI:N`` -> (lo, hi, n) of the --V option."""
    parts = text.split(":")
    try:
        if len(parts) not in (2, 3):
            raise ValueError
        lo, hi = float(parts[0]), float(parts[1])
        n = int(parts[2]) if len(parts) == 3 else 400
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected LO:HI or LO:HI:N (e.g. 0.2:30:400), got {text!r}") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and 0 < lo < hi and 2 <= n <= 100_000):
        raise argparse.ArgumentTypeError(f"--V {text!r}: needs 0 < LO < HI and 2 <= N <= 100000")
    return lo, hi, n


def _add_view_parsers(sub) -> None:
    """The subcommands modes, sketch, animate, report (:mod:`shimmy_sym.views`)."""
    fmt = argparse.RawDescriptionHelpFormatter

    def model_options(p, speeds=True):
        p.add_argument("model", metavar="MODEL", help="model name or a user model path/to/file.py:factory (executed "
                                                      "as Python: give only files you trust)")
        p.add_argument("--tyre", default=None, help="tyre model (straight_tangent, single_point, von_schlippe, "
                                                    "exact_string)")
        p.add_argument("--tyre-forces", default=None, choices=["normalised", "string"],
                       help="force law of von_schlippe/exact_string")
        p.add_argument("--set", type=_setting, nargs="+", default=[], metavar="NAME=VALUE",
                       help="parameter values (non-dimensional; with --params SI quantities, value+unit allowed)")
        p.add_argument("--params", metavar="FILE", default=None,
                       help="TOML parameter file with units: SI speeds (--speed-unit), eigenvalues in 1/s, Hz")
        if speeds:
            p.add_argument("--V", type=_speed_range, required=True, metavar="LO:HI[:N]",
                           help="speeds (non-dimensional V_ of (6.10)/(6.40); with --params in --speed-unit); N "
                                "speeds, default 400")
            p.add_argument("--speed-unit", choices=["m/s", "km/h"], default="km/h",
                           help="with --params: unit of --V (default km/h)")
        p.add_argument("--quiet", action="store_true", help="no messages")

    p = sub.add_parser("modes", help="eigenvalues, frequency, damping ratio and mode shapes against speed, tracked "
                                     "(table, or -o modes.png|.csv|.nc)", formatter_class=fmt)
    model_options(p)
    p.add_argument("-o", "--output", default=None, metavar="FILE",
                   help="an image (damping ratio and frequency against speed), .csv (one row per speed and mode) "
                        "or .nc (the xarray Dataset); without it a table is printed")
    p.add_argument("--root-locus", action="store_true", help="with an image -o: the root locus instead")
    p.add_argument("--at", type=_finite, default=None, metavar="V",
                   help="also print the margin at this operating speed")
    p = sub.add_parser("sketch", help="top view of the system to scale (Figs 6.1, 6.5), labelled", formatter_class=fmt)
    model_options(p, speeds=False)
    p.add_argument("-o", "--output", required=True, metavar="FILE", help="image file (.png, .svg, .pdf, ...)")
    p = sub.add_parser("animate", help="animation of a mode at one speed (GIF, or MP4 with ffmpeg)", formatter_class=fmt)
    model_options(p)
    p.add_argument("--at", type=_finite, required=True, metavar="V", help="the speed of the mode (unit of --V)")
    p.add_argument("--mode", required=True, help="the mode: its name (see shimmy modes) or index")
    p.add_argument("--frames", type=int, default=72, help="number of frames (default 72)")
    p.add_argument("--fps", type=_finite, default=18.0, help="frames per second (default 18)")
    p.add_argument("-o", "--output", required=True, metavar="FILE", help=".gif or .mp4")
    p = sub.add_parser("report", help="one self-contained HTML (or PDF) report of a configuration file",
                       formatter_class=fmt)
    p.add_argument("params", metavar="PARAMS.toml", help="TOML parameter file with units (with V, the operating "
                                                         "speed)")
    p.add_argument("--model", default=None, choices=["trailing_wheel", "yaw_lateral"],
                   help="default: the file's model key")
    p.add_argument("--tyre", default=None, help="default: the file's tyre key")
    p.add_argument("--nonlinear", type=_setting, nargs="+", default=[], metavar="NAME=VALUE",
                   help="non-linear elements for the soft/hard onset: alpha_sl=0.1 (rad), K=0.01, delta=...")
    p.add_argument("-o", "--output", required=True, metavar="FILE", help=".html (images embedded) or .pdf (pdflatex)")
    p.add_argument("--quiet", action="store_true", help="no progress line")


def _view_model(args):
    """Model and keyword arguments (values, and the parameter set) of modes/sketch/animate."""
    m = _model_of(args.model, args.tyre, args.tyre_forces, quiet=args.quiet)
    values = _fixed(args.set)
    kwargs = {}
    if args.params:
        from shimmy_sym.units import load_parameters
        header, P = load_parameters(args.params)
        if header.get("model") and header["model"] != m.name:
            raise ValueError(f"{args.params}: model {header['model']!r} does not match {m.name!r}")
        kwargs["params"] = P
    else:
        _numeric(values, "--set")
    return m, values, kwargs


def _views(args, output) -> int:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from shimmy_sym.views.animation import animate
    from shimmy_sym.views.modes import modes
    from shimmy_sym.views.report import report
    from shimmy_sym.views.sketch import sketch
    if args.command == "report":
        nl = _fixed(args.nonlinear)
        report(args.params, output, model=args.model, tyre=args.tyre, nonlinear=nl or None, progress=not args.quiet)
        _wrote(args, output)
        return 0
    m, values, kwargs = _view_model(args)
    if args.command == "sketch":
        ax = sketch(m, **kwargs, **values)
        try:
            _save_figure(ax.figure, output, dpi=120, bbox_inches="tight")
        finally:
            plt.close("all")
        _wrote(args, output)
        return 0
    lo, hi, n = args.V
    if "params" in kwargs:
        kwargs["speed_unit"] = args.speed_unit
    sw = modes(m, V=np.linspace(lo, hi, n), **kwargs, **values)
    if args.command == "animate":
        mode = int(args.mode) if args.mode.isdigit() else args.mode
        animate(sw, output, V=args.at, mode=mode, frames=args.frames, fps=args.fps)
        _wrote(args, output)
        return 0
    suffix = output.suffix.lower() if output is not None else None
    if suffix == ".csv":
        with _atomic(output) as tmp:
            sw.to_frame().to_csv(tmp, index=False)
        _wrote(args, output)
    elif suffix == ".nc":
        with _atomic(output) as tmp:
            sw.to_netcdf(tmp)
        _wrote(args, output)
    elif output is not None:
        ax = sw.root_locus() if args.root_locus else sw.plot()[0]
        try:
            _save_figure(ax.figure, output, dpi=120, bbox_inches="tight")
        finally:
            plt.close("all")
        _wrote(args, output)
    else:
        _emit(sw.table())
    if args.at is not None:
        _emit(str(sw.margin(args.at)))
    return 0



def _add_tyre_parser(sub, fmt) -> None:
    tyre = sub.add_parser("tyre", formatter_class=fmt,
                          help="the chapter's tyre parameters (C_Falpha, C_Malpha, t, sigma, a, ...) of a Magic Formula "
                               ".tir file at a wheel load and pressure, or where each value of a --params file came from",
                          epilog="examples:\n  shimmy tyre examples/tyres/passenger_205_55R16.tir --load 4.2kN "
                                 "--pressure 2.4bar\n  shimmy tyre --params examples/caster_wheel_tyre.toml")
    tyre.add_argument("file", metavar="FILE", nargs="?", default=None, help="the .tir file")
    tyre.add_argument("--load", default=None, help="vertical wheel load with unit, e.g. 4.2kN or '4200 N'")
    tyre.add_argument("--pressure", default=None,
                      help="inflation pressure with unit, e.g. 2.4bar (default: the file's INFLPRES, else NOMPRES)")
    tyre.add_argument("--camber", default=None, help="inclination angle with unit, e.g. '1 deg' (default 0)")
    tyre.add_argument("--params", metavar="FILE", default=None,
                      help="instead of FILE: a TOML parameter file; lists every quantity and where it came from")
    tyre.add_argument("--json", action="store_true", help="print JSON")


def _tyre(args) -> int:
    """``shimmy tyre``: thin over :meth:`shimmy_sym.TirFile.linear` and :meth:`shimmy_sym.Parameters.listing`."""
    import json
    if args.params is not None:
        if args.file or args.load or args.pressure or args.camber:
            raise ValueError("--params lists a parameter file; give FILE, --load, --pressure, --camber without it")
        from shimmy_sym.units import QUANTITIES, load_parameters
        _, params = load_parameters(args.params)
        if args.json:
            _emit(json.dumps({k: {"value": v, "unit": QUANTITIES[k].unit, "source": params.sources.get(k)}
                              for k, v in params.values.items()}, indent=1))
        else:
            _emit(params.listing())
        return 0
    if args.file is None or args.load is None:
        raise ValueError("shimmy tyre needs FILE and --load (e.g. shimmy tyre front.tir --load 4.2kN), or --params")
    from shimmy_sym.tyres.setting import parse_camber, parse_load, parse_pressure
    from shimmy_sym.tyres.tir import read_tir
    load = parse_load(args.load)
    pressure = parse_pressure(args.pressure) if args.pressure is not None else None
    camber = parse_camber(args.camber) if args.camber is not None else 0.0
    lin = read_tir(args.file).linear(load, pressure, camber)
    _emit(json.dumps(lin.as_dict(), indent=1) if args.json else lin.table())
    return 0


def _run(args) -> int:
    if args.command in ("sweep", "app"):   # sweep checks its own output path before computing; app writes none
        return args.command_function(args)
    if args.command == "tyre":
        return _tyre(args)
    output = _check_output(args)           # before anything is computed
    if args.command in _VIEW_OUTPUTS:
        return _views(args, output)
    if args.command == "cycles":
        return _cycles(args, output)
    if args.command == "energy":
        return _energy(args)
    if args.command in ("limit-cycles", "simulate"):
        return _nonlinear(args)
    if args.command == "latex":
        name, header = args.model, {}
        if args.params:
            from shimmy_sym.units import load_parameters
            header, _ = load_parameters(args.params)
            if name is None:
                name = header.get("model")
            elif header.get("model") and header["model"] != name:
                raise ValueError(f"{args.params}: model {header['model']!r} does not match {name!r}")
        if name is None:
            raise ValueError("give MODEL or a --params file with a 'model' key")
        tyre = args.tyre
        if tyre is None and header.get("tyre") is not None and not _is_user_model(name):
            tyre = header["tyre"]
        if _is_user_model(name):
            text = latex_document(_model_of(name, args.tyre, args.tyre_forces, quiet=args.quiet))
        else:
            text = latex_document(name, tyre, args.tyre_forces)
        if output is not None:
            _write_text(output, text)
            _wrote(args, output)
        else:
            _emit(text)
        return 0
    m, fixed, params = _load(args)
    if params is not None and args.speed_unit is None:
        args.speed_unit = params.speed_unit           # the file's speed unit (V = "120 km/h": km/h)
    if args.command == "chart":
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        from shimmy_sym.plotting.charts import dimensional_chart, stability_chart, unit_options
        if params is not None and args.cycles:
            raise ValueError("--cycles is for non-dimensional charts (not with --params)")
        if params is not None:
            if args.criticality:
                raise ValueError("--criticality applies to non-dimensional charts (without --params)")
            ax = dimensional_chart(params, m, x=args.x, y=args.y, shade=not args.no_shade, resolution=args.resolution,
                                   seed_grid=args.seed_grid, progress=not args.quiet, **unit_options(args), **fixed)
        else:
            from shimmy_sym.plotting.maps import si_model
            if args.speed_unit:
                raise ValueError("--speed-unit applies to --dimensional charts only (a user model's axes are in "
                                 "the units of its parameters)")
            if args.frequency_unit and not si_model(m):
                raise ValueError("--frequency-unit applies to --dimensional charts and to user models in SI units; "
                                 f"{m.key}'s frequencies are non-dimensional")
            ax = stability_chart(m, x=args.x, y=args.y, shade=not args.no_shade, resolution=args.resolution,
                                 frequency=args.frequency, seed_grid=args.seed_grid, progress=not args.quiet,
                                 frequency_unit=args.frequency_unit, **_criticality_options(args),
                                 cycles=args.cycles, **fixed)
        if args.title:
            ax.set_title(args.title)
        try:
            _save_figure(ax.figure, output, dpi=120, bbox_inches="tight")
        finally:
            plt.close(ax.figure)
        _wrote(args, output)
        return 0
    levels = [k for k, v in fixed.items() if isinstance(v, list)]
    if levels:
        raise ValueError(f"boundary takes one value per parameter; {levels[0]!r} has a list")
    units = {"speed_unit": args.speed_unit, "frequency_unit": args.frequency_unit}
    if params is not None:
        from shimmy_sym.dimensional import check_units, trace_dimensional
        check_units(args.speed_unit or "m/s", args.frequency_unit or "Hz")
        curves = trace_dimensional(params, m, x=args.x, y=args.y, seed_grid=args.seed_grid, **fixed)
    else:
        if args.speed_unit or args.frequency_unit:
            raise ValueError("--speed-unit and --frequency-unit apply to --dimensional boundaries only")
        from shimmy_sym.stability.tracing import trace
        curves = trace(m, x=args.x, y=args.y, seed_grid=args.seed_grid, **fixed)
    if output is not None and output.suffix.lower() == ".csv":
        from shimmy_sym.stability.tracing import write_boundaries
        with _atomic(output) as tmp:
            write_boundaries(curves, tmp, **units)
        _wrote(args, output)
        return 0
    if args.json or output is not None:          # -o FILE.json
        text = json.dumps([b.to_dict(**units) for b in curves])
    else:
        lines = [f"{len(curves)} boundaries of {m.key} in ({args.x[0]}, {args.y[0]})"]
        for b in curves:
            d = b.to_dict(**units)
            freq = ""
            if b.kind == "oscillatory":
                if params is None:
                    freq = f", omega_s in [{b.omega_s.min():.3g}, {b.omega_s.max():.3g}]"
                elif args.frequency_unit == "rad/s":
                    freq = f", omega in [{min(d['omega_rad_s']):.3g}, {max(d['omega_rad_s']):.3g}] rad/s"
                else:
                    freq = f", f in [{min(d['frequency_hz']):.3g}, {max(d['frequency_hz']):.3g}] Hz"
            span = []
            for axis in ("x", "y"):
                unit = f" {d[axis + '_unit']}" if d.get(axis + "_unit") else ""
                span.append(f"{d[axis + '_name']} in [{min(d[axis]):.4g}, {max(d[axis]):.4g}]{unit}")
            lines.append(f"  {b.kind:<11} {'closed' if b.closed else 'open  '} {len(b):5d} points, "
                         + ", ".join(span) + freq)
        text = "\n".join(lines)
    if output is not None:
        _write_text(output, text + "\n")
        _wrote(args, output)
    else:
        _emit(text)
    return 0


def main(argv=None) -> int:
    """Entry point of the ``shimmy`` console script.

    Parameters
    ----------
    argv : list of str, optional
        Arguments (default: ``sys.argv[1:]``).
    """
    parser = build_parser()
    args = parser.parse_args(argv)
    if sys.stdout is None:               # started with stdout closed (>&-): printing must fail, not vanish
        sys.stdout = _ClosedStdout()
    try:
        code = _run(args)
        try:
            sys.stdout.flush()           # a closed pipe or a full disk shows up here, inside the handlers
        except BrokenPipeError:
            raise
        except OSError as exc:
            raise _stdout_error(exc) from exc
        return code
    except BrokenPipeError:              # e.g. piped into head: stop quietly (Python docs, "Note on SIGPIPE")
        _silence_stdout()
        return 1
    except (ValueError, TypeError) as exc:   # bad input (values, files, models): usage error
        _settle_stdout()
        parser.exit(2, f"shimmy: error: {_one_line(exc)}\n")
    except (OSError, RuntimeError) as exc:   # the run failed: writing a file or stdout, missing generated files,
        _settle_stdout()                        # a computation that did not converge
        parser.exit(1, f"shimmy: error: {_one_line(exc)}\n")
    except KeyboardInterrupt:
        _settle_stdout()
        parser.exit(130, "shimmy: interrupted\n")


class _ClosedStdout:
    """Stands for a standard output that was closed at start (``sys.stdout is None``): a write is an OSError
    (one line from :func:`main`), where ``print`` would silently drop the result."""

    def write(self, text):
        raise OSError(9, "cannot write to standard output: it is closed")

    def flush(self):
        pass


def _silence_stdout() -> None:
    """Point stdout at devnull so that the interpreter's final flush cannot fail again."""
    try:
        fd = sys.stdout.fileno()
    except (AttributeError, OSError, ValueError):   # replaced stdout (tests, embedding): nothing to redirect
        return
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, fd)
    os.close(devnull)


def _settle_stdout() -> bool:
    """Flush what was printed before an error; if stdout itself is broken, silence it and return False."""
    try:
        sys.stdout.flush()
        return True
    except (OSError, ValueError):
        _silence_stdout()
        return False


if __name__ == "__main__":
    sys.exit(main())
