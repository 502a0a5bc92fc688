/* noise_am.c -- noise over the mixed affine types slrt_am2, slrt_am4, slrt_am8
 * (slrt/affine_mixed_impl.h): the bounded type's affine noise (noise_aa.c) on the
 * forms, intersected with the interval noise (noise_ia.c) over the mixed ranges.
 * Both enclose the noise over the operands' values, so the result does too; it is
 * never wider than either (docs/noise.md, "Mixed forms").
 */
#include "slrt/noise_aa.h"

#define SLRT_NOISE_AM_DEFINE(T, T3, P, B, B3, BP, B3P)                                   \
  static B3 P##f3(T3 p) { return B3P##make(p.x.f, p.y.f, p.z.f); }                       \
  static slrt_interval3 P##h3(T3 p) {                                                    \
    return slrt_ia3_make(P##range(p.x), P##range(p.y), P##range(p.z));                  \
  }                                                                                      \
  static T3 P##join3(B3 f, slrt_interval3 h) {                                           \
    return P##3_make(P##from_form(f.x, h.x), P##from_form(f.y, h.y),                     \
                     P##from_form(f.z, h.z));                                            \
  }                                                                                      \
  /* The form's own range is the hull: the subdivided Taylor form is at least as tight  \
     as the interval noise over the hull on every box measured (docs/noise.md), and     \
     this saves the second evaluation. */                                              \
  static T P##own(B f) { return P##from_form(f, BP##range(f)); }                         \
  static T3 P##own3(B3 f) {                                                              \
    return P##3_make(P##own(f.x), P##own(f.y), P##own(f.z));                             \
  }                                                                                      \
  T P##noise_signed(int dims, const T x[], const double period[], int channel,           \
                    slrt_noise_aa_method method) {                                       \
    B xf[4];                                                                             \
    slrt_interval xh[4];                                                                 \
    int i;                                                                               \
    if (dims < 1 || dims > 4)                                                            \
      return P##entire();                                                                \
    for (i = 0; i < dims; ++i)                                                           \
      xf[i] = x[i].f;                                                                    \
    if (method == SLRT_NOISE_AA_BEST)                                                    \
      return P##own(BP##noise_signed(dims, xf, period, channel, method));                \
    for (i = 0; i < dims; ++i)                                                           \
      xh[i] = P##range(x[i]);                                                            \
    return P##from_form(BP##noise_signed(dims, xf, period, channel, method),             \
                        slrt_ia_noise_signed(dims, xh, period, channel));                \
  }                                                                                      \
  T P##noise1(T x) { return P##own(BP##noise1(x.f)); }                                   \
  T P##noise2(T x, T y) { return P##own(BP##noise2(x.f, y.f)); }                         \
  T P##noise3(T3 p) { return P##own(BP##noise3(P##f3(p))); }                             \
  T P##noise4(T3 p, T t) { return P##own(BP##noise4(P##f3(p), t.f)); }                  \
  T3 P##vnoise1(T x) { return P##own3(BP##vnoise1(x.f)); }                               \
  T3 P##vnoise2(T x, T y) { return P##own3(BP##vnoise2(x.f, y.f)); }                     \
  T3 P##vnoise3(T3 p) { return P##own3(BP##vnoise3(P##f3(p))); }                         \
  T3 P##vnoise4(T3 p, T t) { return P##own3(BP##vnoise4(P##f3(p), t.f)); }               \
  T P##pnoise1(T x, double px) { return P##own(BP##pnoise1(x.f, px)); }                  \
  T P##pnoise2(T x, T y, double px, double py) {                                         \
    return P##own(BP##pnoise2(x.f, y.f, px, py));                                        \
  }                                                                                      \
  T P##pnoise3(T3 p, slrt_vec3 period) { return P##own(BP##pnoise3(P##f3(p), period)); } \
  T P##pnoise4(T3 p, T t, slrt_vec3 period, double tperiod) {                            \
    return P##own(BP##pnoise4(P##f3(p), t.f, period, tperiod));                          \
  }                                                                                      \
  T3 P##vpnoise3(T3 p, slrt_vec3 period) {                                               \
    return P##own3(BP##vpnoise3(P##f3(p), period));                                      \
  }                                                                                      \
  T P##cellnoise1(T x) {                                                                 \
    return P##from_form(BP##cellnoise1(x.f), slrt_ia_cellnoise1(P##range(x)));          \
  }                                                                                      \
  T P##cellnoise2(T x, T y) {                                                            \
    return P##from_form(BP##cellnoise2(x.f, y.f),                                        \
                        slrt_ia_cellnoise2(P##range(x), P##range(y)));                   \
  }                                                                                      \
  T P##cellnoise3(T3 p) {                                                                \
    return P##from_form(BP##cellnoise3(P##f3(p)), slrt_ia_cellnoise3(P##h3(p)));         \
  }                                                                                      \
  T P##cellnoise4(T3 p, T t) {                                                           \
    return P##from_form(BP##cellnoise4(P##f3(p), t.f),                                   \
                        slrt_ia_cellnoise4(P##h3(p), P##range(t)));                      \
  }                                                                                      \
  T3 P##vcellnoise3(T3 p) {                                                              \
    return P##join3(BP##vcellnoise3(P##f3(p)), slrt_ia_vcellnoise3(P##h3(p)));           \
  }

SLRT_NOISE_AM_DEFINE(slrt_am2, slrt_am2_3, slrt_am2_, slrt_aa2, slrt_aa2_3, slrt_aa2_, slrt_aa2_3_)
SLRT_NOISE_AM_DEFINE(slrt_am4, slrt_am4_3, slrt_am4_, slrt_aa4, slrt_aa4_3, slrt_aa4_, slrt_aa4_3_)
SLRT_NOISE_AM_DEFINE(slrt_am8, slrt_am8_3, slrt_am8_, slrt_aa8, slrt_aa8_3, slrt_aa8_, slrt_aa8_3_)

/* --deriv=ad's noise derivatives for every affine type (bounded, full and mixed): the
   interval enclosure over the operand's range, as a new form (from_interval). */
#define SLRT_NOISE_GRAD_DEFINE(T, T3, P, P3)                                              \
  T P##noise1_grad(T x) { return P##from_interval(slrt_ia_noise1_grad(P##range(x))); }    \
  T3 P##noise3_grad(T3 p) {                                                               \
    slrt_interval3 g = slrt_ia_noise3_grad(                                               \
        slrt_ia3_make(P##range(p.x), P##range(p.y), P##range(p.z)));                      \
    return P3##make(P##from_interval(g.x), P##from_interval(g.y), P##from_interval(g.z)); \
  }
SLRT_NOISE_GRAD_DEFINE(slrt_aa2, slrt_aa2_3, slrt_aa2_, slrt_aa2_3_)
SLRT_NOISE_GRAD_DEFINE(slrt_aa4, slrt_aa4_3, slrt_aa4_, slrt_aa4_3_)
SLRT_NOISE_GRAD_DEFINE(slrt_aa8, slrt_aa8_3, slrt_aa8_, slrt_aa8_3_)
SLRT_NOISE_GRAD_DEFINE(slrt_aaf, slrt_aaf_3, slrt_aaf_, slrt_aaf_3_)
SLRT_NOISE_GRAD_DEFINE(slrt_am2, slrt_am2_3, slrt_am2_, slrt_am2_3_)
SLRT_NOISE_GRAD_DEFINE(slrt_am4, slrt_am4_3, slrt_am4_, slrt_am4_3_)
SLRT_NOISE_GRAD_DEFINE(slrt_am8, slrt_am8_3, slrt_am8_, slrt_am8_3_)
