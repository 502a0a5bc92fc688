/* noise_aa.c -- noise, pnoise and cellnoise on affine forms.
 *
 * The per-type functions come from slrt/noise_aa_impl.h, instantiated for the
 * bounded types slrt_aa2, slrt_aa4, slrt_aa8 and the full type slrt_aaf. This file
 * holds what they share: the affine interpolation weight, and the per-piece work for
 * boxes over several cells -- the paper's split-and-join and the gradient enclosure
 * of the mean-value form -- evaluated on private slrt_aa4 forms (one symbol per
 * axis, so the uses of one coordinate inside the polynomial stay correlated) and
 * intersected with the interval evaluation. See slrt/noise_aa.h and docs/noise.md.
 */
#include "slrt/noise_aa.h"
#include "slrt/noise_split.h"

#include <math.h>
#include <stddef.h>

#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#endif

static slrt_aa4 cellPolyAA4(int dims, const slrt_aa4 t[], const double grad[][4],
                            const double scalar[]);

/* Linear enclosure of the interpolation weight s(t) = 3t^2 - 2t^3 for t in [a, b]
 * (clipped to [0, 1], where the true t lies), always with the tangent slope so that
 * the weight stays correlated with t. Taylor about the double m = mid, exactly
 * (the third derivative is the constant -12):
 *   s(t) = s(m) + s'(m) d + (3 - 6m) d^2 - 2 d^3,   d = t - m, |d| <= rho.
 * With the rounded slope alpha ~ s'(m):
 *   s(t) in alpha (t - x0) + s(m) + alpha (x0 - m) + (s'(m) - alpha) [-rho, rho]
 *           + (3 - 6m) [0, rho^2] + [-2 rho^3, 2 rho^3],
 * all terms enclosed in interval arithmetic (docs/noise.md, "Affine weights"). */
slrt_lin slrt_noise_weight_lin(double x0, double a, double b) {
  double lo = a > 0.0 ? a : 0.0, hi = b < 1.0 ? b : 1.0, m, rho, alpha;
  slrt_interval M, sm, dsm, band, rho2, rho3, e;
  slrt_lin l;
  if (!(lo <= hi))
    return slrt_lin_const(slrt_ia_make(0.0, 1.0));
  m = 0.5 * lo + 0.5 * hi;
  rho = slrt_max(slrt_up(hi - m), slrt_up(m - lo));
  M = slrt_ia_point(m);
  sm = slrt_noise_ia_mul(slrt_ia_sqr(M),
                         slrt_ia_sub(slrt_ia_point(3.0), slrt_noise_ia_scale(M, 2.0)));
  dsm = slrt_noise_ia_scale(slrt_noise_ia_mul(M, slrt_ia_sub(slrt_ia_point(1.0), M)),
                            6.0);
  alpha = slrt_ia_mid(dsm);
  rho2 = slrt_ia_sqr(slrt_ia_make(-rho, rho));
  rho3 = slrt_noise_ia_mul(rho2, slrt_ia_make(-rho, rho));
  band = slrt_noise_ia_mul(slrt_ia_sub(slrt_ia_point(3.0), slrt_noise_ia_scale(M, 6.0)),
                           rho2);
  e = slrt_ia_add(sm, slrt_noise_ia_mul(slrt_ia_point(alpha),
                                        slrt_ia_sub(slrt_ia_point(x0), M)));
  e = slrt_ia_add(e, slrt_noise_ia_mul(slrt_ia_sub(dsm, slrt_ia_point(alpha)),
                                       slrt_ia_make(-rho, rho)));
  e = slrt_ia_add(e, band);
  e = slrt_ia_add(e, slrt_noise_ia_scale(rho3, 2.0));
  l.alpha = alpha;
  l.c = slrt_ia_mid(e);
  l.d = slrt_ia_rad(e);
  return l;
}

/* The range of N over one piece (local coordinates t in [tlo, thi] of one cell):
 * affine evaluation on private symbols, intersected with the interval evaluation. */
static slrt_interval pieceRange(int dims, const slrt_interval t[], const double grad[][4],
                                const double scalar[]) {
  slrt_aa4 ta[SLRT_NOISE_MAX_DIMS];
  int k;
  for (k = 0; k < dims; ++k)
    ta[k] = slrt_aa4_input(slrt_ia_mid(t[k]), slrt_ia_rad(t[k]), k);
  return slrt_ia_intersect(slrt_aa4_range(cellPolyAA4(dims, ta, grad, scalar)),
                           slrt_ia_noise_cell_poly(dims, t, grad, scalar));
}

/* The paper: restrict the box to every covered cell, evaluate, join the ranges. */
static slrt_interval slrt_noise_join_aa(int dims, const slrt_interval X[],
                                        const double period[], int channel) {
  double lo[SLRT_NOISE_MAX_DIMS], hi[SLRT_NOISE_MAX_DIMS], cell[SLRT_NOISE_MAX_DIMS];
  double grad[16][4], scalar[16], b = slrt_noise_bound(dims);
  slrt_interval t[SLRT_NOISE_MAX_DIMS], result = {0.0, 0.0};
  slrt_noise_split split;
  int k, piece;
  for (k = 0; k < dims; ++k) {
    lo[k] = X[k].lo;
    hi[k] = X[k].hi;
  }
  if (!slrt_noise_split_box(dims, lo, hi, &split))
    return slrt_ia_make(-b, b);
  for (piece = 0; piece < split.pieces; ++piece) {
    slrt_interval r;
    for (k = 0; k < dims; ++k) {
      cell[k] = slrt_noise_piece_cell(&split, piece, k);
      slrt_noise_piece_t(lo[k], hi[k], cell[k], &t[k].lo, &t[k].hi);
    }
    slrt_noise_cell_data(dims, cell, period, channel, grad, scalar);
    r = pieceRange(dims, t, (const double(*)[4])grad, scalar);
    result = piece == 0 ? r : slrt_ia_hull(result, r);
  }
  return slrt_ia_intersect(result, slrt_ia_make(-b, b));
}

/* Forward-mode derivative of the cell polynomial on private affine forms: with
 * each interpolated value its partials; along axis j with w = s(t_j),
 * d/dt_k [a + w (b - a)] = a_k + w (b_k - a_k) + [k == j] s'(t_j) (b - a),
 * s'(t) = 6 (t - t^2). Returns the ranges of dN/dt_k over the piece. */
static void pieceGradientAA(int dims, const slrt_interval t[], const double grad[][4],
                            const double scalar[], slrt_interval g[]) {
  slrt_aa4 ta[SLRT_NOISE_MAX_DIMS], vals[16], der[16][4];
  int n = 1 << dims, v, k, j, stride;
  for (k = 0; k < dims; ++k)
    ta[k] = slrt_aa4_input(slrt_ia_mid(t[k]), slrt_ia_rad(t[k]), k);
  for (v = 0; v < n; ++v) {
    double c = scalar[v];
    slrt_aa4 f;
    for (k = 0; k < dims; ++k)
      c -= grad[v][k] * (double)((v >> k) & 1);
    f = slrt_aa4_const(c);
    for (k = 0; k < dims; ++k) {
      if (grad[v][k] != 0.0)
        f = slrt_aa4_add(f, slrt_aa4_scale(ta[k], grad[v][k]));
      der[v][k] = slrt_aa4_const(grad[v][k]);
    }
    vals[v] = f;
  }
  for (j = 0, stride = 1; j < dims; ++j, stride <<= 1) {
    slrt_interval tr = slrt_aa4_range(ta[j]);
    slrt_aa4 w = slrt_aa4_lin(ta[j], slrt_noise_weight_lin(ta[j].c, tr.lo, tr.hi));
    slrt_aa4 dw = slrt_aa4_scale(slrt_aa4_sub(ta[j], slrt_aa4_mul(ta[j], ta[j])), 6.0);
    for (v = 0; v < n; v += 2 * stride) {
      int b = v + stride;
      slrt_aa4 diff = slrt_aa4_sub(vals[b], vals[v]);
      for (k = 0; k < dims; ++k) {
        slrt_aa4 d = slrt_aa4_add(
            der[v][k], slrt_aa4_mul(w, slrt_aa4_sub(der[b][k], der[v][k])));
        if (k == j)
          d = slrt_aa4_add(d, slrt_aa4_mul(dw, diff));
        der[v][k] = d;
      }
      vals[v] = slrt_aa4_add(vals[v], slrt_aa4_mul(w, diff));
    }
  }
  for (k = 0; k < dims; ++k)
    g[k] = slrt_aa4_range(der[0][k]);
}

/* Enclosure of dN/dx over a box of at most two cells per axis: the hull of the
 * pieces' affine gradient ranges, intersected with the interval enclosure.
 * Returns 0 when the box is not splittable. */
static int slrt_noise_gradient_aa(int dims, const slrt_interval X[],
                                  const double period[], int channel, slrt_interval g[]) {
  double lo[SLRT_NOISE_MAX_DIMS], hi[SLRT_NOISE_MAX_DIMS], cell[SLRT_NOISE_MAX_DIMS];
  double grad[16][4], scalar[16];
  slrt_interval t[SLRT_NOISE_MAX_DIMS], gp[SLRT_NOISE_MAX_DIMS], gi[SLRT_NOISE_MAX_DIMS];
  slrt_noise_split split;
  int k, piece;
  if (!slrt_ia_noise_gradient(dims, X, period, channel, gi))
    return 0;
  for (k = 0; k < dims; ++k) {
    lo[k] = X[k].lo;
    hi[k] = X[k].hi;
  }
  if (!slrt_noise_split_box(dims, lo, hi, &split))
    return 0;
  for (piece = 0; piece < split.pieces; ++piece) {
    for (k = 0; k < dims; ++k) {
      cell[k] = slrt_noise_piece_cell(&split, piece, k);
      slrt_noise_piece_t(lo[k], hi[k], cell[k], &t[k].lo, &t[k].hi);
    }
    slrt_noise_cell_data(dims, cell, period, channel, grad, scalar);
    pieceGradientAA(dims, t, (const double(*)[4])grad, scalar, gp);
    for (k = 0; k < dims; ++k)
      g[k] = piece == 0 ? gp[k] : slrt_ia_hull(g[k], gp[k]);
  }
  for (k = 0; k < dims; ++k)
    g[k] = slrt_ia_intersect(g[k], gi[k]);
  return 1;
}

/* The noise input set of bounded forms (slots 0 .. K-1 and the error r): the two
 * slots of largest total weight over the axes are the square slrt_noise_area_signed
 * cuts, the other slots and r the residual box (a sum raised for its rounding by a
 * relative factor: slrt_up on an exact 0 would make subnormal operands, which cost a
 * microcode assist per operation on x86). */
#define SLRT_NOISE_AREA_BOUNDED(T, P, K)                                                  \
  static void P##area(int dims, const T x[], slrt_noise_area *a) {                         \
    double w[K];                                                                           \
    int i, k, i0, i1;                                                                      \
    for (i = 0; i < K; ++i) {                                                              \
      w[i] = 0.0;                                                                          \
      for (k = 0; k < dims; ++k)                                                           \
        w[i] += fabs(x[k].x[i]);                                                           \
    }                                                                                      \
    slrt_noise_two_largest(w, K, &i0, &i1);                                                \
    a->dims = dims;                                                                        \
    for (k = 0; k < dims; ++k) {                                                           \
      double rho = x[k].r;                                                                 \
      for (i = 0; i < K; ++i)                                                              \
        if (i != i0 && i != i1)                                                            \
          rho += fabs(x[k].x[i]);                                                          \
      rho *= 1.0 + 0x1p-49; /* K - 1 roundings of a sum of nonnegative terms */            \
      a->c[k] = x[k].c;                                                                    \
      a->a[k][0] = x[k].x[i0];                                                             \
      a->a[k][1] = x[k].x[i1];                                                             \
      a->rho[k] = rho;                                                                     \
    }                                                                                      \
  }
/* mid + sum_k b_k (x_k - x_k.c) + [-rad, rad] on bounded forms in one pass: each
 * slot's sum of dims products rounds by at most 2 dims u of the sum of magnitudes
 * (2^-49 covers dims <= 4), which goes to r with the scaled errors and rad. */
#define SLRT_NOISE_LINCOMB_BOUNDED(T, P, K)                                               \
  static T P##lincomb(int dims, const T x[], const double b[], double mid, double rad) { \
    T z;                                                                                   \
    double err = rad;                                                                      \
    int i, k;                                                                              \
    z.c = mid;                                                                             \
    for (i = 0; i < K; ++i) {                                                              \
      double sum = 0.0, mag = 0.0;                                                         \
      for (k = 0; k < dims; ++k) {                                                         \
        sum += b[k] * x[k].x[i];                                                           \
        mag += fabs(b[k] * x[k].x[i]);                                                     \
      }                                                                                    \
      z.x[i] = sum;                                                                        \
      err += mag * 0x1p-49;                                                                \
    }                                                                                      \
    for (k = 0; k < dims; ++k)                                                             \
      err += fabs(b[k]) * x[k].r;                                                          \
    z.r = err > 0.0 ? slrt_up(err * (1.0 + 0x1p-48)) : 0.0;                               \
    return z;                                                                              \
  }
SLRT_NOISE_LINCOMB_BOUNDED(slrt_aa2, slrt_aa2_, 2)
SLRT_NOISE_LINCOMB_BOUNDED(slrt_aa4, slrt_aa4_, 4)
SLRT_NOISE_LINCOMB_BOUNDED(slrt_aa8, slrt_aa8_, 8)

/* The same with the full type's operations (symbols matched by id). */
static slrt_aaf slrt_aaf_lincomb(int dims, const slrt_aaf x[], const double b[],
                                 double mid, double rad) {
  slrt_aaf z = slrt_aaf_const(mid);
  int k;
  for (k = 0; k < dims; ++k)
    if (b[k] != 0.0)
      z = slrt_aaf_add(z, slrt_aaf_scale(slrt_aaf_addc(x[k], -x[k].c), b[k]));
  if (rad != 0.0)
    z = slrt_aaf_add(z, slrt_aaf_from_interval(slrt_ia_make(-rad, rad)));
  return z;
}

SLRT_NOISE_AREA_BOUNDED(slrt_aa2, slrt_aa2_, 2)
SLRT_NOISE_AREA_BOUNDED(slrt_aa4, slrt_aa4_, 4)
SLRT_NOISE_AREA_BOUNDED(slrt_aa8, slrt_aa8_, 8)

/* The same for full forms: symbols are matched by id across the axes. */
static void slrt_aaf_area(int dims, const slrt_aaf x[], slrt_noise_area *a) {
  unsigned ids[SLRT_NOISE_MAX_DIMS * SLRT_AAF_CAP];
  double w[SLRT_NOISE_MAX_DIMS * SLRT_AAF_CAP];
  int n = 0, i, j, k, i0, i1;
  for (k = 0; k < dims; ++k)
    for (i = 0; i < x[k].n; ++i) {
      for (j = 0; j < n && ids[j] != x[k].id[i]; ++j)
        ;
      if (j == n) {
        ids[n] = x[k].id[i];
        w[n++] = 0.0;
      }
      w[j] += fabs(x[k].x[i]);
    }
  slrt_noise_two_largest(w, n, &i0, &i1);
  a->dims = dims;
  for (k = 0; k < dims; ++k) {
    double rho = x[k].r;
    a->c[k] = x[k].c;
    a->a[k][0] = a->a[k][1] = 0.0;
    for (i = 0; i < x[k].n; ++i) {
      if (i0 >= 0 && x[k].id[i] == ids[i0])
        a->a[k][0] = x[k].x[i];
      else if (i1 >= 0 && x[k].id[i] == ids[i1])
        a->a[k][1] = x[k].x[i];
      else
        rho += fabs(x[k].x[i]);
    }
    /* at most SLRT_AAF_CAP roundings of a sum of nonnegative terms */
    a->rho[k] = rho * (1.0 + 0x1p-46);
  }
}

#define SLRT_NAK_T slrt_aa2
#define SLRT_NAK_T3 slrt_aa2_3
#define SLRT_NAK(name) slrt_aa2_##name
#define SLRT_NAK3(name) slrt_aa2_3_##name
#include "slrt/noise_aa_impl.h"
#undef SLRT_NAK_T
#undef SLRT_NAK_T3
#undef SLRT_NAK
#undef SLRT_NAK3

#define SLRT_NAK_T slrt_aa4
#define SLRT_NAK_T3 slrt_aa4_3
#define SLRT_NAK(name) slrt_aa4_##name
#define SLRT_NAK3(name) slrt_aa4_3_##name
#include "slrt/noise_aa_impl.h"
#undef SLRT_NAK_T
#undef SLRT_NAK_T3
#undef SLRT_NAK
#undef SLRT_NAK3

#define SLRT_NAK_T slrt_aa8
#define SLRT_NAK_T3 slrt_aa8_3
#define SLRT_NAK(name) slrt_aa8_##name
#define SLRT_NAK3(name) slrt_aa8_3_##name
#include "slrt/noise_aa_impl.h"
#undef SLRT_NAK_T
#undef SLRT_NAK_T3
#undef SLRT_NAK
#undef SLRT_NAK3

#define SLRT_NAK_T slrt_aaf
#define SLRT_NAK_T3 slrt_aaf_3
#define SLRT_NAK(name) slrt_aaf_##name
#define SLRT_NAK3(name) slrt_aaf_3_##name
#include "slrt/noise_aa_impl.h"
#undef SLRT_NAK_T
#undef SLRT_NAK_T3
#undef SLRT_NAK
#undef SLRT_NAK3

static slrt_aa4 cellPolyAA4(int dims, const slrt_aa4 t[], const double grad[][4],
                            const double scalar[]) {
  return slrt_aa4_cellPolyAA(dims, t, grad, scalar);
}
