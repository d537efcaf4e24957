"""Non-linear shimmy (Sec. 6.5): describing functions, limit cycles, simulation, periodic orbits.

Numeric only (no sympy).  The elements (tyre characteristics, dry friction with play) are written once;
harmonic balance, time simulation and shooting/continuation of periodic orbits build on them.
"""
from shimmy_sym.nonlinear.analysis import (TYRE_CHARACTERISTICS, Trajectory, aligning_torque, describing_friction,
                                           describing_tyre, initial_condition_sweep, limit_cycles, simulate,
                                           tyre_force, unbalance_sweep)
from shimmy_sym.nonlinear.periodic import PeriodicOrbit, continue_orbits, ode, periodic_orbit

__all__ = ["TYRE_CHARACTERISTICS", "tyre_force", "aligning_torque", "describing_tyre", "describing_friction",
           "limit_cycles", "simulate", "Trajectory", "unbalance_sweep", "initial_condition_sweep",
           "PeriodicOrbit", "periodic_orbit", "continue_orbits", "ode"]
