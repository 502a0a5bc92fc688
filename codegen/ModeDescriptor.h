//===- codegen/ModeDescriptor.h - An arithmetic mode for the emitter -*- C++ -*-===//
//
// The C emitter (codegen/EmitC.h) is one piece of code for every arithmetic mode;
// everything that differs between point, interval and affine evaluation is data
// in a ModeDescriptor:
//   - the C type names of varying float / triple / matrix / bool values (uniform
//     values are always plain double, slrt_vec3, slrt_matrix, int);
//   - the prefix of runtime functions ("slrt_" for point; "slrt_ia_", "slrt_aa_"
//     for the range modes), substituted for `@` in templates;
//   - whether conditions of varying `if`s are bools or weights;
//   - the pass pipeline the mode needs (passes/Pipeline.h);
//   - two template tables: ops keyed by "MNEMONIC.SHAPES" (shape letters f float,
//     t triple, m matrix, s string, b bool: "add.ft" is float + triple), and
//     builtins keyed by their IR symbol ("noise.fp"), filled from the Point and
//     Range columns of ir/Builtins.def (ir/BuiltinTable.h).
// Template syntax: `$0`..`$9` operand i; `$@k` operands k.. joined by ", ";
// `$#k` the number of operands from k; `$lenK` the array length of operand K;
// `$rK` result K (the call is then a statement writing its results through
// pointers); `@` the mode prefix; `$st` the state pointer.
// Adding a mode means adding one descriptor with its tables.
//
//===----------------------------------------------------------------------===//

#ifndef SLC_CODEGEN_MODEDESCRIPTOR_H
#define SLC_CODEGEN_MODEDESCRIPTOR_H

#include "ir/ArithConfig.h"

#include "llvm/ADT/StringMap.h"
#include "llvm/ADT/StringRef.h"

#include <string>

namespace slc {
namespace codegen {

/// Everything the emitter needs to know about one arithmetic mode.
struct ModeDescriptor {
  ir::ArithMode Mode;
  /// "point", "ia", "aa".
  const char *Name;
  /// The value of slrt_arith_mode in the descriptor ("SLRT_MODE_POINT").
  const char *AbiModeName;
  /// Prefix substituted for `@` in templates.
  const char *Prefix;
  /// C types of varying values.
  const char *FloatType, *TripleType, *MatrixType, *BoolType;
  /// True when varying conditions are weights in [0, 1] (range modes).
  bool ConditionsAreWeights;
  /// Range modes: prefix substituted for `@3` (triple functions, "slrt_ia3_").
  const char *TriplePrefix = "";
  /// C type of the entry point's state ("slrt_point_state", "slrt_ia_state").
  const char *StateType = "slrt_point_state";
  /// Lines emitted before the includes ("#define SLRT_AA_K 4").
  std::string Preamble;
  /// The value of the descriptor's aa_symbols (K, 0 = full, -1 = not AA).
  int AASymbols = -1;
  /// AA: true for the mixed types slrt_amK (form plus interval hull).
  bool AAMixed = false;
  /// Range modes: templates of builtins whose result is uniform but which read
  /// the range state (ambient()); consulted before the point table.
  llvm::StringMap<std::string> UniformBuiltinTemplates;

  /// True for the interval and affine modes.
  bool isRange() const { return ConditionsAreWeights; }
  /// Op templates keyed by "mnemonic.shapes".
  llvm::StringMap<std::string> OpTemplates;
  /// Builtin templates keyed by mangled name.
  llvm::StringMap<std::string> BuiltinTemplates;
};

/// The point-mode descriptor (ordinary double evaluation).
const ModeDescriptor &pointMode();

/// The interval-mode descriptor (slrt/interval.h, codegen/IntervalMode.cpp).
const ModeDescriptor &intervalMode();

/// The affine-mode descriptor for \p Symbols slots of the bounded policy (2, 4 or
/// 8) or the full policy (0) (slrt/affine_k.h, codegen/AffineMode.cpp), the mixed
/// type of that K when \p Mixed (K = 2, 4, 8 only); null for another count.
const ModeDescriptor *affineMode(int Symbols, bool Mixed = false);

/// The default number of bounded affine slots (--aa-symbols).
constexpr int DefaultAASymbols = ir::ArithConfig::DefaultSymbols;

/// The descriptor of \p Mode (affine: the default slot count), or null.
const ModeDescriptor *lookupMode(ir::ArithMode Mode);

/// The descriptor of configuration \p C (its mode, and in AA its policy and K),
/// or null when there is none (a K other than 2, 4 or 8).
const ModeDescriptor *modeFor(const ir::ArithConfig &C);

/// The op and builtin templates the interval and affine modes share (their
/// prefixes differ): codegen/RangeTemplates.cpp.
void addRangeTemplates(ModeDescriptor &D);

} // namespace codegen
} // namespace slc

#endif // SLC_CODEGEN_MODEDESCRIPTOR_H
