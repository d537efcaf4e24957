// GENERATED FILE - DO NOT EDIT. Written by derivations/derive_models.py (make derive).
// sympy 1.14.0, casadi 3.8.2.
/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) yaw_lateral_map_ ## ID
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
CASADI_SYMBOL_EXPORT void yaw_lateral_map_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int yaw_lateral_map_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int yaw_lateral_map_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {1, 8192, 1};
static const casadi_int casadi_s1[3] = {6, 8192, 1};
static const casadi_int casadi_s2[3] = {5, 8192, 1};
static const casadi_int casadi_s3[3] = {1, 128, 1};
static const casadi_int casadi_s4[3] = {6, 128, 1};
static const casadi_int casadi_s5[3] = {5, 128, 1};

static const casadi_real casadi_zeros[8192] = 
  {0.};

/* yaw_lateral:(a,sigma,t,e,V,k,kappa,c_psi,c_y,m,beta,zeta,f,k_y)->(coefficients[6],hurwitz[5]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24;
  a00=arg[9]? arg[9][0] : 0;
  a01=arg[1]? arg[1][0] : 0;
  a02=(a00*a01);
  if (res[0]!=0) res[0][0]=a02;
  a03=arg[13]? arg[13][0] : 0;
  a04=(a03*a01);
  a05=arg[4]? arg[4][0] : 0;
  a06=(a05*a00);
  a04=(a04+a06);
  a06=arg[5]? arg[5][0] : 0;
  a07=(a06*a00);
  a07=(a07*a01);
  a04=(a04+a07);
  a07=(a03*a00);
  a07=(a07*a01);
  a08=arg[12]? arg[12][0] : 0;
  a09=casadi_sq(a08);
  a07=(a07*a09);
  a04=(a04+a07);
  a07=arg[6]? arg[6][0] : 0;
  a10=(a07*a00);
  a10=(a10*a01);
  a10=(a10/a05);
  a04=(a04+a10);
  a10=arg[10]? arg[10][0] : 0;
  a11=(a10*a08);
  a11=(a11*a05);
  a11=(a11*a01);
  a12=casadi_sq(a00);
  a11=(a11*a12);
  a04=(a04+a11);
  if (res[0]!=0) res[0][1]=a04;
  a11=arg[11]? arg[11][0] : 0;
  a13=casadi_sq(a11);
  a14=arg[8]? arg[8][0] : 0;
  a15=(a14*a01);
  a15=(a13+a15);
  a16=(a03*a05);
  a15=(a15+a16);
  a16=(a07*a00);
  a15=(a15+a16);
  a16=arg[3]? arg[3][0] : 0;
  a17=casadi_sq(a16);
  a18=(a00*a17);
  a15=(a15+a18);
  a18=arg[7]? arg[7][0] : 0;
  a19=(a18*a00);
  a19=(a19*a01);
  a15=(a15+a19);
  a19=arg[2]? arg[2][0] : 0;
  a20=(a16*a19);
  a20=(a20*a00);
  a15=(a15+a20);
  a20=arg[0]? arg[0][0] : 0;
  a21=(a08*a20);
  a21=(a21*a00);
  a15=(a15+a21);
  a21=(a11*a00);
  a21=(a21*a09);
  a15=(a15+a21);
  a21=(a06*a03);
  a21=(a21*a01);
  a15=(a15+a21);
  a21=(a06*a05);
  a21=(a21*a00);
  a15=(a15+a21);
  a21=(a16*a08);
  a21=(a21*a00);
  a15=(a15-a21);
  a21=(a16*a20);
  a21=(a21*a00);
  a15=(a15-a21);
  a21=(a19*a20);
  a21=(a21*a00);
  a15=(a15-a21);
  a21=(a10*a08);
  a22=casadi_sq(a05);
  a21=(a21*a22);
  a21=(a21*a12);
  a15=(a15+a21);
  a21=(a14*a00);
  a21=(a21*a01);
  a21=(a21*a09);
  a15=(a15+a21);
  a21=(a03*a07);
  a21=(a21*a01);
  a21=(a21/a05);
  a15=(a15+a21);
  a21=(a03*a05);
  a21=(a21*a00);
  a21=(a21*a09);
  a15=(a15+a21);
  a21=casadi_sq(a10);
  a23=(a01*a21);
  a23=(a23*a22);
  a23=(a23*a12);
  a15=(a15+a23);
  a23=(a16*a08);
  a23=(a23*a11);
  a23=(a23*a00);
  a15=(a15-a23);
  a23=(a08*a19);
  a23=(a23*a11);
  a23=(a23*a00);
  a15=(a15-a23);
  a23=(a10*a08);
  a23=(a23*a03);
  a23=(a23*a05);
  a23=(a23*a00);
  a23=(a23*a01);
  a15=(a15+a23);
  if (res[0]!=0) res[0][2]=a15;
  a23=(a14*a05);
  a24=(a06*a13);
  a23=(a23+a24);
  a24=(a03*a07);
  a23=(a23+a24);
  a24=(a03*a17);
  a23=(a23+a24);
  a24=(a18*a03);
  a24=(a24*a01);
  a23=(a23+a24);
  a24=(a18*a05);
  a24=(a24*a00);
  a23=(a23+a24);
  a24=(a14*a06);
  a24=(a24*a01);
  a23=(a23+a24);
  a24=(a16*a19);
  a24=(a24*a03);
  a23=(a23+a24);
  a24=(a16*a05);
  a24=(a24*a00);
  a23=(a23+a24);
  a24=(a08*a20);
  a24=(a24*a03);
  a23=(a23+a24);
  a24=(a19*a05);
  a24=(a24*a00);
  a23=(a23+a24);
  a24=(a06*a03);
  a24=(a24*a05);
  a23=(a23+a24);
  a24=(a07*a13);
  a24=(a24/a05);
  a23=(a23+a24);
  a24=casadi_sq(a05);
  a24=(a05*a24);
  a21=(a21*a24);
  a21=(a21*a12);
  a23=(a23+a21);
  a21=(a16*a08);
  a21=(a21*a03);
  a23=(a23-a21);
  a21=(a16*a20);
  a21=(a21*a03);
  a23=(a23-a21);
  a21=(a08*a05);
  a21=(a21*a00);
  a23=(a23-a21);
  a21=(a19*a20);
  a21=(a21*a03);
  a23=(a23-a21);
  a21=(a14*a07);
  a21=(a21*a01);
  a21=(a21/a05);
  a23=(a23+a21);
  a21=(a14*a05);
  a21=(a21*a00);
  a21=(a21*a09);
  a23=(a23+a21);
  a21=(a16*a08);
  a21=(a21*a11);
  a21=(a21*a03);
  a23=(a23+a21);
  a21=(a08*a11);
  a21=(a21*a20);
  a21=(a21*a03);
  a23=(a23-a21);
  a21=(a10*a08);
  a21=(a21*a11);
  a21=(a21*a05);
  a21=(a21*a00);
  a23=(a23+a21);
  a21=(a10*a08);
  a21=(a21*a03);
  a21=(a21*a00);
  a21=(a21*a22);
  a23=(a23+a21);
  a21=(a10*a19);
  a21=(a21*a11);
  a21=(a21*a05);
  a21=(a21*a00);
  a23=(a23-a21);
  a21=(a10*a11);
  a21=(a21*a20);
  a21=(a21*a05);
  a21=(a21*a00);
  a23=(a23-a21);
  a21=(a10*a14);
  a21=(a21*a08);
  a21=(a21*a05);
  a21=(a21*a00);
  a21=(a21*a01);
  a23=(a23+a21);
  if (res[0]!=0) res[0][3]=a23;
  a13=(a18*a13);
  a07=(a14*a07);
  a13=(a13+a07);
  a17=(a14*a17);
  a13=(a13+a17);
  a17=(a18*a14);
  a17=(a17*a01);
  a13=(a13+a17);
  a17=(a18*a03);
  a17=(a17*a05);
  a13=(a13+a17);
  a17=(a14*a16);
  a17=(a17*a19);
  a13=(a13+a17);
  a17=(a14*a08);
  a17=(a17*a20);
  a13=(a13+a17);
  a06=(a14*a06);
  a06=(a06*a05);
  a13=(a13+a06);
  a06=(a16*a03);
  a06=(a06*a05);
  a13=(a13+a06);
  a06=(a19*a03);
  a06=(a06*a05);
  a13=(a13+a06);
  a06=(a14*a16);
  a06=(a06*a08);
  a13=(a13-a06);
  a06=(a14*a16);
  a06=(a06*a20);
  a13=(a13-a06);
  a06=(a14*a19);
  a06=(a06*a20);
  a13=(a13-a06);
  a06=(a08*a03);
  a06=(a06*a05);
  a13=(a13-a06);
  a06=(a10*a11);
  a06=(a06*a00);
  a06=(a06*a22);
  a13=(a13+a06);
  a06=(a14*a16);
  a06=(a06*a08);
  a06=(a06*a11);
  a13=(a13+a06);
  a06=(a08*a11);
  a06=(a06*a03);
  a06=(a06*a05);
  a13=(a13+a06);
  a06=(a14*a08);
  a06=(a06*a11);
  a06=(a06*a20);
  a13=(a13-a06);
  a10=(a10*a14);
  a10=(a10*a08);
  a10=(a10*a00);
  a10=(a10*a22);
  a13=(a13+a10);
  if (res[0]!=0) res[0][4]=a13;
  a18=(a18*a14);
  a18=(a18*a05);
  a16=(a14*a16);
  a16=(a16*a05);
  a18=(a18+a16);
  a19=(a14*a19);
  a19=(a19*a05);
  a18=(a18+a19);
  a19=(a14*a08);
  a19=(a19*a05);
  a18=(a18-a19);
  a14=(a14*a08);
  a14=(a14*a11);
  a14=(a14*a05);
  a18=(a18+a14);
  if (res[0]!=0) res[0][5]=a18;
  if (res[1]!=0) res[1][0]=a04;
  a14=(a04*a15);
  a05=(a02*a23);
  a14=(a14-a05);
  if (res[1]!=0) res[1][1]=a14;
  a14=(a02*a04);
  a14=(a14*a18);
  a05=casadi_sq(a23);
  a05=(a02*a05);
  a11=casadi_sq(a04);
  a11=(a13*a11);
  a05=(a05+a11);
  a14=(a14-a05);
  a05=(a04*a15);
  a05=(a05*a23);
  a14=(a14+a05);
  if (res[1]!=0) res[1][2]=a14;
  a14=(a02*a15);
  a14=(a14*a23);
  a14=(a14*a18);
  a05=casadi_sq(a02);
  a11=casadi_sq(a18);
  a05=(a05*a11);
  a11=casadi_sq(a04);
  a08=casadi_sq(a13);
  a11=(a11*a08);
  a05=(a05+a11);
  a11=(a02*a13);
  a08=casadi_sq(a23);
  a11=(a11*a08);
  a05=(a05+a11);
  a11=(a04*a18);
  a08=casadi_sq(a15);
  a11=(a11*a08);
  a05=(a05+a11);
  a14=(a14-a05);
  a05=(a04*a15);
  a05=(a05*a23);
  a05=(a05*a13);
  a14=(a14+a05);
  a05=(2.*a02);
  a05=(a05*a04);
  a05=(a05*a13);
  a05=(a05*a18);
  a14=(a14+a05);
  if (res[1]!=0) res[1][3]=a14;
  a14=(a02*a15);
  a14=(a14*a23);
  a05=casadi_sq(a18);
  a14=(a14*a05);
  a11=casadi_sq(a02);
  a08=casadi_sq(a18);
  a08=(a18*a08);
  a11=(a11*a08);
  a08=casadi_sq(a15);
  a08=(a04*a08);
  a08=(a08*a05);
  a11=(a11+a08);
  a08=casadi_sq(a04);
  a08=(a18*a08);
  a19=casadi_sq(a13);
  a08=(a08*a19);
  a11=(a11+a08);
  a14=(a14-a11);
  a11=(a02*a13);
  a11=(a11*a18);
  a08=casadi_sq(a23);
  a11=(a11*a08);
  a14=(a14-a11);
  a02=(2.*a02);
  a02=(a02*a04);
  a02=(a02*a13);
  a02=(a02*a05);
  a14=(a14+a02);
  a04=(a04*a15);
  a04=(a04*a23);
  a04=(a04*a13);
  a04=(a04*a18);
  a14=(a14+a04);
  if (res[1]!=0) res[1][4]=a14;
  return 0;
}

/* map8192_yaw_lateral:(a[1x8192],sigma[1x8192],t[1x8192],e[1x8192],V[1x8192],k[1x8192],kappa[1x8192],c_psi[1x8192],c_y[1x8192],m[1x8192],beta[1x8192],zeta[1x8192],f[1x8192],k_y[1x8192])->(coefficients[6x8192],hurwitz[5x8192]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+14;
  for (i=0; i<14; ++i) arg1[i]=arg[i];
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
    if (arg1[9]) arg1[9]+=1;
    if (arg1[10]) arg1[10]+=1;
    if (arg1[11]) arg1[11]+=1;
    if (arg1[12]) arg1[12]+=1;
    if (arg1[13]) arg1[13]+=1;
    if (res1[0]) res1[0]+=6;
    if (res1[1]) res1[1]+=5;
  }
  return 0;
}

/* yaw_lateral_map:(a[1x8192],sigma[1x8192],t[1x8192],e[1x8192],V[1x8192],k[1x8192],kappa[1x8192],c_psi[1x8192],c_y[1x8192],m[1x8192],beta[1x8192],zeta[1x8192],f[1x8192],k_y[1x8192])->(coefficients[6x8192],hurwitz[5x8192]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w14=w+25, *w15=w+49177;
  const casadi_real **arg1=arg+14, *wr00, *wr01, *wr02, *wr03, *wr04, *wr05, *wr06, *wr07, *wr08, *wr09, *wr10;
  const casadi_real *wr11, *wr12, *wr13;
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  wr01 = arg[1] ? arg[1] : casadi_zeros;
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  wr03 = arg[3] ? arg[3] : casadi_zeros;
  wr04 = arg[4] ? arg[4] : casadi_zeros;
  wr05 = arg[5] ? arg[5] : casadi_zeros;
  wr06 = arg[6] ? arg[6] : casadi_zeros;
  wr07 = arg[7] ? arg[7] : casadi_zeros;
  wr08 = arg[8] ? arg[8] : casadi_zeros;
  wr09 = arg[9] ? arg[9] : casadi_zeros;
  wr10 = arg[10] ? arg[10] : casadi_zeros;
  wr11 = arg[11] ? arg[11] : casadi_zeros;
  wr12 = arg[12] ? arg[12] : casadi_zeros;
  wr13 = arg[13] ? arg[13] : casadi_zeros;
  arg1[0]=wr00;
  arg1[1]=wr01;
  arg1[2]=wr02;
  arg1[3]=wr03;
  arg1[4]=wr04;
  arg1[5]=wr05;
  arg1[6]=wr06;
  arg1[7]=wr07;
  arg1[8]=wr08;
  arg1[9]=wr09;
  arg1[10]=wr10;
  arg1[11]=wr11;
  arg1[12]=wr12;
  arg1[13]=wr13;
  res1[0]=w14;
  res1[1]=w15;
  if (casadi_f1(arg1, res1, iw, w, 0)) return 1;
  casadi_copy(w14, 49152, res[0]);
  casadi_copy(w15, 40960, res[1]);
  return 0;
}

CASADI_SYMBOL_EXPORT int yaw_lateral_map(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int yaw_lateral_map_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void yaw_lateral_map_release(int mem) {
}

CASADI_SYMBOL_EXPORT void yaw_lateral_map_incref(void) {
}

CASADI_SYMBOL_EXPORT void yaw_lateral_map_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int yaw_lateral_map_n_in(void) { return 14;}

CASADI_SYMBOL_EXPORT casadi_int yaw_lateral_map_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real yaw_lateral_map_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* yaw_lateral_map_name_in(casadi_int i) {
  switch (i) {
    case 0: return "a";
    case 1: return "sigma";
    case 2: return "t";
    case 3: return "e";
    case 4: return "V";
    case 5: return "k";
    case 6: return "kappa";
    case 7: return "c_psi";
    case 8: return "c_y";
    case 9: return "m";
    case 10: return "beta";
    case 11: return "zeta";
    case 12: return "f";
    case 13: return "k_y";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* yaw_lateral_map_name_out(casadi_int i) {
  switch (i) {
    case 0: return "coefficients";
    case 1: return "hurwitz";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* yaw_lateral_map_sparsity_in(casadi_int i) {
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
    case 9: return casadi_s0;
    case 10: return casadi_s0;
    case 11: return casadi_s0;
    case 12: return casadi_s0;
    case 13: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* yaw_lateral_map_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int yaw_lateral_map_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 42;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 90137;
  return 0;
}

CASADI_SYMBOL_EXPORT int yaw_lateral_map_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 42*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 90137*sizeof(casadi_real);
  return 0;
}

/* map128_yaw_lateral:(a[1x128],sigma[1x128],t[1x128],e[1x128],V[1x128],k[1x128],kappa[1x128],c_psi[1x128],c_y[1x128],m[1x128],beta[1x128],zeta[1x128],f[1x128],k_y[1x128])->(coefficients[6x128],hurwitz[5x128]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+14;
  for (i=0; i<14; ++i) arg1[i]=arg[i];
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
    if (arg1[9]) arg1[9]+=1;
    if (arg1[10]) arg1[10]+=1;
    if (arg1[11]) arg1[11]+=1;
    if (arg1[12]) arg1[12]+=1;
    if (arg1[13]) arg1[13]+=1;
    if (res1[0]) res1[0]+=6;
    if (res1[1]) res1[1]+=5;
  }
  return 0;
}

/* yaw_lateral_map128:(a[1x128],sigma[1x128],t[1x128],e[1x128],V[1x128],k[1x128],kappa[1x128],c_psi[1x128],c_y[1x128],m[1x128],beta[1x128],zeta[1x128],f[1x128],k_y[1x128])->(coefficients[6x128],hurwitz[5x128]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w14=w+25, *w15=w+793;
  const casadi_real **arg1=arg+14, *wr00, *wr01, *wr02, *wr03, *wr04, *wr05, *wr06, *wr07, *wr08, *wr09, *wr10;
  const casadi_real *wr11, *wr12, *wr13;
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  wr01 = arg[1] ? arg[1] : casadi_zeros;
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  wr03 = arg[3] ? arg[3] : casadi_zeros;
  wr04 = arg[4] ? arg[4] : casadi_zeros;
  wr05 = arg[5] ? arg[5] : casadi_zeros;
  wr06 = arg[6] ? arg[6] : casadi_zeros;
  wr07 = arg[7] ? arg[7] : casadi_zeros;
  wr08 = arg[8] ? arg[8] : casadi_zeros;
  wr09 = arg[9] ? arg[9] : casadi_zeros;
  wr10 = arg[10] ? arg[10] : casadi_zeros;
  wr11 = arg[11] ? arg[11] : casadi_zeros;
  wr12 = arg[12] ? arg[12] : casadi_zeros;
  wr13 = arg[13] ? arg[13] : casadi_zeros;
  arg1[0]=wr00;
  arg1[1]=wr01;
  arg1[2]=wr02;
  arg1[3]=wr03;
  arg1[4]=wr04;
  arg1[5]=wr05;
  arg1[6]=wr06;
  arg1[7]=wr07;
  arg1[8]=wr08;
  arg1[9]=wr09;
  arg1[10]=wr10;
  arg1[11]=wr11;
  arg1[12]=wr12;
  arg1[13]=wr13;
  res1[0]=w14;
  res1[1]=w15;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  casadi_copy(w14, 768, res[0]);
  casadi_copy(w15, 640, res[1]);
  return 0;
}

CASADI_SYMBOL_EXPORT int yaw_lateral_map128(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int yaw_lateral_map128_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void yaw_lateral_map128_release(int mem) {
}

CASADI_SYMBOL_EXPORT void yaw_lateral_map128_incref(void) {
}

CASADI_SYMBOL_EXPORT void yaw_lateral_map128_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int yaw_lateral_map128_n_in(void) { return 14;}

CASADI_SYMBOL_EXPORT casadi_int yaw_lateral_map128_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real yaw_lateral_map128_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* yaw_lateral_map128_name_in(casadi_int i) {
  switch (i) {
    case 0: return "a";
    case 1: return "sigma";
    case 2: return "t";
    case 3: return "e";
    case 4: return "V";
    case 5: return "k";
    case 6: return "kappa";
    case 7: return "c_psi";
    case 8: return "c_y";
    case 9: return "m";
    case 10: return "beta";
    case 11: return "zeta";
    case 12: return "f";
    case 13: return "k_y";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* yaw_lateral_map128_name_out(casadi_int i) {
  switch (i) {
    case 0: return "coefficients";
    case 1: return "hurwitz";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* yaw_lateral_map128_sparsity_in(casadi_int i) {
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
    case 9: return casadi_s3;
    case 10: return casadi_s3;
    case 11: return casadi_s3;
    case 12: return casadi_s3;
    case 13: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* yaw_lateral_map128_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int yaw_lateral_map128_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 42;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 1433;
  return 0;
}

CASADI_SYMBOL_EXPORT int yaw_lateral_map128_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 42*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 1433*sizeof(casadi_real);
  return 0;
}


