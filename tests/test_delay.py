"""Trailing wheel with the Von Schlippe and exact-string tyres: quasi-polynomial, root counts,
D-subdivision boundaries (Pacejka ch. 5, docs/tyre_memory.md; Figs 6.2-6.3)."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import shimmy_sym as ss
from shimmy_sym.stability.dsubdivision import trace_delay

VS = ss.model("trailing_wheel", tyre="von_schlippe")
EX = ss.model("trailing_wheel", tyre="exact_string")
ST = ss.model("trailing_wheel")
BOX = dict(x=("V", 0.05, 20), y=("e", -1, 5))


def test_names_and_parameters():
    assert VS.tyre == "von_schlippe" and VS.tyre_forces == "normalised"
    assert list(VS.parameters) == list(ST.parameters)            # same names as the tangent model
    string = ss.model("trailing_wheel", tyre="von_schlippe", tyre_forces="string")
    assert "t" not in string.parameters                           # the string fixes its own trail
    assert ss.model("trailing_wheel", tyre="exact_string").p_power == 2


@pytest.mark.parametrize("kwargs, match", [
    (dict(tyre="von_schlippe", tyre_forces="rubber"), "tyre_forces must be one of"),
    (dict(tyre="straight_tangent", tyre_forces="string"), "tyre_forces applies to the tyres with memory"),
    (dict(tyre="brush"), "tyre must be one of"),
])
def test_bad_model_options(kwargs, match):
    with pytest.raises(ValueError, match=match):
        ss.model("trailing_wheel", **kwargs)


@pytest.mark.parametrize("params, match", [
    (dict(V=0.0), "'V' must be > 0"), (dict(V=1.0, a=0.0), "'a' must be > 0"),
    (dict(V=1.0, sigma=-1.0), "'sigma' must be > 0"), (dict(V=float("nan")), "must be finite"),
    (dict(V=1.0, t=0.5, bogus=1), "unknown parameter"),
])
def test_bad_parameters(params, match):
    with pytest.raises(ValueError, match=match):
        VS.unstable_count(**params)


def test_string_variant_rejects_t():
    with pytest.raises(ValueError, match="unknown parameter"):
        ss.model("trailing_wheel", tyre="von_schlippe", tyre_forces="string").unstable_count(V=1.0, t=0.5)


def test_characteristic_function_vanishes_at_rightmost_roots():
    p = dict(V=4.0, e=1.0, k=0.1)
    roots = VS.rightmost_roots(**p)
    F = VS.characteristic_function(roots, **p)
    assert np.max(np.abs(F)) < 1e-9 * np.max(np.abs(VS.coefficients(**p)))


def test_long_wavelength_limit_roots_approach_the_tangent_model():
    """At high speed the shimmy mode has a long wavelength: Von Schlippe and tangent roots agree (text: the
    deviations are appreciable at low V, where the path frequency is high)."""
    p = dict(V=30.0, e=2.0, k=0.05)
    vs = VS.rightmost_roots(**p)[0]
    stt = ST.eigenvalues(**p)
    stt = stt[np.argmin(np.abs(stt - vs))]
    assert abs(vs - stt) < 0.05 * abs(stt)


@settings(max_examples=40, deadline=None)
@given(V=st.floats(0.1, 20), e=st.floats(-1, 5), k=st.floats(0, 0.6), kappa=st.floats(0, 0.4),
       c_psi=st.floats(0, 1), sigma=st.floats(1, 5), a=st.floats(0.3, 1.5))
def test_argument_principle_equals_newton_roots(V, e, k, kappa, c_psi, sigma, a):
    """Two independent root counts: the phase of F(i w) and vectorised Newton (rightmost_roots raises if
    its right-half-plane roots disagree with the argument principle)."""
    p = dict(V=V, e=e, k=k, kappa=kappa, c_psi=c_psi, sigma=sigma, a=a)
    roots = VS.rightmost_roots(**p)
    assert bool(VS.is_stable(**p)) == bool(len(roots) == 0 or roots[0].real < 0) or abs(roots[0].real) < 1e-6


@pytest.mark.slow
@pytest.mark.parametrize("model", [VS, EX], ids=["von_schlippe", "exact_string"])
def test_d_subdivision_boundaries_vs_brute_force(model):
    """On random configurations and lines V = const, every change of the rightmost root's sign (brute force
    on a fine e-grid, Newton roots) lies at a traced crossing with stability flag, and vice versa."""
    rng = np.random.default_rng(7)
    for _ in range(3):
        fixed = dict(k=rng.uniform(0.05, 0.5), kappa=rng.uniform(0, 0.3), c_psi=rng.uniform(0, 0.5))
        curves = trace_delay(model, **BOX, **fixed)
        for V in rng.uniform(0.5, 19, 2):
            e = np.linspace(-1, 5, 121)
            stable = np.array([len(r) == 0 or r[0].real < 0
                               for r in (model.rightmost_roots(V=V, e=x, **fixed) for x in e)])
            changes = 0.5 * (e[:-1] + e[1:])[np.diff(stable.astype(int)) != 0]
            traced = []
            for b in curves:
                for c in b.crossings("V", V):
                    j = np.argmin(np.abs(b.y - c) + np.abs(b.x - V))
                    if b.stability[j]:
                        traced.append(c)
            traced = np.sort(traced)
            assert len(traced) == len(changes), (fixed, V, traced, changes)
            assert np.all(np.abs(traced - changes) <= 0.5 * (e[1] - e[0]) + 1e-9)


def test_boundary_points_have_roots_on_the_axis():
    curves = ss.trace(VS, **BOX, k=0.2)
    osc = [b for b in curves if b.kind == "oscillatory"]
    assert osc and all(b.residual < 1e-9 for b in curves)
    b = osc[0]
    for j in range(0, len(b), max(1, len(b) // 5)):
        F = VS.characteristic_function(1j * b.omega_s[j], V=b.x[j], e=b.y[j], k=0.2)
        assert abs(F) < 1e-8 * np.abs(VS.coefficients(V=b.x[j], e=b.y[j], k=0.2)).max()
        # the time frequency is a root too: F(i omega / V) = 0 (an independent check of omega, (6.40))
        F_t = VS.characteristic_function(1j * b.omega[j] / b.x[j], V=b.x[j], e=b.y[j], k=0.2)
        assert abs(F_t) < 1e-8 * np.abs(VS.coefficients(V=b.x[j], e=b.y[j], k=0.2)).max()
    d = b.to_dict()
    assert len(d["stability"]) == len(b)


def test_crossings_are_refined_to_rounding():
    curves = ss.trace(VS, **BOX, k=0.1)
    es = np.concatenate([b.crossings("V", 8.0) for b in curves if b.kind == "oscillatory"])
    assert len(es) == 2
    for e in es:
        r = VS.rightmost_roots(V=8.0, e=e, k=0.1)
        assert abs(r[0].real) < 1e-12


def test_divergent_boundary_is_the_steady_state_line():
    """F(0) = e + t + c_psi (6.18) for every tyre model: the divergent boundary is e = -(t + c_psi)."""
    curves = [b for b in ss.trace(VS, **BOX, k=0.1, c_psi=0.2) if b.kind == "divergent"]
    assert len(curves) == 1 and np.allclose(curves[0].y, -0.7, atol=1e-10)


def test_chart_accepts_delay_models():
    import matplotlib
    matplotlib.use("Agg")
    ax = ss.stability_chart(VS, resolution=20, k=0.3, **BOX)
    assert ax.boundaries[None]


def test_cli_chart_and_boundary_with_von_schlippe(tmp_path, capsys):
    import json
    from shimmy_sym.cli import main
    out = tmp_path / "vs.png"
    assert main(["chart", "trailing_wheel", "--tyre", "von_schlippe", "--x", "V=0.05:20", "--y", "e=-1:5",
                 "--set", "k=0.3", "--resolution", "30", "-o", str(out), "--quiet"]) == 0
    import matplotlib.image as mpimg
    pixels = mpimg.imread(out)
    assert pixels.shape[0] >= 300 and pixels.shape[1] >= 400
    drawn = np.mean(np.abs(pixels[..., :3] - 1.0).sum(axis=-1) > 0.1)     # not white: curves, shading, text
    assert 0.01 < drawn < 0.9
    assert main(["boundary", "trailing_wheel", "--tyre", "exact_string", "--tyre-forces", "string",
                 "--x", "V=2:20", "--y", "e=-1:5", "--set", "k=0.3", "--json", "--quiet"]) == 0
    curves = json.loads(capsys.readouterr().out)
    assert {c["kind"] for c in curves} == {"oscillatory", "divergent"} and all("stability" in c for c in curves)


def test_cli_dimensional_chart_with_von_schlippe(tmp_path):
    """shimmy chart --tyre von_schlippe --dimensional draws (SI tracing of a delay model)."""
    from shimmy_sym.cli import main
    from pathlib import Path
    import matplotlib.image as mpimg
    toml = Path(__file__).resolve().parent.parent / "examples" / "caster_wheel.toml"
    out = tmp_path / "vs_si.png"
    assert main(["chart", "trailing_wheel", "--tyre", "von_schlippe", "--params", str(toml), "--dimensional",
                 "--x", "V=1:30", "--y", "e=-0.05:0.1", "-o", str(out), "--quiet"]) == 0
    pixels = mpimg.imread(out)
    assert 0.01 < np.mean(np.abs(pixels[..., :3] - 1.0).sum(axis=-1) > 0.1) < 0.9


def test_dimensional_round_trip():
    """SI chart of the Von Schlippe wheel (caster_wheel.toml): its crossings of V = 10 m/s, mapped to the groups
    (6.10), are the crossings of the non-dimensional D-subdivision trace; F(i omega_s) = 0 on every SI point."""
    from shimmy_sym.dimensional import trace_dimensional, operating_point
    from shimmy_sym.units import load_parameters
    from pathlib import Path
    _, params = load_parameters(Path(__file__).resolve().parent.parent / "examples" / "caster_wheel.toml")
    curves = trace_dimensional(params, VS, x=("V", 1.0, 30.0), y=("e", -0.05, 0.1))
    osc = [b for b in curves if b.kind == "oscillatory"]
    assert osc
    plane = osc[0].boundary.plane
    for b in osc:
        z = np.stack([(b.x - 1.0) / 29.0, (b.y + 0.05) / 0.15], axis=-1)
        P = plane.params(z)
        for row, w in zip(P[::10], b.boundary.omega_s[::10]):
            kw = dict(zip(VS.parameter_specs, row))
            F = VS.characteristic_function(1j * w, **kw)
            scale = np.sum(np.abs(VS.coefficients(**kw)) * np.abs(1j * w) ** np.arange(VS.shape[1]))
            assert abs(F) < 1e-8 * scale
    nd = params.nondimensional("trailing_wheel")
    v_scale = params.values["V"] / nd["V"]
    a_o = params.values["a"]
    fixed = {k: v for k, v in nd.items() if k in VS.parameter_specs and k not in ("V", "e")}
    ref = ss.trace(VS, x=("V", 1.0 / v_scale, 30.0 / v_scale), y=("e", -0.05 / a_o, 0.1 / a_o), **fixed)
    e_nd = np.sort(np.concatenate([b.crossings("V", 10.0 / v_scale) for b in ref if b.kind == "oscillatory"]))
    e_si = np.sort(np.concatenate([b.boundary.crossings("V", 10.0) for b in osc]))
    assert len(e_si) == len(e_nd) >= 1
    np.testing.assert_allclose(e_si / a_o, e_nd, atol=1e-8)
    # an SI operating point: growth rate sign = the argument-principle verdict
    op = operating_point(params, VS, V=10.0, e=0.02)
    kw = params.nondimensional("trailing_wheel", {"V": 10.0, "e": 0.02})
    kw = {k: v for k, v in kw.items() if k in VS.parameter_specs}
    assert op["stable"] == bool(VS.is_stable(**kw)) == (op["growth"] < 0)


def test_trace_passes_the_d_subdivision_options_and_ignores_seed_grid():
    """ss.trace(delay model) takes omega_max and n_omega among the parameters and ignores seed_grid (the
    Hurwitz seed grid); it equals trace_delay with the same options."""
    opts = dict(omega_max=5.0, n_omega=24, k=0.3)
    curves = ss.trace(VS, **BOX, **opts)
    assert curves and all(np.max(b.omega_s) <= 5.0 for b in curves)
    for other in (ss.trace(VS, **BOX, seed_grid=3, **opts), trace_delay(VS, **BOX, **opts)):
        assert len(other) == len(curves)
        for b, c in zip(curves, other):
            assert b.kind == c.kind and np.array_equal(b.x, c.x) and np.array_equal(b.y, c.y)
    with pytest.raises(ValueError, match="unknown parameter"):
        ss.trace(ST, **BOX, omega_max=5.0)
    with pytest.raises(ValueError, match="needs a delay model"):
        trace_delay(ST, **BOX)
    with pytest.raises(ValueError, match="omega_max"):
        ss.trace(VS, **BOX, omega_max=-1.0)
