/* noise_taylor.c -- the first-order (Taylor) enclosure of the signed noise over a box.
 *
 * For a box X of at most two lattice cells per axis and an expansion point p in X,
 * every x in X satisfies
 *
 *   N(x) = N(p) + grad N(p) . (x - p) + R,   |R| <= 1/2 sum_jk M_jk r_j r_k,
 *
 * with r_k >= |x_k - p_k| and M_jk >= |d^2 N / dx_j dx_k| on every piece of X (N is
 * C^1 and piecewise polynomial, so the integral form of Taylor's remainder holds along
 * the segment from p to x; docs/noise.md, "Taylor form"). N(p) and grad N(p) are
 * evaluated in double; their rounding errors are bounded a priori
 * (SLRT_NOISE_TAYLOR_VALUE_ERR, SLRT_NOISE_TAYLOR_GRAD_ERR) and added to the
 * remainder. M comes from the vertex data of each covered cell and the box's
 * local-coordinate range there (pieceHessian). The interval and affine noises build
 * their results from it: the affine one keeps the input symbols through the linear
 * part on boxes of any size up to two cells per axis.
 */
#include "slrt/noise_ia.h"
#include "slrt/noise_split.h"

#include <math.h>
#include <stddef.h>

#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#endif

#define SLRT_NOISE_INLINE static inline __attribute__((always_inline))

/* The value and gradient of the cell polynomial at t[] in [0, 1]^dims, in double,
 * forward mode (value first, in the order of slrt_noise_cell_poly). */
SLRT_NOISE_INLINE void centreValueGrad(int dims, const double t[], const double grad[][4],
                                   const double scalar[], double *value, double g[]) {
  double vals[16], der[16][4];
  int n = 1 << dims, v, k, j, stride;
  for (v = 0; v < n; ++v) {
    double f = scalar[v];
    for (k = 0; k < dims; ++k) {
      f += grad[v][k] * (t[k] - (double)((v >> k) & 1));
      der[v][k] = grad[v][k];
    }
    vals[v] = f;
  }
  for (j = 0, stride = 1; j < dims; ++j, stride <<= 1) {
    double w = t[j] * t[j] * (3.0 - 2.0 * t[j]);
    double dw = 6.0 * (t[j] * (1.0 - t[j]));
    for (v = 0; v < n; v += 2 * stride) {
      int b = v + stride;
      double diff = vals[b] - vals[v];
      for (k = 0; k < dims; ++k) {
        double d = der[v][k] + w * (der[b][k] - der[v][k]);
        if (k == j)
          d += dw * diff;
        der[v][k] = d;
      }
      vals[v] = vals[v] + w * diff;
    }
  }
  *value = vals[0];
  for (k = 0; k < dims; ++k)
    g[k] = der[0][k];
}

/* Plain double intervals for pieceHessian: every operation is evaluated to nearest;
 * the few ulps each result may lose are covered by the margin boxHessian adds (see
 * there). */
typedef struct {
  double lo, hi;
} nt_range;

SLRT_NOISE_INLINE nt_range ntPoint(double a) {
  nt_range r;
  r.lo = r.hi = a;
  return r;
}

/* The range of a + sum_k b_k t_k over t_k in [m_k - h_k, m_k + h_k]. */
SLRT_NOISE_INLINE nt_range ntLinear(int dims, double a, const double b[], const double m[],
                                    const double h[]) {
  double c = a, s = 0.0;
  nt_range r;
  int k;
  for (k = 0; k < dims; ++k) {
    c += b[k] * m[k];
    s += fabs(b[k]) * h[k];
  }
  r.lo = c - s;
  r.hi = c + s;
  return r;
}

/* The range of (1 - w) a + w b over a in A, b in B, w in W subset of [0, 1] (exact
 * range: nondecreasing in a and b, linear in w; see slrt_ia_lerp01). */
SLRT_NOISE_INLINE nt_range ntLerp(nt_range a, nt_range b, nt_range w) {
  double dl = b.lo - a.lo, dh = b.hi - a.hi;
  nt_range r;
  r.lo = a.lo + (dl >= 0 ? w.lo : w.hi) * dl;
  r.hi = a.hi + (dh >= 0 ? w.hi : w.lo) * dh;
  return r;
}

SLRT_NOISE_INLINE double ntMag(nt_range x) {
  double a = fabs(x.lo), b = fabs(x.hi);
  return a > b ? a : b;
}

/* Interpolation of vals[] (ranges at the vertices whose bits in `mask` are 0) along
 * every axis not in mask with the weight ranges S[i]: a convex combination. */
SLRT_NOISE_INLINE nt_range ntInterpolate(int dims, nt_range vals[], int mask,
                                         const nt_range S[]) {
  int n = 1 << dims, i, v;
  for (i = 0; i < dims; ++i) {
    int skip = mask | ((2 << i) - 1);
    if (mask & (1 << i))
      continue;
    for (v = 0; v < n; ++v)
      if ((v & skip) == 0)
        vals[v] = ntLerp(vals[v], vals[v | (1 << i)], S[i]);
  }
  return vals[0];
}

/* Upper bounds M[j][k] of |d^2 N / dt_j dt_k| over the local box [tlo, thi] of one
 * cell (docs/noise.md, "Taylor form"): with the edge differences D_j f = f_{v+e_j} -
 * f_v, D_j g and the face differences D_j D_k f of the vertex functions,
 *   H_jj = s''(t_j) I_j[D_j f] + 2 s'(t_j) I_j[D_j g_j],
 *   H_jk = s'(t_j) s'(t_k) I_jk[D_j D_k f] + s'(t_j) I_j[D_j g_k] + s'(t_k) I_k[D_k g_j],
 * where I_j (I_jk) is the interpolation over the axes other than j (j, k) with the
 * weights s(t_i): a convex combination, bounded here by interpolating the ranges of
 * the differences over the box with the ranges of the weights. For a small box this
 * is close to |H| at its centre. Magnitudes: the bounds of s', |s''| over the box. */
SLRT_NOISE_INLINE void pieceHessian(int dims, const double tlo[], const double thi[],
                                    const double grad[][4], const double scalar[],
                                    double M[4][4]) {
  double c[16], m[4], h[4], s1[4], s2[4], eg[4][4];
  nt_range S[4], vals[16];
  int n = 1 << dims, v, j, k, l;
  for (k = 0; k < dims; ++k) {
    double lo = tlo[k], hi = thi[k], a, b, t;
    m[k] = 0.5 * (lo + hi);
    h[k] = 0.5 * (hi - lo);
    S[k].lo = lo * lo * (3.0 - 2.0 * lo); /* s is increasing */
    S[k].hi = hi * hi * (3.0 - 2.0 * hi);
    /* max of s'(t) = 6t(1 - t) (concave, 3/2 at t = 1/2) and of |s''(t)| = |6 - 12t| */
    t = hi < 0.5 ? hi : (lo > 0.5 ? lo : 0.5);
    s1[k] = 6.0 * t * (1.0 - t);
    a = fabs(6.0 - 12.0 * lo);
    b = fabs(6.0 - 12.0 * hi);
    s2[k] = a > b ? a : b;
  }
  for (v = 0; v < n; ++v) {
    double cv = scalar[v];
    for (k = 0; k < dims; ++k)
      cv -= grad[v][k] * (double)((v >> k) & 1);
    c[v] = cv; /* exact: small dyadic rationals */
  }
  for (j = 0; j < dims; ++j) {
    int ej = 1 << j;
    nt_range If;
    for (v = 0; v < n; ++v)
      if (!(v & ej)) {
        double dg[4];
        for (l = 0; l < dims; ++l)
          dg[l] = grad[v | ej][l] - grad[v][l];
        vals[v] = ntLinear(dims, c[v | ej] - c[v], dg, m, h);
      }
    If = ntInterpolate(dims, vals, ej, S);
    for (k = 0; k < dims; ++k) {
      for (v = 0; v < n; ++v)
        if (!(v & ej))
          vals[v] = ntPoint(grad[v | ej][k] - grad[v][k]);
      eg[j][k] = ntMag(ntInterpolate(dims, vals, ej, S));
    }
    M[j][j] = s2[j] * ntMag(If) + 2.0 * s1[j] * eg[j][j];
  }
  for (j = 0; j < dims; ++j)
    for (k = j + 1; k < dims; ++k) {
      int ej = 1 << j, ek = 1 << k;
      for (v = 0; v < n; ++v)
        if (!(v & (ej | ek))) {
          double d2g[4];
          for (l = 0; l < dims; ++l)
            d2g[l] = grad[v | ej | ek][l] - grad[v | ej][l] - grad[v | ek][l] + grad[v][l];
          vals[v] = ntLinear(dims, c[v | ej | ek] - c[v | ej] - c[v | ek] + c[v], d2g, m, h);
        }
      M[j][k] = M[k][j] = s1[j] * s1[k] * ntMag(ntInterpolate(dims, vals, ej | ek, S)) +
                          s1[j] * eg[j][k] + s1[k] * eg[k][j];
    }
}

static void pieceHessianDims(int dims, const double tlo[], const double thi[],
                             const double grad[][4], const double scalar[],
                             double M[4][4]) {
  switch (dims) { /* a constant dims per case lets the compiler unroll */
  case 1:
    pieceHessian(1, tlo, thi, grad, scalar, M);
    break;
  case 2:
    pieceHessian(2, tlo, thi, grad, scalar, M);
    break;
  case 3:
    pieceHessian(3, tlo, thi, grad, scalar, M);
    break;
  default:
    pieceHessian(4, tlo, thi, grad, scalar, M);
    break;
  }
}

static void centreDims(int dims, const double t[], const double grad[][4],
                       const double scalar[], double *value, double g[]) {
  switch (dims) {
  case 1:
    centreValueGrad(1, t, grad, scalar, value, g);
    break;
  case 2:
    centreValueGrad(2, t, grad, scalar, value, g);
    break;
  case 3:
    centreValueGrad(3, t, grad, scalar, value, g);
    break;
  default:
    centreValueGrad(4, t, grad, scalar, value, g);
    break;
  }
}

/* The largest M over the pieces of the box [blo, bhi] (at most two cells per axis),
 * raised for the rounding of pieceHessian. Returns 0 when the box is not splittable;
 * otherwise cell[], grad, scalar hold the data of the last piece's cell. */
static int boxHessian(int dims, const double blo[], const double bhi[],
                      const double period[], int channel, double M[4][4], double cell[],
                      double grad[][4], double scalar[]) {
  double tlo[SLRT_NOISE_MAX_DIMS], thi[SLRT_NOISE_MAX_DIMS], P[4][4];
  slrt_noise_split split;
  int j, k, piece;
  if (!slrt_noise_split_box(dims, blo, bhi, &split))
    return 0;
  for (j = 0; j < dims; ++j)
    for (k = 0; k < dims; ++k)
      M[j][k] = 0.0;
  for (piece = 0; piece < split.pieces; ++piece) {
    for (k = 0; k < dims; ++k) {
      cell[k] = slrt_noise_piece_cell(&split, piece, k);
      slrt_noise_piece_t(blo[k], bhi[k], cell[k], &tlo[k], &thi[k]);
    }
    slrt_noise_cell_data(dims, cell, period, channel, grad, scalar);
    pieceHessianDims(dims, tlo, thi, (const double(*)[4])grad, scalar, P);
    for (j = 0; j < dims; ++j)
      for (k = 0; k < dims; ++k)
        M[j][k] = P[j][k] > M[j][k] ? P[j][k] : M[j][k];
  }
  for (j = 0; j < dims; ++j)
    for (k = 0; k < dims; ++k)
      M[j][k] = M[j][k] * (1.0 + 0x1p-44) + 0x1p-40;
  return 1;
}

/* 1/2 sum_jk M_jk r_j r_k, rounded up (a sum of nonnegative products). */
static double quadBound(int dims, double M[4][4], const double r[]) {
  double sum = 0.0;
  int j, k;
  for (j = 0; j < dims; ++j) {
    double row = 0.0;
    for (k = 0; k < dims; ++k)
      row += M[j][k] * r[k];
    sum += row * r[j];
  }
  return 0.5 * sum * (1.0 + 0x1p-48);
}

/* Value and gradient of N at the point q (double), from the data of q's cell (cached
 * in *cell / grad / scalar between calls). */
static void pointValueGrad(int dims, const double q[], const double period[], int channel,
                           double cell[], int *haveCell, double grad[][4],
                           double scalar[], double *value, double g[]) {
  double fl[SLRT_NOISE_MAX_DIMS], t[SLRT_NOISE_MAX_DIMS];
  int k, same = *haveCell;
  for (k = 0; k < dims; ++k) {
    fl[k] = floor(q[k]);
    t[k] = q[k] - fl[k];
    same = same && fl[k] == cell[k];
  }
  if (!same) {
    for (k = 0; k < dims; ++k)
      cell[k] = fl[k];
    slrt_noise_cell_data(dims, cell, period, channel, grad, scalar);
    *haveCell = 1;
  }
  centreDims(dims, t, (const double(*)[4])grad, scalar, value, g);
}

int slrt_noise_area_signed(const slrt_noise_area *in, const double period[], int channel,
                           double b[], slrt_interval *E, slrt_interval grad_out[]) {
  int dims = in->dims, k, i, j, m, m0 = 1, m1 = 1, haveCell = 0;
  double r[SLRT_NOISE_MAX_DIMS], blo[SLRT_NOISE_MAX_DIMS], bhi[SLRT_NOISE_MAX_DIMS];
  double rnd[SLRT_NOISE_MAX_DIMS], M[4][4], cell[SLRT_NOISE_MAX_DIMS], grad[16][4], scalar[16];
  double qv[SLRT_NOISE_AREA_MAX_SPLIT * SLRT_NOISE_AREA_MAX_SPLIT];
  double qx[SLRT_NOISE_AREA_MAX_SPLIT * SLRT_NOISE_AREA_MAX_SPLIT][SLRT_NOISE_MAX_DIMS];
  double qg[SLRT_NOISE_AREA_MAX_SPLIT * SLRT_NOISE_AREA_MAX_SPLIT][SLRT_NOISE_MAX_DIMS];
  double lin, elo, ehi;
  /* The bounding box of the set, widened by rnd_k, a bound of the distance between a
   * sub-centre's exact position c + a_0 e_0 + a_1 e_1 and the point the noise is
   * evaluated at: the double q (three roundings, below 2^-51 (|c| + |a_0| + |a_1|)),
   * then floor(q) + fl(q - floor(q)), within 2^-53 of q (exact for q >= 0). */
  for (k = 0; k < dims; ++k) {
    rnd[k] = (fabs(in->c[k]) + fabs(in->a[k][0]) + fabs(in->a[k][1])) * 0x1p-50 + 0x1p-52;
    r[k] = slrt_up(slrt_up(fabs(in->a[k][0]) + fabs(in->a[k][1])) + in->rho[k]);
    if (!(r[k] < 0x1p52 && fabs(in->c[k]) < 0x1p52))
      return 0;
    blo[k] = slrt_dn(slrt_dn(in->c[k] - r[k]) - rnd[k]);
    bhi[k] = slrt_up(slrt_up(in->c[k] + r[k]) + rnd[k]);
  }
  if (!boxHessian(dims, blo, bhi, period, channel, M, cell, grad, scalar))
    return 0;
  haveCell = 1;
  /* How finely to cut the square of (e_0, e_1): into m x m sub-squares (m x 1 when a
   * symbol is absent; cuts in proportion to the symbols' weights measured looser on
   * the shaders, though fewer). The remainder on a piece is
   * about the quadratic bound of its radii; cut until it is below
   * SLRT_NOISE_AREA_TOLERANCE of the linear part's radius, or until cutting further
   * gains less than a third (the residual box does not shrink), or at
   * SLRT_NOISE_AREA_MAX_SPLIT along the heavier symbol. */
  {
    double v, g[SLRT_NOISE_MAX_DIMS], l0 = 0.0, l1 = 0.0, lr = 0.0, w0 = 0.0, w1 = 0.0;
    double prev = 1.0 / 0.0;
    pointValueGrad(dims, in->c, period, channel, cell, &haveCell, grad, scalar, &v, g);
    for (k = 0; k < dims; ++k) {
      l0 += g[k] * in->a[k][0];
      l1 += g[k] * in->a[k][1];
      lr += fabs(g[k]) * in->rho[k];
      w0 += fabs(in->a[k][0]);
      w1 += fabs(in->a[k][1]);
    }
    lin = fabs(l0) + fabs(l1) + lr;
    for (m = 1;; ++m) {
      double rq[SLRT_NOISE_MAX_DIMS], Rm;
      m0 = w0 > 0.0 ? m : 1;
      m1 = w1 > 0.0 ? m : 1;
      for (k = 0; k < dims; ++k)
        rq[k] = fabs(in->a[k][0]) / m0 + fabs(in->a[k][1]) / m1 + in->rho[k];
      Rm = quadBound(dims, M, rq);
      if (m >= SLRT_NOISE_AREA_MAX_SPLIT || Rm <= SLRT_NOISE_AREA_TOLERANCE * lin ||
          Rm > 0.67 * prev)
        break;
      prev = Rm;
    }
    if (m0 * m1 == 1) {
      qv[0] = v;
      for (k = 0; k < dims; ++k) {
        qx[0][k] = in->c[k];
        qg[0][k] = g[k];
      }
    }
  }
  for (k = 0; k < dims; ++k)
    b[k] = 0.0;
  if (m0 * m1 > 1)
    for (i = 0; i < m0; ++i)
      for (j = 0; j < m1; ++j) {
        int q = i * m1 + j;
        double e0 = -1.0 + (2.0 * i + 1.0) / m0, e1 = -1.0 + (2.0 * j + 1.0) / m1;
        for (k = 0; k < dims; ++k)
          qx[q][k] = in->c[k] + in->a[k][0] * e0 + in->a[k][1] * e1;
        pointValueGrad(dims, qx[q], period, channel, cell, &haveCell, grad, scalar,
                       &qv[q], qg[q]);
        for (k = 0; k < dims; ++k)
          b[k] += qg[q][k];
      }
  for (k = 0; k < dims; ++k)
    b[k] = m0 * m1 > 1 ? b[k] / (double)(m0 * m1) : qg[0][k];
  /* On sub-rectangle q (exact centre q*, evaluated at q' within rnd of it and of the
   * double q): N(x) - b . (x - c) = N(q') - b . (q' - c) + (g_q' - b) . (x - q') + R_q,
   * with x - q' = A d + residual + (q* - q'), |d_0| <= 1/m0, |d_1| <= 1/m1. The
   * rectangles' computed centres are within 2 u of the exact ones, which the factor
   * 1 + 2^-48 on their half-sides covers. Rounding: the computed mid and spread are
   * within 2^-48 of `size` of their exact values (a few roundings of terms bounded by
   * size); b . (q' - q) adds sum |b_k| rnd_k. */
  /* The pieces' radii, remainder and rounding terms are the same for all of them. */
  {
    double rq[SLRT_NOISE_MAX_DIMS], fixed = 0.0, sumB = 0.0, sumD = 0.0;
    for (k = 0; k < dims; ++k) {
      double a0 = fabs(in->a[k][0]), a1 = fabs(in->a[k][1]);
      rq[k] = slrt_up(slrt_up((a0 / m0 + a1 / m1) * (1.0 + 0x1p-48)) +
                      slrt_up(in->rho[k] + rnd[k]));
      fixed += fabs(b[k]) * rnd[k] + SLRT_NOISE_TAYLOR_GRAD_ERR * rq[k];
      sumB += fabs(b[k]);
      sumD += a0 + a1 + in->rho[k] + rnd[k];
    }
    fixed += quadBound(dims, M, rq) + SLRT_NOISE_TAYLOR_VALUE_ERR;
    elo = 1.0 / 0.0;
    ehi = -1.0 / 0.0;
    for (i = 0; i < m0 * m1; ++i) {
      double mid = qv[i], spread, l0 = 0.0, l1 = 0.0, lr = 0.0, size, dgMax = 0.0, rad;
      for (k = 0; k < dims; ++k) {
        double dq = qx[i][k] - in->c[k], dg = qg[i][k] - b[k];
        mid -= b[k] * dq;
        l0 += dg * in->a[k][0];
        l1 += dg * in->a[k][1];
        lr += fabs(dg) * (in->rho[k] + rnd[k]);
        dgMax = fabs(dg) > dgMax ? fabs(dg) : dgMax;
      }
      spread = (fabs(l0) / m0 + fabs(l1) / m1) * (1.0 + 0x1p-48) + lr;
      /* |qv| + sum |b_k dq_k| + sum |dg_k| (a + rho + rnd)_k, bounded from above */
      size = fabs(qv[i]) + (sumB + dgMax) * sumD + spread;
      rad = slrt_up((fixed + spread + size * 0x1p-48) * (1.0 + 0x1p-48));
      elo = slrt_min(elo, slrt_dn(mid - rad));
      ehi = slrt_max(ehi, slrt_up(mid + rad));
    }
    /* grad N over piece q: g_q' +- (sum_j M_kj rq_j + the gradient's rounding) (the
     * mean value theorem for each partial derivative, which is Lipschitz with the
     * constants M along the segment) */
    if (grad_out != NULL)
      for (k = 0; k < dims; ++k) {
        double w = SLRT_NOISE_TAYLOR_GRAD_ERR, glo = 1.0 / 0.0, ghi = -1.0 / 0.0;
        for (j = 0; j < dims; ++j)
          w += M[k][j] * rq[j];
        w = slrt_up(w * (1.0 + 0x1p-48));
        for (i = 0; i < m0 * m1; ++i) {
          glo = slrt_min(glo, slrt_dn(qg[i][k] - w));
          ghi = slrt_max(ghi, slrt_up(qg[i][k] + w));
        }
        grad_out[k] = slrt_ia_make(glo, ghi);
      }
  }
  E->lo = elo;
  E->hi = ehi;
  return 1;
}

