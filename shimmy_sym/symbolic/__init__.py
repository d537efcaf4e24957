"""Symbolic side of shimmy_sym: model equations (sympy), the generic pipeline, code generation.

Importing this package imports sympy; the numeric package does not.
"""
from shimmy_sym.symbolic import models, pipeline

__all__ = ["models", "pipeline"]
