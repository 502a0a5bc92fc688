/* Execution test of Inputs/loopderiv.sl: each output against the shader's loops
 * written out here, run at the point and at its neighbours separately. */
#include "harness.h"
extern const slrt_shader_desc slc_shader_loopderiv;

/* The while loop of the shader at globals g: y after it, and y after step k. */
static int ysteps(const slrt_point_globals *g, double y[16]) {
  int n = 0;
  y[0] = g->t + 0.1;
  while (y[n] < 1.5 && n < 15) {
    y[n + 1] = y[n] * 2 + g->s;
    ++n;
  }
  return n;
}

static void check(double u, double v) {
  char block[1024];
  slrt_point_state st, ref;
  const slrt_point_globals *g, *gu, *gv;
  double o1 = 0, o3 = 0, x = 1, y0[16], yv[16];
  int i, n0, nv;
  hl_state(&st, u, v);
  hl_state(&ref, u, v);
  slc_shader_loopderiv.init_params(block);
  slc_shader_loopderiv.eval(&st, block);
  g = &ref.g;
  gu = ref.at_du;
  gv = ref.at_dv;
  for (i = 0; i < 3; ++i) {
    x *= 2;
    o1 += (gu->s * x - g->s * x) / g->du;
  }
  n0 = ysteps(g, y0);
  nv = ysteps(gv, yv);
  /* Iteration k of the point's loop sees the neighbour's state after
   * min(k, nv) steps. */
  for (i = 1; i <= n0; ++i)
    o3 += (yv[i < nv ? i : nv] - y0[i]) / g->dv;
  hl_check("o1", hl_param(&slc_shader_loopderiv, block, "o1"), o1);
  hl_check("o2", hl_param(&slc_shader_loopderiv, block, "o2"), (yv[nv] - y0[n0]) / g->dv);
  hl_check("o3", hl_param(&slc_shader_loopderiv, block, "o3"), o3);
}

int main(void) {
  /* (0.5, 0.3995): the neighbour at v + dv takes one step less. */
  double us[4] = {0.05, 0.33, 0.9, 0.5}, vs[4] = {0.25, 0.5, 0.7, 0.3995};
  int i;
  for (i = 0; i < 4; ++i)
    check(us[i], vs[i]);
  printf("%s\n", hl_failures ? "FAIL" : "PASS");
  return hl_failures != 0;
}
