/* slrt/interval.h -- rigorous interval arithmetic (IA) for emitted shaders.
 *
 * API (static inline, C99 and C++; every result contains the true real value, rounding
 * and libm errors included; see docs/runtime-math.md section 2):
 *   type slrt_interval {double lo, hi;}      lo may be -inf, hi may be +inf; never NaN
 *   construction: slrt_ia_make(lo,hi) (NaN -> entire), slrt_ia_point(x), slrt_ia_entire()
 *   queries: slrt_ia_width, slrt_ia_mid, slrt_ia_rad, slrt_ia_contains(x, v),
 *            slrt_ia_hull(a,b) (join), slrt_ia_intersect(a,b) (empty when lo > hi),
 *            slrt_ia_is_empty
 *   arithmetic: add sub neg mul div scale(x,double) addc(x,double) recip sqr
 *   functions: sqrt inversesqrt exp log log_base(x,b) pow(x,y) powr(x,double) powi(x,int)
 *              sin cos tan asin acos atan atan2(y,x) abs sign floor ceil round
 *              mod(a,b) min max clamp(x,lo,hi) step(edge,x) smoothstep(e0,e1,x)
 *              mix(a,b,t) radians degrees
 *   comparisons (weights in [0,1]; 1 = true): lt le gt ge eq ne; logic: and or not;
 *              blend(w,a,b) = w*a + (1-w)*b
 * Domain errors (documented in docs/runtime-math.md 2.3): sqrt/log/pow clip the input to
 * their domain; an input entirely outside the domain gives the entire line; division by
 * a range containing 0 gives infinite bounds; asin/acos clip to [-1,1].
 */
#ifndef SLRT_INTERVAL_H
#define SLRT_INTERVAL_H

#include "slrt/rounding.h"

#ifdef __cplusplus
extern "C" {
#endif

/** A closed interval [lo, hi] of reals; lo = -inf / hi = +inf mean unbounded. */
typedef struct slrt_interval {
  double lo, hi;
} slrt_interval;

/** [lo, hi]; any NaN gives the entire line. */
static inline slrt_interval slrt_ia_make(double lo, double hi) {
  slrt_interval r;
  if (lo != lo || hi != hi) {
    r.lo = -SLRT_INF;
    r.hi = SLRT_INF;
  } else {
    r.lo = lo;
    r.hi = hi;
  }
  return r;
}
/** The degenerate interval [x, x]. */
static inline slrt_interval slrt_ia_point(double x) { return slrt_ia_make(x, x); }
/** The entire real line. */
static inline slrt_interval slrt_ia_entire(void) {
  slrt_interval r = {-SLRT_INF, SLRT_INF};
  return r;
}
/** [lo, hi] rounded outward by one ulp (for endpoints that are RN results). */
static inline slrt_interval slrt_ia_out(double lo, double hi) {
  slrt_interval r = {slrt_dn(lo), slrt_up(hi)};
  return r;
}
/** [lo, hi] widened for libm results. */
static inline slrt_interval slrt_ia_out_libm(double lo, double hi) {
  slrt_interval r = {slrt_dn_libm(lo), slrt_up_libm(hi)};
  return r;
}

static inline double slrt_ia_width(slrt_interval x) { return slrt_up(x.hi - x.lo); }
static inline double slrt_ia_mid(slrt_interval x) {
  if (x.lo == -SLRT_INF || x.hi == SLRT_INF)
    return (x.lo == -SLRT_INF && x.hi == SLRT_INF) ? 0.0
           : (x.lo == -SLRT_INF ? x.hi : x.lo);
  return 0.5 * x.lo + 0.5 * x.hi;
}
/** Upper bound of the radius around slrt_ia_mid. */
static inline double slrt_ia_rad(slrt_interval x) {
  double m = slrt_ia_mid(x);
  return slrt_max(slrt_up(x.hi - m), slrt_up(m - x.lo));
}
static inline int slrt_ia_contains(slrt_interval x, double v) {
  return x.lo <= v && v <= x.hi;
}
static inline int slrt_ia_is_empty(slrt_interval x) { return !(x.lo <= x.hi); }
static inline slrt_interval slrt_ia_hull(slrt_interval a, slrt_interval b) {
  slrt_interval r = {slrt_min(a.lo, b.lo), slrt_max(a.hi, b.hi)};
  return r;
}
static inline slrt_interval slrt_ia_intersect(slrt_interval a, slrt_interval b) {
  slrt_interval r = {slrt_max(a.lo, b.lo), slrt_min(a.hi, b.hi)};
  return r;
}

/* ---- arithmetic ------------------------------------------------------------------ */

static inline slrt_interval slrt_ia_add(slrt_interval a, slrt_interval b) {
  return slrt_ia_out(a.lo + b.lo, a.hi + b.hi);
}
static inline slrt_interval slrt_ia_sub(slrt_interval a, slrt_interval b) {
  return slrt_ia_out(a.lo - b.hi, a.hi - b.lo);
}
static inline slrt_interval slrt_ia_neg(slrt_interval a) {
  slrt_interval r = {-a.hi, -a.lo};
  return r;
}
static inline slrt_interval slrt_ia_addc(slrt_interval a, double c) {
  return slrt_ia_out(a.lo + c, a.hi + c);
}
/** Product of two endpoints where 0 * inf means 0 (interval endpoints are limits). */
static inline double slrt_ia_emul(double a, double b) {
  double p = a * b;
  return p == p ? p : 0.0;
}
static inline slrt_interval slrt_ia_scale(slrt_interval a, double c) {
  double p = slrt_ia_emul(a.lo, c), q = slrt_ia_emul(a.hi, c);
  return slrt_ia_out(slrt_min(p, q), slrt_max(p, q));
}
static inline slrt_interval slrt_ia_mul(slrt_interval a, slrt_interval b) {
  double p1 = slrt_ia_emul(a.lo, b.lo), p2 = slrt_ia_emul(a.lo, b.hi);
  double p3 = slrt_ia_emul(a.hi, b.lo), p4 = slrt_ia_emul(a.hi, b.hi);
  return slrt_ia_out(slrt_min(slrt_min(p1, p2), slrt_min(p3, p4)),
                     slrt_max(slrt_max(p1, p2), slrt_max(p3, p4)));
}
static inline slrt_interval slrt_ia_sqr(slrt_interval a) {
  double l = fabs(a.lo), h = fabs(a.hi);
  double mig = (a.lo <= 0 && a.hi >= 0) ? 0.0 : slrt_min(l, h);
  double mag = slrt_max(l, h);
  slrt_interval r = slrt_ia_out(mig * mig, mag * mag);
  r.lo = slrt_max(r.lo, 0.0);
  return r;
}
/** 1/x; a range touching 0 from one side gives an infinite bound, containing 0 in its
 *  interior the entire line. */
static inline slrt_interval slrt_ia_recip(slrt_interval a) {
  if (a.lo > 0 || a.hi < 0)
    return slrt_ia_out(1.0 / a.hi, 1.0 / a.lo);
  if (a.lo == 0 && a.hi > 0) {
    slrt_interval r = {slrt_dn(1.0 / a.hi), SLRT_INF};
    return r;
  }
  if (a.hi == 0 && a.lo < 0) {
    slrt_interval r = {-SLRT_INF, slrt_up(1.0 / a.lo)};
    return r;
  }
  return slrt_ia_entire();
}
static inline slrt_interval slrt_ia_div(slrt_interval a, slrt_interval b) {
  if (b.lo > 0 || b.hi < 0) {
    double p1 = a.lo / b.lo, p2 = a.lo / b.hi, p3 = a.hi / b.lo, p4 = a.hi / b.hi;
    /* inf/inf cannot occur: b is bounded away from 0 and b's endpoints inf only give
       0 or nan for inf/inf; treat nan as 0 (limit of a bounded-away ratio is 0). */
    p1 = p1 == p1 ? p1 : 0.0;
    p2 = p2 == p2 ? p2 : 0.0;
    p3 = p3 == p3 ? p3 : 0.0;
    p4 = p4 == p4 ? p4 : 0.0;
    return slrt_ia_out(slrt_min(slrt_min(p1, p2), slrt_min(p3, p4)),
                       slrt_max(slrt_max(p1, p2), slrt_max(p3, p4)));
  }
  return slrt_ia_mul(a, slrt_ia_recip(b));
}

/* ---- elementary functions -------------------------------------------------------- */

/** sqrt on [max(lo,0), hi]; entirely negative input gives the entire line. */
static inline slrt_interval slrt_ia_sqrt(slrt_interval a) {
  if (a.hi < 0)
    return slrt_ia_entire();
  slrt_interval r = slrt_ia_out(sqrt(slrt_max(a.lo, 0.0)), sqrt(a.hi));
  r.lo = slrt_max(r.lo, 0.0);
  return r;
}
static inline slrt_interval slrt_ia_inversesqrt(slrt_interval a) {
  return slrt_ia_recip(slrt_ia_sqrt(a));
}
static inline slrt_interval slrt_ia_exp(slrt_interval a) {
  slrt_interval r = slrt_ia_out_libm(exp(a.lo), exp(a.hi));
  r.lo = slrt_max(r.lo, 0.0);
  return r;
}
/** log on [max(lo,0), hi] (log 0 = -inf); hi <= 0 gives the entire line. */
static inline slrt_interval slrt_ia_log(slrt_interval a) {
  if (!(a.hi > 0))
    return slrt_ia_entire();
  slrt_interval r = {a.lo > 0 ? slrt_dn_libm(log(a.lo)) : -SLRT_INF,
                     slrt_up_libm(log(a.hi))};
  return r;
}
/** log(x) / log(base), as RSL's two-argument log. */
static inline slrt_interval slrt_ia_log_base(slrt_interval a, slrt_interval base) {
  return slrt_ia_div(slrt_ia_log(a), slrt_ia_log(base));
}
/** Lower/upper bound of pow(x, y) for doubles, from libm (x >= 0 or y integral). */
static inline slrt_interval slrt_ia_powpt(double x, double y) {
  double p = pow(x, y);
  return slrt_ia_out_libm(p, p);
}
/** x^n for an integer n. */
static inline slrt_interval slrt_ia_powi(slrt_interval a, int n) {
  if (n == 0)
    return slrt_ia_point(1.0);
  if (n == 1)
    return a;
  if (n < 0)
    return slrt_ia_recip(slrt_ia_powi(a, -n));
  if (n % 2 == 0) {
    double l = fabs(a.lo), h = fabs(a.hi);
    double mig = (a.lo <= 0 && a.hi >= 0) ? 0.0 : slrt_min(l, h);
    slrt_interval r = {slrt_max(slrt_ia_powpt(mig, n).lo, 0.0),
                       slrt_ia_powpt(slrt_max(l, h), n).hi};
    return r;
  }
  slrt_interval r = {slrt_ia_powpt(a.lo, n).lo, slrt_ia_powpt(a.hi, n).hi};
  return r;
}
/** x^y for intervals; x is clipped to [0, inf) unless y is an integer point. */
static inline slrt_interval slrt_ia_pow(slrt_interval x, slrt_interval y) {
  if (y.lo == y.hi && y.lo == floor(y.lo) && fabs(y.lo) < 2147483647.0)
    return slrt_ia_powi(x, (int)y.lo);
  if (x.hi < 0 && !(floor(y.hi) >= ceil(y.lo)))
    return slrt_ia_entire();
  double xl = slrt_max(x.lo, 0.0), xh = slrt_max(x.hi, 0.0);
  if (x.lo < 0 && floor(y.hi) >= ceil(y.lo)) {
    /* x < 0 is in the domain only at the integers of y: |x^y| = |x|^y there */
    double m = slrt_max(-x.lo, xh);
    slrt_interval M = slrt_ia_hull(slrt_ia_powpt(m, y.lo), slrt_ia_powpt(m, y.hi));
    if (y.lo <= 0 && y.hi >= 0)
      M = slrt_ia_hull(M, slrt_ia_point(1.0));
    if (y.lo < 0) /* |x| near 0 with a negative integer exponent */
      M.hi = SLRT_INF;
    slrt_interval neg = slrt_ia_make(-M.hi, M.hi);
    return x.hi < 0 ? neg : slrt_ia_hull(neg, slrt_ia_pow(slrt_ia_make(0.0, x.hi), y));
  }
  /* pow(x,y) = exp(y log x) is monotone in y log x, which is bilinear: corners. */
  slrt_interval c1 = slrt_ia_powpt(xl, y.lo), c2 = slrt_ia_powpt(xl, y.hi);
  slrt_interval c3 = slrt_ia_powpt(xh, y.lo), c4 = slrt_ia_powpt(xh, y.hi);
  slrt_interval r = slrt_ia_hull(slrt_ia_hull(c1, c2), slrt_ia_hull(c3, c4));
  if (xl == 0 && y.lo <= 0 && y.hi >= 0) /* pow(0, 0) = 1 and the limits around it */
    r = slrt_ia_hull(r, slrt_ia_make(0.0, SLRT_INF));
  r.lo = slrt_max(r.lo, 0.0);
  return r;
}
/** x^p for a real constant exponent p. */
static inline slrt_interval slrt_ia_powr(slrt_interval x, double p) {
  return slrt_ia_pow(x, slrt_ia_point(p));
}

/** 1 when [lo, hi] may contain a point phase*2pi + 2k*pi (k integer), else 0.
 *  The margin covers the rounding of lo/(2 pi). */
static inline int slrt_ia_hits_phase(slrt_interval x, double phase) {
  const double inv2pi = 0.15915494309189533577;
  double tl = x.lo * inv2pi - phase, th = x.hi * inv2pi - phase;
  double m = (fabs(tl) + fabs(th)) * 0x1p-48 + 0x1p-60;
  return ceil(tl - m) <= floor(th + m);
}
static inline slrt_interval slrt_ia_clip11(slrt_interval r) {
  r.lo = slrt_max(r.lo, -1.0);
  r.hi = slrt_min(r.hi, 1.0);
  return r;
}
static inline slrt_interval slrt_ia_sin(slrt_interval x) {
  if (!(x.hi - x.lo < 6.0))
    return slrt_ia_make(-1.0, 1.0);
  double a = sin(x.lo), b = sin(x.hi);
  slrt_interval r = slrt_ia_out_libm(slrt_min(a, b), slrt_max(a, b));
  if (slrt_ia_hits_phase(x, 0.25))
    r.hi = 1.0;
  if (slrt_ia_hits_phase(x, 0.75))
    r.lo = -1.0;
  return slrt_ia_clip11(r);
}
static inline slrt_interval slrt_ia_cos(slrt_interval x) {
  if (!(x.hi - x.lo < 6.0))
    return slrt_ia_make(-1.0, 1.0);
  double a = cos(x.lo), b = cos(x.hi);
  slrt_interval r = slrt_ia_out_libm(slrt_min(a, b), slrt_max(a, b));
  if (slrt_ia_hits_phase(x, 0.0))
    r.hi = 1.0;
  if (slrt_ia_hits_phase(x, 0.5))
    r.lo = -1.0;
  return slrt_ia_clip11(r);
}
/** tan; a range that may contain a pole gives the entire line. */
static inline slrt_interval slrt_ia_tan(slrt_interval x) {
  if (!(x.hi - x.lo < 3.0))
    return slrt_ia_entire();
  /* poles at pi/2 + k pi = 2pi (1/4 + k/2): phases 0.25 and 0.75 */
  if (slrt_ia_hits_phase(x, 0.25) || slrt_ia_hits_phase(x, 0.75))
    return slrt_ia_entire();
  return slrt_ia_out_libm(tan(x.lo), tan(x.hi));
}
static inline slrt_interval slrt_ia_asin(slrt_interval x) {
  if (x.hi < -1.0 || x.lo > 1.0)
    return slrt_ia_entire();
  slrt_interval r = slrt_ia_out_libm(asin(slrt_max(x.lo, -1.0)), asin(slrt_min(x.hi, 1.0)));
  r.lo = slrt_max(r.lo, -0.5 * SLRT_PI_HI);
  r.hi = slrt_min(r.hi, 0.5 * SLRT_PI_HI);
  return r;
}
static inline slrt_interval slrt_ia_acos(slrt_interval x) {
  if (x.hi < -1.0 || x.lo > 1.0)
    return slrt_ia_entire();
  slrt_interval r = slrt_ia_out_libm(acos(slrt_min(x.hi, 1.0)), acos(slrt_max(x.lo, -1.0)));
  r.lo = slrt_max(r.lo, 0.0);
  r.hi = slrt_min(r.hi, SLRT_PI_HI);
  return r;
}
static inline slrt_interval slrt_ia_atan(slrt_interval x) {
  slrt_interval r = slrt_ia_out_libm(atan(x.lo), atan(x.hi));
  r.lo = slrt_max(r.lo, -0.5 * SLRT_PI_HI);
  r.hi = slrt_min(r.hi, 0.5 * SLRT_PI_HI);
  return r;
}
/** atan2(y, x): corner values when the box neither contains the origin nor crosses the
 *  branch cut (x < 0, y = 0); else [-pi, pi]. */
static inline slrt_interval slrt_ia_atan2(slrt_interval y, slrt_interval x) {
  int origin = x.lo <= 0 && x.hi >= 0 && y.lo <= 0 && y.hi >= 0;
  int cut = x.lo < 0 && y.lo < 0 && y.hi >= 0;
  if (origin || cut)
    return slrt_ia_make(-SLRT_PI_HI, SLRT_PI_HI);
  double c1 = atan2(y.lo, x.lo), c2 = atan2(y.lo, x.hi);
  double c3 = atan2(y.hi, x.lo), c4 = atan2(y.hi, x.hi);
  slrt_interval r = slrt_ia_out_libm(slrt_min(slrt_min(c1, c2), slrt_min(c3, c4)),
                                     slrt_max(slrt_max(c1, c2), slrt_max(c3, c4)));
  r.lo = slrt_max(r.lo, -SLRT_PI_HI);
  r.hi = slrt_min(r.hi, SLRT_PI_HI);
  return r;
}

/* ---- piecewise functions (exact: no rounding) ------------------------------------ */

static inline slrt_interval slrt_ia_abs(slrt_interval x) {
  if (x.lo >= 0)
    return x;
  if (x.hi <= 0)
    return slrt_ia_neg(x);
  slrt_interval r = {0.0, slrt_max(-x.lo, x.hi)};
  return r;
}
/** sign(x): -1, 0 or 1. */
static inline slrt_interval slrt_ia_sign(slrt_interval x) {
  slrt_interval r = {x.lo > 0 ? 1.0 : (x.lo == 0 ? 0.0 : -1.0),
                     x.hi < 0 ? -1.0 : (x.hi == 0 ? 0.0 : 1.0)};
  return r;
}
static inline slrt_interval slrt_ia_floor(slrt_interval x) {
  slrt_interval r = {floor(x.lo), floor(x.hi)};
  return r;
}
static inline slrt_interval slrt_ia_ceil(slrt_interval x) {
  slrt_interval r = {ceil(x.lo), ceil(x.hi)};
  return r;
}
/** round half away from zero (C round), monotone. */
static inline slrt_interval slrt_ia_round(slrt_interval x) {
  slrt_interval r = {round(x.lo), round(x.hi)};
  return r;
}
static inline slrt_interval slrt_ia_min(slrt_interval a, slrt_interval b) {
  slrt_interval r = {slrt_min(a.lo, b.lo), slrt_min(a.hi, b.hi)};
  return r;
}
static inline slrt_interval slrt_ia_max(slrt_interval a, slrt_interval b) {
  slrt_interval r = {slrt_max(a.lo, b.lo), slrt_max(a.hi, b.hi)};
  return r;
}
static inline slrt_interval slrt_ia_clamp(slrt_interval x, slrt_interval lo,
                                          slrt_interval hi) {
  return slrt_ia_min(slrt_ia_max(x, lo), hi);
}
/** RSL mod: a - b*floor(a/b). b containing 0 gives the entire line. */
static inline slrt_interval slrt_ia_mod(slrt_interval a, slrt_interval b) {
  if (!(b.lo > 0 || b.hi < 0))
    return slrt_ia_entire();
  slrt_interval q = slrt_ia_floor(slrt_ia_div(a, b));
  if (q.lo == q.hi && q.lo > -SLRT_INF && q.hi < SLRT_INF) {
    slrt_interval r = slrt_ia_sub(a, slrt_ia_scale(b, q.lo));
    return b.lo > 0 ? slrt_ia_intersect(r, slrt_ia_make(0.0, b.hi))
                    : slrt_ia_intersect(r, slrt_ia_make(b.lo, 0.0));
  }
  return b.lo > 0 ? slrt_ia_make(0.0, b.hi) : slrt_ia_make(b.lo, 0.0);
}
static inline slrt_interval slrt_ia_radians(slrt_interval x) {
  slrt_interval r = slrt_ia_scale(x, 0.017453292519943295);
  return slrt_ia_out(r.lo, r.hi); /* the constant's own rounding (<= 1/2 ulp) */
}
static inline slrt_interval slrt_ia_degrees(slrt_interval x) {
  slrt_interval r = slrt_ia_scale(x, 57.295779513082323);
  return slrt_ia_out(r.lo, r.hi); /* constant's own rounding (<= 1 ulp) */
}

/* ---- comparisons as weights, logic, blending -------------------------------------- */

/** Weight of x < y: decided by the range of y - x (the paper's step(y - x)). */
static inline slrt_interval slrt_ia_lt(slrt_interval x, slrt_interval y) {
  slrt_interval d = slrt_ia_sub(y, x);
  return slrt_ia_make(d.lo > 0 ? 1.0 : 0.0, d.hi <= 0 ? 0.0 : 1.0);
}
static inline slrt_interval slrt_ia_le(slrt_interval x, slrt_interval y) {
  slrt_interval d = slrt_ia_sub(y, x);
  return slrt_ia_make(d.lo >= 0 ? 1.0 : 0.0, d.hi < 0 ? 0.0 : 1.0);
}
static inline slrt_interval slrt_ia_gt(slrt_interval x, slrt_interval y) {
  return slrt_ia_lt(y, x);
}
static inline slrt_interval slrt_ia_ge(slrt_interval x, slrt_interval y) {
  return slrt_ia_le(y, x);
}
static inline slrt_interval slrt_ia_eq(slrt_interval x, slrt_interval y) {
  if (x.lo == x.hi && y.lo == y.hi && x.lo == y.lo)
    return slrt_ia_point(1.0);
  if (x.hi < y.lo || y.hi < x.lo)
    return slrt_ia_point(0.0);
  return slrt_ia_make(0.0, 1.0);
}
/** 1 - w; exact for the usual weights 0, 1/2, 1 (and any w in [1/2, 2]), widened one
 *  ulp outward where the subtraction rounded (an infinite end stays infinite). */
static inline slrt_interval slrt_ia_not(slrt_interval w) {
  double lo = 1.0 - w.hi, hi = 1.0 - w.lo;
  slrt_interval r;
  r.lo = !(fabs(lo) < SLRT_INF) || slrt_two_sum_err(1.0, -w.hi, lo) == 0.0 ? lo : slrt_dn(lo);
  r.hi = !(fabs(hi) < SLRT_INF) || slrt_two_sum_err(1.0, -w.lo, hi) == 0.0 ? hi : slrt_up(hi);
  return r;
}
static inline slrt_interval slrt_ia_ne(slrt_interval x, slrt_interval y) {
  return slrt_ia_not(slrt_ia_eq(x, y));
}
/** and/or on weights in [0,1] (products; exact for 0/1 weights). */
static inline slrt_interval slrt_ia_and(slrt_interval a, slrt_interval b) {
  return slrt_ia_intersect(slrt_ia_mul(a, b), slrt_ia_make(0.0, 1.0));
}
static inline slrt_interval slrt_ia_or(slrt_interval a, slrt_interval b) {
  return slrt_ia_not(slrt_ia_and(slrt_ia_not(a), slrt_ia_not(b)));
}
/** w*a + (1-w)*b for a weight w in [0,1]: also inside hull(a, b). */
static inline slrt_interval slrt_ia_blend(slrt_interval w, slrt_interval a,
                                          slrt_interval b) {
  if (w.lo >= 1.0)
    return a;
  if (w.hi <= 0.0)
    return b;
  w = slrt_ia_intersect(w, slrt_ia_make(0.0, 1.0));
  slrt_interval r = slrt_ia_add(b, slrt_ia_mul(w, slrt_ia_sub(a, b)));
  return slrt_ia_intersect(r, slrt_ia_hull(a, b));
}
/** RSL step(edge, x) = x < edge ? 0 : 1. */
static inline slrt_interval slrt_ia_step(slrt_interval edge, slrt_interval x) {
  return slrt_ia_ge(x, edge);
}
/** Hermite t*t*(3-2t) at a point t in [0,1], rigorously enclosed. */
static inline slrt_interval slrt_ia_hermite_pt(double t) {
  slrt_interval T = slrt_ia_point(t);
  slrt_interval r = slrt_ia_mul(slrt_ia_sqr(T), slrt_ia_sub(slrt_ia_point(3.0),
                                                            slrt_ia_scale(T, 2.0)));
  return slrt_ia_intersect(r, slrt_ia_make(0.0, 1.0));
}
/** Hermite h(t) = t*t*(3-2t) of t clamped to [0, 1] (smoothstep's core; h is
 *  increasing there), over a range. */
static inline slrt_interval slrt_ia_hermite(slrt_interval t) {
  t = slrt_ia_intersect(t, slrt_ia_make(0.0, 1.0));
  if (!(t.lo <= t.hi))
    return slrt_ia_make(0.0, 1.0);
  slrt_interval r = {slrt_ia_hermite_pt(t.lo).lo, slrt_ia_hermite_pt(t.hi).hi};
  return r;
}
/** RSL smoothstep(e0, e1, x): 0 below e0, 1 at or above e1, Hermite in between. */
static inline slrt_interval slrt_ia_smoothstep(slrt_interval e0, slrt_interval e1,
                                               slrt_interval x) {
  if (x.hi < e0.lo)
    return slrt_ia_point(0.0);
  if (x.lo >= e1.hi && x.lo >= e0.hi) /* x < e0 is tested first in RSL */
    return slrt_ia_point(1.0);
  slrt_interval den = slrt_ia_sub(e1, e0);
  if (!(den.lo > 0))
    return slrt_ia_make(0.0, 1.0);
  slrt_interval t = slrt_ia_div(slrt_ia_sub(x, e0), den);
  t = slrt_ia_intersect(t, slrt_ia_make(0.0, 1.0));
  if (t.lo > t.hi) /* cannot happen for a sound t; stay conservative */
    return slrt_ia_make(0.0, 1.0);
  slrt_interval r = {slrt_ia_hermite_pt(t.lo).lo, slrt_ia_hermite_pt(t.hi).hi};
  return r;
}
/** RSL mix(a, b, t) = a*(1-t) + b*t. */
static inline slrt_interval slrt_ia_mix(slrt_interval a, slrt_interval b,
                                        slrt_interval t) {
  return slrt_ia_add(slrt_ia_mul(a, slrt_ia_sub(slrt_ia_point(1.0), t)),
                     slrt_ia_mul(b, t));
}

#ifdef __cplusplus
}
#endif

#include "slrt/interval3.h"

#endif /* SLRT_INTERVAL_H */
