//===- sampler/RangeLight.cpp - range light modules, arithmetic checks ----===//
//
// See RangeLight.h.
//
//===----------------------------------------------------------------------===//

#include "sampler/RangeLight.h"

#include "sampler/CompiledShader.h"

namespace slc::sampler {

static llvm::Error error(const llvm::Twine &Msg) {
  return llvm::createStringError(llvm::inconvertibleErrorCode(), Msg);
}

std::string RangeLight::arithNameOf(const slrt_shader_desc &D) {
  if (D.mode == SLRT_MODE_POINT)
    return "point";
  if (D.mode == SLRT_MODE_IA)
    return "ia";
  if (D.aa_symbols == 0)
    return "aaf";
  return std::string(D.aa_mixed ? "am" : "aa") + std::to_string(D.aa_symbols);
}

llvm::Expected<std::shared_ptr<const RangeLight>>
RangeLight::create(std::shared_ptr<const ShaderModule> Module, ParamBlock Params) {
  const slrt_shader_desc &D = Module->desc();
  std::string Name = D.name;
  if (D.kind != SLRT_LIGHT)
    return error("'" + Name + "' is not a light shader");
  if (D.mode != SLRT_MODE_IA && D.mode != SLRT_MODE_AA)
    return error("light shader '" + Name + "' is not an IA or AA build");
  if (!D.eval_range)
    return error("light shader '" + Name + "' (" + Module->objectPath() +
                 ") has no range entry point (eval_range)");
  return std::shared_ptr<const RangeLight>(
      new RangeLight(std::move(Module), std::move(Params)));
}

LoaderOptions rangeLightLoaderOptions(const LoaderOptions &Base,
                                      const slrt_shader_desc &Surface) {
  LoaderOptions L = Base;
  L.Mode = Surface.mode == SLRT_MODE_IA ? "ia" : "aa";
  if (Surface.mode == SLRT_MODE_AA) {
    L.AAPolicy = Surface.aa_symbols == 0 ? "full" : Surface.aa_mixed ? "mixed" : "bounded";
    L.AASymbols = Surface.aa_symbols;
    L.AASlots = "none";
  }
  return L;
}

/// Loads one build of a light shader with its parameters.
static llvm::Expected<std::pair<std::shared_ptr<const ShaderModule>, ParamBlock>>
loadLightBuild(const std::string &Path, const std::vector<std::string> &Assignments,
               const LoaderOptions &Opts) {
  auto M = ShaderModule::load(Path, Opts);
  if (!M)
    return M.takeError();
  if ((*M)->desc().kind != SLRT_LIGHT)
    return error("'" + Path + "' is not a light shader");
  ParamBlock P = (*M)->defaultParams();
  for (const std::string &A : Assignments)
    if (llvm::Error E = (*M)->setParamAssignment(P, A))
      return std::move(E);
  std::shared_ptr<const ShaderModule> Shared(std::move(*M));
  return std::make_pair(std::move(Shared), std::move(P));
}

llvm::Expected<LightSpec> loadCompiledLight(const std::string &Path,
                                            const std::vector<std::string> &Assignments,
                                            const LoaderOptions &Base, const Scene &Sc,
                                            const slrt_shader_desc *RangeSurface,
                                            bool AlsoPoint) {
  LightSpec L;
  L.LightKind = LightSpec::Kind::Shader;
  if (!RangeSurface || AlsoPoint) {
    LoaderOptions PO = Base;
    PO.Mode = "point";
    auto B = loadLightBuild(Path, Assignments, PO);
    if (!B)
      return B.takeError();
    L.Shader = std::make_shared<PointCompiledLight>(B->first, std::move(B->second), Sc);
  }
  if (RangeSurface) {
    std::string Arith = RangeLight::arithNameOf(*RangeSurface);
    auto Fail = [&](llvm::Error E) {
      return error("light shader '" + Path + "' cannot be used in " + Arith +
                   " (the surface's arithmetic): " + llvm::toString(std::move(E)));
    };
    auto B = loadLightBuild(Path, Assignments, rangeLightLoaderOptions(Base, *RangeSurface));
    if (!B)
      return Fail(B.takeError());
    auto R = RangeLight::create(B->first, std::move(B->second));
    if (!R)
      return Fail(R.takeError());
    if ((*R)->arithName() != Arith)
      return Fail(error("its build is " + (*R)->arithName()));
    L.Range = std::move(*R);
  }
  return L;
}

std::string rangeLightError(const Scene &Sc, const std::string &ArithName) {
  for (const LightSpec &L : Sc.Lights) {
    if (L.LightKind != LightSpec::Kind::Shader)
      continue;
    std::string Name = L.Shader ? L.Shader->name() : "";
    if (!L.Range)
      return "compiled light shader '" + Name + "' has no " + ArithName +
             " build (load it with rangeLightLoaderOptions)";
    if (L.Range->arithName() != ArithName)
      return "compiled light shader '" + L.Range->name() + "' is built in " +
             L.Range->arithName() + ", but the surface shader is " + ArithName +
             ": a light must use the surface's arithmetic";
  }
  return "";
}

} // namespace slc::sampler
