// SoundnessAATest.cpp -- every affine function, bounded (K = 2, 4, 8) and full,
// encloses the true (MPFR) value for random correlated inputs: the inputs share noise
// symbols, may carry an error radius, and are evaluated at corners and random points
// of the symbol box. The check is on the form itself, not only its hull: at the
// sampled symbol values e, |f(x(e)) - (z0 + sum z_i e_i)| <= r (+ |fresh coefficients|).
#include "FormSupport.h"
#include "FunctionTable.h"

#include <gtest/gtest.h>

#include <functional>
#include <sstream>

using namespace slrt_test;

namespace {

/// An input form: c + sum coef_j e_j + r t (t an independent unknown).
struct InputSpec {
  double C, Coef[MaxSyms], R;
};

template <class T> T build(const InputSpec &S, int M);
template <class T> T buildBounded(const InputSpec &S, int M) {
  return buildBoundedForm<T>(S.C, S.Coef, S.R, M);
}
template <> slrt_aa2 build<slrt_aa2>(const InputSpec &S, int M) { return buildBounded<slrt_aa2>(S, M); }
template <> slrt_aa4 build<slrt_aa4>(const InputSpec &S, int M) { return buildBounded<slrt_aa4>(S, M); }
template <> slrt_aa8 build<slrt_aa8>(const InputSpec &S, int M) { return buildBounded<slrt_aa8>(S, M); }
template <> slrt_aaf build<slrt_aaf>(const InputSpec &S, int M) {
  slrt_aaf Z = slrt_aaf_const(S.C);
  for (int J = 0; J < M; ++J)
    if (S.Coef[J] != 0.0) {
      Z.id[Z.n] = static_cast<unsigned>(J);
      Z.x[Z.n++] = S.Coef[J];
    }
  Z.r = S.R;
  return Z;
}

/// |Truth - (z0 + sum z_i e_i)| <= allowed, computed exactly in MPFR.
template <class T> bool encloses(const T &Z, const double *E, const Big &Truth) {
  return boundedFormEncloses(Z, E, Truth);
}
template <> bool encloses<slrt_aaf>(const slrt_aaf &Z, const double *E, const Big &Truth) {
  Big V(Z.c), Slack(Z.r), Tmp;
  for (int K = 0; K < Z.n; ++K) {
    Big X(Z.x[K]);
    if (Z.id[K] < MaxSyms) {
      mpfr_mul_d(P(Tmp), P(X), E[Z.id[K]], MPFR_RNDN);
      mpfr_add(P(V), P(V), P(Tmp), MPFR_RNDN);
    } else {
      mpfr_abs(P(X), P(X), MPFR_RNDN);
      mpfr_add(P(Slack), P(Slack), P(X), MPFR_RNDN);
    }
  }
  mpfr_sub(P(V), P(Truth), P(V), MPFR_RNDN);
  return !(Z.r != Z.r) && mpfr_cmpabs(P(V), P(Slack)) <= 0;
}

/// Random correlated input: hull from the range generator, split over the symbols.
InputSpec randomInput(RangeGen &G, const std::vector<double> &Sp, int M) {
  double Lo, Hi;
  G.range(Sp, Lo, Hi);
  InputSpec S;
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
  return S;
}

template <class T>
void runAA(const FnCase &F, T (*Fn)(const T *), int M, int N, const char *Mode) {
  RangeGen G(std::hash<std::string>()(F.Name) ^ std::hash<std::string>()(Mode));
  long Checked = 0, Violations = 0;
  std::ostringstream First;
  for (int C = 0; C < N; ++C) {
    slrt_aaf_reset(SLRT_AAF_FIRST_FRESH);
    InputSpec S[3];
    T X[3];
    for (int K = 0; K < F.Arity; ++K) {
      S[K] = randomInput(G, F.Specials, M);
      X[K] = build<T>(S[K], M);
    }
    T Z = Fn(X);
    for (int Pt = 0; Pt < 3; ++Pt) {
      double E[MaxSyms] = {0, 0, 0}, Tv[3];
      bool Corner = Pt < 2;
      for (int J = 0; J < M; ++J)
        E[J] = Corner ? (G.coin(0.5) ? 1.0 : -1.0) : G.uniform(-1.0, 1.0);
      Big Args[3], Truth, Tmp;
      for (int K = 0; K < F.Arity; ++K) {
        Tv[K] = Corner ? (G.coin(0.5) ? 1.0 : -1.0) : G.uniform(-1.0, 1.0);
        Args[K] = Big(S[K].C);
        for (int J = 0; J < M; ++J) {
          Big Cf(S[K].Coef[J]);
          mpfr_mul_d(P(Tmp), P(Cf), E[J], MPFR_RNDN);
          mpfr_add(P(Args[K]), P(Args[K]), P(Tmp), MPFR_RNDN);
        }
        Big Rr(S[K].R);
        mpfr_mul_d(P(Tmp), P(Rr), Tv[K], MPFR_RNDN);
        mpfr_add(P(Args[K]), P(Args[K]), P(Tmp), MPFR_RNDN);
      }
      if (!F.Ref(Truth, Args))
        continue;
      ++Checked;
      if (!encloses(Z, E, Truth) && Violations++ < 5) {
        slrt_interval H = ov::range(Z);
        First << "\n  " << Mode << " " << F.Name << " x0 = " << S[0].C << " +- "
              << slrt_interval{ov::range(X[0])}.hi - S[0].C << " true "
              << Truth.toDouble() << " at x=" << Args[0].toDouble() << " hull [" << H.lo
              << ", " << H.hi << "] c=" << Z.c << " r=" << Z.r;
      }
    }
  }
  ::testing::Test::RecordProperty("checked_points", static_cast<int>(Checked));
  EXPECT_EQ(Violations, 0) << First.str();
  EXPECT_GT(Checked, N / 4) << "too few points inside the domain";
}

class AASoundness : public ::testing::TestWithParam<FnCase> {};

TEST_P(AASoundness, Bounded2) { runAA(GetParam(), GetParam().AA2, 2, caseCount(3000), "aa2"); }
TEST_P(AASoundness, Bounded4) { runAA(GetParam(), GetParam().AA4, 3, caseCount(10000), "aa4"); }
TEST_P(AASoundness, Bounded8) { runAA(GetParam(), GetParam().AA8, 3, caseCount(3000), "aa8"); }
TEST_P(AASoundness, Full) { runAA(GetParam(), GetParam().AAF, 3, caseCount(10000), "aaf"); }

std::string caseName(const ::testing::TestParamInfo<FnCase> &I) {
  std::string S;
  for (const char *P = I.param.Name; *P; ++P)
    S += std::isalnum(static_cast<unsigned char>(*P)) ? *P : '_';
  return S + "_" + std::to_string(I.index);
}

INSTANTIATE_TEST_SUITE_P(Runtime, AASoundness, ::testing::ValuesIn(functionTable()),
                         caseName);

} // namespace
