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
  if (!passes::parseArithMode(Opts.Mode, Backend.Mode))
    return makeError("unknown mode '" + Opts.Mode + "' (point, ia or aa)");
  if (Opts.AASymbols)
    Backend.AASymbols = Opts.AASymbols;
  if (Opts.AAPolicy == "full")
    Backend.AASymbols = 0, Backend.AAMixed = false;
  else if (Opts.AAPolicy == "bounded" || Opts.AAPolicy == "mixed")
    Backend.AAMixed = Opts.AAPolicy == "mixed";
  else if (!Opts.AAPolicy.empty())
    return makeError("unknown --aa-policy '" + Opts.AAPolicy +
                     "' (expected mixed, bounded or full)");
  if (Backend.AASymbols != 0 && Backend.AASymbols != 2 && Backend.AASymbols != 4 &&
      Backend.AASymbols != 8)
    return makeError("--aa-symbols must be 2, 4 or 8 (got " +
                     std::to_string(Backend.AASymbols) + ")");
  if (!Opts.Deriv.empty() && Opts.Deriv != "dd" && Opts.Deriv != "ad")
    return makeError("unknown --deriv '" + Opts.Deriv + "' (expected dd or ad)");
  Backend.DerivAD = Opts.Deriv.empty() ? passes::derivativeOptions().UseAD
                                       : Opts.Deriv == "ad";
  if (Opts.AASlots == "none")
    Backend.AASlots = codegen::SlotPolicy::None;
  else if (Opts.AASlots == "fanout")
    Backend.AASlots = codegen::SlotPolicy::FanOut;
  else if (!Opts.AASlots.empty())
    return makeError("unknown --aa-slots '" + Opts.AASlots + "' (fanout or none)");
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
