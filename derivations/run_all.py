"""``make derive``: run every derivation script, write generated/ and its manifest.

Usage: ``python -m derivations.run_all --out generated``
"""
from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

from derivations import derive_models, derive_delay, derive_mechanism, check_trailing_wheel, check_rigid_wheel, check_yaw_lateral, check_energy, check_delay, check_nonlinear
from derivations._common import header, write_text
from derivations.errata import summary, write_checks_and_errata

CHECK_SCRIPTS = [check_trailing_wheel, check_rigid_wheel, check_yaw_lateral, check_energy, check_delay, check_nonlinear]


def run(out: Path) -> dict:
    """Derive every model, run every check (each table printed once, in order), write ``out``; the manifest.

    Parameters
    ----------
    out : Path
        Output folder (``generated`` for ``make derive``).

    Returns
    -------
    dict
        The manifest written to ``out/MANIFEST.json``; its ``"_checks"`` entry (not written) holds the check
        records ``[(script, title, checks), ...]``.
    """
    out.mkdir(parents=True, exist_ok=True)
    manifest = {"_header": header("derivations/run_all.py", "").strip(), "scripts": {}, "models": []}
    files = derive_models.main(out)
    manifest["scripts"]["derivations/derive_models.py"] = sorted(str(f.relative_to(out)) for f in files)
    manifest["models"] = [name if tyre is None else f"{name}-{tyre}" for name, tyre in derive_models.VARIANTS]
    files = derive_delay.main(out)
    manifest["scripts"]["derivations/derive_delay.py"] = sorted(str(f.relative_to(out)) for f in files)
    manifest["delay_models"] = list(derive_delay.KEYS)
    files = derive_mechanism.main(out)
    manifest["scripts"]["derivations/derive_mechanism.py"] = sorted(str(f.relative_to(out)) for f in files)
    results = []
    for script in CHECK_SCRIPTS:
        title, checks = script.main()
        results.append((script.SCRIPT, title, checks))
    files = write_checks_and_errata(out, results)
    for script, _, _ in results:
        manifest["scripts"][script] = sorted(str(f.relative_to(out)) for f in files)
    write_text(out / "MANIFEST.json", json.dumps(manifest, indent=1, sort_keys=True) + "\n")
    return {**manifest, "_checks": results}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", type=Path, default=Path("generated"))
    args = parser.parse_args(argv)
    t0 = time.perf_counter()
    results = run(args.out)["_checks"]
    print(f"make derive: wrote {args.out}/ in {time.perf_counter() - t0:.1f} s")
    print(summary(results, f"{args.out.as_posix().rstrip('/')}/ERRATA.md"))


if __name__ == "__main__":
    main()
