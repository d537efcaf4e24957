"""Every number printed on a chart is the value at the place where it is drawn (issue 24, item 1).

Charts of every kind are drawn (levels; time frequencies; a dimensional chart in km/h and Hz; a delay model
traced by D-subdivision; a user model in SI), and after ``canvas.draw()`` (the label layout has run) each
visible frequency label is compared with the frequency of its own curve at its anchor, the curve point the
layout chose (``text.shimmy_anchor``; the label's corner is 3 px off it).  The oracle is independent of the
traced curve: the roots of the characteristic equation at the anchor (companion-matrix eigenvalues, the
spectral discretisation of the delay model, the hand-written SI state space of (6.1)-(6.9) for the caster
wheel), the pair nearest the imaginary axis.  The agreement required is the label's printed precision:
half a unit of its last printed digit.
"""
import re
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from scipy.linalg import eig  # noqa: E402

import shimmy_sym as ss  # noqa: E402
from tests.test_oracles import trailing_wheel_pencil  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
NUMBER = re.compile(r"([-+]?\d*\.?\d+)(?:e([-+]?\d+))?")


def printed(text):
    """(value, half a unit of the last printed digit) of the number in a label such as ``ω_s=0.99``,
    ``2.35 Hz`` or ``1.5e+02 rad/s``."""
    body = text.split("=")[-1]
    m = NUMBER.search(body)
    mant, exp = m.group(1), int(m.group(2) or 0)
    decimals = len(mant.split(".")[1]) if "." in mant else 0
    return float(mant) * 10.0 ** exp, 0.5 * 10.0 ** (exp - decimals)


def nearest_pair(roots):
    roots = np.asarray(roots)
    roots = roots[roots.imag > 1e-9]
    return roots[np.argmin(np.abs(roots.real))]


def frequency_labels(ax):
    """Visible frequency labels after drawing: (text, anchor (x, y), curve)."""
    ax.figure.canvas.draw()
    out = []
    for t in ax.texts:
        curve = getattr(t, "shimmy_curve", None)
        if curve is None or not t.get_visible():
            continue
        assert t.shimmy_anchor is not None
        out.append((t.get_text(), t.shimmy_anchor, curve))
    return out


def check_labels(ax, oracle, at_least):
    """Every visible frequency label equals ``oracle(curve, x, y)`` at its anchor to its printed digits; the
    anchor lies on the label's own curve and within a few pixels of the label's corner."""
    labels = frequency_labels(ax)
    assert len(labels) >= at_least, [s for s, _, _ in labels]
    renderer = ax.figure.canvas.get_renderer()
    wrong = []
    for text, (xa, ya), curve in labels:
        assert np.min(np.hypot(np.asarray(curve.x) - xa, np.asarray(curve.y) - ya)) == 0.0  # a point of its curve
        t = next(t for t in ax.texts if t.get_text() == text and getattr(t, "shimmy_anchor", None) == (xa, ya))
        box = t.get_window_extent(renderer)
        px, py = ax.transData.transform((xa, ya))
        corner = min(np.hypot(cx - px, cy - py) for cx in (box.x0, box.x1) for cy in (box.y0, box.y1))
        assert corner < 6.0, (text, corner)
        value, half_unit = printed(text)
        true = oracle(curve, xa, ya)
        if abs(value - true) > half_unit * (1 + 1e-6) + 1e-6 * abs(true):
            wrong.append(f"{text!r} at ({xa:.4g}, {ya:.4g}): curve's value {true:.5g}")
    assert not wrong, wrong
    plt.close(ax.figure)
    return labels


def polynomial_oracle(model, kind):
    def oracle(curve, xa, ya):
        p = {**curve.fixed, curve.x_name: xa, curve.y_name: ya}
        lam = nearest_pair(model.eigenvalues(**p))
        assert abs(lam.real) < 1e-5 * abs(lam)            # the anchor is on a stability boundary
        if model.variable == "p":                           # path Laplace variable (trailing wheel)
            ws, w = lam.imag, lam.imag * p["V"]
        else:                                               # time (yaw_lateral, SI user models)
            w, ws = lam.imag, lam.imag / p["V"]
        return ws if kind == "path" else w
    return oracle


def test_level_chart_labels_state_the_value_at_their_anchor():
    """Fig. 6.4 type: trailing wheel, c_psi = 1, six damping levels (the issue's chart: 7 of 21 wrong before)."""
    st = ss.model("trailing_wheel")
    ax = ss.stability_chart(st, x=("V", 0.05, 20), y=("e", -2, 5), c_psi=1, k=[0, 0.1, 0.2, 0.25, 0.3, 0.4],
                            resolution=40)
    labels = check_labels(ax, polynomial_oracle(st, "path"), at_least=10)
    assert all(s.startswith(r"$\underline{\omega}_s$=") for s, _, _ in labels)


def test_time_frequency_labels_state_the_value_at_their_anchor():
    """Fig. 6.7 type: yaw and lateral compliance, frequency="time"."""
    yl = ss.model("yaw_lateral")
    ax = ss.stability_chart(yl, x=("V", 0.2, 30), y=("e", -1, 6), beta=0.2, c_y=[1, 2, 4, 8], k=0.25, kappa=1.0,
                            frequency="time", resolution=40)
    labels = check_labels(ax, polynomial_oracle(yl, "time"), at_least=8)
    assert all(s.startswith(r"$\underline{\omega}$=") for s, _, _ in labels)


def test_dimensional_labels_in_hz_state_the_value_at_their_anchor():
    """The caster wheel of examples/caster_wheel.toml in km/h and Hz, against the SI state space of
    (6.1)-(6.9) written by hand (tests.test_oracles.trailing_wheel_pencil) at the anchor's speed and caster."""
    _, params = ss.load_parameters(ROOT / "examples" / "caster_wheel.toml")
    ax = ss.dimensional_chart(params, "trailing_wheel", x=("V", "5 km/h", "150 km/h"), y=("e", -0.1, 0.5),
                              k=[0.0, 57.51, 120.0], speed_unit="km/h", frequency_unit="Hz", resolution=20)
    a = 0.14   # the file's values in SI
    si = dict(I=5.4, c_psi=0.0, C_F=70000.0, C_M=0.5 * a * 70000.0, kappa=411.6, sigma=3 * a, a=a)

    level_of = {id(c): level for level, curves in ax.boundaries.items() for c in curves}   # k [N m s/rad]

    def oracle(curve, V_kmh, e):
        E, A = trailing_wheel_pencil(k=float(level_of[id(curve)]), e=e, V=V_kmh / 3.6, **si)
        lam = nearest_pair(eig(A, E, right=False))
        assert abs(lam.real) < 1e-4 * abs(lam)
        return lam.imag / (2 * np.pi)
    labels = check_labels(ax, oracle, at_least=3)
    assert all(s.endswith(" Hz") for s, _, _ in labels)


def test_delay_model_labels_state_the_value_at_their_anchor():
    """Von Schlippe (D-subdivision traced) against the rightmost roots of the spectral discretisation."""
    vs = ss.model("trailing_wheel", tyre="von_schlippe")
    ax = ss.stability_chart(vs, x=("V", 0.05, 20), y=("e", -1, 5), k=[0.0, 0.2], shade=False, n_labels=2)

    def oracle(curve, xa, ya):
        roots = vs.rightmost(**{**curve.fixed, curve.x_name: xa, curve.y_name: ya})
        lam = nearest_pair(roots)
        assert abs(lam.real) < 1e-5 * max(1.0, abs(lam))
        return lam.imag                    # path Laplace variable: the path frequency
    check_labels(ax, oracle, at_least=3)


def test_every_candidate_anchor_has_its_own_text():
    """The layout decides the anchor first; the text is the one of that anchor (not of the first candidate)."""
    from shimmy_sym.plotting.draw import LabelLayout
    fig, ax = plt.subplots(figsize=(3, 2))
    ax.set_xlim(0, 10)
    ax.set_ylim(0, 10)
    ax.plot([0, 10], [5, 5], color="k")
    ax.text(1, 5, "XXXX", fontsize=20, ha="center", va="center")     # blocks the first candidate
    t = ax.text(1, 5, "first", fontsize=7)
    LabelLayout.of(ax).add(t, [[1, 5], [8, 5]], texts=["first", "second"])
    fig.canvas.draw()
    assert t.get_visible() and t.get_text() == "second" and t.shimmy_anchor == (8.0, 5.0)
    with pytest.raises(ValueError, match="one per candidate"):
        LabelLayout.of(ax).add(t, [[1, 5], [8, 5]], texts=["only one"])
    plt.close(fig)


@pytest.fixture(scope="module")
def landing_gear():
    from shimmy_sym.symbolic import define
    return define.load_factory(str(ROOT / "examples" / "landing_gear.py") + ":landing_gear")


def test_user_model_in_si_labels_hz_at_their_anchor(landing_gear):
    """Issue 29: a user model with SI parameters labels its frequencies in Hz (or rad/s), not in the book's
    underlined non-dimensional notation; the values are its eigenvalues' at the anchor (rad/s / 2 pi)."""
    from shimmy_sym.plotting.maps import si_model
    assert si_model(landing_gear) and not si_model(ss.model("trailing_wheel"))
    for unit, factor in (("Hz", 1 / (2 * np.pi)), ("rad/s", 1.0)):
        ax = ss.stability_chart(landing_gear, x=("V", 5, 100), y=("e", -0.3, 0.5), resolution=20,
                                frequency_unit=unit)
        time = polynomial_oracle(landing_gear, "time")
        labels = check_labels(ax, lambda c, x, y: time(c, x, y) * factor, at_least=2)
        assert all(s.endswith(" " + unit) and "underline" not in s for s, _, _ in labels)
    with pytest.raises(ValueError, match="frequency_unit"):
        ss.stability_chart(ss.model("trailing_wheel"), x=("V", 1, 2), y=("e", 0, 1), frequency_unit="Hz")


def test_cli_frequency_unit_for_a_user_model(tmp_path, capsys, landing_gear):
    from shimmy_sym.cli import main
    out = tmp_path / "gear.png"
    assert main(["chart", str(ROOT / "examples" / "landing_gear.py") + ":landing_gear", "--x", "V=5:100",
                 "--y", "e=-0.3:0.5", "--frequency-unit", "Hz", "-o", str(out), "--resolution", "20",
                 "--quiet"]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with pytest.raises(SystemExit):
        main(["chart", "trailing_wheel", "--x", "V=1:2", "--y", "e=0:1", "--frequency-unit", "Hz",
              "-o", str(tmp_path / "x.png"), "--quiet"])
    assert "--frequency-unit applies" in capsys.readouterr().err
