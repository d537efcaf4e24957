"""Physics the book does not print (issue 19, item 2), each from an argument independent of the equations
as the package writes them: a limit, an energy (power) statement, a change of variables, a frequency-domain
solution against a time simulation.
"""
import numpy as np
import pytest

import shimmy_sym as ss
from tests.test_oracles import trailing_wheel_pencil


def matched_error(got, want):
    """Largest |got_j - want_j| / max|want| over a nearest-root matching of want into got."""
    remaining = list(np.asarray(got))
    scale = np.max(np.abs(want))
    worst = 0.0
    for w in want:
        j = int(np.argmin([abs(g - w) for g in remaining]))
        worst = max(worst, abs(remaining.pop(j) - w) / scale)
    return worst


# ----------------------------------------------------------------------------- C_gyr (Exercise 6.1)
def test_gyroscopic_couple_bounds_the_unstable_area_at_high_speed():
    """Text before Exercise 6.1: the gyroscopic couple reduces the phase lag of the moment response "especially
    at higher speeds", so "the area becomes limited at the right-hand side [high V] even in the absence of
    damping".  Undamped (6.20): unstable for -t < e < sigma + a at every speed without the couple.  With
    C_gyr = 0.04 (Exercise 6.1) the wheel must be stable at high speed and still unstable at low speed (where
    V^2 C_gyr is small); a negative C_gyr (the wrong sign) must not stabilise."""
    m = ss.model("trailing_wheel")
    base = dict(k=0.0, kappa=0.0, c_psi=0.0, t=0.5, sigma=3.0)
    for e in (-0.25, 0.0, 1.0):
        assert not m.is_stable(e=e, V=0.5, C_gyr=0.0, **base)
        assert not m.is_stable(e=e, V=30.0, C_gyr=0.0, **base)
        assert not m.is_stable(e=e, V=0.5, C_gyr=0.04, **base)
        assert m.is_stable(e=e, V=30.0, C_gyr=0.04, **base)
        assert not np.any(m.is_stable(e=e, V=np.linspace(0.2, 30, 60), C_gyr=-0.04, **base))


def test_gyroscopic_boundary_speed_from_the_si_pencil():
    """The speed at which the couple restabilises (e = 0, Exercise 6.1 numbers) from the hand-written SI
    state space of (6.1)-(6.9), (6.23) (bisection on its eigenvalues) equals the model's boundary."""
    from shimmy_sym.stability.tracing import trace
    I, C_F, a = 1.0, 1.0, 1.0                       # references of (6.10): the groups are the values
    args = dict(I=I, k=0.0, c_psi=0.0, e=0.0, C_F=C_F, C_M=0.5, kappa=0.0, sigma=3.0, a=a, C_gyr=0.04)

    def growth(V):
        from scipy.linalg import eig
        E, A = trailing_wheel_pencil(V=V, **args)
        return np.max(eig(A, E, right=False).real)

    lo, hi = 0.5, 30.0
    assert growth(lo) > 0 > growth(hi)
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if growth(mid) > 0 else (lo, mid)
    curves = trace(ss.model("trailing_wheel"), x=("e", -1, 2), y=("V", 0.2, 30), C_gyr=0.04)
    V_model = np.concatenate([b.crossings("e", 0.0) for b in curves if b.kind == "oscillatory"])
    assert np.min(np.abs(V_model - lo)) < 1e-6 * lo, (V_model, lo)


# ----------------------------------------------------------------------------- f and k_y: parallel axes
def _trailing_equivalent(nd_yl, I_ratio):
    """Trailing-wheel groups (6.10) of a wheel with inertia I = I_ratio * I_z (yaw_lateral groups (6.40))."""
    return dict(a=nd_yl["a"], sigma=nd_yl["sigma"], t=nd_yl["t"], e=nd_yl["e"], kappa=nd_yl["kappa"],
                c_psi=nd_yl["c_psi"], V=nd_yl["V"] * np.sqrt(I_ratio), k=nd_yl["k"] / np.sqrt(I_ratio))


@pytest.mark.parametrize("lock", ["c_y", "k_y"])
@pytest.mark.parametrize("f", [-0.7, 0.0, 1.3])
def test_locked_lateral_freedom_adds_m_f_squared_to_the_yaw_inertia(lock, f):
    """A c.g. at f behind the steer axis on a king-pin that cannot move sideways (c_y -> oo or k_y -> oo):
    the yaw inertia about the steer axis is I_z + m f^2 (parallel axes), the system is the trailing wheel.
    The roots of yaw_lateral (per unit time (6.40)) must tend to the trailing wheel's p V_ (6.12)->(6.40).
    Both the f c_y y / f k_y y' terms of (6.38) and m f psi'' of (6.37) are needed for this limit."""
    nd = dict(a=1.0, sigma=3.0, t=0.5, e=0.8, V=2.5, k=0.15, kappa=0.1, c_psi=0.4, m=0.7, beta=0.0, zeta=1.0,
              f=f, c_y=1.0, k_y=0.0)
    I_ratio = 1 + nd["m"] * f**2
    tw = _trailing_equivalent(nd, I_ratio)
    want = ss.model("trailing_wheel").eigenvalues(**tw) * nd["V"]        # s_ = V_ p, V_ of (6.40)
    errors = []
    for big in (1e4, 1e6):
        roots = ss.model("yaw_lateral").eigenvalues(**{**nd, lock: big})
        errors.append(matched_error(roots, want))
    assert errors[1] < 1e-3 and errors[1] < 0.05 * errors[0], errors     # converges like 1/big


def test_locked_lateral_freedom_wrong_inertia_is_detected():
    """The same limit discriminates: I_z alone (no m f^2) does not match when f != 0."""
    nd = dict(a=1.0, sigma=3.0, t=0.5, e=0.8, V=2.5, k=0.15, kappa=0.1, c_psi=0.4, m=0.7, beta=0.0, zeta=1.0,
              f=1.3, c_y=1e6, k_y=0.0)
    wrong = ss.model("trailing_wheel").eigenvalues(**_trailing_equivalent(nd, 1.0)) * nd["V"]
    assert matched_error(ss.model("yaw_lateral").eigenvalues(**nd), wrong) > 1e-2


# ----------------------------------------------------------------------------- zeta_h: change of variables
@pytest.mark.parametrize("zeta", [0.6, 1.25, 1.8])
def test_zeta_is_a_rescaling_of_the_lateral_coordinate(zeta):
    """With f = beta = 0, y = u / zeta turns (6.37)-(6.39) into the zeta = 1 system with m, c_y, k_y divided
    by zeta^2 (ybar = u - e psi; (6.37) divided by zeta: (m u'' + k_y u' + c_y u)/zeta^2 = F_y).  The roots
    must be identical.  (The printed (6.42) has zeta_h where zeta_h^2 belongs: ERRATA.md.)"""
    m = ss.model("yaw_lateral")
    base = dict(a=1.0, sigma=3.0, t=0.5, e=0.6, V=3.0, k=0.1, kappa=0.2, c_psi=0.3, beta=0.0, f=0.0)
    lat = dict(m=0.8, c_y=2.5, k_y=0.3)
    r1 = np.sort_complex(m.eigenvalues(**base, zeta=zeta, **lat))
    r2 = np.sort_complex(m.eigenvalues(**base, zeta=1.0, **{k: v / zeta**2 for k, v in lat.items()}))
    np.testing.assert_allclose(r1, r2, rtol=1e-9, atol=1e-12)
    # and it is not the same as zeta = 1 with the unscaled values (zeta does something)
    r3 = np.sort_complex(m.eigenvalues(**base, zeta=1.0, **lat))
    assert np.max(np.abs(r1 - r3)) > 1e-3


# ----------------------------------------------------------------------------- beta_gyr: no power
@pytest.mark.parametrize("beta", [-0.3, 0.2, 0.45])
def test_gyroscopic_coupling_does_no_work(beta):
    """The gyroscopic terms -m beta V psi' of (6.37) and +m beta V y' of (6.38) come from the wheel's spin
    (6.35): a gyroscopic force does no work, so their power psi' M_psi + y' F_y vanishes for all velocities:
    in the state space (psi, psi', y, y', v_1) the beta part of the accelerations, weighted by the mass
    matrix diag(1, m) of (6.37)-(6.38) with f = 0, is skew-symmetric in the velocities."""
    m = ss.model("yaw_lateral")
    p = dict(e=0.5, V=2.0, c_y=2.0, m=0.7, k=0.1, kappa=0.2, c_psi=0.3, f=0.0, k_y=0.0)
    names = m.state_space_names()["states"]
    assert names == ["psi", "dpsi/dt", "y", "dy/dt", "v_1"]
    dA = m.state_space(beta=beta, **p)[0] - m.state_space(beta=0.0, **p)[0]
    acc, vel = [1, 3], [1, 3]
    G = np.diag([1.0, p["m"]]) @ dA[np.ix_(acc, vel)]
    assert np.max(np.abs(G + G.T)) < 1e-12
    assert abs(G[0, 1]) == pytest.approx(p["m"] * abs(beta) * p["V"], rel=1e-12)   # m beta V, not zero
    # no other entry of the system depends on beta
    rest = np.delete(np.delete(dA, acc, axis=0), [], axis=1)
    assert np.max(np.abs(rest)) < 1e-14 and np.max(np.abs(dA[np.ix_(acc, [0, 2, 4])])) < 1e-14


# ----------------------------------------------------------------------------- unbalance forcing
def test_unbalance_response_has_the_wheel_rotation_frequency_and_phase():
    """Unbalance: a yaw moment U V^2 sin(s/r) rotating with the wheel, path frequency 1/r (time frequency
    V/r).  For a stable linear wheel the steady state is the frequency response of (6.11) at p = i/r, solved
    here by hand: [V^2 p^2 + (kV + kappa) p + c_psi] psi + (e + t) alpha = U V^2 e^{i s/r},
    (sigma p + 1) alpha = psi + (e - a) p psi.  The simulated psi(s) over the last periods must be that
    sinusoid (amplitude and phase), to 1e-4 of the amplitude (solver rtol 1e-10; transients decayed by
    exp(-20))."""
    from shimmy_sym.nonlinear import simulate
    p = dict(a=1.0, sigma=3.0, t=0.5, e=0.3, V=2.0, k=0.6, kappa=0.3, c_psi=1.0)
    model = ss.model("trailing_wheel")
    roots = model.eigenvalues(**p)
    assert np.max(roots.real) < -0.02
    U, r = 0.01, 2.5
    decay = -np.max(roots.real)
    distance = 20 / decay + 10 * 2 * np.pi * r
    tr = simulate(model, 0.0, distance, unbalance=U, wheel_radius=r, n_out=40001, **p)
    pp = 1j / r
    M = np.array([[p["V"]**2 * pp**2 + (p["k"] * p["V"] + p["kappa"]) * pp + p["c_psi"], p["e"] + p["t"]],
                  [-(1 + (p["e"] - p["a"]) * pp), p["sigma"] * pp + 1]])
    X = np.linalg.solve(M, [U * p["V"]**2, 0.0])[0]       # psi = Im(X e^{i s/r})
    sel = tr.s > tr.s[-1] - 5 * 2 * np.pi * r
    want = np.imag(X * np.exp(1j * tr.s[sel] / r))
    assert np.max(np.abs(tr.psi[sel] - want)) < 1e-4 * abs(X), np.max(np.abs(tr.psi[sel] - want)) / abs(X)
    # the dominant path frequency of the response is 1/r (the wheel turns once per 2 pi r)
    s, x = tr.s[sel], tr.psi[sel]
    freqs = np.linspace(0.2, 2.0, 1801) / r
    power = [abs(np.sum(x * np.exp(-1j * w * s))) for w in freqs]
    assert freqs[int(np.argmax(power))] == pytest.approx(1 / r, rel=2e-3)


def test_unbalance_sweep_amplitude_equals_the_linear_frequency_response():
    """unbalance_sweep on a stable linear wheel: the steady amplitude psi_max is |X| of the frequency response
    at the wheel's rotation frequency (hand-solved (6.11), as above); synchronous (one frequency)."""
    from shimmy_sym.nonlinear import unbalance_sweep
    p = dict(a=1.0, sigma=3.0, t=0.5, e=0.3, k=0.6, kappa=0.3, c_psi=1.0)
    U, r = 0.01, 2.5
    out = unbalance_sweep(ss.model("trailing_wheel"), [1.5, 2.0], U, r, distance=600.0, psi0=0.0, **p)
    for row in out:
        V = row["V"]
        pp = 1j / r
        M = np.array([[V**2 * pp**2 + (p["k"] * V + p["kappa"]) * pp + p["c_psi"], p["e"] + p["t"]],
                      [-(1 + (p["e"] - p["a"]) * pp), p["sigma"] * pp + 1]])
        X = np.linalg.solve(M, [U * V**2, 0.0])[0]
        assert row["psi_max"] == pytest.approx(abs(X), rel=2e-3)      # peak sampling: 30001 points
        assert row["synchronous"]
