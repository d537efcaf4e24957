"""Mutation check: apply each deliberate mistake to a copy of the repository and run the quick tier on it.

The mutants live next to the code they mutate, in ``mutants.toml`` files inside the package folders
(``shimmy_sym/mutants.toml``, ``shimmy_sym/numeric/mutants.toml``, ...).  Each ``[[mutant]]`` has

* ``file``: path relative to the repository,
* ``original`` / ``replacement``: an exact snippet (or a list of snippets, applied together) that must occur
  exactly once in the file -- if the code was moved, the run fails with "snippet not found" and the entry
  has to be updated,
* ``description``,
* ``hints`` (optional): test files run first, so the likely killer fails early (``-x``),
* ``regenerate`` (optional): generated files to rewrite in the copy after the mutation, for a mistake in a
  code template that only shows after ``make derive``: ``"kernel:<key>"`` rewrites ``generated/c/<key>.kernel.c``
  with :func:`shimmy_sym.symbolic.kernel.kernel_source` of the committed evaluator (the function ``make derive``
  calls; one model's kernel costs about a second, the whole derive minutes).

For every mutant the runner copies nothing new: one temporary copy of the repository (without .git, .venv,
caches) is made once; the mutant is applied, ``python -m pytest -q -m "not slow" -x <hints> tests`` runs in
the copy (cwd = the copy, so the copy's package is the one imported), the file is restored.  A mutant is
killed when pytest fails; the first failing test id and that test's own time are reported (the hint files
run first on their own, then the rest of the tier).  At the end the
killing tests are run on the unmutated copy: they must pass there (otherwise the kill proves nothing).

Only behaviour counts as a kill: tests that read source text rather than run the code (lint, layering,
docstrings, the mutants list, freshness of generated files against their generator) fail for any edit, so
they are left out of the runs (:data:`SOURCE_TEXT_FILES`, :data:`SOURCE_TEXT_TESTS`; ``make check`` runs them).

Exit status 1 if a mutant survives, a snippet is missing or ambiguous, or a killer fails without mutation.

Usage: python tests/mutants/run_mutants.py [--python PY] [--report FILE] [--only SUBSTRING ...] [--skip-baseline]
"""
from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import tomllib
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
IGNORE = shutil.ignore_patterns(".git", ".venv", "__pycache__", ".pytest_cache", ".hypothesis", "*.egg-info")


def load_mutants(root: Path) -> list[dict]:
    out = []
    for path in sorted((root / "shimmy_sym").rglob("mutants.toml")):
        data = tomllib.loads(path.read_text())
        for i, m in enumerate(data.get("mutant", [])):
            orig, repl = m["original"], m["replacement"]
            if isinstance(orig, str):
                orig, repl = [orig], [repl]
            if len(orig) != len(repl):
                raise SystemExit(f"{path}: mutant {i}: original and replacement lists differ in length")
            out.append(dict(list=str(path.relative_to(root)), file=m["file"], description=m["description"],
                            pairs=list(zip(orig, repl)), hints=m.get("hints", []),
                            regenerate=m.get("regenerate", [])))
            for r in out[-1]["regenerate"]:
                if not re.fullmatch(r"kernel:[a-z0-9_]+", r):
                    raise SystemExit(f"{path}: mutant {i}: regenerate {r!r}: allowed is 'kernel:<model key>'")
    return out


#: rewrites one model's kernel C in the copy from the (mutated) template, keeping the committed header lines;
#: the same call as tests/test_kernel.py::test_generated_kernel_is_fresh and shimmy_sym.symbolic.generate
REGENERATE_KERNEL = """
import sys
from shimmy_sym.numeric.loader import load_function
from shimmy_sym.numeric.registry import load_metadata, model_dir
from shimmy_sym.symbolic.kernel import kernel_source
key = sys.argv[1]
meta = load_metadata(key)
path = model_dir(key) / meta["kernel_c_source"]
head = "".join(line for line in path.read_text().splitlines(keepends=True) if line.startswith("//"))
path.write_text(head + kernel_source(load_function(key, "evaluator"), meta["kernel_name"]))
print(path)
"""


def regenerate(python: str, copy: Path, mutant: dict, timeout: float) -> tuple[list[Path], str | None]:
    """Rewrite the mutant's generated files in the copy; returns the files (to restore) and an error or None."""
    paths = []
    for r in mutant["regenerate"]:
        key = r.split(":", 1)[1]
        proc = subprocess.run([python, "-c", REGENERATE_KERNEL, key], cwd=copy, capture_output=True, text=True,
                              timeout=timeout, env=clean_env())
        if proc.returncode != 0:
            return paths, f"regenerate {r} failed: {(proc.stderr or proc.stdout).strip().splitlines()[-1:]}"
        paths.append(Path(proc.stdout.strip().splitlines()[-1]))
    return paths, None


def apply(copy: Path, mutant: dict) -> str | None:
    """Apply in the copy; return an error message (snippet not found / ambiguous) or None."""
    path = copy / mutant["file"]
    if not path.is_file():
        return f"file not found: {mutant['file']}"
    text = path.read_text()
    for orig, repl in mutant["pairs"]:
        n = text.count(orig)
        if n != 1:
            return f"snippet {'not found' if n == 0 else f'found {n} times'} in {mutant['file']}: {orig!r}"
        text = text.replace(orig, repl)
    path.write_text(text)
    return None


# the test id runs to " - " (pytest's separator before the message): parametrize ids may hold spaces
FAILED_RE = re.compile(r"^(?:FAILED|ERROR) (.+?)(?: - .*)?$", re.M)
#: tests that read source text, not behaviour: any edit of the right kind fails them, so they kill nothing.
#: Whole files (lint: unused names; layering: imports; docstrings; the mutants list reads the snippets) ...
SOURCE_TEXT_FILES = ("tests/test_lint.py", "tests/test_layering.py", "tests/test_docstrings.py",
                     "tests/test_mutants_list.py")
#: ... and single tests: generated files compared as text with what their generator writes now
SOURCE_TEXT_TESTS = ("tests/test_kernel.py::test_generated_kernel_is_fresh",
                     "tests/test_generated.py::test_regeneration_is_byte_identical",
                     "tests/test_generated.py::test_headers_and_manifest")


def ordered_test_files(copy: Path, hints: list[str]) -> list[str]:
    """Every test file of the quick tier but :data:`SOURCE_TEXT_FILES`, the hints first (pytest keeps the order
    of explicit files; given a folder after a file it would collect in folder order)."""
    files = sorted(str(p.relative_to(copy)) for p in (copy / "tests").glob("test_*.py")
                   if str(p.relative_to(copy)) not in SOURCE_TEXT_FILES)
    return [h for h in hints if h in files] + [f for f in files if f not in hints]


def clean_env() -> dict:
    """The environment without make's variables: under ``make mutants PY=... STAMP=`` MAKEFLAGS would pass the
    overrides on to the ``make -n`` that tests/test_readme.py runs in the copy."""
    return {k: v for k, v in os.environ.items() if k not in ("MAKEFLAGS", "MFLAGS", "MAKELEVEL", "MAKEOVERRIDES")}


def _pytest(python: str, copy: Path, files: list[str], timeout: float, deselect, stop_first: bool,
            junit: Path | None) -> tuple[int, str]:
    cmd = [python, "-m", "pytest", "-q", "-m", "not slow", *(["-x"] if stop_first else []), "-p", "no:cacheprovider",
           *([f"--junitxml={junit}"] if junit else []), *[f"--deselect={d}" for d in deselect], *files]
    try:
        proc = subprocess.run(cmd, cwd=copy, capture_output=True, text=True, timeout=timeout, env=clean_env())
        return proc.returncode, proc.stdout + proc.stderr
    except subprocess.TimeoutExpired as exc:
        return -1, f"timeout after {timeout:.0f} s\n{exc.stdout or ''}"


def run_quick_tier(python: str, copy: Path, hints: list[str], timeout: float, deselect=(), stop_first=True,
                   junit: Path | None = None) -> tuple[int, str, float]:
    """The quick tier in the copy without the source-text tests (the baseline and the mutant runs alike).

    A mutant run (``stop_first``) runs its hint files first on their own (collecting the whole tier costs tens
    of seconds per mutant), then, if they all pass, the rest of the tier: the same tests, stopped at the
    first failure."""
    files = ordered_test_files(copy, hints)
    deselect = [*deselect, *SOURCE_TEXT_TESTS]
    t0 = time.monotonic()
    first = [f for f in files if f in hints] if stop_first else []
    if first:
        rc, out = _pytest(python, copy, first, timeout, deselect, stop_first, junit)
        if rc not in (0, 5):                       # 5: no test collected (the hints' tests are all slow)
            return rc, out, time.monotonic() - t0
        files = [f for f in files if f not in first]
    rc, out = _pytest(python, copy, files, timeout, deselect, stop_first, junit)
    return rc, out, time.monotonic() - t0


def failed_test_time(junit: Path, test_id: str) -> float | None:
    """Seconds the failing test took (pytest's JUnit XML), None when it is not there."""
    try:
        tree = ET.parse(junit)
    except (OSError, ET.ParseError):
        return None
    path, *classes, name = test_id.split("::")
    classname = ".".join([path.removesuffix(".py").replace("/", "."), *classes])
    for case in tree.iter("testcase"):
        if (case.find("failure") is not None or case.find("error") is not None) and case.get("name") == name \
                and case.get("classname") == classname:
            return float(case.get("time", "nan"))
    return None


def _cell(text: str) -> str:
    """Text for a Markdown table cell (a description may hold ``|q_psi|``)."""
    return text.replace("|", "\\|")


def first_failure(output: str) -> str:
    m = FAILED_RE.search(output)
    if m:
        return m.group(1)
    for line in output.splitlines():
        if "error" in line.lower():
            return line.strip()[:160]
    return "(no test id: see output)"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--python", default=sys.executable, help="interpreter with the dev dependencies")
    ap.add_argument("--report", default=None, help="also write the report (Markdown) to this file")
    ap.add_argument("--only", nargs="*", default=None, help="run only mutants whose description contains one "
                                                           "of these substrings (development aid)")
    ap.add_argument("--skip-baseline", action="store_true", help="no baseline run of the unmutated copy "
                                                                  "(development aid, with --only)")
    ap.add_argument("--timeout", type=float, default=1200.0, help="seconds per mutant run")
    args = ap.parse_args(argv)
    # the quick tier runs inside the copy: a relative interpreter path (make's .venv/bin/python) must not
    # resolve against it
    args.python = shutil.which(args.python) or args.python
    args.python = str(Path(args.python).absolute())
    mutants = load_mutants(ROOT)
    if args.only:
        mutants = [m for m in mutants if any(s in m["description"] for s in args.only)]
    rows, bad = [], 0
    with tempfile.TemporaryDirectory(prefix="shimmy-mutants-") as tmp:
        copy = Path(tmp) / "repo"
        shutil.copytree(ROOT, copy, ignore=IGNORE, symlinks=True)
        print(f"{len(mutants)} mutants, copy in {copy}", flush=True)
        # baseline: the quick tier on the unmutated copy; tests failing there are reported and deselected
        # (a mutant is only counted as killed by a test that passes without it)
        rc, out, base_dt = (0, "", 0.0) if args.skip_baseline else \
            run_quick_tier(args.python, copy, [], args.timeout, stop_first=False)
        baseline_failures = sorted(set(FAILED_RE.findall(out)))
        summary = [line for line in out.splitlines() if " passed" in line or " failed" in line][-1:]
        print(f"baseline quick tier: {base_dt:.0f} s, {summary}; failing without mutation: {baseline_failures}",
              flush=True)
        if rc not in (0, 1):
            print(out[-3000:])
            return 1
        junit = Path(tmp) / "junit.xml"
        for i, m in enumerate(mutants, 1):
            target = copy / m["file"]
            saved = target.read_text() if target.is_file() else None
            err = apply(copy, m)
            if err:
                rows.append((m, "ERROR", err, 0.0, None))
                bad += 1
                print(f"[{i}/{len(mutants)}] ERROR {m['description']}: {err}", flush=True)
                continue
            generated = {}
            try:
                if m["regenerate"]:
                    # the committed texts first, so the copy is restored whatever regeneration does
                    for r in m["regenerate"]:
                        p = copy / "generated" / "c" / f"{r.split(':', 1)[1]}.kernel.c"
                        if p.is_file():
                            generated[p] = p.read_text()
                    written, err = regenerate(args.python, copy, m, args.timeout)
                    if not err and not {w.resolve() for w in written} <= {g.resolve() for g in generated}:
                        err = f"regenerate wrote files it was not asked for: {written}"
                    if err:
                        rows.append((m, "ERROR", err, 0.0, None))
                        bad += 1
                        print(f"[{i}/{len(mutants)}] ERROR {m['description']}: {err}", flush=True)
                        continue
                junit.unlink(missing_ok=True)
                rc, out, dt = run_quick_tier(args.python, copy, m["hints"], args.timeout, baseline_failures,
                                             junit=junit)
            finally:
                target.write_text(saved)
                for p, text in generated.items():
                    p.write_text(text)
            if rc == 0:
                rows.append((m, "SURVIVED", "quick tier passed", dt, None))
                bad += 1
            elif rc in (1, 2) or rc == -1:
                killer = first_failure(out)
                rows.append((m, "killed", killer, dt, failed_test_time(junit, killer)))
            else:
                rows.append((m, "ERROR", f"pytest exit status {rc}: {first_failure(out)}", dt, None))
                bad += 1
            t = "" if rows[-1][4] is None else f" ({rows[-1][4]:.1f} s)"
            print(f"[{i}/{len(mutants)}] {rows[-1][1]:8s} {dt:6.0f} s  {m['description']}  ->  {rows[-1][2]}{t}",
                  flush=True)
        # the killers must pass on the unmutated code
        killers = sorted({r[2] for r in rows if r[1] == "killed" and "::" in r[2]})
        clean_ok = True
        if killers:
            proc = subprocess.run([args.python, "-m", "pytest", "-q", "-p", "no:cacheprovider", *killers],
                                  cwd=copy, capture_output=True, text=True, timeout=args.timeout, env=clean_env())
            clean_ok = proc.returncode == 0
            if not clean_ok:
                bad += 1
                print("killing tests fail WITHOUT mutation:\n" + proc.stdout[-3000:], flush=True)
    lines = [f"baseline quick tier (unmutated copy): {base_dt:.0f} s, {' '.join(summary)}",
             f"failing without mutation (deselected for the mutants): {baseline_failures or 'none'}", "",
             ("left out of the runs (source text, not behaviour): "
              f"{', '.join(SOURCE_TEXT_FILES + SOURCE_TEXT_TESTS)}"), "",
             "| # | mutation (list) | result | killing behaviour test | test s | run s |",
             "|---|---|---|---|---|---|"]
    for i, (m, status, what, dt, test_dt) in enumerate(rows, 1):
        regen = f", regenerated {', '.join(m['regenerate'])}" if m["regenerate"] else ""
        lines.append(f"| {i} | {_cell(m['description'])} (`{m['file']}`{regen}) | {status} | `{_cell(what)}` | "
                     f"{'' if test_dt is None else f'{test_dt:.1f}'} | {dt:.0f} |")
    lines.append("")
    lines.append(f"killers pass on the unmutated code: {'yes' if clean_ok else 'NO'}")
    lines.append(f"{sum(r[1] == 'killed' for r in rows)} of {len(rows)} mutants killed")
    report = "\n".join(lines)
    print(report)
    if args.report:
        Path(args.report).write_text(report + "\n")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
