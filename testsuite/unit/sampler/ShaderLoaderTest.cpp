//===- ShaderLoaderTest.cpp - building, caching, parameters, evaluation ---===//
//
// Uses the hand-written ABI shaders of testsuite/lit/slsample/Inputs (C in the
// form slc emits): builds them into a private cache, checks the cache hit, the
// parameter block (defaults, -p values, errors), the derivative streams, and that
// a compiled point light gives the same light list as the built-in one. The target
// CPU levels: "host" and "generic" have their own cache entries (when the host has a
// level) and give bit-identical point and range outputs of example shaders, the
// ranges containing the point values; an unknown level is an error.
//
//===----------------------------------------------------------------------===//

#include "sampler/CompiledShader.h"
#include "sampler/RangeShader.h"

#include "llvm/Support/FileSystem.h"
#include "llvm/Support/Path.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

using namespace slc::sampler;

namespace {

class Loader : public ::testing::Test {
protected:
  void SetUp() override {
    ASSERT_FALSE(llvm::sys::fs::createUniqueDirectory("slsample-cache", Dir));
    Opts.CacheDir = std::string(Dir);
  }
  void TearDown() override { llvm::sys::fs::remove_directories(Dir); }
  static std::string input(const char *Name) {
    return std::string(SLC_SAMPLER_TEST_INPUTS) + "/" + Name;
  }
  std::unique_ptr<ShaderModule> load(const char *Name) {
    auto M = ShaderModule::load(input(Name), Opts);
    if (!M) {
      ADD_FAILURE() << llvm::toString(M.takeError());
      return nullptr;
    }
    return std::move(*M);
  }
  llvm::SmallString<128> Dir;
  LoaderOptions Opts;
};

TEST_F(Loader, BuildsOnceThenUsesTheCache) {
  auto A = load("testmatte.c");
  ASSERT_TRUE(A);
  EXPECT_FALSE(A->fromCache());
  EXPECT_STREQ(A->desc().name, "testmatte");
  auto B = load("testmatte.c");
  ASSERT_TRUE(B);
  EXPECT_TRUE(B->fromCache());
  EXPECT_EQ(A->objectPath(), B->objectPath());
  // A prebuilt .so loads directly, by the symbol named after its stem.
  LoaderOptions SoOpts = Opts;
  SoOpts.SymbolName = "slc_shader_testmatte";
  auto C = ShaderModule::load(A->objectPath(), SoOpts);
  ASSERT_TRUE(bool(C)) << llvm::toString(C.takeError());
  EXPECT_STREQ((*C)->desc().name, "testmatte");
}

TEST_F(Loader, ParametersDefaultsAndValues) {
  auto M = load("testmatte.c");
  ASSERT_TRUE(M);
  ParamBlock P = M->defaultParams();
  const slrt_param_desc *Tint = &M->desc().params[2];
  auto Read = [&](const slrt_param_desc *D, int I) {
    double X;
    std::memcpy(&X, static_cast<const char *>(P.data()) + D->offset + I * sizeof(double),
                sizeof X);
    return X;
  };
  EXPECT_EQ(Read(Tint, 1), 1.0);
  ASSERT_FALSE(bool(M->setParamAssignment(P, "tint = 0.5,0.25,2")));
  EXPECT_EQ(Read(Tint, 0), 0.5);
  EXPECT_EQ(Read(Tint, 1), 0.25);
  EXPECT_EQ(Read(Tint, 2), 2.0);
  ASSERT_FALSE(bool(M->setParam(P, "tint", "0.75")));
  EXPECT_EQ(Read(Tint, 2), 0.75);
  ASSERT_FALSE(bool(M->setParam(P, "label", "hello")));
  const char *S;
  std::memcpy(&S, static_cast<const char *>(P.data()) + M->desc().params[3].offset,
              sizeof S);
  EXPECT_STREQ(S, "hello");
  EXPECT_EQ(llvm::toString(M->setParam(P, "Kd", "1e999")),
            "bad value '1e999' for parameter 'Kd' (float): expected a number");
  EXPECT_EQ(llvm::toString(M->setParam(P, "kd", "1")),
            "shader 'testmatte' has no parameter 'kd' (parameters: Ka, Kd, tint, label)");
}

TEST_F(Loader, DerivativeStreamsAreFilled) {
  auto M = load("testderiv.c");
  ASSERT_TRUE(M);
  EXPECT_TRUE(M->desc().needs_derivs);
  Scene Sc = Scene::defaults();
  ParamBlock P = M->defaultParams();
  PointCompiledShader S(*M, P, Sc);
  auto C = S.shadePoint(0.3125, 0.625, 1.0 / 64, 1.0 / 32);
  EXPECT_EQ(C[0], 1.0); // Du(s): s = u, dyadic values, exact
  EXPECT_EQ(C[1], 1.0); // Dv(t)
  EXPECT_EQ(C[2], 0.0); // Du(t)
}

TEST_F(Loader, CompiledPointLightMatchesTheBuiltinOne) {
  auto L = load("testpointlight.c");
  ASSERT_TRUE(L);
  EXPECT_EQ(L->desc().kind, SLRT_LIGHT);
  Scene Sc = Scene::defaults();
  ParamBlock P = L->defaultParams();
  ASSERT_FALSE(bool(L->setParam(P, "intensity", "25")));
  ASSERT_FALSE(bool(L->setParam(P, "from", "-4,-4,2")));
  std::shared_ptr<const ShaderModule> Shared(std::move(L));
  Scene Compiled = Sc;
  LightSpec Spec;
  Spec.LightKind = LightSpec::Kind::Shader;
  Spec.Shader = std::make_shared<PointCompiledLight>(Shared, std::move(P), Sc);
  Compiled.Lights = {Spec};
  for (slrt_vec3 Pt : {slrt_vec3{1, 0, 0}, slrt_vec3{0, -1, 0}, slrt_vec3{0.6, 0, 0.8}}) {
    auto A = pointLights(Sc, Pt), B = pointLights(Compiled, Pt);
    ASSERT_EQ(A.size(), 1u);
    ASSERT_EQ(B.size(), 1u);
    EXPECT_FALSE(B[0].isAmbient);
    EXPECT_DOUBLE_EQ(A[0].L.x, B[0].L.x);
    EXPECT_DOUBLE_EQ(A[0].L.z, B[0].L.z);
    EXPECT_DOUBLE_EQ(A[0].Cl.y, B[0].Cl.y);
  }
}

TEST_F(Loader, MatteShaderLitByTheDefaultLight) {
  auto M = load("testmatte.c");
  ASSERT_TRUE(M);
  Scene Sc = Scene::defaults();
  ParamBlock P = M->defaultParams();
  ASSERT_FALSE(bool(M->setParam(P, "Ka", "0")));
  PointCompiledShader S(*M, P, Sc);
  // The sphere point nearest the light: N = L direction, Cl = 1, so Ci = 1.
  // (-4,-4,2)/6 = (cos t cos p, sin t cos p, sin p): p = asin(1/3), t = 225 deg.
  double Phi = std::asin(1.0 / 3), V = (Phi + M_PI / 2) / M_PI;
  auto C = S.shadePoint(225.0 / 360.0, V, 0.01, 0.01);
  EXPECT_NEAR(C[0], 1.0, 1e-12);
  EXPECT_NEAR(C[2], 1.0, 1e-12);
}

TEST_F(Loader, CompilesExampleShadersInProcess) {
  auto M = ShaderModule::load(std::string(SLC_SAMPLER_EXAMPLES) + "/matte.sl", Opts);
  ASSERT_TRUE(bool(M)) << llvm::toString(M.takeError());
  const slrt_shader_desc &D = (*M)->desc();
  EXPECT_STREQ(D.name, "matte");
  EXPECT_EQ(D.kind, SLRT_SURFACE);
  EXPECT_EQ(D.mode, SLRT_MODE_POINT);
  ASSERT_EQ(D.num_params, 2);
  EXPECT_STREQ(D.params[0].name, "Ka");
  EXPECT_STREQ(D.params[1].name, "Kd");
  // Lit by the default light only (no ambient light): Ci = Kd at the sphere point
  // nearest the light, where Cl = 1 and N points at the light.
  Scene Sc = Scene::defaults();
  ParamBlock P = (*M)->defaultParams();
  ASSERT_FALSE(bool((*M)->setParam(P, "Kd", "0.5")));
  PointCompiledShader S(**M, P, Sc);
  double V = (std::asin(1.0 / 3) + M_PI / 2) / M_PI;
  auto C = S.shadePoint(225.0 / 360.0, V, 0.01, 0.01);
  EXPECT_NEAR(C[0], 0.5, 1e-12);
  EXPECT_NEAR(C[1], 0.5, 1e-12);
}

TEST_F(Loader, TargetCpuLevelsHaveTheirOwnCacheEntries) {
  LoaderOptions Host = Opts, Generic = Opts;
  Host.TargetCpu = "host";
  Generic.TargetCpu = "generic";
  auto G = targetCpuFlags("generic");
  ASSERT_TRUE(bool(G)) << llvm::toString(G.takeError());
  EXPECT_TRUE(G->empty());
  auto HF = targetCpuFlags("host");
  ASSERT_TRUE(bool(HF)) << llvm::toString(HF.takeError());
  std::string Flag = hostTargetCpuFlag();
  std::vector<std::string> Expected;
  if (!Flag.empty())
    Expected.push_back(Flag);
  EXPECT_EQ(*HF, Expected);
#if defined(__x86_64__)
  // Every x86-64 CPU the project runs on has SSE4.2 and POPCNT (x86-64-v2).
  EXPECT_TRUE(Flag == "-march=x86-64-v3" || Flag == "-march=x86-64-v2") << Flag;
#endif
  auto A = ShaderModule::load(input("testmatte.c"), Host);
  ASSERT_TRUE(bool(A)) << llvm::toString(A.takeError());
  auto B = ShaderModule::load(input("testmatte.c"), Generic);
  ASSERT_TRUE(bool(B)) << llvm::toString(B.takeError());
  EXPECT_FALSE((*A)->fromCache());
  if (Flag.empty()) {
    // No level on this host: both settings are the same flags, one object.
    EXPECT_TRUE((*B)->fromCache());
    EXPECT_EQ((*A)->objectPath(), (*B)->objectPath());
  } else {
    EXPECT_FALSE((*B)->fromCache());
    EXPECT_NE((*A)->objectPath(), (*B)->objectPath());
  }
  // The default is "host".
  auto C = ShaderModule::load(input("testmatte.c"), Opts);
  ASSERT_TRUE(bool(C)) << llvm::toString(C.takeError());
  EXPECT_TRUE((*C)->fromCache());
  EXPECT_EQ((*C)->objectPath(), (*A)->objectPath());
}

/// The bits of a double (identical values, NaN included, compare equal).
uint64_t bitsOf(double X) {
  uint64_t B;
  std::memcpy(&B, &X, sizeof B);
  return B;
}

TEST_F(Loader, HostAndGenericBuildsGiveIdenticalOutputs) {
  // Without contraction, + - * / sqrt are correctly rounded whatever the instruction
  // set, fma() is exact, and libm is the same library: the host build computes the
  // same doubles as the generic one, lane by lane, in every mode.
  Scene Sc = Scene::defaults();
  auto Build = [&](const std::string &Sl, const char *Mode, const char *Target,
                   const char *Policy = "") {
    LoaderOptions O = Opts;
    O.Mode = Mode;
    O.AAPolicy = Policy;
    O.TargetCpu = Target;
    O.IncludeDirs = {std::string(SLC_SAMPLER_EXAMPLES) + "/include"};
    auto M = ShaderModule::load(std::string(SLC_SAMPLER_EXAMPLES) + "/" + Sl, O);
    EXPECT_TRUE(bool(M)) << Sl << " --mode=" << Mode << " --aa-policy=" << Policy
                         << " --target-cpu=" << Target << ": "
                         << llvm::toString(M.takeError());
    return M ? std::move(*M) : nullptr;
  };
  // Dyadic cells (centre, half widths): corners and centre are exact doubles.
  const Cell Cells[] = {{0.5, 0.5, 0.5, 0.5},
                        {0.625, 0.5625, 0.0625, 0.03125},
                        {0.1875, 0.8125, 0.015625, 0.015625},
                        {0.71875, 0.28125, 0.0078125, 0.00390625}};
  for (const char *Sl : {"matte.sl", "wood.sl"}) {
    SCOPED_TRACE(Sl);
    auto PH = Build(Sl, "point", "host"), PG = Build(Sl, "point", "generic");
    ASSERT_TRUE(PH && PG);
    ParamBlock PHP = PH->defaultParams(), PGP = PG->defaultParams();
    PointCompiledShader PointHost(*PH, PHP, Sc), PointGeneric(*PG, PGP, Sc);
    // IA, and AA with each policy (the mixed default, bounded K = 4, full forms).
    struct RangeBuild {
      const char *Mode, *Policy, *Arith;
    };
    const RangeBuild Builds[] = {{"ia", "", "ia"},
                                 {"aa", "", "am4"},
                                 {"aa", "bounded", "aa4"},
                                 {"aa", "full", "aaf"}};
    for (auto [Mode, Policy, Arith] : Builds) {
      SCOPED_TRACE(std::string(Mode) + " " + Policy);
      auto RH = Build(Sl, Mode, "host", Policy), RG = Build(Sl, Mode, "generic", Policy);
      ASSERT_TRUE(RH && RG);
      if (!hostTargetCpuFlag().empty())
        EXPECT_NE(RH->objectPath(), RG->objectPath());
      ParamBlock RHP = RH->defaultParams(), RGP = RG->defaultParams();
      auto RangeHost = makeRangeShader(*RH, RHP, Sc);
      ASSERT_TRUE(bool(RangeHost)) << llvm::toString(RangeHost.takeError());
      auto RangeGeneric = makeRangeShader(*RG, RGP, Sc);
      ASSERT_TRUE(bool(RangeGeneric)) << llvm::toString(RangeGeneric.takeError());
      EXPECT_STREQ((*RangeHost)->arithName(), Arith);
      EXPECT_STREQ((*RangeGeneric)->arithName(), Arith);
      int Inside = 0;
      for (const Cell &C : Cells) {
        double Du = 2 * C.HU, Dv = 2 * C.HV;
        SampleContext CtxH, CtxG;
        RangeOutputs H = (*RangeHost)->evalCell(C, Du, Dv, CtxH);
        RangeOutputs G = (*RangeGeneric)->evalCell(C, Du, Dv, CtxG);
        EXPECT_EQ(CtxH.LoopCapHits, CtxG.LoopCapHits);
        for (int K = 0; K < 3; ++K) {
          EXPECT_EQ(bitsOf(H.Ci[K].lo), bitsOf(G.Ci[K].lo)) << "Ci lo " << K;
          EXPECT_EQ(bitsOf(H.Ci[K].hi), bitsOf(G.Ci[K].hi)) << "Ci hi " << K;
          EXPECT_EQ(bitsOf(H.Oi[K].lo), bitsOf(G.Oi[K].lo)) << "Oi lo " << K;
          EXPECT_EQ(bitsOf(H.Oi[K].hi), bitsOf(G.Oi[K].hi)) << "Oi hi " << K;
        }
        for (double X : {-1.0, 0.0, 1.0})
          for (double Y : {-1.0, 0.0, 1.0}) {
            double U = C.U0 + X * C.HU, V = C.V0 + Y * C.HV;
            PointOutputs A = PointHost.shadeOutputs(U, V, Du, Dv);
            PointOutputs B = PointGeneric.shadeOutputs(U, V, Du, Dv);
            for (int K = 0; K < 3; ++K) {
              EXPECT_EQ(bitsOf(A.Ci[K]), bitsOf(B.Ci[K])) << "point Ci " << K;
              EXPECT_EQ(bitsOf(A.Oi[K]), bitsOf(B.Oi[K])) << "point Oi " << K;
              if (std::isnan(A.Ci[K]))
                continue;
              EXPECT_TRUE(H.Ci[K].lo <= A.Ci[K] && A.Ci[K] <= H.Ci[K].hi)
                  << "Ci " << K << " = " << A.Ci[K] << " outside [" << H.Ci[K].lo << ", "
                  << H.Ci[K].hi << "] at (" << U << ", " << V << ")";
              EXPECT_TRUE(H.Oi[K].lo <= A.Oi[K] && A.Oi[K] <= H.Oi[K].hi) << "Oi " << K;
              ++Inside;
            }
          }
      }
      EXPECT_GT(Inside, 0); // the containment check ran
    }
  }
}

TEST_F(Loader, UnknownTargetCpuIsAnError) {
  LoaderOptions O = Opts;
  O.TargetCpu = "native";
  const char *Expected = "unknown target CPU level 'native' (expected host or generic)";
  auto M = ShaderModule::load(input("testmatte.c"), O);
  ASSERT_FALSE(bool(M));
  EXPECT_EQ(llvm::toString(M.takeError()), Expected);
  bool FromCache = false;
  auto Obj = buildSharedObject("int x;", O, FromCache);
  ASSERT_FALSE(bool(Obj));
  EXPECT_EQ(llvm::toString(Obj.takeError()), Expected);
}

TEST_F(Loader, ErrorsNameTheProblem) {
  auto Missing = ShaderModule::load(input("nothere.sl"), Opts);
  ASSERT_FALSE(bool(Missing));
  EXPECT_NE(llvm::toString(Missing.takeError()).find("no such file"), std::string::npos);
  auto Broken = ShaderModule::load(input("broken.c"), Opts);
  ASSERT_FALSE(bool(Broken));
  EXPECT_NE(llvm::toString(Broken.takeError()).find("the emitted C did not compile"),
            std::string::npos);
  LoaderOptions Ia = Opts;
  Ia.Mode = "ia";
  auto Wrong = ShaderModule::load(input("testmatte.c"), Ia);
  ASSERT_FALSE(bool(Wrong));
  EXPECT_NE(llvm::toString(Wrong.takeError())
                .find("is a point-mode shader, but --mode=ia was asked for"),
            std::string::npos);
}

} // namespace
