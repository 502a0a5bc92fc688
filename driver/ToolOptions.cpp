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

} // namespace slc::driver
