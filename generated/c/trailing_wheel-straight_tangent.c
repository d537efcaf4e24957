// GENERATED FILE - DO NOT EDIT. Written by derivations/derive_models.py (make derive).
// sympy 1.14.0, casadi 3.8.2.
/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) trailing_wheel_straight_tangent_map_ ## ID
#endif

#include <math.h>

#ifndef casadi_real
#define casadi_real double
#endif

#ifndef casadi_int
#define casadi_int long long int
#endif

/* Add prefix to internal symbols */
#define casadi_copy CASADI_PREFIX(copy)
#define casadi_f0 CASADI_PREFIX(f0)
#define casadi_f1 CASADI_PREFIX(f1)
#define casadi_f2 CASADI_PREFIX(f2)
#define casadi_f3 CASADI_PREFIX(f3)
#define casadi_f4 CASADI_PREFIX(f4)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s4 CASADI_PREFIX(s4)
#define casadi_s5 CASADI_PREFIX(s5)
#define casadi_sq CASADI_PREFIX(sq)
#define casadi_zeros CASADI_PREFIX(zeros)

/* Symbol visibility in DLLs */
#ifndef CASADI_SYMBOL_EXPORT
  #if defined(_WIN32) || defined(__WIN32__) || defined(__CYGWIN__)
    #if defined(STATIC_LINKED)
      #define CASADI_SYMBOL_EXPORT
    #else
      #define CASADI_SYMBOL_EXPORT __declspec(dllexport)
    #endif
  #elif defined(__GNUC__) && defined(GCC_HASCLASSVISIBILITY)
    #define CASADI_SYMBOL_EXPORT __attribute__ ((visibility ("default")))
  #else
    #define CASADI_SYMBOL_EXPORT
  #endif
#endif

casadi_real casadi_sq(casadi_real x) { return x*x;}

void casadi_copy(const casadi_real* x, casadi_int n, casadi_real* y) {
  casadi_int i;
  if (y) {
    if (x) {
      for (i=0; i<n; ++i) *y++ = *x++;
    } else {
      for (i=0; i<n; ++i) *y++ = 0.;
    }
  }
}

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void trailing_wheel_straight_tangent_map_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int trailing_wheel_straight_tangent_map_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int trailing_wheel_straight_tangent_map_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {1, 8192, 1};
static const casadi_int casadi_s1[3] = {4, 8192, 1};
static const casadi_int casadi_s2[3] = {3, 8192, 1};
static const casadi_int casadi_s3[3] = {1, 128, 1};
static const casadi_int casadi_s4[3] = {4, 128, 1};
static const casadi_int casadi_s5[3] = {3, 128, 1};

static const casadi_real casadi_zeros[8192] = 
  {0.};

/* trailing_wheel_straight_tangent:(a,sigma,t,e,V,k,kappa,c_psi,C_gyr)->(coefficients[4],hurwitz[3]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10;
  a00=arg[1]? arg[1][0] : 0;
  a01=arg[4]? arg[4][0] : 0;
  a02=casadi_sq(a01);
  a03=(a00*a02);
  if (res[0]!=0) res[0][0]=a03;
  a04=arg[6]? arg[6][0] : 0;
  a05=(a04*a00);
  a05=(a02+a05);
  a06=arg[8]? arg[8][0] : 0;
  a07=arg[3]? arg[3][0] : 0;
  a08=(a06*a07);
  a08=(a08*a02);
  a05=(a05+a08);
  a08=arg[5]? arg[5][0] : 0;
  a09=(a08*a01);
  a09=(a09*a00);
  a05=(a05+a09);
  a09=arg[0]? arg[0][0] : 0;
  a10=(a06*a09);
  a10=(a10*a02);
  a05=(a05-a10);
  if (res[0]!=0) res[0][1]=a05;
  a10=casadi_sq(a07);
  a04=(a04+a10);
  a06=(a06*a02);
  a04=(a04+a06);
  a06=arg[7]? arg[7][0] : 0;
  a00=(a06*a00);
  a04=(a04+a00);
  a00=arg[2]? arg[2][0] : 0;
  a02=(a07*a00);
  a04=(a04+a02);
  a08=(a08*a01);
  a04=(a04+a08);
  a08=(a07*a09);
  a04=(a04-a08);
  a09=(a00*a09);
  a04=(a04-a09);
  if (res[0]!=0) res[0][2]=a04;
  a06=(a06+a07);
  a06=(a06+a00);
  if (res[0]!=0) res[0][3]=a06;
  if (res[1]!=0) res[1][0]=a05;
  a00=(a05*a04);
  a07=(a03*a06);
  a00=(a00-a07);
  if (res[1]!=0) res[1][1]=a00;
  a05=(a05*a04);
  a05=(a05*a06);
  a06=casadi_sq(a06);
  a03=(a03*a06);
  a05=(a05-a03);
  if (res[1]!=0) res[1][2]=a05;
  return 0;
}

/* map8192_trailing_wheel_straight_tangent:(a[1x8192],sigma[1x8192],t[1x8192],e[1x8192],V[1x8192],k[1x8192],kappa[1x8192],c_psi[1x8192],C_gyr[1x8192])->(coefficients[4x8192],hurwitz[3x8192]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+2;
  for (i=0; i<2; ++i) res1[i]=res[i];
  for (i=0; i<8192; ++i) {
    if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=1;
    if (arg1[1]) arg1[1]+=1;
    if (arg1[2]) arg1[2]+=1;
    if (arg1[3]) arg1[3]+=1;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=1;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=3;
  }
  return 0;
}

/* trailing_wheel_straight_tangent_map:(a[1x8192],sigma[1x8192],t[1x8192],e[1x8192],V[1x8192],k[1x8192],kappa[1x8192],c_psi[1x8192],C_gyr[1x8192])->(coefficients[4x8192],hurwitz[3x8192]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w09=w+11, *w10=w+32779;
  const casadi_real **arg1=arg+9, *wr00, *wr01, *wr02, *wr03, *wr04, *wr05, *wr06, *wr07, *wr08;
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  wr01 = arg[1] ? arg[1] : casadi_zeros;
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  wr03 = arg[3] ? arg[3] : casadi_zeros;
  wr04 = arg[4] ? arg[4] : casadi_zeros;
  wr05 = arg[5] ? arg[5] : casadi_zeros;
  wr06 = arg[6] ? arg[6] : casadi_zeros;
  wr07 = arg[7] ? arg[7] : casadi_zeros;
  wr08 = arg[8] ? arg[8] : casadi_zeros;
  arg1[0]=wr00;
  arg1[1]=wr01;
  arg1[2]=wr02;
  arg1[3]=wr03;
  arg1[4]=wr04;
  arg1[5]=wr05;
  arg1[6]=wr06;
  arg1[7]=wr07;
  arg1[8]=wr08;
  res1[0]=w09;
  res1[1]=w10;
  if (casadi_f1(arg1, res1, iw, w, 0)) return 1;
  casadi_copy(w09, 32768, res[0]);
  casadi_copy(w10, 24576, res[1]);
  return 0;
}

CASADI_SYMBOL_EXPORT int trailing_wheel_straight_tangent_map(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int trailing_wheel_straight_tangent_map_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void trailing_wheel_straight_tangent_map_release(int mem) {
}

CASADI_SYMBOL_EXPORT void trailing_wheel_straight_tangent_map_incref(void) {
}

CASADI_SYMBOL_EXPORT void trailing_wheel_straight_tangent_map_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int trailing_wheel_straight_tangent_map_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int trailing_wheel_straight_tangent_map_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real trailing_wheel_straight_tangent_map_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* trailing_wheel_straight_tangent_map_name_in(casadi_int i) {
  switch (i) {
    case 0: return "a";
    case 1: return "sigma";
    case 2: return "t";
    case 3: return "e";
    case 4: return "V";
    case 5: return "k";
    case 6: return "kappa";
    case 7: return "c_psi";
    case 8: return "C_gyr";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* trailing_wheel_straight_tangent_map_name_out(casadi_int i) {
  switch (i) {
    case 0: return "coefficients";
    case 1: return "hurwitz";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* trailing_wheel_straight_tangent_map_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    case 4: return casadi_s0;
    case 5: return casadi_s0;
    case 6: return casadi_s0;
    case 7: return casadi_s0;
    case 8: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* trailing_wheel_straight_tangent_map_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int trailing_wheel_straight_tangent_map_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 27;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 57355;
  return 0;
}

CASADI_SYMBOL_EXPORT int trailing_wheel_straight_tangent_map_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 27*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 57355*sizeof(casadi_real);
  return 0;
}

/* map128_trailing_wheel_straight_tangent:(a[1x128],sigma[1x128],t[1x128],e[1x128],V[1x128],k[1x128],kappa[1x128],c_psi[1x128],C_gyr[1x128])->(coefficients[4x128],hurwitz[3x128]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+2;
  for (i=0; i<2; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=1;
    if (arg1[1]) arg1[1]+=1;
    if (arg1[2]) arg1[2]+=1;
    if (arg1[3]) arg1[3]+=1;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=1;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=3;
  }
  return 0;
}

/* trailing_wheel_straight_tangent_map128:(a[1x128],sigma[1x128],t[1x128],e[1x128],V[1x128],k[1x128],kappa[1x128],c_psi[1x128],C_gyr[1x128])->(coefficients[4x128],hurwitz[3x128]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w09=w+11, *w10=w+523;
  const casadi_real **arg1=arg+9, *wr00, *wr01, *wr02, *wr03, *wr04, *wr05, *wr06, *wr07, *wr08;
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  wr01 = arg[1] ? arg[1] : casadi_zeros;
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  wr03 = arg[3] ? arg[3] : casadi_zeros;
  wr04 = arg[4] ? arg[4] : casadi_zeros;
  wr05 = arg[5] ? arg[5] : casadi_zeros;
  wr06 = arg[6] ? arg[6] : casadi_zeros;
  wr07 = arg[7] ? arg[7] : casadi_zeros;
  wr08 = arg[8] ? arg[8] : casadi_zeros;
  arg1[0]=wr00;
  arg1[1]=wr01;
  arg1[2]=wr02;
  arg1[3]=wr03;
  arg1[4]=wr04;
  arg1[5]=wr05;
  arg1[6]=wr06;
  arg1[7]=wr07;
  arg1[8]=wr08;
  res1[0]=w09;
  res1[1]=w10;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  casadi_copy(w09, 512, res[0]);
  casadi_copy(w10, 384, res[1]);
  return 0;
}

CASADI_SYMBOL_EXPORT int trailing_wheel_straight_tangent_map128(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int trailing_wheel_straight_tangent_map128_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void trailing_wheel_straight_tangent_map128_release(int mem) {
}

CASADI_SYMBOL_EXPORT void trailing_wheel_straight_tangent_map128_incref(void) {
}

CASADI_SYMBOL_EXPORT void trailing_wheel_straight_tangent_map128_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int trailing_wheel_straight_tangent_map128_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int trailing_wheel_straight_tangent_map128_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real trailing_wheel_straight_tangent_map128_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* trailing_wheel_straight_tangent_map128_name_in(casadi_int i) {
  switch (i) {
    case 0: return "a";
    case 1: return "sigma";
    case 2: return "t";
    case 3: return "e";
    case 4: return "V";
    case 5: return "k";
    case 6: return "kappa";
    case 7: return "c_psi";
    case 8: return "C_gyr";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* trailing_wheel_straight_tangent_map128_name_out(casadi_int i) {
  switch (i) {
    case 0: return "coefficients";
    case 1: return "hurwitz";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* trailing_wheel_straight_tangent_map128_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s3;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    case 7: return casadi_s3;
    case 8: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* trailing_wheel_straight_tangent_map128_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int trailing_wheel_straight_tangent_map128_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 27;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 907;
  return 0;
}

CASADI_SYMBOL_EXPORT int trailing_wheel_straight_tangent_map128_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 27*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 907*sizeof(casadi_real);
  return 0;
}


