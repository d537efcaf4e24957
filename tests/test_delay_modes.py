"""Mode shapes and energy phasors of the memory-tyre models (issue 18 item 2): null vectors of the generated
Laplace matrix M(p, E) at the spectral roots, against the null vectors of the hand-written SI matrix of
tests/test_yaw_lateral_memory.py (exact string's patch integrals by Gauss quadrature, not sympy), the tyre's
own transfer functions (lag (6.7), energy.py's responses), the straight-tangent limit a -> 0 of the phasor, and
Sec. 6.4.1's energy statement (zero-energy circles (6.74)-(6.75)) at a crossing of the imaginary axis."""
import numpy as np
import pytest

import shimmy_sym as ss
from shimmy_sym.energy import tyre_response, work_per_cycle
from tests.test_oracles import RNG_SEEDS, nd_yaw_lateral, si_yaw_lateral
from tests.test_yaw_lateral_memory import TABLE_6_1, memory_matrix

YL = ss.model("yaw_lateral")
TYRES = ["von_schlippe", "exact_string"]


def _null_vector(M):
    _, sv, vh = np.linalg.svd(M)
    return vh[-1].conj(), sv[-1] / sv[0]


@pytest.mark.parametrize("tyre", TYRES)
@pytest.mark.parametrize("seed", RNG_SEEDS[:3])
def test_yaw_lateral_shapes_equal_null_vectors_of_the_hand_si_matrix(tyre, seed):
    """At the two least-damped roots, y/psi and ybar/psi of mode_shapes equal the ratios of the null vector of
    the hand-written SI matrix at s = p V / a_o (6.12), lengths divided by a_o (6.40).  The SI matrix is singular
    there to 1e-12 of its largest singular value (an independent check that the roots are roots; measured 1e-21);
    ratios agree to 1e-8 relative (measured 1.6e-10; the null vector's conditioning is the limit)."""
    rng = np.random.default_rng(700 + seed)
    p = si_yaw_lateral(rng)
    nd = nd_yaw_lateral(p)
    model = ss.model("yaw_lateral", tyre=tyre)
    args = {k: p[k] for k in ("I_z", "m", "f", "k", "k_y", "c_psi", "c_y", "beta", "zeta", "e", "C_F", "C_M",
                              "kappa", "sigma", "a", "V")}
    modes = model.mode_shapes(**nd)
    assert len(modes) >= 2
    for mode in modes[:2]:
        s = mode["root"] * p["V"] / p["a_o"]
        v, small = _null_vector(memory_matrix(s, tyre=tyre, **args))
        assert small < 1e-12, small
        # columns [psi, y, ybar, F_y, M_z, v_1, v_2, y_1]
        for j, name in ((1, "y"), (2, "ybar"), (5, "v_1")):
            expected = v[j] / v[0] / p["a_o"]
            got = mode["shape"][name] / mode["shape"]["psi"]
            assert abs(got - expected) <= 1e-8 * max(abs(expected), 1.0), (name, got, expected)


@pytest.mark.parametrize("tyre", TYRES)
def test_trailing_wheel_shapes_follow_the_tyre_transfer_functions(tyre):
    """Trailing wheel: ybar = -e psi (6.9); v_1 from the lag (6.7) at the root, ``(psi (1 - a p) - p ybar) /
    (p + 1/sigma)``; F_y = A psi + B ybar and M_z = C psi + D ybar - kappa p psi with energy.py's responses of the
    same tyre at the complex root (independent numeric code, checked by derivations/check_energy.py).  Largest
    motion amplitude 1 (as the polynomial models).  Tolerance 1e-8 relative (double rounding of an 8x8 SVD)."""
    from shimmy_sym.energy import _responses_at
    P = dict(a=0.6, sigma=2.5, t=0.4, e=0.8, V=4.0, k=0.05, kappa=0.1, c_psi=0.2, C_gyr=0.0)
    model = ss.model("trailing_wheel", tyre=tyre)
    modes = model.mode_shapes(**P)
    assert modes and modes[0]["root"].imag > 0
    for mode in modes:
        x, sh = mode["root"], mode["shape"]
        psi = sh["psi"]
        assert max(abs(sh[n]) for n in ("psi", "ybar", "F_y", "v_1")) == pytest.approx(1.0, rel=1e-12)
        assert abs(sh["ybar"] + P["e"] * psi) <= 1e-8 * abs(psi)
        v1 = (psi * (1 - P["a"] * x) - x * sh["ybar"]) / (x + 1 / P["sigma"])
        assert abs(sh["v_1"] - v1) <= 1e-8 * abs(psi)
        A, B, C, D = _responses_at(tyre, x, P["a"], P["sigma"], P["t"])
        assert abs(sh["F_y"] - (A * psi + B * sh["ybar"])) <= 1e-8 * abs(psi)
        assert abs(sh["M_z"] - (C * psi + D * sh["ybar"] - P["kappa"] * x * psi)) <= 1e-8 * abs(psi)


@pytest.mark.parametrize("tyre", TYRES)
def test_phasor_tends_to_the_straight_tangent_phasor_as_a_shrinks(tyre):
    """As a -> 0 the phasor ybar/psi of each of the two least-damped modes tends to that of the straight-tangent
    fifth-order model at the same a (the tangent approximation differs from the delayed line by O(a), as the
    roots in tests/test_yaw_lateral_memory.py): the gap halves with a (ratio 1.6 ... 2.4, measured 2.005) and is
    below 1e-4 of |ybar/psi| at a = 0.005 (measured 6.1e-5 for both tyres).  Table 6.1's case at V = 9.6."""
    P = dict(V=9.6, **TABLE_6_1)
    model = ss.model("yaw_lateral", tyre=tyre)
    gaps = []
    for a in (0.01, 0.005):
        tangent = ss.mode_phasors(YL, a=a, **P)
        memory = ss.mode_phasors(model, a=a, **P)[:2]
        assert len(memory) == 2
        gap = 0.0
        for ph in memory:
            near = min(tangent, key=lambda q: abs(q["root"] / P["V"] - ph["root"]))   # s_ = V p (6.40)
            z_t = near["eta"] * np.exp(1j * near["xi"])
            z_m = ph["eta"] * np.exp(1j * ph["xi"])
            gap = max(gap, abs(z_m - z_t) / abs(z_t))
        gaps.append(gap)
    assert gaps[1] < 1e-4 and 1.6 < gaps[0] / gaps[1] < 2.4, gaps


def _crossing(model, P, name, lo, hi, steps=60):
    """Value of parameter ``name`` in [lo, hi] where the least-damped oscillatory root crosses Re p = 0 (bisection)."""
    def re(x):
        return max(m["root"].real for m in model.mode_shapes(**{name: x}, **P) if m["root"].imag > 0)
    f_lo = re(lo)
    assert f_lo * re(hi) < 0
    for _ in range(steps):
        mid = 0.5 * (lo + hi)
        if (re(mid) > 0) == (f_lo > 0):
            lo = mid
        else:
            hi = mid
        if hi - lo < 1e-11:
            break
    return 0.5 * (lo + hi)


@pytest.mark.parametrize("tyre", TYRES)
def test_phasor_on_the_zero_energy_circle_at_the_crossing_inside_when_unstable(tyre):
    """Sec. 6.4.1 with the memory tyre: the undamped trailing wheel (k = kappa = c_psi = C_gyr = 0, V = 1), the
    caster e where the oscillatory mode crosses the imaginary axis (between e = 1.6 and 1.8, bisection to 1e-11):
    there the mode is harmonic, its phasor is -e (6.9) and the work per cycle (6.69) of the memory tyre vanishes
    (|W| < 1e-6 of the pi |F^ conj(z)| scale) - the phasor lies on its zero-energy circle (6.74)-(6.75); at
    e -/+ 1e-3 the unstable mode's phasor lies inside its circle and the stable one's outside, and
    energy_inflow agrees with the sign of Re p."""
    model = ss.model("trailing_wheel", tyre=tyre)
    P = dict(k=0.0, kappa=0.0, c_psi=0.0, C_gyr=0.0, V=1.0)
    ec = _crossing(model, P, "e", 1.6, 1.8)
    at = [ph for ph in ss.mode_phasors(model, e=ec, **P) if abs(ph["root"].real) < 1e-8]
    assert len(at) == 1
    ph = at[0]
    assert ph["eta"] == pytest.approx(ec, rel=1e-9) and abs(abs(ph["xi"]) - np.pi) < 1e-9     # ybar = -e psi
    pars = {n: model.parameters[n] for n in ("a", "sigma", "t")}
    W = work_per_cycle(tyre, ph["eta"], ph["xi"], ph["wavelength"], **pars)
    A, B, _, _ = tyre_response(tyre, 2 * np.pi / ph["wavelength"], **pars)
    scale = np.pi * abs((A + B * ph["eta"]) * ph["eta"])
    assert abs(W) < 1e-6 * scale, (W, scale)
    xc, yc, r = ph["circle"]
    z = ph["eta"] * np.exp(1j * ph["xi"])
    assert abs(abs(z - (xc + 1j * yc)) - r) < 1e-6 * r
    seen = set()
    for e in (ec - 1e-3, ec + 1e-3):
        mode = min(ss.mode_phasors(model, e=e, **P), key=lambda q: abs(q["root"].imag - ph["root"].imag))
        unstable = mode["root"].real > 0
        seen.add(unstable)
        assert mode["inside"] == unstable and mode["energy_inflow"] == unstable, (e, mode)
    assert seen == {True, False}


@pytest.mark.parametrize("tyre", TYRES)
def test_undamped_yaw_lateral_energy_inflow_has_the_sign_of_the_real_part(tyre):
    """Undamped yaw_lateral (k = kappa = k_y = 0, f = 0, c_psi, c_y >= 0) with the memory tyre at random points: the
    mean tyre power on each mode's own motion e^(p s) (energy_inflow) is positive exactly for the growing modes
    (the mechanical energy's balance 2 Re(p) <E> = <P_tyre>, shimmy_sym.energy.mode_phasors)."""
    rng = np.random.default_rng(77)
    model = ss.model("yaw_lateral", tyre=tyre)
    n = 0
    for _ in range(4):
        P = dict(a=rng.uniform(0.2, 1), sigma=rng.uniform(1, 4), t=rng.uniform(0.1, 0.6), e=rng.uniform(-1, 3),
                 V=rng.uniform(1, 10), c_psi=rng.uniform(0, 1), c_y=rng.uniform(0.5, 8), m=rng.uniform(0.5, 5),
                 beta=rng.uniform(0, 0.3), zeta=rng.uniform(1, 1.5), k=0.0, kappa=0.0, k_y=0.0, f=0.0)
        for ph in ss.mode_phasors(model, **P):
            assert ph["energy_inflow"] == (ph["root"].real > 0), (P, ph)
            n += 1
    assert n >= 8


def test_string_force_law_uses_the_string_trail_and_shapes_are_unit_normalised():
    """tyre_forces="string" has no t: mode_phasors uses the string's own trail a (sigma^2 + a sigma + a^2/3) /
    (sigma + a)^2 (text of shimmy_sym.symbolic.delay), so the circle is that of the normalised model with this t,
    whose roots are the same (the two force laws coincide for t = t_string)."""
    P = dict(a=0.5, sigma=2.0, e=0.5, beta=0.2, c_y=2.0, k=0.25, kappa=1.0, V=9.6)
    t_string = 0.5 * (4.0 + 1.0 + 0.25 / 3) / 2.5 ** 2
    for tyre in TYRES:
        string = ss.mode_phasors(ss.model("yaw_lateral", tyre=tyre, tyre_forces="string"), **P)
        normal = ss.mode_phasors(ss.model("yaw_lateral", tyre=tyre), t=t_string, **P)
        assert len(string) == len(normal) >= 2
        for q, n in zip(string, normal):
            assert abs(q["root"] - n["root"]) < 1e-9 * abs(n["root"])
            assert q["circle"] == pytest.approx(n["circle"], rel=1e-9)
            assert q["eta"] == pytest.approx(n["eta"], rel=1e-7) and q["xi"] == pytest.approx(n["xi"], abs=1e-7)


def test_mode_shapes_bad_input():
    model = ss.model("trailing_wheel", tyre="von_schlippe")
    with pytest.raises(ValueError, match="scalar parameters"):
        model.mode_shapes(V=np.array([1.0, 2.0]))
    with pytest.raises(ValueError, match=r"re_min must be a real number in \[-50, 0\]"):
        model.mode_shapes(re_min=1.0, V=3.0)
    with pytest.raises(ValueError, match="'a' must be > 0"):
        model.mode_shapes(V=3.0, a=0.0)
    with pytest.raises(ValueError, match="p must be a finite complex number"):
        model.laplace_matrix(complex("nan"), V=3.0)
    with pytest.raises(ValueError, match=r"unknown parameter\(s\) \['nonsense'\]"):
        model.mode_shapes(V=3.0, nonsense=1.0)


@pytest.mark.parametrize("tyre", TYRES)
def test_double_root_at_the_origin_gives_no_spurious_long_wave_mode(tyre):
    """yaw_lateral's defaults c_psi = c_y = 0 put a double root at p = 0 (the tangent polynomial's two trailing
    coefficients vanish: np.roots gives 0, 0); the spectral roots splinter it (up to 2e-7 i, measured).  The mode
    list holds no root with 0 < |p| < 1e-4, and the phasors are the one oscillatory mode the tangent model also
    has at V = 9.6, e = 0.5 (wavelength within 5 % of the tangent's, 62 a)."""
    P = dict(V=9.6, e=0.5)
    model = ss.model("yaw_lateral", tyre=tyre)
    assert all(abs(m["root"]) == 0 or abs(m["root"]) >= 1e-4 for m in model.mode_shapes(**P))
    tangent = ss.mode_phasors(YL, **P)
    memory = ss.mode_phasors(model, **P)
    assert len(tangent) == len(memory) == 1
    assert memory[0]["wavelength"] == pytest.approx(tangent[0]["wavelength"], rel=0.05)
