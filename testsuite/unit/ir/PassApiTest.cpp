//===- PassApiTest.cpp - Pass entry points and the pass manager from C++ ---===//
//
// The lowering and slc call the passes through these entry points; these tests
// check the contract points that matter to callers: uniformity makes builder IR
// with unknown loop details consistent, the pass manager rejects unknown names,
// verifies between passes and hands its options to the passes, and the pipeline
// names only registered passes.
//
//===----------------------------------------------------------------------===//

#include "ir/IRBuilder.h"
#include "ir/Parser.h"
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

// The derivative passes' switches reach them through PassManagerOptions::Pass,
// per run: two managers in one process, one with -force-derivs and -deriv-stats,
// one without, give different results.
TEST(PassApiTest, PassOptionsReachThePassesPerRun) {
  const char *Text = R"(func surface @f() {
  %u = global u : varying float
  %v = global v : varying float
  %a = mul %u, %u : varying float
  %b = add %a, %v : varying float
  %c = call @Du.ff(%u) : varying float
  %d = add %b, %c : varying float
  %col = cast %d : varying color
  store.global Ci, %col
  return
}
)";
  auto Run = [&](bool Force, std::string &Report) {
    std::unique_ptr<Module> M = parseModuleText(Text, "pass-options");
    EXPECT_TRUE(M);
    if (!M)
      return 0u;
    std::string Err;
    passes::PassManagerOptions Opts;
    llvm::raw_string_ostream ReportOS(Report);
    Opts.Pass.ForceDerivs = Force;
    Opts.Pass.PrintDerivStats = Force;
    Opts.Pass.Report = &ReportOS;
    passes::PassManager PM(Opts);
    EXPECT_TRUE(PM.addPipeline("derivative-analysis,derivative-expansion", Err)) << Err;
    std::string Dump, Errs;
    llvm::raw_string_ostream DumpOS(Dump), ErrOS(Errs);
    EXPECT_TRUE(PM.run(*M, DumpOS, ErrOS)) << Errs;
    unsigned Streams = 0;
    M->funcs().front()->walk([&](Op &O) { Streams += O.code() == OpCode::StreamU; });
    return Streams;
  };
  std::string Forced, Plain;
  unsigned ForcedStreams = Run(true, Forced), PlainStreams = Run(false, Plain);
  EXPECT_EQ(PlainStreams, 1u); // u only: Du(u) needs nothing else
  EXPECT_GT(ForcedStreams, PlainStreams); // v too, and the slices of a and b
  EXPECT_NE(Forced.find("deriv-stats @f:"), std::string::npos) << Forced;
  EXPECT_TRUE(Plain.empty()) << Plain;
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
