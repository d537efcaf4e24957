"""Mutation check: apply each deliberate mistake to a copy of the repository and run the quick tier on it.

The mutants live next to the code they mutate, in ``mutants.toml`` files inside the package folders
(``shimmy_sym/mutants.toml``, ``shimmy_sym/numeric/mutants.toml``, ...).  Each ``[[mutant]]`` has

* ``file``: path relative to the repository,
* ``original`` / ``replacement``: an exact snippet (or a list of snippets, applied together) that must occur
  exactly once in the file -- if the code was moved, the run fails with "snippet not found" and the entry
  has to be updated,
* ``description``,
* ``hints`` (optional): test files run first, so the likely killer fails early (``-x``).

For every mutant the runner copies nothing new: one temporary copy of the repository (without .git, .venv,
caches) is made once; the mutant is applied, ``python -m pytest -q -m "not slow" -x <hints> tests`` runs in
the copy (cwd = the copy, so the copy's package is the one imported), the file is restored.  A mutant is
killed when pytest fails; the first failing test id is reported.  At the end the killing tests are run on
the unmutated copy: they must pass there (otherwise the kill proves nothing).

Exit status 1 if a mutant survives, a snippet is missing or ambiguous, or a killer fails without mutation.

Usage: python tests/mutants/run_mutants.py [--python PY] [--report FILE] [--only SUBSTRING ...]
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
                            pairs=list(zip(orig, repl)), hints=m.get("hints", [])))
    return out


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
#: tests that read the mutants' snippets themselves: any applied mutation fails them, so they kill nothing
SNIPPET_TESTS = ("tests/test_mutants_list.py",)


def ordered_test_files(copy: Path, hints: list[str]) -> list[str]:
    """Every test file of the quick tier but :data:`SNIPPET_TESTS`, the hints first (pytest keeps the order of
    explicit files; given a folder after a file it would collect in folder order)."""
    files = sorted(str(p.relative_to(copy)) for p in (copy / "tests").glob("test_*.py")
                   if str(p.relative_to(copy)) not in SNIPPET_TESTS)
    return [h for h in hints if h in files] + [f for f in files if f not in hints]


def clean_env() -> dict:
    """The environment without make's variables: under ``make mutants PY=... STAMP=`` MAKEFLAGS would pass the
    overrides on to the ``make -n`` that tests/test_readme.py runs in the copy."""
    return {k: v for k, v in os.environ.items() if k not in ("MAKEFLAGS", "MFLAGS", "MAKELEVEL", "MAKEOVERRIDES")}


def run_quick_tier(python: str, copy: Path, hints: list[str], timeout: float, deselect=(), stop_first=True
                   ) -> tuple[int, str, float]:
    cmd = [python, "-m", "pytest", "-q", "-m", "not slow", *(["-x"] if stop_first else []), "-p", "no:cacheprovider",
           *[f"--deselect={d}" for d in deselect], *ordered_test_files(copy, hints)]
    t0 = time.monotonic()
    try:
        proc = subprocess.run(cmd, cwd=copy, capture_output=True, text=True, timeout=timeout, env=clean_env())
        return proc.returncode, proc.stdout + proc.stderr, time.monotonic() - t0
    except subprocess.TimeoutExpired as exc:
        return -1, f"timeout after {timeout:.0f} s\n{exc.stdout or ''}", time.monotonic() - t0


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
        rc, out, base_dt = run_quick_tier(args.python, copy, [], args.timeout, stop_first=False)
        baseline_failures = sorted(set(FAILED_RE.findall(out)))
        summary = [line for line in out.splitlines() if " passed" in line or " failed" in line][-1:]
        print(f"baseline quick tier: {base_dt:.0f} s, {summary}; failing without mutation: {baseline_failures}",
              flush=True)
        if rc not in (0, 1):
            print(out[-3000:])
            return 1
        for i, m in enumerate(mutants, 1):
            target = copy / m["file"]
            saved = target.read_text() if target.is_file() else None
            err = apply(copy, m)
            if err:
                rows.append((m, "ERROR", err, 0.0))
                bad += 1
                print(f"[{i}/{len(mutants)}] ERROR {m['description']}: {err}", flush=True)
                continue
            try:
                rc, out, dt = run_quick_tier(args.python, copy, m["hints"], args.timeout, baseline_failures)
            finally:
                target.write_text(saved)
            if rc == 0:
                rows.append((m, "SURVIVED", "quick tier passed", dt))
                bad += 1
            elif rc in (1, 2) or rc == -1:
                rows.append((m, "killed", first_failure(out), dt))
            else:
                rows.append((m, "ERROR", f"pytest exit status {rc}: {first_failure(out)}", dt))
                bad += 1
            print(f"[{i}/{len(mutants)}] {rows[-1][1]:8s} {dt:6.0f} s  {m['description']}  ->  {rows[-1][2]}",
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
             "| # | mutation (list) | result | first failing test | s |", "|---|---|---|---|---|"]
    for i, (m, status, what, dt) in enumerate(rows, 1):
        lines.append(f"| {i} | {m['description']} (`{m['file']}`) | {status} | `{what}` | {dt:.0f} |")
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
