"""Stability maps and charts: :mod:`~shimmy_sym.plotting.maps` computes (no matplotlib),
:mod:`~shimmy_sym.plotting.draw` draws into Axes, :mod:`~shimmy_sym.plotting.charts` does both in one call."""
