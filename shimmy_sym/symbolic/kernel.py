"""Plain-C structure-of-arrays kernels of the polynomial models (``generated/c/<key>.kernel.c``).

The kernel is written from the *same* casadi expression graph as the evaluator
(:func:`~shimmy_sym.symbolic.codegen.evaluator_function`): its instruction list is replayed operation by
operation, in casadi's order, so with exact IEEE arithmetic (no fast-math, no contraction into FMA) every
coefficient and minor equals the casadi virtual machine's to the last bit.  The instructions are split into
two expression blocks, each one loop over the points of a block:

1. the coefficients ``a_0..a_n`` of the characteristic polynomial ((6.13), (6.31), (6.42)) from the
   parameters;
2. the Hurwitz minors ``H_1..H_n`` ((6.16), (6.45)) nested in the ``a_i`` (never expanded in the parameters).

The points are processed in blocks of ``SHIMMY_KB`` (256) so that a block's ``a_i`` are still in the L1 cache
when the minors' loop reads them; every array is a ``restrict`` pointer and the loop bodies are straight-line
code, which the compiler vectorises (SIMD over the points).  Three entry points:

* ``<name>_hurwitz(n, in, a, h)``: coefficients and minors into the caller's arrays (structure of arrays);
* ``<name>_strided(mode, start, n, ndim, shape, base, strides, pre, dom, out, vals, bad)``: the walker of a
  broadcast grid, for the flat points ``start..start+n``.  Mode 0: the strict Hurwitz verdict of
  ``Model.is_stable``, one byte per point (1 stable, 0 not stable, 2 "decide on the slow path": a non-finite
  coefficient, or a minor so small or large that ``Model.is_stable`` decides it by Routh's table on balanced
  coefficients).  Mode 1: the number of right-half-plane roots from Routh's array of the coefficients (the sign
  changes of its first column, with a running bound of its rounding error; 255 where a first-column entry is
  zero or not certain to its sign: the eigenvalues decide there).  Mode 2: the plan's precomputation, the
  block-1 values (coefficients, temporaries of the minors) of a grid of their own.  Each source is a base
  pointer and its strides (0 along a broadcast axis; a contiguous column is one axis of stride 1), gathered
  in the kernel, so one call covers a whole task of the thread pool with nothing of grid size allocated; a
  value the plan precomputed on its own broadcast shape is read the same way instead of being computed per
  point.  Every parameter value read is checked against its domain (``dom``: finite, ``> 0``, ``>= 0``) in
  the same pass: the first offending flat index goes to ``bad`` (return -2).  Returns the number of flagged
  points;
* ``<name>_plan(deps)``: which parameters each block-1 value reads (the plan's dependency table);
* ``<name>_selftest()``: evaluates a few points (the loader runs it in a child process before trusting a
  library: an instruction set the CPU lacks crashes the child, not the caller).
"""
from __future__ import annotations

import re

import casadi as ca

__all__ = ["KERNEL_BLOCK", "KERNEL_MAXDIM", "kernel_source", "KernelUnsupported"]

#: points per inner block of the generated kernels (their a_i and H_k fit the L1 cache)
KERNEL_BLOCK = 256
#: most axes of a broadcast grid ``<name>_stable_strided`` walks (numpy's own limit)
KERNEL_MAXDIM = 64


class KernelUnsupported(ValueError):
    """The expression graph uses an operation the kernel generator does not translate.

    Parameters
    ----------
    message : str
        What cannot be translated.
    """

    def __init__(self, message: str):
        super().__init__(message)


def _binary(symbol):
    return lambda x, y: f"{x} {symbol} {y}"


# casadi operation -> C expression, exactly as the casadi VM evaluates it (casadi_math.hpp)
_OPS = {
    ca.OP_ASSIGN: lambda x, y: x,
    ca.OP_ADD: _binary("+"),
    ca.OP_SUB: _binary("-"),
    ca.OP_MUL: _binary("*"),
    ca.OP_DIV: _binary("/"),
    ca.OP_NEG: lambda x, y: f"-{x}",
    ca.OP_SQ: lambda x, y: f"{x} * {x}",
    ca.OP_TWICE: lambda x, y: f"{x} + {x}",
    ca.OP_INV: lambda x, y: f"1. / {x}",
    ca.OP_SQRT: lambda x, y: f"sqrt({x})",
    ca.OP_FABS: lambda x, y: f"fabs({x})",
    ca.OP_POW: lambda x, y: f"pow({x}, {y})",
    ca.OP_CONSTPOW: lambda x, y: f"pow({x}, {y})",
    ca.OP_FMAX: lambda x, y: f"fmax({x}, {y})",
    ca.OP_FMIN: lambda x, y: f"fmin({x}, {y})",
}
_UNARY = {ca.OP_ASSIGN, ca.OP_NEG, ca.OP_SQ, ca.OP_TWICE, ca.OP_INV, ca.OP_SQRT, ca.OP_FABS}


def _literal(value: float) -> str:
    """A C double literal that reads back as exactly ``value``."""
    text = repr(float(value))
    if text in ("inf", "-inf", "nan"):
        raise KernelUnsupported(f"constant {text} in the expression graph")
    return f"({text})" if text.startswith("-") else text + ("" if any(c in text for c in ".e") else ".")


def _program(f: ca.Function):
    """The instruction list as SSA: ``(steps, outputs)``.

    ``steps``: ``[(id, op, args)]`` with ``args`` ids of earlier steps (or the input/constant payload);
    ``outputs``: ``{(output index, nz): id}``.
    """
    if not f.is_a("SXFunction"):
        raise KernelUnsupported("the kernel is generated from an SX Function")
    current = {}              # work slot -> SSA id
    steps, outputs = [], {}
    for k in range(f.n_instructions()):
        op = f.instruction_id(k)
        if op == ca.OP_INPUT:
            i, nz = f.instruction_input(k)
            sid = len(steps)
            steps.append((sid, "input", (i, nz)))
            current[f.instruction_output(k)[0]] = sid
        elif op == ca.OP_OUTPUT:
            o, nz = f.instruction_output(k)
            outputs[(o, nz)] = current[f.instruction_input(k)[0]]
        elif op == ca.OP_CONST:
            sid = len(steps)
            steps.append((sid, "const", f.instruction_constant(k)))
            current[f.instruction_output(k)[0]] = sid
        elif op in _OPS:
            args = f.instruction_input(k)
            args = [current[args[0]]] if op in _UNARY else [current[args[0]], current[args[1]]]
            sid = len(steps)
            steps.append((sid, op, tuple(args)))
            current[f.instruction_output(k)[0]] = sid
        else:
            raise KernelUnsupported(f"casadi operation {op} has no kernel translation")
    return steps, outputs


def _ancestors(steps, roots):
    seen, stack = set(), list(roots)
    while stack:
        s = stack.pop()
        if s in seen:
            continue
        seen.add(s)
        sid, op, args = steps[s]
        if op not in ("input", "const"):
            stack.extend(args)
    return seen


def kernel_source(f: ca.Function, name: str) -> str:
    """C source of the structure-of-arrays kernels of an evaluator Function (no header comment).

    Parameters
    ----------
    f : casadi.Function
        The scalar evaluator ``(params...) -> (coefficients[n+1], hurwitz[n])`` (SX, nested form).
    name : str
        C identifier prefix; the entry points are ``<name>_hurwitz``, ``<name>_stable_strided``,
        ``<name>_selftest``.

    Raises
    ------
    KernelUnsupported
        An operation of the graph has no translation (the caller then ships no kernel).
    """
    P = f.n_in()
    n1, n = f.nnz_out(0), f.nnz_out(1)
    if f.n_out() != 2 or n1 != n + 1 or any(f.nnz_in(i) != 1 for i in range(P)):
        raise KernelUnsupported("expected scalar inputs and outputs (coefficients[n+1], hurwitz[n])")
    steps, outputs = _program(f)
    coef = [outputs[(0, j)] for j in range(n1)]
    minor = [outputs[(1, j)] for j in range(n)]
    block_a = _ancestors(steps, coef)
    block_b = _ancestors(steps, minor) - block_a

    # values of block 1 read by block 2: coefficients (their arrays), inputs, constants, else temporaries
    where = {}
    for j, s in enumerate(coef):
        where.setdefault(s, f"a{j}[i]")
    temps = []
    for s in sorted(block_b):
        for arg in steps[s][2] if steps[s][1] not in ("input", "const") else ():
            if arg in block_a and arg not in where and steps[arg][1] not in ("input", "const"):
                where[arg] = f"t{len(temps)}[i]"
                temps.append(arg)
    for s in minor:                       # a minor that is a value of block 1 itself
        if s in block_a and s not in where and steps[s][1] not in ("input", "const"):
            where[s] = f"t{len(temps)}[i]"
            temps.append(s)

    def operand(s, local):
        sid, op, args = steps[s]
        if op == "const":
            return _literal(args)
        if op == "input":
            return f"x{args[0]}[i]"
        return f"v{s}" if s in local else where[s]

    def body(members, stores):
        lines = []
        for s in sorted(members):
            sid, op, args = steps[s]
            if op in ("input", "const"):
                continue
            expr = _OPS[op](*[operand(a, members) for a in args], *([None] if len(args) == 1 else []))
            lines.append(f"      const double v{s} = {expr};")
        lines += [f"      {target} = {operand(s, members)};" for target, s in stores]
        return "\n".join(lines)

    stores_a = [(f"a{j}[i]", s) for j, s in enumerate(coef)] + [(f"t{j}[i]", s) for j, s in enumerate(temps)]
    stores_h = [(f"h{k}[i]", s) for k, s in enumerate(minor)]
    body_a, body_b = body(block_a, stores_a), body(block_b, stores_h)
    read_b = set(re.findall(r"\b([xa]\d+)\[i\]", body_b))
    used_b = [i for i in range(P) if f"x{i}" in read_b]
    used_a = [j for j in range(n1) if f"a{j}" in read_b]
    params_a = ", ".join([f"const double *restrict x{i}" for i in range(P)] + [f"double *restrict a{j}" for j in range(n1)]
                         + [f"double *restrict t{j}" for j in range(len(temps))])
    params_b = ", ".join([f"const double *restrict x{i}" for i in used_b] + [f"const double *restrict a{j}" for j in used_a]
                         + [f"const double *restrict t{j}" for j in range(len(temps))] + [f"double *restrict h{k}" for k in range(n)])
    params_v = ", ".join([f"const double *restrict a{j}" for j in range(n1)] + [f"const double *restrict h{k}" for k in range(n)])
    params_r = ", ".join(f"const double *restrict a{j}" for j in range(n1))

    def args(a_arr, h_arr, t_arr, inputs, coefs, with_h, x_arr="in[{}] + s"):
        out = [x_arr.format(i) for i in inputs] + [a_arr.format(j) for j in coefs] + [t_arr.format(j) for j in range(len(temps))]
        return ", ".join(out + ([h_arr.format(k) for k in range(n)] if with_h else []))
    args_a_out = args("a[{}] + s", "", "t[{}]", range(P), range(n1), False)
    args_b_out = args("a[{}] + s", "h[{}] + s", "t[{}]", used_b, used_a, True)
    # the walker reads its parameters through xp[j] and the block-1 values (coefficients, temporaries) through
    # vp[k]: computed into v[k], or gathered where the plan precomputed them on their own broadcast shape
    K = n1 + len(temps)
    args_b_walk = ", ".join([f"xp[{i}]" for i in used_b] + [f"vp[{j}]" for j in used_a]
                            + [f"vp[{n1 + j}]" for j in range(len(temps))] + [f"h[{k}]" for k in range(n)])
    args_v_walk = ", ".join([f"vp[{j}]" for j in range(n1)] + [f"h[{k}]" for k in range(n)])
    args_r_walk = ", ".join(f"vp[{j}]" for j in range(n1))
    t_decl = f"  double t[{len(temps)}][SHIMMY_KB];\n" if temps else ""

    # one loop per block-1 value (the plan evaluates each on the broadcast shape of what it depends on)
    values = coef + temps
    deps = []
    value_blocks = []
    for k, sv in enumerate(values):
        members = _ancestors(steps, [sv])
        inputs = sorted({steps[s][2][0] for s in members if steps[s][1] == "input"})
        deps.append(inputs)
        decl = "".join(f"  const double *restrict x{i} = xp[{i}];\n" for i in inputs)
        value_blocks.append(f"""static void value{k}_block(long m, const double *const *xp, double *restrict out)
{{
{decl}  for (long i = 0; i < m; ++i) {{
{body(members, [("out[i]", sv)])}
  }}
}}
""")
    value_blocks = "\n".join(value_blocks)
    # the plan's cost model: operations of each value's own loop, then of the fused coefficients' loop
    n_ops = [sum(1 for s in _ancestors(steps, [sv]) if steps[s][1] not in ("input", "const")) for sv in values]
    n_ops.append(sum(1 for s in block_a if steps[s][1] not in ("input", "const")))
    plan_rows = [[int(i in d) for i in range(P)] for d in deps] + [[int(i in used_b) for i in range(P)]]
    plan_rows.append(n_ops + [0] * (P - len(n_ops)) if len(n_ops) <= P else n_ops)
    plan_init = ", ".join(str(v) for row in plan_rows for v in row)
    compute_each = "\n".join(f"      if (!pre[{k}]) value{k}_block(m, xp, v[{k}]);" for k in range(K))
    write_each = "\n".join(f"      if (pre[{k}]) value{k}_block(m, xp, vals[{k}] + start + s);" for k in range(K))

    # the stability verdict, as Model.is_stable: sign(a_0) != 0 and sign(a_0)^(k+1) H_(k+1) > 0 for all k;
    # points with a non-finite coefficient or a minor outside [1e-250, inf) go to the slow path (flag 2)
    # (branch-free, every lane 64 bits wide: the loop vectorises)
    verdict = _verdict_body(n, [f"a{j}[i]" for j in range(n1)], [f"h{k}[i]" for k in range(n)])
    routh = _routh_body(n, [f"a{j}[i]" for j in range(n1)])
    # the fused loops of the walk when every value is computed per point: coefficients, minors and the
    # verdict (or Routh's count) in one loop body, nothing stored but the answer
    everything = block_a | block_b
    a_loc = [operand(s, everything) for s in coef]
    h_loc = [operand(s, everything) for s in minor]
    fused_body = body(everything, [])
    fused_inputs = sorted({steps[s][2][0] for s in everything if steps[s][1] == "input"})
    fused_decl = "".join(f"  const double *restrict x{i} = xp[{i}];\n" for i in fused_inputs)
    routh_inputs = sorted({steps[s][2][0] for s in block_a if steps[s][1] == "input"})
    routh_decl = "".join(f"  const double *restrict x{i} = xp[{i}];\n" for i in routh_inputs)
    fused_verdict = _verdict_body(n, a_loc, h_loc)
    fused_routh = _routh_body(n, [operand(s, block_a) for s in coef])
    routh_values = body(block_a, [])
    return f"""\
#include <float.h>
#include <math.h>

/* Structure-of-arrays kernels: {P} parameters, polynomial of order {n} (see shimmy_sym/symbolic/kernel.py).
   Compile without fast-math and with -ffp-contract=off: the results then equal the casadi VM's bit for bit. */

#define SHIMMY_KB {KERNEL_BLOCK}
#define SHIMMY_MAXDIM {KERNEL_MAXDIM}
#define SHIMMY_P {P}
#define SHIMMY_K {K}

/* expression block 1: the coefficients a_0..a_{n} from the parameters */
static void coefficients_block(long m, {params_a})
{{
  for (long i = 0; i < m; ++i) {{
{body_a}
  }}
}}

/* the block-1 values one by one (coefficients a_0..a_{n}{', then the temporaries the minors read' if temps else ''}):
   value k from its own parameters only */
{value_blocks}
/* expression block 2: the Hurwitz minors H_1..H_{n}, nested in the a_i */
static void minors_block(long m, {params_b})
{{
  for (long i = 0; i < m; ++i) {{
{body_b}
  }}
}}

/* coefficients a[0..{n}][0..n) and minors h[0..{n - 1}][0..n) of n points; in[0..{P - 1}][0..n) the parameters */
void {name}_hurwitz(long n, const double *const *in, double *const *a, double *const *h)
{{
{t_decl}  for (long s = 0; s < n; s += SHIMMY_KB) {{
    const long m = n - s < SHIMMY_KB ? n - s : SHIMMY_KB;
    coefficients_block(m, {args_a_out});
    minors_block(m, {args_b_out});
  }}
}}

/* the plan: deps[k * {P} + j] = 1 where block-1 value k (k < {K}) reads parameter j; row {K}: the parameters
   the minors read directly; then the operations of each value's own loop and of the fused coefficients' loop
   ({K + 1} numbers: the plan's cost model).  deps NULL: nothing written.  Returns the number of block-1
   values, {K}. */
long {name}_plan(long *deps)
{{
  static const long table[{len(plan_init.split(","))}] = {{{plan_init}}};
  if (deps) for (long i = 0; i < {len(plan_init.split(","))}; ++i) deps[i] = table[i];
  return {K};
}}

static long verdict_block(long m, {params_v}, unsigned char *restrict out)
{{
  long flagged = 0, res[SHIMMY_KB];
  for (long i = 0; i < m; ++i) {{
{verdict}
      res[i] = ok + flag * (2 - ok);              /* 2 where flagged, else the verdict */
      flagged += flag;
  }}
  for (long i = 0; i < m; ++i) out[i] = (unsigned char)res[i];
  return flagged;
}}

/* the verdict of points whose values are all computed here: one loop, nothing stored but the answer */
static long fused_verdict_block(long m, const double *const *xp, unsigned char *restrict out)
{{
  long flagged = 0, res[SHIMMY_KB];
{fused_decl}  for (long i = 0; i < m; ++i) {{
{fused_body}
{fused_verdict}
      res[i] = ok + flag * (2 - ok);
      flagged += flag;
  }}
  for (long i = 0; i < m; ++i) out[i] = (unsigned char)res[i];
  return flagged;
}}

/* Routh's count of points whose coefficients are all computed here (one loop) */
static long fused_routh_block(long m, const double *const *xp, unsigned char *restrict out)
{{
  const double u = DBL_EPSILON;
  long flagged = 0, res[SHIMMY_KB];
{routh_decl}  for (long i = 0; i < m; ++i) {{
{routh_values}
{fused_routh}
      res[i] = changes + flag * (255 - changes);
      flagged += flag;
  }}
  for (long i = 0; i < m; ++i) out[i] = (unsigned char)res[i];
  return flagged;
}}

/* Routh's array of the a_i, generated alongside the minors: out[i] = the number of sign changes of its first
   column (the right-half-plane roots), or 255 where a first-column entry is zero, non-finite, under/overflows,
   or is not certain to its sign (a running error bound of the array's arithmetic above 1e-3 of the entry, or a
   cancellation to 1e-8 of the terms it is the difference of: a point at or near the Hurwitz boundary, decided
   by the eigenvalues instead).  Returns the number of 255s. */
static long routh_block(long m, {params_r}, unsigned char *restrict out)
{{
  const double u = DBL_EPSILON;
  long flagged = 0, res[SHIMMY_KB];
  for (long i = 0; i < m; ++i) {{
{routh}
      res[i] = changes + flag * (255 - changes);
      flagged += flag;
  }}
  for (long i = 0; i < m; ++i) out[i] = (unsigned char)res[i];
  return flagged;
}}

static long first_bad(const double *q, long run, long st, long dom)
{{
  for (long i = 0; i < run; ++i) {{
    const double x = q[i * st];
    if (!(x <= DBL_MAX) || (dom == 1 && !(x >= -DBL_MAX)) || (dom == 2 && !(x > 0.)) || (dom == 3 && !(x >= 0.)))
      return i;
  }}
  return -1;
}}

/* whether a gathered run breaks its parameter's domain (dom 1: finite; 2: finite and > 0; 3: finite and >= 0) */
static int run_bad(const double *restrict q, long run, long dom)
{{
  int b = 0;
  if (dom == 1) for (long i = 0; i < run; ++i) b |= !((q[i] >= -DBL_MAX) & (q[i] <= DBL_MAX));
  else if (dom == 2) for (long i = 0; i < run; ++i) b |= !((q[i] > 0.) & (q[i] <= DBL_MAX));
  else if (dom == 3) for (long i = 0; i < run; ++i) b |= !((q[i] >= 0.) & (q[i] <= DBL_MAX));
  return b;
}}

/* The walker of a broadcast grid: the flat C-order points start..start+n of ndim axes of lengths
   shape[0..ndim).  Sources c < {P} are the parameters, c = {P} + k the block-1 value k; source c at the
   multi-index idx is base[c][sum_d idx[d] stride[c][d]] (strides in elements, 0 along a broadcast axis;
   stride[c] = strides + c * ndim).  The sources a block needs are gathered into local columns run by run
   along the last axis (read in place where a block is one contiguous run), so nothing of grid size is ever
   allocated and one call covers a whole task (no per-block call from Python).

   mode 0: the strict Hurwitz verdict of Model.is_stable into out (1 stable, 0 not stable, 2 slow path);
   mode 1: Routh's count of right-half-plane roots into out (255: decide by the eigenvalues);
   in both, value k is read from source {P} + k where pre[k] (the plan precomputed it on its own shape), else
   computed from the parameters; returns the number of 2s (255s).
   mode 2: the values k with pre[k] into vals[k][start..start+n) (contiguous, of the grid's size); returns 0.
   dom[j] (0 unchecked, 1 finite, 2 finite and > 0, 3 finite and >= 0) is checked on every parameter read
   (fused validation): the first flat index that breaks it goes to *bad and the call returns -2.  Returns -1
   for a bad argument. */
long {name}_strided(long mode, long start, long n, long ndim, const long *shape, const double *const *base,
                   const long *strides, const long *pre, const long *dom, unsigned char *out,
                   double *const *vals, long *bad)
{{
  double x[SHIMMY_P + SHIMMY_K][SHIMMY_KB], v[SHIMMY_K][SHIMMY_KB], h[{n}][SHIMMY_KB];
  const double *xp[SHIMMY_P + SHIMMY_K];           /* where block j's source column is read from */
  const double *vp[SHIMMY_K];
  long idx[SHIMMY_MAXDIM], off[SHIMMY_P + SHIMMY_K], fixed[SHIMMY_P + SHIMMY_K], need[SHIMMY_P + SHIMMY_K];
  long deps[(SHIMMY_K + 1) * SHIMMY_P];
  const int C = SHIMMY_P + SHIMMY_K;
  if (ndim < 1 || ndim > SHIMMY_MAXDIM || start < 0 || n < 0 || mode < 0 || mode > 2) return -1;
  {name}_plan(deps);
  for (int c = 0; c < C; ++c) need[c] = 0;
  for (int k = 0; k <= SHIMMY_K; ++k) {{
    const int computed = k == SHIMMY_K || (mode == 2 ? pre[k] != 0 : pre[k] == 0);
    if (k < SHIMMY_K && mode != 2 && pre[k]) need[SHIMMY_P + k] = 1;
    if (computed) for (int j = 0; j < SHIMMY_P; ++j) need[j] |= deps[k * SHIMMY_P + j];
  }}
  for (int c = 0; c < C; ++c) {{
    fixed[c] = 1;
    for (long d = 0; d < ndim; ++d) fixed[c] &= strides[c * ndim + d] == 0;
  }}
  /* unravel start into idx and the offsets */
  long rest = start;
  for (long d = ndim - 1; d >= 0; --d) {{ idx[d] = rest % shape[d]; rest /= shape[d]; }}
  for (int c = 0; c < C; ++c) {{
    off[c] = 0;
    xp[c] = x[c];
    if (!need[c]) continue;
    for (long d = 0; d < ndim; ++d) off[c] += idx[d] * strides[c * ndim + d];
    if (fixed[c]) {{                                  /* a constant: checked and filled once */
      if (c < SHIMMY_P && dom[c] && n > 0 && run_bad(base[c], 1, dom[c])) {{ *bad = start; return -2; }}
      for (long i = 0; i < SHIMMY_KB; ++i) x[c][i] = base[c][0];
    }}
  }}
  for (int k = 0; k < SHIMMY_K; ++k) vp[k] = (mode != 2 && pre[k]) ? x[SHIMMY_P + k] : v[k];
  const long last = ndim - 1, inner = shape[last];
  long flagged = 0;
  for (long s = 0; s < n; s += SHIMMY_KB) {{
    const long m = n - s < SHIMMY_KB ? n - s : SHIMMY_KB;
    for (long filled = 0; filled < m;) {{
      long run = inner - idx[last];
      if (run > m - filled) run = m - filled;
      for (int c = 0; c < C; ++c) {{
        if (!need[c] || fixed[c]) continue;
        const double *restrict p = base[c] + off[c];
        double *restrict dst = x[c] + filled;
        const long st = strides[c * ndim + last];
        if (st == 1 && run == m) xp[c] = p;       /* one contiguous run: read in place, no copy */
        else {{
          xp[c] = x[c];
          if (st == 0) {{ const double q = *p; for (long i = 0; i < run; ++i) dst[i] = q; }}
          else if (st == 1) {{ for (long i = 0; i < run; ++i) dst[i] = p[i]; }}
          else {{ for (long i = 0; i < run; ++i) dst[i] = p[i * st]; }}
        }}
      }}
      int broken = 0;                                 /* fused validation of what this run read */
      for (int j = 0; j < SHIMMY_P; ++j) {{
        if (!need[j] || fixed[j] || !dom[j]) continue;
        const long st = strides[j * ndim + last];
        const double *q = st == 0 ? base[j] + off[j] : (xp[j] == x[j] ? x[j] + filled : xp[j]);
        broken |= run_bad(q, st == 0 ? 1 : run, dom[j]);
      }}
      if (broken) {{
        long first = run;                           /* the first offending point of this run */
        for (int j = 0; j < SHIMMY_P; ++j) {{
          if (!need[j] || fixed[j] || !dom[j]) continue;
          const long st = strides[j * ndim + last];
          const long b = first_bad(base[j] + off[j], st == 0 ? 1 : run, st, dom[j]);
          if (b >= 0 && b < first) first = b;
        }}
        *bad = start + s + filled + (first < run ? first : 0);
        return -2;
      }}
      for (int c = 0; c < C; ++c) if (need[c] && !fixed[c]) off[c] += run * strides[c * ndim + last];
      filled += run;
      idx[last] += run;
      for (long d = last; d > 0 && idx[d] == shape[d]; --d) {{   /* carry into the axes before */
        idx[d] = 0;
        ++idx[d - 1];
        for (int c = 0; c < C; ++c) if (need[c]) off[c] += strides[c * ndim + d - 1] - shape[d] * strides[c * ndim + d];
      }}
    }}
    for (int k = 0; k < SHIMMY_K; ++k) if (mode != 2 && pre[k]) vp[k] = xp[SHIMMY_P + k];
    if (mode == 2) {{
{write_each}
      continue;
    }}
    int all = 1;
    for (int k = 0; k < SHIMMY_K; ++k) all &= pre[k] == 0;
    if (all) {{                                  /* nothing planned: the fused loops */
      flagged += mode == 0 ? fused_verdict_block(m, xp, out + s) : fused_routh_block(m, xp, out + s);
      continue;
    }}
{compute_each}
    if (mode == 0) {{
      minors_block(m, {args_b_walk});
      flagged += verdict_block(m, {args_v_walk}, out + s);
    }} else flagged += routh_block(m, {args_r_walk}, out + s);
  }}
  return flagged;
}}

/* runs every kernel on a few points (executes the instruction set the library was compiled for) */
int {name}_selftest(void)
{{
  double x[{P}][4], a[{n1}][4], h[{n}][4], pv[SHIMMY_K][4];
  const double *pin[SHIMMY_P + SHIMMY_K];
  double *pa[{n1}], *ph[{n}], *vals[SHIMMY_K];
  unsigned char out[4];
  long pre[SHIMMY_K], dom[SHIMMY_P], bad = -1, got = 0;
  for (int j = 0; j < {P}; ++j) {{ for (int i = 0; i < 4; ++i) x[j][i] = 0.5 + 0.25 * i + 0.125 * j; pin[j] = x[j]; dom[j] = 2; }}
  for (int k = 0; k < SHIMMY_K; ++k) {{ pin[SHIMMY_P + k] = pv[k]; vals[k] = pv[k]; pre[k] = k % 2; }}
  for (int j = 0; j < {n1}; ++j) pa[j] = a[j];
  for (int j = 0; j < {n}; ++j) ph[j] = h[j];
  const long shape[2] = {{2, 2}};
  long strides[(SHIMMY_P + SHIMMY_K) * 2];
  for (int j = 0; j < SHIMMY_P + SHIMMY_K; ++j) {{ strides[2 * j] = j % 2 ? 2 : 0; strides[2 * j + 1] = j % 3 ? 1 : 0; }}
  for (int k = 0; k < SHIMMY_K; ++k) {{ strides[2 * (SHIMMY_P + k)] = 2; strides[2 * (SHIMMY_P + k) + 1] = 1; }}
  {name}_hurwitz(4, pin, pa, ph);
  got |= {name}_strided(2, 0, 4, 2, shape, pin, strides, pre, dom, out, vals, &bad);
  got |= {name}_strided(0, 1, 3, 2, shape, pin, strides, pre, dom, out, vals, &bad) < 0;
  got |= {name}_strided(1, 0, 4, 2, shape, pin, strides, pre, dom, out, vals, &bad) < 0;
  return got ? 1 : 0;
}}
"""


def _verdict_body(n: int, a, h) -> str:
    """C of the strict Hurwitz verdict of ``Model.is_stable`` from the coefficient and minor expressions ``a``,
    ``h`` (``ok``, and ``flag`` for the slow path): sign(a_0) != 0 and sign(a_0)^(k+1) H_(k+1) > 0 for all k;
    a non-finite coefficient, or a minor outside [1e-250, DBL_MAX] (while a_0 != 0), flags the point.
    Branch-free, every lane 64 bits wide, so the loop vectorises."""
    lines = [f"      const long pos = {a[0]} > 0., neg = {a[0]} < 0.;",
             "      const double sg = (double)(pos - neg);",
             "      long ok = pos | neg, slow = 0;",
             "      double z;"]
    for k in range(n):
        lines.append(f"      ok &= (long)({h[k] + ' * sg' if k % 2 == 0 else h[k]} > 0.);")
        lines.append(f"      z = fabs({h[k]}); slow |= (long)!(z >= 1e-250) | (long)(z > DBL_MAX);")
    lines.append("      const long finite = " + " & ".join(f"(long)(fabs({x}) <= DBL_MAX)" for x in a) + ";")
    lines.append("      const long flag = (finite ^ 1) | (slow & (pos | neg));")
    return "\n".join(lines)


def _routh_body(n: int, a) -> str:
    """Straight-line C of Routh's array of a polynomial of order ``n`` (the inner loop body of routh_block).

    Rows 0 and 1 are the coefficients ``a_0, a_2, ...`` and ``a_1, a_3, ...`` (exact: the reference count is
    the eigenvalues of these same coefficients); row i (2..n) is
    ``r_i[j] = (r_(i-1)[0] r_(i-2)[j+1] - r_(i-2)[0] r_(i-1)[j+1]) / r_(i-1)[0]`` with a first-order running
    bound of its rounding error (absolute, ``e``).  The count is the sign changes of the first column
    ``r_0[0..n]``; ``flag`` marks the points whose first column is not certain to its sign.
    """
    L = [(n + 2 - i) // 2 for i in range(n + 1)]           # entries of row i
    val, err = {}, {}
    lines = ["      long flag = 0, changes = 0;"]
    for i in (0, 1):
        for j in range(L[i]):
            val[(i, j)] = a[2 * j + i]
            err[(i, j)] = None
    lines.append("      flag |= (long)!(" + " & ".join(f"(fabs({x}) <= DBL_MAX)" for x in a) + ");")
    for i in (0, 1):
        lines.append(f"      flag |= (long)!((fabs({val[(i, 0)]}) >= 1e-280) & (fabs({val[(i, 0)]}) <= 1e280));")

    def term(x, ex, y, ey):
        """error contribution of the product x * y: |y| e_x + |x| e_y"""
        parts = []
        if ex is not None:
            parts.append(f"fabs({y}) * {ex}")
        if ey is not None:
            parts.append(f"fabs({x}) * {ey}")
        return parts

    for i in range(2, n + 1):
        for j in range(L[i]):
            mid0, top0 = val[(i - 1, 0)], val[(i - 2, 0)]
            topj, midj = val[(i - 2, j + 1)], val.get((i - 1, j + 1))
            r, e = f"r{i}_{j}", f"e{i}_{j}"
            lines.append(f"      const double p{i}_{j} = {mid0} * {topj};")
            errs = term(mid0, err[(i - 1, 0)], topj, err[(i - 2, j + 1)])
            if midj is not None:
                lines.append(f"      const double q{i}_{j} = {top0} * {midj};")
                lines.append(f"      const double n{i}_{j} = p{i}_{j} - q{i}_{j};")
                errs += term(top0, err[(i - 2, 0)], midj, err[(i - 1, j + 1)])
                size = f"(fabs(p{i}_{j}) + fabs(q{i}_{j}))"
                errs.append(f"u * ({size} + fabs(n{i}_{j}))")
            else:
                lines.append(f"      const double n{i}_{j} = p{i}_{j};")
                size = f"fabs(p{i}_{j})"
                errs.append(f"u * fabs(n{i}_{j})")
            lines.append(f"      const double {r} = n{i}_{j} / {mid0};")
            den = f"fabs({mid0})"
            extra = f" + fabs({r}) * {err[(i - 1, 0)]}" if err[(i - 1, 0)] is not None else ""
            lines.append(f"      const double {e} = ({' + '.join(errs)}{extra}) / {den} + u * fabs({r});")
            val[(i, j)], err[(i, j)] = r, e
            if j == 0:
                lines.append(f"      flag |= (long)!({e} <= 1e-3 * fabs({r})) | (long)!(fabs(n{i}_{j}) > 1e-8 * {size})"
                             f" | (long)!((fabs({r}) >= 1e-280) & (fabs({r}) <= 1e280));")
    for i in range(n):
        lines.append(f"      changes += (long)({val[(i, 0)]} < 0.) ^ (long)({val[(i + 1, 0)]} < 0.);")
    return "\n".join(lines)
