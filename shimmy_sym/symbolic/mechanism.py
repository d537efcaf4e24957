"""The fifth-order yaw + lateral system (6.35)-(6.40) as a first-order ODE with the tyre force and moment
as inputs, for the non-linear simulation of Sec. 6.5.

From the model's own equations (:func:`shimmy_sym.symbolic.models.yaw_lateral`): the constitutive tyre laws
(6.2) and (6.4) are replaced by inputs ``F_y = C_Falpha F^`` and ``M_z' = C_Falpha a_o M^`` (the tread-width
term (6.5) stays), the system is written in the non-dimensional time and lengths of (6.40), and solved for
``psi'', y'', v_1'`` (and the algebraic unknowns).
"""
from __future__ import annotations

import casadi as ca
import sympy as sp

from shimmy_sym.symbolic.codegen import to_casadi
from shimmy_sym.symbolic.models import CFa, TIME, Iz_d, a_o, yaw_lateral

__all__ = ["mechanism", "mechanism_function"]


def mechanism():
    """The mechanism's ODE: ``(states, inputs, dx, alpha', parameter symbols, definition)`` (sympy).

    Returns
    -------
    tuple
        State symbols, the two input symbols, derivative expressions, the transient slip angle alpha', the
        parameter symbols and the :class:`~shimmy_sym.symbolic.symbols.ModelDefinition`.
    """
    defn = yaw_lateral()
    T = sp.sqrt(Iz_d / (CFa * a_o))                       # time unit of (6.40)
    names = [str(u.func) for u in defn.unknowns]
    scale = {"psi": 1, "y": a_o, "ybar": a_o, "F_y": CFa, "M_z": CFa * a_o, "alpha_t": 1, "v_1": a_o}
    Fin, Min = sp.symbols("F_in M_in", real=True)
    sym = {}
    for u, n in zip(defn.unknowns, names):
        for order in range(3):
            sym[(n, order)] = sp.Symbol(f"{n}_{order}", real=True)
    eqs = []
    equations = list(defn.equations)
    # the lag (6.7) needs dybar/dt: add the derivative of the kinematic constraint (6.39)
    equations += [("6.39'", sp.Eq(eq.lhs.diff(TIME), eq.rhs.diff(TIME))) for label, eq in defn.equations
                  if label == "6.39"]
    for label, eq in equations:
        if label == "6.2":
            eq = sp.Eq(eq.lhs, CFa * Fin)
        elif label == "6.3-6.5":
            # M_z = M_z' + M_z*; replace the linear M_z' = -C_Malpha alpha' by the input, keep (6.5)
            Mz = eq.lhs
            psi = defn.unknowns[names.index("psi")]
            kappa_term = [t for t in sp.Add.make_args(eq.rhs) if t.has(sp.Derivative)]
            eq = sp.Eq(Mz, CFa * a_o * Min + sp.Add(*kappa_term))
            assert all(t.has(psi.diff(TIME)) for t in kappa_term)
        expr = eq.lhs - eq.rhs
        repl = {}
        for dv in sorted(expr.atoms(sp.Derivative), key=lambda v: -v.derivative_count):
            n = str(dv.expr.func)
            repl[dv] = scale[n] * sym[(n, dv.derivative_count)] / T**dv.derivative_count
        expr = expr.xreplace(repl)
        expr = expr.xreplace({u: scale[n] * sym[(n, 0)] for u, n in zip(defn.unknowns, names)})
        eqs.append(sp.expand(expr.xreplace(defn.nondimensional)))
    unknowns = [sym[("psi", 2)], sym[("y", 2)], sym[("v_1", 1)], sym[("ybar", 0)], sym[("ybar", 1)], sym[("F_y", 0)],
                sym[("M_z", 0)], sym[("alpha_t", 0)]]
    sol = sp.solve(eqs, unknowns, dict=True)[0]
    states = [sym[("psi", 0)], sym[("psi", 1)], sym[("y", 0)], sym[("y", 1)], sym[("v_1", 0)]]
    dx = [sym[("psi", 1)], sp.simplify(sol[sym[("psi", 2)]]), sym[("y", 1)], sp.simplify(sol[sym[("y", 2)]]),
          sp.simplify(sol[sym[("v_1", 1)]])]
    alpha = sp.simplify(sol[sym[("alpha_t", 0)]])
    params = [defn.symbols[p.name] for p in defn.parameters]
    allowed = set(states) | {Fin, Min} | set(params)
    for e in dx + [alpha]:
        extra = e.free_symbols - allowed
        if extra:
            raise ValueError(f"mechanism: reference quantities {sorted(map(str, extra))} do not cancel")
    return states, (Fin, Min), dx, alpha, params, defn


def mechanism_function():
    """casadi Function ``(x[5] = psi, psi', y, y', v1; tyre[2] = F^, M^; p) -> (dx[5], alpha')`` and the definition.

    Returns
    -------
    (casadi.Function, dx, alpha, ModelDefinition)
    """
    states, inputs, dx, alpha, params, defn = mechanism()
    x = ca.SX.sym("x", 5)
    u = ca.SX.sym("tyre", 2)
    p = ca.SX.sym("p", len(params))
    m = {**dict(zip(states, [x[i] for i in range(5)])), inputs[0]: u[0], inputs[1]: u[1],
         **{s: p[i] for i, s in enumerate(params)}}
    cache: dict = {}
    fn = ca.Function("yaw_lateral_mechanism", [x, u, p],
                     [ca.vertcat(*[to_casadi(e, m, cache) for e in dx]), to_casadi(alpha, m, cache)],
                     ["x", "tyre", "p"], ["dx", "alpha"])
    return fn, dx, alpha, defn
