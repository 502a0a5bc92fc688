/* noise_taylor.c -- the first-order (Taylor) enclosure of the signed noise over a box.
 *
 * For a box X of at most two lattice cells per axis and an expansion point p in X,
 * every x in X satisfies
 *
 *   N(x) = N(p) + grad N(p) . (x - p) + R,   R in 1/2 (x - p)^T [H] (x - p),
 *
 * with [H] a range of the Hessian d^2 N / dx_j dx_k over every piece of X (N is C^1
 * and piecewise polynomial, so the integral form of Taylor's remainder holds along
 * the segment from p to x; docs/noise.md, "Taylor form"); the quadratic form is
 * projected on the plane of the input's two symbols (remainderRange). N(p) and
 * grad N(p) are
 * evaluated in double; their rounding errors are bounded a priori
 * (SLRT_NOISE_TAYLOR_VALUE_ERR, SLRT_NOISE_TAYLOR_GRAD_ERR) and added to the
 * remainder. [H] comes from the vertex data of each covered cell and the box's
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

SLRT_NOISE_INLINE nt_range ntAdd(nt_range a, nt_range b) {
  nt_range r;
  r.lo = a.lo + b.lo;
  r.hi = a.hi + b.hi;
  return r;
}

SLRT_NOISE_INLINE nt_range ntMul(nt_range a, nt_range b) {
  double p0 = a.lo * b.lo, p1 = a.lo * b.hi, p2 = a.hi * b.lo, p3 = a.hi * b.hi;
  nt_range r;
  r.lo = p0 < p1 ? p0 : p1;
  r.lo = p2 < r.lo ? p2 : r.lo;
  r.lo = p3 < r.lo ? p3 : r.lo;
  r.hi = p0 > p1 ? p0 : p1;
  r.hi = p2 > r.hi ? p2 : r.hi;
  r.hi = p3 > r.hi ? p3 : r.hi;
  return r;
}

/* The product of a nonnegative range p (0 <= p.lo <= p.hi) with x. */
SLRT_NOISE_INLINE nt_range ntMulPos(nt_range p, nt_range x) {
  nt_range r;
  r.lo = x.lo >= 0 ? p.lo * x.lo : p.hi * x.lo;
  r.hi = x.hi >= 0 ? p.hi * x.hi : p.lo * x.hi;
  return r;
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

/* Ranges H[j][k] of d^2 N / dt_j dt_k over the local box [tlo, thi] of one cell
 * (docs/noise.md, "Taylor form"): with the edge differences D_j f = f_{v+e_j} - f_v,
 * D_j g and the face differences D_j D_k f of the vertex functions,
 *   H_jj = s''(t_j) I_j[D_j f] + 2 s'(t_j) I_j[D_j g_j],
 *   H_jk = s'(t_j) s'(t_k) I_jk[D_j D_k f] + s'(t_j) I_j[D_j g_k] + s'(t_k) I_k[D_k g_j],
 * where I_j (I_jk) is the interpolation over the axes other than j (j, k) with the
 * weights s(t_i): a convex combination, bounded here by interpolating the ranges of
 * the differences over the box with the ranges of the weights, and the products
 * evaluated on the ranges of s'(t_j) and s''(t_j) over the box. For a small box this
 * is close to H at its centre. */
SLRT_NOISE_INLINE void pieceHessian(int dims, const double tlo[], const double thi[],
                                    const double grad[][4], const double scalar[],
                                    nt_range H[4][4]) {
  double c[16], m[4], h[4];
  nt_range S[4], S1[4], S2[4], eg[4][4], vals[16];
  int n = 1 << dims, v, j, k, l;
  for (k = 0; k < dims; ++k) {
    double lo = tlo[k], hi = thi[k], t, a, b;
    m[k] = 0.5 * (lo + hi);
    h[k] = 0.5 * (hi - lo);
    S[k].lo = lo * lo * (3.0 - 2.0 * lo); /* s is increasing */
    S[k].hi = hi * hi * (3.0 - 2.0 * hi);
    /* s'(t) = 6t(1 - t): concave, 3/2 at t = 1/2, its minimum at an end;
     * s''(t) = 6 - 12t: decreasing */
    t = hi < 0.5 ? hi : (lo > 0.5 ? lo : 0.5);
    a = 6.0 * lo * (1.0 - lo);
    b = 6.0 * hi * (1.0 - hi);
    S1[k].lo = a < b ? a : b;
    S1[k].hi = 6.0 * t * (1.0 - t);
    S2[k].lo = 6.0 - 12.0 * hi;
    S2[k].hi = 6.0 - 12.0 * lo;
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
      eg[j][k] = ntInterpolate(dims, vals, ej, S);
    }
    H[j][j] = ntAdd(ntMul(S2[j], If), ntMulPos(ntAdd(S1[j], S1[j]), eg[j][j]));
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
      nt_range s11;
      s11.lo = S1[j].lo * S1[k].lo;
      s11.hi = S1[j].hi * S1[k].hi;
      H[j][k] = ntAdd(ntMulPos(s11, ntInterpolate(dims, vals, ej | ek, S)),
                      ntAdd(ntMulPos(S1[j], eg[j][k]), ntMulPos(S1[k], eg[k][j])));
      H[k][j] = H[j][k];
    }
}

static void pieceHessianDims(int dims, const double tlo[], const double thi[],
                             const double grad[][4], const double scalar[],
                             nt_range M[4][4]) {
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

/* The hull of the pieces' second-derivative ranges over the box [blo, bhi] (at most
 * two cells per axis), widened for the rounding of pieceHessian, as midpoints Hm and
 * radii Hr (Hm - Hr <= d^2 N / dx_j dx_k <= Hm + Hr on the box, Hr rounded up) and
 * magnitudes M = |Hm| + Hr. Returns 0 when the box is not splittable; otherwise
 * cell[], grad, scalar hold the data of the last piece's cell. */
static int boxHessian(int dims, const double blo[], const double bhi[],
                      const double period[], int channel, double M[4][4],
                      double Hm[4][4], double Hr[4][4], double cell[], double grad[][4],
                      double scalar[]) {
  double tlo[SLRT_NOISE_MAX_DIMS], thi[SLRT_NOISE_MAX_DIMS];
  nt_range P[4][4], H[4][4];
  slrt_noise_split split;
  int j, k, piece;
  if (!slrt_noise_split_box(dims, blo, bhi, &split))
    return 0;
  for (piece = 0; piece < split.pieces; ++piece) {
    for (k = 0; k < dims; ++k) {
      cell[k] = slrt_noise_piece_cell(&split, piece, k);
      slrt_noise_piece_t(blo[k], bhi[k], cell[k], &tlo[k], &thi[k]);
    }
    slrt_noise_cell_data(dims, cell, period, channel, grad, scalar);
    pieceHessianDims(dims, tlo, thi, (const double(*)[4])grad, scalar, P);
    for (j = 0; j < dims; ++j)
      for (k = 0; k < dims; ++k)
        if (piece == 0)
          H[j][k] = P[j][k];
        else {
          H[j][k].lo = P[j][k].lo < H[j][k].lo ? P[j][k].lo : H[j][k].lo;
          H[j][k].hi = P[j][k].hi > H[j][k].hi ? P[j][k].hi : H[j][k].hi;
        }
  }
  for (j = 0; j < dims; ++j)
    for (k = 0; k < dims; ++k) {
      double lo = H[j][k].lo - (fabs(H[j][k].lo) * 0x1p-44 + 0x1p-40);
      double hi = H[j][k].hi + (fabs(H[j][k].hi) * 0x1p-44 + 0x1p-40);
      double mid = 0.5 * (lo + hi);
      double rad = mid - lo > hi - mid ? mid - lo : hi - mid;
      Hm[j][k] = mid;
      Hr[j][k] = slrt_up(rad);
      M[j][k] = slrt_up(fabs(mid) + Hr[j][k]);
    }
  return 1;
}

/* An enclosure [*lo, *hi] of 1/2 (x - q)^T H(xi) (x - q) over x - q = a_0 d_0 + a_1 d_1
 * + res, |d_0| <= s0, |d_1| <= s1, |res_k| <= rho_k, and H(xi) in the box ranges
 * Hm +- Hr: the Taylor remainder of a piece (docs/noise.md, "Taylor form"). The
 * midpoint part is projected on the plane of the two symbols, G = A^T Hm A, and its
 * quadratic form's exact range over the rectangle taken (the hull of 0, the corners
 * and the edges' critical points); the rest is bounded in magnitude: the residual's
 * terms by |Hm| and the radius part by Hr times the componentwise radii rq. */
static void remainderRange(int dims, double Hm[4][4], double Hr[4][4],
                           const double a[][2], double s0, double s1, const double rho[],
                           double *lo, double *hi) {
  double G00 = 0.0, G01 = 0.0, G11 = 0.0, gmag = 0.0, rad = 0.0, rq[SLRT_NOISE_MAX_DIMS];
  double q[4], qlo = 0.0, qhi = 0.0, qmag;
  int j, k, i, n = 0;
  for (k = 0; k < dims; ++k)
    rq[k] = fabs(a[k][0]) * s0 + fabs(a[k][1]) * s1 + rho[k];
  for (j = 0; j < dims; ++j)
    for (k = 0; k < dims; ++k) {
      double h = Hm[j][k], ah = fabs(h);
      G00 += a[j][0] * h * a[k][0];
      G01 += a[j][0] * h * a[k][1];
      G11 += a[j][1] * h * a[k][1];
      gmag += ah * (fabs(a[j][0]) + fabs(a[j][1])) * (fabs(a[k][0]) + fabs(a[k][1]));
      /* residual terms: 2 res^T Hm (A d) + res^T Hm res, and the radius part */
      rad += ah * rho[j] * (2.0 * (fabs(a[k][0]) * s0 + fabs(a[k][1]) * s1) + rho[k]) +
             Hr[j][k] * rq[j] * rq[k];
    }
  /* q(d) = G00 d0^2 + 2 G01 d0 d1 + G11 d1^2 is even: the corners (s0, +-s1), and on
   * the edges d0 = s0 and d1 = s1 the critical points when inside */
  q[n++] = G00 * s0 * s0 + 2.0 * G01 * s0 * s1 + G11 * s1 * s1;
  q[n++] = G00 * s0 * s0 - 2.0 * G01 * s0 * s1 + G11 * s1 * s1;
  if (G11 != 0.0 && fabs(G01 * s0) <= fabs(G11) * s1)
    q[n++] = G00 * s0 * s0 - G01 * G01 * s0 * s0 / G11;
  if (G00 != 0.0 && fabs(G01 * s1) <= fabs(G00) * s0)
    q[n++] = G11 * s1 * s1 - G01 * G01 * s1 * s1 / G00;
  for (i = 0; i < n; ++i) {
    qlo = q[i] < qlo ? q[i] : qlo;
    qhi = q[i] > qhi ? q[i] : qhi;
  }
  /* rounding: G and the candidates are sums of a few products bounded by gmag s^2
   * (and by it squared over |G| for the critical points, which the test keeps below
   * gmag s^2 as well); 2^-44 of that is many times their error */
  qmag = gmag * (s0 > s1 ? s0 : s1) * (s0 > s1 ? s0 : s1);
  rad = rad * (1.0 + 0x1p-48) + qmag * 0x1p-44 + 0x1p-1000;
  *lo = slrt_dn(0.5 * slrt_dn(qlo - rad));
  *hi = slrt_up(0.5 * slrt_up(qhi + rad));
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
  double lin, elo, ehi, Hm[4][4], Hr[4][4], rhoR[SLRT_NOISE_MAX_DIMS], Rlo, Rhi;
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
  if (!boxHessian(dims, blo, bhi, period, channel, M, Hm, Hr, cell, grad, scalar))
    return 0;
  for (k = 0; k < dims; ++k)
    rhoR[k] = slrt_up(in->rho[k] + rnd[k]);
  haveCell = 1;
  /* How finely to cut the square of (e_0, e_1): into m x m sub-squares (m x 1 when a
   * symbol is absent; cuts in proportion to the symbols' weights measured looser on
   * the shaders, though fewer). The remainder on a piece is
   * the radius of remainderRange's range; cut until it is below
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
      double Rm;
      m0 = w0 > 0.0 ? m : 1;
      m1 = w1 > 0.0 ? m : 1;
      remainderRange(dims, Hm, Hr, (const double(*)[2])in->a, 1.0 / m0, 1.0 / m1, in->rho,
                     &Rlo, &Rhi);
      Rm = 0.5 * (Rhi - Rlo);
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
    fixed += SLRT_NOISE_TAYLOR_VALUE_ERR;
    /* the remainder's range, the same on every piece */
    remainderRange(dims, Hm, Hr, (const double(*)[2])in->a, (1.0 + 0x1p-48) / m0,
                   (1.0 + 0x1p-48) / m1, rhoR, &Rlo, &Rhi);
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
      elo = slrt_min(elo, slrt_dn(slrt_dn(mid - rad) + Rlo));
      ehi = slrt_max(ehi, slrt_up(slrt_up(mid + rad) + Rhi));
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

