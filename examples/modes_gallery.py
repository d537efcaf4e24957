"""The figures and the page of docs/modes.md (issue 26), written from one computation.

``python examples/modes_gallery.py --out docs`` (part of ``make figures``) writes

* ``docs/figures/modes_table_6_1.png`` - damping ratio and frequency against speed of the yaw-lateral system of
  Fig. 6.7 / Table 6.1 (e = 0.5, beta = 0.2, c_y = 2, k = 0.25, kappa = 1), the four crossings marked;
* ``docs/figures/modes_root_locus.png`` - its root locus coloured by speed;
* ``docs/figures/modes_von_schlippe.png`` - the Von Schlippe trailing wheel (e = 0, k = 0.1);
* ``docs/figures/sketch_yaw_lateral.png``, ``docs/figures/sketch_caster_wheel.png`` - the sketches;
* ``docs/figures/yaw_mode.gif`` and ``docs/figures/yaw_mode_strip.png`` - the growing yaw mode at V_ = 3
  and a strip of six of its frames;
* ``docs/caster_wheel_report.html`` - the report of ``examples/caster_wheel.toml``;
* ``docs/modes.md`` - the page, its numbers taken from the same results.
"""
from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from PIL import Image  # noqa: E402

import shimmy_sym as ss  # noqa: E402

HERE = Path(__file__).resolve().parent
TABLE_6_1 = dict(e=0.5, beta=0.2, c_y=2.0, k=0.25, kappa=1.0)
SPEEDS = np.linspace(0.2, 30.0, 600)


def main(out: Path):
    fig_dir = out / "figures"
    fig_dir.mkdir(parents=True, exist_ok=True)
    yl = ss.model("yaw_lateral")
    sw = ss.modes(yl, V=SPEEDS, **TABLE_6_1)
    crit = sw.critical_speeds()
    axes = sw.plot()
    axes[0].figure.savefig(fig_dir / "modes_table_6_1.png", dpi=200)
    ax = sw.root_locus()
    ax.figure.savefig(fig_dir / "modes_root_locus.png", dpi=200)
    margin = sw.margin(V=6.0)

    vs = ss.model("trailing_wheel", tyre="von_schlippe")
    sv = ss.modes(vs, V=np.linspace(1.0, 20.0, 400), e=0.0, k=0.1)
    st = ss.modes(ss.model("trailing_wheel"), V=np.linspace(1.0, 20.0, 400), e=0.0, k=0.1)
    axes = sv.plot()
    axes[0].figure.savefig(fig_dir / "modes_von_schlippe.png", dpi=200)
    crit_vs, crit_st = sv.critical_speeds(), st.critical_speeds()

    ax = ss.sketch(yl, **TABLE_6_1)
    ax.figure.savefig(fig_dir / "sketch_yaw_lateral.png", dpi=200, bbox_inches="tight")
    _, P = ss.load_parameters(HERE / "caster_wheel.toml")
    ax = ss.sketch(ss.model("trailing_wheel"), P)
    ax.figure.savefig(fig_dir / "sketch_caster_wheel.png", dpi=200, bbox_inches="tight")
    plt.close("all")

    anim = ss.animate(sw, fig_dir / "yaw_mode.gif", V=3.0, mode="yaw (shimmy)", frames=61, cycles=3,
                      size=(560, 250))
    with Image.open(anim.path) as im:
        picks = [0, 12, 24, 36, 48, 60]
        tiles = []
        for k in picks:
            im.seek(k)
            tiles.append(im.convert("RGB").copy())
    w, h = tiles[0].size
    strip = Image.new("RGB", (w * 2, h * 3), "white")
    for i, tile in enumerate(tiles):
        strip.paste(tile, ((i % 2) * w, (i // 2) * h))
    strip.save(fig_dir / "yaw_mode_strip.png", dpi=(200, 200))

    facts = ss.report(HERE / "caster_wheel.toml", out / "caster_wheel_report.html", nonlinear={"alpha_sl": 0.1},
                      progress=False)
    write_page(out / "modes.md", sw, crit, margin, anim, crit_vs, crit_st, facts, picks)


def write_page(path, sw, crit, margin, anim, crit_vs, crit_st, facts, picks):
    yaw = [c for c in crit if c["name"].startswith("yaw")]
    lat = [c for c in crit if c["name"].startswith("lateral")]
    growth = anim.motion.growth
    period = anim.motion.t[20]
    rc = facts["critical_speeds"]
    m = facts["margin"]
    onset = facts["onset"]
    text = f"""# Modes against speed, pictures of the system and its motion, a one-page report

<!-- written by examples/modes_gallery.py (make figures) from the results it computes: do not edit -->

The first look at a configuration is often not a stability boundary in a parameter plane but the
**eigenvalues against speed**: frequency and damping ratio of every mode, which mode goes unstable where and
how much margin is left at the operating speed.  `ss.modes` computes them, `ss.sketch` draws the system,
`ss.animate` shows its motion and `ss.report` puts it all on one page.

## Modes against speed: `ss.modes`

```python
import numpy as np
import shimmy_sym as ss

yl = ss.model("yaw_lateral")                     # Sec. 6.3, (6.37)-(6.43)
sw = ss.modes(yl, V=np.linspace(0.2, 30, 600), e=0.5, beta=0.2, c_y=2, k=0.25, kappa=1)
sw.data                                          # xarray.Dataset, dims V, mode (and state)
sw.names                                         # one name per tracked mode, from its dominant state
[round(c["V"], 2) for c in sw.critical_speeds()] # [1.22, 4.43, 9.61, 28.46]
print(sw.margin(V=6.0))
axes = sw.plot()                                 # damping ratio and frequency against speed
ax = sw.root_locus()                             # the complex plane, coloured by speed
```

`sw.data` holds, per speed `V` and tracked `mode`: `eigenvalue` (the model's variable: p per unit distance
(6.12) for the trailing wheel, s_ in non-dimensional time (6.40) for yaw_lateral, s [1/s] for rigid_wheel),
`eigenvalue_time` (the time root), `frequency` (|Im| of the time root), `damping_ratio` (ζ = −Re λ/|λ|) and
`mode_shape` over the named states of the minimal state space (`psi, dpsi/dt, y, dy/dt, v_1` here; largest
component 1 at phase 0).  With a dimensional set (`ss.modes(model, P, V=..., speed_unit="km/h")` or
`params=P`, P from `ss.load_parameters`: the package's SI convention) the speeds are in m/s or km/h, the
other keywords are SI quantities (numbers in SI or strings with a unit), and `eigenvalue_si` [1/s],
`frequency` [rad/s] and `frequency_hz` [Hz] are added.  Like every analysis of the conversion layer
(`shimmy_sym.si`, issue 29) the sweep then carries `sw.units` and `sw.si`: `V_km_h` (speeds in the set's
speed unit, or in `speed_unit` when given), `eigenvalue_1_s`, `omega_rad_s`, `frequency_hz` and
`damping_ratio` per speed and mode; a user model called with values carrying units gets the same.

**Tracked, not sorted.** From one speed to the next every mode is assigned to the root that minimises, over all
assignments at once, the distance to its linearly predicted eigenvalue plus the loss of modal assurance
1 − MAC of the shapes (`shimmy_sym.views.modes.track`); a mode keeps its index and name through crossings.  The
names come from the dominant displacement state: ψ "yaw (shimmy)", y "lateral", v_1 "tyre lag"; the
conjugate root of an oscillatory mode is its "(conjugate)" mirror, left out of the figures.  Delay models (Von
Schlippe, exact string) track the spectral rightmost roots (`Re p > re_min`, default −1): roots that enter and
leave that strip are modes present at some speeds only (NaN elsewhere).

Colours: each tracked mode keeps one colour in every figure of this page (`MODE_COLORS`, in mode order; the
grey and red of the stability charts' oscillatory and divergent areas are not among them); a critical speed
is a dot on ζ = 0 and a dotted line in its mode's colour, labelled at the top with its value.  Sketches draw
the mechanism in black and the dimensions in dark grey.

![modes of Table 6.1's case](figures/modes_table_6_1.png)

The case of Fig. 6.7 and Table 6.1 (e = 0.5, β = 0.2, c_y = 2, k = 0.25, κ = 1): the tracked
**{yaw[0]['name']}** mode loses stability at V = {yaw[0]['V']:.2f} and regains it at V = {yaw[1]['V']:.2f}
(frequency {yaw[0]['frequency']:.2f} and {yaw[1]['frequency']:.2f}); the **{lat[0]['name']}** mode, whose lateral
amplitude dominates (the "gyroscopic" shimmy of the text before Table 6.1), loses it at V = {lat[0]['V']:.2f}
and regains it at V = {lat[1]['V']:.2f} (frequency {lat[0]['frequency']:.2f} and {lat[1]['frequency']:.2f}).
Table 6.1 prints V = 1.24, 4.45, 9.60, 28.50 with ω = 0.50, 0.84, 2.40, 4.50; the derived crossings of the
Hurwitz trace are 1.22, 4.43, 9.61, 28.46 (README, `generated/ERRATA.md`).  `tests/test_modes.py` checks the
tracked crossings against these to 0.005 and the frequencies against the print to 0.01.  The margin at
V_ = 6 (`sw.margin(V=6.0)`): {margin}.

![root locus](figures/modes_root_locus.png)

The Von Schlippe trailing wheel (e = 0, k = 0.1): its shimmy mode restabilises at
V = {crit_vs[0]['V']:.3f}, the straight-tangent approximation's at V = {crit_st[0]['V']:.3f}.

![Von Schlippe modes](figures/modes_von_schlippe.png)

What the tests compare against: the roots of the characteristic polynomial at every speed (`numpy.roots`,
1e-9 relative) and the eigenvalues of the state matrix realised from the equations of motion (the shapes are
its eigenvectors to 1e-8); for delay models the Newton roots of the quasi-polynomial from a grid of starts
(`rightmost_roots`, 1e-8); the critical speeds of the Hurwitz scan `ss.critical_speed`; for an SI set the
operating point of `shimmy_sym.dimensional.operating_point`.  A constructed case with two eigenvalues that
pass close on a coarse grid shows the shapes deciding where the eigenvalues alone swap the modes.

`make bench` (`benchmarks/bench_modes.py`) times `ss.modes` on 1000 speeds against a plain loop of
`state_space` + `numpy.linalg.eig` + greedy sorting.

## The system: `ss.sketch`

```python
import shimmy_sym as ss

ax = ss.sketch(ss.model("yaw_lateral"), e=0.5, beta=0.2, c_y=2, k=0.25, kappa=1)   # one unit = a_o
```

The top view of Figs 6.1 and 6.5 to scale: steering axis A, wheel, contact patch 2a centred at the contact
centre C a caster e behind A, the side force a trail t behind C, the relaxation length σ ahead of the leading
edge (the straight tangent), the c.g. distance f, springs and dampers (c_ψ, k, c_y, k_y) and the gyroscopic
coupling (β (6.35), C_gyr (6.24)), each with its value and unit.  The dimension lines carry
`gid="dim:<role>"`; `tests/test_sketch.py` reads the drawn lengths back and compares them with the
parameters.  A user model declares which of its parameters play which part: `ss.sketch(m,
geometry={{"e": "caster", "a": "a"}})`; without it, `ss.sketch` says so.

![sketch of the yaw-lateral system](figures/sketch_yaw_lateral.png)

From a parameter file, in metres (`examples/caster_wheel.toml`):

![sketch of the caster wheel](figures/sketch_caster_wheel.png)

## The motion: `ss.animate`

```python
import numpy as np
import shimmy_sym as ss

sw = ss.modes(ss.model("yaw_lateral"), V=np.linspace(0.2, 30, 600), e=0.5, beta=0.2, c_y=2, k=0.25, kappa=1)
res = ss.animate(sw, "yaw_mode.gif", V=3.0, mode="yaw (shimmy)", frames=61, cycles=3)
res.motion.growth                                # Re of the time root: the amplitude grows as e^(Re λ t)
```

A mode of a `ModalSweep` at one speed (the states are Re(φ e^(λt)): the motion grows or decays with Re λ, the
caption gives e^(Re λ t)) or a trajectory of `ss.simulate` (limit cycle, stick-slip, beats; drawn as
simulated).  The picture travels with the steering axis: yaw ψ, lateral y, the deflected contact line (v_1)
and the path of the contact centre on the road.  GIF through Pillow, MP4 when ffmpeg is on the PATH; at most
600 frames and 1600 pixels a side.  The yaw mode at V_ = 3 grows by e^(Re λ T) = {np.exp(growth * period):.3f}
per period T = {period:.3f} (Re λ = {growth:.4f}); frames {", ".join(str(p) for p in picks)} of
[the animation](figures/yaw_mode.gif):

![frame strip](figures/yaw_mode_strip.png)

## The report: `ss.report`, `shimmy report`

```python
import shimmy_sym as ss

facts = ss.report("examples/caster_wheel.toml", "report.html", nonlinear={{"alpha_sl": 0.1}}, progress=False)
```

One self-contained HTML file (images embedded, nothing fetched when viewed; `-o report.pdf` through pdflatex
where it exists: the same sections, tables as tables, the derived conditions as formulas): the parameter table with units and the file line each value came from (the model's book
default for what the file leaves out), the sketch, the stability chart around the operating point, the modes
with the critical speeds and the margin at the operating speed, soft or hard onset at each critical speed
where a non-linear element is given, the derived stability conditions with their values there, and the
versions.  [The report of examples/caster_wheel.toml](caster_wheel_report.html): the shimmy mode's damping
ratio crosses zero at {", ".join(f"{v:.4g}" for v in rc) or "no speed of the range"} km/h; at the operating
point {m}.
With the tyre characteristic alpha_sl = 0.1 the onset there is {onset[0][2] if onset else "not assessed"}.

## Command line

```sh
shimmy modes yaw_lateral --V 0.2:30:600 --set e=0.5 beta=0.2 c_y=2 k=0.25 kappa=1 --at 6
shimmy modes yaw_lateral --V 0.2:30:600 --set e=0.5 beta=0.2 c_y=2 k=0.25 kappa=1 -o modes.png
shimmy modes trailing_wheel --params examples/caster_wheel.toml --V 5:200:400 -o modes.csv
shimmy sketch trailing_wheel --params examples/caster_wheel.toml -o sketch.png
shimmy animate yaw_lateral --V 0.2:30:300 --set e=0.5 beta=0.2 c_y=2 k=0.25 kappa=1 --at 3 --mode 0 --frames 24 -o yaw.gif
shimmy report examples/caster_wheel.toml -o report.html --quiet
```

`shimmy modes` prints a table (or writes an image, `.csv` one row per speed and mode, `.nc` the Dataset with
complex variables split into `_re`/`_im`); with `--params` the speeds `--V` are in `--speed-unit` (km/h by
default).
"""
    path.write_text(text, encoding="utf-8")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("docs"))
    main(parser.parse_args().out)
