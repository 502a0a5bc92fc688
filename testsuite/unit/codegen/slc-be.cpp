//===- testsuite/unit/codegen/slc-be.cpp - back-end test driver -------------===//
//
// A small driver for the back end's lit tests until tools/slc takes the options
// (--mode=point|ia|aa, -emit-ir, -o): preprocess, parse, check, then
// driver::compileToC. Usage: slc-be [--mode=M] [-emit-ir] [-I dir] [-o out] file.sl
//
//===----------------------------------------------------------------------===//

#include "driver/Backend.h"
#include "driver/Driver.h"
#include "frontend/Sema.h"

#include "llvm/Support/FileSystem.h"
#include "llvm/Support/raw_ostream.h"

#include <string>

using namespace slc;

int main(int Argc, char **Argv) {
  DriverOptions Opts;
  driver::BackendOptions BOpts;
  std::string Out = "-";
  for (int I = 1; I < Argc; ++I) {
    std::string A = Argv[I];
    if (A.rfind("--mode=", 0) == 0) {
      std::string M = A.substr(7);
      if (M == "point" || M == "ia" || M == "aa") {
        BOpts.Arith.Mode = M == "point" ? passes::ArithMode::Point
                     : M == "ia"  ? passes::ArithMode::Interval
                                  : passes::ArithMode::Affine;
      } else {
        llvm::errs() << "slc-be: error: unknown mode '" << A.substr(7) << "'\n";
        return 1;
      }
    } else if (A == "-emit-ir") {
      BOpts.EmitIR = true;
    } else if (A == "-emit-ir-unopt") {
      BOpts.EmitIRUnopt = true;
    } else if (A.rfind("-passes=", 0) == 0) {
      BOpts.Passes = A.substr(8);
    } else if (A == "-print-after-all") {
      BOpts.PassOptions.PrintAfterAll = true;
    } else if (A == "-verify-each") {
      BOpts.PassOptions.VerifyEach = true;
    } else if (A == "-o" && I + 1 < Argc) {
      Out = Argv[++I];
    } else if (A == "-I" && I + 1 < Argc) {
      Opts.Preprocessor.IncludeDirs.push_back(Argv[++I]);
    } else {
      Opts.InputFile = A;
    }
  }
  if (BOpts.Arith.Mode != passes::ArithMode::Point && !BOpts.EmitIR && !BOpts.EmitIRUnopt) {
    llvm::errs() << "slc-be: error: --mode=" << (BOpts.Arith.Mode == passes::ArithMode::Interval
                                                      ? "ia" : "aa")
                 << " is not implemented yet\n";
    return 1;
  }
  CompilerSession S;
  if (!preprocessFile(S, Opts.InputFile, Opts.Preprocessor))
    return 1;
  if (!parsePreprocessed(S, S.Preprocessed->getBuffer()))
    return 1;
  SemaInfo Info;
  if (!checkTranslationUnit(*S.TU, S.Diags, &Info))
    return 1;
  std::string Text;
  llvm::raw_string_ostream OS(Text);
  if (!driver::compileToC(*S.TU, Info, S.Diags, BOpts, OS))
    return 1;
  std::error_code EC;
  llvm::raw_fd_ostream File(Out, EC, llvm::sys::fs::OF_Text);
  if (EC) {
    llvm::errs() << "slc-be: error: cannot write '" << Out << "': " << EC.message() << "\n";
    return 1;
  }
  File << OS.str();
  return 0;
}
