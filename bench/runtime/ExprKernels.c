/* ExprKernels.c -- the benchmark expression x*x - x + sin(y)*x as emitted code runs it.
 *
 * Contract: slrt_bench_expr_MODE(x, y) returns the expression in that mode (double, IA,
 * AA bounded K = 2, 4, 8, AA full, AA mixed K = 2, 4). This file is C99 and CMake compiles it with the
 * flags sampler/ShaderLoader.cpp gives generated shaders (-O2 -ffp-contract=off
 * -fno-fast-math, and -fmath-errno, the C default, undoing the library's
 * -fno-math-errno), so the runtime calls inline (or not) into one function exactly as
 * they do in a compiled shader, and libm sin is the same call a point-mode shader
 * makes. The functions are external, so each benchmark iteration pays one call with
 * the operands passed by value, as a shader pays for loading its inputs.
 *
 * The file is compiled twice: once with exactly those flags (the loader's "generic"
 * target), and once more with the -march level the loader's default "host" target
 * picks, and -DSLRT_BENCH_SUFFIX=_host, which renames every function to
 * slrt_bench_expr_MODE_host (bench/runtime/CMakeLists.txt).
 */
#include "slrt/affine.h"
#include "slrt/interval.h"

#include <math.h>

#ifndef SLRT_BENCH_SUFFIX
#define SLRT_BENCH_SUFFIX
#endif
#define SLRT_BENCH_CAT2(A, B) A##B
#define SLRT_BENCH_CAT(A, B) SLRT_BENCH_CAT2(A, B)
/** slrt_bench_expr_MODE followed by SLRT_BENCH_SUFFIX. */
#define SLRT_BENCH_FN(MODE) SLRT_BENCH_CAT(slrt_bench_expr_##MODE, SLRT_BENCH_SUFFIX)

double SLRT_BENCH_FN(double)(double x, double y);
slrt_interval SLRT_BENCH_FN(ia)(slrt_interval x, slrt_interval y);
slrt_aa2 SLRT_BENCH_FN(aa2)(slrt_aa2 x, slrt_aa2 y);
slrt_aa4 SLRT_BENCH_FN(aa4)(slrt_aa4 x, slrt_aa4 y);
slrt_aa8 SLRT_BENCH_FN(aa8)(slrt_aa8 x, slrt_aa8 y);
slrt_aaf SLRT_BENCH_FN(aaf)(slrt_aaf x, slrt_aaf y);
slrt_am2 SLRT_BENCH_FN(am2)(slrt_am2 x, slrt_am2 y);
slrt_am4 SLRT_BENCH_FN(am4)(slrt_am4 x, slrt_am4 y);

double SLRT_BENCH_FN(double)(double x, double y) { return x * x - x + sin(y) * x; }

/* The range modes in the order and with the calls slc emits for the expression
   (lit test range-codegen/schedule.sl): x * x of one value is the square, and the
   schedule pass starts the sin first. */
slrt_interval SLRT_BENCH_FN(ia)(slrt_interval x, slrt_interval y) {
  slrt_interval v3 = slrt_ia_sin(y);
  slrt_interval v1 = slrt_ia_sqr(x);
  slrt_interval v2 = slrt_ia_sub(v1, x);
  slrt_interval v4 = slrt_ia_mul(v3, x);
  return slrt_ia_add(v2, v4);
}

#define SLRT_BENCH_EXPR_AA(P)                                                            \
  slrt_##P SLRT_BENCH_FN(P)(slrt_##P x, slrt_##P y) {                                    \
    slrt_##P v3 = slrt_##P##_sin(y);                                                     \
    slrt_##P v1 = slrt_##P##_sqr(x);                                                     \
    slrt_##P v2 = slrt_##P##_sub(v1, x);                                                 \
    slrt_##P v4 = slrt_##P##_mul(v3, x);                                                 \
    return slrt_##P##_add(v2, v4);                                                       \
  }
SLRT_BENCH_EXPR_AA(aa2)
SLRT_BENCH_EXPR_AA(aa4)
SLRT_BENCH_EXPR_AA(aa8)
SLRT_BENCH_EXPR_AA(aaf)
SLRT_BENCH_EXPR_AA(am2)
SLRT_BENCH_EXPR_AA(am4)
