//===- codegen/IntervalMode.cpp - The interval-mode descriptor --------------===//
//
// Interval mode (--mode=ia) evaluates a shader over an area of parameter space
// on rigorous intervals (slrt/interval.h, interval3.h, noise_ia.h and the range
// section of slrt/abi.h). Varying floats are slrt_interval, varying triples
// slrt_interval3; uniform values stay double / slrt_vec3. The templates are the
// ones shared with affine mode (RangeTemplates.cpp) under the prefixes slrt_ia_
// and slrt_ia3_. This is the baseline affine arithmetic is compared with.
//
//===----------------------------------------------------------------------===//

#include "codegen/ModeDescriptor.h"

namespace slc {
namespace codegen {

namespace {

ModeDescriptor makeInterval() {
  ModeDescriptor D;
  D.Mode = ir::ArithMode::Interval;
  D.Name = "ia";
  D.AbiModeName = "SLRT_MODE_IA";
  D.Prefix = "slrt_ia_";
  D.TriplePrefix = "slrt_ia3_";
  D.FloatType = "slrt_interval";
  D.TripleType = "slrt_interval3";
  D.MatrixType = "slrt_imatrix_unsupported";
  D.BoolType = "slrt_ibool_unsupported";
  D.ConditionsAreWeights = true;
  D.StateType = "slrt_ia_state";
  D.Preamble = "";
  D.AASymbols = -1;
  addRangeTemplates(D);
  return D;
}

} // namespace

const ModeDescriptor &intervalMode() {
  static const ModeDescriptor D = makeInterval();
  return D;
}

} // namespace codegen
} // namespace slc
