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
* ``<name>_stable_strided(start, n, ndim, shape, base, strides, verdict)``: the strict Hurwitz verdict of
  ``Model.is_stable`` of the flat points ``start..start+n`` of a broadcast grid, one byte per point: 1 stable,
  0 not stable, 2 "decide on the slow path" (a non-finite coefficient, or a minor so small or large that
  ``Model.is_stable`` decides it by Routh's table on balanced coefficients); returns the number of 2s.  Each
  parameter is a base pointer and its strides (0 along a broadcast axis; a contiguous column is one axis of
  stride 1): the parameters of a block are gathered in the kernel, so one call covers a whole task of the
  thread pool with nothing of grid size allocated;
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

    def args(a_arr, h_arr, t_arr, inputs, coefs, with_h, x_arr="in[{}] + s"):
        out = [x_arr.format(i) for i in inputs] + [a_arr.format(j) for j in coefs] + [t_arr.format(j) for j in range(len(temps))]
        return ", ".join(out + ([h_arr.format(k) for k in range(n)] if with_h else []))
    args_a_out = args("a[{}] + s", "", "t[{}]", range(P), range(n1), False)
    args_b_out = args("a[{}] + s", "h[{}] + s", "t[{}]", used_b, used_a, True)
    # the strided verdict reads its parameters through xp[j] (gathered columns, or the input in place)
    args_a_gathered = args("a[{}]", "", "t[{}]", range(P), range(n1), False, x_arr="xp[{}]")
    args_b_gathered = args("a[{}]", "h[{}]", "t[{}]", used_b, used_a, True, x_arr="xp[{}]")
    args_v_local = ", ".join([f"a[{j}]" for j in range(n1)] + [f"h[{k}]" for k in range(n)])
    t_decl = f"  double t[{len(temps)}][SHIMMY_KB];\n" if temps else ""
    # the stability verdict, as Model.is_stable: sign(a_0) != 0 and sign(a_0)^(k+1) H_(k+1) > 0 for all k;
    # points with a non-finite coefficient or a minor outside [1e-250, inf) go to the slow path (flag 2)
    verdict_terms = []
    for k in range(n):
        verdict_terms.append(f"      ok &= ({'h%d[i] * sg' % k if k % 2 == 0 else 'h%d[i]' % k} > 0.);")
        verdict_terms.append(f"      z = fabs(h{k}[i]); slow |= (!(z >= 1e-250)) | (z > DBL_MAX);")
    verdict = "\n".join(verdict_terms)
    finite = " & ".join(f"(fabs(a{j}[i]) <= DBL_MAX)" for j in range(n1))
    return f"""\
#include <float.h>
#include <math.h>

/* Structure-of-arrays kernels: {P} parameters, polynomial of order {n} (see shimmy_sym/symbolic/kernel.py).
   Compile without fast-math and with -ffp-contract=off: the results then equal the casadi VM's bit for bit. */

#define SHIMMY_KB {KERNEL_BLOCK}
#define SHIMMY_MAXDIM {KERNEL_MAXDIM}

/* expression block 1: the coefficients a_0..a_{n} from the parameters */
static void coefficients_block(long m, {params_a})
{{
  for (long i = 0; i < m; ++i) {{
{body_a}
  }}
}}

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

static long verdict_block(long m, {params_v}, unsigned char *restrict out)
{{
  long flagged = 0;
  for (long i = 0; i < m; ++i) {{
      const double sg = (a0[i] > 0.) ? 1. : ((a0[i] < 0.) ? -1. : 0.);
      int ok = sg != 0., slow = 0;
      double z;
{verdict}
      const int finite = {finite};
      const int flag = (!finite) | (slow & (sg != 0.));
      out[i] = (unsigned char)(flag ? 2 : ok);
      flagged += flag;
  }}
  return flagged;
}}

/* strict Hurwitz verdict of the flat C-order points start..start+n of a broadcast grid (out[i] = 1 stable,
   0 not stable, 2 slow path; returns the number of 2s, or -1 for a bad argument):
   ndim axes of lengths shape[0..ndim), parameter j at the multi-index idx is base[j][sum_d idx[d] stride[j][d]]
   (strides in elements, 0 along a broadcast axis; stride[j] = strides + j * ndim).  The parameters of a block
   are gathered into local columns run by run along the last axis (read in place where a block is one
   contiguous run), so nothing of grid size is ever allocated, and one call covers a whole task (no per-block
   call from Python). */
long {name}_stable_strided(long start, long n, long ndim, const long *shape, const double *const *base,
                          const long *strides, unsigned char *out)
{{
  double x[{P}][SHIMMY_KB], a[{n1}][SHIMMY_KB], h[{n}][SHIMMY_KB];
{t_decl}  const double *xp[{P}];                        /* where block j's parameter column is read from */
  long idx[SHIMMY_MAXDIM], off[{P}], fixed[{P}];
  if (ndim < 1 || ndim > SHIMMY_MAXDIM || start < 0 || n < 0) return -1;
  for (int j = 0; j < {P}; ++j) {{
    fixed[j] = 1;
    for (long d = 0; d < ndim; ++d) fixed[j] &= strides[j * ndim + d] == 0;
  }}
  /* unravel start into idx and the offsets */
  long rest = start;
  for (long d = ndim - 1; d >= 0; --d) {{ idx[d] = rest % shape[d]; rest /= shape[d]; }}
  for (int j = 0; j < {P}; ++j) {{
    off[j] = 0;
    for (long d = 0; d < ndim; ++d) off[j] += idx[d] * strides[j * ndim + d];
    xp[j] = x[j];
    if (fixed[j]) for (long i = 0; i < SHIMMY_KB; ++i) x[j][i] = base[j][0];   /* a constant: filled once */
  }}
  const long last = ndim - 1, inner = shape[last];
  long flagged = 0;
  for (long s = 0; s < n; s += SHIMMY_KB) {{
    const long m = n - s < SHIMMY_KB ? n - s : SHIMMY_KB;
    for (long filled = 0; filled < m;) {{
      long run = inner - idx[last];
      if (run > m - filled) run = m - filled;
      for (int j = 0; j < {P}; ++j) {{
        if (fixed[j]) continue;
        const double *restrict p = base[j] + off[j];
        double *restrict dst = x[j] + filled;
        const long st = strides[j * ndim + last];
        if (st == 1 && run == m) xp[j] = p;       /* one contiguous run: read in place, no copy */
        else {{
          xp[j] = x[j];
          if (st == 0) {{ const double v = *p; for (long i = 0; i < run; ++i) dst[i] = v; }}
          else if (st == 1) {{ for (long i = 0; i < run; ++i) dst[i] = p[i]; }}
          else {{ for (long i = 0; i < run; ++i) dst[i] = p[i * st]; }}
        }}
        off[j] += run * st;
      }}
      filled += run;
      idx[last] += run;
      for (long d = last; d > 0 && idx[d] == shape[d]; --d) {{   /* carry into the axes before */
        idx[d] = 0;
        ++idx[d - 1];
        for (int j = 0; j < {P}; ++j) off[j] += strides[j * ndim + d - 1] - shape[d] * strides[j * ndim + d];
      }}
    }}
    coefficients_block(m, {args_a_gathered});
    minors_block(m, {args_b_gathered});
    flagged += verdict_block(m, {args_v_local}, out + s);
  }}
  return flagged;
}}

/* runs every kernel on a few points (executes the instruction set the library was compiled for) */
int {name}_selftest(void)
{{
  double x[{P}][4], a[{n1}][4], h[{n}][4];
  const double *pin[{P}];
  double *pa[{n1}], *ph[{n}];
  unsigned char out[4];
  for (int j = 0; j < {P}; ++j) {{ for (int i = 0; i < 4; ++i) x[j][i] = 0.5 + 0.25 * i + 0.125 * j; pin[j] = x[j]; }}
  for (int j = 0; j < {n1}; ++j) pa[j] = a[j];
  for (int j = 0; j < {n}; ++j) ph[j] = h[j];
  const long shape[2] = {{2, 2}};
  long strides[{P} * 2];
  for (int j = 0; j < {P}; ++j) {{ strides[2 * j] = j % 2 ? 2 : 0; strides[2 * j + 1] = j % 3 ? 1 : 0; }}
  {name}_hurwitz(4, pin, pa, ph);
  return {name}_stable_strided(1, 3, 2, shape, pin, strides, out) >= 0 ? 0 : 1;
}}
"""
