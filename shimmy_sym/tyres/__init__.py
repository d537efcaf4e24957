"""Real tyres: Magic Formula tyre property files (``.tir``) -> the chapter's tyre parameters (issue 25).

* :func:`read_tir` reads a ``.tir`` file into a :class:`TirFile` (sections, keys with comments, FITTYP,
  the MF version, ``[UNITS]`` applied);
* :meth:`TirFile.linear` gives a :class:`TyreLinear`: C_Falpha, C_Malpha, K_yalpha, t, C_Fy, sigma, a at a
  load, pressure and camber (arrays broadcast), from the MF 5.2 / 6.1 / 6.2 pure side-slip equations
  (:mod:`shimmy_sym.tyres.magic_formula`) differentiated exactly.

This package sits in the numeric layer: numpy and casadi only, no sympy.
"""
from shimmy_sym.tyres.linear import TyreLinear
from shimmy_sym.tyres.tir import TirFile, read_tir

__all__ = ["read_tir", "TirFile", "TyreLinear"]
