"""Stability boundaries of the delay models by D-subdivision (Figs 6.2-6.3 with the Von Schlippe tyre).

A root of the characteristic function ``F(p) = Q(p)/p^m`` (:class:`~shimmy_sym.numeric.delay.DelayModel`)
crosses the imaginary axis at ``p = i w`` where ``Re F(i w) = 0`` and ``Im F(i w) = 0``: two equations in
(x, y, w) whose solution curves project onto the D-subdivision curves.  The equations, their seeds (a
frequency sweep) and the stable side of every point are the model's boundary plane
(:class:`~shimmy_sym.numeric.delay_plane.DelayPlane`); the curves are followed by the same continuation
engine as the Hurwitz boundaries (:mod:`shimmy_sym.stability.continuation`).  :func:`trace_delay` is
:func:`~shimmy_sym.stability.tracing.trace` with the D-subdivision options spelled out.

Lengths and frequencies are non-dimensional, (6.10): ``w`` is the path frequency ``omega_s``.
"""
from __future__ import annotations

from shimmy_sym.numeric.delay_plane import OMEGA_MAX
from shimmy_sym.stability.tracing import trace_plane, validate_plane

__all__ = ["trace_delay", "OMEGA_MAX"]


def trace_delay(model, x, y, omega_max=None, n_omega=None, seed_grid=9, h_max=None, **fixed) -> list:
    """D-subdivision boundaries of a :class:`~shimmy_sym.numeric.delay.DelayModel` in a parameter box.

    Parameters
    ----------
    model : DelayModel
        E.g. ``ss.model("trailing_wheel", tyre="von_schlippe")``.
    x, y : tuple (name, lo, hi)
        Chart parameters and ranges (any two parameters, ``a`` included).
    omega_max : float, optional
        Highest path frequency ``omega_s`` [1/a_o] of the seed sweep and of the traced curves
        (a curve reaching it ends there); default from the box: 1.1 x the largest root bound on a grid
        of it, at least ``OMEGA_MAX`` (:func:`~shimmy_sym.numeric.delay_plane.box_omega_max`).
    n_omega : int, optional
        Frequencies of the seed sweep (geometric from ``min(0.06, 2e-3 omega_max)``; default 160 per
        factor 500 of the range).
    seed_grid : int
        Newton starts per axis of the box at each seed frequency.  Narrow tongues (e.g. the exact string at
        zero damping and V < 0.2) may need more seeds; the chart shading (argument principle) does not
        depend on them.
    h_max : float, optional
        Largest continuation step in box units (default 0.02).
    **fixed
        Other parameters (scalars).

    Returns
    -------
    list of Boundary
        Divergent (``F(0) = 0``) first, then oscillatory; ``omega_s`` is the crossing path frequency,
        ``omega = V omega_s``; ``stability`` (bool per point) is True where one side of the curve is
        stable (a true stability boundary), False where the curve separates unstable regions.
    """
    if "omega_max" not in getattr(model, "plane_options", ()):
        raise ValueError("trace_delay needs a delay model (tyre='von_schlippe' or 'exact_string')")
    x, y, fixed = validate_plane(model, x, y, fixed)
    plane = model.boundary_plane(x, y, fixed, omega_max=omega_max, n_omega=n_omega, seed_grid=seed_grid)
    return trace_plane(plane, x, y, fixed, h_max)
