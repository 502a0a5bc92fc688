//===- driver/ToolOptions.cpp - Arithmetic options the tools share --------===//
//
// See ToolOptions.h.
//
//===----------------------------------------------------------------------===//

#include "driver/ToolOptions.h"

namespace slc::driver {

namespace cl = llvm::cl;

const ToolArithOptions &toolArithOptions(cl::OptionCategory &Cat) {
  static cl::opt<ir::DerivMethod> Deriv(
      "deriv", cl::desc("Derivative expansion: dd (divided differences, default) or ad"),
      cl::value_desc("dd|ad"), cl::init(ir::DerivMethod::DD),
      cl::values(
          clEnumValN(ir::DerivMethod::DD, "dd", "divided differences over du, dv (RenderMan)"),
          clEnumValN(ir::DerivMethod::AD, "ad", "forward-mode automatic differentiation")),
      cl::cat(Cat));
  static cl::opt<unsigned> LoopCap(
      "loop-cap",
      cl::desc("Iterations after which a loop on a range condition stops (default 64)"),
      cl::init(ir::ArithConfig::DefaultLoopCap), cl::cat(Cat));
  static const ToolArithOptions Opts{&Deriv, &LoopCap};
  return Opts;
}

passes::PassOptions ToolPassOptions::get() const {
  passes::PassOptions P;
  P.ForceDerivs = *ForceDerivs;
  P.PrintDerivStats = *DerivStats;
  P.PrintMarkedDerivs = *PrintDerivs;
  return P;
}

const ToolPassOptions &toolPassOptions(cl::OptionCategory &Cat) {
  static cl::opt<bool> ForceDerivs(
      "force-derivs", cl::desc("Mark every varying value as needing derivatives"),
      cl::cat(Cat));
  static cl::opt<bool> DerivStats(
      "deriv-stats", cl::desc("Print how many values carry derivative information"),
      cl::cat(Cat));
  static cl::opt<bool> PrintDerivs(
      "print-derivs", cl::desc("List the values the derivative analysis marks"),
      cl::cat(Cat));
  static const ToolPassOptions Opts{&ForceDerivs, &DerivStats, &PrintDerivs};
  return Opts;
}

} // namespace slc::driver
