// GENERATED FILE - DO NOT EDIT. Written by derivations/derive_models.py (make derive).
// sympy 1.14.0, casadi 3.8.2.
#include <float.h>
#include <math.h>

/* Structure-of-arrays kernels: 9 parameters, polynomial of order 3 (see shimmy_sym/symbolic/kernel.py).
   Compile without fast-math and with -ffp-contract=off: the results then equal the casadi VM's bit for bit. */

#define SHIMMY_KB 256
#define SHIMMY_MAXDIM 64
#define SHIMMY_P 9
#define SHIMMY_K 4

/* expression block 1: the coefficients a_0..a_3 from the parameters */
static void coefficients_block(long m, const double *restrict x0, const double *restrict x1, const double *restrict x2, const double *restrict x3, const double *restrict x4, const double *restrict x5, const double *restrict x6, const double *restrict x7, const double *restrict x8, double *restrict a0, double *restrict a1, double *restrict a2, double *restrict a3)
{
  for (long i = 0; i < m; ++i) {
      const double v2 = x4[i] * x4[i];
      const double v3 = x1[i] * v2;
      const double v5 = x6[i] * x1[i];
      const double v6 = v2 + v5;
      const double v9 = x8[i] * x3[i];
      const double v10 = v9 * v2;
      const double v11 = v6 + v10;
      const double v13 = x5[i] * x4[i];
      const double v14 = v13 * x1[i];
      const double v15 = v11 + v14;
      const double v17 = x8[i] * x0[i];
      const double v18 = v17 * v2;
      const double v19 = v15 - v18;
      const double v20 = x3[i] * x3[i];
      const double v21 = x6[i] + v20;
      const double v22 = x8[i] * v2;
      const double v23 = v21 + v22;
      const double v25 = x7[i] * x1[i];
      const double v26 = v23 + v25;
      const double v28 = x3[i] * x2[i];
      const double v29 = v26 + v28;
      const double v30 = x5[i] * x4[i];
      const double v31 = v29 + v30;
      const double v32 = x3[i] * x0[i];
      const double v33 = v31 - v32;
      const double v34 = x2[i] * x0[i];
      const double v35 = v33 - v34;
      const double v36 = x7[i] + x3[i];
      const double v37 = v36 + x2[i];
      a0[i] = v3;
      a1[i] = v19;
      a2[i] = v35;
      a3[i] = v37;
  }
}

/* the block-1 values one by one (coefficients a_0..a_3):
   value k from its own parameters only */
static void value0_block(long m, const double *const *xp, double *restrict out)
{
  const double *restrict x1 = xp[1];
  const double *restrict x4 = xp[4];
  for (long i = 0; i < m; ++i) {
      const double v2 = x4[i] * x4[i];
      const double v3 = x1[i] * v2;
      out[i] = v3;
  }
}

static void value1_block(long m, const double *const *xp, double *restrict out)
{
  const double *restrict x0 = xp[0];
  const double *restrict x1 = xp[1];
  const double *restrict x3 = xp[3];
  const double *restrict x4 = xp[4];
  const double *restrict x5 = xp[5];
  const double *restrict x6 = xp[6];
  const double *restrict x8 = xp[8];
  for (long i = 0; i < m; ++i) {
      const double v2 = x4[i] * x4[i];
      const double v5 = x6[i] * x1[i];
      const double v6 = v2 + v5;
      const double v9 = x8[i] * x3[i];
      const double v10 = v9 * v2;
      const double v11 = v6 + v10;
      const double v13 = x5[i] * x4[i];
      const double v14 = v13 * x1[i];
      const double v15 = v11 + v14;
      const double v17 = x8[i] * x0[i];
      const double v18 = v17 * v2;
      const double v19 = v15 - v18;
      out[i] = v19;
  }
}

static void value2_block(long m, const double *const *xp, double *restrict out)
{
  const double *restrict x0 = xp[0];
  const double *restrict x1 = xp[1];
  const double *restrict x2 = xp[2];
  const double *restrict x3 = xp[3];
  const double *restrict x4 = xp[4];
  const double *restrict x5 = xp[5];
  const double *restrict x6 = xp[6];
  const double *restrict x7 = xp[7];
  const double *restrict x8 = xp[8];
  for (long i = 0; i < m; ++i) {
      const double v2 = x4[i] * x4[i];
      const double v20 = x3[i] * x3[i];
      const double v21 = x6[i] + v20;
      const double v22 = x8[i] * v2;
      const double v23 = v21 + v22;
      const double v25 = x7[i] * x1[i];
      const double v26 = v23 + v25;
      const double v28 = x3[i] * x2[i];
      const double v29 = v26 + v28;
      const double v30 = x5[i] * x4[i];
      const double v31 = v29 + v30;
      const double v32 = x3[i] * x0[i];
      const double v33 = v31 - v32;
      const double v34 = x2[i] * x0[i];
      const double v35 = v33 - v34;
      out[i] = v35;
  }
}

static void value3_block(long m, const double *const *xp, double *restrict out)
{
  const double *restrict x2 = xp[2];
  const double *restrict x3 = xp[3];
  const double *restrict x7 = xp[7];
  for (long i = 0; i < m; ++i) {
      const double v36 = x7[i] + x3[i];
      const double v37 = v36 + x2[i];
      out[i] = v37;
  }
}

/* expression block 2: the Hurwitz minors H_1..H_3, nested in the a_i */
static void minors_block(long m, const double *restrict a0, const double *restrict a1, const double *restrict a2, const double *restrict a3, double *restrict h0, double *restrict h1, double *restrict h2)
{
  for (long i = 0; i < m; ++i) {
      const double v38 = a1[i] * a2[i];
      const double v39 = a0[i] * a3[i];
      const double v40 = v38 - v39;
      const double v41 = a1[i] * a2[i];
      const double v42 = v41 * a3[i];
      const double v43 = a3[i] * a3[i];
      const double v44 = a0[i] * v43;
      const double v45 = v42 - v44;
      h0[i] = a1[i];
      h1[i] = v40;
      h2[i] = v45;
  }
}

/* coefficients a[0..3][0..n) and minors h[0..2][0..n) of n points; in[0..8][0..n) the parameters */
void trailing_wheel_straight_tangent_kernel_hurwitz(long n, const double *const *in, double *const *a, double *const *h)
{
  for (long s = 0; s < n; s += SHIMMY_KB) {
    const long m = n - s < SHIMMY_KB ? n - s : SHIMMY_KB;
    coefficients_block(m, in[0] + s, in[1] + s, in[2] + s, in[3] + s, in[4] + s, in[5] + s, in[6] + s, in[7] + s, in[8] + s, a[0] + s, a[1] + s, a[2] + s, a[3] + s);
    minors_block(m, a[0] + s, a[1] + s, a[2] + s, a[3] + s, h[0] + s, h[1] + s, h[2] + s);
  }
}

/* the plan: deps[k * 9 + j] = 1 where block-1 value k (k < 4) reads parameter j; row 4: the parameters
   the minors read directly; then the operations of each value's own loop and of the fused coefficients' loop
   (5 numbers: the plan's cost model).  deps NULL: nothing written.  Returns the number of block-1
   values, 4. */
long trailing_wheel_straight_tangent_kernel_plan(long *deps)
{
  static const long table[54] = {0, 1, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0, 1, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 12, 15, 2, 29, 0, 0, 0, 0};
  if (deps) for (long i = 0; i < 54; ++i) deps[i] = table[i];
  return 4;
}

static long verdict_block(long m, const double *restrict a0, const double *restrict a1, const double *restrict a2, const double *restrict a3, const double *restrict h0, const double *restrict h1, const double *restrict h2, unsigned char *restrict out)
{
  long flagged = 0, res[SHIMMY_KB];
  for (long i = 0; i < m; ++i) {
      const long pos = a0[i] > 0., neg = a0[i] < 0.;
      const double sg = (double)(pos - neg);
      long ok = pos | neg, slow = 0;
      double z;
      ok &= (long)(h0[i] * sg > 0.);
      z = fabs(h0[i]); slow |= (long)!(z >= 1e-250) | (long)(z > DBL_MAX);
      ok &= (long)(h1[i] > 0.);
      z = fabs(h1[i]); slow |= (long)!(z >= 1e-250) | (long)(z > DBL_MAX);
      ok &= (long)(h2[i] * sg > 0.);
      z = fabs(h2[i]); slow |= (long)!(z >= 1e-250) | (long)(z > DBL_MAX);
      const long finite = (long)(fabs(a0[i]) <= DBL_MAX) & (long)(fabs(a1[i]) <= DBL_MAX) & (long)(fabs(a2[i]) <= DBL_MAX) & (long)(fabs(a3[i]) <= DBL_MAX);
      const long flag = (finite ^ 1) | (slow & (pos | neg));
      res[i] = ok + flag * (2 - ok);              /* 2 where flagged, else the verdict */
      flagged += flag;
  }
  for (long i = 0; i < m; ++i) out[i] = (unsigned char)res[i];
  return flagged;
}

/* the verdict of points whose values are all computed here: one loop, nothing stored but the answer */
static long fused_verdict_block(long m, const double *const *xp, unsigned char *restrict out)
{
  long flagged = 0, res[SHIMMY_KB];
  const double *restrict x0 = xp[0];
  const double *restrict x1 = xp[1];
  const double *restrict x2 = xp[2];
  const double *restrict x3 = xp[3];
  const double *restrict x4 = xp[4];
  const double *restrict x5 = xp[5];
  const double *restrict x6 = xp[6];
  const double *restrict x7 = xp[7];
  const double *restrict x8 = xp[8];
  for (long i = 0; i < m; ++i) {
      const double v2 = x4[i] * x4[i];
      const double v3 = x1[i] * v2;
      const double v5 = x6[i] * x1[i];
      const double v6 = v2 + v5;
      const double v9 = x8[i] * x3[i];
      const double v10 = v9 * v2;
      const double v11 = v6 + v10;
      const double v13 = x5[i] * x4[i];
      const double v14 = v13 * x1[i];
      const double v15 = v11 + v14;
      const double v17 = x8[i] * x0[i];
      const double v18 = v17 * v2;
      const double v19 = v15 - v18;
      const double v20 = x3[i] * x3[i];
      const double v21 = x6[i] + v20;
      const double v22 = x8[i] * v2;
      const double v23 = v21 + v22;
      const double v25 = x7[i] * x1[i];
      const double v26 = v23 + v25;
      const double v28 = x3[i] * x2[i];
      const double v29 = v26 + v28;
      const double v30 = x5[i] * x4[i];
      const double v31 = v29 + v30;
      const double v32 = x3[i] * x0[i];
      const double v33 = v31 - v32;
      const double v34 = x2[i] * x0[i];
      const double v35 = v33 - v34;
      const double v36 = x7[i] + x3[i];
      const double v37 = v36 + x2[i];
      const double v38 = v19 * v35;
      const double v39 = v3 * v37;
      const double v40 = v38 - v39;
      const double v41 = v19 * v35;
      const double v42 = v41 * v37;
      const double v43 = v37 * v37;
      const double v44 = v3 * v43;
      const double v45 = v42 - v44;
      const long pos = v3 > 0., neg = v3 < 0.;
      const double sg = (double)(pos - neg);
      long ok = pos | neg, slow = 0;
      double z;
      ok &= (long)(v19 * sg > 0.);
      z = fabs(v19); slow |= (long)!(z >= 1e-250) | (long)(z > DBL_MAX);
      ok &= (long)(v40 > 0.);
      z = fabs(v40); slow |= (long)!(z >= 1e-250) | (long)(z > DBL_MAX);
      ok &= (long)(v45 * sg > 0.);
      z = fabs(v45); slow |= (long)!(z >= 1e-250) | (long)(z > DBL_MAX);
      const long finite = (long)(fabs(v3) <= DBL_MAX) & (long)(fabs(v19) <= DBL_MAX) & (long)(fabs(v35) <= DBL_MAX) & (long)(fabs(v37) <= DBL_MAX);
      const long flag = (finite ^ 1) | (slow & (pos | neg));
      res[i] = ok + flag * (2 - ok);
      flagged += flag;
  }
  for (long i = 0; i < m; ++i) out[i] = (unsigned char)res[i];
  return flagged;
}

/* Routh's count of points whose coefficients are all computed here (one loop) */
static long fused_routh_block(long m, const double *const *xp, unsigned char *restrict out)
{
  const double u = DBL_EPSILON;
  long flagged = 0, res[SHIMMY_KB];
  const double *restrict x0 = xp[0];
  const double *restrict x1 = xp[1];
  const double *restrict x2 = xp[2];
  const double *restrict x3 = xp[3];
  const double *restrict x4 = xp[4];
  const double *restrict x5 = xp[5];
  const double *restrict x6 = xp[6];
  const double *restrict x7 = xp[7];
  const double *restrict x8 = xp[8];
  for (long i = 0; i < m; ++i) {
      const double v2 = x4[i] * x4[i];
      const double v3 = x1[i] * v2;
      const double v5 = x6[i] * x1[i];
      const double v6 = v2 + v5;
      const double v9 = x8[i] * x3[i];
      const double v10 = v9 * v2;
      const double v11 = v6 + v10;
      const double v13 = x5[i] * x4[i];
      const double v14 = v13 * x1[i];
      const double v15 = v11 + v14;
      const double v17 = x8[i] * x0[i];
      const double v18 = v17 * v2;
      const double v19 = v15 - v18;
      const double v20 = x3[i] * x3[i];
      const double v21 = x6[i] + v20;
      const double v22 = x8[i] * v2;
      const double v23 = v21 + v22;
      const double v25 = x7[i] * x1[i];
      const double v26 = v23 + v25;
      const double v28 = x3[i] * x2[i];
      const double v29 = v26 + v28;
      const double v30 = x5[i] * x4[i];
      const double v31 = v29 + v30;
      const double v32 = x3[i] * x0[i];
      const double v33 = v31 - v32;
      const double v34 = x2[i] * x0[i];
      const double v35 = v33 - v34;
      const double v36 = x7[i] + x3[i];
      const double v37 = v36 + x2[i];
      long flag = 0, changes = 0;
      flag |= (long)!((fabs(v3) <= DBL_MAX) & (fabs(v19) <= DBL_MAX) & (fabs(v35) <= DBL_MAX) & (fabs(v37) <= DBL_MAX));
      flag |= (long)!((fabs(v3) >= 1e-280) & (fabs(v3) <= 1e280));
      flag |= (long)!((fabs(v19) >= 1e-280) & (fabs(v19) <= 1e280));
      const double p2_0 = v19 * v35;
      const double q2_0 = v3 * v37;
      const double n2_0 = p2_0 - q2_0;
      const double r2_0 = n2_0 / v19;
      const double e2_0 = (u * ((fabs(p2_0) + fabs(q2_0)) + fabs(n2_0))) / fabs(v19) + u * fabs(r2_0);
      flag |= (long)!(e2_0 <= 1e-3 * fabs(r2_0)) | (long)!(fabs(n2_0) > 1e-8 * (fabs(p2_0) + fabs(q2_0))) | (long)!((fabs(r2_0) >= 1e-280) & (fabs(r2_0) <= 1e280));
      const double p3_0 = r2_0 * v37;
      const double n3_0 = p3_0;
      const double r3_0 = n3_0 / r2_0;
      const double e3_0 = (fabs(v37) * e2_0 + u * fabs(n3_0) + fabs(r3_0) * e2_0) / fabs(r2_0) + u * fabs(r3_0);
      flag |= (long)!(e3_0 <= 1e-3 * fabs(r3_0)) | (long)!(fabs(n3_0) > 1e-8 * fabs(p3_0)) | (long)!((fabs(r3_0) >= 1e-280) & (fabs(r3_0) <= 1e280));
      changes += (long)(v3 < 0.) ^ (long)(v19 < 0.);
      changes += (long)(v19 < 0.) ^ (long)(r2_0 < 0.);
      changes += (long)(r2_0 < 0.) ^ (long)(r3_0 < 0.);
      res[i] = changes + flag * (255 - changes);
      flagged += flag;
  }
  for (long i = 0; i < m; ++i) out[i] = (unsigned char)res[i];
  return flagged;
}

/* Routh's array of the a_i, generated alongside the minors: out[i] = the number of sign changes of its first
   column (the right-half-plane roots), or 255 where a first-column entry is zero, non-finite, under/overflows,
   or is not certain to its sign (a running error bound of the array's arithmetic above 1e-3 of the entry, or a
   cancellation to 1e-8 of the terms it is the difference of: a point at or near the Hurwitz boundary, decided
   by the eigenvalues instead).  Returns the number of 255s. */
static long routh_block(long m, const double *restrict a0, const double *restrict a1, const double *restrict a2, const double *restrict a3, unsigned char *restrict out)
{
  const double u = DBL_EPSILON;
  long flagged = 0, res[SHIMMY_KB];
  for (long i = 0; i < m; ++i) {
      long flag = 0, changes = 0;
      flag |= (long)!((fabs(a0[i]) <= DBL_MAX) & (fabs(a1[i]) <= DBL_MAX) & (fabs(a2[i]) <= DBL_MAX) & (fabs(a3[i]) <= DBL_MAX));
      flag |= (long)!((fabs(a0[i]) >= 1e-280) & (fabs(a0[i]) <= 1e280));
      flag |= (long)!((fabs(a1[i]) >= 1e-280) & (fabs(a1[i]) <= 1e280));
      const double p2_0 = a1[i] * a2[i];
      const double q2_0 = a0[i] * a3[i];
      const double n2_0 = p2_0 - q2_0;
      const double r2_0 = n2_0 / a1[i];
      const double e2_0 = (u * ((fabs(p2_0) + fabs(q2_0)) + fabs(n2_0))) / fabs(a1[i]) + u * fabs(r2_0);
      flag |= (long)!(e2_0 <= 1e-3 * fabs(r2_0)) | (long)!(fabs(n2_0) > 1e-8 * (fabs(p2_0) + fabs(q2_0))) | (long)!((fabs(r2_0) >= 1e-280) & (fabs(r2_0) <= 1e280));
      const double p3_0 = r2_0 * a3[i];
      const double n3_0 = p3_0;
      const double r3_0 = n3_0 / r2_0;
      const double e3_0 = (fabs(a3[i]) * e2_0 + u * fabs(n3_0) + fabs(r3_0) * e2_0) / fabs(r2_0) + u * fabs(r3_0);
      flag |= (long)!(e3_0 <= 1e-3 * fabs(r3_0)) | (long)!(fabs(n3_0) > 1e-8 * fabs(p3_0)) | (long)!((fabs(r3_0) >= 1e-280) & (fabs(r3_0) <= 1e280));
      changes += (long)(a0[i] < 0.) ^ (long)(a1[i] < 0.);
      changes += (long)(a1[i] < 0.) ^ (long)(r2_0 < 0.);
      changes += (long)(r2_0 < 0.) ^ (long)(r3_0 < 0.);
      res[i] = changes + flag * (255 - changes);
      flagged += flag;
  }
  for (long i = 0; i < m; ++i) out[i] = (unsigned char)res[i];
  return flagged;
}

static long first_bad(const double *q, long run, long st, long dom)
{
  for (long i = 0; i < run; ++i) {
    const double x = q[i * st];
    if (!(x <= DBL_MAX) || (dom == 1 && !(x >= -DBL_MAX)) || (dom == 2 && !(x > 0.)) || (dom == 3 && !(x >= 0.)))
      return i;
  }
  return -1;
}

/* whether a gathered run breaks its parameter's domain (dom 1: finite; 2: finite and > 0; 3: finite and >= 0) */
static int run_bad(const double *restrict q, long run, long dom)
{
  int b = 0;
  if (dom == 1) for (long i = 0; i < run; ++i) b |= !((q[i] >= -DBL_MAX) & (q[i] <= DBL_MAX));
  else if (dom == 2) for (long i = 0; i < run; ++i) b |= !((q[i] > 0.) & (q[i] <= DBL_MAX));
  else if (dom == 3) for (long i = 0; i < run; ++i) b |= !((q[i] >= 0.) & (q[i] <= DBL_MAX));
  return b;
}

/* The walker of a broadcast grid: the flat C-order points start..start+n of ndim axes of lengths
   shape[0..ndim).  Sources c < 9 are the parameters, c = 9 + k the block-1 value k; source c at the
   multi-index idx is base[c][sum_d idx[d] stride[c][d]] (strides in elements, 0 along a broadcast axis;
   stride[c] = strides + c * ndim).  The sources a block needs are gathered into local columns run by run
   along the last axis (read in place where a block is one contiguous run), so nothing of grid size is ever
   allocated and one call covers a whole task (no per-block call from Python).

   mode 0: the strict Hurwitz verdict of Model.is_stable into out (1 stable, 0 not stable, 2 slow path);
   mode 1: Routh's count of right-half-plane roots into out (255: decide by the eigenvalues);
   in both, value k is read from source 9 + k where pre[k] (the plan precomputed it on its own shape), else
   computed from the parameters; returns the number of 2s (255s).
   mode 2: the values k with pre[k] into vals[k][start..start+n) (contiguous, of the grid's size); returns 0.
   dom[j] (0 unchecked, 1 finite, 2 finite and > 0, 3 finite and >= 0) is checked on every parameter read
   (fused validation): the first flat index that breaks it goes to *bad and the call returns -2.  Returns -1
   for a bad argument. */
long trailing_wheel_straight_tangent_kernel_strided(long mode, long start, long n, long ndim, const long *shape, const double *const *base,
                   const long *strides, const long *pre, const long *dom, unsigned char *out,
                   double *const *vals, long *bad)
{
  double x[SHIMMY_P + SHIMMY_K][SHIMMY_KB], v[SHIMMY_K][SHIMMY_KB], h[3][SHIMMY_KB];
  const double *xp[SHIMMY_P + SHIMMY_K];           /* where block j's source column is read from */
  const double *vp[SHIMMY_K];
  long idx[SHIMMY_MAXDIM], off[SHIMMY_P + SHIMMY_K], fixed[SHIMMY_P + SHIMMY_K], need[SHIMMY_P + SHIMMY_K];
  long deps[(SHIMMY_K + 1) * SHIMMY_P];
  const int C = SHIMMY_P + SHIMMY_K;
  if (ndim < 1 || ndim > SHIMMY_MAXDIM || start < 0 || n < 0 || mode < 0 || mode > 2) return -1;
  trailing_wheel_straight_tangent_kernel_plan(deps);
  for (int c = 0; c < C; ++c) need[c] = 0;
  for (int k = 0; k <= SHIMMY_K; ++k) {
    const int computed = k == SHIMMY_K || (mode == 2 ? pre[k] != 0 : pre[k] == 0);
    if (k < SHIMMY_K && mode != 2 && pre[k]) need[SHIMMY_P + k] = 1;
    if (computed) for (int j = 0; j < SHIMMY_P; ++j) need[j] |= deps[k * SHIMMY_P + j];
  }
  for (int c = 0; c < C; ++c) {
    fixed[c] = 1;
    for (long d = 0; d < ndim; ++d) fixed[c] &= strides[c * ndim + d] == 0;
  }
  /* unravel start into idx and the offsets */
  long rest = start;
  for (long d = ndim - 1; d >= 0; --d) { idx[d] = rest % shape[d]; rest /= shape[d]; }
  for (int c = 0; c < C; ++c) {
    off[c] = 0;
    xp[c] = x[c];
    if (!need[c]) continue;
    for (long d = 0; d < ndim; ++d) off[c] += idx[d] * strides[c * ndim + d];
    if (fixed[c]) {                                  /* a constant: checked and filled once */
      if (c < SHIMMY_P && dom[c] && n > 0 && run_bad(base[c], 1, dom[c])) { *bad = start; return -2; }
      for (long i = 0; i < SHIMMY_KB; ++i) x[c][i] = base[c][0];
    }
  }
  for (int k = 0; k < SHIMMY_K; ++k) vp[k] = (mode != 2 && pre[k]) ? x[SHIMMY_P + k] : v[k];
  const long last = ndim - 1, inner = shape[last];
  long flagged = 0;
  for (long s = 0; s < n; s += SHIMMY_KB) {
    const long m = n - s < SHIMMY_KB ? n - s : SHIMMY_KB;
    for (long filled = 0; filled < m;) {
      long run = inner - idx[last];
      if (run > m - filled) run = m - filled;
      for (int c = 0; c < C; ++c) {
        if (!need[c] || fixed[c]) continue;
        const double *restrict p = base[c] + off[c];
        double *restrict dst = x[c] + filled;
        const long st = strides[c * ndim + last];
        if (st == 1 && run == m) xp[c] = p;       /* one contiguous run: read in place, no copy */
        else {
          xp[c] = x[c];
          if (st == 0) { const double q = *p; for (long i = 0; i < run; ++i) dst[i] = q; }
          else if (st == 1) { for (long i = 0; i < run; ++i) dst[i] = p[i]; }
          else { for (long i = 0; i < run; ++i) dst[i] = p[i * st]; }
        }
      }
      int broken = 0;                                 /* fused validation of what this run read */
      for (int j = 0; j < SHIMMY_P; ++j) {
        if (!need[j] || fixed[j] || !dom[j]) continue;
        const long st = strides[j * ndim + last];
        const double *q = st == 0 ? base[j] + off[j] : (xp[j] == x[j] ? x[j] + filled : xp[j]);
        broken |= run_bad(q, st == 0 ? 1 : run, dom[j]);
      }
      if (broken) {
        long first = run;                           /* the first offending point of this run */
        for (int j = 0; j < SHIMMY_P; ++j) {
          if (!need[j] || fixed[j] || !dom[j]) continue;
          const long st = strides[j * ndim + last];
          const long b = first_bad(base[j] + off[j], st == 0 ? 1 : run, st, dom[j]);
          if (b >= 0 && b < first) first = b;
        }
        *bad = start + s + filled + (first < run ? first : 0);
        return -2;
      }
      for (int c = 0; c < C; ++c) if (need[c] && !fixed[c]) off[c] += run * strides[c * ndim + last];
      filled += run;
      idx[last] += run;
      for (long d = last; d > 0 && idx[d] == shape[d]; --d) {   /* carry into the axes before */
        idx[d] = 0;
        ++idx[d - 1];
        for (int c = 0; c < C; ++c) if (need[c]) off[c] += strides[c * ndim + d - 1] - shape[d] * strides[c * ndim + d];
      }
    }
    for (int k = 0; k < SHIMMY_K; ++k) if (mode != 2 && pre[k]) vp[k] = xp[SHIMMY_P + k];
    if (mode == 2) {
      if (pre[0]) value0_block(m, xp, vals[0] + start + s);
      if (pre[1]) value1_block(m, xp, vals[1] + start + s);
      if (pre[2]) value2_block(m, xp, vals[2] + start + s);
      if (pre[3]) value3_block(m, xp, vals[3] + start + s);
      continue;
    }
    int all = 1;
    for (int k = 0; k < SHIMMY_K; ++k) all &= pre[k] == 0;
    if (all) {                                  /* nothing planned: the fused loops */
      flagged += mode == 0 ? fused_verdict_block(m, xp, out + s) : fused_routh_block(m, xp, out + s);
      continue;
    }
      if (!pre[0]) value0_block(m, xp, v[0]);
      if (!pre[1]) value1_block(m, xp, v[1]);
      if (!pre[2]) value2_block(m, xp, v[2]);
      if (!pre[3]) value3_block(m, xp, v[3]);
    if (mode == 0) {
      minors_block(m, vp[0], vp[1], vp[2], vp[3], h[0], h[1], h[2]);
      flagged += verdict_block(m, vp[0], vp[1], vp[2], vp[3], h[0], h[1], h[2], out + s);
    } else flagged += routh_block(m, vp[0], vp[1], vp[2], vp[3], out + s);
  }
  return flagged;
}

/* runs every kernel on a few points (executes the instruction set the library was compiled for) */
int trailing_wheel_straight_tangent_kernel_selftest(void)
{
  double x[9][4], a[4][4], h[3][4], pv[SHIMMY_K][4];
  const double *pin[SHIMMY_P + SHIMMY_K];
  double *pa[4], *ph[3], *vals[SHIMMY_K];
  unsigned char out[4];
  long pre[SHIMMY_K], dom[SHIMMY_P], bad = -1, got = 0;
  for (int j = 0; j < 9; ++j) { for (int i = 0; i < 4; ++i) x[j][i] = 0.5 + 0.25 * i + 0.125 * j; pin[j] = x[j]; dom[j] = 2; }
  for (int k = 0; k < SHIMMY_K; ++k) { pin[SHIMMY_P + k] = pv[k]; vals[k] = pv[k]; pre[k] = k % 2; }
  for (int j = 0; j < 4; ++j) pa[j] = a[j];
  for (int j = 0; j < 3; ++j) ph[j] = h[j];
  const long shape[2] = {2, 2};
  long strides[(SHIMMY_P + SHIMMY_K) * 2];
  for (int j = 0; j < SHIMMY_P + SHIMMY_K; ++j) { strides[2 * j] = j % 2 ? 2 : 0; strides[2 * j + 1] = j % 3 ? 1 : 0; }
  for (int k = 0; k < SHIMMY_K; ++k) { strides[2 * (SHIMMY_P + k)] = 2; strides[2 * (SHIMMY_P + k) + 1] = 1; }
  trailing_wheel_straight_tangent_kernel_hurwitz(4, pin, pa, ph);
  got |= trailing_wheel_straight_tangent_kernel_strided(2, 0, 4, 2, shape, pin, strides, pre, dom, out, vals, &bad);
  got |= trailing_wheel_straight_tangent_kernel_strided(0, 1, 3, 2, shape, pin, strides, pre, dom, out, vals, &bad) < 0;
  got |= trailing_wheel_straight_tangent_kernel_strided(1, 0, 4, 2, shape, pin, strides, pre, dom, out, vals, &bad) < 0;
  return got ? 1 : 0;
}
