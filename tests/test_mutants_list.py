"""The mutation list stays in step with the code: every snippet of every mutants.toml occurs exactly once.

``make mutants`` (tests/mutants/run_mutants.py) applies each mistake and runs the quick tier; this quick test
only guards the list itself, so a restructure that moves mutated code updates the list in the same change.
"""
from __future__ import annotations

import importlib.util
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def _runner():
    spec = importlib.util.spec_from_file_location("run_mutants", ROOT / "tests" / "mutants" / "run_mutants.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_every_mutant_snippet_occurs_exactly_once():
    runner = _runner()
    mutants = runner.load_mutants(ROOT)
    assert len(mutants) >= 15
    problems = []
    for m in mutants:
        text = (ROOT / m["file"]).read_text() if (ROOT / m["file"]).is_file() else None
        if text is None:
            problems.append(f"{m['list']}: file not found: {m['file']}")
            continue
        for original, replacement in m["pairs"]:
            n = text.count(original)
            if n != 1:
                problems.append(f"{m['list']}: {m['description']}: snippet found {n} times: {original!r}")
            if original == replacement:
                problems.append(f"{m['list']}: {m['description']}: replacement equals the original")
    assert not problems, "\n".join(problems)
