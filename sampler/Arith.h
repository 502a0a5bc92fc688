//===- sampler/Arith.h - arithmetic policies for host geometry ---*- C++ -*-===//
//
// The sampler evaluates surfaces and built-in lights in the same arithmetic as the
// shader it feeds: ordinary doubles (point mode), rigorous intervals (IA) or
// rigorous affine forms (AA). The geometry code is written once, as templates over
// an *arithmetic policy*: a struct with a value type `Real` and static functions
// that forward to the runtime's C functions (slrt/interval.h, slrt/affine.h), so
// every enclosure the sampler computes is as rigorous as the runtime's.
//
// Policy interface (every policy below provides exactly these):
//   using Real;                               the value type
//   static constexpr const char *Name;        "point", "ia", "aa2", ...
//   Real constant(double c)                   an exact constant
//   Real input(double c, double h, int slot)  c + h e_slot (e_0 = e_u, e_1 = e_v);
//                                             point mode: c (h must be 0)
//   add sub mul neg, scale(Real, double), addc(Real, double), sin cos sqrt recip
//   scaleRange(Real, ConstRange)              times a constant known by enclosure
//   slrt_interval range(Real)                 an enclosure of the value's range
//   void beginSample()                        per area sample (resets symbol counters)
//
// A constant multiplier that is not exactly representable (pi, 2pi) must enter as
// an enclosure, never as a rounded double: see ConstRange and scaleRange.
//
//===----------------------------------------------------------------------===//

#ifndef SLC_SAMPLER_ARITH_H
#define SLC_SAMPLER_ARITH_H

#include "slrt/affine.h"
#include "slrt/interval.h"

#include <cmath>
#include <type_traits>

namespace slc::sampler {

/// A real constant that is not a double (such as 2 pi or thetamax * pi / 180): a
/// rigorous enclosure [Lo, Hi] and the double nearest to it (for point mode).
struct ConstRange {
  double Lo, Nearest, Hi;
  /// The exact double C.
  static ConstRange exact(double C) { return {C, C, C}; }
  /// Degrees * pi / 180 for a double Degrees, enclosed rigorously.
  static ConstRange radians(double Degrees);
};

/// Ordinary double evaluation at one point of the parameter domain.
struct PointArith {
  using Real = double;
  static constexpr const char *Name = "point";
  static Real constant(double C) { return C; }
  static Real input(double C, double /*H*/, int /*Slot*/) { return C; }
  static Real add(Real A, Real B) { return A + B; }
  static Real sub(Real A, Real B) { return A - B; }
  static Real mul(Real A, Real B) { return A * B; }
  static Real neg(Real A) { return -A; }
  static Real scale(Real A, double K) { return A * K; }
  static Real addc(Real A, double K) { return A + K; }
  static Real sin(Real A) { return std::sin(A); }
  static Real cos(Real A) { return std::cos(A); }
  static Real sqrt(Real A) { return std::sqrt(A); }
  static Real recip(Real A) { return 1.0 / A; }
  /// Multiplication by a constant known only as an enclosure (pi, 2pi): point mode
  /// uses the double nearest to it.
  static Real scaleRange(Real A, const ConstRange &K) { return A * K.Nearest; }
  static slrt_interval range(Real A) { return slrt_ia_point(A); }
  static void beginSample() {}
};

/// Rigorous interval arithmetic (slrt/interval.h).
struct IntervalArith {
  using Real = slrt_interval;
  static constexpr const char *Name = "ia";
  static Real constant(double C) { return slrt_ia_point(C); }
  /// [c - |h|, c + |h|], rounded outward (c +- h need not be representable).
  static Real input(double C, double H, int /*Slot*/) {
    double A = std::fabs(H);
    if (A == 0.0)
      return slrt_ia_point(C);
    return slrt_ia_out(C - A, C + A);
  }
  static Real fromInterval(slrt_interval X) { return X; }
  static Real add(Real A, Real B) { return slrt_ia_add(A, B); }
  static Real sub(Real A, Real B) { return slrt_ia_sub(A, B); }
  static Real mul(Real A, Real B) { return slrt_ia_mul(A, B); }
  static Real neg(Real A) { return slrt_ia_neg(A); }
  static Real scale(Real A, double K) { return slrt_ia_scale(A, K); }
  static Real addc(Real A, double K) { return slrt_ia_addc(A, K); }
  static Real sin(Real A) { return slrt_ia_sin(A); }
  static Real cos(Real A) { return slrt_ia_cos(A); }
  static Real sqrt(Real A) { return slrt_ia_sqrt(A); }
  static Real recip(Real A) { return slrt_ia_recip(A); }
  static Real scaleRange(Real A, const ConstRange &K) {
    return slrt_ia_mul(A, slrt_ia_make(K.Lo, K.Hi));
  }
  static slrt_interval range(Real A) { return A; }
  static void beginSample() {}
};

/// Rigorous affine arithmetic over one of the runtime's affine types. The traits
/// struct AffineOps<T> maps the generic names to the C functions of type T.
template <class T> struct AffineOps;

#define SLC_SAMPLER_AFFINE_OPS(TYPE, PREFIX, NAME)                                       \
  template <> struct AffineOps<TYPE> {                                                   \
    static constexpr const char *Name = NAME;                                            \
    static TYPE constant(double C) { return PREFIX##_const(C); }                         \
    static TYPE input(double C, double H, int Slot) {                                    \
      return PREFIX##_input(C, H, Slot);                                                 \
    }                                                                                    \
    static TYPE fromInterval(slrt_interval X) { return PREFIX##_from_interval(X); }      \
    static TYPE add(TYPE A, TYPE B) { return PREFIX##_add(A, B); }                       \
    static TYPE sub(TYPE A, TYPE B) { return PREFIX##_sub(A, B); }                       \
    static TYPE mul(TYPE A, TYPE B) { return PREFIX##_mul(A, B); }                       \
    static TYPE neg(TYPE A) { return PREFIX##_neg(A); }                                  \
    static TYPE scale(TYPE A, double K) { return PREFIX##_scale(A, K); }                 \
    static TYPE addc(TYPE A, double K) { return PREFIX##_addc(A, K); }                   \
    static TYPE sin(TYPE A) { return PREFIX##_sin(A); }                                  \
    static TYPE cos(TYPE A) { return PREFIX##_cos(A); }                                  \
    static TYPE sqrt(TYPE A) { return PREFIX##_sqrt(A); }                                \
    static TYPE recip(TYPE A) { return PREFIX##_recip(A); }                              \
    static slrt_interval range(TYPE A) { return PREFIX##_range(A); }                     \
  };

SLC_SAMPLER_AFFINE_OPS(slrt_aa2, slrt_aa2, "aa2")
SLC_SAMPLER_AFFINE_OPS(slrt_aa4, slrt_aa4, "aa4")
SLC_SAMPLER_AFFINE_OPS(slrt_aa8, slrt_aa8, "aa8")
SLC_SAMPLER_AFFINE_OPS(slrt_aaf, slrt_aaf, "aaf")
SLC_SAMPLER_AFFINE_OPS(slrt_am2, slrt_am2, "am2")
SLC_SAMPLER_AFFINE_OPS(slrt_am4, slrt_am4, "am4")
SLC_SAMPLER_AFFINE_OPS(slrt_am8, slrt_am8, "am8")
#undef SLC_SAMPLER_AFFINE_OPS

/// The affine policy: e_u is symbol (slot) 0, e_v symbol 1.
template <class T> struct AffineArith : AffineOps<T> {
  using Real = T;
  using Ops = AffineOps<T>;
  /// A constant known as an enclosure [Lo, Hi] multiplies as an affine form: the
  /// form's linear part is scaled by the midpoint and the product's error term
  /// covers the rest (sound through the runtime's mul).
  static Real scaleRange(Real A, const ConstRange &K) {
    return Ops::mul(A, Ops::fromInterval(slrt_ia_make(K.Lo, K.Hi)));
  }
  static void beginSample() {
    if constexpr (std::is_same_v<T, slrt_aaf>)
      slrt_aaf_reset(SLRT_AAF_FIRST_FRESH);
  }
};

using AffineArith2 = AffineArith<slrt_aa2>;
using AffineArith4 = AffineArith<slrt_aa4>;
using AffineArith8 = AffineArith<slrt_aa8>;
using AffineArithFull = AffineArith<slrt_aaf>;
using MixedArith2 = AffineArith<slrt_am2>;
using MixedArith4 = AffineArith<slrt_am4>;
using MixedArith8 = AffineArith<slrt_am8>;

inline ConstRange ConstRange::radians(double Degrees) {
  // pi in [PI_LO, PI_HI]; each product and quotient is rounded once, so one ulp
  // outward per operation keeps the enclosure.
  double A = Degrees * SLRT_PI_LO, B = Degrees * SLRT_PI_HI;
  double Lo = slrt_dn(slrt_dn(std::fmin(A, B)) / 180.0);
  double Hi = slrt_up(slrt_up(std::fmax(A, B)) / 180.0);
  return {Lo, Degrees * SLRT_PI_LO / 180.0, Hi};
}

} // namespace slc::sampler

#endif // SLC_SAMPLER_ARITH_H
