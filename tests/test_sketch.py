"""ss.sketch (issue 26): the drawn lengths are the parameters, to the drawing's scale."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import shimmy_sym as ss  # noqa: E402


def drawn(ax):
    """gid -> drawn length (data units) of the dimension lines."""
    out = {}
    for line in ax.lines:
        gid = line.get_gid()
        if gid and gid.startswith("dim:"):
            x = line.get_xdata()
            out[gid[4:]] = abs(float(x[-1]) - float(x[0]))
    return out


def test_nondimensional_lengths_to_scale():
    ax = ss.sketch(ss.model("yaw_lateral"), e=0.7, sigma=2.5, t=0.4, a=1.2, f=0.3, c_y=2, beta=0.2, k=0.25)
    d = drawn(ax)
    assert d == pytest.approx({"e": 0.7, "sigma": 2.5, "t": 0.4, "2a": 2.4, "f": 0.3}, rel=1e-12)
    assert ax.get_aspect() == 1.0                       # to scale: one unit the same in x and y
    texts = " ".join(t.get_text() for t in ax.texts)
    for label in ("e = 0.7 a_o", "σ = 2.5 a_o", "t = 0.4 a_o", "2a = 2.4 a_o", "c_y = 2", "β = 0.2", "k = 0.25"):
        assert label in texts
    plt.close("all")


def test_dimensional_lengths_in_metres():
    _, P = ss.load_parameters("examples/caster_wheel.toml")
    ax = ss.sketch(ss.model("trailing_wheel"), P, e="0.05 m")
    d = drawn(ax)
    # the file: a = 0.14 m, sigma = 3 a, t = 0.5 a (examples/caster_wheel.toml)
    assert d == pytest.approx({"e": 0.05, "sigma": 0.42, "t": 0.07, "2a": 0.28}, rel=1e-12)
    assert ax.get_xlabel() == "x [m]"
    assert "k = 57.5 N m s/rad" in " ".join(t.get_text() for t in ax.texts)
    plt.close("all")


def test_drawn_into_a_given_axes_and_rigid_wheel():
    _, ax = plt.subplots()
    out = ss.sketch(ss.model("rigid_wheel"), ax=ax, e=0.2, I_star=1.0, m_B=5.0, c_y=1e5, k=2.0)
    assert out is ax and drawn(ax) == pytest.approx({"e": 0.2})
    plt.close("all")


def test_clear_messages():
    m = ss.model("trailing_wheel")
    with pytest.raises(ValueError, match="unknown parameter"):
        ss.sketch(m, e=0.5, bogus=1)
    with pytest.raises(ValueError, match="unknown geometry role"):
        ss.sketch(m, geometry={"wheelbase": "e"})
    with pytest.raises(ValueError, match="not parameters of"):
        ss.sketch(m, geometry={"e": "caster"})
    with pytest.raises(ValueError, match="scalar"):
        ss.sketch(m, e=np.array([0.1, 0.2]))


def test_user_model_without_geometry_is_told(monkeypatch):
    m = ss.model("trailing_wheel")
    monkeypatch.setattr(m, "name", "gear")          # what a user model looks like to sketch: not a book name
    with pytest.raises(ValueError, match="declares no geometry"):
        ss.sketch(m, e=0.5)
    ax = ss.sketch(m, geometry={"e": "e", "a": "a"}, e=0.5)
    assert drawn(ax) == pytest.approx({"e": 0.5, "2a": 2.0})
    plt.close("all")
