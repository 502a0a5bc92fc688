/* slrt/noise_ia.h -- noise, pnoise, cellnoise and filterstep over intervals.
 *
 * Rigorous enclosures (rounding included) of the point-mode functions of
 * slrt/noise.h and slrt/point.h over a box of inputs, on the same lattice data.
 * Gradient noise (docs/noise.md, "Range evaluation"): each axis is cut at the
 * lattice lines it crosses; with at most two cells per axis the cell polynomial
 * is evaluated in interval arithmetic on every piece and the pieces are joined;
 * with more, or with a bound beyond 2^52 in magnitude or non-finite, the result is
 * the proven full range [0, 1]. cellnoise joins the values of the covered cells
 * (up to SLRT_CELLNOISE_MAX_CELLS cells; beyond that [0, 1]).
 */
#ifndef SLRT_NOISE_IA_H
#define SLRT_NOISE_IA_H

#include "slrt/interval.h"
#include "slrt/noise.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Cellnoise over more cells than this returns [0, 1]. */
#define SLRT_CELLNOISE_MAX_CELLS 64

/** Enclosure of the signed noise N over the box x[0..dims-1] (period as in
 *  slrt_noise_signed: NULL or 0 entries for non-periodic axes): the subdivided Taylor
 *  form (slrt_noise_area_signed), intersected with slrt_ia_noise_split_signed on
 *  boxes of a quarter cell and more. */
slrt_interval slrt_ia_noise_signed(int dims, const slrt_interval x[],
                                   const double period[], int channel);
/** The split interval evaluation alone: the box cut at the lattice lines, the cell
 *  polynomial in interval arithmetic on every piece, joined (the method before the
 *  Taylor form; slrt_ia_noise_signed intersects it with the Taylor form on boxes of a
 *  quarter cell and more). Exposed for tests and benchmarks. */
slrt_interval slrt_ia_noise_split_signed(int dims, const slrt_interval x[],
                                         const double period[], int channel);
/** Enclosure of the mapped noise 0.5 + N / (2 B_dims), intersected with [0, 1]. */
slrt_interval slrt_ia_noise_map(int dims, slrt_interval signedNoise);
/** Enclosure of { (1 - s) a + s b : a in A, b in B, s in W } for W subset of [0, 1]
 *  (the cell polynomial's interpolation step; the entire line for a NaN operand).
 *  Exposed for tests. */
slrt_interval slrt_ia_lerp01(slrt_interval A, slrt_interval B, slrt_interval W);
/** Enclosure of a cell polynomial over t[k] subset of [0, 1] (one cell). */
slrt_interval slrt_ia_noise_cell_poly(int dims, const slrt_interval t[],
                                      const double grad[][4], const double scalar[]);
/** Interval enclosure of the gradient dN/dx_k (k < dims) of the signed noise over
 *  a box spanning at most two cells per axis; returns 0 (g untouched) when the box
 *  is not splittable. Used by the affine mean-value form; exposed for tests. */
int slrt_ia_noise_gradient(int dims, const slrt_interval x[], const double period[],
                           int channel, slrt_interval g[]);

/** A priori bounds of the rounding errors of the double evaluation of N and grad N
 *  at a point of a cell (docs/noise.md, "Taylor form": below 2^-45 and 2^-40 for
 *  dims <= 4; these leave a margin of 32x and 64x). */
#define SLRT_NOISE_TAYLOR_VALUE_ERR 0x1p-40
#define SLRT_NOISE_TAYLOR_GRAD_ERR 0x1p-34

/** Sub-squares per side at most, and the remainder share of the linear width below
 *  which slrt_noise_area_signed stops cutting (docs/noise.md, "Taylor form"). */
#define SLRT_NOISE_AREA_MAX_SPLIT 6
#define SLRT_NOISE_AREA_TOLERANCE 0.05

/** A set of noise inputs: x_k = c_k + a_k0 e_0 + a_k1 e_1 + d_k for e in [-1, 1]^2 and
 *  |d_k| <= rho_k (an affine form's two largest symbols and the rest as a box). */
typedef struct slrt_noise_area {
  int dims;
  double c[SLRT_NOISE_MAX_DIMS];
  double a[SLRT_NOISE_MAX_DIMS][2];
  double rho[SLRT_NOISE_MAX_DIMS];
} slrt_noise_area;

/** The subdivided Taylor enclosure of the signed noise over the set *in: a slope b[]
 *  and an interval E with N(x) - b . (x - c) in E for every x of the set. The square
 *  of (e_0, e_1) is cut into m x m sub-squares (m chosen by the remainder); on each,
 *  N is its value and gradient at the sub-centre plus a second-order remainder from a
 *  bound of the noise's second derivatives over the set's bounding box. b is the mean
 *  of the sub-centres' gradients (the centre's for m = 1). Returns 0 when the bounding
 *  box is not splittable (the caller returns the full range). With grad_out non-NULL,
 *  it also receives an enclosure of grad N over the set (the pieces' gradients widened
 *  by the second-derivative bound times the piece radii). */
int slrt_noise_area_signed(const slrt_noise_area *in, const double period[], int channel,
                           double b[], slrt_interval *E, slrt_interval grad_out[]);

slrt_interval slrt_ia_noise1(slrt_interval x);
/** Enclosures of noise1's derivative and noise3's gradient over a box (the mapped
 *  noise: the signed gradient / (2 B_dims)); the entire line when the box spans more
 *  than two lattice cells along an axis (--deriv=ad's rule for noise). */
slrt_interval slrt_ia_noise1_grad(slrt_interval x);
slrt_interval3 slrt_ia_noise3_grad(slrt_interval3 p);
slrt_interval slrt_ia_noise2(slrt_interval x, slrt_interval y);
slrt_interval slrt_ia_noise3(slrt_interval3 p);
slrt_interval slrt_ia_noise4(slrt_interval3 p, slrt_interval t);
slrt_interval3 slrt_ia_vnoise1(slrt_interval x);
slrt_interval3 slrt_ia_vnoise2(slrt_interval x, slrt_interval y);
slrt_interval3 slrt_ia_vnoise3(slrt_interval3 p);
slrt_interval3 slrt_ia_vnoise4(slrt_interval3 p, slrt_interval t);
/** pnoise with uniform (scalar) periods, rounded as in slrt_noise_period. */
slrt_interval slrt_ia_pnoise1(slrt_interval x, double px);
slrt_interval slrt_ia_pnoise2(slrt_interval x, slrt_interval y, double px, double py);
slrt_interval slrt_ia_pnoise3(slrt_interval3 p, slrt_vec3 period);
slrt_interval slrt_ia_pnoise4(slrt_interval3 p, slrt_interval t, slrt_vec3 period,
                              double tperiod);
slrt_interval3 slrt_ia_vpnoise3(slrt_interval3 p, slrt_vec3 period);

/** Join of the cellnoise values of the covered cells, channel `channel`. */
slrt_interval slrt_ia_cellnoise_nd(int dims, const slrt_interval x[], int channel);
slrt_interval slrt_ia_cellnoise1(slrt_interval x);
slrt_interval slrt_ia_cellnoise2(slrt_interval x, slrt_interval y);
slrt_interval slrt_ia_cellnoise3(slrt_interval3 p);
slrt_interval slrt_ia_cellnoise4(slrt_interval3 p, slrt_interval t);
slrt_interval3 slrt_ia_vcellnoise3(slrt_interval3 p);

/** Box-filtered step (slrt_filterstep_box) over an edge range and an s range
 *  with a uniform width; it is monotone in both, so the bounds are exact up to
 *  rounding. */
slrt_interval slrt_ia_filterstep_box(slrt_interval edge, slrt_interval s, double width);

#ifdef __cplusplus
}
#endif

#endif /* SLRT_NOISE_IA_H */
