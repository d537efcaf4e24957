"""Generated evaluators: freshness, headers, no sympy at import, compiled path equals the casadi VM."""
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
GEN = ROOT / "generated"


@pytest.mark.slow
def test_regeneration_is_byte_identical(tmp_path):
    env = dict(os.environ, PYTHONHASHSEED="7")  # a different seed from the Makefile's: output must not depend on it
    subprocess.run([sys.executable, "-m", "derivations.run_all", "--out", str(tmp_path)], cwd=ROOT, env=env,
                   check=True, capture_output=True)
    fresh = sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*") if p.is_file())
    committed = sorted(p.relative_to(GEN) for p in GEN.rglob("*") if p.is_file())
    assert fresh == committed
    for rel in fresh:
        if str(rel) == "MANIFEST.json":
            continue
        assert (tmp_path / rel).read_bytes() == (GEN / rel).read_bytes(), f"{rel} is stale: run make derive"
    # the manifest's input digests are make derive's cache key (any source edit changes them), not an output:
    # everything else in it - the file lists and every output's SHA-256 - must be current
    manifest = {k: v for k, v in json.loads((tmp_path / "MANIFEST.json").read_text()).items() if k != "inputs"}
    committed_manifest = json.loads((GEN / "MANIFEST.json").read_text())
    assert set(committed_manifest.get("inputs", {})) == set(json.loads((tmp_path / "MANIFEST.json").read_text())["inputs"])
    assert manifest == {k: v for k, v in committed_manifest.items() if k != "inputs"}, "MANIFEST.json is stale"


def test_headers_and_manifest():
    manifest = json.loads((GEN / "MANIFEST.json").read_text())
    listed = {f for files in manifest["scripts"].values() for f in files}
    on_disk = {str(p.relative_to(GEN)) for p in GEN.rglob("*") if p.is_file()} - {"MANIFEST.json"}
    assert listed == on_disk
    # every output's SHA-256 is recorded (make derive's unchanged-inputs test compares them)
    import hashlib
    assert manifest["outputs"] == {rel: hashlib.sha256((GEN / rel).read_bytes()).hexdigest() for rel in on_disk}
    for rel in on_disk:
        text = (GEN / rel).read_text()
        assert "DO NOT EDIT" in text[:400], rel
        assert "sympy" in text[:400] and "casadi" in text[:400], rel


def test_numeric_side_never_imports_sympy():
    code = ("import sys, shimmy_sym as ss, numpy as np\n"
            "m = ss.model('yaw_lateral'); m.is_stable(V=np.linspace(0.1, 20, 50), c_y=2.0)\n"
            "ss.model('trailing_wheel').eigenvalues(V=2.0); ss.model('rigid_wheel').hurwitz(I_star=1, m_B=1, e=0.1, V=1, c_y=1)\n"
            "m.latex('H4')\n"
            "assert 'sympy' not in sys.modules, 'sympy was imported'\n")
    subprocess.run([sys.executable, "-c", code], check=True, cwd=ROOT)


def test_compiled_equals_vm(tmp_path, monkeypatch):
    from shimmy_sym.numeric.loader import Evaluator, _compiler
    if _compiler() is None:
        pytest.skip("no C compiler")
    monkeypatch.setenv("SHIMMY_SYM_CACHE", str(tmp_path))
    vm = Evaluator("yaw_lateral", compiled=False)
    cc = Evaluator("yaw_lateral", compiled=True)
    assert cc.compiled and not vm.compiled
    assert list(tmp_path.glob("*.so")), "compiled library not in the cache folder"
    rng = np.random.default_rng(1)
    cols = [np.ascontiguousarray(rng.uniform(0.1, 2.0, 3000)) for _ in range(vm.n_inputs)]
    for x, y in zip(vm(cols), cc(cols)):
        np.testing.assert_allclose(x, y, rtol=1e-13, atol=0)
    # the tracer's single-point boundary function (values and gradients)
    from shimmy_sym.numeric.loader import BoundaryEvaluator
    bvm = BoundaryEvaluator("yaw_lateral", compiled=False)
    bcc = BoundaryEvaluator("yaw_lateral", compiled=True)
    assert bcc.compiled and not bvm.compiled
    for ev in (bvm, bcc):
        ev.point[:] = [c[0] for c in cols]
        ev()
    for name in ("coefficients", "g", "dg", "scale"):
        np.testing.assert_allclose(getattr(bvm, name), getattr(bcc, name), rtol=1e-13, atol=0)


def test_latex_strings():
    import shimmy_sym as ss
    m = ss.model("trailing_wheel")
    assert "a_{1} a_{2}" in m.latex("H2") and "a_{0} a_{3}" in m.latex("H2")  # (6.16)
    assert r"\underline{\sigma}" in m.latex("a0")
    with pytest.raises(ValueError, match="no LaTeX entry 'H7'"):
        m.latex("H7")
    assert (GEN / "latex" / "yaw_lateral.tex").read_text().count("H_{4}") >= 1
