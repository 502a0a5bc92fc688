//===- sampler/Scene.cpp - scene defaults, spaces, light parsing ----------===//
//
// Builds the named coordinate systems with GLM, converts them to the runtime's two
// matrix conventions, parses --light specifications, and gathers the point-mode
// light list for one surface point (built-in lights and compiled light shaders).
//
//===----------------------------------------------------------------------===//

#include "sampler/Scene.h"

#include "llvm/ADT/SmallVector.h"
#include "llvm/ADT/StringExtras.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <cmath>
#include <limits>

namespace slc::sampler {

LightShader::~LightShader() = default;

LightSpec Scene::defaultLight() {
  LightSpec L;
  L.LightKind = LightSpec::Kind::Point;
  L.From = {-4.0, -4.0, 2.0};
  L.Intensity = 25.0; // (|from| - 1)^2 = (6 - 1)^2
  return L;
}

Scene Scene::defaults() {
  Scene S;
  S.Lights.push_back(defaultLight());
  return S;
}

void Scene::setObjectToWorld(const glm::dmat4 &M) { Surf.ObjectToCurrent = toMat4(M); }

static glm::dmat4 fromMat4(const slrt_mat4 &M) {
  glm::dmat4 G;
  for (int I = 0; I < 4; ++I)
    for (int J = 0; J < 4; ++J)
      G[J][I] = M.m[I][J];
  return G;
}

glm::dmat4 Scene::worldToCamera() const {
  glm::dvec3 F = glm::normalize(LookAt - Eye);
  glm::dvec3 X = glm::normalize(glm::cross(F, Up));
  glm::dvec3 Y = glm::cross(X, F);
  // Rows X, Y, F (left-handed: +x right, +y up, +z forward), origin at the eye.
  glm::dmat4 M(1.0);
  for (int J = 0; J < 3; ++J) {
    M[J][0] = X[J];
    M[J][1] = Y[J];
    M[J][2] = F[J];
  }
  M[3][0] = -glm::dot(X, Eye);
  M[3][1] = -glm::dot(Y, Eye);
  M[3][2] = -glm::dot(F, Eye);
  return M;
}

std::vector<NamedSpace> Scene::spaces() const {
  glm::dmat4 Object = fromMat4(Surf.ObjectToCurrent);
  return {{"world", glm::dmat4(1.0)},
          {"object", Object},
          {"shader", Object * ShaderToObject},
          {"camera", glm::inverse(worldToCamera())}};
}

std::string Scene::validate() const {
  std::string S = Surf.validate();
  if (!S.empty())
    return S;
  glm::dvec3 F = LookAt - Eye;
  if (!(glm::length(F) > 0))
    return "the eye must not be at the point it looks at";
  if (!(glm::length(glm::cross(F, Up)) > 0))
    return "the eye's view direction must not be parallel to the up vector";
  return "";
}

slrt_mat4 toMat4(const glm::dmat4 &M) {
  slrt_mat4 R;
  for (int I = 0; I < 4; ++I)
    for (int J = 0; J < 4; ++J)
      R.m[I][J] = M[J][I]; // GLM is column-major
  return R;
}

slrt_matrix toRslMatrix(const glm::dmat4 &M) {
  // RSL: p' = [p 1] * R, so R is the transpose of the column-vector matrix, which
  // is exactly GLM's storage order.
  slrt_matrix R;
  for (int I = 0; I < 4; ++I)
    for (int J = 0; J < 4; ++J)
      R.m[I][J] = M[I][J];
  return R;
}

std::vector<slrt_space> toAbiSpaces(const std::vector<NamedSpace> &Spaces) {
  std::vector<slrt_space> R;
  for (const NamedSpace &S : Spaces) {
    slrt_space A;
    A.name = S.Name.c_str();
    A.to_current = toRslMatrix(S.ToCurrent);
    A.from_current = toRslMatrix(glm::inverse(S.ToCurrent));
    R.push_back(A);
  }
  return R;
}

static llvm::Error lightError(llvm::StringRef Text, const llvm::Twine &Why) {
  return llvm::createStringError(llvm::inconvertibleErrorCode(),
                                 "bad --light '" + Text + "': " + Why);
}

static bool parseNumber(llvm::StringRef S, double &Out) {
  S = S.trim();
  if (S.empty() || S.getAsDouble(Out))
    return false;
  return std::isfinite(Out);
}

llvm::Expected<glm::dvec3> parseTriple(llvm::StringRef Text) {
  llvm::SmallVector<llvm::StringRef, 4> Parts;
  Text.split(Parts, ',');
  glm::dvec3 R;
  if (Parts.size() != 3)
    return llvm::createStringError(llvm::inconvertibleErrorCode(),
                                   "expected three numbers x,y,z, got '" + Text + "'");
  for (int I = 0; I < 3; ++I)
    if (!parseNumber(Parts[I], R[I]))
      return llvm::createStringError(llvm::inconvertibleErrorCode(),
                                     "'" + Parts[I] + "' is not a finite number");
  return R;
}

/// Parses the optional ":INTENSITY[:R,G,B]" tail starting at Parts[First].
static llvm::Error parseIntensityColour(llvm::StringRef Text,
                                        llvm::ArrayRef<llvm::StringRef> Parts,
                                        size_t First, LightSpec &L) {
  if (Parts.size() > First + 2)
    return lightError(Text, "too many ':' fields");
  if (Parts.size() > First && !parseNumber(Parts[First], L.Intensity))
    return lightError(Text, "intensity '" + Parts[First] + "' is not a number");
  if (Parts.size() > First + 1) {
    auto C = parseTriple(Parts[First + 1]);
    if (!C)
      return lightError(Text, llvm::toString(C.takeError()));
    L.Colour = *C;
  }
  return llvm::Error::success();
}

llvm::Expected<LightSpec> parseLightSpec(llvm::StringRef Text) {
  llvm::SmallVector<llvm::StringRef, 6> Parts;
  Text.split(Parts, ':');
  LightSpec L;
  size_t Tail = 1;
  if (Parts[0] == "ambient") {
    L.LightKind = LightSpec::Kind::Ambient;
  } else if (Parts[0] == "point" || Parts[0] == "distant") {
    bool Distant = Parts[0] == "distant";
    L.LightKind = Distant ? LightSpec::Kind::Distant : LightSpec::Kind::Point;
    size_t Need = Distant ? 3 : 2;
    if (Parts.size() < Need)
      return lightError(Text, Distant ? "expected distant:FX,FY,FZ:TX,TY,TZ"
                                      : "expected point:X,Y,Z");
    for (size_t I = 1; I < Need; ++I) {
      auto P = parseTriple(Parts[I]);
      if (!P)
        return lightError(Text, llvm::toString(P.takeError()));
      (I == 1 ? L.From : L.To) = *P;
    }
    if (Distant && L.From == L.To)
      return lightError(Text, "from and to must differ");
    Tail = Need;
  } else {
    return lightError(Text, "the kind must be point, distant or ambient");
  }
  if (llvm::Error E = parseIntensityColour(Text, Parts, Tail, L))
    return std::move(E);
  return L;
}

LightPoint LightPoint::at(const slrt_vec3 &Ps) {
  double NaN = std::numeric_limits<double>::quiet_NaN();
  slrt_vec3 N3 = {NaN, NaN, NaN};
  return {Ps, N3, N3, N3, N3, 0, 0};
}

/// The built-in light \p L at the point \p P in point mode.
static slrt_light_sample builtinPointLight(const LightSpec &L, const slrt_vec3 &P) {
  slrt_light_sample S{};
  LightSampleT<PointArith> B = evaluateBuiltinLight(L, Vec3T<PointArith>{P.x, P.y, P.z});
  S.L = {B.L.X, B.L.Y, B.L.Z};
  S.Cl = {B.Cl.X, B.Cl.Y, B.Cl.Z};
  S.isAmbient = B.IsAmbient;
  S.category = nullptr;
  return S;
}

void pointLightsInto(const Scene &Sc, const slrt_vec3 &P,
                     std::vector<slrt_light_sample> &Out) {
  Out.clear();
  LightPoint LP = LightPoint::at(P);
  for (const LightSpec &L : Sc.Lights) {
    if (L.LightKind == LightSpec::Kind::Shader) {
      slrt_light_sample S{};
      if (L.Shader && L.Shader->shadePoint(LP, S))
        Out.push_back(S);
      continue;
    }
    Out.push_back(builtinPointLight(L, P));
  }
}

static slrt_vec3 v3(const Vec3T<PointArith> &V) { return {V.X, V.Y, V.Z}; }

LightPoint lightPointAt(const Scene &Sc, double U, double V, double Du, double Dv,
                        const slrt_vec3 *P) {
  bool DD = false, AD = false;
  for (const LightSpec &L : Sc.Lights)
    if (L.LightKind == LightSpec::Kind::Shader && L.Shader) {
      DD |= L.Shader->derivMode() == 0;
      AD |= L.Shader->derivMode() == 1;
    }
  auto PAt = [&](double X, double Y) {
    return v3(evaluateSurface<PointArith>(Sc.Surf, {X, Y, 0, 0}, Du, Dv).P);
  };
  LightPoint R = LightPoint::at(P ? *P : PAt(U, V));
  R.Du = Du;
  R.Dv = Dv;
  if (DD) {
    R.PsAtDu = PAt(U + Du, V);
    R.PsAtDv = PAt(U, V + Dv);
  }
  if (AD) {
    SurfaceDerivatives<PointArith> SD =
        evaluateDerivatives<PointArith>(Sc.Surf, {U, V, 0, 0}, Du, Dv);
    R.dPsdu = v3(SD.DU.P);
    R.dPsdv = v3(SD.DV.P);
  }
  return R;
}

void pointLightsAt(const Scene &Sc, double U, double V, double Du, double Dv,
                   const slrt_vec3 &P, LightExtras X, std::vector<slrt_light_sample> &Out) {
  Out.clear();
  bool Shifted = X == LightExtras::Shifted, Derivs = X == LightExtras::Derivatives;
  LightPoint Main = lightPointAt(Sc, U, V, Du, Dv, &P);
  LightPoint AtU = Main, AtV = Main;
  if (Shifted) {
    AtU = lightPointAt(Sc, U + Du, V, Du, Dv);
    AtV = lightPointAt(Sc, U, V + Dv, Du, Dv);
  }
  Vec3T<PointArith> PP{P.x, P.y, P.z}, dPdu, dPdv;
  if (Derivs) {
    SurfaceDerivatives<PointArith> SD =
        evaluateDerivatives<PointArith>(Sc.Surf, {U, V, 0, 0}, Du, Dv);
    dPdu = SD.DU.P;
    dPdv = SD.DV.P;
  }
  double NaN = std::numeric_limits<double>::quiet_NaN();
  for (const LightSpec &L : Sc.Lights) {
    slrt_light_sample S{}, SU{}, SV{};
    if (L.LightKind == LightSpec::Kind::Shader) {
      if (!L.Shader || !L.Shader->shadePoint(Main, S))
        continue;
      if (Shifted) {
        L.Shader->shadePoint(AtU, SU);
        L.Shader->shadePoint(AtV, SV);
      } else if (Derivs) { // a compiled light's derivatives are not known
        SU.L = SU.Cl = SV.L = SV.Cl = {NaN, NaN, NaN};
      }
    } else {
      S = builtinPointLight(L, Main.Ps);
      if (Shifted) {
        SU = builtinPointLight(L, AtU.Ps);
        SV = builtinPointLight(L, AtV.Ps);
      } else if (Derivs) {
        Vec3T<PointArith> dL, dCl;
        builtinLightDerivative<PointArith>(L, PP, dPdu, dL, dCl);
        SU.L = v3(dL);
        SU.Cl = v3(dCl);
        builtinLightDerivative<PointArith>(L, PP, dPdv, dL, dCl);
        SV.L = v3(dL);
        SV.Cl = v3(dCl);
      }
    }
    if (Shifted || Derivs) {
      S.at_du_L = SU.L;
      S.at_du_Cl = SU.Cl;
      S.at_dv_L = SV.L;
      S.at_dv_Cl = SV.Cl;
    }
    Out.push_back(S);
  }
}

std::vector<slrt_light_sample> pointLights(const Scene &Sc, const slrt_vec3 &P) {
  std::vector<slrt_light_sample> R;
  pointLightsInto(Sc, P, R);
  return R;
}

} // namespace slc::sampler
