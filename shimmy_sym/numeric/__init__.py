"""The numeric side (no sympy): model interface, polynomial and delay models, registry, loader."""
from shimmy_sym.numeric.polynomial import Model, model, models, path_to_time, time_to_path
from shimmy_sym.numeric.delay import DelayModel

__all__ = ["Model", "DelayModel", "model", "models", "path_to_time", "time_to_path"]
