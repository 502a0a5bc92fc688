//===- ir/ArithMode.cpp - The arithmetic the emitted code evaluates in ----===//

#include "ir/ArithMode.h"

namespace slc {
namespace ir {

bool parseArithMode(llvm::StringRef Name, ArithMode &Mode) {
  if (Name == "point")
    Mode = ArithMode::Point;
  else if (Name == "ia")
    Mode = ArithMode::Interval;
  else if (Name == "aa")
    Mode = ArithMode::Affine;
  else
    return false;
  return true;
}

} // namespace ir
} // namespace slc
