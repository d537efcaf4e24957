"""Every public function and method has a numpydoc docstring that documents each of its parameters."""
import importlib
import inspect
import re

import pytest

from shimmy_sym._apidoc import MODULES  # one list: the API reference and this test cover the same modules


def public_callables():
    seen = set()
    for modname in MODULES:
        mod = importlib.import_module(modname)
        for name in getattr(mod, "__all__", []):
            obj = getattr(mod, name)
            if id(obj) in seen or not callable(obj):
                continue
            seen.add(id(obj))
            yield f"{modname}.{name}", obj
            if inspect.isclass(obj):
                for mname, meth in vars(obj).items():
                    if mname.startswith("_") or not callable(meth) and not isinstance(meth, property):
                        continue
                    if isinstance(meth, (staticmethod, classmethod)):
                        meth = meth.__func__
                    if callable(meth):
                        yield f"{modname}.{name}.{mname}", meth


def documented_parameters(doc: str, section: str = "Parameters") -> set:
    m = re.search(section + r"\n\s*-{3,}\n(.*?)(\n\s*\n\s*(Returns|Raises|Yields|Examples|Attributes|Notes|See Also)"
                  r"\n\s*-{3,}|\Z)", doc, flags=re.S)
    if not m:
        return set()
    names = set()
    for line in m.group(1).splitlines():
        if line.strip() and not line.startswith(" " * 8) and re.match(r"\s{0,4}\S", line):
            head = line.split(":")[0]
            for part in head.split(","):
                names.add(part.strip().lstrip("*"))
    return names


CASES = list(public_callables())


@pytest.mark.parametrize("qualname, obj", CASES, ids=[c[0] for c in CASES])
def test_public_callable_is_documented(qualname, obj):
    doc = inspect.getdoc(obj)
    assert doc, f"{qualname} has no docstring"
    target = obj.__init__ if inspect.isclass(obj) else obj
    try:
        sig = inspect.signature(target)
    except (TypeError, ValueError):
        return
    params = [p for p in sig.parameters.values() if p.name not in ("self", "cls")]
    if inspect.isclass(obj) and target is object.__init__:
        return
    if not params:
        return
    documented = documented_parameters(doc)
    if inspect.isclass(obj):  # dataclass fields are documented as attributes
        documented |= documented_parameters(doc, "Attributes")
    missing = [p.name for p in params if p.name not in documented and not p.name.startswith("_")]
    assert not missing, f"{qualname}: parameters {missing} are not in its 'Parameters' section"


def test_api_reference_is_current():
    """docs/api.md is generated from the docstrings (make docs); it must match them."""
    from pathlib import Path

    from shimmy_sym._apidoc import api_reference
    path = Path(__file__).resolve().parent.parent / "docs" / "api.md"
    assert path.read_text() == api_reference(), "docs/api.md is stale: run 'make docs'"
