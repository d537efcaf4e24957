"""Soft or hard onset (issue 16 items 1, 2, 5): ss.criticality, trace(criticality=True), the charts.

Oracles: the planar Hopf formula of Guckenheimer & Holmes (3.4.11) with hand-computed derivatives; the
equivalent system of harmonic balance (the generated characteristic polynomial with the describing function,
an independent route from the casadi vector field of the normal form); periodic orbits by shooting
(:func:`shimmy_sym.nonlinear.periodic_orbit`) and harmonic balance (:func:`shimmy_sym.limit_cycles`) very near
the Hopf point; the chapter's case e = 0, V = 6.66, sigma = 3, kappa* = 0 (Sec. 6.5, Fig. 6.26).
"""
from __future__ import annotations

import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import brentq

import shimmy_sym as ss
from shimmy_sym.nonlinear.criticality import first_lyapunov, lyapunov_forms
from shimmy_sym.nonlinear.parameters import split_parameters
from shimmy_sym.stability.boundary import write_boundaries

TW = ss.model("trailing_wheel")
YL = ss.model("yaw_lateral")
SEC65 = dict(V=6.66, e=0.0, sigma=3.0, kappa=0.0)          # Sec. 6.5, Fig. 6.26


def _re(model, **p):
    """Real part of the rightmost oscillatory root of the linear model, path domain (np.roots of a_i)."""
    r = np.roots(model.coefficients(**p))
    r = r[r.imag > 0]
    if model.name == "yaw_lateral":
        r = r / p["V"]
    return float(r[np.argmax(r.real)].real)


@pytest.fixture(scope="module")
def k_crit():
    """Damping k on the oscillatory boundary at the Sec. 6.5 point (bracketed root of Re lambda)."""
    return brentq(lambda k: _re(TW, k=k, **SEC65), 0.0, 1.0, xtol=1e-15)


# ----------------------------------------------------------------------------- the formula
def test_first_lyapunov_matches_the_planar_formula():
    """x' = -w y + f, y' = w x + g: dr/dt = a r^3 with Guckenheimer-Holmes' a; Kuznetsov's l1 = 2 a / w."""
    import casadi as ca
    w = 1.3
    X = ca.SX.sym("x", 2)
    x, y = X[0], X[1]
    f = 0.4 * x**2 - 0.7 * x * y + 0.2 * y**2 + 0.5 * x**3 - 0.3 * x * y**2
    g = -0.6 * x**2 + 0.9 * x * y + 0.1 * y**2 + 0.25 * x**2 * y - 0.4 * y**3
    F = ca.vertcat(-w * y + f, w * x + g)
    J = ca.jacobian(F, X)
    H = [[ca.jacobian(J[i, :], X) for i in range(2)]]
    fun = ca.Function("f", [X], [J] + [ca.jacobian(J[i, j], X) for i in range(2) for j in range(2)])
    out = [np.array(v) for v in fun(np.zeros(2))]
    A = out[0]
    B = np.zeros((2, 2, 2))
    for i in range(2):
        for j in range(2):
            B[i, j, :] = out[1 + 2 * i + j].ravel()
    # third derivatives by hand: f_xxx = 3, f_xyy = -0.6 (and f_xxy = f_yyy = 0); g_xxy = 0.5, g_yyy = -2.4
    C = np.zeros((2, 2, 2, 2))
    for idx, v in {(0, 0, 0, 0): 3.0, (1, 1, 1, 1): -2.4}.items():
        C[idx] = v
    for perm in ((0, 1, 1), (1, 0, 1), (1, 1, 0)):
        C[(0,) + perm] = -0.6
    for perm in ((0, 0, 1), (0, 1, 0), (1, 0, 0)):
        C[(1,) + perm] = 0.5
    del H
    fxx, fxy, fyy, fxxx, fxyy = 0.8, -0.7, 0.4, 3.0, -0.6
    gxx, gxy, gyy, gxxy, gyyy = -1.2, 0.9, 0.2, 0.5, -2.4
    a = (fxxx + fxyy + gxxy + gyyy) / 16 + (fxy * (fxx + fyy) - gxy * (gxx + gyy) - fxx * gxx + fyy * gyy) / (16 * w)
    l1, c1, lam, q, p = first_lyapunov(A, B, C)
    assert lam == pytest.approx(1j * w, abs=1e-14)
    assert l1 == pytest.approx(2 * a / w, rel=1e-12)
    assert c1.real / (4 * abs(q[0]) ** 2) == pytest.approx(a, rel=1e-12)     # x amplitude r: dr/dt = a r^3


@settings(max_examples=25, deadline=None)
@given(st.floats(0.2, 5.0), st.floats(-math.pi, math.pi), st.floats(0.2, 5.0), st.floats(-math.pi, math.pi),
       st.floats(0.05, 20.0))
def test_l1_independent_of_eigenvector_normalisation_and_time_scale(s, phi, t, chi, tau):
    p = split_parameters(TW, dict(V=10.0, e=3.0, k=0.1, alpha_sl=0.1, characteristic="smooth")).linear
    A, B, C = lyapunov_forms(TW, p, 0.1, "smooth")
    l1, c1, _, q, pv = first_lyapunov(A, B, C)
    l1s, c1s, _, qs, _ = first_lyapunov(A, B, C, q=s * np.exp(1j * phi) * q, p=t * np.exp(1j * chi) * pv)
    assert l1s == pytest.approx(l1, rel=1e-9)
    assert c1s.real / abs(qs[0]) ** 2 == pytest.approx(c1.real / abs(q[0]) ** 2, rel=1e-9)
    A2, B2, C2 = lyapunov_forms(TW, p, 0.1, "smooth", time_scale=tau)     # t -> t / tau
    l1t, c1t, lam_t, _, _ = first_lyapunov(A2, B2, C2)
    assert l1t == pytest.approx(l1, rel=1e-9)
    assert c1t.real == pytest.approx(tau * c1.real, rel=1e-9)


# ----------------------------------------------------------------------------- normal form vs harmonic balance
@pytest.mark.parametrize("model, point", [
    (TW, "k=0.1 upper boundary"), (YL, "k=0.25, kappa=1, c_y=2")])
def test_normal_form_coefficient_equals_the_describing_function_route(model, point):
    """The tyre laws are odd (B = 0): the cubic coefficient of the normal form is the first-harmonic one,
    Re lambda_eq(A) = Re lambda_0 + c A^2 + O(A^4) of the equivalent system (measured agreement 3e-8)."""
    from shimmy_sym.nonlinear import criticality as cr
    if model is TW:
        fixed, x, y = dict(k=0.1), ("V", 0.05, 20), ("e", -1, 5)
    else:
        fixed, x, y = dict(k=0.25, kappa=1.0, c_y=2.0), ("e", -1, 5), ("V", 0.2, 30)
    b = [c for c in ss.trace(model, x=x, y=y, **fixed) if c.kind == "oscillatory"][-1]
    i = len(b.x) // 2
    pt = {**fixed, b.x_name: b.x[i], b.y_name: b.y[i]}
    c = ss.criticality(model, alpha_sl=0.1, characteristic="smooth", **pt)
    assert c.order == 3 and c.method == "normal form" and c.frequency == pytest.approx(b.omega_s[i], rel=1e-9)
    p = split_parameters(model, dict(alpha_sl=0.1, **pt), fifth_order=True).linear
    lam0 = complex(c.eigenvalue)
    hb = cr._describing_coefficient(model, p, 0.1, "smooth", lam0, 3)
    assert c.coefficient == pytest.approx(hb, rel=1e-6)


def test_brush_at_the_sec_6_5_point_is_soft_and_linear_in_the_distance(k_crit):
    """Sec. 6.5 (Fig. 6.26 left): with the non-linear tyre only, shimmy grows from zero below the critical damping."""
    c = ss.criticality(TW, k=k_crit, alpha_sl=0.1, characteristic="brush", **SEC65)
    assert c.kind == "supercritical" and c.order == 2 and c.coefficient < 0 and c.soft
    # harmonic balance (an independent first-harmonic solver with the limit_cycles' grid and Illinois steps) a
    # little inside the unstable side: A = -Re lambda / c to first order in the distance
    for dk in (4e-3, 1e-3):
        r = _re(TW, k=k_crit - dk, **SEC65)
        A = c.predicted_amplitude(r)
        hb = ss.limit_cycles(TW, psi_range=(A / 10, A * 10), n_grid=40, k=k_crit - dk, alpha_sl=0.1,
                             characteristic="brush", **SEC65)
        assert len(hb) == 1 and hb[0].stable
        assert hb[0].psi_amplitude / A - 1 == pytest.approx(0.0, abs=1.2 * dk / k_crit)   # O(distance)


def test_dry_friction_makes_the_onset_hard_and_play_lets_the_tyre_decide(k_crit):
    c = ss.criticality(TW, k=k_crit, alpha_sl=0.1, K=0.0035, **SEC65)
    assert c.kind == "subcritical" and c.order == 0 and c.coefficient < 0
    # equivalent damping 4K/(pi V w_s) times d Re lambda/dk: check the scaling in K (first order in K)
    c2 = ss.criticality(TW, k=k_crit, alpha_sl=0.1, K=0.007, **SEC65)
    assert c2.coefficient == pytest.approx(2 * c.coefficient, rel=1e-12)
    cp = ss.criticality(TW, k=k_crit, alpha_sl=0.1, K=0.0035, delta=0.01, **SEC65)
    cb = ss.criticality(TW, k=k_crit, alpha_sl=0.1, **SEC65)
    assert cp.kind == "supercritical" and cp.coefficient == cb.coefficient
    lin = ss.criticality(TW, k=k_crit, K=0.0035, delta=0.01, **SEC65)
    assert lin.kind == "degenerate" and lin.order is None


def test_errors_name_the_problem(k_crit):
    with pytest.raises(ValueError, match="not on an oscillatory boundary.*tol"):
        ss.criticality(TW, k=k_crit + 0.01, alpha_sl=0.1, **SEC65)
    with pytest.raises(ValueError, match="needs a non-linear element"):
        ss.criticality(TW, k=k_crit, **SEC65)
    with pytest.raises(ValueError, match="tol"):
        ss.criticality(TW, k=k_crit, alpha_sl=0.1, tol=2.0, **SEC65)
    with pytest.raises(ValueError, match="non-linear shimmy is implemented"):
        ss.criticality(ss.model("trailing_wheel", tyre="von_schlippe"), k=k_crit, alpha_sl=0.1, **SEC65)
    with pytest.raises(ValueError, match="alpha_sl"):
        ss.criticality(TW, k=k_crit, alpha_sl=-1.0, **SEC65)
    with pytest.raises(ValueError, match="needs a non-linear element"):
        ss.trace(TW, x=("V", 1, 20), y=("e", -1, 5), criticality=True)
    with pytest.raises(ValueError, match="unknown parameter"):
        ss.trace(TW, x=("V", 1, 20), y=("e", -1, 5), alpha_sl=0.1)       # non-linear names need criticality=True
    with pytest.raises(ValueError, match="criticality must be True or False"):
        ss.trace(TW, x=("V", 1, 20), y=("e", -1, 5), criticality="yes", alpha_sl=0.1)


# ----------------------------------------------------------------------------- along boundaries
def test_fig_6_2_boundaries_with_the_brush_tyre_are_soft(tmp_path):
    curves = ss.trace(TW, x=("V", 0.05, 20), y=("e", -1, 5), k=0.1, criticality=True, alpha_sl=0.1,
                      characteristic="brush")
    osc = [b for b in curves if b.kind == "oscillatory"]
    assert len(osc) == 2 and all(b.criticality_order == 2 and b.soft.all() for b in osc)
    assert curves.special_points == [] and all(b.criticality is None for b in curves if b.kind == "divergent")
    write_boundaries(curves, tmp_path / "b.csv")
    rows = (tmp_path / "b.csv").read_text().splitlines()
    assert rows[0].split(",") == ["curve", "kind", "closed", "V", "e", "omega", "omega_s", "criticality"]
    assert len(rows) == 1 + sum(len(b) for b in curves)
    first_osc = next(r for r in rows[1:] if ",oscillatory," in r)
    assert float(first_osc.split(",")[-1]) == pytest.approx(osc[0].criticality[0], rel=1e-15)
    write_boundaries(curves, tmp_path / "b.json")
    back = json.loads((tmp_path / "b.json").read_text())
    assert back[1]["criticality_order"] == 2 and len(back[1]["criticality"]) == len(osc[0])


@pytest.fixture(scope="module")
def gyroscopic():
    return ss.trace(YL, x=("e", -1, 5), y=("V", 0.2, 30), k=0.0, kappa=0.0, beta=0.2, c_y=1.0,
                    criticality=True, alpha_sl=0.1, characteristic="smooth")


def test_bautin_double_hopf_and_zero_hopf_points(gyroscopic):
    """yaw_lateral with gyroscopic coupling (Fig. 6.7-type, k = kappa* = 0): hard segments between Bautin points."""
    pts = gyroscopic.special_points
    kinds = sorted(p.kind for p in pts)
    assert kinds.count("bautin") >= 2 and "double_hopf" in kinds and "zero_hopf" in kinds
    base = dict(k=0.0, kappa=0.0, beta=0.2, c_y=1.0)
    for p in pts:
        P = {**base, "e": p.x, "V": p.y}
        r = np.roots(YL.coefficients(**P))
        if p.kind == "bautin":      # on the boundary, and c = 0 by the independent harmonic-balance route
            from shimmy_sym.nonlinear import criticality as cr
            c = ss.criticality(YL, alpha_sl=0.1, characteristic="smooth", **P)
            lin = split_parameters(YL, dict(P, alpha_sl=0.1), fifth_order=True).linear
            hb = cr._describing_coefficient(YL, lin, 0.1, "smooth", complex(c.eigenvalue), 3)
            neighbours = max(abs(np.nanmax(b.criticality)) for b in gyroscopic if b.criticality is not None)
            assert abs(hb) < 1e-6 * neighbours
        elif p.kind == "double_hopf":   # two imaginary pairs
            near = np.sort(np.abs(r.real) / np.abs(r))[:4]
            assert np.all(near < 1e-9)
        else:                            # a zero root and an imaginary pair
            assert np.min(np.abs(r)) < 1e-9 * np.max(np.abs(r))
            assert YL.coefficients(**P)[-1] == pytest.approx(0.0, abs=1e-12)
    hard = [b for b in gyroscopic if b.criticality is not None and not b.soft.all()]
    assert hard


@pytest.mark.slow
def test_chart_draws_soft_and_hard_segments(gyroscopic):
    import matplotlib
    matplotlib.use("Agg")
    from shimmy_sym.plotting.criticality import HARD_LABEL, SOFT_LABEL, draw_criticality
    ax = ss.stability_chart(YL, x=("e", -1, 5), y=("V", 0.2, 30), k=0.0, kappa=0.0, beta=0.2, c_y=1.0,
                            criticality=True, alpha_sl=0.1, characteristic="smooth", resolution=20,
                            frequency_labels=False)
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    for want in (SOFT_LABEL, HARD_LABEL, "Bautin point (criticality changes)", "double-Hopf point",
                 "zero-Hopf point"):
        assert want in labels
    from shimmy_sym.plotting.criticality import HARD_STYLE, SOFT_STYLE
    hard = [ln for ln in ax.get_lines() if ln.get_color() == HARD_STYLE["color"]]
    soft = [ln for ln in ax.get_lines() if ln.get_color() == SOFT_STYLE["color"]]
    assert hard and soft and all(ln.get_linestyle() == "--" for ln in hard)
    assert all(ln.get_linestyle() == "-" for ln in soft)
    import matplotlib.pyplot as plt
    plt.close(ax.figure)
    ax2 = draw_criticality(plt.figure().add_subplot(), gyroscopic)
    assert SOFT_LABEL in [t.get_text() for t in ax2.get_legend().get_texts()]
    plt.close("all")


# ----------------------------------------------------------------------------- shooting
@pytest.mark.parametrize("characteristic, dks", [("smooth", (1e-3, 2.5e-4)), ("brush", (4e-3, 1e-3))])
def test_cycle_amplitude_from_shooting_approaches_the_amplitude_equation(k_crit, characteristic, dks):
    """A^(m-1) = -Re lambda / c (m = 3: A^2 / distance, m = 2: A / distance) with the orbit by shooting: the
    relative error is O(distance), so it drops about 4x when the distance drops 4x (measured 5.9e-3, 1.5e-3,
    3.6e-4 smooth; 4.1e-3, 1.0e-3 brush), and the cycles are stable (soft)."""
    c = ss.criticality(TW, k=k_crit, alpha_sl=0.1, characteristic=characteristic, **SEC65)
    errs = []
    for dk in dks:
        k = k_crit - dk
        A = c.predicted_amplitude(_re(TW, k=k, **SEC65))
        o = ss.nonlinear.periodic_orbit(TW, guess=dict(psi_amplitude=A, omega=c.frequency), k=k, alpha_sl=0.1,
                                        characteristic=characteristic, **SEC65)
        assert o.stable
        errs.append(o.psi_amplitude / A - 1)
    assert abs(errs[-1]) < 2e-3
    assert 2.5 < errs[0] / errs[1] < 6


# ----------------------------------------------------------------------------- CLI
def test_cli_chart_criticality(tmp_path, monkeypatch, capsys):
    import matplotlib
    matplotlib.use("Agg")
    from shimmy_sym import cli
    from shimmy_sym.plotting import charts
    seen = {}
    real = charts.stability_chart

    def spy(*args, **kwargs):
        seen.update(kwargs)
        return real(*args, **kwargs)
    monkeypatch.setattr(charts, "stability_chart", spy)
    out = tmp_path / "c.png"
    assert cli.main(["chart", "trailing_wheel", "--x", "V=0.05:20", "--y", "e=-1:5", "--set", "k=0.1",
                     "--criticality", "--alpha-sl", "0.1", "--characteristic", "smooth", "--resolution", "20",
                     "-o", str(out), "--quiet"]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert seen["criticality"] is True and seen["alpha_sl"] == 0.1 and seen["characteristic"] == "smooth"
    for argv, msg in ((["--alpha-sl", "0.1"], "apply with --criticality only"),
                      (["--criticality"], "needs a non-linear element")):
        with pytest.raises(SystemExit) as exc:
            cli.main(["chart", "trailing_wheel", "--x", "V=0.05:20", "--y", "e=-1:5", "-o", str(out), *argv])
        assert exc.value.code == 2 and msg in capsys.readouterr().err


# ----------------------------------------------------------------------------- hard onset (yaw_lateral)
GYRO = dict(k=0.0, kappa=0.0, beta=0.2, c_y=1.0, V=15.368)     # a hard segment of the Fig. 6.2c right panel


@pytest.fixture(scope="module")
def hard_point():
    e_b = brentq(lambda e: _re(YL, e=e, **GYRO), 4.3, 4.5, xtol=1e-14)
    return e_b, ss.criticality(YL, e=e_b, alpha_sl=0.3, characteristic="smooth", **GYRO)


@pytest.mark.slow
def test_hard_onset_has_the_unstable_cycle_of_harmonic_balance_on_the_stable_side(hard_point):
    """Subcritical: A^2 = -Re lambda / c > 0 on the linearly stable side, an unstable cycle there; the fifth-order
    harmonic balance (mode-shape fixed point, H_4 = 0) finds it, error O(distance) (measured 1.3e-2, 3.1e-3)."""
    e_b, c = hard_point
    assert c.kind == "subcritical" and c.coefficient > 0 and c.l1 > 0
    errs = []
    for de in (0.01, 0.0025):
        r = _re(YL, e=e_b + de, **GYRO)
        assert r < 0                                           # the stable side
        A = c.predicted_amplitude(r)
        hb = ss.limit_cycles(YL, psi_range=(A / 4, A * 4), n_grid=30, e=e_b + de, alpha_sl=0.3,
                             characteristic="smooth", **GYRO)
        assert len(hb) == 1 and not hb[0].stable
        errs.append(hb[0].psi_amplitude / A - 1)
        assert c.predicted_amplitude(_re(YL, e=e_b - de, **GYRO)) != c.predicted_amplitude(_re(YL, e=e_b - de, **GYRO))
    assert abs(errs[-1]) < 1e-2 and 2.5 < errs[0] / errs[1] < 6


def _envelope_rate(tr, s_from):
    """Growth rate d ln A / ds of the psi peaks after s_from (least squares), and their geometric mean."""
    x, s = np.abs(tr.psi), tr.s
    pk = (x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:])
    ps, pa = s[1:-1][pk], x[1:-1][pk]
    sel = ps > s_from
    return np.polyfit(ps[sel], np.log(pa[sel]), 1)[0], float(np.exp(np.mean(np.log(pa[sel]))))


@pytest.mark.slow
def test_simulation_soft_settles_small_hard_grows_faster_than_linear(k_crit, hard_point):
    """A perturbation on the unstable side.  Soft (trailing wheel, brush): settles on the small cycle of the
    amplitude equation (k_crit - 0.02: 7 % from the boundary, so to O(7 %)).  Hard (yaw_lateral, smooth, 0.03
    inside): the amplitude grows faster than the linear rate, by c A^2 of the amplitude equation (measured
    excess 2.18e-5 against 2.24e-5 predicted)."""
    dk = 0.02
    soft = ss.criticality(TW, k=k_crit, alpha_sl=0.3, characteristic="brush", **SEC65)
    A = soft.predicted_amplitude(_re(TW, k=k_crit - dk, **SEC65))
    tr = ss.simulate(TW, 1e-3, 8000, k=k_crit - dk, alpha_sl=0.3, characteristic="brush", **SEC65)
    assert tr.amplitude(0.1) == pytest.approx(A, rel=0.15)
    e_b, hard = hard_point
    r = _re(YL, e=e_b - 0.03, **GYRO)
    assert r > 0
    tr = ss.simulate(YL, 0.05, 3000, e=e_b - 0.03, alpha_sl=0.3, characteristic="smooth", **GYRO)
    rate, Am = _envelope_rate(tr, 1000.0)     # the other pair (Re -0.011 per a_o) has decayed by then
    assert rate > r
    assert (rate - r) / (hard.coefficient * Am ** 2) == pytest.approx(1.0, abs=0.15)


# ----------------------------------------------------------------------------- friction, single point
def test_friction_coefficient_equals_the_equivalent_system_at_small_K(k_crit, hard_point):
    """Order 0: A (Re lambda_eq(A) - Re lambda_0) -> c for a small friction moment, with the equivalent systems of
    harmonic balance ((6.85) in (6.88); the fifth-order parameters of limit_cycles) - the friction is first order
    in K, so at K = 1e-6 and A = 0.01 (k* / k ~ 1e-4) the difference is second order (< 1e-3 relative)."""
    from shimmy_sym.nonlinear.harmonic_balance import equivalent_parameters_fifth, equivalent_system
    K, A = 1e-6, 0.01
    c = ss.criticality(TW, k=k_crit, alpha_sl=0.3, K=K, **SEC65)
    p = split_parameters(TW, dict(k=k_crit, **SEC65)).linear
    w = c.frequency
    coef, _, _ = equivalent_system(TW, p, None, K, 0.0, "brush", np.array([A]), np.array([w]))
    r = np.roots(coef[0])
    re_eq = float(r[np.argmin(np.abs(r - 1j * w))].real)
    assert A * re_eq == pytest.approx(c.coefficient, rel=1e-3)
    e_b, _ = hard_point
    cy = ss.criticality(YL, e=e_b, K=K, **GYRO)
    assert cy.kind == "subcritical" and cy.order == 0
    py = split_parameters(YL, dict(e=e_b, **GYRO), fifth_order=True).linear
    q, scale = equivalent_parameters_fifth(YL, py, None, K, "brush", A, A, cy.omega)
    r = np.roots(YL.coefficients(**q)) * scale / py["V"]
    re_eq = float(r[np.argmin(np.abs(r - 1j * cy.frequency))].real)
    assert A * re_eq == pytest.approx(cy.coefficient, rel=1e-3)


def test_single_point_tyre_normal_form_equals_harmonic_balance():
    from shimmy_sym.nonlinear import criticality as cr
    sp = ss.model("trailing_wheel", "single_point")
    b = [c for c in ss.trace(sp, x=("V", 0.05, 20), y=("e", -1, 5), k=0.1) if c.kind == "oscillatory"][-1]
    i = len(b.x) // 3
    pt = dict(k=0.1, V=b.x[i], e=b.y[i])
    c = ss.criticality(sp, alpha_sl=0.2, characteristic="smooth", **pt)
    p = split_parameters(sp, dict(pt)).linear
    assert c.coefficient == pytest.approx(cr._describing_coefficient(sp, p, 0.2, "smooth", complex(c.eigenvalue), 3),
                                          rel=1e-6)


def test_criticality_plot_draws_the_cycle_branch(k_crit):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    c = ss.criticality(TW, k=k_crit, alpha_sl=0.3, **SEC65)
    ax = c.plot()
    x, y = ax.get_lines()[0].get_data()
    assert ax.get_lines()[0].get_linestyle() == "-"
    assert np.all(np.isnan(y[x < 0])) and np.allclose(y[x > 0], -x[x > 0] / c.coefficient)
    hard = ss.criticality(TW, k=k_crit, alpha_sl=0.3, K=0.0035, **SEC65)
    ln = hard.plot().get_lines()[0]
    assert ln.get_linestyle() == "--"
    plt.close("all")


def test_bogdanov_takens_points_where_6_88_has_a_double_zero_root():
    """(6.88) with k = kappa* = 0, linear tyre: a_3 = e + t + c_psi, a_2 = sigma c_psi + (e + t)(e - a); a double
    zero root (a_3 = a_2 = 0) at e = -t, c_psi = 0 and at e = a + sigma = 4, c_psi = -(e + t) = -4.5."""
    curves = ss.trace(TW, x=("e", -1, 6), y=("c_psi", -6, 2), V=5.0, k=0.0, criticality=True, alpha_sl=0.3,
                      characteristic="smooth")
    bt = sorted((p.x, p.y) for p in curves.special_points if p.kind == "bogdanov_takens")
    assert len(bt) == 2
    assert bt[0] == pytest.approx((-0.5, 0.0), abs=1e-9)
    assert bt[1] == pytest.approx((4.0, -4.5), abs=1e-9)
