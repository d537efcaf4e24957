"""make bench: symbolic cost of the nested Hurwitz minors vs order, and the generated 7th-order evaluator.

1. Generic minors H_1..H_n in a_0..a_n for n = 3 ... 10: fraction-free (Bareiss) elimination over ZZ[a_i]
   (what the pipeline uses) against sympy's Berkowitz determinants (the previous method; n <= 8, larger
   takes minutes), in the same run, with the term count of H_{n-1}.
2. The seventh-order landing gear (examples/landing_gear.py) at 1e6 random points: generated compiled
   minors (nested) against nested numpy (lambdified coefficients, then the generic minors in the a_i).
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np
import sympy as sp

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "examples"))

from shimmy_sym.symbolic.pipeline import coefficient_symbols, generic_hurwitz_minors, hurwitz_matrix  # noqa: E402


def berkowitz(n):
    a = coefficient_symbols(n)
    H = hurwitz_matrix(a)
    return [sp.expand(H[:k, :k].det(method="berkowitz")) for k in range(1, n + 1)]


def main():
    print("Generic Hurwitz minors vs order (nested form: minors in a_i, computed once per order)")
    print(f"  {'n':>3}{'Bareiss [s]':>13}{'Berkowitz [s]':>15}{'ratio':>8}{'terms H_(n-1)':>15}")
    for n in range(3, 11):
        t = time.perf_counter()
        minors = generic_hurwitz_minors.__wrapped__(n)
        tb = time.perf_counter() - t
        if n <= 8:
            t = time.perf_counter()
            berkowitz(n)
            tk = time.perf_counter() - t
            extra = f"{tk:15.3f}{tk / tb:8.1f}"
        else:
            extra = f"{'(skipped)':>15}{'':>8}"
        print(f"  {n:>3}{tb:13.3f}{extra}{len(sp.Add.make_args(minors[n - 2])):>15}")

    from landing_gear import landing_gear
    from shimmy_sym.symbolic.define import build
    from shimmy_sym.symbolic.pipeline import derive_definition
    defn = landing_gear()
    m = build(defn)
    d = derive_definition(defn)
    names = list(m.parameter_specs)
    rng = np.random.default_rng(0)
    N = 1_000_000
    cols = {n: np.full(N, s.default if s.default is not None else 50.0) for n, s in m.parameter_specs.items()}
    cols["V"] = rng.uniform(5, 100, N)
    cols["e"] = rng.uniform(-0.3, 0.5, N)
    cols["c_psi"] = rng.uniform(1e4, 1e6, N)
    m.hurwitz(**{k: v[:10] for k, v in cols.items()})  # compile / load
    t = time.perf_counter()
    H = m.hurwitz(**cols)
    t_gen = time.perf_counter() - t
    syms = [d.definition.symbols[n] for n in names]
    coef_fn = sp.lambdify(syms, d.coefficients, "numpy")
    a = coefficient_symbols(7)
    minor_fn = sp.lambdify(a, list(generic_hurwitz_minors(7)), "numpy")
    t = time.perf_counter()
    c = [np.broadcast_to(x, (N,)) for x in coef_fn(*(cols[n] for n in names))]
    Hn = np.stack(minor_fn(*c), axis=-1)
    t_np = time.perf_counter() - t
    err = float(np.median(np.abs(H[:, -2] - Hn[:, -2]) / np.abs(Hn[:, -2])))
    print("\nSeventh-order landing gear, H_1..H_7 at 1e6 points")
    print(f"  generated, compiled (nested)   {t_gen * 1e3:9.1f} ms")
    print(f"  nested numpy (baseline)        {t_np * 1e3:9.1f} ms   ratio {t_np / t_gen:.1f}x")
    print(f"  median relative difference of H_6: {err:.1e}")


if __name__ == "__main__":
    main()
