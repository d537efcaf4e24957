"""Energy flow from the road into a shimmying wheel, Section 6.4.1: work per cycle, zero-energy circles,
mode-shape phasors.

On a harmonic motion of the wheel plane, ``psi = a_m sin(theta)`` and ``ybar = a_m eta sin(theta + xi)``
((6.67)-(6.68), ``theta = omega_s s``), a massless tyre answers with ``F_y`` and ``M_z`` whose complex
amplitudes are linear in the phasors ``psi^ = 1`` and ``z = eta e^(i xi) = x_p + i y_p`` (6.72):
``F^ = A + B z``, ``M^ = C + D z`` (amplitudes per ``a_m C_Falpha``).  The work per cycle (6.69) is then
``W / (a_m^2 C_Falpha) = pi Im(F^ conj(z) + M^)``, i.e.

    W / (pi a_m^2 C_Falpha) = Im(B) (x_p^2 + y_p^2) + (Im A + Im D) x_p + (Re D - Re A) y_p + Im C,

a circle in the (x_p, y_p) plane for every wavelength: Besselink's zero-energy circle (6.73)-(6.75) where
``W = 0``.  For the straight-tangent tyre ``A = (1 - i a w)/(1 + i sigma w)``, ``B = -i w/(1 + i sigma w)``
(the response (6.70) of (6.7)), ``C = -t A``, ``D = -t B`` ((6.2), (6.4)); the single contact point is the
same with ``a = 0`` and relaxation length ``sigma + a``.  ``derivations/check_energy.py`` derives these
from the tyre equations and checks (6.70)-(6.75).  All lengths are in units of ``a_o`` (non-dimensional).

No sympy here.
"""
from __future__ import annotations

import math

import numpy as np

from shimmy_sym.numeric.base import require_model
from shimmy_sym.numeric.geometry import lag_geometry
from shimmy_sym.numeric.registry import POLYNOMIAL_TYRES, TYRE_MODELS

__all__ = ["TYRE_MODELS", "tyre_response", "work_per_cycle", "zero_energy_circle", "mode_phasors", "energy_balance"]

#: tyre models with a frequency response here


def _real(name: str, value):
    """``value`` as a float array; a ``TypeError`` naming the argument for anything that is not real numbers."""
    if isinstance(value, (str, bytes)) or value is None or isinstance(value, np.ma.MaskedArray):
        raise TypeError(f"{name} must be a real number or array, got {value!r}")
    try:
        return np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be a real number or array, got {value!r}") from None


def _check_lengths(a, sigma, t):
    for name, value, positive in (("a", a, False), ("sigma", sigma, True), ("t", t, False)):
        value = _real(name, value)
        if not np.all(np.isfinite(value)):
            raise ValueError(f"{name} must be finite, got {value!r}")
        if positive and np.any(np.asarray(value) <= 0):
            raise ValueError(f"{name} must be > 0, got {value!r}")
        if name == "a" and np.any(np.asarray(value) < 0):
            raise ValueError(f"a must be >= 0, got {value!r}")


def tyre_response(tyre: str, omega_s, a=1.0, sigma=3.0, t=0.5):
    """Complex responses ``(A, B, C, D)`` of ``F_y = A psi + B ybar`` and ``M_z = C psi + D ybar`` (per C_Falpha).

    Parameters
    ----------
    tyre : {"straight_tangent", "single_point", "von_schlippe", "exact_string"}
    omega_s : float or array
        Path frequency [1/a_o] (``2 pi / lambda``), > 0.
    a, sigma, t : float
        Half contact length, relaxation length, pneumatic trail [a_o].
    """
    if not isinstance(tyre, str) or tyre not in TYRE_MODELS:
        raise ValueError(f"tyre must be one of {TYRE_MODELS}, got {tyre!r}")
    _check_lengths(a, sigma, t)
    w = _real("omega_s", omega_s)
    if not np.all(np.isfinite(w)) or np.any(w <= 0):
        raise ValueError(f"omega_s (path frequency 2 pi/lambda) must be finite and > 0, got {omega_s!r}")
    if tyre in ("von_schlippe", "exact_string") and np.any(np.asarray(a) <= 0):
        raise ValueError(f"the {tyre} model needs a half contact length a > 0")
    return _responses_at(tyre, 1j * w, a, sigma, t)   # harmonic motion: d/ds -> i omega_s


def _string_trail(a, sigma):
    """Trail of the stretched string with a straight contact line (:func:`shimmy_sym.symbolic.delay.string_trail`)."""
    return a * (sigma ** 2 + a * sigma + a ** 2 / 3) / (sigma + a) ** 2


def _responses_at(tyre, p, a, sigma, t):
    """Tyre responses at a complex path Laplace variable p (d/ds -> p); p = i omega_s is the harmonic case.

    Straight tangent / single point: alpha' from the lag (6.7).  Von Schlippe: leading point with the lag
    (6.7), trailing point on the road path of the leading point one contact length 2a earlier (e^(-2 a p)),
    straight contact line, forces normalised to C_Falpha and t: F_y = C_Falpha (v1 + v2) / (2 (sigma + a)),
    M_z = t C_Falpha (v1 - v2) / (2 a).
    """
    if tyre == "exact_string":
        # whole contact line v(x) = y1 e^{-(a - x) p} - ybar - x psi; string forces, moment scaled to trail t
        E = np.exp(-2 * a * p)
        cc = 1.0 / (2 * (sigma + a) ** 2)                      # c_c / C_Falpha (steady state)
        t_string = _string_trail(a, sigma)
        # patch integrals int e^{-(a-x)p} dx = (1 - E)/p and int x e^{-(a-x)p} dx = a(1 + E)/p - (1 - E)/p^2;
        # Taylor series in z = 2ap where |z| is small (the closed forms cancel catastrophically there)
        z = 2 * a * p
        small = np.abs(z) < 1e-2
        with np.errstate(all="ignore"):
            I0 = np.where(small, 2 * a * (1 - z / 2 + z ** 2 / 6 - z ** 3 / 24 + z ** 4 / 120), (1 - E) / p)
            I1 = np.where(small, 4 * a ** 2 * (z / 12 - z ** 2 / 24 + z ** 3 / 80 - z ** 4 / 360),
                          a * (1 + E) / p - (1 - E) / p ** 2)
        out = []
        for psi_in, y_in in ((1.0, 0.0), (0.0, 1.0)):
            v = (psi_in * (1 - a * p) - p * y_in) / (p + 1 / sigma)
            y1 = y_in + a * psi_in + v
            v2 = y1 * E - (y_in - a * psi_in)
            int_v = y1 * I0 - 2 * a * y_in
            int_xv = y1 * I1 - 2 * a ** 3 / 3 * psi_in
            F = cc * (sigma * (v + v2) + int_v)
            M = cc * (sigma * (sigma + a) * (v - v2) + int_xv) * t / t_string
            out.append((F, M))
        (A, C), (B, D) = out
        return A, B, C, D
    if tyre == "von_schlippe":
        out = []
        for psi_in, y_in in ((1.0, 0.0), (0.0, 1.0)):
            v = (psi_in * (1 - a * p) - p * y_in) / (p + 1 / sigma)
            y1 = y_in + a * psi_in + v
            v2 = y1 * np.exp(-2 * a * p) - (y_in - a * psi_in)
            out.append(((v + v2) / (2 * (sigma + a)), t * (v - v2) / (2 * a)))
        (A, C), (B, D) = out
        return A, B, C, D
    offset, relax = lag_geometry(tyre, a, sigma)
    A = (1 - offset * p) / (1 + relax * p)
    B = -p / (1 + relax * p)
    return A, B, -t * A, -t * B


def work_per_cycle(tyre: str, eta, xi, wavelength, a=1.0, sigma=3.0, t=0.5):
    """Work per cycle ``W / (a_m^2 C_Falpha)`` done by F_y and M_z' on the wheel, (6.69) (> 0: energy flows in).

    Parameters
    ----------
    tyre : {"straight_tangent", "single_point", "von_schlippe", "exact_string"}
    eta : float or array
        Amplitude ratio of ybar to psi [a_o per rad], (6.67)-(6.68).
    xi : float or array
        Phase lead of ybar with respect to psi [rad].
    wavelength : float or array
        Wavelength of the motion [a_o], > 0.
    a, sigma, t : float
        Tyre lengths [a_o].
    """
    lam = _real("wavelength", wavelength)
    if not np.all(np.isfinite(lam)) or np.any(lam <= 0):
        raise ValueError(f"wavelength must be finite and > 0, got {wavelength!r}")
    A, B, C, D = tyre_response(tyre, 2 * np.pi / lam, a, sigma, t)
    z = _real("eta", eta) * np.exp(1j * _real("xi", xi))
    return np.pi * np.imag((A + B * z) * np.conj(z) + C + D * z)


def zero_energy_circle(tyre: str, wavelength, a=1.0, sigma=3.0, t=0.5):
    """Besselink's zero-energy circle (6.74)-(6.75) in the (x_p, y_p) plane of (6.72): ``(x_c, y_c, radius)``.

    A mode whose phasor ``eta e^(i xi)`` lies inside the circle of its wavelength draws energy from the
    road (W > 0): without damping it is unstable.  Every circle passes through ``x_p = -(sigma + a)`` and
    ``x_p = t`` (straight tangent, text under (6.75)).

    Parameters
    ----------
    tyre : {"straight_tangent", "single_point", "von_schlippe", "exact_string"}
    wavelength : float or array
        Wavelength lambda [a_o], > 0.
    a, sigma, t : float
        Half contact length, relaxation length, pneumatic trail [a_o].

    Returns
    -------
    (x_c, y_c, radius) : floats or arrays, lengths in units of a_o
    """
    lam = _real("wavelength", wavelength)
    if not np.all(np.isfinite(lam)) or np.any(lam <= 0):
        raise ValueError(f"wavelength must be finite and > 0, got {wavelength!r}")
    A, B, C, D = tyre_response(tyre, 2 * np.pi / lam, a, sigma, t)
    q = B.imag                                   # coefficient of x_p^2 + y_p^2
    xc = -(A.imag + D.imag) / (2 * q)
    yc = -(D.real - A.real) / (2 * q)
    radius = np.sqrt(xc ** 2 + yc ** 2 - C.imag / q)
    return xc, yc, radius


def mode_phasors(model, **params) -> list:
    """Mode-shape phasors ``(eta, xi)`` of the oscillatory modes of a model, and whether each lies inside
    its zero-energy circle (Figs 6.21-6.23).

    ``eta e^(i xi) = ybar / psi`` of the mode (lengths in a_o), from :meth:`~shimmy_sym.numeric.polynomial.Model.mode_shapes`
    (or :meth:`~shimmy_sym.numeric.delay.DelayModel.mode_shapes` for the memory tyres: the rightmost roots,
    ``Re p > -1``); the wavelength is ``2 pi V_ / omega_`` (time roots) or ``2 pi / omega_s_`` (path roots);
    the circle is that of the model's tyre (straight tangent, single point, Von Schlippe or exact string)
    with the model's a, sigma, t (``tyre_forces="string"``: the string's own trail
    ``a (sigma^2 + a sigma + a^2/3) / (sigma + a)^2``).

    ``inside`` is the book's construction: the harmonic work (6.69) at the mode's wavelength is positive.
    It is exact *on* the stability boundary (there W = 0 and Re = 0 together) and agrees with the sign of
    the real part near it, but a strongly damped or growing mode is not harmonic and may lie inside yet
    decay (e.g. yaw_lateral at e = -0.75, V = 1, c_y = 1: inside, damping ratio 0.5).
    ``energy_inflow`` evaluates the same work on the actual motion ``e^(lambda t)`` (tyre responses at the
    complex root): for an undamped model with positive mechanical energy (c_psi, c_y >= 0) the mechanical
    energy obeys ``2 Re(lambda) <E> = <P_tyre>``, so it agrees with the sign of the real part everywhere -
    provided every other force is conservative (with both a c.g. offset f and gyroscopic coupling beta_gyr
    the coupling of (6.37)-(6.38) leaves a non-skew term f m beta V psi').

    Parameters
    ----------
    model : Model
        ``trailing_wheel`` or ``yaw_lateral`` (a model with ybar and psi and a tyre).
    **params
        Scalar parameter values.

    Returns
    -------
    list of dict
        Per oscillatory mode (positive frequency), least damped first: ``root``, ``eta``, ``xi`` [rad],
        ``wavelength`` [a_o], ``inside`` (bool), ``energy_inflow`` (bool), ``circle`` (x_c, y_c, radius).
    """
    require_model(model)
    if model.name not in ("trailing_wheel", "yaw_lateral"):
        raise ValueError(f"mode_phasors needs a model with a tyre, ybar and psi (trailing_wheel, yaw_lateral); "
                         f"got {model.name!r}")
    tyre = model.tyre or "straight_tangent"
    p = {n: (params[n] if n in params else s.default) for n, s in model.parameter_specs.items()}
    if "t" not in p:    # memory tyre with the string's own force law: its trail is the string's
        p["t"] = _string_trail(p["a"], p["sigma"])
    out = []
    for mode in model.mode_shapes(**params):
        root = mode["root"]
        if root.imag <= 1e-12 * max(abs(root), 1e-300):
            continue
        shape = mode["shape"]
        if abs(shape["psi"]) == 0:
            continue
        r = shape["ybar"] / shape["psi"]
        if model.variable == "p":
            wavelength = 2 * math.pi / root.imag
        else:
            wavelength = 2 * math.pi * float(p["V"]) / root.imag
        xc, yc, radius = zero_energy_circle(tyre, wavelength, a=p["a"], sigma=p["sigma"], t=p["t"])
        inside = bool(math.hypot(r.real - xc, r.imag - yc) < radius)
        # exact test at the mode's own complex root: mean tyre power on the growing/decaying motion
        p_path = root if model.variable == "p" else root / float(p["V"])
        A, B, C, D = _responses_at(tyre, p_path, p["a"], p["sigma"], p["t"])
        power = float(np.real((A + B * r) * np.conj(p_path * r) + (C + D * r) * np.conj(p_path)))
        out.append({"root": root, "eta": abs(r), "xi": math.atan2(r.imag, r.real), "wavelength": wavelength,
                    "inside": inside, "energy_inflow": power > 0, "circle": (float(xc), float(yc), float(radius))})
    return out


def energy_balance(model, distance, psi0=0.01, x0=None, **params) -> dict:
    """Energy flow of Sec. 6.4.2 along a simulated trajectory of the linear trailing wheel, (6.76)-(6.83).

    The motion is integrated from the model's own state-space realisation in the path coordinate
    (:meth:`~shimmy_sym.numeric.polynomial.Model.state_space` with ``time=False``, outputs psi, ybar, F_y, v1), together
    with the four energy integrals as quadrature states (per ``C_Falpha a_o``, s in units of a_o):

    * driving energy ``dE = F_y psi ds`` (6.80),
    * excitation work ``dW = (F_y dybar/ds + M_z dpsi/ds) ds`` (6.78),
    * tyre potential energy ``dU = (F_y (psi - dybar/ds) - M_z dpsi/ds - F_y alpha') ds`` (6.79),
    * dissipation ``dD = F_y alpha' ds`` (6.76)-(6.77),

    with ``alpha' = v1/sigma`` (6.6) and ``M_z = -t F_y - kappa* dpsi/ds`` ((6.3)-(6.5)).  The balance
    (6.81) ``E = W + U + D`` holds by construction of (6.79); what the trajectory tests is the rest:
    with the lag (6.7), ``dU/ds = d/ds(sigma alpha'^2 / 2) + (a + t) alpha' dpsi/ds``, so over a cycle
    ``U = (a + t) oint alpha' dpsi`` (``U_closed_form``), which is **not** zero unless alpha' and psi are in
    phase (the text before (6.82) says U = 0 over a cycle; see docs/energy.md); and ``W`` equals the work
    of the steer damping ``(k V + kappa*) oint psi'^2 ds`` plus the change of the wheel's own energy.

    Parameters
    ----------
    model : Model
        ``ss.model("trailing_wheel")`` (straight tangent or single point; C_gyr = 0).
    distance : float
        Travelled distance s/a_o to simulate, > 0.
    psi0 : float
        Initial yaw angle [rad] (other states zero) unless ``x0`` is given.
    x0 : array, optional
        Initial state of the realisation.
    **params
        Scalar parameter values.

    Returns
    -------
    dict
        ``s`` (samples), ``E``, ``W``, ``U``, ``D`` (cumulative, arrays), ``residual`` (max |E - W - U - D| /
        max |E|), ``U_closed_form`` (the expression above, array), ``damper_work`` (array),
        ``mechanical_energy`` (``V^2 psi'^2/2 + c_psi psi^2/2``, array).
    """
    from scipy.integrate import solve_ivp
    require_model(model)
    if model.name != "trailing_wheel" or model.tyre not in POLYNOMIAL_TYRES:
        raise ValueError(f"energy_balance needs the trailing_wheel with straight_tangent or single_point tyre, "
                         f"got {model.key!r}")
    if not (np.isfinite(distance) and distance > 0):
        raise ValueError(f"distance must be a finite travelled distance > 0 [a_o], got {distance!r}")
    p = {n: (params[n] if n in params else s.default) for n, s in model.parameter_specs.items()}
    if p.get("C_gyr", 0.0):
        raise ValueError("energy_balance covers C_gyr = 0 (the gyroscopic couple is not a tyre force of 6.4.2)")
    A, _, C, _ = model.state_space(time=False, **params)
    a, sigma = lag_geometry(model.tyre, p["a"], p["sigma"])   # offset and relaxation length of the lag
    t, kap, V, k, c_psi = p["t"], p["kappa"], p["V"], p["k"], p["c_psi"]
    CA = C @ A
    n = A.shape[0]

    def outputs(x):
        psi, ybar, F, v1 = C @ x
        dpsi, dybar = CA[0] @ x, CA[1] @ x
        alpha = v1 / sigma
        M = -t * F - kap * dpsi
        return psi, ybar, F, alpha, dpsi, dybar, M

    def rhs(s, z):
        x = z[:n]
        psi, ybar, F, alpha, dpsi, dybar, M = outputs(x)
        return np.concatenate([A @ x, [F * psi, F * dybar + M * dpsi, F * (psi - dybar) - M * dpsi - F * alpha,
                                       F * alpha, (k * V + kap) * dpsi ** 2, (a + t) * alpha * dpsi]])

    if x0 is None:
        # psi = psi0 at rest: solve C[0] x = psi0 with psi' = ybar' = v1 = 0 (least squares on the realisation)
        rows = np.vstack([C[0], CA[0], C[3]])
        x0 = np.linalg.lstsq(rows, np.array([psi0, 0.0, 0.0]), rcond=None)[0]
    z0 = np.concatenate([np.asarray(x0, dtype=float), np.zeros(6)])
    s = np.linspace(0.0, float(distance), 4001)
    sol = solve_ivp(rhs, (0.0, float(distance)), z0, method="DOP853", rtol=1e-12, atol=1e-15, t_eval=s)
    X = sol.y[:n]
    E, W, U, D, damper, cross = sol.y[n:]
    alpha = (C[3] @ X) / sigma
    dpsi = CA[0] @ X
    psi = C[0] @ X
    U_closed = 0.5 * sigma * (alpha ** 2 - alpha[0] ** 2) + cross
    mech = 0.5 * V ** 2 * dpsi ** 2 + 0.5 * c_psi * psi ** 2
    scale = max(np.max(np.abs(E)), 1e-300)
    return {"s": sol.t, "E": E, "W": W, "U": U, "D": D, "residual": float(np.max(np.abs(E - W - U - D)) / scale),
            "U_closed_form": U_closed, "damper_work": damper, "mechanical_energy": mech}
