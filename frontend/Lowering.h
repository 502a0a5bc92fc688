//===- frontend/Lowering.h - AST to slc IR ------------------------*- C++ -*-===//
//
// The one entry point of the AST -> IR lowering (docs/lowering.md). It takes a
// translation unit that parsed and checked without errors and builds one IR Func
// per shader, in the structured SSA form of ir/IR.h:
//   - RSL variables, parameters and writable globals become SSA values tracked per
//     "slot"; assignments inside if/loop/light regions leave the region as results
//     (yield), so the IR has no memory;
//   - user functions are inlined at their call sites (RSL has no recursion), with
//     `return` lowered to a flag and a result slot;
//   - break/continue (with levels) and return become flags threaded through the
//     regions, the statements after a possible jump are guarded by them;
//   - builtins become `call @name.SIG` with the mangled overload name (below),
//     except those with an IR op of their own (xcomp, setcomp, transform, ...) and
//     filterstep over its argument's own width, which stays the call
//     `filterstep.fff_(edge, s[, "width", w])`; the derivative builtins (Du, Dv,
//     Deriv, area, calculatenormal) stay calls too: the derivative-expansion pass
//     expands them in every mode (passes/DerivativeExpansion.h).
// Constructs without a point-mode meaning get an error diagnostic at their location
// and the result is null.
//
//===----------------------------------------------------------------------===//

#ifndef SLC_FRONTEND_LOWERING_H
#define SLC_FRONTEND_LOWERING_H

#include "frontend/AST.h"
#include "frontend/Builtins.h"
#include "frontend/Diagnostics.h"
#include "frontend/Sema.h"
#include "ir/IR.h"

#include <memory>
#include <string>

namespace slc {

/// Lowers every shader of \p TU (checked by sema, which filled \p Info) to a Func
/// of a new Module. Returns null after reporting at least one error to \p Diags.
std::unique_ptr<ir::Module> lowerTranslationUnit(const TranslationUnit &TU,
                                                 const SemaInfo &Info,
                                                 DiagnosticsEngine &Diags);

/// The stable name of a builtin overload in the IR, `NAME.SIG`
/// (ir::mangleBuiltin states the scheme): float noise(point) = `noise.fp`.
std::string mangleBuiltin(const BuiltinOverload &O);

/// How the lowering treats a builtin overload (one place for LowerCall.cpp and the
/// tests that check every `Call` overload has an implementation in each mode).
enum class BuiltinLowering {
  Call,        ///< `call @NAME.SIG(...)`, implemented by the mode's runtime
  Op,          ///< an IR op: xcomp/setcomp/comp -> extract/insert, transforms
  Derivative,  ///< a call the derivative-expansion pass expands, never emitted (Du,
               ///< Dv, Deriv, area, calculatenormal; filterstep over its own width
               ///< as `filterstep.fff_`)
  Texture,     ///< `call @texture.f(name, channel, s, t)` and friends
  Unsupported, ///< no point-mode meaning yet: a diagnostic (unsupportedReason)
  Renderer,    ///< needs a renderer: a diagnostic
  Nothing,     ///< no effect on any output (printf): lowered to nothing
};

/// The treatment of \p O.
BuiltinLowering classifyBuiltin(const BuiltinOverload &O);

/// Why a builtin classified Unsupported cannot be lowered (for the diagnostic).
const char *unsupportedReason(llvm::StringRef Name);

} // namespace slc

#endif // SLC_FRONTEND_LOWERING_H
