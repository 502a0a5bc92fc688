//===- PassManager.h - Running named passes over a module -------*- C++ -*-===//
//
// Passes are listed once in Passes.def. A PassManager holds a sequence of them,
// runs it over a module, optionally printing the module after all or some passes
// (to the dump stream, each dump headed "// -----// IR Dump After NAME //----- //")
// and verifying it after each one (QBE-style re-checking between passes).
//
//===----------------------------------------------------------------------===//

#ifndef SLC_PASSES_PASSMANAGER_H
#define SLC_PASSES_PASSMANAGER_H

#include "ir/IR.h"

#include "llvm/ADT/StringRef.h"
#include "llvm/Support/raw_ostream.h"

#include <functional>
#include <string>
#include <vector>

namespace slc {
namespace passes {

/// The choices of single passes for one compilation, handed to every pass by the
/// PassManager (the arithmetic configuration is the module's: ir::Module::config).
/// They are the derivative passes' debugging switches (slc / slc-opt
/// -force-derivs, -deriv-stats, -print-derivs, registered by driver/ToolOptions.h).
struct PassOptions {
  bool ForceDerivs = false;      ///< derivative analysis marks every varying value.
  bool PrintDerivStats = false;  ///< derivative-analysis prints the counts.
  bool PrintMarkedDerivs = false; ///< derivative-analysis lists the marked values.
  /// Where derivative-analysis prints (stderr when null).
  llvm::raw_ostream *Report = nullptr;
  llvm::raw_ostream &report() const { return Report ? *Report : llvm::errs(); }
};

/// A pass's entry point as the PassManager calls it.
using PassRunner = std::function<bool(ir::Module &, const PassOptions &)>;
/// Entry points take the module, and the options when they have any.
inline PassRunner passRunner(bool (*Fn)(ir::Module &)) {
  return [Fn](ir::Module &M, const PassOptions &) { return Fn(M); };
}
inline PassRunner passRunner(bool (*Fn)(ir::Module &, const PassOptions &)) { return Fn; }

/// A registered pass.
struct PassInfo {
  const char *Name;
  const char *Description;
  PassRunner Run;
};

/// All passes of Passes.def, in table order.
const std::vector<PassInfo> &registeredPasses();
/// The pass called \p Name, or null.
const PassInfo *lookupPass(llvm::StringRef Name);

/// Instrumentation options (slc-opt's and slc's -print-after-all, -print-after=,
/// -verify-each) and the options the passes receive.
struct PassManagerOptions {
  bool PrintAfterAll = false;
  std::vector<std::string> PrintAfter;
  bool VerifyEach = false;
  PassOptions Pass;
};

/// Runs a sequence of passes.
class PassManager {
public:
  explicit PassManager(PassManagerOptions Opts = {}) : Opts(std::move(Opts)) {}

  /// Appends pass \p Name; false (and \p Err set) if there is no such pass.
  bool addPass(llvm::StringRef Name, std::string &Err);
  /// Appends a comma-separated list such as "inline,cse,dce".
  bool addPipeline(llvm::StringRef List, std::string &Err);
  const std::vector<const PassInfo *> &passes() const { return Passes; }

  /// Runs the passes in order. Dumps go to \p Dump; verifier failures under
  /// VerifyEach are written to \p Errs and stop the run (returns false).
  bool run(ir::Module &M, llvm::raw_ostream &Dump, llvm::raw_ostream &Errs);

private:
  bool shouldPrintAfter(llvm::StringRef Name) const;

  PassManagerOptions Opts;
  std::vector<const PassInfo *> Passes;
};

/// Prints a pass's warning to stderr in one format for every pass:
/// `warning: PASS: file:line:col: in @func: MSG` (the location when \p O has one).
void passWarning(llvm::StringRef Pass, const ir::Func &F, const ir::Op *O,
                 const std::string &Msg);

} // namespace passes
} // namespace slc

#endif // SLC_PASSES_PASSMANAGER_H
