"""Spectral discretisation of a retarded quasi-polynomial: the infinitesimal-generator (IG) method.

A delay model (:class:`~shimmy_sym.numeric.delay.DelayModel`) has the entire characteristic function
``F(p) = Q(p) / p^m``, ``Q = sum_jk c_jk p^k E^j``, ``E = e^{-tau p}`` (``tau = 2a``, one contact length).
``Q`` itself has an m-fold zero at p = 0 that is not a root of the model (the exact string's patch
integrals brought ``1/p`` and ``1/p^2``, cleared by ``p^m``).  Here that factor is removed exactly, not
numerically: with ``n = m - k`` and the Taylor remainder

    p^{-n} (e^{-s p} - sum_{r<n} (-s p)^r / r!) = (-1)^n int_0^s (s - theta)^{n-1}/(n-1)! e^{-p theta} dtheta,

every term ``c_jk p^{k-m} E^j`` with ``k < m`` becomes a distributed delay with a polynomial kernel on
``[0, j tau]`` (the contact length: the patch integral again), and the Taylor parts add up to a Laurent
polynomial in ``1/p`` that vanishes identically - that is what ``Q`` having an m-fold zero means, and
:func:`characteristic_dde` checks it.  So

    F(p) = sum_{j, k'} b_jk' p^k' e^{-j tau p} + int_0^{J tau} w(theta) e^{-p theta} dtheta,   b_jk' = c_{j,k'+m},

the characteristic function of a scalar retarded DDE of order ``d = K - m`` with discrete delays
``j tau`` and one distributed delay.  Written as a first-order system in ``X = (x, x', ..., x^{(d-1)})``,
its solution operator has the infinitesimal generator ``A phi = phi'`` on ``C([-J tau, 0], R^d)`` with
the domain condition ``phi'(0) = A_0 phi(0) + sum_j A_j phi(-j tau) + int G(theta) phi(-theta)``.

:func:`generator_matrix` collocates it (Breda, Maset, Vermiglio, SIAM J. Sci. Comput. 27 (2005) 482):
``phi`` is the polynomial through its values at the ``N + 1`` Chebyshev extremal nodes of
``[-J tau, 0]``; the rows of the nodes ``theta_i < 0`` are the Chebyshev differentiation matrix, the row
of ``theta_0 = 0`` is the domain condition with the delayed values by barycentric interpolation and the
kernel integral by Gauss-Legendre quadrature on each contact length ``[(j-1) tau, j tau]`` (exact for the
polynomial kernel times the interpolant).  The ``d (N + 1)`` eigenvalues of that matrix converge
spectrally (geometrically in N) to the rightmost characteristic roots; how many are accurate grows with
N.  :func:`nodes_for` picks N from the root bound of :func:`root_bound` (no root with ``Re p >= re_min``
has ``|p|`` above it), so that every root in that region is resolved.

Everything is batched over parameter points (stacked matrices; ``numpy.linalg.eigvals`` on a stack).
Sympy-free.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["MAX_NODES", "SpectralApproximation", "DelayStateSpace", "characteristic_dde", "root_bound", "nodes_for", "chebyshev_nodes", "generator_matrix",
           "spectral_eigenvalues"]

#: most Chebyshev nodes of one discretisation (the matrix has order d (N + 1); the work per point O(N^3))
MAX_NODES = 400
#: fewest nodes
MIN_NODES = 8


@dataclass
class SpectralApproximation:
    """The spectral discretisation of a delay model at one parameter point (:meth:`DelayModel.spectral`).

    Attributes
    ----------
    matrix : ndarray (n, n)
        Collocated generator (path derivatives), ``n = d (n_nodes + 1)``.
    n_nodes : int
        Chebyshev collocation degree N.
    eigenvalues : ndarray (n,)
        All eigenvalues of ``matrix`` (the rightmost ones approximate roots; the far ones are artefacts).
    roots : ndarray
        Newton-refined characteristic roots with ``Re p > re_min``, ``Im p >= 0``, decreasing real part.
    approximations : ndarray
        The eigenvalue each root was refined from.
    error : float
        Largest ``|approximation - root| / max(1, |root|)``: the discretisation error at these roots.
    root_bound : float
        No root with ``Re p >= re_min`` lies outside ``|p| <= root_bound``.
    re_min : float
    delay : float
        Length of the delay interval ``J 2a``.
    """

    matrix: np.ndarray
    n_nodes: int
    eigenvalues: np.ndarray
    roots: np.ndarray
    approximations: np.ndarray
    error: float
    root_bound: float
    re_min: float
    delay: float

    @property
    def order(self) -> int:
        """Order of the finite-dimensional approximation (rows of :attr:`matrix`)."""
        return int(self.matrix.shape[0])

    def plot(self, ax=None):
        """Matrix eigenvalues (dots) and refined roots (circles) in the complex p plane; returns the axes.

        Parameters
        ----------
        ax : matplotlib Axes, optional
        """
        import matplotlib.pyplot as plt
        if ax is None:
            _, ax = plt.subplots()
        ev = self.eigenvalues[np.abs(self.eigenvalues) <= 2 * self.root_bound]
        ax.plot(ev.real, ev.imag, ".", color="0.6", label=f"matrix eigenvalues (N = {self.n_nodes})")
        r = np.concatenate([self.roots, self.roots.conj()])
        ax.plot(r.real, r.imag, "o", mfc="none", color="C3", label="refined roots")
        ax.axvline(0.0, color="k", lw=0.6)
        ax.set_xlabel("Re p")
        ax.set_ylabel("Im p")
        ax.legend(loc="best")
        return ax


@dataclass
class DelayStateSpace:
    """Finite-dimensional approximation ``x' = A x`` of a delay model (:meth:`DelayModel.state_space`).

    Attributes
    ----------
    A : ndarray (order, order)
    order : int
        ``d (n_nodes + 1)``.
    n_nodes : int
    roots : ndarray
        Refined rightmost roots (in the time variable ``s_ = V p`` if :attr:`time`).
    error : float
        Relative distance of the matrix's eigenvalues from :attr:`roots` (the error estimate).
    time : bool
    characteristic_order : int
        d: leading degree of the characteristic function.
    """

    A: np.ndarray
    order: int
    n_nodes: int
    roots: np.ndarray
    error: float
    time: bool
    characteristic_order: int

    def __repr__(self):
        return (f"<DelayStateSpace order {self.order} (N = {self.n_nodes} nodes x {self.characteristic_order}), "
                f"{len(self.roots)} rightmost roots, error {self.error:.1e}>")


def characteristic_dde(c, tau, p_power):
    """The scalar DDE whose characteristic function is ``F = Q / p^m``: ``(b, kernel)``.

    Parameters
    ----------
    c : ndarray, shape (N, J+1, K+1)
        Quasi-polynomial coefficients ``c_jk`` (``Q = sum c_jk p^k e^{-j tau p}``).
    tau : ndarray, shape (N,)
        The unit delay (``2a``).
    p_power : int
        m: ``Q`` has an m-fold zero at 0 that is removed.

    Returns
    -------
    b : ndarray, shape (N, J+1, d+1)
        ``b_jk = c_{j, k+m}``: discrete-delay terms ``b_jk x^(k)(s - j tau)``; ``b[:, 0, d]`` leads.
    kernel : ndarray, shape (N, J, m)
        Distributed-delay kernel on ``[0, J tau]``: on ``theta < j tau`` the term
        ``sum_n kernel[:, j-1, n-1] (j tau - theta)^(n-1)/(n-1)!`` (``n = m - k``) of ``w(theta)``.

    Raises
    ------
    ValueError
        The Laurent terms in ``1/p`` do not cancel: ``Q`` has no m-fold zero at 0.
    """
    c = np.asarray(c, dtype=float)
    tau = np.asarray(tau, dtype=float)
    m = int(p_power)
    N, J1, K1 = c.shape
    b = c[:, :, m:].copy()
    kernel = np.zeros((N, J1 - 1, m))
    if m:
        # Laurent coefficient of p^{-q} (q = 1..m): sum_{j,k<m} c_jk (-j tau)^r / r!, r = m - k - q >= 0
        scale = np.abs(c).sum(axis=(1, 2)) * np.maximum(1.0, (J1 - 1) * tau) ** m
        for q in range(1, m + 1):
            lau = np.zeros(N)
            for j in range(J1):
                for k in range(m - q + 1):
                    r = m - k - q
                    lau += c[:, j, k] * (-j * tau) ** r / math.factorial(r)
            if np.any(np.abs(lau) > 1e-9 * scale):
                i = int(np.argmax(np.abs(lau) / scale))
                raise ValueError(f"the quasi-polynomial has no {m}-fold zero at p = 0 (Laurent coefficient of "
                                 f"p^-{q} is {lau[i]:.3g}): p_power = {m} does not match its coefficients")
        for j in range(1, J1):
            for k in range(m):
                n = m - k
                kernel[:, j - 1, n - 1] += c[:, j, k] * (-1.0) ** n
    return b, kernel


def root_bound(b, kernel, tau, re_min=0.0):
    """R such that no characteristic root with ``Re p >= re_min`` has ``|p| > R``, per point (N,).

    With ``|e^{-j tau p}| <= e^{-j tau re_min}`` there, the leading term ``|b_0d| |p|^d`` exceeds the sum of
    all others as soon as each of the ``T`` lower powers is below ``1/(2T)`` of it.

    Parameters
    ----------
    b, kernel : ndarray
        From :func:`characteristic_dde`.
    tau : ndarray, shape (N,)
    re_min : float
        Left edge of the region (<= 0 typically).
    """
    tau = np.asarray(tau, dtype=float)
    N, J1, d1 = b.shape
    d = d1 - 1
    grow = np.exp(np.maximum(0.0, -re_min) * tau[:, None] * np.arange(J1)[None, :])      # (N, J1)
    C = np.einsum("njk,nj->nk", np.abs(b[:, :, :d]), grow)                                # (N, d)
    if kernel.shape[1] and kernel.shape[2]:
        # int_0^{j tau} |(j tau - theta)^(n-1)/(n-1)!| e^{|re_min| theta} dtheta <= (j tau)^n / n! e^{|re_min| j tau}
        jt = tau[:, None] * np.arange(1, J1)[None, :]
        n = np.arange(1, kernel.shape[2] + 1)
        fact = np.array([math.factorial(int(q)) for q in n], dtype=float)
        W = (np.abs(kernel) * jt[:, :, None] ** n[None, None, :] / fact * grow[:, 1:, None]).sum(axis=(1, 2))
        C[:, 0] += W
    lead = np.abs(b[:, 0, d])
    T = np.maximum(1, (C > 0).sum(axis=1))
    with np.errstate(divide="ignore"):
        R = np.where(C > 0, (2.0 * T[:, None] * C / lead[:, None]) ** (1.0 / (d - np.arange(d)))[None, :], 0.0)
    return np.maximum(R.max(axis=1), 1e-3)


def nodes_for(R, L, digits=1.0):
    """Chebyshev nodes that resolve ``e^{p theta}``, ``|p| <= R``, on an interval of length L: int.

    The Chebyshev coefficients of ``e^{i w theta}`` on a length-L interval fall off beyond the degree
    ``w L / 2`` (Bessel functions ``J_n(w L/2)``); 1.25 times that plus 12 gives several digits at the
    edge of the disc, more inside it.

    Parameters
    ----------
    R : float
        Root bound (:func:`root_bound`).
    L : float
        Delay interval length ``J tau``.
    digits : float
        Scale factor of the margin (1 default).
    """
    n = int(math.ceil(1.25 * R * L / 2.0 + 12.0 * digits))
    return max(MIN_NODES, n)


def chebyshev_nodes(n_nodes: int, L):
    """Chebyshev extremal nodes ``theta_i = -(L/2)(1 - cos(i pi/N))`` of ``[-L, 0]`` (``theta_0 = 0``), shape (..., N+1).

    Parameters
    ----------
    n_nodes : int
        N.
    L : float or ndarray
        Interval length(s).
    """
    x = np.cos(np.pi * np.arange(n_nodes + 1) / n_nodes)
    return (np.asarray(L, dtype=float)[..., None] / 2.0) * (x - 1.0)


def _cheb_diff(n):
    """Chebyshev differentiation matrix on the extremal nodes of [-1, 1] (Trefethen, Spectral Methods in MATLAB)."""
    x = np.cos(np.pi * np.arange(n + 1) / n)
    cw = np.ones(n + 1)
    cw[0] = cw[-1] = 2.0
    cw = cw * (-1.0) ** np.arange(n + 1)
    X = x[:, None] - x[None, :]
    D = np.outer(cw, 1.0 / cw) / (X + np.eye(n + 1))
    return D - np.diag(D.sum(axis=1)), x


def _bary_weights(n):
    w = (-1.0) ** np.arange(n + 1)
    w[0] *= 0.5
    w[-1] *= 0.5
    return w


def _lagrange_rows(x_nodes, w, xe):
    """Values of the Lagrange basis polynomials at points xe (..., q): (..., q, n+1) (barycentric)."""
    diff = xe[..., None] - x_nodes
    exact = np.isclose(diff, 0.0, atol=1e-14)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = w / diff
        out = t / t.sum(axis=-1, keepdims=True)
    hit = exact.any(axis=-1)
    if np.any(hit):
        out = np.where(hit[..., None], exact.astype(float), out)
    return out


def generator_matrix(b, kernel, tau, n_nodes: int):
    """The collocated infinitesimal generator, shape (N, d (n_nodes+1), d (n_nodes+1)).

    The state vector stacks ``X(theta_i)`` (``i = 0..n_nodes``, d components each, ``x`` first) at the
    Chebyshev nodes of :func:`chebyshev_nodes` on ``[-J tau, 0]``.

    Parameters
    ----------
    b, kernel : ndarray
        From :func:`characteristic_dde`.
    tau : ndarray, shape (N,)
    n_nodes : int
        N (collocation polynomial degree), ``MIN_NODES <= N <= MAX_NODES``.
    """
    if isinstance(n_nodes, bool) or not isinstance(n_nodes, (int, np.integer)) or not \
            MIN_NODES <= n_nodes <= MAX_NODES:
        raise ValueError(f"n_nodes must be an integer in [{MIN_NODES}, {MAX_NODES}], got {n_nodes!r}")
    tau = np.asarray(tau, dtype=float)
    Np, J1, d1 = b.shape
    d, J, n = d1 - 1, J1 - 1, int(n_nodes)
    L = max(J, 1) * tau                                   # an undelayed model still gets an interval
    D, x = _cheb_diff(n)
    w = _bary_weights(n)
    size = d * (n + 1)
    M = np.zeros((Np, size, size))
    # rows of theta_i < 0: d/dtheta = (2/L) d/dx on every component
    Dt = (2.0 / L)[:, None, None] * D[None, 1:, :]        # (Np, n, n+1)
    for r in range(d):
        M[:, d + r::d, r::d] = Dt
    # row of theta = 0: companion form, x^(d) from the DDE
    lead = b[:, 0, d]
    M[:, np.arange(d - 1), np.arange(1, d)] = 1.0         # X_r' = X_{r+1} at theta = 0
    last = d - 1
    M[:, last, 0:d] += -b[:, 0, :d] / lead[:, None]
    for j in range(1, J1):
        if not np.any(b[:, j, :d]):
            continue
        xe = np.full(Np, 2.0 * j / max(J, 1) - 1.0)[:, None] * -1.0    # theta = -j tau -> x = 1 - 2 j / J
        ell = _lagrange_rows(x, w, xe)[:, 0, :]           # (Np, n+1)
        coef = -b[:, j, :d] / lead[:, None]               # (Np, d)
        M[:, last, :] += (ell[:, :, None] * coef[:, None, :]).reshape(Np, size)
    if kernel.shape[1] and kernel.shape[2]:
        m = kernel.shape[2]
        ng = (n + m) // 2 + 2                              # exact for degree n + m - 1 per contact length
        gx, gw = np.polynomial.legendre.leggauss(ng)
        fact = np.array([math.factorial(q) for q in range(m)], dtype=float)
        acc = np.zeros((Np, n + 1))
        for seg in range(1, J1):                          # theta in [(seg-1) tau, seg tau]
            th = (seg - 0.5 + 0.5 * gx)[None, :] * tau[:, None]          # (Np, ng)
            wq = 0.5 * gw[None, :] * tau[:, None]
            wt = np.zeros_like(th)
            for j in range(seg, J1):                      # kernels of the delays j tau >= seg tau
                s = j * tau[:, None] - th                 # >= 0 on this segment
                for q in range(m):                        # (j tau - theta)^q / q!, q = n - 1
                    wt += kernel[:, j - 1, q][:, None] * s ** q / fact[q]
            xe = 1.0 - 2.0 * th / L[:, None]              # theta' = -theta mapped to x = 1 + 2 theta'/L
            ell = _lagrange_rows(x, w, xe)                # (Np, ng, n+1)
            acc += np.einsum("nq,nq,nql->nl", wq, wt, ell)
        M[:, last, 0::d] += -acc / lead[:, None]
    return M


def spectral_eigenvalues(c, tau, p_power, n_nodes=None, re_min=0.0):
    """Eigenvalues of the collocated generator for a batch of points, and the node count used.

    Parameters
    ----------
    c : ndarray, shape (N, J+1, K+1)
    tau : ndarray, shape (N,)
    p_power : int
    n_nodes : int, optional
        Collocation degree; default from :func:`nodes_for` with the largest root bound of the batch.
    re_min : float
        Region of interest ``Re p >= re_min`` for the default node count.

    Returns
    -------
    (eigenvalues (N, d (n_nodes+1)) complex, n_nodes int, R (N,))
    """
    b, kernel = characteristic_dde(c, tau, p_power)
    R = root_bound(b, kernel, tau, re_min)
    J = max(b.shape[1] - 1, 1)
    if n_nodes is None:
        need = nodes_for(float(np.max(R * tau)), float(J))
        if need > MAX_NODES:
            i = int(np.argmax(R * tau))
            raise ValueError(f"the root bound |p| <= {R[i]:.4g} with the delay {J * tau[i]:.4g} needs {need} "
                             f"Chebyshev nodes (more than MAX_NODES = {MAX_NODES}); allowed range: "
                             f"R * delay <= {2 * (MAX_NODES - 12) / 1.25:.0f} (a lower speed V or a longer "
                             "contact length a shortens the wavelengths)")
        n_nodes = need
    M = generator_matrix(b, kernel, tau, n_nodes)
    return np.linalg.eigvals(M), int(n_nodes), R
