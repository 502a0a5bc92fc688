//===- ir/ArithConfig.h - The arithmetic configuration of a build -*- C++ -*-===//
//
// One value for everything that says how a shader is compiled for an arithmetic:
// the mode (point, IA, AA), the AA policy (mixed, bounded, full), the bounded
// types' symbol count K, how the slots after e_u and e_v are given out, and the
// derivative method (divided differences or forward-mode AD), the loop cap of
// the range modes. It is parsed and
// validated from slc's option spellings in one place (parse), printed in one
// place (str), and handed as a value to the pass pipeline, the passes (through the
// module: ir::Module::config) and the emitter (codegen::modeFor, EmitOptions).
// The descriptor's encodings (aa_symbols -1 / 0 / K, aa_mixed, deriv_mode) are
// made from it at the ABI boundary only (abiSymbols).
//
//===----------------------------------------------------------------------===//

#ifndef SLC_IR_ARITHCONFIG_H
#define SLC_IR_ARITHCONFIG_H

#include "ir/ArithMode.h"

#include "llvm/ADT/StringRef.h"
#include "llvm/Support/Error.h"

#include <string>

namespace slc {
namespace ir {

/// AA: the affine type family. Mixed: the bounded form of K slots plus an interval
/// hull (slrt_amK); Bounded: the form alone (slrt_aaK); Full: the paper's fresh
/// symbol per nonaffine operation (slrt_aaf).
enum class AAPolicy { Mixed, Bounded, Full };
/// AA bounded: how the slots after e_u and e_v are given out (codegen/EmitC.h).
enum class SlotPolicy { FanOut, None };
/// How Du, Dv, calculatenormal, area, ... are computed.
enum class DerivMethod { DD, AD };

struct ArithConfig {
  ArithMode Mode = ArithMode::Point;
  AAPolicy Policy = AAPolicy::Mixed;
  /// K of the bounded and mixed types: 2, 4 or 8 (unused by Full and outside AA).
  int Symbols = 4;
  SlotPolicy Slots = SlotPolicy::FanOut;
  DerivMethod Deriv = DerivMethod::DD;
  /// IA and AA: iterations after which a loop on a range condition stops, its
  /// results then the whole real line (passes/LoopConversion.h).
  unsigned LoopCap = DefaultLoopCap;

  static constexpr int DefaultSymbols = 4;
  static constexpr unsigned DefaultLoopCap = 64;
  /// Whether \p K is a bounded slot count (2, 4 or 8).
  static bool validSymbols(int K) { return K == 2 || K == 4 || K == 8; }

  /// From slc's option spellings: --mode (point, ia, aa), --aa-policy (mixed,
  /// bounded, full), --aa-symbols (2, 4, 8), --aa-slots (fanout, none), --deriv (dd,
  /// ad). An empty string or Symbols == 0 keeps the default. The error names the
  /// option and what it accepts.
  static llvm::Expected<ArithConfig> parse(llvm::StringRef Mode, llvm::StringRef Policy,
                                           int Symbols, llvm::StringRef Slots,
                                           llvm::StringRef Deriv);

  /// The options that give this configuration back, e.g. "--mode=aa
  /// --aa-policy=mixed --aa-symbols=4 --aa-slots=fanout --deriv=dd --loop-cap=64"
  /// (the AA options only in AA, the loop cap only in IA and AA).
  std::string str() const;

  bool affine() const { return Mode == ArithMode::Affine; }
  bool mixed() const { return affine() && Policy == AAPolicy::Mixed; }
  bool ad() const { return Deriv == DerivMethod::AD; }
  /// The descriptor's aa_symbols: K, 0 for the full policy, -1 outside AA.
  int abiSymbols() const;
};

/// "mixed", "bounded", "full".
const char *aaPolicyName(AAPolicy P);

} // namespace ir
} // namespace slc

#endif // SLC_IR_ARITHCONFIG_H
