//===- codegen/PointMode.cpp - The point-mode descriptor and its tables ----===//
//
// Point mode evaluates a shader at one shading point in IEEE double, calling the
// reference runtime (slrt/point.h, point_color.h, point_matrix.h, noise.h,
// spline.h, shading.h, abi.h). Each row below maps an op shape to a C expression
// template (syntax in ModeDescriptor.h); the builtins' templates are the Point
// column of ir/Builtins.def.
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
  for (const ir::BuiltinRow &R : ir::BuiltinTable::get().all())
    if (!R.PointTemplate.empty())
      D.BuiltinTemplates[R.IRSymbol] = R.PointTemplate.str();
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
