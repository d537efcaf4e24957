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
import sys
import types

from shimmy_sym.version import __version__
from shimmy_sym.numeric import DelayModel, LinearModel, Model, model, models, path_to_time, time_to_path
from shimmy_sym.stability.tracing import Boundary, trace, unstable_count
from shimmy_sym.energy import mode_phasors, zero_energy_circle
from shimmy_sym.units import Parameters, load_parameters
from shimmy_sym.nonlinear import limit_cycles, simulate

__all__ = ["LinearModel", "Model", "DelayModel", "model", "models", "path_to_time", "time_to_path", "Boundary", "trace", "unstable_count",
           "stability_chart", "zero_energy_circle", "mode_phasors", "Parameters", "load_parameters", "limit_cycles", "simulate",
           "sweep", "critical_speed", "sensitivity", "shimmy_probability"]

#: names served lazily by shimmy_sym.sweep (its Dataset results need the optional xarray: shimmy_sym[sweep])
_SWEEP = ("sweep", "critical_speed", "sensitivity", "shimmy_probability")


class _Package(types.ModuleType):
    """The package module: importing the submodule ``shimmy_sym.sweep`` binds the package attribute ``sweep`` to
    the function of that name (Python would bind the submodule), so ``ss.sweep(model, ...)`` always works."""

    def __setattr__(self, name, value):
        if name in _SWEEP and isinstance(value, types.ModuleType):
            value = getattr(value, name)
        super().__setattr__(name, value)


sys.modules[__name__].__class__ = _Package


def __getattr__(name):
    # matplotlib is imported only when a chart is asked for
    if name == "stability_chart":
        from shimmy_sym.plotting.charts import stability_chart
        return stability_chart
    if name in _SWEEP:
        import importlib
        module = importlib.import_module("shimmy_sym.sweep")
        globals().update({n: getattr(module, n) for n in _SWEEP})   # the function, not the submodule
        return globals()[name]
    raise AttributeError(f"module 'shimmy_sym' has no attribute {name!r}")
