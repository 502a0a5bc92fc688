// TightnessTest.cpp -- AA keeps correlations (x - x = 0, x*x, the paper's 1/x), is
// strictly tighter than IA on correlated expressions, and every function's result
// width stays within a stated factor of the true range (dense MPFR sampling).
#include "FunctionTable.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <cstdio>

using namespace slrt_test;

namespace {

TEST(Tightness, XMinusXIsExactlyZero) {
  // exact sums: no rounding error in r (a bounded form's r is independent noise, so
  // x - x keeps 2r; only the full forms give exactly 0 for a rounded x, below)
  slrt_aa4 X = slrt_aa4_add(slrt_aa4_input(0.25, 0.125, 0), slrt_aa4_input(2.0, -0.75, 1));
  slrt_aa4 D = slrt_aa4_sub(X, X);
  slrt_interval R = slrt_aa4_range(D);
  EXPECT_EQ(R.lo, 0.0);
  EXPECT_EQ(R.hi, 0.0);
  slrt_aaf_reset(SLRT_AAF_FIRST_FRESH);
  slrt_aaf F = slrt_aaf_sin(slrt_aaf_input(0.3, 0.1, 0)); // carries a fresh symbol
  slrt_interval RF = slrt_aaf_range(slrt_aaf_sub(F, F));
  EXPECT_EQ(RF.lo, 0.0);
  EXPECT_EQ(RF.hi, 0.0);
}

TEST(Tightness, XTimesXOnMinusOneOne) {
  slrt_aa2 X = slrt_aa2_input(0.0, 1.0, 0);
  slrt_interval R = slrt_aa2_range(slrt_aa2_mul(X, X));
  // [0, 1] up to the rounding slack of the quadratic term (2^-48 relative)
  EXPECT_GE(R.lo, -0x1p-46);
  EXPECT_LE(R.lo, 0.0);
  EXPECT_GE(R.hi, 1.0);
  EXPECT_LE(R.hi, 1.0 + 0x1p-46);
  // the paper's u*v bound alone would give [-1, 1]
}

TEST(Tightness, ReciprocalMatchesPaperAppendix) {
  // x in [0.5, 2]: alpha = -1, beta = 2.25, delta = 0.25 (paper, Appendix / Fig. 9)
  slrt_lin L = slrt_lin_recip(1.25, 0.5, 2.0);
  EXPECT_EQ(L.alpha, -1.0);
  EXPECT_NEAR(L.c - L.alpha * 1.25, 2.25, 1e-15);
  EXPECT_GE(L.d, 0.25);
  EXPECT_NEAR(L.d, 0.25, 1e-14);
  slrt_aa4 Z = slrt_aa4_recip(slrt_aa4_input(1.25, 0.75, 0));
  EXPECT_NEAR(Z.x[0], -0.75, 1e-13);
  EXPECT_NEAR(Z.c + 1.25, 2.25, 1e-13);
  EXPECT_NEAR(Z.r, 0.25, 1e-13);
  slrt_aaf_reset(SLRT_AAF_FIRST_FRESH);
  slrt_aaf F = slrt_aaf_recip(slrt_aaf_input(1.25, 0.75, 0));
  ASSERT_EQ(F.n, 2);
  EXPECT_NEAR(F.x[0], -0.75, 1e-13);
  EXPECT_NEAR(F.x[1], 0.25, 1e-13);
}

TEST(Tightness, AAStrictlyTighterThanIAOnCorrelatedExpressions) {
  slrt_aa4 X = slrt_aa4_input(0.5, 0.5, 0), Y = slrt_aa4_input(0.2, 0.3, 1);
  slrt_interval IX = slrt_aa4_range(X), IY = slrt_aa4_range(Y);
  // x*x - x on [0, 1]: true [-1/4, 0]
  slrt_interval A = slrt_aa4_range(slrt_aa4_sub(slrt_aa4_mul(X, X), X));
  slrt_interval I = slrt_ia_sub(slrt_ia_mul(IX, IX), IX);
  EXPECT_LT(A.hi - A.lo, 0.75 * (I.hi - I.lo));
  // (x+y)*(x-y)
  slrt_interval A2 =
      slrt_aa4_range(slrt_aa4_mul(slrt_aa4_add(X, Y), slrt_aa4_sub(X, Y)));
  slrt_interval I2 = slrt_ia_mul(slrt_ia_add(IX, IY), slrt_ia_sub(IX, IY));
  EXPECT_LT(A2.hi - A2.lo, I2.hi - I2.lo);
  // the benchmark expression over x in [1, 1.1], y in [0.5, 0.6]
  slrt_aa2 X2 = slrt_aa2_input(1.05, 0.05, 0), Y2 = slrt_aa2_input(0.55, 0.05, 1);
  slrt_interval B = slrt_aa2_range(slrt_aa2_add(
      slrt_aa2_sub(slrt_aa2_mul(X2, X2), X2), slrt_aa2_mul(slrt_aa2_sin(Y2), X2)));
  slrt_interval JX = slrt_ia_make(1.0, 1.1), JY = slrt_ia_make(0.5, 0.6);
  slrt_interval IB = slrt_ia_add(slrt_ia_sub(slrt_ia_mul(JX, JX), JX),
                                 slrt_ia_mul(slrt_ia_sin(JY), JX));
  EXPECT_LT(B.hi - B.lo, 0.8 * (IB.hi - IB.lo));
  std::printf("bench expr widths: IA %.6g, AA(K=2) %.6g\n", IB.hi - IB.lo, B.hi - B.lo);
}

TEST(Tightness, Max8MinusXIsSoundAndExactWhereDecided) {
  // DESIGN 11: |lo| > hi
  slrt_aa4 X = slrt_aa4_input(-5.0, 15.0, 0); // [-20, 10]
  slrt_interval R = slrt_aa4_range(
      slrt_aa4_sub(slrt_aa4_max(X, slrt_aa4_const(8.0)), X));
  EXPECT_LE(R.lo, 0.0);
  EXPECT_GE(R.hi, 28.0);
  EXPECT_LE(R.hi - R.lo, 2.0 * 28.0);
}

TEST(Tightness, XLessThanXPlusOneIsDecided) {
  slrt_aa4 X = slrt_aa4_input(0.0, 100.0, 0);
  slrt_aa4 W = slrt_aa4_lt(X, slrt_aa4_addc(X, 1.0));
  slrt_interval R = slrt_aa4_range(W);
  EXPECT_EQ(R.lo, 1.0);
  EXPECT_EQ(R.hi, 1.0);
}

// Decided weights combine into decided weights: and/or of exact 0s and 1s are exact
// (through a product they would be 1 +- 2^-47, and blend would mix both branches), and
// a decided operand passes the other one through unchanged.
template <class F, F (*Weight)(int, int), F (*And)(F, F), F (*Or)(F, F),
          slrt_interval (*Range)(F)>
void decidedWeightsStayDecided() {
  F One = Weight(1, 0), Zero = Weight(0, 1), Half = Weight(0, 0);
  auto isPoint = [](slrt_interval R, double V) { return R.lo == V && R.hi == V; };
  EXPECT_TRUE(isPoint(Range(And(One, One)), 1.0));
  EXPECT_TRUE(isPoint(Range(And(One, Zero)), 0.0));
  EXPECT_TRUE(isPoint(Range(And(Zero, Half)), 0.0));
  EXPECT_TRUE(isPoint(Range(Or(Zero, Zero)), 0.0));
  EXPECT_TRUE(isPoint(Range(Or(One, Zero)), 1.0));
  EXPECT_TRUE(isPoint(Range(Or(Half, One)), 1.0));
  slrt_interval H = Range(Half), AH = Range(And(One, Half)), OH = Range(Or(Zero, Half));
  EXPECT_EQ(AH.lo, H.lo);
  EXPECT_EQ(AH.hi, H.hi);
  EXPECT_LE(OH.lo, H.lo); // 1 - (1 - h): the two exact subtractions keep [0, 1]
  EXPECT_GE(OH.hi, H.hi);
  EXPECT_LE(OH.hi - OH.lo, 1.0 + 0x1p-40);
}

TEST(Tightness, DecidedWeightsStayDecided) {
  decidedWeightsStayDecided<slrt_aa2, slrt_aa2_weight, slrt_aa2_and, slrt_aa2_or,
                            slrt_aa2_range>();
  decidedWeightsStayDecided<slrt_aa4, slrt_aa4_weight, slrt_aa4_and, slrt_aa4_or,
                            slrt_aa4_range>();
  decidedWeightsStayDecided<slrt_am4, slrt_am4_weight, slrt_am4_and, slrt_am4_or,
                            slrt_am4_range>();
}

/// One row of the width table: a function on a range and the stated factors.
struct WidthRow {
  const char *Fn;
  double Lo, Hi;
  double IAFactor, AAFactor;
};

// Regression (found by the end-to-end soundness test): an exact 0 times the entire line
// was the entire line (0 * inf = NaN in the radius), so eroded's Ci = Oi * (...) was
// unbounded exactly where Oi is surely 0.
TEST(Tightness, ExactZeroTimesEntireIsZero) {
  slrt_interval R4 = slrt_aa4_range(slrt_aa4_mul(slrt_aa4_const(0.0), slrt_aa4_entire()));
  EXPECT_EQ(R4.lo, 0.0);
  EXPECT_EQ(R4.hi, 0.0);
  R4 = slrt_aa4_range(slrt_aa4_mul(slrt_aa4_entire(), slrt_aa4_const(0.0)));
  EXPECT_EQ(R4.lo, 0.0);
  EXPECT_EQ(R4.hi, 0.0);
  slrt_aaf_reset(SLRT_AAF_FIRST_FRESH);
  slrt_interval RF = slrt_aaf_range(slrt_aaf_mul(slrt_aaf_const(0.0), slrt_aaf_entire()));
  EXPECT_EQ(RF.lo, 0.0);
  EXPECT_EQ(RF.hi, 0.0);
  // a nonzero factor still gives the entire line
  slrt_interval RN = slrt_aa4_range(slrt_aa4_mul(slrt_aa4_const(0.5), slrt_aa4_entire()));
  EXPECT_EQ(RN.lo, -SLRT_INF);
  EXPECT_EQ(RN.hi, SLRT_INF);
}

// Regression (found by the end-to-end soundness test): normalize of an undecided
// faceforward -- N (2w - 1), whose range contains the zero vector -- was the entire
// line in AA; each component of a unit vector is in [-1, 1], as IA already clips.
TEST(Tightness, NormalizeOfUndecidedFaceforwardStaysInUnitBox) {
  slrt_aa4_3 N = slrt_aa4_3_make(slrt_aa4_input(0.6, 0.05, 0), slrt_aa4_const(0.3),
                                 slrt_aa4_input(0.2, 0.05, 1));
  // I is perpendicular to N at the centre, so the side is undecided
  slrt_aa4_3 I = slrt_aa4_3_make(slrt_aa4_input(0.0, 0.1, 1), slrt_aa4_const(-0.2),
                                 slrt_aa4_const(0.3));
  slrt_aa4_3 F = slrt_aa4_3_normalize(slrt_aa4_3_faceforward(N, I, N));
  slrt_aa4 C[3] = {F.x, F.y, F.z};
  for (const slrt_aa4 &X : C) {
    // [-1, 1] up to range()'s own outward rounding of the hull (2^-49 relative)
    slrt_interval R = slrt_aa4_range(X);
    EXPECT_GE(R.lo, -1.0 - 0x1p-45);
    EXPECT_LE(R.hi, 1.0 + 0x1p-45);
  }
  // a decided, well-conditioned normalize keeps its affine form (no clipping)
  slrt_aa4_3 G = slrt_aa4_3_normalize(N);
  EXPECT_NE(G.x.x[0], 0.0);
}

TEST(Tightness, WidthTable) {
  std::vector<FnCase> Table = functionTable();
  auto find = [&](const char *N) -> const FnCase & {
    for (const FnCase &F : Table)
      if (std::string(F.Name) == N)
        return F;
    return Table[0];
  };
  // Stated factors: result hull width / true range width (docs/runtime-math.md 6);
  // a single AA operation picks the narrower of its Chebyshev and constant bands.
  const WidthRow Rows[] = {
      {"recip", 0.5, 2.0, 1.001, 1.35},
      {"sqrt", 0.0, 1.0, 1.001, 1.27},
      {"sqrt", 1.0, 4.0, 1.001, 1.1},
      {"inversesqrt", 1.0, 4.0, 1.001, 1.27},
      {"exp", 0.0, 1.0, 1.001, 1.14},
      {"exp", -2.0, 3.0, 1.001, 1.5},
      {"log", 0.5, 2.0, 1.001, 1.19},
      {"log", 1.0, 1.1, 1.001, 1.03},
      {"sin", 0.5, 0.6, 1.001, 1.02},
      {"sin", 0.0, 1.0, 1.001, 1.21},
      {"sin", 1.0, 2.0, 1.001, 1.25},
      {"cos", -0.5, 0.5, 1.001, 1.01},
      {"tan", -0.5, 0.5, 1.001, 1.26},
      {"asin", 0.0, 0.9, 1.001, 1.01},
      {"acos", -0.9, 0.9, 1.001, 1.01},
      {"atan", -2.0, 2.0, 1.001, 1.01},
      {"atan", 0.0, 3.0, 1.001, 1.01},
      {"abs", -1.0, 3.0, 1.001, 1.18},
      {"sqr", -1.0, 1.0, 1.001, 1.01},
      {"powi3", -1.0, 2.0, 1.001, 1.01},
      {"powi4", 0.5, 1.5, 1.001, 1.34},
      {"powr0.5", 0.25, 4.0, 1.001, 1.17},
      {"powr2.5", 0.0, 2.0, 1.001, 1.34},
      {"floor", 0.5, 1.5, 1.001, 1.01},
      {"round", 0.2, 2.7, 1.001, 1.18},
      {"smoothstep01", 0.2, 0.8, 1.001, 1.01},
      {"clamp01", -0.5, 0.5, 1.001, 1.52},
      {"mod1", 0.2, 0.9, 1.001, 1.01},
  };
  std::printf("%-14s %10s %10s %12s %10s %10s\n", "function", "lo", "hi", "true width",
              "IA/true", "AA/true");
  for (const WidthRow &Row : Rows) {
    const FnCase &F = find(Row.Fn);
    ASSERT_STREQ(F.Name, Row.Fn);
    double TLo = INFINITY, THi = -INFINITY;
    for (int I = 0; I <= 4000; ++I) {
      Big A[1] = {Big(Row.Lo + (Row.Hi - Row.Lo) * I / 4000.0)}, T;
      if (!F.Ref(T, A))
        continue;
      TLo = std::fmin(TLo, T.toDouble());
      THi = std::fmax(THi, T.toDouble());
    }
    slrt_interval X = slrt_ia_make(Row.Lo, Row.Hi);
    slrt_interval RI = F.IA(&X);
    slrt_aa4 AX = slrt_aa4_input(0.5 * Row.Lo + 0.5 * Row.Hi, 0.5 * (Row.Hi - Row.Lo), 0);
    slrt_interval RA = slrt_aa4_range(F.AA4(&AX));
    double TW = THi - TLo;
    double FI = (RI.hi - RI.lo) / TW, FA = (RA.hi - RA.lo) / TW;
    std::printf("%-14s %10.4g %10.4g %12.6g %10.4f %10.4f\n", Row.Fn, Row.Lo, Row.Hi, TW,
                FI, FA);
    EXPECT_LE(FI, Row.IAFactor) << Row.Fn << " [" << Row.Lo << ", " << Row.Hi << "]";
    EXPECT_LE(FA, Row.AAFactor) << Row.Fn << " [" << Row.Lo << ", " << Row.Hi << "]";
  }
}


// ---- bounded core operations: the one-test overflow rule and the exact-zero rule ----
// (affine_bounded_impl.h, docs/runtime-math.md 4.1 and 4.3: every operation tests only
// r, relying on its rounding bound to be infinite or NaN whenever a component overflowed)

template <class T> void expectEntireAndFinite(const T &Z, const char *What) {
  EXPECT_TRUE(std::isfinite(Z.c)) << What;
  for (double X : Z.x)
    EXPECT_TRUE(std::isfinite(X)) << What;
  EXPECT_EQ(Z.r, HUGE_VAL) << What;
  slrt_interval R = ov::range(Z);
  EXPECT_EQ(R.lo, -HUGE_VAL) << What;
  EXPECT_EQ(R.hi, HUGE_VAL) << What;
}

template <class T, T (*Input)(double, double, int), T (*Add)(T, T), T (*Sub)(T, T),
          T (*Mul)(T, T), T (*Scale)(T, double), T (*Divc)(T, double),
          T (*Lin)(T, slrt_lin), T (*Const)(double)>
void overflowCases() {
  const double Big = 0x1.8p1023; // 0.75 DBL_MAX
  T X = Input(Big, Big / 2, 0);
  expectEntireAndFinite(Add(X, X), "add: centre and coefficient overflow");
  expectEntireAndFinite(Add(Input(1.0, Big, 0), Input(1.0, Big, 0)), "add: coefficient");
  expectEntireAndFinite(Add(Input(Big, 1.0, 0), Input(Big, 1.0, 1)), "add: centre only");
  expectEntireAndFinite(Sub(X, Input(-Big, 1.0, 1)), "sub: centre");
  expectEntireAndFinite(Mul(Input(1e300, 1.0, 0), Input(1.0, 1e10, 1)), "mul: coefficient");
  expectEntireAndFinite(Mul(Const(1e200), Const(1e200)), "mul: centre");
  expectEntireAndFinite(Mul(Input(0.0, 1e200, 0), Input(0.0, 1e200, 1)), "mul: quadratic");
  expectEntireAndFinite(Scale(Input(1.0, 1e300, 0), 1e10), "scale");
  expectEntireAndFinite(Divc(Input(1.0, 1e300, 0), 1e-10), "divc");
  slrt_lin Steep = {1e10, 0.0, 0.0}, BadC = {1.0, HUGE_VAL, 0.0};
  expectEntireAndFinite(Lin(Input(0.0, 1e300, 0), Steep), "lin: coefficient");
  expectEntireAndFinite(Lin(Input(0.0, 1.0, 0), BadC), "lin: non-finite centre");
}

TEST(BoundedCoreOps, OverflowGivesTheEntireLineWithFiniteComponents) {
  overflowCases<slrt_aa2, slrt_aa2_input, slrt_aa2_add, slrt_aa2_sub, slrt_aa2_mul,
                slrt_aa2_scale, slrt_aa2_divc, slrt_aa2_lin, slrt_aa2_const>();
  overflowCases<slrt_aa4, slrt_aa4_input, slrt_aa4_add, slrt_aa4_sub, slrt_aa4_mul,
                slrt_aa4_scale, slrt_aa4_divc, slrt_aa4_lin, slrt_aa4_const>();
  overflowCases<slrt_aa8, slrt_aa8_input, slrt_aa8_add, slrt_aa8_sub, slrt_aa8_mul,
                slrt_aa8_scale, slrt_aa8_divc, slrt_aa8_lin, slrt_aa8_const>();
}


// The bounded square (what the emitter calls for x * x) is mul(a, a) with the shared
// terms formed once: the same centre and coefficients bit for bit, a radius that
// bounds the same real number, the exact-zero rule and the overflow rule. Its
// soundness against MPFR is AASoundness's (the table's sqr).
template <class F, F (*Input)(double, double, int), F (*Mul)(F, F), F (*Sqr)(F),
          F (*Const)(double), F (*Entire)()>
void squareIsTheProduct() {
  std::mt19937_64 Rng(1213);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::uniform_int_distribution<int> Exp(-30, 30);
  constexpr int K = sizeof(F().x) / sizeof(double);
  for (int I = 0; I < 100000; ++I) {
    F A = Const(0.0);
    A.c = std::ldexp(U(Rng), Exp(Rng));
    for (int J = 0; J < K; ++J)
      A.x[J] = I % 5 == J ? 0.0 : std::ldexp(U(Rng), Exp(Rng));
    A.r = I % 3 ? std::ldexp(std::fabs(U(Rng)), Exp(Rng)) : 0.0;
    F S = Sqr(A), M = Mul(A, A);
    ASSERT_EQ(S.c, M.c) << I;
    for (int J = 0; J < K; ++J)
      ASSERT_EQ(S.x[J], M.x[J]) << I;
    ASSERT_LE(S.r, M.r * (1 + 0x1p-48) + 0x1p-1020) << I;
    ASSERT_LE(M.r, S.r * (1 + 0x1p-48) + 0x1p-1020) << I;
  }
  F Z = Sqr(Const(0.0));
  EXPECT_EQ(Z.c, 0.0);
  EXPECT_EQ(Z.r, 0.0);
  F E = Sqr(Entire());
  EXPECT_FALSE(E.r <= DBL_MAX);
  F Big = Sqr(Input(0x1p600, 0x1p599, 0));
  EXPECT_FALSE(Big.r <= DBL_MAX) << "an overflowing square is the entire line";
  EXPECT_TRUE(std::isfinite(Big.c));
  // x * x for x = e_0 over [-1, 1]: [0, 1] as the product
  slrt_interval R = slrt_aa2_range(slrt_aa2_sqr(slrt_aa2_input(0.0, 1.0, 0)));
  EXPECT_LE(R.lo, 0.0);
  EXPECT_GE(R.lo, -0x1p-46);
  EXPECT_GE(R.hi, 1.0);
}

TEST(BoundedCoreOps, SquareIsTheProductWithItself) {
  squareIsTheProduct<slrt_aa2, slrt_aa2_input, slrt_aa2_mul, slrt_aa2_sqr, slrt_aa2_const,
                     slrt_aa2_entire>();
  squareIsTheProduct<slrt_aa4, slrt_aa4_input, slrt_aa4_mul, slrt_aa4_sqr, slrt_aa4_const,
                     slrt_aa4_entire>();
  squareIsTheProduct<slrt_aa8, slrt_aa8_input, slrt_aa8_mul, slrt_aa8_sqr, slrt_aa8_const,
                     slrt_aa8_entire>();
}

TEST(BoundedCoreOps, ExactZeroRuleFromTheRadiusSums) {
  // exactly 0 times a form or the entire line is exactly 0; 0 +- r (r > 0) is not zero
  slrt_aa2 Zero = slrt_aa2_const(0.0), E = slrt_aa2_entire();
  slrt_aa2 X = slrt_aa2_input(0.5, 0.25, 1);
  for (slrt_aa2 Z : {slrt_aa2_mul(Zero, X), slrt_aa2_mul(X, Zero), slrt_aa2_mul(Zero, E),
                     slrt_aa2_mul(E, Zero)}) {
    EXPECT_EQ(Z.c, 0.0);
    EXPECT_EQ(Z.x[0], 0.0);
    EXPECT_EQ(Z.x[1], 0.0);
    EXPECT_EQ(Z.r, 0.0);
  }
  slrt_aa2 Small = Zero;
  Small.r = 0x1p-1074;
  expectEntireAndFinite(slrt_aa2_mul(Small, E), "tiny radius times the entire line");
  slrt_aa2 Slot = Zero;
  Slot.x[1] = 0x1p-1074;
  expectEntireAndFinite(slrt_aa2_mul(E, Slot), "tiny coefficient times the entire line");
  // sums of constants and of inputs in disjoint slots stay exact (TwoSum in add)
  slrt_interval R = slrt_aa2_range(slrt_aa2_add(slrt_aa2_const(0.5), slrt_aa2_const(0.25)));
  EXPECT_EQ(R.lo, 0.75);
  EXPECT_EQ(R.hi, 0.75);
  slrt_aa2 UV = slrt_aa2_add(slrt_aa2_input(0.25, 0.125, 0), slrt_aa2_input(2.0, -0.75, 1));
  EXPECT_EQ(UV.r, 0.0);
}

} // namespace
