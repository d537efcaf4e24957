"""Command line interface ``shimmy``: stability charts and boundary curves of the built-in models.

Examples
--------
::

    shimmy chart yaw_lateral --x e=-1:5 --y V=0.2:30 --set k=0.25 kappa=1 beta=0.2 c_y=2 -o chart.png
    shimmy chart trailing_wheel --x V=0.05:20 --y e=-1:5 --set k=0,0.1,0.2,0.3 -o fig_6_2.png
    shimmy boundary trailing_wheel --x V=0.05:20 --y e=-1:5 --set k=0.2 --json
"""
from __future__ import annotations

import argparse
import json
import sys

import numpy as np

from .evaluators import load_metadata
from .model import _key, model, models

__all__ = ["main", "build_parser"]

SYMBOLS = """\
parameters (non-dimensional as in (6.10) and (6.40); rigid_wheel is dimensional, SI):
{table}
"""


def _parameter_table() -> str:
    rows = []
    for name in models():
        key = _key(name, None)
        meta = load_metadata(key)
        rows.append(f"  {name}:")
        for p in meta["parameters"]:
            default = "required" if p["default"] is None else f"default {p['default']:g}"
            rows.append(f"    {p['name']:<7} {p['description']} {p['unit']}, {default}")
    return "\n".join(rows)


def _axis(text: str):
    """``NAME=LO:HI`` -> (name, lo, hi)."""
    try:
        name, rng = text.split("=", 1)
        lo, hi = rng.split(":", 1)
        return name.strip(), float(lo), float(hi)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected NAME=LO:HI (e.g. V=0.05:20), got {text!r}") from None


def _setting(text: str):
    """``NAME=VALUE`` or ``NAME=V1,V2,...`` (levels) -> (name, value or list)."""
    try:
        name, value = text.split("=", 1)
        values = [float(v) for v in value.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected NAME=VALUE or NAME=V1,V2,... (e.g. k=0.25), got {text!r}") from None
    return name.strip(), values[0] if len(values) == 1 else values


def _fixed(settings) -> dict:
    out = {}
    for name, value in settings or []:
        if name in out:
            raise ValueError(f"parameter {name!r} is set twice in --set")
        out[name] = value
    return out


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="shimmy", formatter_class=argparse.RawDescriptionHelpFormatter,
        description="Stability charts and boundaries of wheel shimmy models (Pacejka, Tyre and Vehicle "
                    "Dynamics, ch. 6).", epilog=SYMBOLS.format(table=_parameter_table()))
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    def common(p):
        p.add_argument("model", metavar="MODEL", help=f"model name: {', '.join(models())}")
        p.add_argument("--tyre", default=None,
                       help="tyre model of trailing_wheel: straight_tangent (default, (5.125-127)) or single_point "
                            "(a = 0, relaxation length sigma + a, (5.130-132))")
        p.add_argument("--x", type=_axis, required=True, metavar="NAME=LO:HI",
                       help="abscissa parameter and range, e.g. V=0.05:20 (V_ = V sqrt(I/(C_Fa a^3)), (6.10))")
        p.add_argument("--y", type=_axis, required=True, metavar="NAME=LO:HI",
                       help="ordinate parameter and range, e.g. e=-1:5 (caster e_ = e/a, (6.10))")
        p.add_argument("--set", type=_setting, nargs="+", default=[], metavar="NAME=VALUE",
                       help="values of the other parameters, e.g. k=0.25 kappa=1 (steer damping k_, tread-width "
                            "damping kappa*_, steer stiffness c_psi_, lateral stiffness c_y_, gyroscopic beta_gyr ...);"
                            " unset ones take the book defaults listed below")
        p.add_argument("--seed-grid", type=int, default=41, metavar="N",
                       help="nodes per axis of the tracer's seed grid (default 41)")

    chart = sub.add_parser("chart", help="draw a stability chart (shaded unstable areas, traced boundaries)",
                           formatter_class=argparse.RawDescriptionHelpFormatter,
                           epilog=SYMBOLS.format(table=_parameter_table()))
    common(chart)
    chart.add_argument("-o", "--output", required=True, metavar="FILE",
                       help="image file; the format follows the suffix (.png, .svg, .pdf)")
    chart.add_argument("--frequency", choices=["path", "time"], default="path",
                       help="frequency written along oscillatory boundaries: path frequency omega_s_ = a omega_s "
                            "((6.22), Figs 6.2-6.3) or time frequency omega_ (Table 6.1)")
    chart.add_argument("--no-shade", action="store_true", help="do not shade unstable areas")
    chart.add_argument("--resolution", type=int, default=160, help="grid nodes per axis of the shading")
    chart.add_argument("--title", default=None, help="chart title")

    boundary = sub.add_parser("boundary", help="trace the stability boundaries and print them",
                              formatter_class=argparse.RawDescriptionHelpFormatter,
                              epilog=SYMBOLS.format(table=_parameter_table()))
    common(boundary)
    boundary.add_argument("--json", action="store_true",
                          help="print JSON: a list of {kind, closed, x, y, omega, omega_s, x_name, y_name} "
                               "(omega: time frequency of the crossing pair, omega_s: path frequency)")
    boundary.add_argument("-o", "--output", default=None, metavar="FILE", help="write to FILE instead of stdout")
    return parser


def _run(args) -> int:
    m = model(args.model, args.tyre)
    fixed = _fixed(args.set)
    if args.command == "chart":
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        from .charts import stability_chart
        ax = stability_chart(m, x=args.x, y=args.y, shade=not args.no_shade, resolution=args.resolution,
                             frequency=args.frequency, seed_grid=args.seed_grid, **fixed)
        if args.title:
            ax.set_title(args.title)
        ax.figure.savefig(args.output, dpi=120, bbox_inches="tight")
        plt.close(ax.figure)
        print(f"wrote {args.output}")
        return 0
    levels = [k for k, v in fixed.items() if np.ndim(v)]
    if levels:
        raise ValueError(f"boundary takes one value per parameter; {levels[0]!r} has a list")
    from .tracing import trace
    curves = trace(m, x=args.x, y=args.y, seed_grid=args.seed_grid, **fixed)
    if args.json:
        text = json.dumps([b.to_dict() for b in curves])
    else:
        lines = [f"{len(curves)} boundaries of {m.key} in ({args.x[0]}, {args.y[0]})"]
        for b in curves:
            lines.append(f"  {b.kind:<11} {'closed' if b.closed else 'open  '} {len(b):5d} points, "
                         f"{b.x_name} in [{b.x.min():.4g}, {b.x.max():.4g}], {b.y_name} in [{b.y.min():.4g}, "
                         f"{b.y.max():.4g}]" + (f", omega_s in [{b.omega_s.min():.3g}, {b.omega_s.max():.3g}]"
                                               if b.kind == "oscillatory" else ""))
        text = "\n".join(lines)
    if args.output:
        with open(args.output, "w") as fh:
            fh.write(text + "\n")
    else:
        print(text)
    return 0


def main(argv=None) -> int:
    """Entry point of the ``shimmy`` console script."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return _run(args)
    except ValueError as exc:  # bad parameter values: a one-line message, no traceback
        parser.exit(2, f"shimmy: error: {exc}\n")


if __name__ == "__main__":
    sys.exit(main())
