"""The fifth-order yaw + lateral system (6.35)-(6.40) as a first-order ODE with the tyre force and moment
as inputs, for the non-linear simulation of Sec. 6.5.

From the model's own equations (shimmy_sym.symbolic.models.yaw_lateral): the constitutive tyre laws (6.2)
and (6.4) are replaced by inputs ``F_y = C_Falpha F^`` and ``M_z' = C_Falpha a_o M^`` (the tread-width term
(6.5) stays), the system is written in the non-dimensional time and lengths of (6.40), and solved for
``psi'', y'', v_1'`` (and the algebraic unknowns) by :mod:`shimmy_sym.symbolic.mechanism`; this script writes it.  Output: ``yaw_lateral.mechanism.casadi``, a Function
``(x[5] = psi, psi', y, y', v1; tyre[2] = F^, M^; p[14]) -> (dx[5], alpha')``.
"""
from __future__ import annotations

import json
from pathlib import Path

from shimmy_sym.symbolic.mechanism import mechanism_function

from derivations._common import header, write_text

SCRIPT = "derivations/derive_mechanism.py"


def main(out: Path) -> list[Path]:
    fn, dx, alpha, defn = mechanism_function()
    meta = {"_header": header(SCRIPT, "").strip(), "function": "yaw_lateral.mechanism.casadi",
            "states": ["psi", "dpsi", "y", "dy", "v_1"], "inputs": ["F_y / C_Falpha", "M_z' / (C_Falpha a_o)"],
            "parameters": [p.name for p in defn.parameters], "time": "non-dimensional time of (6.40)",
            "dx": [str(e) for e in dx], "alpha": str(alpha)}
    return [write_text(out / "yaw_lateral.mechanism.casadi", header(SCRIPT) + fn.serialize() + "\n"),
            write_text(out / "yaw_lateral.mechanism.json", json.dumps(meta, indent=1, sort_keys=True) + "\n")]
