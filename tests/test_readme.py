"""The commands of README.md's set-up and quick start, and the code of docs/user_guide.md, run as written."""
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def blocks(path, lang):
    return re.findall(rf"```{lang}\n(.*?)```", (ROOT / path).read_text(), flags=re.S)


def runnable_blocks(path, lang="python"):
    """The code blocks of a document, without those after a ``<!-- no-run -->`` line (e.g. a remote cluster)."""
    found = re.findall(rf"(<!-- no-run -->\s*\n)?```{lang}\n(.*?)```", (ROOT / path).read_text(), flags=re.S)
    return [code for marker, code in found if not marker]


def commands(path):
    out = []
    for block in blocks(path, "sh"):
        for line in block.splitlines():
            line = line.split("  #")[0].strip()
            if line:
                out.append(line)
    return out


@pytest.fixture
def workdir(tmp_path, monkeypatch):
    (tmp_path / "examples").symlink_to(ROOT / "examples")
    (tmp_path / "out").mkdir()                    # the quick start's `mkdir -p out`
    monkeypatch.chdir(tmp_path)
    import matplotlib
    matplotlib.use("Agg")
    return tmp_path


def test_readme_has_exactly_the_two_setup_commands():
    setup = blocks("README.md", "sh")[0]
    lines = [l.split("#")[0].strip() for l in setup.splitlines() if l.strip()]
    assert lines == ["make derive", "make test"]
    # both targets exist and bootstrap the virtualenv (dry run)
    dry = subprocess.run(["make", "-n", "-B", "derive", "test"], cwd=ROOT, capture_output=True, text=True)
    assert dry.returncode == 0, dry.stderr
    assert "-m venv" in dry.stdout and "pip install" in dry.stdout
    assert "derivations.run_all" in dry.stdout and "pytest" in dry.stdout
    # .ci/run calls the README's test command
    assert "make test" in (ROOT / ".ci" / "run").read_text()


@pytest.mark.parametrize("line", [c for c in commands("README.md") if c.startswith(".venv/bin/shimmy")])
def test_readme_cli_commands_run(line, workdir):
    args = shlex.split(line)[1:]
    r = subprocess.run([sys.executable, "-m", "shimmy_sym.cli", *args, "--quiet"], capture_output=True, text=True,
                       env={**os.environ, "MPLBACKEND": "Agg"})
    assert r.returncode == 0, r.stderr
    if "-o" in args:
        out = args[args.index("-o") + 1]
        assert out.startswith("out/"), "the quick start writes into out/ (ignored by git)"
        assert (workdir / out).stat().st_size > 0
    else:
        assert r.stdout.strip()


def test_quick_start_leaves_no_file_git_would_see():
    """Every output of the README goes to out/, which .gitignore covers (issue 29, item 10)."""
    outputs = [shlex.split(c)[shlex.split(c).index("-o") + 1] for c in commands("README.md")
               if c.startswith(".venv/bin/shimmy") and " -o " in c]
    outputs += re.findall(r'savefig\("([^"]+)"', "".join(blocks("README.md", "python")))
    assert outputs and all(o.startswith("out/") for o in outputs), outputs
    assert "out/" in (ROOT / ".gitignore").read_text().split()


@pytest.mark.parametrize("path, index", [("README.md", i) for i in range(len(blocks("README.md", "python")))] +
                         [("docs/user_guide.md", i) for i in range(len(blocks("docs/user_guide.md", "python")))] +
                         [("docs/user_models.md", i) for i in range(len(blocks("docs/user_models.md", "python")))] +
                         [("docs/sweeps.md", i) for i in range(len(runnable_blocks("docs/sweeps.md")))])
def test_python_blocks_run(path, index, workdir, capsys):
    code = (runnable_blocks if path == "docs/sweeps.md" else blocks)(path, "python")[index]
    exec(compile(code, f"{path}[{index}]", "exec"), {"__name__": "__readme__"})
    import matplotlib.pyplot as plt
    plt.close("all")


def test_quick_start_prints_table_6_1(workdir, capsys):
    code = blocks("README.md", "python")[0]
    exec(compile(code, "README quick start", "exec"), {"__name__": "__readme__"})
    out = capsys.readouterr().out
    speeds = [float(x) for x in re.findall(r"\d+\.\d+", out.splitlines()[-1])]
    assert [round(v, 2) for v in speeds] == [1.22, 4.43, 9.61, 28.46]


def test_ci_installs_pdflatex_only_where_missing_before_make_test():
    """.ci/run compiles the LaTeX exports too: texlive-latex-base is installed (quietly) before `make test`,
    guarded by `command -v pdflatex` and `command -v apt-get`."""
    text = (ROOT / ".ci" / "run").read_text()
    install = text.index("apt-get install")
    assert "texlive-latex-base" in text and install < text.index("make test")
    guard = text[:install]
    assert "command -v pdflatex" in guard and "command -v apt-get" in guard
    assert "-qq" in text[install - 200:install + 200]
    check = subprocess.run(["bash", "-n", str(ROOT / ".ci" / "run")], capture_output=True, text=True)
    assert check.returncode == 0, check.stderr
