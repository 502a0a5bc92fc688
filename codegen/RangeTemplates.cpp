//===- codegen/RangeTemplates.cpp - Op and builtin templates of IA and AA ---===//
//
// The interval and affine modes call runtime functions of the same names under
// different prefixes: `@` is slrt_ia_ or slrt_aa_ (scalars), `@3` slrt_ia3_ or
// slrt_aa3_ (triples), so one table serves both (slrt/interval.h, interval3.h,
// affine_k.h, noise_ia.h, noise_aa.h and the range section of abi.h). A range
// template is used only for an op whose result is varying; the emitter turns every
// uniform operand `$K` into a range first (a point interval, a constant form), so
// the functions here only ever see ranges. `$=K` is an operand that must stay a
// uniform double (noise periods, illuminance angles); a varying one is reported.
// Ops whose result is uniform use the point tables (codegen/PointMode.cpp).
//
//===----------------------------------------------------------------------===//

#include "codegen/ModeDescriptor.h"

namespace slc {
namespace codegen {

namespace {

struct Row {
  const char *Key, *Template;
};

const Row RangeOps[] = {
    {"add.ff", "@add($0, $1)"},
    {"add.tt", "@3add($0, $1)"},
    {"add.ft", "@3add(@3splat($0), $1)"},
    {"add.tf", "@3add($0, @3splat($1))"},
    {"sub.ff", "@sub($0, $1)"},
    {"sub.tt", "@3sub($0, $1)"},
    {"sub.ft", "@3sub(@3splat($0), $1)"},
    {"sub.tf", "@3sub($0, @3splat($1))"},
    {"mul.ff", "@mul($0, $1)"},
    {"mul.ff#same", "@sqr($0)"}, // x * x of one value (EmitCOps.cpp)
    {"mul.tt", "@3mul($0, $1)"},
    {"mul.ft", "@3scale($1, $0)"},
    {"mul.tf", "@3scale($0, $1)"},
    {"div.ff", "@div($0, $1)"},
    {"div.tt", "@3div($0, $1)"},
    {"div.ft", "@3div(@3splat($0), $1)"},
    {"div.tf", "@3div($0, @3splat($1))"},
    {"mod.ff", "@mod($0, $1)"},
    {"mod.tt", "@3make(@mod($0.x, $1.x), @mod($0.y, $1.y), @mod($0.z, $1.z))"},
    {"mod.tf", "@3make(@mod($0.x, $1), @mod($0.y, $1), @mod($0.z, $1))"},
    // A uniform operand as a double: exact-scaling forms, no lifted constant.
    {"add.ff#u0", "@addc($1, $=0)"},
    {"add.ff#u1", "@addc($0, $=1)"},
    {"sub.ff#u1", "@addc($0, -$=1)"},
    {"mul.ff#u0", "@scale($1, $=0)"},
    {"mul.ff#u1", "@scale($0, $=1)"},
    {"div.ff#u1", "@divc($0, $=1)"},
    {"mul.tf#u1", "@3scalec($0, $=1)"},
    {"mul.ft#u0", "@3scalec($1, $=0)"},
    {"neg.f", "@neg($0)"},
    {"neg.t", "@3neg($0)"},
    {"dot.tt", "@3dot($0, $1)"},
    {"cross.tt", "@3cross($0, $1)"},
    // Weights (if-conversion): the comparison is decided by the range of the
    // difference (slrt_ia_lt / slrt_aa_lt), DESIGN 11.
    {"weight.lt.ff", "@lt($0, $1)"},
    {"weight.le.ff", "@le($0, $1)"},
    {"weight.gt.ff", "@gt($0, $1)"},
    {"weight.ge.ff", "@ge($0, $1)"},
    {"weight.eq.ff", "@eq($0, $1)"},
    {"weight.ne.ff", "@ne($0, $1)"},
    {"weight.and.ff", "@and($0, $1)"},
    {"weight.or.ff", "@or($0, $1)"},
    {"weight.not.f", "@not($0)"},
    {"blend.fff", "@blend($0, $1, $2)"},
    {"blend.ftt", "@v3_blend($0, $1, $2)"},
};

const Row RangeBuiltins[] = {
    {"radians.ff", "@radians($0)"},
    {"degrees.ff", "@degrees($0)"},
    {"sin.ff", "@sin($0)"},
    {"asin.ff", "@asin($0)"},
    {"cos.ff", "@cos($0)"},
    {"acos.ff", "@acos($0)"},
    {"tan.ff", "@tan($0)"},
    {"atan.ff", "@atan($0)"},
    {"atan.fff", "@atan2($0, $1)"},
    {"pow.fff", "@pow($0, $1)"},
    // A uniform exponent stays a double (KEY#uI: operand I is uniform).
    {"pow.fff#u1", "@powr($0, $=1)"},
    {"exp.ff", "@exp($0)"},
    {"sqrt.ff", "@sqrt($0)"},
    {"inversesqrt.ff", "@inversesqrt($0)"},
    {"log.ff", "@log($0)"},
    {"log.fff", "@log_base($0, $1)"},
    {"mod.fff", "@mod($0, $1)"},
    {"mod.fff#u1", "@modc($0, $=1)"},
    {"abs.ff", "@abs($0)"},
    {"sign.ff", "@sign($0)"},
    {"floor.ff", "@floor($0)"},
    {"ceil.ff", "@ceil($0)"},
    {"round.ff", "@round($0)"},
    {"min.fff_", "@min($0, $1)"},
    {"max.fff_", "@max($0, $1)"},
    {"min.ccc_", "@3min($0, $1)"},
    {"min.ppp_", "@3min($0, $1)"},
    {"min.vvv_", "@3min($0, $1)"},
    {"min.nnn_", "@3min($0, $1)"},
    {"max.ccc_", "@3max($0, $1)"},
    {"max.ppp_", "@3max($0, $1)"},
    {"max.vvv_", "@3max($0, $1)"},
    {"max.nnn_", "@3max($0, $1)"},
    {"clamp.ffff", "@clamp($0, $1, $2)"},
    {"clamp.cccc", "@3clamp($0, $1, $2)"},
    {"clamp.pppp", "@3clamp($0, $1, $2)"},
    {"clamp.vvvv", "@3clamp($0, $1, $2)"},
    {"clamp.nnnn", "@3clamp($0, $1, $2)"},
    {"mix.ffff", "@mix($0, $1, $2)"},
    {"mix.cccf", "@3mix($0, $1, $2)"},
    {"mix.pppf", "@3mix($0, $1, $2)"},
    {"mix.vvvf", "@3mix($0, $1, $2)"},
    {"mix.nnnf", "@3mix($0, $1, $2)"},
    {"step.fff", "@step($0, $1)"},
    {"smoothstep.ffff", "@smoothstep($0, $1, $2)"},
    {"filterstep.ffff_", "@filterstep_range($0, $1, $2)"},
    // Noise (docs/noise.md, "Range evaluation"); periods stay uniform doubles.
    {"noise.ff", "@noise1($0)"},
    {"noise.fff", "@noise2($0, $1)"},
    {"noise.fp", "@noise3($0)"},
    // --deriv=ad's noise rule (passes/DerivativeExpansionAD.cpp), not user builtins
    {"noisegrad.ff", "@noise1_grad($0)"},
    {"noisegrad.vp", "@noise3_grad($0)"},
    {"noise.fpf", "@noise4($0, $1)"},
    {"pnoise.fff", "@pnoise1($0, $=1)"},
    {"pnoise.fffff", "@pnoise2($0, $1, $=2, $=3)"},
    {"pnoise.fpp", "@pnoise3($0, $=1)"},
    {"pnoise.fpfpf", "@pnoise4($0, $1, $=2, $=3)"},
    {"cellnoise.ff", "@cellnoise1($0)"},
    {"cellnoise.fff", "@cellnoise2($0, $1)"},
    {"cellnoise.fp", "@cellnoise3($0)"},
    {"cellnoise.fpf", "@cellnoise4($0, $1)"},
    // Splines (abi_range.c): the knots are ranges; a basis name stays a string.
    {"spline.ffffff_", "@spline_fv(SLRT_SPLINE_CATMULL_ROM, $0, $#1, $@1)"},
    {"spline.fsfffff_",
     "@spline_fv((slrt_spline_basis)slrt_spline_basis_from_name($0), $1, $#2, $@2)"},
    {"spline.cfcccc_", "@spline_v3v(SLRT_SPLINE_CATMULL_ROM, $0, $#1, $@1)"},
    {"spline.csfcccc_",
     "@spline_v3v((slrt_spline_basis)slrt_spline_basis_from_name($0), $1, $#2, $@2)"},
    {"spline.pfpppp_", "@spline_v3v(SLRT_SPLINE_CATMULL_ROM, $0, $#1, $@1)"},
    {"spline.psfpppp_",
     "@spline_v3v((slrt_spline_basis)slrt_spline_basis_from_name($0), $1, $#2, $@2)"},
    {"spline.vfvvvv_", "@spline_v3v(SLRT_SPLINE_CATMULL_ROM, $0, $#1, $@1)"},
    {"spline.vsfvvvv_",
     "@spline_v3v((slrt_spline_basis)slrt_spline_basis_from_name($0), $1, $#2, $@2)"},
    {"spline.ffF", "@spline_f(SLRT_SPLINE_CATMULL_ROM, $0, $len1, $1.a)"},
    {"spline.fsfF",
     "@spline_f((slrt_spline_basis)slrt_spline_basis_from_name($0), $1, $len2, $2.a)"},
    {"spline.cfC", "@spline_v3(SLRT_SPLINE_CATMULL_ROM, $0, $len1, $1.a)"},
    {"spline.csfC",
     "@spline_v3((slrt_spline_basis)slrt_spline_basis_from_name($0), $1, $len2, $2.a)"},
    {"spline.pfP", "@spline_v3(SLRT_SPLINE_CATMULL_ROM, $0, $len1, $1.a)"},
    {"spline.psfP",
     "@spline_v3((slrt_spline_basis)slrt_spline_basis_from_name($0), $1, $len2, $2.a)"},
    {"spline.vfV", "@spline_v3(SLRT_SPLINE_CATMULL_ROM, $0, $len1, $1.a)"},
    {"spline.vsfV",
     "@spline_v3((slrt_spline_basis)slrt_spline_basis_from_name($0), $1, $len2, $2.a)"},
    // Geometry.
    {"length.fp", "@3length($0)"},
    {"length.fv", "@3length($0)"},
    {"length.fn", "@3length($0)"},
    {"normalize.vv", "@3normalize($0)"},
    {"normalize.nn", "@3normalize($0)"},
    {"normalize.vp", "@3normalize($0)"},
    {"distance.fpp", "@3distance($0, $1)"},
    {"faceforward.nnv", "@3faceforward($0, $1, $st->g.Ng)"},
    {"faceforward.vvv", "@3faceforward($0, $1, $st->g.Ng)"},
    {"faceforward.nnvn", "@3faceforward($0, $1, $2)"},
    {"faceforward.vvvv", "@3faceforward($0, $1, $2)"},
    {"faceforward.vvvn", "@3faceforward($0, $1, $2)"},
    {"reflect.vvn", "@3reflect($0, $1)"},
    {"reflect.vvv", "@3reflect($0, $1)"},
    {"depth.fp", "@depth($st, $0)"},
    // Lighting over the range light list (abi_range.c).
    {"diffuse.cn", "@diffuse($st, $0)"},
    {"specular.cnvf", "@specular($st, $0, $1, $=2)"},
    {"specularbrdf.cvnvf", "@3splat(@specularbrdf($0, $1, $2, $=3))"},
    {"phong.cnvf", "@phong($st, $0, $1, $=2)"},
    // random() over an area is any value in [0, 1].
    {"random.f", "@random_f()"},
    {"random.c", "@random_v3()"},
    {"random.p", "@random_v3()"},
    // The host has no range texture lookup: the whole real line (sound; warned).
    {"texture.f", "@entire_f()"},
    {"texture.c", "@entire_v3()"},
    {"environment.f", "@entire_f()"},
    {"environment.c", "@entire_v3()"},
};

/// Triple-valued noise with a range implementation (noise_ia.h, noise_aa.h).
void addRangeTripleNoise(llvm::StringMap<std::string> &T) {
  for (const char *K = "cpv"; *K; ++K) {
    std::string P(1, *K);
    T["noise." + P + "f"] = "@vnoise1($0)";
    T["noise." + P + "ff"] = "@vnoise2($0, $1)";
    T["noise." + P + "p"] = "@vnoise3($0)";
    T["noise." + P + "pf"] = "@vnoise4($0, $1)";
    T["pnoise." + P + "pp"] = "@vpnoise3($0, $=1)";
    T["cellnoise." + P + "p"] = "@vcellnoise3($0)";
  }
}

} // namespace

void addRangeTemplates(ModeDescriptor &D) {
  for (const Row &R : RangeOps)
    D.OpTemplates[R.Key] = R.Template;
  for (const Row &R : RangeBuiltins)
    D.BuiltinTemplates[R.Key] = R.Template;
  addRangeTripleNoise(D.BuiltinTemplates);
  // ambient() is uniform (ambient lights do not depend on the position): the
  // centre of the sum of the range list's ambient colours (slrt/abi.h).
  D.UniformBuiltinTemplates["ambient.c"] = "@ambient($st)";
}

} // namespace codegen
} // namespace slc
