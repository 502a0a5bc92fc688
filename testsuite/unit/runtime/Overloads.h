// Overloads.h -- C++ overloads over the runtime's C types (slrt_interval, slrt_aa2/4/8,
// slrt_aaf, the mixed slrt_am2/4/8) so that one generic lambda describes a test function in every mode.
#ifndef SLC_TESTSUITE_UNIT_RUNTIME_OVERLOADS_H
#define SLC_TESTSUITE_UNIT_RUNTIME_OVERLOADS_H

#include "slrt/affine.h"
#include "slrt/interval.h"

namespace ov {

#define OV_EACH(M) M(ia, slrt_interval) M(aa2, slrt_aa2) M(aa4, slrt_aa4) M(aa8, slrt_aa8) \
  M(aaf, slrt_aaf) M(am2, slrt_am2) M(am4, slrt_am4) M(am8, slrt_am8)
#define OV_UN(P, T, op, cop) inline T op(T a) { return slrt_##P##_##cop(a); }
#define OV_BIN(P, T, op, cop) inline T op(T a, T b) { return slrt_##P##_##cop(a, b); }
#define OV_TER(P, T, op, cop) inline T op(T a, T b, T c) { return slrt_##P##_##cop(a, b, c); }

#define OV_UNARY_SET(P, T)                                                                \
  OV_UN(P, T, neg, neg) OV_UN(P, T, recip, recip) OV_UN(P, T, sqr, sqr)                  \
  OV_UN(P, T, sqrt, sqrt) OV_UN(P, T, inversesqrt, inversesqrt) OV_UN(P, T, exp, exp)   \
  OV_UN(P, T, log, log) OV_UN(P, T, sin, sin) OV_UN(P, T, cos, cos) OV_UN(P, T, tan, tan) \
  OV_UN(P, T, asin, asin) OV_UN(P, T, acos, acos) OV_UN(P, T, atan, atan)              \
  OV_UN(P, T, abs, abs) OV_UN(P, T, sign, sign) OV_UN(P, T, floor, floor)               \
  OV_UN(P, T, ceil, ceil) OV_UN(P, T, round, round) OV_UN(P, T, radians, radians)       \
  OV_UN(P, T, degrees, degrees) OV_UN(P, T, lnot, not)                                  \
  OV_BIN(P, T, add, add) OV_BIN(P, T, sub, sub) OV_BIN(P, T, mul, mul)                  \
  OV_BIN(P, T, div, div) OV_BIN(P, T, log_base, log_base) OV_BIN(P, T, pow, pow)        \
  OV_BIN(P, T, atan2, atan2) OV_BIN(P, T, mod, mod) OV_BIN(P, T, min, min)              \
  OV_BIN(P, T, max, max) OV_BIN(P, T, step, step) OV_BIN(P, T, lt, lt)                  \
  OV_BIN(P, T, le, le) OV_BIN(P, T, gt, gt) OV_BIN(P, T, ge, ge) OV_BIN(P, T, eq, eq)   \
  OV_BIN(P, T, ne, ne) OV_BIN(P, T, land, and) OV_BIN(P, T, lor, or)                    \
  OV_TER(P, T, clamp, clamp) OV_TER(P, T, smoothstep, smoothstep) OV_TER(P, T, mix, mix) \
  OV_TER(P, T, blend, blend)                                                             \
  inline T powi(T a, int n) { return slrt_##P##_powi(a, n); }                            \
  inline T powr(T a, double p) { return slrt_##P##_powr(a, p); }

OV_EACH(OV_UNARY_SET)

inline slrt_interval modc(slrt_interval a, double k) {
  return slrt_ia_mod(a, slrt_ia_point(k));
}
inline slrt_aa2 modc(slrt_aa2 a, double k) { return slrt_aa2_modc(a, k); }
inline slrt_aa4 modc(slrt_aa4 a, double k) { return slrt_aa4_modc(a, k); }
inline slrt_aa8 modc(slrt_aa8 a, double k) { return slrt_aa8_modc(a, k); }
inline slrt_aaf modc(slrt_aaf a, double k) { return slrt_aaf_modc(a, k); }
inline slrt_am2 modc(slrt_am2 a, double k) { return slrt_am2_modc(a, k); }
inline slrt_am4 modc(slrt_am4 a, double k) { return slrt_am4_modc(a, k); }
inline slrt_am8 modc(slrt_am8 a, double k) { return slrt_am8_modc(a, k); }
inline slrt_interval constant(slrt_interval, double k) { return slrt_ia_point(k); }
inline slrt_aa2 constant(slrt_aa2, double k) { return slrt_aa2_const(k); }
inline slrt_aa4 constant(slrt_aa4, double k) { return slrt_aa4_const(k); }
inline slrt_aa8 constant(slrt_aa8, double k) { return slrt_aa8_const(k); }
inline slrt_aaf constant(slrt_aaf, double k) { return slrt_aaf_const(k); }
inline slrt_am2 constant(slrt_am2, double k) { return slrt_am2_const(k); }
inline slrt_am4 constant(slrt_am4, double k) { return slrt_am4_const(k); }
inline slrt_am8 constant(slrt_am8, double k) { return slrt_am8_const(k); }
inline slrt_interval range(slrt_interval a) { return a; }
inline slrt_interval range(slrt_aa2 a) { return slrt_aa2_range(a); }
inline slrt_interval range(slrt_aa4 a) { return slrt_aa4_range(a); }
inline slrt_interval range(slrt_aa8 a) { return slrt_aa8_range(a); }
inline slrt_interval range(slrt_aaf a) { return slrt_aaf_range(a); }
inline slrt_interval range(slrt_am2 a) { return slrt_am2_range(a); }
inline slrt_interval range(slrt_am4 a) { return slrt_am4_range(a); }
inline slrt_interval range(slrt_am8 a) { return slrt_am8_range(a); }

} // namespace ov

#endif
