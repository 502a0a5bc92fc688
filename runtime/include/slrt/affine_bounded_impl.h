/* slrt/affine_bounded_impl.h -- body of one bounded affine type, included by
 * slrt/affine.h once per K with SLRT_AAK_K (slots), SLRT_AAK_T (type name) and
 * SLRT_AAK(name) (function name) defined. No include guard on purpose.
 *
 * A value is  c + sum_{i<K} x[i] e_i + r e_err  with e_i, e_err in [-1, 1]; slot i always
 * means compiler symbol i (slot 0 = e_u, slot 1 = e_v); r is the AF1-style accumulated
 * radius of every other error (approximation and rounding), independent per value.
 * Invariant: c and x[i] are finite; r >= 0 may be +inf (the entire line); never NaN.
 * Rounding: each coefficient is rounded to nearest and |fl(z) - z| <= 2^-53 |fl(z)|
 * (+2^-1075 per product for underflow) is added to r (docs/runtime-math.md 4).
 */

#ifndef SLRT_UNLIKELY
/* The overflow and exact-zero exits are cold: laid out as branches, not selects. */
#if defined(__GNUC__) || defined(__clang__)
#define SLRT_UNLIKELY(x) __builtin_expect(!!(x), 0)
#else
#define SLRT_UNLIKELY(x) (x)
#endif
#endif

/* mul for K = 8 is always inlined: clang leaves it out of line, and a call passes the
   two 80-byte forms by value through the stack, where the callee's 16-byte loads at
   offset 8 straddle the caller's 16-byte stores (a store-forwarding stall per load;
   the expression benchmark ran 30 % slower). K = 2 and 4 are inlined by clang anyway. */
#undef SLRT_AAK_MUL_INLINE
#if SLRT_AAK_K > 4 && (defined(__GNUC__) || defined(__clang__))
#define SLRT_AAK_MUL_INLINE __attribute__((always_inline))
#else
#define SLRT_AAK_MUL_INLINE
#endif

/** A bounded affine form with SLRT_AAK_K symbol slots. */
typedef struct SLRT_AAK_T {
  double c;
  double x[SLRT_AAK_K];
  double r;
} SLRT_AAK_T;

/** The constant c (c must be finite; a non-finite c gives the entire line). */
static inline SLRT_AAK_T SLRT_AAK(const)(double c) {
  SLRT_AAK_T z;
  int i;
  z.c = c;
  for (i = 0; i < SLRT_AAK_K; ++i)
    z.x[i] = 0.0;
  z.r = 0.0;
  if (!(fabs(c) <= DBL_MAX)) {
    z.c = 0.0;
    z.r = SLRT_INF;
  }
  return z;
}
/** The entire real line. */
static inline SLRT_AAK_T SLRT_AAK(entire)(void) {
  SLRT_AAK_T z = SLRT_AAK(const)(0.0);
  z.r = SLRT_INF;
  return z;
}
/** An input c + h e_slot (e.g. u = u0 + du e_u with slot 0). */
static inline SLRT_AAK_T SLRT_AAK(input)(double c, double h, int slot) {
  SLRT_AAK_T z = SLRT_AAK(const)(c);
  if (slot >= 0 && slot < SLRT_AAK_K)
    z.x[slot] = h;
  else
    z.r = fabs(h);
  return z;
}
/** mid(X) + rad(X) e_err. */
static inline SLRT_AAK_T SLRT_AAK(from_interval)(slrt_interval X) {
  SLRT_AAK_T z = SLRT_AAK(const)(slrt_ia_mid(X));
  z.r = slrt_ia_rad(X);
  if (!(z.r <= DBL_MAX))
    return SLRT_AAK(entire)();
  return z;
}
/** Upper bound of sum |x_i| + r (a sum of K+1 <= 9 terms: additions only, no underflow
 *  loss, so the relative factor alone covers its rounding; exactly 0 for a constant). */
static inline double SLRT_AAK(radius)(SLRT_AAK_T v) {
  double s = v.r;
  int i;
  for (i = 0; i < SLRT_AAK_K; ++i)
    s += fabs(v.x[i]);
  return s * (1.0 + 0x1p-49);
}
/** The interval hull of the form (rounded outward; exact for a constant). */
static inline slrt_interval SLRT_AAK(range)(SLRT_AAK_T v) {
  double rad = SLRT_AAK(radius)(v);
  if (!(rad <= DBL_MAX))
    return slrt_ia_entire();
  if (rad == 0.0)
    return slrt_ia_point(v.c);
  return slrt_ia_out(v.c - rad, v.c + rad);
}
/** The mixed range: the hull intersected with an interval tracked beside the form. */
static inline slrt_interval SLRT_AAK(range_within)(SLRT_AAK_T v, slrt_interval X) {
  return slrt_ia_intersect(SLRT_AAK(range)(v), X);
}
/** Keeps the invariant: s is sum |z_i| including |c|; overflow or NaN -> entire. */
static inline SLRT_AAK_T SLRT_AAK(fin)(SLRT_AAK_T z, double s) {
  if (!(s <= DBL_MAX) || !(z.r >= 0))
    return SLRT_AAK(entire)();
  return z;
}
/** Keeps the invariant for an operation whose radius is non-finite (inf or NaN) whenever
 *  a component overflowed or became NaN (each operation below bounds its rounding by a
 *  sum that is >= every |component|, docs/runtime-math.md 4.1): one test on r. r = inf
 *  is the entire line already, so nothing is lost by returning entire(). */
static inline SLRT_AAK_T SLRT_AAK(fin_r)(SLRT_AAK_T z) {
  if (SLRT_UNLIKELY(!(z.r <= DBL_MAX)))
    return SLRT_AAK(entire)();
  return z;
}

/* ---- affine operations -------------------------------------------------------------- */

/** a + b: coefficient-wise; the rounding errors exactly (TwoSum), so an exact addition
 *  adds nothing and x - x is exactly 0. r = ((a.r + b.r) + e) (1 + 2^-49): the inputs'
 *  radii, which usually arrive last, go through two additions only. An overflowing
 *  component makes its TwoSum error NaN, so r is non-finite. */
static inline SLRT_AAK_T SLRT_AAK(add)(SLRT_AAK_T a, SLRT_AAK_T b) {
  SLRT_AAK_T z;
  double e;
  int i;
  z.c = a.c + b.c;
  e = slrt_two_sum_err(a.c, b.c, z.c);
  for (i = 0; i < SLRT_AAK_K; ++i) {
    z.x[i] = a.x[i] + b.x[i];
    e += slrt_two_sum_err(a.x[i], b.x[i], z.x[i]);
  }
  z.r = ((a.r + b.r) + e) * (1.0 + 0x1p-49);
  return SLRT_AAK(fin_r)(z);
}
static inline SLRT_AAK_T SLRT_AAK(neg)(SLRT_AAK_T a) {
  int i;
  a.c = -a.c;
  for (i = 0; i < SLRT_AAK_K; ++i)
    a.x[i] = -a.x[i];
  return a;
}
/** a - b = a + (-b) (negation is exact), written out so that no negation is formed. */
static inline SLRT_AAK_T SLRT_AAK(sub)(SLRT_AAK_T a, SLRT_AAK_T b) {
  SLRT_AAK_T z;
  double e;
  int i;
  z.c = a.c - b.c;
  e = slrt_two_sum_err(a.c, -b.c, z.c);
  for (i = 0; i < SLRT_AAK_K; ++i) {
    z.x[i] = a.x[i] - b.x[i];
    e += slrt_two_sum_err(a.x[i], -b.x[i], z.x[i]);
  }
  z.r = ((a.r + b.r) + e) * (1.0 + 0x1p-49);
  return SLRT_AAK(fin_r)(z);
}
/** a + k for a scalar k. */
static inline SLRT_AAK_T SLRT_AAK(addc)(SLRT_AAK_T a, double k) {
  double c = a.c + k;
  a.r = (a.r + slrt_two_sum_err(a.c, k, c)) * (1.0 + 0x1p-49);
  a.c = c;
  return SLRT_AAK(fin)(a, fabs(c));
}
/** a * k for a scalar k (s = sum |z_i| including |c| bounds every component). */
static inline SLRT_AAK_T SLRT_AAK(scale)(SLRT_AAK_T a, double k) {
  SLRT_AAK_T z;
  double s;
  int i;
  if (k == 0.0)
    return SLRT_AAK(const)(0.0);
  z.c = a.c * k;
  s = fabs(z.c);
  for (i = 0; i < SLRT_AAK_K; ++i) {
    z.x[i] = a.x[i] * k;
    s += fabs(z.x[i]);
  }
  z.r = slrt_rad_up(fabs(k) * a.r + s * 0x1p-52);
  return SLRT_AAK(fin_r)(z);
}
/** Applies a linear approximation: alpha (a - a.c) + [c - d, c + d]. The centre l.c is
 *  exact; |alpha| s with s = sum |a_i| bounds the coefficients (their rounding and
 *  overflow) and is formed beside the products. l.d, the band's error, is added last:
 *  it is the late operand when the band follows a libm call. */
static inline SLRT_AAK_T SLRT_AAK(lin)(SLRT_AAK_T a, slrt_lin l) {
  SLRT_AAK_T z;
  double s = 0.0;
  int i;
  if (SLRT_UNLIKELY(!(l.d <= DBL_MAX) || !(fabs(l.c) <= DBL_MAX)))
    return SLRT_AAK(entire)();
  if (SLRT_UNLIKELY(l.alpha == 0.0)) {
    z = SLRT_AAK(const)(l.c);
    z.r = l.d;
    return z;
  }
  z.c = l.c;
  for (i = 0; i < SLRT_AAK_K; ++i) {
    z.x[i] = a.x[i] * l.alpha;
    s += fabs(a.x[i]);
  }
  /* |alpha| s >= every |z_i| (rounded monotonically), so it also detects an overflow */
  z.r = slrt_rad_up(l.d + fabs(l.alpha) * (a.r + s * 0x1p-52));
  if (SLRT_UNLIKELY(!(z.r <= DBL_MAX) || !(fabs(l.alpha) * s <= DBL_MAX)))
    return SLRT_AAK(entire)();
  return z;
}

/** lin for a band whose c and d are finite, |alpha| <= 2 and a form whose radius is at
 *  most 1/2 (the sin/cos bands of slrt_lin_sin_small and _cos_small): no check can fire
 *  (|z_i| <= 1, r finite), so none is made. s = sum |a_i| bounds the coefficients'
 *  rounding through |alpha| s 2^-52 as in lin; rad_up(l.d + X) is regrouped so that l.d,
 *  the late operand, meets one product and one addition: l.d (1 + 2^-49) + rad_up(X)
 *  (docs/runtime-math.md 3.2). */
static inline SLRT_AAK_T SLRT_AAK(lin_small)(SLRT_AAK_T a, slrt_lin l) {
  SLRT_AAK_T z;
  double s = 0.0;
  int i;
  z.c = l.c;
  for (i = 0; i < SLRT_AAK_K; ++i) {
    z.x[i] = a.x[i] * l.alpha;
    s += fabs(a.x[i]);
  }
  z.r = l.d * (1.0 + 0x1p-49) + slrt_rad_up(fabs(l.alpha) * (a.r + s * 0x1p-52));
  return z;
}
#define SLRT_AAK_HAS_LIN_SMALL 1

/* ---- multiplication and division ------------------------------------------------------ */

/** True when \p a is exactly the constant 0. */
static inline int SLRT_AAK(is_zero)(SLRT_AAK_T a) {
  int i;
  if (a.c != 0.0 || a.r != 0.0)
    return 0;
  for (i = 0; i < SLRT_AAK_K; ++i)
    if (a.x[i] != 0.0)
      return 0;
  return 1;
}

/** a * b: linear part a.c b_i + b.c a_i; the quadratic part sum_ij a_i b_j e_i e_j is
 *  split into its diagonal, sum a_i b_i e_i^2 in [N, P] (centre (P+N)/2 = sum a_i b_i / 2,
 *  radius D/2 with D = sum |a_i b_i|), and the rest, bounded by ua ub - D, where
 *  ua = sum |a_i| + a.r. This is never worse than the paper's ua ub.
 *  The radius |a.c| b.r + |b.c| a.r + ua ub - D/2 is evaluated as
 *  a.r (|b.c| + b.r + sb) + b.r (|a.c| + sa) + (sa sb - D/2) (the same real number), so
 *  each input radius is one product and two additions away from r
 *  (docs/runtime-math.md 4.3).
 *  An exact 0 times anything (even the entire line, whose radius is infinite but
 *  whose values are finite reals) is exactly 0; without this rule 0 * inf in the
 *  radius would give NaN and so the entire line. The rounding bound 2^-47 va wb
 *  (va = |a.c| + sa, wb = |b.c| + b.r + sb) covers the quadratic bound's, the centre's
 *  and the coefficients' roundings; va wb >= every |coefficient| and |centre|, so an
 *  overflow makes r non-finite. */
static inline SLRT_AAK_MUL_INLINE SLRT_AAK_T SLRT_AAK(mul)(SLRT_AAK_T a, SLRT_AAK_T b) {
  SLRT_AAK_T z;
  double sa = 0, sb = 0, diag = 0, dabs = 0, aac, abc, va, wb, quad, pc;
  int i;
  for (i = 0; i < SLRT_AAK_K; ++i) {
    double p = a.x[i] * b.x[i];
    diag += p;
    dabs += fabs(p);
    sa += fabs(a.x[i]);
    sb += fabs(b.x[i]);
    z.x[i] = a.c * b.x[i] + b.c * a.x[i];
  }
  aac = fabs(a.c);
  abc = fabs(b.c);
  va = aac + sa;        /* |a.c| + sa */
  wb = abc + (b.r + sb); /* |b.c| + ub */
  /* is_zero(a), is_zero(b): a sum of nonnegative terms is 0 exactly when every term is */
  if (SLRT_UNLIKELY(slrt_min(va + a.r, wb) == 0.0))
    return SLRT_AAK(const)(0.0);
  pc = a.c * b.c;
  z.c = pc + 0.5 * diag;
  /* sa sb - D/2 and every rounding (of quad, the centre and the coefficients) within
     2^-47 va wb, which is >= sa sb, |a.c b.c| + D/2 and |a.c| sb + |b.c| sa; va wb also
     bounds every |component|, so an overflow makes it, and r, infinite
     (docs/runtime-math.md 4.3) */
  quad = (sa * sb - 0.5 * dabs) + (va * wb) * 0x1p-47;
  z.r = slrt_rad_up((a.r * wb + b.r * va) + quad);
  return SLRT_AAK(fin_r)(z);
}

/** a * a: mul(a, a) with the shared terms formed once (the same centre and
 *  coefficients, bit for bit; the radius a.r (wb + va) + ... is mul's a.r wb + a.r va
 *  with one rounding less). D = sum a_i^2 = diag, and a is exactly 0 when wb is. */
static inline SLRT_AAK_T SLRT_AAK(sqr_form)(SLRT_AAK_T a) {
  SLRT_AAK_T z;
  double sa = fabs(a.x[0]), diag = a.x[0] * a.x[0], aac, va, wb, quad;
  int i;
  z.x[0] = 2.0 * (a.c * a.x[0]);
  for (i = 1; i < SLRT_AAK_K; ++i) {
    diag += a.x[i] * a.x[i];
    sa += fabs(a.x[i]);
    z.x[i] = 2.0 * (a.c * a.x[i]);
  }
  aac = fabs(a.c);
  va = aac + sa;
  wb = aac + (a.r + sa);
  if (SLRT_UNLIKELY(wb == 0.0))
    return SLRT_AAK(const)(0.0);
  z.c = a.c * a.c + 0.5 * diag;
  quad = (sa * sa - 0.5 * diag) + (va * wb) * 0x1p-47;
  z.r = slrt_rad_up(a.r * (wb + va) + quad);
  return SLRT_AAK(fin_r)(z);
}
#define SLRT_AAK_HAS_SQR_FORM 1

/** a / k for a scalar k (k = 0 gives the entire line). */
static inline SLRT_AAK_T SLRT_AAK(divc)(SLRT_AAK_T a, double k) {
  SLRT_AAK_T z;
  double s;
  int i;
  if (k == 0.0)
    return SLRT_AAK(entire)();
  z.c = a.c / k;
  s = fabs(z.c);
  for (i = 0; i < SLRT_AAK_K; ++i) {
    z.x[i] = a.x[i] / k;
    s += fabs(z.x[i]);
  }
  z.r = slrt_rad_up(a.r / fabs(k) + s * 0x1p-52);
  return SLRT_AAK(fin_r)(z);
}

/** A weight: 1 or 0 when decided, else 1/2 + 1/2 e_err. */
static inline SLRT_AAK_T SLRT_AAK(weight)(int surelyTrue, int surelyFalse) {
  SLRT_AAK_T z = SLRT_AAK(const)(surelyTrue ? 1.0 : (surelyFalse ? 0.0 : 0.5));
  z.r = (surelyTrue || surelyFalse) ? 0.0 : 0.5;
  return z;
}
/* ---- symbol management ---------------------------------------------------------------- */

/** Folds the slots whose bit is set in mask into r (sound: loses correlation only). */
static inline SLRT_AAK_T SLRT_AAK(condense)(SLRT_AAK_T a, unsigned mask) {
  double s = a.r;
  int i;
  for (i = 0; i < SLRT_AAK_K; ++i)
    if (mask & (1u << i)) {
      s += fabs(a.x[i]);
      a.x[i] = 0.0;
    }
  a.r = slrt_rad_up(s);
  return a;
}
/** Starts a fresh symbol in slot: the slot's old coefficient (of a symbol the compiler
 *  declares dead) joins r, then r becomes the coefficient of the new symbol and r = 0.
 *  The compiler must guarantee no live value still holds the slot's old symbol. */
static inline SLRT_AAK_T SLRT_AAK(fresh)(SLRT_AAK_T a, int slot) {
  if (slot < 0 || slot >= SLRT_AAK_K || !(a.r <= DBL_MAX))
    return a;
  a = SLRT_AAK(condense)(a, 1u << slot);
  a.x[slot] = a.r;
  a.r = 0.0;
  return a;
}
