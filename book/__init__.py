"""Reproduction of the chapter's figures and their checks (not part of the installed package)."""
