// GENERATED FILE - DO NOT EDIT. Written by derivations/derive_delay.py (make derive).
// sympy 1.14.0, casadi 3.8.2.
/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) trailing_wheel_von_schlippe_string_quasi_ ## ID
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
CASADI_SYMBOL_EXPORT void trailing_wheel_von_schlippe_string_quasi_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int trailing_wheel_von_schlippe_string_quasi_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int trailing_wheel_von_schlippe_string_quasi_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {8, 1, 1};
static const casadi_int casadi_s1[3] = {8, 8, 1};

/* trailing_wheel_von_schlippe_string_quasi:(p[8])->(c[8],dc[8x8]) */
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
  casadi_real a132, a133, a134, a135, a136, a137, a138, a139;
  a000=arg[0]? arg[0][0] : 0;
  a001=casadi_sq(a000);
  a002=(a000*a001);
  a003=6.;
  a004=casadi_sq(a000);
  a005=(a003*a004);
  a006=arg[0]? arg[0][1] : 0;
  a007=casadi_sq(a006);
  a008=(a003*a007);
  a005=(a005+a008);
  a008=12.;
  a009=(a008*a000);
  a010=(a009*a006);
  a005=(a005+a010);
  a010=(a002/a005);
  a011=-3.;
  a012=casadi_sq(a006);
  a013=(a006*a012);
  a014=(a011*a013);
  a014=(a014/a005);
  a015=(a010+a014);
  a016=(2.*a006);
  a017=(a016*a004);
  a017=(a017/a005);
  a015=(a015+a017);
  a018=3.;
  a019=(a018*a000);
  a020=arg[0]? arg[0][2] : 0;
  a021=casadi_sq(a020);
  a022=(a019*a021);
  a022=(a022/a005);
  a015=(a015+a022);
  a023=(a018*a006);
  a024=(a023*a021);
  a024=(a024/a005);
  a015=(a015+a024);
  a025=4.;
  a026=(a025*a020);
  a027=(a026*a004);
  a027=(a027/a005);
  a015=(a015+a027);
  a028=arg[0]? arg[0][6] : 0;
  a029=(a003*a028);
  a030=(a029*a004);
  a030=(a030/a005);
  a015=(a015+a030);
  a031=(a003*a028);
  a032=(a031*a007);
  a032=(a032/a005);
  a015=(a015+a032);
  a033=(a003*a020);
  a034=(a033*a007);
  a034=(a034/a005);
  a015=(a015+a034);
  a035=9.;
  a036=(a035*a020);
  a037=(a036*a000);
  a038=(a037*a006);
  a038=(a038/a005);
  a015=(a015+a038);
  a039=(a008*a028);
  a040=(a039*a000);
  a041=(a040*a006);
  a041=(a041/a005);
  a015=(a015+a041);
  if (res[0]!=0) res[0][0]=a015;
  a015=(2.*a006);
  a042=(a015*a002);
  a042=(a042/a005);
  a043=(a003*a028);
  a044=(a043*a013);
  a044=(a044/a005);
  a045=(a042+a044);
  a046=(a003*a000);
  a047=(a046*a013);
  a047=(a047/a005);
  a045=(a045+a047);
  a048=arg[0]? arg[0][5] : 0;
  a049=(a003*a048);
  a050=(a049*a004);
  a050=(a050/a005);
  a045=(a045+a050);
  a051=(a003*a048);
  a052=(a051*a007);
  a052=(a052/a005);
  a045=(a045+a052);
  a053=(a003*a021);
  a054=(a053*a007);
  a054=(a054/a005);
  a045=(a045+a054);
  a055=(a003*a004);
  a056=(a055*a007);
  a056=(a056/a005);
  a045=(a045+a056);
  a057=arg[0]? arg[0][7] : 0;
  a058=(a018*a057);
  a059=(a058*a004);
  a060=arg[0]? arg[0][3] : 0;
  a061=casadi_sq(a060);
  a062=(a059*a061);
  a062=(a062/a005);
  a045=(a045+a062);
  a063=(a018*a057);
  a064=(a063*a061);
  a065=(a064*a007);
  a065=(a065/a005);
  a045=(a045+a065);
  a066=(a003*a028);
  a067=(a066*a006);
  a068=(a067*a004);
  a068=(a068/a005);
  a045=(a045+a068);
  a069=(a003*a000);
  a070=(a069*a006);
  a071=(a070*a021);
  a071=(a071/a005);
  a045=(a045+a071);
  a072=arg[0]? arg[0][4] : 0;
  a073=(a003*a072);
  a074=(a073*a060);
  a075=(a074*a004);
  a075=(a075/a005);
  a045=(a045+a075);
  a076=(a003*a072);
  a077=(a076*a060);
  a078=(a077*a007);
  a078=(a078/a005);
  a045=(a045+a078);
  a028=(a008*a028);
  a079=(a028*a000);
  a080=(a079*a007);
  a080=(a080/a005);
  a045=(a045+a080);
  a081=(a008*a000);
  a082=(a081*a048);
  a083=(a082*a006);
  a083=(a083/a005);
  a045=(a045+a083);
  a084=(a018*a057);
  a085=(a084*a020);
  a086=(a085*a000);
  a087=(a086*a061);
  a087=(a087/a005);
  a045=(a045+a087);
  a088=(a018*a057);
  a089=(a088*a020);
  a090=(a089*a006);
  a091=(a090*a061);
  a091=(a091/a005);
  a045=(a045+a091);
  a092=(a003*a057);
  a093=(a092*a000);
  a094=(a093*a006);
  a095=(a094*a061);
  a095=(a095/a005);
  a045=(a045+a095);
  a096=(a008*a000);
  a097=(a096*a072);
  a098=(a097*a060);
  a099=(a098*a006);
  a099=(a099/a005);
  a045=(a045+a099);
  if (res[0]!=0) res[0][1]=a045;
  a045=(a000*a061);
  a100=(a000+a006);
  a045=(a045/a100);
  a101=(a048*a007);
  a101=(a101/a100);
  a102=(a045+a101);
  a103=(a006*a061);
  a103=(a103/a100);
  a102=(a102+a103);
  a104=(a000*a048);
  a105=(a104*a006);
  a105=(a105/a100);
  a102=(a102+a105);
  a106=(a072*a060);
  a107=(a106*a007);
  a107=(a107/a100);
  a102=(a102+a107);
  a108=(a057*a020);
  a109=(a108*a006);
  a110=(a109*a061);
  a110=(a110/a100);
  a102=(a102+a110);
  a111=(a000*a072);
  a112=(a111*a060);
  a113=(a112*a006);
  a113=(a113/a100);
  a102=(a102+a113);
  if (res[0]!=0) res[0][2]=a102;
  a102=(a006*a061);
  if (res[0]!=0) res[0][3]=a102;
  a102=(a018*a013);
  a102=(a102/a005);
  a114=(a010+a102);
  a115=(a011*a000);
  a116=(a115*a021);
  a116=(a116/a005);
  a114=(a114+a116);
  a117=(a011*a006);
  a118=(a117*a021);
  a118=(a118/a005);
  a114=(a114+a118);
  a119=(2.*a020);
  a120=(a119*a004);
  a120=(a120/a005);
  a114=(a114+a120);
  a121=(a025*a006);
  a122=(a121*a004);
  a122=(a122/a005);
  a114=(a114+a122);
  a123=(a003*a000);
  a124=(a123*a007);
  a124=(a124/a005);
  a114=(a114+a124);
  a125=(a018*a020);
  a126=(a125*a000);
  a127=(a126*a006);
  a127=(a127/a005);
  a114=(a114+a127);
  if (res[0]!=0) res[0][4]=a114;
  a114=(a057*a000);
  a128=(a114*a061);
  a129=(2.*a000);
  a130=(2.*a006);
  a129=(a129+a130);
  a128=(a128/a129);
  a130=(a057*a006);
  a131=(a130*a061);
  a131=(a131/a129);
  a132=(a128+a131);
  a133=(a057*a020);
  a134=(a133*a061);
  a134=(a134/a129);
  a132=(a132-a134);
  if (res[0]!=0) res[0][5]=a132;
  a132=0.;
  if (res[0]!=0) res[0][6]=a132;
  if (res[0]!=0) res[0][7]=a132;
  a135=(2.*a000);
  a135=(a000*a135);
  a001=(a001+a135);
  a135=(a001/a005);
  a010=(a010/a005);
  a136=(a008*a000);
  a137=(a008*a006);
  a136=(a136+a137);
  a137=(a010*a136);
  a135=(a135-a137);
  a014=(a014/a005);
  a137=(a014*a136);
  a137=(a135-a137);
  a138=(2.*a000);
  a016=(a016*a138);
  a016=(a016/a005);
  a017=(a017/a005);
  a139=(a017*a136);
  a016=(a016-a139);
  a137=(a137+a016);
  a016=(a018*a021);
  a016=(a016/a005);
  a022=(a022/a005);
  a139=(a022*a136);
  a016=(a016-a139);
  a137=(a137+a016);
  a024=(a024/a005);
  a016=(a024*a136);
  a137=(a137-a016);
  a026=(a026*a138);
  a026=(a026/a005);
  a027=(a027/a005);
  a016=(a027*a136);
  a026=(a026-a016);
  a137=(a137+a026);
  a029=(a029*a138);
  a029=(a029/a005);
  a030=(a030/a005);
  a026=(a030*a136);
  a029=(a029-a026);
  a137=(a137+a029);
  a032=(a032/a005);
  a029=(a032*a136);
  a137=(a137-a029);
  a034=(a034/a005);
  a029=(a034*a136);
  a137=(a137-a029);
  a036=(a006*a036);
  a036=(a036/a005);
  a038=(a038/a005);
  a029=(a038*a136);
  a036=(a036-a029);
  a137=(a137+a036);
  a039=(a006*a039);
  a039=(a039/a005);
  a041=(a041/a005);
  a036=(a041*a136);
  a039=(a039-a036);
  a137=(a137+a039);
  if (res[1]!=0) res[1][0]=a137;
  a015=(a015*a001);
  a015=(a015/a005);
  a042=(a042/a005);
  a001=(a042*a136);
  a015=(a015-a001);
  a044=(a044/a005);
  a001=(a044*a136);
  a015=(a015-a001);
  a001=(a003*a013);
  a001=(a001/a005);
  a047=(a047/a005);
  a137=(a047*a136);
  a001=(a001-a137);
  a015=(a015+a001);
  a049=(a049*a138);
  a049=(a049/a005);
  a050=(a050/a005);
  a001=(a050*a136);
  a049=(a049-a001);
  a015=(a015+a049);
  a052=(a052/a005);
  a049=(a052*a136);
  a015=(a015-a049);
  a054=(a054/a005);
  a049=(a054*a136);
  a015=(a015-a049);
  a049=(a008*a000);
  a049=(a007*a049);
  a049=(a049/a005);
  a056=(a056/a005);
  a001=(a056*a136);
  a049=(a049-a001);
  a015=(a015+a049);
  a058=(a058*a138);
  a058=(a061*a058);
  a058=(a058/a005);
  a062=(a062/a005);
  a049=(a062*a136);
  a058=(a058-a049);
  a015=(a015+a058);
  a065=(a065/a005);
  a058=(a065*a136);
  a015=(a015-a058);
  a067=(a067*a138);
  a067=(a067/a005);
  a068=(a068/a005);
  a058=(a068*a136);
  a067=(a067-a058);
  a015=(a015+a067);
  a067=(a003*a006);
  a067=(a021*a067);
  a067=(a067/a005);
  a071=(a071/a005);
  a058=(a071*a136);
  a067=(a067-a058);
  a015=(a015+a067);
  a074=(a074*a138);
  a074=(a074/a005);
  a075=(a075/a005);
  a067=(a075*a136);
  a074=(a074-a067);
  a015=(a015+a074);
  a078=(a078/a005);
  a074=(a078*a136);
  a015=(a015-a074);
  a028=(a007*a028);
  a028=(a028/a005);
  a080=(a080/a005);
  a074=(a080*a136);
  a028=(a028-a074);
  a015=(a015+a028);
  a028=(a008*a048);
  a028=(a006*a028);
  a028=(a028/a005);
  a083=(a083/a005);
  a074=(a083*a136);
  a028=(a028-a074);
  a015=(a015+a028);
  a085=(a061*a085);
  a085=(a085/a005);
  a087=(a087/a005);
  a028=(a087*a136);
  a085=(a085-a028);
  a015=(a015+a085);
  a091=(a091/a005);
  a085=(a091*a136);
  a015=(a015-a085);
  a092=(a006*a092);
  a092=(a061*a092);
  a092=(a092/a005);
  a095=(a095/a005);
  a085=(a095*a136);
  a092=(a092-a085);
  a015=(a015+a092);
  a092=(a008*a072);
  a092=(a060*a092);
  a092=(a006*a092);
  a092=(a092/a005);
  a099=(a099/a005);
  a085=(a099*a136);
  a092=(a092-a085);
  a015=(a015+a092);
  if (res[1]!=0) res[1][1]=a015;
  a015=(a061/a100);
  a045=(a045/a100);
  a015=(a015-a045);
  a101=(a101/a100);
  a015=(a015-a101);
  a103=(a103/a100);
  a015=(a015-a103);
  a092=(a006*a048);
  a092=(a092/a100);
  a105=(a105/a100);
  a092=(a092-a105);
  a015=(a015+a092);
  a107=(a107/a100);
  a015=(a015-a107);
  a110=(a110/a100);
  a015=(a015-a110);
  a092=(a060*a072);
  a092=(a006*a092);
  a092=(a092/a100);
  a113=(a113/a100);
  a092=(a092-a113);
  a015=(a015+a092);
  if (res[1]!=0) res[1][2]=a015;
  if (res[1]!=0) res[1][3]=a132;
  a102=(a102/a005);
  a015=(a102*a136);
  a135=(a135-a015);
  a015=(a011*a021);
  a015=(a015/a005);
  a116=(a116/a005);
  a092=(a116*a136);
  a015=(a015-a092);
  a135=(a135+a015);
  a118=(a118/a005);
  a015=(a118*a136);
  a135=(a135-a015);
  a119=(a119*a138);
  a119=(a119/a005);
  a120=(a120/a005);
  a015=(a120*a136);
  a119=(a119-a015);
  a135=(a135+a119);
  a121=(a121*a138);
  a121=(a121/a005);
  a122=(a122/a005);
  a138=(a122*a136);
  a121=(a121-a138);
  a135=(a135+a121);
  a121=(a003*a007);
  a121=(a121/a005);
  a124=(a124/a005);
  a138=(a124*a136);
  a121=(a121-a138);
  a135=(a135+a121);
  a125=(a006*a125);
  a125=(a125/a005);
  a127=(a127/a005);
  a136=(a127*a136);
  a125=(a125-a136);
  a135=(a135+a125);
  if (res[1]!=0) res[1][4]=a135;
  a135=(a061*a057);
  a135=(a135/a129);
  a128=(a128/a129);
  a128=(-a128);
  a125=(2.*a128);
  a135=(a135+a125);
  a131=(a131/a129);
  a131=(-a131);
  a125=(2.*a131);
  a135=(a135+a125);
  a134=(a134/a129);
  a134=(-a134);
  a125=(2.*a134);
  a135=(a135-a125);
  if (res[1]!=0) res[1][5]=a135;
  if (res[1]!=0) res[1][6]=a132;
  if (res[1]!=0) res[1][7]=a132;
  a135=(2.*a006);
  a135=(a006*a135);
  a012=(a012+a135);
  a135=(a011*a012);
  a135=(a135/a005);
  a125=(a008*a006);
  a125=(a125+a009);
  a014=(a014*a125);
  a135=(a135-a014);
  a010=(a010*a125);
  a135=(a135-a010);
  a014=(2.*a004);
  a014=(a014/a005);
  a017=(a017*a125);
  a014=(a014-a017);
  a135=(a135+a014);
  a022=(a022*a125);
  a135=(a135-a022);
  a022=(a018*a021);
  a022=(a022/a005);
  a024=(a024*a125);
  a022=(a022-a024);
  a135=(a135+a022);
  a027=(a027*a125);
  a135=(a135-a027);
  a030=(a030*a125);
  a135=(a135-a030);
  a030=(2.*a006);
  a031=(a031*a030);
  a031=(a031/a005);
  a032=(a032*a125);
  a031=(a031-a032);
  a135=(a135+a031);
  a033=(a033*a030);
  a033=(a033/a005);
  a034=(a034*a125);
  a033=(a033-a034);
  a135=(a135+a033);
  a037=(a037/a005);
  a038=(a038*a125);
  a037=(a037-a038);
  a135=(a135+a037);
  a040=(a040/a005);
  a041=(a041*a125);
  a040=(a040-a041);
  a135=(a135+a040);
  if (res[1]!=0) res[1][8]=a135;
  a002=(2.*a002);
  a002=(a002/a005);
  a042=(a042*a125);
  a002=(a002-a042);
  a043=(a043*a012);
  a043=(a043/a005);
  a044=(a044*a125);
  a043=(a043-a044);
  a002=(a002+a043);
  a046=(a046*a012);
  a046=(a046/a005);
  a047=(a047*a125);
  a046=(a046-a047);
  a002=(a002+a046);
  a050=(a050*a125);
  a002=(a002-a050);
  a051=(a051*a030);
  a051=(a051/a005);
  a052=(a052*a125);
  a051=(a051-a052);
  a002=(a002+a051);
  a053=(a053*a030);
  a053=(a053/a005);
  a054=(a054*a125);
  a053=(a053-a054);
  a002=(a002+a053);
  a055=(a055*a030);
  a055=(a055/a005);
  a056=(a056*a125);
  a055=(a055-a056);
  a002=(a002+a055);
  a062=(a062*a125);
  a002=(a002-a062);
  a064=(a064*a030);
  a064=(a064/a005);
  a065=(a065*a125);
  a064=(a064-a065);
  a002=(a002+a064);
  a066=(a004*a066);
  a066=(a066/a005);
  a068=(a068*a125);
  a066=(a066-a068);
  a002=(a002+a066);
  a069=(a021*a069);
  a069=(a069/a005);
  a071=(a071*a125);
  a069=(a069-a071);
  a002=(a002+a069);
  a075=(a075*a125);
  a002=(a002-a075);
  a077=(a077*a030);
  a077=(a077/a005);
  a078=(a078*a125);
  a077=(a077-a078);
  a002=(a002+a077);
  a079=(a079*a030);
  a079=(a079/a005);
  a080=(a080*a125);
  a079=(a079-a080);
  a002=(a002+a079);
  a082=(a082/a005);
  a083=(a083*a125);
  a082=(a082-a083);
  a002=(a002+a082);
  a087=(a087*a125);
  a002=(a002-a087);
  a089=(a061*a089);
  a089=(a089/a005);
  a091=(a091*a125);
  a089=(a089-a091);
  a002=(a002+a089);
  a093=(a061*a093);
  a093=(a093/a005);
  a095=(a095*a125);
  a093=(a093-a095);
  a002=(a002+a093);
  a098=(a098/a005);
  a099=(a099*a125);
  a098=(a098-a099);
  a002=(a002+a098);
  if (res[1]!=0) res[1][9]=a002;
  a048=(a048*a030);
  a048=(a048/a100);
  a048=(a048-a101);
  a048=(a048-a045);
  a045=(a061/a100);
  a045=(a045-a103);
  a048=(a048+a045);
  a104=(a104/a100);
  a104=(a104-a105);
  a048=(a048+a104);
  a106=(a106*a030);
  a106=(a106/a100);
  a106=(a106-a107);
  a048=(a048+a106);
  a108=(a061*a108);
  a108=(a108/a100);
  a108=(a108-a110);
  a048=(a048+a108);
  a112=(a112/a100);
  a112=(a112-a113);
  a048=(a048+a112);
  if (res[1]!=0) res[1][10]=a048;
  if (res[1]!=0) res[1][11]=a061;
  a012=(a018*a012);
  a012=(a012/a005);
  a102=(a102*a125);
  a012=(a012-a102);
  a012=(a012-a010);
  a116=(a116*a125);
  a012=(a012-a116);
  a011=(a011*a021);
  a011=(a011/a005);
  a118=(a118*a125);
  a011=(a011-a118);
  a012=(a012+a011);
  a120=(a120*a125);
  a012=(a012-a120);
  a120=(a025*a004);
  a120=(a120/a005);
  a122=(a122*a125);
  a120=(a120-a122);
  a012=(a012+a120);
  a123=(a123*a030);
  a123=(a123/a005);
  a124=(a124*a125);
  a123=(a123-a124);
  a012=(a012+a123);
  a126=(a126/a005);
  a127=(a127*a125);
  a126=(a126-a127);
  a012=(a012+a126);
  if (res[1]!=0) res[1][12]=a012;
  a128=(2.*a128);
  a012=(a061*a057);
  a012=(a012/a129);
  a131=(2.*a131);
  a012=(a012+a131);
  a128=(a128+a012);
  a134=(2.*a134);
  a128=(a128-a134);
  if (res[1]!=0) res[1][13]=a128;
  if (res[1]!=0) res[1][14]=a132;
  if (res[1]!=0) res[1][15]=a132;
  a128=(2.*a020);
  a019=(a019*a128);
  a019=(a019/a005);
  a023=(a023*a128);
  a023=(a023/a005);
  a019=(a019+a023);
  a025=(a025*a004);
  a025=(a025/a005);
  a019=(a019+a025);
  a025=(a003*a007);
  a025=(a025/a005);
  a019=(a019+a025);
  a035=(a035*a000);
  a035=(a006*a035);
  a035=(a035/a005);
  a019=(a019+a035);
  if (res[1]!=0) res[1][16]=a019;
  a019=(a008*a020);
  a019=(a007*a019);
  a019=(a019/a005);
  a070=(a070*a128);
  a070=(a070/a005);
  a019=(a019+a070);
  a084=(a000*a084);
  a084=(a061*a084);
  a084=(a084/a005);
  a019=(a019+a084);
  a088=(a006*a088);
  a088=(a061*a088);
  a088=(a088/a005);
  a019=(a019+a088);
  if (res[1]!=0) res[1][17]=a019;
  a019=(a006*a057);
  a019=(a061*a019);
  a019=(a019/a100);
  if (res[1]!=0) res[1][18]=a019;
  if (res[1]!=0) res[1][19]=a132;
  a115=(a115*a128);
  a115=(a115/a005);
  a117=(a117*a128);
  a117=(a117/a005);
  a115=(a115+a117);
  a117=(2.*a004);
  a117=(a117/a005);
  a115=(a115+a117);
  a117=(a018*a000);
  a117=(a006*a117);
  a117=(a117/a005);
  a115=(a115+a117);
  if (res[1]!=0) res[1][20]=a115;
  a057=(a061*a057);
  a057=(a057/a129);
  a057=(-a057);
  if (res[1]!=0) res[1][21]=a057;
  if (res[1]!=0) res[1][22]=a132;
  if (res[1]!=0) res[1][23]=a132;
  if (res[1]!=0) res[1][24]=a132;
  a057=(2.*a060);
  a059=(a059*a057);
  a059=(a059/a005);
  a063=(a063*a057);
  a063=(a007*a063);
  a063=(a063/a005);
  a059=(a059+a063);
  a073=(a004*a073);
  a073=(a073/a005);
  a059=(a059+a073);
  a076=(a007*a076);
  a076=(a076/a005);
  a059=(a059+a076);
  a086=(a086*a057);
  a086=(a086/a005);
  a059=(a059+a086);
  a090=(a090*a057);
  a090=(a090/a005);
  a059=(a059+a090);
  a094=(a094*a057);
  a094=(a094/a005);
  a059=(a059+a094);
  a097=(a006*a097);
  a097=(a097/a005);
  a059=(a059+a097);
  if (res[1]!=0) res[1][25]=a059;
  a059=(a000*a057);
  a059=(a059/a100);
  a097=(a006*a057);
  a097=(a097/a100);
  a059=(a059+a097);
  a072=(a007*a072);
  a072=(a072/a100);
  a059=(a059+a072);
  a109=(a109*a057);
  a109=(a109/a100);
  a059=(a059+a109);
  a111=(a006*a111);
  a111=(a111/a100);
  a059=(a059+a111);
  if (res[1]!=0) res[1][26]=a059;
  a059=(a006*a057);
  if (res[1]!=0) res[1][27]=a059;
  if (res[1]!=0) res[1][28]=a132;
  a114=(a114*a057);
  a114=(a114/a129);
  a130=(a130*a057);
  a130=(a130/a129);
  a114=(a114+a130);
  a133=(a133*a057);
  a133=(a133/a129);
  a114=(a114-a133);
  if (res[1]!=0) res[1][29]=a114;
  if (res[1]!=0) res[1][30]=a132;
  if (res[1]!=0) res[1][31]=a132;
  if (res[1]!=0) res[1][32]=a132;
  a114=(a003*a060);
  a114=(a004*a114);
  a114=(a114/a005);
  a133=(a003*a060);
  a133=(a007*a133);
  a133=(a133/a005);
  a114=(a114+a133);
  a096=(a060*a096);
  a096=(a006*a096);
  a096=(a096/a005);
  a114=(a114+a096);
  if (res[1]!=0) res[1][33]=a114;
  a114=(a007*a060);
  a114=(a114/a100);
  a060=(a060*a000);
  a060=(a006*a060);
  a060=(a060/a100);
  a114=(a114+a060);
  if (res[1]!=0) res[1][34]=a114;
  if (res[1]!=0) res[1][35]=a132;
  if (res[1]!=0) res[1][36]=a132;
  if (res[1]!=0) res[1][37]=a132;
  if (res[1]!=0) res[1][38]=a132;
  if (res[1]!=0) res[1][39]=a132;
  if (res[1]!=0) res[1][40]=a132;
  a114=(a003*a004);
  a114=(a114/a005);
  a060=(a003*a007);
  a060=(a060/a005);
  a114=(a114+a060);
  a081=(a006*a081);
  a081=(a081/a005);
  a114=(a114+a081);
  if (res[1]!=0) res[1][41]=a114;
  a114=(a007/a100);
  a081=(a006*a000);
  a081=(a081/a100);
  a114=(a114+a081);
  if (res[1]!=0) res[1][42]=a114;
  if (res[1]!=0) res[1][43]=a132;
  if (res[1]!=0) res[1][44]=a132;
  if (res[1]!=0) res[1][45]=a132;
  if (res[1]!=0) res[1][46]=a132;
  if (res[1]!=0) res[1][47]=a132;
  a114=(a003*a004);
  a114=(a114/a005);
  a081=(a003*a007);
  a081=(a081/a005);
  a114=(a114+a081);
  a081=(a008*a000);
  a081=(a006*a081);
  a081=(a081/a005);
  a114=(a114+a081);
  if (res[1]!=0) res[1][48]=a114;
  a013=(a003*a013);
  a013=(a013/a005);
  a114=(a003*a006);
  a114=(a004*a114);
  a114=(a114/a005);
  a013=(a013+a114);
  a008=(a008*a000);
  a008=(a007*a008);
  a008=(a008/a005);
  a013=(a013+a008);
  if (res[1]!=0) res[1][49]=a013;
  if (res[1]!=0) res[1][50]=a132;
  if (res[1]!=0) res[1][51]=a132;
  if (res[1]!=0) res[1][52]=a132;
  if (res[1]!=0) res[1][53]=a132;
  if (res[1]!=0) res[1][54]=a132;
  if (res[1]!=0) res[1][55]=a132;
  if (res[1]!=0) res[1][56]=a132;
  a004=(a018*a004);
  a004=(a061*a004);
  a004=(a004/a005);
  a013=(a018*a061);
  a007=(a007*a013);
  a007=(a007/a005);
  a004=(a004+a007);
  a007=(a018*a020);
  a007=(a000*a007);
  a007=(a061*a007);
  a007=(a007/a005);
  a004=(a004+a007);
  a018=(a018*a020);
  a018=(a006*a018);
  a018=(a061*a018);
  a018=(a018/a005);
  a004=(a004+a018);
  a003=(a003*a000);
  a003=(a006*a003);
  a003=(a061*a003);
  a003=(a003/a005);
  a004=(a004+a003);
  if (res[1]!=0) res[1][57]=a004;
  a004=(a006*a020);
  a004=(a061*a004);
  a004=(a004/a100);
  if (res[1]!=0) res[1][58]=a004;
  if (res[1]!=0) res[1][59]=a132;
  if (res[1]!=0) res[1][60]=a132;
  a000=(a061*a000);
  a000=(a000/a129);
  a006=(a061*a006);
  a006=(a006/a129);
  a000=(a000+a006);
  a061=(a061*a020);
  a061=(a061/a129);
  a000=(a000-a061);
  if (res[1]!=0) res[1][61]=a000;
  if (res[1]!=0) res[1][62]=a132;
  if (res[1]!=0) res[1][63]=a132;
  return 0;
}

CASADI_SYMBOL_EXPORT int trailing_wheel_von_schlippe_string_quasi(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int trailing_wheel_von_schlippe_string_quasi_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void trailing_wheel_von_schlippe_string_quasi_release(int mem) {
}

CASADI_SYMBOL_EXPORT void trailing_wheel_von_schlippe_string_quasi_incref(void) {
}

CASADI_SYMBOL_EXPORT void trailing_wheel_von_schlippe_string_quasi_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int trailing_wheel_von_schlippe_string_quasi_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int trailing_wheel_von_schlippe_string_quasi_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real trailing_wheel_von_schlippe_string_quasi_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* trailing_wheel_von_schlippe_string_quasi_name_in(casadi_int i) {
  switch (i) {
    case 0: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* trailing_wheel_von_schlippe_string_quasi_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "dc";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* trailing_wheel_von_schlippe_string_quasi_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* trailing_wheel_von_schlippe_string_quasi_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int trailing_wheel_von_schlippe_string_quasi_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int trailing_wheel_von_schlippe_string_quasi_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


