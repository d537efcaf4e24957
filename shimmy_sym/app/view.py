"""The explorer's page (Panel): controls, the live stability chart, readouts, downloads, one function per pane.

One :class:`Explorer` per browser session (``shimmy app`` builds a new one for every page load; two tabs never
share state).  An input change schedules an update: after :data:`THROTTLE` seconds without a newer input the
latest configuration is read, checked and computed in a bounded worker pool (:data:`WORKERS` threads shared by
all sessions, one computation in flight per session); an update that a newer input made obsolete before it
started never starts, and a finished computation is shown only if nothing newer has been shown.  Bad input
shows one line in the page (the ``ValueError`` of the check) and leaves the last chart in place.

The browser can only set numbers and choose from lists the server made: no input names a file, and nothing
typed is evaluated (numbers are parsed by :func:`~shimmy_sym.app.session.parse_number`, at most 64
characters).
"""
from __future__ import annotations

import asyncio
import html
import io
import tempfile
from pathlib import Path
import json
import math
import time
from concurrent.futures import ThreadPoolExecutor

import panel as pn

from shimmy_sym.app import session as S

__all__ = ["Explorer", "book_models", "chart_pane", "readouts_pane", "status_pane", "busy_pane", "error_pane", "downloads_pane",
           "modes_pane", "sketch_pane", "SKETCH_TAB", "THROTTLE", "WORKERS", "MAX_SECONDS"]

#: seconds an input must stay unchanged before its update starts (a dragged slider sends many values)
THROTTLE = 0.03
#: worker threads shared by every session of a server (the machine's cores)
WORKERS = 2
#: an update that takes longer is abandoned with a message (its result is never shown)
MAX_SECONDS = 20.0

#: index of the modes tab (its chart is computed and drawn only while it is open)
MODES_TAB = 1
#: index of the sketch tab (drawn only while it is open)
SKETCH_TAB = 2
ABOUT = ("<p style='font-size:smaller'>Drag a slider or type a value: the chart, the critical speeds and the damping "
         "margin follow.  The white dot is the operating point (the values of the two axis parameters).  Grey: "
         "unstable, oscillatory (shimmy); red: a real root diverges.  The downloads are of the chart shown.  "
         "Open <i>modes against speed</i> for the damping ratio of every root over the critical-speed range.</p>")

_POOL = ThreadPoolExecutor(max_workers=WORKERS, thread_name_prefix="shimmy-app")


def book_models() -> dict:
    """The book's polynomial models by label: ``{"trailing_wheel (straight tangent)": model, ...}``.

    Returns
    -------
    dict of str -> LinearModel
    """
    from shimmy_sym.numeric import model
    out = {}
    for name, tyre, label in (("trailing_wheel", "straight_tangent", "trailing_wheel, straight tangent (6.2)"),
                              ("trailing_wheel", "single_point", "trailing_wheel, single point (6.2)"),
                              ("yaw_lateral", None, "yaw_lateral, fifth order (6.3)"),
                              ("rigid_wheel", None, "rigid_wheel (6.3, SI values)")):
        out[label] = model(name, tyre)
    return out


# ---------------------------------------------------------------------------------------------- panes
def chart_pane(png: bytes | None):
    """The stability chart as an image.

    Parameters
    ----------
    png : bytes or None
        PNG of :func:`~shimmy_sym.app.session.render_chart` (None: empty until the first update).
    """
    return pn.pane.PNG(png, width=750, css_classes=["shimmy-chart"], name="chart")   # 7.5 in at 100 dpi: no scaling


#: the readout of a critical speed that is not a crossing (shimmy_sym.sweeps.CriticalSpeed.status)
_STATUS_TEXT = {"unstable_at_low": "unstable already at the lowest speed", "stable": "stable throughout"}


def _fmt(v, unit=""):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "&ndash;"
    return f"{v:.5g}{(' ' + unit) if unit else ''}"


def readouts_pane(config, result) -> str:
    """HTML of the readouts: critical speeds and unstable speed ranges per level, the damping margin at the
    operating speed.  Every number carries its full value in a ``data-value`` attribute (read by the tests).

    Parameters
    ----------
    config : Configuration or None
        The configuration computed.
    result : ViewResult or None
        Its update (None: "computing").
    """
    if result is None:
        return "<p>computing&hellip;</p>"
    unit = "m/s" if config.dimensional else config.model.parameter_specs["V"].unit if "V" in \
        config.model.parameter_specs else ""
    lvl = config.levels[0] if config.levels else None
    rows = []
    for cs, mg in zip(result.critical, result.margin):
        level = "" if cs["level"] is None else f"{lvl} = {cs['level']:g}"
        ranges = ", ".join(f"{a:.4g}&ndash;{b:.4g}" for a, b in cs["ranges"]) or "none"
        zeta = mg["zeta"]
        verdict = ("no operating point (give the axis values)" if mg["unstable"] < 0 else
                   f"{'unstable' if mg['unstable'] else 'stable'} ({mg['unstable']} roots Re &gt; 0)")
        rows.append(
            f"<tr><td>{html.escape(level)}</td>"
            f"<td class='shimmy-crit' data-value='{cs['speed']!r}' data-status='{cs['status']}'>"
            f"{_STATUS_TEXT.get(cs['status']) or _fmt(cs['speed'], unit)}</td>"
            f"<td class='shimmy-ranges' data-value='{html.escape(json.dumps(cs['ranges']), quote=True)}'>{ranges}</td>"
            f"<td class='shimmy-zeta' data-value='{zeta!r}'>{_fmt(zeta)}</td>"
            f"<td>{verdict}</td>"
            f"<td class='shimmy-nearest' data-value='{mg['nearest']!r}'>{_fmt(mg['nearest'], unit)}</td></tr>")
    lo, hi = config.V_range
    V = config.values.get("V")
    return (f"<table class='shimmy-readouts'><tr><th>level</th><th>critical speed</th>"
            f"<th>unstable speeds in {lo:.4g}&ndash;{hi:.4g}</th><th>&zeta;<sub>min</sub> at V = {_fmt(V, unit)}</th>"
            f"<th>at the operating point</th><th>to the nearest critical speed</th></tr>{''.join(rows)}</table>"
            "<p style='font-size:smaller'>critical speed: the lowest speed where a configuration stable at the "
            "lowest searched speed loses stability (<code>ss.critical_speed</code>); &zeta;<sub>min</sub>: "
            "smallest damping ratio &minus;Re&lambda;/|&lambda;| of the oscillatory roots "
            "(<code>model.eigenvalues</code>), negative when a mode grows.</p>")


def status_pane(gen: int, result, render_seconds: float, total_seconds: float, config=None) -> str:
    """HTML of the status line: the update counter and the time spent; ``data-gen`` and ``data-config`` (the
    exact values of the chart shown, JSON) are read by the tests.

    Parameters
    ----------
    gen : int
        Number of the update shown.
    result : ViewResult or None
    render_seconds, total_seconds : float
        Time to draw the chart, and from the input to the chart sent (server side).
    config : Configuration, optional
        The configuration shown.
    """
    if result is None:
        return f"<span class='shimmy-status' data-gen='{gen}'>no chart yet</span>"
    shown = ""
    if config is not None:
        shown = html.escape(json.dumps({"model": config.model.key, "values": config.values,
                                        "x": list(config.x), "y": list(config.y), "V_range": list(config.V_range),
                                        "levels": None if config.levels is None else
                                        [config.levels[0], list(config.levels[1])]}), quote=True)
    return (f"<span class='shimmy-status' data-gen='{gen}' data-config='{shown}' data-compute='{result.seconds!r}' "
            f"data-render='{render_seconds!r}'>update {gen}: computed in {1e3 * result.seconds:.0f} ms, drawn in "
            f"{1e3 * render_seconds:.0f} ms (server, {1e3 * total_seconds:.0f} ms in all)</span>")


def busy_pane(busy: bool) -> str:
    """HTML of the activity indicator (``data-busy`` is 1 while an update is pending or computing).

    Parameters
    ----------
    busy : bool
    """
    return (f"<span class='shimmy-busy' data-busy='{int(busy)}' style='color:#555'>"
            f"{'computing&hellip;' if busy else ''}</span>")


def error_pane(message: str) -> str:
    """HTML of the one-line error (empty when the input is good).

    Parameters
    ----------
    message : str
        The ``ValueError``'s text (whitespace folded to one line, at most 300 characters).
    """
    if not message:
        return "<span class='shimmy-error' data-error=''></span>"
    one = " ".join(str(message).split())[:300]
    return (f"<span class='shimmy-error' data-error='{html.escape(one, quote=True)}' style='color:#b00020'>"
            f"&#9888; {html.escape(one)} <span style='color:#555'>(the chart shows the last valid input)</span>"
            "</span>")


def downloads_pane(explorer) -> pn.Row:
    """Download buttons: the configuration as TOML, the chart as PNG and SVG, the boundaries as CSV (of the chart
    shown), and the one-page report (HTML; dimensional configurations).

    Parameters
    ----------
    explorer : Explorer
        The session whose chart is downloaded.
    """
    return pn.Row(
        pn.widgets.FileDownload(callback=explorer.download_toml, filename="shimmy_configuration.toml",
                                label="configuration (TOML)",
                                css_classes=["shimmy-dl-toml"]),
        pn.widgets.FileDownload(callback=lambda: explorer.download_chart("png"), filename="shimmy_chart.png",
                                label="chart (PNG)", css_classes=["shimmy-dl-png"]),
        pn.widgets.FileDownload(callback=lambda: explorer.download_chart("svg"), filename="shimmy_chart.svg",
                                label="chart (SVG)", css_classes=["shimmy-dl-svg"]),
        pn.widgets.FileDownload(callback=explorer.download_csv, filename="shimmy_boundaries.csv",
                                label="boundaries (CSV)", css_classes=["shimmy-dl-csv"]),
        pn.widgets.FileDownload(callback=explorer.download_report, filename="shimmy_report.html",
                                label="report (HTML)", css_classes=["shimmy-dl-report"]))


def modes_pane(png: bytes | None):
    """Damping ratio of the tracked, named modes against speed (``ss.modes``,
    :func:`~shimmy_sym.app.session.render_modes`), drawn while its tab is open.

    Parameters
    ----------
    png : bytes or None
    """
    return pn.pane.PNG(png, width=750, css_classes=["shimmy-modes"], name="modes against speed")


def sketch_pane(png: bytes | None):
    """The top view of the configuration to scale (``ss.sketch``, :func:`~shimmy_sym.app.session.render_sketch`),
    drawn while its tab is open.

    Parameters
    ----------
    png : bytes or None
    """
    return pn.pane.PNG(png, width=750, css_classes=["shimmy-sketch"], name="sketch")


# ---------------------------------------------------------------------------------------------- the page
class Explorer:
    """One session's explorer: the widgets, the state, the update loop.

    Parameters
    ----------
    models : dict of str -> LinearModel
        The models the picker offers (label -> model); the book's by default (:func:`book_models`).
    params : Parameters, optional
        A dimensional set (``--params``): offered first, as ``"<name> (SI, --params)"``, with its SI quantities as
        controls.
    header : dict, optional
        The parameter file's header (its ``model`` and ``tyre`` choose the model of the SI entry).
    initial : str, optional
        Label of the model shown first.
    **values
        Values of the first view (parameters of the first model, SI quantities with ``params``).
    """

    def __init__(self, models=None, params=None, header=None, initial=None, **values):
        self._configs = {}
        self._models = dict(models) if models is not None else book_models()
        if params is not None:
            from shimmy_sym.numeric import model
            header = dict(header or {})
            name = header.get("model") or "trailing_wheel"
            label = f"{header.get('name') or 'parameter file'} (SI, --params)"
            m = model(name, header.get("tyre")) if name != "trailing_wheel" or header.get("tyre") else model(name)
            self._configs[label] = S.default_configuration(m, params, header, **values)
            self._models = {label: m, **self._models}
            values = {}
        if not self._models:
            raise ValueError("the explorer needs at least one model")
        first = initial or next(iter(self._models))
        if first not in self._models:
            raise ValueError(f"unknown model {first!r}; choose one of {list(self._models)}")
        if first not in self._configs:
            self._configs[first] = S.default_configuration(self._models[first], **values)
        self._gen = 0
        self._shown = 0
        self._lock = asyncio.Lock()
        self._result = None
        self._shown_config = None
        self._png = None
        self._syncing = False
        self._busy = False
        self.busy = pn.pane.HTML(busy_pane(False), width=120)
        self.model_select = pn.widgets.Select(label="model", options=list(self._models), value=first, width=300,
                                              css_classes=["shimmy-model"])
        self.model_select.param.watch(self._on_model, "value")
        self.controls = pn.Column(width=320)
        self.axes = pn.Column(width=320)
        self.chart = chart_pane(None)
        self.readouts = pn.pane.HTML(readouts_pane(None, None), width=760)
        self.status = pn.pane.HTML(status_pane(0, None, 0.0, 0.0), width=760)
        self.error = pn.pane.HTML(error_pane(""), width=640, min_height=24)
        self.downloads = downloads_pane(self)
        self.modes = modes_pane(None)
        self.sketch = sketch_pane(None)
        self.tabs = pn.Tabs(("about", pn.pane.HTML(ABOUT, width=750)), ("modes against speed", self.modes),
                            ("sketch", self.sketch), width=760)
        self.tabs.param.watch(lambda ev: ev.new in (MODES_TAB, SKETCH_TAB) and self.request(), "active")
        self.tyre_file = pn.widgets.FileInput(accept=".tir", width=300, css_classes=["shimmy-tir"])
        self.tyre_load = pn.widgets.TextInput(label="wheel load", placeholder="e.g. 4.2 kN", max_length=64,
                                              width=140, css_classes=["shimmy-tir-load"])
        self.tyre_pressure = pn.widgets.TextInput(label="pressure", placeholder="file's INFLPRES", max_length=64,
                                                  width=140, css_classes=["shimmy-tir-pressure"])
        self.tyre_info = pn.pane.HTML("", width=300)
        for w in (self.tyre_file, self.tyre_load, self.tyre_pressure):
            w.param.watch(self._on_tyre, "value")
        self.tyre = pn.Column("### tyre file (.tir)", self.tyre_file, pn.Row(self.tyre_load, self.tyre_pressure),
                              self.tyre_info, width=320)
        self._build_controls()
        self.view = pn.Row(
            pn.Column("## shimmy_sym explorer", self.model_select, self.tyre, "### parameters", self.controls,
                      "### chart", self.axes, width=340),
            pn.Column(pn.Row(self.error, self.busy), self.chart, self.status, self.readouts, self.downloads,
                      self.tabs))

    # ------------------------------------------------------------------ widgets
    @property
    def config(self) -> S.Configuration:
        """The configuration of the model shown (as last read from the widgets)."""
        return self._configs[self.model_select.value]

    def _build_controls(self):
        cfg = self.config
        self.tyre.visible = cfg.dimensional            # a tyre file gives SI quantities: SI sessions only
        self._inputs = {}
        rows = []
        for c in S.controls(cfg):
            value = cfg.values.get(c.name)
            lo, hi = c.lo, c.hi
            if value is not None:
                lo, hi = min(lo, value), max(hi, value)
            step = (hi - lo) / 400 if hi > lo else 0.01
            slider = pn.widgets.FloatSlider(label=c.label, start=lo, end=hi, step=step,
                                            value=lo if value is None else value, width=200,
                                            css_classes=[f"shimmy-slider-{c.name}"], show_value=False)
            text = pn.widgets.TextInput(value="" if value is None else f"{value:.6g}", width=90,
                                        css_classes=[f"shimmy-input-{c.name}"], max_length=64,
                                        placeholder="required" if value is None else "")
            slider.param.watch(lambda ev, n=c.name: self._on_slider(n, ev.new), "value")
            text.param.watch(lambda ev, n=c.name: self._on_text(n, ev.new), "value")
            self._inputs[c.name] = (slider, text)
            rows.append(pn.Row(slider, text, margin=(0, 0)))
            rows.append(pn.pane.HTML(f"<span style='font-size:smaller;color:#555'>{html.escape(c.description)} "
                                     f"({html.escape(c.domain)})</span>", margin=(-10, 5, 2, 5), width=300))
        self.controls.objects = rows
        names = list(cfg.values)
        self.x_select = pn.widgets.Select(label="x axis", options=names, value=cfg.x[0], width=100)
        self.y_select = pn.widgets.Select(label="y axis", options=names, value=cfg.y[0], width=100)
        self.x_range = pn.widgets.TextInput(label="x from, to", value=f"{cfg.x[1]:.6g}, {cfg.x[2]:.6g}", width=180,
                                            css_classes=["shimmy-xrange"], max_length=64)
        self.y_range = pn.widgets.TextInput(label="y from, to", value=f"{cfg.y[1]:.6g}, {cfg.y[2]:.6g}", width=180,
                                            css_classes=["shimmy-yrange"], max_length=64)
        self.level_select = pn.widgets.Select(label="levels of", options=["(none)"] + names,
                                              value=cfg.levels[0] if cfg.levels else "(none)", width=100)
        self.level_text = pn.widgets.TextInput(label="level values", max_length=400, width=180,
                                               value=", ".join(f"{v:g}" for v in cfg.levels[1]) if cfg.levels else "",
                                               css_classes=["shimmy-levels"])
        self.V_text = pn.widgets.TextInput(label=f"critical speeds searched in V from, to"
                                           f"{' [m/s]' if cfg.dimensional else ''}", max_length=64, width=280,
                                           value=f"{cfg.V_range[0]:.6g}, {cfg.V_range[1]:.6g}",
                                           css_classes=["shimmy-vrange"])
        for w in (self.x_select, self.y_select, self.x_range, self.y_range, self.level_select, self.level_text,
                  self.V_text):
            w.param.watch(self._on_chart_input, "value")
        self.axes.objects = [pn.Row(self.x_select, self.x_range), pn.Row(self.y_select, self.y_range),
                             pn.Row(self.level_select, self.level_text), self.V_text]

    def _on_tyre(self, event):
        """A .tir file with a load (SI sessions): its a, sigma, t, C_Falpha replace the controls' values."""
        if self._syncing or not self.config.dimensional:
            return
        if not self.tyre_file.value or not str(self.tyre_load.value).strip():
            self.tyre_info.object = "<i>choose a .tir file and give the wheel load</i>"
            return
        try:
            q, source = S.tyre_quantities(self.tyre_file.value, self.tyre_file.filename or "", self.tyre_load.value,
                                          self.tyre_pressure.value)
            values = dict(self.config.values)
            if "t" in q and "C_Malpha" in values:
                raise ValueError("the parameter file gives C_Malpha and the tyre file t: remove C_Malpha from it")
            values.update(q)
            S.check_configuration(S.with_values(self.config, **values))
        except ValueError as exc:
            self._gen += 1
            self._show_error(exc)
            self._set_busy(False)
            return
        self.config.values.update(q)
        self.tyre_info.object = (f"<span class='shimmy-tir-source' style='font-size:smaller'>{html.escape(source)}: "
                                 + ", ".join(f"{k} = {v:.5g}" for k, v in q.items()) + "</span>")
        self._syncing = True
        try:
            self._build_controls()
        finally:
            self._syncing = False
        self.request()

    def _on_model(self, event):
        label = event.new
        if label not in self._configs:
            try:
                self._configs[label] = S.default_configuration(self._models[label])
            except ValueError as exc:
                self._show_error(exc)
                return
        self._syncing = True
        try:
            self._build_controls()
        finally:
            self._syncing = False
        self.request()

    def _on_slider(self, name, value):
        if self._syncing:
            return
        self._syncing = True
        try:
            self._inputs[name][1].value = f"{value:.6g}"
        finally:
            self._syncing = False
        self.config.values[name] = float(value)
        self.request()

    def _on_text(self, name, text):
        if self._syncing:
            return
        try:
            value = S.parse_number(name, text)
        except ValueError as exc:
            self._gen += 1                       # the bad value obsoletes a pending update
            self._show_error(exc)
            self._set_busy(False)
            return
        slider = self._inputs[name][0]
        self._syncing = True
        try:
            slider.start, slider.end = min(slider.start, value), max(slider.end, value)
            slider.value = value
        finally:
            self._syncing = False
        self.config.values[name] = value
        self.request()

    def _on_chart_input(self, event):
        if not self._syncing:
            self.request()

    def _read_axes(self, cfg):
        """The chart inputs into a new configuration (ValueError naming the field)."""
        def pair(label, text):
            parts = [p for p in str(text).replace(";", ",").split(",") if p.strip()]
            if len(parts) != 2:
                raise ValueError(f"{label}: give two numbers 'from, to', got {str(text)[:64]!r}")
            return S.parse_number(label, parts[0]), S.parse_number(label, parts[1])
        x = (self.x_select.value, *pair("x axis range", self.x_range.value))
        y = (self.y_select.value, *pair("y axis range", self.y_range.value))
        V_range = pair("critical-speed range", self.V_text.value)
        levels = None
        if self.level_select.value != "(none)":
            levels = (self.level_select.value, S.parse_levels(self.level_select.value, self.level_text.value))
        from dataclasses import replace
        return replace(cfg, x=x, y=y, V_range=V_range, levels=levels, values=dict(cfg.values))

    # ------------------------------------------------------------------ updates
    def _show_error(self, exc):
        self.error.object = error_pane(str(exc))

    def _set_busy(self, busy: bool):
        if busy != self._busy:
            self._busy = busy
            self.busy.object = busy_pane(busy)

    def _done(self, gen):
        if gen == self._gen:                          # nothing newer is pending
            self._set_busy(False)

    def request(self):
        """Schedule an update of the chart and readouts from the current inputs (the newest input wins)."""
        self._gen += 1
        gen = self._gen
        self._set_busy(True)
        coro = self._update(gen)
        try:
            asyncio.get_running_loop()
        except RuntimeError:                 # no running loop: a server session's first update runs on load
            coro.close()
            if pn.state.curdoc is not None:
                pn.state.onload(lambda: asyncio.ensure_future(self._update(gen)))
            return
        asyncio.ensure_future(coro)

    def _work(self, cfg, tab=0):
        result = S.compute(cfg)
        t = time.perf_counter()
        png = S.render_chart(cfg, result)
        if tab == MODES_TAB and "V" in cfg.model.parameter_specs:
            result.modes_png = S.render_modes(cfg, S.modes_against_speed(cfg), result.critical[0])
        if tab == SKETCH_TAB:
            result.sketch_png = S.render_sketch(cfg)
        return result, png, time.perf_counter() - t

    async def _update(self, gen):
        t0 = time.perf_counter()
        await asyncio.sleep(THROTTLE)
        if gen != self._gen:
            return                                   # a newer input came: this update never starts
        async with self._lock:                        # one computation in flight per session
            if gen != self._gen:
                return
            try:
                cfg = self._read_axes(self.config)
                S.check_configuration(cfg)
            except ValueError as exc:
                self._show_error(exc)
                self._done(gen)
                return
            loop = asyncio.get_running_loop()
            try:
                tab = self.tabs.active           # the modes and the sketch are drawn only while they are seen
                result, png, render = await asyncio.wait_for(loop.run_in_executor(_POOL, self._work, cfg, tab),
                                                             MAX_SECONDS)
            except TimeoutError:
                self._show_error(f"the update took longer than {MAX_SECONDS:g} s and was abandoned; choose a "
                                 "smaller range or fewer levels")
                self._done(gen)
                return
            except (ValueError, ArithmeticError, RuntimeError) as exc:
                self._show_error(exc)
                self._done(gen)
                return
        if gen < self._shown:
            return                                   # something newer is on the page already
        self._shown = gen
        self._result, self._shown_config, self._png = result, cfg, png
        self.chart.object = png
        if result.modes_png is not None:
            self.modes.object = result.modes_png
        if result.sketch_png is not None:
            self.sketch.object = result.sketch_png
        self.readouts.object = readouts_pane(cfg, result)
        self.status.object = status_pane(gen, result, render, time.perf_counter() - t0, cfg)
        if gen == self._gen:
            self.error.object = error_pane("")
        self._done(gen)

    # ------------------------------------------------------------------ downloads (of the chart shown)
    def _need_shown(self):
        if self._shown_config is None:
            raise ValueError("no chart yet: wait for the first chart, then download")
        return self._shown_config

    def download_toml(self):
        """The configuration of the chart shown as a TOML parameter file (file-like, for FileDownload)."""
        try:
            text = S.configuration_toml(self._need_shown())
        except ValueError as exc:
            self._show_error(exc)
            text = f"# not available: {' '.join(str(exc).split())}\n"
        return io.StringIO(text)

    def download_chart(self, fmt):
        """The chart shown as PNG or SVG (file-like; empty, with the message in the page, before the first chart).

        Parameters
        ----------
        fmt : {"png", "svg"}
        """
        try:
            return io.BytesIO(S.render_chart(self._need_shown(), self._result, fmt=fmt, dpi=150))
        except ValueError as exc:
            self._show_error(exc)
            return io.BytesIO(b"")

    def download_csv(self):
        """The boundaries of the chart shown as CSV (file-like; empty before the first chart)."""
        try:
            return io.StringIO(S.boundaries_csv(self._need_shown(), self._result))
        except ValueError as exc:
            self._show_error(exc)
            return io.StringIO("")

    def download_report(self):
        """The one-page HTML report of the configuration shown (file-like; dimensional sessions only: a
        non-dimensional one shows the one-line reason and downloads nothing)."""
        try:
            cfg = self._need_shown()
            with tempfile.TemporaryDirectory(prefix="shimmy-report-") as tmp:
                path = Path(tmp) / "report.html"
                S.configuration_report(cfg, path)
                return io.BytesIO(path.read_bytes())
        except ValueError as exc:
            self._show_error(exc)
            return io.BytesIO(b"")

    def servable(self):
        """The page (Panel layout) with its first update scheduled."""
        self.request()
        return self.view
