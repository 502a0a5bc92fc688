// SoundnessIATest.cpp -- every interval function encloses the true (MPFR) value at
// the corners and at random points of random input boxes (tiny, huge, negative,
// straddling, touching break points), for every function of the table.
#include "FunctionTable.h"
#include "slrt/noise_ia.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <random>
#include <sstream>

using namespace slrt_test;

namespace {

class IASoundness : public ::testing::TestWithParam<FnCase> {};

/// A point of [lo, hi]: an end, a random interior point, or a break point inside.
double pickPoint(RangeGen &G, double Lo, double Hi, const std::vector<double> &Sp,
                 int Which) {
  if (Which == 0)
    return Lo;
  if (Which == 1)
    return Hi;
  if (Which == 2)
    return G.coin(0.5) ? Lo : Hi;
  for (double S : Sp)
    if (Lo < S && S < Hi && G.coin(0.3))
      return S;
  double T = G.uniform(Lo, Hi);
  return T < Lo ? Lo : (T > Hi ? Hi : T);
}

TEST_P(IASoundness, EnclosesTrueValue) {
  const FnCase &F = GetParam();
  RangeGen G(std::hash<std::string>()(F.Name) ^ 0x1a5eedULL);
  int N = caseCount(20000);
  long Checked = 0, Violations = 0;
  std::ostringstream First;
  for (int C = 0; C < N; ++C) {
    slrt_interval X[3];
    for (int K = 0; K < F.Arity; ++K)
      G.range(F.Specials, X[K].lo, X[K].hi);
    slrt_interval R = F.IA(X);
    ASSERT_FALSE(R.lo != R.lo || R.hi != R.hi) << F.Name << " returned NaN";
    for (int S = 0; S < 4; ++S) {
      Big Args[3], Truth;
      double Pt[3];
      for (int K = 0; K < F.Arity; ++K) {
        Pt[K] = pickPoint(G, X[K].lo, X[K].hi, F.Specials, S);
        Args[K] = Big(Pt[K]);
      }
      if (!F.Ref(Truth, Args))
        continue;
      ++Checked;
      if (!inside(Truth, R.lo, R.hi)) {
        if (Violations++ < 5)
          First << "\n  " << F.Name << " X0=[" << X[0].lo << ", " << X[0].hi << "]"
                << (F.Arity > 1 ? " X1=[" + std::to_string(X[1].lo) + ", " +
                                      std::to_string(X[1].hi) + "]"
                                : "")
                << " at " << Pt[0] << (F.Arity > 1 ? ", " + std::to_string(Pt[1]) : "")
                << " true " << Truth.toDouble() << " got [" << R.lo << ", " << R.hi
                << "]";
      }
    }
  }
  EXPECT_EQ(Violations, 0) << First.str();
  EXPECT_GT(Checked, N / 4) << "too few points inside the domain";
}

std::string caseName(const ::testing::TestParamInfo<FnCase> &I) {
  std::string S;
  for (const char *P = I.param.Name; *P; ++P)
    S += std::isalnum(static_cast<unsigned char>(*P)) ? *P : '_';
  return S + "_" + std::to_string(I.index);
}

INSTANTIATE_TEST_SUITE_P(Runtime, IASoundness, ::testing::ValuesIn(functionTable()),
                         caseName);

} // namespace

// The noise's interpolation step (slrt_ia_lerp01, noise_ia.c) bounds its three
// roundings by hand, not through interval operations: (1 - s) a + s b, evaluated
// exactly in MPFR, lies in the result for a, b at the ends of A, B (the extremes, the
// function being monotone in a and b) and s at the ends of W and inside it. The
// operands are near-equal, of mixed magnitudes and signs, so the roundings of b - a
// and of the sum matter (dropping the widening of the lower end fails this).
TEST(IALerp01, EnclosesTheExactInterpolationMPFR) {
  std::mt19937_64 Rng(1213);
  std::uniform_real_distribution<double> U(-1.0, 1.0), S01(0.0, 1.0);
  std::uniform_int_distribution<int> Exp(-40, 40), Pick(0, 3);
  auto value = [&](double Near) {
    switch (Pick(Rng)) {
    case 0: return Near;                                        // equal ends
    case 1: return Near + std::ldexp(U(Rng), Exp(Rng) - 45);   // near-equal
    case 2: return std::ldexp(U(Rng), Exp(Rng));                // unrelated
    default: return -Near + std::ldexp(U(Rng), -50);            // opposite sign
    }
  };
  long Cases = caseCount(200000), Bad = 0;
  Big A, B, T, V;
  for (long I = 0; I < Cases; ++I) {
    double Base = std::ldexp(U(Rng), Exp(Rng));
    double A0 = value(Base), A1 = value(Base), B0 = value(Base), B1 = value(Base);
    slrt_interval AI = slrt_ia_make(std::min(A0, A1), std::max(A0, A1));
    slrt_interval BI = slrt_ia_make(std::min(B0, B1), std::max(B0, B1));
    double W0 = S01(Rng), W1 = Pick(Rng) == 0 ? W0 : S01(Rng);
    if (Pick(Rng) == 0)
      W0 = 0.0;
    if (Pick(Rng) == 0)
      W1 = 1.0;
    slrt_interval WI = slrt_ia_make(std::min(W0, W1), std::max(W0, W1));
    slrt_interval R = slrt_ia_lerp01(AI, BI, WI);
    double Ss[3] = {WI.lo, WI.hi, WI.lo + (WI.hi - WI.lo) * S01(Rng)};
    for (double Sv : Ss) {
      if (!(Sv >= WI.lo && Sv <= WI.hi))
        continue;
      for (int E = 0; E < 2; ++E) {
        double Av = E ? AI.hi : AI.lo, Bv = E ? BI.hi : BI.lo;
        // V = Av + Sv (Bv - Av), exactly (256 bits hold every intermediate)
        mpfr_set_d(B.get(), Bv, MPFR_RNDN);
        mpfr_sub_d(T.get(), B.get(), Av, MPFR_RNDN);
        mpfr_mul_d(T.get(), T.get(), Sv, MPFR_RNDN);
        mpfr_add_d(V.get(), T.get(), Av, MPFR_RNDN);
        if (!inside(V, R.lo, R.hi) && ++Bad <= 5)
          ADD_FAILURE() << std::hexfloat << "A = [" << AI.lo << ", " << AI.hi << "] B = ["
                        << BI.lo << ", " << BI.hi << "] s = " << Sv << " -> [" << R.lo
                        << ", " << R.hi << "]";
      }
    }
  }
  EXPECT_EQ(Bad, 0) << "of " << Cases << " cases";
}
