//===- sampler/RangeShader.h - IA and AA compiled shaders as area shaders -*- C++ -*-===//
//
// Binds a loaded range-mode surface shader (ShaderModule with mode SLRT_MODE_IA or
// SLRT_MODE_AA, entry point eval_range; the slrt_ia_state / slrt_aaK_state of
// slrt/abi.h) to a scene, giving the sampler's AreaShader. For one cell it
//   - evaluates the surface in the shader's arithmetic A (IntervalArith, or
//     AffineArith<slrt_aaK> / AffineArith<slrt_aaf> as aa_symbols says; the full
//     policy's symbol counter is reset before the inputs are built):
//     P, N, Ng, dPdu, dPdv, s, t, u, v over the cell (u = u0 + hu e_u, v = v0 +
//     hv e_v), du, dv as doubles, I = P - E, Cs, Os, Ps = P;
//   - when the descriptor's needs_derivs is set, the shifted streams at (u + du, v)
//     and (u, v + dv) with the same noise symbols (evaluateStreams), or, when its
//     deriv_mode is 1 (-deriv=ad), the partial derivatives d/du, d/dv of the
//     globals over the cell in A (evaluateDerivatives: forward mode, DualArith);
//   - the built-in lights in the same arithmetic (evaluateBuiltinLight);
//   - calls eval_range on a private copy of the parameter block and returns the
//     hull of Ci per channel; loop_cap_hits go into SampleContext::LoopCapHits.
// A displacement shader in the scene (Scene::Displace) runs first, in the same
// arithmetic, and the surface sees the P and N it leaves (sampler/Displacement.h).
// Compiled light shaders are evaluated in the same arithmetic per cell, with
// Ps = the surface's P (sampler/RangeLight.h); a scene whose compiled lights have
// no build in that arithmetic is refused by rangeSupportError.
//
//===----------------------------------------------------------------------===//

#ifndef SLC_SAMPLER_RANGESHADER_H
#define SLC_SAMPLER_RANGESHADER_H

#include "sampler/CompiledShader.h"
#include "sampler/Displacement.h"
#include "sampler/RangeLight.h"
#include "sampler/Sampler.h"
#include "sampler/Scene.h"
#include "sampler/ShaderLoader.h"

#include <cstring>
#include <memory>
#include <optional>
#include <vector>

namespace slc::sampler {

/// The range ABI structs (slrt/abi.h) of one arithmetic policy.
template <class A> struct RangeAbiTypes;
#define SLC_SAMPLER_RANGE_TYPES(POLICY, NAME, T3)                                      \
  template <> struct RangeAbiTypes<POLICY> {                                           \
    using State = slrt_##NAME##_state;                                                 \
    using Globals = slrt_##NAME##_globals;                                             \
    using Light = slrt_##NAME##_light;                                                 \
    using Triple = T3;                                                                 \
  };
SLC_SAMPLER_RANGE_TYPES(IntervalArith, ia, slrt_interval3)
SLC_SAMPLER_RANGE_TYPES(AffineArith2, aa2, slrt_aa2_3)
SLC_SAMPLER_RANGE_TYPES(AffineArith4, aa4, slrt_aa4_3)
SLC_SAMPLER_RANGE_TYPES(AffineArith8, aa8, slrt_aa8_3)
SLC_SAMPLER_RANGE_TYPES(AffineArithFull, aaf, slrt_aaf_3)
SLC_SAMPLER_RANGE_TYPES(MixedArith2, am2, slrt_am2_3)
SLC_SAMPLER_RANGE_TYPES(MixedArith4, am4, slrt_am4_3)
SLC_SAMPLER_RANGE_TYPES(MixedArith8, am8, slrt_am8_3)
#undef SLC_SAMPLER_RANGE_TYPES

/// The range entry point of slrt_shader_desc.
using RangeEvalFn = void (*)(void *State, void *Params);

/// Per-channel ranges of a range shader's colour outputs over one cell.
struct RangeOutputs {
  std::array<slrt_interval, 3> Ci, Oi;
};

/// Interface of range shaders independent of the arithmetic (for slsample and the
/// soundness tests).
class RangeAreaShader : public AreaShader {
public:
  /// Ci and Oi over \p C.
  virtual RangeOutputs evalCell(const Cell &C, double Du, double Dv,
                                SampleContext &Ctx) const = 0;
  ColourRange shadeCell(const Cell &C, double Du, double Dv,
                        SampleContext &Ctx) const override;
  bool reportsLoopCaps() const override { return true; }
  /// "ia", "aa2", "aa4", "aa8" or "aaf".
  virtual const char *arithName() const = 0;
};

/// Why \p Sc cannot be used with a range shader ("" when it can).
std::string rangeSupportError(const Scene &Sc);

/// A range-mode surface shader of \p Module over \p Sc, in the arithmetic its
/// descriptor and range entry ask for; an error when the module is not a range
/// shader or has no range entry point. \p Module, \p Params and \p Sc must
/// outlive the result.
llvm::Expected<std::unique_ptr<RangeAreaShader>>
makeRangeShader(const ShaderModule &Module, const ParamBlock &Params, const Scene &Sc);

/// The range shader in arithmetic A (see the top of this file).
template <class A> class RangeCompiledShader : public RangeAreaShader {
  using Types = RangeAbiTypes<A>;
  using Real = typename A::Real;

public:
  RangeCompiledShader(const ShaderModule &Module, const ParamBlock &Params,
                      const Scene &Sc, RangeEvalFn Eval)
      : Module(Module), Params(Params), Sc(Sc), Eval(Eval), Spaces(Sc.spaces()),
        AbiSpaces(toAbiSpaces(Spaces)) {}

  const char *arithName() const override { return A::Name; }

  RangeOutputs evalCell(const Cell &C, double Du, double Dv,
                        SampleContext &Ctx) const override {
    const slrt_shader_desc &D = Module.desc();
    A::beginSample();
    bool Derivs = D.needs_derivs != 0;
    bool AD = Derivs && D.deriv_mode == 1; // -deriv=ad: derivatives, not streams
    SurfaceStreams<A> S;
    std::optional<SurfaceDerivatives<A>> SD;
    if (AD) {
      SD = evaluateDerivatives<A>(Sc.Surf, C, Du, Dv);
      S.Main = SD->Main;
    } else {
      S = evaluateStreams<A>(Sc.Surf, C, Du, Dv, {Derivs, Derivs});
    }
    unsigned long DispCapHits = 0; // the displacement's, added to the surface's
    typename Types::State St;
    std::memset(&St, 0, sizeof(St));
    St.g = shadedGlobals(S.Main, C, Du, Dv, DispCapHits);
    typename Types::Globals AtDu, AtDv, DeltaU, DeltaV;
    if (AD) {
      AtDu = derivativeGlobals(SD->DU);
      AtDv = derivativeGlobals(SD->DV);
      St.at_du = &AtDu;
      St.at_dv = &AtDv;
    } else if (Derivs) {
      // Displaced there too when the surface reads what the displacement changes
      // (displacementError refuses the same under -deriv=ad).
      bool Displaced = Sc.Displace && Sc.Displace->Range &&
                       readsShiftedDisplaced(*Sc.Displace, *Sc.Displace->Range, D);
      if (Displaced) {
        AtDu = shadedGlobals(*S.AtUPlusDu, shifted(C, Du, 0), Du, Dv, DispCapHits);
        AtDv = shadedGlobals(*S.AtVPlusDv, shifted(C, 0, Dv), Du, Dv, DispCapHits);
      } else {
        AtDu = globals(*S.AtUPlusDu);
        AtDv = globals(*S.AtVPlusDv);
      }
      St.at_du = &AtDu;
      St.at_dv = &AtDv;
      // The globals' differences over the steps, for the shader's divided
      // differences of globals (slrt/abi.h delta_du, delta_dv): the undisplaced
      // surface's, so not under a displacement the surface differences.
      if (!Displaced)
        fillDeltas(D, C, Du, Dv, St, DeltaU, DeltaV);
    }
    // Built-in and compiled lights (at the displaced P); lights of undecided
    // admission make several evaluations whose ranges are joined
    // (sampler/RangeLight.h).
    CellLights<Types> Lights;
    if (D.uses_lighting)
      Lights = gatherCellLights<A, Types>(Sc, C, Du, Dv, vec(St.g.P), AbiSpaces,
                                          lightExtrasOf(D));
    setSpaces(St);
    unsigned long CapHits = 0;
    RangeOutputs R = evalOverLights<A, Types, RangeOutputs>(St, Lights, Eval, Params,
                                                            CapHits);
    Ctx.LoopCapHits += CapHits + DispCapHits;
    return R;
  }

private:
  using Triple = typename Types::Triple;
  static Triple triple(const Vec3T<A> &V) {
    Triple T;
    T.x = V.X;
    T.y = V.Y;
    T.z = V.Z;
    return T;
  }
  static Triple constant(const glm::dvec3 &V) {
    return triple(Vec3T<A>::constant(V.x, V.y, V.z));
  }
  static Vec3T<A> vec(const Triple &T) { return {T.x, T.y, T.z}; }
  /// The named spaces and the clipping depths of depth() (near 0.1, far 1000).
  void setSpaces(typename Types::State &St) const {
    St.spaces = AbiSpaces.data();
    St.num_spaces = int(AbiSpaces.size());
    St.near_clip = 0.1;
    St.far_clip = 1000.0;
  }
  static Cell shifted(const Cell &C, double DU, double DV) {
    return {C.U0, C.V0, C.HU, C.HV, C.OffU + DU, C.OffV + DV};
  }
  static std::array<slrt_interval, 3> ranges(const Triple &T) {
    return {A::range(T.x), A::range(T.y), A::range(T.z)};
  }
  typename Types::Globals globals(const SurfaceGlobals<A> &G) const {
    typename Types::Globals R;
    std::memset(&R, 0, sizeof(R));
    Triple Zero = constant({0, 0, 0});
    R.P = triple(G.P);
    R.N = triple(G.N);
    R.Ng = triple(G.Ng);
    R.E = constant(Sc.Eye);
    R.I = triple(incidentVector<A>(Sc, G.P));
    R.s = G.S;
    R.t = G.T;
    R.u = G.U;
    R.v = G.V;
    R.du = G.Du;
    R.dv = G.Dv;
    R.dPdu = triple(G.dPdu);
    R.dPdv = triple(G.dPdv);
    R.Cs = constant(Sc.Cs);
    R.Os = constant(Sc.Os);
    R.Ci = R.Oi = R.L = R.Cl = R.Ol = Zero;
    R.Ps = R.P;
    R.alpha = A::constant(1.0);
    R.ncomps = 3.0;
    return R;
  }

  /// The globals over cell \p Cc (surface globals \p G) as the surface shader sees
  /// them: after the scene's displacement shader when it has one, whose P and N
  /// keep only the input symbols (Displacement.h); its loop-cap hits go into
  /// \p CapHits.
  typename Types::Globals shadedGlobals(const SurfaceGlobals<A> &G, const Cell &Cc,
                                        double Du, double Dv,
                                        unsigned long &CapHits) const {
    typename Types::Globals R = globals(G);
    if (!Sc.Displace || !Sc.Displace->Range)
      return R;
    const Displacement &Disp = *Sc.Displace;
    const DisplacementBuild &B = *Disp.Range;
    const slrt_shader_desc &D = B.desc();
    typename Types::State St;
    std::memset(&St, 0, sizeof(St));
    St.g = R;
    typename Types::Globals AtDu, AtDv, DeltaU, DeltaV;
    if (D.needs_derivs) {
      if (D.deriv_mode == 1) {
        SurfaceDerivatives<A> SD = evaluateDerivatives<A>(Sc.Surf, Cc, Du, Dv);
        AtDu = derivativeGlobals(SD.DU);
        AtDv = derivativeGlobals(SD.DV);
      } else {
        AtDu = globals(evaluateSurface<A>(Sc.Surf, shifted(Cc, Du, 0), Du, Dv));
        AtDv = globals(evaluateSurface<A>(Sc.Surf, shifted(Cc, 0, Dv), Du, Dv));
        fillDeltas(D, Cc, Du, Dv, St, DeltaU, DeltaV); // of the undisplaced surface
      }
      St.at_du = &AtDu;
      St.at_dv = &AtDv;
    }
    setSpaces(St);
    D.eval_range(&St, displacementParamsCopy(B.Params));
    CapHits += St.loop_cap_hits;
    unsigned long Changed = Disp.changedGlobals(D);
    if (Changed & (1ul << SLRT_G_N))
      R.N = keepInputSymbols3(St.g.N);
    if (Changed & (1ul << SLRT_G_P)) {
      R.P = R.Ps = keepInputSymbols3(St.g.P);
      R.I = triple(incidentVector<A>(Sc, vec(R.P)));
    }
    return R;
  }

  /// St.delta_du / delta_dv: the globals' differences G(u + du) - G(u) and
  /// G(v + dv) - G(v) over cell \p C (evaluateDeltas, Surface.h), in the fields
  /// derivativeGlobals fills (I and Ps share P's, the constants' are 0). Left NULL
  /// when the surface has none or the shader differences no geometric global.
  void fillDeltas(const slrt_shader_desc &D, const Cell &C, double Du, double Dv,
                  typename Types::State &St, typename Types::Globals &DeltaU,
                  typename Types::Globals &DeltaV) const {
    // Only for a shader that differences geometry: the steps of s, t, u, v (affine
    // in e_u, e_v) are as tight from the streams, and the derivatives cost.
    constexpr unsigned long Geometric =
        (1ul << SLRT_G_P) | (1ul << SLRT_G_N) | (1ul << SLRT_G_Ng) | (1ul << SLRT_G_I) |
        (1ul << SLRT_G_Ps) | (1ul << SLRT_G_dPdu) | (1ul << SLRT_G_dPdv);
    if (!(D.globals_shifted & Geometric))
      return;
    std::optional<SurfaceDeltas<A>> SD = evaluateDeltas<A>(Sc.Surf, C, Du, Dv);
    if (!SD)
      return;
    DeltaU = derivativeGlobals(SD->DU);
    DeltaV = derivativeGlobals(SD->DV);
    St.delta_du = &DeltaU;
    St.delta_dv = &DeltaV;
  }

  /// -deriv=ad: the partial derivatives of the globals over the cell (one part of
  /// evaluateDerivatives); as the point build's (CompiledShader.cpp): I and Ps
  /// share P's, the constants and the outputs are 0.
  static typename Types::Globals derivativeGlobals(const SurfaceGlobals<A> &G) {
    typename Types::Globals R;
    std::memset(&R, 0, sizeof(R));
    Triple Zero = triple(Vec3T<A>::constant(0, 0, 0));
    R.P = R.I = R.Ps = triple(G.P);
    R.N = triple(G.N);
    R.Ng = triple(G.Ng);
    R.s = G.S;
    R.t = G.T;
    R.u = G.U;
    R.v = G.V;
    R.dPdu = triple(G.dPdu);
    R.dPdv = triple(G.dPdv);
    R.E = R.Cs = R.Os = R.Ci = R.Oi = R.L = R.Cl = R.Ol = Zero;
    R.alpha = A::constant(0.0);
    return R;
  }

  const ShaderModule &Module;
  const ParamBlock &Params;
  const Scene &Sc;
  RangeEvalFn Eval;
  std::vector<NamedSpace> Spaces;
  std::vector<slrt_space> AbiSpaces;
};

} // namespace slc::sampler

#endif // SLC_SAMPLER_RANGESHADER_H
