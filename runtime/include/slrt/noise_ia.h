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
 *  slrt_noise_signed: NULL or 0 entries for non-periodic axes). */
slrt_interval slrt_ia_noise_signed(int dims, const slrt_interval x[],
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
