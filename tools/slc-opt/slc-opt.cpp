//===- slc-opt.cpp - IR text in, passes, IR text out -----------------------===//
//
//   slc-opt [-passes=a,b,c | -pipeline=point] [-print-after-all]
//           [-print-after=NAME] [-verify-each] [-run] [file.slir | -] [-o out]
//
// Parses the IR, verifies it, runs the passes, verifies the result and prints it.
// Every problem is a diagnostic (with the IR text position when it has one) and
// exit status 1; dumps of -print-after* go to stderr.
//
//===----------------------------------------------------------------------===//

#include "driver/ToolOptions.h"
#include "ir/Interpreter.h"
#include "ir/Parser.h"
#include "ir/Printer.h"
#include "ir/Verifier.h"
#include "passes/PassManager.h"
#include "passes/Pipeline.h"

#include "llvm/Support/CommandLine.h"
#include "llvm/Support/FileSystem.h"
#include "llvm/Support/InitLLVM.h"
#include "llvm/Support/MemoryBuffer.h"
#include "llvm/Support/ToolOutputFile.h"
#include "llvm/Support/WithColor.h"

using namespace llvm;
using namespace slc;

namespace {
cl::OptionCategory Category("slc-opt options");
cl::opt<std::string> InputFile(cl::Positional, cl::desc("<input .slir>"), cl::init("-"),
                               cl::cat(Category));
cl::opt<std::string> OutputFile("o", cl::desc("Output file ('-' for stdout)"),
                                cl::value_desc("file"), cl::init("-"), cl::cat(Category));
cl::opt<std::string> PassList("passes", cl::desc("Comma-separated passes to run"),
                              cl::value_desc("a,b,c"), cl::cat(Category));
cl::opt<std::string> Pipeline("pipeline",
                              cl::desc("Run the pipeline of a mode: point, ia or aa"),
                              cl::value_desc("mode"), cl::cat(Category));
cl::opt<bool> PrintAfterAll("print-after-all", cl::desc("Print the IR after each pass"),
                            cl::cat(Category));
cl::list<std::string> PrintAfter("print-after", cl::desc("Print the IR after pass NAME"),
                                 cl::value_desc("NAME"), cl::CommaSeparated,
                                 cl::cat(Category));
cl::opt<bool> VerifyEach("verify-each", cl::desc("Verify the IR after each pass"),
                         cl::cat(Category));
cl::opt<bool> Run("run",
                  cl::desc("Instead of printing the IR, evaluate each function at one "
                           "point (ir/Interpreter.h) and print its stores"),
                  cl::cat(Category));
cl::opt<unsigned> RunSeed("run-seed", cl::desc("Seed of the made-up global inputs of -run"),
                          cl::init(0), cl::cat(Category));
cl::opt<bool> ListPasses("list-passes", cl::desc("List the available passes"),
                         cl::cat(Category));

int fail(const Twine &Msg) {
  WithColor::error(errs(), "slc-opt") << Msg << "\n";
  return 1;
}

/// Reports verifier findings; uses the IR text position of parsed ops when known,
/// else the op's source location, else only the function.
bool reportVerifier(const ir::Module &M, SourceMgr &SM, const ir::OpLocMap *Locs,
                    const char *When) {
  std::vector<ir::VerifierError> Errs = ir::verifyModule(M);
  for (const ir::VerifierError &E : Errs) {
    std::string Msg = ir::formatVerifierError(E);
    auto It = Locs && E.AtOp ? Locs->find(E.AtOp) : ir::OpLocMap::const_iterator();
    if (Locs && E.AtOp && It != Locs->end()) {
      SM.PrintMessage(It->second, SourceMgr::DK_Error, Msg);
      continue;
    }
    errs() << "error: " << When << ": ";
    if (E.AtOp && E.AtOp->loc().isValid())
      errs() << E.AtOp->loc().File << ":" << E.AtOp->loc().Line << ":"
             << E.AtOp->loc().Col << ": ";
    errs() << Msg << "\n";
  }
  return Errs.empty();
}

const driver::ToolArithOptions &ArithOpts() { return driver::toolArithOptions(Category); }

bool buildPasses(passes::PassManager &PM) {
  std::string Err;
  if (!Pipeline.empty()) {
    passes::ArithMode Mode;
    if (!passes::parseArithMode(Pipeline, Mode)) {
      fail("unknown mode '" + Pipeline + "' (expected point, ia or aa)");
      return false;
    }
    if (!PM.addPipeline(passes::pipelineString(Mode), Err)) {
      fail(Err);
      return false;
    }
  }
  if (!PM.addPipeline(PassList, Err)) {
    fail(Err);
    return false;
  }
  for (const std::string &Name : PrintAfter)
    if (!passes::lookupPass(Name)) {
      fail("unknown pass '" + Name + "' in -print-after");
      return false;
    }
  return true;
}
} // namespace

int main(int argc, char **argv) {
  InitLLVM X(argc, argv);
  ArithOpts(); // -deriv, -loop-cap (driver/ToolOptions.h)
  const driver::ToolPassOptions &PO = driver::toolPassOptions(Category);
  cl::HideUnrelatedOptions(Category);
  cl::ParseCommandLineOptions(argc, argv, "slc IR optimizer\n");
  if (ListPasses) {
    for (const passes::PassInfo &P : passes::registeredPasses())
      outs() << P.Name << "  " << P.Description << "\n";
    return 0;
  }

  passes::PassManagerOptions Opts;
  Opts.PrintAfterAll = PrintAfterAll;
  Opts.PrintAfter.assign(PrintAfter.begin(), PrintAfter.end());
  Opts.VerifyEach = VerifyEach;
  Opts.Pass = PO.get();
  passes::PassManager PM(Opts);
  if (!buildPasses(PM))
    return 1;

  ErrorOr<std::unique_ptr<MemoryBuffer>> Buf = MemoryBuffer::getFileOrSTDIN(InputFile);
  if (!Buf)
    return fail("cannot read '" + InputFile + "': " + Buf.getError().message());
  SourceMgr SM;
  unsigned ID = SM.AddNewSourceBuffer(std::move(*Buf), SMLoc());
  ir::OpLocMap Locs;
  std::unique_ptr<ir::Module> M = ir::parseModule(SM, ID, &Locs);
  if (!M || !reportVerifier(*M, SM, &Locs, "invalid IR"))
    return 1;

  // What the passes read of the configuration: the derivative method and the
  // loop cap from the options, the mode from -pipeline when given.
  ir::ArithConfig Config;
  Config.Deriv = ArithOpts().deriv();
  Config.LoopCap = ArithOpts().loopCap();
  if (!Pipeline.empty())
    ir::parseArithMode(Pipeline, Config.Mode);
  M->setConfig(Config);
  if (!PM.run(*M, errs(), errs()))
    return 1;
  if (!PM.passes().empty() && !reportVerifier(*M, SM, nullptr, "verifier failed after passes"))
    return 1;

  std::error_code EC;
  ToolOutputFile Out(OutputFile, EC, sys::fs::OF_Text);
  if (EC)
    return fail("cannot write '" + OutputFile + "': " + EC.message());
  if (Run)
    for (auto &F : M->funcs())
      Out.os() << "@" << F->name() << ":\n"
               << ir::formatRunResult(ir::runFunction(*M, *F, {}, RunSeed));
  else
    ir::printModule(*M, Out.os());
  Out.keep();
  return 0;
}
