/* slrt/noise_aa.h -- noise, pnoise and cellnoise on affine forms.
 *
 * For each affine type of slrt/affine.h (bounded slrt_aa2, slrt_aa4, slrt_aa8 and
 * full slrt_aaf; prefix P = slrt_aa2_ etc.) this declares
 *   T  P##noise_signed(dims, x[], period[], channel, method)   signed noise N
 *   T  P##noise1(x) noise2(x, y) noise3(p) noise4(p, t)          RSL noise in [0, 1]
 *   T3 P##vnoise1 .. vnoise4                                     triple noise
 *   T  P##pnoise1(x, px) pnoise2 pnoise3(p, period) pnoise4;  T3 P##vpnoise3
 *   T  P##cellnoise1 .. cellnoise4;  T3 P##vcellnoise3
 * on the lattice data of slrt/noise.h. Range evaluation (docs/noise.md):
 *  - SLRT_NOISE_AA_BEST (the default of the RSL entry points): the subdivided Taylor
 *    form of slrt_noise_area_signed (noise_taylor.c): the input is reduced to its
 *    two heaviest symbols plus a residual box, N = b . (x - c) + E with b a mean
 *    sub-gradient on the input symbols and E a rigorous remainder; it keeps the
 *    dependence on the input symbols on boxes of up to two cells per axis, so that
 *    divided differences of shifted streams stay correlated. E is returned as a new
 *    independent error term (r for the bounded types, a fresh symbol for slrt_aaf);
 *  - SLRT_NOISE_AA_PAPER: one cell per axis: the cell polynomial evaluated on affine
 *    forms; two cells in some axis: split at the lattice lines, evaluate every piece
 *    with one private symbol per axis, join the ranges as an independent term;
 *  - SLRT_NOISE_AA_MEAN_VALUE: N(c) + sum m_k (x_k - c_k) + [rho], with [m_k +- rho_k]
 *    an enclosure of dN/dx_k over the box (affine per piece, intersected with IA);
 *  - SLRT_NOISE_AA_SPLIT_BEST (the default before the Taylor form): the paper inside
 *    one cell, across cells the mean-value form unless its hull radius is more than
 *    SLRT_NOISE_AA_MV_PREFERENCE times that of the split-and-join;
 *  - every method: more than two cells in an axis, or non-finite/huge bounds: the
 *    proven full range (signed [-B, B], mapped [0, 1]).
 * cellnoise is the IA join (slrt_ia_cellnoise_nd) as an independent term.
 */
#ifndef SLRT_NOISE_AA_H
#define SLRT_NOISE_AA_H

#include "slrt/affine.h"
#include "slrt/noise_ia.h"

#ifdef __cplusplus
extern "C" {
#endif

/** SLRT_NOISE_AA_SPLIT_BEST keeps the mean-value form across cells while its radius
 *  is at most this factor times the radius of the paper's join. */
#define SLRT_NOISE_AA_MV_PREFERENCE 1.25

/** How the affine noise treats a box (see the file comment). */
typedef enum slrt_noise_aa_method {
  SLRT_NOISE_AA_BEST = 0,       /**< the subdivided Taylor form (the default) */
  SLRT_NOISE_AA_PAPER = 1,      /**< exactly the paper: one-cell AA, else split-join */
  SLRT_NOISE_AA_MEAN_VALUE = 2, /**< always the mean-value form */
  SLRT_NOISE_AA_SPLIT_BEST = 3  /**< the default before the Taylor form: paper in one
                                     cell; mean-value or join across */
} slrt_noise_aa_method;

/** Linear enclosure (slrt_lin contract of slrt/affine_approx.h, centre x0) of the
 *  interpolation weight 3t^2 - 2t^3 over t in [a, b] intersected with [0, 1]; always
 *  the tangent slope at the midpoint (never the constant), see docs/noise.md. */
slrt_lin slrt_noise_weight_lin(double x0, double a, double b);

#define SLRT_NOISE_AA_DECLARE(T, T3, P)                                                  \
  T P##noise_signed(int dims, const T x[], const double period[], int channel,           \
                    slrt_noise_aa_method method);                                        \
  T P##noise1(T x);                                                                      \
  T P##noise2(T x, T y);                                                                 \
  T P##noise3(T3 p);                                                                     \
  T P##noise4(T3 p, T t);                                                                \
  T3 P##vnoise1(T x);                                                                    \
  T3 P##vnoise2(T x, T y);                                                               \
  T3 P##vnoise3(T3 p);                                                                   \
  T3 P##vnoise4(T3 p, T t);                                                              \
  T P##pnoise1(T x, double px);                                                          \
  T P##pnoise2(T x, T y, double px, double py);                                          \
  T P##pnoise3(T3 p, slrt_vec3 period);                                                  \
  T P##pnoise4(T3 p, T t, slrt_vec3 period, double tperiod);                             \
  T3 P##vpnoise3(T3 p, slrt_vec3 period);                                                \
  T P##cellnoise1(T x);                                                                  \
  T P##cellnoise2(T x, T y);                                                             \
  T P##cellnoise3(T3 p);                                                                 \
  T P##cellnoise4(T3 p, T t);                                                            \
  T3 P##vcellnoise3(T3 p);                                                               \
  /** --deriv=ad: noise1's derivative, noise3's gradient (the interval enclosure    \
   *  over the operand's range, slrt_ia_noise1_grad / _noise3_grad). */              \
  T P##noise1_grad(T x);                                                                 \
  T3 P##noise3_grad(T3 p);

SLRT_NOISE_AA_DECLARE(slrt_aa2, slrt_aa2_3, slrt_aa2_)
SLRT_NOISE_AA_DECLARE(slrt_aa4, slrt_aa4_3, slrt_aa4_)
SLRT_NOISE_AA_DECLARE(slrt_aa8, slrt_aa8_3, slrt_aa8_)
SLRT_NOISE_AA_DECLARE(slrt_aaf, slrt_aaf_3, slrt_aaf_)
/* the mixed types (runtime/src/noise_am.c) */
SLRT_NOISE_AA_DECLARE(slrt_am2, slrt_am2_3, slrt_am2_)
SLRT_NOISE_AA_DECLARE(slrt_am4, slrt_am4_3, slrt_am4_)
SLRT_NOISE_AA_DECLARE(slrt_am8, slrt_am8_3, slrt_am8_)

#ifdef __cplusplus
}
#endif

#endif /* SLRT_NOISE_AA_H */
