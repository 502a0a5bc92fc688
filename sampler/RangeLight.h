//===- sampler/RangeLight.h - compiled light shaders over an area --*- C++ -*-===//
//
// A light shader compiled in the range arithmetic of the surface it lights (IA, or
// AA with the same policy, K and mixed flag as the surface's descriptor), evaluated
// once per cell by the surface's RangeCompiledShader (sampler/RangeShader.h):
//
//   - the light's state is the range state of the same type (slrt_ia_state,
//     slrt_aaK_state, ...): Ps = the surface's P over the cell (the same affine
//     forms, so AA keeps the dependence on e_u, e_v), E = the eye, L = Cl = Ol = 0,
//     alpha = 1, ncomps = 3, the scene's named spaces, light_admit = 0;
//   - after eval_range, a light that writes L (illuminate / solar) is directional:
//     L is negated into the surface's convention (surface to light) and its
//     admission is the state's light_admit (slrt/abi.h), the or of the weights of
//     its illuminate / solar statements:
//       surely 1 (range lo > 1/2): the light is present over the whole cell;
//       surely 0 (range hi < 1/2): it reaches no point of the cell and is dropped
//         (as point mode drops it at a point it does not reach, CompiledShader.h);
//       undecided: the light reaches some points of the cell and not others. Its
//         Cl is then the emitted blend of the lit Cl and the Cl before illuminate
//         (0), which contains the lit Cl wherever the light is admitted.
//   - a light that does not write L is ambient; RSL's ambient() is uniform, so the
//     ABI requires its Cl to be a single point: a cell where it is not gets the
//     whole real line as its colour range (sound, and visible as unbounded).
//
// A light of undecided admission is handled by the host, so the surface's code need
// not know about admission (its illuminance loops and diffuse/specular/phong are
// arbitrary functions of L and Cl): the surface is evaluated once with and once
// without the light and the colour ranges are joined (evalOverLights). With M
// undecided lights that is 2^M evaluations; above MaxUndecidedLights the cell's
// colour range is the whole real line. Every evaluation sees its lights in the
// scene's order, as point mode does (an illuminance body may depend on it).
//
// A light that takes derivatives gets at_du / at_dv (RangeLightPoint): Ps over the
// shifted cells (dd) or dPs/du, dPs/dv over the cell (ad), and the surface's du, dv.
// A surface that takes divided differences of L or Cl inside illuminance gets
// every light's L and Cl over the shifted cells too (at_du_L, ...: gatherCellLights).
//
// A light shader with several illuminate / solar statements delivers, in point
// mode, the L of the last statement that admits the point; over an area each
// statement of undecided admission blends its L with the L before it, as it
// blends Cl, so L contains that L at every point (docs/sampler.md, "Several
// illuminate / solar statements").
//
// Compiled AA lights use no slots beyond e_u and e_v (slc --aa-slots=none): the
// surface shader gives slots 2..K-1 to values of its own, and a light's outputs
// holding those slots would correlate with them wrongly (DESIGN 11).
//
//===----------------------------------------------------------------------===//

#ifndef SLC_SAMPLER_RANGELIGHT_H
#define SLC_SAMPLER_RANGELIGHT_H

#include "sampler/Scene.h"
#include "sampler/ShaderLoader.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace slc::sampler {

/// A light shader module compiled in a range mode, with its parameters.
class RangeLight {
public:
  /// Checks that \p Module is an IA or AA light shader with a range entry point.
  static llvm::Expected<std::shared_ptr<const RangeLight>>
  create(std::shared_ptr<const ShaderModule> Module, ParamBlock Params);

  const slrt_shader_desc &desc() const { return Module->desc(); }
  std::string name() const { return desc().name; }
  const ParamBlock &params() const { return Params; }
  /// Whether the shader writes L (illuminate / solar): otherwise it is ambient.
  bool directional() const { return (desc().globals_written >> SLRT_G_L) & 1u; }
  /// The arithmetic of the module, spelled as the sampler's policies' Name ("ia",
  /// "aa4", "am4", "aaf", ...).
  std::string arithName() const { return arithNameOf(desc()); }
  /// The same for any descriptor.
  static std::string arithNameOf(const slrt_shader_desc &D);

private:
  RangeLight(std::shared_ptr<const ShaderModule> M, ParamBlock P)
      : Module(std::move(M)), Params(std::move(P)) {}
  std::shared_ptr<const ShaderModule> Module;
  ParamBlock Params;
};

/// The loader options for compiling a light shader in the arithmetic of a surface
/// whose descriptor is \p Surface (mode, AA policy, K; no extra slots), starting
/// from \p Base (include paths, cache, slc binary).
LoaderOptions rangeLightLoaderOptions(const LoaderOptions &Base,
                                      const slrt_shader_desc &Surface);

/// Loads the light shader \p Path as a scene light (Kind::Shader) with the
/// parameter assignments \p Assignments ("name=value"): its point build
/// (PointCompiledLight) when \p RangeSurface is null, else its build in the
/// arithmetic of the range surface whose descriptor that is (RangeLight), and also
/// the point build when \p AlsoPoint. \p Sc must have its surface and eye set.
/// Errors name the light and the arithmetic (slc's diagnostics go to stderr).
llvm::Expected<LightSpec> loadCompiledLight(const std::string &Path,
                                            const std::vector<std::string> &Assignments,
                                            const LoaderOptions &Base, const Scene &Sc,
                                            const slrt_shader_desc *RangeSurface,
                                            bool AlsoPoint = false);

/// Why the scene's lights cannot light a range surface of arithmetic \p ArithName
/// ("" when they can): a compiled light without a range build, or one built in
/// another arithmetic.
std::string rangeLightError(const Scene &Sc, const std::string &ArithName);

/// Most lights of undecided admission per cell (2^this surface evaluations).
constexpr unsigned MaxUndecidedLights = 4;

/// The lights of one cell in range ABI form, in the scene's order (the order of
/// point mode's light list, which an illuminance body may depend on): each present
/// over the whole cell (Maybe false) or of undecided admission (Maybe true).
template <class Types> struct CellLights {
  std::vector<typename Types::Light> Lights;
  std::vector<bool> Maybe;
  /// The cell's colour cannot be bounded (non-point ambient Cl, too many
  /// undecided lights).
  bool Unbounded = false;
  unsigned numMaybe() const { return unsigned(std::count(Maybe.begin(), Maybe.end(), true)); }
};

namespace detail {
template <class A, class Triple> Triple tripleOf(const Vec3T<A> &V) {
  Triple T;
  T.x = V.X;
  T.y = V.Y;
  T.z = V.Z;
  return T;
}
template <class A, class Triple> Triple constantTriple(double X, double Y, double Z) {
  return tripleOf<A, Triple>(Vec3T<A>::constant(X, Y, Z));
}
template <class A, class Triple> bool isSinglePoint(const Triple &T) {
  slrt_interval R[3] = {A::range(T.x), A::range(T.y), A::range(T.z)};
  for (const slrt_interval &I : R)
    if (!(I.lo == I.hi))
      return false;
  return true;
}
inline slrt_interval hullKeepingNaN(slrt_interval A, slrt_interval B) {
  if (std::isnan(A.lo) || std::isnan(A.hi) || std::isnan(B.lo) || std::isnan(B.hi))
    return {std::numeric_limits<double>::quiet_NaN(),
            std::numeric_limits<double>::quiet_NaN()};
  return {std::fmin(A.lo, B.lo), std::fmax(A.hi, B.hi)};
}
} // namespace detail

/// The surface over one cell as light shaders read it (LightPoint's range form):
/// Ps and, for lights that take derivatives, Ps over the shifted cells (dd) or its
/// partial derivatives over the cell (ad).
template <class A> struct RangeLightPoint {
  Vec3T<A> Ps;
  std::optional<Vec3T<A>> PsAtDu, PsAtDv, dPsdu, dPsdv;
  /// The surface's du and dv (the light's globals du, dv).
  double Du = 0, Dv = 0;
};

/// Which derivative inputs the scene's compiled range lights read (descriptor
/// needs_derivs, deriv_mode).
inline void lightDerivNeeds(const Scene &Sc, bool &DD, bool &AD) {
  DD = AD = false;
  for (const LightSpec &L : Sc.Lights)
    if (L.LightKind == LightSpec::Kind::Shader && L.Range && L.Range->desc().needs_derivs) {
      DD |= L.Range->desc().deriv_mode == 0;
      AD |= L.Range->desc().deriv_mode == 1;
    }
}

/// The cell \p C as the scene's lights read it; \p P is the surface's P over it
/// when known (else it is evaluated).
template <class A>
RangeLightPoint<A> rangeLightPointAt(const Scene &Sc, const Cell &C, double Du, double Dv,
                                     const Vec3T<A> *P = nullptr) {
  bool DD, AD;
  lightDerivNeeds(Sc, DD, AD);
  RangeLightPoint<A> R{P ? *P : evaluateSurface<A>(Sc.Surf, C, Du, Dv).P, {}, {}, {}, {},
                       Du, Dv};
  if (DD) {
    R.PsAtDu = evaluateSurface<A>(Sc.Surf, {C.U0, C.V0, C.HU, C.HV, C.OffU + Du, C.OffV},
                                  Du, Dv).P;
    R.PsAtDv = evaluateSurface<A>(Sc.Surf, {C.U0, C.V0, C.HU, C.HV, C.OffU, C.OffV + Dv},
                                  Du, Dv).P;
  }
  if (AD) {
    SurfaceDerivatives<A> SD = evaluateDerivatives<A>(Sc.Surf, C, Du, Dv);
    R.dPsdu = SD.DU.P;
    R.dPsdv = SD.DV.P;
  }
  return R;
}

/// One compiled light over a cell: its ABI light and its admission.
template <class Types> struct RangeLightResult {
  typename Types::Light Light;
  enum { Absent, Sure, Maybe } Admission = Absent;
  bool Unbounded = false; ///< an ambient light whose Cl is not a single point
};

/// Evaluates the compiled light \p Light over the surface cell \p At (range
/// state type State of arithmetic A), as described at the top of this file.
template <class A, class Types>
RangeLightResult<Types> evalRangeLight(const RangeLight &Light, const RangeLightPoint<A> &At,
                                       const Scene &Sc, const std::vector<slrt_space> &Spaces) {
  using Triple = typename Types::Triple;
  typename Types::State St;
  std::memset(&St, 0, sizeof(St));
  Triple Zero = detail::constantTriple<A, Triple>(0, 0, 0);
  St.g.P = St.g.N = St.g.Ng = St.g.I = St.g.dPdu = St.g.dPdv = Zero;
  St.g.Cs = St.g.Os = St.g.Ci = St.g.Oi = St.g.L = St.g.Cl = St.g.Ol = Zero;
  St.g.s = St.g.t = St.g.u = St.g.v = A::constant(0.0);
  St.g.Ps = detail::tripleOf<A, Triple>(At.Ps);
  St.g.E = detail::constantTriple<A, Triple>(Sc.Eye.x, Sc.Eye.y, Sc.Eye.z);
  St.g.alpha = A::constant(1.0);
  St.g.ncomps = 3.0;
  St.g.du = At.Du;
  St.g.dv = At.Dv;
  St.spaces = Spaces.data();
  St.num_spaces = int(Spaces.size());
  St.near_clip = 0.1;
  St.far_clip = 1000.0;
  St.light_admit = A::constant(0.0);
  // A light that takes derivatives: at_du / at_dv hold Ps over the shifted cells
  // (dd; the other globals as in the main state) or the partial derivatives of Ps
  // over the cell (ad; the other globals constant: 0).
  typename Types::Globals AtDu, AtDv;
  const slrt_shader_desc &D = Light.desc();
  if (D.needs_derivs) {
    bool AD = D.deriv_mode == 1;
    const std::optional<Vec3T<A>> &U = AD ? At.dPsdu : At.PsAtDu;
    const std::optional<Vec3T<A>> &V = AD ? At.dPsdv : At.PsAtDv;
    AtDu = AtDv = St.g;
    if (AD) {
      AtDu.E = AtDv.E = Zero;
      AtDu.alpha = AtDv.alpha = A::constant(0.0);
    }
    // rangeLightPointAt computes them for every light of the scene that asks.
    assert(U && V && "the light's derivative inputs were not computed");
    AtDu.Ps = detail::tripleOf<A, Triple>(*U);
    AtDv.Ps = detail::tripleOf<A, Triple>(*V);
    St.at_du = &AtDu;
    St.at_dv = &AtDv;
  }
  const ParamBlock &P = Light.params();
  thread_local std::vector<std::max_align_t> Block;
  D.eval_range(&St, P.copyTo(Block));
  RangeLightResult<Types> R;
  typename Types::Light &L = R.Light;
  std::memset(&L, 0, sizeof(L));
  L.Cl = St.g.Cl;
  L.category = nullptr;
  L.at_du_L = L.at_du_Cl = L.at_dv_L = L.at_dv_Cl = Zero;
  if (!Light.directional()) {
    L.L = Zero;
    L.isAmbient = 1;
    R.Unbounded = !detail::isSinglePoint<A>(L.Cl);
    R.Admission = RangeLightResult<Types>::Sure;
    return R;
  }
  // Inside the light shader L points from the light to the surface.
  L.L.x = A::neg(St.g.L.x);
  L.L.y = A::neg(St.g.L.y);
  L.L.z = A::neg(St.g.L.z);
  L.isAmbient = 0;
  slrt_interval W = A::range(St.light_admit);
  if (W.hi < 0.5)
    R.Admission = RangeLightResult<Types>::Absent; // reaches no point of the cell
  else if (W.lo > 0.5)
    R.Admission = RangeLightResult<Types>::Sure;
  else
    R.Admission = RangeLightResult<Types>::Maybe;
  return R;
}

/// The scene's lights over the cell \p C (the surface's P over it: \p P) in
/// arithmetic A: the built-in ones by evaluateBuiltinLight, the compiled ones by
/// evalRangeLight. With \p X (lightExtrasOf the surface) every light also carries
/// in at_du_L, at_du_Cl, at_dv_L, at_dv_Cl (slrt/abi.h):
///   Shifted: its L and Cl over the shifted cells (C.U0 + Du, C.V0) and
///     (C.U0, C.V0 + Dv), on the same noise symbols. Over a shifted cell a compiled
///     light's L contains 0 where it does not reach a point (the host's initial
///     L, blended: docs/sampler.md), as the point build's neighbour value is;
///   Derivatives: the partial derivatives of L and Cl over the cell, a built-in
///     light's from dP/du, dP/dv (builtinLightDerivative), a compiled light's the
///     whole real line (the host has no derivative of its outputs).
template <class A, class Types>
CellLights<Types> gatherCellLights(const Scene &Sc, const Cell &C, double Du, double Dv,
                                   const Vec3T<A> &P, const std::vector<slrt_space> &Spaces,
                                   LightExtras X = LightExtras::None) {
  using Triple = typename Types::Triple;
  CellLights<Types> Out;
  bool Shifted = X == LightExtras::Shifted, Derivs = X == LightExtras::Derivatives;
  std::optional<SurfaceDerivatives<A>> SD;
  if (Derivs)
    SD = evaluateDerivatives<A>(Sc.Surf, C, Du, Dv);
  auto Entire = [] {
    double Inf = std::numeric_limits<double>::infinity();
    Vec3T<A> E;
    E.X = E.Y = E.Z = A::fromInterval({-Inf, Inf});
    return detail::tripleOf<A, Triple>(E);
  };
  RangeLightPoint<A> Main = rangeLightPointAt<A>(Sc, C, Du, Dv, &P);
  std::optional<RangeLightPoint<A>> AtU, AtV;
  if (Shifted) {
    AtU = rangeLightPointAt<A>(Sc, {C.U0, C.V0, C.HU, C.HV, C.OffU + Du, C.OffV}, Du, Dv);
    AtV = rangeLightPointAt<A>(Sc, {C.U0, C.V0, C.HU, C.HV, C.OffU, C.OffV + Dv}, Du, Dv);
  }
  auto Builtin = [&](const LightSpec &L, const Vec3T<A> &Ps) {
    LightSampleT<A> LS = evaluateBuiltinLight<A>(L, Ps);
    typename Types::Light B;
    std::memset(&B, 0, sizeof(B));
    B.L = detail::tripleOf<A, Triple>(LS.L);
    B.Cl = detail::tripleOf<A, Triple>(LS.Cl);
    B.isAmbient = LS.IsAmbient;
    B.category = nullptr;
    return B;
  };
  for (const LightSpec &L : Sc.Lights) {
    typename Types::Light Light, LU, LV;
    bool Maybe = false;
    if (L.LightKind == LightSpec::Kind::Shader) {
      if (!L.Range) { // refused by rangeLightError before any cell is evaluated
        Out.Unbounded = true;
        continue;
      }
      RangeLightResult<Types> R = evalRangeLight<A, Types>(*L.Range, Main, Sc, Spaces);
      Out.Unbounded |= R.Unbounded;
      if (R.Admission == RangeLightResult<Types>::Absent)
        continue;
      Maybe = R.Admission == RangeLightResult<Types>::Maybe;
      Light = R.Light;
      if (Shifted) {
        LU = evalRangeLight<A, Types>(*L.Range, *AtU, Sc, Spaces).Light;
        LV = evalRangeLight<A, Types>(*L.Range, *AtV, Sc, Spaces).Light;
      } else if (Derivs) {
        LU.L = LU.Cl = LV.L = LV.Cl = Entire();
      }
    } else {
      Light = Builtin(L, Main.Ps);
      if (Shifted) {
        LU = Builtin(L, AtU->Ps);
        LV = Builtin(L, AtV->Ps);
      } else if (Derivs) {
        Vec3T<A> dL, dCl;
        builtinLightDerivative<A>(L, P, SD->DU.P, dL, dCl);
        LU.L = detail::tripleOf<A, Triple>(dL);
        LU.Cl = detail::tripleOf<A, Triple>(dCl);
        builtinLightDerivative<A>(L, P, SD->DV.P, dL, dCl);
        LV.L = detail::tripleOf<A, Triple>(dL);
        LV.Cl = detail::tripleOf<A, Triple>(dCl);
      }
    }
    if (Shifted || Derivs) {
      Light.at_du_L = LU.L;
      Light.at_du_Cl = LU.Cl;
      Light.at_dv_L = LV.L;
      Light.at_dv_Cl = LV.Cl;
    }
    Out.Lights.push_back(Light);
    Out.Maybe.push_back(Maybe);
  }
  if (Out.numMaybe() > MaxUndecidedLights)
    Out.Unbounded = true;
  return Out;
}

/// Runs the surface entry \p Eval on the state \p Base (globals, spaces, clipping
/// planes filled; lights are set here) once per subset of the undecided lights, on
/// a private copy of \p Params each time, and returns the joined Ci and Oi ranges
/// (Outputs: a struct with std::array<slrt_interval, 3> Ci, Oi). The cell's
/// loop-cap count is the largest of the evaluations' (it counts areas).
template <class A, class Types, class Outputs>
Outputs evalOverLights(const typename Types::State &Base, const CellLights<Types> &L,
                       void (*Eval)(void *, void *), const ParamBlock &Params,
                       unsigned long &LoopCapHits) {
  Outputs R;
  if (L.Unbounded) {
    double Inf = std::numeric_limits<double>::infinity();
    for (int I = 0; I < 3; ++I)
      R.Ci[I] = R.Oi[I] = {-Inf, Inf};
    return R;
  }
  thread_local std::vector<std::max_align_t> Block;
  std::vector<typename Types::Light> Lights;
  unsigned Subsets = 1u << L.numMaybe();
  for (unsigned Mask = 0; Mask < Subsets; ++Mask) {
    // The sure lights and the undecided ones of this subset, in the scene's order.
    Lights.clear();
    for (size_t I = 0, M = 0; I < L.Lights.size(); ++I)
      if (!L.Maybe[I] || (Mask & (1u << M++)))
        Lights.push_back(L.Lights[I]);
    typename Types::State St = Base;
    St.lights = Lights.data();
    St.num_lights = int(Lights.size());
    Eval(&St, Params.copyTo(Block));
    LoopCapHits = std::max<unsigned long>(LoopCapHits, St.loop_cap_hits);
    for (int I = 0; I < 3; ++I) {
      slrt_interval Ci = A::range(I == 0 ? St.g.Ci.x : I == 1 ? St.g.Ci.y : St.g.Ci.z);
      slrt_interval Oi = A::range(I == 0 ? St.g.Oi.x : I == 1 ? St.g.Oi.y : St.g.Oi.z);
      R.Ci[I] = Mask ? detail::hullKeepingNaN(R.Ci[I], Ci) : Ci;
      R.Oi[I] = Mask ? detail::hullKeepingNaN(R.Oi[I], Oi) : Oi;
    }
  }
  return R;
}

} // namespace slc::sampler

#endif // SLC_SAMPLER_RANGELIGHT_H
