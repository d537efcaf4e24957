// GENERATED FILE - DO NOT EDIT. Written by derivations/derive_models.py (make derive).
// sympy 1.14.0, casadi 3.8.2.
/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) yaw_lateral_boundary_ ## ID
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
CASADI_SYMBOL_EXPORT void yaw_lateral_boundary_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int yaw_lateral_boundary_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int yaw_lateral_boundary_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {14, 1, 1};
static const casadi_int casadi_s1[3] = {6, 1, 1};
static const casadi_int casadi_s2[3] = {2, 1, 1};
static const casadi_int casadi_s3[3] = {2, 14, 1};

/* yaw_lateral_boundary:(p[14])->(coefficients[6],g[2],dg[2x14],scale[2]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a000, a001, a002, a003, a004, a005, a006, a007, a008, a009, a010, a011;
  casadi_real a012, a013, a014, a015, a016, a017, a018, a019, a020, a021, a022, a023;
  casadi_real a024, a025, a026, a027, a028, a029, a030, a031, a032, a033, a034, a035;
  casadi_real a036, a037, a038, a039, a040, a041, a042, a043, a044, a045, a046, a047;
  casadi_real a048, a049, a050, a051, a052, a053, a054, a055, a056, a057, a058, a059;
  casadi_real a060, a061, a062, a063, a064, a065, a066, a067, a068, a069, a070, a071;
  casadi_real a072, a073, a074, a075, a076, a077, a078, a079, a080, a081, a082, a083;
  casadi_real a084, a085, a086, a087, a088, a089, a090, a091, a092, a093, a094, a095;
  casadi_real a096, a097, a098, a099, a100, a101, a102, a103, a104, a105, a106, a107;
  casadi_real a108, a109, a110, a111, a112, a113, a114, a115, a116, a117, a118, a119;
  casadi_real a120, a121, a122, a123, a124, a125, a126, a127, a128, a129, a130, a131;
  casadi_real a132, a133, a134, a135, a136, a137, a138, a139, a140, a141, a142, a143;
  casadi_real a144, a145, a146, a147, a148, a149, a150, a151, a152, a153;
  a000=arg[0]? arg[0][9] : 0;
  a001=arg[0]? arg[0][1] : 0;
  a002=(a000*a001);
  if (res[0]!=0) res[0][0]=a002;
  a003=arg[0]? arg[0][13] : 0;
  a004=(a003*a001);
  a005=arg[0]? arg[0][4] : 0;
  a006=(a005*a000);
  a004=(a004+a006);
  a006=arg[0]? arg[0][5] : 0;
  a007=(a006*a000);
  a008=(a007*a001);
  a004=(a004+a008);
  a008=(a003*a000);
  a009=(a008*a001);
  a010=arg[0]? arg[0][12] : 0;
  a011=casadi_sq(a010);
  a012=(a009*a011);
  a004=(a004+a012);
  a012=arg[0]? arg[0][6] : 0;
  a013=(a012*a000);
  a014=(a013*a001);
  a014=(a014/a005);
  a004=(a004+a014);
  a015=arg[0]? arg[0][10] : 0;
  a016=(a015*a010);
  a017=(a016*a005);
  a018=(a017*a001);
  a019=casadi_sq(a000);
  a020=(a018*a019);
  a004=(a004+a020);
  if (res[0]!=0) res[0][1]=a004;
  a020=arg[0]? arg[0][11] : 0;
  a021=casadi_sq(a020);
  a022=arg[0]? arg[0][8] : 0;
  a023=(a022*a001);
  a023=(a021+a023);
  a024=(a003*a005);
  a023=(a023+a024);
  a024=(a012*a000);
  a023=(a023+a024);
  a024=arg[0]? arg[0][3] : 0;
  a025=casadi_sq(a024);
  a026=(a000*a025);
  a023=(a023+a026);
  a026=arg[0]? arg[0][7] : 0;
  a027=(a026*a000);
  a028=(a027*a001);
  a023=(a023+a028);
  a028=arg[0]? arg[0][2] : 0;
  a029=(a024*a028);
  a030=(a029*a000);
  a023=(a023+a030);
  a030=arg[0]? arg[0][0] : 0;
  a031=(a010*a030);
  a032=(a031*a000);
  a023=(a023+a032);
  a032=(a020*a000);
  a033=(a032*a011);
  a023=(a023+a033);
  a033=(a006*a003);
  a034=(a033*a001);
  a023=(a023+a034);
  a034=(a006*a005);
  a035=(a034*a000);
  a023=(a023+a035);
  a035=(a024*a010);
  a036=(a035*a000);
  a023=(a023-a036);
  a036=(a024*a030);
  a037=(a036*a000);
  a023=(a023-a037);
  a037=(a028*a030);
  a038=(a037*a000);
  a023=(a023-a038);
  a038=(a015*a010);
  a039=casadi_sq(a005);
  a040=(a038*a039);
  a041=(a040*a019);
  a023=(a023+a041);
  a041=(a022*a000);
  a042=(a041*a001);
  a043=(a042*a011);
  a023=(a023+a043);
  a043=(a003*a012);
  a044=(a043*a001);
  a044=(a044/a005);
  a023=(a023+a044);
  a045=(a003*a005);
  a046=(a045*a000);
  a047=(a046*a011);
  a023=(a023+a047);
  a047=casadi_sq(a015);
  a048=(a001*a047);
  a049=(a048*a039);
  a050=(a049*a019);
  a023=(a023+a050);
  a050=(a024*a010);
  a051=(a050*a020);
  a052=(a051*a000);
  a023=(a023-a052);
  a052=(a010*a028);
  a053=(a052*a020);
  a054=(a053*a000);
  a023=(a023-a054);
  a054=(a015*a010);
  a055=(a054*a003);
  a056=(a055*a005);
  a057=(a056*a000);
  a058=(a057*a001);
  a023=(a023+a058);
  if (res[0]!=0) res[0][2]=a023;
  a058=(a022*a005);
  a059=(a006*a021);
  a058=(a058+a059);
  a059=(a003*a012);
  a058=(a058+a059);
  a059=(a003*a025);
  a058=(a058+a059);
  a059=(a026*a003);
  a060=(a059*a001);
  a058=(a058+a060);
  a060=(a026*a005);
  a061=(a060*a000);
  a058=(a058+a061);
  a061=(a022*a006);
  a062=(a061*a001);
  a058=(a058+a062);
  a062=(a024*a028);
  a063=(a062*a003);
  a058=(a058+a063);
  a063=(a024*a005);
  a064=(a063*a000);
  a058=(a058+a064);
  a064=(a010*a030);
  a065=(a064*a003);
  a058=(a058+a065);
  a065=(a028*a005);
  a066=(a065*a000);
  a058=(a058+a066);
  a066=(a006*a003);
  a067=(a066*a005);
  a058=(a058+a067);
  a067=(a012*a021);
  a067=(a067/a005);
  a058=(a058+a067);
  a068=casadi_sq(a005);
  a069=(a005*a068);
  a070=(a047*a069);
  a071=(a070*a019);
  a058=(a058+a071);
  a071=(a024*a010);
  a072=(a071*a003);
  a058=(a058-a072);
  a072=(a024*a030);
  a073=(a072*a003);
  a058=(a058-a073);
  a073=(a010*a005);
  a074=(a073*a000);
  a058=(a058-a074);
  a074=(a028*a030);
  a075=(a074*a003);
  a058=(a058-a075);
  a075=(a022*a012);
  a076=(a075*a001);
  a076=(a076/a005);
  a058=(a058+a076);
  a077=(a022*a005);
  a078=(a077*a000);
  a079=(a078*a011);
  a058=(a058+a079);
  a079=(a024*a010);
  a080=(a079*a020);
  a081=(a080*a003);
  a058=(a058+a081);
  a081=(a010*a020);
  a082=(a081*a030);
  a083=(a082*a003);
  a058=(a058-a083);
  a083=(a015*a010);
  a084=(a083*a020);
  a085=(a084*a005);
  a086=(a085*a000);
  a058=(a058+a086);
  a086=(a015*a010);
  a087=(a086*a003);
  a088=(a087*a000);
  a089=(a088*a039);
  a058=(a058+a089);
  a089=(a015*a028);
  a090=(a089*a020);
  a091=(a090*a005);
  a092=(a091*a000);
  a058=(a058-a092);
  a092=(a015*a020);
  a093=(a092*a030);
  a094=(a093*a005);
  a095=(a094*a000);
  a058=(a058-a095);
  a095=(a015*a022);
  a096=(a095*a010);
  a097=(a096*a005);
  a098=(a097*a000);
  a099=(a098*a001);
  a058=(a058+a099);
  if (res[0]!=0) res[0][3]=a058;
  a099=(a026*a021);
  a100=(a022*a012);
  a099=(a099+a100);
  a100=(a022*a025);
  a099=(a099+a100);
  a100=(a026*a022);
  a101=(a100*a001);
  a099=(a099+a101);
  a101=(a026*a003);
  a102=(a101*a005);
  a099=(a099+a102);
  a102=(a022*a024);
  a103=(a102*a028);
  a099=(a099+a103);
  a103=(a022*a010);
  a104=(a103*a030);
  a099=(a099+a104);
  a104=(a022*a006);
  a105=(a104*a005);
  a099=(a099+a105);
  a105=(a024*a003);
  a106=(a105*a005);
  a099=(a099+a106);
  a106=(a028*a003);
  a107=(a106*a005);
  a099=(a099+a107);
  a107=(a022*a024);
  a108=(a107*a010);
  a099=(a099-a108);
  a108=(a022*a024);
  a109=(a108*a030);
  a099=(a099-a109);
  a109=(a022*a028);
  a110=(a109*a030);
  a099=(a099-a110);
  a110=(a010*a003);
  a111=(a110*a005);
  a099=(a099-a111);
  a111=(a015*a020);
  a112=(a111*a000);
  a113=(a112*a039);
  a099=(a099+a113);
  a113=(a022*a024);
  a114=(a113*a010);
  a115=(a114*a020);
  a099=(a099+a115);
  a115=(a010*a020);
  a116=(a115*a003);
  a117=(a116*a005);
  a099=(a099+a117);
  a117=(a022*a010);
  a118=(a117*a020);
  a119=(a118*a030);
  a099=(a099-a119);
  a119=(a015*a022);
  a120=(a119*a010);
  a121=(a120*a000);
  a122=(a121*a039);
  a099=(a099+a122);
  if (res[0]!=0) res[0][4]=a099;
  a122=(a026*a022);
  a123=(a122*a005);
  a124=(a022*a024);
  a125=(a124*a005);
  a123=(a123+a125);
  a125=(a022*a028);
  a126=(a125*a005);
  a123=(a123+a126);
  a126=(a022*a010);
  a127=(a126*a005);
  a123=(a123-a127);
  a127=(a022*a010);
  a128=(a127*a020);
  a129=(a128*a005);
  a123=(a123+a129);
  if (res[0]!=0) res[0][5]=a123;
  if (res[1]!=0) res[1][0]=a123;
  a129=(a002*a023);
  a130=(a129*a058);
  a131=(a130*a123);
  a132=casadi_sq(a002);
  a133=casadi_sq(a123);
  a134=(a132*a133);
  a135=casadi_sq(a004);
  a136=casadi_sq(a099);
  a137=(a135*a136);
  a134=(a134+a137);
  a137=(a002*a099);
  a138=casadi_sq(a058);
  a139=(a137*a138);
  a134=(a134+a139);
  a139=(a004*a123);
  a140=casadi_sq(a023);
  a141=(a139*a140);
  a134=(a134+a141);
  a131=(a131-a134);
  a134=(a004*a023);
  a141=(a134*a058);
  a142=(a141*a099);
  a131=(a131+a142);
  a142=(2.*a002);
  a143=(a142*a004);
  a144=(a143*a099);
  a145=(a144*a123);
  a131=(a131+a145);
  if (res[1]!=0) res[1][1]=a131;
  a131=0.;
  if (res[2]!=0) res[2][0]=a131;
  a143=(a143*a123);
  a143=(a143+a141);
  a141=(a002*a138);
  a143=(a143-a141);
  a141=(2.*a099);
  a141=(a141*a135);
  a143=(a143-a141);
  a103=(a103*a143);
  a118=(a118*a143);
  a109=(a109*a143);
  a118=(a118+a109);
  a108=(a108*a143);
  a118=(a118+a108);
  a103=(a103-a118);
  a134=(a134*a099);
  a118=(2.*a058);
  a118=(a118*a137);
  a134=(a134-a118);
  a129=(a129*a123);
  a134=(a134+a129);
  a129=(a000*a134);
  a118=(a005*a129);
  a092=(a092*a118);
  a103=(a103-a092);
  a092=(a003*a134);
  a081=(a081*a092);
  a103=(a103-a081);
  a081=(a003*a134);
  a137=(a028*a081);
  a103=(a103-a137);
  a137=(a003*a134);
  a108=(a024*a137);
  a103=(a103-a108);
  a108=(a003*a134);
  a109=(a010*a108);
  a103=(a103+a109);
  a109=(a058*a099);
  a141=(a004*a109);
  a135=(2.*a023);
  a135=(a135*a139);
  a141=(a141-a135);
  a135=(a058*a123);
  a139=(a002*a135);
  a141=(a141+a139);
  a139=(a000*a141);
  a145=(a028*a139);
  a103=(a103-a145);
  a145=(a000*a141);
  a146=(a024*a145);
  a103=(a103-a146);
  a146=(a000*a141);
  a147=(a010*a146);
  a103=(a103+a147);
  if (res[2]!=0) res[2][1]=a103;
  if (res[2]!=0) res[2][2]=a131;
  a100=(a100*a143);
  a103=(a099*a123);
  a142=(a142*a103);
  a109=(a023*a109);
  a142=(a142+a109);
  a109=(a123*a140);
  a142=(a142-a109);
  a109=(2.*a004);
  a109=(a109*a136);
  a142=(a142-a109);
  a109=(a019*a142);
  a017=(a017*a109);
  a100=(a100+a017);
  a017=(a142/a005);
  a013=(a013*a017);
  a100=(a100+a013);
  a013=(a011*a142);
  a008=(a008*a013);
  a100=(a100+a008);
  a007=(a007*a142);
  a100=(a100+a007);
  a007=(a003*a142);
  a100=(a100+a007);
  a098=(a098*a134);
  a100=(a100+a098);
  a098=(a134/a005);
  a075=(a075*a098);
  a100=(a100+a075);
  a061=(a061*a134);
  a100=(a100+a061);
  a059=(a059*a134);
  a100=(a100+a059);
  a057=(a057*a141);
  a100=(a100+a057);
  a057=(a019*a141);
  a059=(a039*a057);
  a061=(a047*a059);
  a100=(a100+a061);
  a061=(a141/a005);
  a043=(a043*a061);
  a100=(a100+a043);
  a043=(a011*a141);
  a041=(a041*a043);
  a100=(a100+a041);
  a033=(a033*a141);
  a100=(a100+a033);
  a027=(a027*a141);
  a100=(a100+a027);
  a027=(a022*a141);
  a100=(a100+a027);
  a103=(a004*a103);
  a103=(2.*a103);
  a138=(a099*a138);
  a103=(a103-a138);
  a138=(2.*a002);
  a138=(a138*a133);
  a103=(a103-a138);
  a135=(a023*a135);
  a103=(a103+a135);
  a135=(a000*a103);
  a100=(a100+a135);
  if (res[2]!=0) res[2][3]=a100;
  a100=(a022*a005);
  if (res[2]!=0) res[2][4]=a100;
  a100=(a005*a143);
  a135=(a003*a100);
  a138=(a030*a143);
  a133=(a022*a138);
  a135=(a135-a133);
  a102=(a102*a143);
  a135=(a135+a102);
  a102=(a000*a134);
  a133=(a005*a102);
  a027=(a020*a133);
  a033=(a015*a027);
  a135=(a135-a033);
  a081=(a030*a081);
  a135=(a135-a081);
  a081=(a000*a134);
  a033=(a005*a081);
  a135=(a135+a033);
  a033=(a003*a134);
  a041=(a024*a033);
  a135=(a135+a041);
  a041=(a000*a141);
  a075=(a020*a041);
  a007=(a010*a075);
  a135=(a135-a007);
  a139=(a030*a139);
  a135=(a135-a139);
  a139=(a000*a141);
  a007=(a024*a139);
  a135=(a135+a007);
  a140=(a004*a140);
  a144=(a144-a140);
  a140=(2.*a123);
  a140=(a140*a132);
  a144=(a144-a140);
  a144=(a144+a130);
  a130=(a005*a144);
  a140=(a022*a130);
  a135=(a135+a140);
  if (res[2]!=0) res[2][5]=a135;
  a135=(a022*a005);
  if (res[2]!=0) res[2][6]=a135;
  a135=(a020*a143);
  a140=(a010*a135);
  a132=(a022*a140);
  a007=(a030*a143);
  a008=(a022*a007);
  a132=(a132-a008);
  a008=(a010*a143);
  a136=(a022*a008);
  a132=(a132-a136);
  a136=(a005*a143);
  a147=(a003*a136);
  a132=(a132+a147);
  a147=(a028*a143);
  a148=(a022*a147);
  a132=(a132+a148);
  a148=(a003*a134);
  a149=(a020*a148);
  a150=(a010*a149);
  a132=(a132+a150);
  a137=(a030*a137);
  a132=(a132-a137);
  a137=(a003*a134);
  a150=(a010*a137);
  a132=(a132-a150);
  a150=(a000*a134);
  a151=(a005*a150);
  a132=(a132+a151);
  a033=(a028*a033);
  a132=(a132+a033);
  a033=(a000*a141);
  a151=(a020*a033);
  a152=(a010*a151);
  a132=(a132-a152);
  a145=(a030*a145);
  a132=(a132-a145);
  a145=(a000*a141);
  a152=(a010*a145);
  a132=(a132-a152);
  a139=(a028*a139);
  a132=(a132+a139);
  a139=(2.*a024);
  a152=(a022*a143);
  a153=(a003*a134);
  a152=(a152+a153);
  a153=(a000*a141);
  a152=(a152+a153);
  a139=(a139*a152);
  a132=(a132+a139);
  a139=(a005*a144);
  a152=(a022*a139);
  a132=(a132+a152);
  if (res[2]!=0) res[2][7]=a132;
  a132=(a128-a126);
  a132=(a132+a125);
  a132=(a132+a124);
  a132=(a132+a122);
  if (res[2]!=0) res[2][8]=a132;
  a116=(a116*a143);
  a110=(a110*a143);
  a116=(a116-a110);
  a106=(a106*a143);
  a116=(a116+a106);
  a105=(a105*a143);
  a116=(a116+a105);
  a104=(a104*a143);
  a116=(a116+a104);
  a101=(a101*a143);
  a116=(a116+a101);
  a109=(a001*a109);
  a016=(a016*a109);
  a116=(a116+a016);
  a014=(a014/a005);
  a014=(a014*a142);
  a116=(a116-a014);
  a014=(a000*a142);
  a116=(a116+a014);
  a014=(a001*a134);
  a016=(a000*a014);
  a096=(a096*a016);
  a116=(a116+a096);
  a093=(a093*a129);
  a116=(a116-a093);
  a090=(a090*a102);
  a116=(a116-a090);
  a090=(a000*a134);
  a084=(a084*a090);
  a116=(a116+a084);
  a084=(a011*a134);
  a102=(a000*a084);
  a093=(a022*a102);
  a116=(a116+a093);
  a076=(a076/a005);
  a076=(a076*a134);
  a116=(a116-a076);
  a076=(a000*a134);
  a093=(a010*a076);
  a116=(a116-a093);
  a093=(a019*a134);
  a047=(a047*a093);
  a068=(a068*a047);
  a116=(a116+a068);
  a068=(2.*a005);
  a047=(a005*a047);
  a068=(a068*a047);
  a116=(a116+a068);
  a067=(a067/a005);
  a067=(a067*a134);
  a116=(a116-a067);
  a066=(a066*a134);
  a116=(a116+a066);
  a081=(a028*a081);
  a116=(a116+a081);
  a150=(a024*a150);
  a116=(a116+a150);
  a150=(a000*a134);
  a081=(a026*a150);
  a116=(a116+a081);
  a081=(a022*a134);
  a116=(a116+a081);
  a081=(a001*a141);
  a066=(a000*a081);
  a055=(a055*a066);
  a116=(a116+a055);
  a055=(a011*a141);
  a067=(a000*a055);
  a068=(a003*a067);
  a116=(a116+a068);
  a044=(a044/a005);
  a044=(a044*a141);
  a116=(a116-a044);
  a044=(2.*a005);
  a121=(a121*a143);
  a112=(a112*a143);
  a121=(a121+a112);
  a088=(a088*a134);
  a121=(a121+a088);
  a048=(a048*a057);
  a121=(a121+a048);
  a019=(a019*a141);
  a038=(a038*a019);
  a121=(a121+a038);
  a044=(a044*a121);
  a116=(a116+a044);
  a044=(a000*a141);
  a121=(a006*a044);
  a116=(a116+a121);
  a121=(a003*a141);
  a116=(a116+a121);
  a128=(a128*a144);
  a116=(a116+a128);
  a126=(a126*a144);
  a116=(a116-a126);
  a125=(a125*a144);
  a116=(a116+a125);
  a124=(a124*a144);
  a116=(a116+a124);
  a122=(a122*a144);
  a116=(a116+a122);
  if (res[2]!=0) res[2][9]=a116;
  if (res[2]!=0) res[2][10]=a131;
  a116=(a005*a143);
  a122=(a022*a116);
  a124=(a001*a142);
  a125=(a000*a124);
  a122=(a122+a125);
  a125=(a005*a134);
  a126=(a003*a125);
  a122=(a122+a126);
  a126=(a001*a134);
  a128=(a022*a126);
  a122=(a122+a128);
  a128=(a021*a134);
  a122=(a122+a128);
  a044=(a005*a044);
  a122=(a122+a044);
  a044=(a001*a141);
  a128=(a003*a044);
  a122=(a122+a128);
  if (res[2]!=0) res[2][11]=a122;
  if (res[2]!=0) res[2][12]=a131;
  a122=(a022*a143);
  a017=(a001*a017);
  a128=(a000*a017);
  a122=(a122+a128);
  a098=(a001*a098);
  a128=(a022*a098);
  a122=(a122+a128);
  a128=(a134/a005);
  a121=(a021*a128);
  a122=(a122+a121);
  a121=(a003*a134);
  a122=(a122+a121);
  a061=(a001*a061);
  a121=(a003*a061);
  a122=(a122+a121);
  a121=(a000*a141);
  a122=(a122+a121);
  if (res[2]!=0) res[2][13]=a122;
  a122=(a022*a005);
  if (res[2]!=0) res[2][14]=a122;
  a122=(a005*a143);
  a121=(a003*a122);
  a038=(a001*a143);
  a048=(a022*a038);
  a121=(a121+a048);
  a021=(a021*a143);
  a121=(a121+a021);
  a150=(a005*a150);
  a121=(a121+a150);
  a150=(a001*a134);
  a021=(a003*a150);
  a121=(a121+a021);
  a021=(a001*a141);
  a048=(a000*a021);
  a121=(a121+a048);
  a048=(a005*a144);
  a057=(a022*a048);
  a121=(a121+a057);
  if (res[2]!=0) res[2][15]=a121;
  a121=(a020*a005);
  a057=(a010*a121);
  a088=(a010*a005);
  a057=(a057-a088);
  a088=(a028*a005);
  a057=(a057+a088);
  a088=(a024*a005);
  a057=(a057+a088);
  a088=(a026*a005);
  a057=(a057+a088);
  if (res[2]!=0) res[2][16]=a057;
  a057=(a039*a143);
  a088=(a000*a057);
  a112=(a010*a088);
  a068=(a015*a112);
  a047=(a030*a143);
  a129=(a020*a047);
  a096=(a010*a129);
  a068=(a068-a096);
  a140=(a024*a140);
  a068=(a068+a140);
  a138=(a028*a138);
  a068=(a068-a138);
  a007=(a024*a007);
  a068=(a068-a007);
  a008=(a024*a008);
  a068=(a068-a008);
  a116=(a006*a116);
  a068=(a068+a116);
  a116=(a030*a143);
  a008=(a010*a116);
  a068=(a068+a008);
  a147=(a024*a147);
  a068=(a068+a147);
  a038=(a026*a038);
  a068=(a068+a038);
  a038=(a025*a143);
  a068=(a068+a038);
  a038=(a012*a143);
  a068=(a068+a038);
  a016=(a005*a016);
  a038=(a010*a016);
  a147=(a015*a038);
  a068=(a068+a147);
  a102=(a005*a102);
  a068=(a068+a102);
  a098=(a012*a098);
  a068=(a068+a098);
  a126=(a006*a126);
  a068=(a068+a126);
  a126=(a005*a134);
  a068=(a068+a126);
  a043=(a001*a043);
  a126=(a000*a043);
  a068=(a068+a126);
  a126=(a001*a141);
  a068=(a068+a126);
  a126=(a005*a144);
  a098=(a020*a126);
  a102=(a010*a098);
  a068=(a068+a102);
  a144=(a005*a144);
  a102=(a010*a144);
  a068=(a068-a102);
  a130=(a028*a130);
  a068=(a068+a130);
  a139=(a024*a139);
  a068=(a068+a139);
  a048=(a026*a048);
  a068=(a068+a048);
  if (res[2]!=0) res[2][17]=a068;
  if (res[2]!=0) res[2][18]=a131;
  a120=(a120*a057);
  a057=(a039*a143);
  a111=(a111*a057);
  a120=(a120+a111);
  a017=(a012*a017);
  a120=(a120+a017);
  a013=(a001*a013);
  a017=(a003*a013);
  a120=(a120+a017);
  a124=(a006*a124);
  a120=(a120+a124);
  a124=(a005*a142);
  a120=(a120+a124);
  a097=(a097*a014);
  a120=(a120+a097);
  a094=(a094*a134);
  a120=(a120-a094);
  a091=(a091*a134);
  a120=(a120-a091);
  a091=(a039*a134);
  a087=(a087*a091);
  a120=(a120+a087);
  a085=(a085*a134);
  a120=(a120+a085);
  a077=(a077*a084);
  a120=(a120+a077);
  a073=(a073*a134);
  a120=(a120-a073);
  a065=(a065*a134);
  a120=(a120+a065);
  a063=(a063*a134);
  a120=(a120+a063);
  a060=(a060*a134);
  a120=(a120+a060);
  a056=(a056*a081);
  a120=(a120+a056);
  a053=(a053*a141);
  a120=(a120-a053);
  a051=(a051*a141);
  a120=(a120-a051);
  a045=(a045*a055);
  a120=(a120+a045);
  a043=(a022*a043);
  a120=(a120+a043);
  a043=(2.*a000);
  a018=(a018*a142);
  a070=(a070*a134);
  a018=(a018+a070);
  a049=(a049*a141);
  a018=(a018+a049);
  a040=(a040*a141);
  a018=(a018+a040);
  a043=(a043*a018);
  a120=(a120+a043);
  a037=(a037*a141);
  a120=(a120-a037);
  a036=(a036*a141);
  a120=(a120-a036);
  a035=(a035*a141);
  a120=(a120-a035);
  a034=(a034*a141);
  a120=(a120+a034);
  a011=(a011*a141);
  a034=(a020*a011);
  a120=(a120+a034);
  a031=(a031*a141);
  a120=(a120+a031);
  a029=(a029*a141);
  a120=(a120+a029);
  a021=(a026*a021);
  a120=(a120+a021);
  a021=(a025*a141);
  a120=(a120+a021);
  a021=(a012*a141);
  a120=(a120+a021);
  a103=(a001*a103);
  a120=(a120+a103);
  if (res[2]!=0) res[2][19]=a120;
  if (res[2]!=0) res[2][20]=a131;
  a112=(a022*a112);
  a057=(a000*a057);
  a120=(a020*a057);
  a112=(a112+a120);
  a109=(a005*a109);
  a120=(a010*a109);
  a112=(a112+a120);
  a038=(a022*a038);
  a112=(a112+a038);
  a118=(a030*a118);
  a038=(a020*a118);
  a112=(a112-a038);
  a027=(a028*a027);
  a112=(a112-a027);
  a091=(a000*a091);
  a027=(a003*a091);
  a038=(a010*a027);
  a112=(a112+a038);
  a090=(a005*a090);
  a038=(a020*a090);
  a120=(a010*a038);
  a112=(a112+a120);
  a066=(a005*a066);
  a120=(a003*a066);
  a103=(a010*a120);
  a112=(a112+a103);
  a103=(2.*a015);
  a069=(a069*a093);
  a059=(a001*a059);
  a069=(a069+a059);
  a103=(a103*a069);
  a112=(a112+a103);
  a039=(a039*a019);
  a019=(a010*a039);
  a112=(a112+a019);
  if (res[2]!=0) res[2][21]=a112;
  a112=(a127*a005);
  if (res[2]!=0) res[2][22]=a112;
  a112=(a005*a143);
  a019=(a003*a112);
  a103=(a010*a019);
  a117=(a117*a047);
  a103=(a103-a117);
  a114=(a114*a143);
  a103=(a103+a114);
  a057=(a015*a057);
  a103=(a103+a057);
  a118=(a015*a118);
  a103=(a103-a118);
  a089=(a089*a133);
  a103=(a103-a089);
  a083=(a083*a090);
  a103=(a103+a083);
  a092=(a030*a092);
  a083=(a010*a092);
  a103=(a103-a083);
  a079=(a079*a148);
  a103=(a103+a079);
  a052=(a052*a041);
  a103=(a103-a052);
  a050=(a050*a033);
  a103=(a103-a050);
  a011=(a000*a011);
  a103=(a103+a011);
  a011=(2.*a020);
  a050=(a026*a143);
  a128=(a012*a128);
  a050=(a050+a128);
  a128=(a006*a134);
  a050=(a050+a128);
  a050=(a050+a141);
  a011=(a011*a050);
  a103=(a103+a011);
  a127=(a127*a126);
  a103=(a103+a127);
  if (res[2]!=0) res[2][23]=a103;
  a121=(a022*a121);
  a103=(a022*a005);
  a121=(a121-a103);
  if (res[2]!=0) res[2][24]=a121;
  a119=(a119*a088);
  a129=(a022*a129);
  a119=(a119-a129);
  a019=(a020*a019);
  a119=(a119+a019);
  a113=(a113*a135);
  a119=(a119+a113);
  a113=(a005*a143);
  a003=(a003*a113);
  a119=(a119-a003);
  a107=(a107*a143);
  a119=(a119-a107);
  a116=(a022*a116);
  a119=(a119+a116);
  a109=(a015*a109);
  a119=(a119+a109);
  a095=(a095*a016);
  a119=(a119+a095);
  a027=(a015*a027);
  a119=(a119+a027);
  a038=(a015*a038);
  a119=(a119+a038);
  a020=(a020*a092);
  a119=(a119-a020);
  a149=(a024*a149);
  a119=(a119+a149);
  a076=(a005*a076);
  a119=(a119-a076);
  a137=(a024*a137);
  a119=(a119-a137);
  a108=(a030*a108);
  a119=(a119+a108);
  a120=(a015*a120);
  a119=(a119+a120);
  a075=(a028*a075);
  a119=(a119-a075);
  a151=(a024*a151);
  a119=(a119-a151);
  a015=(a015*a039);
  a119=(a119+a015);
  a145=(a024*a145);
  a119=(a119-a145);
  a145=(2.*a010);
  a009=(a009*a142);
  a078=(a078*a134);
  a009=(a009+a078);
  a046=(a046*a141);
  a009=(a009+a046);
  a042=(a042*a141);
  a009=(a009+a042);
  a032=(a032*a141);
  a009=(a009+a032);
  a145=(a145*a009);
  a119=(a119+a145);
  a030=(a030*a146);
  a119=(a119+a030);
  a098=(a022*a098);
  a119=(a119+a098);
  a022=(a022*a144);
  a119=(a119-a022);
  if (res[2]!=0) res[2][25]=a119;
  if (res[2]!=0) res[2][26]=a131;
  a115=(a115*a112);
  a010=(a010*a113);
  a115=(a115-a010);
  a028=(a028*a100);
  a115=(a115+a028);
  a024=(a024*a136);
  a115=(a115+a024);
  a122=(a026*a122);
  a115=(a115+a122);
  a000=(a000*a013);
  a115=(a115+a000);
  a001=(a001*a142);
  a115=(a115+a001);
  a086=(a086*a091);
  a115=(a115+a086);
  a082=(a082*a134);
  a115=(a115-a082);
  a080=(a080*a134);
  a115=(a115+a080);
  a074=(a074*a134);
  a115=(a115-a074);
  a072=(a072*a134);
  a115=(a115-a072);
  a071=(a071*a134);
  a115=(a115-a071);
  a125=(a006*a125);
  a115=(a115+a125);
  a064=(a064*a134);
  a115=(a115+a064);
  a062=(a062*a134);
  a115=(a115+a062);
  a026=(a026*a150);
  a115=(a115+a026);
  a025=(a025*a134);
  a115=(a115+a025);
  a134=(a012*a134);
  a115=(a115+a134);
  a054=(a054*a066);
  a115=(a115+a054);
  a067=(a005*a067);
  a115=(a115+a067);
  a012=(a012*a061);
  a115=(a115+a012);
  a006=(a006*a044);
  a115=(a115+a006);
  a005=(a005*a141);
  a115=(a115+a005);
  if (res[2]!=0) res[2][27]=a115;
  a002=casadi_fabs(a002);
  a004=casadi_fabs(a004);
  a002=casadi_fmax(a002,a004);
  a023=casadi_fabs(a023);
  a002=casadi_fmax(a002,a023);
  a058=casadi_fabs(a058);
  a002=casadi_fmax(a002,a058);
  a099=casadi_fabs(a099);
  a002=casadi_fmax(a002,a099);
  a123=casadi_fabs(a123);
  a002=casadi_fmax(a002,a123);
  if (res[3]!=0) res[3][0]=a002;
  a002=casadi_sq(a002);
  a002=casadi_sq(a002);
  if (res[3]!=0) res[3][1]=a002;
  return 0;
}

CASADI_SYMBOL_EXPORT int yaw_lateral_boundary(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int yaw_lateral_boundary_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void yaw_lateral_boundary_release(int mem) {
}

CASADI_SYMBOL_EXPORT void yaw_lateral_boundary_incref(void) {
}

CASADI_SYMBOL_EXPORT void yaw_lateral_boundary_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int yaw_lateral_boundary_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int yaw_lateral_boundary_n_out(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_real yaw_lateral_boundary_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* yaw_lateral_boundary_name_in(casadi_int i) {
  switch (i) {
    case 0: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* yaw_lateral_boundary_name_out(casadi_int i) {
  switch (i) {
    case 0: return "coefficients";
    case 1: return "g";
    case 2: return "dg";
    case 3: return "scale";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* yaw_lateral_boundary_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* yaw_lateral_boundary_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s2;
    case 2: return casadi_s3;
    case 3: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int yaw_lateral_boundary_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int yaw_lateral_boundary_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


