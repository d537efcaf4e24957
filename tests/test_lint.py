"""No dead code of the kinds a linter proves: unused imports (F401), unused locals (F841), redefinitions (F811).

ruff is a dev dependency (pyproject.toml [dev]); book/ and examples/ are checked too.
"""
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def test_no_unused_imports_or_locals():
    try:
        import ruff  # noqa: F401
    except ImportError:
        if shutil.which("ruff") is None:
            pytest.skip("ruff is not installed (pip install -e '.[dev]' installs it)")
    done = subprocess.run([sys.executable, "-m", "ruff", "check", "--select", "F401,F841,F811", "--output-format",
                           "concise", "shimmy_sym", "book", "derivations", "benchmarks", "examples", "tests"],
                          cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
