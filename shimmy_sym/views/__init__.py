"""Views of a configuration: modes against speed, a drawing of the system, its motion, a one-page report.

* :mod:`~shimmy_sym.views.modes` - :func:`modes` (``ss.modes``): eigenvalues, frequencies, damping ratios and
  mode shapes against speed, tracked by continuity (:class:`ModalSweep`);
* :mod:`~shimmy_sym.views.sketch` - :func:`sketch` (``ss.sketch``): the top view of Figs 6.1/6.5 to scale;
* :mod:`~shimmy_sym.views.animation` - :func:`animate` (``ss.animate``): GIF/MP4 of a mode or a trajectory;
* :mod:`~shimmy_sym.views.report` - :func:`report` (``ss.report``): one self-contained HTML (or PDF) page.

This package sits in the plotting layer: it reads the numeric layer, the SI conversion
(:mod:`shimmy_sym.units`, :mod:`shimmy_sym.dimensional`) and the charts; matplotlib is imported only when a
figure is drawn.
"""
