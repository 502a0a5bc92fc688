//===- driver/ToolOptions.h - Arithmetic options the tools share -*- C++ -*-===//
//
// The command-line options that every tool which compiles shaders takes the same
// way: -deriv=dd|ad and -loop-cap=N (slc, slc-opt, slsample), and the derivative
// passes' debugging switches -force-derivs, -deriv-stats, -print-derivs (slc,
// slc-opt). Each tool registers them in its own option category by calling
// toolArithOptions / toolPassOptions before parsing the command line, and copies
// their values into its configuration (DriverOptions, LoaderOptions, the module's
// ArithConfig, the PassManager's passes::PassOptions): no pass reads a
// command-line option.
//
//===----------------------------------------------------------------------===//

#ifndef SLC_DRIVER_TOOLOPTIONS_H
#define SLC_DRIVER_TOOLOPTIONS_H

#include "ir/ArithConfig.h"
#include "passes/PassManager.h"

#include "llvm/Support/CommandLine.h"

namespace slc::driver {

/// The parsed values (valid after llvm::cl::ParseCommandLineOptions).
struct ToolArithOptions {
  const llvm::cl::opt<ir::DerivMethod> *Deriv;
  const llvm::cl::opt<unsigned> *LoopCap;
  ir::DerivMethod deriv() const { return *Deriv; }
  /// "dd" or "ad", as ArithConfig::parse and LoaderOptions spell it.
  const char *derivName() const { return deriv() == ir::DerivMethod::AD ? "ad" : "dd"; }
  unsigned loopCap() const { return *LoopCap; }
};

/// Registers -deriv and -loop-cap in \p Cat on the first call (later calls return
/// the same options).
const ToolArithOptions &toolArithOptions(llvm::cl::OptionCategory &Cat);

/// -force-derivs, -deriv-stats, -print-derivs.
struct ToolPassOptions {
  const llvm::cl::opt<bool> *ForceDerivs, *DerivStats, *PrintDerivs;
  /// The values as the passes take them (valid after parsing).
  passes::PassOptions get() const;
};

/// Registers the derivative passes' switches in \p Cat on the first call.
const ToolPassOptions &toolPassOptions(llvm::cl::OptionCategory &Cat);

} // namespace slc::driver

#endif // SLC_DRIVER_TOOLOPTIONS_H
