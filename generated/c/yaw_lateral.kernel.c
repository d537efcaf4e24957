// GENERATED FILE - DO NOT EDIT. Written by derivations/derive_models.py (make derive).
// sympy 1.14.0, casadi 3.8.2.
#include <float.h>
#include <math.h>

/* Structure-of-arrays kernels: 14 parameters, polynomial of order 5 (see shimmy_sym/symbolic/kernel.py).
   Compile without fast-math and with -ffp-contract=off: the results then equal the casadi VM's bit for bit. */

#define SHIMMY_KB 256
#define SHIMMY_MAXDIM 64
#define SHIMMY_P 14
#define SHIMMY_K 6

/* expression block 1: the coefficients a_0..a_5 from the parameters */
static void coefficients_block(long m, const double *restrict x0, const double *restrict x1, const double *restrict x2, const double *restrict x3, const double *restrict x4, const double *restrict x5, const double *restrict x6, const double *restrict x7, const double *restrict x8, const double *restrict x9, const double *restrict x10, const double *restrict x11, const double *restrict x12, const double *restrict x13, double *restrict a0, double *restrict a1, double *restrict a2, double *restrict a3, double *restrict a4, double *restrict a5)
{
  for (long i = 0; i < m; ++i) {
      const double v2 = x9[i] * x1[i];
      const double v4 = x13[i] * x1[i];
      const double v6 = x4[i] * x9[i];
      const double v7 = v4 + v6;
      const double v9 = x5[i] * x9[i];
      const double v10 = v9 * x1[i];
      const double v11 = v7 + v10;
      const double v12 = x13[i] * x9[i];
      const double v13 = v12 * x1[i];
      const double v15 = x12[i] * x12[i];
      const double v16 = v13 * v15;
      const double v17 = v11 + v16;
      const double v19 = x6[i] * x9[i];
      const double v20 = v19 * x1[i];
      const double v21 = v20 / x4[i];
      const double v22 = v17 + v21;
      const double v24 = x10[i] * x12[i];
      const double v25 = v24 * x4[i];
      const double v26 = v25 * x1[i];
      const double v27 = x9[i] * x9[i];
      const double v28 = v26 * v27;
      const double v29 = v22 + v28;
      const double v31 = x11[i] * x11[i];
      const double v33 = x8[i] * x1[i];
      const double v34 = v31 + v33;
      const double v35 = x13[i] * x4[i];
      const double v36 = v34 + v35;
      const double v37 = x6[i] * x9[i];
      const double v38 = v36 + v37;
      const double v40 = x3[i] * x3[i];
      const double v41 = x9[i] * v40;
      const double v42 = v38 + v41;
      const double v44 = x7[i] * x9[i];
      const double v45 = v44 * x1[i];
      const double v46 = v42 + v45;
      const double v48 = x3[i] * x2[i];
      const double v49 = v48 * x9[i];
      const double v50 = v46 + v49;
      const double v52 = x12[i] * x0[i];
      const double v53 = v52 * x9[i];
      const double v54 = v50 + v53;
      const double v55 = x11[i] * x9[i];
      const double v56 = v55 * v15;
      const double v57 = v54 + v56;
      const double v58 = x5[i] * x13[i];
      const double v59 = v58 * x1[i];
      const double v60 = v57 + v59;
      const double v61 = x5[i] * x4[i];
      const double v62 = v61 * x9[i];
      const double v63 = v60 + v62;
      const double v64 = x3[i] * x12[i];
      const double v65 = v64 * x9[i];
      const double v66 = v63 - v65;
      const double v67 = x3[i] * x0[i];
      const double v68 = v67 * x9[i];
      const double v69 = v66 - v68;
      const double v70 = x2[i] * x0[i];
      const double v71 = v70 * x9[i];
      const double v72 = v69 - v71;
      const double v73 = x10[i] * x12[i];
      const double v74 = x4[i] * x4[i];
      const double v75 = v73 * v74;
      const double v76 = v75 * v27;
      const double v77 = v72 + v76;
      const double v78 = x8[i] * x9[i];
      const double v79 = v78 * x1[i];
      const double v80 = v79 * v15;
      const double v81 = v77 + v80;
      const double v82 = x13[i] * x6[i];
      const double v83 = v82 * x1[i];
      const double v84 = v83 / x4[i];
      const double v85 = v81 + v84;
      const double v86 = x13[i] * x4[i];
      const double v87 = v86 * x9[i];
      const double v88 = v87 * v15;
      const double v89 = v85 + v88;
      const double v90 = x10[i] * x10[i];
      const double v91 = x1[i] * v90;
      const double v92 = v91 * v74;
      const double v93 = v92 * v27;
      const double v94 = v89 + v93;
      const double v95 = x3[i] * x12[i];
      const double v96 = v95 * x11[i];
      const double v97 = v96 * x9[i];
      const double v98 = v94 - v97;
      const double v99 = x12[i] * x2[i];
      const double v100 = v99 * x11[i];
      const double v101 = v100 * x9[i];
      const double v102 = v98 - v101;
      const double v103 = x10[i] * x12[i];
      const double v104 = v103 * x13[i];
      const double v105 = v104 * x4[i];
      const double v106 = v105 * x9[i];
      const double v107 = v106 * x1[i];
      const double v108 = v102 + v107;
      const double v109 = x8[i] * x4[i];
      const double v110 = x5[i] * v31;
      const double v111 = v109 + v110;
      const double v112 = x13[i] * x6[i];
      const double v113 = v111 + v112;
      const double v114 = x13[i] * v40;
      const double v115 = v113 + v114;
      const double v116 = x7[i] * x13[i];
      const double v117 = v116 * x1[i];
      const double v118 = v115 + v117;
      const double v119 = x7[i] * x4[i];
      const double v120 = v119 * x9[i];
      const double v121 = v118 + v120;
      const double v122 = x8[i] * x5[i];
      const double v123 = v122 * x1[i];
      const double v124 = v121 + v123;
      const double v125 = x3[i] * x2[i];
      const double v126 = v125 * x13[i];
      const double v127 = v124 + v126;
      const double v128 = x3[i] * x4[i];
      const double v129 = v128 * x9[i];
      const double v130 = v127 + v129;
      const double v131 = x12[i] * x0[i];
      const double v132 = v131 * x13[i];
      const double v133 = v130 + v132;
      const double v134 = x2[i] * x4[i];
      const double v135 = v134 * x9[i];
      const double v136 = v133 + v135;
      const double v137 = x5[i] * x13[i];
      const double v138 = v137 * x4[i];
      const double v139 = v136 + v138;
      const double v140 = x6[i] * v31;
      const double v141 = v140 / x4[i];
      const double v142 = v139 + v141;
      const double v143 = x4[i] * x4[i];
      const double v144 = x4[i] * v143;
      const double v145 = v90 * v144;
      const double v146 = v145 * v27;
      const double v147 = v142 + v146;
      const double v148 = x3[i] * x12[i];
      const double v149 = v148 * x13[i];
      const double v150 = v147 - v149;
      const double v151 = x3[i] * x0[i];
      const double v152 = v151 * x13[i];
      const double v153 = v150 - v152;
      const double v154 = x12[i] * x4[i];
      const double v155 = v154 * x9[i];
      const double v156 = v153 - v155;
      const double v157 = x2[i] * x0[i];
      const double v158 = v157 * x13[i];
      const double v159 = v156 - v158;
      const double v160 = x8[i] * x6[i];
      const double v161 = v160 * x1[i];
      const double v162 = v161 / x4[i];
      const double v163 = v159 + v162;
      const double v164 = x8[i] * x4[i];
      const double v165 = v164 * x9[i];
      const double v166 = v165 * v15;
      const double v167 = v163 + v166;
      const double v168 = x3[i] * x12[i];
      const double v169 = v168 * x11[i];
      const double v170 = v169 * x13[i];
      const double v171 = v167 + v170;
      const double v172 = x12[i] * x11[i];
      const double v173 = v172 * x0[i];
      const double v174 = v173 * x13[i];
      const double v175 = v171 - v174;
      const double v176 = x10[i] * x12[i];
      const double v177 = v176 * x11[i];
      const double v178 = v177 * x4[i];
      const double v179 = v178 * x9[i];
      const double v180 = v175 + v179;
      const double v181 = x10[i] * x12[i];
      const double v182 = v181 * x13[i];
      const double v183 = v182 * x9[i];
      const double v184 = v183 * v74;
      const double v185 = v180 + v184;
      const double v186 = x10[i] * x2[i];
      const double v187 = v186 * x11[i];
      const double v188 = v187 * x4[i];
      const double v189 = v188 * x9[i];
      const double v190 = v185 - v189;
      const double v191 = x10[i] * x11[i];
      const double v192 = v191 * x0[i];
      const double v193 = v192 * x4[i];
      const double v194 = v193 * x9[i];
      const double v195 = v190 - v194;
      const double v196 = x10[i] * x8[i];
      const double v197 = v196 * x12[i];
      const double v198 = v197 * x4[i];
      const double v199 = v198 * x9[i];
      const double v200 = v199 * x1[i];
      const double v201 = v195 + v200;
      const double v202 = x7[i] * v31;
      const double v203 = x8[i] * x6[i];
      const double v204 = v202 + v203;
      const double v205 = x8[i] * v40;
      const double v206 = v204 + v205;
      const double v207 = x7[i] * x8[i];
      const double v208 = v207 * x1[i];
      const double v209 = v206 + v208;
      const double v210 = x7[i] * x13[i];
      const double v211 = v210 * x4[i];
      const double v212 = v209 + v211;
      const double v213 = x8[i] * x3[i];
      const double v214 = v213 * x2[i];
      const double v215 = v212 + v214;
      const double v216 = x8[i] * x12[i];
      const double v217 = v216 * x0[i];
      const double v218 = v215 + v217;
      const double v219 = x8[i] * x5[i];
      const double v220 = v219 * x4[i];
      const double v221 = v218 + v220;
      const double v222 = x3[i] * x13[i];
      const double v223 = v222 * x4[i];
      const double v224 = v221 + v223;
      const double v225 = x2[i] * x13[i];
      const double v226 = v225 * x4[i];
      const double v227 = v224 + v226;
      const double v228 = x8[i] * x3[i];
      const double v229 = v228 * x12[i];
      const double v230 = v227 - v229;
      const double v231 = x8[i] * x3[i];
      const double v232 = v231 * x0[i];
      const double v233 = v230 - v232;
      const double v234 = x8[i] * x2[i];
      const double v235 = v234 * x0[i];
      const double v236 = v233 - v235;
      const double v237 = x12[i] * x13[i];
      const double v238 = v237 * x4[i];
      const double v239 = v236 - v238;
      const double v240 = x10[i] * x11[i];
      const double v241 = v240 * x9[i];
      const double v242 = v241 * v74;
      const double v243 = v239 + v242;
      const double v244 = x8[i] * x3[i];
      const double v245 = v244 * x12[i];
      const double v246 = v245 * x11[i];
      const double v247 = v243 + v246;
      const double v248 = x12[i] * x11[i];
      const double v249 = v248 * x13[i];
      const double v250 = v249 * x4[i];
      const double v251 = v247 + v250;
      const double v252 = x8[i] * x12[i];
      const double v253 = v252 * x11[i];
      const double v254 = v253 * x0[i];
      const double v255 = v251 - v254;
      const double v256 = x10[i] * x8[i];
      const double v257 = v256 * x12[i];
      const double v258 = v257 * x9[i];
      const double v259 = v258 * v74;
      const double v260 = v255 + v259;
      const double v261 = x7[i] * x8[i];
      const double v262 = v261 * x4[i];
      const double v263 = x8[i] * x3[i];
      const double v264 = v263 * x4[i];
      const double v265 = v262 + v264;
      const double v266 = x8[i] * x2[i];
      const double v267 = v266 * x4[i];
      const double v268 = v265 + v267;
      const double v269 = x8[i] * x12[i];
      const double v270 = v269 * x4[i];
      const double v271 = v268 - v270;
      const double v272 = x8[i] * x12[i];
      const double v273 = v272 * x11[i];
      const double v274 = v273 * x4[i];
      const double v275 = v271 + v274;
      a0[i] = v2;
      a1[i] = v29;
      a2[i] = v108;
      a3[i] = v201;
      a4[i] = v260;
      a5[i] = v275;
  }
}

/* the block-1 values one by one (coefficients a_0..a_5):
   value k from its own parameters only */
static void value0_block(long m, const double *const *xp, double *restrict out)
{
  const double *restrict x1 = xp[1];
  const double *restrict x9 = xp[9];
  for (long i = 0; i < m; ++i) {
      const double v2 = x9[i] * x1[i];
      out[i] = v2;
  }
}

static void value1_block(long m, const double *const *xp, double *restrict out)
{
  const double *restrict x1 = xp[1];
  const double *restrict x4 = xp[4];
  const double *restrict x5 = xp[5];
  const double *restrict x6 = xp[6];
  const double *restrict x9 = xp[9];
  const double *restrict x10 = xp[10];
  const double *restrict x12 = xp[12];
  const double *restrict x13 = xp[13];
  for (long i = 0; i < m; ++i) {
      const double v4 = x13[i] * x1[i];
      const double v6 = x4[i] * x9[i];
      const double v7 = v4 + v6;
      const double v9 = x5[i] * x9[i];
      const double v10 = v9 * x1[i];
      const double v11 = v7 + v10;
      const double v12 = x13[i] * x9[i];
      const double v13 = v12 * x1[i];
      const double v15 = x12[i] * x12[i];
      const double v16 = v13 * v15;
      const double v17 = v11 + v16;
      const double v19 = x6[i] * x9[i];
      const double v20 = v19 * x1[i];
      const double v21 = v20 / x4[i];
      const double v22 = v17 + v21;
      const double v24 = x10[i] * x12[i];
      const double v25 = v24 * x4[i];
      const double v26 = v25 * x1[i];
      const double v27 = x9[i] * x9[i];
      const double v28 = v26 * v27;
      const double v29 = v22 + v28;
      out[i] = v29;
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
  const double *restrict x9 = xp[9];
  const double *restrict x10 = xp[10];
  const double *restrict x11 = xp[11];
  const double *restrict x12 = xp[12];
  const double *restrict x13 = xp[13];
  for (long i = 0; i < m; ++i) {
      const double v15 = x12[i] * x12[i];
      const double v27 = x9[i] * x9[i];
      const double v31 = x11[i] * x11[i];
      const double v33 = x8[i] * x1[i];
      const double v34 = v31 + v33;
      const double v35 = x13[i] * x4[i];
      const double v36 = v34 + v35;
      const double v37 = x6[i] * x9[i];
      const double v38 = v36 + v37;
      const double v40 = x3[i] * x3[i];
      const double v41 = x9[i] * v40;
      const double v42 = v38 + v41;
      const double v44 = x7[i] * x9[i];
      const double v45 = v44 * x1[i];
      const double v46 = v42 + v45;
      const double v48 = x3[i] * x2[i];
      const double v49 = v48 * x9[i];
      const double v50 = v46 + v49;
      const double v52 = x12[i] * x0[i];
      const double v53 = v52 * x9[i];
      const double v54 = v50 + v53;
      const double v55 = x11[i] * x9[i];
      const double v56 = v55 * v15;
      const double v57 = v54 + v56;
      const double v58 = x5[i] * x13[i];
      const double v59 = v58 * x1[i];
      const double v60 = v57 + v59;
      const double v61 = x5[i] * x4[i];
      const double v62 = v61 * x9[i];
      const double v63 = v60 + v62;
      const double v64 = x3[i] * x12[i];
      const double v65 = v64 * x9[i];
      const double v66 = v63 - v65;
      const double v67 = x3[i] * x0[i];
      const double v68 = v67 * x9[i];
      const double v69 = v66 - v68;
      const double v70 = x2[i] * x0[i];
      const double v71 = v70 * x9[i];
      const double v72 = v69 - v71;
      const double v73 = x10[i] * x12[i];
      const double v74 = x4[i] * x4[i];
      const double v75 = v73 * v74;
      const double v76 = v75 * v27;
      const double v77 = v72 + v76;
      const double v78 = x8[i] * x9[i];
      const double v79 = v78 * x1[i];
      const double v80 = v79 * v15;
      const double v81 = v77 + v80;
      const double v82 = x13[i] * x6[i];
      const double v83 = v82 * x1[i];
      const double v84 = v83 / x4[i];
      const double v85 = v81 + v84;
      const double v86 = x13[i] * x4[i];
      const double v87 = v86 * x9[i];
      const double v88 = v87 * v15;
      const double v89 = v85 + v88;
      const double v90 = x10[i] * x10[i];
      const double v91 = x1[i] * v90;
      const double v92 = v91 * v74;
      const double v93 = v92 * v27;
      const double v94 = v89 + v93;
      const double v95 = x3[i] * x12[i];
      const double v96 = v95 * x11[i];
      const double v97 = v96 * x9[i];
      const double v98 = v94 - v97;
      const double v99 = x12[i] * x2[i];
      const double v100 = v99 * x11[i];
      const double v101 = v100 * x9[i];
      const double v102 = v98 - v101;
      const double v103 = x10[i] * x12[i];
      const double v104 = v103 * x13[i];
      const double v105 = v104 * x4[i];
      const double v106 = v105 * x9[i];
      const double v107 = v106 * x1[i];
      const double v108 = v102 + v107;
      out[i] = v108;
  }
}

static void value3_block(long m, const double *const *xp, double *restrict out)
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
  const double *restrict x9 = xp[9];
  const double *restrict x10 = xp[10];
  const double *restrict x11 = xp[11];
  const double *restrict x12 = xp[12];
  const double *restrict x13 = xp[13];
  for (long i = 0; i < m; ++i) {
      const double v15 = x12[i] * x12[i];
      const double v27 = x9[i] * x9[i];
      const double v31 = x11[i] * x11[i];
      const double v40 = x3[i] * x3[i];
      const double v74 = x4[i] * x4[i];
      const double v90 = x10[i] * x10[i];
      const double v109 = x8[i] * x4[i];
      const double v110 = x5[i] * v31;
      const double v111 = v109 + v110;
      const double v112 = x13[i] * x6[i];
      const double v113 = v111 + v112;
      const double v114 = x13[i] * v40;
      const double v115 = v113 + v114;
      const double v116 = x7[i] * x13[i];
      const double v117 = v116 * x1[i];
      const double v118 = v115 + v117;
      const double v119 = x7[i] * x4[i];
      const double v120 = v119 * x9[i];
      const double v121 = v118 + v120;
      const double v122 = x8[i] * x5[i];
      const double v123 = v122 * x1[i];
      const double v124 = v121 + v123;
      const double v125 = x3[i] * x2[i];
      const double v126 = v125 * x13[i];
      const double v127 = v124 + v126;
      const double v128 = x3[i] * x4[i];
      const double v129 = v128 * x9[i];
      const double v130 = v127 + v129;
      const double v131 = x12[i] * x0[i];
      const double v132 = v131 * x13[i];
      const double v133 = v130 + v132;
      const double v134 = x2[i] * x4[i];
      const double v135 = v134 * x9[i];
      const double v136 = v133 + v135;
      const double v137 = x5[i] * x13[i];
      const double v138 = v137 * x4[i];
      const double v139 = v136 + v138;
      const double v140 = x6[i] * v31;
      const double v141 = v140 / x4[i];
      const double v142 = v139 + v141;
      const double v143 = x4[i] * x4[i];
      const double v144 = x4[i] * v143;
      const double v145 = v90 * v144;
      const double v146 = v145 * v27;
      const double v147 = v142 + v146;
      const double v148 = x3[i] * x12[i];
      const double v149 = v148 * x13[i];
      const double v150 = v147 - v149;
      const double v151 = x3[i] * x0[i];
      const double v152 = v151 * x13[i];
      const double v153 = v150 - v152;
      const double v154 = x12[i] * x4[i];
      const double v155 = v154 * x9[i];
      const double v156 = v153 - v155;
      const double v157 = x2[i] * x0[i];
      const double v158 = v157 * x13[i];
      const double v159 = v156 - v158;
      const double v160 = x8[i] * x6[i];
      const double v161 = v160 * x1[i];
      const double v162 = v161 / x4[i];
      const double v163 = v159 + v162;
      const double v164 = x8[i] * x4[i];
      const double v165 = v164 * x9[i];
      const double v166 = v165 * v15;
      const double v167 = v163 + v166;
      const double v168 = x3[i] * x12[i];
      const double v169 = v168 * x11[i];
      const double v170 = v169 * x13[i];
      const double v171 = v167 + v170;
      const double v172 = x12[i] * x11[i];
      const double v173 = v172 * x0[i];
      const double v174 = v173 * x13[i];
      const double v175 = v171 - v174;
      const double v176 = x10[i] * x12[i];
      const double v177 = v176 * x11[i];
      const double v178 = v177 * x4[i];
      const double v179 = v178 * x9[i];
      const double v180 = v175 + v179;
      const double v181 = x10[i] * x12[i];
      const double v182 = v181 * x13[i];
      const double v183 = v182 * x9[i];
      const double v184 = v183 * v74;
      const double v185 = v180 + v184;
      const double v186 = x10[i] * x2[i];
      const double v187 = v186 * x11[i];
      const double v188 = v187 * x4[i];
      const double v189 = v188 * x9[i];
      const double v190 = v185 - v189;
      const double v191 = x10[i] * x11[i];
      const double v192 = v191 * x0[i];
      const double v193 = v192 * x4[i];
      const double v194 = v193 * x9[i];
      const double v195 = v190 - v194;
      const double v196 = x10[i] * x8[i];
      const double v197 = v196 * x12[i];
      const double v198 = v197 * x4[i];
      const double v199 = v198 * x9[i];
      const double v200 = v199 * x1[i];
      const double v201 = v195 + v200;
      out[i] = v201;
  }
}

static void value4_block(long m, const double *const *xp, double *restrict out)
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
  const double *restrict x9 = xp[9];
  const double *restrict x10 = xp[10];
  const double *restrict x11 = xp[11];
  const double *restrict x12 = xp[12];
  const double *restrict x13 = xp[13];
  for (long i = 0; i < m; ++i) {
      const double v31 = x11[i] * x11[i];
      const double v40 = x3[i] * x3[i];
      const double v74 = x4[i] * x4[i];
      const double v202 = x7[i] * v31;
      const double v203 = x8[i] * x6[i];
      const double v204 = v202 + v203;
      const double v205 = x8[i] * v40;
      const double v206 = v204 + v205;
      const double v207 = x7[i] * x8[i];
      const double v208 = v207 * x1[i];
      const double v209 = v206 + v208;
      const double v210 = x7[i] * x13[i];
      const double v211 = v210 * x4[i];
      const double v212 = v209 + v211;
      const double v213 = x8[i] * x3[i];
      const double v214 = v213 * x2[i];
      const double v215 = v212 + v214;
      const double v216 = x8[i] * x12[i];
      const double v217 = v216 * x0[i];
      const double v218 = v215 + v217;
      const double v219 = x8[i] * x5[i];
      const double v220 = v219 * x4[i];
      const double v221 = v218 + v220;
      const double v222 = x3[i] * x13[i];
      const double v223 = v222 * x4[i];
      const double v224 = v221 + v223;
      const double v225 = x2[i] * x13[i];
      const double v226 = v225 * x4[i];
      const double v227 = v224 + v226;
      const double v228 = x8[i] * x3[i];
      const double v229 = v228 * x12[i];
      const double v230 = v227 - v229;
      const double v231 = x8[i] * x3[i];
      const double v232 = v231 * x0[i];
      const double v233 = v230 - v232;
      const double v234 = x8[i] * x2[i];
      const double v235 = v234 * x0[i];
      const double v236 = v233 - v235;
      const double v237 = x12[i] * x13[i];
      const double v238 = v237 * x4[i];
      const double v239 = v236 - v238;
      const double v240 = x10[i] * x11[i];
      const double v241 = v240 * x9[i];
      const double v242 = v241 * v74;
      const double v243 = v239 + v242;
      const double v244 = x8[i] * x3[i];
      const double v245 = v244 * x12[i];
      const double v246 = v245 * x11[i];
      const double v247 = v243 + v246;
      const double v248 = x12[i] * x11[i];
      const double v249 = v248 * x13[i];
      const double v250 = v249 * x4[i];
      const double v251 = v247 + v250;
      const double v252 = x8[i] * x12[i];
      const double v253 = v252 * x11[i];
      const double v254 = v253 * x0[i];
      const double v255 = v251 - v254;
      const double v256 = x10[i] * x8[i];
      const double v257 = v256 * x12[i];
      const double v258 = v257 * x9[i];
      const double v259 = v258 * v74;
      const double v260 = v255 + v259;
      out[i] = v260;
  }
}

static void value5_block(long m, const double *const *xp, double *restrict out)
{
  const double *restrict x2 = xp[2];
  const double *restrict x3 = xp[3];
  const double *restrict x4 = xp[4];
  const double *restrict x7 = xp[7];
  const double *restrict x8 = xp[8];
  const double *restrict x11 = xp[11];
  const double *restrict x12 = xp[12];
  for (long i = 0; i < m; ++i) {
      const double v261 = x7[i] * x8[i];
      const double v262 = v261 * x4[i];
      const double v263 = x8[i] * x3[i];
      const double v264 = v263 * x4[i];
      const double v265 = v262 + v264;
      const double v266 = x8[i] * x2[i];
      const double v267 = v266 * x4[i];
      const double v268 = v265 + v267;
      const double v269 = x8[i] * x12[i];
      const double v270 = v269 * x4[i];
      const double v271 = v268 - v270;
      const double v272 = x8[i] * x12[i];
      const double v273 = v272 * x11[i];
      const double v274 = v273 * x4[i];
      const double v275 = v271 + v274;
      out[i] = v275;
  }
}

/* expression block 2: the Hurwitz minors H_1..H_5, nested in the a_i */
static void minors_block(long m, const double *restrict a0, const double *restrict a1, const double *restrict a2, const double *restrict a3, const double *restrict a4, const double *restrict a5, double *restrict h0, double *restrict h1, double *restrict h2, double *restrict h3, double *restrict h4)
{
  for (long i = 0; i < m; ++i) {
      const double v276 = a1[i] * a2[i];
      const double v277 = a0[i] * a3[i];
      const double v278 = v276 - v277;
      const double v279 = a0[i] * a1[i];
      const double v280 = v279 * a5[i];
      const double v281 = a3[i] * a3[i];
      const double v282 = a0[i] * v281;
      const double v283 = a1[i] * a1[i];
      const double v284 = a4[i] * v283;
      const double v285 = v282 + v284;
      const double v286 = v280 - v285;
      const double v287 = a1[i] * a2[i];
      const double v288 = v287 * a3[i];
      const double v289 = v286 + v288;
      const double v290 = a0[i] * a2[i];
      const double v291 = v290 * a3[i];
      const double v292 = v291 * a5[i];
      const double v293 = a0[i] * a0[i];
      const double v294 = a5[i] * a5[i];
      const double v295 = v293 * v294;
      const double v296 = a1[i] * a1[i];
      const double v297 = a4[i] * a4[i];
      const double v298 = v296 * v297;
      const double v299 = v295 + v298;
      const double v300 = a0[i] * a4[i];
      const double v301 = a3[i] * a3[i];
      const double v302 = v300 * v301;
      const double v303 = v299 + v302;
      const double v304 = a1[i] * a5[i];
      const double v305 = a2[i] * a2[i];
      const double v306 = v304 * v305;
      const double v307 = v303 + v306;
      const double v308 = v292 - v307;
      const double v309 = a1[i] * a2[i];
      const double v310 = v309 * a3[i];
      const double v311 = v310 * a4[i];
      const double v312 = v308 + v311;
      const double v313 = a0[i] + a0[i];
      const double v314 = v313 * a1[i];
      const double v315 = v314 * a4[i];
      const double v316 = v315 * a5[i];
      const double v317 = v312 + v316;
      const double v318 = a0[i] * a2[i];
      const double v319 = v318 * a3[i];
      const double v320 = a5[i] * a5[i];
      const double v321 = v319 * v320;
      const double v322 = a0[i] * a0[i];
      const double v323 = a5[i] * a5[i];
      const double v324 = a5[i] * v323;
      const double v325 = v322 * v324;
      const double v326 = a2[i] * a2[i];
      const double v327 = a1[i] * v326;
      const double v328 = v327 * v320;
      const double v329 = v325 + v328;
      const double v330 = a1[i] * a1[i];
      const double v331 = a5[i] * v330;
      const double v332 = a4[i] * a4[i];
      const double v333 = v331 * v332;
      const double v334 = v329 + v333;
      const double v335 = v321 - v334;
      const double v336 = a0[i] * a4[i];
      const double v337 = v336 * a5[i];
      const double v338 = a3[i] * a3[i];
      const double v339 = v337 * v338;
      const double v340 = v335 - v339;
      const double v341 = a0[i] + a0[i];
      const double v342 = v341 * a1[i];
      const double v343 = v342 * a4[i];
      const double v344 = v343 * v320;
      const double v345 = v340 + v344;
      const double v346 = a1[i] * a2[i];
      const double v347 = v346 * a3[i];
      const double v348 = v347 * a4[i];
      const double v349 = v348 * a5[i];
      const double v350 = v345 + v349;
      h0[i] = a1[i];
      h1[i] = v278;
      h2[i] = v289;
      h3[i] = v317;
      h4[i] = v350;
  }
}

/* coefficients a[0..5][0..n) and minors h[0..4][0..n) of n points; in[0..13][0..n) the parameters */
void yaw_lateral_kernel_hurwitz(long n, const double *const *in, double *const *a, double *const *h)
{
  for (long s = 0; s < n; s += SHIMMY_KB) {
    const long m = n - s < SHIMMY_KB ? n - s : SHIMMY_KB;
    coefficients_block(m, in[0] + s, in[1] + s, in[2] + s, in[3] + s, in[4] + s, in[5] + s, in[6] + s, in[7] + s, in[8] + s, in[9] + s, in[10] + s, in[11] + s, in[12] + s, in[13] + s, a[0] + s, a[1] + s, a[2] + s, a[3] + s, a[4] + s, a[5] + s);
    minors_block(m, a[0] + s, a[1] + s, a[2] + s, a[3] + s, a[4] + s, a[5] + s, h[0] + s, h[1] + s, h[2] + s, h[3] + s, h[4] + s);
  }
}

/* the plan: deps[k * 14 + j] = 1 where block-1 value k (k < 6) reads parameter j; row 6: the parameters
   the minors read directly; then the operations of each value's own loop and of the fused coefficients' loop
   (7 numbers: the plan's cost model).  deps NULL: nothing written.  Returns the number of block-1
   values, 6. */
long yaw_lateral_kernel_plan(long *deps)
{
  static const long table[112] = {0, 1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 1, 1, 1, 0, 0, 1, 1, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0, 1, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 21, 75, 99, 62, 15, 262, 0, 0, 0, 0, 0, 0, 0};
  if (deps) for (long i = 0; i < 112; ++i) deps[i] = table[i];
  return 6;
}

static long verdict_block(long m, const double *restrict a0, const double *restrict a1, const double *restrict a2, const double *restrict a3, const double *restrict a4, const double *restrict a5, const double *restrict h0, const double *restrict h1, const double *restrict h2, const double *restrict h3, const double *restrict h4, unsigned char *restrict out)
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
      ok &= (long)(h3[i] > 0.);
      z = fabs(h3[i]); slow |= (long)!(z >= 1e-250) | (long)(z > DBL_MAX);
      ok &= (long)(h4[i] * sg > 0.);
      z = fabs(h4[i]); slow |= (long)!(z >= 1e-250) | (long)(z > DBL_MAX);
      const long finite = (long)(fabs(a0[i]) <= DBL_MAX) & (long)(fabs(a1[i]) <= DBL_MAX) & (long)(fabs(a2[i]) <= DBL_MAX) & (long)(fabs(a3[i]) <= DBL_MAX) & (long)(fabs(a4[i]) <= DBL_MAX) & (long)(fabs(a5[i]) <= DBL_MAX);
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
  const double *restrict x9 = xp[9];
  const double *restrict x10 = xp[10];
  const double *restrict x11 = xp[11];
  const double *restrict x12 = xp[12];
  const double *restrict x13 = xp[13];
  for (long i = 0; i < m; ++i) {
      const double v2 = x9[i] * x1[i];
      const double v4 = x13[i] * x1[i];
      const double v6 = x4[i] * x9[i];
      const double v7 = v4 + v6;
      const double v9 = x5[i] * x9[i];
      const double v10 = v9 * x1[i];
      const double v11 = v7 + v10;
      const double v12 = x13[i] * x9[i];
      const double v13 = v12 * x1[i];
      const double v15 = x12[i] * x12[i];
      const double v16 = v13 * v15;
      const double v17 = v11 + v16;
      const double v19 = x6[i] * x9[i];
      const double v20 = v19 * x1[i];
      const double v21 = v20 / x4[i];
      const double v22 = v17 + v21;
      const double v24 = x10[i] * x12[i];
      const double v25 = v24 * x4[i];
      const double v26 = v25 * x1[i];
      const double v27 = x9[i] * x9[i];
      const double v28 = v26 * v27;
      const double v29 = v22 + v28;
      const double v31 = x11[i] * x11[i];
      const double v33 = x8[i] * x1[i];
      const double v34 = v31 + v33;
      const double v35 = x13[i] * x4[i];
      const double v36 = v34 + v35;
      const double v37 = x6[i] * x9[i];
      const double v38 = v36 + v37;
      const double v40 = x3[i] * x3[i];
      const double v41 = x9[i] * v40;
      const double v42 = v38 + v41;
      const double v44 = x7[i] * x9[i];
      const double v45 = v44 * x1[i];
      const double v46 = v42 + v45;
      const double v48 = x3[i] * x2[i];
      const double v49 = v48 * x9[i];
      const double v50 = v46 + v49;
      const double v52 = x12[i] * x0[i];
      const double v53 = v52 * x9[i];
      const double v54 = v50 + v53;
      const double v55 = x11[i] * x9[i];
      const double v56 = v55 * v15;
      const double v57 = v54 + v56;
      const double v58 = x5[i] * x13[i];
      const double v59 = v58 * x1[i];
      const double v60 = v57 + v59;
      const double v61 = x5[i] * x4[i];
      const double v62 = v61 * x9[i];
      const double v63 = v60 + v62;
      const double v64 = x3[i] * x12[i];
      const double v65 = v64 * x9[i];
      const double v66 = v63 - v65;
      const double v67 = x3[i] * x0[i];
      const double v68 = v67 * x9[i];
      const double v69 = v66 - v68;
      const double v70 = x2[i] * x0[i];
      const double v71 = v70 * x9[i];
      const double v72 = v69 - v71;
      const double v73 = x10[i] * x12[i];
      const double v74 = x4[i] * x4[i];
      const double v75 = v73 * v74;
      const double v76 = v75 * v27;
      const double v77 = v72 + v76;
      const double v78 = x8[i] * x9[i];
      const double v79 = v78 * x1[i];
      const double v80 = v79 * v15;
      const double v81 = v77 + v80;
      const double v82 = x13[i] * x6[i];
      const double v83 = v82 * x1[i];
      const double v84 = v83 / x4[i];
      const double v85 = v81 + v84;
      const double v86 = x13[i] * x4[i];
      const double v87 = v86 * x9[i];
      const double v88 = v87 * v15;
      const double v89 = v85 + v88;
      const double v90 = x10[i] * x10[i];
      const double v91 = x1[i] * v90;
      const double v92 = v91 * v74;
      const double v93 = v92 * v27;
      const double v94 = v89 + v93;
      const double v95 = x3[i] * x12[i];
      const double v96 = v95 * x11[i];
      const double v97 = v96 * x9[i];
      const double v98 = v94 - v97;
      const double v99 = x12[i] * x2[i];
      const double v100 = v99 * x11[i];
      const double v101 = v100 * x9[i];
      const double v102 = v98 - v101;
      const double v103 = x10[i] * x12[i];
      const double v104 = v103 * x13[i];
      const double v105 = v104 * x4[i];
      const double v106 = v105 * x9[i];
      const double v107 = v106 * x1[i];
      const double v108 = v102 + v107;
      const double v109 = x8[i] * x4[i];
      const double v110 = x5[i] * v31;
      const double v111 = v109 + v110;
      const double v112 = x13[i] * x6[i];
      const double v113 = v111 + v112;
      const double v114 = x13[i] * v40;
      const double v115 = v113 + v114;
      const double v116 = x7[i] * x13[i];
      const double v117 = v116 * x1[i];
      const double v118 = v115 + v117;
      const double v119 = x7[i] * x4[i];
      const double v120 = v119 * x9[i];
      const double v121 = v118 + v120;
      const double v122 = x8[i] * x5[i];
      const double v123 = v122 * x1[i];
      const double v124 = v121 + v123;
      const double v125 = x3[i] * x2[i];
      const double v126 = v125 * x13[i];
      const double v127 = v124 + v126;
      const double v128 = x3[i] * x4[i];
      const double v129 = v128 * x9[i];
      const double v130 = v127 + v129;
      const double v131 = x12[i] * x0[i];
      const double v132 = v131 * x13[i];
      const double v133 = v130 + v132;
      const double v134 = x2[i] * x4[i];
      const double v135 = v134 * x9[i];
      const double v136 = v133 + v135;
      const double v137 = x5[i] * x13[i];
      const double v138 = v137 * x4[i];
      const double v139 = v136 + v138;
      const double v140 = x6[i] * v31;
      const double v141 = v140 / x4[i];
      const double v142 = v139 + v141;
      const double v143 = x4[i] * x4[i];
      const double v144 = x4[i] * v143;
      const double v145 = v90 * v144;
      const double v146 = v145 * v27;
      const double v147 = v142 + v146;
      const double v148 = x3[i] * x12[i];
      const double v149 = v148 * x13[i];
      const double v150 = v147 - v149;
      const double v151 = x3[i] * x0[i];
      const double v152 = v151 * x13[i];
      const double v153 = v150 - v152;
      const double v154 = x12[i] * x4[i];
      const double v155 = v154 * x9[i];
      const double v156 = v153 - v155;
      const double v157 = x2[i] * x0[i];
      const double v158 = v157 * x13[i];
      const double v159 = v156 - v158;
      const double v160 = x8[i] * x6[i];
      const double v161 = v160 * x1[i];
      const double v162 = v161 / x4[i];
      const double v163 = v159 + v162;
      const double v164 = x8[i] * x4[i];
      const double v165 = v164 * x9[i];
      const double v166 = v165 * v15;
      const double v167 = v163 + v166;
      const double v168 = x3[i] * x12[i];
      const double v169 = v168 * x11[i];
      const double v170 = v169 * x13[i];
      const double v171 = v167 + v170;
      const double v172 = x12[i] * x11[i];
      const double v173 = v172 * x0[i];
      const double v174 = v173 * x13[i];
      const double v175 = v171 - v174;
      const double v176 = x10[i] * x12[i];
      const double v177 = v176 * x11[i];
      const double v178 = v177 * x4[i];
      const double v179 = v178 * x9[i];
      const double v180 = v175 + v179;
      const double v181 = x10[i] * x12[i];
      const double v182 = v181 * x13[i];
      const double v183 = v182 * x9[i];
      const double v184 = v183 * v74;
      const double v185 = v180 + v184;
      const double v186 = x10[i] * x2[i];
      const double v187 = v186 * x11[i];
      const double v188 = v187 * x4[i];
      const double v189 = v188 * x9[i];
      const double v190 = v185 - v189;
      const double v191 = x10[i] * x11[i];
      const double v192 = v191 * x0[i];
      const double v193 = v192 * x4[i];
      const double v194 = v193 * x9[i];
      const double v195 = v190 - v194;
      const double v196 = x10[i] * x8[i];
      const double v197 = v196 * x12[i];
      const double v198 = v197 * x4[i];
      const double v199 = v198 * x9[i];
      const double v200 = v199 * x1[i];
      const double v201 = v195 + v200;
      const double v202 = x7[i] * v31;
      const double v203 = x8[i] * x6[i];
      const double v204 = v202 + v203;
      const double v205 = x8[i] * v40;
      const double v206 = v204 + v205;
      const double v207 = x7[i] * x8[i];
      const double v208 = v207 * x1[i];
      const double v209 = v206 + v208;
      const double v210 = x7[i] * x13[i];
      const double v211 = v210 * x4[i];
      const double v212 = v209 + v211;
      const double v213 = x8[i] * x3[i];
      const double v214 = v213 * x2[i];
      const double v215 = v212 + v214;
      const double v216 = x8[i] * x12[i];
      const double v217 = v216 * x0[i];
      const double v218 = v215 + v217;
      const double v219 = x8[i] * x5[i];
      const double v220 = v219 * x4[i];
      const double v221 = v218 + v220;
      const double v222 = x3[i] * x13[i];
      const double v223 = v222 * x4[i];
      const double v224 = v221 + v223;
      const double v225 = x2[i] * x13[i];
      const double v226 = v225 * x4[i];
      const double v227 = v224 + v226;
      const double v228 = x8[i] * x3[i];
      const double v229 = v228 * x12[i];
      const double v230 = v227 - v229;
      const double v231 = x8[i] * x3[i];
      const double v232 = v231 * x0[i];
      const double v233 = v230 - v232;
      const double v234 = x8[i] * x2[i];
      const double v235 = v234 * x0[i];
      const double v236 = v233 - v235;
      const double v237 = x12[i] * x13[i];
      const double v238 = v237 * x4[i];
      const double v239 = v236 - v238;
      const double v240 = x10[i] * x11[i];
      const double v241 = v240 * x9[i];
      const double v242 = v241 * v74;
      const double v243 = v239 + v242;
      const double v244 = x8[i] * x3[i];
      const double v245 = v244 * x12[i];
      const double v246 = v245 * x11[i];
      const double v247 = v243 + v246;
      const double v248 = x12[i] * x11[i];
      const double v249 = v248 * x13[i];
      const double v250 = v249 * x4[i];
      const double v251 = v247 + v250;
      const double v252 = x8[i] * x12[i];
      const double v253 = v252 * x11[i];
      const double v254 = v253 * x0[i];
      const double v255 = v251 - v254;
      const double v256 = x10[i] * x8[i];
      const double v257 = v256 * x12[i];
      const double v258 = v257 * x9[i];
      const double v259 = v258 * v74;
      const double v260 = v255 + v259;
      const double v261 = x7[i] * x8[i];
      const double v262 = v261 * x4[i];
      const double v263 = x8[i] * x3[i];
      const double v264 = v263 * x4[i];
      const double v265 = v262 + v264;
      const double v266 = x8[i] * x2[i];
      const double v267 = v266 * x4[i];
      const double v268 = v265 + v267;
      const double v269 = x8[i] * x12[i];
      const double v270 = v269 * x4[i];
      const double v271 = v268 - v270;
      const double v272 = x8[i] * x12[i];
      const double v273 = v272 * x11[i];
      const double v274 = v273 * x4[i];
      const double v275 = v271 + v274;
      const double v276 = v29 * v108;
      const double v277 = v2 * v201;
      const double v278 = v276 - v277;
      const double v279 = v2 * v29;
      const double v280 = v279 * v275;
      const double v281 = v201 * v201;
      const double v282 = v2 * v281;
      const double v283 = v29 * v29;
      const double v284 = v260 * v283;
      const double v285 = v282 + v284;
      const double v286 = v280 - v285;
      const double v287 = v29 * v108;
      const double v288 = v287 * v201;
      const double v289 = v286 + v288;
      const double v290 = v2 * v108;
      const double v291 = v290 * v201;
      const double v292 = v291 * v275;
      const double v293 = v2 * v2;
      const double v294 = v275 * v275;
      const double v295 = v293 * v294;
      const double v296 = v29 * v29;
      const double v297 = v260 * v260;
      const double v298 = v296 * v297;
      const double v299 = v295 + v298;
      const double v300 = v2 * v260;
      const double v301 = v201 * v201;
      const double v302 = v300 * v301;
      const double v303 = v299 + v302;
      const double v304 = v29 * v275;
      const double v305 = v108 * v108;
      const double v306 = v304 * v305;
      const double v307 = v303 + v306;
      const double v308 = v292 - v307;
      const double v309 = v29 * v108;
      const double v310 = v309 * v201;
      const double v311 = v310 * v260;
      const double v312 = v308 + v311;
      const double v313 = v2 + v2;
      const double v314 = v313 * v29;
      const double v315 = v314 * v260;
      const double v316 = v315 * v275;
      const double v317 = v312 + v316;
      const double v318 = v2 * v108;
      const double v319 = v318 * v201;
      const double v320 = v275 * v275;
      const double v321 = v319 * v320;
      const double v322 = v2 * v2;
      const double v323 = v275 * v275;
      const double v324 = v275 * v323;
      const double v325 = v322 * v324;
      const double v326 = v108 * v108;
      const double v327 = v29 * v326;
      const double v328 = v327 * v320;
      const double v329 = v325 + v328;
      const double v330 = v29 * v29;
      const double v331 = v275 * v330;
      const double v332 = v260 * v260;
      const double v333 = v331 * v332;
      const double v334 = v329 + v333;
      const double v335 = v321 - v334;
      const double v336 = v2 * v260;
      const double v337 = v336 * v275;
      const double v338 = v201 * v201;
      const double v339 = v337 * v338;
      const double v340 = v335 - v339;
      const double v341 = v2 + v2;
      const double v342 = v341 * v29;
      const double v343 = v342 * v260;
      const double v344 = v343 * v320;
      const double v345 = v340 + v344;
      const double v346 = v29 * v108;
      const double v347 = v346 * v201;
      const double v348 = v347 * v260;
      const double v349 = v348 * v275;
      const double v350 = v345 + v349;
      const long pos = v2 > 0., neg = v2 < 0.;
      const double sg = (double)(pos - neg);
      long ok = pos | neg, slow = 0;
      double z;
      ok &= (long)(v29 * sg > 0.);
      z = fabs(v29); slow |= (long)!(z >= 1e-250) | (long)(z > DBL_MAX);
      ok &= (long)(v278 > 0.);
      z = fabs(v278); slow |= (long)!(z >= 1e-250) | (long)(z > DBL_MAX);
      ok &= (long)(v289 * sg > 0.);
      z = fabs(v289); slow |= (long)!(z >= 1e-250) | (long)(z > DBL_MAX);
      ok &= (long)(v317 > 0.);
      z = fabs(v317); slow |= (long)!(z >= 1e-250) | (long)(z > DBL_MAX);
      ok &= (long)(v350 * sg > 0.);
      z = fabs(v350); slow |= (long)!(z >= 1e-250) | (long)(z > DBL_MAX);
      const long finite = (long)(fabs(v2) <= DBL_MAX) & (long)(fabs(v29) <= DBL_MAX) & (long)(fabs(v108) <= DBL_MAX) & (long)(fabs(v201) <= DBL_MAX) & (long)(fabs(v260) <= DBL_MAX) & (long)(fabs(v275) <= DBL_MAX);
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
  const double *restrict x9 = xp[9];
  const double *restrict x10 = xp[10];
  const double *restrict x11 = xp[11];
  const double *restrict x12 = xp[12];
  const double *restrict x13 = xp[13];
  for (long i = 0; i < m; ++i) {
      const double v2 = x9[i] * x1[i];
      const double v4 = x13[i] * x1[i];
      const double v6 = x4[i] * x9[i];
      const double v7 = v4 + v6;
      const double v9 = x5[i] * x9[i];
      const double v10 = v9 * x1[i];
      const double v11 = v7 + v10;
      const double v12 = x13[i] * x9[i];
      const double v13 = v12 * x1[i];
      const double v15 = x12[i] * x12[i];
      const double v16 = v13 * v15;
      const double v17 = v11 + v16;
      const double v19 = x6[i] * x9[i];
      const double v20 = v19 * x1[i];
      const double v21 = v20 / x4[i];
      const double v22 = v17 + v21;
      const double v24 = x10[i] * x12[i];
      const double v25 = v24 * x4[i];
      const double v26 = v25 * x1[i];
      const double v27 = x9[i] * x9[i];
      const double v28 = v26 * v27;
      const double v29 = v22 + v28;
      const double v31 = x11[i] * x11[i];
      const double v33 = x8[i] * x1[i];
      const double v34 = v31 + v33;
      const double v35 = x13[i] * x4[i];
      const double v36 = v34 + v35;
      const double v37 = x6[i] * x9[i];
      const double v38 = v36 + v37;
      const double v40 = x3[i] * x3[i];
      const double v41 = x9[i] * v40;
      const double v42 = v38 + v41;
      const double v44 = x7[i] * x9[i];
      const double v45 = v44 * x1[i];
      const double v46 = v42 + v45;
      const double v48 = x3[i] * x2[i];
      const double v49 = v48 * x9[i];
      const double v50 = v46 + v49;
      const double v52 = x12[i] * x0[i];
      const double v53 = v52 * x9[i];
      const double v54 = v50 + v53;
      const double v55 = x11[i] * x9[i];
      const double v56 = v55 * v15;
      const double v57 = v54 + v56;
      const double v58 = x5[i] * x13[i];
      const double v59 = v58 * x1[i];
      const double v60 = v57 + v59;
      const double v61 = x5[i] * x4[i];
      const double v62 = v61 * x9[i];
      const double v63 = v60 + v62;
      const double v64 = x3[i] * x12[i];
      const double v65 = v64 * x9[i];
      const double v66 = v63 - v65;
      const double v67 = x3[i] * x0[i];
      const double v68 = v67 * x9[i];
      const double v69 = v66 - v68;
      const double v70 = x2[i] * x0[i];
      const double v71 = v70 * x9[i];
      const double v72 = v69 - v71;
      const double v73 = x10[i] * x12[i];
      const double v74 = x4[i] * x4[i];
      const double v75 = v73 * v74;
      const double v76 = v75 * v27;
      const double v77 = v72 + v76;
      const double v78 = x8[i] * x9[i];
      const double v79 = v78 * x1[i];
      const double v80 = v79 * v15;
      const double v81 = v77 + v80;
      const double v82 = x13[i] * x6[i];
      const double v83 = v82 * x1[i];
      const double v84 = v83 / x4[i];
      const double v85 = v81 + v84;
      const double v86 = x13[i] * x4[i];
      const double v87 = v86 * x9[i];
      const double v88 = v87 * v15;
      const double v89 = v85 + v88;
      const double v90 = x10[i] * x10[i];
      const double v91 = x1[i] * v90;
      const double v92 = v91 * v74;
      const double v93 = v92 * v27;
      const double v94 = v89 + v93;
      const double v95 = x3[i] * x12[i];
      const double v96 = v95 * x11[i];
      const double v97 = v96 * x9[i];
      const double v98 = v94 - v97;
      const double v99 = x12[i] * x2[i];
      const double v100 = v99 * x11[i];
      const double v101 = v100 * x9[i];
      const double v102 = v98 - v101;
      const double v103 = x10[i] * x12[i];
      const double v104 = v103 * x13[i];
      const double v105 = v104 * x4[i];
      const double v106 = v105 * x9[i];
      const double v107 = v106 * x1[i];
      const double v108 = v102 + v107;
      const double v109 = x8[i] * x4[i];
      const double v110 = x5[i] * v31;
      const double v111 = v109 + v110;
      const double v112 = x13[i] * x6[i];
      const double v113 = v111 + v112;
      const double v114 = x13[i] * v40;
      const double v115 = v113 + v114;
      const double v116 = x7[i] * x13[i];
      const double v117 = v116 * x1[i];
      const double v118 = v115 + v117;
      const double v119 = x7[i] * x4[i];
      const double v120 = v119 * x9[i];
      const double v121 = v118 + v120;
      const double v122 = x8[i] * x5[i];
      const double v123 = v122 * x1[i];
      const double v124 = v121 + v123;
      const double v125 = x3[i] * x2[i];
      const double v126 = v125 * x13[i];
      const double v127 = v124 + v126;
      const double v128 = x3[i] * x4[i];
      const double v129 = v128 * x9[i];
      const double v130 = v127 + v129;
      const double v131 = x12[i] * x0[i];
      const double v132 = v131 * x13[i];
      const double v133 = v130 + v132;
      const double v134 = x2[i] * x4[i];
      const double v135 = v134 * x9[i];
      const double v136 = v133 + v135;
      const double v137 = x5[i] * x13[i];
      const double v138 = v137 * x4[i];
      const double v139 = v136 + v138;
      const double v140 = x6[i] * v31;
      const double v141 = v140 / x4[i];
      const double v142 = v139 + v141;
      const double v143 = x4[i] * x4[i];
      const double v144 = x4[i] * v143;
      const double v145 = v90 * v144;
      const double v146 = v145 * v27;
      const double v147 = v142 + v146;
      const double v148 = x3[i] * x12[i];
      const double v149 = v148 * x13[i];
      const double v150 = v147 - v149;
      const double v151 = x3[i] * x0[i];
      const double v152 = v151 * x13[i];
      const double v153 = v150 - v152;
      const double v154 = x12[i] * x4[i];
      const double v155 = v154 * x9[i];
      const double v156 = v153 - v155;
      const double v157 = x2[i] * x0[i];
      const double v158 = v157 * x13[i];
      const double v159 = v156 - v158;
      const double v160 = x8[i] * x6[i];
      const double v161 = v160 * x1[i];
      const double v162 = v161 / x4[i];
      const double v163 = v159 + v162;
      const double v164 = x8[i] * x4[i];
      const double v165 = v164 * x9[i];
      const double v166 = v165 * v15;
      const double v167 = v163 + v166;
      const double v168 = x3[i] * x12[i];
      const double v169 = v168 * x11[i];
      const double v170 = v169 * x13[i];
      const double v171 = v167 + v170;
      const double v172 = x12[i] * x11[i];
      const double v173 = v172 * x0[i];
      const double v174 = v173 * x13[i];
      const double v175 = v171 - v174;
      const double v176 = x10[i] * x12[i];
      const double v177 = v176 * x11[i];
      const double v178 = v177 * x4[i];
      const double v179 = v178 * x9[i];
      const double v180 = v175 + v179;
      const double v181 = x10[i] * x12[i];
      const double v182 = v181 * x13[i];
      const double v183 = v182 * x9[i];
      const double v184 = v183 * v74;
      const double v185 = v180 + v184;
      const double v186 = x10[i] * x2[i];
      const double v187 = v186 * x11[i];
      const double v188 = v187 * x4[i];
      const double v189 = v188 * x9[i];
      const double v190 = v185 - v189;
      const double v191 = x10[i] * x11[i];
      const double v192 = v191 * x0[i];
      const double v193 = v192 * x4[i];
      const double v194 = v193 * x9[i];
      const double v195 = v190 - v194;
      const double v196 = x10[i] * x8[i];
      const double v197 = v196 * x12[i];
      const double v198 = v197 * x4[i];
      const double v199 = v198 * x9[i];
      const double v200 = v199 * x1[i];
      const double v201 = v195 + v200;
      const double v202 = x7[i] * v31;
      const double v203 = x8[i] * x6[i];
      const double v204 = v202 + v203;
      const double v205 = x8[i] * v40;
      const double v206 = v204 + v205;
      const double v207 = x7[i] * x8[i];
      const double v208 = v207 * x1[i];
      const double v209 = v206 + v208;
      const double v210 = x7[i] * x13[i];
      const double v211 = v210 * x4[i];
      const double v212 = v209 + v211;
      const double v213 = x8[i] * x3[i];
      const double v214 = v213 * x2[i];
      const double v215 = v212 + v214;
      const double v216 = x8[i] * x12[i];
      const double v217 = v216 * x0[i];
      const double v218 = v215 + v217;
      const double v219 = x8[i] * x5[i];
      const double v220 = v219 * x4[i];
      const double v221 = v218 + v220;
      const double v222 = x3[i] * x13[i];
      const double v223 = v222 * x4[i];
      const double v224 = v221 + v223;
      const double v225 = x2[i] * x13[i];
      const double v226 = v225 * x4[i];
      const double v227 = v224 + v226;
      const double v228 = x8[i] * x3[i];
      const double v229 = v228 * x12[i];
      const double v230 = v227 - v229;
      const double v231 = x8[i] * x3[i];
      const double v232 = v231 * x0[i];
      const double v233 = v230 - v232;
      const double v234 = x8[i] * x2[i];
      const double v235 = v234 * x0[i];
      const double v236 = v233 - v235;
      const double v237 = x12[i] * x13[i];
      const double v238 = v237 * x4[i];
      const double v239 = v236 - v238;
      const double v240 = x10[i] * x11[i];
      const double v241 = v240 * x9[i];
      const double v242 = v241 * v74;
      const double v243 = v239 + v242;
      const double v244 = x8[i] * x3[i];
      const double v245 = v244 * x12[i];
      const double v246 = v245 * x11[i];
      const double v247 = v243 + v246;
      const double v248 = x12[i] * x11[i];
      const double v249 = v248 * x13[i];
      const double v250 = v249 * x4[i];
      const double v251 = v247 + v250;
      const double v252 = x8[i] * x12[i];
      const double v253 = v252 * x11[i];
      const double v254 = v253 * x0[i];
      const double v255 = v251 - v254;
      const double v256 = x10[i] * x8[i];
      const double v257 = v256 * x12[i];
      const double v258 = v257 * x9[i];
      const double v259 = v258 * v74;
      const double v260 = v255 + v259;
      const double v261 = x7[i] * x8[i];
      const double v262 = v261 * x4[i];
      const double v263 = x8[i] * x3[i];
      const double v264 = v263 * x4[i];
      const double v265 = v262 + v264;
      const double v266 = x8[i] * x2[i];
      const double v267 = v266 * x4[i];
      const double v268 = v265 + v267;
      const double v269 = x8[i] * x12[i];
      const double v270 = v269 * x4[i];
      const double v271 = v268 - v270;
      const double v272 = x8[i] * x12[i];
      const double v273 = v272 * x11[i];
      const double v274 = v273 * x4[i];
      const double v275 = v271 + v274;
      long flag = 0, changes = 0;
      flag |= (long)!((fabs(v2) <= DBL_MAX) & (fabs(v29) <= DBL_MAX) & (fabs(v108) <= DBL_MAX) & (fabs(v201) <= DBL_MAX) & (fabs(v260) <= DBL_MAX) & (fabs(v275) <= DBL_MAX));
      flag |= (long)!((fabs(v2) >= 1e-280) & (fabs(v2) <= 1e280));
      flag |= (long)!((fabs(v29) >= 1e-280) & (fabs(v29) <= 1e280));
      const double p2_0 = v29 * v108;
      const double q2_0 = v2 * v201;
      const double n2_0 = p2_0 - q2_0;
      const double r2_0 = n2_0 / v29;
      const double e2_0 = (u * ((fabs(p2_0) + fabs(q2_0)) + fabs(n2_0))) / fabs(v29) + u * fabs(r2_0);
      flag |= (long)!(e2_0 <= 1e-3 * fabs(r2_0)) | (long)!(fabs(n2_0) > 1e-8 * (fabs(p2_0) + fabs(q2_0))) | (long)!((fabs(r2_0) >= 1e-280) & (fabs(r2_0) <= 1e280));
      const double p2_1 = v29 * v260;
      const double q2_1 = v2 * v275;
      const double n2_1 = p2_1 - q2_1;
      const double r2_1 = n2_1 / v29;
      const double e2_1 = (u * ((fabs(p2_1) + fabs(q2_1)) + fabs(n2_1))) / fabs(v29) + u * fabs(r2_1);
      const double p3_0 = r2_0 * v201;
      const double q3_0 = v29 * r2_1;
      const double n3_0 = p3_0 - q3_0;
      const double r3_0 = n3_0 / r2_0;
      const double e3_0 = (fabs(v201) * e2_0 + fabs(v29) * e2_1 + u * ((fabs(p3_0) + fabs(q3_0)) + fabs(n3_0)) + fabs(r3_0) * e2_0) / fabs(r2_0) + u * fabs(r3_0);
      flag |= (long)!(e3_0 <= 1e-3 * fabs(r3_0)) | (long)!(fabs(n3_0) > 1e-8 * (fabs(p3_0) + fabs(q3_0))) | (long)!((fabs(r3_0) >= 1e-280) & (fabs(r3_0) <= 1e280));
      const double p3_1 = r2_0 * v275;
      const double n3_1 = p3_1;
      const double r3_1 = n3_1 / r2_0;
      const double e3_1 = (fabs(v275) * e2_0 + u * fabs(n3_1) + fabs(r3_1) * e2_0) / fabs(r2_0) + u * fabs(r3_1);
      const double p4_0 = r3_0 * r2_1;
      const double q4_0 = r2_0 * r3_1;
      const double n4_0 = p4_0 - q4_0;
      const double r4_0 = n4_0 / r3_0;
      const double e4_0 = (fabs(r2_1) * e3_0 + fabs(r3_0) * e2_1 + fabs(r3_1) * e2_0 + fabs(r2_0) * e3_1 + u * ((fabs(p4_0) + fabs(q4_0)) + fabs(n4_0)) + fabs(r4_0) * e3_0) / fabs(r3_0) + u * fabs(r4_0);
      flag |= (long)!(e4_0 <= 1e-3 * fabs(r4_0)) | (long)!(fabs(n4_0) > 1e-8 * (fabs(p4_0) + fabs(q4_0))) | (long)!((fabs(r4_0) >= 1e-280) & (fabs(r4_0) <= 1e280));
      const double p5_0 = r4_0 * r3_1;
      const double n5_0 = p5_0;
      const double r5_0 = n5_0 / r4_0;
      const double e5_0 = (fabs(r3_1) * e4_0 + fabs(r4_0) * e3_1 + u * fabs(n5_0) + fabs(r5_0) * e4_0) / fabs(r4_0) + u * fabs(r5_0);
      flag |= (long)!(e5_0 <= 1e-3 * fabs(r5_0)) | (long)!(fabs(n5_0) > 1e-8 * fabs(p5_0)) | (long)!((fabs(r5_0) >= 1e-280) & (fabs(r5_0) <= 1e280));
      changes += (long)(v2 < 0.) ^ (long)(v29 < 0.);
      changes += (long)(v29 < 0.) ^ (long)(r2_0 < 0.);
      changes += (long)(r2_0 < 0.) ^ (long)(r3_0 < 0.);
      changes += (long)(r3_0 < 0.) ^ (long)(r4_0 < 0.);
      changes += (long)(r4_0 < 0.) ^ (long)(r5_0 < 0.);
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
static long routh_block(long m, const double *restrict a0, const double *restrict a1, const double *restrict a2, const double *restrict a3, const double *restrict a4, const double *restrict a5, unsigned char *restrict out)
{
  const double u = DBL_EPSILON;
  long flagged = 0, res[SHIMMY_KB];
  for (long i = 0; i < m; ++i) {
      long flag = 0, changes = 0;
      flag |= (long)!((fabs(a0[i]) <= DBL_MAX) & (fabs(a1[i]) <= DBL_MAX) & (fabs(a2[i]) <= DBL_MAX) & (fabs(a3[i]) <= DBL_MAX) & (fabs(a4[i]) <= DBL_MAX) & (fabs(a5[i]) <= DBL_MAX));
      flag |= (long)!((fabs(a0[i]) >= 1e-280) & (fabs(a0[i]) <= 1e280));
      flag |= (long)!((fabs(a1[i]) >= 1e-280) & (fabs(a1[i]) <= 1e280));
      const double p2_0 = a1[i] * a2[i];
      const double q2_0 = a0[i] * a3[i];
      const double n2_0 = p2_0 - q2_0;
      const double r2_0 = n2_0 / a1[i];
      const double e2_0 = (u * ((fabs(p2_0) + fabs(q2_0)) + fabs(n2_0))) / fabs(a1[i]) + u * fabs(r2_0);
      flag |= (long)!(e2_0 <= 1e-3 * fabs(r2_0)) | (long)!(fabs(n2_0) > 1e-8 * (fabs(p2_0) + fabs(q2_0))) | (long)!((fabs(r2_0) >= 1e-280) & (fabs(r2_0) <= 1e280));
      const double p2_1 = a1[i] * a4[i];
      const double q2_1 = a0[i] * a5[i];
      const double n2_1 = p2_1 - q2_1;
      const double r2_1 = n2_1 / a1[i];
      const double e2_1 = (u * ((fabs(p2_1) + fabs(q2_1)) + fabs(n2_1))) / fabs(a1[i]) + u * fabs(r2_1);
      const double p3_0 = r2_0 * a3[i];
      const double q3_0 = a1[i] * r2_1;
      const double n3_0 = p3_0 - q3_0;
      const double r3_0 = n3_0 / r2_0;
      const double e3_0 = (fabs(a3[i]) * e2_0 + fabs(a1[i]) * e2_1 + u * ((fabs(p3_0) + fabs(q3_0)) + fabs(n3_0)) + fabs(r3_0) * e2_0) / fabs(r2_0) + u * fabs(r3_0);
      flag |= (long)!(e3_0 <= 1e-3 * fabs(r3_0)) | (long)!(fabs(n3_0) > 1e-8 * (fabs(p3_0) + fabs(q3_0))) | (long)!((fabs(r3_0) >= 1e-280) & (fabs(r3_0) <= 1e280));
      const double p3_1 = r2_0 * a5[i];
      const double n3_1 = p3_1;
      const double r3_1 = n3_1 / r2_0;
      const double e3_1 = (fabs(a5[i]) * e2_0 + u * fabs(n3_1) + fabs(r3_1) * e2_0) / fabs(r2_0) + u * fabs(r3_1);
      const double p4_0 = r3_0 * r2_1;
      const double q4_0 = r2_0 * r3_1;
      const double n4_0 = p4_0 - q4_0;
      const double r4_0 = n4_0 / r3_0;
      const double e4_0 = (fabs(r2_1) * e3_0 + fabs(r3_0) * e2_1 + fabs(r3_1) * e2_0 + fabs(r2_0) * e3_1 + u * ((fabs(p4_0) + fabs(q4_0)) + fabs(n4_0)) + fabs(r4_0) * e3_0) / fabs(r3_0) + u * fabs(r4_0);
      flag |= (long)!(e4_0 <= 1e-3 * fabs(r4_0)) | (long)!(fabs(n4_0) > 1e-8 * (fabs(p4_0) + fabs(q4_0))) | (long)!((fabs(r4_0) >= 1e-280) & (fabs(r4_0) <= 1e280));
      const double p5_0 = r4_0 * r3_1;
      const double n5_0 = p5_0;
      const double r5_0 = n5_0 / r4_0;
      const double e5_0 = (fabs(r3_1) * e4_0 + fabs(r4_0) * e3_1 + u * fabs(n5_0) + fabs(r5_0) * e4_0) / fabs(r4_0) + u * fabs(r5_0);
      flag |= (long)!(e5_0 <= 1e-3 * fabs(r5_0)) | (long)!(fabs(n5_0) > 1e-8 * fabs(p5_0)) | (long)!((fabs(r5_0) >= 1e-280) & (fabs(r5_0) <= 1e280));
      changes += (long)(a0[i] < 0.) ^ (long)(a1[i] < 0.);
      changes += (long)(a1[i] < 0.) ^ (long)(r2_0 < 0.);
      changes += (long)(r2_0 < 0.) ^ (long)(r3_0 < 0.);
      changes += (long)(r3_0 < 0.) ^ (long)(r4_0 < 0.);
      changes += (long)(r4_0 < 0.) ^ (long)(r5_0 < 0.);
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
   shape[0..ndim).  Sources c < 14 are the parameters, c = 14 + k the block-1 value k; source c at the
   multi-index idx is base[c][sum_d idx[d] stride[c][d]] (strides in elements, 0 along a broadcast axis;
   stride[c] = strides + c * ndim).  The sources a block needs are gathered into local columns run by run
   along the last axis (read in place where a block is one contiguous run), so nothing of grid size is ever
   allocated and one call covers a whole task (no per-block call from Python).

   mode 0: the strict Hurwitz verdict of Model.is_stable into out (1 stable, 0 not stable, 2 slow path);
   mode 1: Routh's count of right-half-plane roots into out (255: decide by the eigenvalues);
   in both, value k is read from source 14 + k where pre[k] (the plan precomputed it on its own shape), else
   computed from the parameters; returns the number of 2s (255s).
   mode 2: the values k with pre[k] into vals[k][start..start+n) (contiguous, of the grid's size); returns 0.
   dom[j] (0 unchecked, 1 finite, 2 finite and > 0, 3 finite and >= 0) is checked on every parameter read
   (fused validation): the first flat index that breaks it goes to *bad and the call returns -2.  Returns -1
   for a bad argument. */
long yaw_lateral_kernel_strided(long mode, long start, long n, long ndim, const long *shape, const double *const *base,
                   const long *strides, const long *pre, const long *dom, unsigned char *out,
                   double *const *vals, long *bad)
{
  double x[SHIMMY_P + SHIMMY_K][SHIMMY_KB], v[SHIMMY_K][SHIMMY_KB], h[5][SHIMMY_KB];
  const double *xp[SHIMMY_P + SHIMMY_K];           /* where block j's source column is read from */
  const double *vp[SHIMMY_K];
  long idx[SHIMMY_MAXDIM], off[SHIMMY_P + SHIMMY_K], fixed[SHIMMY_P + SHIMMY_K], need[SHIMMY_P + SHIMMY_K];
  long deps[(SHIMMY_K + 1) * SHIMMY_P];
  const int C = SHIMMY_P + SHIMMY_K;
  if (ndim < 1 || ndim > SHIMMY_MAXDIM || start < 0 || n < 0 || mode < 0 || mode > 2) return -1;
  yaw_lateral_kernel_plan(deps);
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
      if (pre[4]) value4_block(m, xp, vals[4] + start + s);
      if (pre[5]) value5_block(m, xp, vals[5] + start + s);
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
      if (!pre[4]) value4_block(m, xp, v[4]);
      if (!pre[5]) value5_block(m, xp, v[5]);
    if (mode == 0) {
      minors_block(m, vp[0], vp[1], vp[2], vp[3], vp[4], vp[5], h[0], h[1], h[2], h[3], h[4]);
      flagged += verdict_block(m, vp[0], vp[1], vp[2], vp[3], vp[4], vp[5], h[0], h[1], h[2], h[3], h[4], out + s);
    } else flagged += routh_block(m, vp[0], vp[1], vp[2], vp[3], vp[4], vp[5], out + s);
  }
  return flagged;
}

/* runs every kernel on a few points (executes the instruction set the library was compiled for) */
int yaw_lateral_kernel_selftest(void)
{
  double x[14][4], a[6][4], h[5][4], pv[SHIMMY_K][4];
  const double *pin[SHIMMY_P + SHIMMY_K];
  double *pa[6], *ph[5], *vals[SHIMMY_K];
  unsigned char out[4];
  long pre[SHIMMY_K], dom[SHIMMY_P], bad = -1, got = 0;
  for (int j = 0; j < 14; ++j) { for (int i = 0; i < 4; ++i) x[j][i] = 0.5 + 0.25 * i + 0.125 * j; pin[j] = x[j]; dom[j] = 2; }
  for (int k = 0; k < SHIMMY_K; ++k) { pin[SHIMMY_P + k] = pv[k]; vals[k] = pv[k]; pre[k] = k % 2; }
  for (int j = 0; j < 6; ++j) pa[j] = a[j];
  for (int j = 0; j < 5; ++j) ph[j] = h[j];
  const long shape[2] = {2, 2};
  long strides[(SHIMMY_P + SHIMMY_K) * 2];
  for (int j = 0; j < SHIMMY_P + SHIMMY_K; ++j) { strides[2 * j] = j % 2 ? 2 : 0; strides[2 * j + 1] = j % 3 ? 1 : 0; }
  for (int k = 0; k < SHIMMY_K; ++k) { strides[2 * (SHIMMY_P + k)] = 2; strides[2 * (SHIMMY_P + k) + 1] = 1; }
  yaw_lateral_kernel_hurwitz(4, pin, pa, ph);
  got |= yaw_lateral_kernel_strided(2, 0, 4, 2, shape, pin, strides, pre, dom, out, vals, &bad);
  got |= yaw_lateral_kernel_strided(0, 1, 3, 2, shape, pin, strides, pre, dom, out, vals, &bad) < 0;
  got |= yaw_lateral_kernel_strided(1, 0, 4, 2, shape, pin, strides, pre, dom, out, vals, &bad) < 0;
  return got ? 1 : 0;
}
