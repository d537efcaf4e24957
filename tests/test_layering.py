"""Layering of the package, enforced: what may import what, no cycles, no private names across modules.

Layers, lowest first (a module may import from its own layer's package and from lower layers only):

    numeric, progress, version, tyres   models, registry, loader, .tir files (no sympy)
    stability, nonlinear, energy, units root counts and boundaries, Sec. 6.5, Sec. 6.4, SI quantities
    sweep                               parameter sweeps, critical speeds, probability of shimmy (numeric only)
    dimensional                         SI tracing (stability + units)
    plotting, views                     charts (matplotlib); modes, sketch, animation, report
    app, cli, shimmy_sym (the package)  the top (app: the browser explorer)
    book (outside the package)          the chapter's figures

``shimmy_sym.symbolic`` (sympy) sits beside them: it may import the numeric layer (parameter specs,
registry) and the version, nothing else; the numeric side never imports sympy at module level.  One upward import is
allowed, lazily: the symbolic attributes of a polynomial model (``Model.char_poly`` etc.) import the
pipeline on first use.
"""
from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

LAYER = {"numeric": 0, "progress": 0, "version": 0, "tyres": 0, "limits": 0, "outputs": 0,
         "stability": 1, "nonlinear": 1, "energy": 1, "units": 1, "sweeps": 1, "sweep_cli": 4, "si": 3,
         "dimensional": 2, "plotting": 3, "views": 3, "app": 4, "cli": 4, "sweep_cli": 4, "_apidoc": 4, "": 4,
         "symbolic": None}
ALLOWED_UPWARD = {("shimmy_sym.numeric.polynomial", "shimmy_sym.symbolic.pipeline")}


def module_name(path: Path) -> str:
    rel = path.relative_to(ROOT).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def imports(path: Path):
    """(imported module, names, line, at module level) for every import statement of a file."""
    tree = ast.parse(path.read_text())
    top = {id(n) for n in tree.body}
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            yield node.module, [a.name for a in node.names], node.lineno, id(node) in top
        elif isinstance(node, ast.Import):
            for a in node.names:
                yield a.name, [], node.lineno, id(node) in top


def files():
    return sorted((ROOT / "shimmy_sym").rglob("*.py")) + sorted((ROOT / "book").rglob("*.py"))


def area(mod: str):
    parts = mod.split(".")
    if parts[0] == "book":
        return "book"
    return parts[1] if len(parts) > 1 else ""


def known(mod: str) -> bool:
    return mod.split(".")[0] in ("shimmy_sym", "book")


def test_layers_are_respected():
    bad = []
    for path in files():
        me = module_name(path)
        mine = area(me)
        for target, _, line, _ in imports(path):
            if not known(target) or (me, target) in ALLOWED_UPWARD:
                continue
            other = area(target)
            if mine == "book" or other == mine:
                continue
            if other == "book":
                bad.append(f"{me}:{line} imports {target} (book/ is not part of the package)")
            elif mine == "symbolic":
                if other not in ("numeric", "version"):
                    bad.append(f"{me}:{line} imports {target} (symbolic may import the numeric layer only)")
            elif other == "symbolic":
                if mine not in ("cli", "", "sweep_cli"):      # the CLI and its sweep subcommand load user models
                    bad.append(f"{me}:{line} imports {target} (the numeric side does not import sympy code)")
            elif LAYER[other] > LAYER[mine]:
                bad.append(f"{me}:{line} imports {target} (layer {other} is above {mine})")
    assert not bad, "\n".join(bad)


def test_numeric_side_never_imports_sympy_at_module_level():
    bad = [f"{module_name(p)}:{line}" for p in files() if area(module_name(p)) not in ("symbolic", "book")
           for target, _, line, top in imports(p) if top and target.split(".")[0] == "sympy"]
    assert not bad, bad


def test_no_private_names_across_modules():
    bad = []
    for path in files() + sorted((ROOT / "derivations").glob("*.py")):
        me = module_name(path)
        for target, names, line, _ in imports(path):
            if known(target) and target != me:
                bad += [f"{me}:{line} imports {n} from {target}" for n in names
                        if n.startswith("_") and not n.startswith("__")]
    assert not bad, "\n".join(bad)


def test_no_import_cycles():
    graph = {}
    for path in files():
        me = module_name(path)
        graph.setdefault(me, set())
        for target, names, _, _ in imports(path):
            if not known(target) or (me, target) in ALLOWED_UPWARD:
                continue
            # "from pkg import sub" imports the submodule pkg.sub when it is one
            subs = [f"{target}.{n}" for n in names if (ROOT / Path(*f"{target}.{n}".split("."))).with_suffix(".py").exists()
                    or (ROOT / Path(*f"{target}.{n}".split(".")) / "__init__.py").exists()]
            for t in subs or [target]:
                if t != me:
                    graph[me].add(t)
    # a package's __init__ is imported before any of its submodules
    for mod in list(graph):
        parent = mod.rsplit(".", 1)[0] if "." in mod else None
        if parent and parent in graph and parent != mod:
            graph[mod].add(parent)
    cycles, state = [], {}

    def visit(node, stack):
        state[node] = 1
        for nxt in sorted(graph.get(node, ())):
            if nxt.startswith(node + "."):
                continue      # a package importing its own submodules (its __init__) is not a cycle
            if state.get(nxt) == 1:
                cycles.append(" -> ".join(stack[stack.index(nxt):] + [nxt]) if nxt in stack else f"{node} -> {nxt}")
            elif nxt in graph and not state.get(nxt):
                visit(nxt, stack + [nxt])
        state[node] = 2

    for mod in sorted(graph):
        if not state.get(mod):
            visit(mod, [mod])
    assert not cycles, "\n".join(cycles)


def test_no_model_kind_tests_outside_the_model_classes():
    """Capabilities live in the model classes: no ``is_delay`` or ``kind ==`` branching above them."""
    bad = []
    for path in files():
        me = module_name(path)
        if area(me) == "numeric":
            continue
        for i, line in enumerate(path.read_text().splitlines(), 1):
            if "is_delay" in line or ".kind == \"delay\"" in line or ".kind == 'delay'" in line:
                bad.append(f"{me}:{i}: {line.strip()}")
    assert not bad, "\n".join(bad)
