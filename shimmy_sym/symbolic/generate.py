"""Files of one derived model variant: evaluators, C code, metadata and LaTeX (shared by ``make derive``
for the book's models and by :func:`shimmy_sym.symbolic.define.build` for user models).

Everything here is deterministic (no timestamps, sorted JSON) so regenerating gives identical bytes.
"""
from __future__ import annotations

import json
import threading
import re
from dataclasses import asdict

import casadi
import sympy as sp

from shimmy_sym.symbolic.codegen import (BLOCK, SMALL_BLOCK, boundary_function, c_source, evaluator_function,
                                         laplace_function, mapped_function, quasi_function,
                                         delay_matrix_function)
from shimmy_sym.symbolic.delay import delay_symbol
from shimmy_sym.symbolic.kernel import KERNEL_BLOCK, KernelUnsupported, kernel_source
from shimmy_sym.symbolic.pipeline import coefficient_symbols, generic_hurwitz_minors, matrix_polynomial
from shimmy_sym.symbolic.symbols import LATEX_NAMES, p_dist

__all__ = ["header", "tex", "tex_text", "latex_entries", "variant_files", "delay_variant_files"]


def header(script: str, comment: str = "#", job: str = "make derive") -> str:
    """'Do not edit' header naming the script and tool versions (no timestamp).

    Parameters
    ----------
    script : str
        The script or function that writes the file.
    comment : str
        Comment marker of the file's language (``"#"``, ``"//"``, ``"%"``, ``""``).
    job : str
        What runs the script.
    """
    lines = [
        f"GENERATED FILE - DO NOT EDIT. Written by {script} ({job}).",
        f"sympy {sp.__version__}, casadi {casadi.__version__}.",
    ]
    return "".join(f"{comment} {line}\n" for line in lines)


def tex(expr) -> str:
    """LaTeX of a sympy expression with the book's symbol names.

    Parameters
    ----------
    expr : sympy.Expr
    """
    return sp.latex(expr, symbol_names=LATEX_NAMES)


#: latex_entries per derived model (``derive`` returns one cached object per variant; the expanded minors'
#: factorisation is the costly part and both the evaluator metadata and the LaTeX document need it)
_LATEX_ENTRIES: dict = {}
_LATEX_LOCK = threading.Lock()


def latex_entries(d) -> dict:
    """LaTeX of the polynomial, coefficients, minors and governing conditions.

    Parameters
    ----------
    d : DerivedModel
    """
    with _LATEX_LOCK:
        hit = _LATEX_ENTRIES.get(id(d))
    if hit is not None and hit[0] is d:
        return dict(hit[1])
    out = _latex_entries(d)
    with _LATEX_LOCK:
        _LATEX_ENTRIES[id(d)] = (d, out)     # keeps d alive, so its id is not reused
    return dict(out)


def _latex_entries(d) -> dict:
    v = d.variable
    n = d.order
    a = coefficient_symbols(n)
    names = {ai: f"a_{{{i}}}" for i, ai in enumerate(a)}
    out = {"char_poly": " + ".join(f"a_{{{i}}} {tex(v**(n - i)) if n - i else ''}".strip()
                                   for i in range(n + 1)) + " = 0"}
    for i, c in enumerate(d.coefficients):
        out[f"a{i}"] = tex(c)
    for k, h in enumerate(generic_hurwitz_minors(n), start=1):
        out[f"H{k}"] = sp.latex(h, symbol_names=names)
        if n <= 3:  # expanded forms are only readable for low order
            out[f"H{k}_expanded"] = tex(sp.factor(sp.expand(h.xreplace(dict(zip(a, d.coefficients))))))
    out["equations"] = r" \\ ".join(f"{tex(eq.lhs)} = {tex(eq.rhs)} \\quad ({num})"
                                    for num, eq in d.definition.equations)
    gov = [c for c in d.conditions if c.status == "governing"]
    out["conditions"] = r",\quad ".join(
        (f"{c.name[0]}_{{{c.name[1:]}}} > 0") for c in gov)
    return out


def variant_files(d, script: str, default_tyre=None, job: str = "make derive") -> dict:
    """Text of every file of one derived variant, by path relative to the output folder.

    Parameters
    ----------
    d : DerivedModel
    script : str
        Named in the headers.
    default_tyre : str, optional
        Default tyre of the model family (metadata).
    job : str
        What runs the script (headers).

    Returns
    -------
    dict
        ``{"<key>.casadi": ..., "c/<key>.c": ..., "c/<key>.kernel.c": ... (the structure-of-arrays kernel,
        :mod:`shimmy_sym.symbolic.kernel`), "<key>.boundary.casadi": ..., "c/<key>.boundary.c": ...,
        "<key>.laplace.casadi": ... (if the matrix has no non-public symbols), "<key>.json": ...}``.
    """
    defn = d.definition
    key = defn.key
    cname = re.sub(r"\W", "_", key)
    fn = evaluator_function(d, cname)
    mapped = mapped_function(fn, BLOCK)
    small = fn.map(f"{fn.name()}_map{SMALL_BLOCK}", "serial", SMALL_BLOCK, [], [])
    files = {
        f"{key}.casadi": header(script, job=job) + fn.serialize() + "\n",
        f"c/{key}.c": header(script, "//", job=job) + c_source(mapped, small),
    }
    try:
        kernel = kernel_source(fn, cname + "_kernel")
    except KernelUnsupported:      # an operation without a C translation: the evaluator path only
        kernel = None
    else:
        files[f"c/{key}.kernel.c"] = header(script, "//", job=job) + kernel
    bfn = boundary_function(d, cname + "_boundary")
    files[f"{key}.boundary.casadi"] = header(script, job=job) + bfn.serialize() + "\n"
    files[f"c/{key}.boundary.c"] = header(script, "//", job=job) + c_source(bfn)
    laplace = None
    try:
        matrix_polynomial(defn)
    except ValueError:  # e.g. rigid_wheel: its matrix keeps m_A, eliminated only from the determinant (6.29)-(6.31)
        pass
    else:
        lfn, degrees = laplace_function(d, cname + "_laplace")
        files[f"{key}.laplace.casadi"] = header(script, job=job) + lfn.serialize() + "\n"
        laplace = {"function": f"{key}.laplace.casadi", "degrees": degrees,
                   "unknowns": [str(u.func) for u in defn.unknowns],
                   "equations": [num for num, _ in defn.equations]}
    meta = {
        "_header": header(script, "", job=job).strip(),
        "key": key, "name": defn.name, "tyre": defn.tyre, "default_tyre": default_tyre,
        "title": defn.title, "citation": defn.citation,
        "order": d.order, "variable": str(d.variable), "variable_meaning": defn.variable_meaning,
        "parameters": [asdict(p) for p in defn.parameters],
        "function": f"{key}.casadi", "c_source": f"c/{key}.c",
        "mapped_name": mapped.name(), "block": BLOCK,
        "small_mapped_name": small.name(), "small_block": SMALL_BLOCK,
        "boundary_function": f"{key}.boundary.casadi", "boundary_c_source": f"c/{key}.boundary.c",
        "boundary_name": bfn.name(),
        "kernel_c_source": f"c/{key}.kernel.c" if kernel is not None else None,
        "kernel_name": cname + "_kernel" if kernel is not None else None, "kernel_block": KERNEL_BLOCK,
        "laplace": laplace,
        "coefficients": [str(c) for c in d.coefficients],
        "conditions": [{"name": c.name, "status": c.status, "reason": c.reason} for c in d.conditions],
        "latex": latex_entries(d),
    }
    files[f"{key}.json"] = json.dumps(meta, indent=1, sort_keys=True) + "\n"
    return files


def tex_text(text: str) -> str:
    """Plain text for LaTeX text mode (escape the characters that would start math or break the run).

    Parameters
    ----------
    text : str
    """
    for ch, rep in (("\\", r"\textbackslash{}"), ("_", r"\_"), ("&", r"\&"), ("%", r"\%"), ("#", r"\#"),
                    ("^", r"\^{}"), ("$", r"\$")):
        text = text.replace(ch, rep)
    return text


def delay_variant_files(q, script: str, job: str = "make derive", matrix=None) -> tuple[dict, dict]:
    """Generated files of a delay (memory-tyre) variant: ``{relative path: text}`` and its metadata.

    ``<key>.quasi.casadi`` (the coefficients of the quasi-polynomial and their Jacobian), its C source
    ``c/<key>.quasi.c``, ``<key>.laplace.casadi`` (the Laplace matrix ``M(p, E)`` for the mode shapes,
    if ``matrix`` is given) and ``<key>.json``.

    Parameters
    ----------
    q : QuasiPolynomial
        From :func:`shimmy_sym.symbolic.delay.derive_quasi_polynomial`.
    matrix : DelayMatrix, optional
        From :func:`shimmy_sym.symbolic.delay.derive_delay_matrix` (same variant).
    script : str
        The script named in the "do not edit" headers.
    job : str
        The job named in the headers.
    """
    tyre, forces = q.definition.tyre, q.definition.tyre_forces
    defn = q.definition
    key = defn.key
    fn, shape = quasi_function(q, key.replace("-", "_") + "_quasi")
    latex_q = " + ".join(
        f"\\left({tex(c)}\\right) {tex(p_dist**k)}{(' ' + tex(delay_symbol**j)) if j else ''}"
        for (j, k), c in sorted(q.coefficients.items(), key=lambda kv: (kv[0][0], -kv[0][1])))
    meta = {
        "_header": header(script, "", job).strip(),
        "key": key, "name": defn.name, "tyre": tyre, "tyre_forces": forces, "title": defn.title,
        "citation": defn.citation, "variable": "p",
        "variable_meaning": "p: Laplace variable per unit non-dimensional distance s/a_o (6.12)",
        "parameters": [asdict(p) for p in defn.parameters],
        "function": f"{key}.quasi.casadi", "c_source": f"c/{key}.quasi.c", "c_name": fn.name(),
        "shape": list(shape), "order": q.order, "p_power": q.p_power,
        "delay": "E = exp(-2 a p)",
        "coefficients": {f"{j},{k}": str(c) for (j, k), c in sorted(q.coefficients.items())},
        "latex": {"quasi_polynomial": latex_q + " = 0",
                  "coefficients": [f"c_{{{j}{k}}} &= {tex(c)}" for (j, k), c in sorted(q.coefficients.items())],
                  "equations": r" \\ ".join(f"{tex(eq.lhs)} = {tex(eq.rhs)} \\quad (\\text{{{tex_text(num)}}})"
                                            for num, eq in defn.equations)},
    }
    files = {f"{key}.quasi.casadi": header(script, "#", job) + fn.serialize() + "\n",
             f"c/{key}.quasi.c": header(script, "//", job) + c_source(fn)}
    meta["laplace"] = None
    if matrix is not None:
        if matrix.definition.key != key:
            raise ValueError(f"matrix of {matrix.definition.key!r} given for {key!r}")
        lfn = delay_matrix_function(matrix, key.replace("-", "_") + "_laplace")
        files[f"{key}.laplace.casadi"] = header(script, "#", job) + lfn.serialize() + "\n"
        meta["laplace"] = {"function": f"{key}.laplace.casadi", "shape": list(matrix.shape),
                           "row_powers": list(matrix.row_powers), "degrees": list(matrix.degrees),
                           "unknowns": [str(u.func) for u in defn.unknowns],
                           "equations": [num for num, _ in defn.equations]}
    files[f"{key}.json"] = json.dumps(meta, indent=1, sort_keys=True) + "\n"
    return files, meta
