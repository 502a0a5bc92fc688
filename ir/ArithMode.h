//===- ir/ArithMode.h - The arithmetic the emitted code evaluates in -*- C++ -*-===//
//
// Point, interval (IA) or affine (AA) arithmetic: the mode the pass pipeline
// (passes/Pipeline.h) and the C emitter (codegen/ModeDescriptor.h) are chosen by.
// It lives in ir/ because both read it and neither may include the other
// (docs/architecture.md, "Layers").
//
//===----------------------------------------------------------------------===//

#ifndef SLC_IR_ARITHMODE_H
#define SLC_IR_ARITHMODE_H

#include "llvm/ADT/StringRef.h"

#include <iterator>

namespace slc {
namespace ir {

/// The arithmetic the emitted code evaluates in.
enum class ArithMode { Point, Interval, Affine };

/// Parses "point", "ia" or "aa"; false if unknown.
bool parseArithMode(llvm::StringRef Name, ArithMode &Mode);
/// "point", "ia", "aa".
const char *arithModeName(ArithMode M);

} // namespace ir
} // namespace slc

#endif // SLC_IR_ARITHMODE_H
