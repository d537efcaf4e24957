"""Reproduction of the chapter's figures and their checks, beside the library (not part of the installed package).

- :mod:`book.sec_6_2` ... :mod:`book.sec_6_5`: the figures of each section, registered with ``@figure("6.7")``
  (:mod:`book.registry`);
- :mod:`book.gallery`: build them, write PNG/SVG and the gallery page; ``python -m book.figures`` (:mod:`book.figures`);
- :mod:`book.checks`: the check record shared with ``derivations/``; :mod:`book.settings`: the chosen values shared
  by figures and derivation checks; :mod:`book.common`: the figure modules' shared helpers.
"""
