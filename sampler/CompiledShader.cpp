//===- sampler/CompiledShader.cpp - point-mode state for compiled shaders -===//
//
// Fills slrt_point_state (slrt/abi.h) from the scene and the surface and calls a
// compiled shader's entry point. See CompiledShader.h.
//
//===----------------------------------------------------------------------===//

#include "sampler/CompiledShader.h"

#include "sampler/Displacement.h"

#include <cmath>
#include <cstring>
#include <limits>

namespace slc::sampler {

static slrt_vec3 v3(const Vec3T<PointArith> &V) { return {V.X, V.Y, V.Z}; }
static slrt_vec3 v3(const glm::dvec3 &V) { return {V.x, V.y, V.z}; }

/// The named spaces and the clipping depths of depth() (near 0.1, far 1000).
static void setSpaces(slrt_point_state &St, const std::vector<slrt_space> &Spaces) {
  St.spaces = Spaces.data();
  St.num_spaces = int(Spaces.size());
  St.near_clip = 0.1;
  St.far_clip = 1000.0;
}

/// A per-thread copy of a parameter block's bytes (string pointers keep pointing
/// into the original block, which owns them).
static void *privateCopy(const ParamBlock &Params) {
  thread_local std::vector<std::max_align_t> Buffer;
  return Params.copyTo(Buffer);
}

PointCompiledShader::PointCompiledShader(const ShaderModule &Module,
                                         const ParamBlock &Params, const Scene &Sc)
    : Module(Module), Params(Params), Sc(Sc), Spaces(Sc.spaces()),
      AbiSpaces(toAbiSpaces(Spaces)) {}

slrt_point_globals PointCompiledShader::globalsAt(double U, double V, double Du,
                                                  double Dv) const {
  SurfaceGlobals<PointArith> G =
      evaluateSurface<PointArith>(Sc.Surf, {U, V, 0, 0}, Du, Dv);
  slrt_point_globals R;
  std::memset(&R, 0, sizeof(R));
  R.P = v3(G.P);
  R.N = v3(G.N);
  R.Ng = v3(G.Ng);
  R.E = v3(Sc.Eye);
  R.I = v3(incidentVector(Sc, G.P));
  R.s = G.S;
  R.t = G.T;
  R.u = G.U;
  R.v = G.V;
  R.du = Du;
  R.dv = Dv;
  R.dPdu = v3(G.dPdu);
  R.dPdv = v3(G.dPdv);
  R.Cs = v3(Sc.Cs);
  R.Os = v3(Sc.Os);
  R.Ps = R.P;
  R.alpha = 1.0;
  R.ncomps = 3.0;
  return R;
}

/// -deriv=ad (descriptor deriv_mode 1): the partial derivatives of the globals
/// from one derivative part \p D of evaluateDerivatives. I = P - E and Ps = P share
/// P's derivative; E, Cs, Os, du, dv, alpha and ncomps are constant over the
/// surface (derivative 0); the outputs and the light globals are not inputs.
static slrt_point_globals derivativeGlobals(const SurfaceGlobals<PointArith> &D) {
  slrt_point_globals R;
  std::memset(&R, 0, sizeof(R));
  R.P = R.I = R.Ps = v3(D.P);
  R.N = v3(D.N);
  R.Ng = v3(D.Ng);
  R.s = D.S;
  R.t = D.T;
  R.u = D.U;
  R.v = D.V;
  R.dPdu = v3(D.dPdu);
  R.dPdv = v3(D.dPdv);
  return R;
}

static bool readsLightsAtDu(const slrt_shader_desc &D) {
  unsigned long LightBits = (1ul << SLRT_G_L) | (1ul << SLRT_G_Cl);
  return D.needs_derivs && (D.globals_shifted & LightBits);
}

bool readsShiftedLights(const slrt_shader_desc &D) {
  return readsLightsAtDu(D) && D.deriv_mode == 0;
}

LightExtras lightExtrasOf(const slrt_shader_desc &D) {
  if (!readsLightsAtDu(D))
    return LightExtras::None;
  return D.deriv_mode == 1 ? LightExtras::Derivatives : LightExtras::Shifted;
}

std::array<double, 3> PointCompiledShader::shadePoint(double U, double V, double Du,
                                                      double Dv) const {
  return shadeOutputs(U, V, Du, Dv).Ci;
}

/// Fills \p St's at_du / at_dv for a shader of descriptor \p D at (U, V): the
/// partial derivatives of the globals (deriv_mode 1) or the globals one du and one
/// dv away (RenderMan's divided differences), from \p Shifted; nothing when the
/// shader takes no derivatives.
template <class ShiftedFn>
static void fillDerivativeGlobals(const slrt_shader_desc &D, const Surface &Surf, double U,
                                  double V, double Du, double Dv, ShiftedFn Shifted,
                                  slrt_point_state &St, slrt_point_globals &AtDu,
                                  slrt_point_globals &AtDv) {
  if (!D.needs_derivs)
    return;
  if (D.deriv_mode == 1) {
    SurfaceDerivatives<PointArith> SD =
        evaluateDerivatives<PointArith>(Surf, {U, V, 0, 0}, Du, Dv);
    AtDu = derivativeGlobals(SD.DU);
    AtDv = derivativeGlobals(SD.DV);
  } else {
    AtDu = Shifted(U + Du, V);
    AtDv = Shifted(U, V + Dv);
  }
  St.at_du = &AtDu;
  St.at_dv = &AtDv;
}

slrt_point_globals PointCompiledShader::shadedGlobalsAt(double U, double V, double Du,
                                                        double Dv) const {
  slrt_point_globals G = globalsAt(U, V, Du, Dv);
  if (!Sc.Displace || !Sc.Displace->Point)
    return G;
  // The displacement shader over the undisplaced surface (Displacement.h).
  const Displacement &Disp = *Sc.Displace;
  const DisplacementBuild &B = *Disp.Point;
  const slrt_shader_desc &D = B.desc();
  slrt_point_state St;
  std::memset(&St, 0, sizeof(St));
  St.g = G;
  slrt_point_globals AtDu, AtDv;
  fillDerivativeGlobals(
      D, Sc.Surf, U, V, Du, Dv,
      [&](double SU, double SV) { return globalsAt(SU, SV, Du, Dv); }, St, AtDu, AtDv);
  setSpaces(St, AbiSpaces);
  D.eval(&St, displacementParamsCopy(B.Params));
  unsigned long Changed = Disp.changedGlobals(D);
  if (Changed & (1ul << SLRT_G_N))
    G.N = St.g.N;
  if (Changed & (1ul << SLRT_G_P)) {
    G.P = G.Ps = St.g.P;
    G.I = v3(incidentVector(Sc, Vec3T<PointArith>{G.P.x, G.P.y, G.P.z}));
  }
  return G;
}

PointOutputs PointCompiledShader::shadeOutputs(double U, double V, double Du,
                                               double Dv) const {
  const slrt_shader_desc &D = Module.desc();
  slrt_point_state St;
  std::memset(&St, 0, sizeof(St));
  St.g = shadedGlobalsAt(U, V, Du, Dv);
  slrt_point_globals AtDu, AtDv;
  // The shifted globals are displaced too when the surface reads there what the
  // displacement changes (displacementError refuses the same under -deriv=ad).
  bool ShiftedDisplaced = Sc.Displace && Sc.Displace->Point &&
                          readsShiftedDisplaced(*Sc.Displace, *Sc.Displace->Point, D);
  fillDerivativeGlobals(
      D, Sc.Surf, U, V, Du, Dv,
      [&](double SU, double SV) {
        return ShiftedDisplaced ? shadedGlobalsAt(SU, SV, Du, Dv)
                                : globalsAt(SU, SV, Du, Dv);
      },
      St, AtDu, AtDv);
  thread_local std::vector<slrt_light_sample> Lights;
  Lights.clear();
  if (D.uses_lighting)
    pointLightsAt(Sc, U, V, Du, Dv, St.g.P, lightExtrasOf(D), Lights);
  St.lights.lights = Lights.data();
  St.lights.count = int(Lights.size());
  setSpaces(St, AbiSpaces);
  D.eval(&St, privateCopy(Params));
  return {{St.g.Ci.x, St.g.Ci.y, St.g.Ci.z}, {St.g.Oi.x, St.g.Oi.y, St.g.Oi.z}};
}

PointCompiledLight::PointCompiledLight(std::shared_ptr<const ShaderModule> Module,
                                       ParamBlock Params, const Scene &Sc)
    : Module(std::move(Module)), Params(std::move(Params)), Spaces(Sc.spaces()),
      AbiSpaces(toAbiSpaces(Spaces)), Eye(Sc.Eye) {}

std::string PointCompiledLight::name() const { return Module->desc().name; }

int PointCompiledLight::derivMode() const {
  const slrt_shader_desc &D = Module->desc();
  return D.needs_derivs ? D.deriv_mode : -1;
}

bool PointCompiledLight::shadePoint(const LightPoint &P, slrt_light_sample &Out) const {
  const slrt_shader_desc &D = Module->desc();
  slrt_point_state St;
  std::memset(&St, 0, sizeof(St));
  St.g.Ps = P.Ps;
  St.g.du = P.Du;
  St.g.dv = P.Dv;
  // A light that takes derivatives reads Ps at the shifted points (dd) or its
  // partial derivatives (ad); the other globals are as at the point (dd) or
  // constant (ad: derivative 0).
  slrt_point_globals AtDu, AtDv;
  if (D.needs_derivs) {
    std::memset(&AtDu, 0, sizeof(AtDu));
    std::memset(&AtDv, 0, sizeof(AtDv));
    if (D.deriv_mode == 1) {
      AtDu.Ps = P.dPsdu;
      AtDv.Ps = P.dPsdv;
    } else {
      AtDu.E = AtDv.E = v3(Eye);
      AtDu.alpha = AtDv.alpha = 1.0;
      AtDu.ncomps = AtDv.ncomps = 3.0;
      AtDu.du = AtDv.du = P.Du;
      AtDu.dv = AtDv.dv = P.Dv;
      AtDu.Ps = P.PsAtDu;
      AtDv.Ps = P.PsAtDv;
    }
    St.at_du = &AtDu;
    St.at_dv = &AtDv;
  }
  St.g.E = v3(Eye);
  St.g.alpha = 1.0;
  St.g.ncomps = 3.0;
  setSpaces(St, AbiSpaces);
  bool Directional = (D.globals_written >> SLRT_G_L) & 1u;
  // illuminate / solar write L only when they admit the point: a NaN left in L
  // means no statement did, and the light does not reach the point.
  double NaN = std::numeric_limits<double>::quiet_NaN();
  if (Directional)
    St.g.L = {NaN, NaN, NaN};
  D.eval(&St, privateCopy(Params));
  bool Reached = !(Directional && std::isnan(St.g.L.x));
  if (!Reached)
    St.g.L = {0, 0, 0};
  Out.isAmbient = !Directional;
  // Inside the light shader L points from the light to the surface.
  Out.L = {-St.g.L.x, -St.g.L.y, -St.g.L.z};
  Out.Cl = St.g.Cl;
  Out.category = nullptr;
  return Reached;
}

} // namespace slc::sampler
