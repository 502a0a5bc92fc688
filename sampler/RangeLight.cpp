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
    auto B = loadShaderBuild(Path, Assignments, PO, SLRT_LIGHT, "light");
    if (!B)
      return B.takeError();
    L.Shader = std::make_shared<PointCompiledLight>(B->Module, std::move(B->Params), Sc);
  }
  if (RangeSurface) {
    std::string Arith = RangeLight::arithNameOf(*RangeSurface);
    auto Fail = [&](llvm::Error E) {
      return error("light shader '" + Path + "' cannot be used in " + Arith +
                   " (the surface's arithmetic): " + llvm::toString(std::move(E)));
    };
    auto B = loadShaderBuild(Path, Assignments, rangeLightLoaderOptions(Base, *RangeSurface),
                             SLRT_LIGHT, "light");
    if (!B)
      return Fail(B.takeError());
    auto R = RangeLight::create(B->Module, std::move(B->Params));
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
