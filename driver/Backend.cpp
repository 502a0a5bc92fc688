//===- driver/Backend.cpp - Lower, optimise and emit a file ---------------===//
//
// The sequence behind `slc --mode=M file.sl`: lowering, the verifier (a failure
// is an internal error, reported as a diagnostic), the mode's pass pipeline under
// the pass manager's instrumentation, then the emitter with the mode's
// descriptor. -stats counts are printed here.
//
//===----------------------------------------------------------------------===//

#include "driver/Backend.h"

#include "codegen/EmitC.h"
#include "frontend/Lowering.h"
#include "ir/Printer.h"
#include "ir/Verifier.h"
#include "passes/DerivativeAnalysis.h"

namespace slc {
namespace driver {

using namespace codegen;

/// One line of statistics about \p M; with \p Derivs (derivatives still calls,
/// after lowering; their -force-derivs applies) also how many values carry
/// derivatives (passes/DerivativeAnalysis.h) against all values.
static void printStats(ir::Module &M, llvm::StringRef Stage,
                       const passes::PassOptions *Derivs = nullptr) {
  for (const auto &F : M.funcs()) {
    unsigned Ops = 0, Values = 0, Varying = 0, Streams = 0, Regions = 0, Inputs = 0;
    F->walk([&](ir::Op &O) {
      ++Ops;
      Regions += O.numRegions() ? 1 : 0;
      Streams += (O.code() == ir::OpCode::StreamU || O.code() == ir::OpCode::StreamV);
      Inputs += (O.code() == ir::OpCode::InputDu || O.code() == ir::OpCode::InputDv);
      for (unsigned I = 0; I < O.numResults(); ++I) {
        ++Values;
        Varying += O.result(I)->isVarying();
      }
    });
    llvm::errs() << "slc-stats: @" << F->name() << " " << Stage << ": " << Ops
                 << " ops, " << Values << " values (" << Varying << " varying), "
                 << Regions << " region ops, " << Streams << " derivative stream reads, "
                 << Inputs << " input derivative reads\n";
    if (Derivs) {
      passes::DerivativeInfo Info = passes::analyzeDerivatives(*F, Derivs->ForceDerivs);
      llvm::errs() << "slc-stats: @" << F->name() << " " << Stage << ": "
                   << Info.Marked.size() << " of " << Info.NumValues
                   << " values carry derivatives\n";
    }
  }
}

static bool runPipeline(ir::Module &M, const TranslationUnit &TU,
                        DiagnosticsEngine &Diags, const BackendOptions &Opts) {
  passes::PassManager PM(Opts.PassOptions);
  std::string Err;
  std::string List = Opts.Passes.empty()
                         ? passes::pipelineString(Opts.Arith.Mode)
                         : Opts.Passes;
  if (!PM.addPipeline(List, Err)) {
    Diags.error(TU.getLoc(), Err);
    return false;
  }
  std::string ErrText;
  llvm::raw_string_ostream ErrOS(ErrText);
  llvm::raw_ostream &Dump = Opts.DumpStream ? *Opts.DumpStream : llvm::errs();
  bool Ok = PM.run(M, Dump, ErrOS);
  if (!Ok) {
    Diags.error(TU.getLoc(), "internal error: the IR failed verification during the "
                             "pipeline:\n" + ErrOS.str());
    return false;
  }
  return true;
}

bool compileToC(const TranslationUnit &TU, const SemaInfo &Info, DiagnosticsEngine &Diags,
                const BackendOptions &Opts, llvm::raw_ostream &Out) {
  const ModeDescriptor *Mode = modeFor(Opts.Arith);
  if (!Mode && !Opts.EmitIR) {
    Diags.error(TU.getLoc(), "no emitter for " + Opts.Arith.str() +
                                 " (--aa-symbols must be 2, 4 or 8)");
    return false;
  }
  std::unique_ptr<ir::Module> M = lowerTranslationUnit(TU, Info, Diags);
  if (!M)
    return false;
  // The passes read the configuration from the module (ir::Module::config).
  M->setConfig(Opts.Arith);
  if (Opts.Verify) {
    std::vector<ir::VerifierError> Errs = ir::verifyModule(*M);
    for (const ir::VerifierError &E : Errs)
      Diags.error(TU.getLoc(), "internal error: lowering produced invalid IR: " +
                                   ir::formatVerifierError(E));
    if (!Errs.empty())
      return false;
  }
  if (Opts.EmitIRUnopt) {
    ir::printModule(*M, Out);
    return true;
  }
  if (Opts.Stats)
    printStats(*M, "after lowering", &Opts.PassOptions.Pass);
  if (!runPipeline(*M, TU, Diags, Opts))
    return false;
  if (Opts.Stats)
    printStats(*M, "after the pipeline");
  if (Opts.EmitIR) {
    ir::printModule(*M, Out);
    return true;
  }
  if (M->funcs().empty()) {
    Diags.error(TU.getLoc(), "no shader to compile in this file");
    return false;
  }
  if (M->funcs().size() > 1)
    Diags.warning(TU.getLoc(), "several shaders in one file: emitting only the first, '" +
                                   M->funcs().front()->name() + "'");
  std::string Err;
  std::vector<std::string> Warnings;
  EmitOptions EOpts;
  EOpts.Arith = Opts.Arith;
  EOpts.Warnings = &Warnings;
  const ir::Func &F = *M->funcs().front();
  if (!emitShaderC(F, *Mode, EOpts, Out, Err)) {
    Diags.error(TU.getLoc(), Err + " (shader '" + F.name() + "', --mode=" + Mode->Name + ")");
    return false;
  }
  for (const std::string &W : Warnings)
    Diags.warning(TU.getLoc(), W);
  return true;
}

bool runBackend(CompilerSession &Session, const DriverOptions &Opts,
                llvm::raw_ostream &Out) {
  BackendOptions B;
  llvm::Expected<ir::ArithConfig> Arith = ir::ArithConfig::parse(
      Opts.Mode, Opts.AAPolicy, Opts.AASymbols, Opts.AASlots, Opts.Deriv);
  if (!Arith) {
    Session.Diags.error(llvm::SMLoc(), llvm::toString(Arith.takeError()));
    return false;
  }
  B.Arith = *Arith;
  B.Arith.LoopCap = Opts.LoopCap;
  B.EmitIR = Opts.EmitIR;
  B.EmitIRUnopt = Opts.EmitIRUnopt;
  B.Passes = Opts.Passes;
  B.PassOptions.PrintAfterAll = Opts.PrintAfterAll;
  B.PassOptions.PrintAfter = Opts.PrintAfter;
  B.PassOptions.VerifyEach = Opts.VerifyEach;
  B.PassOptions.Pass = Opts.Pass;
  B.Stats = Opts.Stats;
  if (!Session.TU)
    return false;
  return compileToC(*Session.TU, Session.Sema, Session.Diags, B, Out);
}

} // namespace driver
} // namespace slc
