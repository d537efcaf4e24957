"""Numeric helpers for the checks: crossings of the imaginary axis along one parameter, mode shapes."""
from __future__ import annotations

import numpy as np
import sympy as sp
from scipy.optimize import brentq

from shimmy_sym.symbolic.models import definition, s_time
from shimmy_sym.symbolic.pipeline import laplace_matrix


def rightmost(coeffs):
    r = np.roots(np.asarray(coeffs, dtype=float))
    return r[np.argmax(r.real)]


def crossings(coeff_fn, lo, hi, n=4000, tol=1e-12):
    """Parameter values in [lo, hi] where the rightmost root crosses the imaginary axis."""
    xs = np.linspace(lo, hi, n)
    g = np.array([rightmost(coeff_fn(x)).real for x in xs])
    out = []
    for i in np.nonzero(np.sign(g[:-1]) * np.sign(g[1:]) < 0)[0]:
        x0 = brentq(lambda x: rightmost(coeff_fn(x)).real, xs[i], xs[i + 1], xtol=tol)
        out.append((x0, abs(rightmost(coeff_fn(x0)).imag)))
    return out


def numeric_coefficients(coefficients, symbols, fixed: dict, free: str):
    """Callable free-value -> coefficient array, from sympy coefficients and fixed values by name."""
    subs = {s: fixed[s.name] for s in symbols if s.name in fixed}
    exprs = [sp.sympify(c).xreplace(subs) for c in coefficients]
    free_sym = [s for s in symbols if s.name == free][0]
    f = sp.lambdify(free_sym, exprs, "numpy")
    return lambda x: np.array(f(x), dtype=float)


def mode_ratio(name, params: dict, root, tyre=None, numerator="ybar", denominator="psi"):
    """Complex amplitude ratio numerator/denominator of the eigenvector at ``root`` (non-dimensional).

    Uses the Laplace matrix of the model's own equations with the reference
    quantities set to one (they cancel from the non-dimensional result).
    """
    defn = definition(name, tyre)
    M, _ = laplace_matrix(defn.equations, defn.unknowns, s=s_time)
    ones = {r: 1 for r in defn.references}
    Mn = M.xreplace(defn.nondimensional).subs(s_time, defn.laplace_substitution).xreplace(ones)
    Mn = Mn.xreplace({defn.symbols[k]: v for k, v in params.items()})
    var = defn.variable
    A = np.array(sp.lambdify(var, Mn, "numpy")(complex(root)), dtype=complex)
    _, _, vh = np.linalg.svd(A)
    x = vh[-1].conj()
    names = [str(u.func) for u in defn.unknowns]
    return x[names.index(numerator)] / x[names.index(denominator)]
