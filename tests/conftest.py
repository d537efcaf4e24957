import importlib
import os

import pytest
from hypothesis import settings

# CI runs the property tests on a fixed example sequence (reproducible verdicts); local runs keep exploring
settings.register_profile("ci", derandomize=True, print_blob=True)
if os.environ.get("CI"):
    settings.load_profile("ci")

#: derivation check scripts: the quick ones (a few seconds each) run in the quick tier, the others are slow
FAST_CHECK_SCRIPTS = ("check_trailing_wheel", "check_rigid_wheel", "check_energy", "check_nonlinear")
SLOW_CHECK_SCRIPTS = ("check_yaw_lateral", "check_delay")

_CHECKS: dict = {}


def run_check_script(name: str) -> dict:
    """The check records of one derivations/ script by equation label; each script runs once per session."""
    if name not in _CHECKS:
        _, checks = importlib.import_module(f"derivations.{name}").main()
        _CHECKS[name] = {c.equation: c for c in checks}
    return _CHECKS[name]


@pytest.fixture(scope="session")
def derivation_checks():
    """All derivation check records, by equation label (runs every check script once per session)."""
    out = {}
    for name in FAST_CHECK_SCRIPTS + SLOW_CHECK_SCRIPTS:
        out.update(run_check_script(name))
    return out


@pytest.fixture(scope="session")
def check_script():
    """``check_script(name)``: the records of one script, cached for the session."""
    return run_check_script


#: files whose module fixtures dominate a worker's time (test_figures.py builds the whole gallery, minutes):
#: collected first, so that with ``-n 2 --dist loadfile --no-loadscope-reorder`` (make test) one worker starts
#: them at once while the other runs the rest (xdist's default reorder sends the files with most tests first,
#: which left the gallery's few tests to the end: the wall time was the rest + the gallery). Only the order
#: changes: every test and its module fixture stay as they are.
HEAVY_FIRST = ("test_figures.py",)


def pytest_collection_modifyitems(session, config, items):
    items.sort(key=lambda item: 0 if item.path.name in HEAVY_FIRST else 1)      # stable: files stay whole
