//===- DisplacementTest.cpp - displacement shaders before the surface ------===//
//
// sampler/Displacement.h:
//   - the surface sees the displaced globals, and the right ones: grow.sl moves
//     the unit sphere out to radius 1 + amount, so the surface showpn.sl (Ci = P,
//     Oi = normalize(N)) reads P = (1 + amount) x the undisplaced point and the
//     radial normal; under --displacement-mode=bump P stays and N still turns;
//   - a surface that takes divided differences of the displaced P and N
//     (shiftedpn.sl) gets the displaced globals at its shifted points too;
//   - soundness (checkDisplacedSoundness): the point build's Ci and Oi at the
//     corners and 64 random points of 200 random cells lie in the range build's
//     ranges, for examples/dented.sl and examples/ripples.sl under plastic and
//     matte, grow.sl under the two test surfaces, in IA and AA (mixed, bounded K=8
//     and full policies; -deriv=ad for the displacement's own derivatives), in
//     both displacement modes, and the Companion's original dented.sl when the
//     build found it. Zero violations, no tolerance;
//   - the combinations the host cannot evaluate are clear errors.
//
//===----------------------------------------------------------------------===//

#include "SamplerTestSupport.h"

#include "sampler/Soundness.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdio>

using namespace slc::sampler;

namespace {

using test::baseOptions;
using test::example;
using test::input;

/// The point surface \p Surface over the default sphere displaced by \p Disp.
struct PointScene {
  Scene Sc = Scene::defaults();
  std::unique_ptr<ShaderModule> Module;
  std::optional<ParamBlock> Params;
  std::unique_ptr<PointCompiledShader> Shader;
};

std::unique_ptr<PointScene> pointScene(const std::string &Surface, const std::string &Disp,
                                       DisplacementMode Mode,
                                       const std::vector<std::string> &Assignments = {}) {
  auto S = std::make_unique<PointScene>();
  LoaderOptions O = baseOptions();
  O.Mode = "point";
  auto M = ShaderModule::load(Surface, O);
  EXPECT_TRUE(bool(M)) << llvm::toString(M.takeError());
  if (!M)
    return nullptr;
  S->Module = std::move(*M);
  auto D = loadDisplacement(Disp, Assignments, Mode, baseOptions(), nullptr);
  EXPECT_TRUE(bool(D)) << llvm::toString(D.takeError());
  if (!D)
    return nullptr;
  S->Sc.Displace = std::move(*D);
  EXPECT_EQ(displacementError(S->Sc, S->Module->desc()), "");
  S->Params.emplace(S->Module->defaultParams());
  S->Shader = std::make_unique<PointCompiledShader>(*S->Module, *S->Params, S->Sc);
  return S;
}

glm::dvec3 spherePoint(const Scene &Sc, double U, double V) {
  SurfaceGlobals<PointArith> G = evaluateSurface<PointArith>(Sc.Surf, {U, V, 0, 0}, 0, 0);
  return {G.P.X, G.P.Y, G.P.Z};
}

TEST(Displacement, SurfaceSeesTheDisplacedPointAndNormal) {
  const double Amount = 0.25, Du = 1.0 / 512, Dv = 1.0 / 512;
  for (DisplacementMode Mode : {DisplacementMode::Geometry, DisplacementMode::Bump}) {
    auto S = pointScene(input("showpn"), input("grow"), Mode, {"amount=0.25"});
    ASSERT_TRUE(S);
    for (double U : {0.1, 0.35, 0.8})
      for (double V : {0.2, 0.5, 0.7}) {
        PointOutputs O = S->Shader->shadeOutputs(U, V, Du, Dv);
        glm::dvec3 P0 = spherePoint(S->Sc, U, V);
        glm::dvec3 Want = Mode == DisplacementMode::Geometry ? (1 + Amount) * P0 : P0;
        for (int C = 0; C < 3; ++C)
          EXPECT_NEAR(O.Ci[C], Want[C], 1e-12) << "u " << U << " v " << V;
        // calculatenormal of the grown sphere: radial up to the divided
        // difference's O(du) error, and the sign of dPdu x dPdv.
        glm::dvec3 N{O.Oi[0], O.Oi[1], O.Oi[2]};
        EXPECT_GT(std::fabs(glm::dot(N, glm::normalize(P0))), 1 - 1e-4)
            << "u " << U << " v " << V;
      }
  }
}

TEST(Displacement, ShiftedPointsOfTheSurfaceAreDisplacedToo) {
  // shiftedpn's Ci is calculatenormal(P) of the surface's own P: with grow in
  // geometry mode, the divided differences of the grown sphere (1 + amount times
  // those of the unit sphere, the same direction); Oi = Du(N), N displaced at the
  // shifted point as well.
  const double Du = 1.0 / 256, Dv = 1.0 / 256, U = 0.3, V = 0.55;
  auto Grown = pointScene(input("shiftedpn"), input("grow"), DisplacementMode::Geometry);
  auto Plain = pointScene(input("shiftedpn"), input("grow"), DisplacementMode::Geometry,
                          {"amount=0"});
  ASSERT_TRUE(Grown && Plain);
  PointOutputs G = Grown->Shader->shadeOutputs(U, V, Du, Dv);
  PointOutputs P = Plain->Shader->shadeOutputs(U, V, Du, Dv);
  for (int C = 0; C < 3; ++C)
    EXPECT_NEAR(G.Ci[C], P.Ci[C], 1e-9) << C;
  // Du(N): grow's N is calculatenormal(P), which on the grown sphere is (1 +
  // amount)^2 times the unit sphere's at every point, so its divided difference
  // is too when N at u + du is displaced as well. (Undisplaced shifted globals
  // would difference the grown normal against the unit geometric normal.)
  const double Scale = 1.25 * 1.25;
  glm::dvec3 DN{G.Oi[0], G.Oi[1], G.Oi[2]}, DNPlain{P.Oi[0], P.Oi[1], P.Oi[2]};
  EXPECT_GT(glm::length(DNPlain), 1.0);
  EXPECT_LT(glm::length(DN - Scale * DNPlain), 1e-6 * glm::length(DN));
}

struct DisplacedCase {
  std::string Surface, Displacement, Mode, AAPolicy, Deriv;
  DisplacementMode How = DisplacementMode::Geometry;
};

[[maybe_unused]] void PrintTo(const DisplacedCase &C, std::ostream *OS) {
  *OS << C.Surface << " + " << C.Displacement << " --mode=" << C.Mode
      << (C.AAPolicy.empty() ? "" : " --aa-policy=" + C.AAPolicy)
      << (C.Deriv.empty() ? "" : " -deriv=" + C.Deriv)
      << (C.How == DisplacementMode::Bump ? " bump" : "");
}

std::vector<DisplacedCase> displacedCases() {
  std::vector<DisplacedCase> Cases;
  for (const char *Mode : {"ia", "aa"}) {
    for (const char *Surface : {"plastic", "matte"})
      for (const char *Disp : {"dented", "ripples"})
        Cases.push_back({Surface, Disp, Mode, "", ""});
    Cases.push_back({"showpn", "grow", Mode, "", ""});
    Cases.push_back({"shiftedpn", "grow", Mode, "", ""});
    Cases.push_back({"shiftedpn", "ripples", Mode, "", ""});
    Cases.push_back({"plastic", "ripples", Mode, "", "", DisplacementMode::Bump});
  }
  for (const char *Policy : {"bounded", "full"})
    for (const char *Disp : {"dented", "ripples"})
      Cases.push_back({"plastic", Disp, "aa", Policy, ""});
  for (const char *Disp : {"dented", "ripples"})
    Cases.push_back({"plastic", Disp, "aa", "", "ad"});
  // The Companion's original dented.sl (skipped when the build has not found the
  // originals, testsuite/CMakeLists.txt).
  for (const char *Mode : {"ia", "aa"})
    Cases.push_back({"plastic", "companion_dented", Mode, "", ""});
  Cases.push_back({"plastic", "companion_dented", "aa", "full", ""});
  return Cases;
}

std::string path(const std::string &Name) {
  if (Name.rfind("companion_", 0) == 0)
    return std::string(SLC_COMPANION_DIR) + "/" + Name.substr(10) + ".sl";
  return Name == "showpn" || Name == "shiftedpn" || Name == "grow" ? input(Name)
                                                                   : example(Name);
}

class DisplacedSoundness : public ::testing::TestWithParam<DisplacedCase> {};

TEST_P(DisplacedSoundness, PointValuesInsideRanges) {
  const DisplacedCase &C = GetParam();
  if (C.Displacement.rfind("companion_", 0) == 0 && std::string(SLC_COMPANION_DIR).empty())
    GTEST_SKIP() << "the Companion's original shaders were not found at configure time";
  LoaderOptions Base = baseOptions();
  Base.AAPolicy = C.AAPolicy;
  if (C.AAPolicy == "bounded")
    Base.AASymbols = 8;
  if (!C.Deriv.empty())
    Base.Deriv = C.Deriv;
  SoundnessOptions Opts;
  Opts.Cells = 200;
  DisplacementFile D{path(C.Displacement), {}, C.How};
  auto R = checkDisplacedSoundness(path(C.Surface), C.Mode, Scene::defaults(), D, {}, Base,
                                   Opts);
  ASSERT_TRUE(bool(R)) << llvm::toString(R.takeError());
  std::printf("displaced soundness %-9s + %-16s %-2s %-7s %-2s %-8s: %llu point values, "
              "%llu violations, %llu NaN, %llu unbounded cells, mean Ci width %.4g\n",
              C.Surface.c_str(), C.Displacement.c_str(), C.Mode.c_str(),
              C.AAPolicy.empty() ? "default" : C.AAPolicy.c_str(),
              C.Deriv.empty() ? "dd" : C.Deriv.c_str(),
              C.How == DisplacementMode::Bump ? "bump" : "geometry",
              (unsigned long long)R->PointValues, (unsigned long long)R->Violations,
              (unsigned long long)R->NaNPointValues, (unsigned long long)R->UnboundedCells,
              R->MeanCiWidth);
  for (const std::string &E : R->Examples)
    std::printf("  violation: %s\n", E.c_str());
  EXPECT_EQ(R->Cells, 200u);
  EXPECT_EQ(R->PointValues, 200u * 68 * 6);
  EXPECT_EQ(R->Violations, 0u);
}

INSTANTIATE_TEST_SUITE_P(Examples, DisplacedSoundness, ::testing::ValuesIn(displacedCases()),
                         [](const ::testing::TestParamInfo<DisplacedCase> &I) {
                           const DisplacedCase &C = I.param;
                           std::string N = C.Surface + "_" + C.Displacement + "_" + C.Mode +
                                           C.AAPolicy + C.Deriv +
                                           (C.How == DisplacementMode::Bump ? "_bump" : "");
                           for (char &Ch : N)
                             if (!std::isalnum(static_cast<unsigned char>(Ch)))
                               Ch = '_';
                           return N;
                         });

std::string errorOf(llvm::Error E) { return llvm::toString(std::move(E)); }

TEST(Displacement, CombinationsTheHostCannotEvaluateAreClearErrors) {
  Scene Sc = Scene::defaults();
  // Not a displacement shader.
  auto S = loadDisplacement(example("plastic"), {}, DisplacementMode::Geometry,
                            baseOptions(), nullptr);
  ASSERT_FALSE(bool(S));
  EXPECT_NE(errorOf(S.takeError()).find("is not a displacement shader"), std::string::npos);
  // A surface that takes derivatives of the displaced P under -deriv=ad.
  LoaderOptions AD = baseOptions();
  AD.Deriv = "ad";
  AD.Mode = "aa";
  auto Surf = ShaderModule::load(input("shiftedpn"), AD);
  ASSERT_TRUE(bool(Surf)) << errorOf(Surf.takeError());
  auto D = loadDisplacement(input("grow"), {}, DisplacementMode::Geometry, AD,
                            &(*Surf)->desc());
  ASSERT_TRUE(bool(D)) << errorOf(D.takeError());
  Sc.Displace = *D;
  std::string Why = displacementError(Sc, (*Surf)->desc());
  EXPECT_NE(Why.find("use -deriv=dd"), std::string::npos) << Why;
  ParamBlock P = (*Surf)->defaultParams();
  auto R = makeRangeShader(**Surf, P, Sc);
  ASSERT_FALSE(bool(R));
  EXPECT_NE(errorOf(R.takeError()).find("-deriv=ad"), std::string::npos);
  // A surface that differentiates nothing the displacement changes is accepted.
  auto Plain = ShaderModule::load(example("plastic"), AD);
  ASSERT_TRUE(bool(Plain));
  EXPECT_EQ(displacementError(Sc, (*Plain)->desc()), "");
  // Geometry displacement with a light that takes derivatives of Ps.
  Scene Lit = Scene::defaults();
  LoaderOptions PO = baseOptions();
  PO.Mode = "point";
  auto L = loadCompiledLight(input("derivlight"), {}, baseOptions(), Lit, nullptr);
  ASSERT_TRUE(bool(L)) << errorOf(L.takeError());
  Lit.Lights = {std::move(*L)};
  auto PD = loadDisplacement(input("grow"), {}, DisplacementMode::Geometry, baseOptions(),
                             nullptr);
  ASSERT_TRUE(bool(PD));
  Lit.Displace = *PD;
  auto Matte = ShaderModule::load(example("matte"), PO);
  ASSERT_TRUE(bool(Matte));
  Why = displacementError(Lit, (*Matte)->desc());
  EXPECT_NE(Why.find("--displacement-mode=bump"), std::string::npos) << Why;
  auto Bump = loadDisplacement(input("grow"), {}, DisplacementMode::Bump, baseOptions(),
                               nullptr);
  ASSERT_TRUE(bool(Bump));
  Lit.Displace = *Bump;
  EXPECT_EQ(displacementError(Lit, (*Matte)->desc()), "");
  // A range surface with a displacement that has only a point build.
  LoaderOptions RO = baseOptions();
  RO.Mode = "ia";
  auto IA = ShaderModule::load(example("matte"), RO);
  ASSERT_TRUE(bool(IA));
  Why = displacementError(Lit, (*IA)->desc());
  EXPECT_NE(Why.find("has no ia build"), std::string::npos) << Why;
}

} // namespace
