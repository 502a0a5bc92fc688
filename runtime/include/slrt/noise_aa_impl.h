/* slrt/noise_aa_impl.h -- body of the affine noise for one affine type, included
 * by runtime/src/noise_aa.c once per type (slrt_aa2, slrt_aa4, slrt_aa8, slrt_aaf)
 * with SLRT_NAK_T (type), SLRT_NAK_T3 (triple type), SLRT_NAK(name) (the type's own
 * operations, e.g. slrt_aa4_##name) and SLRT_NAK3(name) (triple operations) defined. No include guard on purpose.
 * Not for direct use: include slrt/noise_aa.h. The cases are described there and
 * derived in docs/noise.md.
 */

/* The cell polynomial of slrt_noise_cell_poly on affine forms t[k] (local
 * coordinates whose true values lie in [0, 1]). The corner constants
 * d_v - sum_k g_vk bit_k(v) are exact (small dyadic rationals). */
static inline SLRT_NAK_T SLRT_NAK(cellPolyAAn)(int dims, const SLRT_NAK_T t[],
                                               const double grad[][4],
                                               const double scalar[]) {
  SLRT_NAK_T vals[16];
  int n = 1 << dims, v, k, stride;
  for (v = 0; v < n; ++v) {
    double c = scalar[v];
    SLRT_NAK_T f;
    for (k = 0; k < dims; ++k)
      c -= grad[v][k] * (double)((v >> k) & 1);
    f = SLRT_NAK(const)(c);
    for (k = 0; k < dims; ++k)
      if (grad[v][k] != 0.0)
        f = SLRT_NAK(add)(f, SLRT_NAK(scale)(t[k], grad[v][k]));
    vals[v] = f;
  }
  for (k = 0, stride = 1; k < dims; ++k, stride <<= 1) {
    slrt_interval tr = SLRT_NAK(range)(t[k]);
    SLRT_NAK_T w = SLRT_NAK(lin)(t[k], slrt_noise_weight_lin(t[k].c, tr.lo, tr.hi));
    for (v = 0; v < n; v += 2 * stride)
      vals[v] = SLRT_NAK(add)(vals[v],
                              SLRT_NAK(mul)(w, SLRT_NAK(sub)(vals[v + stride], vals[v])));
  }
  return vals[0];
}

/* cellPolyAAn with a constant dims per case, so that the compiler unrolls it. */
static SLRT_NAK_T SLRT_NAK(cellPolyAA)(int dims, const SLRT_NAK_T t[],
                                       const double grad[][4], const double scalar[]) {
  switch (dims) {
  case 1:
    return SLRT_NAK(cellPolyAAn)(1, t, grad, scalar);
  case 2:
    return SLRT_NAK(cellPolyAAn)(2, t, grad, scalar);
  case 3:
    return SLRT_NAK(cellPolyAAn)(3, t, grad, scalar);
  default:
    return SLRT_NAK(cellPolyAAn)(4, t, grad, scalar);
  }
}

/* The proven full signed range [-B, B] (a new independent error term). */
static SLRT_NAK_T SLRT_NAK(fullSignedAA)(int dims) {
  double b = slrt_noise_bound(dims);
  return SLRT_NAK(from_interval)(slrt_ia_make(-b, b));
}

/* Adds [-e, e], e >= 0, as a new independent error term (the bounded types' r, a
 * fresh symbol for the full type). */
static SLRT_NAK_T SLRT_NAK(widenAA)(SLRT_NAK_T z, double e) {
  if (e == 0.0)
    return z;
  return SLRT_NAK(add)(z, SLRT_NAK(from_interval)(slrt_ia_make(-e, e)));
}

/* Mean-value form over the box of x: N(c) + sum m_k (x_k - c_k) + sum rho_k |x_k - c_k|
 * with [m_k - rho_k, m_k + rho_k] enclosing dN/dx_k on the (convex) box (affine per
 * piece, intersected with IA: slrt_noise_gradient_aa in noise_aa.c), c_k = x_k.c
 * (inside the box). N is C^1 (s'(0) = s'(1) = 0), so the mean value theorem holds
 * along the segment from c to x. Returns 0 when the gradient is not available. */
static int SLRT_NAK(meanValueAA)(int dims, const SLRT_NAK_T x[], const slrt_interval X[],
                                 const double period[], int channel, SLRT_NAK_T *out) {
  slrt_interval g[SLRT_NOISE_MAX_DIMS], c[SLRT_NOISE_MAX_DIMS], nc;
  SLRT_NAK_T z;
  double extra;
  int k;
  if (!slrt_noise_gradient_aa(dims, X, period, channel, g))
    return 0;
  for (k = 0; k < dims; ++k)
    c[k] = slrt_ia_point(x[k].c);
  nc = slrt_ia_noise_signed(dims, c, period, channel);
  z = SLRT_NAK(const)(slrt_ia_mid(nc));
  extra = slrt_ia_rad(nc);
  for (k = 0; k < dims; ++k) {
    SLRT_NAK_T dx = SLRT_NAK(addc)(x[k], -x[k].c);
    double m = slrt_ia_mid(g[k]), rho = slrt_ia_rad(g[k]);
    z = SLRT_NAK(add)(z, SLRT_NAK(scale)(dx, m));
    extra += rho * SLRT_NAK(radius)(dx);
  }
  *out = SLRT_NAK(widenAA)(z, slrt_rad_up(extra));
  return 1;
}

/* The subdivided Taylor form (slrt_noise_area_signed) over the forms x: with the two
 * symbols of largest weight as the square that is cut and the rest as a residual box
 * (SLRT_NAK(area), noise_aa.c), b . (x - c) + E. The linear part is affine in the
 * input forms, so the result keeps their symbols on every box of up to two cells per
 * axis; E is second order in the box. Returns 0 when the box is not splittable. */
static int SLRT_NAK(taylorAA)(int dims, const SLRT_NAK_T x[], const double period[],
                              int channel, SLRT_NAK_T *out) {
  slrt_noise_area area;
  slrt_interval E;
  double b[SLRT_NOISE_MAX_DIMS];
  SLRT_NAK(area)(dims, x, &area);
  if (!slrt_noise_area_signed(&area, period, channel, b, &E, NULL))
    return 0;
  *out = SLRT_NAK(lincomb)(dims, x, b, slrt_ia_mid(E), slrt_ia_rad(E));
  return 1;
}

/* The paper's join for a box over several cells, as a new independent term. */
static SLRT_NAK_T SLRT_NAK(joinAA)(int dims, const slrt_interval X[],
                                   const double period[], int channel) {
  slrt_interval j = slrt_noise_join_aa(dims, X, period, channel);
  return SLRT_NAK(from_interval)(j);
}

SLRT_NAK_T SLRT_NAK(noise_signed)(int dims, const SLRT_NAK_T x[], const double period[],
                                  int channel, slrt_noise_aa_method method) {
  slrt_interval X[SLRT_NOISE_MAX_DIMS];
  double lo[SLRT_NOISE_MAX_DIMS], hi[SLRT_NOISE_MAX_DIMS];
  slrt_noise_split split;
  SLRT_NAK_T best, mv;
  int k;
  for (k = 0; k < dims; ++k) {
    X[k] = SLRT_NAK(range)(x[k]);
    lo[k] = X[k].lo;
    hi[k] = X[k].hi;
  }
  if (!slrt_noise_split_box(dims, lo, hi, &split))
    return SLRT_NAK(fullSignedAA)(dims);
  if (method == SLRT_NOISE_AA_BEST) {
    if (SLRT_NAK(taylorAA)(dims, x, period, channel, &mv) &&
        SLRT_NAK(radius)(mv) < slrt_noise_bound(dims))
      return mv;
    return SLRT_NAK(fullSignedAA)(dims);
  }
  if (method == SLRT_NOISE_AA_MEAN_VALUE &&
      SLRT_NAK(meanValueAA)(dims, x, X, period, channel, &mv))
    return mv;
  if (split.pieces == 1) {
    SLRT_NAK_T t[SLRT_NOISE_MAX_DIMS];
    double grad[16][4], scalar[16];
    for (k = 0; k < dims; ++k)
      t[k] = SLRT_NAK(addc)(x[k], -split.cell[k]);
    slrt_noise_cell_data(dims, split.cell, period, channel, grad, scalar);
    best = SLRT_NAK(cellPolyAA)(dims, t, (const double(*)[4])grad, scalar);
  } else {
    best = SLRT_NAK(joinAA)(dims, X, period, channel);
    if (method == SLRT_NOISE_AA_SPLIT_BEST &&
        SLRT_NAK(meanValueAA)(dims, x, X, period, channel, &mv) &&
        SLRT_NAK(radius)(mv) <= SLRT_NOISE_AA_MV_PREFERENCE * SLRT_NAK(radius)(best))
      best = mv;
  }
  if (!(SLRT_NAK(radius)(best) < slrt_noise_bound(dims)))
    return SLRT_NAK(fullSignedAA)(dims);
  return best;
}

/* RSL's map 0.5 + N / (2 B). */
static SLRT_NAK_T SLRT_NAK(mappedAA)(int dims, const SLRT_NAK_T x[],
                                     const double period[], int channel) {
  SLRT_NAK_T n = SLRT_NAK(noise_signed)(dims, x, period, channel, SLRT_NOISE_AA_BEST);
  return SLRT_NAK(addc)(SLRT_NAK(divc)(n, 2.0 * slrt_noise_bound(dims)), 0.5);
}

static SLRT_NAK_T3 SLRT_NAK(mapped3AA)(int dims, const SLRT_NAK_T x[],
                                       const double period[]) {
  return SLRT_NAK3(make)(SLRT_NAK(mappedAA)(dims, x, period, 0),
                         SLRT_NAK(mappedAA)(dims, x, period, 1),
                         SLRT_NAK(mappedAA)(dims, x, period, 2));
}

SLRT_NAK_T SLRT_NAK(noise1)(SLRT_NAK_T x) { return SLRT_NAK(mappedAA)(1, &x, NULL, 0); }

SLRT_NAK_T SLRT_NAK(noise2)(SLRT_NAK_T x, SLRT_NAK_T y) {
  SLRT_NAK_T a[2];
  a[0] = x;
  a[1] = y;
  return SLRT_NAK(mappedAA)(2, a, NULL, 0);
}

SLRT_NAK_T SLRT_NAK(noise3)(SLRT_NAK_T3 p) {
  SLRT_NAK_T a[3];
  a[0] = p.x;
  a[1] = p.y;
  a[2] = p.z;
  return SLRT_NAK(mappedAA)(3, a, NULL, 0);
}

SLRT_NAK_T SLRT_NAK(noise4)(SLRT_NAK_T3 p, SLRT_NAK_T t) {
  SLRT_NAK_T a[4];
  a[0] = p.x;
  a[1] = p.y;
  a[2] = p.z;
  a[3] = t;
  return SLRT_NAK(mappedAA)(4, a, NULL, 0);
}

SLRT_NAK_T3 SLRT_NAK(vnoise1)(SLRT_NAK_T x) { return SLRT_NAK(mapped3AA)(1, &x, NULL); }

SLRT_NAK_T3 SLRT_NAK(vnoise2)(SLRT_NAK_T x, SLRT_NAK_T y) {
  SLRT_NAK_T a[2];
  a[0] = x;
  a[1] = y;
  return SLRT_NAK(mapped3AA)(2, a, NULL);
}

SLRT_NAK_T3 SLRT_NAK(vnoise3)(SLRT_NAK_T3 p) {
  SLRT_NAK_T a[3];
  a[0] = p.x;
  a[1] = p.y;
  a[2] = p.z;
  return SLRT_NAK(mapped3AA)(3, a, NULL);
}

SLRT_NAK_T3 SLRT_NAK(vnoise4)(SLRT_NAK_T3 p, SLRT_NAK_T t) {
  SLRT_NAK_T a[4];
  a[0] = p.x;
  a[1] = p.y;
  a[2] = p.z;
  a[3] = t;
  return SLRT_NAK(mapped3AA)(4, a, NULL);
}

SLRT_NAK_T SLRT_NAK(pnoise1)(SLRT_NAK_T x, double px) {
  double q = slrt_noise_period(px);
  return SLRT_NAK(mappedAA)(1, &x, &q, 0);
}

SLRT_NAK_T SLRT_NAK(pnoise2)(SLRT_NAK_T x, SLRT_NAK_T y, double px, double py) {
  SLRT_NAK_T a[2];
  double q[2];
  a[0] = x;
  a[1] = y;
  q[0] = slrt_noise_period(px);
  q[1] = slrt_noise_period(py);
  return SLRT_NAK(mappedAA)(2, a, q, 0);
}

SLRT_NAK_T SLRT_NAK(pnoise3)(SLRT_NAK_T3 p, slrt_vec3 period) {
  SLRT_NAK_T a[3];
  double q[3];
  a[0] = p.x;
  a[1] = p.y;
  a[2] = p.z;
  q[0] = slrt_noise_period(period.x);
  q[1] = slrt_noise_period(period.y);
  q[2] = slrt_noise_period(period.z);
  return SLRT_NAK(mappedAA)(3, a, q, 0);
}

SLRT_NAK_T SLRT_NAK(pnoise4)(SLRT_NAK_T3 p, SLRT_NAK_T t, slrt_vec3 period,
                             double tperiod) {
  SLRT_NAK_T a[4];
  double q[4];
  a[0] = p.x;
  a[1] = p.y;
  a[2] = p.z;
  a[3] = t;
  q[0] = slrt_noise_period(period.x);
  q[1] = slrt_noise_period(period.y);
  q[2] = slrt_noise_period(period.z);
  q[3] = slrt_noise_period(tperiod);
  return SLRT_NAK(mappedAA)(4, a, q, 0);
}

SLRT_NAK_T3 SLRT_NAK(vpnoise3)(SLRT_NAK_T3 p, slrt_vec3 period) {
  SLRT_NAK_T a[3];
  double q[3];
  a[0] = p.x;
  a[1] = p.y;
  a[2] = p.z;
  q[0] = slrt_noise_period(period.x);
  q[1] = slrt_noise_period(period.y);
  q[2] = slrt_noise_period(period.z);
  return SLRT_NAK(mapped3AA)(3, a, q);
}

/* cellnoise is piecewise constant: the IA join of the covered cells, as a new
 * independent term. */
static SLRT_NAK_T SLRT_NAK(cellAA)(int dims, const SLRT_NAK_T x[], int channel) {
  slrt_interval X[SLRT_NOISE_MAX_DIMS];
  int k;
  for (k = 0; k < dims; ++k)
    X[k] = SLRT_NAK(range)(x[k]);
  return SLRT_NAK(from_interval)(slrt_ia_cellnoise_nd(dims, X, channel));
}

SLRT_NAK_T SLRT_NAK(cellnoise1)(SLRT_NAK_T x) { return SLRT_NAK(cellAA)(1, &x, 0); }

SLRT_NAK_T SLRT_NAK(cellnoise2)(SLRT_NAK_T x, SLRT_NAK_T y) {
  SLRT_NAK_T a[2];
  a[0] = x;
  a[1] = y;
  return SLRT_NAK(cellAA)(2, a, 0);
}

SLRT_NAK_T SLRT_NAK(cellnoise3)(SLRT_NAK_T3 p) {
  SLRT_NAK_T a[3];
  a[0] = p.x;
  a[1] = p.y;
  a[2] = p.z;
  return SLRT_NAK(cellAA)(3, a, 0);
}

SLRT_NAK_T SLRT_NAK(cellnoise4)(SLRT_NAK_T3 p, SLRT_NAK_T t) {
  SLRT_NAK_T a[4];
  a[0] = p.x;
  a[1] = p.y;
  a[2] = p.z;
  a[3] = t;
  return SLRT_NAK(cellAA)(4, a, 0);
}

SLRT_NAK_T3 SLRT_NAK(vcellnoise3)(SLRT_NAK_T3 p) {
  SLRT_NAK_T a[3];
  a[0] = p.x;
  a[1] = p.y;
  a[2] = p.z;
  return SLRT_NAK3(make)(SLRT_NAK(cellAA)(3, a, 0), SLRT_NAK(cellAA)(3, a, 1),
                         SLRT_NAK(cellAA)(3, a, 2));
}
