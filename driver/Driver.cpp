//===- driver/Driver.cpp - the slc compilation pipeline --------------------===//
//
// Stage sequencing and output for one slc run.
//
//===----------------------------------------------------------------------===//

#include "driver/Driver.h"
#include "frontend/ASTDump.h"
#include "frontend/Lexer.h"
#include "frontend/Parser.h"

#include "llvm/Support/FileSystem.h"
#include "llvm/Support/ToolOutputFile.h"
#include "llvm/Support/WithColor.h"

namespace slc {

bool preprocessFile(CompilerSession &Session, llvm::StringRef Input,
                    const PreprocessorOptions &Opts) {
  Session.Preprocessed = runPreprocessor(Input, Opts, Session.Files, Session.Diags);
  Session.MainBuffer = Session.Files.getOrLoad(Input);
  return Session.Preprocessed != nullptr;
}

bool parsePreprocessed(CompilerSession &Session, llvm::StringRef Text) {
  unsigned ErrorsBefore = Session.Diags.getNumErrors();
  // A copy of the preprocessed text gives tokens without a line marker a location.
  unsigned Fallback = Session.Files.addBuffer(Text, "<preprocessed>");
  Lexer Lex(Text, Session.Files, Session.Diags, Fallback);
  Parser P(Lex, Session.Diags);
  Session.TU = P.parseTranslationUnit();
  return Session.Diags.getNumErrors() == ErrorsBefore;
}

bool runSemanticAnalysis(TranslationUnit &TU, CompilerSession &Session) {
  return checkTranslationUnit(TU, Session.Diags, &Session.Sema);
}

bool runFrontend(CompilerSession &Session, const DriverOptions &Opts) {
  Session.Diags.setErrorLimit(Opts.ErrorLimit);
  if (!preprocessFile(Session, Opts.InputFile, Opts.Preprocessor))
    return false;
  bool Ok = parsePreprocessed(Session, Session.Preprocessed->getBuffer());
  // Parse, then check: semantic analysis only sees a syntactically valid AST.
  if (Ok && !Session.Diags.hasErrors() && !Opts.ParseOnly)
    Ok = runSemanticAnalysis(*Session.TU, Session);
  return Ok && !Session.Diags.hasErrors();
}

static void printErrorCount(const DiagnosticsEngine &Diags) {
  unsigned N = Diags.getNumErrors();
  if (N == 0)
    return;
  llvm::errs() << N << (N == 1 ? " error" : " errors") << " generated.\n";
}

static bool writeOutput(const DriverOptions &Opts, DiagnosticsEngine &Diags,
                        llvm::function_ref<void(llvm::raw_ostream &)> Write) {
  std::error_code EC;
  llvm::ToolOutputFile Out(Opts.OutputFile, EC, llvm::sys::fs::OF_Text);
  if (EC) {
    Diags.error(llvm::SMLoc(),
                "cannot open output file '" + Opts.OutputFile + "': " + EC.message());
    return false;
  }
  Write(Out.os());
  Out.keep();
  return true;
}

/// Runs the back end into a buffer and writes the output only when it succeeded,
/// so a failed compile leaves no partial output file.
static bool runBackendStage(CompilerSession &Session, const DriverOptions &Opts,
                            BackendFn Backend) {
  std::string Text;
  llvm::raw_string_ostream OS(Text);
  if (!Backend(Session, Opts, OS))
    return false;
  return writeOutput(Opts, Session.Diags, [&](llvm::raw_ostream &Out) { Out << OS.str(); });
}

int runDriver(const DriverOptions &Opts, BackendFn Backend) {
  CompilerSession Session;
  Session.Diags.setErrorLimit(Opts.ErrorLimit);
  if (Opts.PreprocessOnly) {
    bool Ok = preprocessFile(Session, Opts.InputFile, Opts.Preprocessor) &&
              !Session.Diags.hasErrors() &&
              writeOutput(Opts, Session.Diags, [&](llvm::raw_ostream &OS) {
                OS << Session.Preprocessed->getBuffer();
              });
    printErrorCount(Session.Diags);
    return Ok ? 0 : 1;
  }
  bool Ok = runFrontend(Session, Opts);
  bool FrontendOnly = Opts.SyntaxOnly || Opts.DumpAST || Opts.ParseOnly;
  if (Ok && !FrontendOnly && Backend)
    runBackendStage(Session, Opts, Backend);
  if (Opts.DumpAST && Session.TU)
    writeOutput(Opts, Session.Diags, [&](llvm::raw_ostream &OS) {
      dumpAST(*Session.TU, Session.SM, Session.MainBuffer, OS);
    });
  printErrorCount(Session.Diags);
  return Session.Diags.hasErrors() ? 1 : 0;
}

} // namespace slc
