//===- codegen/PointMode.cpp - The point-mode descriptor and its tables ----===//
//
// Point mode evaluates a shader at one shading point in IEEE double, calling the
// reference runtime (slrt/point.h, point_color.h, point_matrix.h, noise.h,
// spline.h, shading.h, abi.h). Each row below maps an op shape or a mangled
// builtin to a C expression template (syntax in ModeDescriptor.h). Builtins that
// C99 <math.h> already implements with RSL semantics map to it directly.
//
//===----------------------------------------------------------------------===//

#include "codegen/ModeDescriptor.h"

namespace slc {
namespace codegen {

namespace {

struct Row {
  const char *Key, *Template;
};

// Arithmetic, comparisons, weights: "mnemonic.shapes".
const Row PointOps[] = {
    {"add.ff", "($0 + $1)"},
    {"add.tt", "@v3_add($0, $1)"},
    {"add.ft", "@v3_add(@v3_splat($0), $1)"},
    {"add.tf", "@v3_add($0, @v3_splat($1))"},
    {"sub.ff", "($0 - $1)"},
    {"sub.tt", "@v3_sub($0, $1)"},
    {"sub.ft", "@v3_sub(@v3_splat($0), $1)"},
    {"sub.tf", "@v3_sub($0, @v3_splat($1))"},
    {"mul.ff", "($0 * $1)"},
    {"mul.tt", "@v3_mul($0, $1)"},
    {"mul.ft", "@v3_scale($1, $0)"},
    {"mul.tf", "@v3_scale($0, $1)"},
    {"mul.mm", "@m_mul($0, $1)"},
    {"mul.fm", "@m_mul(@m_diag($0), $1)"},
    {"mul.mf", "@m_mul($0, @m_diag($1))"},
    {"div.ff", "($0 / $1)"},
    {"div.tt", "@v3_div($0, $1)"},
    {"div.ft", "@v3_div(@v3_splat($0), $1)"},
    {"div.tf", "@v3_div($0, @v3_splat($1))"},
    {"div.mm", "@m_div($0, $1)"},
    {"div.mf", "@m_div($0, @m_diag($1))"},
    {"div.fm", "@m_div(@m_diag($0), $1)"},
    {"mod.ff", "@mod($0, $1)"},
    {"mod.tt", "@v3(@mod($0.x, $1.x), @mod($0.y, $1.y), @mod($0.z, $1.z))"},
    {"mod.tf", "@v3(@mod($0.x, $1), @mod($0.y, $1), @mod($0.z, $1))"},
    {"neg.f", "(-$0)"},
    {"neg.t", "@v3_neg($0)"},
    {"neg.m", "@m_mul(@m_diag(-1.0), $0)"},
    {"dot.tt", "@dot($0, $1)"},
    {"cross.tt", "@cross($0, $1)"},
    {"cmp.lt.ff", "($0 < $1)"},
    {"cmp.le.ff", "($0 <= $1)"},
    {"cmp.gt.ff", "($0 > $1)"},
    {"cmp.ge.ff", "($0 >= $1)"},
    {"cmp.eq.ff", "($0 == $1)"},
    {"cmp.ne.ff", "($0 != $1)"},
    {"cmp.eq.tt", "($0.x == $1.x && $0.y == $1.y && $0.z == $1.z)"},
    {"cmp.ne.tt", "!($0.x == $1.x && $0.y == $1.y && $0.z == $1.z)"},
    {"cmp.eq.ft", "($0 == $1.x && $0 == $1.y && $0 == $1.z)"},
    {"cmp.ne.ft", "!($0 == $1.x && $0 == $1.y && $0 == $1.z)"},
    {"cmp.eq.tf", "($0.x == $1 && $0.y == $1 && $0.z == $1)"},
    {"cmp.ne.tf", "!($0.x == $1 && $0.y == $1 && $0.z == $1)"},
    {"cmp.eq.ss", "@str_eq($0, $1)"},
    {"cmp.ne.ss", "(!@str_eq($0, $1))"},
    {"bool.and.bb", "($0 && $1)"},
    {"bool.or.bb", "($0 || $1)"},
    {"bool.not.b", "(!$0)"},
    {"weight.lt.ff", "($0 < $1 ? 1.0 : 0.0)"},
    {"weight.le.ff", "($0 <= $1 ? 1.0 : 0.0)"},
    {"weight.gt.ff", "($0 > $1 ? 1.0 : 0.0)"},
    {"weight.ge.ff", "($0 >= $1 ? 1.0 : 0.0)"},
    {"weight.eq.ff", "($0 == $1 ? 1.0 : 0.0)"},
    {"weight.ne.ff", "($0 != $1 ? 1.0 : 0.0)"},
    {"weight.and.ff", "($0 * $1)"},
    {"weight.or.ff", "($0 + $1 - $0 * $1)"},
    {"weight.not.f", "(1.0 - $0)"},
    {"blend.fff", "($0 >= 1 ? $1 : $0 <= 0 ? $2 : $0 * $1 + (1 - $0) * $2)"},
    {"blend.ftt",
     "($0 >= 1 ? $1 : $0 <= 0 ? $2 : @v3_add(@v3_scale($1, $0), @v3_scale($2, 1 - $0)))"},
};

// Builtins by mangled name (frontend/Lowering.h).
const Row PointBuiltins[] = {
    // Math.
    {"radians.ff", "@radians($0)"},
    {"degrees.ff", "@degrees($0)"},
    {"sin.ff", "sin($0)"},
    {"asin.ff", "asin($0)"},
    {"cos.ff", "cos($0)"},
    {"acos.ff", "acos($0)"},
    {"tan.ff", "tan($0)"},
    {"atan.ff", "atan($0)"},
    {"atan.fff", "atan2($0, $1)"},
    {"pow.fff", "pow($0, $1)"},
    {"exp.ff", "exp($0)"},
    {"sqrt.ff", "sqrt($0)"},
    {"inversesqrt.ff", "@inversesqrt($0)"},
    {"log.ff", "log($0)"},
    {"log.fff", "@log_base($0, $1)"},
    {"mod.fff", "@mod($0, $1)"},
    {"abs.ff", "fabs($0)"},
    {"sign.ff", "@sign($0)"},
    {"floor.ff", "floor($0)"},
    {"ceil.ff", "ceil($0)"},
    {"round.ff", "@round($0)"},
    {"min.fff_", "fmin($0, $1)"},
    {"max.fff_", "fmax($0, $1)"},
    {"min.ccc_", "@v3_min($0, $1)"},
    {"min.ppp_", "@v3_min($0, $1)"},
    {"min.vvv_", "@v3_min($0, $1)"},
    {"min.nnn_", "@v3_min($0, $1)"},
    {"max.ccc_", "@v3_max($0, $1)"},
    {"max.ppp_", "@v3_max($0, $1)"},
    {"max.vvv_", "@v3_max($0, $1)"},
    {"max.nnn_", "@v3_max($0, $1)"},
    {"clamp.ffff", "@clamp($0, $1, $2)"},
    {"clamp.cccc", "@v3_clamp($0, $1, $2)"},
    {"clamp.pppp", "@v3_clamp($0, $1, $2)"},
    {"clamp.vvvv", "@v3_clamp($0, $1, $2)"},
    {"clamp.nnnn", "@v3_clamp($0, $1, $2)"},
    {"mix.ffff", "@mix($0, $1, $2)"},
    {"mix.cccf", "@v3_mix($0, $1, $2)"},
    {"mix.pppf", "@v3_mix($0, $1, $2)"},
    {"mix.vvvf", "@v3_mix($0, $1, $2)"},
    {"mix.nnnf", "@v3_mix($0, $1, $2)"},
    {"step.fff", "@step($0, $1)"},
    {"smoothstep.ffff", "@smoothstep($0, $1, $2)"},
    {"filterstep.ffff_", "@filterstep_range($0, $1, $2)"},
    // Splines: variadic and array forms.
    {"spline.ffffff_", "@spline_fv(SLRT_SPLINE_CATMULL_ROM, $0, $#1, $@1)"},
    {"spline.fsfffff_",
     "@spline_fv((slrt_spline_basis)@spline_basis_from_name($0), $1, $#2, $@2)"},
    {"spline.cfcccc_", "@spline_v3v(SLRT_SPLINE_CATMULL_ROM, $0, $#1, $@1)"},
    {"spline.csfcccc_",
     "@spline_v3v((slrt_spline_basis)@spline_basis_from_name($0), $1, $#2, $@2)"},
    {"spline.pfpppp_", "@spline_v3v(SLRT_SPLINE_CATMULL_ROM, $0, $#1, $@1)"},
    {"spline.psfpppp_",
     "@spline_v3v((slrt_spline_basis)@spline_basis_from_name($0), $1, $#2, $@2)"},
    {"spline.vfvvvv_", "@spline_v3v(SLRT_SPLINE_CATMULL_ROM, $0, $#1, $@1)"},
    {"spline.vsfvvvv_",
     "@spline_v3v((slrt_spline_basis)@spline_basis_from_name($0), $1, $#2, $@2)"},
    {"spline.ffF", "@spline_f(SLRT_SPLINE_CATMULL_ROM, $0, $len1, $1.a)"},
    {"spline.fsfF",
     "@spline_f((slrt_spline_basis)@spline_basis_from_name($0), $1, $len2, $2.a)"},
    {"spline.cfC", "@spline_v3(SLRT_SPLINE_CATMULL_ROM, $0, $len1, $1.a)"},
    {"spline.csfC",
     "@spline_v3((slrt_spline_basis)@spline_basis_from_name($0), $1, $len2, $2.a)"},
    {"spline.pfP", "@spline_v3(SLRT_SPLINE_CATMULL_ROM, $0, $len1, $1.a)"},
    {"spline.psfP",
     "@spline_v3((slrt_spline_basis)@spline_basis_from_name($0), $1, $len2, $2.a)"},
    {"spline.vfV", "@spline_v3(SLRT_SPLINE_CATMULL_ROM, $0, $len1, $1.a)"},
    {"spline.vsfV",
     "@spline_v3((slrt_spline_basis)@spline_basis_from_name($0), $1, $len2, $2.a)"},
    // Noise.
    {"noise.ff", "@noise1($0)"},
    {"noise.fff", "@noise2($0, $1)"},
    {"noise.fp", "@noise3($0)"},
    // --deriv=ad's noise rule (passes/DerivativeExpansionAD.cpp), not user builtins
    {"noisegrad.ff", "@noise1_grad($0)"},
    {"noisegrad.vp", "@noise3_grad($0)"},
    {"noise.fpf", "@noise4($0, $1)"},
    {"pnoise.fff", "@pnoise1($0, $1)"},
    {"pnoise.fffff", "@pnoise2($0, $1, $2, $3)"},
    {"pnoise.fpp", "@pnoise3($0, $1)"},
    {"pnoise.fpfpf", "@pnoise4($0, $1, $2, $3)"},
    {"cellnoise.ff", "@cellnoise1($0)"},
    {"cellnoise.fff", "@cellnoise2($0, $1)"},
    {"cellnoise.fp", "@cellnoise3($0)"},
    {"cellnoise.fpf", "@cellnoise4($0, $1)"},
    // Geometry.
    {"length.fp", "@length($0)"},
    {"length.fv", "@length($0)"},
    {"length.fn", "@length($0)"},
    {"normalize.vv", "@normalize($0)"},
    {"normalize.nn", "@normalize($0)"},
    {"normalize.vp", "@normalize($0)"},
    {"distance.fpp", "@distance($0, $1)"},
    {"ptlined.fppp", "@ptlined($0, $1, $2)"},
    {"rotate.ppfpp", "@rotate($0, $1, $2, $3)"},
    {"rotate.vvfpp", "@rotate($0, $1, $2, $3)"},
    {"rotate.nnfpp", "@rotate($0, $1, $2, $3)"},
    {"faceforward.nnv", "@faceforward($0, $1, $st->g.Ng)"},
    {"faceforward.vvv", "@faceforward($0, $1, $st->g.Ng)"},
    {"faceforward.nnvn", "@faceforward($0, $1, $2)"},
    {"faceforward.vvvv", "@faceforward($0, $1, $2)"},
    {"faceforward.vvvn", "@faceforward($0, $1, $2)"},
    {"reflect.vvn", "@reflect($0, $1)"},
    {"reflect.vvv", "@reflect($0, $1)"},
    {"refract.vvnf", "@refract($0, $1, $2)"},
    {"refract.vvvf", "@refract($0, $1, $2)"},
    {"depth.fp", "@depth($st, $0)"},
    // Matrices.
    {"determinant.fm", "@m_determinant($0)"},
    {"translate.mmv", "@m_translate($0, $1)"},
    {"rotate.mmfv", "@m_rotate($0, $1, $2)"},
    {"scale.mmp", "@m_scale($0, $1)"},
    {"scale.mmv", "@m_scale($0, $1)"},
    // Shading and lighting.
    {"ambient.c", "@ambient(&$st->lights)"},
    {"diffuse.cn", "@diffuse(&$st->lights, $0)"},
    {"specular.cnvf", "@specular(&$st->lights, $0, $1, $2)"},
    {"specularbrdf.cvnvf", "@v3_splat(@specularbrdf($0, $1, $2, $3))"},
    {"phong.cnvf", "@phong(&$st->lights, $0, $1, $2)"},
    // Output arguments: `$rK` is result K (after the return value, if any).
    {"fresnel.xvnfofof", "@fresnel($0, $1, $2, &$r0, &$r1, NULL, NULL)"},
    {"fresnel.xvvfofof", "@fresnel($0, $1, $2, &$r0, &$r1, NULL, NULL)"},
    {"fresnel.xvnfofofovov", "@fresnel($0, $1, $2, &$r0, &$r1, &$r2, &$r3)"},
    {"fresnel.xvvfofofovov", "@fresnel($0, $1, $2, &$r0, &$r1, &$r2, &$r3)"},
    // random(): the state's generator (slrt/abi.h), never merged (call varying).
    {"random.f", "@random_f($st)"},
    {"random.c", "@random_v3($st)"},
    {"random.p", "@random_v3($st)"},
    // Textures through the host's callbacks.
    {"texture.f", "@texture_f($st, $0, (int)$1, $2, $3)"},
    {"texture.c", "@texture_c($st, $0, (int)$1, $2, $3)"},
    {"environment.f", "@environment_f($st, $0, (int)$1, $2)"},
    {"environment.c", "@environment_c($st, $0, (int)$1, $2)"},
};

/// Triple-valued noise: the v- forms of noise.h for colour, point and vector.
void addTripleNoise(llvm::StringMap<std::string> &T) {
  const char *Kinds = "cpv";
  for (const char *K = Kinds; *K; ++K) {
    std::string P(1, *K);
    T["noise." + P + "f"] = "@vnoise1($0)";
    T["noise." + P + "ff"] = "@vnoise2($0, $1)";
    T["noise." + P + "p"] = "@vnoise3($0)";
    T["noise." + P + "pf"] = "@vnoise4($0, $1)";
    T["pnoise." + P + "ff"] = "@vpnoise1($0, $1)";
    T["pnoise." + P + "ffff"] = "@vpnoise2($0, $1, $2, $3)";
    T["pnoise." + P + "pp"] = "@vpnoise3($0, $1)";
    T["pnoise." + P + "pfpf"] = "@vpnoise4($0, $1, $2, $3)";
    T["cellnoise." + P + "f"] = "@vcellnoise1($0)";
    T["cellnoise." + P + "ff"] = "@vcellnoise2($0, $1)";
    T["cellnoise." + P + "p"] = "@vcellnoise3($0)";
    T["cellnoise." + P + "pf"] = "@vcellnoise4($0, $1)";
  }
}

ModeDescriptor makePoint() {
  ModeDescriptor D;
  D.Mode = ir::ArithMode::Point;
  D.Name = "point";
  D.AbiModeName = "SLRT_MODE_POINT";
  D.Prefix = "slrt_";
  D.FloatType = "double";
  D.TripleType = "slrt_vec3";
  D.MatrixType = "slrt_matrix";
  D.BoolType = "int";
  D.ConditionsAreWeights = false;
  for (const Row &R : PointOps)
    D.OpTemplates[R.Key] = R.Template;
  for (const Row &R : PointBuiltins)
    D.BuiltinTemplates[R.Key] = R.Template;
  addTripleNoise(D.BuiltinTemplates);
  return D;
}

} // namespace

const ModeDescriptor &pointMode() {
  static const ModeDescriptor D = makePoint();
  return D;
}

const ModeDescriptor *lookupMode(ir::ArithMode Mode) {
  switch (Mode) {
  case ir::ArithMode::Point: return &pointMode();
  case ir::ArithMode::Interval: return &intervalMode();
  case ir::ArithMode::Affine: return affineMode(DefaultAASymbols);
  }
  return nullptr;
}

const ModeDescriptor *modeFor(const ir::ArithConfig &C) {
  if (!C.affine())
    return lookupMode(C.Mode);
  return affineMode(C.abiSymbols(), C.mixed());
}

} // namespace codegen
} // namespace slc
