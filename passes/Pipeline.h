//===- Pipeline.h - The pass pipeline of each arithmetic mode ---*- C++ -*-===//
//
// One readable function says which passes run, in which order, for each arithmetic
// mode. Later stages (derivative analysis and expansion, if-conversion, loop
// conversion) extend the interval and affine pipelines here.
//
//===----------------------------------------------------------------------===//

#ifndef SLC_PASSES_PIPELINE_H
#define SLC_PASSES_PIPELINE_H

#include "ir/ArithMode.h"

#include "llvm/ADT/StringRef.h"

#include <string>
#include <vector>

namespace slc {
namespace passes {

/// The arithmetic modes (ir/ArithMode.h), spelled here as the passes see them.
using ir::ArithMode;
using ir::parseArithMode;

/// The pass names to run for \p Mode, in order (the argument to
/// PassManager::addPipeline when joined with commas). Every pipeline expands the
/// derivative builtins, which the lowering leaves as calls (derivative-analysis,
/// then derivative-expansion by the module's method, dd or ad).
std::vector<std::string> pipelineFor(ArithMode Mode);

/// pipelineFor joined with commas.
std::string pipelineString(ArithMode Mode);

} // namespace passes
} // namespace slc

#endif // SLC_PASSES_PIPELINE_H
