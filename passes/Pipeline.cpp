//===- Pipeline.cpp - The pass pipeline of each arithmetic mode ------------===//
//
// Why this order: inlining first, so every later pass sees whole shaders; the
// uniform/varying analysis next, since branch simplification and folding are
// stated for uniform conditions; then the cleanup trio, repeated once because
// folding exposes dead branches and dead branches expose equal expressions.
// Under -deriv=ad the lowering leaves the derivatives as calls, so the point
// pipeline appends the derivative passes that the range pipelines always run.
//
//===----------------------------------------------------------------------===//

#include "passes/Pipeline.h"

namespace slc {
namespace passes {

std::vector<std::string> pipelineFor(ArithMode Mode) {
  std::vector<std::string> P = {"inline",           "uniformity", "constfold",
                                "simplify-branches", "cse",        "dce",
                                "constfold",        "simplify-branches", "dce",
                                "uniformity"};
  switch (Mode) {
  case ArithMode::Point:
    // Points need only the derivatives made explicit (the C emitter evaluates
    // ifs and loops as is).
    P.insert(P.end(), {"derivative-analysis", "derivative-expansion", "uniformity",
                       "constfold", "cse", "dce"});
    break;
  case ArithMode::Interval:
  case ArithMode::Affine:
    // Range arithmetic: make derivatives explicit, then turn varying loops and
    // ifs into weighted forms (loops first: their exit tests are varying ifs of
    // their own). simplify-branches must not run after if-conversion.
    // Last, the latency-first order of each straight-line stretch (the emitted C
    // keeps it).
    P.insert(P.end(), {"derivative-analysis", "derivative-expansion", "uniformity",
                       "cse", "loop-conversion", "if-conversion", "uniformity",
                       "constfold", "cse", "dce", "schedule"});
    break;
  }
  return P;
}

std::string pipelineString(ArithMode Mode) {
  std::string S;
  for (const std::string &Name : pipelineFor(Mode))
    S += (S.empty() ? "" : ",") + Name;
  return S;
}

} // namespace passes
} // namespace slc
