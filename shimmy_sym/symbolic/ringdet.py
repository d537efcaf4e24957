"""Determinants of sparse symbolic matrices in a polynomial ring: Laplace expansion with memoised minors.

Division-free and exact.  Used for the characteristic determinants of the models (mostly algebraic rows with two
or three entries: sympy's Berkowitz on expressions, or Bareiss' exact multivariate divisions, cost far more)
and for the generic Hurwitz minors H_1..H_n in a_0..a_n (a banded matrix whose leading minors share their
sub-minors).
"""
from __future__ import annotations

import sympy as sp

__all__ = ["sparse_det", "leading_principal_minors", "polynomial_det"]


def _expansion(rows, ring):
    """``D(i, cols)``: the determinant of rows ``i .. i + len(cols) - 1`` over the columns ``cols`` (a sorted
    tuple), expanded along row i, memoised on ``(i, cols)``."""
    memo = {}

    def D(i, cols):
        if not cols:
            return ring.one
        key = (i, cols)
        hit = memo.get(key)
        if hit is not None:
            return hit
        total = ring.zero
        row = rows[i]
        for pos, c in enumerate(cols):
            x = row[c]
            if x:
                sub = D(i + 1, cols[:pos] + cols[pos + 1:])
                if sub:
                    total = total + x * sub if pos % 2 == 0 else total - x * sub
        memo[key] = total
        return total

    return D


def sparse_det(rows, ring):
    """Determinant of a square matrix of ring elements.

    Rows are expanded sparsest first (a row permutation changes only the sign), and each minor is identified
    by its row and its set of remaining columns, so at most ``n 2^n`` minors are formed, far fewer for sparse
    rows.

    Parameters
    ----------
    rows : list of list
        The matrix, elements of ``ring``.
    ring : sympy polynomial ring (``sp.QQ[...]`` or ``sp.ring(...)[0]``)
    """
    n = len(rows)
    order = sorted(range(n), key=lambda i: sum(1 for x in rows[i] if x))
    sign = 1                                  # parity of the row permutation
    perm = list(order)
    for i in range(n):
        while perm[i] != i:
            j = perm[i]
            perm[i], perm[j] = perm[j], perm[i]
            sign = -sign
    det = _expansion([rows[i] for i in order], ring)(0, tuple(range(n)))
    return det if sign > 0 else -det


def leading_principal_minors(rows, ring):
    """``[det M[:k, :k] for k = 1..n]``: one memoised expansion shares the sub-minors of all of them.

    Parameters
    ----------
    rows : list of list
        The matrix, elements of ``ring``.
    ring : sympy polynomial ring
    """
    D = _expansion(rows, ring)
    return [D(0, tuple(range(k))) for k in range(1, len(rows) + 1)]


def polynomial_det(M: sp.Matrix):
    """``det M`` of a matrix with polynomial entries (in any symbols) as an expanded expression, or None when
    an entry is not a polynomial with rational coefficients (the caller then takes sympy's route).

    Parameters
    ----------
    M : sympy.Matrix
        Square.
    """
    entries = [sp.expand(x) for x in M]
    gens = sorted(set().union(*(x.free_symbols for x in entries)), key=str)
    if not gens:
        return None
    ring = sp.QQ[tuple(gens)]
    try:
        rows = [[ring.from_sympy(entries[i * M.cols + j]) for j in range(M.cols)] for i in range(M.rows)]
    except (sp.polys.polyerrors.CoercionFailed, ValueError, TypeError):
        return None
    return ring.to_sympy(sparse_det(rows, ring))
