"""Stability boundaries: root counts, Hurwitz and D-subdivision planes, one continuation engine."""
from shimmy_sym.stability.tracing import Boundary, crossing_frequency, trace, unstable_count, unstable_modes, \
    validate_plane, write_boundaries

__all__ = ["Boundary", "trace", "unstable_count", "unstable_modes", "crossing_frequency", "write_boundaries",
           "validate_plane"]
