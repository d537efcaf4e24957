"""The book's printed formulas, transcribed from the (OCR) seed text - the claims to check.

Nothing here is used to compute results: these are only compared with what the
pipeline derives.  OCR noise has been read back to the book's notation
(``c_w`` -> c_psi, ``Y`` -> V, ``zeta_L`` -> zeta_h) and each such reading is noted.
"""
import sympy as sp

from shimmy_sym.symbolic.models import parameter_symbol as _p

a, sigma, t, e, V, k, kappa, c_psi = (_p(n) for n in ("a", "sigma", "t", "e", "V", "k", "kappa", "c_psi"))


def yl():
    return tuple(_p(n) for n in ("c_y", "m", "beta", "zeta", "f"))


def eq_6_13():
    """(6.13) coefficients [a0..a3] in p."""
    D = k * V + kappa
    return [sigma * V**2, V**2 + sigma * D, D + sigma * c_psi + (e + t) * (e - a), e + t + c_psi]


def eq_6_19():
    D = k * V + kappa
    a2 = D + sigma * c_psi + (e + t) * (e - a)
    return a2 * (V**2 + sigma * D) - sigma * V**2 * (e + t + c_psi)


def eq_6_20():
    return (e + t) * (e - a - sigma)


def eq_6_21():
    return kappa + sigma * c_psi + (e + t) * (e - a)


def detachment_threshold():
    """Text below (6.21): unstable area detaches when sigma c_psi + kappa* > (t - a)^2/4 + t a."""
    return (t - a)**2 / 4 + t * a


def eq_6_22():
    D = k * V + kappa
    return (e + t + c_psi) / (V**2 + sigma * D)


def eq_6_42():
    """(6.42) coefficients with f = k_y = 0 (OCR: 'Y' in a5 read as V)."""
    c_y, m, beta, zeta, _ = yl()
    D = k + kappa / V
    return [
        m * sigma,
        m * V + m * sigma * D,
        m * sigma * c_psi + sigma * c_y + zeta + m * (e + t) * (e - a) + sigma * (m * beta * V)**2 + m * D * V,
        m * c_psi * V + c_y * V + m * (e + t) * V + (zeta + sigma * c_y) * D + (a + zeta * t - m * beta * V**2) * m * beta * V,
        (sigma * c_y + zeta) * c_psi + (e + t) * (e - a) * c_y + m * beta * V**2 + c_y * D * V,
        c_y * (c_psi + e + t) * V,
    ]


def eq_6_46_48():
    """(6.46)-(6.48): a5/(c_y V), H2/(m^2 V), H4/(m^3 V^2) without damping and gyroscopic coupling."""
    c_y, m, *_ = yl()
    H2n = (e + t) * (e - a - sigma) + 1 / m
    cstar = c_psi - c_y / m
    return [c_psi + e + t, H2n, (e + t) * cstar * (cstar * (e - a - sigma) + H2n)]


def eq_6_50():
    """(6.50): stability boundary c_y = m (e + t) + 1/(e - a - sigma), for e > a + sigma."""
    c_y, m, *_ = yl()
    return m * (e + t) + 1 / (e - a - sigma)


def eq_6_51_53():
    """(6.51) c_y,crit and (6.53) e_c with i_z = 1/sqrt(m) (6.52)."""
    _, m, *_ = yl()
    i_z = 1 / sp.sqrt(m)
    return m * (a + sigma + t + 2 * i_z), a + sigma + i_z


def eq_6_55_59():
    """(6.55) c_psi1, (6.56) H2 condition, (6.58) c_psi2, (6.59) c_psi3 for f = e."""
    c_y, m, *_ = yl()
    c1 = -(e + t)
    h2 = 1 / m - (sigma + a) * t  # (6.56): i_z^2 = 1/m > (sigma + a) t
    c2 = (1 - e * c_y) / (m * (sigma + a)) + c_y / m + c_y * e * (sigma + a) - c_y * e**2 - t
    c3 = c_y * (e + t) * (1 - e * m * t) / (m * t)
    return c1, h2, c2, c3


def eq_6_60_62():
    c_y, m, *_ = yl()
    i_z2 = 1 / m
    return -i_z2 / (sigma + a), t / (c_y * (sigma + a + t)), i_z2 / t


#: Table 6.1 (Fig. 6.7, c_y = 2, beta_gyr = 0.2, e = 0.5, (6.43)): V, omega, lambda, 1/lambda, |ybar/(a psi)|
TABLE_6_1 = [
    (1.24, 0.50, 15.5, 0.065, 0.45),
    (4.45, 0.84, 33.3, 0.030, 0.14),
    (9.60, 2.40, 25.2, 0.040, 2.51),
    (28.50, 4.50, 39.8, 0.025, 1.64),
]
