"""``make derive``: run every derivation script, write generated/ and its manifest.

Usage: ``python -m derivations.run_all --out generated [--force]``

A re-run with unchanged inputs does nothing: each derivation's inputs (its import closure inside the
repository and the sympy/casadi versions, :mod:`derivations._inputs`) are digested into ``MANIFEST.json``
beside the SHA-256 of every output; a derivation whose digest and outputs are unchanged is skipped, and a
file whose text is unchanged is never rewritten.
"""
from __future__ import annotations

import argparse
import json
import re
import time
from pathlib import Path

from derivations import derive_models, derive_delay, derive_mechanism, check_trailing_wheel, check_rigid_wheel, check_yaw_lateral, check_energy, check_delay, check_nonlinear
from derivations._common import header, write_text
from derivations._inputs import file_digest, inputs_digest
from derivations.errata import summary, summary_line, write_checks_and_errata

DERIVE_SCRIPTS = [derive_models, derive_delay, derive_mechanism]
CHECK_SCRIPTS = [check_trailing_wheel, check_rigid_wheel, check_yaw_lateral, check_energy, check_delay, check_nonlinear]
#: the manifest's input entry of the checks (CHECKS.md, ERRATA.md are written for all check scripts at once)
CHECKS_ENTRY = "derivations/check_*.py"


def _digest(scripts, extra: str = "") -> str | None:
    """Input digest of ``scripts`` (modules), or None when one is not a module of the repository (never skipped)."""
    names = [getattr(s, "__name__", None) for s in scripts]
    if not all(isinstance(n, str) and n.startswith("derivations.") for n in names):
        return None
    return inputs_digest(names, extra)


def _unchanged(old: dict, out: Path, entry: str, digest: str | None, files=None) -> bool:
    """Whether ``entry``'s outputs in ``out`` (``files``, else its manifest list) are what its unchanged inputs
    produced last time."""
    files = old.get("scripts", {}).get(entry) if files is None else files
    if digest is None or old.get("inputs", {}).get(entry) != digest or not files:
        return False
    recorded = old.get("outputs", {})
    return all((out / rel).is_file() and recorded.get(rel) == file_digest(out / rel) for rel in files)


def _read_manifest(out: Path) -> dict:
    try:
        return json.loads((out / "MANIFEST.json").read_text())
    except (OSError, ValueError):
        return {}


def run(out: Path, force: bool = False) -> dict:
    """Derive every model, run every check (each table printed once, in order), write ``out``; the manifest.

    Parameters
    ----------
    out : Path
        Output folder (``generated`` for ``make derive``).
    force : bool
        Run every derivation even where its inputs are unchanged.

    Returns
    -------
    dict
        The manifest written to ``out/MANIFEST.json``; its ``"_checks"`` entry (not written) holds the check
        records ``[(script, title, checks), ...]``, or None when the checks were unchanged and not re-run;
        ``"_skipped"`` lists the derivations that were skipped.
    """
    out.mkdir(parents=True, exist_ok=True)
    old = {} if force else _read_manifest(out)
    manifest = {"_header": header("derivations/run_all.py", "").strip(), "scripts": {}, "inputs": {}, "outputs": {},
                "models": [name if tyre is None else f"{name}-{tyre}" for name, tyre in derive_models.VARIANTS],
                "delay_models": list(derive_delay.KEYS)}
    skipped = []
    for script in DERIVE_SCRIPTS:
        digest = _digest([script])
        if _unchanged(old, out, script.SCRIPT, digest):
            files = list(old["scripts"][script.SCRIPT])
            skipped.append(script.SCRIPT)
        else:
            files = sorted(str(f.relative_to(out)) for f in script.main(out))
        manifest["scripts"][script.SCRIPT] = files
        manifest["inputs"][script.SCRIPT] = digest
    # the checks may read what the derivations wrote: their digest includes the derivations'
    derived = "\n".join(str(manifest["inputs"][s.SCRIPT]) for s in DERIVE_SCRIPTS)
    digest = _digest(CHECK_SCRIPTS, derived) if None not in manifest["inputs"].values() else None
    results = None
    files = old.get("scripts", {}).get(CHECK_SCRIPTS[0].SCRIPT) if old else None
    if "checks" in old and all(old["scripts"].get(s.SCRIPT) == files for s in CHECK_SCRIPTS) \
            and _unchanged(old, out, CHECKS_ENTRY, digest, files):
        files = list(files)
        manifest["checks"] = old["checks"]
        skipped.append(CHECKS_ENTRY)
        print(_tables(out / "CHECKS.md"))
    else:
        results = []
        for script in CHECK_SCRIPTS:
            title, checks = script.main()
            results.append((script.SCRIPT, title, checks))
        files = sorted(str(f.relative_to(out)) for f in write_checks_and_errata(out, results))
        all_checks = [c for _, _, cs in results for c in cs]
        manifest["checks"] = {"count": len(all_checks), "errata": sum(1 for c in all_checks if not c.ok)}
    for script in CHECK_SCRIPTS:
        manifest["scripts"][script.SCRIPT] = files
    manifest["inputs"][CHECKS_ENTRY] = digest
    manifest["outputs"] = {rel: file_digest(out / rel) for files in manifest["scripts"].values() for rel in files}
    write_text(out / "MANIFEST.json", json.dumps(manifest, indent=1, sort_keys=True) + "\n")
    return {**manifest, "_checks": results, "_skipped": skipped}


def _tables(checks_md: Path) -> str:
    """The check tables of CHECKS.md as ``make derive`` printed them (from the first table on)."""
    text = checks_md.read_text()
    match = re.search(r"^### ", text, flags=re.M)
    return text[match.start():].rstrip("\n") + "\n" if match else ""


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", type=Path, default=Path("generated"))
    parser.add_argument("--force", action="store_true", help="run every derivation even if its inputs are unchanged")
    args = parser.parse_args(argv)
    t0 = time.perf_counter()
    result = run(args.out, force=args.force)
    errata_path = f"{args.out.as_posix().rstrip('/')}/ERRATA.md"
    skipped = result["_skipped"]
    n_all = len(DERIVE_SCRIPTS) + 1
    if len(skipped) == n_all:
        print(f"make derive: {args.out}/ is up to date (every derivation's inputs unchanged, digests in "
              f"MANIFEST.json; nothing rewritten) in {time.perf_counter() - t0:.1f} s")
    else:
        note = f" ({len(skipped)} of {n_all} unchanged, skipped: {', '.join(skipped)})" if skipped else ""
        print(f"make derive: wrote {args.out}/ in {time.perf_counter() - t0:.1f} s{note}")
    if result["_checks"] is None:
        print(summary_line(result["checks"]["count"], result["checks"]["errata"], errata_path))
    else:
        print(summary(result["_checks"], errata_path))


if __name__ == "__main__":
    main()
