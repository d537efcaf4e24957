"""Modes against speed (issue 26): ss.modes against independent numbers.

Oracles: the roots of the characteristic polynomial (numpy.roots of the generated coefficients, and the
eigenvalues of the state-space realisation built from the equations of motion), Newton roots of the delay
quasi-polynomial from a grid of starts (DelayModel.rightmost_roots, not the spectral discretisation), the
crossing speeds of Table 6.1 (derived by the Hurwitz trace, README: V = 1.22, 4.43, 9.61, 28.46; printed to two
decimals, so the tolerance is 0.005), the operating point of the dimensional layer, and constructed data.
"""
import numpy as np
import pytest

import shimmy_sym as ss
from shimmy_sym.views.modes import mac, track

TABLE_6_1 = dict(e=0.5, beta=0.2, c_y=2, k=0.25, kappa=1.0)      # Fig. 6.7 / Table 6.1 case (README)


@pytest.fixture(scope="module")
def yl_sweep():
    return ss.modes(ss.model("yaw_lateral"), V=np.linspace(0.2, 30, 400), **TABLE_6_1)


def _match(a, b):
    """Greatest relative distance between two root sets matched one to one (Hungarian)."""
    from scipy.optimize import linear_sum_assignment
    d = np.abs(a[:, None] - b[None, :])
    r, c = linear_sum_assignment(d)
    return float(np.max(d[r, c] / np.maximum(np.abs(b[c]), 1e-300)))


@pytest.mark.parametrize("name, params, V", [
    ("yaw_lateral", TABLE_6_1, np.linspace(0.2, 30, 60)),
    ("trailing_wheel", dict(e=0.3, k=0.1, kappa=0.2), np.linspace(0.3, 20, 60)),
])
def test_eigenvalues_are_the_characteristic_roots_at_every_speed(name, params, V):
    m = ss.model(name)
    sw = ss.modes(m, V=V, **params)
    lam = sw.data["eigenvalue"].values
    assert lam.shape == (len(V), m.order) and np.all(np.isfinite(lam))
    for k, v in enumerate(V):
        coeffs = m.coefficients(V=v, **params)
        assert _match(lam[k], np.roots(coeffs)) < 1e-9
        # a second route: the state matrix realised from the equations of motion (time derivatives)
        A = m.state_space(V=v, time=True, **params)[0]
        lam_t = sw.data["eigenvalue_time"].values[k]
        assert _match(lam_t, np.linalg.eigvals(A)) < 1e-9


@pytest.mark.parametrize("name, params", [("yaw_lateral", TABLE_6_1), ("trailing_wheel", dict(e=0.3, k=0.1))])
def test_mode_shapes_are_eigenvectors_of_the_state_matrix(name, params):
    """Time derivatives as states: for the trailing wheel (path roots p) the time root is V_ p (6.40)."""
    m = ss.model(name)
    sweep = ss.modes(m, V=np.linspace(0.2, 30, 400), **params)
    assert list(sweep.data["state"].values) == m.state_space_names()["states"]
    for k in (10, 150, 390):
        v = float(sweep.data["V"][k])
        A = m.state_space(V=v, time=True, **params)[0]
        for j in range(sweep.data.sizes["mode"]):
            lam = complex(sweep.data["eigenvalue_time"][k, j])
            phi = sweep.data["mode_shape"].values[k, j]
            assert np.isclose(np.max(np.abs(phi)), 1.0)
            assert np.linalg.norm(A @ phi - lam * phi) <= 1e-8 * np.linalg.norm(A) * np.linalg.norm(phi)


def test_table_6_1_crossings_by_the_tracked_modes(yl_sweep):
    crit = yl_sweep.critical_speeds()
    speeds = [c["V"] for c in crit]
    assert np.allclose(speeds, [1.22, 4.43, 9.61, 28.46], atol=0.005)
    # the low-speed pair belongs to one tracked mode (yaw dominated), the high-speed pair to another, whose
    # lateral motion dominates (the 'gyroscopic' shimmy of the text before Table 6.1)
    assert crit[0]["mode"] == crit[1]["mode"] != crit[2]["mode"] == crit[3]["mode"]
    assert [c["direction"] for c in crit] == ["unstable", "stable", "unstable", "stable"]
    assert crit[0]["name"].startswith("yaw") and crit[2]["name"].startswith("lateral")
    # the frequencies of Table 6.1 (printed 0.50, 0.84, 2.40, 4.50 to two digits, at the printed speeds, which
    # differ from the derived ones by up to 0.04: tolerance one unit of the last printed digit)
    assert np.allclose([c["frequency"] for c in crit], [0.50, 0.84, 2.40, 4.50], atol=0.01)


def test_damping_ratio_definition_and_margin(yl_sweep):
    zeta = yl_sweep.data["damping_ratio"].values
    lam = yl_sweep.data["eigenvalue"].values
    assert np.allclose(zeta, -lam.real / np.abs(lam))
    mg = yl_sweep.margin(V=6.0)
    roots = ss.model("yaw_lateral").eigenvalues(V=6.0, **TABLE_6_1)
    assert mg.damping_ratio == pytest.approx(np.min(-roots.real / np.abs(roots)), rel=1e-12)
    assert mg.stable and mg.critical_speed == pytest.approx(4.43, abs=0.005) and mg.distance < 0
    assert mg.mode == "lateral" and mg.critical_mode.startswith("yaw")   # lateral is the least damped at V = 6
    with pytest.raises(ValueError, match="outside the swept range"):
        yl_sweep.margin(V=40.0)


def test_tracked_paths_are_continuous(yl_sweep):
    """No jump larger than a few steps' worth, also where the yaw and lateral frequencies come close."""
    lam = yl_sweep.data["eigenvalue_time"].values
    steps = np.abs(np.diff(lam, axis=0))
    for j in range(lam.shape[1]):
        s = steps[:, j]
        # a swap shows as one step much larger than both its neighbours
        neighbours = np.maximum(np.r_[s[1:], s[-1]], np.r_[s[0], s[:-1]])
        assert np.all(s <= 4.0 * neighbours + 1e-9), j
    # a grid three times finer gives the same paths at the common speeds (same mode identities)
    fine = ss.modes(ss.model("yaw_lateral"), V=np.linspace(0.2, 30, 3 * 400 - 2), **TABLE_6_1)
    assert fine.names == yl_sweep.names
    assert np.allclose(fine.data["eigenvalue"].values[::3], yl_sweep.data["eigenvalue"].values)


def test_mode_shapes_not_order_decide_a_near_crossing():
    """Two modes whose eigenvalues pass close on a coarse grid: the prediction from eigenvalues alone swaps them,
    their (orthogonal) shapes do not."""
    speeds = np.arange(5.0)
    a = np.array([0.0, 1.0, 2.0, 2.2, 2.3]) * 1j - 0.1     # mode A bends away
    b = np.array([4.0, 3.0, 2.6, 2.4, 2.5]) * 1j - 0.1     # mode B comes down and bends back
    lam = np.stack([a, b], axis=1)
    shapes = np.zeros((5, 2, 2), dtype=complex)
    shapes[:, 0, 0] = 1.0                                   # A: first state
    shapes[:, 1, 1] = 1.0j                                  # B: second state
    # present the roots sorted by imaginary part, as an eigenvalue solver or a sorted table would
    order = np.argsort(lam.imag, axis=1)
    lam_sorted = np.take_along_axis(lam, order, axis=1)
    shapes_sorted = np.take_along_axis(shapes, order[..., None], axis=1)
    idx = track(speeds, lam_sorted, shapes_sorted, mac_weight=1.0)
    tracked = np.take_along_axis(lam_sorted, idx, axis=1)
    assert np.allclose(tracked[:, 0], a) and np.allclose(tracked[:, 1], b)
    # eigenvalues alone are fooled at V = 3 (the linear prediction of A is 3, nearer to B's 2.4)
    idx0 = track(speeds, lam_sorted, None, mac_weight=0.0)
    wrong = np.take_along_axis(lam_sorted, idx0, axis=1)
    assert not np.allclose(wrong[:, 0], a)


def test_mac():
    phi = np.array([[1.0, 2.0j, 0.0]])
    assert mac(phi, 3j * phi)[0, 0] == pytest.approx(1.0)
    assert mac(phi, np.array([[0.0, 0.0, 1.0]]))[0, 0] == pytest.approx(0.0)


def test_delay_roots_are_newton_roots_of_the_quasi_polynomial():
    m = ss.model("trailing_wheel", tyre="von_schlippe")
    V = np.linspace(1.0, 20.0, 40)
    sw = ss.modes(m, V=V, e=0.0, k=0.1)
    lam = sw.data["eigenvalue"].values
    for k in range(0, len(V), 6):
        here = lam[k][np.isfinite(lam[k])]
        upper = here[here.imag >= 0]
        ref = m.rightmost_roots(re_min=-1.0, V=V[k], e=0.0, k=0.1)     # Newton from a grid of starts
        assert len(upper) == len(ref)
        assert _match(upper, ref) < 1e-8
        assert np.all(np.abs(m.characteristic_function(here, V=V[k], e=0.0, k=0.1)) < 1e-8)
    # the shimmy mode of the Von Schlippe wheel restabilises just below the straight-tangent one (V = 19.78)
    crit = sw.critical_speeds()
    poly = ss.modes(ss.model("trailing_wheel"), V=V, e=0.0, k=0.1).critical_speeds()
    assert len(crit) == 1 and len(poly) == 1 and crit[0]["direction"] == "stable"
    assert abs(crit[0]["V"] - poly[0]["V"]) < 0.5
    assert crit[0]["name"].startswith("yaw")


def test_critical_speed_matches_the_hurwitz_scan():
    m = ss.model("trailing_wheel")
    params = dict(e=0.0, k=0.1, kappa=0.1)
    sw = ss.modes(m, V=np.linspace(0.3, 30, 300), **params)
    crit = [c["V"] for c in sw.critical_speeds()]
    cs = ss.critical_speed(m, V=(0.3, 30), **params)
    ranges = cs.ranges.item() if hasattr(cs.ranges, "item") else cs.ranges
    edges = sorted(float(x) for r in ranges for x in r if 0.3 < float(x) < 30)
    assert len(edges) >= 1 and np.allclose(crit, edges, rtol=1e-6)


def test_dimensional_set_gives_si_results():
    _, P = ss.load_parameters("examples/caster_wheel.toml")
    m = ss.model("trailing_wheel")
    sw = ss.modes(m, P, V=np.linspace(5, 150, 146), speed_unit="km/h")
    assert sw.speed_unit == "km/h" and sw.data["frequency_hz"].attrs["units"] == "Hz"
    from shimmy_sym.dimensional import operating_point
    op = operating_point(P, "trailing_wheel")                     # at the file's 120 km/h
    k = int(np.argmin(np.abs(sw.data["V"].values - 120.0)))
    assert sw.data["V"].values[k] == pytest.approx(120.0)
    j = sw.names.index("yaw (shimmy)")
    assert sw.data["frequency_hz"].values[k, j] == pytest.approx(op["frequency"], rel=1e-9)
    assert sw.data["eigenvalue_si"].values[k, j].real == pytest.approx(op["growth"], rel=1e-9)
    # m/s and km/h describe the same sweep
    sw2 = ss.modes(m, params=P, V=np.linspace(5, 150, 146) / 3.6)
    assert np.allclose(sw2.data["eigenvalue_si"].values, sw.data["eigenvalue_si"].values)


def test_user_facing_errors():
    m = ss.model("yaw_lateral")
    with pytest.raises(ValueError, match="strictly increasing"):
        ss.modes(m, V=[3.0, 2.0], **TABLE_6_1)
    with pytest.raises(ValueError, match="unknown parameter"):
        ss.modes(m, V=[1.0, 2.0], e=0.5, bogus=1)
    with pytest.raises(ValueError, match="required"):
        ss.modes(m, **TABLE_6_1)
    with pytest.raises(ValueError, match="params must be an ss.Parameters"):
        ss.modes(m, {"a": 1}, V=[1.0, 2.0])
    with pytest.raises(ValueError, match="MAX_SPEEDS"):
        ss.modes(m, V=np.linspace(1, 2, 100_001), **TABLE_6_1)
    with pytest.raises(TypeError, match="model object"):
        ss.modes("yaw_lateral", V=[1.0, 2.0])


def test_model_without_laplace_matrix_tracks_eigenvalues():
    m = ss.model("rigid_wheel")
    p = dict(I_star=1.0, m_B=10.0, e=0.1, c_y=1e5, k=1.0)
    sw = ss.modes(m, V=np.linspace(1, 30, 30), **p)
    assert sw.data.sizes["state"] == 0 and sw.data["frequency"].attrs["units"] == "rad/s"
    assert _match(sw.data["eigenvalue"].values[7], np.roots(m.coefficients(V=sw.data["V"].values[7], **p))) < 1e-9


def test_plots_accept_an_axes(yl_sweep, tmp_path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    axes = yl_sweep.plot()
    assert len(axes) == 2 and axes[0].get_ylabel().startswith("damping ratio")
    texts = [t.get_text() for t in axes[0].texts]
    assert texts == ["1.22", "4.43", "9.61", "28.5"]          # each label is the value at its marker
    _, ax = plt.subplots()
    assert yl_sweep.plot(ax=ax) is ax
    ax2 = yl_sweep.root_locus()
    assert ax2.get_xlabel().startswith("Re")
    plt.close("all")
    yl_sweep.to_netcdf(tmp_path / "m.nc")
    df = yl_sweep.to_frame()
    assert {"eigenvalue_re", "eigenvalue_im", "damping_ratio", "name"} <= set(df.columns)


@pytest.mark.slow
def test_delay_yaw_lateral_tracks_five_modes_and_its_crossings_change_the_count():
    """Von Schlippe tyre on the system of Table 6.1: the tracked modes stay whole from V_ = 1 (where the
    path roots p = s_/V_ are large) to 30, and each crossing is a change of the argument-principle count."""
    m = ss.model("yaw_lateral", tyre="von_schlippe")
    sw = ss.modes(m, V=np.linspace(1.0, 30, 100), **TABLE_6_1)
    assert sw.data.sizes["mode"] == 5
    assert all(np.all(np.isfinite(sw.data["eigenvalue"].values[:, j])) for j in sw.primary if "tyre" not in
               sw.names[j])
    crit = sw.critical_speeds()
    assert [c["name"] for c in crit] == ["yaw (shimmy)"] * 2 + ["lateral"] * 2
    for c in crit:
        below = int(m.unstable_count(V=c["V"] * (1 - 1e-4), **TABLE_6_1))
        above = int(m.unstable_count(V=c["V"] * (1 + 1e-4), **TABLE_6_1))
        assert above - below == (2 if c["direction"] == "unstable" else -2)


@pytest.mark.slow
def test_user_model_modes():
    """The seventh-order landing gear of examples/landing_gear.py (SI: V in m/s, roots in 1/s)."""
    from shimmy_sym.symbolic.define import load_factory
    m = load_factory("examples/landing_gear.py:landing_gear")
    V = np.linspace(5, 100, 40)
    sw = ss.modes(m, V=V)
    assert sw.speed_unit == "m/s" and sw.data.sizes["mode"] == m.order
    for k in range(0, 40, 7):
        assert _match(sw.data["eigenvalue"].values[k], np.roots(m.coefficients(V=V[k]))) < 1e-9
        A = m.state_space(V=V[k], time=True)[0]
        for j in range(m.order):
            lam = complex(sw.data["eigenvalue_time"][k, j])
            phi = sw.data["mode_shape"].values[k, j]
            assert np.linalg.norm(A @ phi - lam * phi) <= 1e-7 * np.linalg.norm(A) * np.linalg.norm(phi)


def test_blocks_do_not_change_the_result(monkeypatch):
    import shimmy_sym.views.modes as views_modes
    V = np.linspace(0.2, 30, 301)
    whole = ss.modes(ss.model("yaw_lateral"), V=V, **TABLE_6_1)
    monkeypatch.setattr(views_modes, "BLOCK", 64)
    blocked = ss.modes(ss.model("yaw_lateral"), V=V, **TABLE_6_1)
    assert blocked.names == whole.names
    assert np.array_equal(blocked.data["eigenvalue"].values, whole.data["eigenvalue"].values)
    assert np.allclose(blocked.data["mode_shape"].values, whole.data["mode_shape"].values, rtol=1e-9, atol=1e-12)
