"""make bench: Hurwitz minors of yaw_lateral at 1e6 random points, and the costs of derive and import.

Compares, in one run: the generated compiled path (casadi C code, zero-copy buffer),
the casadi VM path, nested numpy lambdify (coefficients first, then minors in the a_i)
and expanded sympy lambdify (minors multiplied out in the parameters).
Prints ratios against the nested-numpy baseline measured in the same run.
"""
from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import sympy as sp

ROOT = Path(__file__).resolve().parent.parent
N = 1_000_000
N_EXPANDED = 10_000  # the expanded minors (~6e4 terms) are timed on fewer points and scaled to N


def expand_minors(d, syms, **fixed):
    """H_1..H_n multiplied out in the parameters (sparse polynomial arithmetic; 1/V kept as a generator)."""
    from shimmy_sym.symbolic.pipeline import coefficient_symbols, generic_hurwitz_minors, special_case
    V = d.definition.symbols["V"]
    W = sp.Symbol("W_inv_V")
    gens = syms + [W]
    coeffs = special_case(d.coefficients, **fixed) if fixed else d.coefficients
    polys = [sp.Poly(sp.expand(c).xreplace({V**-1: W}), *gens) for c in coeffs]
    a = coefficient_symbols(d.order)
    out = []
    for h in generic_hurwitz_minors(d.order):
        acc = sp.Poly(0, *gens)
        for monomial, coef in sp.Poly(h, *a).terms():
            term = sp.Poly(coef, *gens)
            for poly, power in zip(polys, monomial):
                if power:
                    term = term * poly**power
            acc = acc + term
        out.append(acc.as_expr().xreplace({W: 1 / V}))
    return out


def best_of(fn, repeat=3):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def main():
    from shimmy_sym.numeric.loader import Evaluator
    from shimmy_sym.symbolic.pipeline import coefficient_symbols, derive, generic_hurwitz_minors

    d = derive("yaw_lateral")
    names = [p.name for p in d.definition.parameters]
    syms = [d.definition.symbols[n] for n in names]
    rng = np.random.default_rng(0)
    lo = {"V": 0.1, "sigma": 0.5, "m": 0.1}
    cols = [np.ascontiguousarray(rng.uniform(lo.get(n, 0.0), 3.0, N)) for n in names]

    a = coefficient_symbols(d.order)
    coeff_fn = sp.lambdify(syms, d.coefficients, "numpy")
    minor_fn = sp.lambdify(a, list(generic_hurwitz_minors(d.order)), "numpy")

    def nested():
        c = [np.broadcast_to(x, (N,)) for x in coeff_fn(*cols)]
        return minor_fn(*c)

    expanded_minors = expand_minors(d, syms)
    n_terms = [len(sp.Add.make_args(h)) for h in expanded_minors]
    n_nested = [len(sp.Add.make_args(h)) for h in generic_hurwitz_minors(d.order)]
    book = expand_minors(d, syms, f=0, k_y=0)  # the (6.42) configuration
    n_terms_book = [len(sp.Add.make_args(h)) for h in book]
    sys.setrecursionlimit(100_000)  # the expanded H5 is one huge sum
    expanded_fns = [sp.lambdify(syms, h, "numpy") for h in expanded_minors]
    sub = [c[:N_EXPANDED] for c in cols]

    def expanded():
        return [f(*sub) for f in expanded_fns]

    with tempfile.TemporaryDirectory() as cache:
        os.environ["SHIMMY_SYM_CACHE"] = cache
        compiled = Evaluator("yaw_lateral", compiled=None)
        vm = Evaluator("yaw_lateral", compiled=False)
        compiled(cols)  # warm
        t_comp = best_of(lambda: compiled(cols))
        t_vm = best_of(lambda: vm(cols), repeat=1)
    t_nested = best_of(nested)
    t_exp = best_of(expanded, repeat=1) * (N / N_EXPANDED)

    # accuracy cross-check of the paths (same numbers)
    H_c = compiled(cols)[1]
    H_n = np.array([np.broadcast_to(h, (N,)) for h in nested()]).T
    rel = np.max(np.abs(H_c - H_n) / np.maximum(1.0, np.abs(H_n)))

    print(f"Hurwitz minors H1..H5 of yaw_lateral at {N:.0e} random points (best of 3 where repeated)")
    print(f"  terms of H4: nested in a_i {n_nested[3]}, expanded in all 14 parameters {n_terms[3]} "
          f"({n_terms[3] / n_nested[3]:.0f}x); with f = k_y = 0 (6.42) {n_terms_book[3]}; H5 expanded {n_terms[4]}")
    print(f"  compiled C (zero-copy) : {t_comp * 1e3:8.1f} ms  ({'compiled' if compiled.compiled else 'NO COMPILER: VM'})")
    print(f"  casadi VM              : {t_vm * 1e3:8.1f} ms")
    print(f"  nested numpy lambdify  : {t_nested * 1e3:8.1f} ms  (baseline)")
    print(f"  expanded lambdify      : {t_exp * 1e3:8.1f} ms  (timed on {N_EXPANDED} points, scaled)")
    print(f"  ratios: nested/compiled = {t_nested / t_comp:.1f}x (target >= 3), "
          f"expanded/compiled = {t_exp / t_comp:.0f}x (target >= 100), "
          f"VM/nested = {t_vm / t_nested:.2f}x (target <= 2)")
    print(f"  max relative difference compiled vs nested numpy: {rel:.1e}")

    code = "import time; t0 = time.perf_counter(); import shimmy_sym as ss; ss.model('yaw_lateral')._columns({'V': 1.0}); " \
           "import sys; print(time.perf_counter() - t0, 'sympy' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT).stdout.split()
    print(f"import shimmy_sym + model(): {float(out[0]) * 1e3:.0f} ms (target <= 500 ms), sympy imported: {out[1]}")
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-m", "derivations.run_all", "--out", tmp], cwd=ROOT, check=True,
                       capture_output=True)
        print(f"make derive from scratch: {time.perf_counter() - t0:.1f} s (target <= 60 s on 2 cores)")


if __name__ == "__main__":
    main()
