/* Host for deriv-ad.sl: the state of -deriv=ad (deriv_mode 1), at_du / at_dv
 * holding the partial derivatives of the globals: s = u, t = v, so ds/du = 1,
 * dt/dv = 1; dPdu = (1, 0, 0), dPdv = (0, 2, 0); du = dv = 0.1. */
#include "slrt/abi.h"

#include <stdio.h>
#include <string.h>

extern const slrt_shader_desc slc_shader_derivad;

int main(void) {
  const slrt_shader_desc *d = &slc_shader_derivad;
  if (d->deriv_mode != 1 || !d->needs_derivs) {
    printf("bad descriptor: deriv_mode %d needs_derivs %d\n", d->deriv_mode,
           d->needs_derivs);
    return 1;
  }
  unsigned char params[256];
  if (d->params_size > sizeof params)
    return 1;
  d->init_params(params);
  slrt_point_state st;
  slrt_point_globals at_du, at_dv;
  memset(&st, 0, sizeof st);
  memset(&at_du, 0, sizeof at_du);
  memset(&at_dv, 0, sizeof at_dv);
  st.g.s = st.g.u = 0.3;
  st.g.t = st.g.v = 0.7;
  st.g.du = st.g.dv = 0.1;
  st.g.dPdu = slrt_v3(1, 0, 0);
  st.g.dPdv = slrt_v3(0, 2, 0);
  at_du.s = at_du.u = 1;
  at_dv.t = at_dv.v = 1;
  at_du.P = st.g.dPdu;
  at_dv.P = st.g.dPdv;
  st.at_du = &at_du;
  st.at_dv = &at_dv;
  d->eval(&st, params);
  /* Du(s s k + w) = 2 s k = 1.8; Dv(sin(t) s) = cos(t) s; area = |dPdu du x dPdv dv|
   * = 0.02; Dv(f) = 0; Du(g) = sin(t). */
  printf("Ci = %g %g %g\n", st.g.Ci.x, st.g.Ci.y, st.g.Ci.z);
  printf("Oi = %g %g %g\n", st.g.Oi.x, st.g.Oi.y, st.g.Oi.z);
  return 0;
}
