"""The numeric side (no sympy): model interface, polynomial and delay models, registry, loader."""
from shimmy_sym.numeric.base import LinearModel
from shimmy_sym.numeric.delay import DelayModel
from shimmy_sym.numeric.factory import model, models
from shimmy_sym.numeric.polynomial import Model, path_to_time, time_to_path

__all__ = ["LinearModel", "Model", "DelayModel", "model", "models", "path_to_time", "time_to_path"]
