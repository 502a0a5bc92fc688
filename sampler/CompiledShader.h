//===- sampler/CompiledShader.h - loaded shaders as sampler shaders -*- C++ -*-===//
//
// Binds a loaded point-mode surface shader (ShaderModule, slrt/abi.h) to a scene,
// giving the sampler's PointShader: for each point it evaluates the surface
// (P, N, Ng, dPdu, dPdv, s, t, u, v, du, dv; the shifted globals when the
// descriptor's needs_derivs is set), I = P - E, Cs and Os from the scene, the
// lights (built-in or compiled) and the named spaces, calls the entry point on a
// private copy of the parameter block (the shader may write output parameters,
// and threads must not share them), and returns Ci.
//
// A compiled light shader becomes a LightShader (Scene.h): its entry point is
// called with Ps = the surface point (and, when it takes derivatives, at_du / at_dv
// holding Ps at the shifted points or its partial derivatives: LightPoint); L is negated into the surface's convention
// (surface to light); a light shader that does not write L (no illuminate or
// solar) is an ambient light. A light whose illuminate / solar does not admit the
// point (outside the cone: L left unwritten) does not reach it and is skipped, as
// in RenderMan (illuminance never visits it). Camera-space clipping depths for depth(): near 0.1,
// far 1000.
//
// With a displacement shader in the scene (Scene::Displace), the surface sees the
// P and N it leaves (sampler/Displacement.h).
//
// The IA and AA counterpart is RangeCompiledShader (sampler/RangeShader.h).
//
//===----------------------------------------------------------------------===//

#ifndef SLC_SAMPLER_COMPILEDSHADER_H
#define SLC_SAMPLER_COMPILEDSHADER_H

#include "sampler/Sampler.h"
#include "sampler/Scene.h"
#include "sampler/ShaderLoader.h"

namespace slc::sampler {

/// Ci and Oi of one point-mode evaluation.
struct PointOutputs {
  std::array<double, 3> Ci, Oi;
};

/// Whether a surface shader of descriptor \p D reads L or Cl at the shifted points
/// (divided differences of them inside illuminance): then its lights carry their
/// values there (slrt_light_sample's at_du_L, ...).
bool readsShiftedLights(const slrt_shader_desc &D);
/// What a surface of descriptor \p D reads of its lights besides L and Cl: their
/// values at the shifted points (readsShiftedLights), their derivatives (the same
/// reads under -deriv=ad: deriv_mode 1), or nothing.
LightExtras lightExtrasOf(const slrt_shader_desc &D);

/// A point-mode surface shader over a scene.
class PointCompiledShader : public PointShader {
public:
  /// \p Module, \p Params and \p Sc must outlive this object.
  PointCompiledShader(const ShaderModule &Module, const ParamBlock &Params,
                      const Scene &Sc);
  std::array<double, 3> shadePoint(double U, double V, double Du,
                                   double Dv) const override;
  /// Ci and Oi at (U, V) (the soundness tests compare both with range shaders).
  PointOutputs shadeOutputs(double U, double V, double Du, double Dv) const;

private:
  slrt_point_globals globalsAt(double U, double V, double Du, double Dv) const;
  /// globalsAt after the scene's displacement shader, when it has one.
  slrt_point_globals shadedGlobalsAt(double U, double V, double Du, double Dv) const;

  const ShaderModule &Module;
  const ParamBlock &Params;
  const Scene &Sc;
  std::vector<NamedSpace> Spaces;
  std::vector<slrt_space> AbiSpaces;
};

/// A point-mode light shader as a scene light.
class PointCompiledLight : public LightShader {
public:
  PointCompiledLight(std::shared_ptr<const ShaderModule> Module, ParamBlock Params,
                     const Scene &Sc);
  bool shadePoint(const LightPoint &P, slrt_light_sample &Out) const override;
  int derivMode() const override;
  std::string name() const override;

private:
  std::shared_ptr<const ShaderModule> Module;
  ParamBlock Params;
  std::vector<NamedSpace> Spaces;
  std::vector<slrt_space> AbiSpaces;
  glm::dvec3 Eye;
};

} // namespace slc::sampler

#endif // SLC_SAMPLER_COMPILEDSHADER_H
