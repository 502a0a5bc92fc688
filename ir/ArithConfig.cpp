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

const char *arithModeName(ArithMode M) {
  switch (M) {
  case ArithMode::Point: return "point";
  case ArithMode::Interval: return "ia";
  case ArithMode::Affine: return "aa";
  }
  return "?";
}

const char *aaPolicyName(AAPolicy P) {
  switch (P) {
  case AAPolicy::Mixed: return "mixed";
  case AAPolicy::Bounded: return "bounded";
  case AAPolicy::Full: return "full";
  }
  return "?";
}

llvm::Expected<ArithConfig> ArithConfig::parse(llvm::StringRef Mode,
                                               llvm::StringRef Policy, int Symbols,
                                               llvm::StringRef Slots,
                                               llvm::StringRef Deriv) {
  ArithConfig C;
  if (!Mode.empty() && !parseArithMode(Mode, C.Mode))
    return error("unknown arithmetic mode '" + Mode.str() + "' (expected point, ia or aa)");
  if (Policy == "mixed" || Policy.empty())
    C.Policy = AAPolicy::Mixed;
  else if (Policy == "bounded")
    C.Policy = AAPolicy::Bounded;
  else if (Policy == "full")
    C.Policy = AAPolicy::Full;
  else
    return error("unknown --aa-policy '" + Policy.str() +
                 "' (expected mixed, bounded or full)");
  if (Symbols != 0) {
    // The full policy has no slot count to check (slc has always accepted any).
    if (C.Policy != AAPolicy::Full && !validSymbols(Symbols))
      return error("--aa-symbols must be 2, 4 or 8 (got " + std::to_string(Symbols) + ")");
    C.Symbols = Symbols;
  }
  if (Slots == "fanout" || Slots.empty())
    C.Slots = SlotPolicy::FanOut;
  else if (Slots == "none")
    C.Slots = SlotPolicy::None;
  else
    return error("unknown --aa-slots '" + Slots.str() + "' (expected fanout or none)");
  if (Deriv == "dd" || Deriv.empty())
    C.Deriv = DerivMethod::DD;
  else if (Deriv == "ad")
    C.Deriv = DerivMethod::AD;
  else
    return error("unknown --deriv '" + Deriv.str() + "' (expected dd or ad)");
  return C;
}

std::string ArithConfig::str() const {
  std::string S = std::string("--mode=") + arithModeName(Mode);
  if (affine()) {
    S += std::string(" --aa-policy=") + aaPolicyName(Policy);
    if (Policy != AAPolicy::Full)
      S += " --aa-symbols=" + std::to_string(Symbols);
    S += Slots == SlotPolicy::None ? " --aa-slots=none" : " --aa-slots=fanout";
  }
  S += ad() ? " --deriv=ad" : " --deriv=dd";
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
