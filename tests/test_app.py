"""The explorer without a browser: what one update computes, the downloads, bad input, per-session state, the
newest-input-wins update loop and the ``shimmy app`` command line (tests/test_app_browser.py drives the page)."""
from __future__ import annotations

import asyncio
import math
import os
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import shimmy_sym as ss
from shimmy_sym.app import session as S

ROOT = Path(__file__).resolve().parent.parent


def _reload(tmp_path, text, name):
    path = tmp_path / "c.toml"
    path.write_text(text)
    header, params = ss.load_parameters(path)
    assert header["model"] == name
    return params.nondimensional(name)


def test_toml_of_a_nondimensional_configuration_reloads_to_the_same_groups(tmp_path):
    cfg = S.default_configuration(ss.model("trailing_wheel"), k=0.137, e=0.71, C_gyr=0.05)
    assert _reload(tmp_path, S.configuration_toml(cfg), "trailing_wheel") == cfg.values


def test_toml_of_yaw_lateral_with_gyroscopic_coupling_reloads_beta_and_zeta(tmp_path):
    """beta, zeta (6.35)-(6.36) are written as I_p, r, h; load_parameters derives them back."""
    cfg = S.default_configuration(ss.model("yaw_lateral"), beta=0.2, zeta=1.6, c_y=2.5, m=0.4)
    back = _reload(tmp_path, S.configuration_toml(cfg), "yaw_lateral")
    assert set(back) == set(cfg.values)
    for k, v in cfg.values.items():
        assert back[k] == pytest.approx(v, rel=1e-14, abs=1e-300), k
    with pytest.raises(ValueError, match="zeta"):
        S.configuration_toml(S.with_values(cfg, zeta=0.5))


def test_toml_of_a_dimensional_configuration_reloads_to_the_same_quantities(tmp_path):
    header, params = ss.load_parameters(ROOT / "examples" / "caster_wheel.toml")
    cfg = S.default_configuration(ss.model("trailing_wheel"), params, header, k=40.0)
    path = tmp_path / "c.toml"
    path.write_text(S.configuration_toml(cfg))
    _, back = ss.load_parameters(path)
    assert back.values == {**params.values, "k": 40.0}


def test_toml_is_refused_for_a_model_without_parameter_files():
    cfg = S.default_configuration(ss.model("rigid_wheel"), I_star=1.0, m_B=1.0, e=0.1, V=1.0, c_y=1.0)
    with pytest.raises(ValueError, match="rigid_wheel takes none"):
        S.configuration_toml(cfg)


def test_an_update_reports_the_critical_speed_and_the_margin_of_its_values():
    cfg = S.default_configuration(ss.model("yaw_lateral"))
    res = S.compute(cfg)
    m = ss.model("yaw_lateral")
    assert len(res.map.levels) == 4 == len(res.critical)
    for level, cs, mg in zip(cfg.levels[1], res.critical, res.margin):
        point = {**cfg.values, "c_y": level}
        # the oracle of the margin: the Hurwitz verdict and count (no eigenvalues)
        assert mg["unstable"] == int(m.unstable_count(**point))
        assert (mg["zeta"] < 0) == (not bool(m.is_stable(**point)))
        # the critical speed: just below it stable, just above unstable (Hurwitz verdicts)
        V = cs["speed"]
        assert bool(m.is_stable(**{**point, "V": V * (1 - 1e-9)})) and not m.is_stable(**{**point, "V": V * (1 + 1e-9)})
        assert mg["nearest"] == pytest.approx(min(abs(c - point["V"]) for r in cs["ranges"] for c in r
                                                  if not math.isclose(c, cfg.V_range[1])))


def test_the_damping_ratio_is_that_of_the_time_roots():
    """zeta of the path roots p equals zeta of the time roots s_ = V p (6.12): the margin needs no speed scale."""
    m = ss.model("trailing_wheel")
    vals = {**m.parameters, "V": 3.0, "e": 0.4, "k": 0.1}
    p = m.eigenvalues(**vals)
    s = ss.path_to_time(p, vals["V"])
    osc = s[np.abs(s.imag) > 1e-12]
    assert S.damping_margin(m, **vals)["zeta"] == pytest.approx(np.min(-osc.real / np.abs(osc)), rel=1e-12)


def test_a_dimensional_update_gives_critical_speeds_in_m_per_s():
    header, params = ss.load_parameters(ROOT / "examples" / "caster_wheel.toml")
    cfg = S.default_configuration(ss.model("trailing_wheel"), params, header, k=100.0)
    res = S.compute(cfg)
    v = params.values
    scale = math.sqrt(v["C_Falpha"] * v["a"] ** 3 / v["I"])          # (6.10): V = V_ sqrt(C a^3 / I)
    nd = params.replace(k=100.0).nondimensional("trailing_wheel")
    lo, hi = (x / scale for x in cfg.V_range)
    want = ss.critical_speed(ss.model("trailing_wheel"), V=(lo, hi), n_speeds=S.CRITICAL_SPEEDS,
                             **{k: x for k, x in nd.items() if k != "V"})
    ranges = np.asarray(want.ranges) * scale                          # a list of (start, end) for one point
    np.testing.assert_allclose(np.asarray(res.critical[0]["ranges"]), ranges, rtol=1e-12)
    assert res.map.units == "SI"


@pytest.mark.parametrize("change, match", [
    (dict(sigma=-1.0), r"sigma.*> 0"),
    (dict(k=float("nan")), r"\bk\b"),
])
def test_bad_values_are_one_line_errors_naming_the_parameter(change, match):
    cfg = S.with_values(S.default_configuration(ss.model("trailing_wheel")), **change)
    with pytest.raises(ValueError, match=match) as err:
        S.compute(cfg)
    assert "\n" not in str(err.value)


def test_bad_fields_are_refused_before_any_work():
    from dataclasses import replace
    cfg = S.default_configuration(ss.model("trailing_wheel"))
    cases = [(replace(cfg, x=("V", 5.0, 1.0)), "lo < hi"), (replace(cfg, y=("V", 0.1, 2.0)), "axes must differ"),
             (replace(cfg, levels=("e", (1.0,))), "is an axis"), (replace(cfg, V_range=(0.0, 5.0)), "0 < lo < hi"),
             (S.with_values(cfg, k=None), "give a value for k")]
    for bad, match in cases:
        with pytest.raises(ValueError, match=match):
            S.check_configuration(bad)
    with pytest.raises(ValueError, match="k: 'abc' is not a number"):
        S.parse_number("k", "abc")
    with pytest.raises(ValueError, match="is not a number"):
        S.parse_number("k", "__import__('os')")
    with pytest.raises(ValueError, match="at most 6 levels"):
        S.parse_levels("c_y", "1,2,3,4,5,6,7")
    with pytest.raises(ValueError, match="distinct"):
        S.parse_levels("c_y", "1, 1")
    assert S.parse_levels("c_y", "1, 2 4;8") == (1.0, 2.0, 4.0, 8.0)


def test_boundaries_csv_has_every_level():
    cfg = S.default_configuration(ss.model("yaw_lateral"))
    res = S.compute(cfg)
    rows = S.boundaries_csv(cfg, res).splitlines()
    assert rows[0].startswith("c_y,curve,kind,closed,V,e")
    assert {r.split(",")[0] for r in rows[1:]} == {"1.0", "2.0", "4.0", "8.0"}
    assert len(rows) - 1 == sum(len(b) for curves in res.map.curves for b in curves)


def test_modes_against_speed_change_sign_at_the_critical_speeds():
    """The tracked modes' smallest damping ratio changes sign where the Hurwitz-based critical_speed says."""
    cfg = S.default_configuration(ss.model("yaw_lateral"))
    sweep = S.modes_against_speed(cfg, n=400)
    res = S.compute(cfg)
    V = sweep.data["V"].values
    zmin = np.nanmin(sweep.data["damping_ratio"].values, axis=1)
    changes = V[1:][np.diff(np.sign(zmin)) != 0]
    lo, hi = cfg.V_range
    crossings = [c for r in res.critical[0]["ranges"] for c in r if not (math.isclose(c, lo) or math.isclose(c, hi))]
    step = V[1] - V[0]
    assert len(changes) == len(crossings) and np.all(np.abs(np.sort(changes) - np.sort(crossings)) <= step)
    assert S.render_modes(cfg, sweep, res.critical[0]).startswith(b"\x89PNG")
    with pytest.raises(ValueError, match="2, 2000"):
        S.modes_against_speed(cfg, n=10**6)


def test_sketch_and_report_of_a_dimensional_configuration(tmp_path):
    """The sketch pane's picture and the report download (ss.sketch, ss.report) of the configuration shown; a
    non-dimensional session gets the report's one-line reason."""
    header, params = ss.load_parameters(ROOT / "examples" / "caster_wheel.toml")
    cfg = S.default_configuration(ss.model("trailing_wheel"), params, header)
    assert S.render_sketch(cfg).startswith(b"\x89PNG")
    out = S.configuration_report(cfg, tmp_path / "r.html")
    text = (tmp_path / "r.html").read_text()
    assert "<html" in text.lower() and "data:image/png;base64" in text
    # the report's critical speed is the critical-speed scan of the same configuration (km/h vs the app's m/s)
    assert out["critical_speeds"], out
    nd = S.default_configuration(ss.model("trailing_wheel"))
    assert S.render_sketch(nd).startswith(b"\x89PNG")
    with pytest.raises(ValueError, match="--params"):
        S.configuration_report(nd, tmp_path / "x.html")


def test_chart_renders_png_and_svg():
    cfg = S.default_configuration(ss.model("trailing_wheel"))
    res = S.compute(cfg)
    assert S.render_chart(cfg, res).startswith(b"\x89PNG")
    assert b"<svg" in S.render_chart(cfg, res, fmt="svg")[:400]
    with pytest.raises(ValueError, match="'png' or 'svg'"):
        S.render_chart(cfg, res, fmt="exe")


# ---------------------------------------------------------------------------------------- the page's logic
pn = pytest.importorskip("panel", reason="the explorer's page needs panel (pip install 'shimmy_sym[app]')")


def test_two_sessions_never_share_state():
    from shimmy_sym.app.view import Explorer
    a, b = Explorer(), Explorer()
    a._on_text("k", "0.07")
    assert a.config.values["k"] == 0.07 and b.config.values["k"] == 0.25
    assert S.BOXES["trailing_wheel"]["values"]["k"] == 0.25


def test_the_newest_input_wins_and_obsolete_updates_never_start(monkeypatch):
    """Five inputs while one update computes: the pending ones are dropped, the newest is computed and shown."""
    from shimmy_sym.app import view
    computed = []

    def slow(self, cfg, modes=False):
        computed.append(cfg.values["k"])
        time.sleep(0.3)
        return S.ViewResult(None, [], [], 0.3), b"png", 0.0

    monkeypatch.setattr(view.Explorer, "_work", slow)
    monkeypatch.setattr(view, "readouts_pane", lambda cfg, res: "")
    ex = view.Explorer()

    async def drive():
        ex._on_text("k", "0.1")
        await asyncio.sleep(0.1)                      # the first update is computing
        for k in ("0.11", "0.12", "0.13", "0.14"):
            ex._on_text("k", k)
            await asyncio.sleep(0.01)
        for _ in range(200):
            await asyncio.sleep(0.02)
            if not ex._busy:
                break

    asyncio.run(drive())
    assert computed == [0.1, 0.14]
    assert ex._shown_config.values["k"] == 0.14 and not ex._busy


def test_a_bad_value_shows_its_message_and_keeps_the_chart():
    from shimmy_sym.app.view import Explorer
    ex = Explorer()

    async def drive():
        ex.request()
        while ex._busy:
            await asyncio.sleep(0.02)
        png = ex.chart.object
        ex._on_text("sigma", "-2")
        while ex._busy:
            await asyncio.sleep(0.02)
        return png

    png = asyncio.run(drive())
    assert "sigma" in ex.error.object and "&gt; 0" in ex.error.object
    assert ex.chart.object is png and png.startswith(b"\x89PNG")


# ---------------------------------------------------------------------------------------- the command line
def test_cli_refuses_bad_arguments(capsys):
    from shimmy_sym.cli import main
    with pytest.raises(SystemExit) as e:
        main(["app", "trailing_wheel"])
    assert e.value.code == 2
    assert "give user models as path/to/file.py:factory" in capsys.readouterr().err
    with pytest.raises(SystemExit) as e:
        main(["app", "--port", "70000"])
    assert e.value.code == 2 and "--port must be an integer in 0-65535" in capsys.readouterr().err
    with pytest.raises(SystemExit) as e:
        main(["app", "--params", "missing.toml"])
    assert e.value.code == 2 and "not found" in capsys.readouterr().err


@pytest.mark.slow
def test_cli_binds_loopback_by_default_and_warns_for_another_host():
    env = dict(os.environ, PYTHONPATH=str(ROOT), MPLBACKEND="Agg", PYTHONWARNINGS="default")
    proc = subprocess.Popen([sys.executable, "-m", "shimmy_sym.cli", "app", "--host", "0.0.0.0", "--port", "0"],
                            cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = []
    t = threading.Thread(target=lambda: line.append(proc.stdout.readline()), daemon=True)
    t.start()
    t.join(180)
    proc.terminate()
    _, err = proc.communicate(timeout=20)
    assert line and line[0].startswith("shimmy_sym explorer: http://0.0.0.0:"), line
    assert "every computer that reaches this address can use it" in err
    from shimmy_sym.cli import build_parser
    assert build_parser().parse_args(["app"]).host == "127.0.0.1"


def test_explore_returns_the_view_with_the_values_given():
    view = ss.explore(ss.model("yaw_lateral"), c_y=2.0, beta=0.2)
    boxes = {w.css_classes[0]: w.value for w in view.select(pn.widgets.TextInput) if w.css_classes}
    assert boxes["shimmy-input-c_y"] == "2" and boxes["shimmy-input-beta"] == "0.2"
    with pytest.raises(TypeError, match="model object"):
        ss.explore("yaw_lateral")


def test_a_dimensional_session_has_si_controls_and_updates():
    from shimmy_sym.app.view import Explorer
    header, params = ss.load_parameters(ROOT / "examples" / "nose_gear.toml")
    ex = Explorer(params=params, header=header)
    assert ex.model_select.value == "nose gear (illustrative) (SI, --params)"
    assert ex._inputs["k"][0].label == "k [N m s/rad]" and ex.config.values["k"] == 20.0

    async def drive():
        ex._on_text("k", "35")
        while ex._busy:
            await asyncio.sleep(0.02)

    asyncio.run(drive())
    assert ex._shown_config.values["k"] == 35.0 and ex.error.object.count("data-error=''") == 1
    assert "m/s" in ex.readouts.object


def test_an_unset_axis_value_gives_a_chart_without_operating_point():
    """A required parameter on an axis (V has no book default) needs no value: the chart and the critical speeds
    are drawn, the margin waits for it."""
    cfg = S.default_configuration(ss.model("trailing_wheel"))
    cfg = S.with_values(cfg, V=None)
    res = S.compute(cfg)
    assert res.margin[0]["unstable"] == -1 and math.isnan(res.margin[0]["zeta"])
    assert res.critical[0]["speed"] == pytest.approx(S.compute(S.default_configuration(
        ss.model("trailing_wheel"))).critical[0]["speed"], rel=1e-14)
    assert S.render_chart(cfg, res).startswith(b"\x89PNG")
    with pytest.raises(ValueError, match="give a value for I_star, m_B, c_y"):
        S.check_configuration(S.default_configuration(ss.model("rigid_wheel")))


def test_downloads_before_the_first_chart_say_so():
    from shimmy_sym.app.view import Explorer
    ex = Explorer()
    assert ex.download_chart("png").getvalue() == b"" and "no chart yet" in ex.error.object
    assert ex.download_csv().getvalue() == "" and ex.download_toml().getvalue().startswith("# not available")


def test_an_uploaded_tir_file_gives_the_same_quantities_as_the_file():
    tir = ROOT / "examples" / "tyres" / "passenger_205_55R16.tir"
    q, source = S.tyre_quantities(tir.read_bytes(), "front.tir", "4.2 kN", "2.4 bar")
    want = ss.read_tir(tir).linear(4200.0, 2.4e5).quantities()
    assert q == {k: float(v) for k, v in want.items()} and source.startswith("tyre front.tir at Fz = 4200 N")
    with pytest.raises(ValueError, match="front.tir"):
        S.tyre_quantities(b"[MODEL]\nFITTYP = 99\n", "front.tir", "4.2 kN")
    with pytest.raises(ValueError, match="more than"):
        S.tyre_quantities(b"$" * (2 ** 23), "big.tir", "4.2 kN")


def test_a_tir_upload_replaces_the_tyre_quantities_of_an_si_session():
    from shimmy_sym.app.view import Explorer
    header, params = ss.load_parameters(ROOT / "examples" / "caster_wheel.toml")
    ex = Explorer(params=params, header=header)
    assert ex.tyre.visible
    tir = ROOT / "examples" / "tyres" / "passenger_205_55R16.tir"
    want = ss.read_tir(tir).linear(4000.0).quantities()

    async def drive():
        ex.tyre_load.value = "4 kN"
        ex.tyre_file.filename = "passenger.tir"
        ex.tyre_file.value = tir.read_bytes()
        while ex._busy:
            await asyncio.sleep(0.02)

    asyncio.run(drive())
    for k, v in want.items():
        assert ex._shown_config.values[k] == float(v) and ex._inputs[k][0].value == pytest.approx(float(v))
    ex.model_select.value = "yaw_lateral, fifth order (6.3)"
    assert not ex.tyre.visible
