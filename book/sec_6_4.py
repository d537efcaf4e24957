"""Sec. 6.4: the energy flow and the zero-energy circles (Figs 6.20-6.21), with the tyre frequency responses
the chapter refers to (Figs 5.23-5.27)."""
from __future__ import annotations

import math

import numpy as np

from book.checks import quote
from book.common import FigureResult, pyplot, within
from book.registry import figure
from book.sec_6_3 import points_a_b
from book.settings import F_E
from shimmy_sym.numeric import model
from shimmy_sym.plotting.draw import level_colors
from shimmy_sym.plotting.style import TYRE_COLORS, TYRE_LINESTYLES

TYRE_STYLES = TYRE_LINESTYLES      # the language's one line style per model (shimmy_sym.plotting.style)

__all__ = ["fig_6_20", "fig_6_21", "fig_6_22", "fig_6_23", "fig_tyre_responses"]


@figure("6.20")
def fig_6_20():
    from shimmy_sym.energy import zero_energy_circle
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 6))
    th = np.linspace(0, 2 * np.pi, 400)
    lams = (6.0, 12.0, 24.0, 60.0)
    styles = {tyre: (TYRE_COLORS[tyre], ls) for tyre, ls in TYRE_STYLES.items()}
    checks = []
    through = []
    for tyre, (col, ls) in styles.items():
        for lam in lams:
            xc, yc, r = zero_energy_circle(tyre, lam)
            ax.plot(xc + r * np.cos(th), yc + r * np.sin(th), color=col, ls=ls, lw=0.9,
                    label=tyre.replace("_", " ") if lam == lams[0] else None)
            if tyre == "straight_tangent":
                ax.annotate(f"$\\lambda$ = {lam:g} $a$", (xc, yc - r), fontsize=7, xytext=(0, -9), textcoords="offset points")
            through.append(abs(np.hypot(-4 - xc, yc) - r))
    checks.append(quote("every circle passes through (-(sigma + a), 0)", "all thin-tyre models (text of 6.4.1)",
                        f"max distance {max(through):.1e} over {len(through)} circles", max(through) < 1e-10))
    st_t = [abs(np.hypot(0.5 - xc, yc) - r) for xc, yc, r in (zero_energy_circle("straight_tangent", L) for L in lams)]
    checks.append(quote("straight tangent circles pass through (t, 0)", "text under (6.75)",
                        f"max distance {max(st_t):.1e}", max(st_t) < 1e-10))
    dev = [float(np.hypot(*(np.array(zero_energy_circle("von_schlippe", L)[:2])
                            - np.array(zero_energy_circle("straight_tangent", L)[:2])))) for L in lams]
    checks.append(quote("straight tangent vs Von Schlippe", "deviate more when the wavelength becomes smaller",
                        "centre distance " + ", ".join(f"{d:.2f}" for d in dev) + " at lambda = 6, 12, 24, 60 a",
                        dev == sorted(dev, reverse=True)))
    ax.plot([-4, 0.5], [0, 0], "ko", ms=3)
    ax.set_aspect("equal")
    ax.set_xlim(-9, 5)
    ax.set_ylim(-12, 8)
    ax.axhline(0, color="0.7", lw=0.5)
    ax.axvline(0, color="0.7", lw=0.5)
    ax.set_xlabel(r"$x_p = \eta\cos\xi$ [$a$]")
    ax.set_ylabel(r"$y_p = \eta\sin\xi$ [$a$]")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)   # outside the circles
    ax.set_title("Fig. 6.20: zero-energy circles (inside: energy flows in)")
    return FigureResult(
        "6.20", f"Zero-energy circles of {len(styles)} tyre models",
        "Mode shape plot (amplitude ratio eta, phase xi) with Besselink's zero energy circles for different "
        "wavelengths and tyre model approximations, indicating mode shapes for which shimmy begins to show up "
        "(instability occurs if at a particular value of the motion wavelength lambda the phasor end point gets "
        "inside the corresponding circle). At smaller wavelengths the circle belonging to the straight tangent "
        "approximation begins to appreciably deviate from the exact or Von Schlippe representation.",
        fig, "a = 1, sigma = 3, t = 0.5; lambda = 6, 12, 24, 60 a; circles from the tyre frequency responses "
        "(shimmy_sym.energy); Von Schlippe and exact string with forces normalised to C_Falpha and t.",
        "The wavelengths are chosen.", checks)


@figure("6.21")
def fig_6_21():
    from shimmy_sym.energy import mode_phasors
    plt = pyplot()
    yl = model("yaw_lateral")
    A, B = points_a_b()
    speeds = (2.0, 4.0, 6.0, 8.0)
    th = np.linspace(0, 2 * np.pi, 300)
    fig, axs = plt.subplots(1, 2, figsize=(10, 5))
    checks = []
    for ax, (name, pt, boundary_mode) in zip(axs, (("A", A, 1), ("B", B, 2))):
        on, off, shapes = [], [], []
        for n, V in enumerate(speeds):
            modes = sorted(mode_phasors(yl, V=V, f=pt["e"], **pt, **F_E), key=lambda m: m["root"].imag)
            for idx, md in enumerate(modes, start=1):
                xc, yc, r = md["circle"]
                x, y = md["eta"] * math.cos(md["xi"]), md["eta"] * math.sin(md["xi"])
                col = level_colors(len(speeds))[n]        # speeds are levels: viridis, never red
                if idx == boundary_mode:
                    ax.plot(xc + r * np.cos(th), yc + r * np.sin(th), color=col, lw=0.8,
                            label=rf"$\underline{{V}}$ = {V:g}, $\lambda$ = {md['wavelength']:.1f} $a$")
                    on.append(abs(math.hypot(x - xc, y - yc) - r) / r)
                    shapes.append(md["eta"] * np.exp(1j * md["xi"]))
                    ax.plot([0, x], [0, y], color=col, lw=1.5)
                    ax.plot([x], [y], "o", color=col, ms=4)
                else:
                    off.append(math.hypot(x - xc, y - yc) / r)   # outside: > 1 (its own circle, not drawn)
                    ax.plot([x], [y], "x", color=col, ms=5)
        checks.append(quote(f"case {name}: mode {boundary_mode} on the zero-energy circles", "phasor end point remains "
                            "on the (changing) circles", f"max |distance - radius| / radius = {max(on):.1e}",
                            max(on) < 1e-6))
        checks.append(quote(f"case {name}: the other mode", "outside the circles (stable)",
                            f"min distance / radius = {min(off):.3f}", min(off) > 1.0))
        if name == "A":
            spread = float(np.max(np.abs(np.array(shapes) - shapes[0])) / abs(shapes[0]))
            checks.append(quote("case A: mode 1 shape", "remains unchanged when the speed is varied",
                                f"relative change over V = 2 ... 8: {spread:.1e}", spread < 1e-6))
        ax.plot([-4], [0], "ko", ms=3)
        ax.axhline(0, color="0.7", lw=0.5)
        ax.axvline(0, color="0.7", lw=0.5)
        ax.set_aspect("equal")
        ax.set_xlabel(r"$x_p = \eta\cos\xi$ [$a$]")
        ax.set_ylabel(r"$y_p = \eta\sin\xi$ [$a$]")
        ax.set_title(rf"case {name} ($\underline{{c}}_\psi$ = {pt['c_psi']:.3f}): mode {boundary_mode} (o), other mode (x)", fontsize=9)
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2, frameon=False)  # off the circles
        if name == "B":   # the phasor end points of mode 2 sit close together: a zoom on them
            ends = np.array(shapes)
            cx, cy = float(np.mean(ends.real)), float(np.mean(ends.imag))
            half = max(float(np.ptp(ends.real)), float(np.ptp(ends.imag)), 0.02) * 1.2
            zoom = ax.inset_axes([0.56, 0.56, 0.42, 0.42])
            for line in list(ax.lines):
                zoom.plot(line.get_xdata(), line.get_ydata(), color=line.get_color(), ls=line.get_linestyle(),
                          lw=line.get_linewidth(), marker=line.get_marker(), ms=line.get_markersize())
            zoom.set_xlim(cx - half, cx + half)
            zoom.set_ylim(cy - half, cy + half)
            zoom.set_aspect("equal")
            zoom.tick_params(labelsize=6)
            zoom.set_title("zoom on the end points", fontsize=7)
            ax.indicate_inset_zoom(zoom, edgecolor="0.4")
    fig.suptitle("Fig. 6.21: zero-energy circles and mode phasors for cases A and B of Fig. 6.17")
    fig.tight_layout()
    return FigureResult(
        "6.21", "Zero-energy circles for cases A and B",
        "Zero energy circles for the cases A and B of Fig.6.17 indicating the mode shape of mode 1 at the "
        "boundary of stability in case A and the same for mode 2 in case B.", fig,
        "Fig. 6.17's system (f = e = 1, straight tangent, no damping, no gyroscopic coupling), points A and B "
        "of Figs 6.18-6.19; phasors from the eigenvectors (Model.mode_shapes), circles of each mode's wavelength.",
        "Speeds V = 2, 4, 6, 8 chosen; the other mode's own circle is not drawn (its distance is checked).", checks)


def _phase_deg(H):
    """Phase [deg] unwrapped from the long-wavelength end (steady state: 0 or 180 deg) towards short wavelengths,
    so that no 360 deg jump appears where the response passes close to the origin (lambda ~ 4a)."""
    return np.degrees(np.unwrap(np.angle(H[::-1]))[::-1])


def _phase_curve(lam, H):
    """(wavelengths, phase [deg]) with a gap (NaN) at each 180 deg step where the response passes through zero:
    the step is no part of the curve, so it is not drawn as a vertical line."""
    ph = _phase_deg(H)
    j = np.nonzero(np.abs(np.diff(ph)) > 90.0)[0] + 1
    return np.insert(lam, j, np.nan), np.insert(ph, j, np.nan)


@figure("5.27")
def fig_tyre_responses():
    from shimmy_sym.energy import tyre_response
    plt = pyplot()
    lam = np.geomspace(3, 300, 1500)
    w = 2 * np.pi / lam
    styles = {tyre: (TYRE_COLORS[tyre], ls) for tyre, ls in TYRE_STYLES.items()}
    fig, axs = plt.subplots(3, 2, figsize=(9, 10))
    axs = axs.T                       # axs[row, col] as before: 2 rows of 3 panels, drawn as 3 x 2
    resp = {tyre: tyre_response(tyre, w) for tyre in styles}
    st_kappa = resp["straight_tangent"][2] - 0.3 * 1j * w          # + M_z* of (6.5) with kappa* = 0.3
    for row, (label, idx) in enumerate(((r"$F_y/(C_{F\alpha}\psi)$", 0), (r"$M_z/(C_{F\alpha} a\psi)$", 2))):
        for tyre, (col, ls) in styles.items():
            H = resp[tyre][idx]
            axs[row, 0].semilogx(lam, np.abs(H), color=col, ls=ls, label=tyre.replace("_", " "))
            axs[row, 1].semilogx(*_phase_curve(lam, H), color=col, ls=ls)
            axs[row, 2].plot(H.real, H.imag, color=col, ls=ls)
        if idx == 2:
            variant = dict(color=TYRE_COLORS["straight_tangent"], lw=0.8, ls=(0, (3, 1, 1, 1)))  # its model's colour
            axs[row, 0].semilogx(lam, np.abs(st_kappa), **variant, label=r"tangent + $\kappa^*=0.3$")
            axs[row, 1].semilogx(*_phase_curve(lam, st_kappa), **variant)     # in every panel of its row
            axs[row, 2].plot(st_kappa.real, st_kappa.imag, **variant)
        axs[row, 0].set_ylabel("amplitude " + label + " [-]")
        axs[row, 1].set_ylabel("phase [deg]")
        axs[row, 2].set_xlabel("Re [-]")
        axs[row, 2].set_ylabel("Im " + label + " [-]")
        axs[row, 2].set_aspect("equal", adjustable="datalim")
    for ax in axs[:, :2].ravel():
        ax.set_xlabel(r"wavelength $\lambda/a$ [-]")
    axs[0, 0].legend(fontsize=7)
    axs[1, 0].legend(fontsize=7)
    fig.suptitle(r"Fig. 5.27 (and 5.23-5.26): tyre responses to a yaw oscillation about the wheel centre ($\sigma = 3a$, $t = 0.5a$)")
    fig.tight_layout()
    checks = []
    steps = []
    for t in styles:
        for i in (0, 2):
            d = np.abs(np.diff(_phase_deg(resp[t][i])))
            for j in np.nonzero(d > 90.0)[0]:
                steps.append((t, float(lam[j]), float(d[j]), float(min(abs(resp[t][i][j]), abs(resp[t][i][j + 1])))))
    ok = all(abs(d - 180.0) < 5.0 and a < 0.02 for _, _, d, a in steps)
    checks.append(quote("phase curves unwrapped from long wavelengths", "no 360 deg wraps; a step only where the "
                        "response passes through zero", "; ".join(f"{t.replace('_', ' ')}: {d:.0f} deg at lambda = "
                                                                  f"{L:.2f} a (|F| = {a:.3f})" for t, L, d, a in steps)
                        or "no steps", ok, "F_y of Von Schlippe vanishes at lambda = 4a exactly, of the exact string at "
                        "3.57a: there the phase is undefined and changes by 180 deg (drawn as a gap, not a line)"))
    long = max(abs(resp[t][i][-1] - resp["straight_tangent"][i][-1]) for t in styles for i in (0, 2))
    checks.append(quote("long wavelengths (lambda = 300 a)", "all thin-tyre models agree",
                        f"max difference {long:.1e} (per C_Falpha)", long < 5e-3))
    steady = [tyre_response(t, 1e-6)[i] for t in styles for i in (0, 2)]
    checks.append(quote("steady state (lambda -> inf)", "F_y = C_Falpha psi, M_z = -t C_Falpha psi",
                        f"max deviation {max(abs(s - (1 if k % 2 == 0 else -0.5)) for k, s in enumerate(steady)):.1e}",
                        max(abs(s - (1 if k % 2 == 0 else -0.5)) for k, s in enumerate(steady)) < 1e-4))
    for tyre in ("von_schlippe", "exact_string"):
        M = np.abs(resp[tyre][2])
        dip = float(lam[np.argmin(np.where(lam < 40, M, np.inf))])
        checks.append(quote(f"{tyre}: aligning-moment dip", "near lambda = 12a for sigma = 3a (kinematic shimmy)",
                            f"lambda = {dip:.2f} a, |M_z| = {M.min():.3f}", 10.0 <= dip <= 14.0))
    dev = float(np.max(np.abs(resp["exact_string"][2] - resp["von_schlippe"][2])[lam >= 6]) / 0.5)
    checks.append(quote("Von Schlippe vs exact string", "'almost exact'",
                        f"max |M_z difference| / (t C_Falpha) for lambda >= 6a: {dev:.3f}", dev < 0.05))
    sel = (lam >= 8) & (lam <= 40)
    err0 = float(np.max(np.abs(resp["straight_tangent"][2] - resp["exact_string"][2])[sel]))
    err1 = float(np.max(np.abs(st_kappa - resp["exact_string"][2])[sel]))
    checks.append(quote("straight tangent + kappa* = 0.3 (C_Mphi = 0.6 a C_Malpha)",
                        "improved aligning torque response (text under Fig. 6.2, Fig. 5.27)",
                        f"max |M_z error| vs exact string for lambda = 8-40 a: {err0:.3f} -> {err1:.3f}", err1 < err0))
    return FigureResult(
        "5.27", "Tyre frequency responses (the chapter's reference to Figs 5.23-5.27)",
        "Side force and aligning torque responses of the four tyre models to a yaw oscillation of the wheel "
        "about its centre, against wavelength: amplitude, phase and Nyquist form.", fig,
        "a = 1, sigma = 3, t = 0.5; shimmy_sym.energy.tyre_response (Von Schlippe and exact string normalised to "
        "C_Falpha and t).", "Wavelength range 3-300 a chosen.", checks)


# ----------------------------------------------------------------------------- 6.22 - 6.23
PHASOR_CASE = dict(e=0.0, beta=0.2, c_y=4.0)
"""The system of Fig. 6.8 at points A and B (c_y = 4 chosen there: its boundary passes V = 9.05 at e = 0)."""
PHASOR_SPEEDS = (6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0)


def _phasor(V, mode):
    """Mode ``mode`` (1: lower frequency) of Fig. 6.8's system at speed V: phasor, circle, root, wavelength."""
    from shimmy_sym.energy import mode_phasors
    md = sorted(mode_phasors(model("yaw_lateral"), V=V, **PHASOR_CASE), key=lambda m: m["root"].imag)[mode - 1]
    x, y = md["eta"] * math.cos(md["xi"]), md["eta"] * math.sin(md["xi"])
    xc, yc, r = md["circle"]
    return dict(x=x, y=y, xc=xc, yc=yc, r=r, gap=math.hypot(x - xc, y - yc) / r - 1.0, root=md["root"],
                wavelength=md["wavelength"], inside=md["inside"], eta=md["eta"], xi=md["xi"])


def _circle_crossing(mode, lo=6.0, hi=14.0):
    """Speed where the phasor of ``mode`` crosses its zero-energy circle (bisection on distance/radius - 1)."""
    g_lo = _phasor(lo, mode)["gap"]
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        g = _phasor(mid, mode)["gap"]
        if (g > 0) == (g_lo > 0):
            lo, g_lo = mid, g
        else:
            hi = mid
    return 0.5 * (lo + hi)


def _phasor_figure(number, mode, name, V_text):
    from shimmy_sym.plotting.charts import level_colors
    plt = pyplot()
    Vx = _circle_crossing(mode)
    speeds = sorted(set(PHASOR_SPEEDS) | {round(Vx, 2)})
    pts = [_phasor(V, mode) for V in speeds]
    colors = level_colors(len(speeds))
    fig, ax = plt.subplots(figsize=(8, 6))
    xs, ys = np.array([p["x"] for p in pts]), np.array([p["y"] for p in pts])
    span = max(np.ptp(xs), np.ptp(ys), 0.05)
    for V, p, col in zip(speeds, pts, colors):
        # the circle segment near the phasor end point (the circle of this speed's wavelength)
        phi0 = math.atan2(p["y"] - p["yc"], p["x"] - p["xc"])
        dphi = 1.6 * span / p["r"]
        phi = np.linspace(phi0 - dphi, phi0 + dphi, 200)
        crossing = abs(V - round(Vx, 2)) < 1e-9
        ax.plot(p["xc"] + p["r"] * np.cos(phi), p["yc"] + p["r"] * np.sin(phi), color=col,
                lw=1.8 if crossing else 0.9,
                label=(rf"$\underline{{V}}$ = {V:g}: $\lambda$ = {p['wavelength']:.1f} $a$, "
                       rf"$\underline{{s}}$ = {p['root'].real:+.3f} {p['root'].imag:+.3f}$i$"
                       + (f"  ({name})" if crossing else "")))
        ax.plot([p["x"]], [p["y"]], "o", color=col, ms=6 if crossing else 4,
                mec="k" if crossing else col)
    ax.plot(xs, ys, color="0.5", lw=0.6, ls=":", zorder=0)
    pc = pts[speeds.index(round(Vx, 2))]
    ax.annotate(f"{name}: $\\underline{{V}}$ = {Vx:.2f}", (pc["x"], pc["y"]), xytext=(12, -14),
                textcoords="offset points", fontsize=8, arrowprops=dict(arrowstyle="-", lw=0.5))
    # a square window around the points (equal scales without matplotlib overriding a fixed limit)
    half = 0.5 * max(np.ptp(xs), np.ptp(ys)) + 0.6 * span
    cx, cy = 0.5 * (xs.min() + xs.max()), 0.5 * (ys.min() + ys.max())
    ax.set_xlim(cx - half, cx + half)
    ax.set_ylim(cy - half, cy + half)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel(r"$x_p = \eta\cos\xi$ [$a$]")
    ax.set_ylabel(r"$y_p = \eta\sin\xi$ [$a$]")
    inside_side = "inside" if pts[0]["inside"] else "outside"
    ax.set_title(f"Fig. {number}: mode {mode} phasor end points and circle segments, "
                 rf"$\underline{{V}}$ = 6 ... 14 ({inside_side} at $\underline{{V}}$ = 6)", fontsize=9)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False,
              title="circle centre side = energy inflow (inside: unstable)", title_fontsize=7)
    checks = [quote(f"mode {mode} crosses its zero-energy circle", f"V = {V_text}", f"V = {Vx:.3f}",
                    within(Vx, V_text, rel=0.005), "bisection on |phasor - centre|/radius; 0.5 % as Fig. 6.8")]
    re_at = _phasor(Vx, mode)["root"].real
    checks.append(quote(f"mode {mode} at the crossing", "on the stability boundary (point " + name + " of Fig. 6.8)",
                        f"Re s = {re_at:.1e}", abs(re_at) < 1e-6))
    before, after = _phasor(6.0, mode), _phasor(14.0, mode)
    want = ("inside", "outside") if mode == 1 else ("outside", "inside")
    got = tuple("inside" if p["inside"] else "outside" for p in (before, after))
    checks.append(quote(f"mode {mode}: V = 6 -> V = 14", " -> ".join(want) + " the circle", " -> ".join(got),
                        got == want))
    w6 = before["root"].imag
    text_w, text_l = (0.66, 57) if mode == 1 else (2.99, 12.6)
    checks.append(quote(f"mode {mode} at V = 6: frequency and wavelength", f"omega = {text_w}, lambda = {text_l} a",
                        f"omega = {w6:.3f}, lambda = {before['wavelength']:.2f} a",
                        within(w6, text_w, abs_=0.005) and within(before["wavelength"], text_l,
                                                                  abs_=0.6 if mode == 1 else 0.05),
                        "the text rounds lambda (57.5 a printed as 57a)" if mode == 1 else ""))
    if mode == 1:
        xi = [math.degrees(p["xi"]) for p in (before, after)]
        checks.append(quote("mode 1 shape", "small ybar/(a psi); ybar slightly lags psi, a lead at higher speeds",
                            f"eta = {before['eta']:.3f} ... {after['eta']:.3f}; phase {xi[0]:+.1f} deg (V = 6) -> "
                            f"{xi[1]:+.1f} deg (V = 14)", after["eta"] < 0.5 and xi[0] < 0 < xi[1]))
    else:
        xi = math.degrees(before["xi"])
        checks.append(quote("mode 2 shape", "ybar relatively large and lagging behind psi",
                            f"eta = {before['eta']:.2f} ... {after['eta']:.2f}; phase {xi:+.1f} deg",
                            after["eta"] > 1.0 and xi < 0))
    return fig, checks, Vx


@figure("6.22")
def fig_6_22():
    fig, checks, Vx = _phasor_figure("6.22", 1, "A", 9.05)
    return FigureResult(
        "6.22", "Phasors of mode 1 along speed (point A)",
        "System of Fig. 6.8 with gyrocopic coupling making stability speed dependent. Circle segments and phasors "
        "of mode shapes of mode 1 for a series of speed values covering the range in which points A and B of "
        "Fig. 6.8 are located. At increasing speed the phasor crosses the circle at V = 9.05 into the stable "
        "domain.", fig,
        "(6.43) with beta_gyr = 0.2, c_y = 4, e = f = 0, c_psi = 0, no damping (Fig. 6.8); straight tangent "
        "circles (ss.zero_energy_circle via ss.mode_phasors) of each speed's wavelength; V = 6 ... 14 and the "
        f"crossing speed {Vx:.2f} (thick).",
        "c_y = 4 as in Fig. 6.8; the speed series is chosen.", checks)


@figure("6.23")
def fig_6_23():
    fig, checks, Vx = _phasor_figure("6.23", 2, "B", 11.2)
    return FigureResult(
        "6.23", "Phasors of mode 2 along speed (point B)",
        "Circles and phasors of mode shapes of mode 2 for same series of speed values as in Fig.6.22. At "
        "increasing speed the phasor crosses the circle at V = 11.2 towards its inside which means: entering "
        "the unstable domain.", fig,
        "As Fig. 6.22, mode 2 (the higher frequency); V = 6 ... 14 and the crossing speed "
        f"{Vx:.2f} (thick).", "As Fig. 6.22.", checks)
