"""shimmy_sym: symbolic derivations and fast evaluators for wheel shimmy (Pacejka, ch. 6).

>>> import shimmy_sym as ss
>>> ss.models()
['rigid_wheel', 'trailing_wheel', 'yaw_lateral']
>>> m = ss.model("trailing_wheel")
>>> bool(m.is_stable(e=0.5, V=5.0))
False

Numeric evaluation never imports sympy; the symbolic side
(:mod:`shimmy_sym.symbolic`) is imported lazily by the attributes that need it.
"""
from shimmy_sym.version import __version__ as __version__
from shimmy_sym.numeric import DelayModel, LinearModel, Model, model, models, path_to_time, time_to_path
from shimmy_sym.stability.tracing import Boundary, trace as _trace, unstable_count, write_boundaries
from shimmy_sym.dimensional import trace_dimensional
from shimmy_sym.energy import mode_phasors as _mode_phasors, zero_energy_circle
from shimmy_sym.units import Parameters, load_parameters
from shimmy_sym.nonlinear import CycleBranch, continue_cycles as _continue_cycles, cycle_folds as _cycle_folds
from shimmy_sym.nonlinear import limit_cycles as _limit_cycles, simulate as _simulate
from shimmy_sym.nonlinear.criticality import Criticality, criticality as _criticality
from shimmy_sym.tyres import TirFile, TyreLinear, read_tir
from shimmy_sym import si as _si

# The public analyses, through the one conversion layer (shimmy_sym.si): each also takes a dimensional
# set (params=ss.Parameters, or values with units for a user model) and then returns results with units.
trace = _si.traced(_trace)
limit_cycles = _si.analysis(_limit_cycles, {"psi_range": "angles"})
simulate = _si.analysis(_simulate, {k: "run" for k in ("psi0", "distance", "dpsi0", "alpha0", "epsilon",
                                                      "unbalance", "wheel_radius", "phi0")})
criticality = _si.analysis(_criticality)
continue_cycles = _si.analysis(_continue_cycles, {"parameter": "axis", "start": "start", "epsilon": "run"})
cycle_folds = _si.analysis(_cycle_folds, {"x": "axis", "y": "axis", "epsilon": "run"})
mode_phasors = _si.analysis(_mode_phasors)

__all__ = ["LinearModel", "Model", "DelayModel", "model", "models", "path_to_time", "time_to_path", "Boundary", "trace", "unstable_count",
           "write_boundaries", "trace_dimensional",
           "stability_chart", "dimensional_chart", "stability_map", "StabilityMap", "zero_energy_circle", "mode_phasors",
           "Parameters", "load_parameters", "limit_cycles", "simulate", "criticality", "Criticality",
           "continue_cycles", "CycleBranch", "cycle_folds",
           "sweep", "critical_speed", "sensitivity", "shimmy_probability", "read_tir", "TirFile", "TyreLinear"]

#: names served lazily by shimmy_sym.sweeps (its Dataset results need the optional xarray: shimmy_sym[sweep])
_SWEEP = ("sweep", "critical_speed", "sensitivity", "shimmy_probability")


def __getattr__(name):
    # matplotlib is imported only when a chart is asked for (a map's computation does not import it)
    if name in ("stability_chart", "dimensional_chart"):
        from shimmy_sym.plotting import charts
        return _si.charted(charts.stability_chart) if name == "stability_chart" else charts.dimensional_chart
    if name in ("stability_map", "StabilityMap"):
        from shimmy_sym.plotting import maps
        return getattr(maps, name)
    if name in _SWEEP:
        from shimmy_sym import sweeps
        roles = {"sweep": {"method": "keep", "n": "keep", "seed": "keep", "chunks": "keep", "block": "keep",
                           "variables": "keep", "axes_and_fixed": "sweep"},
                 "critical_speed": {"V": "range_V", "n_speeds": "keep"},
                 "sensitivity": {"V": "range_V", "n_speeds": "keep"},
                 "shimmy_probability": {"speeds": "speeds", "distributions": "distributions", "n": "keep",
                                        "seed": "keep", "level": "keep", "n_sobol": "keep", "block": "keep"}}[name]
        function = _si.analysis(getattr(sweeps, name), roles)
        globals()[name] = function          # built once
        return function
    raise AttributeError(f"module 'shimmy_sym' has no attribute {name!r}")


def __dir__():
    # completion finds the lazily served names of __all__ too (stability_chart, sweep, critical_speed, ...)
    return sorted(set(globals()) | set(__all__))
