//===- ArithConfigTest.cpp - the arithmetic configuration value ------------===//
//
// ir/ArithConfig.h: slc's option spellings parse into the value, bad ones are
// errors naming the option, str() prints options that parse back to the same
// value, and the descriptor encodings come from it.
//
//===----------------------------------------------------------------------===//

#include "ir/ArithConfig.h"

#include <gtest/gtest.h>

using namespace slc::ir;

namespace {

ArithConfig parsed(llvm::StringRef Mode, llvm::StringRef Policy, int K,
                   llvm::StringRef Slots, llvm::StringRef Deriv) {
  auto C = ArithConfig::parse(Mode, Policy, K, Slots, Deriv);
  EXPECT_TRUE(bool(C)) << llvm::toString(C.takeError());
  return C ? *C : ArithConfig();
}

std::string error(llvm::StringRef Mode, llvm::StringRef Policy, int K,
                  llvm::StringRef Slots, llvm::StringRef Deriv) {
  auto C = ArithConfig::parse(Mode, Policy, K, Slots, Deriv);
  if (C)
    return "";
  return llvm::toString(C.takeError());
}

TEST(ArithConfig, DefaultsAndSpellings) {
  ArithConfig D = parsed("", "", 0, "", "");
  EXPECT_EQ(D.Mode, ArithMode::Point);
  EXPECT_EQ(D.Policy, AAPolicy::Mixed);
  EXPECT_EQ(D.Symbols, 4);
  EXPECT_EQ(D.Slots, SlotPolicy::FanOut);
  EXPECT_EQ(D.Deriv, DerivMethod::DD);
  EXPECT_EQ(D.abiSymbols(), -1);
  ArithConfig A = parsed("aa", "bounded", 8, "none", "ad");
  EXPECT_EQ(A.Mode, ArithMode::Affine);
  EXPECT_EQ(A.Policy, AAPolicy::Bounded);
  EXPECT_EQ(A.Symbols, 8);
  EXPECT_EQ(A.Slots, SlotPolicy::None);
  EXPECT_TRUE(A.ad());
  EXPECT_FALSE(A.mixed());
  EXPECT_EQ(A.abiSymbols(), 8);
  EXPECT_EQ(A.str(),
            "--mode=aa --aa-policy=bounded --aa-symbols=8 --aa-slots=none --deriv=ad "
            "--loop-cap=64");
  EXPECT_EQ(parsed("aa", "full", 0, "", "").abiSymbols(), 0);
  EXPECT_TRUE(parsed("aa", "mixed", 2, "", "").mixed());
  EXPECT_EQ(parsed("ia", "", 0, "", "").str(), "--mode=ia --deriv=dd --loop-cap=64");
  EXPECT_EQ(parsed("point", "", 0, "", "ad").str(), "--mode=point --deriv=ad");
}

TEST(ArithConfig, BadSpellingsNameTheOption) {
  EXPECT_EQ(error("fast", "", 0, "", ""),
            "unknown arithmetic mode 'fast' (expected point, ia or aa)");
  EXPECT_EQ(error("aa", "lots", 0, "", ""),
            "unknown --aa-policy 'lots' (expected mixed, bounded or full)");
  EXPECT_EQ(error("aa", "bounded", 3, "", ""), "--aa-symbols must be 2, 4 or 8 (got 3)");
  EXPECT_EQ(error("aa", "", 0, "all", ""),
            "unknown --aa-slots 'all' (expected fanout or none)");
  EXPECT_EQ(error("aa", "", 0, "", "xy"), "unknown --deriv 'xy' (expected dd or ad)");
  // The full policy has no slot count to check.
  EXPECT_EQ(error("aa", "full", 3, "", ""), "");
}

TEST(ArithConfig, PrintedOptionsParseBack) {
  for (const char *Mode : {"point", "ia", "aa"})
    for (const char *Policy : {"mixed", "bounded", "full"})
      for (int K : {2, 4, 8})
        for (const char *Slots : {"fanout", "none"})
          for (const char *Deriv : {"dd", "ad"}) {
            ArithConfig C = parsed(Mode, Policy, K, Slots, Deriv);
            // Read the options back out of str().
            std::string S = C.str();
            auto Opt = [&](const std::string &Name) -> std::string {
              size_t P = S.find("--" + Name + "=");
              if (P == std::string::npos)
                return "";
              P += Name.size() + 3;
              return S.substr(P, S.find(' ', P) - P);
            };
            std::string KText = Opt("aa-symbols");
            ArithConfig Back = parsed(Opt("mode"), Opt("aa-policy"),
                                      KText.empty() ? 0 : std::stoi(KText),
                                      Opt("aa-slots"), Opt("deriv"));
            EXPECT_EQ(Back.str(), S);
            EXPECT_EQ(Back.abiSymbols(), C.abiSymbols()) << S;
            EXPECT_EQ(Back.mixed(), C.mixed()) << S;
            EXPECT_EQ(Back.ad(), C.ad()) << S;
          }
}

} // namespace
