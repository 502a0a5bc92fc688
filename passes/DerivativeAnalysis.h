//===- DerivativeAnalysis.h - Which values need derivatives -----*- C++ -*-===//
//
// Marks the values whose derivatives some builtin consumes (OSL's `$derivs`
// marking): the derivative expansion (DerivativeExpansion.h) then evaluates exactly
// the marked values at the shifted points (dd) or with dual parts (ad).
//
// Requires: a verified module with consistent details (passes/Uniformity), ideally
//   inlined (a `call.func` is treated as depending on all its arguments).
// Preserves: everything; the analysis changes no IR. As a pass
//   (`derivative-analysis`) it only reports: `-deriv-stats` prints per function how
//   many values carry derivative information against all values, `-print-derivs`
//   lists the marked values by name. `-force-derivs` marks every varying value (the
//   upper bound, for tests of the expansion).
// Algorithm:
//   1. Seeds. Every `call @SYMBOL(...)` names a row of ir/Builtins.def
//      (ir/BuiltinTable.h): the row whose IR symbol it is (`noise.fp`, the
//      lowering's `texture.c`); IR written by hand with another suffix or none
//      (`Du.f`, `texture`) gets the overload of the name before the first '.'
//      that sema's resolution picks for the operand and result types. The
//      operands at the row's `deriv:i,j` positions are seeds; `derivglobals:s,t`
//      are recorded per function
//      as globals whose streams are needed even if the function never reads them.
//   2. Walk backward from the seeds through a worklist. A marked value marks:
//      - an op result: every operand of its op (data dependence);
//      - result i of an `if`: its condition and operand i of both yields (at a
//        shifted point the other branch may run, so the condition's streams are
//        needed: control dependence);
//      - result i of a loop or light op: iteration argument i;
//      - iteration argument i: its init, operand i of the body's yield, and the
//        loop's condition (the trip count at a shifted point differs), or the light
//        op's fixed operands;
//      - parameters and `global` reads are leaves.
//      Uniform values are never marked: their derivatives are zero and their value is
//      the same in every stream.
//   3. Repeat until the worklist is empty (every value is marked at most once).
// Why conservative: the marked set is closed under "is an input (data or control)
//   of"; a derivative of a value can only differ from zero through a varying input,
//   and every varying input of a marked value is marked, so no value whose
//   derivative (or shifted value) is needed is left out. It over-approximates only
//   where a marked value depends on something without an effect on its derivative
//   (an if's condition under `ad`, where derivatives are piecewise).
// Worked example (why the output of Du is not marked but its input is):
//   %P  = global P : varying point
//   %n  = call @noise(%P) : varying float
//   %a  = mul %n, %Ks : varying float
//   %d  = call @Du(%a) : varying float           // seed: operand 0 -> %a
//   %o  = add %d, %n : varying float              // consumes %d; nobody derives %o
//   Marked: %a (seed), then %n and %Ks -- %Ks is uniform: skipped --, then %P.
//   Not marked: %d (its value is needed, its derivative is not) and %o. `%n` is
//   marked although it is also used by %o: marking is per value, not per use, so the
//   expansion computes %n's streams once and both uses read the same %n.
//   A loop `for (s = 1; s > twice; s /= 2) turb += f(PP/s)` with Du(turb) after it
//   marks turb's iteration argument, hence its init, the yielded sum, f's operands,
//   s (through the yield), and the condition's operands `s` and `twice`.
//
//===----------------------------------------------------------------------===//

#ifndef SLC_PASSES_DERIVATIVEANALYSIS_H
#define SLC_PASSES_DERIVATIVEANALYSIS_H

#include "ir/IR.h"
#include "passes/PassManager.h"

#include "llvm/ADT/DenseSet.h"
#include "llvm/ADT/StringRef.h"

#include <set>
#include <string>
#include <vector>

namespace slc {
namespace passes {

/// What a builtin consumes derivatives of (from Builtins.def).
struct DerivativeUse {
  std::vector<unsigned> Args;       ///< Operand positions whose derivatives it needs.
  std::vector<std::string> Globals; ///< Globals whose derivatives it needs implicitly.
  bool any() const { return !Args.empty() || !Globals.empty(); }
};

/// The derivative use of call \p Call (an OpCode::Call op), from the row it names
/// (step 1 above); empty for builtins that consume no derivatives.
DerivativeUse derivativeUseOfCall(const ir::Op &Call);

/// The builtin name of a callee symbol: the part before the first '.'.
llvm::StringRef builtinBaseName(llvm::StringRef Callee);

/// Result of the analysis of one function.
struct DerivativeInfo {
  llvm::DenseSet<const ir::Value *> Marked;
  /// Globals whose streams builtins need implicitly (texture(name) needs s, t).
  std::set<std::string> ImplicitGlobals;
  unsigned NumValues = 0; ///< Parameters, op results and iteration arguments.
  bool isMarked(const ir::Value *V) const { return Marked.count(V) != 0; }
};

/// Runs the analysis on \p F (see the file comment); \p Force marks every varying
/// value.
DerivativeInfo analyzeDerivatives(ir::Func &F, bool Force);

/// Derivative counts of a module: marked values against all values.
struct DerivativeStats {
  unsigned Marked = 0, Values = 0;
};
DerivativeStats derivativeStats(ir::Module &M, bool Force);

/// The `derivative-analysis` pass: reports the marked values (\p Opts'
/// PrintDerivStats, PrintMarkedDerivs, with ForceDerivs applied); never changes \p M.
bool runDerivativeAnalysis(ir::Module &M, const PassOptions &Opts = {});

} // namespace passes
} // namespace slc

#endif // SLC_PASSES_DERIVATIVEANALYSIS_H
