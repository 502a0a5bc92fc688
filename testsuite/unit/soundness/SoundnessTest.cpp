//===- testsuite/unit/soundness/SoundnessTest.cpp - IA/AA vs point builds ---===//
//
// The end-to-end soundness requirement: for every example surface shader
// (examples/*.sl), compiled in IA and in AA, over random cells of random sizes
// (1/1024 to 1/4 of the domain) on the default sphere with the default light, the
// point build's Ci and Oi at the cell's corners and 64 random points lie inside
// the ranges the range build computes (sampler/Soundness.h: dyadic cells, no
// tolerance). 200 cells per shader and mode; 2000 with SLC_FULL_TESTS=1.
//
// A shader that slc refuses to compile in a range mode (slc's diagnostic, e.g.
// "builtin ... has no ia-mode implementation yet") is SKIPPED with the reason
// printed (the emitter's coverage, not a soundness result); emitted C that does not
// compile, or a bad descriptor, FAILS. A shader with a known,
// reported violation is listed in KnownViolations with the reason and skipped with
// it printed; a listed shader that passes fails the test, so the list cannot go
// stale. The check itself is never weakened.
//
// The hand-written range shaders of the slsample tests (testmatte_ia.c,
// testmatte_aa.c against testmatte.c) run the same check, so the property is
// exercised even where slc emits no range code.
//
// At the end the mean widest-channel width of Ci per shader is printed for IA and
// AA beside each other (the "AA tighter than IA" table of docs/sampler.md).
//
// SLC_SOUNDNESS_EXTRA_DIRS=dir1:dir2 adds the .sl files of those directories to
// both checks (cases named dir_stem), e.g. the paper's original shaders:
//   SLC_SOUNDNESS_EXTRA_DIRS=../shared/corpus/companion ./build/bin/soundness_tests
//
// -deriv=ad (ADSoundness): every example surface shader whose build reads
// derivatives (descriptor needs_derivs) is compiled with --deriv=ad in point mode
// (the reference: forward-mode derivatives, exact at the point up to the doubles'
// rounding) and in IA, AA (the default policy), AA bounded K = 2 and AA full; over
// the same random cells the point-ad Ci and Oi at the corners and 64 random points
// must lie inside the range-ad outputs, with no tolerance. Point mode's derivative
// of a builtin without a rule is NaN (the range modes' is the whole line): such
// point values are counted apart (NaN point values) and assert nothing, so each
// case also prints how many of its point values were checked. SurfaceDerivatives
// checks the host side: the sampler's IA / AA derivatives of the globals over a
// cell contain the point derivatives at points of the cell, and the point
// derivatives agree with central differences.
//
//===----------------------------------------------------------------------===//

#include "sampler/Soundness.h"

#include "llvm/ADT/SmallVector.h"
#include "llvm/ADT/StringRef.h"
#include "llvm/Support/FileSystem.h"
#include "llvm/Support/Path.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <random>

using namespace slc::sampler;

namespace {

unsigned cellCount() {
  const char *Full = std::getenv("SLC_FULL_TESTS");
  return Full && std::string(Full) == "1" ? 2000 : 200;
}

LoaderOptions loaderOptions(const std::string &Mode, const std::string &Deriv = "dd") {
  LoaderOptions L;
  L.Mode = Mode;
  L.Deriv = Deriv;
  L.IncludeDirs = {std::string(SLC_SOUNDNESS_EXAMPLES) + "/include"};
  L.CacheDir = ::testing::TempDir() + "slc-soundness-cache";
  return L;
}

/// Shader/mode pairs with a known violation: {name, mode} -> reason.
const std::map<std::pair<std::string, std::string>, std::string> KnownViolations = {};

/// One row of the width table: the per-cell Ci widths of each mode, or a note.
struct WidthRow {
  std::map<std::string, std::vector<double>> Widths;
  std::map<std::string, std::string> Notes;
};
std::map<std::string, WidthRow> &widthTable() {
  static std::map<std::string, WidthRow> T;
  return T;
}

std::string fmt(double X) {
  char B[32];
  std::snprintf(B, sizeof B, "%.4g", X);
  return B;
}

/// Runs the check for a point module and a range module of one shader; returns
/// the result. Fails the test on load errors of the range shader's binding.
SoundnessResult runCheck(const ShaderModule &PointM, const ShaderModule &RangeM,
                         const Scene &Sc) {
  ParamBlock PP = PointM.defaultParams(), RP = RangeM.defaultParams();
  PointCompiledShader Point(PointM, PP, Sc);
  auto Range = makeRangeShader(RangeM, RP, Sc);
  EXPECT_TRUE(bool(Range)) << (Range ? "" : llvm::toString(Range.takeError()));
  if (!Range)
    return {};
  SoundnessOptions Opts;
  Opts.Cells = cellCount();
  return checkSoundness(
      **Range,
      [&](double U, double V, double Du, double Dv) {
        return Point.shadeOutputs(U, V, Du, Dv);
      },
      Opts);
}

void report(const std::string &Name, const std::string &Mode, const SoundnessResult &R) {
  std::printf("soundness %-16s %-3s: %llu cells, %llu point values, %llu violations, "
              "%llu NaN point values, %llu unbounded cells, mean Ci width %s, mean Oi "
              "width %s, loop-cap hits %llu\n",
              Name.c_str(), Mode.c_str(), (unsigned long long)R.Cells,
              (unsigned long long)R.PointValues, (unsigned long long)R.Violations,
              (unsigned long long)R.NaNPointValues, (unsigned long long)R.UnboundedCells,
              fmt(R.MeanCiWidth).c_str(), fmt(R.MeanOiWidth).c_str(),
              (unsigned long long)R.LoopCapHits);
  for (const std::string &E : R.Examples)
    std::printf("  violation: %s\n", E.c_str());
  widthTable()[Name].Widths[Mode] = R.CiWidths;
}

TEST(Soundness, HandWrittenRangeShaders) {
  std::string Dir = SLC_SOUNDNESS_TEST_INPUTS;
  auto Point = ShaderModule::load(Dir + "/testmatte.c", loaderOptions("point"));
  ASSERT_TRUE(bool(Point)) << llvm::toString(Point.takeError());
  Scene Sc = Scene::defaults();
  for (const char *Mode : {"ia", "aa"}) {
    auto Range = ShaderModule::load(Dir + "/testmatte_" + Mode + ".c",
                                    loaderOptions(Mode));
    ASSERT_TRUE(bool(Range)) << llvm::toString(Range.takeError());
    SoundnessResult R = runCheck(**Point, **Range, Sc);
    report("testmatte (C)", Mode, R);
    EXPECT_EQ(R.Cells, cellCount());
    EXPECT_EQ(R.PointValues, uint64_t(cellCount()) * 68 * 6);
    EXPECT_EQ(R.Violations, 0u) << Mode;
  }
}

/// A deliberately unsound "range" shader must be caught: the check is not vacuous.
class CentreOnly : public RangeAreaShader {
public:
  explicit CentreOnly(const PointCompiledShader &P) : P(P) {}
  RangeOutputs evalCell(const Cell &C, double Du, double Dv,
                        SampleContext &) const override {
    PointOutputs O = P.shadeOutputs(C.U0, C.V0, Du, Dv);
    RangeOutputs R;
    for (int I = 0; I < 3; ++I) {
      R.Ci[I] = slrt_ia_point(O.Ci[I]);
      R.Oi[I] = slrt_ia_point(O.Oi[I]);
    }
    return R;
  }
  const char *arithName() const override { return "centre"; }

private:
  const PointCompiledShader &P;
};

TEST(Soundness, DetectsAnUnsoundRange) {
  auto Point = ShaderModule::load(std::string(SLC_SOUNDNESS_TEST_INPUTS) + "/testmatte.c",
                                  loaderOptions("point"));
  ASSERT_TRUE(bool(Point)) << llvm::toString(Point.takeError());
  Scene Sc = Scene::defaults();
  ParamBlock PP = (*Point)->defaultParams();
  PointCompiledShader P(**Point, PP, Sc);
  CentreOnly Bad(P);
  SoundnessOptions Opts;
  Opts.Cells = 20;
  auto Ref = [&](double U, double V, double Du, double Dv) {
    return P.shadeOutputs(U, V, Du, Dv);
  };
  SoundnessResult R = checkSoundness(Bad, Ref, Opts);
  EXPECT_GT(R.Violations, 0u);
  EXPECT_FALSE(R.Examples.empty());
}

struct ExampleCase {
  std::string Path, Name, Mode;
};

[[maybe_unused]] void PrintTo(const ExampleCase &C, std::ostream *OS) {
  *OS << C.Name << " --mode=" << C.Mode;
}

/// The .sl files of Dir, sorted, as cases named Prefix + stem.
void addShaderDir(std::vector<ExampleCase> &Cases, const std::string &Dir,
                  const std::string &Prefix) {
  std::error_code EC;
  std::vector<std::string> Files;
  for (llvm::sys::fs::directory_iterator I(Dir, EC), E; I != E && !EC; I.increment(EC))
    if (llvm::sys::path::extension(I->path()) == ".sl")
      Files.push_back(I->path());
  std::sort(Files.begin(), Files.end());
  for (const std::string &F : Files)
    for (const char *Mode : {"ia", "aa"})
      Cases.push_back({F, Prefix + llvm::sys::path::stem(F).str(), Mode});
}

/// examples/*.sl, and the .sl files of every directory in SLC_SOUNDNESS_EXTRA_DIRS
/// (':'-separated; e.g. the paper's original shaders, ../shared/corpus/companion),
/// named after their directory: companion_eroded. The same check, never weaker.
std::vector<ExampleCase> exampleCases() {
  std::vector<ExampleCase> Cases;
  addShaderDir(Cases, SLC_SOUNDNESS_EXAMPLES, "");
  if (const char *Extra = std::getenv("SLC_SOUNDNESS_EXTRA_DIRS")) {
    llvm::SmallVector<llvm::StringRef, 4> Dirs;
    llvm::StringRef(Extra).split(Dirs, ':', -1, false);
    for (llvm::StringRef D : Dirs) {
      std::string Stem = llvm::sys::path::filename(D.rtrim('/')).str();
      std::replace_if(Stem.begin(), Stem.end(), [](char C) { return !std::isalnum(C); },
                      '_');
      addShaderDir(Cases, D.str(), Stem + "_");
    }
  }
  return Cases;
}

class ExampleSoundness : public ::testing::TestWithParam<ExampleCase> {};

TEST_P(ExampleSoundness, PointValuesInsideRanges) {
  const ExampleCase &C = GetParam();
  auto Point = ShaderModule::load(C.Path, loaderOptions("point"));
  ASSERT_TRUE(bool(Point)) << "the point build must compile: "
                           << llvm::toString(Point.takeError());
  if ((*Point)->desc().kind != SLRT_SURFACE)
    GTEST_SKIP() << C.Name << " is not a surface shader (kind " << (*Point)->desc().kind
                 << "); light shaders are not bound in range mode by the sampler yet";
  auto Range = ShaderModule::load(C.Path, loaderOptions(C.Mode));
  if (!Range) {
    // slc's own "not implemented / no implementation yet" diagnostics are the
    // emitter's coverage: skipped with the reason. Anything else (C that does not
    // compile, a bad descriptor) is a failure.
    std::string Why = llvm::toString(Range.takeError());
    widthTable()[C.Name].Notes[C.Mode] = "no " + C.Mode + " build";
    bool Coverage = Why.find("did not compile") != std::string::npos &&
                    Why.find("emitted C") == std::string::npos;
    if (!Coverage)
      FAIL() << "loading the --mode=" << C.Mode << " build failed: " << Why;
    GTEST_SKIP() << "slc does not compile " << C.Name << " in --mode=" << C.Mode
                 << " (its diagnostics are printed above): " << Why;
  }
  Scene Sc = Scene::defaults();
  SoundnessResult R = runCheck(**Point, **Range, Sc);
  report(C.Name, C.Mode, R);
  auto Known = KnownViolations.find({C.Name, C.Mode});
  if (Known != KnownViolations.end()) {
    ASSERT_GT(R.Violations, 0u) << "listed as a known violation but passed: remove it "
                                   "from KnownViolations";
    GTEST_SKIP() << "known violation (" << R.Violations << "): " << Known->second;
  }
  EXPECT_EQ(R.Violations, 0u) << C.Name << " --mode=" << C.Mode;
}

INSTANTIATE_TEST_SUITE_P(Examples, ExampleSoundness, ::testing::ValuesIn(exampleCases()),
                         [](const ::testing::TestParamInfo<ExampleCase> &I) {
                           return I.param.Name + "_" + I.param.Mode;
                         });

//===-- -deriv=ad ---------------------------------------------------------===//

struct ADCase {
  std::string Path, Name, Mode, Policy;
  int Symbols; ///< AA bounded K (0: the default)
  std::string label() const {
    return Name + "_" + Mode + (Policy.empty() ? "" : "_" + Policy) +
           (Symbols ? std::to_string(Symbols) : "");
  }
};

[[maybe_unused]] void PrintTo(const ADCase &C, std::ostream *OS) { *OS << C.label(); }

std::vector<ADCase> adCases() {
  std::vector<ADCase> Cases;
  for (const ExampleCase &E : exampleCases()) {
    if (E.Mode == "ia") {
      Cases.push_back({E.Path, E.Name, "ia", "", 0});
      continue;
    }
    Cases.push_back({E.Path, E.Name, "aa", "", 0});         // the default policy
    Cases.push_back({E.Path, E.Name, "aa", "bounded", 2}); // bounded, K = 2
    Cases.push_back({E.Path, E.Name, "aa", "full", 0});    // a symbol per op
  }
  return Cases;
}

/// Examples that take derivatives: their dd builds must say so (needs_derivs), so
/// that the ad check cannot pass by skipping them.
bool usesDerivatives(const std::string &Name) {
  return Name == "bumpmap" || Name == "bluemarble" || Name == "eroded" ||
         Name == "stripes";
}

class ADSoundness : public ::testing::TestWithParam<ADCase> {};

TEST_P(ADSoundness, PointADValuesInsideRangeAD) {
  const ADCase &C = GetParam();
  // Derivative use shows in the dd build: it reads the shifted streams.
  auto DD = ShaderModule::load(C.Path, loaderOptions("point", "dd"));
  ASSERT_TRUE(bool(DD)) << "the point build must compile: "
                        << llvm::toString(DD.takeError());
  if ((*DD)->desc().kind != SLRT_SURFACE)
    GTEST_SKIP() << C.Name << " is not a surface shader";
  if (usesDerivatives(C.Name))
    ASSERT_EQ((*DD)->desc().needs_derivs, 1) << C.Name << " takes derivatives";
  if (!(*DD)->desc().needs_derivs)
    GTEST_SKIP() << C.Name << " takes no derivatives (its dd and ad builds agree)";
  auto Point = ShaderModule::load(C.Path, loaderOptions("point", "ad"));
  ASSERT_TRUE(bool(Point)) << "the point --deriv=ad build must compile: "
                           << llvm::toString(Point.takeError());
  // An ad build may need no input derivatives (bluemarble's area(P) reads only
  // dPdu and dPdv); when it reads them, they are derivatives, not streams.
  ASSERT_EQ((*Point)->desc().deriv_mode, 1);
  LoaderOptions RO = loaderOptions(C.Mode, "ad");
  RO.AAPolicy = C.Policy;
  RO.AASymbols = C.Symbols;
  auto Range = ShaderModule::load(C.Path, RO);
  ASSERT_TRUE(bool(Range)) << "the --mode=" << C.Mode << " --deriv=ad build: "
                           << llvm::toString(Range.takeError());
  ASSERT_EQ((*Range)->desc().deriv_mode, 1);
  ASSERT_EQ((*Range)->desc().needs_derivs, (*Point)->desc().needs_derivs);
  Scene Sc = Scene::defaults();
  SoundnessResult R = runCheck(**Point, **Range, Sc);
  std::printf("ad soundness %-12s %-14s: %llu cells, %llu point values (%llu NaN), "
              "%llu violations, %llu unbounded cells, mean Ci width %s\n",
              C.Name.c_str(), C.label().c_str() + C.Name.size() + 1,
              (unsigned long long)R.Cells, (unsigned long long)R.PointValues,
              (unsigned long long)R.NaNPointValues, (unsigned long long)R.Violations,
              (unsigned long long)R.UnboundedCells, fmt(R.MeanCiWidth).c_str());
  for (const std::string &E : R.Examples)
    std::printf("  violation: %s\n", E.c_str());
  EXPECT_EQ(R.Cells, cellCount());
  EXPECT_EQ(R.Violations, 0u) << C.label();
}

INSTANTIATE_TEST_SUITE_P(Examples, ADSoundness, ::testing::ValuesIn(adCases()),
                         [](const ::testing::TestParamInfo<ADCase> &I) {
                           return I.param.label();
                         });

/// The host's derivatives of the globals (DualArith over the surfaces): over a
/// cell, the IA and AA enclosures contain the point derivative at random points
/// of the cell; at a point, the derivative agrees with a central difference.
template <class A> void checkEnclosure(const Surface &S, unsigned Cells) {
  std::mt19937_64 Rng(7);
  std::uniform_real_distribution<double> Unit(0.0, 1.0), Side(-1.0, 1.0);
  uint64_t Checked = 0, Outside = 0;
  for (unsigned N = 0; N < Cells; ++N) {
    double HU = std::ldexp(1.0, -3 - int(Unit(Rng) * 8));
    double HV = std::ldexp(1.0, -3 - int(Unit(Rng) * 8));
    double U0 = HU + std::ldexp(std::floor(Unit(Rng) * (1 - 2 * HU) * 1048576), -20);
    double V0 = HV + std::ldexp(std::floor(Unit(Rng) * (1 - 2 * HV) * 1048576), -20);
    A::beginSample();
    SurfaceDerivatives<A> R = evaluateDerivatives<A>(S, {U0, V0, HU, HV}, 2 * HU, 2 * HV);
    for (int P = 0; P < 16; ++P) {
      double U = U0 + HU * Side(Rng), V = V0 + HV * Side(Rng);
      SurfaceDerivatives<PointArith> Pt =
          evaluateDerivatives<PointArith>(S, {U, V, 0, 0}, 2 * HU, 2 * HV);
      auto In = [&](const typename A::Real &X, double Y) {
        slrt_interval I = A::range(X);
        ++Checked;
        if (!(Y >= I.lo && Y <= I.hi)) {
          ++Outside;
          ADD_FAILURE() << A::Name << ": " << Y << " not in [" << I.lo << ", " << I.hi
                        << "] at (" << U << ", " << V << ")";
        }
      };
      for (auto [RG, PG] : {std::pair{&R.DU, &Pt.DU}, std::pair{&R.DV, &Pt.DV}}) {
        for (int I = 0; I < 3; ++I) {
          In(RG->P[I], PG->P[I]);
          In(RG->N[I], PG->N[I]);
          In(RG->dPdu[I], PG->dPdu[I]);
          In(RG->dPdv[I], PG->dPdv[I]);
        }
        In(RG->S, PG->S);
        In(RG->V, PG->V);
      }
    }
  }
  EXPECT_EQ(Outside, 0u);
  EXPECT_GT(Checked, 0u);
}

TEST(SurfaceDerivatives, RangesContainPointDerivatives) {
  for (SurfaceKind K : {SurfaceKind::Sphere, SurfaceKind::Plane, SurfaceKind::Cylinder,
                        SurfaceKind::Torus}) {
    Surface S;
    S.Kind = K;
    SCOPED_TRACE(surfaceKindName(K));
    checkEnclosure<IntervalArith>(S, 50);
    checkEnclosure<AffineArith4>(S, 50);
    checkEnclosure<AffineArithFull>(S, 50);
  }
}

TEST(SurfaceDerivatives, PointDerivativesMatchCentralDifferences) {
  std::mt19937_64 Rng(3);
  std::uniform_real_distribution<double> Unit(0.05, 0.95);
  const double H = 1e-6;
  for (SurfaceKind K : {SurfaceKind::Sphere, SurfaceKind::Plane, SurfaceKind::Cylinder,
                        SurfaceKind::Torus}) {
    Surface S;
    S.Kind = K;
    for (int N = 0; N < 100; ++N) {
      double U = Unit(Rng), V = Unit(Rng);
      auto At = [&](double X, double Y) {
        return evaluateSurface<PointArith>(S, {X, Y, 0, 0}, 0.01, 0.01);
      };
      SurfaceDerivatives<PointArith> D =
          evaluateDerivatives<PointArith>(S, {U, V, 0, 0}, 0.01, 0.01);
      auto Pu = At(U + H, V), Mu = At(U - H, V), Pv = At(U, V + H), Mv = At(U, V - H);
      for (int I = 0; I < 3; ++I) {
        double Scale = 1 + std::fabs(D.DU.P[I]) + std::fabs(D.DV.P[I]);
        EXPECT_NEAR(D.DU.P[I], (Pu.P[I] - Mu.P[I]) / (2 * H), 1e-6 * Scale);
        EXPECT_NEAR(D.DV.P[I], (Pv.P[I] - Mv.P[I]) / (2 * H), 1e-6 * Scale);
        EXPECT_NEAR(D.DU.N[I], (Pu.N[I] - Mu.N[I]) / (2 * H), 1e-5 * Scale);
        EXPECT_NEAR(D.DV.N[I], (Pv.N[I] - Mv.N[I]) / (2 * H), 1e-5 * Scale);
        // P's forward-mode derivative is the closed-form dPdu / dPdv.
        EXPECT_NEAR(D.DU.P[I], D.Main.dPdu[I], 1e-12 * Scale);
        EXPECT_NEAR(D.DV.P[I], D.Main.dPdv[I], 1e-12 * Scale);
      }
    }
  }
}

std::string median(std::vector<double> V) {
  if (V.empty())
    return "-";
  std::sort(V.begin(), V.end());
  return fmt(V[V.size() / 2]);
}

/// Prints the IA / AA width table after all tests: over the cells where both
/// modes' Ci ranges are bounded (the same cells in both runs), the mean widest
/// channel width of each, their ratio, and the share of those cells where AA is
/// strictly narrower; plus the cells each mode left unbounded.
class WidthTablePrinter : public ::testing::Environment {
public:
  void TearDown() override {
    std::printf("\nCi width (widest channel) over the soundness cells, IA vs AA\n");
    std::printf("| shader | cells bounded in both | mean IA | mean AA | AA/IA (means) | "
                "median IA | median AA | AA narrower | IA unbounded | AA unbounded "
                "|\n|---|---|---|---|---|---|---|---|---|---|\n");
    for (auto &[Name, Row] : widthTable()) {
      auto IA = Row.Widths.find("ia"), AA = Row.Widths.find("aa");
      if (IA == Row.Widths.end() || AA == Row.Widths.end() ||
          IA->second.size() != AA->second.size()) {
        std::printf("| %s | %s | | | | | | | | |\n", Name.c_str(),
                    Row.Notes.empty() ? "one mode missing"
                                      : Row.Notes.begin()->second.c_str());
        continue;
      }
      size_t Both = 0, Narrower = 0, UnbIA = 0, UnbAA = 0;
      double SumIA = 0, SumAA = 0;
      std::vector<double> BothIA, BothAA;
      for (size_t I = 0; I < IA->second.size(); ++I) {
        double A = IA->second[I], B = AA->second[I];
        UnbIA += !std::isfinite(A);
        UnbAA += !std::isfinite(B);
        if (!std::isfinite(A) || !std::isfinite(B))
          continue;
        ++Both;
        SumIA += A;
        SumAA += B;
        BothIA.push_back(A);
        BothAA.push_back(B);
        Narrower += B < A;
      }
      double MIA = Both ? SumIA / double(Both) : 0, MAA = Both ? SumAA / double(Both) : 0;
      std::printf("| %s | %zu | %s | %s | %s | %s | %s | %.0f %% | %zu | %zu |\n",
                  Name.c_str(), Both, fmt(MIA).c_str(), fmt(MAA).c_str(),
                  MIA > 0 ? fmt(MAA / MIA).c_str() : "-", median(BothIA).c_str(),
                  median(BothAA).c_str(),
                  Both ? 100.0 * double(Narrower) / double(Both) : 0.0, UnbIA, UnbAA);
    }
  }
};

[[maybe_unused]] ::testing::Environment *const Printer =
    ::testing::AddGlobalTestEnvironment(new WidthTablePrinter);

} // namespace
