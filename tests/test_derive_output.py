"""What ``make derive`` prints: each check table once, in order, and a closing summary; no title or help text
points to files outside the repository."""
import re
import types
from pathlib import Path

import pytest

from derivations import errata, run_all
from derivations._common import Check, write_text

ROOT = Path(__file__).resolve().parent.parent


def _fake_script(name, title, oks):
    checks = [Check(f"({name}.{i})", ok, "note") for i, ok in enumerate(oks)]
    return types.SimpleNamespace(SCRIPT=f"derivations/{name}.py", main=lambda: (title, checks))


def test_summary_counts_the_check_records():
    results = [("a.py", "A", [Check("1", True), Check("2", False)]), ("b.py", "B", [Check("3", True)])]
    assert errata.summary(results) == "3 checks: 2 agree, 1 erratum \u2014 see generated/ERRATA.md"
    results.append(("c.py", "C", [Check("4", False)]))
    assert errata.summary(results, "out/ERRATA.md") == "4 checks: 2 agree, 2 errata \u2014 see out/ERRATA.md"


def test_derive_prints_each_table_once_in_order_then_the_summary(tmp_path, monkeypatch, capsys):
    scripts = [_fake_script("first", "Table one", [True, True]), _fake_script("second", "Table two", [False]),
               _fake_script("third", "Table three", [True])]
    monkeypatch.setattr(run_all, "CHECK_SCRIPTS", scripts)
    for mod in (run_all.derive_models, run_all.derive_delay, run_all.derive_mechanism):
        monkeypatch.setattr(mod, "main", lambda out: [])
    run_all.main(["--out", str(tmp_path)])
    out = capsys.readouterr().out
    titles = re.findall(r"^### (.*)$", out, flags=re.M)
    assert titles == ["Table one", "Table two", "Table three"]
    last = out.rstrip().splitlines()[-1]
    assert last == f"4 checks: 3 agree, 1 erratum \u2014 see {tmp_path.as_posix()}/ERRATA.md"
    assert (tmp_path / "CHECKS.md").read_text().count("### Table two") == 1


@pytest.mark.slow
@pytest.mark.parametrize("name", ["check_delay", "check_nonlinear", "check_trailing_wheel", "check_rigid_wheel",
                                  "check_yaw_lateral", "check_energy"])
def test_check_scripts_return_their_table_without_printing(name, capsys):
    """run_all prints the tables (through errata.write_checks_and_errata); a check's main() only returns them."""
    import importlib
    script = importlib.import_module(f"derivations.{name}")
    title, checks = script.main()
    assert title and checks
    assert capsys.readouterr().out == ""


def test_generated_checks_have_every_table_once_and_no_outside_files():
    text = (ROOT / "generated" / "CHECKS.md").read_text()
    titles = re.findall(r"^### (.*)$", text, flags=re.M)
    assert len(titles) == len(set(titles)) == len(run_all.CHECK_SCRIPTS)
    assert "notes/" not in text and "shared/" not in text


OUTSIDE = re.compile(r"(?<![\w/])(?:\.\./)?(?:shared/)?notes/tyre-models|\bnotes \d\b|\bshared/notes")


def test_no_title_doc_or_help_cites_a_file_the_user_does_not_have(capsys):
    from shimmy_sym.cli import main
    files = sorted((ROOT / "derivations").glob("*.py")) + sorted((ROOT / "docs").glob("*.md")) + \
        [ROOT / "shimmy_sym" / "cli.py"]
    found = [f"{f.relative_to(ROOT)}: {m.group(0)}" for f in files for m in OUTSIDE.finditer(f.read_text())]
    for command in ("chart", "boundary", "energy", "latex", "limit-cycles", "simulate"):
        with pytest.raises(SystemExit):
            main([command, "--help"])
        found += [f"shimmy {command} --help: {m.group(0)}" for m in OUTSIDE.finditer(capsys.readouterr().out)]
    assert not found, found


def _counting_scripts(monkeypatch, calls):
    """The real derivation/check modules' names (so their inputs are digested), with mains that write one file."""
    def fake_main(mod):
        def main(out):
            calls.append(mod.SCRIPT)
            return [write_text(out / f"{mod.__name__.split('.')[-1]}.txt", f"from {mod.SCRIPT}\n")]
        return main
    for mod in run_all.DERIVE_SCRIPTS:
        monkeypatch.setattr(mod, "main", fake_main(mod))
    checks = []
    for mod in run_all.CHECK_SCRIPTS:
        def check(mod=mod):
            calls.append(mod.SCRIPT)
            return mod.SCRIPT, [Check(f"({mod.SCRIPT})", True, "note")]
        checks.append(types.SimpleNamespace(SCRIPT=mod.SCRIPT, __name__=mod.__name__, main=check))
    monkeypatch.setattr(run_all, "CHECK_SCRIPTS", checks)


def test_unchanged_rerun_does_nothing_and_rewrites_nothing(tmp_path, monkeypatch, capsys):
    calls = []
    _counting_scripts(monkeypatch, calls)
    run_all.main(["--out", str(tmp_path)])
    assert len(calls) == len(run_all.DERIVE_SCRIPTS) + len(run_all.CHECK_SCRIPTS)
    first = capsys.readouterr().out
    stamps = {p: p.stat().st_mtime_ns for p in tmp_path.rglob("*")}
    calls.clear()
    run_all.main(["--out", str(tmp_path)])
    out = capsys.readouterr().out
    assert calls == []
    assert "is up to date" in out
    assert {p: p.stat().st_mtime_ns for p in tmp_path.rglob("*")} == stamps
    # the same tables and summary as the run that computed them
    assert re.findall(r"^### .*$", out, flags=re.M) == re.findall(r"^### .*$", first, flags=re.M)
    assert out.rstrip().splitlines()[-1] == first.rstrip().splitlines()[-1]


def test_a_damaged_output_or_changed_input_reruns_only_what_it_concerns(tmp_path, monkeypatch, capsys):
    calls = []
    _counting_scripts(monkeypatch, calls)
    run_all.main(["--out", str(tmp_path)])
    calls.clear()
    (tmp_path / "derive_delay.txt").write_text("edited by hand\n")
    run_all.main(["--out", str(tmp_path)])
    # only the delay derivation runs again: a hand-edited output changes no input, so the checks stay current
    assert calls == ["derivations/derive_delay.py"]
    assert (tmp_path / "derive_delay.txt").read_text() == "from derivations/derive_delay.py\n"
    calls.clear()
    real = run_all.inputs_digest
    monkeypatch.setattr(run_all, "inputs_digest",
                        lambda names, extra="": real(names, extra) + ("*" if "derivations.derive_models" in names else ""))
    run_all.main(["--out", str(tmp_path)])
    assert calls[0] == "derivations/derive_models.py" and "derivations/derive_delay.py" not in calls
    assert set(calls[1:]) == {s.SCRIPT for s in run_all.CHECK_SCRIPTS}   # the checks depend on the derivations
    calls.clear()
    run_all.main(["--out", str(tmp_path), "--force"])
    assert len(calls) == len(run_all.DERIVE_SCRIPTS) + len(run_all.CHECK_SCRIPTS)
    capsys.readouterr()


def test_import_closure_follows_imports_inside_functions():
    from derivations._inputs import import_closure
    closure = import_closure("derivations.derive_delay")
    assert "shimmy_sym/symbolic/delay.py" in closure and "derivations/_common.py" in closure
    assert "book/checks.py" in closure                      # imported by derivations/_common.py
    # shimmy_sym/__init__.py imports shimmy_sym.sweeps only inside __getattr__
    assert "shimmy_sym/sweeps.py" in closure


def test_write_text_leaves_identical_files_alone(tmp_path):
    path = tmp_path / "a" / "f.txt"
    write_text(path, "x\n")
    stat = path.stat()
    write_text(path, "x\n")
    assert path.stat().st_mtime_ns == stat.st_mtime_ns and path.stat().st_ino == stat.st_ino
    write_text(path, "y\n")
    assert path.read_text() == "y\n" and sorted(p.name for p in path.parent.iterdir()) == ["f.txt"]
