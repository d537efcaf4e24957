"""Dimensional workflow: units, (6.10)/(6.40) conversions, the Example after Fig. 6.4, TOML files,
dimensional tracing (incl. I = I_z + m e^2), state-space export."""
import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import shimmy_sym as ss
from shimmy_sym.dimensional import operating_point, trace_dimensional
from shimmy_sym.units import Parameters, load_parameters, parse_quantity

ROOT = Path(__file__).resolve().parent.parent
EXAMPLE = dict(a="0.14 m", sigma="3 a", t="0.5 a", I="5.4 kg m^2", C_Falpha="70000 N/rad", e="0 m")


def example(**more):
    return Parameters(**EXAMPLE, **more)


# ----------------------------------------------------------------------------- parsing
@pytest.mark.parametrize("name, text, si", [
    ("V", "120 km/h", 120 / 3.6), ("V", "33 m/s", 33.0), ("a", "140 mm", 0.14), ("C_Falpha", "70 kN/rad", 7e4),
    ("C_Falpha", "1 N/deg", 180 / math.pi), ("I", "5.4 kg m2", 5.4), ("I", "5.4 kg·m²", 5.4),
    ("c_y", "2 N/mm", 2000.0), ("k", "3 N m s/rad", 3.0), ("kappa", "4 N m^2/rad", 4.0),
])
def test_units_are_converted_to_si(name, text, si):
    assert parse_quantity(name, text) == pytest.approx(si, rel=1e-12)
    assert parse_quantity(name, {"value": float(text.split()[0]), "unit": text.split(" ", 1)[1]}) == \
        pytest.approx(si, rel=1e-12)


@pytest.mark.parametrize("name, value, match", [
    ("C_Falpha", "70000 N/m", "unit 'N/m' is not a unit of cornering stiffness.*expected N/rad"),
    ("V", "120 furlong/h", "expected m/s"),
    ("V", 120, "has no unit"),
    ("V", "fast", "cannot read"),
    ("a", "-0.1 m", "must be > 0"),
    ("sigma", "3 a", "needs the half contact length"),
    ("speed", "1 m/s", "unknown quantity 'speed'"),
])
def test_bad_quantities_name_key_and_unit(name, value, match):
    with pytest.raises(ValueError, match=match):
        parse_quantity(name, value)


# ----------------------------------------------------------------------------- (6.10), (6.40)
def test_example_after_fig_6_4_scales():
    """Text after Fig. 6.4: V = 6 V_ m/s = 21 V_ km/h, omega_s = 7.14 omega_s_ rad/m, lambda = 0.88/omega_s_ m;
    omega_s_ = 0.3 -> lambda = 2.9 m = 21 a; 0.1 -> 8.8 m = 63 a (printed to two digits)."""
    p = example()
    assert p.speed(1.0) == pytest.approx(6, abs=0.05)
    assert p.speed_kmh(1.0) == pytest.approx(21, abs=0.5)
    assert p.path_frequency(1.0) == pytest.approx(7.14, abs=0.005)
    assert p.wavelength(1.0) == pytest.approx(0.88, abs=0.005)
    assert p.wavelength(0.3) == pytest.approx(2.9, abs=0.05) and p.wavelength(0.3) / 0.14 == pytest.approx(21, abs=0.5)
    assert p.wavelength(0.1) == pytest.approx(8.8, abs=0.05) and p.wavelength(0.1) / 0.14 == pytest.approx(63, abs=0.5)


def _boundary_damping(p, V, **over):
    lo, hi = 0.0, 500.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if operating_point(p, "trailing_wheel", V=V, k=mid, **over)["stable"]:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def test_example_operating_points_from_the_model():
    """V_ = 5.6: V ~ 33 m/s; on the boundary (kappa*_ = 0.3, k_ ~ 0.25) omega_s ~ 0.85 rad/m, lambda ~ 7.3 m,
    omega ~ 28 rad/s, n ~ 4.5 Hz.  With c_psi_ = 1, k_ = 0.25: lambda ~ 4.4 m, n ~ 7.5 Hz.
    The text reads omega_s_ ~ 0.12 and ~ 0.2 off the charts (two and one digits); the model gives 0.117 and
    0.205, so the derived lengths and frequencies may differ by the reading precision: 5 %."""
    p = example(kappa=0.3 * 70000 * 0.14 ** 2)
    V = 5.6 * p.speed(1.0)
    assert V == pytest.approx(33, abs=0.5)
    k = _boundary_damping(p, V)
    assert k / math.sqrt(5.4 * 70000 * 0.14) == pytest.approx(0.25, abs=0.025)   # k_ ~ 0.25
    op = operating_point(p, "trailing_wheel", V=V, k=k)
    assert abs(op["growth"]) < 1e-9                                             # on the boundary
    assert op["omega_s"] == pytest.approx(0.85, rel=0.05)
    assert op["wavelength"] == pytest.approx(7.3, rel=0.05)
    assert op["omega"] == pytest.approx(28, rel=0.05)
    assert op["frequency"] == pytest.approx(4.5, rel=0.05)
    k_nd = 0.25 * math.sqrt(5.4 * 70000 * 0.14)
    op2 = operating_point(example(c_psi=1 * 70000 * 0.14), "trailing_wheel", V=V, k=k_nd)
    assert op2["wavelength"] == pytest.approx(4.4, rel=0.05)
    assert op2["frequency"] == pytest.approx(7.5, rel=0.05)


@settings(max_examples=50, deadline=None)
@given(st.data())
def test_round_trip_dimensional_nondimensional_dimensional(data):
    f = lambda lo, hi: data.draw(st.floats(lo, hi, allow_nan=False))  # noqa: E731
    for model in ("trailing_wheel", "yaw_lateral"):
        a = f(0.01, 0.5)
        si = dict(a=a, sigma=f(0.01, 2), t=f(-0.1, 0.3), C_Falpha=f(1e3, 1e6), e=f(-0.5, 1), V=f(0.1, 100),
                  k=f(0, 500), kappa=f(0, 500), c_psi=f(-1e3, 1e4))
        if model == "trailing_wheel":
            si.update(I=f(0.1, 50), C_gyr=f(0, 1e-4))
        else:
            si.update(I_z=f(0.1, 50), m=f(1, 500), f=f(-0.5, 1), c_y=f(0, 1e7), k_y=f(0, 1e3))
        p = Parameters(**si)
        nd = p.nondimensional(model)
        back = Parameters.from_nondimensional(model, {k: float(v) for k, v in nd.items()}, a_ref=a,
                                              C_Falpha=si["C_Falpha"], inertia=si.get("I", si.get("I_z")))
        for key, value in si.items():
            assert back[key] == pytest.approx(value, rel=1e-12, abs=1e-12 * max(1.0, abs(value)))


def test_top_level_names():
    assert ss.Parameters is Parameters and ss.load_parameters is load_parameters


def test_gyroscopic_groups_6_35_6_36():
    p = Parameters(a="0.1 m", C_Falpha="1e5 N/rad", I_z="2 kg m^2", m="50 kg", I_p="0.4 kg m^2", r="0.3 m", h="1 m")
    nd = p.nondimensional("yaw_lateral")
    assert nd["beta"] == pytest.approx(0.4 / (50 * 0.3 * 1))   # (6.35)
    assert nd["zeta"] == pytest.approx(1 / (1 - 0.3))          # (6.36)
    assert nd["m"] == pytest.approx(50 * 0.01 / 2)             # (6.40)


def test_missing_reference_quantity_is_named():
    with pytest.raises(ValueError, match="missing quantity 'I'"):
        Parameters(a="0.1 m", C_Falpha="1e5 N/rad").nondimensional("trailing_wheel")
    with pytest.raises(ValueError, match="either t or C_Malpha"):
        Parameters(t="0.05 m", C_Malpha="3000 N m/rad")


# ----------------------------------------------------------------------------- TOML
def test_example_files_load_and_run():
    header, p = load_parameters(ROOT / "examples" / "caster_wheel.toml")
    assert header["model"] == "trailing_wheel"
    nd = p.nondimensional("trailing_wheel")
    assert nd["sigma"] == pytest.approx(3) and nd["t"] == pytest.approx(0.5) and nd["kappa"] == pytest.approx(0.3)
    assert nd["k"] == pytest.approx(0.25, abs=1e-4)
    header, p = load_parameters(ROOT / "examples" / "nose_gear.toml")
    nd = p.nondimensional("yaw_lateral")
    m = ss.model("yaw_lateral")
    assert set(nd) <= set(m.parameter_specs)
    m.is_stable(**{k: float(v) for k, v in nd.items()})


@pytest.mark.parametrize("body, match", [
    ('[parameters]\nC_Falpha = "70000 N/m"\n', r"key 'C_Falpha': unit 'N/m'.*expected N/rad"),
    ('[parameters]\nV = 30\n', r"key 'V': 30 has no unit"),
    ('[parameters]\nspeed = "3 m/s"\n', r"unknown quantity \['speed'\]"),
    ('name = "x"\n', r"missing table \[parameters\]"),
    ('colour = "red"\n[parameters]\n', r"unknown top-level key"),
    ('[parameters\n', r"not valid TOML"),
])
def test_bad_toml_files(tmp_path, body, match):
    f = tmp_path / "bad.toml"
    f.write_text(body)
    with pytest.raises(ValueError, match=match):
        load_parameters(f)


@pytest.mark.parametrize("body, match", [
    # strict TOML types: bool("false") is True, so a string is an error, not a guess
    ('inertia_includes_caster = "false"\n[parameters]\n',
     r"key 'inertia_includes_caster' must be a TOML boolean \(true or false, without quotes\), got 'false'"),
    ('inertia_includes_caster = 0\n[parameters]\n', r"key 'inertia_includes_caster' must be a TOML boolean"),
    ('model = "yaw_lateral"\ninertia_includes_caster = true\n[parameters]\n', "applies to trailing_wheel only"),
    # every top-level key is applied or rejected
    ('tyre = "nonsense_tyre"\n[parameters]\n', r"key 'tyre': unknown tyre 'nonsense_tyre'; choose one of "
                                                r"\['straight_tangent', 'single_point'"),
    ('model = "yaw_lateral"\ntyre = "single_point"\n[parameters]\n', r"key 'tyre': model 'yaw_lateral' has no "
                                                                     "tyre option"),
    ('tyre = 3\n[parameters]\n', r"key 'tyre' must be a string, got 3"),
    ('model = "bicycle"\n[parameters]\n', r"key 'model': 'bicycle' takes no dimensional parameter set"),
    ('name = ["a"]\n[parameters]\n', r"key 'name' must be a string"),
    ('[parameters]\nV = true\n', r"key 'V': cannot read True"),
])
def test_toml_types_are_strict_and_every_key_is_checked(tmp_path, body, match):
    f = tmp_path / "strict.toml"
    f.write_text(body)
    with pytest.raises(ValueError, match=match) as exc:
        load_parameters(f)
    assert str(f) in str(exc.value)


def test_toml_boolean_and_tyre_are_applied(tmp_path):
    f = tmp_path / "iz.toml"
    f.write_text('model = "trailing_wheel"\ntyre = "single_point"\ninertia_includes_caster = true\n'
                 '[parameters]\na = "0.14 m"\nC_Falpha = "70000 N/rad"\nI_z = "2 kg m^2"\nm = "20 kg"\ne = "0.1 m"\n')
    header, p = load_parameters(f)
    assert header["tyre"] == "single_point" and p.inertia_includes_caster is True
    assert p.inertia() == pytest.approx(2 + 20 * 0.1 ** 2)
    f.write_text(f.read_text().replace("true", "false").replace('I_z = "2', 'I = "2'))
    assert load_parameters(f)[1].inertia_includes_caster is False


def test_parameters_take_a_real_boolean():
    with pytest.raises(ValueError, match="inertia_includes_caster must be True or False, got 'false'"):
        Parameters("false", **EXAMPLE)
    with pytest.raises(ValueError, match="name must be a string"):
        Parameters(False, 3, **EXAMPLE)
    assert Parameters(np.bool_(True), **EXAMPLE).inertia_includes_caster is True


def test_unreadable_parameter_files_are_named(tmp_path):
    binary = tmp_path / "binary.toml"
    binary.write_bytes(b"\x89PNG\r\n\x1a\n\x00\xff\xfe")
    with pytest.raises(ValueError, match=r"binary\.toml: not a TOML file \(not UTF-8 text"):
        load_parameters(binary)
    nul = tmp_path / "nul.toml"
    nul.write_bytes(b"[parameters]\x00\n")
    with pytest.raises(ValueError, match=r"nul\.toml: not valid TOML"):
        load_parameters(nul)
    with pytest.raises(ValueError, match=r"parameter file '.*' is a folder, not a TOML file"):
        load_parameters(tmp_path)


def test_missing_key_in_file_named_when_used(tmp_path):
    f = tmp_path / "partial.toml"
    f.write_text('[parameters]\na = "0.1 m"\nC_Falpha = "1e5 N/rad"\n')
    _, p = load_parameters(f)
    with pytest.raises(ValueError, match=r"missing quantity 'I' .*\[kg m\^2\]"):
        p.nondimensional("trailing_wheel")


# ----------------------------------------------------------------------------- dimensional tracing
def test_dimensional_trace_equals_scaled_nondimensional_trace():
    p = example(kappa=0.3 * 70000 * 0.14 ** 2, k="57.5 N m s/rad")
    dim = trace_dimensional(p, "trailing_wheel", x=("V", "5 km/h", "150 km/h"), y=("e", "-0.14 m", "0.7 m"))
    scale = p.speed(1.0)
    nd = ss.trace(ss.model("trailing_wheel"), x=("V", 5 / 3.6 / scale, 150 / 3.6 / scale), y=("e", -1, 5),
                  kappa=0.3, k=57.5 / math.sqrt(5.4 * 70000 * 0.14))
    d_cross = np.sort(np.concatenate([b.crossings("e", 0.0) for b in dim if b.kind == "oscillatory"]))
    n_cross = np.sort(np.concatenate([b.crossings("e", 0.0) for b in nd if b.kind == "oscillatory"])) * scale
    assert d_cross.size and np.allclose(d_cross, n_cross, rtol=1e-9)
    osc = [b for b in dim if b.kind == "oscillatory"][0]
    # three separately scaled SI quantities agree: wavelength x frequency = speed (lambda f = V), i.e. the
    # time scale of (6.10) and the length a_o enter the conversions consistently
    assert np.all(osc.wavelength > 0)
    assert np.allclose(osc.wavelength * osc.frequency, osc.x, rtol=1e-12)
    assert osc.to_dict()["frequency_hz"][0] == pytest.approx(osc.frequency[0])


def test_inertia_including_caster_reinterpretation():
    """I = I_z + m e^2 (text after Fig. 6.4): at constant physical k the non-dimensional k_ falls as e grows, and
    the points of the dimensional boundary are boundary points of the model with the e-dependent scales."""
    p = Parameters(inertia_includes_caster=True, a="0.14 m", sigma="3 a", t="0.5 a", I_z="2 kg m^2", m="20 kg",
                   C_Falpha="70000 N/rad", k="30 N m s/rad")
    nd0 = p.nondimensional("trailing_wheel", {"e": 0.0, "V": 10.0})
    nd1 = p.nondimensional("trailing_wheel", {"e": 0.5, "V": 10.0})
    assert nd1["k"] < nd0["k"] and nd1["V"] > nd0["V"]
    curves = trace_dimensional(p, "trailing_wheel", x=("V", 1.0, 40.0), y=("e", -0.1, 0.6))
    m = ss.model("trailing_wheel")
    for b in curves:
        nd = p.nondimensional("trailing_wheel", {"V": b.x, "e": b.y})
        a = m.coefficients(**nd)
        H = m.hurwitz(**nd)
        g = a[:, 3] / np.abs(a).max(-1) if b.kind == "divergent" else H[:, 1] / np.abs(a).max(-1) ** 2
        assert np.max(np.abs(g)) < 1e-10
    # the constant-I chart would be a different curve: the reinterpretation matters
    fixed_I = Parameters(a="0.14 m", sigma="3 a", t="0.5 a", I="2 kg m^2", C_Falpha="70000 N/rad", k="30 N m s/rad")
    other = trace_dimensional(fixed_I, "trailing_wheel", x=("V", 1.0, 40.0), y=("e", -0.1, 0.6))
    c1 = np.concatenate([b.crossings("V", 20.0) for b in curves if b.kind == "oscillatory"])
    c2 = np.concatenate([b.crossings("V", 20.0) for b in other if b.kind == "oscillatory"])
    assert c1.size and c2.size and not np.allclose(np.sort(c1)[: len(c2)], np.sort(c2)[: len(c1)])


@pytest.mark.parametrize("kwargs, match", [
    (dict(x=("V", 5, 1), y=("e", 0, 1)), "lo < hi"),
    (dict(x=("speed", 1, 5), y=("e", 0, 1)), "unknown quantity 'speed'"),
    (dict(x=("V", 1, 5), y=("e", 0, 1), e="0.1 m"), "given twice"),
    (dict(x=("V", 1, 5), y=("c_y", 1, 5)), "does not enter model"),
    (dict(x=("V", "1 furlong/h", 5), y=("e", 0, 1)), "expected m/s"),
])
def test_bad_dimensional_requests(kwargs, match):
    with pytest.raises(ValueError, match=match):
        trace_dimensional(example(), "trailing_wheel", **kwargs)


# ----------------------------------------------------------------------------- state space
@pytest.mark.parametrize("name, params", [
    ("trailing_wheel", dict(V=3.0, e=0.5, k=0.1, kappa=0.2, c_psi=0.3, C_gyr=0.02)),
    ("yaw_lateral", dict(V=6.0, e=0.3, c_y=2, beta=0.2, k=0.2, kappa=0.5, f=0.3, k_y=0.1)),
])
def test_state_space_reproduces_roots_and_transfer_functions(name, params):
    m = ss.model(name)
    A, B, C, D = m.state_space(**params)
    n = m.order
    names = m.state_space_names()
    # minimal: n states (issue: it used to be n per input, every root twice), named from the model's variables
    assert A.shape == (n, n) and C.shape == (len(names["outputs"]), n) and len(names["states"]) == n
    assert names["states"][:2] == ["psi", "dpsi/dt"]
    roots = m.eigenvalues(**params) * (params["V"] if m.variable == "p" else 1)   # time roots s_ = V p
    eig = np.linalg.eigvals(A)
    assert np.allclose(np.sort_complex(eig), np.sort_complex(roots), atol=1e-10)     # each root once
    # the states are what their names say: psi is the output psi, and d psi/dt its derivative
    assert np.allclose(C[0], np.eye(n)[0]) and np.allclose(C[0] @ A, np.eye(n)[1])
    # transfer function from the model's own Laplace matrix at a test point
    x = 0.7 + 0.3j
    mats = m._matrix_polynomial(params)
    xp = x / params["V"] if m.variable == "p" else x
    Mx = sum(M * xp ** i for i, M in enumerate(mats))
    info = m._meta["laplace"]
    rows = [i for i in range(Mx.shape[0]) if np.any(mats[-1][i] != 0)]
    outs = [j for j, d in enumerate(info["degrees"]) if d >= 1]
    expected = np.linalg.solve(Mx, np.eye(Mx.shape[0])[:, rows])[outs]
    got = C @ np.linalg.solve(x * np.eye(A.shape[0]) - A, B) + D
    assert np.allclose(got, expected, rtol=1e-9, atol=1e-12)


def test_state_space_as_python_control_and_errors():
    # the error paths first: they need no optional package
    with pytest.raises(ValueError, match="not available for 'rigid_wheel'"):
        ss.model("rigid_wheel").state_space(I_star=1, m_B=1, e=0.1, V=1, c_y=1)
    with pytest.raises(ValueError, match="unknown input equation"):
        ss.model("trailing_wheel").state_space(inputs=["(9.9)"], V=3.0)
    with pytest.raises(ValueError, match="scalar"):
        ss.model("trailing_wheel").state_space(V=[1.0, 2.0])
    with pytest.raises(TypeError, match="inputs must be a list of equation numbers"):
        ss.model("trailing_wheel").state_space(inputs=5, V=3.0)
    control = pytest.importorskip("control")
    sys_ = ss.model("trailing_wheel").state_space(V=3.0, e=0.5, k=0.1, control=True)
    assert isinstance(sys_, control.StateSpace)
    yl = ss.model("yaw_lateral").state_space(V=6.0, e=0.3, c_y=2, beta=0.2, control=True)
    assert yl.state_labels == ["psi", "dpsi/dt", "y", "dy/dt", "v_1"]
    assert yl.input_labels == ["u_6_37", "u_6_38"] and yl.output_labels == ["psi", "y", "ybar", "v_1"]


def test_unused_quantities_are_listed():
    assert example().unused("trailing_wheel") == []
    assert example(c_y="1 N/m", I_p="1 kg m^2").unused("trailing_wheel") == ["I_p", "c_y"]
    assert example().unused("yaw_lateral") == ["I"]
    both = Parameters(True, I_z="2 kg m^2", m="20 kg", I="3 kg m^2", C_Falpha="1 N/rad", a="0.1 m")
    assert both.unused("trailing_wheel") == ["I"]
    gear = Parameters(I_z="2 kg m^2", I_p="0.3 kg m^2", r="0.3 m", C_Falpha="1 N/rad", a="0.1 m")
    assert gear.unused("yaw_lateral") == ["I_p"] and gear.replace(m="60 kg", h="1 m").unused("yaw_lateral") == []
    with pytest.raises(ValueError, match="'trailing_wheel' or 'yaw_lateral'"):
        example().unused("rigid_wheel")


@pytest.mark.parametrize("name, text, si", [
    # the common spellings of issue 29 item 8, each against its SI value by hand
    ("V", "60 mph", 60 * 0.44704),          # 1 mile = 1609.344 m
    ("V", "120 kph", 120 / 3.6),
    ("V", "140 knots", 140 * 1852 / 3600),  # 1 nautical mile = 1852 m
    ("V", "140 kn", 140 * 1852 / 3600),
    ("c_psi", "5000 Nm/rad", 5000.0),
    ("k", "57.5 Nms/rad", 57.5),
    ("I", "5.4 kgm^2", 5.4),
    ("kappa", "411.6 Nm^2/rad", 411.6),
])
def test_common_unit_spellings(name, text, si):
    assert parse_quantity(name, text) == pytest.approx(si, rel=1e-15)


def test_unit_error_lists_the_accepted_units_and_spellings():
    with pytest.raises(ValueError, match=r"accepted: m/s, km/h, mph, kn; also spelled .*knots"):
        parse_quantity("V", "3 furlong/s")


def test_speed_unit_is_the_unit_v_was_written_in():
    assert Parameters(V="120 kph").speed_unit == "km/h"
    assert Parameters(V="120 knots").replace(k="1 N m s/rad").speed_unit == "kn"
    assert Parameters(V=33.0).speed_unit == "m/s"


def test_user_guide_key_table_is_generated_from_the_code_tables():
    """docs/user_guide.md documents every key of a parameter file from QUANTITIES, UNITS and FILE_KEYS (make docs)."""
    from shimmy_sym.units import FILE_KEYS, QUANTITIES, UNITS, key_table
    text = (Path(__file__).resolve().parent.parent / "docs" / "user_guide.md").read_text()
    table = key_table()
    assert table in text, "docs/user_guide.md's key table is stale: run make docs"
    for q in QUANTITIES.values():
        assert f"| `{q.name}` | {q.unit} |" in table and q.description in table
        assert all(f"`{u}`" in table for u in UNITS[q.dimension])
    assert all(f"| `{k}` |" in table for k in FILE_KEYS)


def test_dir_lists_the_lazy_names():
    """Completion finds every name of __all__, also those served lazily (issue 29, item 7)."""
    assert set(ss.__all__) <= set(dir(ss))
    for name in ("stability_chart", "sweep", "critical_speed", "shimmy_probability", "stability_map"):
        assert name in dir(ss)
