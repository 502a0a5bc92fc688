//===- SamplerTestSupport.h - shared helpers of the sampler tests ---------===//
//
// example() / input(): paths of examples/NAME.sl and of the slsample lit tests'
// Inputs/NAME.sl; baseOptions(): loader options with the examples' include folder
// and the soundness tests' shader cache (the same C text is built once for all).
//
// The random-shader property tests (RandomLightTest.cpp, DifferenceTest.cpp) run
// checkSoundness over many generated shaders: SoundnessTally prints one line per
// check (with its violations) and the totals, and asserts what every such test
// asserts at the end: zero violations, and that the check was not vacuous (most
// point values are numbers, most cells bounded).
//
//===----------------------------------------------------------------------===//

#ifndef SLC_TESTSUITE_SAMPLER_SAMPLERTESTSUPPORT_H
#define SLC_TESTSUITE_SAMPLER_SAMPLERTESTSUPPORT_H

#include "sampler/Soundness.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace slc::sampler::test {

inline std::string example(const std::string &Name) {
  return std::string(SLC_SAMPLER_EXAMPLES) + "/" + Name + ".sl";
}
inline std::string input(const std::string &Name) {
  return std::string(SLC_SAMPLER_TEST_INPUTS) + "/" + Name + ".sl";
}
inline LoaderOptions baseOptions() {
  LoaderOptions L;
  L.IncludeDirs = {std::string(SLC_SAMPLER_EXAMPLES) + "/include"};
  L.CacheDir = ::testing::TempDir() + "slc-soundness-cache";
  return L;
}

struct SoundnessTally {
  uint64_t Checks = 0, Cells = 0, Values = 0, Violations = 0, NaNs = 0, Unbounded = 0;

  /// Adds one check, printed as "Label: ..." with its first violations.
  void add(const SoundnessResult &R, const std::string &Label) {
    ++Checks;
    Cells += R.Cells;
    Values += R.PointValues;
    Violations += R.Violations;
    NaNs += R.NaNPointValues;
    Unbounded += R.UnboundedCells;
    std::printf("%s: %llu values, %llu violations, %llu NaN, %llu unbounded cells, mean "
                "Ci width %.3g\n",
                Label.c_str(), (unsigned long long)R.PointValues,
                (unsigned long long)R.Violations, (unsigned long long)R.NaNPointValues,
                (unsigned long long)R.UnboundedCells, R.MeanCiWidth);
    for (const std::string &E : R.Examples)
      std::printf("  violation: %s\n", E.c_str());
  }

  /// Prints the totals as "What: ..." and checks them.
  void finish(const std::string &What) const {
    std::printf("%s: %llu checks, %llu cells, %llu point values, %llu violations, %llu "
                "NaN point values, %llu unbounded cells\n",
                What.c_str(), (unsigned long long)Checks, (unsigned long long)Cells,
                (unsigned long long)Values, (unsigned long long)Violations,
                (unsigned long long)NaNs, (unsigned long long)Unbounded);
    EXPECT_EQ(Violations, 0u);
    EXPECT_LT(NaNs, Values / 4);
    EXPECT_LT(Unbounded, Cells / 2);
  }
};

} // namespace slc::sampler::test

#endif // SLC_TESTSUITE_SAMPLER_SAMPLERTESTSUPPORT_H
