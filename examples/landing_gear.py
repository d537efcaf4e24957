"""Seventh-order main landing gear (text under Fig. 6.19; Besselink 2000, Van der Valk 1993), as a user model.

Degrees of freedom: strut lateral deflection y at the axle, axle yaw psi, axle roll phi, and the tyre
lateral deflection v_1 of the straight-tangent model: order 2 + 2 + 2 + 1 = 7.  The c.g. of the swivelling
part is at the wheel centre, a distance f = e behind the strut axis (as in the text).  Two tyres on an axle
of track width b: their cornering and aligning stiffnesses add up, and yawing the axle slips them
longitudinally (slip stiffness C_kappa each), a yaw damping moment -(C_kappa b^2 / 2) psi'/V.  The wheels
spin at V/r; their polar inertia couples yaw and roll (gyroscopic moments I_p V/r).

Lagrange's equations with T = m (y' - e psi')^2 / 2 + I_z psi'^2 / 2 + I_x phi'^2 / 2, springs c_y, c_psi,
c_phi, dampers k_y, k_psi, k_phi, and the tyre force F_y acting at the contact centre, whose lateral
displacement is ybar = y - e psi - r phi.

The book gives no numbers: the defaults below are an illustrative, physically sensible set for the main
gear of a mid-size civil aircraft (SI units), not Besselink's data.

Use: ``shimmy chart examples/landing_gear.py:landing_gear --x V=5:100 --y e=-0.2:0.4 -o gear.png``
"""
import sympy as sp

from shimmy_sym.symbolic import define as D

t = D.TIME


def landing_gear(tyre_kind: str = "straight_tangent"):
    """The model definition (ModelDefinition) of the seventh-order landing gear."""
    P = D.parameter
    m = P("m", 500.0, "[kg]", "mass moving laterally with the axle", "positive")
    I_z = P("I_z", 60.0, "[kg m^2]", "yaw moment of inertia of the swivelling part about its c.g.", "positive")
    I_x = P("I_x", 80.0, "[kg m^2]", "roll moment of inertia of axle and wheels", "positive")
    I_p = P("I_p", 30.0, "[kg m^2]", "polar moment of inertia of the two wheels", "nonnegative")
    r = P("r", 0.6, "[m]", "wheel radius", "positive")
    e = P("e", 0.1, "[m]", "mechanical trail (c.g. offset f = e)", "real")
    b = P("b", 0.6, "[m]", "track width", "nonnegative")
    c_y = P("c_y", 2.0e6, "[N/m]", "lateral stiffness of the strut at the axle", "positive")
    k_y = P("k_y", 2.0e3, "[N s/m]", "lateral structural damping", "nonnegative")
    c_psi = P("c_psi", 5.0e4, "[N m/rad]", "yaw (torsional) stiffness of the gear", "real")
    k_psi = P("k_psi", 3.0e2, "[N m s/rad]", "yaw damping", "nonnegative")
    c_phi = P("c_phi", 3.0e6, "[N m/rad]", "roll stiffness", "positive")
    k_phi = P("k_phi", 2.0e3, "[N m s/rad]", "roll damping", "nonnegative")
    C_F = P("C_Falpha", 6.0e5, "[N/rad]", "cornering stiffness of the two tyres", "positive")
    C_M = P("C_Malpha", 6.0e4, "[N m/rad]", "aligning stiffness of the two tyres (t = 0.1 m)", "real")
    C_k = P("C_kappa", 2.0e5, "[N]", "longitudinal slip stiffness of one tyre", "nonnegative")
    a = P("a", 0.2, "[m]", "half contact length", "positive")
    sigma = P("sigma", 0.6, "[m]", "relaxation length", "positive")
    V = P("V", None, "[m/s]", "forward speed", "positive")
    y, psi, phi, ybar = D.state("y"), D.state("psi", r"\psi"), D.state("phi", r"\varphi"), D.state("ybar", r"\bar{y}")
    tyre = D.tyre(psi, ybar, V, a=a, sigma=sigma, C_Falpha=C_F, C_Malpha=C_M, kind=tyre_kind)
    d = sp.Derivative
    gyro = I_p * V / r
    eqs = [
        ("LG1", sp.Eq(m * (d(y, t, 2) - e * d(psi, t, 2)) + k_y * d(y, t) + c_y * y, tyre.F_y)),
        ("LG2", sp.Eq(-m * e * (d(y, t, 2) - e * d(psi, t, 2)) + I_z * d(psi, t, 2) + k_psi * d(psi, t)
                      + c_psi * psi + gyro * d(phi, t),
                      -e * tyre.F_y + tyre.M_z - C_k * b ** 2 / 2 * d(psi, t) / V)),
        ("LG3", sp.Eq(I_x * d(phi, t, 2) + k_phi * d(phi, t) + c_phi * phi - gyro * d(psi, t), -r * tyre.F_y)),
        ("LG4", sp.Eq(ybar, y - e * psi - r * phi)),
        *tyre.equations,
    ]
    return D.define_model(
        "landing_gear", eqs, [y, psi, phi, ybar, *tyre.unknowns],
        [m, I_z, I_x, I_p, r, e, b, c_y, k_y, c_psi, k_psi, c_phi, k_phi, C_F, C_M, C_k, a, sigma, V],
        title="Main landing gear: yaw, strut lateral deflection, axle roll, straight-tangent tyre (order 7)",
        citation="text under Fig. 6.19; Lagrange equations LG1-LG4 with (6.2)-(6.7)")
