"""The explorer in a real browser (Debian's chromium driven by Selenium and chromium-driver).

``shimmy app`` is started on a free port as a user would start it; the page is loaded; a slider is dragged and
the chart must change, the critical-speed readout must equal ``ss.critical_speed`` for the values the page
shows; a bad value must give its one-line message and the app must go on working; a second tab must not see the
first one's state; the TOML download must reload with ``ss.load_parameters`` to the same values.  The
end-to-end update time (input to redrawn chart, measured in the page) is printed and written to
``app_timings.json`` beside the screenshots.

Where no browser can be installed (``.ci/run`` installs chromium and chromium-driver where apt-get exists) the
tests skip and say why; they never pass without one.  Screenshots go to a temporary folder, and to
``$SHIMMY_APP_SCREENSHOTS`` when that is set (docs/app/ is made so).
"""
from __future__ import annotations

import json
import math
import os
import shutil
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import shimmy_sym as ss

ROOT = Path(__file__).resolve().parent.parent
pytestmark = pytest.mark.slow

#: a deep querySelector through the shadow roots of Panel's components
DEEP = """
function deep(sel, root) { root = root || document; const f = root.querySelector(sel); if (f) return f;
  for (const el of root.querySelectorAll('*')) { if (el.shadowRoot) { const g = deep(sel, el.shadowRoot);
    if (g) return g; } } return null; }
function inner(cls, sel) { const host = deep(cls); if (!host) return null;
  return (host.shadowRoot && host.shadowRoot.querySelector(sel)) || host.querySelector(sel) || deep(sel, host); }
function all(sel, root, out) { root = root || document; out = out || [];
  root.querySelectorAll(sel).forEach(e => out.push(e));
  root.querySelectorAll('*').forEach(el => { if (el.shadowRoot) all(sel, el.shadowRoot, out); }); return out; }
"""


def _onset(cs) -> float:
    """The readout's critical speed: the crossing of a configuration stable at the lowest speed, else NaN
    (the page names the other two statuses in words)."""
    return float(cs.speed) if str(cs.status) == "onset" else math.nan


def _browser():
    """(chromium, chromedriver) paths, or skip naming what is missing."""
    try:
        import selenium  # noqa: F401
    except ImportError:
        pytest.skip("selenium is not installed (pip install 'shimmy_sym[dev]')")
    try:
        import panel  # noqa: F401
    except ImportError:
        pytest.skip("panel is not installed (pip install 'shimmy_sym[app]')")
    chromium = next((shutil.which(n) for n in ("chromium", "chromium-browser") if shutil.which(n)), None)
    driver = shutil.which("chromedriver") or (Path("/usr/bin/chromedriver").exists() and "/usr/bin/chromedriver")
    if not chromium or not driver:
        pytest.skip("no browser: Debian's chromium and chromium-driver are not installed (.ci/run installs them "
                    "where apt-get can)")
    return chromium, driver


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _serve(*args):
    """``shimmy app --port P [args]`` in a subprocess; yields its URL."""
    _browser()
    port = _free_port()
    env = dict(os.environ, PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""), MPLBACKEND="Agg")
    proc = subprocess.Popen([sys.executable, "-m", "shimmy_sym.cli", "app", "--port", str(port), *args], cwd=ROOT,
                            env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = []
    reader = threading.Thread(target=lambda: line.append(proc.stdout.readline()), daemon=True)
    reader.start()
    reader.join(180)
    try:
        if not line or not line[0].strip():
            proc.kill()
            pytest.fail(f"shimmy app printed no URL: {proc.stderr.read()[-2000:] if proc.poll() is not None else ''}")
        url = line[0].split(": ", 1)[1].strip()
        assert url == f"http://127.0.0.1:{port}/", line[0]
        yield url
    finally:
        proc.terminate()
        try:
            proc.wait(10)
        except subprocess.TimeoutExpired:
            proc.kill()


@pytest.fixture(scope="module")
def server():
    yield from _serve()


@pytest.fixture(scope="module")
def si_server():
    yield from _serve("--params", "examples/caster_wheel.toml")


@pytest.fixture(scope="module")
def artefacts(tmp_path_factory):
    """The folder of the screenshots (and ``$SHIMMY_APP_SCREENSHOTS`` to copy them to)."""
    out = tmp_path_factory.mktemp("app_screenshots")
    yield out
    dest = os.environ.get("SHIMMY_APP_SCREENSHOTS")
    if dest:
        Path(dest).mkdir(parents=True, exist_ok=True)
        for f in out.iterdir():
            shutil.copy(f, Path(dest) / f.name)


@pytest.fixture(scope="module")
def browser(server, tmp_path_factory):
    chromium, driver_path = _browser()
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    opts = webdriver.ChromeOptions()
    for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--window-size=1400,1250"):
        opts.add_argument(a)
    opts.binary_location = chromium
    downloads = tmp_path_factory.mktemp("downloads")
    opts.add_experimental_option("prefs", {"download.default_directory": str(downloads),
                                           "download.prompt_for_download": False})
    try:
        d = webdriver.Chrome(service=Service(driver_path), options=opts)
    except Exception as exc:               # a browser that cannot start is no browser: say why
        pytest.skip(f"chromium did not start: {str(exc).splitlines()[0]}")
    d.execute_cdp_cmd("Page.setDownloadBehavior", {"behavior": "allow", "downloadPath": str(downloads)})
    d.downloads = downloads
    yield d
    d.quit()


def js(d, body, *args):
    return d.execute_script(DEEP + body, *args)


def status(d):
    """(update number, configuration shown) from the status line."""
    got = js(d, "const e = deep('.shimmy-status'); return e ? [e.dataset.gen, e.dataset.config || ''] : null;")
    if not got:
        return 0, None
    return int(got[0]), (json.loads(got[1]) if got[1] else None)


def chart_src(d):
    return js(d, "const i = inner('.shimmy-chart', 'img'); return i ? i.getAttribute('src') : null;")


def wait(predicate, timeout=60.0, what="condition", detail=None):
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        got = predicate()
        if got:
            return got
        time.sleep(0.02)
    raise AssertionError(f"timed out after {timeout:g} s waiting for {what}" + (f" ({detail()})" if detail else ""))


def busy(d):
    return js(d, "const e = deep('.shimmy-busy'); return e ? e.dataset.busy : '1';") != "0"


def settled(d, quiet=0.3, timeout=90.0):
    """Wait until the page says no update is pending or computing (for ``quiet`` seconds); return the status."""
    since = None
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        time.sleep(0.05)
        if busy(d) or status(d)[0] == 0:
            since = None
        elif since is None:
            since = time.monotonic()
        elif time.monotonic() - since > quiet:
            return status(d)
    raise AssertionError("the page kept updating")


def readout(d, cls):
    return [float(v) for v in js(d, f"return all('.{cls}').map(e => e.dataset.value);")]


def error_text(d):
    return js(d, "const e = deep('.shimmy-error'); return e ? e.dataset.error : null;")


def type_value(d, cls, text):
    """Type into a Panel TextInput and commit with Enter; return the time (performance.now, ms) of the commit."""
    from selenium.webdriver.common.keys import Keys
    box = js(d, f"return inner('.{cls}', 'input');")
    d.execute_script("arguments[0].focus(); arguments[0].value = '';", box)   # no event (clear() would commit '')
    box.send_keys(text)
    t = d.execute_script("return performance.now();")
    box.send_keys(Keys.ENTER)
    return t


def input_value(d, cls):
    return js(d, f"return inner('.{cls}', 'input').value;")


def watch_chart(d):
    """Record in the page the time of every change of the chart image (a MutationObserver)."""
    js(d, "window.__chart_changes = []; const root = deep('.shimmy-chart'); const host = root.shadowRoot || root;"
          "new MutationObserver(() => window.__chart_changes.push(performance.now())).observe(host, "
          "{subtree: true, attributes: true, childList: true, attributeFilter: ['src']}); return true;")


def chart_changes(d):
    return d.execute_script("return window.__chart_changes || [];")


def critical_oracle(shown):
    m = ss.model("trailing_wheel")
    assert shown["model"] == m.key
    values = {k: v for k, v in shown["values"].items() if k != "V"}
    return _onset(ss.critical_speed(m, V=tuple(shown["V_range"]), n_speeds=256, **values))


def test_explorer_in_a_real_browser(server, browser, artefacts):
    from selenium.webdriver.common.action_chains import ActionChains
    d = browser
    timings = {}
    t0 = time.monotonic()
    d.get(server)
    wait(lambda: status(d)[0] >= 1 and chart_src(d), 120, "the first chart")
    timings["first_chart_s"] = time.monotonic() - t0
    gen, shown = settled(d)
    d.save_screenshot(str(artefacts / "app_trailing_wheel.png"))
    assert shown["values"]["k"] == 0.25 and shown["x"] == ["V", 0.05, 20.0]
    # the readout is ss.critical_speed for the values shown
    crit = readout(d, "shimmy-crit")
    assert len(crit) == 1 and math.isclose(crit[0], critical_oracle(shown), rel_tol=1e-12), crit

    # drag the steer-damping slider: the chart follows, and the last values shown are the slider's
    src0 = chart_src(d)
    watch_chart(d)
    handle = js(d, "return inner('.shimmy-slider-k', '.noUi-handle');")
    assert handle is not None, "no slider handle for k"
    t_drag = d.execute_script("return performance.now();")
    ActionChains(d).click_and_hold(handle).move_by_offset(12, 0).pause(0.2).move_by_offset(12, 0).pause(0.2) \
        .move_by_offset(12, 0).release().perform()
    t_release = d.execute_script("return performance.now();")
    wait(lambda: chart_src(d) != src0, 60, "the chart to change after the drag")
    gen2, shown2 = settled(d)
    changes = chart_changes(d)
    assert gen2 > gen and shown2["values"]["k"] > 0.25, shown2["values"]
    typed_k = float(js(d, "return inner('.shimmy-input-k', 'input').value;"))
    assert math.isclose(typed_k, shown2["values"]["k"], rel_tol=1e-5)     # the newest input won
    timings["drag"] = {"updates_shown": gen2 - gen, "first_change_after_drag_start_ms": changes[0] - t_drag,
                       "last_change_after_release_ms": max(changes[-1] - t_release, 0.0)}
    crit2 = readout(d, "shimmy-crit")
    assert math.isclose(crit2[0], critical_oracle(shown2), rel_tol=1e-12)
    assert not math.isclose(crit2[0], crit[0], rel_tol=1e-6)
    d.save_screenshot(str(artefacts / "app_after_drag.png"))

    # a typed value: end-to-end time from Enter to the redrawn chart, three times
    e2e, server_ms = [], []
    for k in ("0.1", "0.2", "0.15"):
        watch_chart(d)
        before = status(d)[0]
        t_enter = type_value(d, "shimmy-input-k", k)
        wait(lambda: chart_changes(d) and status(d)[0] > before, 60, f"the chart for k = {k}",
             lambda: f"error {error_text(d)!r}, k box {input_value(d, 'shimmy-input-k')!r}")
        e2e.append(chart_changes(d)[-1] - t_enter)
        server_ms.append([1e3 * float(x) for x in js(d, "const e = deep('.shimmy-status'); "
                                                     "return [e.dataset.compute, e.dataset.render];")])
        _, shown3 = settled(d)
        assert shown3["values"]["k"] == float(k)
        assert math.isclose(readout(d, "shimmy-crit")[0], critical_oracle(shown3), rel_tol=1e-12)
    timings["typed_value_to_chart_ms"] = e2e
    timings["server_compute_and_draw_ms"] = server_ms
    timings["load_average"] = os.getloadavg()[0]

    # bad values: one line naming the parameter, the chart stays, the app keeps working
    src_good = chart_src(d)
    type_value(d, "shimmy-input-sigma", "-1")
    msg = wait(lambda: error_text(d), 30, "the error message for sigma = -1")
    assert "sigma" in msg and "> 0" in msg and "\n" not in msg, msg
    type_value(d, "shimmy-input-k", "abc")
    msg = wait(lambda: (error_text(d) or "").startswith("k:") and error_text(d), 30, "the message for k = abc")
    assert msg == "k: 'abc' is not a number", msg
    assert chart_src(d) == src_good
    d.save_screenshot(str(artefacts / "app_bad_value.png"))
    before = status(d)[0]
    type_value(d, "shimmy-input-sigma", "3")
    type_value(d, "shimmy-input-k", "0.3")
    wait(lambda: status(d)[0] > before and status(d)[1]["values"]["k"] == 0.3, 60, "recovery")
    _, shown4 = settled(d)
    assert error_text(d) == "" and shown4["values"]["sigma"] == 3.0 and chart_src(d) != src_good

    # a second tab has its own state
    first = d.current_window_handle
    d.switch_to.new_window("tab")
    d.get(server)
    wait(lambda: status(d)[0] >= 1, 120, "the second tab's chart")
    _, other = settled(d)
    assert other["values"]["k"] == 0.25
    type_value(d, "shimmy-input-k", "0.05")
    wait(lambda: status(d)[1]["values"]["k"] == 0.05, 60, "the second tab's update")
    d.close()
    d.switch_to.window(first)
    assert status(d)[1]["values"]["k"] == 0.3

    # the TOML download reloads to the values shown
    for f in d.downloads.iterdir():
        f.unlink()
    js(d, "return inner('.shimmy-dl-toml', 'button');").click()        # a real click (a script's is ignored)
    path = wait(lambda: next((f for f in d.downloads.glob("*.toml")), None), 30, "the TOML download")
    wait(lambda: path.stat().st_size > 0, 10, "the download to finish")
    header, params = ss.load_parameters(path)
    assert header["model"] == "trailing_wheel"
    back = params.nondimensional("trailing_wheel")
    assert back == pytest.approx(shown4["values"], rel=1e-15, abs=0), (back, shown4["values"])

    # the modes tab: drawn when opened, for the values shown
    assert js(d, "const i = inner('.shimmy-modes', 'img'); return i ? i.getAttribute('src') : null;") in (None, "")
    tab = js(d, "return all('.bk-tab').find(t => t.textContent.includes('modes against speed'));")
    tab.click()
    wait(lambda: js(d, "const i = inner('.shimmy-modes', 'img'); return i && i.getAttribute('src');"), 60,
         "the modes chart")
    d.save_screenshot(str(artefacts / "app_modes.png"))

    # the sketch tab: drawn when opened (ss.sketch of the values shown)
    assert js(d, "const i = inner('.shimmy-sketch', 'img'); return i ? i.getAttribute('src') : null;") in (None, "")
    tab = js(d, "return all('.bk-tab').find(t => t.textContent.trim() === 'sketch');")
    tab.click()
    wait(lambda: js(d, "const i = inner('.shimmy-sketch', 'img'); return i && i.getAttribute('src');"), 60,
         "the sketch")
    d.save_screenshot(str(artefacts / "app_sketch.png"))

    # the yaw_lateral model with its four levels of c_y
    watch_chart(d)
    before = status(d)[0]
    js(d, "const s = inner('.shimmy-model', 'select'); s.value = 'yaw_lateral, fifth order (6.3)';"
          "s.dispatchEvent(new Event('change', {bubbles: true})); return true;")
    wait(lambda: status(d)[0] > before and status(d)[1]["model"] == "yaw_lateral", 120, "the yaw_lateral chart")
    _, shown5 = settled(d)
    assert shown5["levels"] == ["c_y", [1.0, 2.0, 4.0, 8.0]]
    crits = readout(d, "shimmy-crit")
    m = ss.model("yaw_lateral")
    want = [_onset(ss.critical_speed(m, V=tuple(shown5["V_range"]), n_speeds=256,
                                     **{**{k: v for k, v in shown5["values"].items() if k != "V"}, "c_y": c}))
            for c in (1.0, 2.0, 4.0, 8.0)]
    np.testing.assert_allclose(crits, want, rtol=1e-12)
    d.save_screenshot(str(artefacts / "app_yaw_lateral.png"))
    (artefacts / "app_timings.json").write_text(json.dumps(timings, indent=1))
    print("end-to-end timings:", json.dumps(timings))


def test_an_si_session_takes_a_tir_file(si_server, browser, artefacts):
    """``--params``: SI controls; an uploaded .tir file with a load sets a, sigma, t, C_Falpha; the readout is the
    critical speed in m/s of those values (the SI scale of (6.10) applied by hand)."""
    d = browser
    d.get(si_server)
    wait(lambda: status(d)[0] >= 1, 120, "the first SI chart")
    _, shown = settled(d)
    assert shown["values"]["k"] == 57.51 and shown["x"][0] == "V"
    type_value(d, "shimmy-tir-load", "4 kN")
    tir = ROOT / "examples" / "tyres" / "passenger_205_55R16.tir"
    js(d, "return inner('.shimmy-tir', 'input[type=file]');").send_keys(str(tir))
    want = ss.read_tir(tir).linear(4000.0).quantities()
    wait(lambda: status(d)[1]["values"]["a"] == float(want["a"]), 60, "the tyre's quantities on the chart")
    _, shown = settled(d)
    for k, v in want.items():
        assert shown["values"][k] == float(v), k
    before = status(d)[0]
    type_value(d, "shimmy-input-k", "5")                 # a weak damper: shimmy between two critical speeds
    wait(lambda: status(d)[0] > before and status(d)[1]["values"]["k"] == 5.0, 60, "the chart for k = 5 N m s/rad")
    _, shown = settled(d)
    _, params = ss.load_parameters(ROOT / "examples" / "caster_wheel.toml")
    p = params.replace(**shown["values"])
    v = p.values
    scale = math.sqrt(v["C_Falpha"] * v["a"] ** 3 / v["I"])            # (6.10): V = V_ sqrt(C a^3 / I)
    nd = {k: x for k, x in p.nondimensional("trailing_wheel").items() if k != "V"}
    lo, hi = (x / scale for x in shown["V_range"])
    cs = ss.critical_speed(ss.model("trailing_wheel"), V=(lo, hi), n_speeds=256, **nd)
    got = readout(d, "shimmy-crit")[0]
    assert (math.isnan(got) and math.isnan(_onset(cs))) or math.isclose(got, _onset(cs) * scale, rel_tol=1e-12)
    ranges = json.loads(js(d, "return all('.shimmy-ranges')[0].dataset.value;"))
    assert len(ranges) == 1 and math.isfinite(got)
    np.testing.assert_allclose(ranges, np.asarray(cs.ranges) * scale, rtol=1e-12)
    d.save_screenshot(str(artefacts / "app_si_tyre.png"))
