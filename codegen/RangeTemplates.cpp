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
// Ops whose result is uniform use the point tables (codegen/PointMode.cpp). The
// builtins' templates are the Range column of ir/Builtins.def.
//
//===----------------------------------------------------------------------===//

#include "codegen/ModeDescriptor.h"
#include "ir/BuiltinTable.h"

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

} // namespace

void addRangeTemplates(ModeDescriptor &D) {
  for (const Row &R : RangeOps)
    D.OpTemplates[R.Key] = R.Template;
  for (const ir::BuiltinRow &R : ir::BuiltinTable::get().all()) {
    if (!R.RangeTemplate.empty())
      D.BuiltinTemplates[R.IRSymbol] = R.RangeTemplate;
    for (const auto &[Suffix, Template] : R.RangeVariants)
      D.BuiltinTemplates[R.IRSymbol + Suffix] = Template;
    if (!R.RangeUniformTemplate.empty())
      D.UniformBuiltinTemplates[R.IRSymbol] = R.RangeUniformTemplate;
  }
}

} // namespace codegen
} // namespace slc
