/* slrt/affine_approx.h -- rigorous linear approximations of univariate functions over a
 * range, shared by the bounded (slrt_aa2/4/8) and full (slrt_aaf) affine forms.
 *
 * API: type slrt_lin {double alpha, c, d;} with the contract
 *        for every x in [a, b] (intersected with f's domain):
 *            f(x) in alpha * (x - x0) + [c - d, c + d]      (exactly, in the reals)
 *      d = +inf means "no information" (the result is the entire line).
 *      Every slrt_lin_F(x0, a, b) below takes the form's centre x0 and a rigorous
 *      enclosure [a, b] of its range. The derivations (Chebyshev or min-range slope,
 *      intercept, error bound, rounding) are in docs/runtime-math.md section 3.
 *   slrt_lin_const(F)         alpha = 0, [c-d, c+d] = F
 *   slrt_lin_recip sqrt inversesqrt exp log sin cos tan asin acos atan abs max0 sign
 *   slrt_lin_floor ceil round hermite (t*t*(3-2t) for t in [0,1])
 *   slrt_lin_powr(x0, a, b, p) (real p, x >= 0), slrt_lin_powi(x0, a, b, n) (n >= 2)
 *   slrt_lin_best(l1, l2, hx)  l1 (the sloped one) unless l2.d <= l1.d or l1's hull
 *                              |alpha| hx + d is over 1.5 times l2's
 *   slrt_lin_sin_small(x0, hx), slrt_lin_cos_small(x0, hx)   (static inline) the plain-
 *                              double sin/cos band from the kernel of slrt/trig.h for a
 *                              form of centre x0 whose values all lie within hx <= 0.5
 *                              of x0 (no range needed)
 */
#ifndef SLRT_AFFINE_APPROX_H
#define SLRT_AFFINE_APPROX_H

#include "slrt/interval.h"
#include "slrt/trig.h"

#ifdef __cplusplus
extern "C" {
#endif

/** f(x) in alpha (x - x0) + [c - d, c + d] for x in the approximated range. */
typedef struct slrt_lin {
  double alpha, c, d;
} slrt_lin;

/** The constant approximation enclosing F. */
slrt_lin slrt_lin_const(slrt_interval F);
/** The entire line (d = inf). */
slrt_lin slrt_lin_entire(void);
/** l1 (usually the sloped approximation, which keeps correlation) unless l2 has no
 *  larger independent error d or l1's hull |alpha| hx + d exceeds 1.5 times l2's. */
slrt_lin slrt_lin_best(slrt_lin l1, slrt_lin l2, double hx);

slrt_lin slrt_lin_recip(double x0, double a, double b);
slrt_lin slrt_lin_sqrt(double x0, double a, double b);
slrt_lin slrt_lin_inversesqrt(double x0, double a, double b);
slrt_lin slrt_lin_exp(double x0, double a, double b);
slrt_lin slrt_lin_log(double x0, double a, double b);
slrt_lin slrt_lin_powr(double x0, double a, double b, double p);
slrt_lin slrt_lin_powi(double x0, double a, double b, int n);
slrt_lin slrt_lin_sin(double x0, double a, double b);
slrt_lin slrt_lin_cos(double x0, double a, double b);
slrt_lin slrt_lin_tan(double x0, double a, double b);
slrt_lin slrt_lin_asin(double x0, double a, double b);
slrt_lin slrt_lin_acos(double x0, double a, double b);
slrt_lin slrt_lin_atan(double x0, double a, double b);
slrt_lin slrt_lin_abs(double x0, double a, double b);
slrt_lin slrt_lin_max0(double x0, double a, double b);
slrt_lin slrt_lin_sign(double x0, double a, double b);
slrt_lin slrt_lin_floor(double x0, double a, double b);
slrt_lin slrt_lin_ceil(double x0, double a, double b);
slrt_lin slrt_lin_round(double x0, double a, double b);
slrt_lin slrt_lin_hermite(double x0, double a, double b);

/** The sin/cos band in plain doubles for |t - x0| <= hx <= 0.5 (docs/runtime-math.md
 *  3.1, "Fast sin/cos"), from the kernel's values for f = sin or cos at x0 (fields of
 *  slrt_sincos_err): fv ~ f(x0) within ef, with ef >= 2^-51 mf and
 *  mf (1 + 2^-51) >= |f(x0)|; an early f1 ~ f(x0) within ef1; dv ~ f'(x0) within ed.
 *  alpha = dv and g(t) = f(x0) + (f'(x0) - dv)(t - x0) + R with
 *  R = -f(xi)/2 (t - x0)^2, |f(xi)| <= M = min(1, |f(x0)| + hx) (Lipschitz 1), and R
 *  one-signed when f keeps its sign on the range, which |f1| > ef1 + hx proves. Only
 *  the centre waits for fv: the half-width and the sign test use the early values. */
static inline SLRT_ALWAYS_INLINE slrt_lin slrt_lin_sincos_small(double hx, double fv,
                                                                double ef, double mf,
                                                                double f1, double ef1,
                                                                double dv, double ed) {
  double hh = hx * hx * (0.5 + 0x1p-49);
  double m = slrt_min(1.0, (mf + hx) * (1.0 + 0x1p-50));     /* >= M */
  double q = m * hh;                                          /* >= M hx^2 / 2 */
  /* the kernel's errors ef and ed hx, and the rounding of c, <= 2^-53 (|fv| + q/2): the
     q part is inside the factors of q below, the |fv| part inside ef / 2
     (ef >= 2^-51 mf) */
  double e0 = ef * 1.5 + ed * hx;
  /* R in [-q, 0] when f1 > ef1 + hx, [0, q] when f1 < -(ef1 + hx), else [-q, q]: the
     band is c = fv -+ q/2 with half-width q/2 (one-signed) or c = fv with half-width q,
     each plus 2^-52 q; both half-widths are formed before the test selects one */
  double d1 = slrt_rad_up(q * (0.5 + 0x1p-52) + e0);
  double d2 = slrt_rad_up(q * (1.0 + 0x1p-52) + e0);
  int one = fabs(f1) > (ef1 + hx) * (1.0 + 0x1p-51);
  double hq = 0.5 * q;
  slrt_lin l;
  l.alpha = dv;
  l.c = fv + (one ? (f1 > 0.0 ? -hq : hq) : 0.0);
  l.d = one ? d1 : d2;
  return l;
}

/** sin over a form of centre x0 with every value within hx <= 0.5 of x0. */
static inline SLRT_ALWAYS_INLINE slrt_lin slrt_lin_sin_small(double x0, double hx) {
  slrt_sincos_e k = slrt_sincos_err(x0);
  return slrt_lin_sincos_small(hx, k.s, k.es, k.ms, k.s1, k.es1, k.c, k.ec);
}
/** cos over a form of centre x0 with every value within hx <= 0.5 of x0. */
static inline SLRT_ALWAYS_INLINE slrt_lin slrt_lin_cos_small(double x0, double hx) {
  slrt_sincos_e k = slrt_sincos_err(x0);
  return slrt_lin_sincos_small(hx, k.c, k.ec, k.mc, k.c1, k.ec1, -k.s, k.es);
}

#ifdef __cplusplus
}
#endif

#endif /* SLRT_AFFINE_APPROX_H */
