"""A one-page report of a configuration: one self-contained HTML file (or a PDF through LaTeX) (issue 26).

:func:`report` (and ``shimmy report params.toml -o report.html``) computes, for a dimensional configuration
(:func:`~shimmy_sym.units.load_parameters`), and writes with every image embedded (no network needed to view):

1. the parameter table: each quantity as given with its unit, in SI, what it is, and where it came from (the
   file and line, or the model's book default for what the file leaves out), and the non-dimensional groups
   (6.10)/(6.40) the model uses;
2. the sketch of the system to scale (:func:`~shimmy_sym.views.sketch.sketch`);
3. the stability chart around the operating point, speed against caster
   (:func:`~shimmy_sym.plotting.charts.dimensional_chart`), the operating point marked;
4. the modes against speed (:func:`~shimmy_sym.views.modes.modes`) with the critical speeds and the margin at
   the operating speed;
5. soft or hard onset at each critical speed (:func:`~shimmy_sym.nonlinear.criticality.criticality`) where a
   non-linear element is given (``nonlinear={"alpha_sl": ..., "K": ...}``), else a line saying it was not
   assessed;
6. the derived stability conditions (from the generated LaTeX of the model) with the values of the
   coefficients and Hurwitz determinants at the operating point;
7. the versions used.

A progress line goes to stderr while it computes (``progress=False`` silences it).
"""
from __future__ import annotations

import base64
import html
import io
import platform
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from shimmy_sym.views.output import atomic, check_output

__all__ = ["report", "REPORT_STEPS"]

#: the steps of a report, in order (the progress line counts them)
REPORT_STEPS = ("parameters", "sketch", "stability chart", "modes", "onset", "conditions", "versions")
_SUFFIXES = (".html", ".pdf")


def _png(fig) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    import matplotlib.pyplot as plt
    plt.close(fig)
    return buf.getvalue()


def _lines_of(path):
    """key -> line number of ``key = ...`` inside the file's ``[parameters]`` table."""
    out, inside = {}, False
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError):
        return out
    for n, line in enumerate(text.splitlines(), 1):
        s = line.strip()
        if s.startswith("["):
            inside = s.startswith("[parameters]")
            continue
        m = re.match(r"([A-Za-z_][A-Za-z0-9_]*)\s*=", s)
        if inside and m:
            out[m.group(1)] = n
    return out


def _raw_values(path):
    import tomllib
    try:
        return tomllib.loads(Path(path).read_text(encoding="utf-8")).get("parameters", {})
    except (OSError, ValueError):
        return {}


def _tir_of(path):
    """The ``[tir] file`` of a parameter file (its tyre's quantities come from there), or None."""
    import tomllib
    try:
        tir = tomllib.loads(Path(path).read_text(encoding="utf-8")).get("tir")
    except (OSError, ValueError):
        return None
    return tir.get("file") if isinstance(tir, dict) else None


class _Progress:
    def __init__(self, enabled):
        self.enabled = enabled
        self.k = 0

    def step(self, name):
        self.k += 1
        if self.enabled:
            print(f"\rreport: [{self.k}/{len(REPORT_STEPS)}] {name} ...".ljust(60), end="", file=sys.stderr,
                  flush=True)

    def done(self, path):
        if self.enabled:
            print(f"\rreport: written {path}".ljust(60), file=sys.stderr, flush=True)


def _versions():
    from importlib import metadata
    out = {"python": platform.python_version()}
    for name in ("shimmy_sym", "numpy", "scipy", "matplotlib", "casadi", "sympy", "xarray", "Pillow"):
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "not installed"
    from shimmy_sym.version import __version__
    out["shimmy_sym"] = __version__
    return out


def report(source, path, *, model=None, tyre=None, nonlinear=None, speeds=None, progress: bool = True):
    """Write the one-page report of a configuration (HTML, images embedded; or PDF through pdflatex).

    Parameters
    ----------
    source : str or Path or Parameters
        A TOML parameter file (``ss.load_parameters``) or a :class:`~shimmy_sym.units.Parameters` set (which
        must include ``V``, the operating speed).
    path : str or Path
        ``.html`` or ``.pdf`` (needs pdflatex on the PATH); written atomically, never over the input.
    model : str, optional
        ``"trailing_wheel"`` or ``"yaw_lateral"`` (default: the file's ``model``, else trailing_wheel).
    tyre : str, optional
        Tyre variant (default: the file's ``tyre``, else the model's default).
    nonlinear : dict, optional
        Non-linear elements for the onset (``alpha_sl`` [rad], ``characteristic``, ``K``, ``delta``, as for
        :func:`~shimmy_sym.nonlinear.criticality.criticality`).
    speeds : (float, float), optional
        Speed range of the modes and the chart [km/h] (default 5 % to 200 % of the operating speed).
    progress : bool
        The progress line on stderr.

    Returns
    -------
    dict
        What the report states: ``critical_speeds`` [km/h], ``margin`` (:class:`~shimmy_sym.views.modes.Margin`),
        ``onset`` (list), ``path``; for a PDF also ``pdf_overfull_pt`` (the widths [pt] of the lines pdflatex
        reported too wide; empty when everything fits).

    Raises
    ------
    ValueError
        A bad file or output path, no operating speed V, pdflatex missing for ``.pdf``.
    """
    from shimmy_sym.units import Parameters, load_parameters

    inputs = [source] if isinstance(source, (str, Path)) else []
    out = check_output(path, _SUFFIXES, inputs=inputs, what="output")
    fmt = out.suffix.lower()[1:]
    if fmt == "pdf" and shutil.which("pdflatex") is None:
        raise ValueError(f"output {out}: a PDF needs pdflatex on the PATH (not found); write a .html instead")
    if nonlinear is not None and not isinstance(nonlinear, dict):
        raise ValueError(f"nonlinear must be a dict of non-linear elements (alpha_sl, K, ...), got {nonlinear!r}")
    header = {}
    if isinstance(source, Parameters):
        P, file = source, None
    else:
        header, P = load_parameters(source)
        file = Path(source)
    model_name = model or header.get("model") or "trailing_wheel"
    tyre = tyre or header.get("tyre")
    if "V" not in P.values:
        raise ValueError("the configuration needs the operating speed V (e.g. V = \"120 km/h\")")
    import matplotlib
    if matplotlib.get_backend().lower() not in ("agg", "pdf", "svg", "module://matplotlib_inline.backend_inline"):
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from shimmy_sym.dimensional import dimensional_model
    from shimmy_sym.nonlinear.criticality import criticality
    from shimmy_sym.plotting.charts import dimensional_chart
    from shimmy_sym.views.modes import modes
    from shimmy_sym.views.sketch import sketch
    from shimmy_sym.units import QUANTITIES

    m = dimensional_model(model_name, tyre)
    unused = P.unused(m.name)
    if unused:
        raise ValueError(f"quantities {unused} of the configuration are not used by {m.name!r}")
    prog = _Progress(progress)
    V0 = float(P.values["V"]) * 3.6                                       # km/h
    lo, hi = (0.05 * V0, 2.0 * V0) if speeds is None else (float(speeds[0]), float(speeds[1]))
    if not (0 < lo < hi and np.isfinite(hi)):
        raise ValueError(f"speeds must be (lo, hi) in km/h with 0 < lo < hi, got {speeds!r}")
    if not lo <= V0 <= hi:
        raise ValueError(f"the operating speed {V0:.4g} km/h lies outside speeds ({lo:g}, {hi:g}) km/h")
    sections, images, facts = [], {}, {}

    # 1. parameters
    prog.step("parameters")
    lines = _lines_of(file) if file else {}
    raw = _raw_values(file) if file else {}
    tir = _tir_of(file) if file else None
    rows = []
    for key, value in P.values.items():
        q = QUANTITIES[key]
        given = raw.get(key, f"{value:g} {q.unit}")
        where = (f"{file.name}, line {lines[key]}" if key in lines else
                 "given in Python" if file is None else
                 f"the tyre file {tir} ([tir] of {file.name})" if tir else
                 f"{file.name}, not a [parameters] line (from load_parameters)")
        rows.append((key, str(given), f"{value:.6g} {q.unit}", q.description, where))
    nd = P.nondimensional(m.name)
    nd_rows = []
    for name, spec in m.parameter_specs.items():
        if name in nd:
            nd_rows.append((name, f"{float(np.asarray(nd[name])):.6g}", spec.description,
                            "(6.10)/(6.40) from the quantities above"))
        elif spec.default is not None:
            nd_rows.append((name, f"{spec.default:.6g}", spec.description, "book default of the model (not in the file)"))
    sections.append(("Parameters", _table(["quantity", "as given", "SI", "meaning", "source"], rows)
                     + "<p>Non-dimensional groups of the model:</p>"
                     + _table(["parameter", "value", "meaning", "source"], nd_rows)))
    fixed = {k: float(np.asarray(v)) for k, v in nd.items() if k != "V"}

    # 2. sketch
    prog.step("sketch")
    ax = sketch(m, P)
    images["sketch"] = _png(ax.figure)
    sections.append(("The system (top view to scale)", _img("sketch", images["sketch"])))

    # 3. stability chart around the operating point
    prog.step("stability chart")
    e0 = float(P.values.get("e", 0.0))
    a = float(P.values["a"])
    y = ("e", e0 - 2.0 * a, e0 + 4.0 * a)
    ax = dimensional_chart(P, m, x=("V", lo / 3.6, hi / 3.6), y=y, tyre=None, speed_unit="km/h",
                              resolution=80)
    ax.plot([V0], [e0], marker="*", markersize=14, color="k", linestyle="none", zorder=10)
    ax.annotate("operating point", (V0, e0), xytext=(8, 8), textcoords="offset points", fontsize=8)
    images["chart"] = _png(ax.figure)
    sections.append(("Stability chart around the operating point", _img("chart", images["chart"])
                     + f"<p>Speed {lo:.4g} to {hi:.4g} km/h, caster {y[1]:.3g} to {y[2]:.3g} m; the star is the "
                     f"operating point (V = {V0:.4g} km/h, e = {e0:.3g} m).</p>"))

    # 4. modes
    prog.step("modes")
    sw = modes(m, P, V=np.linspace(lo, hi, 400), speed_unit="km/h")
    axes = sw.plot()
    for a_ in axes:
        a_.axvline(V0, color="k", linewidth=1.2, linestyle="--")
    axes[0].annotate(f"operating point {V0:.4g} km/h", (V0, 0.0), xytext=(4, -12), textcoords="offset points",
                     fontsize=8)
    images["modes"] = _png(axes[0].figure)
    crit = sw.critical_speeds()
    margin = sw.margin(V0)
    facts.update(critical_speeds=[c["V"] for c in crit], margin=margin)
    crit_rows = [(f"{c['V']:.4g}", c["name"], f"becomes {c['direction']}", f"{c['frequency'] / (2 * np.pi):.4g}")
                 for c in crit]
    sections.append(("Modes against speed", _img("modes", images["modes"])
                     + _table(["critical speed [km/h]", "mode", "crossing", "frequency [Hz]"], crit_rows)
                     + f"<p><b>Margin at the operating speed:</b> {html.escape(str(margin))}.</p>"))

    # 5. onset
    prog.step("onset")
    onset = []
    if nonlinear:
        for c in crit:
            try:
                res = criticality(m, V=float(sw._nd_speed(c["V"])), **fixed, **nonlinear)
                onset.append((f"{c['V']:.4g}", c["name"], str(res.kind),
                              "soft: a small stable limit cycle grows from zero on the unstable side"
                              if res.kind == "supercritical" else
                              ("hard: an unstable limit cycle on the stable side (large-amplitude shimmy can "
                               "start before the linear boundary)"
                               if res.kind == "subcritical" else "undecided at this order")))
            except ValueError as exc:
                onset.append((f"{c['V']:.4g}", c["name"], "not assessed", html.escape(str(exc))))
        text = _table(["critical speed [km/h]", "mode", "kind", "onset"], onset)
        text += f"<p>Non-linear elements: {html.escape(repr(nonlinear))}.</p>"
    else:
        text = "<p>No non-linear element given (tyre characteristic alpha_sl, dry friction K): soft or hard " \
               "onset not assessed.</p>"
    facts["onset"] = onset
    sections.append(("Soft or hard onset", text))

    # 6. conditions
    prog.step("conditions")
    p_op = {**fixed, "V": float(np.asarray(nd["V"]))}
    parts = [f"<p>Characteristic equation ({html.escape(m.variable)}):</p><pre>{html.escape(m.latex('char_poly'))}</pre>"]
    try:
        parts.append(f"<p>Stability conditions (derived, reduced):</p><pre>{html.escape(m.latex('conditions'))}</pre>")
        coeffs, minors = m.coefficients(**p_op), m.hurwitz(**p_op)
        vals = [(f"a{i}", f"{c:.6g}") for i, c in enumerate(coeffs)] + \
               [(f"H{i + 1}", f"{h:.6g}") for i, h in enumerate(minors)]
        parts.append("<p>At the operating point:</p>" + _table(["quantity", "value"], vals))
    except (ValueError, AttributeError) as exc:
        parts.append(f"<p>{html.escape(str(exc))}</p>")
    sections.append(("Derived stability conditions", "".join(parts)))

    # 7. versions
    prog.step("versions")
    sections.append(("Versions", _table(["package", "version"], list(_versions().items()))))
    title = header.get("name") or getattr(P, "name", "") or "configuration"
    with atomic(out) as tmp:
        if fmt == "html":
            tmp.write_text(_html(title, m, sections), encoding="utf-8")
        else:
            facts["pdf_overfull_pt"] = _pdf(tmp, title, m, sections, images)
    prog.done(out)
    plt.close("all")
    facts["path"] = out
    return facts


def _table(head, rows):
    th = "".join(f"<th>{html.escape(str(h))}</th>" for h in head)
    body = "".join("<tr>" + "".join(f"<td>{c if str(c).startswith('<') else html.escape(str(c))}</td>" for c in r)
                   + "</tr>" for r in rows)
    return f"<table><tr>{th}</tr>{body}</table>"


def _img(name, data):
    return f'<img alt="{name}" src="data:image/png;base64,{base64.b64encode(data).decode()}">'


_CSS = ("body{font-family:sans-serif;max-width:60em;margin:2em auto;color:#222}table{border-collapse:collapse;"
        "margin:0.5em 0}td,th{border:1px solid #bbb;padding:2px 6px;font-size:0.85em;text-align:left}"
        "img{max-width:100%}pre{white-space:pre-wrap;background:#f6f6f6;padding:0.5em;font-size:0.8em}")


def _html(title, m, sections):
    body = "".join(f"<h2>{html.escape(h)}</h2>{content}" for h, content in sections)
    return (f"<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>{html.escape(title)}</title>"
            f"<style>{_CSS}</style></head><body><h1>{html.escape(title)}</h1>"
            f"<p>Model {html.escape(m.key)}: {html.escape(m.title)}. Written by shimmy_sym "
            f"(Pacejka, <i>Tyre and Vehicle Dynamics</i>, ch. 6).</p>{body}</body></html>\n")


#: characters of the report's text outside ASCII, in LaTeX (pdflatex's utf8 input has no Greek)
_TEX_CHARS = {"ζ": r"$\zeta$", "λ": r"$\lambda$", "ψ": r"$\psi$", "σ": r"$\sigma$", "α": r"$\alpha$",
              "κ": r"$\kappa$", "β": r"$\beta$", "ω": r"$\omega$", "η": r"$\eta$", "μ": r"$\mu$",
              "µ": r"$\mu$", "π": r"$\pi$", "Δ": r"$\Delta$", "−": "$-$", "×": r"$\times$",
              "°": r"$^\circ$", "≤": r"$\le$", "≥": r"$\ge$", "²": r"$^2$", "³": r"$^3$", "–": "--",
              "—": "---", "’": "'", "‘": "`", "“": "``", "”": "''", "…": r"\ldots{}", "\u2003": r"\quad{}",
              "\u00a0": "~"}
_TEX_SPECIAL = {"\\": r"$\backslash$", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#",
                "_": r"{\ttfamily\char95}",   # a real underscore glyph (OT1's \_ is a rule: copied text lost it)
                "{": r"\{", "}": r"\}", "^": r"\^{}", "~": r"\~{}", "<": "$<$", ">": "$>$"}


def _latex_text(s):
    """HTML text (tags dropped, entities decoded) as LaTeX text: specials escaped in one pass, the non-ASCII
    characters of :data:`_TEX_CHARS` spelled in LaTeX, any other shown as its code point (never dropped)."""
    s = html.unescape(re.sub(r"<[^>]+>", "", s))

    def one(m):
        c = m.group(0)
        if c in _TEX_SPECIAL:
            return _TEX_SPECIAL[c]
        return _TEX_CHARS.get(c, f"[U+{ord(c):04X}]")
    return re.sub(r"[\\&%$#_{}^~<>]|[^\x00-\x7f]", one, s)


def _latex_table(table_html):
    """One ``<table>`` of :func:`_table` as a ``longtable`` (breaks across pages) with wrapping columns sized
    by their longest cell."""
    rows = [re.findall(r"<t([dh])>(.*?)</t[dh]>", r, flags=re.DOTALL) for r in re.findall(r"<tr>(.*?)</tr>", table_html, re.DOTALL)]
    rows = [[_latex_text(c) if kind == "d" else r"\textbf{" + _latex_text(c) + "}" for kind, c in r] for r in rows if r]
    if not rows:
        return ""
    n = max(len(r) for r in rows)

    def plain(cell):                                   # the printed text of a cell, roughly
        return re.sub(r"\\textbf\{|\\[a-zA-Z]+(\{\})?|\\|[{}$]", "", cell)
    longest = [max(len(plain(r[j])) for r in rows if j < len(r)) for j in range(n)]
    word = [max(len(w) for r in rows if j < len(r) for w in plain(r[j]).split() or [""]) for j in range(n)]
    # every column at least its longest word (bold headers ~15 % wider), the rest of the line shared by the
    # length of the cells beyond that: no word runs into the next column
    floor = [1.15 * w + 1 for w in word]
    line = max(100.0, sum(floor) + 1)                   # characters of \small on the text width, about 100
    extra = [max(min(L, 60) - f, 0.0) for L, f in zip(longest, floor)]
    spare = line - sum(floor)
    width = [f + (spare * x / sum(extra) if sum(extra) > 0 else spare / n) for f, x in zip(floor, extra)]
    if sum(width) > line * 1.001:
        width = [w * line / sum(width) for w in width]
    cols = "".join(r">{\raggedright\arraybackslash}p{" + f"{w / line:.3f}" + r"\dimexpr\linewidth-"
                   + f"{2 * n}" + r"\tabcolsep\relax}" for w in width)
    body = [" & ".join(r + [""] * (n - len(r))) + r" \\" for r in rows]
    body[-1] += "*"                           # no page break before the closing rule
    return ("{\\small\n\\begin{longtable}{" + cols + "}\n\\hline\n" + body[0] + "\n\\hline\n\\endhead\n"
            + "\n".join(body[1:]) + "\n\\hline\n\\end{longtable}}\n")


def _latex_content(content, images, d):
    """A section's HTML (``<p>``, ``<table>``, ``<pre>`` holding the model's LaTeX, ``<img>``) as LaTeX."""
    out = []
    for m in re.finditer(r"<table>.*?</table>|<pre>(.*?)</pre>|<img alt=\"(\w+)\"[^>]*>|<p>(.*?)</p>", content, re.DOTALL):
        if m.group(0).startswith("<table>"):
            out.append(_latex_table(m.group(0)))
        elif m.group(1) is not None:      # the generated LaTeX of the model: inline math, which breaks at + and =
            out.append("\\begin{flushleft}$" + html.unescape(m.group(1)) + "$\\end{flushleft}\n")
        elif m.group(2) is not None:
            name = m.group(2)
            (d / f"{name}.png").write_bytes(images[name])
            out.append("\\begin{center}\\includegraphics[width=0.85\\linewidth,height=0.45\\textheight,"
                       "keepaspectratio]{" + name + ".png}\\end{center}\n")
        else:
            text = re.sub(r"<b>(.*?)</b>", lambda b: "\x00" + b.group(1) + "\x01", m.group(3), flags=re.DOTALL)
            out.append(_latex_text(text).replace("\x00", r"\textbf{").replace("\x01", "}") + "\n")
    rest = re.sub(r"<table>.*?</table>|<pre>.*?</pre>|<img[^>]*>|<p>.*?</p>", "", content, flags=re.DOTALL).strip()
    if rest:                                   # every part of the HTML is carried over, none dropped
        raise RuntimeError(f"report: the PDF writer does not know this HTML: {rest[:80]!r}")
    return "\n".join(out)


def _pdf(target, title, m, sections, images):
    """The same sections through pdflatex: tables as longtables, the model's LaTeX as math, the images as PNG."""
    with tempfile.TemporaryDirectory() as d:
        d = Path(d)
        parts = [r"\documentclass[a4paper,10pt]{article}", r"\usepackage[margin=1.5cm]{geometry}",
                 r"\usepackage{graphicx}", r"\usepackage[utf8]{inputenc}",
                 r"\usepackage{array}", r"\usepackage{longtable}", r"\usepackage{amsmath}",
                 r"\setlength{\parindent}{0pt}", r"\setlength{\parskip}{0.4em}", r"\begin{document}",
                 r"\section*{" + _latex_text(title) + "}",
                 _latex_text(f"Model {m.key}: {m.title}. Written by shimmy_sym (Pacejka, ") + r"\emph{Tyre and "
                 r"Vehicle Dynamics}, ch. 6)."]
        for h, content in sections:
            parts.append(r"\subsection*{" + _latex_text(h) + "}")
            parts.append(_latex_content(content, images, d))
        parts.append(r"\end{document}")
        (d / "report.tex").write_text("\n".join(parts) + "\n", encoding="utf-8")
        for _ in range(3):          # longtable settles its column widths over at most a few runs
            proc = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", "report.tex"], cwd=d,
                                  capture_output=True, timeout=300, check=False)
            if proc.returncode != 0 or not (d / "report.pdf").exists():
                tail = proc.stdout.decode(errors="replace").strip().splitlines()[-3:]
                raise RuntimeError("pdflatex failed: " + " | ".join(tail))
            if b"Rerun" not in (d / "report.log").read_bytes():
                break
        Path(target).write_bytes((d / "report.pdf").read_bytes())
        log = (d / "report.log").read_text(errors="replace")
        return [float(w) for w in re.findall(r"Overfull \\hbox \(([\d.]+)pt too wide\)", log)]
