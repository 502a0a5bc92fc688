/* slrt/trig.h -- sin and cos of one double with a proven error bound, inline.
 *
 * API (static inline, C99 and C++):
 *   slrt_sincos_e r = slrt_sincos_err(x)
 *       r.s, r.c      approximations of sin(x) and cos(x) (x is the double itself);
 *       r.es, r.ec    |r.s - sin x| <= r.es, |r.c - cos x| <= r.ec in the reals, with
 *                     r.es >= 2^-51 r.ms and r.ec >= 2^-51 r.mc;
 *       r.ms, r.mc    magnitude bounds: r.ms (1 + 2^-51) >= |sin x|, likewise r.mc;
 *       r.s1, r.c1    first-order values within r.es1, r.ec1 of sin x, cos x.
 *     ms, es, s1 and es1 need the reduction and the table only, so a caller can use
 *     them while the polynomials run. For |x| <= 2^15 the kernel below; otherwise (and
 *     for inf, NaN) glibc's sincos with the libm allowance of slrt/rounding.h
 *     (|y| 2^-48 + 2^-1022; NaN in, NaN out).
 *   slrt_sincos_tab[512][2]  {sin(k pi/256), cos(k pi/256)} correctly rounded
 *     (src/trig.c, written by scripts/gen_trig_table.c with MPFR;
 *     TrigKernel.TableIsCorrectlyRounded).
 *
 * Why: the range operations need sin and cos of a centre only with a known error (it
 * joins the form's radius), not correctly rounded, and glibc's sin + cos cost more than
 * the rest of a bounded affine sin together (docs/runtime-math.md 1.1).
 *
 * Method (derived in docs/runtime-math.md 1.1): with h = pi/256,
 *   kd = round(x / h) (magic-number rounding; |kd| < 2^22), k = kd mod 512,
 *   r = (x - kd H1) - kd H2, h = H1 + H2 + H3 (H1 of 31 significant bits, so kd H1 is
 *       exact; |H3| < 2^-94.8), |r| < 0.006136,
 *   sin x = (S_k + C_k r) + (S_k z Pc + (C_k r) z Ps), z = r^2, with the Taylor
 *       polynomials Ps = -1/6 + z/120 (sin r - r ~ r z Ps) and Pc = -1/2 + z/24
 *       (cos r - 1 ~ z Pc), and cos x likewise;
 *   es = ms 2^-50 (1 + 2^-48) + ek, ms = (|S_k| + 1.5 |r|) + ek, ek = |kd| 2^-91 +
 *       2^-1021: relative near every zero of sin and cos (the table holds sin and cos of
 *       0, pi/2, pi, 3pi/2 as exact 0 and +-1).
 * Identical operations in every build (no FMA), so host and generic builds give the
 * same bits.
 */
#ifndef SLRT_TRIG_H
#define SLRT_TRIG_H

#include "slrt/rounding.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

#ifdef __cplusplus
extern "C" {
#endif

/** sin and cos of one double with bounds of their errors (see the header comment). */
typedef struct slrt_sincos_e {
  double s, c;   /* ~ sin x, cos x */
  double es, ec; /* |s - sin x| <= es, |c - cos x| <= ec; es >= 2^-51 ms, ec >= 2^-51 mc */
  double ms, mc; /* ms (1 + 2^-51) >= |sin x|, mc (1 + 2^-51) >= |cos x| */
  double s1, c1; /* first-order values, early: |s1 - sin x| <= es1, |c1 - cos x| <= ec1 */
  double es1, ec1;
} slrt_sincos_e;

/** {sin(k pi/256), cos(k pi/256)}, k = 0..511, each correctly rounded. */
extern const double slrt_sincos_tab[512][2];

/* sin(x) and cos(x) from one libm call: glibc's sincos (same algorithms and error bounds
   as sin and cos). Called explicitly because shaders are compiled with errno semantics,
   under which the compiler does not merge sin and cos itself. C++ sees the declaration
   of <math.h> (_GNU_SOURCE); C declares it here (compatible with glibc's). */
#if defined(__GLIBC__) && (!defined(__cplusplus) || defined(_GNU_SOURCE))
#ifndef __cplusplus
extern void sincos(double x, double *s, double *c);
#endif
#define SLRT_SINCOS(x, s, c) sincos((x), (s), (c))
#else
#define SLRT_SINCOS(x, s, c) (*(s) = sin(x), *(c) = cos(x))
#endif

/* Always inlined (the kernel, the sin/cos bands built on it): clang otherwise keeps the
   band out of line once it holds the kernel, and the call returns its struct through
   memory. */
#if defined(__GNUC__) || defined(__clang__)
#define SLRT_ALWAYS_INLINE __attribute__((always_inline))
#else
#define SLRT_ALWAYS_INLINE
#endif

/** The libm path (|x| > 2^15, inf, NaN), out of line (src/trig.c). */
slrt_sincos_e slrt_sincos_libm(double x);

/** sin(x), cos(x) and bounds of their errors (see the header comment). */
static inline SLRT_ALWAYS_INLINE slrt_sincos_e slrt_sincos_err(double x) {
  /* pi/256 = H1 + H2 + H3, H1 of 31 significant bits, |H3| < 2^-94.8; 256/pi rounded;
     1.5 2^52 */
  const double H1 = 0x1.921fb544p-7, H2 = 0x1.0b4611a626331p-41;
  const double InvH = 0x1.45f306dc9c883p+6, Magic = 0x1.8p52;
  /* Taylor coefficients of sin and cos, rounded */
  const double S3 = -0x1.5555555555555p-3, S5 = 0x1.1111111111111p-7;
  const double C2 = -0.5, C4 = 0x1.5555555555555p-5;
  slrt_sincos_e o;
  double t, kd, a1, p2, r, ar, ek, z, Ps, Pc, Skz, Ckr, Skr, Ckz, Sk, Ck;
  uint64_t bits;
  unsigned k;
#if defined(__GNUC__) || defined(__clang__)
  if (__builtin_expect(!(fabs(x) <= 0x1p15), 0))
#else
  if (!(fabs(x) <= 0x1p15))
#endif
    return slrt_sincos_libm(x);
  /* kd = round(x / h) as a double (|x / h| < 2^22 < 2^51, so t - Magic is exact); the
     low bits of t's encoding are kd in two's complement */
  t = x * InvH + Magic;
  kd = t - Magic;
  memcpy(&bits, &t, sizeof bits);
  k = (unsigned)bits & 511u;
  a1 = x - kd * H1; /* kd H1 exact */
  p2 = kd * H2;
  r = a1 - p2;
  Sk = slrt_sincos_tab[k][0];
  Ck = slrt_sincos_tab[k][1];
  /* the bounds, formed beside the polynomials (docs/runtime-math.md 1.1): 1.5 |r| covers
     |C_k| |r| and 2^-51 |r| of the reduction's error (twice); ek = |kd| 2^-91 + 2^-1021
     its other part and the underflows */
  ar = fabs(r) * 1.5;
  ek = fabs(kd) * 0x1p-91 + 0x1p-1021;
  o.ms = (fabs(Sk) + ar) + ek;
  o.mc = (fabs(Ck) + ar) + ek;
  o.es = o.ms * (0x1p-50 * (1.0 + 0x1p-48)) + ek;
  o.ec = o.mc * (0x1p-50 * (1.0 + 0x1p-48)) + ek;
  /* sin x = (S_k + C_k r) + (S_k (cos r - 1) + C_k (sin r - r)) and cos x likewise, with
     cos r - 1 ~ z Pc and sin r - r ~ r z Ps (Taylor, degree 4 and 5): the first sums
     need r only; the corrections are below 2^-14 of them */
  z = r * r;
  Ps = S3 + z * S5;
  Pc = C2 + z * C4;
  Ckr = Ck * r;
  Skr = Sk * r;
  Skz = Sk * z;
  Ckz = Ck * z;
  o.s1 = Sk + Ckr;
  o.c1 = Ck - Skr;
  /* es1 >= 1.25 es + ms z, formed from ms directly (es = ms C + ek, C < 2^-49.9) */
  o.es1 = o.ms * (z + 0x1p-49) + ek * 1.25;
  o.ec1 = o.mc * (z + 0x1p-49) + ek * 1.25;
  o.s = o.s1 + (Skz * Pc + (Ckr * z) * Ps);
  o.c = o.c1 + (Ckz * Pc - (Skr * z) * Ps);
  return o;
}

#ifdef __cplusplus
}
#endif

#endif /* SLRT_TRIG_H */
