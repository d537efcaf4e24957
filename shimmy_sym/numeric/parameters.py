"""Parameter specifications shared by the symbolic models and the numeric evaluators.

This module must not import sympy: the numeric side validates user input with it.

Each model parameter has a book symbol, a unit (``[-]`` for the non-dimensional
groups of (6.10) and (6.40)), a default (``None`` = required, the book gives no
fixed value) and an allowed domain.
"""
from __future__ import annotations

from dataclasses import dataclass

__all__ = ["ParameterSpec", "DOMAINS"]

#: allowed domains and their human-readable ranges (used in error messages)
DOMAINS = {
    "real": "a finite real number",
    "positive": "> 0",
    "nonnegative": ">= 0",
}


@dataclass(frozen=True)
class ParameterSpec:
    """One model parameter.

    Parameters
    ----------
    name : str
        Public name, used as keyword argument (e.g. ``"sigma"``).
    latex : str
        Book symbol in LaTeX (e.g. ``r"\\underline{\\sigma}"``).
    description : str
        Meaning, with the book equation that defines it.
    unit : str
        Unit in brackets, ``"[-]"`` for non-dimensional groups.
    default : float or None
        Book default; ``None`` marks a parameter that must be given.
    domain : str
        One of :data:`DOMAINS`.
    """

    name: str
    latex: str
    description: str
    unit: str = "[-]"
    default: float | None = None
    domain: str = "real"

    def __post_init__(self):
        if self.domain not in DOMAINS:
            raise ValueError(f"unknown domain {self.domain!r} for parameter {self.name!r}")

    @property
    def allowed(self) -> str:
        """Human-readable allowed range, e.g. ``'> 0'``."""
        return DOMAINS[self.domain]
