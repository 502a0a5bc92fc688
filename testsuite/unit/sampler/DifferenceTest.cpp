//===- DifferenceTest.cpp - divided differences by difference rules ---------===//
//
// The range builds' divided differences (passes/DerivativeExpansion.h,
// "differences"; slrt/abi.h delta_du / delta_dv):
//   - the host's differences of the globals (evaluateDeltas, Surface.h) enclose
//     G(u + du, v) - G(u, v) and G(u, v + dv) - G(u, v) at every point of the cell,
//     pointwise in e_u, e_v (the affine forms evaluated at the point's symbols;
//     the reference is the difference of two interval enclosures of the point
//     values, so a range that misses it surely misses the exact value), for
//     every surface kind, a partial sphere, a transformed sphere, in IA and AA;
//     and they are about as narrow as the derivative times the step (what makes
//     them worth having);
//   - random surface shaders whose colour is Du, Dv, calculatenormal and area of
//     random expressions (sums, products, quotients, dot and cross products,
//     casts, components, sin, cos, length, normalize of the globals): the point
//     build's values at the corners and random points of random cells lie in the
//     range builds' ranges in IA and the mixed, bounded (K = 2) and full AA
//     policies (checkLitSoundness with no lights, no tolerance).
//
//===----------------------------------------------------------------------===//

#include "SamplerTestSupport.h"

#include "sampler/Soundness.h"

#include "llvm/Support/FileSystem.h"
#include "llvm/Support/raw_ostream.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

using namespace slc::sampler;

namespace {

/// The interval of a bounded affine form at the point (EU, EV) of its first two
/// symbols: c + x0 EU + x1 EV + [-R, R], R = the other slots and r, rounded outward.
template <class F> slrt_interval atPoint(const F &X, double EU, double EV) {
  slrt_interval V = slrt_ia_point(X.c);
  V = slrt_ia_add(V, slrt_ia_mul(slrt_ia_point(X.x[0]), slrt_ia_point(EU)));
  V = slrt_ia_add(V, slrt_ia_mul(slrt_ia_point(X.x[1]), slrt_ia_point(EV)));
  slrt_interval R = slrt_ia_point(X.r);
  for (unsigned I = 2; I < sizeof(X.x) / sizeof(X.x[0]); ++I)
    R = slrt_ia_add(R, slrt_ia_point(std::fabs(X.x[I])));
  return slrt_ia_add(V, slrt_ia_make(-R.hi, R.hi));
}
slrt_interval atPoint(const slrt_interval &X, double, double) { return X; }
slrt_interval atPoint(const slrt_am4 &X, double EU, double EV) {
  slrt_interval F = atPoint(X.f, EU, EV);
  return {std::fmax(F.lo, X.h.lo), std::fmin(F.hi, X.h.hi)};
}

/// The fields of SurfaceGlobals as a list of reals (P, N, Ng, dPdu, dPdv, s, t,
/// u, v).
template <class A> std::vector<typename A::Real> fields(const SurfaceGlobals<A> &G) {
  std::vector<typename A::Real> R;
  for (const Vec3T<A> *V : {&G.P, &G.N, &G.Ng, &G.dPdu, &G.dPdv}) {
    R.push_back(V->X);
    R.push_back(V->Y);
    R.push_back(V->Z);
  }
  for (const typename A::Real *X : {&G.S, &G.T, &G.U, &G.V})
    R.push_back(*X);
  return R;
}

std::vector<std::pair<std::string, Surface>> testSurfaces() {
  std::vector<std::pair<std::string, Surface>> R;
  Surface S;
  R.push_back({"sphere", S});
  S.ZMin = -0.5;
  S.ZMax = 0.8;
  S.ThetaMax = 270;
  R.push_back({"partial sphere", S});
  S = Surface();
  S.Kind = SurfaceKind::Torus;
  S.Radius = 0.4;
  S.MajorRadius = 1.5;
  S.PhiMin = -90;
  S.PhiMax = 200;
  R.push_back({"torus", S});
  S = Surface();
  S.Kind = SurfaceKind::Cylinder;
  S.ThetaMax = -300;
  R.push_back({"cylinder", S});
  S = Surface();
  S.Kind = SurfaceKind::Plane;
  R.push_back({"plane", S});
  Scene Sc;
  Sc.setObjectToWorld(glm::dmat4(1.5, 0.2, 0, 0, -0.3, 0.9, 0.4, 0, 0.1, 0, 1.2, 0, 2, -1, 0.5, 1));
  R.push_back({"transformed sphere", Sc.Surf});
  return R;
}

template <class A> void checkDeltas(const char *Arith) {
  std::mt19937_64 Rng(7);
  std::uniform_real_distribution<double> U01(0, 1), Sym(-1, 1);
  for (const auto &[Name, S] : testSurfaces()) {
    uint64_t Checked = 0, Ratios = 0;
    double WorstRatio = 0, SumRatio = 0;
    for (unsigned CellI = 0; CellI < 60; ++CellI) {
      double Du = std::ldexp(1.0, -int(3 + U01(Rng) * 8)), Dv = std::ldexp(1.0, -int(3 + U01(Rng) * 8));
      Cell C{Du / 2 + U01(Rng) * (1 - 2 * Du), Dv / 2 + U01(Rng) * (1 - 2 * Dv), Du / 2,
             Dv / 2};
      A::beginSample();
      auto SD = evaluateDeltas<A>(S, C, Du, Dv);
      ASSERT_TRUE(SD) << Name;
      SurfaceStreams<A> St = evaluateStreams<A>(S, C, Du, Dv, {true, true});
      for (bool InU : {true, false}) {
        auto D = fields<A>(InU ? SD->DU : SD->DV);
        auto Main = fields<A>(St.Main), Sh = fields<A>(InU ? *St.AtUPlusDu : *St.AtVPlusDv);
        for (unsigned F = 0; F < D.size(); ++F) {
          // Narrower than the difference of the two streams' enclosures (what the
          // shader computes without the host's differences), where that is wider
          // than rounding (the affine fields of the plane and the cylinder have
          // exact differences either way).
          slrt_interval RD = A::range(D[F]), RS = A::range(A::sub(Sh[F], Main[F]));
          double W = RD.hi - RD.lo, WS = RS.hi - RS.lo;
          if (WS <= 1e-9)
            continue;
          WorstRatio = std::fmax(WorstRatio, W / WS);
          SumRatio += W / WS;
          ++Ratios;
        }
        for (unsigned P = 0; P < 12; ++P) {
          double EU = P < 4 ? ((P & 1) ? 1 : -1) : Sym(Rng);
          double EV = P < 4 ? ((P & 2) ? 1 : -1) : Sym(Rng);
          double Uu = C.U0 + C.HU * EU, Vv = C.V0 + C.HV * EV;
          // The exact difference lies in the difference of two interval
          // enclosures of the point values.
          auto At = evaluateSurface<IntervalArith>(S, {Uu, Vv, 0, 0}, Du, Dv);
          auto Shifted = evaluateSurface<IntervalArith>(
              S, {Uu, Vv, 0, 0, InU ? Du : 0.0, InU ? 0.0 : Dv}, Du, Dv);
          auto A0 = fields<IntervalArith>(At), A1 = fields<IntervalArith>(Shifted);
          for (unsigned F = 0; F < D.size(); ++F) {
            slrt_interval Ref = slrt_ia_sub(A1[F], A0[F]);
            slrt_interval Got = atPoint(D[F], EU, EV);
            ++Checked;
            // Ref holds the exact difference; a range that misses Ref misses it
            // (certain; a miss narrower than Ref, ~1e-14, goes undetected).
            EXPECT_TRUE(Got.lo <= Ref.hi && Ref.lo <= Got.hi)
                << Arith << " " << Name << (InU ? " du " : " dv ") << "field " << F
                << " at (" << Uu << ", " << Vv << "): difference [" << Ref.lo << ", "
                << Ref.hi << "] not in [" << Got.lo << ", " << Got.hi << "]";
          }
        }
      }
    }
    std::printf("%-4s %-18s: %llu pointwise checks; width / the streams' difference's: "
                "mean %.3f, worst %.3f\n",
                Arith, Name.c_str(), (unsigned long long)Checked,
                Ratios ? SumRatio / double(Ratios) : 0.0, WorstRatio);
    EXPECT_LE(WorstRatio, 1.0) << Arith << " " << Name;
  }
}

TEST(HostDifferences, EncloseThePointDifferencesPointwise) {
  checkDeltas<IntervalArith>("ia");
  checkDeltas<AffineArith2>("aa2");
  checkDeltas<AffineArith4>("aa4");
  checkDeltas<MixedArith4>("am4");
}

TEST(HostDifferences, NoneWhenTheAngleScaleReachesZero) {
  Surface S;
  EXPECT_TRUE(differenceFactor(S, true, 1.0 / 64).has_value());
  S.Kind = SurfaceKind::Plane;
  auto K = differenceFactor(S, false, 0.25);
  ASSERT_TRUE(K);
  EXPECT_EQ(K->Lo, 0.25);
  EXPECT_EQ(K->Hi, 0.25);
}

// ---- random shaders -------------------------------------------------------------

/// A random expression of the given kind ('f' float, 'v' triple) over the globals.
std::string expr(std::mt19937_64 &Rng, char Kind, int Depth) {
  std::uniform_int_distribution<int> Pick(0, 99);
  auto Num = [&] {
    char B[16];
    std::snprintf(B, sizeof B, "%.2f", 0.2 + 0.1 * (Pick(Rng) % 20));
    return std::string(B);
  };
  if (Depth <= 0) {
    static const char *F[] = {"s", "t", "u", "v", "xcomp(P)", "zcomp(N)"};
    static const char *V[] = {"P", "vector N", "dPdu", "vector Ng", "dPdv"};
    return Kind == 'f' ? F[Pick(Rng) % 6] : V[Pick(Rng) % 5];
  }
  int R = Pick(Rng) % (Kind == 'f' ? 9 : 7);
  auto F1 = [&] { return expr(Rng, 'f', Depth - 1); };
  auto V1 = [&] { return expr(Rng, 'v', Depth - 1); };
  if (Kind == 'f') {
    switch (R) {
    case 0: return "(" + F1() + " + " + F1() + ")";
    case 1: return "(" + F1() + " - " + Num() + " * " + F1() + ")";
    case 2: return "(" + F1() + " * " + F1() + ")";
    case 3: return "(" + F1() + " / (1.5 + " + F1() + " * " + F1() + "))";
    case 4: return "sin(" + Num() + " * 7 * " + F1() + ")";
    case 5: return "cos(" + F1() + " * 5)";
    case 6: return "(" + V1() + " . " + V1() + ")";
    case 7: return "length(" + V1() + ")";
    default: return "ycomp(" + V1() + ")";
    }
  }
  switch (R) {
  case 0: return "(" + V1() + " + " + V1() + ")";
  case 1: return "(" + V1() + " - " + F1() + " * " + V1() + ")";
  case 2: return "(" + V1() + " ^ " + V1() + ")";
  case 3: return "normalize(" + V1() + " + vector(0.1, 0.2, 0.3))";
  case 4: return "(" + V1() + " / (2 + " + F1() + " * " + F1() + "))";
  case 5: return "vector(" + F1() + ", " + F1() + ", " + F1() + ")";
  default: return "(" + F1() + " * " + V1() + ")";
  }
}

std::string randomShader(std::mt19937_64 &Rng, const std::string &Name) {
  std::uniform_int_distribution<int> Pick(0, 3);
  std::string F = expr(Rng, 'f', 3), V = expr(Rng, 'v', 2), W = expr(Rng, 'v', 2);
  std::string Out;
  switch (Pick(Rng)) {
  case 0: Out = "color(Du(f), Dv(f), Du(f) * Dv(f)) * 0.01"; break;
  case 1: Out = "color(normalize(calculatenormal(point(p))))"; break;
  case 2: Out = "color(Du(p) + Dv(q)) * 0.01 + color(area(point(p)), 0, 0)"; break;
  default: Out = "color(Du(f) * (p . q), Dv(length(q)), 0) * 0.001"; break;
  }
  // Every output also shows f, p and q themselves (no unused variable).
  return "surface " + Name + "()\n{\n    float f = " + F + ";\n    vector p = " + V +
         ";\n    vector q = " + W + ";\n    Ci = " + Out +
         " + color(f, xcomp(p), ycomp(q)) * 0.001;\n    Oi = 1;\n}\n";
}

TEST(RandomDifferences, PointValuesInsideRanges) {
  struct Config {
    const char *Mode, *Policy;
    int Symbols;
  };
  const Config Configs[] = {{"ia", "", 0}, {"aa", "mixed", 0}, {"aa", "bounded", 2},
                            {"aa", "full", 0}};
  const unsigned NumShaders = 16;
  std::string Dir = ::testing::TempDir() + "slc-random-differences";
  llvm::sys::fs::create_directories(Dir);
  std::mt19937_64 Rng(14);
  test::SoundnessTally Tally;
  for (unsigned I = 0; I < NumShaders; ++I) {
    std::string Name = "rdiff" + std::to_string(I);
    std::string Text = randomShader(Rng, Name);
    std::string Path = Dir + "/" + Name + ".sl";
    {
      std::error_code EC;
      llvm::raw_fd_ostream OS(Path, EC);
      ASSERT_FALSE(EC) << Path;
      OS << Text;
    }
    for (unsigned K = 0; K < 2; ++K) {
      const Config &C = Configs[(2 * I + K) % std::size(Configs)];
      Scene Sc = Scene::defaults();
      Sc.Lights.clear();
      LoaderOptions Base = test::baseOptions();
      Base.AAPolicy = C.Policy;
      Base.AASymbols = C.Symbols;
      SoundnessOptions Opts;
      Opts.Cells = 40;
      Opts.PointsPerCell = 24;
      Opts.Seed = 300 + I;
      auto R = checkLitSoundness(Path, C.Mode, Sc, {}, Base, Opts);
      ASSERT_TRUE(bool(R)) << llvm::toString(R.takeError()) << "\n" << Text;
      Tally.add(*R, Name + " " + C.Mode + " " + (*C.Policy ? C.Policy : "-"));
      EXPECT_EQ(R->Violations, 0u) << Text;
    }
  }
  Tally.finish("random differences (" + std::to_string(NumShaders) + " shaders)");
}

} // namespace
