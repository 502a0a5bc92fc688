//===- sampler/Surface.h - parametric surfaces over area cells ---*- C++ -*-===//
//
// The surfaces the sampler shades, with RenderMan's quadric parameterisations
// (RI 3.2, section 5.2), evaluated over a *cell* of the (u, v) parameter domain in
// the shader's arithmetic:
//
//   u = u0 + hu e_u,  v = v0 + hv e_v,   e_u, e_v in [-1, 1]
//
// (point mode evaluates at one point: hu = hv = 0). The result is the shading
// globals a surface shader reads -- P, N, Ng, dPdu, dPdv, s, t, u, v, du, dv --
// in "current" space (the sampler's current space is world space, see Scene.h).
// du and dv are the cell's full widths 2 hu and 2 hv, the parametric distance to
// the next cell: RenderMan's divided differences Du(f) = (f(u+du) - f(u)) / du
// use the *shifted streams* evaluated at (u + du, v) and (u, v + dv), which
// evaluateStreams computes with the same noise symbols, so that AA keeps the
// correlation between a value and its shifted copy. Shaders compiled with
// -deriv=ad read the partial derivatives of the globals instead
// (evaluateDerivatives, forward mode over the same formulas: DualArith).
//
// Parameterisations (theta = u thetamax, angles in degrees as in the RI):
//   sphere   radius r, zmin, zmax, thetamax: phi = phimin + v (phimax - phimin),
//            phimin = asin(zmin/r) (or -90 deg when zmin <= -r), phimax likewise;
//            P = (r cos theta cos phi, r sin theta cos phi, r sin phi)
//   cylinder radius r, zmin, zmax, thetamax: P = (r cos theta, r sin theta,
//            zmin + v (zmax - zmin))
//   torus    major R, minor r, phimin, phimax, thetamax: phi as for the sphere,
//            P = ((R + r cos phi) cos theta, (R + r cos phi) sin theta, r sin phi)
//   plane    a square of side 2 in the x-z plane facing -y (towards the default
//            eye): P = (2u - 1, 0, 2v - 1)
// N = Ng is the unit normal in closed form, oriented as dPdu x dPdv (outward for
// the quadrics with positive thetamax); it is not computed by normalising a
// cross product, which keeps it tight and defined at the sphere's poles.
// s = u and t = v (RenderMan's default texture coordinates).
//
//===----------------------------------------------------------------------===//

#ifndef SLC_SAMPLER_SURFACE_H
#define SLC_SAMPLER_SURFACE_H

#include "sampler/Vec.h"

#include <optional>
#include <string>

namespace slc::sampler {

/// The kinds of parametric surface.
enum class SurfaceKind { Sphere, Plane, Cylinder, Torus };

/// Name of a kind ("sphere", ...).
const char *surfaceKindName(SurfaceKind K);
/// The kind called \p Name, if any.
std::optional<SurfaceKind> parseSurfaceKind(const std::string &Name);

/// A surface with its RenderMan parameters and its object-to-current transform.
struct Surface {
  SurfaceKind Kind = SurfaceKind::Sphere;
  double Radius = 1.0;      ///< sphere, cylinder; torus: minor radius
  double MajorRadius = 2.0; ///< torus only
  double ZMin = -1.0;       ///< sphere, cylinder
  double ZMax = 1.0;        ///< sphere, cylinder
  double PhiMin = -180.0;   ///< torus, degrees
  double PhiMax = 180.0;    ///< torus, degrees
  double ThetaMax = 360.0;  ///< degrees
  /// Object to current (world) space; identity by default. Must be affine.
  slrt_mat4 ObjectToCurrent = identityMatrix();

  static slrt_mat4 identityMatrix();
  /// Checks the parameters; returns an empty string or a message.
  std::string validate() const;
};

/// A cell of the parameter domain: centre (U0, V0), half-widths (HU, HV).
struct Cell {
  double U0, V0, HU, HV;
  /// An offset added to the centre in the arithmetic (rounded as it rounds: IA
  /// outward, AA into an error term, keeping u's coefficient HU on e_u): the
  /// shifted cells of the derivative streams are (U0 + Du, V0) this way, so that
  /// they contain the real shifted points even where U0 + Du is not a double.
  double OffU = 0, OffV = 0;
};

/// The shading globals of one cell in arithmetic A.
template <class A> struct SurfaceGlobals {
  using Real = typename A::Real;
  Vec3T<A> P, N, Ng, dPdu, dPdv;
  Real S, T, U, V;
  double Du = 0, Dv = 0;
};

/// Which shifted streams a shader needs (from the shader's descriptor).
struct StreamNeeds {
  bool ShiftU = false; ///< globals at (u + du, v)
  bool ShiftV = false; ///< globals at (u, v + dv)
};

/// The main stream and the shifted ones that were asked for.
template <class A> struct SurfaceStreams {
  SurfaceGlobals<A> Main;
  std::optional<SurfaceGlobals<A>> AtUPlusDu, AtVPlusDv;
};

/// Evaluates the surface over \p C in arithmetic A (point mode: at (U0, V0)).
/// \p Du and \p Dv are the globals du, dv (normally 2 HU, 2 HV).
template <class A>
SurfaceGlobals<A> evaluateSurface(const Surface &S, const Cell &C, double Du, double Dv);

/// Forward-mode derivatives over policy A: a value with its partial derivatives
/// d/du and d/dv, each a value of A; every operation applies the chain rule in A
/// (the product rule for mul, cos x' for sin, -sin x' for cos, x' / (2 sqrt x) for
/// sqrt, -x' / x^2 for recip; constants have derivative 0, input slot 0 is u with
/// du/du = 1, slot 1 is v). Over a cell in IA or AA each derivative is an
/// enclosure of the true derivative over the cell (the same formulas evaluated in
/// A on the same inputs); in point mode it is the derivative at the point, up to
/// the rounding of the doubles. DualArith<A> is itself an arithmetic policy, so the
/// surface formulas are differentiated without being written again.
///
/// \p Parts chooses the derivatives computed: bit 0 d/du, bit 1 d/dv (default
/// both); a part not chosen is left unset and must not be read (the host's
/// differences of the globals need one direction at a time: evaluateDeltas).
template <class A, unsigned Parts = 3> struct DualArith {
  using B = typename A::Real;
  struct Real {
    B V, Du, Dv;
  };
  static constexpr const char *Name = A::Name;
  static constexpr bool WithU = Parts & 1, WithV = Parts & 2;
  /// {V, f(Du fields...), f(Dv fields...)} for the chosen parts.
  template <class F> static Real make(B V, F &&Part) {
    Real R;
    R.V = V;
    if constexpr (WithU)
      R.Du = Part(&Real::Du);
    if constexpr (WithV)
      R.Dv = Part(&Real::Dv);
    return R;
  }
  using Field = B Real::*;
  static Real constant(double C) {
    return make(A::constant(C), [](Field) { return A::constant(0.0); });
  }
  static Real input(double C, double H, int Slot) {
    return make(A::input(C, H, Slot), [&](Field F) {
      return A::constant(Slot == (F == &Real::Du ? 0 : 1) ? 1.0 : 0.0);
    });
  }
  static Real add(const Real &X, const Real &Y) {
    return make(A::add(X.V, Y.V), [&](Field F) { return A::add(X.*F, Y.*F); });
  }
  static Real sub(const Real &X, const Real &Y) {
    return make(A::sub(X.V, Y.V), [&](Field F) { return A::sub(X.*F, Y.*F); });
  }
  static Real mul(const Real &X, const Real &Y) {
    return make(A::mul(X.V, Y.V), [&](Field F) {
      return A::add(A::mul(X.*F, Y.V), A::mul(X.V, Y.*F));
    });
  }
  static Real neg(const Real &X) {
    return make(A::neg(X.V), [&](Field F) { return A::neg(X.*F); });
  }
  static Real scale(const Real &X, double K) {
    return make(A::scale(X.V, K), [&](Field F) { return A::scale(X.*F, K); });
  }
  static Real addc(const Real &X, double K) {
    return make(A::addc(X.V, K), [&](Field F) { return X.*F; });
  }
  static Real sin(const Real &X) { // (sin x)' = cos x x'
    B C = A::cos(X.V);
    return make(A::sin(X.V), [&](Field F) { return A::mul(C, X.*F); });
  }
  static Real cos(const Real &X) { // (cos x)' = -sin x x'
    B S = A::neg(A::sin(X.V));
    return make(A::cos(X.V), [&](Field F) { return A::mul(S, X.*F); });
  }
  static Real sqrt(const Real &X) { // (sqrt x)' = x' / (2 sqrt x)
    B Y = A::sqrt(X.V);
    B H = A::recip(A::scale(Y, 2.0));
    return make(Y, [&](Field F) { return A::mul(X.*F, H); });
  }
  static Real recip(const Real &X) { // (1/x)' = -x' / x^2
    B R = A::recip(X.V);
    B M = A::neg(A::mul(R, R));
    return make(R, [&](Field F) { return A::mul(X.*F, M); });
  }
  static Real scaleRange(const Real &X, const ConstRange &K) {
    return make(A::scaleRange(X.V, K), [&](Field F) { return A::scaleRange(X.*F, K); });
  }
  static slrt_interval range(const Real &X) { return A::range(X.V); }
  static void beginSample() { A::beginSample(); }
};

/// The globals over a cell and their partial derivatives d/du, d/dv, all in A
/// (du and dv are constants: their derivatives are 0).
template <class A> struct SurfaceDerivatives {
  SurfaceGlobals<A> Main, DU, DV;
};

/// evaluateSurface<DualArith<A>> split into the values and the two derivatives.
template <class A>
SurfaceDerivatives<A> evaluateDerivatives(const Surface &S, const Cell &C, double Du,
                                          double Dv);

/// The exact step factor of the geometric globals (P, N, Ng, dPdu, dPdv) along u
/// (\p InU) or v over a step \p H, enclosed: every component of them is
/// A cos(a x + b) + B sin(a x + b) + C in the parameter x (A, B, C independent of
/// x: the angle theta along u, phi along v of the sphere and torus), or affine in x
/// (the cylinder's v, the plane), so
///   G(x + H) - G(x) = K dG/dx (x + H / 2),   K = 2 sin(a H / 2) / a or K = H
/// (the sum-to-product identities). The host's range build of the globals'
/// differences (delta_du, delta_dv of slrt/abi.h) rests on it. None when the
/// angle scale's enclosure reaches 0.
std::optional<ConstRange> differenceFactor(const Surface &S, bool InU, double H);

/// The globals' differences over the steps: DU = G(u + du, v) - G(u, v), DV =
/// G(u, v + dv) - G(u, v) over the cell (the fields of SurfaceGlobals; Du, Dv 0),
/// as differenceFactor times the derivative at the cell shifted by half a step,
/// and s, t, u, v's exact steps. Each encloses the difference at every point of
/// the cell, jointly with evaluateSurface's values (the same e_u, e_v).
template <class A> struct SurfaceDeltas {
  SurfaceGlobals<A> DU, DV;
};
template <class A>
std::optional<SurfaceDeltas<A>> evaluateDeltas(const Surface &S, const Cell &C, double Du,
                                               double Dv);

/// The main stream and the shifted streams \p Needs asks for; the shifted cells are
/// (U0 + Du, V0) and (U0, V0 + Dv) with the same noise symbols e_u, e_v.
template <class A>
SurfaceStreams<A> evaluateStreams(const Surface &S, const Cell &C, double Du, double Dv,
                                  StreamNeeds Needs);

} // namespace slc::sampler

#include "sampler/SurfaceEval.h"

#endif // SLC_SAMPLER_SURFACE_H
