// GENERATED FILE - DO NOT EDIT. Written by derivations/derive_delay.py (make derive).
// sympy 1.14.0, casadi 3.8.2.
/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) trailing_wheel_von_schlippe_normalised_quasi_ ## ID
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
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s2 CASADI_PREFIX(s2)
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

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void trailing_wheel_von_schlippe_normalised_quasi_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int trailing_wheel_von_schlippe_normalised_quasi_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int trailing_wheel_von_schlippe_normalised_quasi_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {9, 1, 1};
static const casadi_int casadi_s1[3] = {8, 1, 1};
static const casadi_int casadi_s2[3] = {8, 9, 1};

/* trailing_wheel_von_schlippe_normalised_quasi:(p[9])->(c[8],dc[8x9]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81, a82, a83;
  casadi_real a84, a85, a86, a87, a88, a89, a90;
  a00=arg[0]? arg[0][3] : 0;
  a01=arg[0]? arg[0][0] : 0;
  a02=casadi_sq(a01);
  a03=(a00*a02);
  a04=(2.*a02);
  a05=(2.*a01);
  a06=arg[0]? arg[0][1] : 0;
  a07=(a05*a06);
  a04=(a04+a07);
  a03=(a03/a04);
  a07=arg[0]? arg[0][2] : 0;
  a08=(a07*a02);
  a08=(a08/a04);
  a09=(a03+a08);
  a10=casadi_sq(a00);
  a11=(a01*a10);
  a11=(a11/a04);
  a09=(a09+a11);
  a12=casadi_sq(a06);
  a13=(a07*a12);
  a13=(a13/a04);
  a09=(a09-a13);
  a14=arg[0]? arg[0][7] : 0;
  a15=(2.*a14);
  a16=(a15*a02);
  a16=(a16/a04);
  a09=(a09+a16);
  a17=(a00*a07);
  a18=(a17*a01);
  a18=(a18/a04);
  a09=(a09+a18);
  a19=(a00*a07);
  a20=(a19*a06);
  a20=(a20/a04);
  a09=(a09+a20);
  a21=(a00*a01);
  a22=(a21*a06);
  a22=(a22/a04);
  a09=(a09+a22);
  a23=(2.*a14);
  a24=(a23*a01);
  a25=(a24*a06);
  a25=(a25/a04);
  a09=(a09+a25);
  if (res[0]!=0) res[0][0]=a09;
  a09=(2.*a14);
  a26=(a09*a12);
  a27=(2.*a01);
  a28=(2.*a06);
  a27=(a27+a28);
  a26=(a26/a27);
  a28=(2.*a07);
  a29=(a28*a12);
  a29=(a29/a27);
  a30=(a26+a29);
  a31=(2.*a01);
  a32=arg[0]? arg[0][6] : 0;
  a33=(a31*a32);
  a33=(a33/a27);
  a30=(a30+a33);
  a34=(2.*a32);
  a35=(a34*a06);
  a35=(a35/a27);
  a30=(a30+a35);
  a36=(2.*a06);
  a37=(a36*a10);
  a37=(a37/a27);
  a30=(a30+a37);
  a38=arg[0]? arg[0][8] : 0;
  a39=(a38*a00);
  a40=arg[0]? arg[0][4] : 0;
  a41=casadi_sq(a40);
  a42=(a39*a41);
  a42=(a42/a27);
  a30=(a30+a42);
  a43=(a38*a01);
  a44=(a43*a41);
  a44=(a44/a27);
  a30=(a30+a44);
  a45=(a38*a06);
  a46=(a45*a41);
  a46=(a46/a27);
  a30=(a30+a46);
  a14=(2.*a14);
  a47=(a14*a01);
  a48=(a47*a06);
  a48=(a48/a27);
  a30=(a30+a48);
  a49=(2.*a07);
  a50=(a49*a01);
  a51=(a50*a06);
  a51=(a51/a27);
  a30=(a30+a51);
  a52=(2.*a01);
  a53=arg[0]? arg[0][5] : 0;
  a54=(a52*a53);
  a55=(a54*a40);
  a55=(a55/a27);
  a30=(a30+a55);
  a56=(2.*a53);
  a57=(a56*a40);
  a58=(a57*a06);
  a58=(a58/a27);
  a30=(a30+a58);
  if (res[0]!=0) res[0][1]=a30;
  a30=(a01*a41);
  a59=(a01+a06);
  a30=(a30/a59);
  a60=(a32*a12);
  a60=(a60/a59);
  a61=(a30+a60);
  a62=(a06*a41);
  a62=(a62/a59);
  a61=(a61+a62);
  a63=(a01*a32);
  a64=(a63*a06);
  a64=(a64/a59);
  a61=(a61+a64);
  a65=(a53*a40);
  a66=(a65*a12);
  a66=(a66/a59);
  a61=(a61+a66);
  a67=(a38*a00);
  a68=(a67*a06);
  a69=(a68*a41);
  a69=(a69/a59);
  a61=(a61+a69);
  a70=(a01*a53);
  a71=(a70*a40);
  a72=(a71*a06);
  a72=(a72/a59);
  a61=(a61+a72);
  if (res[0]!=0) res[0][2]=a61;
  a61=(a06*a41);
  if (res[0]!=0) res[0][3]=a61;
  a61=(a03+a08);
  a73=(a07*a12);
  a73=(a73/a04);
  a61=(a61+a73);
  a74=(a01*a10);
  a74=(a74/a04);
  a61=(a61-a74);
  a61=(a61+a22);
  a75=(a00*a07);
  a76=(a75*a01);
  a76=(a76/a04);
  a61=(a61-a76);
  a77=(a00*a07);
  a78=(a77*a06);
  a78=(a78/a04);
  a61=(a61-a78);
  a79=(2.*a07);
  a80=(a79*a01);
  a81=(a80*a06);
  a81=(a81/a04);
  a61=(a61+a81);
  if (res[0]!=0) res[0][4]=a61;
  a61=(a44+a46);
  a82=(a38*a00);
  a83=(a82*a41);
  a83=(a83/a27);
  a61=(a61-a83);
  if (res[0]!=0) res[0][5]=a61;
  a61=0.;
  if (res[0]!=0) res[0][6]=a61;
  if (res[0]!=0) res[0][7]=a61;
  a84=(2.*a01);
  a85=(a00*a84);
  a85=(a85/a04);
  a03=(a03/a04);
  a86=4.;
  a86=(a86*a01);
  a87=(2.*a06);
  a86=(a86+a87);
  a87=(a03*a86);
  a85=(a85-a87);
  a87=(a07*a84);
  a87=(a87/a04);
  a08=(a08/a04);
  a88=(a08*a86);
  a87=(a87-a88);
  a88=(a85+a87);
  a89=(a10/a04);
  a11=(a11/a04);
  a90=(a11*a86);
  a89=(a89-a90);
  a88=(a88+a89);
  a13=(a13/a04);
  a89=(a13*a86);
  a88=(a88+a89);
  a15=(a15*a84);
  a15=(a15/a04);
  a16=(a16/a04);
  a84=(a16*a86);
  a15=(a15-a84);
  a88=(a88+a15);
  a17=(a17/a04);
  a18=(a18/a04);
  a15=(a18*a86);
  a17=(a17-a15);
  a88=(a88+a17);
  a20=(a20/a04);
  a17=(a20*a86);
  a88=(a88-a17);
  a17=(a06*a00);
  a17=(a17/a04);
  a22=(a22/a04);
  a15=(a22*a86);
  a17=(a17-a15);
  a88=(a88+a17);
  a23=(a06*a23);
  a23=(a23/a04);
  a25=(a25/a04);
  a15=(a25*a86);
  a23=(a23-a15);
  a88=(a88+a23);
  if (res[1]!=0) res[1][0]=a88;
  a26=(a26/a27);
  a26=(-a26);
  a88=(2.*a26);
  a29=(a29/a27);
  a29=(-a29);
  a23=(2.*a29);
  a88=(a88+a23);
  a23=(2.*a32);
  a23=(a23/a27);
  a33=(a33/a27);
  a33=(-a33);
  a15=(2.*a33);
  a23=(a23+a15);
  a88=(a88+a23);
  a35=(a35/a27);
  a35=(-a35);
  a23=(2.*a35);
  a88=(a88+a23);
  a37=(a37/a27);
  a37=(-a37);
  a23=(2.*a37);
  a88=(a88+a23);
  a42=(a42/a27);
  a42=(-a42);
  a23=(2.*a42);
  a88=(a88+a23);
  a23=(a41*a38);
  a23=(a23/a27);
  a44=(a44/a27);
  a44=(-a44);
  a15=(2.*a44);
  a23=(a23+a15);
  a88=(a88+a23);
  a46=(a46/a27);
  a46=(-a46);
  a15=(2.*a46);
  a88=(a88+a15);
  a14=(a06*a14);
  a14=(a14/a27);
  a48=(a48/a27);
  a48=(-a48);
  a84=(2.*a48);
  a14=(a14+a84);
  a88=(a88+a14);
  a49=(a06*a49);
  a49=(a49/a27);
  a51=(a51/a27);
  a51=(-a51);
  a14=(2.*a51);
  a49=(a49+a14);
  a88=(a88+a49);
  a49=(2.*a53);
  a49=(a40*a49);
  a49=(a49/a27);
  a55=(a55/a27);
  a55=(-a55);
  a14=(2.*a55);
  a49=(a49+a14);
  a88=(a88+a49);
  a58=(a58/a27);
  a58=(-a58);
  a49=(2.*a58);
  a88=(a88+a49);
  if (res[1]!=0) res[1][1]=a88;
  a88=(a41/a59);
  a30=(a30/a59);
  a88=(a88-a30);
  a60=(a60/a59);
  a88=(a88-a60);
  a62=(a62/a59);
  a88=(a88-a62);
  a49=(a06*a32);
  a49=(a49/a59);
  a64=(a64/a59);
  a49=(a49-a64);
  a88=(a88+a49);
  a66=(a66/a59);
  a88=(a88-a66);
  a69=(a69/a59);
  a88=(a88-a69);
  a49=(a40*a53);
  a49=(a06*a49);
  a49=(a49/a59);
  a72=(a72/a59);
  a49=(a49-a72);
  a88=(a88+a49);
  if (res[1]!=0) res[1][2]=a88;
  if (res[1]!=0) res[1][3]=a61;
  a85=(a85+a87);
  a73=(a73/a04);
  a87=(a73*a86);
  a85=(a85-a87);
  a87=(a10/a04);
  a74=(a74/a04);
  a88=(a74*a86);
  a87=(a87-a88);
  a85=(a85-a87);
  a85=(a85+a17);
  a75=(a75/a04);
  a76=(a76/a04);
  a17=(a76*a86);
  a75=(a75-a17);
  a85=(a85-a75);
  a78=(a78/a04);
  a75=(a78*a86);
  a85=(a85+a75);
  a79=(a06*a79);
  a79=(a79/a04);
  a81=(a81/a04);
  a86=(a81*a86);
  a79=(a79-a86);
  a85=(a85+a79);
  if (res[1]!=0) res[1][4]=a85;
  a23=(a23+a15);
  a83=(a83/a27);
  a83=(-a83);
  a15=(2.*a83);
  a23=(a23-a15);
  if (res[1]!=0) res[1][5]=a23;
  if (res[1]!=0) res[1][6]=a61;
  if (res[1]!=0) res[1][7]=a61;
  a19=(a19/a04);
  a20=(a20*a05);
  a19=(a19-a20);
  a03=(a03*a05);
  a08=(a08*a05);
  a20=(a03+a08);
  a11=(a11*a05);
  a20=(a20+a11);
  a11=(2.*a06);
  a23=(a07*a11);
  a23=(a23/a04);
  a13=(a13*a05);
  a23=(a23-a13);
  a20=(a20+a23);
  a16=(a16*a05);
  a20=(a20+a16);
  a18=(a18*a05);
  a20=(a20+a18);
  a19=(a19-a20);
  a21=(a21/a04);
  a22=(a22*a05);
  a21=(a21-a22);
  a19=(a19+a21);
  a24=(a24/a04);
  a25=(a25*a05);
  a24=(a24-a25);
  a19=(a19+a24);
  if (res[1]!=0) res[1][8]=a19;
  a09=(a09*a11);
  a09=(a09/a27);
  a26=(2.*a26);
  a09=(a09+a26);
  a28=(a28*a11);
  a28=(a28/a27);
  a29=(2.*a29);
  a28=(a28+a29);
  a09=(a09+a28);
  a33=(2.*a33);
  a09=(a09+a33);
  a34=(a34/a27);
  a35=(2.*a35);
  a34=(a34+a35);
  a09=(a09+a34);
  a10=(2.*a10);
  a10=(a10/a27);
  a37=(2.*a37);
  a10=(a10+a37);
  a09=(a09+a10);
  a42=(2.*a42);
  a09=(a09+a42);
  a44=(2.*a44);
  a09=(a09+a44);
  a42=(a41*a38);
  a42=(a42/a27);
  a46=(2.*a46);
  a42=(a42+a46);
  a09=(a09+a42);
  a47=(a47/a27);
  a48=(2.*a48);
  a47=(a47+a48);
  a09=(a09+a47);
  a50=(a50/a27);
  a51=(2.*a51);
  a50=(a50+a51);
  a09=(a09+a50);
  a55=(2.*a55);
  a09=(a09+a55);
  a57=(a57/a27);
  a58=(2.*a58);
  a57=(a57+a58);
  a09=(a09+a57);
  if (res[1]!=0) res[1][9]=a09;
  a32=(a32*a11);
  a32=(a32/a59);
  a32=(a32-a60);
  a32=(a32-a30);
  a30=(a41/a59);
  a30=(a30-a62);
  a32=(a32+a30);
  a63=(a63/a59);
  a63=(a63-a64);
  a32=(a32+a63);
  a65=(a65*a11);
  a65=(a65/a59);
  a65=(a65-a66);
  a32=(a32+a65);
  a67=(a41*a67);
  a67=(a67/a59);
  a67=(a67-a69);
  a32=(a32+a67);
  a71=(a71/a59);
  a71=(a71-a72);
  a32=(a32+a71);
  if (res[1]!=0) res[1][10]=a32;
  if (res[1]!=0) res[1][11]=a41;
  a11=(a07*a11);
  a11=(a11/a04);
  a73=(a73*a05);
  a11=(a11-a73);
  a03=(a03+a08);
  a11=(a11-a03);
  a74=(a74*a05);
  a11=(a11+a74);
  a11=(a11+a21);
  a76=(a76*a05);
  a11=(a11+a76);
  a77=(a77/a04);
  a78=(a78*a05);
  a77=(a77-a78);
  a11=(a11-a77);
  a80=(a80/a04);
  a81=(a81*a05);
  a80=(a80-a81);
  a11=(a11+a80);
  if (res[1]!=0) res[1][12]=a11;
  a44=(a44+a42);
  a83=(2.*a83);
  a44=(a44-a83);
  if (res[1]!=0) res[1][13]=a44;
  if (res[1]!=0) res[1][14]=a61;
  if (res[1]!=0) res[1][15]=a61;
  a44=(a02/a04);
  a83=(a12/a04);
  a83=(a44-a83);
  a42=(a01*a00);
  a42=(a42/a04);
  a83=(a83+a42);
  a42=(a06*a00);
  a42=(a42/a04);
  a83=(a83+a42);
  if (res[1]!=0) res[1][16]=a83;
  a83=(2.*a12);
  a83=(a83/a27);
  a42=(2.*a01);
  a42=(a06*a42);
  a42=(a42/a27);
  a83=(a83+a42);
  if (res[1]!=0) res[1][17]=a83;
  if (res[1]!=0) res[1][18]=a61;
  if (res[1]!=0) res[1][19]=a61;
  a83=(a12/a04);
  a44=(a44+a83);
  a83=(a01*a00);
  a83=(a83/a04);
  a44=(a44-a83);
  a83=(a06*a00);
  a83=(a83/a04);
  a44=(a44-a83);
  a83=(2.*a01);
  a83=(a06*a83);
  a83=(a83/a04);
  a44=(a44+a83);
  if (res[1]!=0) res[1][20]=a44;
  if (res[1]!=0) res[1][21]=a61;
  if (res[1]!=0) res[1][22]=a61;
  if (res[1]!=0) res[1][23]=a61;
  a44=(a02/a04);
  a83=(2.*a00);
  a42=(a01*a83);
  a42=(a42/a04);
  a42=(a44+a42);
  a11=(a01*a07);
  a11=(a11/a04);
  a42=(a42+a11);
  a11=(a06*a07);
  a11=(a11/a04);
  a42=(a42+a11);
  a11=(a06*a01);
  a11=(a11/a04);
  a42=(a42+a11);
  if (res[1]!=0) res[1][24]=a42;
  a36=(a36*a83);
  a36=(a36/a27);
  a42=(a41*a38);
  a42=(a42/a27);
  a36=(a36+a42);
  if (res[1]!=0) res[1][25]=a36;
  a36=(a06*a38);
  a36=(a41*a36);
  a36=(a36/a59);
  if (res[1]!=0) res[1][26]=a36;
  if (res[1]!=0) res[1][27]=a61;
  a83=(a01*a83);
  a83=(a83/a04);
  a44=(a44-a83);
  a44=(a44+a11);
  a11=(a01*a07);
  a11=(a11/a04);
  a44=(a44-a11);
  a07=(a06*a07);
  a07=(a07/a04);
  a44=(a44-a07);
  if (res[1]!=0) res[1][28]=a44;
  a38=(a41*a38);
  a38=(a38/a27);
  a38=(-a38);
  if (res[1]!=0) res[1][29]=a38;
  if (res[1]!=0) res[1][30]=a61;
  if (res[1]!=0) res[1][31]=a61;
  if (res[1]!=0) res[1][32]=a61;
  a38=(2.*a40);
  a39=(a39*a38);
  a39=(a39/a27);
  a43=(a43*a38);
  a43=(a43/a27);
  a39=(a39+a43);
  a45=(a45*a38);
  a45=(a45/a27);
  a39=(a39+a45);
  a54=(a54/a27);
  a39=(a39+a54);
  a56=(a06*a56);
  a56=(a56/a27);
  a39=(a39+a56);
  if (res[1]!=0) res[1][33]=a39;
  a39=(a01*a38);
  a39=(a39/a59);
  a56=(a06*a38);
  a56=(a56/a59);
  a39=(a39+a56);
  a53=(a12*a53);
  a53=(a53/a59);
  a39=(a39+a53);
  a68=(a68*a38);
  a68=(a68/a59);
  a39=(a39+a68);
  a70=(a06*a70);
  a70=(a70/a59);
  a39=(a39+a70);
  if (res[1]!=0) res[1][34]=a39;
  a39=(a06*a38);
  if (res[1]!=0) res[1][35]=a39;
  if (res[1]!=0) res[1][36]=a61;
  a43=(a43+a45);
  a82=(a82*a38);
  a82=(a82/a27);
  a43=(a43-a82);
  if (res[1]!=0) res[1][37]=a43;
  if (res[1]!=0) res[1][38]=a61;
  if (res[1]!=0) res[1][39]=a61;
  if (res[1]!=0) res[1][40]=a61;
  a52=(a40*a52);
  a52=(a52/a27);
  a43=(2.*a40);
  a43=(a06*a43);
  a43=(a43/a27);
  a52=(a52+a43);
  if (res[1]!=0) res[1][41]=a52;
  a52=(a12*a40);
  a52=(a52/a59);
  a40=(a40*a01);
  a40=(a06*a40);
  a40=(a40/a59);
  a52=(a52+a40);
  if (res[1]!=0) res[1][42]=a52;
  if (res[1]!=0) res[1][43]=a61;
  if (res[1]!=0) res[1][44]=a61;
  if (res[1]!=0) res[1][45]=a61;
  if (res[1]!=0) res[1][46]=a61;
  if (res[1]!=0) res[1][47]=a61;
  if (res[1]!=0) res[1][48]=a61;
  a31=(a31/a27);
  a52=(2.*a06);
  a52=(a52/a27);
  a31=(a31+a52);
  if (res[1]!=0) res[1][49]=a31;
  a31=(a12/a59);
  a52=(a06*a01);
  a52=(a52/a59);
  a31=(a31+a52);
  if (res[1]!=0) res[1][50]=a31;
  if (res[1]!=0) res[1][51]=a61;
  if (res[1]!=0) res[1][52]=a61;
  if (res[1]!=0) res[1][53]=a61;
  if (res[1]!=0) res[1][54]=a61;
  if (res[1]!=0) res[1][55]=a61;
  a02=(2.*a02);
  a02=(a02/a04);
  a31=(2.*a01);
  a31=(a06*a31);
  a31=(a31/a04);
  a02=(a02+a31);
  if (res[1]!=0) res[1][56]=a02;
  a12=(2.*a12);
  a12=(a12/a27);
  a02=(2.*a01);
  a02=(a06*a02);
  a02=(a02/a27);
  a12=(a12+a02);
  if (res[1]!=0) res[1][57]=a12;
  if (res[1]!=0) res[1][58]=a61;
  if (res[1]!=0) res[1][59]=a61;
  if (res[1]!=0) res[1][60]=a61;
  if (res[1]!=0) res[1][61]=a61;
  if (res[1]!=0) res[1][62]=a61;
  if (res[1]!=0) res[1][63]=a61;
  if (res[1]!=0) res[1][64]=a61;
  a12=(a41*a00);
  a12=(a12/a27);
  a01=(a41*a01);
  a01=(a01/a27);
  a12=(a12+a01);
  a02=(a41*a06);
  a02=(a02/a27);
  a12=(a12+a02);
  if (res[1]!=0) res[1][65]=a12;
  a06=(a06*a00);
  a06=(a41*a06);
  a06=(a06/a59);
  if (res[1]!=0) res[1][66]=a06;
  if (res[1]!=0) res[1][67]=a61;
  if (res[1]!=0) res[1][68]=a61;
  a01=(a01+a02);
  a41=(a41*a00);
  a41=(a41/a27);
  a01=(a01-a41);
  if (res[1]!=0) res[1][69]=a01;
  if (res[1]!=0) res[1][70]=a61;
  if (res[1]!=0) res[1][71]=a61;
  return 0;
}

CASADI_SYMBOL_EXPORT int trailing_wheel_von_schlippe_normalised_quasi(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int trailing_wheel_von_schlippe_normalised_quasi_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void trailing_wheel_von_schlippe_normalised_quasi_release(int mem) {
}

CASADI_SYMBOL_EXPORT void trailing_wheel_von_schlippe_normalised_quasi_incref(void) {
}

CASADI_SYMBOL_EXPORT void trailing_wheel_von_schlippe_normalised_quasi_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int trailing_wheel_von_schlippe_normalised_quasi_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int trailing_wheel_von_schlippe_normalised_quasi_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real trailing_wheel_von_schlippe_normalised_quasi_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* trailing_wheel_von_schlippe_normalised_quasi_name_in(casadi_int i) {
  switch (i) {
    case 0: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* trailing_wheel_von_schlippe_normalised_quasi_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "dc";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* trailing_wheel_von_schlippe_normalised_quasi_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* trailing_wheel_von_schlippe_normalised_quasi_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int trailing_wheel_von_schlippe_normalised_quasi_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int trailing_wheel_von_schlippe_normalised_quasi_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


