"""Non-linear shimmy (Sec. 6.5): describing functions, limit cycles, simulation, periodic orbits.

Numeric only (no sympy).  One module per concept, lowest first:

* :mod:`~shimmy_sym.nonlinear.elements` - tyre characteristics (brush, smooth) and dry friction, each law
  written once for numpy, plain floats and casadi;
* :mod:`~shimmy_sym.nonlinear.parameters` - the split of ``**params`` into linear and non-linear ones;
* :mod:`~shimmy_sym.nonlinear.equations` - the third-order equations of motion (6.11) with ``f*``;
* :mod:`~shimmy_sym.nonlinear.describing` - describing functions (6.84)-(6.87);
* :mod:`~shimmy_sym.nonlinear.harmonic_balance` - limit cycles by harmonic balance (6.88)-(6.91), third and
  fifth order;
* :mod:`~shimmy_sym.nonlinear.simulation` - time simulation with stick-slip and play, unbalance and
  initial-condition sweeps;
* :mod:`~shimmy_sym.nonlinear.periodic` - periodic orbits by shooting, Floquet multipliers, continuation;
* :mod:`~shimmy_sym.nonlinear.criticality` - soft or hard onset at an oscillatory boundary (first Lyapunov
  coefficient, amplitude equation of the non-smooth elements; ``ss.criticality``, not re-exported here so the
  submodule's name stays the module).
* :mod:`~shimmy_sym.nonlinear.delayed` - the trailing wheel with the Von Schlippe contact line (tyre memory):
  delayed simulation and harmonic balance with the delay (behind ``simulate`` and ``limit_cycles``).
* :mod:`~shimmy_sym.nonlinear.cycles` - branches of cycles by pseudo-arclength continuation through folds.
* :mod:`~shimmy_sym.nonlinear.hybrid` - the same with exact dry friction and play: event-segmented shooting on
  the return map of the event simulation (``continue_cycles(..., method="hybrid")``).
"""
from shimmy_sym.nonlinear.describing import describing_friction, describing_tyre
from shimmy_sym.nonlinear.elements import TYRE_CHARACTERISTICS, aligning_torque, tyre_force
from shimmy_sym.nonlinear.harmonic_balance import LimitCycle, limit_cycles
from shimmy_sym.nonlinear.parameters import split_parameters
from shimmy_sym.nonlinear.periodic import PeriodicOrbit, continue_orbits, ode, periodic_orbit
from shimmy_sym.nonlinear.cycles import (CycleBranch, CycleFolds, CyclePoint, FoldCurve, continue_cycles, cycle_folds,
                                         harmonic_balance_folds)
from shimmy_sym.nonlinear.simulation import Trajectory, initial_condition_sweep, simulate, unbalance_sweep

__all__ = ["TYRE_CHARACTERISTICS", "tyre_force", "aligning_torque", "describing_tyre", "describing_friction",
           "limit_cycles", "LimitCycle", "simulate", "Trajectory", "unbalance_sweep", "initial_condition_sweep",
           "PeriodicOrbit", "periodic_orbit", "continue_orbits", "ode", "split_parameters",
           "continue_cycles", "CycleBranch", "CyclePoint", "harmonic_balance_folds", "cycle_folds", "CycleFolds",
           "FoldCurve"]
