//===- ir/ArithMode.cpp - The arithmetic the emitted code evaluates in ----===//

#include "ir/ArithMode.h"

namespace slc {
namespace ir {

static const char *const ModeNames[] = {"point", "ia", "aa"};

const char *arithModeName(ArithMode M) { return ModeNames[static_cast<unsigned>(M)]; }

bool parseArithMode(llvm::StringRef Name, ArithMode &Mode) {
  for (unsigned I = 0; I < std::size(ModeNames); ++I)
    if (Name == ModeNames[I]) {
      Mode = static_cast<ArithMode>(I);
      return true;
    }
  return false;
}

} // namespace ir
} // namespace slc
