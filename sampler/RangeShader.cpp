//===- sampler/RangeShader.cpp - choosing the range arithmetic -------------===//
//
// makeRangeShader picks RangeCompiledShader<A> from a module's descriptor (mode,
// eval_range, aa_symbols); see RangeShader.h.
//
//===----------------------------------------------------------------------===//

#include "sampler/RangeShader.h"

namespace slc::sampler {

ColourRange RangeAreaShader::shadeCell(const Cell &C, double Du, double Dv,
                                       SampleContext &Ctx) const {
  RangeOutputs O = evalCell(C, Du, Dv, Ctx);
  ColourRange R;
  for (int I = 0; I < 3; ++I) {
    R.Lo[I] = O.Ci[I].lo;
    R.Hi[I] = O.Ci[I].hi;
  }
  return R;
}

std::string rangeSupportError(const Scene &Sc) {
  for (const LightSpec &L : Sc.Lights)
    if (L.LightKind == LightSpec::Kind::Shader && !L.Range)
      return "compiled light shader '" + (L.Shader ? L.Shader->name() : std::string()) +
             "' has no IA or AA build (sampler/RangeLight.h)";
  return "";
}

static llvm::Error error(const llvm::Twine &Msg) {
  return llvm::createStringError(llvm::inconvertibleErrorCode(), Msg);
}

llvm::Expected<std::unique_ptr<RangeAreaShader>>
makeRangeShader(const ShaderModule &Module, const ParamBlock &Params, const Scene &Sc) {
  const slrt_shader_desc &D = Module.desc();
  if (D.mode != SLRT_MODE_IA && D.mode != SLRT_MODE_AA)
    return error(std::string("'") + D.name + "' is not an IA or AA shader");
  std::string Why = rangeLightError(Sc, RangeLight::arithNameOf(D));
  if (!Why.empty())
    return error(Why);
  if (!D.eval_range)
    return error("'" + Module.objectPath() + "' has no range entry point (eval_range)");
  Why = displacementError(Sc, D);
  if (!Why.empty())
    return error(Why);
  RangeEvalFn E = D.eval_range;
  if (D.mode == SLRT_MODE_IA)
    return std::make_unique<RangeCompiledShader<IntervalArith>>(Module, Params, Sc, E);
  if (D.aa_mixed) {
    switch (D.aa_symbols) {
    case 2:
      return std::make_unique<RangeCompiledShader<MixedArith2>>(Module, Params, Sc, E);
    case 4:
      return std::make_unique<RangeCompiledShader<MixedArith4>>(Module, Params, Sc, E);
    case 8:
      return std::make_unique<RangeCompiledShader<MixedArith8>>(Module, Params, Sc, E);
    default:
      return error(std::string("'") + D.name +
                   "' asks for an unknown mixed affine type (aa_symbols = " +
                   std::to_string(D.aa_symbols) + ")");
    }
  }
  switch (D.aa_symbols) {
  case 2:
    return std::make_unique<RangeCompiledShader<AffineArith2>>(Module, Params, Sc, E);
  case 4:
    return std::make_unique<RangeCompiledShader<AffineArith4>>(Module, Params, Sc, E);
  case 8:
    return std::make_unique<RangeCompiledShader<AffineArith8>>(Module, Params, Sc, E);
  case 0:
    return std::make_unique<RangeCompiledShader<AffineArithFull>>(Module, Params, Sc, E);
  default:
    return error(std::string("'") + D.name +
                 "' asks for an unknown affine type (aa_symbols = " +
                 std::to_string(D.aa_symbols) + ")");
  }
}

} // namespace slc::sampler
