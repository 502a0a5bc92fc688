//===- driver/CompileFile.cpp - .sl to C inside the process ---------------===//
//
// See CompileFile.h.
//
//===----------------------------------------------------------------------===//

#include "driver/CompileFile.h"

#include "driver/Backend.h"
#include "driver/Driver.h"
#include "frontend/Sema.h"
#include "passes/DerivativeAnalysis.h"

#include "llvm/Support/raw_ostream.h"

namespace slc::driver {

static llvm::Error makeError(const llvm::Twine &Msg) {
  return llvm::createStringError(llvm::inconvertibleErrorCode(), Msg);
}

llvm::Expected<std::string> compileFileToC(const std::string &SlPath,
                                           const FileCompileOptions &Opts) {
  BackendOptions Backend;
  llvm::Expected<ir::ArithConfig> Arith = ir::ArithConfig::parse(
      Opts.Mode, Opts.AAPolicy, Opts.AASymbols, Opts.AASlots, Opts.Deriv);
  if (!Arith)
    return Arith.takeError();
  Backend.Arith = *Arith;
  Backend.Arith.LoopCap = Opts.LoopCap;
  PreprocessorOptions Pre;
  Pre.IncludeDirs = Opts.IncludeDirs;
  Pre.Defines = Opts.Defines;
  CompilerSession Session(llvm::errs());
  auto Failed = [&]() { return makeError("shader '" + SlPath + "' did not compile"); };
  if (!preprocessFile(Session, SlPath, Pre))
    return Failed();
  if (!parsePreprocessed(Session, Session.Preprocessed->getBuffer()))
    return Failed();
  SemaInfo Info;
  if (!checkTranslationUnit(*Session.TU, Session.Diags, &Info))
    return Failed();
  std::string Text;
  llvm::raw_string_ostream OS(Text);
  if (!compileToC(*Session.TU, Info, Session.Diags, Backend, OS))
    return Failed();
  OS.flush();
  return Text;
}

} // namespace slc::driver
