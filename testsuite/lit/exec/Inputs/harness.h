/* harness.h -- shared set-up of the point-mode execution tests: a shading point
 * on a unit sphere parametrised by (u, v), its neighbours at u + du and v + dv,
 * two lights (one ambient, one distant-like), a "shader" space, and a relative
 * comparison. The expected values in each test are computed here in plain C from
 * the shader's formulas (calling the runtime's builtins directly), never by
 * running slc's output. */
#ifndef HARNESS_H
#define HARNESS_H
#include "slrt/abi.h"
#include "slrt/noise.h"
#include "slrt/spline.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static slrt_light_sample hl_lights[2];
static slrt_space hl_space;

/* Sphere point at (u, v): theta = 2 pi u, phi = pi v. */
static inline void hl_sphere(slrt_point_globals *g, double u, double v, double du, double dv) {
  double th = 2 * SLRT_PI * u, ph = SLRT_PI * v;
  g->u = u; g->v = v; g->s = u; g->t = v; g->du = du; g->dv = dv;
  g->P = slrt_v3(cos(th) * sin(ph), sin(th) * sin(ph), cos(ph));
  g->N = g->P; g->Ng = g->P;
  g->dPdu = slrt_v3(-2 * SLRT_PI * sin(th) * sin(ph), 2 * SLRT_PI * cos(th) * sin(ph), 0);
  g->dPdv = slrt_v3(SLRT_PI * cos(th) * cos(ph), SLRT_PI * sin(th) * cos(ph),
                    -SLRT_PI * sin(ph));
  g->E = slrt_v3(0, 0, 5);
  g->I = slrt_v3_sub(g->P, g->E);
  g->Cs = slrt_v3(0.8, 0.6, 0.4); g->Os = slrt_v3(1, 1, 1);
  g->Ci = slrt_v3(0, 0, 0); g->Oi = slrt_v3(0, 0, 0);
  g->Ps = g->P; g->alpha = 1;
}

static slrt_point_globals hl_du, hl_dv;

static inline void hl_state(slrt_point_state *st, double u, double v) {
  double du = 1e-3, dv = 1e-3;
  hl_sphere(&st->g, u, v, du, dv);
  hl_sphere(&hl_du, u + du, v, du, dv);
  hl_sphere(&hl_dv, u, v + dv, du, dv);
  st->at_du = &hl_du; st->at_dv = &hl_dv;
  hl_lights[0].L = slrt_v3(0, 0, 0); hl_lights[0].Cl = slrt_v3(0.2, 0.2, 0.2);
  hl_lights[0].isAmbient = 1; hl_lights[0].category = NULL;
  hl_lights[1].L = slrt_v3(1, 2, 3); hl_lights[1].Cl = slrt_v3(1, 0.9, 0.8);
  hl_lights[1].isAmbient = 0; hl_lights[1].category = NULL;
  st->lights.lights = hl_lights; st->lights.count = 2;
  /* "shader" space: points of shader space are current-space points minus
   * (0.5, 0.25, 0) and scaled by 2. to_current maps shader -> current. */
  {
    int i, j;
    hl_space.name = "shader";
    for (i = 0; i < 4; ++i)
      for (j = 0; j < 4; ++j)
        hl_space.to_current.m[i][j] = hl_space.from_current.m[i][j] = (i == j);
    hl_space.from_current.m[0][0] = hl_space.from_current.m[1][1] =
        hl_space.from_current.m[2][2] = 2;
    hl_space.from_current.m[3][0] = -1.0; hl_space.from_current.m[3][1] = -0.5;
    hl_space.to_current.m[0][0] = hl_space.to_current.m[1][1] =
        hl_space.to_current.m[2][2] = 0.5;
    hl_space.to_current.m[3][0] = 0.5; hl_space.to_current.m[3][1] = 0.25;
  }
  st->spaces = &hl_space; st->num_spaces = 1;
  st->near_clip = 0.1; st->far_clip = 100;
  st->texture = NULL; st->environment = NULL; st->user = NULL;
}

/* Reference of the shader-space transform above. */
static inline slrt_vec3 hl_to_shader(slrt_vec3 p) {
  return slrt_v3(2 * p.x - 1.0, 2 * p.y - 0.5, 2 * p.z);
}

/* The value of the float parameter \p name of \p d in the parameter block. */
static inline double hl_param(const slrt_shader_desc *d, const char *block, const char *name) {
  int i;
  for (i = 0; i < d->num_params; ++i)
    if (strcmp(d->params[i].name, name) == 0)
      return *(const double *)(block + d->params[i].offset);
  return -12345;
}

static int hl_failures = 0;
static inline void hl_check(const char *what, double got, double want) {
  double tol = 1e-6 * (fabs(want) > 1 ? fabs(want) : 1);
  if (!(fabs(got - want) <= tol)) {
    printf("MISMATCH %s: got %.17g want %.17g\n", what, got, want);
    ++hl_failures;
  }
}
static inline void hl_check3(const char *what, slrt_vec3 got, slrt_vec3 want) {
  hl_check(what, got.x, want.x);
  hl_check(what, got.y, want.y);
  hl_check(what, got.z, want.z);
}

/* Plastic illumination, written out: Os * (C * (Ka*ambient + Kd*diffuse(Nf)) +
 * spec * Ks * specular(Nf, V, rough)) with Nf = faceforward(normalize(N), I). */
static inline slrt_vec3 hl_plastic(const slrt_point_state *st, slrt_vec3 nrm, slrt_vec3 c,
                            double Ka, double Kd, double Ks, double rough,
                            slrt_vec3 specc) {
  slrt_vec3 Nf = slrt_faceforward(slrt_normalize(nrm), st->g.I, st->g.Ng);
  slrt_vec3 V = slrt_v3_neg(slrt_normalize(st->g.I));
  slrt_vec3 amb = slrt_ambient(&st->lights), dif = slrt_diffuse(&st->lights, Nf);
  slrt_vec3 spe = slrt_specular(&st->lights, Nf, V, rough);
  slrt_vec3 base = slrt_v3_mul(c, slrt_v3_add(slrt_v3_scale(amb, Ka), slrt_v3_scale(dif, Kd)));
  return slrt_v3_add(base, slrt_v3_mul(slrt_v3_scale(specc, Ks), spe));
}
#endif
