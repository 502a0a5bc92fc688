//===- frontend/Builtins.h - the RSL standard library as typed overloads -*- C++ -*-===//
//
// ir/BuiltinTable.h parses ir/Builtins.def and resolves calls; this file gives
// sema that table in the frontend's own types (frontend/Types.h): one
// BuiltinOverload per row, its return and parameter types converted (not parsed
// again), and resolveBuiltin() over the frontend's argument types. The resolution
// rules are stated in ir/BuiltinTable.h. Rows marked `internal` (calls only the
// lowering and the passes emit) keep their row index here but are never found by
// name: for sema they do not exist.
//
//===----------------------------------------------------------------------===//

#ifndef SLC_FRONTEND_BUILTINS_H
#define SLC_FRONTEND_BUILTINS_H

#include "frontend/Types.h"
#include "ir/BuiltinTable.h"

#include "llvm/ADT/ArrayRef.h"
#include "llvm/ADT/StringRef.h"

#include <string>
#include <vector>

namespace slc {

/// What a trailing `...` in a signature stands for.
using VarArgKind = ir::BuiltinVarArgs;

/// One line of Builtins.def, parsed.
struct BuiltinOverload : ir::BuiltinAttributes {
  /// Row of the line in Builtins.def (0-based); CallExpr::BuiltinIndex holds it.
  unsigned Index = 0;
  llvm::StringRef Name;
  /// The signature string as written ("float(point)").
  llvm::StringRef Signature;
  /// The category ("Math", "Noise", ...).
  llvm::StringRef Category;
  /// The raw attribute string.
  llvm::StringRef Attributes;

  Type Return;
  /// Fixed parameters; output/uniform/array as written (IsOutput, Det, ArraySize).
  std::vector<Type> Params;
  VarArgKind VarArgs = VarArgKind::None;

  /// "color noise(point)", as notes print a candidate.
  std::string prototype() const;
};

/// The whole table, parsed once on first use.
class BuiltinTable {
public:
  /// The process-wide table.
  static const BuiltinTable &get();

  /// Every overload in table order.
  llvm::ArrayRef<BuiltinOverload> all() const { return Overloads; }
  /// The overloads named \p Name in table order (empty when not a builtin).
  std::vector<const BuiltinOverload *> lookup(llvm::StringRef Name) const;
  /// True when \p Name is a builtin function.
  bool isBuiltin(llvm::StringRef Name) const { return !lookup(Name).empty(); }
  /// The overload on row \p Index, or null.
  const BuiltinOverload *byIndex(int Index) const;
  /// Lines of the table that could not be parsed (ir::BuiltinTable's; the unit
  /// tests require this to be empty).
  llvm::ArrayRef<std::string> malformedRows() const {
    return ir::BuiltinTable::get().malformedRows();
  }

private:
  BuiltinTable();
  std::vector<BuiltinOverload> Overloads;
};

/// The frontend type of signature type \p T, and back.
Type fromBuiltinType(const ir::BuiltinType &T);
ir::BuiltinType toBuiltinType(const Type &T);

/// Cost of passing an argument of type \p Arg for parameter \p Param
/// (ir::builtinArgumentCost), or -1 when it does not convert.
int argumentCost(const Type &Arg, const Type &Param);

/// The outcome of overload resolution, in overloads.
using BuiltinResolution = ir::BuiltinMatchOf<BuiltinOverload>;

/// Resolves a call of \p Name with arguments \p Args. \p Expected is the type the
/// context wants (null when it does not say).
BuiltinResolution resolveBuiltin(llvm::StringRef Name, llvm::ArrayRef<Type> Args,
                                 const Type *Expected);

/// Parses one signature string of Builtins.def into \p O (Return, Params, VarArgs)
/// with ir::parseBuiltinSignature. Returns false on a malformed signature.
bool parseBuiltinSignature(llvm::StringRef Sig, BuiltinOverload &O);

} // namespace slc

#endif // SLC_FRONTEND_BUILTINS_H
