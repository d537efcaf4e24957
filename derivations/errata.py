"""Write generated/CHECKS.md (all comparison tables) and generated/ERRATA.md (the disagreements)."""
from __future__ import annotations

from pathlib import Path

from derivations._common import header, print_table, write_text

SCRIPT = "derivations/run_all.py"


def summary(results, errata_path="generated/ERRATA.md") -> str:
    """The closing line of ``make derive``, counted from the check records.

    Parameters
    ----------
    results : list of (script, title, checks)
        As passed to :func:`write_checks_and_errata`.
    errata_path : str
        Where the errata were written (named in the line).

    Returns
    -------
    str
        E.g. ``"142 checks: 137 agree, 5 errata - see generated/ERRATA.md"``.
    """
    checks = [c for _, _, cs in results for c in cs]
    return summary_line(len(checks), sum(1 for c in checks if not c.ok), errata_path)


def summary_line(n_checks: int, n_errata: int, errata_path="generated/ERRATA.md") -> str:
    """:func:`summary` from the counts (as kept in MANIFEST.json when the checks were not re-run).

    Parameters
    ----------
    n_checks, n_errata : int
        Number of check records, and of those that disagree with the print.
    errata_path : str
        Where the errata were written.
    """
    noun = "erratum" if n_errata == 1 else "errata"
    return f"{n_checks} checks: {n_checks - n_errata} agree, {n_errata} {noun} \u2014 see {errata_path}"


def write_checks_and_errata(out: Path, results) -> list[Path]:
    """Write CHECKS.md and ERRATA.md; print each table once, in the order of ``results``.

    Parameters
    ----------
    out : Path
        The generated/ folder.
    results : list of (script, title, checks)
        One entry per check script, in the order the tables are printed and written.

    Returns
    -------
    list of Path
        CHECKS.md and ERRATA.md.
    """
    tables = [header(SCRIPT, "<!--").replace("\n", " -->\n")]
    tables.append("# Derived vs printed\n\nEvery check compares a result derived by the pipeline with the "
                  "formula printed in the book (OCR seed).\n\n")
    errata = [header(SCRIPT, "<!--").replace("\n", " -->\n"),
              "# Errata: where the derivation and the print disagree\n\n"
              "Each entry gives the printed form, the derived form and the evidence that decides. "
              "A disagreement is a finding: the derivation is never adjusted toward the print.\n\n"]
    n_err = 0
    for script, title, checks in results:
        tables.append(print_table(title, checks) + "\n")
        for c in checks:
            if not c.ok:
                n_err += 1
                errata.append(f"## {c.equation} ({script})\n\n- note: {c.note}\n"
                              f"- printed: `{c.printed}`\n- derived: `{c.derived}`\n"
                              f"- evidence: {c.evidence or 'no published number depends on it'}\n\n")
    if n_err == 0:
        errata.append("No disagreement of a formula found.\n\n")
    # the disagreements with the print that the figures show (not formulas): the one record of each
    from book.findings import BEGIN, END, markdown
    errata.append("## Findings of the figures (book/findings.py)\n\n"
                  "Statements of the text that the models reproduce only under a condition or not at all, and new "
                  "results, each with its condition and evidence (the same records as README.md and the gallery):"
                  f"\n\n{BEGIN}\n{markdown()}{END}\n")
    return [write_text(out / "CHECKS.md", "".join(tables)), write_text(out / "ERRATA.md", "".join(errata))]
