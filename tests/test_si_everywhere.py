"""Every public analysis in physical units (issue 29): the SI call against the model-unit call converted by hand.

The oracle is an independent conversion written here from Pacejka's groups (6.10) - not the package's
:meth:`Parameters.nondimensional` - for the caster wheel of ``examples/caster_wheel.toml`` (the Example after
Fig. 6.4: a = 0.14 m, C_Falpha = 70000 N/rad, I = 5.4 kg m^2):

    V_ = V / sqrt(C a^3 / I),  k_ = k / sqrt(I C a),  kappa_ = kappa / (C a^2),  e_ = e / a,  K_ = K / (C a),
    s_ = s / a,  time t = t_ sqrt(I / (C a)),  path frequency omega_s = omega_s_ / a,  omega = omega_s V.

For the landing-gear user model (``examples/landing_gear.py``: parameters declared in SI) the call with units
(km/h, kN m/rad) is compared with the call in the declared SI units converted by hand (1 km/h = 1/3.6 m/s).

Each comparison adds a row to the table printed by ``pytest tests/test_si_everywhere.py -s`` (the closing
note of issue 29).
"""
from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

import shimmy_sym as ss

ROOT = Path(__file__).resolve().parent.parent
pytest.importorskip("xarray")

# ---------------------------------------------------------------------- the hand conversion (6.10)
A, C, I = 0.14, 70000.0, 5.4                  # examples/caster_wheel.toml: a [m], C_Falpha [N/rad], I [kg m^2]
SPEED = math.sqrt(C * A ** 3 / I)             # m/s per V_
TIME = math.sqrt(I / (C * A))                 # s per unit of the model's time
KSCALE = math.sqrt(I * C * A)                 # N m s/rad per k_
MOMENT = C * A                                # N m per unit of c_psi, K
KMH = 3.6


def nd(**si):
    """The groups of (6.10) of the caster wheel with some SI quantities changed (V in km/h)."""
    q = {"V": 120.0, "k": 57.51, "kappa": 411.6, "e": 0.0, **si}
    return {"a": 1.0, "sigma": 3.0, "t": 0.5, "e": q["e"] / A, "V": q["V"] / KMH / SPEED, "k": q["k"] / KSCALE,
            "kappa": q["kappa"] / (C * A ** 2)}


ROWS = []


def row(analysis, quantity, si_value, hand_value, unit):
    """Record one comparison and check it: SI result against the model-unit result converted by hand."""
    si_value, hand_value = float(si_value), float(hand_value)
    rel = abs(si_value - hand_value) / max(abs(hand_value), 1e-300) if hand_value != si_value else 0.0
    ROWS.append((analysis, quantity, si_value, hand_value, unit, rel))
    return rel


@pytest.fixture(scope="module")
def caster():
    _, P = ss.load_parameters(ROOT / "examples" / "caster_wheel.toml")
    return P, ss.model("trailing_wheel", "straight_tangent")


def test_the_hand_conversion_is_the_files_book_groups(caster):
    """The file's comment: k_ = 0.25, kappa*_ = 0.3 (the Example after Fig. 6.4); V = 6 V_ m/s."""
    g = nd()
    assert g["k"] == pytest.approx(0.25, abs=5e-5) and g["kappa"] == pytest.approx(0.3, rel=1e-12)
    assert SPEED == pytest.approx(5.96, abs=5e-3)


def test_critical_speed_and_its_statuses(caster):
    P, m = caster
    cs = ss.critical_speed(m, P, V=("2 km/h", "300 km/h"), k="150 N m s/rad", e="0.2 m")
    ref = ss.critical_speed(m, V=(2 / KMH / SPEED, 300 / KMH / SPEED),
                            **{k: v for k, v in nd(k=150, e=0.2).items() if k != "V"})
    assert cs.status == ref.status == "onset"
    assert row("critical_speed", "onset speed", cs.si["speed_km_h"], ref.speed * SPEED * KMH, "km/h") < 1e-12
    (lo, hi), = cs.si["ranges_km_h"]
    assert row("critical_speed", "end of the unstable range", hi, ref.ranges[0][1] * SPEED * KMH, "km/h") < 1e-12
    # the other two statuses: unstable at the lowest speed (speed = lo) and never unstable (inf)
    low = ss.critical_speed(m, P, V=("2 km/h", "300 km/h"), k="20 N m s/rad")
    assert low.status == "unstable_at_low" and not low.stable_at_low
    assert low.si["speed_km_h"] == pytest.approx(2.0, rel=1e-12)
    never = ss.critical_speed(m, P, V=("2 km/h", "300 km/h"), k="150 N m s/rad", e="0.3 m")
    assert never.status == "stable" and never.si["speed_km_h"] == math.inf and never.ranges == []


def test_sensitivity(caster):
    P, m = caster
    s = ss.sensitivity(m, P, V=("2 km/h", "300 km/h"), k="150 N m s/rad", e="0.2 m")
    ref = ss.sensitivity(m, V=(2 / KMH / SPEED, 300 / KMH / SPEED), **{k: v for k, v in nd(k=150, e=0.2).items()
                                                                      if k != "V"})
    dk = s["k [km/h per N m s/rad]"]
    assert row("sensitivity", "dV_crit/dk", dk, ref["k"] * SPEED * KMH / KSCALE, "km/h per N m s/rad") < 1e-12
    assert row("sensitivity", "dV_crit/de", s["e [km/h per m]"], ref["e"] * SPEED * KMH / A, "km/h per m") < 1e-12


def test_trace_and_chart(caster):
    P, m = caster
    curves = ss.trace(m, P, x=("V", "10 km/h", "250 km/h"), y=("k", "5 N m s/rad", "100 N m s/rad"))
    g = nd()
    fixed = {k: v for k, v in g.items() if k not in ("V", "k")}
    ref = ss.trace(m, x=("V", 10 / KMH / SPEED, 250 / KMH / SPEED), y=("k", 5 / KSCALE, 100 / KSCALE), **fixed)
    osc = [b for b in curves if b.kind == "oscillatory"]
    osc_ref = [b for b in ref if b.kind == "oscillatory"]
    assert osc and len(osc) == len(osc_ref)
    V_si = np.sort(osc[0].crossings("k", 57.51))                   # m/s
    V_nd = np.sort(osc_ref[0].crossings("k", 57.51 / KSCALE))
    assert V_si.size == V_nd.size >= 1
    assert row("trace", "boundary speed at k = 57.51 N m s/rad", V_si[0] * KMH, V_nd[0] * SPEED * KMH, "km/h") < 1e-6
    assert osc[0].units.speed_unit == "km/h" and "speed_km_h" in osc[0].si
    import matplotlib
    matplotlib.use("Agg")
    ax = ss.stability_chart(m, P, x=("V", "10 km/h", "250 km/h"), y=("k", "5 N m s/rad", "100 N m s/rad"),
                            resolution=40, seed_grid=(21, 21))
    assert "km/h" in ax.get_xlabel() and "N m s/rad" in ax.get_ylabel()    # the set's speed unit by default
    assert row("stability_chart", "right end of the speed axis", ax.get_xlim()[1], 250.0, "km/h") < 1e-12
    matplotlib.pyplot.close(ax.figure)


def test_sweep(caster):
    P, m = caster
    ks, Vs = np.array([20.0, 57.51, 150.0]), np.array([30.0, 120.0, 200.0])
    ds = ss.sweep(m, P, k=ks, V=np.array([f"{v} km/h" for v in Vs]), e="0.2 m")
    ref = ss.sweep(m, k=ks / KSCALE, V=Vs / KMH / SPEED, **{k: v for k, v in nd(e=0.2).items() if k not in ("k", "V")})
    assert np.array_equal(ds.stable.values, ref.stable.values)
    assert np.allclose(ds.k.values, ks, rtol=1e-14) and np.allclose(ds.V.values, Vs, rtol=1e-14)
    # path frequency omega_s_ [1/a_o] -> time frequency omega = omega_s_ V_ / T [rad/s]
    w_ref = ref.frequency.values * (Vs / KMH / SPEED)[None, :] / TIME
    assert row("sweep", "frequency of the least damped mode (k = 57.51, 120 km/h)", ds.frequency_hz.values[1, 1],
               w_ref[1, 1] / (2 * np.pi), "Hz") < 1e-12
    assert np.allclose(ds.frequency.values, w_ref, rtol=1e-12)


def test_sweep_samples_a_distribution_in_units(caster):
    P, m = caster
    ds = ss.sweep(m, P, method="monte_carlo", n=64, seed=3, k="normal(50 N m s/rad, 5 N m s/rad)", V="120 km/h")
    from scipy import stats
    ref = ss.sweep(m, method="monte_carlo", n=64, seed=3, k=stats.norm(50 / KSCALE, 5 / KSCALE),
                   **{k: v for k, v in nd().items() if k != "k"})
    assert np.array_equal(ds.stable.values, ref.stable.values)
    assert row("sweep (Monte Carlo)", "first sampled k", ds.k.values[0], ref.k.values[0] * KSCALE, "N m s/rad") < 1e-12


def test_shimmy_probability(caster):
    P, m = caster
    from scipy import stats
    speeds = np.array([25.0, 30.0, 35.0, 60.0])       # around the onset of k = 150 N m s/rad (30.6 km/h)
    ds = ss.shimmy_probability(m, P, speeds=[f"{v} km/h" for v in speeds], n=512, n_sobol=None, seed=5,
                               distributions={"k": "normal(150 N m s/rad, 20 N m s/rad)"}, e="0.2 m")
    ref = ss.shimmy_probability(m, speeds / KMH / SPEED, {"k": stats.norm(150 / KSCALE, 20 / KSCALE)}, n=512,
                                n_sobol=None, seed=5, **{k: v for k, v in nd(e=0.2).items() if k not in ("k", "V")})
    assert np.allclose(ds.V.values, speeds, rtol=1e-14) and ds.V.attrs["unit"] == "km/h"
    assert np.array_equal(ds.probability.values, ref.probability.values)
    assert 0.1 < ds.probability.values[1] < 0.9                  # a draw-by-draw comparison, not 0 = 0 or 1 = 1
    row("shimmy_probability", "P(unstable) at 30 km/h", ds.probability.values[1], ref.probability.values[1], "-")


def test_limit_cycles_simulate_and_energy(caster):
    P, m = caster
    cyc = ss.limit_cycles(m, P, alpha_sl="0.3 rad", k="30 N m s/rad")
    g = nd(k=30.0)
    ref = ss.limit_cycles(m, alpha_sl=0.3, **g)
    assert len(cyc) == len(ref) >= 1
    c, r = cyc[0], ref[0]
    assert row("limit_cycles", "yaw amplitude", c.si["psi_amplitude_rad"], r.psi_amplitude, "rad") < 1e-12
    f_hand = r.omega * g["V"] / TIME / (2 * np.pi)                 # omega_s_ V_ = omega_, per T
    assert row("limit_cycles", "frequency", c.si["frequency_hz"], f_hand, "Hz") < 1e-12
    assert row("limit_cycles", "wavelength", c.si["wavelength_m"], 2 * np.pi / r.omega * A, "m") < 1e-12
    # dry friction in N m and the play in deg
    cyc_f = ss.limit_cycles(m, P, alpha_sl="0.3 rad", k="30 N m s/rad", K="10 N m", delta="0.5 deg")
    ref_f = ss.limit_cycles(m, alpha_sl=0.3, K=10 / MOMENT, delta=math.radians(0.5), **g)
    # the two conversions round differently in the last digit: equal to 1e-12, not bit for bit
    assert [x.psi_amplitude for x in cyc_f] == pytest.approx([x.psi_amplitude for x in ref_f], rel=1e-12)
    row("limit_cycles (K = 10 N m, play 0.5 deg)", "largest amplitude", cyc_f[-1].psi_amplitude,
        ref_f[-1].psi_amplitude, "rad")
    tr = ss.simulate(m, P, psi0="0.02 rad", distance="20 m", alpha_sl="0.3 rad", k="30 N m s/rad")
    tr_ref = ss.simulate(m, 0.02, 20 / A, alpha_sl=0.3, **g)
    # inputs equal to rounding; the integrator (rtol 1e-10 per step) then differs by its local errors over the run
    err = np.max(np.abs(tr.psi - tr_ref.psi))
    assert err < 1e-7 * np.max(np.abs(tr_ref.psi)), err
    assert row("simulate", "end of the run", tr.si["distance_m"][-1], tr_ref.s[-1] * A, "m") < 1e-12
    t_end = tr_ref.s[-1] / g["V"] * TIME                            # s_ = V_ t_
    assert row("simulate", "duration of the run", tr.si["time_s"][-1], t_end, "s") < 1e-12
    ph = ss.mode_phasors(m, P, k="30 N m s/rad")
    ph_ref = ss.mode_phasors(m, **g)
    assert row("mode_phasors", "wavelength of the least damped mode", ph[0]["si"]["wavelength_m"],
               ph_ref[0]["wavelength"] * A, "m") < 1e-12
    assert ph[0]["inside"] == ph_ref[0]["inside"]


def test_criticality(caster):
    P, m = caster
    cs = ss.critical_speed(m, P, V=("2 km/h", "300 km/h"), k="150 N m s/rad", e="0.2 m")
    V = (cs.si["speed_km_h"], "km/h")
    c = ss.criticality(m, P, V=V, k="150 N m s/rad", e="0.2 m", alpha_sl="0.3 rad")
    g = nd(k=150.0, e=0.2, V=cs.si["speed_km_h"])
    ref = ss.criticality(m, alpha_sl=0.3, **g)
    assert c.kind == ref.kind
    assert row("criticality", "frequency of the critical pair", c.si["frequency_hz"],
               ref.frequency * g["V"] / TIME / (2 * np.pi), "Hz") < 1e-9


def test_continue_cycles_and_its_plot(caster):
    P, m = caster
    br = ss.continue_cycles(m, P, ("k", "20 N m s/rad", "100 N m s/rad"), alpha_sl="0.3 rad", max_steps=30)
    g = nd()
    ref = ss.continue_cycles(m, ("k", 20 / KSCALE, 100 / KSCALE), alpha_sl=0.3,
                             **{k: v for k, v in g.items() if k != "k"}, max_steps=30)
    assert len(br) == len(ref)
    assert row("continue_cycles", "Hopf point", br.si["k_N_m_s_rad"][0], ref.parameter[0] * KSCALE,
               "N m s/rad") < 1e-12
    assert row("continue_cycles", "period at the Hopf point", br.si["period_s"][0],
               ref.period[0] / g["V"] * TIME, "s") < 1e-12
    import matplotlib
    matplotlib.use("Agg")
    ax = br.plot()
    assert ax.get_xlabel() == "k [N m s/rad]" and ax.get_legend() is not None and "120 km/h" in ax.get_title()
    assert ax.lines[0].get_xdata()[0] == pytest.approx(ref.parameter[0] * KSCALE, rel=1e-12)
    matplotlib.pyplot.close(ax.figure)


def test_modes(caster):
    """ss.modes (issue 26) through the layer: speeds in the set's unit, time roots in 1/s, rad/s and Hz."""
    P, m = caster
    speeds = np.linspace(10.0, 250.0, 97)                                     # km/h
    sw = ss.modes(m, P, V=speeds / KMH, k="150 N m s/rad", e="0.2 m")        # V in m/s (the call's default)
    g = nd(k=150.0, e=0.2)
    ref = ss.modes(m, V=speeds / KMH / SPEED, **{k: v for k, v in g.items() if k != "V"})
    assert sw.units.speed_unit == "km/h"                                      # the set's unit: V = "120 km/h"
    assert ref.units is None and ref.si is None                               # the model-unit call: no units
    assert np.allclose(sw.si["V_km_h"], speeds, rtol=1e-13)
    assert sw.names == ref.names and sw.si["names"] == sw.names
    # time root s = s_ / T = p V_ / T ((6.12), (6.40)): the path roots of the model-unit call, by hand
    lam_hand = ref.data["eigenvalue"].values * (speeds / KMH / SPEED)[:, None] / TIME
    ok = np.isfinite(lam_hand)
    assert np.array_equal(ok, np.isfinite(sw.si["eigenvalue_1_s"]))
    assert np.allclose(sw.si["eigenvalue_1_s"][ok], lam_hand[ok], rtol=1e-12, atol=0)
    j, k = sw.names.index("yaw (shimmy)"), 47                                 # 127.5 km/h
    assert row("modes", "yaw-mode frequency at 127.5 km/h", sw.si["frequency_hz"][k, j],
               abs(lam_hand[k, j].imag) / (2 * np.pi), "Hz") < 1e-12
    assert row("modes", "yaw-mode decay rate at 127.5 km/h", sw.si["eigenvalue_1_s"][k, j].real,
               lam_hand[k, j].real, "1/s") < 1e-12
    assert np.allclose(sw.si["omega_rad_s"], 2 * np.pi * sw.si["frequency_hz"], rtol=1e-15, equal_nan=True)
    assert np.allclose(sw.si["damping_ratio"], ref.data["damping_ratio"].values, rtol=1e-12, equal_nan=True)
    crit, crit_ref = sw.critical_speeds(), ref.critical_speeds()
    assert len(crit) == len(crit_ref) >= 1
    assert row("modes", "critical speed of the yaw mode", crit[0]["V"] * KMH, crit_ref[0]["V"] * SPEED * KMH,
               "km/h") < 1e-8                                                  # two secant refinements, 1e-10
    # and the Hurwitz scan of ss.critical_speed (an independent route) puts the onset at the same speed
    onset = ss.critical_speed(m, P, V=("2 km/h", "300 km/h"), k="150 N m s/rad", e="0.2 m").si["speed_km_h"]
    assert crit[0]["V"] * KMH == pytest.approx(onset, rel=1e-8) and crit[0]["direction"] == "unstable"
    # a speed unit given for V is also the unit of the reported speeds
    kmh = ss.modes(m, P, V=speeds, speed_unit="km/h", k="150 N m s/rad", e="0.2 m")
    assert kmh.units.speed_unit == "km/h" and np.allclose(kmh.si["V_km_h"], speeds, rtol=1e-13)
    assert np.allclose(kmh.si["eigenvalue_1_s"][ok], lam_hand[ok], rtol=1e-12)


def test_user_model_modes(gear):
    speeds = np.linspace(5.0, 100.0, 40)                                      # m/s, the model's declared unit
    sw = ss.modes(gear, V=speeds, c_psi="50 kN m/rad")
    ref = ss.modes(gear, V=speeds, c_psi=5.0e4)
    assert sw.units.dimensional_model and ref.units is None
    assert np.array_equal(sw.data["eigenvalue"].values, ref.data["eigenvalue"].values, equal_nan=True)
    lam = ref.data["eigenvalue_time"].values                                  # [1/s]: the model's time is s
    j = int(np.nanargmax(np.nanmax(np.abs(lam.imag), axis=0)))
    assert row("modes (landing gear)", "frequency of the fastest mode at 100 m/s", sw.si["frequency_hz"][-1, j],
               abs(lam[-1, j].imag) / (2 * np.pi), "Hz") < 1e-12
    assert np.array_equal(sw.si["V_m_s"], speeds)


@pytest.mark.slow
def test_cycle_folds(caster):
    P, m = caster
    folds = ss.cycle_folds(m, P, x=("k", "5 N m s/rad", "60 N m s/rad"), y=("V", "100 km/h", "140 km/h"),
                           alpha_sl="0.3 rad", K="5 N m", max_points=6)
    ref = ss.cycle_folds(m, x=("k", 5 / KSCALE, 60 / KSCALE), y=("V", 100 / KMH / SPEED, 140 / KMH / SPEED),
                         alpha_sl=0.3, K=5 / MOMENT, max_points=6, **{k: v for k, v in nd().items()
                                                                       if k not in ("k", "V")})
    assert len(folds.curves) == len(ref.curves)
    for c, r in zip(folds.curves, ref.curves):
        # the same start (the seed branch's fold) to the corrector's tolerance; further on, the continuation's
        # adaptive steps may place its points elsewhere on the same curve (measured: up to 4e-6 in k between
        # the two calls): every SI point must lie on the converted curve, to 1e-6 of the box
        assert row("cycle_folds", "first fold k", c.si["k_N_m_s_rad"][0], r.x[0] * KSCALE, "N m s/rad") < 1e-7
        box = np.array([55.0, 40.0])                                  # the box's widths: k [N m s/rad], V [km/h]
        pts = np.column_stack([c.si["k_N_m_s_rad"], c.si["V_km_h"]]) / box
        ref_pts = np.column_stack([r.x * KSCALE, r.y * SPEED * KMH]) / box
        a, b = ref_pts[:-1], ref_pts[1:]
        t = np.clip(np.einsum("ijk,jk->ij", pts[:, None] - a[None], b - a) / np.sum((b - a) ** 2, axis=1), 0, 1)
        dist = np.linalg.norm(pts[:, None] - (a[None] + t[..., None] * (b - a)[None]), axis=2).min(axis=1)
        assert dist.max() < 1e-6, dist.max()
    import matplotlib
    matplotlib.use("Agg")
    ax = folds.plot()
    assert ax.get_xlabel() == "k [N m s/rad]" and ax.get_ylabel() == "V [km/h]"
    matplotlib.pyplot.close(ax.figure)


# ---------------------------------------------------------------------- the landing gear (a user model, SI)
@pytest.fixture(scope="module")
def gear():
    from shimmy_sym.symbolic.define import load_factory
    return load_factory(str(ROOT / "examples" / "landing_gear.py") + ":landing_gear")


def test_user_model_critical_speed_sensitivity_and_sweep(gear):
    cs = ss.critical_speed(gear, V=("18 km/h", "360 km/h"), c_psi="50 kN m/rad")
    ref = ss.critical_speed(gear, V=(18 / KMH, 360 / KMH), c_psi=5.0e4)
    assert cs.status == ref.status
    row("critical_speed (landing gear)", "lowest unstable speed", cs.si["speed_m_s"], ref.speed, "m/s")
    assert cs.si["speed_m_s"] == ref.speed or (np.isinf(ref.speed) and np.isinf(cs.si["speed_m_s"]))
    s = ss.sensitivity(gear, V=("18 km/h", "360 km/h"), c_psi="50 kN m/rad")
    s_ref = ss.sensitivity(gear, V=(18 / KMH, 360 / KMH), c_psi=5.0e4)
    np.testing.assert_equal(s["V_crit_m_s"], s_ref["V_crit"])
    assert row("sensitivity (landing gear)", "dV_crit/dk_psi", s["k_psi [m/s per N m s/rad]"], s_ref["k_psi"],
               "m/s per N m s/rad") < 1e-12
    ds = ss.sweep(gear, V=np.array(["36 km/h", "180 km/h"]), e=("-0.1 m", "0.3 m", 5))
    ref_ds = ss.sweep(gear, V=np.array([10.0, 50.0]), e=(-0.1, 0.3, 5))
    assert np.array_equal(ds.stable.values, ref_ds.stable.values)
    assert row("sweep (landing gear)", "frequency at V = 50 m/s, e = 0.3 m", ds.frequency_hz.values[-1, -1],
               ref_ds.frequency.values[-1, -1] / (2 * np.pi), "Hz") < 1e-12


def test_user_model_trace_and_probability(gear):
    from scipy import stats
    curves = ss.trace(gear, x=("V", "18 km/h", "360 km/h"), y=("e", "-0.2 m", "0.4 m"), c_psi="50 kN m/rad")
    ref = ss.trace(gear, x=("V", 5.0, 100.0), y=("e", -0.2, 0.4), c_psi=5.0e4)
    assert len(curves) == len(ref)
    for b, r in zip(curves, ref):
        assert np.array_equal(b.x, r.x) and np.array_equal(b.y, r.y)
    osc = [(b, r) for b, r in zip(curves, ref) if b.kind == "oscillatory"]
    assert osc
    b, r = osc[0]
    assert row("trace (landing gear)", "boundary frequency at its first point", b.si["frequency_hz"][0],
               r.omega[0] / (2 * np.pi), "Hz") < 1e-12
    ds = ss.shimmy_probability(gear, speeds=["70 km/h", "80 km/h", "90 km/h"], n=256, n_sobol=None, seed=2,
                               distributions={"k_psi": "uniform(100 N m s/rad, 500 N m s/rad)"},
                               c_psi="50 kN m/rad")
    ref_p = ss.shimmy_probability(gear, np.array([70.0, 80.0, 90.0]) / KMH, {"k_psi": stats.uniform(100, 400)},
                                  n=256, n_sobol=None, seed=2, c_psi=5.0e4)
    assert np.array_equal(ds.probability.values, ref_p.probability.values)
    assert 0.1 < ds.probability.values[1] < 0.9                  # around the onset (22.08 m/s = 79.5 km/h)
    row("shimmy_probability (landing gear)", "P(unstable) at 80 km/h", ds.probability.values[1],
        ref_p.probability.values[1], "-")


def test_user_model_units_are_checked(gear):
    with pytest.raises(ValueError, match=r"declared in \[N m/rad\]"):
        ss.critical_speed(gear, V=("18 km/h", "360 km/h"), c_psi="50 kg")


def test_arrays_of_scale_quantities_are_refused(caster):
    """One set of reference scales per call: an array of I (which changes the speed scale) is refused, not
    converted with the scales of its first value."""
    P, m = caster
    with pytest.raises(ValueError, match="'I' changes the reference scales"):
        ss.critical_speed(m, P, V=("2 km/h", "300 km/h"), I=np.array([5.0, 6.0]))
    with pytest.raises(ValueError, match="group of several quantities"):
        ss.sweep(m, P, C_Falpha=np.array([6e4, 7e4]))
    cs = ss.critical_speed(m, P, V=("2 km/h", "300 km/h"), k=np.array([150.0, 20.0]), e="0.2 m")   # k: one group
    assert list(cs.status) == ["onset", "onset"]


def test_values_with_units_need_a_set_for_builtin_models():
    with pytest.raises(ValueError, match="need its dimensional set"):
        ss.critical_speed(ss.model("trailing_wheel"), V=(0.1, 5.0), k="50 N m s/rad")


# ---------------------------------------------------------------------- the command line in physical units
def _cli(argv, capsys):
    from shimmy_sym.cli import main
    assert main(argv) == 0
    return capsys.readouterr()


def test_cli_limit_cycles_with_params_prints_si(capsys):
    import json
    out = _cli(["limit-cycles", "trailing_wheel", "--params", str(ROOT / "examples" / "caster_wheel.toml"),
                "--set", "alpha_sl=0.3 rad", "k=30 N m s/rad", "--json"], capsys).out
    rows = json.loads(out)
    ref = ss.limit_cycles(ss.model("trailing_wheel", "straight_tangent"), alpha_sl=0.3, **nd(k=30.0))
    assert rows[0]["psi_amplitude_rad"] == pytest.approx(ref[0].psi_amplitude, rel=1e-12)
    assert rows[0]["frequency_hz"] == pytest.approx(ref[0].omega * nd()["V"] / TIME / (2 * np.pi), rel=1e-12)


def test_cli_simulate_with_params_and_the_settling_verdict(capsys):
    out = _cli(["simulate", "trailing_wheel", "--params", str(ROOT / "examples" / "caster_wheel.toml"),
                "--set", "alpha_sl=0.3 rad", "k=30 N m s/rad", "--psi0", "0.02", "--distance", "20"], capsys).out
    assert out.startswith("not settled: the motion is still growing by")      # 20 m: the cycle is still forming
    # the command (yaw_lateral, 300 a_o): growing, not "settled" at 0.061 rad; 3000 a_o: settled 0.1265
    short = _cli(["simulate", "yaw_lateral", "--set", "V=6", "c_y=4", "beta=0.2", "e=0", "alpha_sl=0.3",
                  "--psi0", "0.01", "--distance", "300"], capsys).out
    assert short.startswith("not settled: the motion is still growing")
    long = _cli(["simulate", "yaw_lateral", "--set", "V=6", "c_y=4", "beta=0.2", "e=0", "alpha_sl=0.3",
                 "--psi0", "0.01", "--distance", "3000"], capsys).out
    assert long.startswith("settled amplitude: 0.1264")       # issue 29: 0.12648 at 3000 a_o (harmonic balance 0.1196)


def test_cli_cycles_with_params(capsys):
    out = _cli(["cycles", "trailing_wheel", "--params", str(ROOT / "examples" / "caster_wheel.toml"),
                "--continue", "k=20 N m s/rad:100 N m s/rad", "--set", "alpha_sl=0.3 rad", "--max-steps", "10"],
               capsys).out
    hopf = next(line for line in out.splitlines() if "Hopf point" in line)
    ref = ss.continue_cycles(ss.model("trailing_wheel", "straight_tangent"), ("k", 20 / KSCALE, 100 / KSCALE),
                             alpha_sl=0.3, max_steps=10, **{k: v for k, v in nd().items() if k != "k"})
    assert f"k = {ref.parameter[0] * KSCALE:.6g} N m s/rad" in hopf and "T = " in hopf and hopf.endswith(" s")


def test_cli_sweep_with_params_units_and_a_user_model(tmp_path, capsys):
    import xarray as xr
    out = tmp_path / "k.nc"
    err = _cli(["sweep", "trailing_wheel", "--params", str(ROOT / "examples" / "caster_wheel.toml"),
                "--axis", "k=20 N m s/rad:80 N m s/rad:4", "--axis", "V=30 km/h:200 km/h:3", "-o", str(out)],
               capsys).err
    assert "swept 12 points in" in err                                  # progress on stderr
    ds = xr.open_dataset(out)
    assert np.allclose(ds.k.values, [20, 40, 60, 80]) and ds.V.attrs["unit"] == "km/h"
    ref = ss.sweep(ss.model("trailing_wheel", "straight_tangent"), k=np.array([20, 40, 60, 80.0]) / KSCALE,
                   V=np.array([30, 115, 200.0]) / KMH / SPEED, **{k: v for k, v in nd().items() if k not in ("k", "V")})
    assert np.array_equal(ds.stable.values, ref.stable.values)
    summary = _cli(["sweep", str(ROOT / "examples" / "landing_gear.py") + ":landing_gear", "--axis",
                    "V=18 km/h:360 km/h:4", "--set", "c_psi=50 kN m/rad", "--quiet"], capsys).out
    assert summary.startswith("landing_gear@") and "V 4 = 4 points" in summary


def test_a_new_analysis_gets_units_through_the_hook(caster):
    """The hook for analyses added later (e.g. ss.modes): si.analysis + si.register, nothing per function."""
    from shimmy_sym import si
    P, m = caster

    def least_damped(model, **params):                 # a stand-in analysis in the model's units
        roots = model.eigenvalues(**params)
        return {"root": complex(roots[0])}

    class Result(dict):
        pass

    si.register("least_damped", lambda r, u: si.attach(Result(r), u, {
        **u.frequencies("omega", abs(r["root"].imag) * u.point["V"])}))   # path root: omega_ = V_ |Im p|
    f = si.analysis(least_damped)
    out = f(m, P, k="30 N m s/rad")
    ref = least_damped(m, **nd(k=30.0))
    assert out.units.speed_unit == "km/h"
    assert row("a registered analysis", "frequency of the least damped root", out.si["frequency_hz"],
               abs(ref["root"].imag) * nd()["V"] / TIME / (2 * np.pi), "Hz") < 1e-12
    assert f(m, k=0.1, V=5.0) == least_damped(m, k=0.1, V=5.0)         # without units: the function itself


def test_print_the_table():
    """The comparison table (run with -s); every row's relative difference was asserted where it was made."""
    if not ROWS:
        pytest.skip("no comparisons ran")
    lines = ["| analysis | quantity | SI call | model-unit call converted by hand | unit | rel. difference |",
             "|---|---|---|---|---|---|"]
    for a, q, s, h, u, rel in ROWS:
        lines.append(f"| {a} | {q} | {s:.10g} | {h:.10g} | {u} | {rel:.1e} |")
    sys.stdout.write("\n" + "\n".join(lines) + "\n")
    assert all(rel < 1e-6 for *_, rel in ROWS)
