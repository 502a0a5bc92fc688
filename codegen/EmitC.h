//===- codegen/EmitC.h - The C emitter ----------------------------*- C++ -*-===//
//
// Emits one C99 translation unit for one shader Func of an IR module, driven by a
// ModeDescriptor (docs/codegen.md). The C includes only slrt/*.h headers and
// exports one `const slrt_shader_desc slc_shader_<name>` (slrt/abi.h): the
// parameter block struct and table, the globals read and written, whether the
// derivative neighbours are needed, and the entry point `<name>_eval`.
//
// Requires: a verified module whose user functions are inlined (no call.func).
// Each SSA value becomes one C local; `if` becomes `if`, `loop` a `for (;;)` with
// the condition region and a `break`, light ops loops over the host's lights.
//
//===----------------------------------------------------------------------===//

#ifndef SLC_CODEGEN_EMITC_H
#define SLC_CODEGEN_EMITC_H

#include "codegen/ModeDescriptor.h"
#include "ir/ArithConfig.h"
#include "ir/IR.h"

#include "llvm/Support/raw_ostream.h"

#include <string>
#include <vector>

namespace slc {
namespace codegen {

/// How the bounded affine policy gives out the slots after e_u and e_v
/// (ir/ArithConfig.h): None, no value gets a slot and every approximation error
/// goes into the error radius; FanOut, the varying nonaffine float values outside
/// loops with the largest fan-out (docs/codegen.md, "Noise symbols").
using ir::SlotPolicy;

/// Options of one emission.
struct EmitOptions {
  /// The arithmetic configuration (its mode and AA types are the descriptor's,
  /// modeFor): the slot policy, and the derivative method (ad: the descriptor's
  /// deriv_mode is 1, at_du / at_dv are the partial derivatives of the globals,
  /// read by `input.du` / `input.dv`).
  ir::ArithConfig Arith;
  /// When set, receives warnings (constructs emitted soundly but uselessly wide).
  std::vector<std::string> *Warnings = nullptr;
};

/// Emits shader \p F as C for \p Mode to \p OS. Returns false and sets \p Err when
/// the function uses something the mode has no template for.
bool emitShaderC(const ir::Func &F, const ModeDescriptor &Mode, llvm::raw_ostream &OS,
                 std::string &Err);
bool emitShaderC(const ir::Func &F, const ModeDescriptor &Mode, const EmitOptions &Opts,
                 llvm::raw_ostream &OS, std::string &Err);

/// The C identifier of the shader's descriptor, "slc_shader_<name>".
std::string descriptorSymbol(const ir::Func &F);

} // namespace codegen
} // namespace slc

#endif // SLC_CODEGEN_EMITC_H
