/* range_check.c -- a small direct soundness check of one range-mode shader
 * against the point-mode build of the same shader (no sampler involved).
 *
 * Build: the point C compiled with -Dslc_shader_NAME=point_shader, the range C
 * (--mode=ia or --mode=aa with its SLRT_AA_K) compiled as is, and this file with
 *   -DRANGE_SHADER=slc_shader_NAME and -DRANGE_IA or -DRANGE_AA_K=K (0 = full),
 *   plus -DRANGE_AA_MIXED for the mixed policy (slc's default).
 * Scene: the unit sphere theta = 2 pi u, phi = pi v (the exec harness's), eye
 * (0, 0, 5), one ambient light 0.2 and one point light at (2, 3, 4) with Cl =
 * 20 / |L|^2, "current" = every space. The range state is computed from u and v
 * in the range arithmetic itself (AA: u = u0 + h e_u in slot 0, v in slot 1), the
 * shifted streams at u + du and v + dv with du = dv = 2h (the area's full width)
 * on the same symbols.
 *
 * Checks (each failure is printed; the summary line says PASS or FAIL):
 *  1. at a zero-width area the range of every output channel contains the point
 *     value and is at most 1e-9 (1 + |x|) wide (rounding only);
 *  2. for areas of half-widths 1/512, 1/64 and 1/16 at fixed pseudo-random
 *     centres, 81 point samples (a 9x9 grid including the corners) lie inside.
 *     A point value is computed in double and the range encloses the exact
 *     value, so each comparison allows the point evaluation's own rounding,
 *     1e-9 (1 + |x|), fixed before any run.
 * It prints the mean width of Ci's channels per area size (for the comparison
 * of the noise-symbol policies in docs/codegen.md) and the loop-cap hits. */
#ifdef RANGE_AA_K
#define SLRT_AA_K RANGE_AA_K
#endif
#ifdef RANGE_AA_MIXED
#define SLRT_AA_MIXED 1
#endif
#include "slrt/abi.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef RANGE_IA
typedef slrt_interval RT;
typedef slrt_interval3 RT3;
typedef slrt_ia_state RState;
typedef slrt_ia_globals RGlobals;
typedef slrt_ia_light RLight;
#define R(name) slrt_ia_##name
#define R3(name) slrt_ia3_##name
static RT input(double c, double h, int slot) {
  (void)slot;
  return slrt_ia_out(c - h, c + h);
}
#else
typedef slrt_aa RT;
typedef slrt_aa3 RT3;
typedef slrt_aa_state RState;
typedef slrt_aa_globals RGlobals;
typedef slrt_aa_light RLight;
#define R(name) slrt_aa_##name
#define R3(name) slrt_aa3_##name
static RT input(double c, double h, int slot) { return slrt_aa_input(c, h, slot); }
#endif

extern const slrt_shader_desc point_shader;
extern const slrt_shader_desc RANGE_SHADER;

static const double TwoPi = 2 * SLRT_PI;
static const double LightPos[3] = {2.0, 3.0, 4.0};

/* ---- point scene ---------------------------------------------------------- */

static void point_globals(slrt_point_globals *g, double u, double v, double du, double dv) {
  double th = TwoPi * u, ph = SLRT_PI * v;
  memset(g, 0, sizeof *g);
  g->u = u; g->v = v; g->s = u; g->t = v; g->du = du; g->dv = dv;
  g->P = slrt_v3(cos(th) * sin(ph), sin(th) * sin(ph), cos(ph));
  g->N = g->P; g->Ng = g->P;
  g->dPdu = slrt_v3(-TwoPi * sin(th) * sin(ph), TwoPi * cos(th) * sin(ph), 0);
  g->dPdv = slrt_v3(SLRT_PI * cos(th) * cos(ph), SLRT_PI * sin(th) * cos(ph),
                    -SLRT_PI * sin(ph));
  g->E = slrt_v3(0, 0, 5);
  g->I = slrt_v3_sub(g->P, g->E);
  g->Cs = slrt_v3(0.8, 0.6, 0.4); g->Os = slrt_v3(1, 1, 1);
  g->Ps = g->P; g->alpha = 1;
}

static void point_eval(const slrt_shader_desc *d, void *params, double u, double v,
                       double du, double dv, double out[6]) {
  slrt_point_state st;
  slrt_point_globals gu, gv;
  slrt_light_sample lights[2];
  memset(&st, 0, sizeof st);
  point_globals(&st.g, u, v, du, dv);
  point_globals(&gu, u + du, v, du, dv);
  point_globals(&gv, u, v + dv, du, dv);
  st.at_du = &gu; st.at_dv = &gv;
  lights[0].L = slrt_v3(0, 0, 0); lights[0].Cl = slrt_v3(0.2, 0.2, 0.2);
  lights[0].isAmbient = 1; lights[0].category = NULL;
  lights[1].L = slrt_v3_sub(slrt_v3(LightPos[0], LightPos[1], LightPos[2]), st.g.P);
  lights[1].Cl = slrt_v3_splat(20.0 / slrt_dot(lights[1].L, lights[1].L));
  lights[1].isAmbient = 0; lights[1].category = NULL;
  st.lights.lights = lights; st.lights.count = 2;
  st.near_clip = 0.1; st.far_clip = 1000;
  d->eval(&st, params);
  out[0] = st.g.Ci.x; out[1] = st.g.Ci.y; out[2] = st.g.Ci.z;
  out[3] = st.g.Oi.x; out[4] = st.g.Oi.y; out[5] = st.g.Oi.z;
}

/* ---- range scene ------------------------------------------------------------ */

static RT3 r3(RT x, RT y, RT z) { return R3(make)(x, y, z); }
static RT3 r3c(double x, double y, double z) { return R3(const)(x, y, z); }

static void range_globals(RGlobals *g, RT u, RT v, double du, double dv) {
  RT th = R(scale)(u, TwoPi), ph = R(scale)(v, SLRT_PI);
  RT ct = R(cos)(th), st = R(sin)(th), cp = R(cos)(ph), sp = R(sin)(ph);
  memset(g, 0, sizeof *g);
  g->u = u; g->v = v; g->s = u; g->t = v; g->du = du; g->dv = dv;
  g->P = r3(R(mul)(ct, sp), R(mul)(st, sp), cp);
  g->N = g->P; g->Ng = g->P;
  g->dPdu = r3(R(scale)(R(mul)(st, sp), -TwoPi), R(scale)(R(mul)(ct, sp), TwoPi),
               R(const)(0.0));
  g->dPdv = r3(R(scale)(R(mul)(ct, cp), SLRT_PI), R(scale)(R(mul)(st, cp), SLRT_PI),
               R(scale)(sp, -SLRT_PI));
  g->E = r3c(0, 0, 5);
  g->I = R3(sub)(g->P, g->E);
  g->Cs = r3c(0.8, 0.6, 0.4); g->Os = r3c(1, 1, 1);
  g->Ci = r3c(0, 0, 0); g->Oi = r3c(0, 0, 0);
  g->Ps = g->P; g->alpha = R(const)(1.0);
}

static unsigned long CapHits = 0;

static void range_eval(const slrt_shader_desc *d, void *params, double u0, double v0,
                       double h, double du, double dv, slrt_interval out[6]) {
  RState st;
  RGlobals gu, gv;
  RLight lights[2];
  RT u, v;
  int i;
#if defined(RANGE_AA_K) && RANGE_AA_K == 0
  slrt_aaf_reset(SLRT_AAF_FIRST_FRESH);
#endif
  u = input(u0, h, 0);
  v = input(v0, h, 1);
  memset(&st, 0, sizeof st);
  range_globals(&st.g, u, v, du, dv);
  range_globals(&gu, R(addc)(u, du), v, du, dv);
  range_globals(&gv, u, R(addc)(v, dv), du, dv);
  st.at_du = &gu; st.at_dv = &gv;
  memset(lights, 0, sizeof lights);
  lights[0].L = r3c(0, 0, 0); lights[0].Cl = r3c(0.2, 0.2, 0.2);
  lights[0].isAmbient = 1;
  lights[1].L = R3(sub)(r3c(LightPos[0], LightPos[1], LightPos[2]), st.g.P);
  lights[1].Cl = R3(splat)(R(div)(R(const)(20.0), R3(dot)(lights[1].L, lights[1].L)));
  st.lights = lights; st.num_lights = 2;
  st.near_clip = 0.1; st.far_clip = 1000;
  d->eval_range(&st, params);
  CapHits += st.loop_cap_hits;
  for (i = 0; i < 3; ++i) {
    out[i] = R(range)(R3(comp)(st.g.Ci, i));
    out[3 + i] = R(range)(R3(comp)(st.g.Oi, i));
  }
}

/* ---- checks ------------------------------------------------------------------ */

static double slack(double x) { return 1e-9 * (1.0 + fabs(x)); }
static int Failures = 0;

static void check_inside(const char *what, double u, double v, int ch, double x,
                         slrt_interval r) {
  if (x == x && (x < r.lo - slack(x) || x > r.hi + slack(x))) {
    if (Failures++ < 10)
      printf("OUTSIDE %s at (%.9g, %.9g) channel %d: %.17g not in [%.17g, %.17g]\n", what,
             u, v, ch, x, r.lo, r.hi);
  }
}

static double lcg_state = 0.123456789;
static double next_rand(void) {
  lcg_state = fmod(lcg_state * 7919.0 + 0.31415926, 1.0);
  return lcg_state;
}

int main(void) {
  static const double Halves[3] = {1.0 / 512, 1.0 / 64, 1.0 / 16};
  void *pp = malloc(point_shader.params_size), *rp = malloc(RANGE_SHADER.params_size);
  int a, k, i, j, ch, samples = 0;
  if (RANGE_SHADER.eval_range == NULL || RANGE_SHADER.eval != NULL) {
    printf("FAIL: not a range-mode descriptor\n");
    return 1;
  }
  point_shader.init_params(pp);
  RANGE_SHADER.init_params(rp);
  /* 1. zero-width areas */
  for (a = 0; a < 20; ++a) {
    double u = 0.05 + 0.9 * next_rand(), v = 0.05 + 0.9 * next_rand(), p[6];
    slrt_interval r[6];
    point_eval(&point_shader, pp, u, v, 1e-3, 1e-3, p);
    range_eval(&RANGE_SHADER, rp, u, v, 0.0, 1e-3, 1e-3, r);
    for (ch = 0; ch < 6; ++ch) {
      check_inside("zero-width", u, v, ch, p[ch], r[ch]);
      if (!(r[ch].hi - r[ch].lo <= slack(p[ch])) && Failures++ < 10)
        printf("WIDE zero-width range at (%.9g, %.9g) channel %d: [%.17g, %.17g]\n", u, v,
               ch, r[ch].lo, r[ch].hi);
    }
  }
  /* 2. dense point samples inside areas */
  for (k = 0; k < 3; ++k) {
    double h = Halves[k], width = 0;
    int finite = 0;
    for (a = 0; a < 12; ++a) {
      double u0 = h + (1 - 2 * h) * next_rand(), v0 = h + (1 - 2 * h) * next_rand();
      slrt_interval r[6];
      range_eval(&RANGE_SHADER, rp, u0, v0, h, 2 * h, 2 * h, r);
      for (ch = 0; ch < 3; ++ch)
        if (r[ch].hi - r[ch].lo < 1e300) {
          width += r[ch].hi - r[ch].lo;
          ++finite;
        }
      for (i = 0; i <= 8; ++i)
        for (j = 0; j <= 8; ++j) {
          double u = u0 - h + 2 * h * i / 8.0, v = v0 - h + 2 * h * j / 8.0, p[6];
          if (i == 8) u = u0 + h;
          if (j == 8) v = v0 + h;
          point_eval(&point_shader, pp, u, v, 2 * h, 2 * h, p);
          for (ch = 0; ch < 6; ++ch)
            check_inside("area", u, v, ch, p[ch], r[ch]);
          ++samples;
        }
    }
    printf("half-width %.6g: mean Ci channel width %.6g (%d finite)\n", h,
           finite ? width / finite : 0.0, finite);
  }
  printf("loop cap hits: %lu\n", CapHits);
  printf("%d point samples, %d failures\n", samples, Failures);
  printf(Failures ? "FAIL\n" : "PASS\n");
  free(pp);
  free(rp);
  return Failures != 0;
}
