/* noise_ia.c -- interval enclosures of noise, pnoise, cellnoise and filterstep.
 *
 * Gradient noise: the box is cut at the lattice lines (slrt/noise_split.h); on each
 * piece the cell polynomial of slrt_noise_cell_poly is evaluated in interval
 * arithmetic: the corner functions f_v = d_v + g_v . (t - v) as sums of scaled
 * intervals, the weights s(t) = 3t^2 - 2t^3 by monotonicity (s is increasing on
 * [0, 1]), and each interpolation step a + w (b - a) by its exact range for
 * independent a, b and w in [0, 1] (see slrt_ia_lerp01). Pieces are joined. The
 * derivation is in docs/noise.md, "Range evaluation".
 */
#include "slrt/noise_ia.h"
#include "slrt/noise_split.h"

#include <stddef.h>

#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#endif

static slrt_interval unitInterval(void) { return slrt_ia_make(0.0, 1.0); }

/* The exact range of (1 - w) a + w b over a in A, b in B, w in W subset of [0, 1]:
 * for a fixed w it is nondecreasing in a and b, so the minimum is at (A.lo, B.lo)
 * and the maximum at (A.hi, B.hi); over w each is linear, so it is taken at the end s
 * of W that the sign of B.lo - A.lo (B.hi - A.hi) selects (round to nearest keeps the
 * sign of a difference, and gives 0 only for equal operands). With d = b - a,
 * p = fl(s fl(d)) and v = fl(a + p):  |v - (a + s d)| <= u |v| (1 + u) + 2.0001 u |p|
 * + 1.0001 eta  (u = 2^-53, eta = 2^-1075 for an underflowing product;
 * docs/noise.md, "Range evaluation"). slrt_dn(v) takes off 2 u |v| + 2^-1022, and
 * |p| 2^-51 = 4 u |p| the rest; the outer slrt_dn covers that subtraction's rounding.
 * About fifteen flops where the interval formulation took some forty (the IA noise,
 * the mixed noise's hull, was 40 % of eroded's AA time and this a fifth). Noise values
 * are finite; a NaN from anything else gives the entire line. */
slrt_interval slrt_ia_lerp01(slrt_interval a, slrt_interval b, slrt_interval w) {
  return slrt_noise_lerp01(a, b, w);
}

/* s(t) = 3t^2 - 2t^3 is increasing on [0, 1]. */
static slrt_interval weightRange(slrt_interval t) {
  slrt_interval w =
      slrt_ia_make(slrt_ia_hermite_pt(t.lo).lo, slrt_ia_hermite_pt(t.hi).hi);
  return slrt_ia_intersect(w, unitInterval());
}

slrt_interval slrt_ia_noise_cell_poly(int dims, const slrt_interval t[],
                                      const double grad[][4], const double scalar[]) {
  slrt_interval vals[16];
  int n = 1 << dims, v, k, stride;
  for (v = 0; v < n; ++v) {
    slrt_interval f = slrt_ia_point(scalar[v]);
    for (k = 0; k < dims; ++k) {
      slrt_interval local = slrt_ia_addc(t[k], -(double)((v >> k) & 1));
      f = slrt_ia_add(f, slrt_noise_ia_scale(local, grad[v][k]));
    }
    vals[v] = f;
  }
  for (k = 0, stride = 1; k < dims; ++k, stride <<= 1) {
    slrt_interval w = weightRange(t[k]);
    for (v = 0; v < n; v += 2 * stride)
      vals[v] = slrt_noise_lerp01(vals[v], vals[v + stride], w);
  }
  return vals[0];
}

/* s'(t) = 6t(1 - t) over t subset of [0, 1], within [0, 3/2]. */
static slrt_interval weightSlopeRange(slrt_interval t) {
  slrt_interval d = slrt_noise_ia_scale(
      slrt_noise_ia_mul(t, slrt_ia_sub(slrt_ia_point(1.0), t)), 6.0);
  return slrt_ia_intersect(d, slrt_ia_make(0.0, 1.5));
}

/* Forward-mode derivative of the cell polynomial in IA: along with each value of
 * the interpolation tree, its partial derivatives. Interpolating a and b along
 * axis j with w = s(t_j): d/dt_k = a_k + w (b_k - a_k) + [k == j] s'(t_j) (b - a). */
static void cellGradient(int dims, const slrt_interval t[], const double grad[][4],
                         const double scalar[], slrt_interval g[]) {
  slrt_interval vals[16], der[16][4];
  int n = 1 << dims, v, k, j, stride;
  for (v = 0; v < n; ++v) {
    slrt_interval f = slrt_ia_point(scalar[v]);
    for (k = 0; k < dims; ++k) {
      f = slrt_ia_add(f, slrt_noise_ia_scale(slrt_ia_addc(t[k], -(double)((v >> k) & 1)),
                                       grad[v][k]));
      der[v][k] = slrt_ia_point(grad[v][k]);
    }
    vals[v] = f;
  }
  for (j = 0, stride = 1; j < dims; ++j, stride <<= 1) {
    slrt_interval w = weightRange(t[j]), dw = weightSlopeRange(t[j]);
    for (v = 0; v < n; v += 2 * stride) {
      int b = v + stride;
      for (k = 0; k < dims; ++k) {
        slrt_interval d = slrt_noise_lerp01(der[v][k], der[b][k], w);
        if (k == j)
          d = slrt_ia_add(d, slrt_noise_ia_mul(dw, slrt_ia_sub(vals[b], vals[v])));
        der[v][k] = d;
      }
      vals[v] = slrt_noise_lerp01(vals[v], vals[b], w);
    }
  }
  for (k = 0; k < dims; ++k)
    g[k] = der[0][k];
}

int slrt_ia_noise_gradient(int dims, const slrt_interval x[], const double period[],
                           int channel, slrt_interval g[]) {
  double lo[SLRT_NOISE_MAX_DIMS], hi[SLRT_NOISE_MAX_DIMS], cell[SLRT_NOISE_MAX_DIMS];
  double grad[16][4], scalar[16];
  slrt_interval t[SLRT_NOISE_MAX_DIMS], gp[SLRT_NOISE_MAX_DIMS];
  slrt_noise_split split;
  int k, piece;
  for (k = 0; k < dims; ++k) {
    lo[k] = x[k].lo;
    hi[k] = x[k].hi;
  }
  if (!slrt_noise_split_box(dims, lo, hi, &split))
    return 0;
  for (piece = 0; piece < split.pieces; ++piece) {
    for (k = 0; k < dims; ++k) {
      cell[k] = slrt_noise_piece_cell(&split, piece, k);
      slrt_noise_piece_t(lo[k], hi[k], cell[k], &t[k].lo, &t[k].hi);
    }
    slrt_noise_cell_data(dims, cell, period, channel, grad, scalar);
    cellGradient(dims, t, (const double(*)[4])grad, scalar, gp);
    for (k = 0; k < dims; ++k)
      g[k] = piece == 0 ? gp[k] : slrt_ia_hull(g[k], gp[k]);
  }
  return 1;
}

static slrt_interval fullSigned(int dims) {
  double b = slrt_noise_bound(dims);
  return slrt_ia_make(-b, b);
}

/* The subdivided Taylor enclosure over the box x (slrt_noise_area_signed with the
 * two widest axes as the square it cuts and the others as the residual box):
 * E + sum_k b_k (x_k - c_k). Returns 0 when the box is not splittable. */
static int taylorRange(int dims, const slrt_interval x[], const double period[],
                       int channel, slrt_interval *out, double *widest,
                       slrt_interval grad[]) {
  slrt_noise_area area;
  slrt_interval E;
  double b[SLRT_NOISE_MAX_DIMS], rad[SLRT_NOISE_MAX_DIMS];
  int k, k0, k1;
  area.dims = dims;
  *widest = 0.0;
  for (k = 0; k < dims; ++k) {
    area.c[k] = slrt_ia_mid(x[k]);
    rad[k] = slrt_ia_rad(x[k]);
    if (!(rad[k] < 0x1p52))
      return 0;
    *widest = rad[k] > *widest ? rad[k] : *widest;
  }
  slrt_noise_two_largest(rad, dims, &k0, &k1);
  for (k = 0; k < dims; ++k) {
    area.a[k][0] = k == k0 ? rad[k] : 0.0;
    area.a[k][1] = k == k1 ? rad[k] : 0.0;
    area.rho[k] = k == k0 || k == k1 ? 0.0 : rad[k];
  }
  if (!slrt_noise_area_signed(&area, period, channel, b, &E, grad))
    return 0;
  for (k = 0; k < dims; ++k)
    if (b[k] != 0.0)
      E = slrt_ia_add(E, slrt_noise_ia_scale(slrt_ia_make(slrt_dn(x[k].lo - area.c[k]),
                                                          slrt_up(x[k].hi - area.c[k])),
                                             b[k]));
  *out = E;
  return 1;
}

slrt_interval slrt_ia_noise_signed(int dims, const slrt_interval x[],
                                   const double period[], int channel) {
  slrt_interval taylor;
  double widest;
  if (taylorRange(dims, x, period, channel, &taylor, &widest, NULL)) {
    taylor = slrt_ia_intersect(taylor, fullSigned(dims));
    /* Small boxes: the Taylor form is much tighter than the split interval evaluation
     * (docs/noise.md); from a quarter cell on, intersect the two. */
    if (widest < 0.125)
      return taylor;
    return slrt_ia_intersect(taylor, slrt_ia_noise_split_signed(dims, x, period, channel));
  }
  return slrt_ia_noise_split_signed(dims, x, period, channel);
}

slrt_interval slrt_ia_noise_split_signed(int dims, const slrt_interval x[],
                                         const double period[], int channel) {
  double lo[SLRT_NOISE_MAX_DIMS], hi[SLRT_NOISE_MAX_DIMS], cell[SLRT_NOISE_MAX_DIMS];
  double grad[16][4], scalar[16];
  slrt_interval t[SLRT_NOISE_MAX_DIMS], result = {0.0, 0.0};
  slrt_noise_split split;
  int k, piece;
  for (k = 0; k < dims; ++k) {
    lo[k] = x[k].lo;
    hi[k] = x[k].hi;
  }
  if (!slrt_noise_split_box(dims, lo, hi, &split))
    return fullSigned(dims);
  for (piece = 0; piece < split.pieces; ++piece) {
    slrt_interval r;
    for (k = 0; k < dims; ++k) {
      cell[k] = slrt_noise_piece_cell(&split, piece, k);
      slrt_noise_piece_t(lo[k], hi[k], cell[k], &t[k].lo, &t[k].hi);
    }
    slrt_noise_cell_data(dims, cell, period, channel, grad, scalar);
    r = slrt_ia_noise_cell_poly(dims, t, (const double(*)[4])grad, scalar);
    result = piece == 0 ? r : slrt_ia_hull(result, r);
  }
  return slrt_ia_intersect(result, fullSigned(dims));
}

slrt_interval slrt_ia_noise_map(int dims, slrt_interval n) {
  slrt_interval m =
      slrt_ia_addc(slrt_ia_div(n, slrt_ia_point(2.0 * slrt_noise_bound(dims))), 0.5);
  return slrt_ia_intersect(m, unitInterval());
}

static slrt_interval mappedRange(int dims, const slrt_interval x[], const double period[],
                                 int channel) {
  return slrt_ia_noise_map(dims, slrt_ia_noise_signed(dims, x, period, channel));
}

static slrt_interval3 mappedRange3(int dims, const slrt_interval x[],
                                   const double period[]) {
  return slrt_ia3_make(mappedRange(dims, x, period, 0), mappedRange(dims, x, period, 1),
                       mappedRange(dims, x, period, 2));
}

slrt_interval slrt_ia_noise1(slrt_interval x) { return mappedRange(1, &x, NULL, 0); }

slrt_interval slrt_ia_noise2(slrt_interval x, slrt_interval y) {
  slrt_interval a[2] = {x, y};
  return mappedRange(2, a, NULL, 0);
}

slrt_interval slrt_ia_noise3(slrt_interval3 p) {
  slrt_interval a[3] = {p.x, p.y, p.z};
  return mappedRange(3, a, NULL, 0);
}

slrt_interval slrt_ia_noise4(slrt_interval3 p, slrt_interval t) {
  slrt_interval a[4] = {p.x, p.y, p.z, t};
  return mappedRange(4, a, NULL, 0);
}

slrt_interval3 slrt_ia_vnoise1(slrt_interval x) { return mappedRange3(1, &x, NULL); }

slrt_interval3 slrt_ia_vnoise2(slrt_interval x, slrt_interval y) {
  slrt_interval a[2] = {x, y};
  return mappedRange3(2, a, NULL);
}

slrt_interval3 slrt_ia_vnoise3(slrt_interval3 p) {
  slrt_interval a[3] = {p.x, p.y, p.z};
  return mappedRange3(3, a, NULL);
}

slrt_interval3 slrt_ia_vnoise4(slrt_interval3 p, slrt_interval t) {
  slrt_interval a[4] = {p.x, p.y, p.z, t};
  return mappedRange3(4, a, NULL);
}

slrt_interval slrt_ia_pnoise1(slrt_interval x, double px) {
  double q = slrt_noise_period(px);
  return mappedRange(1, &x, &q, 0);
}

slrt_interval slrt_ia_pnoise2(slrt_interval x, slrt_interval y, double px, double py) {
  slrt_interval a[2] = {x, y};
  double q[2];
  q[0] = slrt_noise_period(px);
  q[1] = slrt_noise_period(py);
  return mappedRange(2, a, q, 0);
}

static void periods3(slrt_vec3 period, double q[]) {
  q[0] = slrt_noise_period(period.x);
  q[1] = slrt_noise_period(period.y);
  q[2] = slrt_noise_period(period.z);
}

slrt_interval slrt_ia_pnoise3(slrt_interval3 p, slrt_vec3 period) {
  slrt_interval a[3] = {p.x, p.y, p.z};
  double q[3];
  periods3(period, q);
  return mappedRange(3, a, q, 0);
}

slrt_interval slrt_ia_pnoise4(slrt_interval3 p, slrt_interval t, slrt_vec3 period,
                              double tperiod) {
  slrt_interval a[4] = {p.x, p.y, p.z, t};
  double q[4];
  periods3(period, q);
  q[3] = slrt_noise_period(tperiod);
  return mappedRange(4, a, q, 0);
}

slrt_interval3 slrt_ia_vpnoise3(slrt_interval3 p, slrt_vec3 period) {
  slrt_interval a[3] = {p.x, p.y, p.z};
  double q[3];
  periods3(period, q);
  return mappedRange3(3, a, q);
}

/* ---- cellnoise --------------------------------------------------------------- */

/* Number of cells [k, k+1) that [lo, hi] meets, as a double (may be huge). */
static double cellSpan(slrt_interval x) { return floor(x.hi) - floor(x.lo) + 1.0; }

slrt_interval slrt_ia_cellnoise_nd(int dims, const slrt_interval x[], int channel) {
  double count = 1.0, first[SLRT_NOISE_MAX_DIMS], span[SLRT_NOISE_MAX_DIMS];
  double lo = 1.0, hi = 0.0;
  long n, i;
  int k;
  for (k = 0; k < dims; ++k) {
    if (!(fabs(x[k].lo) < 0x1p52 && fabs(x[k].hi) < 0x1p52 && x[k].lo <= x[k].hi))
      return unitInterval();
    first[k] = floor(x[k].lo);
    span[k] = cellSpan(x[k]);
    count *= span[k];
  }
  if (count > SLRT_CELLNOISE_MAX_CELLS)
    return unitInterval();
  n = (long)count;
  for (i = 0; i < n; ++i) {
    uint32_t c[SLRT_NOISE_MAX_DIMS];
    long rest = i;
    double v;
    for (k = 0; k < dims; ++k) {
      long s = (long)span[k];
      c[k] = slrt_noise_lattice_coord(first[k] + (double)(rest % s), 0.0);
      rest /= s;
    }
    v = slrt_cellnoise_value(dims, c, channel);
    lo = v < lo ? v : lo;
    hi = v > hi ? v : hi;
  }
  return slrt_ia_make(lo, hi);
}

slrt_interval slrt_ia_cellnoise1(slrt_interval x) {
  return slrt_ia_cellnoise_nd(1, &x, 0);
}

slrt_interval slrt_ia_cellnoise2(slrt_interval x, slrt_interval y) {
  slrt_interval a[2] = {x, y};
  return slrt_ia_cellnoise_nd(2, a, 0);
}

slrt_interval slrt_ia_cellnoise3(slrt_interval3 p) {
  slrt_interval a[3] = {p.x, p.y, p.z};
  return slrt_ia_cellnoise_nd(3, a, 0);
}

slrt_interval slrt_ia_cellnoise4(slrt_interval3 p, slrt_interval t) {
  slrt_interval a[4] = {p.x, p.y, p.z, t};
  return slrt_ia_cellnoise_nd(4, a, 0);
}

slrt_interval3 slrt_ia_vcellnoise3(slrt_interval3 p) {
  slrt_interval a[3] = {p.x, p.y, p.z};
  return slrt_ia3_make(slrt_ia_cellnoise_nd(3, a, 0), slrt_ia_cellnoise_nd(3, a, 1),
                       slrt_ia_cellnoise_nd(3, a, 2));
}

/* ---- filterstep ---------------------------------------------------------------- */

/* filterstep_box(e, s, w) = clamp((s + w/2 - e) / w, 0, 1) is nondecreasing in s and
 * nonincreasing in e; for w <= 0 it is step(e, s), nondecreasing in s - e. */
slrt_interval slrt_ia_filterstep_box(slrt_interval edge, slrt_interval s, double width) {
  slrt_interval r;
  if (!(width > 0.0)) {
    double lo = s.lo < edge.hi ? 0.0 : 1.0, hi = s.hi < edge.lo ? 0.0 : 1.0;
    return slrt_ia_make(lo, hi);
  }
  r = slrt_ia_sub(slrt_ia_add(s, slrt_noise_ia_scale(slrt_ia_point(width), 0.5)), edge);
  r = slrt_ia_div(r, slrt_ia_point(width));
  return slrt_ia_make(slrt_max(0.0, slrt_min(r.lo, 1.0)),
                      slrt_max(0.0, slrt_min(r.hi, 1.0)));
}

/* ---- derivatives for --deriv=ad ------------------------------------------------ */

/* The signed gradient over the box scaled by 1 / (2 B_dims) (the map is affine in
   N: 0.5 + N / (2 B) never reaches its clamp since |N| < B); entire when the box
   cannot be split into at most two cells per axis. */
static int mappedGradient(int dims, const slrt_interval x[], slrt_interval g[],
                          int taylor) {
  int k;
  slrt_interval twoB = slrt_ia_scale(slrt_ia_point(slrt_noise_bound(dims)), 2.0);
  slrt_interval value, split[SLRT_NOISE_MAX_DIMS];
  double widest;
  /* The Taylor pieces' gradient enclosure; from a quarter cell on, intersected with
   * the interval forward-mode gradient of the split evaluation. */
  if (taylor && taylorRange(dims, x, NULL, 0, &value, &widest, g)) {
    if (widest >= 0.125 && slrt_ia_noise_gradient(dims, x, NULL, 0, split))
      for (k = 0; k < dims; ++k)
        g[k] = slrt_ia_intersect(g[k], split[k]);
    for (k = 0; k < dims; ++k)
      g[k] = slrt_ia_div(g[k], twoB);
    return 1;
  }
  if (!slrt_ia_noise_gradient(dims, x, NULL, 0, g)) {
    for (k = 0; k < dims; ++k)
      g[k] = slrt_ia_entire();
    return 0;
  }
  for (k = 0; k < dims; ++k)
    g[k] = slrt_ia_div(g[k], twoB);
  return 1;
}

slrt_interval slrt_ia_noise1_grad(slrt_interval x) {
  slrt_interval g[1];
  mappedGradient(1, &x, g, 1);
  return g[0];
}

slrt_interval3 slrt_ia_noise3_grad(slrt_interval3 p) {
  slrt_interval a[3] = {p.x, p.y, p.z}, g[3];
  mappedGradient(3, a, g, 1);
  return slrt_ia3_make(g[0], g[1], g[2]);
}

/* Point mode keeps the forward-mode interval gradient at the point (its midpoint), so
 * point results do not change with the range methods. */
double slrt_noise1_grad(double x) {
  slrt_interval p = slrt_ia_point(x), g[1];
  mappedGradient(1, &p, g, 0);
  return slrt_ia_mid(g[0]);
}

slrt_vec3 slrt_noise3_grad(slrt_vec3 p) {
  slrt_interval a[3] = {slrt_ia_point(p.x), slrt_ia_point(p.y), slrt_ia_point(p.z)}, g[3];
  mappedGradient(3, a, g, 0);
  return slrt_v3(slrt_ia_mid(g[0]), slrt_ia_mid(g[1]), slrt_ia_mid(g[2]));
}
