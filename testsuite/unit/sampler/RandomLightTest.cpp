//===- RandomLightTest.cpp - random light shaders over an area -------------===//
//
// The property of issue 20: a surface lit by compiled light shaders, evaluated over
// a cell in IA or AA, contains the point build's Ci and Oi at every point of the
// cell, whatever the lights do. Random light shaders are written as RSL text from
// a seeded generator:
//   - one to three statements, each illuminate(from), illuminate(from, axis,
//     angle) with a cone whose edge crosses the unit sphere, solar(axis, angle) or
//     solar(); Cl set before them or not, assigned or accumulated in the bodies;
//   - bodies with varying conditions (if on Ps or L), and bodies that take
//     derivatives (Du / Dv of length(L), of Ps's components, of L . L);
// lighting random surfaces: diffuse() (matte), diffuse + specular (plastic), and an
// illuminance loop whose body depends on the lights' order (Ci = 0.5 Ci + ...) and
// takes divided differences of L and Cl; sometimes with a built-in point light
// beside them. Each light is checked in two of the ten arithmetic
// configurations (IA and the mixed, bounded and full AA policies, each with dd and
// with ad derivatives, and bounded K = 2 with dd, mixed K = 8 with ad), cycling, so
// every configuration sees a fifth of the 25 lights: the point build's values at the corners and random points of random
// cells must lie in the ranges (checkLitSoundness, no tolerance).
//
//===----------------------------------------------------------------------===//

#include "SamplerTestSupport.h"

#include "sampler/Soundness.h"

#include "llvm/Support/FileSystem.h"
#include "llvm/Support/raw_ostream.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <sstream>

using namespace slc::sampler;

namespace {

struct Config {
  const char *Mode, *Policy, *Deriv;
  int Symbols = 0; ///< AA bounded / mixed K (0: the default 4)
};
const Config Configs[] = {
    {"ia", "", "dd"},           {"aa", "mixed", "dd"},     {"aa", "bounded", "dd"},
    {"aa", "full", "dd"},       {"aa", "bounded", "dd", 2}, {"ia", "", "ad"},
    {"aa", "mixed", "ad"},      {"aa", "bounded", "ad"},   {"aa", "full", "ad"},
    {"aa", "mixed", "ad", 8},
};

std::string num(double X) {
  char B[32];
  std::snprintf(B, sizeof B, "%.4g", X);
  return B;
}
std::string vec(double X, double Y, double Z) {
  return "(" + num(X) + ", " + num(Y) + ", " + num(Z) + ")";
}

/// A random light shader named \p Name.
std::string randomLight(std::mt19937_64 &Rng, const std::string &Name) {
  std::uniform_real_distribution<double> U(0, 1);
  auto Pick = [&](int N) { return int(U(Rng) * N) % N; };
  std::ostringstream S;
  S << "light " << Name << "(float intensity = " << num(6 + 20 * U(Rng)) << ")\n{\n";
  if (Pick(2))
    S << "    Cl = " << num(0.1 * U(Rng)) << ";\n";
  int Statements = 1 + Pick(3);
  for (int I = 0; I < Statements; ++I) {
    // A light position 2 to 5 from the origin, aimed near the unit sphere.
    double Th = 2 * M_PI * U(Rng), Ph = M_PI * (U(Rng) - 0.5), R = 2 + 3 * U(Rng);
    double X = R * std::cos(Th) * std::cos(Ph), Y = R * std::sin(Th) * std::cos(Ph),
           Z = R * std::sin(Ph);
    std::string From = "point " + vec(X, Y, Z);
    std::string Axis = "vector " + vec(-X + 0.5 * (U(Rng) - 0.5),
                                       -Y + 0.5 * (U(Rng) - 0.5),
                                       -Z + 0.5 * (U(Rng) - 0.5));
    // The sphere's half angle seen from R is asin(1/R): cones around it cross it.
    std::string Angle = num(std::asin(1 / R) * (0.4 + 0.8 * U(Rng)));
    switch (Pick(4)) {
    case 0:
      S << "    illuminate(" << From << ") {\n";
      break;
    case 1:
    case 2:
      S << "    illuminate(" << From << ", " << Axis << ", " << Angle << ") {\n";
      break;
    default:
      if (Pick(4))
        S << "    solar(vector " << vec(X, Y, Z) << ", " << num(0.2 * U(Rng)) << ") {\n";
      else
        S << "    solar() {\n";
      break;
    }
    std::string C = "color " + vec(0.3 + 0.7 * U(Rng), 0.3 + 0.7 * U(Rng),
                                   0.3 + 0.7 * U(Rng));
    std::string Falloff = "intensity / max(L . L, 1)";
    std::string Op = Pick(2) ? " = " : " += ";
    switch (Pick(4)) {
    case 0:
      S << "        Cl" << Op << C << " * " << Falloff << ";\n";
      break;
    case 1: // a varying condition inside the body
      S << "        if (zcomp(Ps) > " << num(U(Rng) - 0.5) << ")\n"
        << "            Cl" << Op << C << " * " << Falloff << ";\n"
        << "        else\n"
        << "            Cl" << Op << num(0.5 * U(Rng)) << " * " << Falloff << ";\n";
      break;
    case 2: // derivatives of L and of Ps
      S << "        float d = length(L);\n"
        << "        Cl" << Op << C << " * " << Falloff << " * (1 + 0.05 * abs(Du(d)) + "
        << "0.05 * abs(Dv(xcomp(Ps))));\n";
      break;
    default: // derivatives of L . L, and a condition on L
      S << "        float q = L . L;\n"
        << "        Cl" << Op << C << " * intensity / max(q, 1) * (1 + 0.02 * abs(Du(q) "
        << "+ Dv(q)));\n"
        << "        if (xcomp(L) > 0)\n"
        << "            Cl *= 0.8;\n";
      break;
    }
    S << "    }\n";
  }
  S << "}\n";
  return S.str();
}

/// The surfaces: matte, plastic, and an illuminance loop whose body depends on the
/// lights' order and reads divided differences of L and Cl.
const char *const Surfaces[] = {
    "surface rmatte(float Kd = 1)\n"
    "{\n"
    "    normal Nf = faceforward(normalize(N), I);\n"
    "    Oi = Os;\n"
    "    Ci = Os * Cs * (0.1 + Kd * diffuse(Nf));\n"
    "}\n",
    "surface rplastic(float Ks = 0.5, Kd = 0.5, roughness = 0.1)\n"
    "{\n"
    "    normal Nf = faceforward(normalize(N), I);\n"
    "    vector V = -normalize(I);\n"
    "    Oi = Os;\n"
    "    Ci = Os * (Cs * Kd * diffuse(Nf) + Ks * specular(Nf, V, roughness));\n"
    "}\n",
    "surface rorder(float Kd = 1)\n"
    "{\n"
    "    normal Nf = faceforward(normalize(N), I);\n"
    "    Ci = 0;\n"
    "    illuminance(P, Nf, PI / 2) {\n"
    "        vector Ln = normalize(L);\n"
    "        Ci = 0.5 * Ci + Kd * Cl * (Ln . Nf) + 0.01 * abs(Du(L . L) + Dv(comp(Cl, 0)));\n"
    "    }\n"
    "    Oi = Os;\n"
    "}\n",
};

std::string writeFile(const std::string &Dir, const std::string &Name,
                      const std::string &Text) {
  std::string Path = Dir + "/" + Name + ".sl";
  std::error_code EC;
  llvm::raw_fd_ostream OS(Path, EC);
  EXPECT_FALSE(EC) << Path << ": " << EC.message();
  OS << Text;
  return Path;
}

TEST(RandomLights, PointValuesInsideRanges) {
  const unsigned NumLights = 25;
  std::string Dir = ::testing::TempDir() + "slc-random-lights";
  llvm::sys::fs::create_directories(Dir);
  std::vector<std::string> SurfacePaths;
  for (unsigned I = 0; I < std::size(Surfaces); ++I)
    SurfacePaths.push_back(writeFile(Dir, "surface" + std::to_string(I), Surfaces[I]));
  std::mt19937_64 Rng(20);
  std::uniform_real_distribution<double> U(0, 1);
  test::SoundnessTally Tally;
  unsigned PerConfig[std::size(Configs)] = {};
  for (unsigned I = 0; I < NumLights; ++I) {
    std::string Name = "rlight" + std::to_string(I);
    std::string Text = randomLight(Rng, Name);
    std::string LightPath = writeFile(Dir, Name, Text);
    unsigned Surface = unsigned(U(Rng) * std::size(Surfaces)) % std::size(Surfaces);
    bool WithBuiltin = U(Rng) < 0.3;
    for (unsigned K = 0; K < 2; ++K) {
      unsigned CI = (2 * I + K) % std::size(Configs);
      const Config &C = Configs[CI];
      ++PerConfig[CI];
      Scene Sc = Scene::defaults();
      if (!WithBuiltin)
        Sc.Lights.clear();
      LoaderOptions Base = test::baseOptions();
      Base.AAPolicy = C.Policy;
      Base.Deriv = C.Deriv;
      Base.AASymbols = C.Symbols;
      SoundnessOptions Opts;
      Opts.Cells = 40;
      Opts.PointsPerCell = 24;
      Opts.Seed = 100 + I;
      auto R = checkLitSoundness(SurfacePaths[Surface], C.Mode, Sc,
                                 {{LightPath, {}}}, Base, Opts);
      ASSERT_TRUE(bool(R)) << llvm::toString(R.takeError()) << "\n" << Text;
      char Label[128];
      std::snprintf(Label, sizeof Label, "%-8s surface%u%s %-2s %-7s K%d %s", Name.c_str(),
                    Surface, WithBuiltin ? "+point" : "      ", C.Mode,
                    *C.Policy ? C.Policy : "-", C.Symbols ? C.Symbols : 4, C.Deriv);
      Tally.add(*R, Label);
      EXPECT_EQ(R->Violations, 0u) << Text;
    }
  }
  for (unsigned N : PerConfig)
    EXPECT_EQ(N, 2 * NumLights / std::size(Configs));
  Tally.finish("random lights (" + std::to_string(NumLights) + " lights)");
}

} // namespace
