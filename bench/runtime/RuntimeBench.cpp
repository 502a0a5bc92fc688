// RuntimeBench.cpp -- ns per operation of the runtime arithmetic in every mode.
//
// Each benchmark iteration applies one operation (or the whole expression
// x*x - x + sin(y)*x) to the next of 256 precomputed inputs with x in [1, 1.1] and
// y in [0.5, 0.6] (AA: half-width 0.005 per sample, IA: the same ranges), and
// benchmark::DoNotOptimize keeps each result, so the double version is measured too.
// The single operations go through the C++ mode wrappers below; the expression is
// ExprKernels.c, compiled as generated shaders are (one C function per mode, the runtime
// calls inlined as the compiler chooses), so it measures what a shader runs:
//   Expr/MODE       throughput: independent inputs, the result only kept;
//   ExprChain/MODE  latency: the next input's index depends on the result (a compare
//                   that is always false), so evaluations cannot overlap.
// Both come twice: MODE is ExprKernels.c with the shader flags alone (the loader's
// "generic" target), MODE@host the same file built with the -march level the loader's
// default "host" target picks (bench/runtime/CMakeLists.txt; the level is in the
// context as host_level, empty when none). Compare each with double of its own build.
// Ratios to double and to IA are what docs/runtime-math.md reports.
#include "slrt/affine.h"
#include "slrt/interval.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <type_traits>
#include <vector>

#ifndef SLRT_BENCH_HOST_LEVEL
#define SLRT_BENCH_HOST_LEVEL ""
#endif

#define SLRT_BENCH_DECLARE_EXPR(SUFFIX)                                                  \
  double slrt_bench_expr_double##SUFFIX(double x, double y);                             \
  slrt_interval slrt_bench_expr_ia##SUFFIX(slrt_interval x, slrt_interval y);            \
  slrt_aa2 slrt_bench_expr_aa2##SUFFIX(slrt_aa2 x, slrt_aa2 y);                          \
  slrt_aa4 slrt_bench_expr_aa4##SUFFIX(slrt_aa4 x, slrt_aa4 y);                          \
  slrt_aa8 slrt_bench_expr_aa8##SUFFIX(slrt_aa8 x, slrt_aa8 y);                          \
  slrt_aaf slrt_bench_expr_aaf##SUFFIX(slrt_aaf x, slrt_aaf y);                          \
  slrt_am2 slrt_bench_expr_am2##SUFFIX(slrt_am2 x, slrt_am2 y);                          \
  slrt_am4 slrt_bench_expr_am4##SUFFIX(slrt_am4 x, slrt_am4 y);
extern "C" {
SLRT_BENCH_DECLARE_EXPR()
SLRT_BENCH_DECLARE_EXPR(_host)
}

namespace {

constexpr int NumInputs = 256;
constexpr double HalfWidth = 0.005;

/// Mode traits: how to build an input of a mode and the operations on it.
struct DoubleMode {
  using T = double;
  static T input(double C, int) { return C; }
  static T add(T a, T b) { return a + b; }
  static T sub(T a, T b) { return a - b; }
  static T mul(T a, T b) { return a * b; }
  static T div(T a, T b) { return a / b; }
  static T sqrt(T a) { return std::sqrt(a); }
  static T exp(T a) { return std::exp(a); }
  static T log(T a) { return std::log(a); }
  static T sin(T a) { return std::sin(a); }
  static T cos(T a) { return std::cos(a); }
  static T blendLt(T a, T b) { return a < b ? a : b; }
  static T expr(T x, T y) { return slrt_bench_expr_double(x, y); }
  static T exprHost(T x, T y) { return slrt_bench_expr_double_host(x, y); }
  static double lead(T a) { return a; }
};

struct IAMode {
  using T = slrt_interval;
  static T input(double C, int) { return slrt_ia_make(C - HalfWidth, C + HalfWidth); }
  static T add(T a, T b) { return slrt_ia_add(a, b); }
  static T sub(T a, T b) { return slrt_ia_sub(a, b); }
  static T mul(T a, T b) { return slrt_ia_mul(a, b); }
  static T div(T a, T b) { return slrt_ia_div(a, b); }
  static T sqrt(T a) { return slrt_ia_sqrt(a); }
  static T exp(T a) { return slrt_ia_exp(a); }
  static T log(T a) { return slrt_ia_log(a); }
  static T sin(T a) { return slrt_ia_sin(a); }
  static T cos(T a) { return slrt_ia_cos(a); }
  static T blendLt(T a, T b) { return slrt_ia_blend(slrt_ia_lt(a, b), a, b); }
  static T expr(T x, T y) { return slrt_bench_expr_ia(x, y); }
  static T exprHost(T x, T y) { return slrt_bench_expr_ia_host(x, y); }
  static double lead(T a) { return a.lo; }
};

#define SLRT_BENCH_AA_MODE(NAME, P, LEAD)                                                \
  struct NAME {                                                                          \
    using T = slrt_##P;                                                                  \
    static T input(double C, int Slot) { return slrt_##P##_input(C, HalfWidth, Slot); } \
    static T add(T a, T b) { return slrt_##P##_add(a, b); }                              \
    static T sub(T a, T b) { return slrt_##P##_sub(a, b); }                              \
    static T mul(T a, T b) { return slrt_##P##_mul(a, b); }                              \
    static T div(T a, T b) { return slrt_##P##_div(a, b); }                              \
    static T sqrt(T a) { return slrt_##P##_sqrt(a); }                                    \
    static T exp(T a) { return slrt_##P##_exp(a); }                                      \
    static T log(T a) { return slrt_##P##_log(a); }                                      \
    static T sin(T a) { return slrt_##P##_sin(a); }                                      \
    static T cos(T a) { return slrt_##P##_cos(a); }                                      \
    static T blendLt(T a, T b) { return slrt_##P##_blend(slrt_##P##_lt(a, b), a, b); }  \
    static T expr(T x, T y) { return slrt_bench_expr_##P(x, y); }                       \
    static T exprHost(T x, T y) { return slrt_bench_expr_##P##_host(x, y); }            \
    static double lead(T a) { return a.LEAD; }                                           \
  };
SLRT_BENCH_AA_MODE(AA2Mode, aa2, c)
SLRT_BENCH_AA_MODE(AA4Mode, aa4, c)
SLRT_BENCH_AA_MODE(AA8Mode, aa8, c)
SLRT_BENCH_AA_MODE(AAFMode, aaf, c)
SLRT_BENCH_AA_MODE(AM2Mode, am2, f.c) /* mixed: form plus interval hull */
SLRT_BENCH_AA_MODE(AM4Mode, am4, f.c)

template <class M> struct Inputs {
  std::vector<typename M::T> X, Y;
  Inputs() {
    for (int I = 0; I < NumInputs; ++I) {
      X.push_back(M::input(1.0 + 0.1 * I / NumInputs + HalfWidth, 0));
      Y.push_back(M::input(0.5 + 0.1 * I / NumInputs + HalfWidth, 1));
    }
  }
};

/// ExprHost and ExprChainHost: Expr and ExprChain with the host build of ExprKernels.c.
enum Op {
  Add, Mul, Div, Sqrt, Exp, Log, Sin, Cos, CmpBlend,
  Expr, ExprChain, ExprHost, ExprChainHost
};

template <class M, Op O> typename M::T apply(const typename M::T &X, const typename M::T &Y) {
  switch (O) {
  case Add: return M::add(X, Y);
  case Mul: return M::mul(X, Y);
  case Div: return M::div(X, Y);
  case Sqrt: return M::sqrt(X);
  case Exp: return M::exp(X);
  case Log: return M::log(X);
  case Sin: return M::sin(X);
  case Cos: return M::cos(X);
  case CmpBlend: return M::blendLt(X, Y);
  case Expr:
  case ExprChain: return M::expr(X, Y);
  case ExprHost:
  case ExprChainHost: return M::exprHost(X, Y);
  }
  return X;
}

template <class M, Op O> void benchOp(benchmark::State &State) {
  static const Inputs<M> In;
  unsigned I = 0;
  for (auto _ : State) {
    if constexpr (std::is_same<M, AAFMode>::value)
      slrt_aaf_reset(SLRT_AAF_FIRST_FRESH);
    typename M::T R = apply<M, O>(In.X[I], In.Y[I]);
    benchmark::DoNotOptimize(R);
    // ExprChain: never true, but the next load waits for R.
    if constexpr (O == ExprChain || O == ExprChainHost)
      I = (I + 1 + (M::lead(R) != M::lead(R))) & (NumInputs - 1);
    else
      I = (I + 1) & (NumInputs - 1);
  }
  State.SetItemsProcessed(State.iterations());
}

/// Benchmarks NAME/MODE SUFFIX of operation OP in every mode.
#define SLRT_BENCH_ALL_MODES_AS(OP, NAME, SUFFIX)                                        \
  BENCHMARK(benchOp<DoubleMode, OP>)->Name(NAME "/double" SUFFIX);                       \
  BENCHMARK(benchOp<IAMode, OP>)->Name(NAME "/ia" SUFFIX);                               \
  BENCHMARK(benchOp<AA2Mode, OP>)->Name(NAME "/aa2" SUFFIX);                             \
  BENCHMARK(benchOp<AA4Mode, OP>)->Name(NAME "/aa4" SUFFIX);                             \
  BENCHMARK(benchOp<AA8Mode, OP>)->Name(NAME "/aa8" SUFFIX);                             \
  BENCHMARK(benchOp<AAFMode, OP>)->Name(NAME "/aaf" SUFFIX);                             \
  BENCHMARK(benchOp<AM2Mode, OP>)->Name(NAME "/am2" SUFFIX);                             \
  BENCHMARK(benchOp<AM4Mode, OP>)->Name(NAME "/am4" SUFFIX);
#define SLRT_BENCH_ALL_MODES(OP) SLRT_BENCH_ALL_MODES_AS(OP, #OP, "")

SLRT_BENCH_ALL_MODES(Add)
SLRT_BENCH_ALL_MODES(Mul)
SLRT_BENCH_ALL_MODES(Div)
SLRT_BENCH_ALL_MODES(Sqrt)
SLRT_BENCH_ALL_MODES(Exp)
SLRT_BENCH_ALL_MODES(Log)
SLRT_BENCH_ALL_MODES(Sin)
SLRT_BENCH_ALL_MODES(Cos)
SLRT_BENCH_ALL_MODES(CmpBlend)
SLRT_BENCH_ALL_MODES(Expr)
SLRT_BENCH_ALL_MODES_AS(ExprHost, "Expr", "@host")
SLRT_BENCH_ALL_MODES(ExprChain)
SLRT_BENCH_ALL_MODES_AS(ExprChainHost, "ExprChain", "@host")

} // namespace

int main(int Argc, char **Argv) {
  benchmark::AddCustomContext("host_level",
                              SLRT_BENCH_HOST_LEVEL[0] ? SLRT_BENCH_HOST_LEVEL : "none");
  benchmark::Initialize(&Argc, Argv);
  if (benchmark::ReportUnrecognizedArguments(Argc, Argv))
    return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
