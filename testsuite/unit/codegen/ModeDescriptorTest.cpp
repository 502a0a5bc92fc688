//===- testsuite/unit/codegen/ModeDescriptorTest.cpp - descriptor tables ---===//
//
// Every builtin overload that the lowering turns into a `call` has a point-mode
// template; mangled names follow the documented scheme; the emitter reports (not
// crashes on) an op without a template.
//
//===----------------------------------------------------------------------===//

#include "codegen/EmitC.h"
#include "codegen/ModeDescriptor.h"
#include "frontend/Builtins.h"
#include "frontend/Lowering.h"
#include "ir/IRBuilder.h"

#include <gtest/gtest.h>

using namespace slc;

TEST(PointMode, EveryCalledBuiltinHasATemplate) {
  const codegen::ModeDescriptor &M = codegen::pointMode();
  std::vector<std::string> Missing;
  for (const BuiltinOverload &O : BuiltinTable::get().all())
    if (classifyBuiltin(O) == BuiltinLowering::Call &&
        !M.BuiltinTemplates.count(mangleBuiltin(O)))
      Missing.push_back(mangleBuiltin(O));
  EXPECT_TRUE(Missing.empty()) << "first missing: " << (Missing.empty() ? "" : Missing[0])
                               << " (" << Missing.size() << " in all)";
}

TEST(PointMode, TemplatesOnlyNameKnownBuiltins) {
  // A template row whose key no overload mangles to is dead (a typo in a key).
  // (plus the internal calls --deriv=ad's noise rule emits, not user builtins)
  std::set<std::string> Known = {"texture.f", "texture.c", "environment.f",
                                 "environment.c", "noisegrad.ff", "noisegrad.vp"};
  for (const BuiltinOverload &O : BuiltinTable::get().all())
    Known.insert(mangleBuiltin(O));
  for (const auto &Row : codegen::pointMode().BuiltinTemplates)
    EXPECT_TRUE(Known.count(Row.getKey().str())) << Row.getKey().str();
}

TEST(Mangling, Scheme) {
  struct Case {
    const char *Name, *Signature, *Mangled;
  } Cases[] = {
      {"noise", "float(point)", "noise.fp"},
      {"noise", "color(point)", "noise.cp"},
      {"mix", "color(color, color, float)", "mix.cccf"},
      {"spline", "color(string, float, color[])", "spline.csfC"},
      {"min", "float(float, float, ...)", "min.fff_"},
      {"fresnel", "void(vector, normal, float, output float, output float)",
       "fresnel.xvnfofof"},
  };
  for (const Case &C : Cases) {
    BuiltinOverload O;
    O.Name = C.Name;
    ASSERT_TRUE(parseBuiltinSignature(C.Signature, O)) << C.Signature;
    EXPECT_EQ(mangleBuiltin(O), C.Mangled) << C.Signature;
  }
}

TEST(Emitter, MissingTemplateIsAnError) {
  ir::Module M;
  ir::Func &F = M.addFunc("bad", ir::FuncKind::Surface);
  ir::IRBuilder B(F.body());
  ir::Value *S = B.global("s");
  ir::Value *R = B.call("nosuchbuiltin.ff", {S}, ir::Type(ir::TypeKind::Float));
  B.storeGlobal("Ci", B.cast(R, ir::TypeKind::Color));
  B.ret({});
  std::string Text, Err;
  llvm::raw_string_ostream OS(Text);
  EXPECT_FALSE(codegen::emitShaderC(F, codegen::pointMode(), OS, Err));
  EXPECT_NE(Err.find("nosuchbuiltin.ff"), std::string::npos) << Err;
  EXPECT_TRUE(OS.str().empty());
}

TEST(Emitter, DescriptorNamesTheShader) {
  ir::Module M;
  ir::Func &F = M.addFunc("tiny", ir::FuncKind::Surface);
  F.addParam("Kd", ir::Type::uniform(ir::TypeKind::Float), ir::numberLiteral(0.5), false);
  ir::IRBuilder B(F.body());
  B.storeGlobal("Ci", B.cast(F.paramValue(0), ir::TypeKind::Color));
  B.ret({});
  std::string Text, Err;
  llvm::raw_string_ostream OS(Text);
  ASSERT_TRUE(codegen::emitShaderC(F, codegen::pointMode(), OS, Err)) << Err;
  EXPECT_EQ(codegen::descriptorSymbol(F), "slc_shader_tiny");
  EXPECT_NE(OS.str().find("const slrt_shader_desc slc_shader_tiny = {"), std::string::npos);
  EXPECT_NE(OS.str().find("st->g.Ci = "), std::string::npos);
  EXPECT_NE(OS.str().find("p->Kd = 0.5;"), std::string::npos);
}
