// GENERATED FILE - DO NOT EDIT. Written by derivations/derive_models.py (make derive).
// sympy 1.14.0, casadi 3.8.2.
#include <float.h>
#include <math.h>

/* Structure-of-arrays kernels: 9 parameters, polynomial of order 3 (see shimmy_sym/symbolic/kernel.py).
   Compile without fast-math and with -ffp-contract=off: the results then equal the casadi VM's bit for bit. */

#define SHIMMY_KB 256
#define SHIMMY_MAXDIM 64

/* expression block 1: the coefficients a_0..a_3 from the parameters */
static void coefficients_block(long m, const double *restrict x0, const double *restrict x1, const double *restrict x2, const double *restrict x3, const double *restrict x4, const double *restrict x5, const double *restrict x6, const double *restrict x7, const double *restrict x8, double *restrict a0, double *restrict a1, double *restrict a2, double *restrict a3)
{
  for (long i = 0; i < m; ++i) {
      const double v2 = x4[i] * x4[i];
      const double v3 = x0[i] * v2;
      const double v5 = x1[i] * v2;
      const double v6 = v3 + v5;
      const double v8 = x0[i] * x6[i];
      const double v9 = v2 + v8;
      const double v10 = x6[i] * x1[i];
      const double v11 = v9 + v10;
      const double v14 = x8[i] * x3[i];
      const double v15 = v14 * v2;
      const double v16 = v11 + v15;
      const double v18 = x0[i] * x5[i];
      const double v19 = v18 * x4[i];
      const double v20 = v16 + v19;
      const double v21 = x5[i] * x4[i];
      const double v22 = v21 * x1[i];
      const double v23 = v20 + v22;
      const double v24 = x3[i] * x3[i];
      const double v25 = x6[i] + v24;
      const double v26 = x8[i] * v2;
      const double v27 = v25 + v26;
      const double v29 = x7[i] * x0[i];
      const double v30 = v27 + v29;
      const double v31 = x7[i] * x1[i];
      const double v32 = v30 + v31;
      const double v34 = x3[i] * x2[i];
      const double v35 = v32 + v34;
      const double v36 = x5[i] * x4[i];
      const double v37 = v35 + v36;
      const double v38 = x7[i] + x3[i];
      const double v39 = v38 + x2[i];
      a0[i] = v6;
      a1[i] = v23;
      a2[i] = v37;
      a3[i] = v39;
  }
}

/* expression block 2: the Hurwitz minors H_1..H_3, nested in the a_i */
static void minors_block(long m, const double *restrict a0, const double *restrict a1, const double *restrict a2, const double *restrict a3, double *restrict h0, double *restrict h1, double *restrict h2)
{
  for (long i = 0; i < m; ++i) {
      const double v40 = a1[i] * a2[i];
      const double v41 = a0[i] * a3[i];
      const double v42 = v40 - v41;
      const double v43 = a1[i] * a2[i];
      const double v44 = v43 * a3[i];
      const double v45 = a3[i] * a3[i];
      const double v46 = a0[i] * v45;
      const double v47 = v44 - v46;
      h0[i] = a1[i];
      h1[i] = v42;
      h2[i] = v47;
  }
}

/* coefficients a[0..3][0..n) and minors h[0..2][0..n) of n points; in[0..8][0..n) the parameters */
void trailing_wheel_single_point_kernel_hurwitz(long n, const double *const *in, double *const *a, double *const *h)
{
  for (long s = 0; s < n; s += SHIMMY_KB) {
    const long m = n - s < SHIMMY_KB ? n - s : SHIMMY_KB;
    coefficients_block(m, in[0] + s, in[1] + s, in[2] + s, in[3] + s, in[4] + s, in[5] + s, in[6] + s, in[7] + s, in[8] + s, a[0] + s, a[1] + s, a[2] + s, a[3] + s);
    minors_block(m, a[0] + s, a[1] + s, a[2] + s, a[3] + s, h[0] + s, h[1] + s, h[2] + s);
  }
}

static long verdict_block(long m, const double *restrict a0, const double *restrict a1, const double *restrict a2, const double *restrict a3, const double *restrict h0, const double *restrict h1, const double *restrict h2, unsigned char *restrict out)
{
  long flagged = 0;
  for (long i = 0; i < m; ++i) {
      const double sg = (a0[i] > 0.) ? 1. : ((a0[i] < 0.) ? -1. : 0.);
      int ok = sg != 0., slow = 0;
      double z;
      ok &= (h0[i] * sg > 0.);
      z = fabs(h0[i]); slow |= (!(z >= 1e-250)) | (z > DBL_MAX);
      ok &= (h1[i] > 0.);
      z = fabs(h1[i]); slow |= (!(z >= 1e-250)) | (z > DBL_MAX);
      ok &= (h2[i] * sg > 0.);
      z = fabs(h2[i]); slow |= (!(z >= 1e-250)) | (z > DBL_MAX);
      const int finite = (fabs(a0[i]) <= DBL_MAX) & (fabs(a1[i]) <= DBL_MAX) & (fabs(a2[i]) <= DBL_MAX) & (fabs(a3[i]) <= DBL_MAX);
      const int flag = (!finite) | (slow & (sg != 0.));
      out[i] = (unsigned char)(flag ? 2 : ok);
      flagged += flag;
  }
  return flagged;
}

/* strict Hurwitz verdict of the flat C-order points start..start+n of a broadcast grid (out[i] = 1 stable,
   0 not stable, 2 slow path; returns the number of 2s, or -1 for a bad argument):
   ndim axes of lengths shape[0..ndim), parameter j at the multi-index idx is base[j][sum_d idx[d] stride[j][d]]
   (strides in elements, 0 along a broadcast axis; stride[j] = strides + j * ndim).  The parameters of a block
   are gathered into local columns run by run along the last axis (read in place where a block is one
   contiguous run), so nothing of grid size is ever allocated, and one call covers a whole task (no per-block
   call from Python). */
long trailing_wheel_single_point_kernel_stable_strided(long start, long n, long ndim, const long *shape, const double *const *base,
                          const long *strides, unsigned char *out)
{
  double x[9][SHIMMY_KB], a[4][SHIMMY_KB], h[3][SHIMMY_KB];
  const double *xp[9];                        /* where block j's parameter column is read from */
  long idx[SHIMMY_MAXDIM], off[9], fixed[9];
  if (ndim < 1 || ndim > SHIMMY_MAXDIM || start < 0 || n < 0) return -1;
  for (int j = 0; j < 9; ++j) {
    fixed[j] = 1;
    for (long d = 0; d < ndim; ++d) fixed[j] &= strides[j * ndim + d] == 0;
  }
  /* unravel start into idx and the offsets */
  long rest = start;
  for (long d = ndim - 1; d >= 0; --d) { idx[d] = rest % shape[d]; rest /= shape[d]; }
  for (int j = 0; j < 9; ++j) {
    off[j] = 0;
    for (long d = 0; d < ndim; ++d) off[j] += idx[d] * strides[j * ndim + d];
    xp[j] = x[j];
    if (fixed[j]) for (long i = 0; i < SHIMMY_KB; ++i) x[j][i] = base[j][0];   /* a constant: filled once */
  }
  const long last = ndim - 1, inner = shape[last];
  long flagged = 0;
  for (long s = 0; s < n; s += SHIMMY_KB) {
    const long m = n - s < SHIMMY_KB ? n - s : SHIMMY_KB;
    for (long filled = 0; filled < m;) {
      long run = inner - idx[last];
      if (run > m - filled) run = m - filled;
      for (int j = 0; j < 9; ++j) {
        if (fixed[j]) continue;
        const double *restrict p = base[j] + off[j];
        double *restrict dst = x[j] + filled;
        const long st = strides[j * ndim + last];
        if (st == 1 && run == m) xp[j] = p;       /* one contiguous run: read in place, no copy */
        else {
          xp[j] = x[j];
          if (st == 0) { const double v = *p; for (long i = 0; i < run; ++i) dst[i] = v; }
          else if (st == 1) { for (long i = 0; i < run; ++i) dst[i] = p[i]; }
          else { for (long i = 0; i < run; ++i) dst[i] = p[i * st]; }
        }
        off[j] += run * st;
      }
      filled += run;
      idx[last] += run;
      for (long d = last; d > 0 && idx[d] == shape[d]; --d) {   /* carry into the axes before */
        idx[d] = 0;
        ++idx[d - 1];
        for (int j = 0; j < 9; ++j) off[j] += strides[j * ndim + d - 1] - shape[d] * strides[j * ndim + d];
      }
    }
    coefficients_block(m, xp[0], xp[1], xp[2], xp[3], xp[4], xp[5], xp[6], xp[7], xp[8], a[0], a[1], a[2], a[3]);
    minors_block(m, a[0], a[1], a[2], a[3], h[0], h[1], h[2]);
    flagged += verdict_block(m, a[0], a[1], a[2], a[3], h[0], h[1], h[2], out + s);
  }
  return flagged;
}

/* runs every kernel on a few points (executes the instruction set the library was compiled for) */
int trailing_wheel_single_point_kernel_selftest(void)
{
  double x[9][4], a[4][4], h[3][4];
  const double *pin[9];
  double *pa[4], *ph[3];
  unsigned char out[4];
  for (int j = 0; j < 9; ++j) { for (int i = 0; i < 4; ++i) x[j][i] = 0.5 + 0.25 * i + 0.125 * j; pin[j] = x[j]; }
  for (int j = 0; j < 4; ++j) pa[j] = a[j];
  for (int j = 0; j < 3; ++j) ph[j] = h[j];
  const long shape[2] = {2, 2};
  long strides[9 * 2];
  for (int j = 0; j < 9; ++j) { strides[2 * j] = j % 2 ? 2 : 0; strides[2 * j + 1] = j % 3 ? 1 : 0; }
  trailing_wheel_single_point_kernel_hurwitz(4, pin, pa, ph);
  return trailing_wheel_single_point_kernel_stable_strided(1, 3, 2, shape, pin, strides, out) >= 0 ? 0 : 1;
}
