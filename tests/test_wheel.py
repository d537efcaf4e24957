"""The wheel works anywhere: build it, install it into a fresh virtualenv, run the smoke script outside the repository."""
from __future__ import annotations

import os
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.slow
def test_wheel_installs_and_runs_outside_the_repository(tmp_path):
    dist = tmp_path / "dist"
    subprocess.run([sys.executable, "-m", "pip", "wheel", str(ROOT), "--no-deps", "-q", "-w", str(dist)],
                   check=True, cwd=tmp_path)
    wheel, = dist.glob("shimmy_sym-*.whl")
    names = zipfile.ZipFile(wheel).namelist()
    manifest = (ROOT / "generated" / "MANIFEST.json").read_text()
    assert "shimmy_sym/_generated/MANIFEST.json" in names
    assert zipfile.ZipFile(wheel).read("shimmy_sym/_generated/MANIFEST.json").decode() == manifest
    generated = sorted(str(p.relative_to(ROOT / "generated")) for p in (ROOT / "generated").rglob("*") if p.is_file())
    packaged = sorted(n[len("shimmy_sym/_generated/"):] for n in names if n.startswith("shimmy_sym/_generated/"))
    assert packaged == generated
    assert not [n for n in names if n.startswith(("book/", "derivations/", "tests/"))]
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    subprocess.run([str(venv / "bin" / "python"), "-m", "pip", "install", "-q", str(wheel)], check=True)
    work = tmp_path / "elsewhere"
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "SHIMMY_SYM_GENERATED")}
    env.update(SHIMMY_SYM_CACHE=str(tmp_path / "cache"), MPLBACKEND="Agg")
    done = subprocess.run([str(venv / "bin" / "python"), str(ROOT / "tests" / "smoke" / "wheel_smoke.py")],
                          cwd=work, env=env, capture_output=True, text=True, timeout=900)
    print(done.stdout)
    assert done.returncode == 0, done.stderr[-3000:]
    assert "wheel smoke test: OK" in done.stdout
    assert (work / "chart.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
