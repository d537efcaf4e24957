"""Derivation scripts run by ``make derive`` (``python -m derivations.run_all``)."""
