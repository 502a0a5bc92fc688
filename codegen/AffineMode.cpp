//===- codegen/AffineMode.cpp - The affine-mode descriptors -----------------===//
//
// Affine mode (--mode=aa) evaluates a shader over an area on affine forms
// (slrt/affine.h through slrt/affine_k.h, noise_aa.h, the range section of
// slrt/abi.h). The emitted file starts with `#define SLRT_AA_K K`, which makes
// slrt_aa / slrt_aa3 the bounded type with K symbol slots (2, 4, 8) or, for K = 0,
// the full forms of the paper (one fresh symbol per nonaffine operation); with the
// mixed policy it adds `#define SLRT_AA_MIXED 1`, which makes them the mixed type
// slrt_amK (the bounded form plus an interval hull, slrt/affine_mixed_impl.h). Slot 0
// is e_u and slot 1 e_v (filled by the host); the emitter gives the other slots to
// values it chooses (docs/codegen.md, "Noise symbols"). The templates are the ones
// shared with interval mode (RangeTemplates.cpp) under the prefixes slrt_aa_ and
// slrt_aa3_.
//
//===----------------------------------------------------------------------===//

#include "codegen/ModeDescriptor.h"

namespace slc {
namespace codegen {

namespace {

ModeDescriptor makeAffine(int Symbols, bool Mixed) {
  ModeDescriptor D;
  D.Mode = ir::ArithMode::Affine;
  D.Name = "aa";
  D.AbiModeName = "SLRT_MODE_AA";
  D.Prefix = "slrt_aa_";
  D.TriplePrefix = "slrt_aa3_";
  D.FloatType = "slrt_aa";
  D.TripleType = "slrt_aa3";
  D.MatrixType = "slrt_amatrix_unsupported";
  D.BoolType = "slrt_abool_unsupported";
  D.ConditionsAreWeights = true;
  D.StateType = "slrt_aa_state";
  D.Preamble = "#define SLRT_AA_K " + std::to_string(Symbols) + "\n";
  if (Mixed)
    D.Preamble += "#define SLRT_AA_MIXED 1\n";
  D.AASymbols = Symbols;
  D.AAMixed = Mixed;
  addRangeTemplates(D);
  return D;
}

} // namespace

const ModeDescriptor *affineMode(int Symbols, bool Mixed) {
  static const ModeDescriptor Full = makeAffine(0, false), K2 = makeAffine(2, false),
                              K4 = makeAffine(4, false), K8 = makeAffine(8, false),
                              M2 = makeAffine(2, true), M4 = makeAffine(4, true),
                              M8 = makeAffine(8, true);
  switch (Symbols) {
  case 0: return Mixed ? nullptr : &Full;
  case 2: return Mixed ? &M2 : &K2;
  case 4: return Mixed ? &M4 : &K4;
  case 8: return Mixed ? &M8 : &K8;
  default: return nullptr;
  }
}

} // namespace codegen
} // namespace slc
