"""What the figure modules share: the result record, the pyplot set-up, comparisons, and the one adapter
to the non-linear library's internals."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = ["FigureResult", "pyplot", "within", "crossings", "equivalent_h2"]


@dataclass
class FigureResult:
    """One reproduced figure.

    Attributes
    ----------
    number : str
        Book figure number, e.g. ``"6.7"``.
    title, caption : str
        Short title; the book's caption.
    figure : matplotlib.figure.Figure
    parameters : str
        The parameters used.
    chosen : str
        Values the text does not give, chosen here.
    checks : list of Check
        :class:`~book.checks.Check` records (made with :func:`~book.checks.quote`).
    notes : str
    """

    number: str
    title: str
    caption: str
    figure: object
    parameters: str
    chosen: str = ""
    checks: list = field(default_factory=list)
    notes: str = ""


def pyplot():
    """:mod:`matplotlib.pyplot` with the gallery's settings (Agg unless a backend is chosen, a fixed SVG hash
    salt so the SVG files are reproducible, font size 9).

    Returns
    -------
    module
        ``matplotlib.pyplot``.
    """
    import matplotlib
    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt
    plt.rcParams.update({"svg.hashsalt": "shimmy_sym", "font.size": 9})
    return plt


def within(value, target, rel=None, abs_=None) -> bool:
    """``value`` agrees with ``target`` to the relative tolerance ``rel``, or else the absolute ``abs_``.

    Parameters
    ----------
    value, target : float
    rel : float, optional
        Relative tolerance (used when given).
    abs_ : float, optional
        Absolute tolerance.

    Returns
    -------
    bool
    """
    if rel is not None:
        return bool(abs(value - target) <= rel * abs(target))
    return bool(abs(value - target) <= abs_)


def crossings(curves, name, value, kind="oscillatory"):
    """Sorted crossings of ``name = value`` by the traced boundaries of one kind.

    Parameters
    ----------
    curves : list of Boundary
    name : str
        Axis parameter held fixed.
    value : float
    kind : {"oscillatory", "divergent"}

    Returns
    -------
    ndarray
        The other coordinate at the crossings, ascending.
    """
    vals = [b.crossings(name, value) for b in curves if b.kind == kind]
    return np.sort(np.concatenate(vals)) if vals else np.array([])


def equivalent_h2(model, psi_amplitudes, params: dict):
    """H_2 of the equivalent linear system of harmonic balance at yaw amplitudes ``psi_amplitudes``
    (sign-normalised; > 0: the oscillation decays; zeros: limit cycles), Figs 6.25-6.26.

    The figures' only use of internals of :mod:`shimmy_sym.nonlinear.analysis` (``_split_params``,
    ``_hb_H2``) is here.

    Parameters
    ----------
    model : Model
        The third-order trailing wheel.
    psi_amplitudes : ndarray
        Yaw amplitudes [rad].
    params : dict
        Linear and non-linear parameters (``alpha_sl``, ``K``, ``delta``, ``characteristic``).

    Returns
    -------
    ndarray
        H_2 at each amplitude.
    """
    from shimmy_sym.nonlinear.harmonic_balance import harmonic_balance_H2
    from shimmy_sym.nonlinear.parameters import split_parameters
    p, alpha_sl, K, delta, characteristic = split_parameters(model, params)
    return harmonic_balance_H2(model, p, alpha_sl, K, delta, characteristic, psi_amplitudes)[0]
