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
 *  - one cell per axis: the cell polynomial evaluated on affine forms (the paper);
 *  - two cells in some axis: split at the lattice lines, evaluate every piece on
 *    affine forms with one private symbol per axis, join the ranges (the paper);
 *    the join is returned as a new independent error term (r for the bounded
 *    types, a fresh symbol for slrt_aaf), independent of the input symbols;
 *  - mean-value form (slc's improvement, DESIGN 6.3): N(c) + sum m_k (x_k - c_k)
 *    + [rho], with [m_k +- rho_k] an enclosure of dN/dx_k over the box (affine per
 *    piece, intersected with IA);
 *    it keeps the dependence on the input symbols across cells;
 *  - more than two cells in an axis, or non-finite/huge bounds: the proven full
 *    range (signed [-B, B], mapped [0, 1]).
 * SLRT_NOISE_AA_BEST (the default of the RSL entry points) uses the paper's form
 * inside one cell, and across cells the mean-value form unless its hull radius is
 * more than SLRT_NOISE_AA_MV_PREFERENCE times that of the split-and-join: the
 * correlation it keeps is worth a slightly wider range (measured in docs/noise.md:
 * divided differences over a lattice line are 18-60x narrower). cellnoise is the IA
 * join (slrt_ia_cellnoise_nd) as an independent term.
 */
#ifndef SLRT_NOISE_AA_H
#define SLRT_NOISE_AA_H

#include "slrt/affine.h"
#include "slrt/noise_ia.h"

#ifdef __cplusplus
extern "C" {
#endif

/** The mean-value form is kept across cells while its radius is at most this
 *  factor times the radius of the paper's join. */
#define SLRT_NOISE_AA_MV_PREFERENCE 1.25

/** How the affine noise treats a box (see the file comment). */
typedef enum slrt_noise_aa_method {
  SLRT_NOISE_AA_BEST = 0,      /**< paper in one cell; mean-value or join across */
  SLRT_NOISE_AA_PAPER = 1,     /**< exactly the paper: one-cell AA, else split-join */
  SLRT_NOISE_AA_MEAN_VALUE = 2 /**< always the mean-value form */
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
