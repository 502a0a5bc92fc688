//===- driver/ToolOptions.h - Arithmetic options the tools share -*- C++ -*-===//
//
// The command-line options that every tool which compiles shaders takes the same
// way (slc, slc-opt, slsample): -deriv=dd|ad and -loop-cap=N. Each tool registers
// them in its own option category by calling toolArithOptions before parsing the
// command line, and copies their values into its configuration (DriverOptions,
// LoaderOptions, the module's ArithConfig): no pass reads a command-line option
// for them.
//
//===----------------------------------------------------------------------===//

#ifndef SLC_DRIVER_TOOLOPTIONS_H
#define SLC_DRIVER_TOOLOPTIONS_H

#include "ir/ArithConfig.h"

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

} // namespace slc::driver

#endif // SLC_DRIVER_TOOLOPTIONS_H
