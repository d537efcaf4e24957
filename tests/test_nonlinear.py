"""Non-linear shimmy, Sec. 6.5: describing functions, limit cycles by harmonic balance, simulation with
stick-slip friction and play, periodic orbits by shooting (V = 6.66, sigma = 3, e = 0 of Fig. 6.26)."""
import math

import numpy as np
import pytest

import shimmy_sym as ss
from shimmy_sym import nonlinear as nl
from shimmy_sym.nonlinear.periodic import periodic_orbit

TW = ss.model("trailing_wheel")
FIG_6_26 = dict(V=6.66, e=0.0, kappa=0.0)      # sigma = 3 (default); alpha_sl chosen (not printed)
ALPHA_SL = 0.3


@pytest.mark.parametrize("characteristic", nl.TYRE_CHARACTERISTICS)
def test_tyre_characteristics_small_slip_and_saturation(characteristic):
    a = np.array([1e-7, -1e-7])
    assert np.allclose(nl.tyre_force(a, 0.2, characteristic) / a, 1.0, rtol=1e-6)
    assert np.allclose(nl.aligning_torque(a, 0.2, 0.5, characteristic) / a, -0.5, rtol=1e-5)  # brush: (1 - |u|)^3
    big = nl.tyre_force(np.array([2.0, -2.0]), 0.2, characteristic)
    assert np.all(np.abs(big) <= 0.2 + 1e-12) and big[0] == -big[1]         # bounded, odd
    assert abs(nl.aligning_torque(2.0, 0.2, 0.5, characteristic)) < 0.01        # falls back towards zero


@pytest.mark.parametrize("characteristic", nl.TYRE_CHARACTERISTICS)
@pytest.mark.parametrize("amp", [0.01, 0.1, 0.25, 0.6])
def test_describing_function_is_the_first_harmonic(characteristic, amp):
    """(6.84) against an FFT of f*(alpha'_o sin tau) on 4096 samples."""
    tau = np.linspace(0, 2 * np.pi, 4096, endpoint=False)
    f = 0.8 * nl.tyre_force(amp * np.sin(tau), 0.2, characteristic) - nl.aligning_torque(amp * np.sin(tau), 0.2, 0.5,
                                                                                          characteristic)
    first = -2 * np.fft.rfft(f)[1].imag / len(tau) / amp
    assert nl.describing_tyre(amp, 0.2, e=0.8, t=0.5, characteristic=characteristic) == pytest.approx(first, abs=2e-6)


def test_describing_function_start_value_and_decay():
    """Text after (6.85): starts at C_Falpha e + C_Malpha (here e + t) and decays to zero."""
    for ch in nl.TYRE_CHARACTERISTICS:
        C = nl.describing_tyre(np.array([1e-6, 0.1, 1.0, 10.0, 100.0]), 0.2, e=0.3, t=0.5, characteristic=ch)
        assert C[0] == pytest.approx(0.8, rel=1e-4)
        assert np.all(np.diff(C) < 0) and C[-1] < 0.01
    # zero slope for the smooth characteristic; the brush one starts with slope -(8/(3 pi) e + 8/pi t)/alpha_sl
    h = 1e-4
    smooth = (nl.describing_tyre(h, 0.2, 0.3, 0.5, "smooth") - 0.8) / h
    brush = (nl.describing_tyre(h, 0.2, 0.3, 0.5, "brush") - 0.8) / h
    assert abs(smooth) < 1e-2 and brush == pytest.approx(-(8 / (3 * math.pi) * 0.3 + 8 / math.pi * 0.5) / 0.2, rel=1e-3)


def test_friction_describing_functions():
    """(6.85)-(6.87) against the first harmonic of the friction element's moment with play (simulated input)."""
    K, psi0, delta, w, V = 0.01, 0.1, 0.03, 0.2, 5.0
    th = np.linspace(0, 2 * np.pi, 20000, endpoint=False)
    psi = psi0 * np.sin(th)
    phi, m = psi[0], np.zeros_like(th)
    for _ in range(2):                      # second pass: periodic steady state of the element
        for i, x in enumerate(psi):
            if x - phi >= delta:
                phi, m[i] = x - delta, K
            elif x - phi <= -delta:
                phi, m[i] = x + delta, -K
            else:
                m[i] = 0.0
    b = 2 * np.mean(m * np.cos(th))       # cos coefficient: k* omega psi_o (time frequency omega = V w)
    a = 2 * np.mean(m * np.sin(th))       # sin coefficient: c* psi_o
    k_star, c_star = nl.describing_friction(psi0, w, V, K, delta)
    assert k_star == pytest.approx(b / (V * w * psi0), rel=1e-3)
    assert c_star == pytest.approx(a / psi0, rel=2e-3)
    assert nl.describing_friction(0.02, w, V, K, delta) == (0.0, 0.0)          # psi_o < delta: inside the play


def test_small_amplitude_limit_is_the_hopf_boundary():
    """Harmonic-balance amplitude -> 0 where the linear model loses stability (k_crit by the tracer)."""
    curves = ss.trace(TW, x=("V", 1.0, 20.0), y=("k", 0.0, 1.0), e=0.0)
    k_crit = float(np.concatenate([b.crossings("V", 6.66) for b in curves if b.kind == "oscillatory"])[0])
    just_below = nl.limit_cycles(TW, k=k_crit - 1e-3, alpha_sl=ALPHA_SL, **FIG_6_26)
    assert len(just_below) == 1 and just_below[0]["stable"] and just_below[0]["psi_amplitude"] < 2e-3
    assert nl.limit_cycles(TW, k=k_crit + 1e-3, alpha_sl=ALPHA_SL, **FIG_6_26) == []
    # the frequency tends to the linear crossing frequency (6.22)
    a = TW.coefficients(V=6.66, e=0.0, k=k_crit)
    assert just_below[0]["omega"] == pytest.approx(math.sqrt(a[3] / a[1]), rel=2e-3)


@pytest.mark.parametrize("k, tol", [(0.25, 0.01), (0.2, 0.02), (0.15, 0.04)])
def test_harmonic_balance_vs_simulation_weakly_nonlinear(k, tol):
    """Measured: 0.3 % / 0.8 % / 2 % difference at k = 0.25 / 0.2 / 0.15 (brush tyre, alpha_sl = 0.3)."""
    hb = nl.limit_cycles(TW, k=k, alpha_sl=ALPHA_SL, **FIG_6_26)
    assert len(hb) == 1 and hb[0]["stable"]
    tr = nl.simulate(TW, 0.01, 6000, k=k, alpha_sl=ALPHA_SL, **FIG_6_26)
    assert tr.amplitude(0.1) == pytest.approx(hb[0]["psi_amplitude"], rel=tol)


def test_shooting_agrees_with_simulation_and_floquet():
    o = periodic_orbit(TW, k=0.15, alpha_sl=ALPHA_SL, **FIG_6_26)
    tr = nl.simulate(TW, 0.01, 6000, k=0.15, alpha_sl=ALPHA_SL, **FIG_6_26)
    assert o["psi_amplitude"] == pytest.approx(tr.amplitude(0.1), rel=2e-3)
    mult = np.sort(np.abs(o["multipliers"]))
    assert o["stable"] and mult[-1] == pytest.approx(1.0, abs=1e-6) and mult[-2] < 1


def test_dry_friction_unstable_and_stable_cycles_and_the_separatrix():
    """Fig. 6.27 case (k = 0, K = 0.0035): centre stable, an unstable cycle (the tube) and a stable one;
    starts inside the tube end at rest, outside on the large cycle; tanh -> event law as epsilon shrinks."""
    p = dict(k=0.0, alpha_sl=ALPHA_SL, K=0.0035, **FIG_6_26)
    cycles = nl.limit_cycles(TW, **p)
    assert [c["stable"] for c in cycles] == [False, True]
    small, large = (c["psi_amplitude"] for c in cycles)
    inside = nl.simulate(TW, 0.8 * small, 4000, **p)
    outside = nl.simulate(TW, 1.3 * small, 4000, **p)
    assert inside.amplitude(0.1) == 0.0 and inside.mode[-1] == "stick"
    ev = outside.amplitude(0.1)
    assert ev == pytest.approx(large, rel=0.2)               # harmonic balance, strongly non-linear: 13 %
    amps = [nl.simulate(TW, 1.3 * small, 4000, friction="tanh", epsilon=eps, **p).amplitude(0.1)
            for eps in (1e-2, 1e-3, 1e-4)]
    errs = [abs(a - ev) for a in amps]
    assert errs[0] > errs[1] > errs[2] and errs[2] < 1e-3 * ev


def test_energy_balances_over_a_settled_cycle():
    """On the limit cycle the tyre's input equals the damper's and the friction's dissipation."""
    p = dict(k=0.1, alpha_sl=ALPHA_SL, K=0.001, **FIG_6_26)
    tr = nl.simulate(TW, 0.05, 8000, n_out=400001, **p)
    # one period at the end: between the last two upward zero crossings of psi
    up = np.nonzero((tr.psi[:-1] < 0) & (tr.psi[1:] >= 0))[0]
    i, j = up[-2], up[-1]
    s, dpsi, al = tr.s[i:j + 1], tr.dpsi[i:j + 1], tr.alpha[i:j + 1]
    fstar = -(nl.aligning_torque(al, ALPHA_SL, 0.5))                  # e = 0: f* = -M
    tyre_in = -np.trapezoid(fstar * dpsi, s)
    damper = np.trapezoid(0.1 * 6.66 * dpsi ** 2, s)
    friction = np.trapezoid(tr.friction[i:j + 1] * dpsi, s)
    assert tyre_in > 0 and tyre_in == pytest.approx(damper + friction, rel=2e-3)


def test_play_gives_three_limit_cycles():
    """Fig. 6.28 (case 2 of Fig. 6.26): a small stable cycle just outside the play, an unstable one and the
    large stable one; simulation from inside the unstable cycle settles on the small one, from outside on the
    large one (k = 0.1, K = 0.001, delta = 0.002: chosen, the book prints no values)."""
    p = dict(k=0.1, alpha_sl=ALPHA_SL, K=0.001, delta=0.002, **FIG_6_26)
    cycles = nl.limit_cycles(TW, **p)
    assert [c["stable"] for c in cycles] == [True, False, True]
    small, middle, large = (c["psi_amplitude"] for c in cycles)
    assert small > 0.002
    a_small = nl.simulate(TW, 0.5 * (small + middle), 6000, **p).amplitude(0.1)
    a_large = nl.simulate(TW, 1.5 * middle, 6000, **p).amplitude(0.1)
    assert a_small < middle < a_large
    assert a_small == pytest.approx(small, rel=0.3) and a_large == pytest.approx(large, rel=0.15)


@pytest.mark.parametrize("bad, match", [
    (dict(delta=-0.1, K=0.01), "delta"), (dict(K=-1.0), "K \\(dry-friction"),
    (dict(alpha_sl=0.0), "alpha_sl"), (dict(alpha_sl=-0.1), "alpha_sl"), (dict(alpha_sl=float("nan")), "alpha_sl"),
    (dict(delta=0.01), "needs K > 0"), (dict(characteristic="magic"), "characteristic must be"),
])
def test_bad_nonlinear_parameters(bad, match):
    with pytest.raises(ValueError, match=match):
        nl.limit_cycles(TW, V=6.66, **bad)


def test_bad_simulation_requests():
    with pytest.raises(ValueError, match="distance must be"):
        nl.simulate(TW, 0.01, 0.0, V=6.66)
    with pytest.raises(ValueError, match="no play"):
        nl.simulate(TW, 0.01, 10.0, V=6.66, K=0.01, delta=0.01, friction="tanh")
    with pytest.raises(ValueError, match="third-order trailing_wheel"):
        nl.limit_cycles(ss.model("rigid_wheel"), V=6.0)
    with pytest.raises(ValueError, match="play .* trailing_wheel only"):
        nl.limit_cycles(ss.model("yaw_lateral"), V=6.0, K=0.01, delta=0.01)
    with pytest.raises(ValueError, match="friction='tanh'"):
        nl.simulate(ss.model("yaw_lateral"), 0.01, 10.0, V=6.0, K=0.01)


def test_public_names():
    # the public names go through the conversion layer (shimmy_sym.si) to the same functions
    assert ss.limit_cycles.__wrapped__ is nl.limit_cycles and ss.simulate.__wrapped__ is nl.simulate
    tr = ss.simulate(TW, 0.01, 100.0, V=6.66, k=0.2, alpha_sl=ALPHA_SL)
    assert tr.s.shape == tr.psi.shape == tr.alpha.shape
    cyc = ss.limit_cycles(TW, V=6.66, k=0.2, alpha_sl=ALPHA_SL)
    assert set(cyc[0]) >= {"psi_amplitude", "alpha_amplitude", "omega", "stable"}


def test_cli_limit_cycles_and_simulate(tmp_path, capsys):
    import json
    from shimmy_sym.cli import main
    assert main(["limit-cycles", "trailing_wheel", "--set", "V=6.66", "e=0", "k=0.1", "alpha_sl=0.3", "K=0.001",
                 "delta=0.002", "--json"]) == 0
    cycles = json.loads(capsys.readouterr().out)
    assert [c["stable"] for c in cycles] == [True, False, True]
    out = tmp_path / "traj.png"
    assert main(["simulate", "trailing_wheel", "--set", "V=6.66", "k=0.2", "alpha_sl=0.3", "--psi0", "0.01",
                 "--distance", "500", "-o", str(out), "--quiet"]) == 0
    import matplotlib.image as mpimg
    pixels = mpimg.imread(out)
    assert pixels.shape[0] >= 300 and pixels.shape[1] >= 400
    drawn = np.mean(np.abs(pixels[..., :3] - 1.0).sum(axis=-1) > 0.1)     # not white: curves, shading, text
    assert 0.005 < drawn < 0.9
    with pytest.raises(SystemExit) as exc:
        main(["limit-cycles", "trailing_wheel", "--set", "V=6.66", "K=-1"])
    assert exc.value.code == 2 and "K (dry-friction moment" in capsys.readouterr().err


def test_fifth_order_harmonic_balance_reduces_to_the_hopf_point():
    """yaw_lateral (Fig. 6.8 system, c_y = 4, beta_gyr = 0.2, e = 0): H_4 = 0 of the equivalent system; the
    limit cycle shrinks to zero at point A (V = 9.051, mode 1 stabilises) with the linear crossing frequency."""
    from shimmy_sym.stability.tracing import crossing_frequency
    yl = ss.model("yaw_lateral")
    p = dict(c_y=4.0, beta=0.2, e=0.0)
    curves = ss.trace(yl, x=("V", 6.0, 10.0), y=("c_y", 3.5, 4.5), beta=0.2, e=0.0)
    V_A = float(np.concatenate([b.crossings("c_y", 4.0) for b in curves if b.kind == "oscillatory"])[0])
    near = nl.limit_cycles(yl, V=V_A - 0.01, alpha_sl=ALPHA_SL, n_grid=60, **p)
    assert len(near) == 1 and near[0]["stable"] and near[0]["psi_amplitude"] < 0.005
    w_lin = math.sqrt(float(crossing_frequency(yl.coefficients(V=V_A, **p), yl.hurwitz(V=V_A, **p))))
    assert near[0]["omega"] * V_A == pytest.approx(w_lin, rel=1e-2)
    far = nl.limit_cycles(yl, V=6.0, alpha_sl=ALPHA_SL, n_grid=60, **p)
    assert len(far) == 1 and far[0]["psi_amplitude"] > 10 * near[0]["psi_amplitude"]
    assert nl.limit_cycles(yl, V=V_A + 0.01, alpha_sl=ALPHA_SL, n_grid=60, **p) == []


def test_fifth_order_mechanism_linearises_to_the_model():
    """The generated mechanism (derivations/derive_mechanism.py) with linear tyre inputs has exactly the
    characteristic roots of yaw_lateral (f, beta, zeta, k_y, kappa all non-zero)."""
    import casadi as ca
    from shimmy_sym.numeric.paths import generated_dir, read_generated_text
    yl = ss.model("yaw_lateral")
    fn = ca.Function.deserialize(read_generated_text(generated_dir() / "yaw_lateral.mechanism.casadi"))
    P = dict(V=6.0, c_y=4.0, beta=0.2, e=0.3, f=0.2, k=0.1, k_y=0.05, kappa=0.1, zeta=1.2)
    full = {n: (P[n] if n in P else s.default) for n, s in yl.parameter_specs.items()}
    x = ca.SX.sym("x", 5)
    al = x[4] / full["sigma"]
    dx = fn(x, ca.vertcat(al, -full["t"] * al), np.array(list(full.values())))[0]
    A = np.array(ca.Function("A", [x], [ca.jacobian(dx, x)])(np.zeros(5)))
    assert np.allclose(np.sort_complex(np.linalg.eigvals(A)), np.sort_complex(yl.eigenvalues(**P)), atol=1e-12)


@pytest.mark.slow
def test_fifth_order_simulation_vs_harmonic_balance():
    """Measured: settled amplitude 0.1265 vs harmonic balance 0.1196 at V = 6 (6 %), Fig. 6.8 system."""
    yl = ss.model("yaw_lateral")
    p = dict(V=6.0, c_y=4.0, beta=0.2, e=0.0, alpha_sl=ALPHA_SL)
    hb = nl.limit_cycles(yl, n_grid=60, **p)
    tr = nl.simulate(yl, 0.01, 6000, **p)
    assert len(hb) == 1 and tr.amplitude(0.1) == pytest.approx(hb[0]["psi_amplitude"], rel=0.08)


def test_initial_condition_sweep_finds_the_separatrix():
    """Fig. 6.27 system: starts below the unstable cycle come to rest, above it reach the stable cycle."""
    p = dict(k=0.0, alpha_sl=ALPHA_SL, K=0.0035, **FIG_6_26)
    unstable, stable = (c["psi_amplitude"] for c in nl.limit_cycles(TW, **p))
    rows = nl.initial_condition_sweep(TW, [0.5 * unstable, 0.8 * unstable, 1.3 * unstable, 2 * unstable], 3000, **p)
    assert [r["final_mode"] == "stick" for r in rows] == [True, True, False, False]
    assert rows[2]["amplitude"] == pytest.approx(rows[3]["amplitude"], rel=1e-3)


# ----------------------------------------------------------------------------- one definition per concept
@pytest.mark.parametrize("characteristic", nl.TYRE_CHARACTERISTICS)
def test_element_laws_are_the_same_in_numpy_and_casadi(characteristic):
    """Each law is written once (elements.py); numpy and casadi evaluate it to within 3 ulp (their pow and
    tanh implementations differ), and the scalar namespace of the simulation agrees with numpy likewise."""
    import casadi as ca
    from shimmy_sym.nonlinear import elements as el
    a = np.linspace(-1.2, 1.2, 4001)           # beyond full sliding of the brush tyre (alpha_sl = 0.3)
    sym = ca.SX.sym("alpha")
    laws = [lambda x, o: el.side_force(x, ALPHA_SL, characteristic, o),
            lambda x, o: el.self_aligning_torque(x, ALPHA_SL, 0.5, characteristic, o),
            lambda x, o: el.steer_moment(x, ALPHA_SL, 0.8, 0.5, characteristic, o),
            lambda x, o: el.friction_moment(x, 0.0035, 0.1, o)]
    for law in laws:
        ref = law(a, el.NUMPY)
        cas = np.array(ca.Function("law", [sym], [law(sym, el.CASADI)])(a.reshape(1, -1))).ravel()
        np.testing.assert_array_max_ulp(cas, ref, maxulp=3)
        np.testing.assert_array_max_ulp(np.array([float(law(x, el.SCALAR)) for x in a]), ref, maxulp=3)
    assert np.array_equal(nl.tyre_force(a, ALPHA_SL, characteristic), laws[0](a, el.NUMPY))
    assert np.array_equal(nl.aligning_torque(a, ALPHA_SL, 0.5, characteristic), laws[1](a, el.NUMPY))


@pytest.mark.parametrize("tyre", ["straight_tangent", "single_point"])
def test_simulation_and_shooting_integrate_one_right_hand_side(tyre):
    """simulate's right-hand side (numpy) and the shooting's casadi ODE are the same equations."""
    from shimmy_sym.nonlinear.periodic import ode, parameter_vector
    from shimmy_sym.nonlinear.simulation import right_hand_side
    import casadi as ca
    m = ss.model("trailing_wheel", tyre)
    P = dict(V=6.66, e=0.3, kappa=0.1, k=0.1, c_psi=0.2, alpha_sl=ALPHA_SL, K=0.001, characteristic="smooth")
    p, asl, K, delta, ch = nl.split_parameters(m, P)
    x, q, rhs = ode("nonlinear", ch, True)
    f = ca.Function("f", [x, q], [rhs])
    mine = right_hand_side(m, epsilon=1e-3, **P)
    par = np.concatenate([[1.0], parameter_vector(m, p, asl, K, 1e-3)])
    for state in ([0.05, 0.001, 0.03], [-0.2, 0.02, 0.5], [0.0, -0.003, -0.01]):
        np.testing.assert_allclose(np.array(f(state, par)).ravel(), mine(0.0, np.array(state)), rtol=1e-14,
                                   atol=1e-17)


def test_split_parameters_is_public_and_rejects_models_without_hurwitz_minors():
    split = nl.split_parameters(TW, dict(V=6.66, alpha_sl=ALPHA_SL, K=0.001))
    assert split.alpha_sl == ALPHA_SL and split.K == 0.001 and split.delta == 0.0 and split.characteristic == "brush"
    p, alpha_sl, K, delta, ch = split                       # still unpacks like the old tuple
    assert p["V"] == 6.66 and set(p) == set(TW.parameter_specs)
    with pytest.raises(ValueError, match="third-order trailing_wheel"):
        nl.limit_cycles(ss.model("trailing_wheel", "exact_string"), V=6.0)    # exact string: no non-linear model
    with pytest.raises(ValueError, match="third-order trailing_wheel"):
        nl.periodic_orbit(ss.model("yaw_lateral"), V=6.0)                    # shooting: third order only
    from shimmy_sym.nonlinear import analysis           # the names book/figures_nonlinear.py uses today
    from shimmy_sym.nonlinear.harmonic_balance import harmonic_balance_H2
    assert analysis._split_params is nl.split_parameters and analysis._hb_H2 is harmonic_balance_H2


def test_illinois_vectorised_and_lag_geometry():
    from shimmy_sym.numeric.geometry import lag_geometry
    from shimmy_sym.numeric.roots import illinois
    c = np.array([0.5, 2.0, 27.0, 1e3])
    lo, hi = np.zeros(4), np.full(4, 11.0)
    root = illinois(lambda x: x ** 3 - c, lo, hi, lo ** 3 - c, hi ** 3 - c, iters=100)
    np.testing.assert_allclose(root, np.cbrt(c), rtol=1e-12)
    # an exact zero ends its bracket (it stalled there until iters before: the far end never moved); the
    # others go on to their tolerance
    calls = []

    def line(x):
        calls.append(x.copy())
        return x - np.array([0.5, 0.3])
    got = illinois(line, np.zeros(2), np.array([1.0, 1.0]), np.array([-0.5, -0.3]), np.array([0.5, 0.7]),
                   iters=60, rtol=1e-14)
    assert got[0] == 0.5 and abs(got[1] - 0.3) <= 1e-14 and len(calls) < 10
    assert lag_geometry("straight_tangent", 1.0, 3.0) == (1.0, 3.0)
    assert lag_geometry("single_point", 1.0, 3.0) == (0.0, 4.0)       # text under (6.13)
    with pytest.raises(ValueError, match="tyre must be one of"):
        lag_geometry("von_schlippe", 1.0, 3.0)
