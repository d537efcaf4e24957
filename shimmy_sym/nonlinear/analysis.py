"""Non-linear shimmy of the trailing wheel, Sec. 6.5: non-linear elements, describing functions,
limit cycles by harmonic balance and time-domain simulation.

Non-linear elements (each written once, here; non-dimensional as (6.10): forces per C_Falpha, moments per
C_Falpha a_o):

* degressive tyre: side force ``F(alpha')`` and aligning torque ``M(alpha')`` with small-slip stiffnesses
  1 and t, sliding slip angle ``alpha_sl`` [rad] -
  ``"brush"`` (notes/tyre-models.md 5, parabolic pressure): ``u = alpha'/alpha_sl``,
  ``F = alpha' (1 - |u| + u^2/3)``, ``M = -t alpha' (1 - |u|)^3`` for ``|u| <= 1``, ``F = alpha_sl/3 sgn``,
  ``M = 0`` beyond; ``"smooth"``: ``F = alpha_sl tanh(alpha'/alpha_sl)``,
  ``M = -t alpha' / (1 + u^2)^2`` (odd and analytic at 0, so its describing function starts flat);
* dry friction in the steering, moment ``K sgn(dpsi/dt)`` (K like c_psi, (6.85)), optionally with free play
  ``+-delta`` [rad] in series (the friction element is moved only when the wheel reaches it, (6.86)-(6.87));
* viscous steer damping k and tread-width damping kappa* (linear, as (6.11)).

The third-order system is (6.11) with ``(e + t) alpha'`` replaced by ``f*(alpha') = e F - M`` and the
friction moment added (the lag, the second equation of (6.11), is kinematic and stays linear).

Harmonic balance (Krylov-Bogoljubov / Magnus, (6.84)-(6.91)): the equivalent linear system is the linear
model with ``C*`` in place of ``e + t`` (so ``t_eq = C* - e``), ``c_psi + c*`` and ``k + k*`` - evaluated by
the model's own generated coefficients and Hurwitz minors; the limit cycles are the zeros of ``H_2`` in the
amplitude psi_o, with the frequency from ``p = i omega_s`` (6.90) and the ratio (6.91); stable where
``dH_2/dpsi_o > 0``.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

__all__ = ["TYRE_CHARACTERISTICS", "tyre_force", "aligning_torque", "describing_tyre", "describing_friction",
           "limit_cycles", "simulate", "Trajectory", "unbalance_sweep",
           "initial_condition_sweep"]

TYRE_CHARACTERISTICS = ("brush", "smooth")

# Gauss-Legendre nodes for the first-harmonic integrals (exact for the piecewise polynomials of the brush model)
_GL_X, _GL_W = np.polynomial.legendre.leggauss(48)


def _check_alpha_sl(alpha_sl):
    if alpha_sl is None or not (np.isfinite(alpha_sl) and alpha_sl > 0):
        raise ValueError(f"alpha_sl (sliding slip angle [rad]) must be finite and > 0, got {alpha_sl!r}")


def _check_characteristic(characteristic):
    if characteristic not in TYRE_CHARACTERISTICS:
        raise ValueError(f"characteristic must be one of {TYRE_CHARACTERISTICS}, got {characteristic!r}")


def _slip(alpha, alpha_sl, characteristic):
    """Validated (alpha', u = alpha'/alpha_sl) of the tyre laws."""
    _check_alpha_sl(alpha_sl)
    _check_characteristic(characteristic)
    a = np.asarray(alpha, dtype=float)
    return a, a / alpha_sl


def tyre_force(alpha, alpha_sl, characteristic="brush"):
    """Degressive side force ``F_y / C_Falpha`` [rad] at transient slip angle alpha' [rad].

    Parameters
    ----------
    alpha : float or array
        Transient slip angle alpha' [rad].
    alpha_sl : float
        Sliding slip angle [rad] (brush: full sliding from here on), > 0.
    characteristic : {"brush", "smooth"}
    """
    a, u = _slip(alpha, alpha_sl, characteristic)
    if characteristic == "smooth":
        return alpha_sl * np.tanh(u)
    au = np.abs(u)
    return np.where(au <= 1, a * (1 - au + u * u / 3), np.sign(a) * alpha_sl / 3)


def aligning_torque(alpha, alpha_sl, t=0.5, characteristic="brush"):
    """Degressive aligning torque ``M_z / (C_Falpha a_o)`` (negative for positive slip), small-slip ``-t alpha'``.

    Parameters
    ----------
    alpha : float or array
        Transient slip angle alpha' [rad].
    alpha_sl : float
        Sliding slip angle [rad], > 0.
    t : float
        Pneumatic trail t/a_o at small slip (6.10).
    characteristic : {"brush", "smooth"}
    """
    a, u = _slip(alpha, alpha_sl, characteristic)
    if characteristic == "smooth":
        return -t * a / (1 + u * u) ** 2
    au = np.abs(u)
    return np.where(au <= 1, -t * a * (1 - au) ** 3, 0.0)


def _first_harmonic(fun, amp, brk):
    """(1/(pi amp)) int_0^2pi fun(amp sin tau) sin tau dtau for odd fun = (4/(pi amp)) int_0^{pi/2}, split at brk.

    Vectorised over amplitudes ``amp`` (1-D); ``brk`` (same shape) is where the integrand has a kink
    (pi/2: none).  Gauss-Legendre on each smooth piece.
    """
    total = np.zeros(amp.shape)
    for lo, hi in ((np.zeros_like(brk), brk), (brk, np.full_like(brk, math.pi / 2))):
        half = 0.5 * (hi - lo)
        tau = half[:, None] * _GL_X[None, :] + (0.5 * (hi + lo))[:, None]
        s = np.sin(tau)
        total += half * np.sum(_GL_W[None, :] * fun(amp[:, None] * s) * s, axis=1)
    return 4.0 * total / (math.pi * amp)


def describing_tyre(alpha_amplitude, alpha_sl, e=0.0, t=0.5, characteristic="brush"):
    """Equivalent total aligning stiffness ``C*(alpha'_o)`` of (6.84) for ``f*(alpha') = e F_y - M_z``.

    First harmonic of ``f*`` on ``alpha' = alpha'_o sin tau`` (Gauss-Legendre, split where the brush model
    reaches full sliding, so exact to rounding).  Small amplitudes give ``e + t`` (``C_Falpha e + C_Malpha``).

    Parameters
    ----------
    alpha_amplitude : float or array
        alpha'_o [rad], > 0.
    alpha_sl : float
        Sliding slip angle [rad].
    e, t : float
        Caster and pneumatic trail [a_o].
    characteristic : {"brush", "smooth"}
    """
    _check_alpha_sl(alpha_sl)
    _check_characteristic(characteristic)
    amps = np.atleast_1d(np.asarray(alpha_amplitude, dtype=float))
    if np.any(~np.isfinite(amps)) or np.any(amps <= 0):
        raise ValueError(f"alpha_amplitude must be finite and > 0, got {alpha_amplitude!r}")

    def f(al):
        return e * tyre_force(al, alpha_sl, characteristic) - aligning_torque(al, alpha_sl, t, characteristic)

    flat = amps.ravel()
    brk = np.full(flat.shape, math.pi / 2)
    if characteristic == "brush":
        sliding = flat > alpha_sl
        brk[sliding] = np.arcsin(alpha_sl / flat[sliding])
    out = _first_harmonic(f, flat, brk)
    return out.reshape(np.shape(alpha_amplitude)) if np.ndim(alpha_amplitude) else float(out[0])


def describing_friction(psi_amplitude, omega_s, V, K, delta=0.0):
    """Equivalent damping and stiffness of dry friction with play: ``(k*, c*)`` of (6.85)-(6.87).

    ``k* = 4K/(pi omega psi_o) (1 - delta/psi_o)`` (time frequency ``omega = V omega_s``; (6.85) for
    delta = 0), ``c* = 4K/(pi psi_o) sqrt(delta/psi_o (1 - delta/psi_o))``; both 0 for ``psi_o <= delta``
    (the motion stays inside the play).  ``derivations/check_nonlinear.py`` derives them from the
    first-harmonic integrals of the friction element's moment.

    Parameters
    ----------
    psi_amplitude : float
        psi_o [rad], > 0.
    omega_s : float
        Path frequency omega_s [1/a_o], > 0.
    V : float
        Speed V_ (6.10), > 0.
    K : float
        Dry-friction moment (non-dimensional like c_psi), >= 0.
    delta : float
        Half the angle of play [rad], >= 0.
    """
    psi0, w = np.asarray(psi_amplitude, dtype=float), np.asarray(omega_s, dtype=float)
    if np.any(psi0 <= 0) or np.any(w <= 0) or V <= 0:
        raise ValueError("psi_amplitude, omega_s and V must be > 0")
    r = np.minimum(delta / psi0, 1.0)
    inside = psi0 <= delta
    k_star = np.where(inside, 0.0, 4 * K / (math.pi * V * w * psi0) * (1 - r))
    c_star = np.where(inside, 0.0, 4 * K / (math.pi * psi0) * np.sqrt(r * (1 - r)))
    if np.ndim(k_star) == 0:
        return float(k_star), float(c_star)
    return k_star, c_star


def _split_params(model, params, fifth_order=False):
    """(linear parameters, alpha_sl, K, delta, characteristic) with validation of the non-linear ones."""
    allowed = ("trailing_wheel", "yaw_lateral") if fifth_order else ("trailing_wheel",)
    if model.name not in allowed or model.kind == "delay":
        raise ValueError(f"non-linear shimmy is implemented for the third-order trailing_wheel (straight_tangent "
                         f"or single_point tyre){' and yaw_lateral (harmonic balance)' if fifth_order else ''}, "
                         f"got {model.key!r}")
    p = dict(params)
    characteristic = p.pop("characteristic", "brush")
    _check_characteristic(characteristic)
    alpha_sl = p.pop("alpha_sl", None)
    K = float(p.pop("K", 0.0))
    delta = float(p.pop("delta", 0.0))
    if alpha_sl is not None:
        _check_alpha_sl(alpha_sl)
    if not (np.isfinite(K) and K >= 0):
        raise ValueError(f"K (dry-friction moment, non-dimensional like c_psi) must be >= 0, got {K!r}")
    if not (np.isfinite(delta) and delta >= 0):
        raise ValueError(f"delta (half the angle of play [rad]) must be >= 0, got {delta!r}")
    if delta > 0 and K == 0:
        raise ValueError("delta (play) is in series with the dry friction: it needs K > 0")
    for name, value in p.items():
        if np.ndim(value) != 0:
            raise ValueError(f"parameter {name!r} must be a scalar here, got shape {np.shape(value)}")
    model.validate(**p)      # unknown names, domains, NaN
    full = {n: float(p[n]) if n in p else s.default for n, s in model.parameter_specs.items()}
    if full["V"] is None:
        raise ValueError("parameter 'V' (speed V_ of (6.10)) is required")
    if full.get("C_gyr", 0.0):
        raise ValueError("non-linear shimmy here covers C_gyr = 0")
    if model.name == "yaw_lateral" and delta > 0:
        raise ValueError("play (delta > 0) is implemented for the trailing_wheel only")
    return full, (float(alpha_sl) if alpha_sl is not None else None), K, delta, characteristic


def _geometry(model, p):
    """(lag point offset a, relaxation length) of the model's tyre."""
    if model.tyre == "single_point":
        return 0.0, p["sigma"] + p["a"]
    return p["a"], p["sigma"]


# ----------------------------------------------------------------------------- harmonic balance
def _equivalent(model, p, alpha_sl, K, delta, characteristic, psi0, omega):
    """Coefficients, minors of the equivalent linear system and alpha'_o at amplitudes psi0, frequencies omega."""
    a, sigma = _geometry(model, p)
    ratio = np.sqrt((1 + (a - p["e"]) ** 2 * omega ** 2) / (1 + sigma ** 2 * omega ** 2))   # (6.91)
    alpha0 = ratio * psi0
    C = describing_tyre(alpha0, alpha_sl, p["e"], p["t"], characteristic) if alpha_sl else p["e"] + p["t"] + 0 * psi0
    k_star, c_star = describing_friction(psi0, omega, p["V"], K, delta) if K > 0 else (0.0, 0.0)
    q = dict(p)
    q.update(t=C - p["e"], c_psi=p["c_psi"] + c_star, k=p["k"] + k_star)
    return model.coefficients(**q), model.hurwitz(**q), alpha0


def _illinois(f, lo, hi, flo, fhi, iters=40, rtol=1e-13):
    """Vectorised Illinois (modified regula falsi) on brackets [lo, hi] with f(lo), f(hi) of opposite signs."""
    side = np.zeros(lo.shape)
    for _ in range(iters):
        x = (lo * fhi - hi * flo) / (fhi - flo)
        x = np.where(np.isfinite(x), x, 0.5 * (lo + hi))
        fx = f(x)
        left = np.sign(fx) == np.sign(flo)
        # Illinois: halve the function value kept twice in a row
        flo_new = np.where(left, fx, np.where(side == -1, flo * 0.5, flo))
        fhi_new = np.where(~left, fx, np.where(side == 1, fhi * 0.5, fhi))
        lo, hi = np.where(left, x, lo), np.where(left, hi, x)
        flo, fhi = flo_new, fhi_new
        side = np.where(left, 1, -1)
        if np.all(np.abs(hi - lo) <= rtol * np.abs(hi)):
            break
    return np.where(np.abs(flo) < np.abs(fhi), lo, hi)


def _frequency(model, p, alpha_sl, K, delta, characteristic, psi0):
    """omega_s with omega^2 a_1 = a_3 ((6.90): p = i omega_s in the equivalent (6.88)), vectorised."""
    psi0 = np.asarray(psi0, dtype=float)

    def g(w):
        c, _, _ = _equivalent(model, p, alpha_sl, K, delta, characteristic, psi0, w)
        return w * w * c[..., 1] - c[..., 3]

    lo = np.full(psi0.shape, 1e-8)
    hi = np.full(psi0.shape, 1.0)
    glo, ghi = g(lo), g(hi)
    for _ in range(40):                      # bracket
        need = np.sign(ghi) == np.sign(glo)
        if not np.any(need):
            break
        hi = np.where(need, 2 * hi, hi)
        ghi = np.where(need, g(hi), ghi)
    ok = np.sign(ghi) != np.sign(glo)
    w = _illinois(g, lo, hi, glo, np.where(ok, ghi, -glo))
    return np.where(ok, w, np.nan)


def _hb_H2(model, p, alpha_sl, K, delta, ch, psi0):
    """H_2 (sign-normalised), omega_s and alpha'_o of the equivalent system at amplitudes psi0."""
    w = _frequency(model, p, alpha_sl, K, delta, ch, psi0)
    good = np.isfinite(w)
    wf = np.where(good, w, 1.0)
    c, H, alpha0 = _equivalent(model, p, alpha_sl, K, delta, ch, psi0, wf)
    return np.where(good, H[..., 1] * np.sign(c[..., 0]), np.nan), w, alpha0


def limit_cycles(model, psi_range=(1e-4, 1.0), n_grid=200, **params) -> list:
    """Every limit cycle of the non-linear trailing wheel by harmonic balance, (6.84)-(6.91).

    For each amplitude psi_o on a logarithmic grid the frequency follows from (6.90) and the amplitude ratio
    from (6.91); the limit cycles are the sign changes of the last Hurwitz determinant ``H_2`` of the
    equivalent linear system (the model's generated evaluator with ``t -> C* - e``, ``c_psi -> c_psi + c*``,
    ``k -> k + k*``), refined by bisection.  A cycle is stable where ``dH_2/dpsi_o > 0`` (text under (6.91)).

    The fifth-order ``yaw_lateral`` model (6.35)-(6.40) works the same way with ``H_4``: its tyre force and
    moment get separate describing functions ``N_F``, ``N_M`` (equivalent ``C_Falpha N_F``, ``C_Malpha N_M``,
    so the groups of (6.40) are rescaled: ``V/sqrt(N_F)``, ``t N_M/N_F``, ``c/N_F``, ``k/sqrt(N_F)``), and
    alpha'_o/psi_o comes from the eigenvector of the equivalent system at the crossing pair (fixed-point
    iteration); ``omega`` is then the path frequency ``omega_ / V``.  Dry friction ``K`` acts on the yaw rate;
    play is not available there.

    Parameters
    ----------
    model : Model
        ``ss.model("trailing_wheel")`` (or ``tyre="single_point"``), or ``ss.model("yaw_lateral")``.
    psi_range : (float, float)
        Amplitudes searched [rad].
    n_grid : int
        Grid points over psi_range.
    **params
        Linear parameters (``V`` required) and the non-linear ones: ``alpha_sl`` (sliding slip angle [rad];
        omitted: linear tyre), ``K`` (dry friction, like c_psi), ``delta`` (half the play [rad]),
        ``characteristic`` ("brush" or "smooth").

    Returns
    -------
    list of dict
        Sorted by amplitude: ``psi_amplitude`` [rad], ``alpha_amplitude`` [rad], ``omega`` (path frequency
        omega_s, 1/a_o), ``stable`` (bool), ``dH2`` (slope).
    """
    if model.name == "yaw_lateral":
        return _limit_cycles_fifth(model, psi_range, n_grid, params)
    p, alpha_sl, K, delta, ch = _split_params(model, params)
    lo, hi = psi_range
    if not (0 < lo < hi):
        raise ValueError(f"psi_range must satisfy 0 < lo < hi, got {psi_range!r}")
    psis = np.geomspace(lo, hi, int(n_grid))
    vals, _, _ = _hb_H2(model, p, alpha_sl, K, delta, ch, psis)
    idx = np.nonzero(np.isfinite(vals[:-1]) & np.isfinite(vals[1:]) & (np.sign(vals[:-1]) != np.sign(vals[1:])))[0]
    out = []
    if not len(idx):
        return out
    def f(logpsi):
        return _hb_H2(model, p, alpha_sl, K, delta, ch, np.exp(logpsi))[0]
    psi0 = np.exp(_illinois(f, np.log(psis[idx]), np.log(psis[idx + 1]), vals[idx], vals[idx + 1]))
    _, w, alpha0 = _hb_H2(model, p, alpha_sl, K, delta, ch, psi0)
    h = 1e-4 * psi0
    slope = (_hb_H2(model, p, alpha_sl, K, delta, ch, psi0 + h)[0] - _hb_H2(model, p, alpha_sl, K, delta, ch, psi0 - h)[0]) / (2 * h)
    for i in range(len(psi0)):
        out.append({"psi_amplitude": float(psi0[i]), "alpha_amplitude": float(alpha0[i]), "omega": float(w[i]),
                    "stable": bool(slope[i] > 0), "dH2": float(slope[i])})
    return out


def _fifth_equivalent(model, p, alpha_sl, K, ch, psi0, alpha0, omega):
    """Equivalent linear yaw_lateral parameters at amplitudes (psi0, alpha0) and time frequency omega_."""
    NF = describing_tyre(alpha0, alpha_sl, e=1.0, t=0.0, characteristic=ch) if alpha_sl else 1.0
    NM = describing_tyre(alpha0, alpha_sl, e=0.0, t=1.0, characteristic=ch) if alpha_sl else 1.0
    k_star = 4 * K / (math.pi * omega * psi0) if K > 0 else 0.0      # (6.85), non-dimensional time (6.40)
    r = math.sqrt(NF)
    q = dict(p)
    q.update(V=p["V"] / r, t=p["t"] * NM / NF, c_psi=p["c_psi"] / NF, c_y=p["c_y"] / NF, kappa=p["kappa"] / NF,
             k=(p["k"] + k_star) / r, k_y=p["k_y"] / r)
    return q, r


def _fifth_H4(model, p, alpha_sl, K, ch, psi0):
    """H_4 (sign-normalised) of the equivalent system, path frequency and alpha'_o at amplitude psi0."""
    from shimmy_sym.stability.tracing import crossing_frequency
    alpha0, omega = psi0, None
    n = model.order
    for _ in range(30):          # fixed point: alpha'_o from the mode shape of the equivalent system
        w_guess = omega if omega else 0.5
        q, r = _fifth_equivalent(model, p, alpha_sl, K, ch, psi0, alpha0, w_guess)
        a, H = model.coefficients(**q), model.hurwitz(**q)
        w2 = float(crossing_frequency(a, H))
        if not w2 > 0:
            return math.nan, math.nan, alpha0
        omega_eq = math.sqrt(w2)
        omega_new = omega_eq * r                        # back to the original time unit of (6.40)
        modes = model.mode_shapes(**q)
        best = min(modes, key=lambda md: abs(md["root"] - 1j * omega_eq))
        sh = best["shape"]
        ratio = abs(sh["alpha_t"] / sh["psi"]) if abs(sh["psi"]) > 0 else math.nan
        new = ratio * psi0
        done = omega is not None and abs(new - alpha0) <= 1e-12 * max(alpha0, 1e-300) and \
            abs(omega_new - omega) <= 1e-12 * omega_new
        alpha0, omega = new, omega_new
        if done or not math.isfinite(alpha0):
            break
    q, r = _fifth_equivalent(model, p, alpha_sl, K, ch, psi0, alpha0, omega)
    a, H = model.coefficients(**q), model.hurwitz(**q)
    return float(H[n - 2] * np.sign(a[0]) ** (n - 1)), omega / p["V"], alpha0


def _limit_cycles_fifth(model, psi_range, n_grid, params):
    p, alpha_sl, K, delta, ch = _split_params(model, params, fifth_order=True)
    lo, hi = psi_range
    if not (0 < lo < hi):
        raise ValueError(f"psi_range must satisfy 0 < lo < hi, got {psi_range!r}")
    psis = np.geomspace(lo, hi, int(n_grid))
    vals = np.array([_fifth_H4(model, p, alpha_sl, K, ch, x)[0] for x in psis])
    out = []
    for i in np.nonzero(np.isfinite(vals[:-1]) & np.isfinite(vals[1:]) & (np.sign(vals[:-1]) != np.sign(vals[1:])))[0]:
        def f(logpsi):
            return np.array([_fifth_H4(model, p, alpha_sl, K, ch, math.exp(x))[0] for x in np.atleast_1d(logpsi)])
        x = float(np.exp(_illinois(f, np.log(psis[i:i + 1]), np.log(psis[i + 1:i + 2]), vals[i:i + 1],
                                   vals[i + 1:i + 2], iters=30, rtol=1e-10))[0])
        _, w, alpha0 = _fifth_H4(model, p, alpha_sl, K, ch, x)
        h = 1e-4 * x
        slope = (_fifth_H4(model, p, alpha_sl, K, ch, x + h)[0] - _fifth_H4(model, p, alpha_sl, K, ch, x - h)[0]) / (2 * h)
        out.append({"psi_amplitude": x, "alpha_amplitude": float(alpha0), "omega": float(w), "stable": bool(slope > 0),
                    "dH2": float(slope)})
    return out


# ----------------------------------------------------------------------------- simulation
@dataclass
class Trajectory:
    """A simulated motion of the non-linear trailing wheel (non-dimensional distance s/a_o).

    Attributes
    ----------
    s, psi, dpsi, alpha : ndarray
        Distance, yaw angle [rad], dpsi/ds, transient slip angle alpha' [rad].
    friction : ndarray
        Moment of the dry-friction element on the wheel (non-dimensional like c_psi).
    mode : ndarray of str
        Friction state per sample ("slide+", "slide-", "stick", "gap"; "smooth" with the tanh law).
    params : dict
    """

    s: np.ndarray
    psi: np.ndarray
    dpsi: np.ndarray
    alpha: np.ndarray
    friction: np.ndarray
    mode: np.ndarray
    params: dict

    def amplitude(self, last=0.2) -> float:
        """Half the peak-to-peak yaw angle over the last fraction ``last`` of the run [rad].

        Parameters
        ----------
        last : float
            Fraction of the distance (0 < last <= 1).
        """
        sel = self.s >= self.s[-1] - last * (self.s[-1] - self.s[0])
        return 0.5 * float(np.ptp(self.psi[sel]))


def simulate(model, psi0, distance, dpsi0=0.0, alpha0=0.0, friction="event", epsilon=1e-3, n_out=20001,
             unbalance=0.0, wheel_radius=None, phi0=None, **params) -> Trajectory:
    """Time-domain (path-domain) simulation of the non-linear third-order trailing wheel.

    ``V^2 psi'' = -(k V + kappa*) psi' - c_psi psi - (e F(alpha') - M(alpha')) - m_f``,
    ``sigma alpha'' + alpha' = psi + (e - a) psi'`` (6.11), ``' = d/ds``.  Dry friction ``m_f``:

    * ``friction="event"`` (default): exact stick-slip by events - sliding (``m_f = K sgn psi'``), sticking
      (``psi' = 0`` while the other moments stay within ``+-K``), and with play ``delta`` a gap mode in which
      the friction element rests until the wheel reaches it again;
    * ``friction="tanh"``: ``m_f = K tanh(psi'/epsilon)`` (no play); it approaches the event model as epsilon
      shrinks.

    Parameters
    ----------
    model : Model
        ``ss.model("trailing_wheel")``; or ``ss.model("yaw_lateral")`` (fifth order, (6.35)-(6.40), from the
        generated mechanism ``generated/yaw_lateral.mechanism.casadi``: states psi, psi', y, y', v1 in the
        time of (6.40); dry friction there only with ``friction="tanh"``, no play, no unbalance; the result
        is reported against the distance ``s = V_ t_``).
    psi0 : float
        Initial yaw angle [rad].
    distance : float
        Distance to travel [a_o], > 0.
    dpsi0, alpha0 : float
        Initial dpsi/ds and alpha' [rad].
    friction : {"event", "tanh"}
    epsilon : float
        Regularisation of the tanh law [rad per a_o].
    n_out : int
        Output samples.
    unbalance : float
        Wheel unbalance: a yaw moment ``unbalance * V^2 * sin(s / wheel_radius)`` (centrifugal, rotating
        with the wheel; non-dimensional like c_psi per V^2), 0: none.
    wheel_radius : float, optional
        Wheel radius r/a_o (needed with unbalance): the forcing path frequency is 1/r.
    phi0 : float, optional
        Initial position of the friction element (with play; default: the middle of the clearance).
    **params
        As for :func:`limit_cycles` (linear and non-linear parameters).
    """
    from scipy.integrate import solve_ivp
    if model.name == "yaw_lateral":
        return _simulate_fifth(model, psi0, distance, dpsi0, friction, epsilon, n_out, params)
    p, alpha_sl, K, delta, ch = _split_params(model, params)
    if unbalance and not (wheel_radius is not None and np.isfinite(wheel_radius) and wheel_radius > 0):
        raise ValueError(f"unbalance needs wheel_radius r/a_o > 0, got {wheel_radius!r}")
    if not np.isfinite(unbalance):
        raise ValueError(f"unbalance must be finite, got {unbalance!r}")
    if not (np.isfinite(distance) and distance > 0):
        raise ValueError(f"distance must be finite and > 0 [a_o], got {distance!r}")
    if friction not in ("event", "tanh"):
        raise ValueError(f"friction must be 'event' or 'tanh', got {friction!r}")
    if friction == "tanh" and delta > 0:
        raise ValueError("the tanh friction law has no play: use friction='event' with delta > 0")
    if not (epsilon > 0):
        raise ValueError(f"epsilon must be > 0, got {epsilon!r}")
    a, sigma = _geometry(model, p)
    V2, damp, c_psi, e, t = p["V"] ** 2, p["k"] * p["V"] + p["kappa"], p["c_psi"], p["e"], p["t"]

    def tyre_moment(al):
        if alpha_sl is None:
            return (e + t) * al
        return float(e * tyre_force(al, alpha_sl, ch) - aligning_torque(al, alpha_sl, t, ch))

    U = float(unbalance) * V2
    inv_r = 1.0 / wheel_radius if unbalance else 0.0
    clock = [0.0]      # the current distance, for the forcing (set by the right-hand sides and events)

    def other(x):
        """Moment on the wheel without friction (V^2 psi'' = other - m_f)."""
        force = U * math.sin(clock[0] * inv_r) if U else 0.0
        return -damp * x[1] - c_psi * x[0] - tyre_moment(x[2]) + force

    def lag(x):
        return (x[0] + (e - a) * x[1] - x[2]) / sigma

    s_out = np.linspace(0.0, float(distance), int(n_out))
    if friction == "tanh" or K == 0:
        def rhs(s, x):
            clock[0] = s
            mf = K * math.tanh(x[1] / epsilon) if K else 0.0
            return [x[1], (other(x) - mf) / V2, lag(x)]
        sol = solve_ivp(rhs, (0.0, float(distance)), [psi0, dpsi0, alpha0], method="LSODA", rtol=1e-10,
                        atol=1e-13, t_eval=s_out)
        X = sol.y
        mf = K * np.tanh(X[1] / epsilon) if K else np.zeros_like(X[1])
        out = Trajectory(sol.t, X[0], X[1], X[2], mf, np.array(["smooth"] * len(sol.t)), dict(params))
        out.final_state = np.array([X[0, -1], X[1, -1], X[2, -1], X[0, -1]])
        return out
    return _simulate_events(p, psi0, dpsi0, alpha0, float(distance), s_out, K, delta, other, lag, V2, params,
                            clock, phi0)


def _simulate_events(p, psi0, dpsi0, alpha0, distance, s_out, K, delta, other, lag, V2, params, clock, phi0=None):
    """Hybrid stick-slip simulation; state x = (psi, psi', alpha', phi) with phi the friction element."""
    from scipy.integrate import solve_ivp
    tol = dict(rtol=1e-10, atol=1e-13)
    # with play the friction element starts in the middle of the clearance
    x = np.array([psi0, dpsi0, alpha0, psi0 if phi0 is None else phi0], dtype=float)
    clock[0] = 0.0
    mode = _initial_mode(x, K, delta, other)
    s = 0.0
    segs = []
    n_switch = stalled = 0
    while s < distance and n_switch < 200000:
        rhs, events = _mode_system(mode, K, delta, other, lag, V2, clock)
        sol = solve_ivp(rhs, (s, distance), x, events=events, dense_output=True, method="LSODA", **tol)
        segs.append((s, sol.t[-1], sol.sol, mode))
        if sol.status != 1:
            break
        which = next(i for i, te in enumerate(sol.t_events) if len(te))
        s_new = float(sol.t_events[which][0])
        stalled = stalled + 1 if s_new <= s else 0
        if stalled > 50:
            raise RuntimeError(f"stick-slip switching does not advance at s = {s:.6g} (mode {mode}): a chattering "
                               "point; try friction='tanh'")
        s = s_new
        x = np.array(sol.y_events[which][0], dtype=float)
        clock[0] = s
        mode, x = _switch(mode, which, x, K, delta, other)
        n_switch += 1
    # sample the pieces
    psi, dpsi, alpha, fr = (np.full(len(s_out), np.nan) for _ in range(4))
    md = np.empty(len(s_out), dtype=object)
    for lo, hi, dense, m in segs:
        sel = (s_out >= lo) & (s_out <= hi)
        if not np.any(sel):
            continue
        X = dense(s_out[sel])
        psi[sel], dpsi[sel], alpha[sel] = X[0], X[1], X[2]
        if m == "stick":
            dpsi[sel] = 0.0
            fr[sel] = [_at(clock, sv, other, X[:, i]) for i, sv in enumerate(s_out[sel])]   # friction carries the rest
        else:
            fr[sel] = {"slide+": K, "slide-": -K, "gap": 0.0}[m]
        md[sel] = m
    keep = s_out <= segs[-1][1]
    out = Trajectory(s_out[keep], psi[keep], dpsi[keep], alpha[keep], fr[keep], md[keep].astype(str), dict(params))
    out.final_state = x            # (psi, psi', alpha', phi) at the end, for continued runs
    return out


def _at(clock, s, f, x):
    clock[0] = s
    return f(x)


def _initial_mode(x, K, delta, other):
    if x[1] > 0:
        return "slide+" if delta == 0 else "gap"
    if x[1] < 0:
        return "slide-" if delta == 0 else "gap"
    m = other(x)
    if delta > 0:
        return "gap"
    if abs(m) <= K:
        return "stick"
    return "slide+" if m > 0 else "slide-"


def _mode_system(mode, K, delta, other, lag, V2, clock):
    """Right-hand side and terminal events of one friction mode (every function sets the forcing clock)."""
    base = _mode_functions(mode, K, delta, other, lag, V2)
    rhs, events = base

    def timed(f):
        def g(s, x):
            clock[0] = s
            return f(s, x)
        for attr in ("terminal", "direction"):
            if hasattr(f, attr):
                setattr(g, attr, getattr(f, attr))
        return g
    return timed(rhs), [timed(ev) for ev in events]


def _mode_functions(mode, K, delta, other, lag, V2):
    if mode == "stick":
        def rhs(s, x):
            return [0.0, 0.0, lag(x), 0.0]

        def up(s, x):
            return other(x) - K
        up.terminal, up.direction = True, 1

        def down(s, x):
            return other(x) + K
        down.terminal, down.direction = True, -1
        evs = [up, down]
        if delta > 0:   # sticking against one side of the play: released when the moment pulls away
            def release(s, x):
                return other(x) * np.sign(x[0] - x[3])
            release.terminal, release.direction = True, -1
            evs.append(release)
        return rhs, evs
    if mode in ("slide+", "slide-"):
        sign = 1.0 if mode == "slide+" else -1.0

        def rhs(s, x):
            return [x[1], (other(x) - sign * K) / V2, lag(x), x[1]]   # the element moves with the wheel

        def stop(s, x):
            return x[1]
        stop.terminal, stop.direction = True, -sign
        return rhs, [stop]
    # gap: no friction moment, the element rests
    def rhs(s, x):
        return [x[1], other(x) / V2, lag(x), 0.0]

    def hit_up(s, x):
        return x[0] - x[3] - delta
    hit_up.terminal, hit_up.direction = True, 1

    def hit_down(s, x):
        return x[0] - x[3] + delta
    hit_down.terminal, hit_down.direction = True, -1
    return rhs, [hit_up, hit_down]


def _switch(mode, which, x, K, delta, other):
    """The mode after an event (and the state, with the friction element placed exactly at contact)."""
    m = other(x)
    if mode in ("slide+", "slide-"):
        x[1] = 0.0
        if delta > 0:
            # pushing side: the wheel sticks if the moment still pushes into the element within K, else gap
            pushing = 1.0 if mode == "slide+" else -1.0
            if m * pushing > 0 and abs(m) <= K:
                return "stick", x
            return "gap", x
        if abs(m) <= K:
            return "stick", x
        return ("slide+" if m > 0 else "slide-"), x
    if mode == "stick":
        if which == 2:          # released from the contact side into the gap
            return "gap", x
        new = "slide+" if which == 0 else "slide-"
        if delta > 0 and np.sign(x[0] - x[3]) != (1.0 if new == "slide+" else -1.0):
            return "gap", x     # breaking away from the contact: into the play
        return new, x
    # gap -> contact
    side = 1.0 if which == 0 else -1.0
    x[3] = x[0] - side * delta
    if x[1] * side > 0:
        return ("slide+" if side > 0 else "slide-"), x
    if abs(m) <= K and m * side > 0:
        return "stick", x
    return "gap", x


def unbalance_sweep(model, speeds, unbalance, wheel_radius, distance=3000.0, psi0=1e-3, progress=False,
                    **params) -> list:
    """Response to wheel unbalance along a quasi-static speed sweep (Figs 6.30-6.31 analogue).

    Each speed starts from the final state of the previous one (so sweeping up and down shows the
    hysteresis).  Per speed: the envelope of the amplitude over the last third (``psi_max``, ``psi_min``:
    largest and smallest local peak of ``|psi|``) and whether the motion is synchronous (single frequency: the peak amplitudes vary by
    less than 5 %) or a beat (two frequencies).

    Parameters
    ----------
    model : Model
    speeds : array_like
        V_ values in sweep order.
    unbalance : float
        Unbalance coefficient (moment ``unbalance V^2 sin(s/r)``).
    wheel_radius : float
        r/a_o.
    distance : float
        Distance simulated per speed [a_o].
    psi0 : float
        Initial yaw angle of the first run.
    progress : bool
        tqdm progress bar.
    **params
        Linear and non-linear parameters (not V).
    """
    speeds = [float(v) for v in np.asarray(speeds, dtype=float)]
    state = np.array([psi0, 0.0, 0.0, psi0])
    it = speeds
    if progress:
        from tqdm.auto import tqdm
        it = tqdm(speeds, desc="unbalance sweep", leave=False)
    out = []
    for V in it:
        tr = simulate(model, state[0], distance, dpsi0=state[1], alpha0=state[2], phi0=state[3], n_out=30001,
                      unbalance=unbalance, wheel_radius=wheel_radius, **{**params, "V": V})
        state = tr.final_state
        sel = tr.s >= tr.s[-1] * 2 / 3
        x = np.abs(tr.psi[sel])          # peaks of |psi|: the amplitude, also for a beat
        peaks = x[1:-1][(x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:])]
        if len(peaks) < 2:
            hi = lo = 0.5 * float(np.ptp(x))
        else:
            hi, lo = float(peaks.max()), float(peaks.min())
        out.append({"V": V, "psi_max": hi, "psi_min": lo, "synchronous": bool(hi - lo <= 0.05 * max(hi, 1e-12)),
                    "forcing_omega": 1.0 / wheel_radius})
    return out


@functools.lru_cache(maxsize=None)
def _mechanism():
    """The generated yaw_lateral mechanism (derivations/derive_mechanism.py), loaded once."""
    import casadi as ca
    from shimmy_sym.numeric.paths import generated_dir, read_generated_text
    return ca.Function.deserialize(read_generated_text(generated_dir() / "yaw_lateral.mechanism.casadi"))


def _simulate_fifth(model, psi0, distance, dpsi0, friction, epsilon, n_out, params):
    """Non-linear yaw_lateral: the generated mechanism with the degressive tyre and tanh friction."""
    from scipy.integrate import solve_ivp
    p, alpha_sl, K, delta, ch = _split_params(model, params, fifth_order=True)
    if K > 0 and friction != "tanh":
        raise ValueError("dry friction in the fifth-order simulation needs friction='tanh' (event-based "
                         "stick-slip is implemented for the trailing_wheel)")
    if not (np.isfinite(distance) and distance > 0):
        raise ValueError(f"distance must be finite and > 0 [a_o], got {distance!r}")
    fn = _mechanism()
    pv = np.array([p[n] for n in model.parameter_specs], dtype=float)
    t = p["t"]
    V = p["V"]

    def tyre(al):
        if alpha_sl is None:
            return al, -t * al
        return float(tyre_force(al, alpha_sl, ch)), float(aligning_torque(al, alpha_sl, t, ch))

    def rhs(_, x):
        al = x[4] / p["sigma"]
        F, M = tyre(al)
        dx = np.array(fn(x, [F, M], pv)[0]).ravel()
        if K:
            dx[1] -= K * math.tanh(x[1] / (epsilon * V))      # K tanh(dpsi/ds / epsilon), dpsi/ds = psi'/V
        return dx

    T_end = float(distance) / V                      # s = V_ t_
    tt = np.linspace(0.0, T_end, int(n_out))
    sol = solve_ivp(rhs, (0.0, T_end), [psi0, dpsi0 * V, 0.0, 0.0, 0.0], method="LSODA", rtol=1e-10,
                    atol=1e-13, t_eval=tt)
    X = sol.y
    alpha = X[4] / p["sigma"]
    fr = K * np.tanh(X[1] / (epsilon * V)) if K else np.zeros_like(alpha)
    out = Trajectory(sol.t * V, X[0], X[1] / V, alpha, fr, np.array(["smooth"] * len(sol.t)), dict(params))
    out.final_state = X[:, -1]
    out.y = X[2]
    return out


def initial_condition_sweep(model, psi0_values, distance=3000.0, progress=False, **params) -> list:
    """Settled amplitude from each initial yaw angle: which attractor (rest or which limit cycle) it reaches.

    Parameters
    ----------
    model : Model
    psi0_values : array_like
        Initial yaw angles [rad] (other states zero).
    distance : float
        Distance simulated from each [a_o].
    progress : bool
        tqdm progress bar.
    **params
        As for :func:`simulate`.

    Returns
    -------
    list of dict
        ``psi0``, ``amplitude`` (last 10 % of the run), ``final_mode`` (friction state at the end; "stick" = at
        rest), ``final_psi``.
    """
    values = [float(v) for v in np.atleast_1d(np.asarray(psi0_values, dtype=float))]
    it = values
    if progress:
        from tqdm.auto import tqdm
        it = tqdm(values, desc="initial conditions", leave=False)
    out = []
    for psi0 in it:
        tr = simulate(model, psi0, distance, **params)
        out.append({"psi0": psi0, "amplitude": tr.amplitude(0.1), "final_mode": str(tr.mode[-1]),
                    "final_psi": float(tr.psi[-1])})
    return out
