// FormSupport.h -- bounded affine test inputs and the exact form check shared by the
// bounded (SoundnessAATest.cpp) and mixed (SoundnessMixedTest.cpp) soundness tests.
#ifndef SLC_TESTSUITE_UNIT_RUNTIME_FORMSUPPORT_H
#define SLC_TESTSUITE_UNIT_RUNTIME_FORMSUPPORT_H

#include "RefMath.h"
#include "RefFunctions.h"

namespace slrt_test {

/// Noise symbols the random inputs use (e_0 .. e_{MaxSyms-1}).
constexpr int MaxSyms = 3;

/// The bounded form c + sum_{j<M} coef_j e_j + r e_err (slots M.. zero).
template <class T> T buildBoundedForm(double C, const double *Coef, double R, int M) {
  T Z;
  Z.c = C;
  for (double &X : Z.x)
    X = 0.0;
  for (int J = 0; J < M; ++J)
    Z.x[J] = Coef[J];
  Z.r = R;
  return Z;
}

/// |Truth - (z0 + sum z_i e_i)| <= r for a bounded form at symbols E, exactly.
template <class T> bool boundedFormEncloses(const T &Z, const double *E, const Big &Truth) {
  Big V(Z.c), Slack(Z.r), Tmp;
  for (int J = 0; J < static_cast<int>(sizeof(Z.x) / sizeof(Z.x[0])); ++J) {
    Big X(Z.x[J]);
    mpfr_mul_d(P(Tmp), P(X), J < MaxSyms ? E[J] : 0.0, MPFR_RNDN);
    mpfr_add(P(V), P(V), P(Tmp), MPFR_RNDN);
  }
  mpfr_sub(P(V), P(Truth), P(V), MPFR_RNDN);
  return !(Z.r != Z.r) && mpfr_cmpabs(P(V), P(Slack)) <= 0;
}

} // namespace slrt_test

#endif
