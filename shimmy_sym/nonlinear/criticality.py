"""Soft or hard shimmy: the criticality of a point of an oscillatory stability boundary (Sec. 6.5).

At a point of an oscillatory boundary (``H_{n-1} = 0`` with a pair ``+-i omega``) the straight-running
motion of the non-linear system either loses stability *softly* (supercritical: a small stable limit cycle
grows from the boundary on its unstable side) or *hard* (subcritical: an unstable cycle shrinks onto the
boundary from its stable side; beyond it the motion runs away to a large cycle).  The leading term of the
first-harmonic amplitude equation of the critical mode decides it.  Written in the **path domain**
(``' = d/ds``, s in a_o, as Boundary.omega_s) for the yaw amplitude ``A`` (psi_o, rad):

    dA/ds = Re lambda_s A + c A^m,

with ``lambda_s`` the critical root of the linearisation in the path domain.  Soft where ``c < 0`` for
``m > 1``; the cycle then has ``A^(m-1) = -Re lambda_s / c``.  The order ``m`` is set by the element
that acts at vanishing amplitude:

* a tyre characteristic analytic at zero (``"smooth"``): ``m = 3``, ``c`` from the first Lyapunov
  coefficient l1 by the normal-form formula (Kuznetsov, Elements of Applied Bifurcation Theory, (3.20);
  MatCont's formula), with the multilinear forms B and C from casadi derivatives of the non-linear vector
  field (the casadi expression the shooting integrates, :func:`shimmy_sym.nonlinear.periodic.ode`, for the
  trailing wheel; the generated mechanism with the tyre laws for yaw_lateral) and the eigenvectors of its
  linearisation: ``c = Re c1 / (4 |q_psi|^2)`` with ``Re c1 = omega l1`` (path domain) and ``q`` normalised
  ``<q, q> = 1`` - independent of the normalisation of q and p and of any positive time scaling;
* the brush characteristic (its ``alpha'|alpha'|`` term is not differentiable at 0): ``m = 2``, amplitude
  proportional to the distance from the boundary; ``c = d Re lambda_eq / dA`` at ``A = 0+`` of the
  equivalent linear system of harmonic balance (6.84)-(6.91) (the describing function
  :func:`~shimmy_sym.nonlinear.describing.describing_tyre` in the generated characteristic polynomial);
* dry friction without play (6.85): ``k* = 4K/(pi omega psi_o)`` is unbounded at vanishing amplitude,
  ``m = 0`` and ``c = (d Re lambda / d k) 4K/(pi V omega_s)`` (path domain; first order in K): the rest
  position stays stable beyond the linear boundary and the only small cycle is unstable - always hard;
* with play (``delta > 0``) the friction does not act on motions inside the play, so the small-amplitude
  behaviour is the tyre's; with a linear tyre the system is linear there and the point is "degenerate".

Tolerance of "on the boundary": ``|Re lambda| <= tol |lambda|`` for the critical pair (default
:data:`BOUNDARY_TOL`).
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field
from typing import Optional

import numpy as np

from shimmy_sym.nonlinear._checks import real
from shimmy_sym.nonlinear.describing import describing_tyre
from shimmy_sym.nonlinear.parameters import lag, split_parameters
from shimmy_sym.numeric.base import require_model

__all__ = ["Criticality", "criticality", "annotate", "SpecialPoint", "TracedBoundaries", "BOUNDARY_TOL", "KINDS",
           "NONLINEAR_NAMES", "MAX_BISECTIONS", "MAX_NEWTON", "POLE_RTOL", "BT_REACH", "lyapunov_forms", "first_lyapunov"]

#: default tolerance of "on an oscillatory boundary": ``|Re lambda| <= BOUNDARY_TOL |lambda|`` for the critical
#: pair (the tracer's points satisfy ~1e-12)
BOUNDARY_TOL = 1e-6
#: the classifications
KINDS = ("supercritical", "subcritical", "degenerate")
#: |c| below this (relative to the scale |lambda| / A_ref^(m-1), A_ref = alpha_sl) counts as zero: "degenerate"
_DEGENERATE_RTOL = 1e-9


@dataclass(frozen=True, eq=False)
class Criticality:
    """The criticality of a point of an oscillatory boundary (:func:`criticality`).

    Attributes
    ----------
    kind : {"supercritical", "subcritical", "degenerate"}
        Soft onset (a small stable cycle), hard onset, or neither decided at this order.
    coefficient : float
        ``c`` of the path-domain amplitude equation ``dA/ds = Re lambda_s A + c A^order`` for the yaw
        amplitude A [rad] (NaN when degenerate for want of a non-linear element at small amplitude).
    order : int or None
        The exponent m (3: analytic characteristic, 2: brush, 0: dry friction; None: degenerate, linear
        below the play).
    frequency : float
        Path frequency omega_s of the crossing pair [1/a_o] (as ``Boundary.omega_s``).
    omega : float
        Time frequency in the model's time unit (``V omega_s``, as ``Boundary.omega``).
    eigenvalue : complex
        The critical root of the linearisation, path domain.
    distance : float
        ``|Re lambda| / |lambda|`` of the critical pair (0 on the boundary).
    l1 : float or None
        First Lyapunov coefficient (Kuznetsov (3.20), ``<q, q> = 1``, ``<p, q> = 1``; dimensionless, the
        same in the path and the time domain); only for a characteristic analytic at zero.
    method : {"normal form", "describing function", "none"}
    element : str
        The element that sets the leading term.
    q, p : ndarray or None
        Right and adjoint eigenvectors of the normal form (``<q, q> = 1``, ``<p, q> = 1``), states of the
        vector field (trailing wheel: psi, psi', alpha'; yaw_lateral: psi, psi', y, y', v1, time of (6.40)).
    params : dict
        The parameters passed.
    """

    kind: str
    coefficient: float
    order: Optional[int]
    frequency: float
    omega: float
    eigenvalue: complex
    distance: float
    l1: Optional[float] = None
    method: str = "describing function"
    element: str = ""
    q: Optional[np.ndarray] = field(default=None, repr=False)
    p: Optional[np.ndarray] = field(default=None, repr=False)
    params: dict = field(default_factory=dict, repr=False)

    @property
    def soft(self) -> bool:
        """True for a soft (supercritical) onset."""
        return self.kind == "supercritical"

    def predicted_amplitude(self, real_part):
        """The yaw amplitude of the small cycle the amplitude equation predicts at ``Re lambda_s = real_part``.

        ``A^(order-1) = -real_part / coefficient`` where that is positive (NaN elsewhere, and when degenerate).

        Parameters
        ----------
        real_part : float or array
            Real part of the critical root in the path domain [1/a_o] (e.g. of the linear model off the
            boundary).
        """
        r = np.asarray(real_part, dtype=float)
        if self.order is None or not np.isfinite(self.coefficient) or self.coefficient == 0 or self.order == 1:
            return np.full(r.shape, np.nan) if r.ndim else math.nan
        base = -r / self.coefficient
        with np.errstate(invalid="ignore", divide="ignore"):
            out = np.where(base > 0, np.abs(base) ** (1.0 / (self.order - 1)), np.nan)
        return out if r.ndim else float(out)

    def plot(self, ax=None, real_part=None):
        """The small cycle of the amplitude equation against ``Re lambda_s``: solid where stable, dashed where not.

        Soft: a stable branch on the unstable side (``Re lambda_s > 0``); hard: an unstable branch on the stable
        side; order 0 (dry friction): an unstable branch ``A = -c / Re lambda_s`` on the unstable side.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            Draw here; a new figure otherwise.
        real_part : array, optional
            Values of ``Re lambda_s`` [1/a_o]; default +-1e-2 |lambda| (201 values).

        Returns
        -------
        matplotlib.axes.Axes
        """
        import matplotlib.pyplot as plt
        if ax is None:
            ax = plt.figure().add_subplot()
        r = np.linspace(-1e-2, 1e-2, 201) * abs(self.eigenvalue) if real_part is None else np.asarray(real_part)
        if self.order == 0:
            with np.errstate(divide="ignore", invalid="ignore"):
                A = np.where(r > 0, -self.coefficient / r, np.nan)
        else:
            A = self.predicted_amplitude(r)
        stable = self.kind == "supercritical"
        ax.plot(r, A, "-" if stable else "--", color="k",
                label=f"{'stable' if stable else 'unstable'} cycle ({self.kind}, order {self.order})")
        ax.axvline(0.0, color="0.6", lw=0.6)
        ax.set_xlabel(r"Re $\lambda_s$ [1/a$_o$] (distance from the boundary)")
        ax.set_ylabel(r"yaw amplitude $\psi_o$ [rad]")
        ax.legend(fontsize=8)
        return ax

    def to_dict(self) -> dict:
        """Plain values (the eigenvectors as lists of complex numbers) for JSON-like output."""
        ev = complex(self.eigenvalue)
        return {"kind": self.kind, "coefficient": float(self.coefficient), "order": self.order,
                "frequency": float(self.frequency), "omega": float(self.omega),
                "eigenvalue": [ev.real, ev.imag], "distance": float(self.distance),
                "l1": None if self.l1 is None else float(self.l1), "method": self.method, "element": self.element}


# ----------------------------------------------------------------------------- the normal-form formula
def first_lyapunov(A, B, C, q=None, p=None):
    """First Lyapunov coefficient of a Hopf point, Kuznetsov (3.20) (MatCont's formula), and its pieces.

    ``l1 = Re(<p, C(q,q,qb)> - 2 <p, B(q, A^-1 B(q,qb))> + <p, B(qb, (2 i w - A)^-1 B(q,q))>) / (2 w)``
    with ``A q = i w q``, ``A^T p = -i w p``, ``<q, q> = 1``, ``<p, q> = 1`` (``<u, v> = conj(u) . v``).

    Parameters
    ----------
    A : ndarray (n, n)
        Jacobian at the equilibrium, with one pair of eigenvalues on (or next to) the imaginary axis.
    B : ndarray (n, n, n)
        Second derivatives ``B[i, j, k] = d2 f_i / dx_j dx_k``.
    C : ndarray (n, n, n, n)
        Third derivatives.
    q, p : ndarray, optional
        Eigenvectors to use (any normalisation: they are renormalised); default from ``A``.

    Returns
    -------
    l1 : float
    c1 : complex
        The cubic coefficient of ``dz/dt = lambda z + c1 z |z|^2`` (``Re c1 = omega l1``).
    lam : complex
        The critical eigenvalue (Im > 0).
    q, p : ndarray
        The normalised eigenvectors.
    """
    A = np.asarray(A, dtype=float)
    lams, vecs = np.linalg.eig(A)
    osc = np.nonzero(np.abs(lams.imag) > 1e-14 * max(1.0, np.max(np.abs(lams))))[0]
    if not len(osc):
        raise ValueError("the linearisation has no oscillatory pair of eigenvalues")
    i = osc[np.argmin(np.abs(lams[osc].real) / np.abs(lams[osc]))]
    lam = lams[i] if lams[i].imag > 0 else np.conj(lams[i])
    w = lam.imag
    if q is None:
        q = vecs[:, i] if lams[i].imag > 0 else np.conj(vecs[:, i])
    if p is None:
        lt, vt = np.linalg.eig(A.T)
        p = vt[:, np.argmin(np.abs(lt - np.conj(lam)))]
    q = np.asarray(q, dtype=complex)
    q = q / np.linalg.norm(q)
    p = np.asarray(p, dtype=complex)
    p = p / np.conj(np.vdot(p, q))          # <p, q> = vdot(p, q) = 1

    def Bf(u, v):
        return np.einsum("ijk,j,k->i", B, u, v)

    n = len(q)
    qb = np.conj(q)
    h11 = np.linalg.solve(A, Bf(q, qb))
    h20 = np.linalg.solve(2j * w * np.eye(n) - A, Bf(q, q))
    g = (np.vdot(p, np.einsum("ijkl,j,k,l->i", C, q, q, qb)) - 2 * np.vdot(p, Bf(q, h11))
         + np.vdot(p, Bf(qb, h20)))
    c1 = 0.5 * g
    return float(g.real / (2 * w)), complex(c1), complex(lam), q, p


@functools.lru_cache(maxsize=None)
def _forms_function(name: str, characteristic: str):
    """casadi Function (x, par) -> (f, A, B, C) of the non-linear vector field, built once per structure."""
    import casadi as ca

    from shimmy_sym.nonlinear.elements import CASADI, self_aligning_torque, side_force

    if name == "trailing_wheel":
        from shimmy_sym.nonlinear.periodic import ode
        x, q, f = ode("nonlinear", characteristic, False)       # q = (T, *ODE_PARAMETERS); path domain
        par = q
    else:                                                          # yaw_lateral: the generated mechanism
        from shimmy_sym.nonlinear.simulation import yaw_lateral_mechanism
        fn = yaw_lateral_mechanism()
        n_par = fn.size1_in(2) * fn.size2_in(2)
        x = ca.SX.sym("x", 5)
        par = ca.SX.sym("par", n_par + 1)                      # model parameters (in order), then alpha_sl
        pv, alpha_sl = par[:n_par], par[n_par]
        sigma, t = pv[_yaw_lateral_index("sigma")], pv[_yaw_lateral_index("t")]
        al = x[4] / sigma
        F = side_force(al, alpha_sl, characteristic, CASADI)
        M = self_aligning_torque(al, alpha_sl, t, characteristic, CASADI)
        f = fn(x, ca.vertcat(F, M), pv)
        if isinstance(f, (list, tuple)):
            f = f[0]
    n = x.shape[0]
    J = ca.jacobian(f, x)
    Bs = ca.jacobian(ca.reshape(J, n * n, 1), x)                # d J[i, j] / d x_k, J column-major
    Cs = ca.jacobian(ca.reshape(Bs, n * n * n, 1), x)
    return ca.Function("forms", [x, par], [f, J, Bs, Cs]), n


@functools.lru_cache(maxsize=None)
def _yaw_lateral_parameter_names():
    from shimmy_sym.numeric import model
    return tuple(model("yaw_lateral").parameter_specs)


def _yaw_lateral_index(name):
    return _yaw_lateral_parameter_names().index(name)


def lyapunov_forms(model, p, alpha_sl, characteristic="smooth", time_scale=1.0):
    """The Jacobian A and the multilinear forms B, C of the non-linear vector field at the equilibrium 0.

    Trailing wheel: the path-domain field of the shooting (:func:`shimmy_sym.nonlinear.periodic.ode`, states
    psi, psi', alpha', times ``time_scale``); yaw_lateral: the generated mechanism with the tyre laws in the
    time of (6.40) (states psi, psi', y, y', v1), times ``time_scale``.  No friction element (see the module
    text).

    Parameters
    ----------
    model : Model
        ``trailing_wheel`` or ``yaw_lateral``.
    p : dict
        Linear parameters (``split_parameters(...).linear``).
    alpha_sl : float
        Sliding slip angle [rad].
    characteristic : str
        The tyre characteristic (only an analytic one gives meaningful B, C).
    time_scale : float
        Positive factor on the vector field (a change of the time unit; l1 must not depend on it).

    Returns
    -------
    A, B, C : ndarray
        ``(n, n)``, ``(n, n, n)``, ``(n, n, n, n)`` with ``B[i, j, k] = d2 f_i / dx_j dx_k``.
    """
    fun, n = _forms_function(model.name, characteristic)
    if model.name == "trailing_wheel":
        from shimmy_sym.nonlinear.periodic import parameter_vector
        par = np.concatenate([[time_scale], parameter_vector(model, p, alpha_sl, 0.0, 1e-3)])
    else:
        par = np.array([p[k] for k in model.parameter_specs] + [alpha_sl], dtype=float)
    _, J, Bs, Cs = fun(np.zeros(n), par)
    scale = 1.0 if model.name == "trailing_wheel" else time_scale
    A = np.array(J) * scale
    # casadi reshape is column-major: row i + n j of vec(J) is J[i, j] (and i + n j + n^2 k for B)
    B = _unvec(np.array(Bs), n, 2) * scale
    C = _unvec(np.array(Cs), n, 3) * scale
    return A, B, C


def _unvec(M, n, k):
    """``M[(i + n j + n^2 l ...), last]`` (casadi column-major vec of the lower tensor) -> tensor [i, j, ..., last]."""
    out = np.empty((n,) * (k + 1))
    for idx in np.ndindex(*((n,) * k)):
        row = sum(ix * n ** d for d, ix in enumerate(idx))
        out[idx] = M[row, :]
    return out


# ----------------------------------------------------------------------------- the linear part
def _path_roots(model, q):
    """Roots of the characteristic polynomial in the path domain (trailing wheel: as generated; yaw_lateral:
    time of (6.40) divided by V)."""
    a = np.asarray(model.coefficients(**q), dtype=float)
    r = np.roots(a)
    return r if model.name == "trailing_wheel" else r / q["V"]


def _critical_root(roots, near=None):
    """The root with Im > 0 closest to the imaginary axis (relative), or the one closest to ``near``."""
    up = roots[roots.imag > 1e-14 * max(1.0, np.max(np.abs(roots)))]
    if not len(up):
        return None
    if near is not None:
        return complex(up[np.argmin(np.abs(up - near))])
    return complex(up[np.argmin(np.abs(up.real) / np.abs(up))])


# ----------------------------------------------------------------------------- equivalent systems
def _equivalent_root(model, p, alpha_sl, characteristic, amplitude, lam0, ratio):
    """Critical path-domain root of the equivalent linear system at yaw amplitude ``amplitude`` (tyre only)."""
    alpha0 = ratio * amplitude
    if model.name == "trailing_wheel":
        C = describing_tyre(alpha0, alpha_sl, p["e"], p["t"], characteristic)
        q = {**p, "t": C - p["e"]}
        return _critical_root(_path_roots(model, q), lam0)
    from shimmy_sym.nonlinear.harmonic_balance import equivalent_parameters_fifth
    q, r = equivalent_parameters_fifth(model, p, alpha_sl, 0.0, characteristic, amplitude, alpha0, 1.0)
    # the equivalent system runs in a time rescaled by r = sqrt(N_F): roots back to the original time, then
    # to the path domain with the original V
    roots = np.roots(np.asarray(model.coefficients(**q), dtype=float)) * r / p["V"]
    return _critical_root(roots, lam0)


def _slip_ratio(model, p, lam0):
    """alpha'_o / psi_o of the critical mode: (6.91) for the trailing wheel, the mode shape for yaw_lateral."""
    w = lam0.imag
    if model.name == "trailing_wheel":
        a, sigma = lag(model, p)
        return math.sqrt((1 + (a - p["e"]) ** 2 * w ** 2) / (1 + sigma ** 2 * w ** 2))
    modes = model.mode_shapes(**p)
    best = min(modes, key=lambda md: abs(md["root"] / p["V"] - lam0))
    sh = best["shape"]
    return abs(sh["alpha_t"] / sh["psi"])


def _describing_coefficient(model, p, alpha_sl, characteristic, lam0, order):
    """``c`` of the amplitude equation from the equivalent system: ``Re lambda_eq(A) - Re lambda_0 ~ c A^(m-1)``.

    Richardson extrapolation of two small amplitudes (brush: exact polynomial below full sliding; smooth:
    even in A).
    """
    ratio = _slip_ratio(model, p, lam0)
    h = (1e-4 if order == 2 else 2e-2) * alpha_sl / ratio
    g0 = lam0.real

    def D(a):
        lam = _equivalent_root(model, p, alpha_sl, characteristic, a, lam0, ratio)
        return (lam.real - g0) / a ** (order - 1)

    d1, d2 = D(h), D(h / 2)
    if order == 2:                     # D(a) = c + d a + ...
        return 2 * d2 - d1
    return (4 * d2 - d1) / 3           # D(a) = c + d a^2 + ...


def _friction_coefficient(model, p, K, lam0):
    """``c`` of ``dA/ds = Re lambda A + c`` for dry friction: ``(d Re lambda/d k) 4K / (pi V omega_s)`` (path)."""
    w = lam0.imag
    h = 1e-6 * max(1.0, abs(p["k"]))

    def re(k):
        return _critical_root(_path_roots(model, {**p, "k": k}), lam0).real

    lo = max(p["k"] - h, 0.0)
    hi = lo + 2 * h
    dre = (re(hi) - re(lo)) / (hi - lo)
    # k* = 4K/(pi omega psi_o) with the time frequency omega = V omega_s, added to k: (6.85) in (6.88) for the
    # trailing wheel, the time of (6.40) for yaw_lateral (harmonic_balance.equivalent_parameters_fifth)
    return dre * 4 * K / (math.pi * p["V"] * w)


def _classify(c, order, scale):
    if order is None or not np.isfinite(c) or abs(c) <= _DEGENERATE_RTOL * scale:
        return "degenerate"
    if order < 1:
        return "subcritical"          # the only small cycle is unstable (see the module text)
    return "supercritical" if c < 0 else "subcritical"


# ----------------------------------------------------------------------------- the public function
def criticality(model, tol=BOUNDARY_TOL, **params) -> Criticality:
    """Soft or hard onset of shimmy at a point of an oscillatory stability boundary.

    Parameters
    ----------
    model : Model
        ``ss.model("trailing_wheel")`` (straight_tangent or single_point tyre; tyre characteristic, dry
        friction, play) or ``ss.model("yaw_lateral")`` (tyre characteristic, dry friction).
    tol : float
        The point must satisfy ``|Re lambda| <= tol |lambda|`` for its critical pair (0 < tol < 1).
    **params
        Linear parameters of a point on an oscillatory boundary (``V`` required) and the non-linear ones:
        ``alpha_sl`` (sliding slip angle [rad]), ``characteristic`` (``"brush"`` or ``"smooth"``), ``K`` (dry
        friction), ``delta`` (half the play [rad], trailing wheel).

    Returns
    -------
    Criticality
        ``kind``, ``coefficient`` and ``order`` of the path-domain amplitude equation
        ``dA/ds = Re lambda_s A + c A^order``, the frequency, the critical root, l1 (analytic characteristic).

    Raises
    ------
    TypeError
        ``model`` not a model object, a parameter of the wrong type.
    ValueError
        A model without a non-linear counterpart (delay tyres, user models: not implemented), no non-linear
        element given (``alpha_sl`` omitted and ``K = 0``), a point not on an oscillatory boundary (the
        tolerance and the measured distance are named), invalid values.
    """
    require_model(model)
    tol = real("tol", tol, lo=0.0, hi=1.0, lo_open=True, what="relative |Re lambda| of the critical pair")
    p, alpha_sl, K, delta, ch = split_parameters(model, params, fifth_order=True)
    if alpha_sl is None and K == 0:
        raise ValueError("criticality needs a non-linear element: give alpha_sl (tyre characteristic) and/or "
                         "K > 0 (dry friction); the linear model has no soft or hard onset")
    lam0 = _critical_root(_path_roots(model, p))
    if lam0 is None:
        raise ValueError(f"not on an oscillatory boundary: the linear {model.name} has no oscillatory pair of "
                         f"roots at {params!r}")
    dist = abs(lam0.real) / abs(lam0)
    if dist > tol:
        raise ValueError(f"not on an oscillatory boundary: the critical pair has |Re lambda|/|lambda| = {dist:.3g} "
                         f"> tol = {tol:g} (trace the boundary, e.g. ss.trace, and pass a point on it)")
    w = lam0.imag
    base = dict(frequency=float(w), omega=float(w * p["V"]), eigenvalue=lam0, distance=float(dist),
                params=dict(params))
    if K > 0 and delta == 0:
        c = _friction_coefficient(model, p, K, lam0)
        return Criticality(kind=_classify(c, 0, abs(lam0) * 1e-300), coefficient=float(c), order=0,
                           method="describing function", element="dry friction (6.85)", **base)
    if alpha_sl is None:     # play with friction, linear tyre: linear for every motion inside the play
        return Criticality(kind="degenerate", coefficient=math.nan, order=None, method="none",
                           element="none: linear inside the play", **base)
    scale = abs(lam0) / alpha_sl
    if ch == "brush":
        c = _describing_coefficient(model, p, alpha_sl, ch, lam0, 2)
        return Criticality(kind=_classify(c, 2, scale), coefficient=float(c), order=2,
                           method="describing function", element="tyre (brush: alpha'|alpha'| at 0)", **base)
    A, B, C = lyapunov_forms(model, p, alpha_sl, ch)
    l1, c1, lam, q, pv = first_lyapunov(A, B, C)
    to_path = 1.0 if model.name == "trailing_wheel" else 1.0 / p["V"]
    c = c1.real * to_path / (4 * abs(q[0]) ** 2)
    return Criticality(kind=_classify(c, 3, scale / alpha_sl), coefficient=float(c), order=3, l1=float(l1),
                       method="normal form", element=f"tyre ({ch}, analytic at 0)", q=q, p=pv, **base)


# ----------------------------------------------------------------------------- along traced boundaries
#: bisection steps refining a change of criticality between two traced points (2^-40 of a chord)
MAX_BISECTIONS = 40
#: a refined change of sign is a Bautin point when |c| there is below this fraction of |c| at the two traced
#: points either side (else the coefficient changed sign through a pole)
POLE_RTOL = 1e-6
#: a Bogdanov-Takens point is accepted within this distance (box units) of where an oscillatory branch meets
#: (or ends next to) a divergent one
BT_REACH = 0.1
#: Newton steps of a codimension-two point (double Hopf, zero Hopf / Bogdanov-Takens)
MAX_NEWTON = 30


@dataclass(frozen=True)
class SpecialPoint:
    """A codimension-two point on traced boundaries.

    Attributes
    ----------
    kind : {"bautin", "double_hopf", "zero_hopf", "bogdanov_takens"}
        Change of criticality along an oscillatory boundary (generalised Hopf); two oscillatory boundaries
        crossing (two imaginary pairs); an oscillatory boundary meeting a divergent one (an imaginary pair
        and a zero root; Bogdanov-Takens where the pair's frequency is zero there, a double zero root).
    x, y : float
        Chart coordinates.
    x_name, y_name : str
    omega_s : tuple of float
        Path frequencies of the imaginary pair(s) there.
    residual : float
        ``max |Re lambda| / |lambda|`` of the conditions solved (Bautin: the chord left by the bisection,
        in box units).
    """

    kind: str
    x: float
    y: float
    x_name: str
    y_name: str
    omega_s: tuple
    residual: float

    def to_dict(self) -> dict:
        """Plain values for JSON."""
        return {"kind": self.kind, "x": float(self.x), "y": float(self.y), "x_name": self.x_name,
                "y_name": self.y_name, "omega_s": [float(w) for w in self.omega_s], "residual": float(self.residual)}


class TracedBoundaries(list):
    """The list of :class:`~shimmy_sym.stability.boundary.Boundary` of ``trace(..., criticality=True)``, with the
    codimension-two points in :attr:`special_points` (a list: everything a list of boundaries does still works).

    Parameters
    ----------
    curves : iterable of Boundary
        The traced boundaries.
    special_points : iterable of SpecialPoint
        Bautin, double-Hopf, zero-Hopf and Bogdanov-Takens points.
    """

    special_points: list

    def __init__(self, curves=(), special_points=()):
        super().__init__(curves)
        self.special_points = list(special_points)


NONLINEAR_NAMES = ("alpha_sl", "characteristic", "K", "delta")


def _point_params(b, i_or_xy):
    x, y = i_or_xy
    return {**b.fixed, b.x_name: float(x), b.y_name: float(y)}


def _coefficient_at(model, params, nonlinear):
    try:
        return criticality(model, tol=1e-3, **params, **nonlinear)
    except ValueError:
        return None


def annotate(model, curves, **nonlinear) -> TracedBoundaries:
    """Criticality along traced boundaries, the changes of criticality and the codimension-two points.

    Each oscillatory boundary gets ``criticality`` (the coefficient ``c`` per point, NaN where undefined),
    ``criticality_order`` and ``criticality_changes`` (the Bautin points on it, refined by bisection along
    the branch with each trial point projected back onto the boundary by Newton, ``plane.refine``).  Double
    Hopf points (two oscillatory branches crossing) and zero-Hopf / Bogdanov-Takens points (an oscillatory
    branch meeting a divergent one) are found where the polylines cross (or end near each other) and refined
    by Newton on the real parts of the critical roots.

    Parameters
    ----------
    model : Model
        The traced model (trailing_wheel or yaw_lateral).
    curves : list of Boundary
        From :func:`shimmy_sym.trace` of that model.
    **nonlinear
        ``alpha_sl``, ``characteristic``, ``K``, ``delta`` as for :func:`criticality`.

    Returns
    -------
    TracedBoundaries
    """
    unknown = set(nonlinear) - set(NONLINEAR_NAMES)
    if unknown:
        raise ValueError(f"unknown non-linear parameter(s) {sorted(unknown)}; allowed: {list(NONLINEAR_NAMES)}")
    if nonlinear.get("alpha_sl") is None and not nonlinear.get("K"):
        raise ValueError("criticality needs a non-linear element: give alpha_sl (tyre characteristic) and/or "
                         "K > 0 (dry friction)")
    specials = []
    osc = [b for b in curves if b.kind == "oscillatory"]
    if osc:     # validates the model and the non-linear parameters once (a ValueError names them)
        b = osc[0]
        split_parameters(model, {**_point_params(b, (b.x[0], b.y[0])), **nonlinear}, fifth_order=True)
    for b in osc:
        coef = np.full(len(b.x), np.nan)
        order = None
        for i in range(len(b.x)):
            c = _coefficient_at(model, _point_params(b, (b.x[i], b.y[i])), nonlinear)
            if c is not None:
                coef[i] = c.coefficient if c.kind != "degenerate" or np.isfinite(c.coefficient) else np.nan
                order = c.order
        b.criticality = coef
        b.criticality_order = order
        changes = [_bautin(model, b, i, nonlinear, coef) for i in range(len(b.x) - 1)
                   if np.isfinite(coef[i]) and np.isfinite(coef[i + 1]) and order not in (None, 0)
                   and np.sign(coef[i]) * np.sign(coef[i + 1]) < 0]
        b.criticality_changes = [c for c in changes if c is not None]
        specials += b.criticality_changes
    specials += _double_hopf_points(model, osc)
    specials += _zero_hopf_points(model, osc, [b for b in curves if b.kind == "divergent"])
    return TracedBoundaries(curves, specials)


def _bautin(model, b, i, nonlinear, coef):
    """Bisection between traced points i, i+1 for the sign change of c, each trial projected on the curve."""
    xr, yr = np.ptp(b.x_range), np.ptp(b.y_range)
    x0, y0, x1, y1 = b.x[i], b.y[i], b.x[i + 1], b.y[i + 1]
    along_x = abs(x1 - x0) / xr >= abs(y1 - y0) / yr      # hold the coordinate that changes more
    chord = math.hypot((x1 - x0) / xr, (y1 - y0) / yr)
    lo, hi, c_lo = 0.0, 1.0, coef[i]
    pt = (x0, y0)
    for _ in range(MAX_BISECTIONS):
        s = 0.5 * (lo + hi)
        xs, ys = x0 + s * (x1 - x0), y0 + s * (y1 - y0)
        if b.plane is not None:
            if along_x:
                ys = float(b.plane.refine(True, xs, [ys], None, b.kind, [chord * yr])[0])
            else:
                xs = float(b.plane.refine(False, ys, [xs], None, b.kind, [chord * xr])[0])
        c = _coefficient_at(model, _point_params(b, (xs, ys)), nonlinear)
        if c is None or not np.isfinite(c.coefficient):
            break
        pt = (xs, ys, c.frequency, c.coefficient)
        if np.sign(c.coefficient) == np.sign(c_lo):
            lo = s
        else:
            hi = s
    if len(pt) < 4 or abs(pt[3]) > POLE_RTOL * max(abs(coef[i]), abs(coef[i + 1])):
        return None          # the sign changed through a pole (or the refinement failed): not a Bautin point
    return SpecialPoint("bautin", float(pt[0]), float(pt[1]), b.x_name, b.y_name, (float(pt[2]),), (hi - lo) * chord)


def _roots_at(model, fixed, xn, yn, x, y):
    return _path_roots(model, {**fixed, xn: x, yn: y})


def _newton2(model, b, f, x, y, on="roots"):
    """Newton in (x, y) (box units, finite differences) on two conditions ``f(roots) -> (r1, r2)`` (``on =
    "coefficients"``: ``f(a_0..a_n)``)."""
    xr, yr = np.ptp(b.x_range), np.ptp(b.y_range)
    fixed = {**b.fixed}
    base = {n: s.default for n, s in model.parameter_specs.items()}
    fixed = {**base, **fixed}

    def F(u, v):
        try:
            if on == "coefficients":
                return np.asarray(f(np.asarray(model.coefficients(**{**fixed, b.x_name: u, b.y_name: v}),
                                               dtype=float)), dtype=float)
            return np.asarray(f(_roots_at(model, fixed, b.x_name, b.y_name, u, v)), dtype=float)
        except ValueError:          # a Newton step left the parameter domain (e.g. V <= 0)
            return np.array([np.nan, np.nan])

    u, v = float(x), float(y)
    for _ in range(MAX_NEWTON):
        r = F(u, v)
        if not np.all(np.isfinite(r)):
            return None
        if np.max(np.abs(r)) < 1e-13:
            break
        h = 1e-7
        J = np.column_stack([(F(u + h * xr, v) - r) / (h * xr), (F(u, v + h * yr) - r) / (h * yr)])
        try:
            d = np.linalg.solve(J, -r)
        except np.linalg.LinAlgError:
            return None
        u, v = u + d[0], v + d[1]
        if not (b.x_range[0] - xr <= u <= b.x_range[1] + xr and b.y_range[0] - yr <= v <= b.y_range[1] + yr):
            return None
    r = F(u, v)
    inside = b.x_range[0] <= u <= b.x_range[1] and b.y_range[0] <= v <= b.y_range[1]
    return (u, v, float(np.max(np.abs(r)))) if inside and np.max(np.abs(r)) < 1e-9 else None


def _segment_crossings(b1, b2):
    """Approximate intersections of two polylines (box units): list of (x, y)."""
    xr, yr = np.ptp(b1.x_range), np.ptp(b1.y_range)
    P = np.column_stack([(b1.x - b1.x_range[0]) / xr, (b1.y - b1.y_range[0]) / yr])
    Q = np.column_stack([(b2.x - b1.x_range[0]) / xr, (b2.y - b1.y_range[0]) / yr])
    out = []
    for i in range(len(P) - 1):
        a, da = P[i], P[i + 1] - P[i]
        for j in range(len(Q) - 1):
            c, dc = Q[j], Q[j + 1] - Q[j]
            M = np.array([da, -dc]).T
            det = np.linalg.det(M)
            if abs(det) < 1e-14:
                continue
            s, t = np.linalg.solve(M, c - a)
            if -1e-9 <= s <= 1 + 1e-9 and -1e-9 <= t <= 1 + 1e-9:
                z = a + s * da
                out.append((b1.x_range[0] + z[0] * xr, b1.y_range[0] + z[1] * yr))
    return out


def _pairs(roots):
    up = roots[roots.imag > 1e-10 * max(1.0, np.max(np.abs(roots)))]
    return up[np.argsort(np.abs(up.real) / np.abs(up))]


def _double_hopf_points(model, osc):
    out = []
    for i, b1 in enumerate(osc):
        for b2 in osc[i:]:
            guesses = _segment_crossings(b1, b2) if b2 is not b1 else []
            for gx, gy in guesses:
                def f(r):
                    pr = _pairs(r)
                    return (pr[0].real / abs(pr[0]), pr[1].real / abs(pr[1])) if len(pr) >= 2 else (np.nan, np.nan)
                sol = _newton2(model, b1, f, gx, gy)
                if sol is not None:
                    pr = _pairs(_roots_at(model, {**{n: s.default for n, s in model.parameter_specs.items()},
                                                  **b1.fixed}, b1.x_name, b1.y_name, sol[0], sol[1]))
                    out.append(SpecialPoint("double_hopf", float(sol[0]), float(sol[1]), b1.x_name, b1.y_name,
                                            tuple(sorted(float(p.imag) for p in pr[:2])), sol[2]))
    return _unique(out)


def _zero_hopf_points(model, osc, div):
    out = []
    for b1 in osc:
        for b2 in div:
            guesses = _segment_crossings(b1, b2)
            xr, yr = np.ptp(b1.x_range), np.ptp(b1.y_range)
            for k in (0, -1):     # an oscillatory branch ending on (or next to) the divergent curve
                d = np.hypot((b2.x - b1.x[k]) / xr, (b2.y - b1.y[k]) / yr)
                if len(d) and d.min() < 0.05:
                    guesses.append((b1.x[k], b1.y[k]))
            for gx, gy in guesses:
                # Bogdanov-Takens: a double zero root, a_n = a_{n-1} = 0 (smooth in the coefficients, where the
                # pair's real part is not: the pair becomes two real roots there)
                bt = _newton2(model, b1, lambda a: (a[-1] / np.max(np.abs(a)), a[-2] / np.max(np.abs(a))), gx, gy,
                              on="coefficients")
                if bt is not None and math.hypot((bt[0] - gx) / xr, (bt[1] - gy) / yr) < BT_REACH:
                    out.append(SpecialPoint("bogdanov_takens", float(bt[0]), float(bt[1]), b1.x_name, b1.y_name,
                                            (0.0,), bt[2]))
                    continue

                def f(r):
                    scale = max(np.max(np.abs(r)), 1e-300)
                    real = r[np.abs(r.imag) <= 1e-10 * scale]
                    pr = _pairs(r)
                    if not len(real):
                        return (np.nan, np.nan)
                    rz = float(real[np.argmin(np.abs(real))].real)
                    re_pair = float(pr[0].real) / scale if len(pr) else 0.0     # a double zero: no pair left
                    return (re_pair, rz / scale)
                sol = _newton2(model, b1, f, gx, gy)
                if sol is None:
                    continue
                r = _roots_at(model, {**{n: s.default for n, s in model.parameter_specs.items()}, **b1.fixed},
                              b1.x_name, b1.y_name, sol[0], sol[1])
                pr = _pairs(r)
                w = float(pr[0].imag) if len(pr) and abs(pr[0].real) <= 1e-8 * abs(pr[0]) else 0.0
                kind = "zero_hopf" if w > 1e-6 * max(np.max(np.abs(r)), 1e-300) else "bogdanov_takens"
                out.append(SpecialPoint(kind, float(sol[0]), float(sol[1]), b1.x_name, b1.y_name, (w,), sol[2]))
    return _unique(out)


def _unique(points):
    out = []
    for p in points:
        if not any(q.kind == p.kind and math.isclose(q.x, p.x, rel_tol=1e-6, abs_tol=1e-9)
                   and math.isclose(q.y, p.y, rel_tol=1e-6, abs_tol=1e-9) for q in out):
            out.append(p)
    return out
