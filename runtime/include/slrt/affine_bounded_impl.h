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

/* The K = 2 form as one 4-lane vector [c, x0, x1, r] (GCC/Clang vector extensions: one
   AVX register with -march=x86-64-v3, two SSE2 registers on baseline x86-64). Every
   lane operation is the IEEE operation of the scalar code; only the order of the short
   nonnegative sums differs, which the (1 + 2^-49) factors cover for any order
   (docs/runtime-math.md 4.1). SLRT_NO_VEC selects the scalar code. */
#if !defined(SLRT_AA_VEC) && !defined(SLRT_NO_VEC) && (defined(__GNUC__) || defined(__clang__))
#define SLRT_AA_VEC 1
typedef double slrt_v4d __attribute__((vector_size(32), aligned(8)));
typedef long long slrt_v4i __attribute__((vector_size(32), aligned(8)));
/* (vectors are never passed by value: without AVX that changes the ABI) */
/** The lanes of a K = 2 form, built from its fields: an operand in memory is then read
 *  by loads no wider than the stores that wrote it (a 32-byte load that spans two
 *  16-byte stores stalls store forwarding; the expression benchmark ran 1.8x slower). */
#define SLRT_AA2_LANES(a) ((slrt_v4d){(a).c, (a).x[0], (a).x[1], (a).r})
/** |v| lane-wise (clears the sign bits). */
#define SLRT_V4D_ABS(v)                                                                  \
  ((slrt_v4d)((slrt_v4i)(v) & (slrt_v4i){0x7fffffffffffffffLL, 0x7fffffffffffffffLL,    \
                                         0x7fffffffffffffffLL, 0x7fffffffffffffffLL}))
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
 *  exact; s = sum |z_i| bounds the coefficients (their rounding and overflow). l.d, the
 *  band's error, is added last: it is the late operand when the band follows a libm
 *  call. */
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
    s += fabs(z.x[i]);
  }
  z.r = slrt_rad_up(l.d + (fabs(l.alpha) * a.r + s * 0x1p-52));
  return SLRT_AAK(fin_r)(z);
}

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
 *  radius would give NaN and so the entire line. The rounding bounds |a.c| sb + |b.c| sa
 *  and cmag are >= every |coefficient| and |centre|, so an overflow makes r non-finite. */
static inline SLRT_AAK_MUL_INLINE SLRT_AAK_T SLRT_AAK(mul)(SLRT_AAK_T a, SLRT_AAK_T b) {
  SLRT_AAK_T z;
  double sa = 0, sb = 0, diag = 0, dabs = 0, aac, abc, va, wb, pq, quad, pc, cmag;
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
  cmag = fabs(pc) + 0.5 * dabs;
  pq = sa * sb;
  quad = pq - 0.5 * dabs + pq * 0x1p-48; /* >= sa sb - D/2: (3K+5) u <= 32 u, K <= 8 */
  /* rounding: centre <= 2^-49 cmag, coefficients <= 2^-50 (|a.c| sb + |b.c| sa) */
  z.r = slrt_rad_up((a.r * wb + b.r * va) +
                    ((quad + cmag * 0x1p-49) + (aac * sb + abc * sa) * 0x1p-50));
  return SLRT_AAK(fin_r)(z);
}

#if SLRT_AAK_K == 2 && defined(SLRT_AA_VEC)
/* K = 2 in lanes A = [a.c, a.x0, a.x1, a.r], U = |A| (likewise B, V). The same radius
   as the scalar code, regrouped (docs/runtime-math.md 4.3):
     |a.c| b.r + |b.c| a.r + (sa + a.r)(sb + b.r) - D/2
   with G = |a.c| V + |b.c| U: G[3] = |a.c| b.r + |b.c| a.r, G[1] + G[2] = |a.c| sb +
   |b.c| sa (the coefficients' rounding bound), and ua = U[1] + U[2] + U[3] = sa + a.r,
   ub = sb + b.r. T = a.c B + b.c A holds the coefficients in lanes 1 and 2. */
static inline SLRT_AAK_T SLRT_AAK(mul_lanes)(SLRT_AAK_T a, SLRT_AAK_T b) {
  SLRT_AAK_T z;
  slrt_v4d A = SLRT_AA2_LANES(a), B = SLRT_AA2_LANES(b), U, V, P, T, G;
  double pc, diag, dabs, ua, ub, pq, quad, cmag;
  U = SLRT_V4D_ABS(A);
  V = SLRT_V4D_ABS(B);
  ua = (U[1] + U[2]) + U[3];
  ub = (V[1] + V[2]) + V[3];
  /* is_zero(a), is_zero(b): a sum of nonnegative terms is 0 exactly when every term is */
  if (SLRT_UNLIKELY(slrt_min(U[0] + ua, V[0] + ub) == 0.0))
    return SLRT_AAK(const)(0.0);
  P = A * B;
  T = a.c * B + b.c * A;
  G = U[0] * V + V[0] * U;
  pc = P[0];
  diag = P[1] + P[2];
  dabs = fabs(P[1]) + fabs(P[2]);
  T[0] = pc + 0.5 * diag;
  cmag = fabs(pc) + 0.5 * dabs;
  pq = ua * ub;
  quad = pq - 0.5 * dabs + pq * 0x1p-48; /* >= ua ub - D/2: 13 u <= 32 u */
  /* rounding: centre <= 2^-49 cmag, coefficients <= 2^-50 (|a.c| sb + |b.c| sa) */
  T[3] = slrt_rad_up(G[3] + ((quad + cmag * 0x1p-49) + (G[1] + G[2]) * 0x1p-50));
  memcpy(&z, &T, sizeof z); /* one vector store, as in add */
  return SLRT_AAK(fin_r)(z);
}
#endif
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
