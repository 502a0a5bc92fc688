//===- testsuite/unit/codegen/BuiltinTableTest.cpp - ir/BuiltinTable -------===//
//
// The one table of builtins (ir/Builtins.def through ir/BuiltinTable.h): every row
// parses and has a unique IR symbol; a row has point and range templates exactly
// when the lowering turns it into a call (or it is internal), and a call without
// a range template says so ("-"); the descriptors' builtin templates are the
// table's columns, keyed by the rows' symbols; internal rows are invisible to
// sema; the derivative analysis reads the row a call's symbol names.
//
//===----------------------------------------------------------------------===//

#include "codegen/ModeDescriptor.h"
#include "frontend/Builtins.h"
#include "frontend/Lowering.h"
#include "ir/BuiltinTable.h"
#include "ir/IRBuilder.h"
#include "passes/DerivativeAnalysis.h"

#include <gtest/gtest.h>

using namespace slc;

namespace {

const ir::BuiltinTable &table() { return ir::BuiltinTable::get(); }

bool lowersToCall(const ir::BuiltinRow &R) {
  return R.Internal || classifyBuiltin(*BuiltinTable::get().byIndex(R.Index)) ==
                           BuiltinLowering::Call;
}

bool hasRangeEntry(const ir::BuiltinRow &R) {
  return !R.RangeTemplate.empty() || !R.RangeVariants.empty() ||
         !R.RangeUniformTemplate.empty() || R.NoRangeImplementation;
}

} // namespace

TEST(BuiltinTableIR, EveryRowParsesWithAUniqueSymbol) {
  EXPECT_GT(table().all().size(), 370u);
  for (const std::string &Row : table().malformedRows())
    ADD_FAILURE() << "malformed or duplicate Builtins.def row: " << Row;
  for (const ir::BuiltinRow &R : table().all())
    EXPECT_EQ(table().bySymbol(R.IRSymbol), &R) << R.IRSymbol;
}

TEST(BuiltinTableIR, SignatureAndColumns) {
  const ir::BuiltinRow *Pow = table().bySymbol("pow.fff");
  ASSERT_NE(Pow, nullptr);
  EXPECT_EQ(Pow->Params.size(), 2u);
  EXPECT_TRUE(Pow->Return.is(ir::BuiltinBase::Float));
  EXPECT_EQ(Pow->PointTemplate, "pow($0, $1)");
  EXPECT_EQ(Pow->RangeTemplate, "@pow($0, $1)");
  ASSERT_EQ(Pow->RangeVariants.size(), 1u);
  EXPECT_EQ(Pow->RangeVariants[0].first, "#u1");
  EXPECT_EQ(Pow->RangeVariants[0].second, "@powr($0, $=1)");
  const ir::BuiltinRow *Ambient = table().bySymbol("ambient.c");
  ASSERT_NE(Ambient, nullptr);
  EXPECT_TRUE(Ambient->RangeTemplate.empty());
  EXPECT_EQ(Ambient->RangeUniformTemplate, "@ambient($st)");
  const ir::BuiltinRow *Spline = table().bySymbol("spline.csfcccc_");
  ASSERT_NE(Spline, nullptr); // "$#2" in a template is not an entry
  EXPECT_TRUE(Spline->RangeVariants.empty());
  EXPECT_EQ(Spline->VarArgs, ir::BuiltinVarArgs::Repeat);
  const ir::BuiltinRow *Tex = table().bySymbol("texture.c");
  ASSERT_NE(Tex, nullptr);
  EXPECT_TRUE(Tex->Internal);
  EXPECT_EQ(Tex->Name, "texture");
  ir::BuiltinSignature S;
  ASSERT_TRUE(ir::parseBuiltinSignature("void(output point, float[], ...)", S));
  EXPECT_TRUE(S.Params[0].IsOutput);
  EXPECT_EQ(S.Params[1].ArraySize, ir::BuiltinType::UnsizedArray);
  EXPECT_EQ(S.VarArgs, ir::BuiltinVarArgs::NameValue);
  EXPECT_EQ(ir::mangleBuiltin("f", S), "f.xopF_");
}

TEST(BuiltinTableIR, TemplatesExactlyForCalls) {
  for (const ir::BuiltinRow &R : table().all()) {
    SCOPED_TRACE(R.IRSymbol);
    if (!lowersToCall(R)) {
      EXPECT_TRUE(R.PointTemplate.empty());
      EXPECT_FALSE(hasRangeEntry(R));
      continue;
    }
    EXPECT_FALSE(R.PointTemplate.empty());
    // A call has a range template or is marked "-" (no range implementation).
    EXPECT_TRUE(hasRangeEntry(R));
    EXPECT_NE(R.NoRangeImplementation, !R.RangeTemplate.empty() ||
                                           !R.RangeUniformTemplate.empty());
  }
}

TEST(BuiltinTableIR, DescriptorsHoldTheColumns) {
  size_t Point = 0, Range = 0, Uniform = 0;
  for (const ir::BuiltinRow &R : table().all()) {
    Point += !R.PointTemplate.empty();
    Range += !R.RangeTemplate.empty() + R.RangeVariants.size();
    Uniform += !R.RangeUniformTemplate.empty();
  }
  EXPECT_EQ(codegen::pointMode().BuiltinTemplates.size(), Point);
  for (const codegen::ModeDescriptor *M :
       {&codegen::intervalMode(), codegen::affineMode(0), codegen::affineMode(4)}) {
    EXPECT_EQ(M->BuiltinTemplates.size(), Range) << M->Name;
    EXPECT_EQ(M->UniformBuiltinTemplates.size(), Uniform) << M->Name;
  }
  EXPECT_EQ(codegen::pointMode().BuiltinTemplates.lookup("noise.cp"), "@vnoise3($0)");
  EXPECT_EQ(codegen::intervalMode().BuiltinTemplates.lookup("mod.fff#u1"),
            "@modc($0, $=1)");
}

TEST(BuiltinTableIR, InternalRowsAreInvisibleToSema) {
  unsigned Internal = 0;
  for (const ir::BuiltinRow &R : table().all()) {
    if (!R.Internal)
      continue;
    ++Internal;
    for (const BuiltinOverload *O : BuiltinTable::get().lookup(R.Name))
      EXPECT_NE(O->Index, R.Index) << R.IRSymbol;
  }
  EXPECT_EQ(Internal, 6u);
  Type F(BaseType::Float);
  EXPECT_EQ(resolveBuiltin("noisegrad", {F}, nullptr).Status,
            BuiltinResolution::NotABuiltin);
  EXPECT_FALSE(BuiltinTable::get().isBuiltin("noisegrad"));
  EXPECT_TRUE(BuiltinTable::get().isBuiltin("texture"));
}

TEST(BuiltinTableIR, DerivativeUseIsTheSymbolsRow) {
  ir::Module M;
  ir::Func &F = M.addFunc("d", ir::FuncKind::Surface);
  ir::IRBuilder B(F.body());
  ir::Value *S = B.global("s"), *T = B.global("t");
  ir::Value *Name = B.constantString("map.tx");
  ir::Value *Tex = B.call("texture.f", {Name, B.constant(0.0), S, T},
                          ir::Type(ir::TypeKind::Float, ir::Detail::Varying));
  passes::DerivativeUse Use = passes::derivativeUseOfCall(*Tex->owner());
  EXPECT_EQ(Use.Args, (std::vector<unsigned>{1, 2, 3}));
  EXPECT_EQ(Use.Globals, (std::vector<std::string>{"s", "t"}));
  ir::Value *Du = B.call("Du.f", {S}, ir::Type(ir::TypeKind::Float, ir::Detail::Varying));
  EXPECT_EQ(passes::derivativeUseOfCall(*Du->owner()).Args,
            std::vector<unsigned>{0});
}
