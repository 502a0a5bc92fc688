//===- PassApiTest.cpp - Pass entry points and the pass manager from C++ ---===//
//
// The lowering and slc call the passes through these entry points; these tests
// check the contract points that matter to callers: uniformity makes builder IR
// with unknown loop details consistent, the pass manager rejects unknown names
// and verifies between passes, and the pipeline names only registered passes.
//
//===----------------------------------------------------------------------===//

#include "ir/IRBuilder.h"
#include "ir/Verifier.h"
#include "passes/PassManager.h"
#include "passes/Pipeline.h"
#include "passes/Uniformity.h"

#include "llvm/Support/raw_ostream.h"

#include <gtest/gtest.h>

using namespace slc;
using namespace slc::ir;

namespace {

TEST(PassApiTest, UniformityRepairsLoopDetailsAfterBuilding) {
  Module M;
  Func &F = M.addFunc("f", FuncKind::Surface);
  IRBuilder B(F.body());
  Value *U = B.global("u");
  Op *L = B.createLoop({B.constant(0)}); // the builder guesses uniform
  IRBuilder C(L->region(0));
  C.condition(C.cmp(OpCode::CmpLt, L->iterArg(0), C.constant(4)));
  IRBuilder D(L->region(1));
  D.yield({D.add(L->iterArg(0), U)}); // ... but the update is varying
  B.storeGlobal("Ci", B.cast(L->result(0), TypeKind::Color));
  B.ret({});
  EXPECT_FALSE(verifyModule(M).empty());
  EXPECT_TRUE(passes::computeUniformity(M));
  EXPECT_TRUE(verifyModule(M).empty());
  EXPECT_TRUE(L->iterArg(0)->isVarying());
  EXPECT_TRUE(L->result(0)->isVarying());
  EXPECT_FALSE(passes::computeUniformity(M)); // a fixed point
}

TEST(PassApiTest, UnknownPassIsRejected) {
  passes::PassManager PM;
  std::string Err;
  EXPECT_FALSE(PM.addPipeline("cse,frob", Err));
  EXPECT_EQ(Err, "unknown pass 'frob'");
}

TEST(PassApiTest, PipelineNamesRegisteredPasses) {
  for (passes::ArithMode Mode :
       {passes::ArithMode::Point, passes::ArithMode::Interval, passes::ArithMode::Affine})
    for (const std::string &Name : passes::pipelineFor(Mode))
      EXPECT_NE(passes::lookupPass(Name), nullptr) << Name;
}

TEST(PassApiTest, VerifyEachStopsAtBrokenIR) {
  Module M;
  M.addFunc("f"); // no return: invalid
  passes::PassManagerOptions Opts;
  Opts.VerifyEach = true;
  passes::PassManager PM(Opts);
  std::string Err;
  ASSERT_TRUE(PM.addPipeline("dce", Err));
  std::string Dump, Errs;
  llvm::raw_string_ostream DumpOS(Dump), ErrOS(Errs);
  EXPECT_FALSE(PM.run(M, DumpOS, ErrOS));
  EXPECT_NE(ErrOS.str().find("verifier failed after pass 'dce'"), std::string::npos);
}

} // namespace
