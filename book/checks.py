"""The one check record: a statement of the text (an equation, a number it quotes) against what the
derivation or the model gives.

Used by the derivation scripts (``make derive``: ``generated/CHECKS.md``, ``generated/ERRATA.md``;
re-exported by ``derivations/_common.py``) and by the figures (``make figures``: the gallery's tables).
"""
from __future__ import annotations

from dataclasses import dataclass, field

__all__ = ["Check", "quote"]


@dataclass
class Check:
    """One comparison of the text with the derivation or the model.

    A derivation builds it as ``Check(equation, ok, note, printed=..., derived=...)``; a figure with
    :func:`quote` (the text's statement first, then the model's value).

    Attributes
    ----------
    equation : str
        What is checked: an equation number such as ``"(6.13)"`` or a quantity such as
        ``"Table 6.1 boundary speed"``.
    ok : bool
        Agreement (symbolic equality; within the printed precision for a number).
    note : str
        Tolerance, method or evidence in brief.
    printed : str
        What the text prints or says.
    derived : str
        What the derivation or the model gives.
    evidence : str
        When derivation and print disagree: the published number that decides (``ERRATA.md``).
    extra : dict
        Further data of the check.
    known_disagreement : bool
        A reported finding: the model does not reproduce the text's statement (not a failure).
    """

    equation: str
    ok: bool
    note: str = ""
    printed: str = ""
    derived: str = ""
    evidence: str = ""
    extra: dict = field(default_factory=dict)
    known_disagreement: bool = False


def quote(what: str, text: str, computed, ok: bool, note: str = "", known_disagreement: bool = False) -> Check:
    """The check of a statement or number the text quotes against the value computed from the model.

    Parameters
    ----------
    what : str
        The quantity checked (:attr:`Check.equation`).
    text : str
        What the text says (:attr:`Check.printed`).
    computed : str
        What the model gives (:attr:`Check.derived`).
    ok : bool
        Agreement within the printed precision.
    note : str
        Tolerance or evidence.
    known_disagreement : bool
        A reported finding: the model does not reproduce the text's statement.

    Returns
    -------
    Check
    """
    return Check(what, ok, note, printed=text, derived=computed, known_disagreement=known_disagreement)
