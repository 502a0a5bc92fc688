//===- sampler/SurfaceEval.h - surface formulas, once for all arithmetics -===//
//
// The template bodies behind evaluateSurface (included by Surface.h; not a public
// header). Each formula is the closed form listed in Surface.h; constants that are
// not doubles (angles in radians, asin(zmin/r), zmax - zmin) enter as rigorous
// enclosures (ConstRange), so the IA and AA results enclose the exact real values
// and point mode uses the doubles nearest to them.
//
//===----------------------------------------------------------------------===//

#ifndef SLC_SAMPLER_SURFACEEVAL_H
#define SLC_SAMPLER_SURFACEEVAL_H

namespace slc::sampler {

namespace detail {

/// The constants of one surface's formulas, computed once per evaluation.
struct SurfaceConstants {
  ConstRange ThetaScale; ///< d theta / d u, radians
  ConstRange PhiMin;     ///< phi at v = 0, radians (sphere, torus)
  ConstRange PhiScale;   ///< d phi / d v, radians (sphere, torus)
  ConstRange ZMin;       ///< cylinder: z at v = 0
  ConstRange ZScale;     ///< cylinder: dz / dv
  double Orientation;    ///< +1 or -1: the sign of dPdu x dPdv along N
};

/// Computes the constants of \p S (defined in Surface.cpp).
SurfaceConstants surfaceConstants(const Surface &S);
/// Whether M is the identity (then no transform is applied, keeping ranges tight).
bool isIdentity(const slrt_mat4 &M);
/// The inverse transpose of M's upper 3x3, as an slrt_mat4 (for normals).
slrt_mat4 normalMatrix(const slrt_mat4 &M);

template <class A>
typename A::Real affineOf(const typename A::Real &X, const ConstRange &K,
                          const ConstRange &Offset) {
  // Offset + X * K: the offset enters as an exact double when it is one.
  auto R = K.Lo == K.Hi ? A::scale(X, K.Lo) : A::scaleRange(X, K);
  if (Offset.Lo == Offset.Hi)
    return Offset.Lo == 0.0 ? R : A::addc(R, Offset.Lo);
  return A::add(R, A::scaleRange(A::constant(1.0), Offset));
}

/// Sines and cosines of the two surface angles.
template <class A> struct Angles {
  typename A::Real CosT, SinT, CosP, SinP;
};

template <class A>
Angles<A> anglesOf(const typename A::Real &Theta, const typename A::Real &Phi) {
  return {A::cos(Theta), A::sin(Theta), A::cos(Phi), A::sin(Phi)};
}

template <class A>
void sphereGeometry(const Surface &S, const SurfaceConstants &K, const Angles<A> &W,
                    SurfaceGlobals<A> &G) {
  double R = S.Radius;
  auto RCosP = A::scale(W.CosP, R);
  G.P = {A::mul(RCosP, W.CosT), A::mul(RCosP, W.SinT), A::scale(W.SinP, R)};
  G.N = {A::scale(A::mul(W.CosT, W.CosP), K.Orientation),
         A::scale(A::mul(W.SinT, W.CosP), K.Orientation),
         A::scale(W.SinP, K.Orientation)};
  auto DuScale = A::scaleRange(A::constant(R), K.ThetaScale);
  auto DvScale = A::scaleRange(A::constant(R), K.PhiScale);
  auto RSinP = A::mul(W.SinP, DvScale);
  G.dPdu = {A::neg(A::mul(A::mul(W.SinT, W.CosP), DuScale)),
            A::mul(A::mul(W.CosT, W.CosP), DuScale), A::constant(0.0)};
  G.dPdv = {A::neg(A::mul(W.CosT, RSinP)), A::neg(A::mul(W.SinT, RSinP)),
            A::mul(W.CosP, DvScale)};
}

template <class A>
void torusGeometry(const Surface &S, const SurfaceConstants &K, const Angles<A> &W,
                   SurfaceGlobals<A> &G) {
  double R = S.MajorRadius, Rm = S.Radius;
  auto Ring = A::addc(A::scale(W.CosP, Rm), R); // R + r cos phi
  G.P = {A::mul(Ring, W.CosT), A::mul(Ring, W.SinT), A::scale(W.SinP, Rm)};
  G.N = {A::scale(A::mul(W.CosT, W.CosP), K.Orientation),
         A::scale(A::mul(W.SinT, W.CosP), K.Orientation),
         A::scale(W.SinP, K.Orientation)};
  auto RingU = A::scaleRange(Ring, K.ThetaScale);
  auto DvScale = A::scaleRange(A::constant(Rm), K.PhiScale);
  auto RSinP = A::mul(W.SinP, DvScale);
  G.dPdu = {A::neg(A::mul(W.SinT, RingU)), A::mul(W.CosT, RingU), A::constant(0.0)};
  G.dPdv = {A::neg(A::mul(W.CosT, RSinP)), A::neg(A::mul(W.SinT, RSinP)),
            A::mul(W.CosP, DvScale)};
}

template <class A>
void cylinderGeometry(const Surface &S, const SurfaceConstants &K,
                      const typename A::Real &Theta, SurfaceGlobals<A> &G) {
  double R = S.Radius;
  auto CosT = A::cos(Theta), SinT = A::sin(Theta);
  auto Zero = A::constant(0.0);
  G.P = {A::scale(CosT, R), A::scale(SinT, R), affineOf<A>(G.V, K.ZScale, K.ZMin)};
  G.N = {A::scale(CosT, K.Orientation), A::scale(SinT, K.Orientation), Zero};
  auto DuScale = A::scaleRange(A::constant(R), K.ThetaScale);
  G.dPdu = {A::neg(A::mul(SinT, DuScale)), A::mul(CosT, DuScale), Zero};
  G.dPdv = {Zero, Zero, A::scaleRange(A::constant(1.0), K.ZScale)};
}

template <class A> void planeGeometry(SurfaceGlobals<A> &G) {
  auto Zero = A::constant(0.0);
  G.P = {A::addc(A::scale(G.U, 2.0), -1.0), Zero, A::addc(A::scale(G.V, 2.0), -1.0)};
  G.N = Vec3T<A>::constant(0.0, -1.0, 0.0);
  G.dPdu = Vec3T<A>::constant(2.0, 0.0, 0.0);
  G.dPdv = Vec3T<A>::constant(0.0, 0.0, 2.0);
}

template <class A> void applyTransform(const Surface &S, SurfaceGlobals<A> &G) {
  const slrt_mat4 &M = S.ObjectToCurrent;
  if (isIdentity(M))
    return;
  slrt_mat4 NM = normalMatrix(M);
  G.P = transformPoint(M, G.P);
  G.dPdu = transformVector(M, G.dPdu);
  G.dPdv = transformVector(M, G.dPdv);
  G.N = transformVector(NM, G.N);
}

} // namespace detail

template <class A>
SurfaceGlobals<A> evaluateSurface(const Surface &S, const Cell &C, double Du, double Dv) {
  detail::SurfaceConstants K = detail::surfaceConstants(S);
  SurfaceGlobals<A> G;
  G.U = A::input(C.U0, C.HU, 0);
  G.V = A::input(C.V0, C.HV, 1);
  if (C.OffU != 0)
    G.U = A::addc(G.U, C.OffU);
  if (C.OffV != 0)
    G.V = A::addc(G.V, C.OffV);
  G.S = G.U;
  G.T = G.V;
  G.Du = Du;
  G.Dv = Dv;
  auto Theta = detail::affineOf<A>(G.U, K.ThetaScale, ConstRange::exact(0.0));
  switch (S.Kind) {
  case SurfaceKind::Sphere:
  case SurfaceKind::Torus: {
    auto Phi = detail::affineOf<A>(G.V, K.PhiScale, K.PhiMin);
    auto W = detail::anglesOf<A>(Theta, Phi);
    if (S.Kind == SurfaceKind::Sphere)
      detail::sphereGeometry(S, K, W, G);
    else
      detail::torusGeometry(S, K, W, G);
    break;
  }
  case SurfaceKind::Cylinder:
    detail::cylinderGeometry(S, K, Theta, G);
    break;
  case SurfaceKind::Plane:
    detail::planeGeometry(G);
    break;
  }
  G.Ng = G.N;
  detail::applyTransform(S, G);
  G.Ng = G.N;
  return G;
}

template <class A>
SurfaceStreams<A> evaluateStreams(const Surface &S, const Cell &C, double Du, double Dv,
                                  StreamNeeds Needs) {
  SurfaceStreams<A> R;
  R.Main = evaluateSurface<A>(S, C, Du, Dv);
  if (Needs.ShiftU)
    R.AtUPlusDu = evaluateSurface<A>(S, {C.U0, C.V0, C.HU, C.HV, C.OffU + Du, C.OffV}, Du, Dv);
  if (Needs.ShiftV)
    R.AtVPlusDv = evaluateSurface<A>(S, {C.U0, C.V0, C.HU, C.HV, C.OffU, C.OffV + Dv}, Du, Dv);
  return R;
}

namespace detail {
/// K times the geometric fields of \p D, and the exact steps of s, t, u, v.
template <class A>
SurfaceGlobals<A> stepOf(const SurfaceGlobals<A> &D, const ConstRange &K, double StepU,
                         double StepV) {
  auto Scaled = [&](const Vec3T<A> &V) -> Vec3T<A> {
    return {A::scaleRange(V.X, K), A::scaleRange(V.Y, K), A::scaleRange(V.Z, K)};
  };
  SurfaceGlobals<A> R;
  R.P = Scaled(D.P);
  R.N = Scaled(D.N);
  R.Ng = Scaled(D.Ng);
  R.dPdu = Scaled(D.dPdu);
  R.dPdv = Scaled(D.dPdv);
  R.S = R.U = A::constant(StepU);
  R.T = R.V = A::constant(StepV);
  R.Du = R.Dv = 0.0;
  return R;
}
} // namespace detail

namespace detail {
template <class A, unsigned Parts>
Vec3T<A> part(const Vec3T<DualArith<A, Parts>> &W,
              typename A::Real DualArith<A, Parts>::Real::*F) {
  return {W.X.*F, W.Y.*F, W.Z.*F};
}
template <class A, unsigned Parts>
SurfaceGlobals<A> part(const SurfaceGlobals<DualArith<A, Parts>> &G,
                       typename A::Real DualArith<A, Parts>::Real::*F, bool Value) {
  SurfaceGlobals<A> R;
  R.P = part<A, Parts>(G.P, F);
  R.N = part<A, Parts>(G.N, F);
  R.Ng = part<A, Parts>(G.Ng, F);
  R.dPdu = part<A, Parts>(G.dPdu, F);
  R.dPdv = part<A, Parts>(G.dPdv, F);
  R.S = G.S.*F;
  R.T = G.T.*F;
  R.U = G.U.*F;
  R.V = G.V.*F;
  R.Du = Value ? G.Du : 0.0;
  R.Dv = Value ? G.Dv : 0.0;
  return R;
}
} // namespace detail

template <class A>
SurfaceDerivatives<A> evaluateDerivatives(const Surface &S, const Cell &C, double Du,
                                          double Dv) {
  using Real = typename DualArith<A>::Real;
  SurfaceGlobals<DualArith<A>> G = evaluateSurface<DualArith<A>>(S, C, Du, Dv);
  return {detail::part<A, 3>(G, &Real::V, true), detail::part<A, 3>(G, &Real::Du, false),
          detail::part<A, 3>(G, &Real::Dv, false)};
}

namespace detail {
/// d/du (InU) or d/dv of the globals over \p C alone (one part of the dual).
template <class A, bool InU>
SurfaceGlobals<A> oneDerivative(const Surface &S, const Cell &C, double Du, double Dv) {
  using Dual = DualArith<A, InU ? 1u : 2u>;
  SurfaceGlobals<Dual> G = evaluateSurface<Dual>(S, C, Du, Dv);
  return part<A, InU ? 1u : 2u>(G, InU ? &Dual::Real::Du : &Dual::Real::Dv, false);
}
} // namespace detail

template <class A>
std::optional<SurfaceDeltas<A>> evaluateDeltas(const Surface &S, const Cell &C, double Du,
                                               double Dv) {
  std::optional<ConstRange> KU = differenceFactor(S, true, Du);
  std::optional<ConstRange> KV = differenceFactor(S, false, Dv);
  if (!KU || !KV)
    return std::nullopt;
  Cell HalfU{C.U0, C.V0, C.HU, C.HV, C.OffU + Du / 2, C.OffV};
  Cell HalfV{C.U0, C.V0, C.HU, C.HV, C.OffU, C.OffV + Dv / 2};
  SurfaceDeltas<A> R;
  R.DU = detail::stepOf<A>(detail::oneDerivative<A, true>(S, HalfU, Du, Dv), *KU, Du, 0.0);
  R.DV = detail::stepOf<A>(detail::oneDerivative<A, false>(S, HalfV, Du, Dv), *KV, 0.0, Dv);
  return R;
}

} // namespace slc::sampler

#endif // SLC_SAMPLER_SURFACEEVAL_H
