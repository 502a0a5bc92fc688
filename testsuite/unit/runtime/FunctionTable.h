// FunctionTable.h -- the table of runtime functions under test: name, arity, MPFR
// reference, break points to put ranges on, and the implementation in every mode.
#ifndef SLC_TESTSUITE_UNIT_RUNTIME_FUNCTIONTABLE_H
#define SLC_TESTSUITE_UNIT_RUNTIME_FUNCTIONTABLE_H

#include "Overloads.h"
#include "RefFunctions.h"

#include <ostream>
#include <vector>

namespace slrt_test {

inline bool refMod1(Big &R, const Big *A) { Big B[2] = {A[0], Big(1.0)}; return refMod(R, B); }
inline bool refMod03(Big &R, const Big *A) { Big B[2] = {A[0], Big(0.3)}; return refMod(R, B); }
inline bool refClamp01(Big &R, const Big *A) { Big B[3] = {A[0], Big(0.0), Big(1.0)}; return refClamp(R, B); }
inline bool refSmooth01(Big &R, const Big *A) { Big B[3] = {Big(0.0), Big(1.0), A[0]}; return refSmoothstep(R, B); }

/// One function under test.
struct FnCase {
  const char *Name;
  int Arity;
  RefFn Ref;
  std::vector<double> Specials;
  slrt_interval (*IA)(const slrt_interval *);
  slrt_aa2 (*AA2)(const slrt_aa2 *);
  slrt_aa4 (*AA4)(const slrt_aa4 *);
  slrt_aa8 (*AA8)(const slrt_aa8 *);
  slrt_aaf (*AAF)(const slrt_aaf *);
  slrt_am2 (*AM2)(const slrt_am2 *);
  slrt_am4 (*AM4)(const slrt_am4 *);
  slrt_am8 (*AM8)(const slrt_am8 *);
};

inline std::ostream &operator<<(std::ostream &OS, const FnCase &F) { return OS << F.Name; }

#define SLRT_FN(NAME, AR, REF, SPECIALS, BODY)                                           \
  FnCase{NAME, AR, REF, SPECIALS, [](const slrt_interval *a) { using namespace ov; return BODY; }, \
         [](const slrt_aa2 *a) { using namespace ov; return BODY; },                    \
         [](const slrt_aa4 *a) { using namespace ov; return BODY; },                    \
         [](const slrt_aa8 *a) { using namespace ov; return BODY; },                    \
         [](const slrt_aaf *a) { using namespace ov; return BODY; },                    \
         [](const slrt_am2 *a) { using namespace ov; return BODY; },                    \
         [](const slrt_am4 *a) { using namespace ov; return BODY; },                    \
         [](const slrt_am8 *a) { using namespace ov; return BODY; }}

#define SP(...) std::vector<double>{__VA_ARGS__}

inline std::vector<FnCase> functionTable() {
  const double Pi = 3.141592653589793;
  return {
      SLRT_FN("add", 2, refAdd, SP(0.0), add(a[0], a[1])),
      SLRT_FN("sub", 2, refSub, SP(0.0), sub(a[0], a[1])),
      SLRT_FN("mul", 2, refMul, SP(0.0, 1.0), mul(a[0], a[1])),
      SLRT_FN("div", 2, refDiv, SP(0.0, 1.0), div(a[0], a[1])),
      SLRT_FN("neg", 1, [](Big &R, const Big *A) { mpfr_neg(P(R), P(A[0]), MPFR_RNDN); return true; },
              SP(0.0), neg(a[0])),
      SLRT_FN("recip", 1, refRecip, SP(0.0, 0.5, 2.0), recip(a[0])),
      SLRT_FN("sqr", 1, refSqr, SP(0.0), sqr(a[0])),
      SLRT_FN("sqrt", 1, refSqrt, SP(0.0, 1.0), sqrt(a[0])),
      SLRT_FN("inversesqrt", 1, refInvSqrt, SP(0.0, 1.0), inversesqrt(a[0])),
      SLRT_FN("exp", 1, refExp, SP(0.0, 700.0, -700.0), exp(a[0])),
      SLRT_FN("log", 1, refLog, SP(0.0, 1.0), log(a[0])),
      SLRT_FN("log_base", 2, refLogBase, SP(0.0, 1.0, 2.0, 10.0), log_base(a[0], a[1])),
      SLRT_FN("pow", 2, refPow, SP(0.0, 1.0, 2.0), pow(a[0], a[1])),
      SLRT_FN("powi3", 1, [](Big &R, const Big *A) { mpfr_pow_si(P(R), P(A[0]), 3, MPFR_RNDN); return true; },
              SP(0.0, 1.0), powi(a[0], 3)),
      SLRT_FN("powi4", 1, [](Big &R, const Big *A) { mpfr_pow_si(P(R), P(A[0]), 4, MPFR_RNDN); return true; },
              SP(0.0, 1.0), powi(a[0], 4)),
      SLRT_FN("powi-2", 1, [](Big &R, const Big *A) { if (mpfr_zero_p(P(A[0]))) return false; mpfr_pow_si(P(R), P(A[0]), -2, MPFR_RNDN); return true; },
              SP(0.0, 1.0), powi(a[0], -2)),
      SLRT_FN("powr0.5", 1, [](Big &R, const Big *A) { if (mpfr_sgn(P(A[0])) < 0) return false; Big E(0.5); mpfr_pow(P(R), P(A[0]), P(E), MPFR_RNDN); return true; },
              SP(0.0, 1.0), powr(a[0], opaque(0.5))),
      SLRT_FN("powr2.5", 1, [](Big &R, const Big *A) { if (mpfr_sgn(P(A[0])) < 0) return false; Big E(2.5); mpfr_pow(P(R), P(A[0]), P(E), MPFR_RNDN); return mpfr_number_p(P(R)) != 0; },
              SP(0.0, 1.0), powr(a[0], opaque(2.5))),
      SLRT_FN("powr-1.5", 1, [](Big &R, const Big *A) { if (mpfr_sgn(P(A[0])) <= 0) return false; Big E(-1.5); mpfr_pow(P(R), P(A[0]), P(E), MPFR_RNDN); return true; },
              SP(0.0, 1.0), powr(a[0], opaque(-1.5))),
      SLRT_FN("sin", 1, refSin, SP(0.0, Pi / 2, Pi, -Pi / 2, 1.5 * Pi, 100 * Pi + Pi / 2), sin(a[0])),
      SLRT_FN("cos", 1, refCos, SP(0.0, Pi / 2, Pi, -Pi, 2 * Pi, 100 * Pi), cos(a[0])),
      SLRT_FN("tan", 1, refTan, SP(0.0, Pi / 2, -Pi / 2, Pi, 0.785), tan(a[0])),
      SLRT_FN("asin", 1, refAsin, SP(-1.0, 0.0, 1.0, 0.5), asin(a[0])),
      SLRT_FN("acos", 1, refAcos, SP(-1.0, 0.0, 1.0, -0.5), acos(a[0])),
      SLRT_FN("atan", 1, refAtan, SP(0.0, 1.0, -1.0), atan(a[0])),
      SLRT_FN("atan2", 2, refAtan2, SP(0.0, 1.0, -1.0), atan2(a[0], a[1])),
      SLRT_FN("abs", 1, refAbs, SP(0.0), abs(a[0])),
      SLRT_FN("sign", 1, refSign, SP(0.0), sign(a[0])),
      SLRT_FN("floor", 1, refFloor, SP(0.0, 1.0, -1.0, 2.0, -3.0, 7.0), floor(a[0])),
      SLRT_FN("ceil", 1, refCeil, SP(0.0, 1.0, -1.0, 2.0, -3.0, 7.0), ceil(a[0])),
      SLRT_FN("round", 1, refRound, SP(0.5, -0.5, 1.5, 2.5, -2.5, 0.0), round(a[0])),
      SLRT_FN("mod", 2, refMod, SP(0.0, 1.0, -1.0, 2.0, 3.0), mod(a[0], a[1])),
      SLRT_FN("mod1", 1, refMod1,
              SP(0.0, 1.0, -1.0, 2.0, -4.0), modc(a[0], 1.0)),
      SLRT_FN("mod0.3", 1, refMod03,
              SP(0.0, 0.3, 0.6, -0.3), modc(a[0], 0.3)),
      SLRT_FN("min", 2, refMin, SP(0.0), min(a[0], a[1])),
      SLRT_FN("max", 2, refMax, SP(0.0), max(a[0], a[1])),
      SLRT_FN("max(x,8)-x", 1, refMax8MinusX, SP(8.0, 0.0, -20.0), sub(max(a[0], constant(a[0], 8.0)), a[0])),
      SLRT_FN("clamp", 3, refClamp, SP(0.0, 1.0), clamp(a[0], a[1], a[2])),
      SLRT_FN("clamp01", 1, refClamp01,
              SP(0.0, 1.0), clamp(a[0], constant(a[0], 0.0), constant(a[0], 1.0))),
      SLRT_FN("step", 2, refStep, SP(0.0), step(a[0], a[1])),
      SLRT_FN("smoothstep", 3, refSmoothstep, SP(0.0, 1.0), smoothstep(a[0], a[1], a[2])),
      SLRT_FN("smoothstep01", 1, refSmooth01,
              SP(0.0, 1.0, 0.5), smoothstep(constant(a[0], 0.0), constant(a[0], 1.0), a[0])),
      SLRT_FN("mix", 3, refMix, SP(0.0, 1.0), mix(a[0], a[1], a[2])),
      SLRT_FN("radians", 1, refRadians, SP(0.0, 180.0), radians(a[0])),
      SLRT_FN("degrees", 1, refDegrees, SP(0.0, 3.14159), degrees(a[0])),
      SLRT_FN("lt", 2, refLt, SP(0.0), lt(a[0], a[1])),
      SLRT_FN("le", 2, refLe, SP(0.0), le(a[0], a[1])),
      SLRT_FN("gt", 2, refGt, SP(0.0), gt(a[0], a[1])),
      SLRT_FN("ge", 2, refGe, SP(0.0), ge(a[0], a[1])),
      SLRT_FN("eq", 2, refEq, SP(0.0), eq(a[0], a[1])),
      SLRT_FN("ne", 2, refNe, SP(0.0), ne(a[0], a[1])),
      SLRT_FN("x<x+1", 1, [](Big &R, const Big *) { mpfr_set_ui(P(R), 1, MPFR_RNDN); return true; },
              SP(0.0), lt(a[0], add(a[0], constant(a[0], 1.0)))),
      SLRT_FN("x*x-x+sin(y)*x", 2, refBenchExpr, SP(0.0, 1.0),
              add(sub(mul(a[0], a[0]), a[0]), mul(sin(a[1]), a[0]))),
  };
}

} // namespace slrt_test

#endif
