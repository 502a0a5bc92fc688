/* slrt/affine_common_impl.h -- the operations shared by every affine type (bounded
 * slrt_aaK, full slrt_aaf and mixed slrt_amK), written on top of each type's core
 * operations: const, entire, from_interval, range, radius, add, sub, neg, addc, scale,
 * divc, mul, lin and weight. Included by slrt/affine.h, slrt/affine_full.h and
 * slrt/affine_mixed_impl.h with SLRT_AAK_T and SLRT_AAK(name) defined. No include
 * guard on purpose.
 *
 * Hooks a type may define before including (slrt/affine_mixed_impl.h does):
 *   SLRT_AAK_MIXED        the type supplies widen() and the two macros below;
 *   SLRT_AAK_CENTRE(a)    the centre of the form (default (a).c);
 *   SLRT_AAK_HULL(z, H)   z with the interval H known to enclose its value as well
 *                         (default: z, and H is not evaluated). Every function below
 *                         passes the interval extension of itself over its operands'
 *                         ranges, so the mixed types keep an interval hull no wider than
 *                         interval arithmetic's (docs/runtime-math.md section 6).
 *   SLRT_AAK_OWN_HULL(a)  the interval the type tracks beside the form (mixed: a.h),
 *                         used only inside H.
 */

#ifndef SLRT_AAK_MIXED
#define SLRT_AAK_CENTRE(a) ((a).c)
#define SLRT_AAK_HULL(z, H) (z)
#define SLRT_AAK_OWN_HULL(a) SLRT_AAK(range)(a)
/** z widened by e >= 0 (an error of the computation that produced z). */
static inline SLRT_AAK_T SLRT_AAK(widen)(SLRT_AAK_T z, double e) {
  z.r = slrt_rad_up(z.r + e);
  return z;
}
#endif

static inline SLRT_AAK_T SLRT_AAK(sqr)(SLRT_AAK_T a) {
#ifdef SLRT_AAK_HAS_SQR_FORM
  return SLRT_AAK(sqr_form)(a);
#else
  return SLRT_AAK_HULL(SLRT_AAK(mul)(a, a), slrt_ia_sqr(SLRT_AAK(range)(a)));
#endif
}
static inline SLRT_AAK_T SLRT_AAK(recip)(SLRT_AAK_T a) {
  slrt_interval X = SLRT_AAK(range)(a);
  return SLRT_AAK_HULL(SLRT_AAK(lin)(a, slrt_lin_recip(SLRT_AAK_CENTRE(a), X.lo, X.hi)),
                       slrt_ia_recip(X));
}
/** a / b = a * (1/b). */
static inline SLRT_AAK_T SLRT_AAK(div)(SLRT_AAK_T a, SLRT_AAK_T b) {
  return SLRT_AAK_HULL(SLRT_AAK(mul)(a, SLRT_AAK(recip)(b)),
                       slrt_ia_div(SLRT_AAK(range)(a), SLRT_AAK(range)(b)));
}
/* ---- univariate functions through slrt_lin ------------------------------------------- */

/* IA: the interval extension of fn over the operand's range (the mixed types' hull). */
#define SLRT_AAK_UNARY(fn, IA)                                                           \
  static inline SLRT_AAK_T SLRT_AAK(fn)(SLRT_AAK_T a) {                                  \
    slrt_interval X = SLRT_AAK(range)(a);                                                \
    return SLRT_AAK_HULL(SLRT_AAK(lin)(a, slrt_lin_##fn(SLRT_AAK_CENTRE(a), X.lo, X.hi)), \
                         IA);                                                            \
  }
SLRT_AAK_UNARY(sqrt, slrt_ia_sqrt(X))
SLRT_AAK_UNARY(inversesqrt, slrt_ia_inversesqrt(X))
SLRT_AAK_UNARY(exp, slrt_ia_exp(X))
SLRT_AAK_UNARY(log, slrt_ia_log(X))
SLRT_AAK_UNARY(tan, slrt_ia_tan(X))
SLRT_AAK_UNARY(asin, slrt_ia_asin(X))
SLRT_AAK_UNARY(acos, slrt_ia_acos(X))
SLRT_AAK_UNARY(atan, slrt_ia_atan(X))
SLRT_AAK_UNARY(abs, slrt_ia_abs(X))
SLRT_AAK_UNARY(max0, slrt_ia_max(X, slrt_ia_point(0.0)))
SLRT_AAK_UNARY(sign, slrt_ia_sign(X))
SLRT_AAK_UNARY(floor, slrt_ia_floor(X))
SLRT_AAK_UNARY(ceil, slrt_ia_ceil(X))
SLRT_AAK_UNARY(round, slrt_ia_round(X))
SLRT_AAK_UNARY(hermite, slrt_ia_hermite(X))
#undef SLRT_AAK_UNARY

/* sin, cos: radius(a) >= |t - a.c| for every value t of the form, so a small form takes
   the plain-double band directly, without forming the range */
#ifdef SLRT_AAK_HAS_LIN_SMALL
#define SLRT_AAK_LIN_SMALL(a, l) SLRT_AAK(lin_small)((a), (l))
#else
#define SLRT_AAK_LIN_SMALL(a, l) SLRT_AAK(lin)((a), (l))
#endif
#define SLRT_AAK_SINCOS(fn)                                                              \
  static inline SLRT_AAK_T SLRT_AAK(fn)(SLRT_AAK_T a) {                                  \
    double hx = SLRT_AAK(radius)(a);                                                     \
    slrt_interval X;                                                                     \
    if (hx <= 0.5)                                                                       \
      return SLRT_AAK_HULL(                                                              \
          SLRT_AAK_LIN_SMALL(a, slrt_lin_##fn##_small(SLRT_AAK_CENTRE(a), hx)),          \
                           slrt_ia_##fn(SLRT_AAK(range)(a)));                            \
    X = SLRT_AAK(range)(a);                                                              \
    return SLRT_AAK_HULL(SLRT_AAK(lin)(a, slrt_lin_##fn(SLRT_AAK_CENTRE(a), X.lo, X.hi)), \
                         slrt_ia_##fn(X));                                               \
  }
SLRT_AAK_SINCOS(sin)
SLRT_AAK_SINCOS(cos)
#undef SLRT_AAK_SINCOS
#undef SLRT_AAK_LIN_SMALL

/** log(a) / log(base). */
static inline SLRT_AAK_T SLRT_AAK(log_base)(SLRT_AAK_T a, SLRT_AAK_T base) {
  return SLRT_AAK_HULL(SLRT_AAK(div)(SLRT_AAK(log)(a), SLRT_AAK(log)(base)),
                       slrt_ia_log_base(SLRT_AAK(range)(a), SLRT_AAK(range)(base)));
}
/** a^n for an integer n. */
static inline SLRT_AAK_T SLRT_AAK(powi)(SLRT_AAK_T a, int n) {
  slrt_interval X;
  if (n == 0)
    return SLRT_AAK(const)(1.0);
  if (n == 1)
    return a;
  if (n == 2)
    return SLRT_AAK(sqr)(a);
  if (n < 0)
    return SLRT_AAK(recip)(SLRT_AAK(powi)(a, -n));
  X = SLRT_AAK(range)(a);
  return SLRT_AAK_HULL(SLRT_AAK(lin)(a, slrt_lin_powi(SLRT_AAK_CENTRE(a), X.lo, X.hi, n)),
                       slrt_ia_powi(X, n));
}
/** a^p for a real constant p (a clipped to [0, inf) unless p is an integer). */
static inline SLRT_AAK_T SLRT_AAK(powr)(SLRT_AAK_T a, double p) {
  slrt_interval X;
  if (p == floor(p) && fabs(p) <= 1024)
    return SLRT_AAK(powi)(a, (int)p);
  X = SLRT_AAK(range)(a);
  return SLRT_AAK_HULL(SLRT_AAK(lin)(a, slrt_lin_powr(SLRT_AAK_CENTRE(a), X.lo, X.hi, p)),
                       slrt_ia_powr(X, p));
}
/** a^b for forms: exp(b log a) (a >= 0); a constant b uses powr / powi; a range of a
 *  that reaches below 0 gives the interval enclosure. */
static inline SLRT_AAK_T SLRT_AAK(pow)(SLRT_AAK_T a, SLRT_AAK_T b) {
  slrt_interval B = SLRT_AAK(range)(b);
  slrt_interval A;
  if (B.lo == B.hi)
    return SLRT_AAK(powr)(a, B.lo);
  /* a < 0 is in pow's domain only at the integers of b, where exp(b log a) does not
     hold: the interval enclosure (slrt_ia_pow) covers that case */
  A = SLRT_AAK(range)(a);
  if (!(A.lo >= 0))
    return SLRT_AAK(from_interval)(slrt_ia_pow(A, B));
  return SLRT_AAK_HULL(SLRT_AAK(exp)(SLRT_AAK(mul)(b, SLRT_AAK(log)(a))),
                       slrt_ia_pow(A, B));
}
/** atan2(y, x): atan(y/x) (+-pi) or pi/2 - atan(x/y) on the half planes where they hold,
 *  else the interval enclosure. */
static inline SLRT_AAK_T SLRT_AAK(atan2)(SLRT_AAK_T y, SLRT_AAK_T x) {
  slrt_interval X = SLRT_AAK(range)(x), Y = SLRT_AAK(range)(y);
  slrt_interval pi2 = {0.5 * SLRT_PI_LO, 0.5 * SLRT_PI_HI};
  if (X.lo > 0)
    return SLRT_AAK_HULL(SLRT_AAK(atan)(SLRT_AAK(div)(y, x)), slrt_ia_atan2(Y, X));
  if (Y.lo > 0 || Y.hi < 0) {
    /* atan2 = +-pi/2 - atan(x/y) */
    SLRT_AAK_T t = SLRT_AAK(neg)(SLRT_AAK(atan)(SLRT_AAK(div)(x, y)));
    SLRT_AAK_T k = SLRT_AAK(from_interval)(Y.lo > 0 ? pi2 : slrt_ia_neg(pi2));
    return SLRT_AAK_HULL(SLRT_AAK(add)(t, k), slrt_ia_atan2(Y, X));
  }
  return SLRT_AAK(from_interval)(slrt_ia_atan2(Y, X));
}

/* ---- min, max, clamp, mod (through max0, the paper's max(x,y) = max0(x-y) + y) --------- */

static inline SLRT_AAK_T SLRT_AAK(max)(SLRT_AAK_T a, SLRT_AAK_T b) {
  return SLRT_AAK_HULL(SLRT_AAK(add)(b, SLRT_AAK(max0)(SLRT_AAK(sub)(a, b))),
                       slrt_ia_max(SLRT_AAK(range)(a), SLRT_AAK(range)(b)));
}
static inline SLRT_AAK_T SLRT_AAK(min)(SLRT_AAK_T a, SLRT_AAK_T b) {
  return SLRT_AAK_HULL(SLRT_AAK(sub)(a, SLRT_AAK(max0)(SLRT_AAK(sub)(a, b))),
                       slrt_ia_min(SLRT_AAK(range)(a), SLRT_AAK(range)(b)));
}
static inline SLRT_AAK_T SLRT_AAK(clamp)(SLRT_AAK_T a, SLRT_AAK_T lo, SLRT_AAK_T hi) {
  return SLRT_AAK(min)(SLRT_AAK(max)(a, lo), hi);
}
/** RSL mod(a, k) = a - k floor(a/k) for a scalar k: exact (affine) when floor(a/k) is
 *  constant over the range, else the constant [0, k] (or [k, 0]). */
static inline SLRT_AAK_T SLRT_AAK(modc)(SLRT_AAK_T a, double k) {
  slrt_interval q;
  if (!(k != 0.0) || !(fabs(k) <= DBL_MAX))
    return SLRT_AAK(entire)();
  q = slrt_ia_floor(slrt_ia_div(SLRT_AAK(range)(a), slrt_ia_point(k)));
  if (q.lo == q.hi && fabs(q.lo) <= DBL_MAX)
  {
    double kql = -k * q.lo; /* rounded: its half ulp widens the constant */
    SLRT_AAK_T kq = SLRT_AAK(widen)(SLRT_AAK(const)(kql), fabs(kql) * 0x1p-52);
    return SLRT_AAK_HULL(SLRT_AAK(add)(a, kq),
                         slrt_ia_mod(SLRT_AAK(range)(a), slrt_ia_point(k)));
  }
  return SLRT_AAK(from_interval)(k > 0 ? slrt_ia_make(0.0, k) : slrt_ia_make(k, 0.0));
}
/** RSL mod for forms: modc when b is a constant, else a - b floor(a/b). */
static inline SLRT_AAK_T SLRT_AAK(mod)(SLRT_AAK_T a, SLRT_AAK_T b) {
  slrt_interval B = SLRT_AAK(range)(b);
  if (B.lo == B.hi)
    return SLRT_AAK(modc)(a, B.lo);
  if (!(B.lo > 0 || B.hi < 0))
    return SLRT_AAK(entire)();
  return SLRT_AAK_HULL(
      SLRT_AAK(sub)(a, SLRT_AAK(mul)(b, SLRT_AAK(floor)(SLRT_AAK(div)(a, b)))),
      slrt_ia_mod(SLRT_AAK(range)(a), B));
}
static inline SLRT_AAK_T SLRT_AAK(radians)(SLRT_AAK_T a) {
  SLRT_AAK_T z = SLRT_AAK(scale)(a, 0.017453292519943295);
  /* the constant's own rounding */
  z = SLRT_AAK(widen)(z, (fabs(SLRT_AAK_CENTRE(z)) + SLRT_AAK(radius)(z)) * 0x1p-52);
  return SLRT_AAK_HULL(z, slrt_ia_radians(SLRT_AAK(range)(a)));
}
static inline SLRT_AAK_T SLRT_AAK(degrees)(SLRT_AAK_T a) {
  SLRT_AAK_T z = SLRT_AAK(scale)(a, 57.295779513082323);
  z = SLRT_AAK(widen)(z, (fabs(SLRT_AAK_CENTRE(z)) + SLRT_AAK(radius)(z)) * 0x1p-52);
  return SLRT_AAK_HULL(z, slrt_ia_degrees(SLRT_AAK(range)(a)));
}

/* ---- comparisons as weights (the paper's step(y - x)), logic, blending ----------------- */

/** x < y, decided by the range of y - x. */
static inline SLRT_AAK_T SLRT_AAK(lt)(SLRT_AAK_T x, SLRT_AAK_T y) {
  slrt_interval d = SLRT_AAK(range)(SLRT_AAK(sub)(y, x));
  return SLRT_AAK(weight)(d.lo > 0, d.hi <= 0);
}
static inline SLRT_AAK_T SLRT_AAK(le)(SLRT_AAK_T x, SLRT_AAK_T y) {
  slrt_interval d = SLRT_AAK(range)(SLRT_AAK(sub)(y, x));
  return SLRT_AAK(weight)(d.lo >= 0, d.hi < 0);
}
/* (the weights 0, 1 and 1/2 +- 1/2 are exact in every type; a mixed weight's hull
   is {0}, {1} or [0, 1]) */
static inline SLRT_AAK_T SLRT_AAK(gt)(SLRT_AAK_T x, SLRT_AAK_T y) {
  return SLRT_AAK(lt)(y, x);
}
static inline SLRT_AAK_T SLRT_AAK(ge)(SLRT_AAK_T x, SLRT_AAK_T y) {
  return SLRT_AAK(le)(y, x);
}
static inline SLRT_AAK_T SLRT_AAK(eq)(SLRT_AAK_T x, SLRT_AAK_T y) {
  slrt_interval d = SLRT_AAK(range)(SLRT_AAK(sub)(y, x));
  return SLRT_AAK(weight)(d.lo == 0 && d.hi == 0, d.lo > 0 || d.hi < 0);
}
static inline SLRT_AAK_T SLRT_AAK(not)(SLRT_AAK_T w) {
  return SLRT_AAK_HULL(SLRT_AAK(addc)(SLRT_AAK(neg)(w), 1.0),
                       slrt_ia_not(SLRT_AAK(range)(w)));
}
static inline SLRT_AAK_T SLRT_AAK(ne)(SLRT_AAK_T x, SLRT_AAK_T y) {
  return SLRT_AAK(not)(SLRT_AAK(eq)(x, y));
}
/** a and b = a b; a decided operand (exactly 1 or 0) gives the other operand or 0
 *  exactly, so decided conditions combine into decided weights (the product's rounding
 *  term would leave 1 +- 2^-47 and blend would not select a branch). */
static inline SLRT_AAK_T SLRT_AAK(and)(SLRT_AAK_T a, SLRT_AAK_T b) {
  slrt_interval A = SLRT_AAK(range)(a), B = SLRT_AAK(range)(b);
  if (A.lo == 1.0 && A.hi == 1.0)
    return b;
  if (B.lo == 1.0 && B.hi == 1.0)
    return a;
  if ((A.lo == 0.0 && A.hi == 0.0) || (B.lo == 0.0 && B.hi == 0.0))
    return SLRT_AAK(const)(0.0);
  return SLRT_AAK_HULL(SLRT_AAK(mul)(a, b), slrt_ia_mul(A, B));
}
/** a or b = 1 - (1 - a)(1 - b), the product through and (decided operands stay exact). */
static inline SLRT_AAK_T SLRT_AAK(or)(SLRT_AAK_T a, SLRT_AAK_T b) {
  return SLRT_AAK(not)(SLRT_AAK(and)(SLRT_AAK(not)(a), SLRT_AAK(not)(b)));
}
/** w a + (1 - w) b = b + w (a - b); decided weights select a branch exactly. */
static inline SLRT_AAK_T SLRT_AAK(blend)(SLRT_AAK_T w, SLRT_AAK_T a, SLRT_AAK_T b) {
  slrt_interval W = SLRT_AAK(range)(w);
  if (W.lo >= 1.0 && W.hi <= 1.0)
    return a;
  if (W.lo >= 0.0 && W.hi <= 0.0)
    return b;
  return SLRT_AAK_HULL(SLRT_AAK(add)(b, SLRT_AAK(mul)(w, SLRT_AAK(sub)(a, b))),
                       slrt_ia_blend(W, SLRT_AAK(range)(a), SLRT_AAK(range)(b)));
}
/** RSL step(edge, x) = x < edge ? 0 : 1. */
static inline SLRT_AAK_T SLRT_AAK(step)(SLRT_AAK_T edge, SLRT_AAK_T x) {
  return SLRT_AAK(ge)(x, edge);
}
/** RSL smoothstep(e0, e1, x): h(clamp((x - e0)/(e1 - e0), 0, 1)). */
static inline SLRT_AAK_T SLRT_AAK(smoothstep)(SLRT_AAK_T e0, SLRT_AAK_T e1,
                                              SLRT_AAK_T x) {
  slrt_interval X = SLRT_AAK(range)(x), E0 = SLRT_AAK(range)(e0), E1 = SLRT_AAK(range)(e1);
  SLRT_AAK_T t;
  if (X.hi < E0.lo)
    return SLRT_AAK(const)(0.0);
  if (X.lo >= E1.hi && X.lo >= E0.hi) /* x < e0 is tested first in RSL */
    return SLRT_AAK(const)(1.0);
  if (!(slrt_ia_sub(E1, E0).lo > 0))
    return SLRT_AAK(weight)(0, 0);
  t = SLRT_AAK(div)(SLRT_AAK(sub)(x, e0), SLRT_AAK(sub)(e1, e0));
  t = SLRT_AAK(clamp)(t, SLRT_AAK(const)(0.0), SLRT_AAK(const)(1.0));
  /* IA over the mixed ranges, intersected with IA over the tracked hulls: the rounded
     Hermite polynomial is not monotone to the last ulp (t^2 rounds up, 3 - 2t down),
     so IA over the narrower ranges alone can end an ulp outside IA over the hulls */
  return SLRT_AAK_HULL(SLRT_AAK(hermite)(t),
                       slrt_ia_intersect(slrt_ia_smoothstep(E0, E1, X),
                                         slrt_ia_smoothstep(SLRT_AAK_OWN_HULL(e0),
                                                            SLRT_AAK_OWN_HULL(e1),
                                                            SLRT_AAK_OWN_HULL(x))));
}
/** RSL mix(a, b, t) = a + t (b - a). */
static inline SLRT_AAK_T SLRT_AAK(mix)(SLRT_AAK_T a, SLRT_AAK_T b, SLRT_AAK_T t) {
  return SLRT_AAK_HULL(SLRT_AAK(add)(a, SLRT_AAK(mul)(t, SLRT_AAK(sub)(b, a))),
                       slrt_ia_mix(SLRT_AAK(range)(a), SLRT_AAK(range)(b),
                                   SLRT_AAK(range)(t)));
}

#undef SLRT_AAK_CENTRE
#undef SLRT_AAK_HULL
#undef SLRT_AAK_OWN_HULL
#undef SLRT_AAK_HAS_LIN_SMALL
#undef SLRT_AAK_HAS_SQR_FORM
