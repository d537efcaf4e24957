// GENERATED FILE - DO NOT EDIT. Written by derivations/derive_models.py (make derive).
// sympy 1.14.0, casadi 3.8.2.
/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) rigid_wheel_boundary_ ## ID
#endif

#include <math.h>

#ifndef casadi_real
#define casadi_real double
#endif

#ifndef casadi_int
#define casadi_int long long int
#endif

/* Add prefix to internal symbols */
#define casadi_f0 CASADI_PREFIX(f0)
#define casadi_fabs CASADI_PREFIX(fabs)
#define casadi_fmax CASADI_PREFIX(fmax)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_sq CASADI_PREFIX(sq)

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

casadi_real casadi_fabs(casadi_real x) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x>0 ? x : -x;
#else
  return fabs(x);
#endif
}

casadi_real casadi_fmax(casadi_real x, casadi_real y) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x>y ? x : y;
#else
  return fmax(x, y);
#endif
}

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void rigid_wheel_boundary_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int rigid_wheel_boundary_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int rigid_wheel_boundary_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {7, 1, 1};
static const casadi_int casadi_s1[3] = {4, 1, 1};
static const casadi_int casadi_s2[3] = {2, 1, 1};
static const casadi_int casadi_s3[3] = {2, 7, 1};

/* rigid_wheel_boundary:(p[7])->(coefficients[4],g[2],dg[2x7],scale[2]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[0]? arg[0][1] : 0;
  a02=arg[0]? arg[0][2] : 0;
  a03=casadi_sq(a02);
  a04=(a01*a03);
  a00=(a00+a04);
  if (res[0]!=0) res[0][0]=a00;
  a04=arg[0]? arg[0][4] : 0;
  a05=(a02*a01);
  a06=arg[0]? arg[0][3] : 0;
  a07=(a05*a06);
  a04=(a04+a07);
  if (res[0]!=0) res[0][1]=a04;
  a07=arg[0]? arg[0][5] : 0;
  a08=arg[0]? arg[0][6] : 0;
  a09=(a08*a03);
  a07=(a07+a09);
  if (res[0]!=0) res[0][2]=a07;
  a09=(a08*a02);
  a10=(a09*a06);
  if (res[0]!=0) res[0][3]=a10;
  if (res[1]!=0) res[1][0]=a10;
  a11=(a04*a07);
  a12=(a00*a10);
  a11=(a11-a12);
  if (res[1]!=0) res[1][1]=a11;
  a11=0.;
  if (res[2]!=0) res[2][0]=a11;
  a12=(-a10);
  if (res[2]!=0) res[2][1]=a12;
  if (res[2]!=0) res[2][2]=a11;
  a12=(a06*a07);
  a13=(a02*a12);
  a14=(a03*a10);
  a13=(a13-a14);
  if (res[2]!=0) res[2][3]=a13;
  a13=(a08*a06);
  if (res[2]!=0) res[2][4]=a13;
  a13=(2.*a02);
  a14=(a08*a04);
  a15=(a01*a10);
  a14=(a14-a15);
  a13=(a13*a14);
  a01=(a01*a12);
  a13=(a13+a01);
  a01=(a06*a00);
  a08=(a08*a01);
  a13=(a13-a08);
  if (res[2]!=0) res[2][5]=a13;
  if (res[2]!=0) res[2][6]=a09;
  a05=(a05*a07);
  a09=(a09*a00);
  a05=(a05-a09);
  if (res[2]!=0) res[2][7]=a05;
  if (res[2]!=0) res[2][8]=a11;
  if (res[2]!=0) res[2][9]=a07;
  if (res[2]!=0) res[2][10]=a11;
  if (res[2]!=0) res[2][11]=a04;
  a06=(a02*a06);
  if (res[2]!=0) res[2][12]=a06;
  a03=(a03*a04);
  a02=(a02*a01);
  a03=(a03-a02);
  if (res[2]!=0) res[2][13]=a03;
  a00=casadi_fabs(a00);
  a03=1.0000000000000000e-300;
  a00=casadi_fmax(a00,a03);
  a04=casadi_fabs(a04);
  a04=(a04/a00);
  a07=casadi_fabs(a07);
  a07=(a07/a00);
  a07=sqrt(a07);
  a04=casadi_fmax(a04,a07);
  a10=casadi_fabs(a10);
  a10=(a10/a00);
  a07=3.3333333333333331e-01;
  a10=pow(a10,a07);
  a04=casadi_fmax(a04,a10);
  a04=casadi_fmax(a04,a03);
  a03=casadi_sq(a04);
  a03=(a04*a03);
  a03=(a00*a03);
  if (res[3]!=0) res[3][0]=a03;
  a00=casadi_sq(a00);
  a03=casadi_sq(a04);
  a04=(a04*a03);
  a00=(a00*a04);
  if (res[3]!=0) res[3][1]=a00;
  return 0;
}

CASADI_SYMBOL_EXPORT int rigid_wheel_boundary(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int rigid_wheel_boundary_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void rigid_wheel_boundary_release(int mem) {
}

CASADI_SYMBOL_EXPORT void rigid_wheel_boundary_incref(void) {
}

CASADI_SYMBOL_EXPORT void rigid_wheel_boundary_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int rigid_wheel_boundary_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int rigid_wheel_boundary_n_out(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_real rigid_wheel_boundary_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* rigid_wheel_boundary_name_in(casadi_int i) {
  switch (i) {
    case 0: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* rigid_wheel_boundary_name_out(casadi_int i) {
  switch (i) {
    case 0: return "coefficients";
    case 1: return "g";
    case 2: return "dg";
    case 3: return "scale";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* rigid_wheel_boundary_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* rigid_wheel_boundary_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s2;
    case 2: return casadi_s3;
    case 3: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int rigid_wheel_boundary_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int rigid_wheel_boundary_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


