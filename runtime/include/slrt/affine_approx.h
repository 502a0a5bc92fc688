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
 *                              double sin/cos band for a form of centre x0 whose values
 *                              all lie within hx <= 0.5 of x0 (no range needed)
 */
#ifndef SLRT_AFFINE_APPROX_H
#define SLRT_AFFINE_APPROX_H

#include "slrt/interval.h"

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
 *  3.1, "Fast sin/cos"): fv ~ f(x0), dv ~ f'(x0) from libm (errors ef, ed <=
 *  |y| 2^-48 + 2^-1022), alpha = dv, g(t) = f(x0) + (f'(x0) - dv)(t - x0) + R with
 *  R = -f(xi)/2 (t - x0)^2, |f(xi)| <= M = min(1, |fv| + ef + hx) (Lipschitz 1), and R
 *  one-signed when f keeps its sign on the range. The terms that depend on hx only
 *  (hxt >= hx + 2^-1022 and hh >= hx^2 / 2, both with their roundings) are formed
 *  beside the libm call, so few operations follow it. */
static inline slrt_lin slrt_lin_sincos_small(double hx, double fv, double dv) {
  double hxt = (hx + 0x1p-1021) * (1.0 + 0x1p-50), hh = hx * hx * (0.5 + 0x1p-49);
  double afv = fabs(fv);
  double efhx = afv * 0x1p-47 + hxt;                          /* >= ef + hx */
  double m = slrt_min(1.0, afv * (1.0 + 0x1p-47) + hxt);      /* >= M */
  double q = m * hh;                                          /* >= M hx^2 / 2 */
  /* R in [-q, 0] when fv > efhx, [0, q] when fv < -efhx, else [-q, q]: the band is
     c = fv + kc q (an exact halving) with half-width kd0 q (kd0 = 1/2 or 1) */
  double kc = fv > efhx ? -0.5 : (fv < -efhx ? 0.5 : 0.0);
  double kd = kc != 0.0 ? 0.5 + 0x1p-52 : 1.0 + 0x1p-52;      /* kd0 + 2^-52 */
  slrt_lin l;
  l.alpha = dv;
  l.c = fv + kc * q;
  /* kd q + afv 2^-52 >= kd0 q + (afv + q) 2^-52 >= the band plus the rounding of c;
     afv 2^-48 + 2^-1022 >= ef and (|dv| 2^-48 + 2^-1022) hx >= ed hx the libm errors */
  l.d = slrt_rad_up(q * kd + ((afv * (0x1p-48 + 0x1p-52) + 0x1p-1022) +
                              (fabs(dv) * 0x1p-48 + 0x1p-1022) * hx));
  return l;
}
/* sin(x0) and cos(x0) from one libm call: glibc's sincos (same algorithms and error
   bounds as sin and cos). Called explicitly because shaders are compiled with errno
   semantics, under which the compiler does not merge sin and cos itself. C++ sees the
   declaration of <math.h> (_GNU_SOURCE); C declares it here (compatible with glibc's). */
#if defined(__GLIBC__) && (!defined(__cplusplus) || defined(_GNU_SOURCE))
#ifndef __cplusplus
extern void sincos(double x, double *s, double *c);
#endif
#define SLRT_SINCOS(x, s, c) sincos((x), (s), (c))
#else
#define SLRT_SINCOS(x, s, c) (*(s) = sin(x), *(c) = cos(x))
#endif

/** sin over a form of centre x0 with every value within hx <= 0.5 of x0. */
static inline slrt_lin slrt_lin_sin_small(double x0, double hx) {
  double s, c;
  SLRT_SINCOS(x0, &s, &c);
  return slrt_lin_sincos_small(hx, s, c);
}
/** cos over a form of centre x0 with every value within hx <= 0.5 of x0. */
static inline slrt_lin slrt_lin_cos_small(double x0, double hx) {
  double s, c;
  SLRT_SINCOS(x0, &s, &c);
  return slrt_lin_sincos_small(hx, c, -s);
}

#ifdef __cplusplus
}
#endif

#endif /* SLRT_AFFINE_APPROX_H */
