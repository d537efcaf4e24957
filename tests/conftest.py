import pytest


@pytest.fixture(scope="session")
def derivation_checks():
    """All derivation check records, by equation label (runs the check scripts once)."""
    from derivations import check_delay, check_energy, check_nonlinear, check_rigid_wheel, check_trailing_wheel, check_yaw_lateral
    out = {}
    for script in (check_trailing_wheel, check_rigid_wheel, check_yaw_lateral, check_energy, check_delay, check_nonlinear):
        _, checks = script.main()
        out.update({c.equation: c for c in checks})
    return out
