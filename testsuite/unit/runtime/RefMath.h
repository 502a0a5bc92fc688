// RefMath.h -- MPFR references and random range generators for the runtime tests.
//
// Big is a 256-bit MPFR number; every reference function computes the RSL function's
// true value (200+ bits) and returns false when the point is outside the domain.
// Random ranges mix tiny (width 1e-12), huge (1e12), negative, straddling and
// break-point-touching cases, with asymmetric ends.
#ifndef SLC_TESTSUITE_UNIT_RUNTIME_REFMATH_H
#define SLC_TESTSUITE_UNIT_RUNTIME_REFMATH_H

#include <mpfr.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace slrt_test {

/// A 256-bit MPFR value with value semantics.
class Big {
public:
  Big() { mpfr_init2(V, 256); mpfr_set_zero(V, 1); }
  explicit Big(double D) { mpfr_init2(V, 256); mpfr_set_d(V, D, MPFR_RNDN); }
  Big(const Big &O) { mpfr_init2(V, 256); mpfr_set(V, O.V, MPFR_RNDN); }
  Big &operator=(const Big &O) { mpfr_set(V, O.V, MPFR_RNDN); return *this; }
  ~Big() { mpfr_clear(V); }
  mpfr_ptr get() { return V; }
  mpfr_srcptr get() const { return V; }
  double toDouble() const { return mpfr_get_d(V, MPFR_RNDN); }

private:
  mpfr_t V;
};

/// r = f(args); false when the args are outside f's domain.
using RefFn = bool (*)(Big &R, const Big *Args);

/// Number of cases per function: 10^6 with SLC_FULL_TESTS=1, else Default.
int caseCount(int Default);
/// \p V itself, from another translation unit: a constant argument the compiler
/// cannot see. The table's constant exponents go through it, so that every mode's
/// instance calls libm pow at run time: with a visible 0.5, clang turns pow(x, 0.5)
/// into sqrt(x) (-fno-math-errno) in some inlined instances and not in others, and
/// the two roundings (both within the libm allowance) made the exact "mixed never
/// wider than IA" comparison differ by an ulp.
double opaque(double V);

/// Random ranges and points; Specials are the function's break points/singularities.
class RangeGen {
public:
  explicit RangeGen(uint64_t Seed) : Rng(Seed) {}
  /// A random [lo, hi] (lo <= hi, finite).
  void range(const std::vector<double> &Specials, double &Lo, double &Hi);
  double uniform(double A, double B);
  bool coin(double P);
  std::mt19937_64 &engine() { return Rng; }

private:
  std::mt19937_64 Rng;
};

/// lo <= v <= hi, compared exactly.
bool inside(const Big &V, double Lo, double Hi);

} // namespace slrt_test

#endif
