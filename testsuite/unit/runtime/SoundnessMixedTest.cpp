// SoundnessMixedTest.cpp -- every function of the mixed affine types slrt_am2/4/8
// (slrt/affine_mixed_impl.h: a bounded form f plus an interval hull h) encloses the
// true (MPFR) value. Inputs are correlated bounded forms (shared noise symbols, an
// optional error radius) whose hull h is either the form's own range or a random
// sub-interval of it, as interval arithmetic makes it in a shader. Only points whose
// input values lie in every input's hull are values the inputs can take, so points
// are drawn from the symbol box and kept when they do (rejection sampling). At each
// kept point, corners of the box included, two properties are checked exactly:
//   - the true value lies in range(z) (the mixed range, form hull & h);
//   - the form alone still encloses it: |f(x(e)) - (z0 + sum z_i e_i)| <= r.
// Default: 3000-10000 cases per function and K; 10^6 with SLC_FULL_TESTS=1.
// A second property: the mixed range is never wider than interval arithmetic over
// the same operand ranges.
#include "FormSupport.h"
#include "FunctionTable.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iomanip>
#include <sstream>

using namespace slrt_test;

namespace {

/// An input form: c + sum coef_j e_j + r t, with hull [HLo, HHi].
struct MixedSpec {
  double C, Coef[MaxSyms], R, HLo, HHi;
};

template <class B> B buildForm(const MixedSpec &S, int M) {
  return buildBoundedForm<B>(S.C, S.Coef, S.R, M);
}

/// The value of an input at symbols E and error unknown T, exactly.
Big inputValue(const MixedSpec &S, int M, const double *E, double T) {
  Big V(S.C), Tmp;
  for (int J = 0; J < M; ++J) {
    Big Cf(S.Coef[J]);
    mpfr_mul_d(P(Tmp), P(Cf), E[J], MPFR_RNDN);
    mpfr_add(P(V), P(V), P(Tmp), MPFR_RNDN);
  }
  Big Rr(S.R);
  mpfr_mul_d(P(Tmp), P(Rr), T, MPFR_RNDN);
  mpfr_add(P(V), P(V), P(Tmp), MPFR_RNDN);
  return V;
}

/// A random input form; its hull is the whole range of the form, or (60 %) a random
/// sub-interval containing the form's value at the anchor symbols Anchor (E and the
/// error unknown), so that the inputs' hulls are consistent with each other: the
/// anchor is a point every input can take at once.
MixedSpec randomSpec(RangeGen &G, const std::vector<double> &Sp, int M,
                     const double *Anchor) {
  double Lo, Hi;
  G.range(Sp, Lo, Hi);
  MixedSpec S;
  S.C = 0.5 * Lo + 0.5 * Hi;
  double Rad = 0.5 * (Hi - Lo);
  S.R = G.coin(0.3) ? Rad * G.uniform(0.0, 0.5) : 0.0;
  double Left = Rad - S.R, W[MaxSyms], Sum = 0;
  for (int J = 0; J < M; ++J)
    Sum += (W[J] = G.coin(0.2) ? 0.0 : G.uniform(0.0, 1.0));
  for (int J = 0; J < M; ++J)
    S.Coef[J] = Sum > 0 ? (G.coin(0.5) ? 1 : -1) * Left * W[J] / Sum : 0.0;
  for (int J = M; J < MaxSyms; ++J)
    S.Coef[J] = 0.0;
  // the form's own extent (the split over the symbols may leave it narrower than
  // [Lo, Hi], e.g. a constant)
  double Ext = S.R;
  for (int J = 0; J < M; ++J)
    Ext += std::fabs(S.Coef[J]);
  Lo = S.C - Ext * (1 + 0x1p-40);
  Hi = S.C + Ext * (1 + 0x1p-40);
  S.HLo = Lo;
  S.HHi = Hi;
  if (G.coin(0.6) && Hi > Lo) {
    // the anchor value, widened by far more than its rounding
    double V = S.C + S.R * Anchor[MaxSyms];
    for (int J = 0; J < M; ++J)
      V += S.Coef[J] * Anchor[J];
    double Slack = (std::fabs(S.C) + Rad) * 0x1p-40;
    double A = V - Slack - G.uniform(0.0, 1.0) * (V - Lo), Bv = V + Slack + G.uniform(0.0, 1.0) * (Hi - V);
    S.HLo = std::fmax(Lo, A);
    S.HHi = std::fmin(Hi, Bv);
  }
  return S;
}

/// F.Arity random mixed operands with a common anchor: their specs S, the values X
/// (a form over M symbols with its narrower hull) and the hulls XI.
template <class T, class B>
void randomOperands(RangeGen &G, const FnCase &F, int M, T (*FromForm)(B, slrt_interval),
                    MixedSpec S[3], T X[3], slrt_interval XI[3]) {
  double Anchor[MaxSyms + 1];
  for (double &A : Anchor)
    A = G.uniform(-1.0, 1.0);
  for (int K = 0; K < F.Arity; ++K) {
    S[K] = randomSpec(G, F.Specials, M, Anchor);
    XI[K] = slrt_ia_make(S[K].HLo, S[K].HHi);
    X[K] = FromForm(buildForm<B>(S[K], M), XI[K]);
  }
}

template <class T, class B>
void runMixed(const FnCase &F, T (*Fn)(const T *), B (*Form)(T), T (*FromForm)(B, slrt_interval),
              int M, int N, const char *Mode) {
  RangeGen G(std::hash<std::string>()(F.Name) ^ std::hash<std::string>()(Mode));
  long Checked = 0, Violations = 0;
  std::ostringstream First;
  for (int C = 0; C < N; ++C) {
    MixedSpec S[3];
    T X[3];
    slrt_interval XI[3];
    randomOperands(G, F, M, FromForm, S, X, XI);
    T Z = Fn(X);
    slrt_interval H = ov::range(Z);
    B Zf = Form(Z);
    for (int Pt = 0; Pt < 3; ++Pt) {
      bool Corner = Pt < 2, Kept = false;
      double E[MaxSyms] = {0, 0, 0};
      Big Args[3], Truth;
      for (int Try = 0; Try < 20 && !Kept; ++Try) {
        for (int J = 0; J < M; ++J)
          E[J] = Corner && Try == 0 ? (G.coin(0.5) ? 1.0 : -1.0) : G.uniform(-1.0, 1.0);
        Kept = true;
        for (int K = 0; K < F.Arity && Kept; ++K) {
          double Tv = Corner && Try == 0 ? (G.coin(0.5) ? 1.0 : -1.0) : G.uniform(-1.0, 1.0);
          Args[K] = inputValue(S[K], M, E, Tv);
          Kept = inside(Args[K], S[K].HLo, S[K].HHi);
        }
      }
      if (!Kept || !F.Ref(Truth, Args))
        continue;
      ++Checked;
      bool InRange = inside(Truth, H.lo, H.hi), InForm = boundedFormEncloses(Zf, E, Truth);
      if ((!InRange || !InForm) && Violations++ < 5)
        First << "\n  " << Mode << " " << F.Name << (InRange ? "" : " outside range")
              << (InForm ? "" : " outside form") << ": x0 = " << S[0].C << " hull ["
              << S[0].HLo << ", " << S[0].HHi << "] true " << Truth.toDouble() << " at x="
              << Args[0].toDouble() << " range [" << H.lo << ", " << H.hi << "]";
    }
  }
  EXPECT_EQ(Violations, 0) << First.str();
  EXPECT_GT(Checked, N / 4) << "too few points inside the domain";
}

/// The mixed result is never wider than interval arithmetic on the operands' hulls
/// (what IA mode computes when the hulls are IA mode's values, which holds by
/// induction from the inputs): range(m) lies within IA's result, compared exactly.
/// (It is not always within the bounded type's range: a composed function
/// linearises its inner results over their narrower mixed ranges, which gives other
/// slopes.)
template <class T, class B>
void runNeverWider(const FnCase &F, T (*Fn)(const T *), T (*FromForm)(B, slrt_interval),
                   int M, int N, const char *Mode) {
  RangeGen G(std::hash<std::string>()(F.Name) ^ std::hash<std::string>()(Mode) ^ 77u);
  long Wider = 0;
  std::ostringstream First;
  for (int C = 0; C < N; ++C) {
    MixedSpec S[3];
    T X[3];
    slrt_interval XI[3];
    randomOperands(G, F, M, FromForm, S, X, XI);
    T Z = Fn(X);
    slrt_interval R = ov::range(Z), I = F.IA(XI), RF = ov::range(Z.f), XM[3];
    // The one exception, a domain error: when the operands' mixed ranges lie wholly
    // outside the function's domain (IA itself gives the entire line on them, e.g.
    // powr(x, 2.5) for x < 0), no value exists and the mixed result is the entire
    // line, while IA on the wider hulls may still see part of the domain.
    for (int K = 0; K < F.Arity; ++K)
      XM[K] = ov::range(X[K]);
    slrt_interval IM = F.IA(XM);
    if (IM.lo == -SLRT_INF && IM.hi == SLRT_INF && R.lo == -SLRT_INF && R.hi == SLRT_INF)
      continue;
    if (!(R.lo >= I.lo && R.hi <= I.hi) && Wider++ < 5)
      First << std::setprecision(17) << "\n  " << Mode << " " << F.Name
            << " wider than IA: [" << R.lo << ", " << R.hi << "] vs [" << I.lo << ", "
            << I.hi << "] for x0 [" << XI[0].lo << ", " << XI[0].hi << "] (form ["
            << RF.lo << ", " << RF.hi << "], hull [" << Z.h.lo << ", " << Z.h.hi << "]) in ["
            << ov::range(X[0]).lo << ", " << ov::range(X[0]).hi << "] c " << X[0].f.c << " r " << X[0].f.r << " x " << X[0].f.x[0] << " " << X[0].f.x[1];
  }
  EXPECT_EQ(Wider, 0) << First.str();
}

class MixedSoundness : public ::testing::TestWithParam<FnCase> {};

TEST_P(MixedSoundness, NeverWiderThanIA4) {
  runNeverWider(GetParam(), GetParam().AM4, slrt_am4_from_form, 3, caseCount(5000), "am4");
}
TEST_P(MixedSoundness, NeverWiderThanIA2) {
  runNeverWider(GetParam(), GetParam().AM2, slrt_am2_from_form, 2, caseCount(2000), "am2");
}

TEST_P(MixedSoundness, Mixed2) {
  runMixed(GetParam(), GetParam().AM2, slrt_am2_form, slrt_am2_from_form, 2,
           caseCount(3000), "am2");
}
TEST_P(MixedSoundness, Mixed4) {
  runMixed(GetParam(), GetParam().AM4, slrt_am4_form, slrt_am4_from_form, 3,
           caseCount(10000), "am4");
}
TEST_P(MixedSoundness, Mixed8) {
  runMixed(GetParam(), GetParam().AM8, slrt_am8_form, slrt_am8_from_form, 3,
           caseCount(3000), "am8");
}

std::string caseName(const ::testing::TestParamInfo<FnCase> &I) {
  std::string S;
  for (const char *P = I.param.Name; *P; ++P)
    S += std::isalnum(static_cast<unsigned char>(*P)) ? *P : '_';
  return S + "_" + std::to_string(I.index);
}

INSTANTIATE_TEST_SUITE_P(Runtime, MixedSoundness, ::testing::ValuesIn(functionTable()),
                         caseName);

} // namespace

namespace {
// Two exactly known values multiply to the exact point when the product is a double
// (1 x 1, 0.5 x 3), and to an enclosure of width > 0 when it is not (0.1 x 0.1,
// whose product rounds): the fma residual decides, never a guess.
TEST(MixedExactProducts, PointHullsGiveTheExactPoint) {
  slrt_interval R = slrt_am4_range(slrt_am4_mul(slrt_am4_const(1.0), slrt_am4_const(1.0)));
  EXPECT_EQ(R.lo, 1.0);
  EXPECT_EQ(R.hi, 1.0);
  R = slrt_am4_range(slrt_am4_mul(slrt_am4_const(0.5), slrt_am4_const(3.0)));
  EXPECT_EQ(R.lo, 1.5);
  EXPECT_EQ(R.hi, 1.5);
  R = slrt_am4_range(slrt_am4_mul(slrt_am4_const(0.1), slrt_am4_const(0.1)));
  EXPECT_LT(R.lo, R.hi);
  Big T(0.1), Sq;
  mpfr_sqr(P(Sq), P(T), MPFR_RNDN);
  EXPECT_TRUE(inside(Sq, R.lo, R.hi));
}
} // namespace
