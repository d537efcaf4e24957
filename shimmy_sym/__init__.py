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
from .model import Model, model, models, path_to_time, time_to_path

__all__ = ["Model", "model", "models", "path_to_time", "time_to_path"]
__version__ = "0.1.0"
