// TrigKernelTest.cpp -- slrt_sincos_err (slrt/trig.h), the sin/cos kernel with an
// error bound that the bounded, mixed and full affine sin/cos use on small forms.
//
// Every claim of the kernel's contract is checked against MPFR at 256 bits:
//   |s - sin x| <= es, |c - cos x| <= ec, ms (1 + 2^-51) >= |sin x|,
//   mc (1 + 2^-51) >= |cos x|, |s1 - sin x| <= es1, |c1 - cos x| <= ec1,
//   es >= 2^-51 ms, ec >= 2^-51 mc
// on random arguments of every magnitude (subnormal to 2^15 and beyond, where the libm
// path takes over), on the doubles nearest to the multiples of pi/256 (the table's
// points, where r is tiny), next to the zeros of sin and cos (where only a relative
// bound is useful) and at the reduction's edges (r near +-pi/128, x near +-2^15). The
// table is checked entry by entry for correct rounding, and a tightness test keeps the
// bound relative: es is within 2^-47 |sin x| plus the reduction's absolute term.
#include "RefMath.h"

#include "slrt/trig.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace slrt_test;

namespace {

/// pi/256, the table's step, at 256 bits.
Big step() {
  Big H;
  mpfr_const_pi(H.get(), MPFR_RNDN);
  mpfr_div_ui(H.get(), H.get(), 256, MPFR_RNDN);
  return H;
}

/// |A - B| <= E exactly (E a double); NaN E fails.
bool within(const Big &A, double B, double E) {
  Big D;
  mpfr_sub_d(D.get(), A.get(), B, MPFR_RNDN); // 256 bits: exact for these magnitudes
  mpfr_abs(D.get(), D.get(), MPFR_RNDN);
  return !std::isnan(E) && mpfr_cmp_d(D.get(), E) <= 0;
}

/// |A| <= M (1 + 2^-51) exactly.
bool bounded(const Big &A, double M) {
  Big Abs, Lim(M);
  mpfr_abs(Abs.get(), A.get(), MPFR_RNDN);
  mpfr_mul_d(Lim.get(), Lim.get(), 1.0 + 0x1p-51, MPFR_RNDU);
  return mpfr_cmp(Abs.get(), Lim.get()) <= 0;
}

/// Checks the contract at x; returns false (and reports) on a violation.
bool checkAt(double X) {
  slrt_sincos_e K = slrt_sincos_err(X);
  Big Xb(X), S, C;
  mpfr_sin_cos(S.get(), C.get(), Xb.get(), MPFR_RNDN);
  bool Ok = within(S, K.s, K.es) && within(C, K.c, K.ec) && bounded(S, K.ms) &&
            bounded(C, K.mc) && within(S, K.s1, K.es1) && within(C, K.c1, K.ec1) &&
            K.es >= K.ms * 0x1p-51 && K.ec >= K.mc * 0x1p-51;
  if (!Ok)
    ADD_FAILURE() << std::hexfloat << "x = " << X << ": s = " << K.s << " es = " << K.es
                  << " ms = " << K.ms << ", c = " << K.c << " ec = " << K.ec
                  << " mc = " << K.mc << ", s1 = " << K.s1 << " es1 = " << K.es1
                  << ", c1 = " << K.c1 << " ec1 = " << K.ec1 << "; sin = " << S.toDouble()
                  << " cos = " << C.toDouble();
  return Ok;
}

TEST(TrigKernel, TableIsCorrectlyRounded) {
  Big H = step(), T, S, C;
  for (int K = 0; K < 512; ++K) {
    mpfr_mul_ui(T.get(), H.get(), K, MPFR_RNDN);
    mpfr_sin_cos(S.get(), C.get(), T.get(), MPFR_RNDN);
    // the exact zeros: sin(0) = sin(pi) = 0, cos(pi/2) = cos(3 pi/2) = 0
    double Se = K % 256 == 0 ? 0.0 : mpfr_get_d(S.get(), MPFR_RNDN);
    double Ce = K % 256 == 128 ? 0.0 : mpfr_get_d(C.get(), MPFR_RNDN);
    EXPECT_EQ(slrt_sincos_tab[K][0], Se) << "sin, k = " << K;
    EXPECT_EQ(slrt_sincos_tab[K][1], Ce) << "cos, k = " << K;
  }
}

TEST(TrigKernel, EnclosesSinAndCosMPFR) {
  std::mt19937_64 Rng(20261213);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::uniform_int_distribution<int> Exp(-1074, 16), Pick(0, 5), Ulps(-4, 4);
  std::uniform_int_distribution<long> Mult(-2670177, 2670177); // |x| <= 2^15
  const double H = 0x1.921fb54442d18p-7;                      // pi/256 rounded
  long Cases = caseCount(200000), Bad = 0;
  for (long I = 0; I < Cases && Bad < 5; ++I) {
    double X;
    switch (Pick(Rng)) {
    case 0: // every magnitude, subnormal to 2^16 (the libm path above 2^15)
      X = std::ldexp(U(Rng), Exp(Rng));
      break;
    case 1: // the bulk of shader arguments
      X = U(Rng) * 64.0;
      break;
    case 2: // the whole fast range
      X = U(Rng) * 0x1p15;
      break;
    case 3: { // the doubles next to k pi/256 (r tiny, and the zeros at k pi/2)
      double P = (double)Mult(Rng) * H;
      X = P;
      for (int N = Ulps(Rng); N != 0; N += N > 0 ? -1 : 1)
        X = std::nextafter(X, N > 0 ? INFINITY : -INFINITY);
      break;
    }
    case 4: // near the reduction's edge: r close to +-pi/512
      X = ((double)Mult(Rng) + (U(Rng) > 0 ? 0.5 : -0.5)) * H * (1.0 + U(Rng) * 0x1p-40);
      break;
    default: // near the zeros of sin and cos: k pi/2 plus a tiny offset
      X = (double)(Mult(Rng) / 128) * (128 * H) + std::ldexp(U(Rng), Exp(Rng) / 20 - 20);
      break;
    }
    if (!checkAt(X))
      ++Bad;
  }
  EXPECT_EQ(Bad, 0) << "of " << Cases << " cases";
}

TEST(TrigKernel, EdgesAndSpecials) {
  const double Edges[] = {0.0,
                          -0.0,
                          0x1p-1074,
                          -0x1p-1074,
                          0x1p-1022,
                          0x1p-540,
                          1e-300,
                          0x1p-26,
                          0x1.921fb54442d18p-7,  // pi/256, the table's step
                          0x1.921fb54442d18p-8,  // pi/512, the reduction's edge
                          0x1.921fb54442d18p+0,  // pi/2
                          0x1.921fb54442d18p+1,  // pi
                          0x1.2d97c7f3321d2p+2,  // 3 pi/2
                          0x1.921fb54442d18p+2,  // 2 pi
                          355.0,                 // close to 113 pi
                          0x1p15,                // the last kernel argument
                          std::nextafter(0x1p15, INFINITY), // the first libm one
                          -0x1p15,
                          1e6,
                          1e22,
                          0x1.fffffffffffffp1023};
  for (double X : Edges) {
    EXPECT_TRUE(checkAt(X)) << X;
    EXPECT_TRUE(checkAt(-X)) << -X;
  }
  // NaN and the infinities: NaN out (the affine operations map it to the entire line)
  for (double X : {NAN, INFINITY, -INFINITY}) {
    slrt_sincos_e K = slrt_sincos_err(X);
    EXPECT_TRUE(std::isnan(K.s) && std::isnan(K.c)) << X;
  }
}

// The bound is relative near the zeros: es <= 2^-47 |sin x| + |k| 2^-87 + 2^-1020
// (the reduction's absolute term), so a centre next to a zero of sin keeps its digits.
TEST(TrigKernel, BoundIsRelative) {
  std::mt19937_64 Rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::uniform_int_distribution<int> Exp(-60, 14);
  for (int I = 0; I < 20000; ++I) {
    double X = std::ldexp(U(Rng), Exp(Rng));
    if (I % 2)
      X += (double)(int)(U(Rng) * 300) * 0x1.921fb54442d18p+0; // next to k pi/2
    slrt_sincos_e K = slrt_sincos_err(X);
    double Kd = std::fabs(std::nearbyint(X * 0x1.45f306dc9c883p+6));
    Big Xb(X), S, C;
    mpfr_sin_cos(S.get(), C.get(), Xb.get(), MPFR_RNDN);
    double Sa = std::fabs(S.toDouble()), Ca = std::fabs(C.toDouble());
    EXPECT_LE(K.es, Sa * 0x1p-47 + Kd * 0x1p-87 + 0x1p-1020) << std::hexfloat << X;
    EXPECT_LE(K.ec, Ca * 0x1p-47 + Kd * 0x1p-87 + 0x1p-1020) << std::hexfloat << X;
  }
}

} // namespace
