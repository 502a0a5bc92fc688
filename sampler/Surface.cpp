//===- sampler/Surface.cpp - surface parameters and constants -------------===//
//
// The non-template half of the surfaces: names, parameter checks, and the
// rigorous enclosures of the constants in the formulas (angle scales in radians,
// asin(z/r) for the sphere's latitude limits, zmax - zmin), plus the normal matrix
// of the object-to-current transform (GLM).
//
//===----------------------------------------------------------------------===//

#include "sampler/Surface.h"

#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include <cmath>

namespace slc::sampler {

const char *surfaceKindName(SurfaceKind K) {
  switch (K) {
  case SurfaceKind::Sphere:
    return "sphere";
  case SurfaceKind::Plane:
    return "plane";
  case SurfaceKind::Cylinder:
    return "cylinder";
  case SurfaceKind::Torus:
    return "torus";
  }
  return "?";
}

std::optional<SurfaceKind> parseSurfaceKind(const std::string &Name) {
  for (SurfaceKind K : {SurfaceKind::Sphere, SurfaceKind::Plane, SurfaceKind::Cylinder,
                        SurfaceKind::Torus})
    if (Name == surfaceKindName(K))
      return K;
  return std::nullopt;
}

slrt_mat4 Surface::identityMatrix() {
  slrt_mat4 M;
  for (int I = 0; I < 4; ++I)
    for (int J = 0; J < 4; ++J)
      M.m[I][J] = I == J ? 1.0 : 0.0;
  return M;
}

std::string Surface::validate() const {
  if (!(Radius > 0) || !std::isfinite(Radius))
    return "the radius must be a positive number";
  if (!(ThetaMax != 0) || !std::isfinite(ThetaMax))
    return "thetamax must be a nonzero number of degrees";
  if (Kind == SurfaceKind::Sphere && !(ZMin < ZMax))
    return "the sphere needs zmin < zmax";
  if (Kind == SurfaceKind::Cylinder && !(ZMin != ZMax))
    return "the cylinder needs zmin != zmax";
  if (Kind == SurfaceKind::Torus && !(MajorRadius > Radius))
    return "the torus needs a major radius larger than its minor radius";
  if (Kind == SurfaceKind::Torus && !(PhiMin != PhiMax))
    return "the torus needs phimin != phimax";
  if (!slrt_mat4_is_affine(&ObjectToCurrent))
    return "the object transform must be affine";
  return "";
}

namespace detail {

static ConstRange fromInterval(slrt_interval X, double Nearest) {
  return {X.lo, Nearest, X.hi};
}

/// Latitude asin(z / r) of the sphere's z limit, clipped to [-90, 90] degrees.
static ConstRange sphereLatitude(double Z, double R) {
  if (Z <= -R)
    return {-0.5 * SLRT_PI_HI, -0.5 * SLRT_PI_LO, -0.5 * SLRT_PI_LO};
  if (Z >= R)
    return {0.5 * SLRT_PI_LO, 0.5 * SLRT_PI_LO, 0.5 * SLRT_PI_HI};
  slrt_interval Q = slrt_ia_div(slrt_ia_point(Z), slrt_ia_point(R));
  return fromInterval(slrt_ia_asin(Q), std::asin(Z / R));
}

/// Whether A + B is exact in double (Knuth's TwoSum error term is zero).
static bool sumIsExact(double A, double B) {
  double S = A + B, BB = S - A;
  return (A - (S - BB)) + (B - BB) == 0.0;
}

static ConstRange difference(const ConstRange &Hi, const ConstRange &Lo) {
  if (Hi.Lo == Hi.Hi && Lo.Lo == Lo.Hi && sumIsExact(Hi.Lo, -Lo.Lo))
    return ConstRange::exact(Hi.Lo - Lo.Lo);
  slrt_interval D = slrt_ia_sub(slrt_ia_make(Hi.Lo, Hi.Hi), slrt_ia_make(Lo.Lo, Lo.Hi));
  return fromInterval(D, Hi.Nearest - Lo.Nearest);
}

SurfaceConstants surfaceConstants(const Surface &S) {
  SurfaceConstants K;
  K.ThetaScale = ConstRange::radians(S.ThetaMax);
  K.PhiMin = K.PhiScale = K.ZMin = K.ZScale = ConstRange::exact(0.0);
  double PhiSign = 1.0;
  if (S.Kind == SurfaceKind::Sphere || S.Kind == SurfaceKind::Torus) {
    ConstRange Lo, Hi;
    if (S.Kind == SurfaceKind::Sphere) {
      Lo = sphereLatitude(S.ZMin, S.Radius);
      Hi = sphereLatitude(S.ZMax, S.Radius);
    } else {
      Lo = ConstRange::radians(S.PhiMin);
      Hi = ConstRange::radians(S.PhiMax);
    }
    K.PhiMin = Lo;
    K.PhiScale = difference(Hi, Lo);
    PhiSign = K.PhiScale.Nearest < 0 ? -1.0 : 1.0;
  }
  if (S.Kind == SurfaceKind::Cylinder) {
    K.ZMin = ConstRange::exact(S.ZMin);
    K.ZScale = difference(ConstRange::exact(S.ZMax), ConstRange::exact(S.ZMin));
    PhiSign = S.ZMax < S.ZMin ? -1.0 : 1.0;
  }
  K.Orientation = (S.ThetaMax < 0 ? -1.0 : 1.0) * PhiSign;
  return K;
}

} // namespace detail

std::optional<ConstRange> differenceFactor(const Surface &S, bool InU, double H) {
  bool Angle = InU ? S.Kind != SurfaceKind::Plane
                   : (S.Kind == SurfaceKind::Sphere || S.Kind == SurfaceKind::Torus);
  if (!Angle)
    return ConstRange::exact(H);
  detail::SurfaceConstants K = detail::surfaceConstants(S);
  const ConstRange &Scale = InU ? K.ThetaScale : K.PhiScale;
  slrt_interval A = slrt_ia_make(Scale.Lo, Scale.Hi);
  if (A.lo <= 0 && A.hi >= 0)
    return std::nullopt;
  // 2 sin(a H / 2) / a over a in A, in rigorous interval arithmetic.
  slrt_interval X = slrt_ia_mul(A, slrt_ia_point(H / 2));
  slrt_interval F = slrt_ia_div(slrt_ia_mul(slrt_ia_point(2.0), slrt_ia_sin(X)), A);
  if (!(F.lo <= F.hi) || !std::isfinite(F.lo) || !std::isfinite(F.hi))
    return std::nullopt;
  return ConstRange{F.lo, 0.5 * (F.lo + F.hi), F.hi};
}

namespace detail {

bool isIdentity(const slrt_mat4 &M) {
  for (int I = 0; I < 4; ++I)
    for (int J = 0; J < 4; ++J)
      if (M.m[I][J] != (I == J ? 1.0 : 0.0))
        return false;
  return true;
}

slrt_mat4 normalMatrix(const slrt_mat4 &M) {
  // GLM is column-major: G[col][row] = M.m[row][col].
  glm::dmat3 G;
  for (int I = 0; I < 3; ++I)
    for (int J = 0; J < 3; ++J)
      G[J][I] = M.m[I][J];
  glm::dmat3 NT = glm::transpose(glm::inverse(G));
  slrt_mat4 R = Surface::identityMatrix();
  for (int I = 0; I < 3; ++I)
    for (int J = 0; J < 3; ++J)
      R.m[I][J] = NT[J][I];
  return R;
}

} // namespace detail
} // namespace slc::sampler
