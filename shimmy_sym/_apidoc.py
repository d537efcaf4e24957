"""Write the API reference ``docs/api.md`` from the public names and their docstrings.

``python -m shimmy_sym._apidoc docs/api.md`` (``make docs``); a test checks the file is current.
"""
from __future__ import annotations

import importlib
import inspect
import sys
from pathlib import Path

MODULES = [
    "shimmy_sym", "shimmy_sym.numeric", "shimmy_sym.numeric.base", "shimmy_sym.numeric.polynomial",
    "shimmy_sym.numeric.delay", "shimmy_sym.numeric.factory", "shimmy_sym.numeric.registry",
    "shimmy_sym.numeric.loader", "shimmy_sym.numeric.paths", "shimmy_sym.numeric.parameters",
    "shimmy_sym.numeric.roots", "shimmy_sym.numeric.geometry", "shimmy_sym.stability.tracing",
    "shimmy_sym.stability.dsubdivision", "shimmy_sym.plotting.charts", "shimmy_sym.units",
    "shimmy_sym.dimensional", "shimmy_sym.sweep", "shimmy_sym.energy", "shimmy_sym.nonlinear", "shimmy_sym.nonlinear.elements",
    "shimmy_sym.nonlinear.parameters", "shimmy_sym.nonlinear.equations", "shimmy_sym.nonlinear.describing",
    "shimmy_sym.nonlinear.harmonic_balance", "shimmy_sym.nonlinear.simulation", "shimmy_sym.nonlinear.periodic",
    "shimmy_sym.cli", "shimmy_sym.sweep_cli", "shimmy_sym.progress", "shimmy_sym.version", "book.figures", "shimmy_sym.symbolic.symbols",
    "shimmy_sym.symbolic.tyres", "shimmy_sym.symbolic.definitions", "shimmy_sym.symbolic.models",
    "shimmy_sym.symbolic.pipeline", "shimmy_sym.symbolic.codegen", "shimmy_sym.symbolic.generate",
    "shimmy_sym.symbolic.build", "shimmy_sym.symbolic.define", "shimmy_sym.symbolic.mechanism",
    "shimmy_sym.symbolic.delay"
]


def _signature(obj) -> str:
    try:
        return str(inspect.signature(obj))
    except (TypeError, ValueError):
        return ""


def _entry(qual, obj, level="###") -> list[str]:
    kind = "class" if inspect.isclass(obj) else "function"
    out = [f"{level} `{qual}{_signature(obj) if callable(obj) else ''}`", "", f"*{kind}*" if callable(obj) else "*data*",
           ""]
    doc = inspect.getdoc(obj) if callable(obj) else None
    if doc:
        out += ["```text", doc, "```", ""]
    if inspect.isclass(obj):
        for name, member in vars(obj).items():
            if name.startswith("_"):
                continue
            if isinstance(member, property):
                d = inspect.getdoc(member)
                out += [f"#### `{qual}.{name}` (property)", ""] + (["```text", d, "```", ""] if d else [])
            elif callable(member) or isinstance(member, (staticmethod, classmethod)):
                fn = member.__func__ if isinstance(member, (staticmethod, classmethod)) else member
                d = inspect.getdoc(fn)
                out += [f"#### `{qual}.{name}{_signature(fn)}`", ""] + (["```text", d, "```", ""] if d else [])
    return out


def api_reference() -> str:
    """The Markdown text of the API reference."""
    lines = ["# API reference", "",
             "Generated from the docstrings by `python -m shimmy_sym._apidoc docs/api.md` (`make docs`); do not "
             "edit.  Book equation numbers like (6.13) refer to Pacejka, *Tyre and Vehicle Dynamics*, ch. 6.", ""]
    seen = set()
    for modname in MODULES:
        mod = importlib.import_module(modname)
        names = [n for n in getattr(mod, "__all__", []) if not (modname == "shimmy_sym" and n == "stability_chart")]
        lines += [f"## `{modname}`", ""]
        summary = (inspect.getdoc(mod) or "").split("\n\n")[0]
        if summary:
            lines += [summary, ""]
        for name in names:
            obj = getattr(mod, name)
            if id(obj) in seen:
                lines += [f"- `{name}`: see `{getattr(obj, '__module__', modname)}.{name}`", ""]
                continue
            seen.add(id(obj))
            lines += _entry(f"{modname}.{name}", obj)
    return "\n".join(lines).rstrip() + "\n"


def main(argv=None) -> int:
    """Write the reference to the path given (default ``docs/api.md``).

    Parameters
    ----------
    argv : list of str, optional
    """
    argv = sys.argv[1:] if argv is None else argv
    path = Path(argv[0] if argv else "docs/api.md")
    path.write_text(api_reference())
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
