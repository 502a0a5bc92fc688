//===- driver/Backend.h - Lower, optimise and emit a file --------*- C++ -*-===//
//
// The back half of slc in one call, used by the driver and by bench/compile:
// AST (checked) -> IR (frontend/Lowering.h) -> verify -> the mode's pass pipeline
// (passes/Pipeline.h) -> C (EmitC.h) for the chosen arithmetic mode.
// Diagnostics go through the DiagnosticsEngine.
//
//===----------------------------------------------------------------------===//

#ifndef SLC_DRIVER_BACKEND_H
#define SLC_DRIVER_BACKEND_H

#include "frontend/AST.h"
#include "frontend/Diagnostics.h"
#include "driver/Driver.h"
#include "frontend/Sema.h"
#include "passes/PassManager.h"
#include "passes/Pipeline.h"
#include "codegen/EmitC.h"

#include "llvm/Support/raw_ostream.h"

namespace slc {
namespace driver {

/// What the back end should produce.
struct BackendOptions {
  /// Mode, AA policy and K, slot policy, derivative method (ir/ArithConfig.h).
  /// With ad derivatives the lowering leaves the derivative builtins as calls, the
  /// pipeline's derivative-expansion runs the ad expansion, and the descriptor's
  /// deriv_mode is 1 (at_du / at_dv hold the partial derivatives of the globals).
  ir::ArithConfig Arith;
  /// Print the IR after the pipeline instead of C.
  bool EmitIR = false;
  /// Print the IR straight from the lowering (before any pass) instead of C.
  bool EmitIRUnopt = false;
  /// Comma-separated pass list replacing the mode's pipeline ("" = the mode's).
  std::string Passes;
  /// -print-after-all, -print-after=, -verify-each.
  passes::PassManagerOptions PassOptions;
  /// Where pass dumps go (stderr when null).
  llvm::raw_ostream *DumpStream = nullptr;
  /// Run the IR verifier after lowering (always on in tests).
  bool Verify = true;
  /// Print IR statistics (ops, values, varying values, derivative stream reads)
  /// after lowering and after the pipeline to stderr.
  bool Stats = false;
};

/// Lowers \p TU, verifies, runs the mode's pipeline (or Opts.Passes) and emits C
/// (or IR) to \p Out. Returns false after
/// reporting an error (unsupported mode, construct or builtin).
bool compileToC(const TranslationUnit &TU, const SemaInfo &Info, DiagnosticsEngine &Diags,
                const BackendOptions &Opts, llvm::raw_ostream &Out);

/// The driver's back end (driver/Driver.h BackendFn): parses the arithmetic
/// options (--mode, --aa-policy, --aa-symbols, --aa-slots, -deriv) into an
/// ir::ArithConfig and runs compileToC on the session's checked AST.
bool runBackend(CompilerSession &Session, const DriverOptions &Opts,
                llvm::raw_ostream &Out);

} // namespace driver
} // namespace slc

#endif // SLC_DRIVER_BACKEND_H
