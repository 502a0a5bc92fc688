//===- BakeConsistencyTest.cpp - baked range textures vs Monte Carlo -------===//
//
// The issue's test "a baked AA texture of each example is consistent with point
// sampling": for every example surface shader (examples/*.sl) that slc builds in
// the range mode, a 32x32 bake of its AA build (and of its IA build) over the
// default scene, and a Monte Carlo bake of the same grid with its point build (16
// random points per cell, MonteCarloShader), through the sampler library
// (runSampler, two threads); in every pixel and channel the Monte Carlo min and
// max must lie inside the range bake's bounds (checkBakeConsistency, no
// tolerance). Also for plastic lit by the compiled narrow spotlight (cone edge
// across the sphere, sampler/RangeLight.h), and for matte lit by the two-cone light
// of issue 20 (two cone-limited illuminate statements, testsuite/lit/slsample/
// Inputs/twolight.sl) at 64x64 and 512x512 in IA and in every AA policy: over an
// area its L must contain the L of the last statement that admits each point.
//
// A shader slc refuses in a range mode is skipped with slc's reason (coverage of
// the emitter, not a consistency result); a build that fails otherwise fails.
//
//===----------------------------------------------------------------------===//

#include "sampler/Soundness.h"

#include "llvm/Support/FileSystem.h"
#include "llvm/Support/Path.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

using namespace slc::sampler;

namespace {

LoaderOptions options(const std::string &Mode) {
  LoaderOptions L;
  L.Mode = Mode;
  L.IncludeDirs = {std::string(SLC_SAMPLER_EXAMPLES) + "/include"};
  L.CacheDir = ::testing::TempDir() + "slc-soundness-cache";
  return L;
}

struct BakeCase {
  std::string Path, Name, Mode;
  bool NarrowSpot = false;
  /// The two-cone light (then AAPolicy and Res apply).
  bool TwoCones = false;
  std::string AAPolicy;
  unsigned Res = 32;
};

[[maybe_unused]] void PrintTo(const BakeCase &C, std::ostream *OS) {
  *OS << C.Name << " --mode=" << C.Mode << (C.NarrowSpot ? " + narrow spotlight" : "")
      << (C.TwoCones ? " + two cones" : "")
      << (C.AAPolicy.empty() ? "" : " --aa-policy=" + C.AAPolicy);
}

std::vector<BakeCase> bakeCases() {
  std::vector<std::string> Files;
  std::error_code EC;
  for (llvm::sys::fs::directory_iterator I(SLC_SAMPLER_EXAMPLES, EC), E; I != E && !EC;
       I.increment(EC))
    if (llvm::sys::path::extension(I->path()) == ".sl")
      Files.push_back(I->path());
  std::sort(Files.begin(), Files.end());
  std::vector<BakeCase> Cases;
  for (const std::string &F : Files)
    for (const char *Mode : {"aa", "ia"})
      Cases.push_back({F, llvm::sys::path::stem(F).str(), Mode});
  std::string Plastic = std::string(SLC_SAMPLER_EXAMPLES) + "/plastic.sl";
  for (const char *Mode : {"aa", "ia"})
    Cases.push_back({Plastic, "plastic", Mode, true});
  std::string Matte = std::string(SLC_SAMPLER_EXAMPLES) + "/matte.sl";
  // 64x64 and the paper's 512x512 (a few seconds each).
  for (unsigned Res : {64u, 512u}) {
    std::string Name = Res == 64 ? "matte" : "matte" + std::to_string(Res);
    Cases.push_back({Matte, Name, "ia", false, true, "", Res});
    for (const char *Policy : {"mixed", "bounded", "full"})
      Cases.push_back({Matte, Name, "aa", false, true, Policy, Res});
  }
  return Cases;
}

class BakeConsistencyTest : public ::testing::TestWithParam<BakeCase> {};

TEST_P(BakeConsistencyTest, MonteCarloInsideRangeBake) {
  const BakeCase &C = GetParam();
  auto Point = ShaderModule::load(C.Path, options("point"));
  ASSERT_TRUE(bool(Point)) << "the point build must compile: "
                           << llvm::toString(Point.takeError());
  if ((*Point)->desc().kind != SLRT_SURFACE)
    GTEST_SKIP() << C.Name << " is not a surface shader";
  testing::internal::CaptureStderr();
  LoaderOptions RO = options(C.Mode);
  RO.AAPolicy = C.AAPolicy;
  auto Range = ShaderModule::load(C.Path, RO);
  std::string Diags = testing::internal::GetCapturedStderr();
  if (!Range) {
    std::string Msg = llvm::toString(Range.takeError());
    // slc's refusal (a construct or builtin it has no range code for) is a skip;
    // anything else (the emitted C does not compile, a bad descriptor) a failure.
    ASSERT_NE(Msg.find("did not compile"), std::string::npos) << Msg;
    ASSERT_EQ(Msg.find("emitted C"), std::string::npos) << Msg << Diags;
    GTEST_SKIP() << C.Name << " --mode=" << C.Mode << " refused by slc: " << Diags;
  }
  Scene Sc = Scene::defaults();
  if (C.NarrowSpot) {
    Sc.Lights.clear();
    auto L = loadCompiledLight(std::string(SLC_SAMPLER_EXAMPLES) + "/spotlight.sl",
                               {"intensity=4", "from=-2,-2,1", "to=0,0,0",
                                "coneangle=0.3", "conedeltaangle=0.05"},
                               options("point"), Sc, &(*Range)->desc(),
                               /*AlsoPoint=*/true);
    ASSERT_TRUE(bool(L)) << llvm::toString(L.takeError());
    Sc.Lights.push_back(std::move(*L));
  }
  if (C.TwoCones) {
    Sc.Lights.clear();
    auto L = loadCompiledLight(std::string(SLC_SAMPLER_TEST_INPUTS) + "/twolight.sl", {},
                               options("point"), Sc, &(*Range)->desc(),
                               /*AlsoPoint=*/true);
    ASSERT_TRUE(bool(L)) << llvm::toString(L.takeError());
    Sc.Lights.push_back(std::move(*L));
  }
  ParamBlock PP = (*Point)->defaultParams(), RP = (*Range)->defaultParams();
  PointCompiledShader PointShader(**Point, PP, Sc);
  auto RangeShader = makeRangeShader(**Range, RP, Sc);
  ASSERT_TRUE(bool(RangeShader)) << llvm::toString(RangeShader.takeError());
  SamplerOptions Opts;
  Opts.Width = Opts.Height = C.Res;
  Opts.Threads = 2;
  Opts.Progress = false;
  Opts.Seed = 5;
  SampleResult RangeBake = runSampler(**RangeShader, Opts);
  MonteCarloShader MC(PointShader, 16);
  SampleResult MCBake = runSampler(MC, Opts);
  ASSERT_EQ(RangeBake.Pixels.size(), MCBake.Pixels.size());
  BakeConsistency B = checkBakeConsistency(RangeBake, MCBake);
  std::printf("bake %-16s %-2s%s%s%s: %llu pixels, %llu values, %llu violations, %llu NaN "
              "Monte Carlo values, %llu unbounded pixels\n",
              C.Name.c_str(), C.Mode.c_str(), C.NarrowSpot ? " + narrow spot" : "",
              C.TwoCones ? " + two cones " : "", C.AAPolicy.c_str(),
              (unsigned long long)B.Pixels, (unsigned long long)B.Values,
              (unsigned long long)B.Violations, (unsigned long long)B.NaNValues,
              (unsigned long long)B.UnboundedPixels);
  for (const std::string &E : B.Examples)
    std::printf("  violation: %s\n", E.c_str());
  EXPECT_EQ(B.Pixels, C.Res * C.Res);
  EXPECT_EQ(B.Values, C.Res * C.Res * 3u);
  EXPECT_EQ(B.Violations, 0u);
}

INSTANTIATE_TEST_SUITE_P(Examples, BakeConsistencyTest, ::testing::ValuesIn(bakeCases()),
                         [](const ::testing::TestParamInfo<BakeCase> &I) {
                           return I.param.Name + "_" + I.param.Mode +
                                  (I.param.NarrowSpot ? "_narrowspot" : "") +
                                  (I.param.TwoCones ? "_twocones" : "") +
                                  I.param.AAPolicy;
                         });

/// The comparison is not vacuous: a range bake narrower than the Monte Carlo one
/// (its channel midpoints only) is caught.
TEST(BakeConsistency, DetectsABoundThatMissesASample) {
  SampleResult R, M;
  R.Width = M.Width = 2;
  R.Height = M.Height = 1;
  ColourRange A;
  A.Lo = {0, 0, 0};
  A.Hi = {1, 1, 1};
  ColourRange B = A;
  B.Hi[1] = 1.0000000000000002;
  R.Pixels = {A, A};
  M.Pixels = {A, B};
  BakeConsistency C = checkBakeConsistency(R, M);
  EXPECT_EQ(C.Pixels, 2u);
  EXPECT_EQ(C.Values, 6u);
  EXPECT_EQ(C.Violations, 1u);
  ASSERT_EQ(C.Examples.size(), 1u);
  EXPECT_NE(C.Examples[0].find("pixel (1, 0) channel 1"), std::string::npos);
}

} // namespace
