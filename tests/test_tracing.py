"""Boundary tracer against brute force, the book's numbers, and bad input."""
import numpy as np
import pytest

import shimmy_sym as ss
from shimmy_sym.stability.tracing import crossing_frequency

RNG_SEED = 20261213


def bisect_stability_changes(m, xname, xv, yname, ylo, yhi, fixed, n=3000):
    """Brute force: every change of is_stable along the line x = xv, located by bisection to 1e-15."""
    ys = np.linspace(ylo, yhi, n)
    st = m.is_stable(**{xname: xv, yname: ys}, **fixed)
    out = []
    for i in np.nonzero(st[:-1] != st[1:])[0]:
        lo, hi = ys[i], ys[i + 1]
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            if m.is_stable(**{xname: xv, yname: mid}, **fixed) == st[i]:
                lo = mid
            else:
                hi = mid
        out.append(0.5 * (lo + hi))
    return np.array(out)


def random_case(name, rng):
    """A random configuration per model (damped, so boundaries are regular curves)."""
    u = rng.uniform
    if name == "trailing_wheel-straight_tangent":
        return (ss.model("trailing_wheel"), ("V", 0.05, 20), ("e", -1, 5),
                dict(k=u(0, .5), kappa=u(0, .5), c_psi=u(0, 1), sigma=u(1, 4), C_gyr=u(0, .05)))
    if name == "trailing_wheel-single_point":
        return (ss.model("trailing_wheel", "single_point"), ("V", 0.05, 20), ("e", -1, 5),
                dict(k=u(0, .5), kappa=u(0, .5), c_psi=u(0, 1)))
    if name == "yaw_lateral":
        return (ss.model("yaw_lateral"), ("e", -1, 5), ("V", 0.2, 30),
                dict(c_y=u(.5, 6), beta=u(0, .3), k=u(.01, .4), kappa=u(0, 1), c_psi=u(0, 2), f=u(-.5, 1)))
    return (ss.model("rigid_wheel"), ("e", -0.3, 0.5), ("V", 0.5, 40),
            dict(I_star=u(.1, 1), m_B=u(1, 20), k=u(0, 5), c_psi=u(0, 2000), c_y=u(1e4, 1e5)))


@pytest.mark.slow
@pytest.mark.parametrize("name", ["trailing_wheel-straight_tangent", "trailing_wheel-single_point",
                                  "yaw_lateral", "rigid_wheel"])
def test_tracer_matches_bisection_on_random_configurations(name):
    """Every is_stable change on vertical lines lies on a traced curve (1e-6), and every traced
    crossing is a change of the number of unstable roots (no spurious branch, e.g. a real pair ±r)."""
    rng = np.random.default_rng(RNG_SEED)
    checked = 0
    for _ in range(10):
        m, x, y, fixed = random_case(name, rng)
        curves = ss.trace(m, x=x, y=y, **fixed)
        for xv in np.linspace(x[1], x[2], 7)[1:-1]:
            traced = np.concatenate([b.crossings(x[0], xv) for b in curves]) if curves else np.array([])
            for c in bisect_stability_changes(m, x[0], xv, y[0], y[1], y[2], fixed):
                assert traced.size and np.min(np.abs(traced - c)) < 1e-6, (fixed, xv, c, traced)
                checked += 1
            dy = 1e-5 * (y[2] - y[1])
            for c in traced:
                if y[1] + dy < c < y[2] - dy:
                    below = ss.unstable_count(m, **{x[0]: xv, y[0]: c - dy}, **fixed)
                    above = ss.unstable_count(m, **{x[0]: xv, y[0]: c + dy}, **fixed)
                    assert below != above, (fixed, xv, c)
    assert checked >= 10


def test_points_are_on_the_curves_and_frequency_is_the_crossing_pair():
    m = ss.model("yaw_lateral")
    fixed = dict(c_y=2, beta=0.2, k=0.25, kappa=1.0)
    for b in ss.trace(m, x=("e", -1, 5), y=("V", 0.2, 30), **fixed):
        a = m.coefficients(e=b.x, V=b.y, **fixed)
        H = m.hurwitz(e=b.x, V=b.y, **fixed)
        scale = np.abs(a).max(axis=-1)
        g = a[:, 5] / scale if b.kind == "divergent" else H[:, 3] / scale ** 4
        assert np.max(np.abs(g)) <= 1e-10
        if b.kind == "oscillatory":
            roots = m.eigenvalues(e=b.x[::10], V=b.y[::10], **fixed)
            nearest = np.min(np.abs(roots - 1j * b.omega[::10, None]), axis=-1)
            assert np.max(nearest) < 1e-7
            # the path frequency from the roots themselves (time roots / V, (6.40)), not from the tracer's omega
            nearest_s = np.min(np.abs(roots / b.y[::10, None] - 1j * b.omega_s[::10, None]), axis=-1)
            assert np.max(nearest_s / np.maximum(1.0, b.omega_s[::10])) < 1e-7


def test_crossing_frequency_formula_against_roots():
    """omega^2 = a_n H_{n-3}/H_{n-2} at H_{n-1} = 0, for n = 3 this is (6.22)."""
    m = ss.model("trailing_wheel")
    for b in ss.trace(m, x=("V", 0.05, 20), y=("e", -1, 5), k=0.2, kappa=0.3):
        if b.kind == "oscillatory":
            a = m.coefficients(V=b.x, e=b.y, k=0.2, kappa=0.3)
            # (6.22): omega_s^2 = a3/a1 = (e + t + c_psi) / (V^2 + sigma (k V + kappa))
            printed = (b.y + 0.5) / (b.x ** 2 + 3 * (0.2 * b.x + 0.3))
            assert np.allclose(b.omega_s ** 2, printed, rtol=1e-9)
            assert np.allclose(crossing_frequency(a, m.hurwitz(V=b.x, e=b.y, k=0.2, kappa=0.3)), a[:, 3] / a[:, 1])


def test_undamped_boundaries_are_the_lines_of_6_20():
    """(6.20): without damping the boundaries are e = sigma + a (oscillatory) and e = -t (divergent)."""
    m = ss.model("trailing_wheel")
    curves = ss.trace(m, x=("V", 0.05, 20), y=("e", -1, 5), sigma=3, t=0.5)
    kinds = sorted(b.kind for b in curves)
    assert kinds == ["divergent", "oscillatory"]
    for b in curves:
        level = 4.0 if b.kind == "oscillatory" else -0.5
        assert np.allclose(b.y, level, atol=1e-10)
        assert b.x.min() == pytest.approx(0.05) and b.x.max() == pytest.approx(20)


def test_low_speed_limit_and_detachment_6_21():
    """(6.21): as V -> 0 the boundary tends to the roots of kappa + sigma c_psi + (e + t)(e - a) = 0;
    the area detaches from the e axis when sigma c_psi + kappa > (t - a)^2/4 + t a = 0.5625."""
    m = ss.model("trailing_wheel")
    kappa = 0.3
    curves = ss.trace(m, x=("V", 1e-4, 4), y=("e", -1, 3), k=0.1, kappa=kappa)
    ends = np.sort(np.concatenate([b.crossings("V", 1e-4) for b in curves if b.kind == "oscillatory"]))
    expected = np.sort(np.roots([1, 0.5 - 1, kappa - 0.5]))  # e^2 + (t - a) e + kappa - t a
    assert np.allclose(ends, expected, atol=1e-3)  # V = 1e-4 instead of 0: O(V) shift
    attached = ss.trace(m, x=("V", 1e-4, 4), y=("e", -1, 3), k=0.1, kappa=0.55)
    detached = ss.trace(m, x=("V", 1e-4, 4), y=("e", -1, 3), k=0.1, kappa=0.58)
    assert any(b.crossings("V", 1e-3).size for b in attached if b.kind == "oscillatory")
    assert not any(b.crossings("V", 1e-3).size for b in detached if b.kind == "oscillatory")
    assert any(b.kind == "oscillatory" for b in detached)  # the area itself remains


def test_table_6_1_speeds_from_traced_fig_6_7():
    """Table 6.1 (Fig. 6.7, c_y = 2, beta_gyr = 0.2, e = 0.5): V = 1.24, 4.45, 9.60, 28.50 and
    omega = 0.50, 0.84, 2.40, 4.50.  Damping k = 0.25, kappa = 1.0 is not printed (see ERRATA.md);
    speeds to 2 %, frequencies to 1 % (printed to two decimals)."""
    m = ss.model("yaw_lateral")
    fixed = dict(c_y=2, beta=0.2, k=0.25, kappa=1.0)
    curves = ss.trace(m, x=("e", -1, 5), y=("V", 0.2, 30), **fixed)
    speeds = np.sort(np.concatenate([b.crossings("e", 0.5) for b in curves if b.kind == "oscillatory"]))
    assert np.allclose(speeds, [1.24, 4.45, 9.60, 28.50], rtol=0.02)
    a = m.coefficients(e=0.5, V=speeds, **fixed)
    omega = np.sqrt(crossing_frequency(a, m.hurwitz(e=0.5, V=speeds, **fixed)))
    assert np.allclose(omega, [0.50, 0.84, 2.40, 4.50], rtol=0.01)


def test_fig_6_8_points_a_b_and_mode_frequencies():
    """Fig. 6.8 (no damping, beta_gyr = 0.2, e = 0): A at V = 9.05, B at V = 11.2 (Figs 6.22-6.23);
    at V = 6 mode 1 has omega = 0.66 (lambda = 57a) and mode 2 omega = 2.99.  c_y is not printed:
    c_y = 4 is the lateral stiffness level whose curve passes A (three further numbers checked)."""
    m = ss.model("yaw_lateral")
    fixed = dict(c_y=4, beta=0.2)
    curves = ss.trace(m, x=("e", -1, 5), y=("V", 0.5, 30), **fixed)
    speeds = np.sort(np.concatenate([b.crossings("e", 0.0) for b in curves if b.kind == "oscillatory"]))
    assert speeds == pytest.approx([9.05, 11.2], rel=0.005)
    roots = m.eigenvalues(e=0, V=6, **fixed)
    omegas = np.sort(np.abs(roots[np.abs(roots.imag) > 0].imag))[::2]
    assert omegas == pytest.approx([0.66, 2.99], abs=0.005)
    # lambda = 2 pi V / omega is not independent of omega: the printed 57a is consistent with any
    # omega in [0.655, 0.665], i.e. lambda in [56.69, 57.55]
    assert 2 * np.pi * 6 / 0.665 <= 2 * np.pi * 6 / omegas[0] <= 2 * np.pi * 6 / 0.655


def test_critical_lateral_stiffness_6_51_6_53():
    """(6.50)-(6.53), c_psi = 0, no damping or gyro: the stable area above the H4 = 0 curve starts at
    c_y,crit = m (a + sigma + t + 2 i_z) at e_c = a + sigma + i_z, i_z = 1/sqrt(m)."""
    m = ss.model("yaw_lateral")
    curves = ss.trace(m, x=("e", 4.2, 8), y=("c_y", 2.5, 6), h_max=0.002, V=5)
    iz = 1 / np.sqrt(0.5)
    osc = [b for b in curves if b.kind == "oscillatory"]
    ymin = min(b.y.min() for b in osc)
    at = [b for b in osc if b.y.min() == ymin][0]
    assert ymin == pytest.approx(0.5 * (1 + 3 + 0.5 + 2 * iz), rel=1e-5)
    assert at.x[np.argmin(at.y)] == pytest.approx(1 + 3 + iz, abs=5e-3)


def test_finer_seed_grid_finds_no_new_branch():
    m = ss.model("yaw_lateral")
    fixed = dict(c_y=2, beta=0.2, k=0.25, kappa=1.0)
    coarse = ss.trace(m, x=("e", -1, 5), y=("V", 0.2, 30), **fixed)
    fine = ss.trace(m, x=("e", -1, 5), y=("V", 0.2, 30), seed_grid=161, **fixed)
    assert sorted((b.kind, b.closed) for b in coarse) == sorted((b.kind, b.closed) for b in fine)
    for b in coarse:
        match = [f for f in fine if f.kind == b.kind and np.allclose(np.sort(f.crossings("e", 0.5)),
                                                                       np.sort(b.crossings("e", 0.5)))]
        assert match


def test_closed_loop_is_closed_once():
    m = ss.model("trailing_wheel")
    curves = ss.trace(m, x=("V", 0.05, 20), y=("e", -1, 5), k=0.25, c_psi=1)
    assert len(curves) == 1 and curves[0].closed
    b = curves[0]
    assert (b.x[0], b.y[0]) == (b.x[-1], b.y[-1])
    assert len(b.crossings("e", 1.0)) == 2


def test_unstable_count_matches_hurwitz():
    m = ss.model("yaw_lateral")
    e, V = np.meshgrid(np.linspace(-1, 5, 40), np.linspace(0.2, 30, 40))
    n = ss.unstable_count(m, e=e, V=V, c_y=2, beta=0.2, k=0.25, kappa=1.0)
    assert n.shape == e.shape
    assert np.array_equal(n == 0, m.is_stable(e=e, V=V, c_y=2, beta=0.2, k=0.25, kappa=1.0))
    assert n.max() >= 2


@pytest.mark.parametrize("kwargs, match", [
    (dict(x=("V", 5, 1), y=("e", -1, 5)), "lo < hi"),
    (dict(x=("V", 1, 1), y=("e", -1, 5)), "lo < hi"),
    (dict(x=("speed", 1, 5), y=("e", -1, 5)), "unknown parameter 'speed'"),
    (dict(x=("V", 1, 5), y=("e", -1, 5), e=0.3), "given twice"),
    (dict(x=("V", 1, 5), y=("V", 2, 6)), "different parameters"),
    (dict(x=("V", 0, 5), y=("e", -1, 5)), "V > 0"),
    (dict(x=("V", 1, 5), y=("e", -1, float("nan"))), "finite"),
    (dict(x=("V", 1, 5), y=("e", -1, 5), sigma=-1), "sigma"),
    (dict(x=("V", 1, 5), y=("e", -1, 5), bogus=1), "bogus"),
    (dict(x="V", y=("e", -1, 5)), "tuple"),
])
def test_bad_boxes_and_parameters(kwargs, match):
    with pytest.raises(ValueError, match=match):
        ss.trace(ss.model("trailing_wheel"), **kwargs)


def test_table_6_1_amplitude_ratios_from_mode_shapes():
    """Table 6.1 |ybar/(a psi)| = 0.45, 0.14, 2.51, 1.64 at the four boundary speeds (a = 1), from the
    eigenvectors of the model's own Laplace matrix; 1 % or half a unit of the printed last digit.
    Text: the lateral displacement lags the yaw angle by about 135 deg at the two lower speeds and by
    about 90 deg at the two higher ones.  The model gives 146, 131 and 108, 110 deg: the lower pair agrees
    within 15 deg, the higher pair lags clearly less (the qualitative statement), but 18-20 deg more than 90."""
    m = ss.model("yaw_lateral")
    fixed = dict(c_y=2, beta=0.2, k=0.25, kappa=1.0)
    curves = ss.trace(m, x=("e", -1, 5), y=("V", 0.2, 30), **fixed)
    speeds = np.sort(np.concatenate([b.crossings("e", 0.5) for b in curves if b.kind == "oscillatory"]))
    ratios, lags = [], []
    for V in speeds:
        mode = [d for d in m.mode_shapes(e=0.5, V=V, **fixed) if d["root"].imag > 0 and abs(d["root"].real) < 1e-8][0]
        r = mode["shape"]["ybar"] / mode["shape"]["psi"]
        ratios.append(abs(r))
        lags.append(-np.degrees(np.angle(r)))
    for got, printed, half_unit in zip(ratios, [0.45, 0.14, 2.51, 1.64], [0.005] * 4):
        assert abs(got - printed) <= max(0.01 * printed, half_unit)
    assert all(abs(lag - 135) < 15 for lag in lags[:2])
    assert max(lags[2:]) < min(lags[:2])


def test_closed_curve_smaller_than_a_seed_cell_is_found():
    """c_psi = 1, k = 0.588: the unstable island spans V in [3.12, 3.24], e in [1.20, 1.23], less than one cell
    (0.5 x 0.15) of the default 41 x 41 seed grid; the refinement of cells where H_2 nears zero without a sign
    change finds it, like a 801 x 801 seed grid does."""
    m = ss.model("trailing_wheel")
    box = dict(x=("V", 0.05, 20), y=("e", -1, 5))
    coarse = [b for b in ss.trace(m, **box, k=0.588, c_psi=1) if b.kind == "oscillatory"]
    fine = [b for b in ss.trace(m, **box, k=0.588, c_psi=1, seed_grid=801) if b.kind == "oscillatory"]
    assert len(coarse) == len(fine) == 1 and coarse[0].closed
    assert np.ptp(coarse[0].x) < 0.5 and np.ptp(coarse[0].y) < 0.15
    assert np.allclose(np.sort(coarse[0].crossings("e", 1.215)), np.sort(fine[0].crossings("e", 1.215)), atol=1e-9)


# ----------------------------------------------------------------------------- the continuation engine
from shimmy_sym.numeric.planes import EquationSystem  # noqa: E402
from shimmy_sym.stability.continuation import Continuation, trace_seeds  # noqa: E402


def _quadric_system(extra_dims, tilt=0.2):
    """A circle of radius 0.3 about the box centre: one equation in (u, v), then with ``extra_dims`` more
    coordinates, each fixed by one more equation (a plane z_2 = 0.5 + tilt (z_0 - 0.5), then z_k = 0.5)."""
    d = 2 + extra_dims

    def f(z):
        G = [sum((zi - 0.5) ** 2 for zi in z[:2]) - 0.09]
        J = [[2 * (z[0] - 0.5), 2 * (z[1] - 0.5)] + [0.0] * extra_dims]
        for k in range(2, d):
            row = [0.0] * d
            row[k] = 1.0
            if k == 2:
                row[0] = -tilt
            G.append(z[k] - 0.5 - (tilt * (z[0] - 0.5) if k == 2 else 0.0))
            J.append(row)
        return tuple(G), tuple(map(tuple, J)), 1e-13

    return EquationSystem(point=f, step_tol=1e-7, lower=(0.0,) * d, upper=(1.0,) * d, h_max=0.05, cover=2e-3)


@pytest.mark.parametrize("extra_dims", [0, 1, 2])
def test_engine_closes_a_loop_in_two_three_and_four_coordinates(extra_dims):
    """The same circle as 1 equation in 2 coordinates (closed forms), 2 in 3 (cross products) and 3 in 4
    (numpy): one closed curve, every point on it, the arc length 2 pi r to the chord sag."""
    system = _quadric_system(extra_dims)
    seed = np.array([[0.8, 0.5] + [0.5] * extra_dims])
    polylines = []
    curves = trace_seeds(Continuation(system), seed, polylines)
    assert len(curves) == 1 and curves[0][1]
    pts = curves[0][0]
    assert np.array_equal(pts[0], pts[-1])
    assert np.allclose(np.hypot(pts[:, 0] - 0.5, pts[:, 1] - 0.5), 0.3, atol=1e-12)
    arc = np.sum(np.linalg.norm(np.diff(pts[:, :2], axis=0), axis=1))
    assert 2 * np.pi * 0.3 * (1 - 1e-3) < arc < 2 * np.pi * 0.3
    # a second seed on the traced curve is covered: no new branch
    assert trace_seeds(Continuation(system), seed + 1e-4, polylines) == []


def test_engine_paths_agree_in_two_three_and_four_coordinates():
    """The closed forms (2-D, 3-D) and the general numpy path (4-D) follow the circle through the same points."""
    pts = [trace_seeds(Continuation(_quadric_system(e, tilt=0.0)), np.array([[0.8, 0.5] + [0.5] * e]), [])[0][0]
           for e in (0, 1, 2)]
    assert np.all(pts[1][:, 2] == 0.5) and np.all(pts[2][:, 2:] == 0.5)
    pts = [p[:, :2] for p in pts]
    assert pts[0].shape == pts[1].shape == pts[2].shape
    for other in pts[1:]:   # the orientation det [J; t] > 0 may run the loop the other way round: from a seed on
        mirrored = np.stack([other[:, 0], 1.0 - other[:, 1]], axis=-1)   # the axis v = 0.5, the mirror image
        assert np.allclose(pts[0], other, atol=1e-10) or np.allclose(pts[0], mirrored, atol=1e-10)


def test_engine_ends_a_branch_exactly_on_the_box_edge():
    def f(z):  # a circle about (0.5, 0.1): it leaves the box through v = 0
        u, v = z
        return ((u - 0.5) ** 2 + (v - 0.1) ** 2 - 0.09,), ((2 * (u - 0.5), 2 * (v - 0.1)),), 1e-13

    system = EquationSystem(point=f, step_tol=1e-7, lower=(0.0, 0.0), upper=(1.0, 1.0), h_max=0.05, cover=2e-3)
    (pts, closed), = trace_seeds(Continuation(system), np.array([[0.5, 0.4]]), [])
    assert not closed
    assert pts[0][1] == 0.0 and pts[-1][1] == 0.0
    assert np.allclose(np.sort([pts[0][0], pts[-1][0]]), 0.5 + np.array([-1, 1]) * np.sqrt(0.09 - 0.01), atol=1e-12)


# ----------------------------------------------------------------------------- planes from the model
class _CirclePlane:
    """A plane that is not a model's: one closed curve, the circle of radius 0.3 about the box centre."""

    kinds = ("oscillatory",)

    def __init__(self, x, y):
        self.x, self.y = x, y

    def system(self, kind):
        return _quadric_system(0)

    def seeds(self, kind):
        return np.array([[0.8, 0.5]])

    def more_seeds(self, kind, polylines):
        return np.zeros((0, 2))

    def valid(self, kind, z):
        return np.ones(len(z), bool)

    def curve(self, kind, z):
        x = self.x[1] + z[:, 0] * (self.x[2] - self.x[1])
        y = self.y[1] + z[:, 1] * (self.y[2] - self.y[1])
        return dict(x=x, y=y, omega=np.zeros(len(z)), omega_s=np.zeros(len(z)), residual=0.0, stability=None)

    def refine(self, along_x, value, guesses, omegas, kind, reach):
        lo, span = (self.y[1], self.y[2] - self.y[1]) if along_x else (self.x[1], self.x[2] - self.x[1])
        other_lo, other_span = (self.x[1], self.x[2] - self.x[1]) if along_x else (self.y[1], self.y[2] - self.y[1])
        s = (value - other_lo) / other_span - 0.5
        half = np.sqrt(0.09 - s * s)
        return np.array([lo + (0.5 + np.sign((g - lo) / span - 0.5) * half) * span for g in guesses])


def test_trace_works_through_any_models_boundary_plane():
    """ss.trace asks the model for its plane and knows nothing else about it (here a plane of our own)."""
    base = ss.model("trailing_wheel")

    class CircleModel(type(base)):
        def boundary_plane(self, x, y, fixed, **options):
            return _CirclePlane(x, y)

    curves = ss.trace(CircleModel(base.key), x=("V", 1.0, 3.0), y=("e", 0.0, 2.0), k=0.2)
    assert len(curves) == 1 and curves[0].closed and curves[0].kind == "oscillatory"
    assert curves[0].crossings("V", 2.0) == pytest.approx([0.4, 1.6], abs=1e-12)
    assert curves[0].fixed == {"k": 0.2}


def test_models_give_their_planes():
    from shimmy_sym.numeric.delay_plane import DelayPlane
    from shimmy_sym.numeric.hurwitz_plane import HurwitzPlane
    x, y = ("V", 0.05, 20.0), ("e", -1.0, 5.0)
    hp = ss.model("trailing_wheel").boundary_plane(x, y, {"k": 0.2})
    dp = ss.model("trailing_wheel", tyre="von_schlippe").boundary_plane(x, y, {"k": 0.2}, omega_max=10.0)
    assert isinstance(hp, HurwitzPlane) and isinstance(dp, DelayPlane)
    assert hp.kinds == dp.kinds == ("divergent", "oscillatory")
    assert hp.system("oscillatory").lower == (0.0, 0.0) and len(dp.system("oscillatory").lower) == 3
    assert dp.omega_max == 10.0
