"""The motion itself: an animation of the wheel's top view for a mode or a simulated trajectory (issue 26).

:func:`animate` draws, frame by frame, the system of :func:`~shimmy_sym.views.sketch.sketch` in motion seen
from above, in a frame travelling with the steering axis: the king-pin's lateral displacement y, the wheel's
yaw angle psi about it, the tyre's deflected contact line (the lateral deflection v_1 at the leading edge and
the straight tangent reaching the wheel plane sigma ahead, (6.7)), and the path the contact centre leaves on
the road.  A caption shows the time, the speed and the amplitude.

* a mode: ``animate(sweep, "mode.gif", V=..., mode=...)`` - the states are ``Re(phi e^{lambda t})`` of the
  mode's eigenvalue lambda (time root) and shape phi at that speed, so the motion grows or decays with
  ``Re lambda`` (the caption's amplitude is ``e^{Re lambda t}``, relative to the start);
* a trajectory of :func:`~shimmy_sym.nonlinear.simulation.simulate` (limit cycle, stick-slip, beats): psi,
  y and ``v_1 = sigma alpha'`` as simulated, against the time ``t_ = s / V_`` (6.40).

GIF through Pillow (no external program); MP4 through ffmpeg when it is on the PATH.  Frames are bounded by
:data:`MAX_FRAMES` and the picture by :data:`MAX_PIXELS` per side.
"""
from __future__ import annotations

import math
import shutil
import subprocess
from dataclasses import dataclass

import numpy as np

from shimmy_sym.views.output import atomic, check_output

__all__ = ["MAX_FRAMES", "MAX_PIXELS", "Motion", "AnimationResult", "motion_of", "animate"]

#: most frames of one animation
MAX_FRAMES = 600
#: largest width or height [pixels]
MAX_PIXELS = 1600
_SUFFIXES = (".gif", ".mp4")


@dataclass
class Motion:
    """The motion an animation draws, one value per frame.

    Attributes
    ----------
    t : ndarray
        Time of each frame (non-dimensional (6.40), or s for a dimensional sweep).
    psi, y, v1 : ndarray
        Yaw angle [rad], lateral king-pin displacement and tyre deflection at the leading edge (a_o or m), as
        drawn (scaled by ``scale``).
    amplitude : ndarray
        Caption amplitude: ``e^{Re lambda t}`` for a mode, the yaw angle's running peak [rad] for a trajectory.
    scale : float
        Factor from the computed to the drawn motion (a mode has no absolute size; a trajectory is drawn
        at scale 1 unless its yaw exceeds the drawing's range).
    V : float
        Speed shown in the caption.
    time_unit, speed_unit : str
    geometry : dict
        ``e``, ``a``, ``sigma`` in drawing units.
    title : str
    growth : float or None
        ``Re lambda`` of a mode (None for a trajectory).
    """

    t: np.ndarray
    psi: np.ndarray
    y: np.ndarray
    v1: np.ndarray
    amplitude: np.ndarray
    scale: float
    V: float
    time_unit: str
    speed_unit: str
    geometry: dict
    title: str
    growth: float | None = None


@dataclass
class AnimationResult:
    """What :func:`animate` wrote.

    Attributes
    ----------
    path : Path
    format : {"gif", "mp4"}
    frames : int
    size : (int, int)
        Width, height [pixels].
    motion : Motion
    """

    path: object
    format: str
    frames: int
    size: tuple
    motion: Motion


def _count(name, value, lo, hi):
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or not lo <= value <= hi:
        raise ValueError(f"{name} must be an integer in [{lo}, {hi}], got {value!r}")
    return int(value)


def _positive(name, value, hi):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not (0 < value <= hi) \
            or not math.isfinite(value):
        raise ValueError(f"{name} must be a number in (0, {hi}], got {value!r}")
    return float(value)


def motion_of(source, *, V=None, mode=None, frames: int = 72, cycles: float = 3.0, yaw_deg: float = 12.0) -> Motion:
    """The per-frame motion of a mode of a :class:`~shimmy_sym.views.modes.ModalSweep` or of a trajectory.

    Parameters
    ----------
    source : ModalSweep or Trajectory
    V : float, optional
        ModalSweep: the speed (its unit), inside the swept range.
    mode : int or str, optional
        ModalSweep: the mode's index or name (:attr:`~shimmy_sym.views.modes.ModalSweep.names`).
    frames : int
        Number of frames (2 ... :data:`MAX_FRAMES`).
    cycles : float
        ModalSweep: periods shown (for a real root: time constants), at most 50.
    yaw_deg : float
        Largest drawn yaw angle [deg] (a mode's size; a trajectory's yaw is scaled down to it if larger).

    Returns
    -------
    Motion
    """
    from shimmy_sym.nonlinear.simulation import Trajectory
    from shimmy_sym.views.modes import ModalSweep

    frames = _count("frames", frames, 2, MAX_FRAMES)
    cycles = _positive("cycles", cycles, 50.0)
    yaw = math.radians(_positive("yaw_deg", yaw_deg, 45.0))
    if isinstance(source, ModalSweep):
        if V is None or mode is None:
            raise ValueError("animating a ModalSweep needs V= (a speed of the sweep) and mode= (index or name)")
        lam, shape, model = source.mode_at(V, mode)
        names = list(source.data["state"].values)
        if "psi" not in names:
            raise ValueError(f"the modes of {model.key!r} have no yaw state psi to animate")
        growth, omega = lam.real, abs(lam.imag)
        duration = cycles * 2 * math.pi / omega if omega > 1e-12 else cycles / max(abs(growth), 1e-12)
        t = np.linspace(0.0, duration, frames)
        z = np.exp(lam * t)
        env = np.exp(growth * t)
        amp = {s: shape[names.index(s)] if s in names else 0.0 for s in ("psi", "y", "v_1")}
        scale = yaw / (abs(amp["psi"]) * float(env.max())) if abs(amp["psi"]) > 0 else 1.0
        psi, y, v1 = (np.real(scale * amp[s] * z) for s in ("psi", "y", "v_1"))
        fixed = source.fixed
        if source.parameters is not None:
            P = source.parameters.values
            geometry = {"e": P.get("e", 0.0), "a": P["a"], "sigma": P.get("sigma", 3 * P["a"])}
            tunit = "s"
        else:
            specs = model.parameter_specs
            geometry = {k: float(fixed.get(k, specs[k].default if k in specs and specs[k].default is not None
                                           else (1.0 if k == "a" else 0.0))) for k in ("e", "a", "sigma")}
            tunit = "s" if model.variable == "s" else "- (6.40)"
        title = f"{model.key}: {source.names[source.resolve_mode(mode)]}, λ = {lam.real:.3g}{lam.imag:+.3g}j"
        return Motion(t=t, psi=psi, y=y, v1=v1, amplitude=env, scale=scale, V=float(V), time_unit=tunit,
                      speed_unit=source.speed_unit, geometry=geometry, title=title, growth=float(growth))
    if isinstance(source, Trajectory):
        if V is not None or mode is not None:
            raise ValueError("V= and mode= select a mode of a ModalSweep; a trajectory is drawn as simulated")
        p = source.params
        Vnd = float(p["V"])
        idx = np.unique(np.linspace(0, len(source.s) - 1, frames).round().astype(int))
        sigma = float(p.get("sigma", 3.0))
        psi_all = np.asarray(source.psi, dtype=float)
        big = float(np.max(np.abs(psi_all))) if psi_all.size else 0.0
        scale = min(1.0, yaw / big) if big > 0 else 1.0
        y_all = np.zeros_like(psi_all) if source.y is None else np.asarray(source.y, dtype=float)
        peak = np.maximum.accumulate(np.abs(psi_all))
        geometry = {"e": float(p.get("e", 0.0)), "a": float(p.get("a", 1.0)), "sigma": sigma}
        return Motion(t=np.asarray(source.s)[idx] / Vnd, psi=scale * psi_all[idx], y=scale * y_all[idx],
                      v1=scale * sigma * np.asarray(source.alpha, dtype=float)[idx], amplitude=peak[idx],
                      scale=scale, V=Vnd, time_unit="- (6.40)", speed_unit="-", geometry=geometry,
                      title="simulated trajectory (ss.simulate)", growth=None)
    raise ValueError(f"source must be a ModalSweep (ss.modes) or a Trajectory (ss.simulate), got "
                     f"{type(source).__name__}")


def _render(motion: Motion, size):
    """RGB frames (frames, H, W, 3) uint8 of the motion."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.patches import Polygon

    from shimmy_sym.views.modes import MODE_COLORS

    W, H = size
    dpi = 100
    fig = Figure(figsize=(W / dpi, H / dpi), dpi=dpi)
    canvas = FigureCanvasAgg(fig)
    ax = fig.add_axes((0.08, 0.2, 0.9, 0.68))
    e, a, sigma = motion.geometry["e"], motion.geometry["a"], motion.geometry["sigma"]
    span = max(abs(e) + 2 * a + sigma, 4 * a, 1e-9)
    hw = 0.09 * span
    ax.set_aspect("equal")
    ax.set_xlim(-1.6 * span, 0.7 * span)
    lat = max(float(np.max(np.abs(motion.y))) + (abs(e) + 2 * a) * math.sin(float(np.max(np.abs(motion.psi)))),
              float(np.max(np.abs(motion.v1))), 0.2 * span)
    ax.set_ylim(-1.4 * lat, 1.4 * lat)
    unit = "m" if motion.time_unit == "s" and motion.speed_unit != "-" else "a_o"
    ax.set_xlabel(f"x (travelling with the steering axis) [{unit}]", fontsize=8)
    ax.set_ylabel(f"y [{unit}]", fontsize=8)
    ax.tick_params(labelsize=7)
    ax.axhline(0.0, color="k", linewidth=0.5, linestyle="-.")
    ax.set_title(motion.title, fontsize=9)
    wheel = Polygon(np.zeros((4, 2)), closed=True, facecolor="#eeeeee", edgecolor="k", linewidth=0.8)
    ax.add_patch(wheel)
    patch, = ax.plot([], [], color="k", linewidth=3.0, solid_capstyle="butt")
    tangent, = ax.plot([], [], color="#555555", linewidth=1.0, linestyle="--")
    trace, = ax.plot([], [], color=MODE_COLORS[0], linewidth=1.0)
    pin, = ax.plot([], [], marker="o", markersize=7, markerfacecolor="white", markeredgecolor="k")
    caption = fig.text(0.5, 0.02, "", ha="center", va="bottom", fontsize=8)
    travel = motion.V * motion.t                     # distance travelled (a_o per unit time (6.40), or m)
    moving = (wheel, patch, tangent, trace, pin, caption)
    for artist in moving:
        artist.set_animated(True)
    canvas.draw()                                    # the static picture once; the moving parts blitted on it
    background = canvas.copy_from_bbox(fig.bbox)
    frames = []
    for k in range(len(motion.t)):
        c, s = math.cos(motion.psi[k]), math.sin(motion.psi[k])
        y0 = motion.y[k]

        def road(x, yw):
            x, yw = np.asarray(x, dtype=float), np.asarray(yw, dtype=float)
            return x * c - yw * s, y0 + x * s + yw * c

        wx = np.array([-e - 2 * a, -e + 2 * a, -e + 2 * a, -e - 2 * a])
        wy = np.array([-hw, -hw, hw, hw]) * 0.5
        wheel.set_xy(np.column_stack(road(wx, wy)))
        patch.set_data(*road([-e - a, -e + a], [0.0, 0.0]))
        lead = -e + a
        v1 = motion.v1[k]
        tx = np.array([-e - a, lead + sigma])
        tangent.set_data(*road(tx, v1 * (lead + sigma - tx) / sigma if sigma > 0 else 0 * tx))
        # path of the contact centre on the road, seen from the moving frame: earlier positions lie behind
        past = slice(0, k + 1)
        yc = motion.y[past] - e * np.sin(motion.psi[past])
        trace.set_data(-e - (travel[k] - travel[past]), yc)
        pin.set_data([0.0], [y0])
        amp = motion.amplitude[k]
        amp_text = (f"amplitude ×{amp:.3g} of the start (e^(Re λ t), Re λ = {motion.growth:.3g})"
                    if motion.growth is not None else f"peak yaw so far {amp:.3g} rad")
        drawn = f"; drawn ×{motion.scale:.3g}" if motion.growth is None and motion.scale != 1.0 else ""
        vunit = "V_" if motion.speed_unit == "-" else f"V [{motion.speed_unit}]"
        caption.set_text(f"t = {motion.t[k]:.3g} [{motion.time_unit}]   {vunit} = {motion.V:.4g}   "
                         f"{amp_text}{drawn}")
        canvas.restore_region(background)
        for artist in moving[:-1]:
            ax.draw_artist(artist)
        fig.draw_artist(caption)
        frames.append(np.asarray(canvas.buffer_rgba())[..., :3].copy())
    return np.stack(frames)


def animate(source, path, *, V=None, mode=None, frames: int = 72, fps: float = 18.0, size=(720, 320),
            cycles: float = 3.0, yaw_deg: float = 12.0) -> AnimationResult:
    """Write an animation of the wheel's top view: a mode at one speed, or a simulated trajectory.

    Parameters
    ----------
    source : ModalSweep or Trajectory
        ``ss.modes(...)`` (with ``V`` and ``mode``) or ``ss.simulate(...)``.
    path : str or Path
        ``.gif`` (Pillow) or ``.mp4`` (ffmpeg on the PATH); written atomically.
    V : float, optional
        ModalSweep: the speed, in the sweep's unit.
    mode : int or str, optional
        ModalSweep: index or name of the mode.
    frames : int
        Number of frames (2 ... :data:`MAX_FRAMES`).
    fps : float
        Frames per second (at most 60).
    size : (int, int)
        Width and height [pixels], each 64 ... :data:`MAX_PIXELS` (made even for MP4).
    cycles : float
        Periods (time constants for a real root) of a mode shown.
    yaw_deg : float
        Largest drawn yaw angle [deg].

    Returns
    -------
    AnimationResult
    """
    out = check_output(path, _SUFFIXES, what="path")
    fps = _positive("fps", fps, 60.0)
    if not (isinstance(size, (tuple, list)) and len(size) == 2):
        raise ValueError(f"size must be (width, height) in pixels, got {size!r}")
    W, H = (_count(n, v, 64, MAX_PIXELS) for n, v in zip(("width", "height"), size))
    fmt = out.suffix.lower()[1:]
    if fmt == "mp4":
        ffmpeg = shutil.which("ffmpeg")
        if ffmpeg is None:
            raise ValueError(f"path {out}: MP4 needs ffmpeg on the PATH (not found); write a .gif instead")
        W, H = W - W % 2, H - H % 2
    motion = motion_of(source, V=V, mode=mode, frames=frames, cycles=cycles, yaw_deg=yaw_deg)
    rgb = _render(motion, (W, H))
    H, W = rgb.shape[1:3]
    with atomic(out) as tmp:
        if fmt == "gif":
            from PIL import Image
            images = [Image.fromarray(f).convert("P", palette=Image.ADAPTIVE, colors=64) for f in rgb]
            images[0].save(tmp, format="GIF", save_all=True, append_images=images[1:], loop=0,
                           duration=int(round(1000 / fps)), optimize=False)
        else:
            cmd = [ffmpeg, "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", f"{W}x{H}",
                   "-r", f"{fps:g}", "-i", "-", "-pix_fmt", "yuv420p", "-vcodec", "libx264", "-f", "mp4", str(tmp)]
            proc = subprocess.run(cmd, input=rgb.tobytes(), capture_output=True, timeout=600)
            if proc.returncode != 0:
                msg = proc.stderr.decode(errors="replace").strip().splitlines()
                raise RuntimeError(f"ffmpeg failed writing {out}: {msg[-1] if msg else proc.returncode}")
    return AnimationResult(path=out, format=fmt, frames=len(rgb), size=(W, H), motion=motion)
