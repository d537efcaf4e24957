"""Compatibility module (issue #12): the names ``shimmy_sym.nonlinear.analysis`` had before the split.

The code now lives in :mod:`~shimmy_sym.nonlinear.elements`, :mod:`~shimmy_sym.nonlinear.describing`,
:mod:`~shimmy_sym.nonlinear.harmonic_balance`, :mod:`~shimmy_sym.nonlinear.simulation` and
:mod:`~shimmy_sym.nonlinear.parameters`.  ``_split_params`` and ``_hb_H2`` are kept only for
``book/figures_nonlinear.py`` until it uses :func:`~shimmy_sym.nonlinear.parameters.split_parameters` and
:func:`~shimmy_sym.nonlinear.harmonic_balance.harmonic_balance_H2`; remove this module then.
"""
from shimmy_sym.nonlinear.describing import describing_friction, describing_tyre
from shimmy_sym.nonlinear.elements import TYRE_CHARACTERISTICS, aligning_torque, tyre_force
from shimmy_sym.nonlinear.harmonic_balance import harmonic_balance_H2, limit_cycles
from shimmy_sym.nonlinear.parameters import split_parameters
from shimmy_sym.nonlinear.simulation import Trajectory, initial_condition_sweep, simulate, unbalance_sweep

_split_params = split_parameters      # old private names used by book/figures_nonlinear.py
_hb_H2 = harmonic_balance_H2

__all__ = ["TYRE_CHARACTERISTICS", "tyre_force", "aligning_torque", "describing_tyre", "describing_friction",
           "limit_cycles", "simulate", "Trajectory", "unbalance_sweep", "initial_condition_sweep"]
