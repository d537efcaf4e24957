"""Bring-your-own models: the public definition API, the same pipeline, the landing gear, bad models."""
import sys
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

import shimmy_sym as ss
from shimmy_sym.numeric.paths import generated_dir
from shimmy_sym.symbolic import define as D
from shimmy_sym.symbolic.pipeline import derive, derive_definition, laplace_matrix

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "examples"))
t = D.TIME
d = sp.Derivative


def user_yaw_lateral():
    """(6.37)-(6.39) with the tyre (6.2)-(6.7), written by a user in the non-dimensional groups (6.40)."""
    P = D.parameter
    a, sigma, tt, e, V = P("a", 1.0), P("sigma", 3.0, domain="positive"), P("t", 0.5), P("e", 0.0), \
        P("V", None, domain="positive")
    k, kappa, c_psi, c_y = P("k", 0.0, domain="nonnegative"), P("kappa", 0.0, domain="nonnegative"), \
        P("c_psi", 0.0), P("c_y", 0.0)
    m, beta, zeta, f, k_y = P("m", 0.5, domain="positive"), P("beta", 0.0), P("zeta", 1.0), P("f", 0.0), \
        P("k_y", 0.0, domain="nonnegative")
    psi, y, ybar = D.state("psi"), D.state("y"), D.state("ybar")
    ty = D.tyre(psi, ybar, V, a=a, sigma=sigma, C_Falpha=1, C_Malpha=tt, kappa=kappa)
    eqs = [("6.37", sp.Eq(m * (d(y, t, 2) - f * d(psi, t, 2)) + k_y * d(y, t) + c_y * y - m * beta * V * d(psi, t),
                          zeta * ty.F_y)),
           ("6.38", sp.Eq(d(psi, t, 2) + k * d(psi, t) + c_psi * psi + m * beta * V * d(y, t) + f * k_y * d(y, t)
                          + f * c_y * y, -(e - f) * ty.F_y + ty.M_z)),
           *ty.equations, ("6.39", sp.Eq(ybar, zeta * y - e * psi))]
    return D.define_model("my_yaw_lateral", eqs, [psi, y, ybar, *ty.unknowns],
                          [a, sigma, tt, e, V, k, kappa, c_psi, c_y, m, beta, zeta, f, k_y],
                          leading_coefficient=m * sigma)


def test_user_model_identical_to_yaw_lateral():
    user = derive_definition(user_yaw_lateral())
    book = derive("yaw_lateral")
    by_name = {s.name: s for s in user.definition.symbols.values()}
    to_user = {s: by_name[n] for n, s in book.definition.symbols.items()}
    assert len(user.coefficients) == len(book.coefficients) == 6
    for cu, cb in zip(user.coefficients, book.coefficients):
        assert sp.simplify(cu - cb.xreplace(to_user)) == 0
    for hu, hb in zip(user.minors, book.minors):
        assert sp.expand(hu - hb.xreplace(to_user)) == 0
    m_conditions = [c.strip() for c in D.build(user_yaw_lateral()).latex("conditions").split(r",\quad")]
    assert m_conditions == ["a_{1} > 0", "a_{3} > 0", "a_{5} > 0", "H_{2} > 0", "H_{4} > 0"]  # Lienard-Chipart
    # and the generated evaluators agree: compiled into the cache, not into generated/
    m = D.build(user_yaw_lateral())
    from shimmy_sym.numeric.paths import cache_dir
    from shimmy_sym.numeric.registry import model_dir
    folder = model_dir(m.key)
    assert cache_dir() in folder.parents and generated_dir() not in [folder, *folder.parents]
    book_m = ss.model("yaw_lateral")
    rng = np.random.default_rng(7)
    p = dict(e=rng.uniform(-1, 5, 50), V=rng.uniform(0.2, 30, 50), c_y=rng.uniform(0, 6, 50), beta=0.2, k=0.1,
             kappa=0.5, f=0.3, k_y=0.05)
    np.testing.assert_allclose(m.coefficients(**p), book_m.coefficients(**p), rtol=1e-12)
    np.testing.assert_allclose(m.hurwitz(**p), book_m.hurwitz(**p), rtol=1e-10, atol=1e-12)
    assert m.order == 5 and m.variable == "s"


def random_model(order, seed):
    """A random linear model of the given order: order//2 coupled masses (+ one first-order lag)."""
    rng = np.random.default_rng(seed)
    P = D.parameter
    p, q, V = P("p", 1.0, domain="positive"), P("q", 0.5, domain="positive"), P("V", 2.0, domain="positive")
    ndof, lag = order // 2, order % 2
    xs = [D.state(f"x{i}") for i in range(ndof)]
    z = [D.state("z")] if lag else []
    syms = [p, q, V, 1]
    def coef():
        return sum(int(rng.integers(-2, 3)) * syms[int(rng.integers(0, 4))] for _ in range(2))
    eqs = []
    for i, x in enumerate(xs):
        lhs = (1 + p * int(rng.integers(1, 3))) * d(x, t, 2)
        for j, xj in enumerate(xs):
            lhs += coef() * d(xj, t) + (coef() + (3 if i == j else 0)) * xj
        if lag:
            lhs += coef() * z[0]
        eqs.append((f"m{i}", sp.Eq(lhs, 0)))
    if lag:
        eqs.append(("lag", sp.Eq(q * d(z[0], t) + z[0], xs[0] - V * d(xs[-1], t))))
    return D.define_model(f"random{order}_{seed}", eqs, xs + z, [p, q, V])


@pytest.mark.slow
@pytest.mark.parametrize("order", [6, 7, 8, 9, 10])
def test_random_user_models_polynomial_and_verdict(order):
    """Pipeline polynomial = numerically evaluated determinant; Hurwitz verdict = eigenvalue verdict."""
    defn = random_model(order, seed=order)
    m = D.build(defn)
    assert m.order == order
    M, s = laplace_matrix(defn.equations, defn.unknowns)
    syms = [defn.symbols[n] for n in ("p", "q", "V")]
    detf = sp.lambdify([s, *syms], M, "numpy")
    rng = np.random.default_rng(order)
    for _ in range(20):
        pv = dict(p=rng.uniform(0.2, 3), q=rng.uniform(0.1, 2), V=rng.uniform(0.5, 5))
        x = complex(rng.normal(), rng.normal())
        direct = np.linalg.det(np.array(detf(x, *pv.values()), dtype=complex))
        coeffs = m.coefficients(**pv)
        assert np.polyval(coeffs, x) == pytest.approx(direct, rel=1e-9, abs=1e-12 * np.max(np.abs(coeffs)))
        roots = m.eigenvalues(**pv)
        margin = np.max(roots.real) / max(1.0, np.max(np.abs(roots)))
        if abs(margin) > 1e-7:
            assert bool(m.is_stable(**pv)) == bool(margin < 0)
    # minimal state space: n states, eigenvalues = roots each once, transfer function = [M^-1] at a test point
    A, B, C, Dm = m.state_space(**pv)
    assert A.shape == (order, order)
    assert np.allclose(np.sort_complex(np.linalg.eigvals(A)), np.sort_complex(m.eigenvalues(**pv)),
                       rtol=1e-7, atol=1e-9)
    x = 0.3 + 1.1j
    Mx = np.array(detf(x, *pv.values()), dtype=complex)
    info = m._meta["laplace"]
    rows = [info["equations"].index(r) for r in m.state_space_names()["equations"]
            if np.any(m._matrix_polynomial(pv)[-1][info["equations"].index(r)] != 0)]
    outs = [j for j, d in enumerate(info["degrees"]) if d >= 1]
    expected = np.linalg.solve(Mx, np.eye(Mx.shape[0])[:, rows])[outs]
    assert np.allclose(C @ np.linalg.solve(x * np.eye(order) - A, B) + Dm, expected, rtol=1e-7, atol=1e-10)


@pytest.mark.slow
def test_landing_gear_seventh_order():
    from landing_gear import landing_gear
    m = D.build(landing_gear())
    assert m.order == 7 and m.variable == "s"
    assert set(m.parameter_specs) >= {"e", "c_psi", "c_y", "c_phi", "I_z", "b", "V"}
    rng = np.random.default_rng(3)
    for _ in range(100):
        p = dict(V=rng.uniform(5, 100), e=rng.uniform(-0.3, 0.5), c_psi=rng.uniform(1e4, 1e6),
                 c_y=rng.uniform(2e5, 5e6), c_phi=rng.uniform(3e5, 6e6))
        roots = m.eigenvalues(**p)
        margin = np.max(roots.real) / max(1.0, np.max(np.abs(roots)))
        if abs(margin) > 1e-7:
            assert bool(m.is_stable(**p)) == bool(margin < 0)
    curves = ss.trace(m, x=("V", 5, 100), y=("e", -0.3, 0.5))
    kinds = sorted(b.kind for b in curves)
    assert kinds == ["divergent", "oscillatory"]               # no duplicates
    div = [b for b in curves if b.kind == "divergent"][0]
    # the divergent boundary is the model's a_7 = 0
    a = m.coefficients(V=div.x, e=div.y)
    assert np.max(np.abs(a[:, -1]) / np.abs(a).max(-1)) < 1e-10
    A, B, C, Dm = m.state_space(V=50.0)
    assert A.shape == (7, 7)                                 # minimal: one state per root
    assert np.allclose(np.sort_complex(np.linalg.eigvals(A)), np.sort_complex(m.eigenvalues(V=50.0)),
                       rtol=1e-8)
    # Lienard-Chipart for n = 7: a_1, a_3, a_5, a_7 > 0 and H_2, H_4, H_6 > 0 (was: `"H_{6}" in ... or
    # m.latex("H6")`, true for any non-empty H6 entry)
    conditions = [c.strip() for c in m.latex("conditions").split(r",\quad")]
    # (a_1 > 0 may be left out where the parameter domains make it manifestly positive)
    lienard_chipart = {"a_{1} > 0", "a_{3} > 0", "a_{5} > 0", "a_{7} > 0", "H_{2} > 0", "H_{4} > 0", "H_{6} > 0"}
    assert lienard_chipart - {"a_{1} > 0"} <= set(conditions) <= lienard_chipart
    assert bool(np.all(m.coefficients(V=50.0)[[1]] > 0))
    assert "a_{7}" in m.latex("H6") and "a_{0}" in m.latex("H6")
    modes = m.mode_shapes(V=50.0)
    assert len(modes) == 7 and set(modes[0]["shape"]) >= {"y", "psi", "phi"}
    # each shape is a null vector of the Laplace matrix at its root
    mats = m._matrix_polynomial({"V": 50.0})
    for mode in modes:
        Mx = sum(M * mode["root"] ** i for i, M in enumerate(mats))
        v = np.array(list(mode["shape"].values()))
        assert np.linalg.norm(Mx @ v) <= 1e-8 * np.linalg.norm(Mx) * np.linalg.norm(v)
    # cached: no re-derivation (checked by refusing to derive, not by timing)
    import shimmy_sym.symbolic.build as build_module
    saved = build_module.derive_definition
    build_module.derive_definition = lambda *a, **k: pytest.fail("re-derived a cached user model")
    try:
        again = D.build(landing_gear())
    finally:
        build_module.derive_definition = saved
    assert again.key == m.key


def test_cli_accepts_a_user_model(tmp_path):
    from shimmy_sym.cli import main
    out = tmp_path / "gear.png"
    assert main(["chart", str(ROOT / "examples" / "landing_gear.py") + ":landing_gear", "--x", "V=5:100",
                 "--y", "c_psi=1e4:1e6", "--set", "e=0.2", "-o", str(out), "--resolution", "30", "--quiet"]) == 0
    # content, not just a file: the chart shades an unstable area (grey blend of OSCILLATORY_COLOR on white
    # or the red of DIVERGENT_COLOR) and leaves a stable one white
    import matplotlib.image as mpimg
    img = mpimg.imread(out)[..., :3]
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    tinted = (np.ptp(img, axis=-1) < 0.02) & (img[..., 0] < 0.95) & (img[..., 0] > 0.6)  # light grey shading
    assert tinted.mean() > 0.01 and (img.min(axis=-1) > 0.99).mean() > 0.05


# ----------------------------------------------------------------------------- malformed models
def _simple(eq_builder, unknowns=None, params=None):
    P = D.parameter
    c, k = P("c", 1.0), P("k", 0.1)
    x, y = D.state("x"), D.state("y")
    eqs = eq_builder(x, y, c, k)
    return D.define_model("bad", eqs, unknowns(x, y) if unknowns else [x], params(c, k) if params else [c, k])


def test_non_linear_term_is_named():
    defn = _simple(lambda x, y, c, k: [("E1", sp.Eq(d(x, t, 2) + k * x * d(x, t) + c * x, 0))])
    with pytest.raises(ValueError, match=r"equation \(E1\) is not linear"):
        derive_definition(defn)


def test_unknown_symbol_is_named():
    q = sp.Symbol("q")
    with pytest.raises(ValueError, match=r"equation \(E1\) uses symbol\(s\) \['q'\] that are not declared"):
        _simple(lambda x, y, c, k: [("E1", sp.Eq(d(x, t, 2) + q * x, 0))])


def test_state_without_equation_is_named():
    with pytest.raises(ValueError, match=r"unknown\(s\) \['y'\] appear in no equation"):
        _simple(lambda x, y, c, k: [("E1", sp.Eq(d(x, t, 2) + c * x, 0))], unknowns=lambda x, y: [x, y])
    with pytest.raises(ValueError, match="2 equations for 1 unknowns"):
        _simple(lambda x, y, c, k: [("E1", sp.Eq(d(x, t, 2) + c * x, 0)), ("E2", sp.Eq(d(x, t) + k * x, 0))])


@pytest.mark.parametrize("builder, match", [
    (lambda x, y, c, k: [("E1", sp.Eq(d(x, t, 2) + c * y, 0))], r"function\(s\) \['y'\] that are not listed"),
    (lambda x, y, c, k: [("E1", d(x, t) + c * x)], "must be a sympy.Eq"),
    (lambda x, y, c, k: [("E1", sp.Eq(d(x, t, 2) + c * x, 1))], "not homogeneous"),
])
def test_other_malformed_models(builder, match):
    with pytest.raises(ValueError, match=match):
        derive_definition(_simple(builder))


def test_bad_parameters():
    with pytest.raises(ValueError, match="Python identifier"):
        D.parameter("c y")
    with pytest.raises(ValueError, match="not a keyword"):
        D.parameter("lambda")
    for name in ("threads", "inputs", "time", "control"):     # keywords of is_stable / state_space
        with pytest.raises(ValueError, match=f"parameter name '{name}' is reserved"):
            D.parameter(name)
    with pytest.raises(ValueError, match="domain must be one of"):
        D.parameter("c", domain="odd")
    with pytest.raises(ValueError, match="not made by"):
        D.define_model("m", [sp.Eq(d(D.state("x"), t, 2), 0)], [D.state("x")], [sp.Symbol("c")])
    with pytest.raises(ValueError, match="build\\(\\) takes"):
        D.build("trailing_wheel")
    with pytest.raises(ValueError, match="has no function 'nope'"):
        D.load_factory(str(ROOT / "examples" / "landing_gear.py") + ":nope")


def test_a_built_user_model_is_keyed_by_every_generator_module():
    """A user model's cached files are reused only while the code that wrote them is unchanged: every module
    of shimmy_sym.symbolic that generation imports (the SIMD kernel writer among them) keys the cache, and a
    changed module text gives another key (found by CI: a clean clone reused kernels an older generator had
    compiled into ~/.cache, which lacked the strided entry point)."""
    import sys

    import shimmy_sym.symbolic.build as B
    import shimmy_sym.symbolic.generate  # noqa: F401  (imports what generation needs)
    keyed = {Path(f).resolve() for f in B.generator_sources()}
    used = {Path(mod.__file__).resolve() for name, mod in list(sys.modules.items())
            if name.startswith("shimmy_sym.symbolic.") and getattr(mod, "__file__", None)}
    assert used and used <= keyed
    assert any(f.name == "kernel.py" for f in keyed)


def test_a_changed_generator_module_gives_another_cache_key(tmp_path, monkeypatch):
    import shimmy_sym.symbolic.build as B
    defn = random_model(3, 1)
    copies = []
    for f in B.generator_sources():
        copy = tmp_path / f.name
        copy.write_text(f.read_text())
        copies.append(copy)
    monkeypatch.setattr(B, "generator_sources", lambda: copies)
    before = B._digest(defn)
    assert before == B._digest(defn)
    kernel = tmp_path / "kernel.py"
    kernel.write_text(kernel.read_text() + "\n# a new entry point\n")
    assert B._digest(defn) != before
