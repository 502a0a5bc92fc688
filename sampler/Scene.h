//===- sampler/Scene.h - eye, lights and coordinate systems ------*- C++ -*-===//
//
// What surrounds the shaded surface: the eye position E (so I = P - E), the lights,
// the default surface colour and opacity (Cs, Os), and the named coordinate
// systems "current", "world", "object", "shader" and "camera" as uniform 4x4
// matrices built with GLM.
//
// Spaces: the sampler's "current" space is world space (all globals are in it).
// "object" is the surface's object-to-world transform, "shader" equals "object"
// unless set (RenderMan: the space current when the shader was declared), and
// "camera" is RenderMan's left-handed camera at E looking at LookAt with Up
// roughly up (+x right, +y up, +z forward).
//
// Lights: built-in point, distant and ambient lights are evaluated in the shader's
// arithmetic with the formulas of examples/pointlight.sl, distantlight.sl and
// ambientlight.sl:
//   point    L = from - P (surface to light), Cl = intensity * colour / (L . L)
//   distant  L = from - to (the reverse of the travel direction), Cl = intensity * colour
//   ambient  no direction, Cl = intensity * colour (counted by ambient() only)
// A light may instead be a compiled light shader, evaluated by the shader module
// itself: in point mode its point build (LightShader below, CompiledShader.h), in
// IA and AA runs its build in the surface's arithmetic (RangeLight.h).
//
// Defaults (resembling the paper's figures: a lit sphere seen from the side, the
// front-facing half in the right half of the texture): the unit sphere, the eye at
// (0, -5, 0) looking at the origin with +z up, and one white point light at
// (-4, -4, 2) with intensity 25 = (|from| - 1)^2, so the nearest point of the
// sphere receives Cl = 1.
//
//===----------------------------------------------------------------------===//

#ifndef SLC_SAMPLER_SCENE_H
#define SLC_SAMPLER_SCENE_H

#include "sampler/Surface.h"

#include "slrt/abi.h"

#include "llvm/Support/Error.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <memory>
#include <string>
#include <vector>

namespace slc::sampler {

class RangeLight; // sampler/RangeLight.h
struct Displacement; // sampler/Displacement.h

/// A surface point as a light shader reads it: Ps (current space) and, for a light
/// shader that takes derivatives (descriptor needs_derivs), what its at_du / at_dv
/// hold: Ps at (u + du, v) and (u, v + dv) when its deriv_mode is 0 (dd), dPs/du
/// and dPs/dv when it is 1 (ad). The fields not computed are NaN.
struct LightPoint {
  slrt_vec3 Ps;
  slrt_vec3 PsAtDu, PsAtDv, dPsdu, dPsdv;
  /// The surface's du and dv (the light's globals du, dv: divided differences
  /// divide by them).
  double Du = 0, Dv = 0;
  /// Ps alone (the derivative fields NaN).
  static LightPoint at(const slrt_vec3 &Ps);
};

/// A light implemented by a compiled light shader (ShaderLoader provides one).
class LightShader {
public:
  virtual ~LightShader();
  /// Evaluates the light for the surface point \p P in point mode: fills Out.L
  /// (surface to light), Out.Cl and Out.isAmbient. Returns false when the light
  /// does not reach the point (outside its cone): then it is skipped, and Out
  /// still holds what the light computed there (L = 0, Cl as the shader left it),
  /// which a surface's divided differences of L and Cl read at shifted points.
  virtual bool shadePoint(const LightPoint &P, slrt_light_sample &Out) const = 0;
  /// What the light reads of P's derivative fields: -1 nothing, 0 the shifted Ps
  /// (dd), 1 dPs/du and dPs/dv (ad).
  virtual int derivMode() const { return -1; }
  /// Name for messages.
  virtual std::string name() const = 0;
};

/// One light of the scene.
struct LightSpec {
  enum class Kind { Point, Distant, Ambient, Shader };
  Kind LightKind = Kind::Point;
  double Intensity = 1.0;
  glm::dvec3 Colour{1.0, 1.0, 1.0};
  glm::dvec3 From{0.0, 0.0, 0.0};            ///< point: position; distant: from
  glm::dvec3 To{0.0, 0.0, 1.0};              ///< distant only
  /// Kind::Shader: the point-mode build (point runs; a range run may lack it).
  std::shared_ptr<const LightShader> Shader;
  /// Kind::Shader: the build in the range surface's arithmetic (IA / AA runs;
  /// sampler/RangeLight.h), null in point runs.
  std::shared_ptr<const RangeLight> Range;
};

/// Parses a built-in light from the command line:
///   point:X,Y,Z[:INTENSITY[:R,G,B]]
///   distant:FX,FY,FZ:TX,TY,TZ[:INTENSITY[:R,G,B]]
///   ambient[:INTENSITY[:R,G,B]]
llvm::Expected<LightSpec> parseLightSpec(llvm::StringRef Text);

/// Parses "x,y,z" (three finite numbers).
llvm::Expected<glm::dvec3> parseTriple(llvm::StringRef Text);

/// A named coordinate system: ToCurrent maps its points to current (world) space,
/// column-vector convention (GLM).
struct NamedSpace {
  std::string Name;
  glm::dmat4 ToCurrent;
};

/// One light as seen from a surface point, in arithmetic A.
template <class A> struct LightSampleT {
  Vec3T<A> L, Cl;
  bool IsAmbient = false;
};

/// The scene: surface, eye, lights, spaces, default Cs and Os.
struct Scene {
  Surface Surf;
  glm::dvec3 Eye{0.0, -5.0, 0.0};
  glm::dvec3 LookAt{0.0, 0.0, 0.0};
  glm::dvec3 Up{0.0, 0.0, 1.0};
  glm::dvec3 Cs{1.0, 1.0, 1.0};
  glm::dvec3 Os{1.0, 1.0, 1.0};
  /// "shader" to "object"; identity by default.
  glm::dmat4 ShaderToObject{1.0};
  std::vector<LightSpec> Lights;
  /// A displacement shader run before the surface shader (null: none;
  /// sampler/Displacement.h).
  std::shared_ptr<const Displacement> Displace;

  /// The defaults listed at the top of this file.
  static Scene defaults();
  /// The light of the defaults.
  static LightSpec defaultLight();

  /// Sets the surface's object-to-world transform.
  void setObjectToWorld(const glm::dmat4 &M);
  /// World to RenderMan camera space (left-handed, +z forward).
  glm::dmat4 worldToCamera() const;
  /// "world", "object", "shader", "camera" (current = world needs no entry).
  std::vector<NamedSpace> spaces() const;
  /// Checks the scene (surface parameters, a usable camera); "" when fine.
  std::string validate() const;
};

/// A GLM matrix as the runtime's column-vector slrt_mat4.
slrt_mat4 toMat4(const glm::dmat4 &M);
/// A GLM matrix as an RSL (row-vector) slrt_matrix of the same transform.
slrt_matrix toRslMatrix(const glm::dmat4 &M);

/// The spaces as the point-mode ABI wants them (names point into \p Spaces, which
/// must outlive the result).
std::vector<slrt_space> toAbiSpaces(const std::vector<NamedSpace> &Spaces);

/// The built-in light \p Light seen from \p P, in arithmetic A (not Kind::Shader).
template <class A>
LightSampleT<A> evaluateBuiltinLight(const LightSpec &Light, const Vec3T<A> &P) {
  LightSampleT<A> S;
  glm::dvec3 C = Light.Intensity * Light.Colour;
  S.Cl = Vec3T<A>::constant(C.x, C.y, C.z);
  switch (Light.LightKind) {
  case LightSpec::Kind::Point: {
    auto From = Vec3T<A>::constant(Light.From.x, Light.From.y, Light.From.z);
    S.L = sub(From, P);
    S.Cl = scale(S.Cl, A::recip(dot(S.L, S.L)));
    break;
  }
  case LightSpec::Kind::Distant: {
    glm::dvec3 D = Light.From - Light.To;
    S.L = Vec3T<A>::constant(D.x, D.y, D.z);
    break;
  }
  case LightSpec::Kind::Ambient:
  case LightSpec::Kind::Shader:
    S.L = Vec3T<A>::constant(0, 0, 0);
    S.IsAmbient = true;
    break;
  }
  return S;
}

/// d/du (or d/dv) of the built-in light \p Light's L and Cl at a surface point P
/// whose derivative is \p dP, in arithmetic A: for a point light dL = -dP and
/// dCl = Cl (-2 L.dL / L.L) (Cl = colour / L.L); a distant or ambient light is
/// constant.
template <class A>
void builtinLightDerivative(const LightSpec &Light, const Vec3T<A> &P, const Vec3T<A> &dP,
                            Vec3T<A> &dL, Vec3T<A> &dCl) {
  dL = dCl = Vec3T<A>::constant(0, 0, 0);
  if (Light.LightKind != LightSpec::Kind::Point)
    return;
  LightSampleT<A> S = evaluateBuiltinLight<A>(Light, P);
  dL = neg(dP);
  typename A::Real K = A::mul(A::scale(dot(S.L, dL), -2.0), A::recip(dot(S.L, S.L)));
  dCl = scale(S.Cl, K);
}

/// What a surface shader reads of its lights besides L and Cl, in
/// slrt_light_sample's at_du_L, at_du_Cl, at_dv_L, at_dv_Cl (lightExtrasOf,
/// CompiledShader.h): nothing, the lights' L and Cl at the shifted points
/// (divided differences), or their partial derivatives d/du, d/dv (-deriv=ad;
/// the built-in lights' exact ones, unknown for a compiled light: NaN at a point,
/// the whole real line over an area).
enum class LightExtras { None, Shifted, Derivatives };

/// I = P - E in arithmetic A.
template <class A> Vec3T<A> incidentVector(const Scene &Sc, const Vec3T<A> &P) {
  return sub(P, Vec3T<A>::constant(Sc.Eye.x, Sc.Eye.y, Sc.Eye.z));
}

/// All lights of the scene seen from one surface point in point mode, as the
/// ABI's slrt_light_sample (compiled light shaders included). A compiled light that
/// takes derivatives gets NaN ones here: use pointLightsAt.
std::vector<slrt_light_sample> pointLights(const Scene &Sc, const slrt_vec3 &P);
/// The same into \p Out (cleared first; reusing it avoids an allocation per point).
void pointLightsInto(const Scene &Sc, const slrt_vec3 &P,
                     std::vector<slrt_light_sample> &Out);

/// The surface point (U, V) of \p Sc as its lights read it: Ps = P (\p P when
/// given, else evaluated), and the derivative fields the scene's compiled lights
/// ask for (LightShader::derivMode).
LightPoint lightPointAt(const Scene &Sc, double U, double V, double Du, double Dv,
                        const slrt_vec3 *P = nullptr);

/// The lights reaching the surface point (U, V) (\p P: its position, as
/// lightPointAt), with \p X's extras in at_du_L, at_du_Cl, at_dv_L, at_dv_Cl
/// (slrt/shading.h): Shifted, every light's L and Cl at (U + Du, V) and
/// (U, V + Dv), what a surface's divided differences of L and Cl inside illuminance
/// read; Derivatives, their partial derivatives (LightExtras).
void pointLightsAt(const Scene &Sc, double U, double V, double Du, double Dv,
                   const slrt_vec3 &P, LightExtras X, std::vector<slrt_light_sample> &Out);

} // namespace slc::sampler

#endif // SLC_SAMPLER_SCENE_H
