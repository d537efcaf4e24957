"""ss.animate (issue 26): the frames differ and a mode's amplitude follows its real part."""
import math
import shutil

import numpy as np
import pytest
from PIL import Image

import shimmy_sym as ss

TABLE_6_1 = dict(e=0.5, beta=0.2, c_y=2, k=0.25, kappa=1.0)


@pytest.fixture(scope="module")
def sweep():
    return ss.modes(ss.model("yaw_lateral"), V=np.linspace(0.5, 12, 60), **TABLE_6_1)


def test_mode_animation_grows_with_the_real_part(sweep, tmp_path):
    out = tmp_path / "yaw.gif"
    res = ss.animate(sweep, out, V=3.0, mode="yaw (shimmy)", frames=61, cycles=3, size=(320, 160))
    assert res.frames == 61 and res.path == out and res.format == "gif"
    with Image.open(out) as im:
        assert im.n_frames == 61 and im.size == (320, 160)
        im.seek(0)
        first = np.asarray(im.convert("RGB"), dtype=int)
        im.seek(15)
        later = np.asarray(im.convert("RGB"), dtype=int)
    assert np.abs(first - later).sum() > 0                       # the frames differ
    # oracle: the yaw root of the characteristic polynomial at V_ = 3 (time roots s_ of (6.42))
    roots = ss.model("yaw_lateral").eigenvalues(V=3.0, **TABLE_6_1)
    lam = roots[np.argmin(np.abs(roots - (0.035 + 0.756j)))]
    assert lam.real > 0                                          # unstable between 1.22 and 4.43 (Table 6.1)
    m = res.motion
    period = 20                                                  # 3 cycles over 60 frame steps
    T = 2 * math.pi / abs(lam.imag)
    assert m.t[period] == pytest.approx(T, rel=1e-9)
    ratio = m.psi[period:] / m.psi[:-period]
    big = np.abs(m.psi[:-period]) > 0.3 * np.abs(m.psi).max()
    assert np.allclose(ratio[big], math.exp(lam.real * T), rtol=1e-8)
    assert np.allclose(m.amplitude, np.exp(lam.real * m.t), rtol=1e-8)
    assert math.degrees(np.abs(m.psi).max()) <= 12.0 + 1e-9      # bounded drawn yaw


def test_trajectory_animation(tmp_path):
    tr = ss.simulate(ss.model("trailing_wheel"), psi0=0.05, distance=120, e=0.3, V=3.0, k=0.6, kappa=0.3,
                     n_out=1201)          # a stable configuration: the motion decays from psi0
    res = ss.animate(tr, tmp_path / "run.gif", frames=25, size=(256, 128))
    idx = np.unique(np.linspace(0, 1200, 25).round().astype(int))
    assert res.motion.scale == 1.0
    assert np.allclose(res.motion.psi, tr.psi[idx]) and np.allclose(res.motion.t, tr.s[idx] / 3.0)
    with Image.open(res.path) as im:
        assert im.n_frames == 25


def test_bounds_and_messages(sweep, tmp_path):
    with pytest.raises(ValueError, match="frames"):
        ss.animate(sweep, tmp_path / "a.gif", V=3.0, mode=0, frames=10_000)
    with pytest.raises(ValueError, match="writes .gif, .mp4"):
        ss.animate(sweep, tmp_path / "a.png", V=3.0, mode=0)
    with pytest.raises(ValueError, match="does not exist"):
        ss.animate(sweep, tmp_path / "nope" / "a.gif", V=3.0, mode=0)
    with pytest.raises(ValueError, match="needs V="):
        ss.animate(sweep, tmp_path / "a.gif")
    with pytest.raises(ValueError, match="unknown mode"):
        ss.animate(sweep, tmp_path / "a.gif", V=3.0, mode="bounce")
    with pytest.raises(ValueError, match="outside the swept range"):
        ss.animate(sweep, tmp_path / "a.gif", V=50.0, mode=0)
    with pytest.raises(ValueError, match="width"):
        ss.animate(sweep, tmp_path / "a.gif", V=3.0, mode=0, size=(10_000, 100))
    assert not list(tmp_path.iterdir())                          # nothing written by a refused request


@pytest.mark.skipif(shutil.which("ffmpeg") is not None, reason="ffmpeg is installed")
def test_mp4_without_ffmpeg_is_refused(sweep, tmp_path):
    with pytest.raises(ValueError, match="ffmpeg"):
        ss.animate(sweep, tmp_path / "a.mp4", V=3.0, mode=0)


@pytest.mark.skipif(shutil.which("ffmpeg") is None or shutil.which("ffprobe") is None,
                    reason="ffmpeg/ffprobe not on the PATH (Debian: apt-get install ffmpeg; .ci/run installs it)")
def test_mp4_with_ffmpeg(sweep, tmp_path):
    """The MP4 holds the frames asked for, at the size and rate asked for (read back by ffprobe), and each decoded
    frame is the drawing of its own instant (closest to its rendered frame of all, to the codec's loss)."""
    import json
    import subprocess

    from shimmy_sym.views.animation import _render
    res = ss.animate(sweep, tmp_path / "a.mp4", V=3.0, mode="yaw (shimmy)", frames=30, fps=15, size=(321, 161))
    assert res.size == (320, 160) and res.frames == 30 and res.format == "mp4"     # even sizes for yuv420p
    probe = json.loads(subprocess.run(
        ["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
         "stream=codec_name,width,height,nb_read_frames,r_frame_rate,pix_fmt,duration", "-of", "json",
         str(res.path)], capture_output=True, text=True, check=True, timeout=60).stdout)["streams"][0]
    assert (probe["codec_name"], probe["pix_fmt"], probe["width"], probe["height"]) == ("h264", "yuv420p", 320, 160)
    assert int(probe["nb_read_frames"]) == 30 and probe["r_frame_rate"] == "15/1"
    assert float(probe["duration"]) == pytest.approx(30 / 15, abs=1e-3)
    raw = subprocess.run(["ffmpeg", "-v", "error", "-i", str(res.path), "-f", "rawvideo", "-pix_fmt", "rgb24", "-"],
                         capture_output=True, check=True, timeout=60).stdout
    decoded = np.frombuffer(raw, dtype=np.uint8).reshape(-1, 160, 320, 3).astype(int)
    drawn = _render(res.motion, res.size).astype(int)
    assert decoded.shape == drawn.shape
    # measured: 0.7-1.1 grey levels from its own frame, at least 1.8 from any other (frames differ by ~7)
    distance = np.abs(decoded[:, None] - drawn[None]).mean(axis=(2, 3, 4))
    assert np.array_equal(distance.argmin(axis=1), np.arange(30))
    assert np.diagonal(distance).max() < 2.0
