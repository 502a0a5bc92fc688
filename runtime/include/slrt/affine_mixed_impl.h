/* slrt/affine_mixed_impl.h -- body of one mixed affine type, included by slrt/affine.h
 * once per K after the bounded type of that K, with
 *   SLRT_AMK_T / SLRT_AMK(name)    the mixed type (slrt_am4) and its functions,
 *   SLRT_AMK_T3 / SLRT_AMK3(name)  its triple,
 *   SLRT_AMB_T / SLRT_AMB(name)    the bounded type it is built on (slrt_aa4).
 * No include guard on purpose.
 *
 * A mixed value is a bounded affine form f together with an interval h (the "mixed
 * range" of issue 4 and docs/runtime-math.md section 6). Both enclose the true value
 * (for the actual values of the noise symbols: the symbols of e_u and e_v are the
 * area's, so every point of the area is one such assignment), so their intersection
 * does too: range(m) = range(f) & h.
 *   - Affine operations and mul act on f as the bounded type does, and on h as
 *     interval arithmetic does.
 *   - A nonaffine function approximates f over range(m), which may be narrower than
 *     f's own range. This is sound: the slrt_lin contract only has to hold for the
 *     values the operand actually takes, and those lie in range(m). Its result's h is
 *     the interval extension of the function over range(m) (the SLRT_AAK_HULL hook of
 *     slrt/affine_common_impl.h), so h never exceeds what IA computes from the same
 *     operand ranges.
 *   - Comparisons decide on range(m); blends of undecided weights keep the join.
 * Since every interval function of slrt/interval.h is inclusion-monotone, induction
 * over the operations gives range(m) within IA's result for the same expression, and
 * within the bounded form's hull: the mixed result is never wider than either.
 * The cost is one interval operation beside each affine one.
 */

/** A bounded affine form f and an interval hull h, both enclosing the value. */
typedef struct SLRT_AMK_T {
  SLRT_AMB_T f;
  slrt_interval h;
} SLRT_AMK_T;

static inline SLRT_AMK_T SLRT_AMK(make_)(SLRT_AMB_T f, slrt_interval h) {
  SLRT_AMK_T z;
  z.f = f;
  z.h = h;
  return z;
}
/** The constant c (a non-finite c gives the entire line). */
static inline SLRT_AMK_T SLRT_AMK(const)(double c) {
  if (!(fabs(c) <= DBL_MAX))
    return SLRT_AMK(make_)(SLRT_AMB(entire)(), slrt_ia_entire());
  return SLRT_AMK(make_)(SLRT_AMB(const)(c), slrt_ia_point(c));
}
static inline SLRT_AMK_T SLRT_AMK(entire)(void) {
  return SLRT_AMK(make_)(SLRT_AMB(entire)(), slrt_ia_entire());
}
/** An input c + h e_slot; its hull is the form's. */
static inline SLRT_AMK_T SLRT_AMK(input)(double c, double h, int slot) {
  SLRT_AMB_T f = SLRT_AMB(input)(c, h, slot);
  return SLRT_AMK(make_)(f, SLRT_AMB(range)(f));
}
/** mid(X) + rad(X) e_err, with hull X itself. */
static inline SLRT_AMK_T SLRT_AMK(from_interval)(slrt_interval X) {
  return SLRT_AMK(make_)(SLRT_AMB(from_interval)(X), X);
}
static inline double SLRT_AMK(radius)(SLRT_AMK_T a) { return SLRT_AMB(radius)(a.f); }
/** The mixed range range(f) & h. Both enclose the value, so the intersection is empty
 *  only for a value no point of the area takes (e.g. both sides of a domain error);
 *  the form's hull is returned then, so a range is never empty. */
static inline slrt_interval SLRT_AMK(range)(SLRT_AMK_T a) {
  slrt_interval F = SLRT_AMB(range)(a.f), R = slrt_ia_intersect(F, a.h);
  return R.lo <= R.hi ? R : F;
}
static inline slrt_interval SLRT_AMK(range_within)(SLRT_AMK_T a, slrt_interval X) {
  return slrt_ia_intersect(SLRT_AMK(range)(a), X);
}
/** z with H known to enclose its value as well (the common functions' hull hook). */
static inline SLRT_AMK_T SLRT_AMK(with_hull)(SLRT_AMK_T z, slrt_interval H) {
  slrt_interval R = slrt_ia_intersect(z.h, H);
  if (R.lo <= R.hi)
    z.h = R;
  return z;
}
static inline SLRT_AMK_T SLRT_AMK(add)(SLRT_AMK_T a, SLRT_AMK_T b) {
  return SLRT_AMK(make_)(SLRT_AMB(add)(a.f, b.f), slrt_ia_add(a.h, b.h));
}
static inline SLRT_AMK_T SLRT_AMK(sub)(SLRT_AMK_T a, SLRT_AMK_T b) {
  return SLRT_AMK(make_)(SLRT_AMB(sub)(a.f, b.f), slrt_ia_sub(a.h, b.h));
}
static inline SLRT_AMK_T SLRT_AMK(neg)(SLRT_AMK_T a) {
  return SLRT_AMK(make_)(SLRT_AMB(neg)(a.f), slrt_ia_neg(a.h));
}
static inline SLRT_AMK_T SLRT_AMK(addc)(SLRT_AMK_T a, double k) {
  return SLRT_AMK(make_)(SLRT_AMB(addc)(a.f, k), slrt_ia_addc(a.h, k));
}
static inline SLRT_AMK_T SLRT_AMK(scale)(SLRT_AMK_T a, double k) {
  if (k == 0.0)
    return SLRT_AMK(const)(0.0);
  return SLRT_AMK(make_)(SLRT_AMB(scale)(a.f, k), slrt_ia_scale(a.h, k));
}
static inline SLRT_AMK_T SLRT_AMK(divc)(SLRT_AMK_T a, double k) {
  return SLRT_AMK(make_)(SLRT_AMB(divc)(a.f, k), slrt_ia_div(a.h, slrt_ia_point(k)));
}
/** True, with *p = a b, when the product of two doubles is that double exactly: fma
 *  gives the exact residual a b - p when p is normal and not near underflow
 *  (|p| >= 2^-900), so a zero residual means p = a b exactly. */
static inline int SLRT_AMK(exact_product_)(double a, double b, double *p) {
  *p = a * b;
  return fabs(*p) >= 0x1p-900 && fabs(*p) <= DBL_MAX && fma(a, b, -*p) == 0.0;
}
/** a * b: the bounded product of the forms, the interval product of the hulls (an
 *  exact 0 times anything is 0 in both; an exact product of two point hulls is that
 *  point). The hulls rather than the mixed ranges:
 *  measured on wood, 1 % wider on average and one range query per operand cheaper. */
static inline SLRT_AMK_T SLRT_AMK(mul)(SLRT_AMK_T a, SLRT_AMK_T b) {
  double p;
  if ((a.h.lo == 0.0 && a.h.hi == 0.0) || (b.h.lo == 0.0 && b.h.hi == 0.0))
    return SLRT_AMK(const)(0.0);
  /* two exactly known values (point hulls) whose product is a double: the exact point */
  if (a.h.lo == a.h.hi && b.h.lo == b.h.hi && SLRT_AMK(exact_product_)(a.h.lo, b.h.lo, &p))
    return SLRT_AMK(const)(p);
  return SLRT_AMK(make_)(SLRT_AMB(mul)(a.f, b.f), slrt_ia_mul(a.h, b.h));
}
/** a * a: the bounded square of the form, the interval square of the hull (so the
 *  same rules as mul(a, a): exact 0, an exact square of a point hull). */
static inline SLRT_AMK_T SLRT_AMK(sqr_form)(SLRT_AMK_T a) {
  double p;
  if (a.h.lo == 0.0 && a.h.hi == 0.0)
    return SLRT_AMK(const)(0.0);
  if (a.h.lo == a.h.hi && SLRT_AMK(exact_product_)(a.h.lo, a.h.lo, &p))
    return SLRT_AMK(const)(p);
  return SLRT_AMK(make_)(SLRT_AMB(sqr_form)(a.f), slrt_ia_sqr(a.h));
}
/** A linear approximation applied to the form; the hull comes from the caller's hook
 *  (alone, the result's range is the form's). */
static inline SLRT_AMK_T SLRT_AMK(lin)(SLRT_AMK_T a, slrt_lin l) {
  return SLRT_AMK(make_)(SLRT_AMB(lin)(a.f, l), slrt_ia_entire());
}
/** lin_small of the bounded core (its conditions are the caller's). */
static inline SLRT_AMK_T SLRT_AMK(lin_small)(SLRT_AMK_T a, slrt_lin l) {
  return SLRT_AMK(make_)(SLRT_AMB(lin_small)(a.f, l), slrt_ia_entire());
}
static inline SLRT_AMK_T SLRT_AMK(weight)(int surelyTrue, int surelyFalse) {
  return SLRT_AMK(make_)(SLRT_AMB(weight)(surelyTrue, surelyFalse),
                         surelyTrue    ? slrt_ia_point(1.0)
                         : surelyFalse ? slrt_ia_point(0.0)
                                       : slrt_ia_make(0.0, 1.0));
}
/** z widened by e >= 0 in both parts. */
static inline SLRT_AMK_T SLRT_AMK(widen)(SLRT_AMK_T z, double e) {
  z.f = SLRT_AMB(widen)(z.f, e);
  z.h = slrt_ia_add(z.h, slrt_ia_make(-e, e));
  return z;
}
/** Folds the slots of mask into the form's radius (the hull is unchanged). */
static inline SLRT_AMK_T SLRT_AMK(condense)(SLRT_AMK_T a, unsigned mask) {
  a.f = SLRT_AMB(condense)(a.f, mask);
  return a;
}
/** Starts a fresh symbol in slot (slrt_aaK_fresh); the hull is unchanged. */
static inline SLRT_AMK_T SLRT_AMK(fresh)(SLRT_AMK_T a, int slot) {
  a.f = SLRT_AMB(fresh)(a.f, slot);
  return a;
}

#define SLRT_AAK_MIXED 1
#define SLRT_AAK_HAS_LIN_SMALL 1
#define SLRT_AAK_HAS_SQR_FORM 1
#define SLRT_AAK_CENTRE(a) ((a).f.c)
#define SLRT_AAK_HULL(z, H) SLRT_AMK(with_hull)((z), (H))
#define SLRT_AAK_OWN_HULL(a) ((a).h)
#define SLRT_AAK_T SLRT_AMK_T
#define SLRT_AAK(name) SLRT_AMK(name)
#define SLRT_AAK_T3 SLRT_AMK_T3
#define SLRT_AAK3(name) SLRT_AMK3(name)
#include "slrt/affine_common_impl.h"
#include "slrt/affine3_bounded_impl.h"
#undef SLRT_AAK_MIXED
#undef SLRT_AAK_T
#undef SLRT_AAK
#undef SLRT_AAK_T3
#undef SLRT_AAK3

/** The bounded form of a mixed value (its hull dropped). */
static inline SLRT_AMB_T SLRT_AMK(form)(SLRT_AMK_T a) { return a.f; }
/** A mixed value from a bounded form f and an interval h enclosing the same value. */
static inline SLRT_AMK_T SLRT_AMK(from_form)(SLRT_AMB_T f, slrt_interval h) {
  return SLRT_AMK(with_hull)(SLRT_AMK(make_)(f, slrt_ia_entire()), h);
}
