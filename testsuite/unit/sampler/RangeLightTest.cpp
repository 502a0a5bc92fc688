//===- RangeLightTest.cpp - compiled light shaders in IA and AA runs -------===//
//
// Compiled light shaders (examples/pointlight.sl, distantlight.sl, spotlight.sl,
// ambientlight.sl) lighting range surfaces (sampler/RangeLight.h):
//   - per cell a spotlight whose cone edge crosses the sphere is surely present,
//     surely absent or undecided, and the point build agrees with the decided
//     cases at random points of the cell;
//   - soundness (sampler/Soundness.h, checkLitSoundness): plastic and matte lit by
//     each example light, alone and together, in IA and AA (the default mixed
//     policy; the bounded and full policies for the spotlight): the point build's
//     Ci and Oi at the corners and 64 random points of 200 random cells lie in the
//     range build's ranges. Zero violations, no tolerance;
//   - a light that slc cannot build in the surface's arithmetic is a clear error,
//     and so is a scene whose compiled light has no range build.
//
//===----------------------------------------------------------------------===//

#include "SamplerTestSupport.h"

#include "sampler/Soundness.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cstdio>
#include <random>

using namespace slc::sampler;

namespace {

using test::baseOptions;
using test::example;
using test::input;

// The lights of the tests: aimed at the unit sphere from (-4, -4, 2) as the
// default light is; the narrow spotlight, at (-2, -2, 1) (the sphere's half
// angle seen from there is asin(1/3) = 0.34 rad), has its cone edge (0.3 rad)
// across the sphere.
const CompiledLightFile PointLight{example("pointlight"), {"intensity=25", "from=-4,-4,2"}};
const CompiledLightFile DistantLight{example("distantlight"),
                                     {"intensity=1", "from=-4,-4,2", "to=0,0,0"}};
const CompiledLightFile WideSpot{example("spotlight"),
                                 {"intensity=25", "from=-4,-4,2", "to=0,0,0"}};
const CompiledLightFile NarrowSpot{example("spotlight"),
                                   {"intensity=4", "from=-2,-2,1", "to=0,0,0",
                                    "coneangle=0.3", "conedeltaangle=0.05"}};
const CompiledLightFile AmbientLight{example("ambientlight"), {"intensity=0.3"}};

TEST(RangeLights, SpotlightAdmissionPerCell) {
  Scene Sc = Scene::defaults();
  Sc.Lights.clear();
  // Any IA surface descriptor fixes the arithmetic; matte's IA build.
  LoaderOptions IA = baseOptions();
  IA.Mode = "ia";
  auto Surface = ShaderModule::load(example("matte"), IA);
  ASSERT_TRUE(bool(Surface)) << llvm::toString(Surface.takeError());
  auto L = loadCompiledLight(NarrowSpot.Path, NarrowSpot.Assignments, baseOptions(), Sc,
                             &(*Surface)->desc(), /*AlsoPoint=*/true);
  ASSERT_TRUE(bool(L)) << llvm::toString(L.takeError());
  ASSERT_TRUE(L->Shader && L->Range);
  EXPECT_EQ(L->Range->arithName(), "ia");
  EXPECT_TRUE(L->Range->directional());
  Sc.Lights = {*L};
  using Types = RangeAbiTypes<IntervalArith>;
  std::vector<slrt_space> Spaces = toAbiSpaces(Sc.spaces());
  std::mt19937_64 Rng(7);
  std::uniform_real_distribution<double> E(-1.0, 1.0);
  unsigned Sure = 0, Maybe = 0, Absent = 0, LitPoints = 0;
  const unsigned N = 128;
  for (unsigned Y = 0; Y < N; ++Y)
    for (unsigned X = 0; X < N; ++X) {
      Cell C{(X + 0.5) / N, (Y + 0.5) / N, 0.5 / N, 0.5 / N};
      SurfaceGlobals<IntervalArith> G =
          evaluateSurface<IntervalArith>(Sc.Surf, C, 1.0 / N, 1.0 / N);
      CellLights<Types> CL =
          gatherCellLights<IntervalArith, Types>(Sc, C, 1.0 / N, 1.0 / N, G.P, Spaces);
      ASSERT_FALSE(CL.Unbounded);
      ASSERT_LE(CL.Lights.size(), 1u);
      bool IsMaybe = CL.numMaybe() == 1, IsSure = CL.Lights.size() == 1 && !IsMaybe;
      Sure += IsSure;
      Maybe += IsMaybe;
      Absent += !IsSure && !IsMaybe;
      // The point build at random points of the cell: reaches them all when the
      // cell is surely admitted, none when it is surely not.
      for (int K = 0; K < 16; ++K) {
        double U = C.U0 + C.HU * E(Rng), V = C.V0 + C.HV * E(Rng);
        SurfaceGlobals<PointArith> P =
            evaluateSurface<PointArith>(Sc.Surf, {U, V, 0, 0}, 1.0 / N, 1.0 / N);
        auto Lights = pointLights(Sc, {P.P.X, P.P.Y, P.P.Z});
        if (IsSure)
          EXPECT_EQ(Lights.size(), 1u) << "cell " << X << "," << Y;
        if (!IsSure && !IsMaybe)
          EXPECT_EQ(Lights.size(), 0u) << "cell " << X << "," << Y;
        LitPoints += Lights.size() == 1 && Lights[0].Cl.x > 0;
      }
    }
  std::printf("narrow spotlight over %u cells: %u surely lit, %u undecided, %u unlit; "
              "%u lit point samples\n",
              N * N, Sure, Maybe, Absent, LitPoints);
  EXPECT_GT(Sure, 0u);
  EXPECT_GT(Maybe, 0u);
  EXPECT_GT(Absent, 0u);
  EXPECT_GT(LitPoints, 0u);
}

struct LitCase {
  std::string Surface, Label, Mode, AAPolicy;
  std::vector<CompiledLightFile> Lights;
  bool WithBuiltinLight = false;
};

[[maybe_unused]] void PrintTo(const LitCase &C, std::ostream *OS) {
  *OS << C.Surface << " + " << C.Label << " --mode=" << C.Mode
      << (C.AAPolicy.empty() ? "" : " --aa-policy=" + C.AAPolicy);
}

std::vector<LitCase> litCases() {
  std::vector<LitCase> Cases;
  std::vector<std::pair<std::string, std::vector<CompiledLightFile>>> Sets = {
      {"pointlight", {PointLight}},
      {"distantlight", {DistantLight}},
      {"spotlight", {WideSpot}},
      {"narrow spotlight", {NarrowSpot}},
      {"ambientlight", {AmbientLight}},
  };
  for (const char *Surface : {"plastic", "matte"})
    for (const auto &[Label, Lights] : Sets)
      for (const char *Mode : {"ia", "aa"})
        Cases.push_back({Surface, Label, Mode, "", Lights});
  // All four together with a built-in point light, and the other AA policies.
  std::vector<CompiledLightFile> All = {PointLight, DistantLight, NarrowSpot,
                                        AmbientLight};
  for (const char *Mode : {"ia", "aa"})
    Cases.push_back({"plastic", "all four + built-in point", Mode, "", All, true});
  for (const char *Policy : {"bounded", "full"})
    Cases.push_back({"plastic", "narrow spotlight", "aa", Policy, {NarrowSpot}});
  return Cases;
}

class LitSoundness : public ::testing::TestWithParam<LitCase> {};

TEST_P(LitSoundness, PointValuesInsideRanges) {
  const LitCase &C = GetParam();
  Scene Sc = Scene::defaults();
  if (!C.WithBuiltinLight)
    Sc.Lights.clear();
  LoaderOptions Base = baseOptions();
  Base.AAPolicy = C.AAPolicy;
  SoundnessOptions Opts;
  Opts.Cells = 200;
  auto R = checkLitSoundness(example(C.Surface), C.Mode, Sc, C.Lights, Base, Opts);
  ASSERT_TRUE(bool(R)) << llvm::toString(R.takeError());
  std::printf("lit soundness %-8s + %-26s %-2s %-7s: %llu cells, %llu point values, "
              "%llu violations, %llu NaN point values, %llu unbounded cells, mean Ci "
              "width %.4g\n",
              C.Surface.c_str(), C.Label.c_str(), C.Mode.c_str(),
              C.AAPolicy.empty() ? "default" : C.AAPolicy.c_str(),
              (unsigned long long)R->Cells, (unsigned long long)R->PointValues,
              (unsigned long long)R->Violations, (unsigned long long)R->NaNPointValues,
              (unsigned long long)R->UnboundedCells, R->MeanCiWidth);
  for (const std::string &E : R->Examples)
    std::printf("  violation: %s\n", E.c_str());
  EXPECT_EQ(R->Cells, 200u);
  EXPECT_EQ(R->PointValues, 200u * 68 * 6);
  EXPECT_EQ(R->Violations, 0u);
  // The check is about lit values: most cells are bounded.
  EXPECT_LT(R->UnboundedCells, R->Cells / 2);
}

INSTANTIATE_TEST_SUITE_P(ExampleLights, LitSoundness, ::testing::ValuesIn(litCases()),
                         [](const ::testing::TestParamInfo<LitCase> &I) {
                           std::string N = I.param.Surface + "_" + I.param.Label + "_" +
                                           I.param.Mode + I.param.AAPolicy;
                           for (char &Ch : N)
                             if (!std::isalnum(static_cast<unsigned char>(Ch)))
                               Ch = '_';
                           return N;
                         });

/// The derivatives are the right ones, not only contained: a light's own divided
/// differences and forward-mode derivatives (derivlight.sl), and a surface's
/// divided differences of L and Cl inside illuminance (derivsurf.sl), against the
/// same formulas evaluated here from the surface's points.
TEST(RangeLights, DerivativesInAndOfLightsAreTheRightOnes) {
  Scene Sc = Scene::defaults();
  const double U = 0.3, V = 0.6, Du = 1.0 / 64, Dv = 1.0 / 32;
  auto PAt = [&](double X, double Y) {
    SurfaceGlobals<PointArith> G = evaluateSurface<PointArith>(Sc.Surf, {X, Y, 0, 0}, Du, Dv);
    return glm::dvec3(G.P.X, G.P.Y, G.P.Z);
  };
  glm::dvec3 From(-4, -4, 2), P = PAt(U, V), PU = PAt(U + Du, V), PV = PAt(U, V + Dv);
  for (const char *Deriv : {"dd", "ad"}) {
    LoaderOptions O = baseOptions();
    O.Deriv = Deriv;
    auto L = loadCompiledLight(input("derivlight"), {}, O, Sc, nullptr);
    ASSERT_TRUE(bool(L)) << llvm::toString(L.takeError());
    Scene Lit = Sc;
    Lit.Lights = {*L};
    slrt_vec3 Ps = {P.x, P.y, P.z};
    LightPoint LP = lightPointAt(Lit, U, V, Du, Dv, &Ps);
    slrt_light_sample S{};
    ASSERT_TRUE(L->Shader->shadePoint(LP, S));
    glm::dvec3 Want;
    if (std::string(Deriv) == "dd") {
      Want = {(PU.x - P.x) / Du, (PV.y - P.y) / Dv,
              (glm::length(PU - From) - glm::length(P - From)) / Du};
    } else {
      SurfaceDerivatives<PointArith> SD =
          evaluateDerivatives<PointArith>(Sc.Surf, {U, V, 0, 0}, Du, Dv);
      glm::dvec3 dPdu(SD.DU.P.X, SD.DU.P.Y, SD.DU.P.Z), dPdv(SD.DV.P.X, SD.DV.P.Y, SD.DV.P.Z);
      Want = {dPdu.x, dPdv.y, glm::dot(P - From, dPdu) / glm::length(P - From)};
    }
    EXPECT_NEAR(S.Cl.x, Want.x, 1e-9 * (1 + std::abs(Want.x))) << Deriv;
    EXPECT_NEAR(S.Cl.y, Want.y, 1e-9 * (1 + std::abs(Want.y))) << Deriv;
    EXPECT_NEAR(S.Cl.z, Want.z, 1e-9 * (1 + std::abs(Want.z))) << Deriv;
    EXPECT_NE(S.Cl.x, 0.0);
  }
  // The surface's derivatives of L and Cl under the built-in point light (L =
  // from - P, Cl = 25 / (L . L)) and under the compiled point light: with dd the
  // divided differences of the lights at the shifted points; with ad the built-in
  // light's exact derivatives, and NaN for the compiled light (the host cannot
  // differentiate its outputs).
  SurfaceDerivatives<PointArith> SD =
      evaluateDerivatives<PointArith>(Sc.Surf, {U, V, 0, 0}, Du, Dv);
  glm::dvec3 dPdu(SD.DU.P.X, SD.DU.P.Y, SD.DU.P.Z), dPdv(SD.DV.P.X, SD.DV.P.Y, SD.DV.P.Z);
  auto ClAt = [&](const glm::dvec3 &X) { return 25.0 / glm::dot(From - X, From - X); };
  for (const char *Deriv : {"dd", "ad"})
    for (bool Compiled : {false, true}) {
      bool AD = std::string(Deriv) == "ad";
      Scene Lit = Sc;
      if (Compiled) {
        auto L = loadCompiledLight(PointLight.Path, PointLight.Assignments, baseOptions(),
                                   Sc, nullptr);
        ASSERT_TRUE(bool(L)) << llvm::toString(L.takeError());
        Lit.Lights = {*L};
      }
      LoaderOptions O = baseOptions();
      O.Mode = "point";
      O.Deriv = Deriv;
      auto M = ShaderModule::load(input("derivsurf"), O);
      ASSERT_TRUE(bool(M)) << llvm::toString(M.takeError());
      EXPECT_EQ(lightExtrasOf((*M)->desc()),
                AD ? LightExtras::Derivatives : LightExtras::Shifted);
      EXPECT_EQ(readsShiftedLights((*M)->desc()), !AD);
      ParamBlock Params = (*M)->defaultParams();
      PointCompiledShader Surf(**M, Params, Lit);
      PointOutputs Out = Surf.shadeOutputs(U, V, Du, Dv);
      glm::dvec3 L = From - P, Want;
      if (AD)
        Want = {-dPdu.x, -dPdv.z, ClAt(P) * (-2 * glm::dot(L, -dPdu) / glm::dot(L, L))};
      else
        Want = {((From - PU).x - L.x) / Du, ((From - PV).z - L.z) / Dv,
                (ClAt(PU) - ClAt(P)) / Du};
      for (int I = 0; I < 3; ++I) {
        std::string What = std::string(Deriv) + (Compiled ? ", compiled" : ", built-in") +
                           " light, channel " + std::to_string(I);
        if (AD && Compiled)
          EXPECT_TRUE(std::isnan(Out.Ci[I])) << What;
        else
          EXPECT_NEAR(Out.Ci[I], Want[I], 1e-9 * (1 + std::abs(Want[I]))) << What;
      }
    }
}

/// The derivatives of L and Cl inside illuminance are contained over cells: the
/// surface derivsurf.sl under the built-in point light (dd: the light at the
/// shifted cells; ad: its derivatives, bounded) and under the compiled point light
/// (ad: the whole real line), in IA and AA.
TEST(RangeLights, LightDerivativesInsideIlluminanceAreContained) {
  for (const char *Deriv : {"dd", "ad"})
    for (const char *Mode : {"ia", "aa"})
      for (bool Compiled : {false, true}) {
        Scene Sc = Scene::defaults();
        std::vector<CompiledLightFile> Lights;
        if (Compiled) {
          Sc.Lights.clear();
          Lights = {PointLight};
        }
        LoaderOptions Base = baseOptions();
        Base.Deriv = Deriv;
        SoundnessOptions Opts;
        Opts.Cells = 100;
        Opts.PointsPerCell = 16;
        auto R = checkLitSoundness(input("derivsurf"), Mode, Sc, Lights, Base, Opts);
        ASSERT_TRUE(bool(R)) << llvm::toString(R.takeError());
        std::printf("derivsurf %s %s %s light: %llu point values, %llu violations, %llu "
                    "NaN, %llu unbounded cells\n",
                    Deriv, Mode, Compiled ? "compiled" : "built-in",
                    (unsigned long long)R->PointValues, (unsigned long long)R->Violations,
                    (unsigned long long)R->NaNPointValues,
                    (unsigned long long)R->UnboundedCells);
        EXPECT_EQ(R->Violations, 0u) << Deriv << " " << Mode;
        // Bounded wherever the derivatives are known.
        if (!(Compiled && std::string(Deriv) == "ad"))
          EXPECT_LT(R->UnboundedCells, R->Cells / 2) << Deriv << " " << Mode;
      }
}

TEST(RangeLights, LightThatDoesNotBuildInTheRangeModeIsAClearError) {
  Scene Sc = Scene::defaults();
  for (const char *Mode : {"ia", "aa"}) {
    LoaderOptions O = baseOptions();
    O.Mode = Mode;
    auto Surface = ShaderModule::load(example("matte"), O);
    ASSERT_TRUE(bool(Surface)) << llvm::toString(Surface.takeError());
    std::string Bad = std::string(SLC_SAMPLER_TEST_INPUTS) + "/badrangelight.sl";
    // The point build is fine ...
    auto P = loadCompiledLight(Bad, {}, baseOptions(), Sc, nullptr);
    EXPECT_TRUE(bool(P)) << llvm::toString(P.takeError());
    // ... the range build is refused by slc, and the error says which and why.
    testing::internal::CaptureStderr();
    auto L = loadCompiledLight(Bad, {}, baseOptions(), Sc, &(*Surface)->desc());
    std::string Diags = testing::internal::GetCapturedStderr();
    ASSERT_FALSE(bool(L));
    std::string Msg = llvm::toString(L.takeError());
    EXPECT_NE(Msg.find("light shader '" + Bad + "' cannot be used in " +
                       RangeLight::arithNameOf((*Surface)->desc())),
              std::string::npos)
        << Msg;
    EXPECT_NE(Msg.find("did not compile"), std::string::npos) << Msg;
    EXPECT_NE(Diags.find("badrangelight.sl:"), std::string::npos) << Diags;
    EXPECT_NE(Diags.find("a varying light cone angle is not supported"),
              std::string::npos)
        << Diags;
  }
  // A surface (not a light) is refused as a light.
  auto S = loadCompiledLight(example("matte"), {}, baseOptions(), Sc, nullptr);
  ASSERT_FALSE(bool(S));
  EXPECT_NE(llvm::toString(S.takeError()).find("is not a light shader"), std::string::npos);
}

TEST(RangeLights, RangeSurfaceRefusesLightsWithoutAMatchingBuild) {
  Scene Sc = Scene::defaults();
  LoaderOptions IA = baseOptions(), AA = baseOptions();
  IA.Mode = "ia";
  AA.Mode = "aa";
  auto SurfIA = ShaderModule::load(example("matte"), IA);
  auto SurfAA = ShaderModule::load(example("matte"), AA);
  ASSERT_TRUE(bool(SurfIA)) << llvm::toString(SurfIA.takeError());
  ASSERT_TRUE(bool(SurfAA)) << llvm::toString(SurfAA.takeError());
  // A point-only compiled light.
  auto P = loadCompiledLight(PointLight.Path, PointLight.Assignments, baseOptions(), Sc,
                             nullptr);
  ASSERT_TRUE(bool(P)) << llvm::toString(P.takeError());
  Scene PointOnly = Sc;
  PointOnly.Lights = {*P};
  ParamBlock Params = (*SurfIA)->defaultParams();
  auto R = makeRangeShader(**SurfIA, Params, PointOnly);
  ASSERT_FALSE(bool(R));
  EXPECT_NE(llvm::toString(R.takeError()).find("has no ia build"), std::string::npos);
  // An IA light under an AA surface.
  auto L = loadCompiledLight(PointLight.Path, PointLight.Assignments, baseOptions(), Sc,
                             &(*SurfIA)->desc());
  ASSERT_TRUE(bool(L)) << llvm::toString(L.takeError());
  Scene Mixed = Sc;
  Mixed.Lights = {*L};
  ParamBlock AAParams = (*SurfAA)->defaultParams();
  auto R2 = makeRangeShader(**SurfAA, AAParams, Mixed);
  ASSERT_FALSE(bool(R2));
  EXPECT_NE(llvm::toString(R2.takeError()).find("a light must use the surface's arithmetic"),
            std::string::npos);
}

} // namespace
