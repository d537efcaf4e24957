"""Energy flow (Sec. 6.4.1): zero-energy circles (6.73)-(6.75), work per cycle, mode phasors vs eigenvalues."""
import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import shimmy_sym as ss
from shimmy_sym.energy import work_per_cycle


@pytest.mark.parametrize("lam", [6.0, 12.0, 30.0, 57.0, 200.0])
def test_circle_centre_6_75_and_fixed_points(lam):
    xc, yc, r = ss.zero_energy_circle("straight_tangent", lam, a=1, sigma=3, t=0.5)
    assert xc == pytest.approx(-0.5 * (3 + 1 - 0.5), abs=1e-12)                          # (6.75)
    assert yc == pytest.approx(-0.5 * (lam / (2 * math.pi) - 1.5 * 3 * 2 * math.pi / lam), abs=1e-12)
    for x_fixed in (-(3 + 1), 0.5):                                                    # text under (6.75)
        assert math.hypot(x_fixed - xc, yc) == pytest.approx(r, abs=1e-12)


def test_single_point_circle_and_work_sign():
    """Single point: a = 0, relaxation sigma + a; its circles pass through -(sigma + a) and t as well."""
    for lam in (8.0, 40.0):
        xc, yc, r = ss.zero_energy_circle("single_point", lam)
        assert math.hypot(-4 - xc, yc) == pytest.approx(r, abs=1e-12)
        assert math.hypot(0.5 - xc, yc) == pytest.approx(r, abs=1e-12)
        # inside the circle energy flows in, outside it flows out
        assert work_per_cycle("single_point", 0.0, 0.0, lam) > 0 if math.hypot(xc, yc) < r else True
        far = work_per_cycle("single_point", 50.0, 0.3, lam)
        assert far < 0


def test_fig_6_22_6_23_circle_crossings():
    """Fig. 6.8's system (c_y = 4, beta = 0.2, undamped, e = 0): mode 1 (lambda = 57a at V = 6) leaves its circle
    at V = 9.05 (A) and mode 2 (lambda = 12.6a at V = 6) enters at 11.2 (B)."""
    m = ss.model("yaw_lateral")
    fixed = dict(c_y=4, beta=0.2, e=0.0)
    at6 = sorted(ss.mode_phasors(m, V=6.0, **fixed), key=lambda p: p["wavelength"])
    assert at6[0]["wavelength"] == pytest.approx(12.6, abs=0.05) and not at6[0]["inside"]
    assert at6[1]["wavelength"] == pytest.approx(57, rel=0.01) and at6[1]["inside"]

    def inside(V, long_mode):
        ph = sorted(ss.mode_phasors(m, V=V, **fixed), key=lambda p: p["wavelength"])
        return ph[1 if long_mode else 0]["inside"]

    def crossing(lo, hi, long_mode):
        for _ in range(50):
            mid = 0.5 * (lo + hi)
            if inside(mid, long_mode) == inside(lo, long_mode):
                lo = mid
            else:
                hi = mid
        return 0.5 * (lo + hi)
    assert crossing(6, 10.5, True) == pytest.approx(9.05, rel=0.005)
    assert crossing(10.5, 14, False) == pytest.approx(11.2, rel=0.005)


@settings(max_examples=60, deadline=None)
@given(e=st.floats(-2, 6), V=st.floats(0.3, 20), sigma=st.floats(1, 5), t=st.floats(0.1, 1),
       tyre=st.sampled_from(["straight_tangent", "single_point"]))
def test_inside_equals_unstable_undamped_trailing_wheel(e, V, sigma, t, tyre):
    m = ss.model("trailing_wheel", tyre)
    ph = ss.mode_phasors(m, e=e, V=V, sigma=sigma, t=t)
    for p in ph:
        growth = p["root"].real / abs(p["root"])
        if abs(growth) > 1e-7:
            assert p["energy_inflow"] == (growth > 0)
            assert p["inside"] == (growth > 0)   # one mode, ybar = -e psi: the circle test is exact here


@settings(max_examples=60, deadline=None)
@given(e=st.floats(-1, 5), V=st.floats(0.5, 25), c_y=st.floats(0.3, 8), beta=st.floats(0, 0.3),
       c_psi=st.floats(0, 3), f=st.floats(-0.5, 1), gyro=st.booleans())
def test_inside_equals_unstable_undamped_yaw_lateral(e, V, c_y, beta, c_psi, f, gyro):
    """Springs and the gyroscopic coupling do no work per cycle, so without damping the energy test decides.
    With a c.g. offset f the gyroscopic terms of (6.37)-(6.38) are no longer skew (about the steer axis they
    leave f m beta V psi'), so the law is tested for beta = 0 or f = 0."""
    if gyro:
        f = 0.0
    else:
        beta = 0.0
    m = ss.model("yaw_lateral")
    for p in ss.mode_phasors(m, e=e, V=V, c_y=c_y, beta=beta, c_psi=c_psi, f=f):
        growth = p["root"].real / abs(p["root"])
        if abs(growth) > 1e-7:
            assert p["energy_inflow"] == (growth > 0)      # exact: work on the actual motion e^(lambda t)
        if 1e-7 < abs(growth) < 0.01:
            assert p["inside"] == (growth > 0)             # the circle (harmonic work) near the boundary


def test_circle_test_is_exact_only_near_the_boundary():
    """Found by the property test: a strongly damped mode can lie inside its circle (harmonic work > 0) and
    still decay; the work on the actual decaying motion is negative."""
    m = ss.model("yaw_lateral")
    mode = [p for p in ss.mode_phasors(m, e=-0.75, V=1.0, c_y=1.0) if p["inside"]][0]
    assert mode["root"].real < 0 and not mode["energy_inflow"]
    assert -mode["root"].real / abs(mode["root"]) > 0.4


@pytest.mark.parametrize("call, match", [
    (lambda: ss.zero_energy_circle("brush_string", 10), "tyre must be one of"),
    (lambda: ss.zero_energy_circle("von_schlippe", 10, a=0), "a > 0"),
    (lambda: ss.zero_energy_circle("straight_tangent", 0), "wavelength must be finite and > 0"),
    (lambda: ss.zero_energy_circle("straight_tangent", 10, sigma=-1), "sigma must be > 0"),
    (lambda: ss.mode_phasors(ss.model("rigid_wheel"), I_star=1, m_B=1, e=0.1, V=1, c_y=1), "needs a model with a tyre"),
])
def test_bad_energy_requests(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_von_schlippe_response_checks():
    """Von Schlippe (normalised forces): steady state (w -> 0) = straight tangent; agreement at long and departure
    at short wavelengths; all circles pass through (-(sigma + a), 0) (text of 6.4.1: every thin-tyre model);
    the aligning-moment response to a pure yaw oscillation about the wheel centre dips near lambda = 12a for
    sigma = 3a (kinematic shimmy, chapter 5)."""
    from shimmy_sym.energy import tyre_response
    w = np.array([1e-4, 1e-2])
    vs, st_ = np.array(tyre_response("von_schlippe", w)), np.array(tyre_response("straight_tangent", w))
    assert np.max(np.abs(vs - st_)[:, 0]) < 1e-6
    dev = [math.dist(ss.zero_energy_circle("von_schlippe", lam)[:2], ss.zero_energy_circle("straight_tangent", lam)[:2])
           for lam in (200.0, 30.0, 12.0, 6.0)]
    assert dev == sorted(dev) and dev[0] < 0.05 and dev[-1] > 1.0
    for lam in (5.0, 12.0, 40.0, 300.0):
        xc, yc, r = ss.zero_energy_circle("von_schlippe", lam)
        assert math.hypot(-4 - xc, yc) == pytest.approx(r, abs=1e-10)
    lams = np.linspace(4, 40, 721)
    M_psi = tyre_response("von_schlippe", 2 * np.pi / lams)[2]
    assert lams[np.argmin(np.abs(M_psi))] == pytest.approx(12, abs=1.0)


# ----------------------------------------------------------------------------- Sec. 6.4.2 energy balance
def _boundary_cycle(e, V=5.0):
    import shimmy_sym as ss
    m = ss.model("trailing_wheel")
    curves = ss.trace(m, x=("V", 0.05, 20), y=("k", 0.0, 1.0), e=e)
    k = float(np.concatenate([b.crossings("V", V) for b in curves if b.kind == "oscillatory"])[0])
    a = m.coefficients(V=V, e=e, k=k)
    return m, k, 2 * np.pi / np.sqrt(a[3] / a[1])     # wavelength from (6.22)


@pytest.mark.parametrize("e", [0.0, 2.0, 3.0])
def test_energy_balance_along_a_periodic_trajectory(e):
    """(6.76)-(6.81) integrated along the simulated motion on the stability boundary (a periodic orbit):
    the balance closes to 1e-8 relative, the excitation work per cycle equals the damper's, and the
    potential-energy term per cycle is (a + t) oint alpha' dpsi - not zero (text before (6.82))."""
    from shimmy_sym.energy import energy_balance
    m, k, lam = _boundary_cycle(e)
    r = energy_balance(m, 10 * lam, V=5.0, e=e, k=k)
    assert r["residual"] < 1e-8
    i = np.searchsorted(r["s"], 9 * lam)
    cyc = {key: r[key][-1] - r[key][i] for key in ("E", "W", "U", "D", "damper_work", "U_closed_form")}
    assert abs(cyc["W"] - cyc["damper_work"]) <= 1e-6 * abs(cyc["E"])       # periodic: wheel energy returns
    assert abs(cyc["U"] - cyc["U_closed_form"]) <= 1e-8 * abs(cyc["E"])
    assert abs(r["mechanical_energy"][-1] / r["mechanical_energy"][i] - 1) < 1e-6
    assert abs(cyc["U"]) > 0.05 * abs(cyc["E"])    # finding: U over a cycle is 10-18 % of E here, not 0


def test_energy_balance_bad_input():
    import shimmy_sym as ss
    from shimmy_sym.energy import energy_balance
    with pytest.raises(ValueError, match="distance must be"):
        energy_balance(ss.model("trailing_wheel"), -1.0, V=5.0)
    with pytest.raises(ValueError, match="straight_tangent or single_point"):
        energy_balance(ss.model("yaw_lateral"), 10.0, V=5.0)


def test_exact_string_responses_limits():
    """Exact string (Pacejka ch. 5; docs/tyre_memory.md): steady state F = C psi, M = -t C psi; long wavelengths equal to Von Schlippe;
    circles through (-(sigma + a), 0)."""
    from shimmy_sym.energy import tyre_response
    A, B, C, D = tyre_response("exact_string", 1e-7)
    assert abs(A - 1) < 1e-5 and abs(C + 0.5) < 1e-5 and abs(B) < 1e-5
    lam = np.array([200.0, 60.0, 12.0])
    vs, ex = tyre_response("von_schlippe", 2 * np.pi / lam), tyre_response("exact_string", 2 * np.pi / lam)
    assert np.max(np.abs(np.array(vs) - np.array(ex))[:, 0]) < 1e-4
    for L in (6.0, 12.0, 40.0):
        xc, yc, r = ss.zero_energy_circle("exact_string", L)
        assert abs(math.hypot(-4 - xc, yc) - r) < 1e-10
