//===- driver/Driver.h - the slc compilation pipeline ----------*- C++ -*-===//
//
// What `slc` does with one input file, independent of command-line parsing (which
// lives in tools/slc): preprocess, lex and parse, then check (semantic analysis),
// then whatever stage the options ask for. Later stages (IR, passes, C emission)
// extend DriverOptions and runDriver() here.
//
// The one place where "parse, then check" happens is runFrontend(); the check is
// runSemanticAnalysis(), the hook semantic analysis plugs into.
//
//===----------------------------------------------------------------------===//

#ifndef SLC_DRIVER_DRIVER_H
#define SLC_DRIVER_DRIVER_H

#include "frontend/AST.h"
#include "ir/ArithConfig.h"
#include "frontend/Sema.h"
#include "frontend/Diagnostics.h"
#include "frontend/Preprocessor.h"
#include "frontend/SourceFiles.h"
#include "passes/PassManager.h"

#include "llvm/Support/MemoryBuffer.h"
#include "llvm/Support/SourceMgr.h"

#include <memory>
#include <string>
#include <vector>

namespace slc {

/// Options of one slc run (filled from the command line by tools/slc).
struct DriverOptions {
  std::string InputFile;
  /// Output file; "-" is stdout.
  std::string OutputFile = "-";
  PreprocessorOptions Preprocessor;
  /// -E: print the preprocessed text and stop.
  bool PreprocessOnly = false;
  /// -fsyntax-only: parse and check, produce no output.
  bool SyntaxOnly = false;
  /// -ast-dump: print the (checked) AST.
  bool DumpAST = false;
  /// -parse-only: stop after parsing, without semantic analysis (tests the parser
  /// alone; -ast-dump then shows no types).
  bool ParseOnly = false;
  /// -ferror-limit=N (0 = no limit).
  unsigned ErrorLimit = 20;

  // --- back end (lowering, passes, C emission; driver/Backend.h) -------------
  /// --mode=point|ia|aa.
  std::string Mode = "point";
  /// --aa-policy=bounded|full (AA: fixed slots + error radius, or the paper's
  /// fresh symbol per nonaffine op).
  std::string AAPolicy = "mixed";
  /// --aa-symbols=K: slots of the bounded policy (2, 4 or 8).
  int AASymbols = 4;
  /// --aa-slots=fanout|none: how the bounded policy gives out slots 2..K-1.
  std::string AASlots = "fanout";
  /// -deriv=dd|ad and -loop-cap=N (driver/ToolOptions.h).
  std::string Deriv = "dd";
  unsigned LoopCap = ir::ArithConfig::DefaultLoopCap;
  /// -emit-ir: print the IR after the pipeline instead of C.
  bool EmitIR = false;
  /// -emit-ir-unopt: print the IR straight from the lowering.
  bool EmitIRUnopt = false;
  /// -passes=a,b,c: replaces the mode's pipeline.
  std::string Passes;
  /// -print-after-all, -print-after=NAME, -verify-each (the pass manager's).
  bool PrintAfterAll = false;
  std::vector<std::string> PrintAfter;
  bool VerifyEach = false;
  /// -force-derivs, -deriv-stats, -print-derivs (driver/ToolOptions.h).
  passes::PassOptions Pass;
  /// -stats: print IR statistics to stderr.
  bool Stats = false;
};

class CompilerSession;

/// The back end the driver runs after a successful check when no frontend-only
/// option was given: writes C (or IR) for \p Opts to \p Out and returns false
/// after reporting errors. tools/slc installs driver::runBackend here, so the
/// frontend library does not depend on the code generator.
using BackendFn = bool (*)(CompilerSession &Session, const DriverOptions &Opts,
                           llvm::raw_ostream &Out);

/// Everything one compilation of one file owns: the original files, diagnostics,
/// the preprocessed text and the AST. Keep it alive as long as the AST is used
/// (locations point into its SourceMgr).
class CompilerSession {
public:
  explicit CompilerSession(llvm::raw_ostream &DiagOS = llvm::errs())
      : Diags(SM, DiagOS), Files(SM, Diags) {}
  CompilerSession(const CompilerSession &) = delete;
  CompilerSession &operator=(const CompilerSession &) = delete;

  llvm::SourceMgr SM;
  DiagnosticsEngine Diags;
  SourceFiles Files;
  /// clang -E output (with line markers); null before preprocessing or on failure.
  std::unique_ptr<llvm::MemoryBuffer> Preprocessed;
  /// SourceMgr buffer of the main input file (0 if it could not be read).
  unsigned MainBuffer = 0;
  std::unique_ptr<TranslationUnit> TU;
  /// What semantic analysis recorded (globals read and written, externs).
  SemaInfo Sema;
};

/// Preprocesses \p Input into Session.Preprocessed. Returns false on error.
bool preprocessFile(CompilerSession &Session, llvm::StringRef Input,
                    const PreprocessorOptions &Opts);

/// Lexes and parses \p Text (preprocessed output with line markers) into
/// Session.TU. Returns false if any error was reported.
bool parsePreprocessed(CompilerSession &Session, llvm::StringRef Text);

/// Semantic analysis: checks \p TU, annotates it (types, declarations, builtin
/// overloads) and fills Session.Sema. Called once, after a parse without errors.
/// Returns false on error.
bool runSemanticAnalysis(TranslationUnit &TU, CompilerSession &Session);

/// Preprocess, parse, then check: the frontend of every slc mode. Returns false if
/// any error was reported.
bool runFrontend(CompilerSession &Session, const DriverOptions &Opts);

/// Runs slc as \p Opts ask. Returns the process exit status (0 ok, 1 error).
/// \p Backend (may be null) produces the output after the frontend.
int runDriver(const DriverOptions &Opts, BackendFn Backend = nullptr);

} // namespace slc

#endif // SLC_DRIVER_DRIVER_H
