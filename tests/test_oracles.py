"""Independent oracles (issue 19, item 1).

Every oracle here is written from the printed equations of motion *with numbers*, in numpy, by hand:
no sympy, nothing derived by the package.  The equations are those of the chapter text

* trailing wheel (6.1)-(6.9) with the gyroscopic couple (6.23) (``M_gyr = -C_gyr V^2 dF_y/ds``),
* rigid wheel (6.25), (6.26), (6.29) with ``M_z = 0``, ``a = 0`` (6.30),
* yaw-lateral (6.37)-(6.39) with the tyre (6.2)-(6.7),

assembled as a Laplace matrix ``M(s)`` in the *time* Laplace variable s [rad/s] (``d/dt -> s``,
``d/ds = (1/V) d/dt -> s/V``), one row per printed equation, one column per unknown.  Its determinant is
compared with the model's characteristic polynomial at random complex points, after the variable change of
(6.12) (``p = s a_o / V``) or (6.40) (``s_ = s sqrt(I_z/(C_Falpha a_o))``), as a ratio that must be the same
constant at every point (both polynomials are normalised differently; the ratio removes that).

The SI workflow is checked against a first-order (descriptor) state space in SI units written from the same
equations: its generalised eigenvalues [rad/s] against the model's roots converted with the time scale of
:class:`shimmy_sym.units.Parameters`.

Tolerances: the determinants are evaluated in double precision from entries of size up to ~1e6 (SI); the
ratio test allows 1e-8 relative spread (observed ~1e-13, see the report of issue 19).  Eigenvalues: 1e-7
relative to the largest root (conditioning of generalised eigenvalues of an SI-scaled pencil).
"""
import csv
import json

import numpy as np
import pytest
from scipy.linalg import eig

import shimmy_sym as ss
from shimmy_sym.units import Parameters

RNG_SEEDS = range(6)


# ----------------------------------------------------------------------------- hand-written Laplace matrices
def trailing_wheel_matrix(s, *, I, k, c_psi, e, C_F, C_M, kappa, sigma, a, V, C_gyr=0.0, tyre="straight_tangent"):
    """(6.1)-(6.9), (6.23) in SI; unknowns [psi, ybar, F_y, M_z, alpha', v_1, M_gyr]."""
    if tyre == "single_point":          # text under (6.13): a = 0 and relaxation length sigma + a
        a, sigma = 0.0, sigma + a
    d_ds = s / V
    return np.array([
        # (6.1)  I psi'' + k psi' + c_psi psi + F_y e - M_z - M_gyr = 0
        [I * s**2 + k * s + c_psi, 0, e, -1, 0, 0, -1],
        # (6.2)  F_y - C_Falpha alpha' = 0
        [0, 0, 1, 0, -C_F, 0, 0],
        # (6.3)-(6.5)  M_z + C_Malpha alpha' + kappa* dpsi/ds = 0
        [kappa * d_ds, 0, 0, 1, C_M, 0, 0],
        # (6.6)  alpha' - v_1/sigma = 0
        [0, 0, 0, 0, 1, -1 / sigma, 0],
        # (6.7)  dv_1/ds + v_1/sigma - psi + a dpsi/ds + dybar/ds = 0
        [-1 + a * d_ds, d_ds, 0, 0, 0, d_ds + 1 / sigma, 0],
        # (6.9)  ybar + e psi = 0
        [e, 1, 0, 0, 0, 0, 0],
        # (6.23)  M_gyr + C_gyr V^2 dF_y/ds = 0
        [0, 0, C_gyr * V**2 * d_ds, 0, 0, 0, 1],
    ], dtype=complex)


def rigid_wheel_matrix(s, *, I_star, m_A, m_B, e, V, k, c_psi, c_y):
    """(6.25), (6.26), (6.29) with M_z = 0; unknowns [psi, y, F_y]."""
    return np.array([
        [-m_A * e * s**2, m_A * s**2 + m_B * s**2 + c_y, -1],                         # (6.25)
        [m_A * e * e * s**2 + I_star * s**2 + k * s + c_psi, -m_A * e * s**2, e],     # (6.26)
        [1 + e * s / V, -s / V, 0],                                                   # (6.29)
    ], dtype=complex)


def yaw_lateral_matrix(s, *, I_z, m, f, k, k_y, c_psi, c_y, beta, zeta, e, C_F, C_M, kappa, sigma, a, V):
    """(6.37), (6.38), (6.2)-(6.7), (6.39) in SI; unknowns [psi, y, ybar, F_y, M_z, alpha', v_1]."""
    d_ds = s / V
    return np.array([
        # (6.37)  m(y'' - f psi'') + k_y y' + c_y y - m beta V psi' - zeta F_y = 0
        [-m * f * s**2 - m * beta * V * s, m * s**2 + k_y * s + c_y, 0, -zeta, 0, 0, 0],
        # (6.38)  I_z psi'' + k psi' + c_psi psi + m beta V y' + f k_y y' + f c_y y + F_y (e - f) - M_z = 0
        [I_z * s**2 + k * s + c_psi, m * beta * V * s + f * k_y * s + f * c_y, 0, e - f, -1, 0, 0],
        [0, 0, 0, 1, 0, -C_F, 0],                                   # (6.2)
        [kappa * d_ds, 0, 0, 0, 1, C_M, 0],                         # (6.3)-(6.5)
        [0, 0, 0, 0, 0, 1, -1 / sigma],                             # (6.6)
        [-1 + a * d_ds, 0, d_ds, 0, 0, 0, d_ds + 1 / sigma],        # (6.7) with the contact centre ybar
        [e, -zeta, 1, 0, 0, 0, 0],                                  # (6.39)  ybar = zeta y - e psi
    ], dtype=complex)


def poly_at(coeffs, x):
    """sum a_i x^(n-i), coefficients highest power first."""
    return np.polyval(np.asarray(coeffs, dtype=float), x)


def assert_constant_ratio(det_values, poly_values, rtol=1e-8):
    """det M(s_j) / P(x_j) is the same non-zero constant at all points: returns the largest relative spread."""
    ratio = np.asarray(det_values) / np.asarray(poly_values)
    spread = np.max(np.abs(ratio - ratio[0])) / abs(ratio[0])
    assert abs(ratio[0]) > 0 and spread < rtol, (spread, ratio)
    return spread


def random_points(rng, scale, n=8):
    """Random complex points of modulus ~ scale (inside and off the imaginary axis)."""
    return scale * (rng.uniform(-2, 2, n) + 1j * rng.uniform(-2, 2, n))


# ----------------------------------------------------------------------------- random SI configurations
def si_trailing(rng):
    a = rng.uniform(0.05, 0.2)
    C_F = rng.uniform(3e4, 1.2e5)
    return dict(a=a, a_o=a * rng.uniform(0.7, 1.4), sigma=a * rng.uniform(2, 4), C_F=C_F,
                C_M=C_F * a * rng.uniform(0.2, 0.8), I=rng.uniform(1, 10), e=a * rng.uniform(-1.5, 5),
                k=rng.uniform(0, 300), c_psi=rng.uniform(0, 2e4), kappa=C_F * a**2 * rng.uniform(0, 0.5),
                V=rng.uniform(2, 60), C_gyr=rng.uniform(-1e-4, 3e-4))


def si_yaw_lateral(rng):
    p = si_trailing(rng)
    del p["I"], p["C_gyr"]
    a = p["a"]
    p.update(I_z=rng.uniform(1, 10), m=rng.uniform(5, 80), f=a * rng.uniform(-1, 3), k_y=rng.uniform(0, 2000),
             c_y=rng.uniform(1e4, 1e6), I_p=rng.uniform(0.1, 2), r=rng.uniform(0.15, 0.5))
    p["h"] = p["r"] * rng.uniform(1.5, 6)
    p["beta"] = p["I_p"] / (p["m"] * p["r"] * p["h"])            # (6.35)
    p["zeta"] = p["h"] / (p["h"] - p["r"])                        # (6.36)
    return p


def nd_trailing(p):
    """(6.10) by hand (reference a_o, I, C_Falpha); C_gyr by (6.24) with the reference length a_o."""
    a_o, C, I = p["a_o"], p["C_F"], p["I"]
    return dict(a=p["a"] / a_o, sigma=p["sigma"] / a_o, t=p["C_M"] / (a_o * C), e=p["e"] / a_o,
                V=p["V"] * np.sqrt(I / (C * a_o**3)), kappa=p["kappa"] / (C * a_o**2),
                k=p["k"] / np.sqrt(I * C * a_o), c_psi=p["c_psi"] / (C * a_o), C_gyr=p["C_gyr"] * a_o * C / I)


def nd_yaw_lateral(p):
    """(6.40) by hand (reference a_o, I_z, C_Falpha).  k_y is not in (6.40): its group follows from dividing
    (6.37) by C_Falpha with y = a_o y_, t = T t_ (T = sqrt(I_z/(C_Falpha a_o))): k_y_ = k_y a_o / (T C_Falpha)."""
    a_o, C, I = p["a_o"], p["C_F"], p["I_z"]
    T = np.sqrt(I / (C * a_o))
    return dict(a=p["a"] / a_o, sigma=p["sigma"] / a_o, t=p["C_M"] / (a_o * C), e=p["e"] / a_o,
                f=p["f"] / a_o, V=p["V"] * np.sqrt(I / (C * a_o**3)), kappa=p["kappa"] / (C * a_o**2),
                k=p["k"] / np.sqrt(I * C * a_o), c_psi=p["c_psi"] / (C * a_o), c_y=p["c_y"] * a_o / C,
                m=p["m"] * a_o**2 / I, k_y=p["k_y"] * a_o / (T * C), beta=p["beta"], zeta=p["zeta"])


def tw_args(p):
    return {k: p[k] for k in ("I", "k", "c_psi", "e", "C_F", "C_M", "kappa", "sigma", "a", "V", "C_gyr")}


def yl_args(p):
    return {k: p[k] for k in ("I_z", "m", "f", "k", "k_y", "c_psi", "c_y", "beta", "zeta", "e", "C_F", "C_M",
                              "kappa", "sigma", "a", "V")}


# ----------------------------------------------------------------------------- characteristic polynomials
@pytest.mark.parametrize("tyre", ["straight_tangent", "single_point"])
@pytest.mark.parametrize("seed", RNG_SEEDS)
def test_trailing_wheel_polynomial_equals_hand_determinant(tyre, seed):
    rng = np.random.default_rng(100 + seed)
    p = si_trailing(rng)
    nd = nd_trailing(p)
    model = ss.model("trailing_wheel", tyre)
    coeffs = model.coefficients(**nd)
    s = random_points(rng, p["V"] / p["a_o"])
    dets = [np.linalg.det(trailing_wheel_matrix(x, tyre=tyre, **tw_args(p))) for x in s]
    assert_constant_ratio(dets, poly_at(coeffs, s * p["a_o"] / p["V"]))       # (6.12): p = s a_o / V


@pytest.mark.parametrize("seed", RNG_SEEDS)
def test_rigid_wheel_polynomial_equals_hand_determinant(seed):
    """m_A is not a parameter of the model: the determinant must not depend on it (text under (6.31))."""
    rng = np.random.default_rng(200 + seed)
    p = dict(I_star=rng.uniform(-1, 5), m_B=rng.uniform(1, 20), e=rng.uniform(-0.3, 0.5), V=rng.uniform(1, 40),
             k=rng.uniform(0, 50), c_psi=rng.uniform(0, 1e4), c_y=rng.uniform(1e3, 1e5))
    coeffs = ss.model("rigid_wheel").coefficients(**p)
    s = random_points(rng, 10.0)
    for m_A in (0.0, rng.uniform(0.5, 30)):
        dets = [np.linalg.det(rigid_wheel_matrix(x, m_A=m_A, **p)) for x in s]
        assert_constant_ratio(dets, poly_at(coeffs, s))


@pytest.mark.parametrize("seed", RNG_SEEDS)
def test_yaw_lateral_polynomial_equals_hand_determinant(seed):
    """All of (6.37)-(6.39): f, k_y, beta_gyr, zeta_h included (the book prints the coefficients only for
    f = k_y = 0)."""
    rng = np.random.default_rng(300 + seed)
    p = si_yaw_lateral(rng)
    nd = nd_yaw_lateral(p)
    coeffs = ss.model("yaw_lateral").coefficients(**nd)
    T = np.sqrt(p["I_z"] / (p["C_F"] * p["a_o"]))
    s = random_points(rng, 1 / T)
    dets = [np.linalg.det(yaw_lateral_matrix(x, **yl_args(p))) for x in s]
    assert_constant_ratio(dets, poly_at(coeffs, s * T))                         # (6.40): s_ = s T


def test_user_model_polynomial_equals_hand_determinant():
    """A user model (the yaw-lateral system written with the public definition API) against the same
    hand-written matrix (its parameters are the non-dimensional groups: C_Falpha = a_o = I_z = 1)."""
    from tests.test_user_models import user_yaw_lateral
    from shimmy_sym.symbolic import define as D
    m = D.build(user_yaw_lateral())
    rng = np.random.default_rng(400)
    for _ in range(3):
        nd = dict(a=rng.uniform(0, 1.5), sigma=rng.uniform(1, 5), t=rng.uniform(0, 1), e=rng.uniform(-1, 4),
                  V=rng.uniform(0.3, 20), k=rng.uniform(0, 1), kappa=rng.uniform(0, 1), c_psi=rng.uniform(0, 3),
                  c_y=rng.uniform(0, 5), m=rng.uniform(0.1, 3), beta=rng.uniform(-0.4, 0.4),
                  zeta=rng.uniform(0.6, 1.4), f=rng.uniform(-1, 2), k_y=rng.uniform(0, 1))
        hand = dict(I_z=1.0, C_F=1.0, C_M=nd["t"], **{k: v for k, v in nd.items() if k != "t"})
        s = random_points(rng, 1.0)
        dets = [np.linalg.det(yaw_lateral_matrix(x, **hand)) for x in s]
        assert_constant_ratio(dets, poly_at(m.coefficients(**nd), s))


# ----------------------------------------------------------------------------- SI state space
def trailing_wheel_pencil(I, k, c_psi, e, C_F, C_M, kappa, sigma, a, V, C_gyr=0.0):
    """(6.1)-(6.9), (6.23) as E x' = A x in SI, x = [psi, dpsi/dt, v_1] (time in s)."""
    F = C_F / sigma               # F_y = C_F v_1 / sigma;  M_z = -C_M v_1/sigma - kappa psi'/V
    E = np.array([[1, 0, 0],
                  # I psi'' + C_gyr V dF_y/dt = -k psi' - c_psi psi - e F_y + M_z
                  [0, I, C_gyr * V * F],
                  [0, 0, 1]], dtype=float)
    A = np.array([[0, 1, 0],
                  [-c_psi, -k - kappa / V, -(e * F + C_M / sigma)],
                  # v_1' = V psi - a psi' - ybar' - V v_1/sigma, ybar' = -e psi'
                  [V, -a + e, -V / sigma]], dtype=float)
    return E, A


def yaw_lateral_pencil(I_z, m, f, k, k_y, c_psi, c_y, beta, zeta, e, C_F, C_M, kappa, sigma, a, V):
    """(6.37)-(6.39) as E x' = A x in SI, x = [psi, psi', y, y', v_1]."""
    F = C_F / sigma
    E = np.eye(5)
    E[1, 1], E[3, 3], E[3, 1] = I_z, m, -m * f
    A = np.zeros((5, 5))
    A[0, 1] = 1
    A[2, 3] = 1
    # I_z psi'' = -(k + kappa/V) psi' - c_psi psi - (m beta V + f k_y) y' - f c_y y - (e - f) F_y - C_M v_1/sigma
    A[1] = [-c_psi, -k - kappa / V, -f * c_y, -m * beta * V - f * k_y, -(e - f) * F - C_M / sigma]
    # m y'' - m f psi'' = -k_y y' - c_y y + m beta V psi' + zeta F_y
    A[3] = [0, m * beta * V, -c_y, -k_y, zeta * F]
    # v_1' = V psi - a psi' - ybar' - V v_1/sigma, ybar = zeta y - e psi
    A[4] = [V, -a + e, 0, -zeta, -V / sigma]
    return E, A


def sorted_roots(r):
    r = np.asarray(r)
    r = r[np.isfinite(r)]
    return r[np.lexsort((np.round(r.imag, 6), np.round(r.real, 6)))]


def assert_same_roots(got, want, rtol=1e-7):
    got, want = sorted_roots(got), sorted_roots(want)
    assert len(got) == len(want)
    scale = np.max(np.abs(want))
    # match greedily (sorting complex roots is fragile near equal real parts)
    remaining = list(got)
    worst = 0.0
    for w in want:
        j = int(np.argmin([abs(g - w) for g in remaining]))
        worst = max(worst, abs(remaining.pop(j) - w) / scale)
    assert worst < rtol, (worst, got, want)
    return worst


def si_quantities(p, *, model):
    q = dict(a=p["a"], a_ref=p["a_o"], sigma=p["sigma"], C_Falpha=p["C_F"], C_Malpha=p["C_M"], e=p["e"],
             k=p["k"], c_psi=p["c_psi"], kappa=p["kappa"], V=p["V"])
    if model == "yaw_lateral":
        q.update(I_z=p["I_z"], m=p["m"], f=p["f"], k_y=p["k_y"], c_y=p["c_y"], I_p=p["I_p"], r=p["r"], h=p["h"])
    return q


@pytest.mark.parametrize("seed", RNG_SEEDS)
def test_si_trailing_wheel_eigenvalues(seed):
    rng = np.random.default_rng(500 + seed)
    p = si_trailing(rng)
    params = Parameters(**si_quantities(p, model="trailing_wheel"), I=p["I"], C_gyr=p["C_gyr"])
    model = ss.model("trailing_wheel")
    nd = params.nondimensional("trailing_wheel")
    p_roots = model.eigenvalues(**nd)                          # per unit non-dimensional distance
    s_roots = params.time_frequency(nd["V"] * p_roots)         # path_to_time, then the (6.10) time scale
    E, A = trailing_wheel_pencil(**tw_args(p))
    assert_same_roots(s_roots, eig(A, E, right=False))


@pytest.mark.parametrize("seed", RNG_SEEDS)
def test_si_trailing_wheel_inertia_includes_caster(seed):
    """I = I_z + m e^2 (text after Fig. 6.4): the SI oracle uses that inertia, the set gives I_z and m."""
    rng = np.random.default_rng(600 + seed)
    p = si_trailing(rng)
    I_z, m = rng.uniform(0.5, 5), rng.uniform(5, 60)
    p["I"] = I_z + m * p["e"] ** 2
    p["C_gyr"] = 0.0
    params = Parameters(inertia_includes_caster=True, **si_quantities(p, model="trailing_wheel"), I_z=I_z, m=m)
    nd = params.nondimensional("trailing_wheel")
    roots = ss.model("trailing_wheel").eigenvalues(**nd)
    s_roots = params.time_frequency(nd["V"] * roots, e=p["e"])
    E, A = trailing_wheel_pencil(**tw_args(p))
    assert_same_roots(s_roots, eig(A, E, right=False))


@pytest.mark.parametrize("seed", RNG_SEEDS)
def test_si_yaw_lateral_eigenvalues(seed):
    rng = np.random.default_rng(700 + seed)
    p = si_yaw_lateral(rng)
    params = Parameters(**si_quantities(p, model="yaw_lateral"))
    nd = params.nondimensional("yaw_lateral")
    s_roots = params.time_frequency(ss.model("yaw_lateral").eigenvalues(**nd), model="yaw_lateral")
    E, A = yaw_lateral_pencil(**yl_args(p))
    assert_same_roots(s_roots, eig(A, E, right=False))


def test_si_yaw_lateral_without_camber_axis_data():
    """Without I_p, r, h: beta = 0, zeta = 1 (the model's defaults) in the SI oracle too."""
    rng = np.random.default_rng(800)
    p = si_yaw_lateral(rng)
    p.update(beta=0.0, zeta=1.0)
    q = si_quantities(p, model="yaw_lateral")
    for key in ("I_p", "r", "h"):
        del q[key]
    params = Parameters(**q)
    nd = params.nondimensional("yaw_lateral")
    s_roots = params.time_frequency(ss.model("yaw_lateral").eigenvalues(**nd), model="yaw_lateral")
    assert_same_roots(s_roots, eig(*yaw_lateral_pencil(**yl_args(p))[::-1], right=False))


# ----------------------------------------------------------------------------- file outputs
def test_cli_boundary_csv_and_json_equal_the_tracer(tmp_path):
    """Every column of the CSV and every key of the JSON is the tracer's own value (repr round trip: exact)."""
    from shimmy_sym.cli import main
    from shimmy_sym.stability.tracing import trace
    args = ["boundary", "trailing_wheel", "--x", "e=-1:5", "--y", "V=0.1:12", "--set", "k=0.2", "--quiet"]
    curves = trace(ss.model("trailing_wheel"), x=("e", -1, 5), y=("V", 0.1, 12), k=0.2, seed_grid=41)
    assert {b.kind for b in curves} == {"oscillatory", "divergent"}
    assert main(args + ["-o", str(tmp_path / "b.csv")]) == 0
    with (tmp_path / "b.csv").open() as fh:
        rows = list(csv.DictReader(fh))
    assert list(rows[0])[:5] == ["curve", "kind", "closed", "e", "V"]     # columns named after the axes
    for name, column in (("x", "e"), ("y", "V"), ("omega", "omega"), ("omega_s", "omega_s")):
        got = np.array([float(r[column]) for r in rows])
        want = np.concatenate([getattr(b, name) for b in curves])
        np.testing.assert_array_equal(got, want, err_msg=name)
    kinds = [r["kind"] for r in rows]
    assert kinds == [b.kind for b in curves for _ in range(len(b))]
    # the oscillatory rows are on H_2 = 0 (6.19): a value check independent of the tracer
    osc = [r for r in rows if r["kind"] == "oscillatory"]
    e, V = np.array([float(r["e"]) for r in osc]), np.array([float(r["V"]) for r in osc])
    t, a, sigma, k = 0.5, 1.0, 3.0, 0.2
    a2 = k * V + sigma * 0 + (e + t) * (e - a)
    H2 = a2 * (V**2 + sigma * k * V) - sigma * V**2 * (e + t)
    assert np.max(np.abs(H2) / (1 + V**2 * (1 + np.abs(e)) ** 2)) < 1e-6
    # and omega_s^2 = a_3/a_1 (6.22) at those points
    ws = np.array([float(r["omega_s"]) for r in osc])
    np.testing.assert_allclose(ws**2, (e + t) / (V**2 + sigma * k * V), rtol=1e-6)
    assert main(args + ["-o", str(tmp_path / "b.json")]) == 0
    data = json.loads((tmp_path / "b.json").read_text())
    assert len(data) == len(curves)
    for d, b in zip(data, curves):
        assert d["kind"] == b.kind and d["closed"] == b.closed
        for name in ("x", "y", "omega", "omega_s"):
            np.testing.assert_array_equal(d[name], getattr(b, name))


def test_chart_shading_equals_is_stable_fraction(tmp_path):
    """The rendered chart's shaded pixel fraction equals the fraction of grid points is_stable calls unstable.

    The chart (no boundary lines: only the shading) is rendered without axes decoration into a known pixel
    box; a pixel counts as shaded when it differs from the white background.  Tolerance: the boundary of
    the unstable area is a curve across the 300 x 300 px box, contouring interpolates between grid nodes:
    a strip of ~2 px along the boundary (its length < 4 box widths) may go either way -> 4 * 2 * 300 px
    out of 90000 ~ 3 %.
    """
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from shimmy_sym.plotting.charts import stability_chart
    model = ss.model("trailing_wheel")
    fig = plt.figure(figsize=(3, 3), dpi=100)
    ax = fig.add_axes([0, 0, 1, 1])
    res = 120
    stability_chart(model, x=("e", -1.5, 5), y=("V", 0.1, 10), ax=ax, resolution=res, frequency_labels=False,
                    color="none", k=0.1, c_psi=0.5)
    for line in ax.lines:
        line.set_visible(False)
    for text in ax.texts:
        text.set_visible(False)
    ax.set_axis_off()
    fig.canvas.draw()
    img = np.asarray(fig.canvas.buffer_rgba())[..., :3].astype(int)
    plt.close(fig)
    assert img.shape[:2] == (300, 300)
    shaded = np.any(np.abs(img - 255) > 8, axis=-1).mean()
    E, V = np.meshgrid(np.linspace(-1.5, 5, 600), np.linspace(0.1, 10, 600))
    unstable = 1 - model.is_stable(e=E, V=V, k=0.1, c_psi=0.5).mean()
    assert 0.1 < unstable < 0.9                            # a chart with both areas
    assert abs(shaded - unstable) < 0.03, (shaded, unstable)


# ----------------------------------------------------------------------------- frequencies on the boundaries
def test_dimensional_boundary_frequency_speed_wavelength_from_the_si_pencil():
    """Replaces the definitional checks of tests/test_units.py (frequency == omega/2pi, speed == x): at each
    point of a dimensional boundary (V [m/s], e [m]) the hand-written SI state space has its rightmost pair on
    the imaginary axis at +-i omega with omega = 2 pi * frequency [Hz]; the wavelength is V / frequency and the
    path frequency omega / V [rad/m]; I = I_z + m e^2 varies along the curve."""
    from shimmy_sym.dimensional import trace_dimensional
    I_z, m, a, C = 2.0, 20.0, 0.14, 70000.0
    params = Parameters(inertia_includes_caster=True, a=a, sigma=3 * a, t=0.5 * a, I_z=I_z, m=m, C_Falpha=C,
                        k=40.0, kappa=0.3 * C * a**2)
    curves = trace_dimensional(params, "trailing_wheel", x=("V", 2.0, 40.0), y=("e", -0.1, 0.6))
    osc = [b for b in curves if b.kind == "oscillatory"]
    assert osc
    worst = 0.0
    for b in osc:
        for j in range(0, len(b), max(1, len(b) // 12)):
            V, e = b.x[j], b.y[j]
            E, A = trailing_wheel_pencil(I=I_z + m * e**2, k=40.0, c_psi=0.0, e=e, C_F=C, C_M=0.5 * a * C,
                                         kappa=0.3 * C * a**2, sigma=3 * a, a=a, V=V)
            lam = eig(A, E, right=False)
            top = lam[np.argmax(lam.real)]
            worst = max(worst, abs(top.real) / abs(top))
            assert abs(abs(top.imag) - 2 * np.pi * b.frequency[j]) < 1e-6 * abs(top)
            assert b.speed[j] == V
            assert b.wavelength[j] == pytest.approx(V / b.frequency[j], rel=1e-9)
            assert b.omega_s[j] == pytest.approx(abs(top.imag) / V, rel=1e-6)
    assert worst < 1e-6


@pytest.mark.parametrize("name", ["trailing_wheel", "yaw_lateral"])
def test_boundary_frequencies_from_the_hand_pencil(name):
    """Replaces tests/test_tracing.py's omega_s == omega / V: the traced omega (non-dimensional time) is the
    imaginary part of the hand pencil's neutral pair (references C_Falpha = a_o = I = 1), and omega_s is
    that divided by V_ (trailing wheel (6.12)) -- (6.22) is checked on the trailing wheel elsewhere."""
    from shimmy_sym.stability.tracing import trace
    fixed = dict(k=0.2, kappa=0.3) if name == "trailing_wheel" else dict(k=0.1, kappa=0.5, c_y=2.0, beta=0.2)
    curves = trace(ss.model(name), x=("e", -1, 5), y=("V", 0.3, 20), **fixed)
    osc = [b for b in curves if b.kind == "oscillatory"]
    assert osc
    for b in osc:
        for j in range(0, len(b), max(1, len(b) // 10)):
            e, V = b.x[j], b.y[j]
            if name == "trailing_wheel":
                E, A = trailing_wheel_pencil(I=1.0, c_psi=0.0, e=e, C_F=1.0, C_M=0.5, sigma=3.0, a=1.0, V=V,
                                             **fixed)
            else:
                E, A = yaw_lateral_pencil(I_z=1.0, m=0.5, f=0.0, k_y=0.0, c_psi=0.0, zeta=1.0, e=e, C_F=1.0,
                                          C_M=0.5, sigma=3.0, a=1.0, V=V, **fixed)
            lam = eig(A, E, right=False)
            near = lam[np.argmin(np.abs(lam - 1j * b.omega[j]))]
            assert abs(near - 1j * b.omega[j]) < 1e-6 * max(1.0, abs(near)), (e, V, near, b.omega[j])
            assert b.omega_s[j] == pytest.approx(abs(near.imag) / V, rel=1e-6)


def test_state_space_eigenvalues_equal_the_hand_pencil():
    """The Laplace-matrix path (state_space, mode_shapes) against the hand-written SI-free pencils: eig(A) in
    non-dimensional time equals the pencil's eigenvalues (references 1)."""
    rng = np.random.default_rng(900)
    for _ in range(4):
        p = dict(e=rng.uniform(-1, 4), V=rng.uniform(0.5, 10), k=rng.uniform(0, 1), kappa=rng.uniform(0, 1),
                 c_psi=rng.uniform(0, 2), sigma=rng.uniform(1, 5), a=rng.uniform(0.2, 1.5), t=rng.uniform(0, 1))
        A = ss.model("trailing_wheel").state_space(C_gyr=0.03, **p)[0]
        E, Ah = trailing_wheel_pencil(I=1.0, C_F=1.0, C_M=p["t"], C_gyr=0.03,
                                      **{k: v for k, v in p.items() if k != "t"})
        assert_same_roots(np.linalg.eigvals(A), eig(Ah, E, right=False), rtol=1e-8)
        q = dict(p, c_y=rng.uniform(0.2, 5), m=rng.uniform(0.2, 2), beta=rng.uniform(-0.3, 0.3),
                 zeta=rng.uniform(0.7, 1.3), f=rng.uniform(-0.5, 1.5), k_y=rng.uniform(0, 1))
        A = ss.model("yaw_lateral").state_space(**q)[0]
        E, Ah = yaw_lateral_pencil(I_z=1.0, C_F=1.0, C_M=q["t"], **{k: v for k, v in q.items() if k != "t"})
        assert_same_roots(np.linalg.eigvals(A), eig(Ah, E, right=False), rtol=1e-8)
        # mode shapes: each is a null vector of the hand Laplace matrix at its root (unknown order as printed)
        for mode in ss.model("yaw_lateral").mode_shapes(**q)[:2]:
            shape = mode["shape"]
            assert {"psi", "y"} <= set(shape)
            Mx = yaw_lateral_matrix(mode["root"], I_z=1.0, C_F=1.0, C_M=q["t"],
                                    **{k: v for k, v in q.items() if k != "t"})
            # the psi/y ratio of the mode is the one of the hand matrix's null vector
            _, _, vh = np.linalg.svd(Mx)
            null = vh[-1].conj()
            assert abs(shape["y"] / shape["psi"] - null[1] / null[0]) < 1e-6 * max(1, abs(null[1] / null[0]))


def test_cli_chart_png_content(tmp_path):
    """Replaces tests/test_cli.py's PNG magic-byte checks: the written chart shows both shadings (grey blend
    of OSCILLATORY_COLOR, red blend of DIVERGENT_COLOR) and white stable area."""
    import matplotlib.image as mpimg
    from shimmy_sym.cli import main
    out = tmp_path / "c.png"
    assert main(["chart", "trailing_wheel", "--x", "V=0.05:20", "--y", "e=-1:5", "--set", "k=0.2", "-o", str(out),
                 "--resolution", "60", "--quiet"]) == 0
    img = mpimg.imread(out)[..., :3]
    grey = (np.ptp(img, axis=-1) < 0.02) & (img[..., 0] > 0.6) & (img[..., 0] < 0.95)
    red = (img[..., 0] > 0.8) & (img[..., 1] < 0.8) & (img[..., 0] - img[..., 1] > 0.2)
    white = img.min(axis=-1) > 0.99
    assert grey.mean() > 0.02 and red.mean() > 0.005 and white.mean() > 0.1, (grey.mean(), red.mean())
