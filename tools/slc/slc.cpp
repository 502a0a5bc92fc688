//===- tools/slc/slc.cpp - the slc command line ------------------------------===//
//
// Command-line parsing for slc with llvm::cl; all the work is slc::runDriver
// (driver/Driver.h). Options follow clang's spelling where one exists. -deriv,
// -loop-cap and the derivative passes' debugging switches (-force-derivs,
// -deriv-stats, -print-derivs) are the tools' shared options
// (driver/ToolOptions.h); -stats is LLVM's, which --help shows with slc's own.
//
//===----------------------------------------------------------------------===//

#include "driver/Backend.h"
#include "driver/Driver.h"
#include "driver/ToolOptions.h"

#include "llvm/ADT/Statistic.h"
#include "llvm/Config/llvm-config.h"
#include "llvm/Support/CommandLine.h"
#include "llvm/Support/InitLLVM.h"
#include "llvm/Support/raw_ostream.h"

#ifndef SLC_VERSION_STRING
#define SLC_VERSION_STRING "0.1.0"
#endif

namespace cl = llvm::cl;

static cl::OptionCategory SlcCategory("slc options");

static cl::opt<std::string> InputFile(cl::Positional, cl::desc("<input.sl>"),
                                      cl::Required, cl::cat(SlcCategory));
static cl::opt<std::string> OutputFile("o", cl::desc("Write output to <file>"),
                                       cl::value_desc("file"), cl::init("-"),
                                       cl::cat(SlcCategory));
static cl::list<std::string> IncludeDirs("I", cl::Prefix,
                                         cl::desc("Add <dir> to the include path"),
                                         cl::value_desc("dir"), cl::cat(SlcCategory));
static cl::list<std::string> Defines("D", cl::Prefix,
                                     cl::desc("Define <macro> (NAME or NAME=VALUE)"),
                                     cl::value_desc("macro"), cl::cat(SlcCategory));
static cl::opt<bool> PreprocessOnly("E", cl::desc("Only run the preprocessor"),
                                    cl::cat(SlcCategory));
static cl::opt<bool> SyntaxOnly("fsyntax-only",
                                cl::desc("Only parse and check, produce no output"),
                                cl::cat(SlcCategory));
static cl::opt<bool> DumpAST("ast-dump", cl::desc("Print the AST"),
                             cl::cat(SlcCategory));
static cl::opt<bool> ParseOnly("parse-only",
                               cl::desc("Stop after parsing (no semantic analysis)"),
                               cl::cat(SlcCategory));
static cl::opt<unsigned> ErrorLimit(
    "ferror-limit", cl::desc("Stop after <n> errors (0 = no limit, default 20)"),
    cl::value_desc("n"), cl::init(20), cl::cat(SlcCategory));

static cl::opt<std::string> Mode("mode",
                                 cl::desc("Arithmetic of the emitted C: point, ia "
                                          "(intervals) or aa (affine forms)"),
                                 cl::value_desc("mode"), cl::init("point"),
                                 cl::cat(SlcCategory));
static cl::opt<std::string>
    AAPolicy("aa-policy",
             cl::desc("AA: mixed (bounded forms plus interval hulls, default), bounded "
                      "(K slots + error radius) or full (a fresh noise symbol per "
                      "nonaffine op)"),
             cl::value_desc("policy"), cl::init("mixed"), cl::cat(SlcCategory));
static cl::opt<int> AASymbols("aa-symbols",
                              cl::desc("AA mixed and bounded: symbol slots K (2, 4 or 8; default 4)"),
                              cl::value_desc("K"), cl::init(4), cl::cat(SlcCategory));
static cl::opt<std::string>
    AASlots("aa-slots",
            cl::desc("AA bounded: which values get slots 2..K-1: fanout (default) or none"),
            cl::value_desc("policy"), cl::init("fanout"), cl::cat(SlcCategory));
static cl::opt<bool> EmitIR("emit-ir", cl::desc("Print the IR after the pass pipeline"),
                            cl::cat(SlcCategory));
static cl::opt<bool> EmitIRUnopt("emit-ir-unopt",
                                 cl::desc("Print the IR straight from the lowering"),
                                 cl::cat(SlcCategory));
static cl::opt<std::string> Passes("passes",
                                   cl::desc("Run these passes instead of the mode's "
                                            "pipeline (comma-separated)"),
                                   cl::value_desc("a,b,c"), cl::cat(SlcCategory));
static cl::opt<bool> PrintAfterAll("print-after-all",
                                   cl::desc("Print the IR after each pass"),
                                   cl::cat(SlcCategory));
static cl::list<std::string> PrintAfter("print-after",
                                        cl::desc("Print the IR after pass <name>"),
                                        cl::value_desc("name"), cl::cat(SlcCategory));
static cl::opt<bool> VerifyEach("verify-each", cl::desc("Verify the IR after each pass"),
                                cl::cat(SlcCategory));

static void printVersion(llvm::raw_ostream &OS) {
  OS << "slc " << SLC_VERSION_STRING << " (LLVM " << LLVM_VERSION_STRING << ")\n";
}

/// Options registered by LLVM that belong in slc's --help: put into slc's
/// category so HideUnrelatedOptions keeps them.
static void showLibraryOptions() {
  llvm::StringMap<cl::Option *> &Opts = cl::getRegisteredOptions();
  for (const char *Name : {"stats"}) {
    auto It = Opts.find(Name);
    if (It == Opts.end())
      continue;
    It->second->addCategory(SlcCategory);
    It->second->setHiddenFlag(cl::NotHidden);
    if (llvm::StringRef(Name) == "stats") // slc's own statistics, not LLVM's
      It->second->setDescription("Print IR statistics after lowering and after the "
                                 "pipeline: ops, values (varying, carrying "
                                 "derivatives), derivative reads");
  }
}

int main(int Argc, char **Argv) {
  llvm::InitLLVM X(Argc, Argv);
  showLibraryOptions();
  const slc::driver::ToolArithOptions &AO = slc::driver::toolArithOptions(SlcCategory);
  const slc::driver::ToolPassOptions &PO = slc::driver::toolPassOptions(SlcCategory);
  cl::HideUnrelatedOptions(SlcCategory);
  cl::SetVersionPrinter(printVersion);
  cl::ParseCommandLineOptions(Argc, Argv,
                              "slc: RenderMan Shading Language compiler to interval "
                              "and affine arithmetic C\n");
  slc::DriverOptions Opts;
  Opts.InputFile = InputFile;
  Opts.OutputFile = OutputFile;
  Opts.Preprocessor.IncludeDirs = IncludeDirs;
  Opts.Preprocessor.Defines = Defines;
  Opts.PreprocessOnly = PreprocessOnly;
  Opts.SyntaxOnly = SyntaxOnly;
  Opts.DumpAST = DumpAST;
  Opts.ParseOnly = ParseOnly;
  Opts.ErrorLimit = ErrorLimit;
  Opts.Mode = Mode;
  Opts.AAPolicy = AAPolicy;
  Opts.AASymbols = AASymbols;
  Opts.AASlots = AASlots;
  Opts.Deriv = AO.derivName();
  Opts.LoopCap = AO.loopCap();
  Opts.EmitIR = EmitIR;
  Opts.EmitIRUnopt = EmitIRUnopt;
  Opts.Passes = Passes;
  Opts.PrintAfterAll = PrintAfterAll;
  Opts.PrintAfter = PrintAfter;
  Opts.VerifyEach = VerifyEach;
  Opts.Pass = PO.get();
  // -stats is LLVM's own option (registered by the Support library); slc reads it.
  Opts.Stats = llvm::AreStatisticsEnabled();
  return slc::runDriver(Opts, slc::driver::runBackend);
}
