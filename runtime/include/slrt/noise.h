/* slrt/noise.h -- slc's documented gradient noise, point mode.
 *
 * Gradient noise in the style of Perlin & Hoffert 1989 as the paper (section 3.2)
 * describes it: every integer lattice vertex v carries a gradient g_v and a scalar
 * d_v, defining the linear function f_v(x) = d_v + g_v . (x - v); the noise is the
 * smoothed multilinear interpolation of the 2^n functions of the cell holding x,
 * with the cubic weight s(t) = 3t^2 - 2t^3. The signed noise N(x) satisfies
 * |N(x)| < B_n (proved in docs/noise.md; B_1 = 23/32, B_n = n/2 + 1/4 for n >= 2),
 * and RSL's noise is the affine map 0.5 + N(x) / (2 B_n), which therefore lies in
 * (0, 1). Hash, gradient tables and scalars are defined in docs/noise.md; the same
 * lattice data is used by the interval and affine versions (noise_range.h).
 *
 * Dimensions: 1 (float), 2 (s, t), 3 (point), 4 (point, time). Triple results use
 * three decorrelated channels (different hash seeds on the same lattice); float
 * noise is channel 0. Non-finite inputs give 0.5 (noise) or 0 (cellnoise).
 */
#ifndef SLRT_NOISE_H
#define SLRT_NOISE_H

#include "slrt/point.h"

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Largest dimension the noise functions take. */
#define SLRT_NOISE_MAX_DIMS 4

/** What a lattice hash is for: gradient noise data or cellnoise values. */
typedef enum slrt_noise_kind {
  SLRT_NOISE_GRADIENT = 0,
  SLRT_NOISE_CELL = 1
} slrt_noise_kind;

/* ---- RSL builtins --------------------------------------------------------- */

/** RSL float noise of a float, (s, t), a point, and (point, time); in (0, 1). */
double slrt_noise1(double x);
double slrt_noise2(double x, double y);
double slrt_noise3(slrt_vec3 p);
double slrt_noise4(slrt_vec3 p, double t);
/** RSL triple-valued noise (color/point/vector noise): three channels. */
slrt_vec3 slrt_vnoise1(double x);
slrt_vec3 slrt_vnoise2(double x, double y);
slrt_vec3 slrt_vnoise3(slrt_vec3 p);
slrt_vec3 slrt_vnoise4(slrt_vec3 p, double t);
/** RSL pnoise: periodic noise, period per axis (rounded to the nearest integer;
 *  a period below 1 or non-finite leaves that axis non-periodic). */
double slrt_pnoise1(double x, double px);
double slrt_pnoise2(double x, double y, double px, double py);
double slrt_pnoise3(slrt_vec3 p, slrt_vec3 period);
double slrt_pnoise4(slrt_vec3 p, double t, slrt_vec3 period, double tperiod);
slrt_vec3 slrt_vpnoise1(double x, double px);
slrt_vec3 slrt_vpnoise2(double x, double y, double px, double py);
slrt_vec3 slrt_vpnoise3(slrt_vec3 p, slrt_vec3 period);
slrt_vec3 slrt_vpnoise4(slrt_vec3 p, double t, slrt_vec3 period, double tperiod);
/** RSL cellnoise: constant on each integer cell [k, k+1)^n, value in [0, 1). */
double slrt_cellnoise1(double x);
double slrt_cellnoise2(double x, double y);
double slrt_cellnoise3(slrt_vec3 p);
double slrt_cellnoise4(slrt_vec3 p, double t);
slrt_vec3 slrt_vcellnoise1(double x);
slrt_vec3 slrt_vcellnoise2(double x, double y);
slrt_vec3 slrt_vcellnoise3(slrt_vec3 p);
slrt_vec3 slrt_vcellnoise4(slrt_vec3 p, double t);

/* ---- the definition, shared with the range versions and the tests --------- */

/** The proven bound B_dims with |N(x)| < B_dims (docs/noise.md). */
double slrt_noise_bound(int dims);
/** The portable 32-bit lattice hash of docs/noise.md over dims coordinates. */
uint32_t slrt_noise_hash(int dims, const uint32_t coord[], slrt_noise_kind kind,
                         int channel);
/** Lattice coordinate of the integer-valued double k (k = floor(x)) on an axis
 *  with integer period q (q = 0: not periodic): k mod 2^32, or k mod q. */
uint32_t slrt_noise_lattice_coord(double k, double q);
/** The integer period used for a user period p (0 when the axis is not periodic). */
double slrt_noise_period(double p);
/** Gradient (dims components) and scalar of the lattice vertex at `coord`. */
void slrt_noise_vertex(int dims, const uint32_t coord[], int channel, double grad[],
                       double *scalar);
/** Cellnoise value in [0, 1) of the cell with lattice coordinates `coord`. */
double slrt_cellnoise_value(int dims, const uint32_t coord[], int channel);
/** The signed noise N at x (dims coordinates) with per-axis integer periods
 *  (period == NULL or 0 entries: non-periodic) for one channel. */
double slrt_noise_signed(int dims, const double x[], const double period[], int channel);
/** Gradients and scalars of the 2^dims corners of the cell whose lowest corner is
 *  the integer-valued vector cell[] (vertex index bit k = +1 along axis k). */
void slrt_noise_cell_data(int dims, const double cell[], const double period[],
                          int channel, double grad[][4], double scalar[]);
/** N evaluated inside one cell: t[] in [0,1] the position in the cell, data of the
 *  2^dims corner vertices (vertex index bit k = offset along axis k). This is THE
 *  noise polynomial; the range versions evaluate the same expression. */
double slrt_noise_cell_poly(int dims, const double t[], const double grad[][4],
                            const double scalar[]);
/** RSL's mapped value 0.5 + N / (2 B_dims). */
double slrt_noise_map(int dims, double signedNoise);
/** The derivative of noise(x) (float of float) and the gradient of noise(p) (float
 *  of point) at a point, for --deriv=ad: the midpoint of the interval gradient of the
 *  noise polynomial over the degenerate box {x} (noise_ia.c), divided by 2 B_dims --
 *  the exact derivative up to rounding. */
double slrt_noise1_grad(double x);
slrt_vec3 slrt_noise3_grad(slrt_vec3 p);

#ifdef __cplusplus
}
#endif

#endif /* SLRT_NOISE_H */
