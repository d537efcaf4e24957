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

__all__ = ["TYRE_MODELS", "tyre_response", "work_per_cycle", "zero_energy_circle", "mode_phasors"]

#: tyre models with a frequency response here (the exact stretched string: later)
TYRE_MODELS = ("straight_tangent", "single_point", "von_schlippe")


def _check_lengths(a, sigma, t):
    for name, value, positive in (("a", a, False), ("sigma", sigma, True), ("t", t, False)):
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
    tyre : {"straight_tangent", "single_point", "von_schlippe"}
    omega_s : float or array
        Path frequency [1/a_o] (``2 pi / lambda``), > 0.
    a, sigma, t : float
        Half contact length, relaxation length, pneumatic trail [a_o].
    """
    if tyre not in TYRE_MODELS:
        raise ValueError(f"tyre must be one of {TYRE_MODELS} (the exact string is not available "
                         f"yet), got {tyre!r}")
    _check_lengths(a, sigma, t)
    w = np.asarray(omega_s, dtype=float)
    if not np.all(np.isfinite(w)) or np.any(w <= 0):
        raise ValueError(f"omega_s (path frequency 2 pi/lambda) must be finite and > 0, got {omega_s!r}")
    if tyre == "von_schlippe" and np.any(np.asarray(a) <= 0):
        raise ValueError("the Von Schlippe model needs a half contact length a > 0")
    return _responses_at(tyre, 1j * w, a, sigma, t)   # harmonic motion: d/ds -> i omega_s


def _responses_at(tyre, p, a, sigma, t):
    """Tyre responses at a complex path Laplace variable p (d/ds -> p); p = i omega_s is the harmonic case.

    Straight tangent / single point: alpha' from the lag (6.7).  Von Schlippe: leading point with the lag
    (6.7), trailing point on the road path of the leading point one contact length 2a earlier (e^(-2 a p)),
    straight contact line, forces normalised to C_Falpha and t: F_y = C_Falpha (v1 + v2) / (2 (sigma + a)),
    M_z = t C_Falpha (v1 - v2) / (2 a).
    """
    if tyre == "von_schlippe":
        out = []
        for psi_in, y_in in ((1.0, 0.0), (0.0, 1.0)):
            v = (psi_in * (1 - a * p) - p * y_in) / (p + 1 / sigma)
            y1 = y_in + a * psi_in + v
            v2 = y1 * np.exp(-2 * a * p) - (y_in - a * psi_in)
            out.append(((v + v2) / (2 * (sigma + a)), t * (v - v2) / (2 * a)))
        (A, C), (B, D) = out
        return A, B, C, D
    offset, relax = (a, sigma) if tyre == "straight_tangent" else (0.0, sigma + a)
    A = (1 - offset * p) / (1 + relax * p)
    B = -p / (1 + relax * p)
    return A, B, -t * A, -t * B


def work_per_cycle(tyre: str, eta, xi, wavelength, a=1.0, sigma=3.0, t=0.5):
    """Work per cycle ``W / (a_m^2 C_Falpha)`` done by F_y and M_z' on the wheel, (6.69) (> 0: energy flows in).

    Parameters
    ----------
    tyre : {"straight_tangent", "single_point", "von_schlippe"}
    eta : float or array
        Amplitude ratio of ybar to psi [a_o per rad], (6.67)-(6.68).
    xi : float or array
        Phase lead of ybar with respect to psi [rad].
    wavelength : float or array
        Wavelength of the motion [a_o], > 0.
    a, sigma, t : float
        Tyre lengths [a_o].
    """
    lam = np.asarray(wavelength, dtype=float)
    A, B, C, D = tyre_response(tyre, 2 * np.pi / lam, a, sigma, t)
    z = np.asarray(eta) * np.exp(1j * np.asarray(xi))
    return np.pi * np.imag((A + B * z) * np.conj(z) + C + D * z)


def zero_energy_circle(tyre: str, wavelength, a=1.0, sigma=3.0, t=0.5):
    """Besselink's zero-energy circle (6.74)-(6.75) in the (x_p, y_p) plane of (6.72): ``(x_c, y_c, radius)``.

    A mode whose phasor ``eta e^(i xi)`` lies inside the circle of its wavelength draws energy from the
    road (W > 0): without damping it is unstable.  Every circle passes through ``x_p = -(sigma + a)`` and
    ``x_p = t`` (straight tangent, text under (6.75)).

    Parameters
    ----------
    tyre : {"straight_tangent", "single_point", "von_schlippe"}
    wavelength : float or array
        Wavelength lambda [a_o], > 0.
    a, sigma, t : float
        Half contact length, relaxation length, pneumatic trail [a_o].

    Returns
    -------
    (x_c, y_c, radius) : floats or arrays, lengths in units of a_o
    """
    lam = np.asarray(wavelength, dtype=float)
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

    ``eta e^(i xi) = ybar / psi`` of the mode (lengths in a_o), from :meth:`~shimmy_sym.model.Model.mode_shapes`;
    the wavelength is ``2 pi V_ / omega_`` (time roots) or ``2 pi / omega_s_`` (path roots); the circle is
    that of the model's tyre (straight tangent or single point) with the model's a, sigma, t.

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
    if model.name not in ("trailing_wheel", "yaw_lateral"):
        raise ValueError(f"mode_phasors needs a model with a tyre, ybar and psi (trailing_wheel, yaw_lateral); "
                         f"got {model.name!r}")
    tyre = model.tyre or "straight_tangent"
    p = {n: (params[n] if n in params else s.default) for n, s in model.parameter_specs.items()}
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
