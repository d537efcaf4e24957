"""Probability of shimmy of the caster wheel of examples/caster_wheel.toml under manufacturing and service tolerances.

The configuration (SI, with units) is the Example after Fig. 6.4; the tolerances are

* tyre cornering stiffness C_Falpha: +-15 % (uniform),
* pneumatic trail t: wear takes it down to 80 % of new (uniform 80-100 %),
* steer damper k: ageing takes it down to 50 % of new (uniform 50-100 %),
* yaw inertia I (mass): normal, standard deviation 5 % (+-10 % at two sigma).

Every draw is converted to the model's non-dimensional groups (6.10) with
:meth:`shimmy_sym.units.Parameters.nondimensional` (the non-dimensional speed depends on I and C_Falpha, so the
speed axis stays physical).  Run ``python examples/shimmy_probability.py --out docs`` (writes
``shimmy_probability.png`` there and prints the numbers quoted in docs/sweeps.md).
"""
from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from scipy import stats

import shimmy_sym as ss
from shimmy_sym.outputs import atomic_output, check_output_path

HERE = Path(__file__).resolve().parent


def study(n: int = 4000, n_sobol: int = 1024, seed: int = 17, speeds_kmh=None):
    """The probability Dataset of the caster wheel (speeds in km/h)."""
    header, P = ss.load_parameters(HERE / "caster_wheel.toml")
    m = ss.model(header["model"], tyre=header.get("tyre"))
    v = P.values
    distributions = {
        "C_Falpha": stats.uniform(0.85 * v["C_Falpha"], 0.30 * v["C_Falpha"]),
        "t": stats.uniform(0.80 * v["t"], 0.20 * v["t"]),
        "k": stats.uniform(0.50 * v["k"], 0.50 * v["k"]),
        "I": stats.norm(v["I"], 0.05 * v["I"]),
    }
    speeds_kmh = np.linspace(5, 200, 40) if speeds_kmh is None else np.asarray(speeds_kmh, dtype=float)

    def transform(values):
        si = {name: val for name, val in values.items() if name != "V"}
        si["V"] = values["V"] / 3.6                                          # km/h -> m/s
        return P.nondimensional(header["model"], si)

    return ss.shimmy_probability(m, speeds_kmh, distributions, n=n, seed=seed, n_sobol=n_sobol, transform=transform)


def nominal_range(speeds_kmh):
    """Stability of the nominal configuration at the speeds (km/h)."""
    header, P = ss.load_parameters(HERE / "caster_wheel.toml")
    m = ss.model(header["model"], tyre=header.get("tyre"))
    return m.is_stable(**P.nondimensional(header["model"], {"V": np.asarray(speeds_kmh) / 3.6}))


def main(argv=None) -> int:
    """Run the study, print its numbers, plot it.

    Parameters
    ----------
    argv : list of str, optional
    """
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=None, help="folder of the figure (default: no figure)")
    parser.add_argument("-n", type=int, default=4000)
    args = parser.parse_args(argv)
    if args.out is not None:                 # checked before the work (a file there was a FileExistsError after it)
        if args.out.exists() and not args.out.is_dir():
            parser.error(f"--out {args.out}: exists and is not a folder (give the folder of the figure)")
        if args.out.is_dir():
            try:
                check_output_path(str(args.out / "shimmy_probability.png"), (".png",), "the example")
            except ValueError as exc:
                parser.error(str(exc).replace("-o ", "--out: ", 1))
    ds = study(n=args.n)
    V = ds.V.values
    nominal = nominal_range(V)
    print(f"caster wheel, {ds.attrs['n']} Monte Carlo draws, seed {ds.attrs['seed']}; 95 % Wilson intervals")
    print(f"nominal configuration stable from {V[np.argmax(nominal)]:.0f} km/h on (grid of {V.size} speeds)")
    for kmh in (20, 60, 100, 120, 140, 160, 200):
        i = int(np.argmin(np.abs(V - kmh)))
        print(f"  V = {V[i]:5.1f} km/h: P(shimmy) = {ds.probability[i]:.3f}  [{ds.lower[i]:.3f}, {ds.upper[i]:.3f}]")
    print("first-order Sobol indices (aggregated over the speeds):")
    for name in ds.attrs["ranking"].split(", "):
        print(f"  {name:9s} {float(ds.first_order_total.sel(parameter=name)):.3f}")
    if args.out is not None:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, (ax, bx) = plt.subplots(1, 2, figsize=(10, 3.8), gridspec_kw={"width_ratios": [2.2, 1]})
        ax.fill_between(V, ds.lower, ds.upper, alpha=0.3, label="95 % Wilson interval")
        ax.plot(V, ds.probability, label="P(shimmy)")
        ax.plot(V, ~nominal, "k:", label="nominal unstable (1) / stable (0)")
        ax.set_xlabel("speed V [km/h]")
        ax.set_ylabel("probability of instability")
        ax.legend(fontsize=8)
        names = ds.attrs["ranking"].split(", ")
        bx.bar(names, [float(ds.first_order_total.sel(parameter=n)) for n in names])
        bx.set_ylabel("first-order Sobol index")
        fig.tight_layout()
        args.out.mkdir(parents=True, exist_ok=True)
        with atomic_output(args.out / "shimmy_probability.png") as tmp:
            fig.savefig(tmp, format="png", dpi=200)
        print(f"wrote {args.out / 'shimmy_probability.png'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
