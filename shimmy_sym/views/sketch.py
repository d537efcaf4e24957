"""A drawing of the system to scale: the top view of Figs 6.1 and 6.5 from a model's parameters (issue 26).

:func:`sketch` draws, seen from above with the travel direction to the right: the steering axis (king-pin) A,
the wheel plane, the contact patch of length 2a centred at the contact centre C a caster length e behind A,
the point a pneumatic trail t behind C where the side force acts, the relaxation length sigma ahead of the
leading edge (the straight tangent of (5.125)-(5.127), (6.7)), the steer spring c_psi and damper k at A, the
lateral spring c_y (and damper k_y) of the king-pin (Fig. 6.5, (6.37)), the centre of gravity a distance f
behind A, and the gyroscopic coupling (beta (6.35) or C_gyr (6.24)) where present.  Every length is drawn to
scale (one data unit = the reference length a_o for non-dimensional parameters, 1 m for a dimensional set),
each with a dimension line labelled with its value and unit; the dimension lines carry ``gid="dim:<name>"`` so
a test (or an app) can read the drawn lengths back.

Geometry roles: ``e`` caster, ``a`` half contact length, ``t`` pneumatic trail, ``sigma`` relaxation length,
``f`` c.g. distance; springs and dampers ``c_psi``, ``k``, ``c_y``, ``k_y``; coupling ``beta``, ``C_gyr``;
``kappa`` (tread-width damping, a label).  The book's models have them under these names; a user model
declares which of its parameters play which role with ``geometry={"e": "caster", ...}``.
"""
from __future__ import annotations

import math

import numpy as np

from shimmy_sym.numeric.base import require_model

__all__ = ["ROLES", "LENGTH_ROLES", "sketch"]

#: what each geometry role is (for the labels)
ROLES = {"e": "caster (mechanical trail) e", "a": "half contact length a", "t": "pneumatic trail t",
         "sigma": "relaxation length σ", "f": "c.g. distance f behind the steer axis",
         "c_psi": "steer stiffness c_ψ", "k": "steer damping k", "c_y": "lateral stiffness c_y",
         "k_y": "lateral damping k_y", "beta": "gyroscopic coupling β (6.35)", "C_gyr": "tyre gyroscopic C_gyr (6.24)",
         "kappa": "tread-width damping κ* (6.5)", "m": "mass m", "m_B": "point mass m_B on the steer axis",
         "I_star": "residual inertia I*"}
#: the roles drawn as lengths (to scale)
LENGTH_ROLES = ("e", "a", "t", "sigma", "f")
#: the book's models: every parameter is its own role
_BOOK = ("trailing_wheel", "yaw_lateral", "rigid_wheel")
_SYMBOL = {"e": "e", "a": "a", "t": "t", "sigma": "σ", "f": "f", "c_psi": "c_ψ", "k": "k", "c_y": "c_y",
           "k_y": "k_y", "beta": "β", "C_gyr": "C_gyr", "kappa": "κ*", "m": "m", "m_B": "m_B", "I_star": "I*"}
_SI_UNIT = {"e": "m", "a": "m", "t": "m", "sigma": "m", "f": "m", "c_psi": "N m/rad", "k": "N m s/rad",
            "c_y": "N/m", "k_y": "N s/m", "beta": "-", "C_gyr": "s^2", "kappa": "N m^2/rad", "m": "kg", "m_B": "kg",
            "I_star": "kg m^2"}
_STYLE = dict(color="k", linewidth=1.0)
# the mechanism in black as in the book's figures, dimension lines and their values in dark grey (no colour of
# the charts' language - grey/red areas, level and mode colours - is reused here with another meaning)
_DIM_COLOR = "#444444"
_ELEMENT_COLOR = "k"


def _roles(m, geometry, params, parameters):
    """role -> (value, unit label) of the configuration."""
    if parameters is not None:
        values = dict(parameters.values)
        t = values.get("t", values["C_Malpha"] / values["C_Falpha"] if "C_Malpha" in values else None)
        if t is not None:
            values["t"] = t
        if "I_p" in values and all(k in values for k in ("m", "r", "h")):
            values["beta"] = values["I_p"] / (values["m"] * values["r"] * values["h"])
        from shimmy_sym.dimensional import si_value
        values.update({k: si_value(k, v) for k, v in params.items()})
        return {r: (float(values[r]), _SI_UNIT[r]) for r in ROLES if r in values}, "m"
    if geometry is None:
        if m.name not in _BOOK:
            raise ValueError(f"model {m.key!r} declares no geometry for ss.sketch: pass geometry={{role: parameter}}"
                             f" naming which of its parameters are the roles {list(ROLES)} (e.g. "
                             "geometry={'e': 'caster', 'a': 'a'}), at least 'e'")
        geometry = {r: r for r in ROLES if r in m.parameter_specs}
    if not isinstance(geometry, dict):
        raise ValueError(f"geometry must be a dict role -> parameter name, got {type(geometry).__name__}")
    bad = sorted(set(geometry) - set(ROLES))
    if bad:
        raise ValueError(f"unknown geometry role(s) {bad}; roles are {list(ROLES)}")
    missing = sorted(v for v in geometry.values() if v not in m.parameter_specs)
    if missing:
        raise ValueError(f"geometry names {missing}, which are not parameters of {m.key!r} "
                         f"({list(m.parameter_specs)})")
    unknown = sorted(set(params) - set(m.parameter_specs))
    if unknown:
        raise ValueError(f"unknown parameter(s) {unknown} for model {m.key!r}; parameters are {list(m.parameter_specs)}")
    full = {n: s.default for n, s in m.parameter_specs.items()}
    full.update(params)
    out = {}
    for role, name in geometry.items():
        value = full.get(name)
        if value is None:
            continue                      # no book default and not given (V, or a required SI quantity)
        if np.ndim(value) != 0:
            raise ValueError(f"ss.sketch takes scalar parameters; {name!r} has shape {np.shape(value)}")
        spec = m.parameter_specs[name]
        unit = spec.unit.strip("[]") if spec.unit else "-"
        out[role] = (float(value), unit)
    if "e" not in out:
        raise ValueError(f"ss.sketch needs the caster 'e' of {m.key!r} (give e=...)")
    return out, ("m" if m.name == "rigid_wheel" else "a_o")


def _fmt(value, unit):
    text = f"{value:.3g}"
    if unit in ("-", ""):
        return text
    return f"{text} {unit}"


def _dimension(ax, name, x0, x1, y, label, above=True):
    """A dimension line from x0 to x1 at height y (arrows both ends), its label centred over it."""
    if x1 == x0:
        return
    line, = ax.plot([x0, x1], [y, y], color=_DIM_COLOR, linewidth=0.9, gid=f"dim:{name}")
    ax.annotate("", xy=(x0, y), xytext=(x1, y), arrowprops=dict(arrowstyle="<->", color=_DIM_COLOR, lw=0.9,
                                                                shrinkA=0, shrinkB=0))
    for x in (x0, x1):
        ax.plot([x, x], [y - 0.15 * abs(y) if y else 0, 0.0], color=_DIM_COLOR, linewidth=0.4, linestyle=":")
    ax.annotate(label, ((x0 + x1) / 2, y), xytext=(0, 3 if above else -3), textcoords="offset points",
                ha="center", va="bottom" if above else "top", fontsize=8, color=_DIM_COLOR, zorder=8,
                bbox=dict(facecolor="white", edgecolor="none", pad=0.6))     # extension lines pass behind it


def _zigzag(x0, y0, x1, y1, n=6, width=0.08):
    """Points of a spring from (x0, y0) to (x1, y1)."""
    L = math.hypot(x1 - x0, y1 - y0)
    ux, uy = (x1 - x0) / L, (y1 - y0) / L
    px, py = -uy, ux
    s = np.linspace(0.2, 0.8, 2 * n + 1)
    w = np.r_[0, [width * L * (1 if i % 2 else -1) for i in range(1, 2 * n)], 0]
    xs = np.r_[x0, x0 + ux * s * L + px * w, x1]
    ys = np.r_[y0, y0 + uy * s * L + py * w, y1]
    return xs, ys


def sketch(model, params=None, *, ax=None, geometry=None, **values):
    """Top view of the configuration to scale (Figs 6.1 and 6.5), labelled with values and units.

    Parameters
    ----------
    model : LinearModel
        A book model (trailing_wheel, yaw_lateral, rigid_wheel, any tyre) or a user model with ``geometry``.
    params : Parameters, optional
        A dimensional set (``params=P`` or the argument after the model): lengths in m, stiffnesses and
        dampings in SI.
    ax : matplotlib Axes, optional
        Where to draw (default: a new figure).
    geometry : dict, optional
        User models: role -> parameter name (roles :data:`ROLES`; at least ``"e"``).
    **values
        Parameter values (non-dimensional, the model's own units, or SI quantities with ``params``);
        defaults from the model.

    Returns
    -------
    matplotlib Axes
        The dimension lines carry ``gid="dim:<role>"`` (``dim:2a`` for the contact patch).

    Raises
    ------
    ValueError
        A user model without ``geometry``, an unknown role or parameter, a missing caster.
    """
    m = require_model(model)
    parameters = params
    if parameters is not None:
        from shimmy_sym.units import Parameters
        if not isinstance(parameters, Parameters):
            raise ValueError(f"params must be an ss.Parameters set, got {type(parameters).__name__}")
    roles, length_unit = _roles(m, geometry, values, parameters)
    if ax is None:
        import matplotlib.pyplot as plt
        _, ax = plt.subplots(figsize=(10.0, 5.2), layout="constrained")

    def val(r, default=0.0):
        return roles[r][0] if r in roles else default

    e, a, t, sigma, f = val("e"), val("a"), val("t"), val("sigma"), val("f")
    unit_len = length_unit if length_unit == "m" else "a_o"
    span = max(abs(e) + a + sigma, abs(e) + a + abs(t), abs(f), 1e-9)
    h = 0.12 * span                                  # height unit of the drawing (symbols, dimension levels)
    xC = -e                                          # contact centre; steering axis A at the origin
    # wheel plane (outline: its diameter is not a parameter of the models, drawn 4a long)
    half = 2.0 * a if a > 0 else 0.25 * span
    ax.add_patch(__import__("matplotlib.patches", fromlist=["Rectangle"]).Rectangle(
        (xC - half, -0.18 * h), 2 * half, 0.36 * h, facecolor="#eeeeee", edgecolor="k", linewidth=0.8,
        label="wheel (outline, not to scale)"))
    # contact patch 2a
    if a > 0:
        ax.plot([xC - a, xC + a], [0, 0], color="k", linewidth=3.5, solid_capstyle="butt", label="contact patch 2a")
        _dimension(ax, "2a", xC - a, xC + a, -1.4 * h, f"2a = {_fmt(2 * a, unit_len)}", above=False)
    ax.plot([xC], [0], marker="o", color="k", markersize=4)
    ax.annotate("C", (xC, 0), xytext=(-4, 5), textcoords="offset points", ha="right", fontsize=9)
    # steering axis A: king-pin seen from above
    ax.plot([0], [0], marker="o", markersize=9, markerfacecolor="white", markeredgecolor="k", zorder=5)
    ax.plot([0], [0], marker="+", markersize=9, color="k", zorder=6)
    ax.annotate("A (steering axis)", (0, 0), xytext=(8, -14), textcoords="offset points", fontsize=8, ha="left")
    ax.plot([-2 * span, 2 * span], [0, 0], color="k", linewidth=0.5, linestyle="-.")
    # caster e
    _dimension(ax, "e", xC, 0.0, -2.6 * h, f"e = {_fmt(e, unit_len)}", above=False)
    # pneumatic trail t: the side force acts t behind C
    if "t" in roles and t != 0:
        xF = xC - t
        ax.annotate("", xy=(xF, 1.6 * h), xytext=(xF, 0.25 * h),
                    arrowprops=dict(arrowstyle="->", color="k", lw=1.2))
        ax.annotate("F_y", (xF, 1.6 * h), xytext=(3, 0), textcoords="offset points", fontsize=8, va="bottom")
        _dimension(ax, "t", xF, xC, -3.8 * h, f"t = {_fmt(t, unit_len)}", above=False)
    # relaxation length sigma ahead of the leading edge (straight tangent)
    if "sigma" in roles and sigma > 0:
        lead = xC + a
        xs = np.array([xC - a, lead + sigma])
        ax.plot(xs, 0.5 * h * (lead + sigma - xs) / sigma, color="#555555", linewidth=1.0, linestyle="--",
                label="deflected contact line: straight tangent, meets the wheel plane σ ahead of the leading edge")
        _dimension(ax, "sigma", lead, lead + sigma, 1.1 * h, f"σ = {_fmt(sigma, unit_len)}")
    # centre of gravity f behind A
    if "f" in roles and f != 0:
        ax.plot([-f], [0], marker="o", markersize=8, markerfacecolor="k", markeredgecolor="k")
        _dimension(ax, "f", -f, 0.0, -5.0 * h, f"f = {_fmt(f, unit_len)} (c.g.)", above=False)
    # springs and dampers at A
    notes = []
    if e == 0:      # no length to draw: say it
        notes.append(f"e = {_fmt(0.0, unit_len)}: contact centre C under the steering axis")
    if val("c_psi") != 0:
        th = np.linspace(0.3, 2 * np.pi * 1.6, 80)
        r = 0.25 * h + 0.1 * h * th / (2 * np.pi)
        ax.plot(r * np.cos(th), r * np.sin(th), color=_ELEMENT_COLOR, linewidth=1.0)
        notes.append(f"c_ψ = {_fmt(*roles['c_psi'])} (torsion spring at A)")
    if val("k") != 0:
        ax.annotate("", xy=(0.55 * h, 0.55 * h), xytext=(0.55 * h, -0.55 * h),
                    arrowprops=dict(arrowstyle="-[", color=_ELEMENT_COLOR, lw=1.2,
                                    connectionstyle="arc3,rad=0.6"))
        notes.append(f"k = {_fmt(*roles['k'])} (steer damper at A)")
    if val("c_y") != 0:
        xs, ys = _zigzag(0.0, 0.3 * h, 0.0, 3.2 * h)
        ax.plot(xs, ys, color=_ELEMENT_COLOR, linewidth=1.0)
        ax.plot([-0.6 * h, 0.6 * h], [3.2 * h, 3.2 * h], color="k", linewidth=1.5)
        for x in np.linspace(-0.6 * h, 0.6 * h, 6):
            ax.plot([x, x + 0.2 * h], [3.2 * h, 3.45 * h], color="k", linewidth=0.6)
        ax.annotate("c_y", (0.0, 1.7 * h), xytext=(6, 0), textcoords="offset points", fontsize=8,
                    color=_ELEMENT_COLOR)
        notes.append(f"c_y = {_fmt(*roles['c_y'])} (lateral spring of the king-pin)")
    if val("k_y") != 0:
        notes.append(f"k_y = {_fmt(*roles['k_y'])} (lateral damper)")
    for r in ("beta", "C_gyr"):
        if val(r) != 0:
            notes.append(f"{_SYMBOL[r]} = {_fmt(*roles[r])}: {ROLES[r].split(' ', 1)[1]}")
    if val("kappa") != 0:
        notes.append(f"κ* = {_fmt(*roles['kappa'])} (tread-width damping (6.5))")
    for r in ("m", "m_B", "I_star"):
        if r in roles:
            notes.append(f"{_SYMBOL[r]} = {_fmt(*roles[r])}")
    # travel direction
    ax.annotate("", xy=(0.45 * span, 3.0 * h), xytext=(0.15 * span, 3.0 * h),
                arrowprops=dict(arrowstyle="->", color="k", lw=1.2))
    ax.annotate("V (travel)", (0.3 * span, 3.0 * h), xytext=(0, 3), textcoords="offset points", ha="center",
                fontsize=8)
    ax.set_aspect("equal")
    left = min(xC - half, xC - (t if "t" in roles else 0.0), -f, 0.0)
    right = max(xC + a + (sigma if "sigma" in roles else 0.0), 0.45 * span, 0.0)
    ax.set_xlim(left - 0.08 * span, right + 0.08 * span)
    ax.set_ylim((-6.2 if "f" in roles and f != 0 else -4.8) * h, 4.0 * h)
    ax.set_xlabel(f"x [{'m' if unit_len == 'm' else 'a_o: x/a_o, (6.10)'}]")
    ax.set_ylabel(f"y [{'m' if unit_len == 'm' else 'a_o'}]")
    if notes:
        ax.text(1.02, 1.0, "\n".join(notes), transform=ax.transAxes, va="top", ha="left", fontsize=8,
                color=_ELEMENT_COLOR)
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.18), ncol=2, frameon=False)
    ax.set_title(f"{m.title if hasattr(m, 'title') else m.key}: top view to scale", fontsize=10)
    return ax
