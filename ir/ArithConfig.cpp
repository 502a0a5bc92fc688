//===- ir/ArithConfig.cpp - The arithmetic configuration of a build ------===//
//
// See ArithConfig.h. The one place where slc's arithmetic options are parsed and
// their error messages written.
//
//===----------------------------------------------------------------------===//

#include "ir/ArithConfig.h"

namespace slc {
namespace ir {

static llvm::Error error(const std::string &Msg) {
  return llvm::createStringError(llvm::inconvertibleErrorCode(), Msg);
}

/// The spellings of the enums, in enumerator order.
static const char *const PolicyNames[] = {"mixed", "bounded", "full"};
static const char *const SlotNames[] = {"fanout", "none"};
static const char *const DerivNames[] = {"dd", "ad"};

const char *aaPolicyName(AAPolicy P) { return PolicyNames[static_cast<unsigned>(P)]; }

/// \p Text as one of \p Names (the first when empty), or false.
template <class E, size_t N>
static bool lookup(llvm::StringRef Text, const char *const (&Names)[N], E &Out) {
  for (size_t I = 0; I < N; ++I)
    if (Text == Names[I] || (Text.empty() && I == 0)) {
      Out = static_cast<E>(I);
      return true;
    }
  return false;
}

llvm::Expected<ArithConfig> ArithConfig::parse(llvm::StringRef Mode,
                                               llvm::StringRef Policy, int Symbols,
                                               llvm::StringRef Slots,
                                               llvm::StringRef Deriv) {
  ArithConfig C;
  if (!Mode.empty() && !parseArithMode(Mode, C.Mode))
    return error("unknown arithmetic mode '" + Mode.str() + "' (expected point, ia or aa)");
  if (!lookup(Policy, PolicyNames, C.Policy))
    return error("unknown --aa-policy '" + Policy.str() +
                 "' (expected mixed, bounded or full)");
  if (Symbols != 0) {
    // The full policy has no slot count to check (slc has always accepted any).
    if (C.Policy != AAPolicy::Full && !validSymbols(Symbols))
      return error("--aa-symbols must be 2, 4 or 8 (got " + std::to_string(Symbols) + ")");
    C.Symbols = Symbols;
  }
  if (!lookup(Slots, SlotNames, C.Slots))
    return error("unknown --aa-slots '" + Slots.str() + "' (expected fanout or none)");
  if (!lookup(Deriv, DerivNames, C.Deriv))
    return error("unknown --deriv '" + Deriv.str() + "' (expected dd or ad)");
  return C;
}

std::string ArithConfig::str() const {
  std::string S = std::string("--mode=") + arithModeName(Mode);
  if (affine()) {
    S += std::string(" --aa-policy=") + aaPolicyName(Policy);
    if (Policy != AAPolicy::Full)
      S += " --aa-symbols=" + std::to_string(Symbols);
    S += std::string(" --aa-slots=") + SlotNames[static_cast<unsigned>(Slots)];
  }
  S += std::string(" --deriv=") + DerivNames[static_cast<unsigned>(Deriv)];
  if (Mode != ArithMode::Point)
    S += " --loop-cap=" + std::to_string(LoopCap);
  return S;
}

int ArithConfig::abiSymbols() const {
  if (!affine())
    return -1;
  return Policy == AAPolicy::Full ? 0 : Symbols;
}

} // namespace ir
} // namespace slc
