"""What the figure modules share: the result record, the pyplot set-up, comparisons, and the one adapter
to the non-linear library's internals."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = ["FigureResult", "pyplot", "within", "crossings", "equivalent_h2", "drawn_parameters", "record_chart", "TEXT_NAMES"]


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
    drawn : str
        What the figure's stability maps are drawn at, read from its Axes (:func:`drawn_parameters`; set by
        :func:`book.gallery.build`).
    """

    number: str
    title: str
    caption: str
    figure: object
    parameters: str
    chosen: str = ""
    checks: list = field(default_factory=list)
    notes: str = ""
    drawn: str = ""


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


TEXT_NAMES = {"kappa": "kappa*", "beta": "beta_gyr", "zeta": "zeta_h"}
"""The gallery's ASCII name of a model parameter where it is not the parameter's own name."""


def drawn_parameters(fig) -> str:
    """What the figure's charts are drawn at, read from the Axes (``ax.shimmy_maps``, recorded by every map
    drawn, :func:`~shimmy_sym.plotting.draw.record_map`): per model, every parameter's values (the union over
    the panels and levels) and the axis ranges.  Empty when the figure has no stability map.

    Parameters
    ----------
    fig : matplotlib.figure.Figure

    Returns
    -------
    str
    """
    by_model, axes = {}, {}
    for ax in fig.axes:
        for rec in getattr(ax, "shimmy_maps", []):
            vals = by_model.setdefault(rec["model"], {})
            for name, v in rec["values"].items():
                vals.setdefault(name, set()).update(v)
            axes.setdefault(rec["model"], set()).update(rec["axes"])
    parts = []
    for key, vals in by_model.items():
        fixed = ", ".join(f"{TEXT_NAMES.get(n, n)} = " + ", ".join(f"{v:.4g}" for v in sorted(vs))
                          for n, vs in vals.items() if n not in axes[key])
        ranges = ", ".join(f"{TEXT_NAMES.get(n, n)} = {min(vals[n]):.4g} ... {max(vals[n]):.4g}"
                           for n in vals if n in axes[key])
        parts.append(f"{key.replace('-', ' / ')}: {fixed}; axes {ranges}")
    return " | ".join(parts)


def record_chart(ax, model, x, y, **fixed):
    """Record on ``ax`` a chart drawn without :func:`~shimmy_sym.plotting.charts.stability_chart` (the memory
    maps, Fig. 6.2b): the model, its parameter values (defaults and ``fixed``) and the axes, as every stability
    map records itself (:func:`~shimmy_sym.plotting.draw.record_map`).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    model : LinearModel
    x, y : tuple (name, lo, hi)
    **fixed
        The values the chart is drawn at.
    """
    from shimmy_sym.plotting.draw import record_map
    from shimmy_sym.plotting.maps import drawn_values
    record_map(ax, model.key, drawn_values(model, x, y, fixed), axes=(x[0], y[0]))
