//===- frontend/Globals.h - predefined shading globals per shader kind -*- C++ -*-===//
//
// The shading globals (P, N, Ci, ...) of each RSL shader kind with their types and
// read/write permissions, from the table in ir/Globals.def, and the predefined
// constant PI. Sema declares these names in the outermost scope of a shader and
// of every function, checks accesses against the kind, and records which globals
// each shader reads and writes.
//
//===----------------------------------------------------------------------===//

#ifndef SLC_FRONTEND_GLOBALS_H
#define SLC_FRONTEND_GLOBALS_H

#include "frontend/AST.h"

#include "llvm/ADT/ArrayRef.h"
#include "llvm/ADT/StringRef.h"

namespace slc {

/// How a shader kind may use a global.
enum class GlobalAccess : uint8_t {
  None,            ///< Not defined in this kind.
  Read,            ///< Read only.
  ReadWrite,       ///< Readable and writable.
  ReadInLighting,  ///< Read only, and only inside illuminance.
};

/// One row of Globals.def.
struct GlobalVar {
  /// Row of the table; VarRefExpr::GlobalIndex holds it.
  unsigned Index;
  llvm::StringRef Name;
  /// Base type and detail (uniform or varying).
  Type Ty;
  /// Access per ShaderKind, indexed by static_cast<int>(ShaderKind).
  GlobalAccess Access[5];

  GlobalAccess accessIn(ShaderKind K) const { return Access[static_cast<int>(K)]; }
  /// True when some shader kind defines this global (functions may use it).
  bool existsInAnyKind() const;
  /// True when some shader kind may write it.
  bool writableInAnyKind() const;
};

/// Every global in table order.
llvm::ArrayRef<GlobalVar> allGlobals();
/// The global named \p Name, or null.
const GlobalVar *findGlobal(llvm::StringRef Name);
/// The global on row \p Index, or null.
const GlobalVar *globalByIndex(int Index);

/// VarRefExpr::GlobalIndex of the predefined constant PI (a uniform float): one
/// past the last row of Globals.def.
int piGlobalIndex();
/// The value of PI.
constexpr double PiValue = 3.14159265358979323846;

} // namespace slc

#endif // SLC_FRONTEND_GLOBALS_H
