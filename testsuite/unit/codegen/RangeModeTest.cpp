//===- testsuite/unit/codegen/RangeModeTest.cpp - IA / AA descriptor tables -===//
//
// The interval and affine descriptors: every op shape on floats and triples that
// point mode has, a range template; no range builtin key is dead (a typo); the
// affine descriptors exist exactly for K = 0 (full), 2, 4, 8 and carry K; the
// uniform-operand variants (`KEY#uI`) name a real key and a real operand.
//
//===----------------------------------------------------------------------===//

#include "codegen/ModeDescriptor.h"
#include "frontend/Builtins.h"
#include "frontend/Lowering.h"

#include <gtest/gtest.h>

#include <set>

using namespace slc;

namespace {

/// Point op keys a range mode must cover: float / triple shapes; comparisons and
/// bool logic become weights before emission, selects are emitted inline.
bool needsRangeOp(llvm::StringRef Key) {
  if (Key.starts_with("cmp.") || Key.starts_with("bool."))
    return false;
  llvm::StringRef Shapes = Key.rsplit('.').second;
  return Shapes.find_first_of("msb") == llvm::StringRef::npos;
}

std::set<std::string> knownBuiltins() {
  // (plus the internal calls --deriv=ad's noise rule emits, not user builtins)
  std::set<std::string> Known = {"texture.f", "texture.c", "environment.f",
                                 "environment.c", "noisegrad.ff", "noisegrad.vp"};
  for (const BuiltinOverload &O : BuiltinTable::get().all())
    Known.insert(mangleBuiltin(O));
  return Known;
}

std::vector<const codegen::ModeDescriptor *> rangeModes() {
  return {&codegen::intervalMode(), codegen::affineMode(0), codegen::affineMode(2),
          codegen::affineMode(4), codegen::affineMode(8)};
}

} // namespace

TEST(RangeModes, CoverEveryPointOpOnFloatsAndTriples) {
  for (const codegen::ModeDescriptor *M : rangeModes())
    for (const auto &Row : codegen::pointMode().OpTemplates)
      if (needsRangeOp(Row.getKey()))
        EXPECT_TRUE(M->OpTemplates.count(Row.getKey()))
            << M->Name << " lacks " << Row.getKey().str();
}

TEST(RangeModes, UniformOperandVariantsNameRealOps) {
  for (const codegen::ModeDescriptor *M : rangeModes())
    for (const auto &Row : M->OpTemplates) {
      auto [Base, Variant] = Row.getKey().split("#u");
      if (Variant.empty())
        continue;
      EXPECT_TRUE(M->OpTemplates.count(Base)) << Row.getKey().str();
      EXPECT_NE(Row.getValue().find("$=" + Variant.str()), std::string::npos)
          << Row.getKey().str();
    }
}

TEST(RangeModes, BuiltinKeysAreKnown) {
  std::set<std::string> Known = knownBuiltins();
  for (const codegen::ModeDescriptor *M : rangeModes()) {
    for (const auto &Row : M->BuiltinTemplates) {
      auto [Base, Variant] = Row.getKey().split("#u");
      EXPECT_TRUE(Known.count(Base.str())) << Row.getKey().str();
      if (!Variant.empty()) {
        EXPECT_TRUE(M->BuiltinTemplates.count(Base)) << Row.getKey().str();
        EXPECT_NE(Row.getValue().find("$=" + Variant.str()), std::string::npos)
            << Row.getKey().str() << " does not read operand " << Variant.str()
            << " as a double";
      }
    }
    for (const auto &Row : M->UniformBuiltinTemplates)
      EXPECT_TRUE(Known.count(Row.getKey().str())) << Row.getKey().str();
  }
}

TEST(RangeModes, PaperShadersBuiltinsHaveRangeTemplates) {
  // Every builtin the paper's five shaders and the standard surfaces call.
  const char *Needed[] = {"noise.fp",   "noise.vp",         "spline.cfcccc_",
                          "smoothstep.ffff", "mix.cccf",    "floor.ff",
                          "mod.fff",    "abs.ff",           "sin.ff",
                          "diffuse.cn", "specular.cnvf",    "normalize.nn",
                          "faceforward.nnv", "filterstep.ffff_", "pow.fff"};
  for (const codegen::ModeDescriptor *M : rangeModes())
    for (const char *N : Needed)
      EXPECT_TRUE(M->BuiltinTemplates.count(N)) << M->Name << " lacks " << N;
}

TEST(RangeModes, AffineDescriptorsPerSlotCount) {
  EXPECT_EQ(codegen::affineMode(3), nullptr);
  EXPECT_EQ(codegen::affineMode(16), nullptr);
  for (int K : {0, 2, 4, 8}) {
    const codegen::ModeDescriptor *M = codegen::affineMode(K);
    ASSERT_NE(M, nullptr);
    EXPECT_EQ(M->AASymbols, K);
    EXPECT_EQ(M->Preamble, "#define SLRT_AA_K " + std::to_string(K) + "\n");
    EXPECT_TRUE(M->isRange());
    EXPECT_STREQ(M->Prefix, "slrt_aa_");
  }
  EXPECT_EQ(codegen::lookupMode(ir::ArithMode::Affine)->AASymbols,
            codegen::DefaultAASymbols);
  EXPECT_EQ(codegen::intervalMode().AASymbols, -1);
  EXPECT_STREQ(codegen::intervalMode().FloatType, "slrt_interval");
  EXPECT_FALSE(codegen::pointMode().isRange());
}
