"""Every code block of every docs/*.md page runs as written.

* every ```python block runs on its own as a script (``python block.py`` in a fresh process, ``__name__ ==
  "__main__"``), as a reader pastes it into a file: it has its own imports and needs no earlier block, and a
  ``dask.distributed`` cluster needs its ``if __name__ == "__main__":`` guard (issue 29);
* ```sh blocks: every command that calls ``shimmy`` (or ``.venv/bin/shimmy``) runs through the CLI's
  :func:`shimmy_sym.cli.main` in a temporary folder (``examples/`` linked into it) and must succeed;
* a block that cannot run (a cluster address, the set-up commands) carries a visible ``<!-- no-run: why -->``
  comment on the line before it; those are listed as skipped tests with their reason. An ```sh block with a
  command other than ``shimmy`` and no marker fails, so nothing is silently left out.

```text`` (and other) blocks are output or formats, not code.
"""
import re
import shlex
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
DOCS = sorted((ROOT / "docs").glob("*.md"))
BLOCK = re.compile(r"(?:<!--\s*no-run:?(?P<reason>[^>]*?)\s*-->[ \t]*\n)?^```(?P<lang>[\w-]*)[^\n]*\n(?P<code>.*?)^```",
                   re.S | re.M)
SHIMMY = ("shimmy", ".venv/bin/shimmy")


def page_blocks(path: Path):
    """``[(lang, code, no_run_reason or None)]`` of one page, in order."""
    return [(m["lang"], m["code"], None if m["reason"] is None else (m["reason"].strip() or "marked no-run"))
            for m in BLOCK.finditer(path.read_text())]


def _commands(code: str):
    lines, current = [], ""
    for raw in code.splitlines():
        line = raw.split("  #")[0].rstrip()
        if line.endswith("\\"):
            current += line[:-1] + " "
            continue
        current += line
        if current.strip():
            lines.append(current.strip())
        current = ""
    return lines


def _cases():
    python, shell, skipped = [], [], []
    for path in DOCS:
        name = path.relative_to(ROOT).as_posix()
        for i, (lang, code, reason) in enumerate(page_blocks(path)):
            if lang not in ("python", "sh", "bash", "console", "shell"):
                continue
            if reason is not None:
                skipped.append((name, i, reason))
            elif lang == "python":
                python.append((name, i))
            else:
                shell += [(name, i, line) for line in _commands(code)]
    return python, shell, skipped


PYTHON_BLOCKS, SHELL_COMMANDS, SKIPPED = _cases()
PYTHON_PAGES = sorted({page for page, _ in PYTHON_BLOCKS})


@pytest.fixture
def workdir(tmp_path, monkeypatch):
    (tmp_path / "examples").symlink_to(ROOT / "examples")
    monkeypatch.chdir(tmp_path)
    import matplotlib
    matplotlib.use("Agg")
    return tmp_path


def test_the_pages_have_code_to_run():
    assert PYTHON_PAGES and SHELL_COMMANDS
    assert "docs/nonlinear.md" in PYTHON_PAGES and "docs/tyre_memory.md" in PYTHON_PAGES


@pytest.mark.slow
@pytest.mark.parametrize("page, index", PYTHON_BLOCKS)
def test_python_block_runs_as_a_script(page, index, workdir):
    import os
    import subprocess
    import sys
    code = page_blocks(ROOT / page)[index][1]
    script = workdir / f"{Path(page).stem}_{index}.py"
    script.write_text(code)
    env = {**os.environ, "MPLBACKEND": "Agg", "PYTHONPATH": os.pathsep.join(
        [str(ROOT)] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p])}
    r = subprocess.run([sys.executable, script.name], cwd=workdir, capture_output=True, text=True, env=env,
                       timeout=1800)
    assert r.returncode == 0, f"{page} block {index} fails as a script:\n{r.stderr[-3000:]}"


@pytest.mark.slow
@pytest.mark.parametrize("page, index, line", SHELL_COMMANDS)
def test_shell_commands_run_through_the_cli(page, index, line, workdir, capsys):
    from shimmy_sym.cli import main
    argv = shlex.split(line)
    assert argv[0] in SHIMMY, (f"{page}[{index}]: {line!r} is not a shimmy command; mark the block "
                               "<!-- no-run: reason --> if it cannot run here")
    try:
        code = main(argv[1:])
    except SystemExit as exc:
        code = exc.code
    captured = capsys.readouterr()
    assert code == 0, f"{page}[{index}]: {line}\n{captured.err}"
    if "-o" in argv:
        assert (workdir / argv[argv.index("-o") + 1]).stat().st_size > 0


@pytest.mark.parametrize("page, index, reason", SKIPPED or [pytest.param(None, None, None, marks=pytest.mark.skip(
    reason="no block is marked no-run"))])
def test_blocks_marked_no_run_are_listed(page, index, reason):
    pytest.skip(f"{page} block {index} not run (<!-- no-run -->): {reason}")


def test_block_parser_sees_markers_and_continuations(tmp_path):
    page = tmp_path / "p.md"
    page.write_text("text\n<!-- no-run: cluster -->\n```sh\nssh host\n```\n\n```sh\nshimmy latex a \\\n"
                    "  -o x.tex  # note\n```\n```python\nx = 1\n```\n")
    blocks = page_blocks(page)
    assert [(b[0], b[2]) for b in blocks] == [("sh", "cluster"), ("sh", None), ("python", None)]
    assert _commands(blocks[1][1]) == ["shimmy latex a    -o x.tex"]
