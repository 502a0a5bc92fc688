//===- sampler/Displacement.cpp - loading and checking displacement shaders -===//
//
// See Displacement.h.
//
//===----------------------------------------------------------------------===//

#include "sampler/Displacement.h"

#include "sampler/CompiledShader.h"
#include "sampler/RangeLight.h"
#include "sampler/Scene.h"

#include <cstring>

namespace slc::sampler {

static llvm::Error error(const llvm::Twine &Msg) {
  return llvm::createStringError(llvm::inconvertibleErrorCode(), Msg);
}

llvm::Expected<DisplacementMode> parseDisplacementMode(llvm::StringRef Text) {
  if (Text == "geometry")
    return DisplacementMode::Geometry;
  if (Text == "bump")
    return DisplacementMode::Bump;
  return error("unknown displacement mode '" + Text + "' (geometry or bump)");
}

static constexpr unsigned long bit(slrt_global_id G) { return 1ul << G; }

unsigned long Displacement::changedGlobals(const slrt_shader_desc &Build) const {
  unsigned long W = Build.globals_written;
  unsigned long R = W & bit(SLRT_G_N);
  if (Mode == DisplacementMode::Geometry && (W & bit(SLRT_G_P)))
    R |= bit(SLRT_G_P) | bit(SLRT_G_I) | bit(SLRT_G_Ps);
  return R;
}

bool readsShiftedDisplaced(const Displacement &Disp, const DisplacementBuild &Build,
                           const slrt_shader_desc &Surface) {
  return Surface.needs_derivs && (Surface.globals_shifted & Disp.changedGlobals(Build.desc()));
}

/// One build of the displacement shader with its parameters.
static llvm::Expected<DisplacementBuild>
loadBuild(const std::string &Path, const std::vector<std::string> &Assignments,
          const LoaderOptions &Opts) {
  auto B = loadShaderBuild(Path, Assignments, Opts, SLRT_DISPLACEMENT, "displacement");
  if (!B)
    return B.takeError();
  if (B->desc().mode != SLRT_MODE_POINT && !B->desc().eval_range)
    return error("displacement shader '" + Path + "' (" + B->Module->objectPath() +
                 ") has no range entry point (eval_range)");
  return std::move(*B);
}

llvm::Expected<std::shared_ptr<const Displacement>>
loadDisplacement(const std::string &Path, const std::vector<std::string> &Assignments,
                 DisplacementMode Mode, const LoaderOptions &Base,
                 const slrt_shader_desc *RangeSurface, bool AlsoPoint) {
  auto D = std::make_shared<Displacement>();
  D->Mode = Mode;
  if (!RangeSurface || AlsoPoint) {
    LoaderOptions PO = Base;
    PO.Mode = "point";
    auto B = loadBuild(Path, Assignments, PO);
    if (!B)
      return B.takeError();
    D->Point = std::move(*B);
  }
  if (RangeSurface) {
    std::string Arith = RangeLight::arithNameOf(*RangeSurface);
    // The surface's mode, policy and K; the displacement keeps its own slots
    // (its outputs are condensed to e_u, e_v: keepInputSymbols).
    LoaderOptions RO = rangeLightLoaderOptions(Base, *RangeSurface);
    RO.AASlots = Base.AASlots;
    auto B = loadBuild(Path, Assignments, RO);
    if (!B)
      return error("displacement shader '" + Path + "' cannot be used in " + Arith +
                   " (the surface's arithmetic): " + llvm::toString(B.takeError()));
    std::string Got = RangeLight::arithNameOf(B->desc());
    if (Got != Arith)
      return error("displacement shader '" + Path + "' is built in " + Got +
                   ", but the surface shader is " + Arith);
    D->Range = std::move(*B);
  }
  return std::shared_ptr<const Displacement>(std::move(D));
}

std::string displacementError(const Scene &Sc, const slrt_shader_desc &Surface) {
  if (!Sc.Displace)
    return "";
  const Displacement &Disp = *Sc.Displace;
  bool Point = Surface.mode == SLRT_MODE_POINT;
  const std::optional<DisplacementBuild> &B = Point ? Disp.Point : Disp.Range;
  std::string Arith = RangeLight::arithNameOf(Surface);
  if (!B)
    return "the displacement shader has no " + Arith + " build";
  std::string Name = B->desc().name;
  if (!Point && RangeLight::arithNameOf(B->desc()) != Arith)
    return "displacement shader '" + Name + "' is built in " +
           RangeLight::arithNameOf(B->desc()) + ", but the surface shader is " + Arith;
  if (readsShiftedDisplaced(Disp, *B, Surface) && Surface.deriv_mode == 1)
    return "surface shader '" + std::string(Surface.name) +
           "' takes derivatives of globals that displacement shader '" + Name +
           "' changes; under -deriv=ad that needs the displacement's derivatives, "
           "which compiled shaders do not provide: use -deriv=dd";
  if (Disp.changedGlobals(B->desc()) & bit(SLRT_G_P)) {
    bool LightDerivs = lightExtrasOf(Surface) != LightExtras::None;
    for (const LightSpec &L : Sc.Lights)
      if (L.LightKind == LightSpec::Kind::Shader)
        LightDerivs |= Point ? (L.Shader && L.Shader->derivMode() >= 0)
                             : (L.Range && L.Range->desc().needs_derivs);
    if (LightDerivs)
      return "displacement shader '" + Name +
             "' moves P, and the lights or the surface's illuminance take "
             "derivatives at the surface point, which the host evaluates on the "
             "undisplaced surface: use --displacement-mode=bump";
  }
  return "";
}

void *displacementParamsCopy(const ParamBlock &Params) {
  thread_local std::vector<std::max_align_t> Buffer;
  return Params.copyTo(Buffer);
}

} // namespace slc::sampler
