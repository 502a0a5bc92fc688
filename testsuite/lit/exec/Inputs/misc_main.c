/* Execution test of Inputs/misc.sl: each output parameter against the shader's
 * formula written out here (see the comments in misc.sl). */
#include "harness.h"
#include "slrt/point_color.h"
#include <string.h>
extern const slrt_shader_desc slc_shader_misc;

static void check(double u, double v) {
  static const double knots[5] = {0, 1, 4, 9, 16};
  char block[1024];
  slrt_point_state st, ref;
  const slrt_point_globals *g, *gu, *gv;
  double s, t, k = 2, o1, o2, num0, numu, numv, den0, denu, denv, o3, o4, o5, o6;
  double kr, kt, first = -1;
  int i;
  slrt_matrix m;
  slrt_vec3 hsv;
  hl_state(&st, u, v);
  hl_state(&ref, u, v);
  slc_shader_misc.init_params(block);
  slc_shader_misc.eval(&st, block);
  g = &ref.g;
  gu = ref.at_du;
  gv = ref.at_dv;
  s = g->s;
  t = g->t;
  o1 = (gv->s * gv->t * k - s * t * k) / g->dv;
  num0 = t * s + t, den0 = s + t;
  numu = gu->t * gu->s + gu->t, denu = gu->s + gu->t;
  numv = gv->t * gv->s + gv->t, denv = gv->s + gv->t;
  o2 = ((numu - num0) / g->du) / ((denu - den0) / g->du) +
       ((numv - num0) / g->dv) / ((denv - den0) / g->dv);
  {
    static const double mv[16] = {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 1, 2, 3, 1};
    m = slrt_m_from_array(mv);
    m.m[0][1] = 0.5;
    o3 = 0.5 + 3 + s + slrt_m_determinant(m);
  }
  for (i = 0; i < 5; ++i)
    if (knots[i] > s * 10) {
      first = i;
      break;
    }
  o4 = (0 + 4 + 16) + 10 * first + slrt_spline_f(SLRT_SPLINE_CATMULL_ROM, s, 5, knots);
  slrt_fresnel(slrt_normalize(g->I), slrt_normalize(g->N), 1 / 1.5, &kr, &kt, NULL, NULL);
  hsv = slrt_color_from_rgb(SLRT_CS_HSV, slrt_v3(s, t, 0.5));
  o5 = kr + 2 * kt + fmin(fmin(s, t), 0.3) + fmax(fmax(s, t), 0.7) + hsv.x;
  o6 = (s > t ? 1 : 2) +
       slrt_length(slrt_cross(slrt_v3_sub(gu->P, g->P), slrt_v3_sub(gv->P, g->P))) * 1e6;
  hl_check("o1 Dv", hl_param(&slc_shader_misc, block, "o1"), o1);
  hl_check("o2 Deriv", hl_param(&slc_shader_misc, block, "o2"), o2);
  hl_check("o3 matrices", hl_param(&slc_shader_misc, block, "o3"), o3);
  hl_check("o4 arrays/loops", hl_param(&slc_shader_misc, block, "o4"), o4);
  hl_check("o5 fresnel/min/max/ctransform", hl_param(&slc_shader_misc, block, "o5"), o5);
  hl_check("o6 ?:/area", hl_param(&slc_shader_misc, block, "o6"), o6);
  hl_check3("Ci", st.g.Ci, s > t ? slrt_v3(1, 0, 0) : slrt_v3(0, 1, 0));
}

int main(void) {
  check(0.12, 0.7);
  check(0.55, 0.25);
  check(0.91, 0.5);
  printf("%s\n", hl_failures ? "FAIL" : "PASS");
  return hl_failures != 0;
}
