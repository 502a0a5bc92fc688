//===- NoiseGradientTest.cpp - noise derivatives for --deriv=ad -------------===//
//
// slrt_noise1_grad / slrt_noise3_grad (the point derivatives --deriv=ad uses) agree
// with central differences of the point noise, and the interval and affine
// enclosures over random boxes of up to two lattice cells contain the point
// gradient at random points of the box (and corners); a box wider than two cells
// gives the entire line. Seeded; no tolerance in the containment checks.
//
//===----------------------------------------------------------------------===//

#include "slrt/abi.h"
#include "slrt/noise.h"
#include "slrt/noise_aa.h"
#include "slrt/noise_ia.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

bool inside(double V, slrt_interval R) { return V >= R.lo && V <= R.hi; }

TEST(NoiseGradient, PointMatchesCentralDifferences) {
  std::mt19937_64 Rng(7);
  std::uniform_real_distribution<double> U(-20.0, 20.0);
  const double H = 1e-6;
  int Checked = 0;
  for (int I = 0; I < 2000; ++I) {
    slrt_vec3 P = slrt_v3(U(Rng), U(Rng), U(Rng));
    slrt_vec3 G = slrt_noise3_grad(P);
    double Gk[3] = {G.x, G.y, G.z};
    for (int K = 0; K < 3; ++K) {
      slrt_vec3 A = P, B = P;
      (&A.x)[K] += H;
      (&B.x)[K] -= H;
      double Fd = (slrt_noise3(A) - slrt_noise3(B)) / (2 * H);
      EXPECT_NEAR(Gk[K], Fd, 1e-5 * (1 + std::fabs(Fd))) << "axis " << K;
      ++Checked;
    }
    double X = U(Rng);
    double Fd1 = (slrt_noise1(X + H) - slrt_noise1(X - H)) / (2 * H);
    EXPECT_NEAR(slrt_noise1_grad(X), Fd1, 1e-5 * (1 + std::fabs(Fd1)));
  }
  EXPECT_EQ(Checked, 6000);
}

TEST(NoiseGradient, RangeEnclosuresContainPointGradients) {
  std::mt19937_64 Rng(11);
  std::uniform_real_distribution<double> U(-20.0, 20.0), W(0.0, 1.0);
  long Violations = 0, Checked = 0;
  for (int I = 0; I < 1000; ++I) {
    double C[3], Hw[3];
    for (int K = 0; K < 3; ++K) {
      C[K] = U(Rng);
      Hw[K] = std::pow(10.0, -4.0 + 3.5 * W(Rng)); // half-widths 1e-4 .. 0.3
    }
    slrt_interval3 Box = slrt_ia3_make(slrt_ia_make(C[0] - Hw[0], C[0] + Hw[0]),
                                       slrt_ia_make(C[1] - Hw[1], C[1] + Hw[1]),
                                       slrt_ia_make(C[2] - Hw[2], C[2] + Hw[2]));
    slrt_interval3 GI = slrt_ia_noise3_grad(Box);
    slrt_aa4_3 PA = slrt_aa4_3_make(slrt_aa4_input(C[0], Hw[0], 0),
                                    slrt_aa4_input(C[1], Hw[1], 1),
                                    slrt_aa4_input(C[2], Hw[2], 2));
    slrt_aa4_3 GA = slrt_aa4_noise3_grad(PA);
    slrt_am4_3 PM = slrt_am4_3_make(slrt_am4_input(C[0], Hw[0], 0),
                                    slrt_am4_input(C[1], Hw[1], 1),
                                    slrt_am4_input(C[2], Hw[2], 2));
    slrt_am4_3 GM = slrt_am4_noise3_grad(PM);
    slrt_interval R[3][3] = {{GI.x, GI.y, GI.z},
                             {slrt_aa4_range(GA.x), slrt_aa4_range(GA.y), slrt_aa4_range(GA.z)},
                             {slrt_am4_range(GM.x), slrt_am4_range(GM.y), slrt_am4_range(GM.z)}};
    for (int S = 0; S < 24; ++S) {
      double T[3];
      for (int K = 0; K < 3; ++K)
        T[K] = S < 8 ? ((S >> K) & 1 ? C[K] + Hw[K] : C[K] - Hw[K])
                     : C[K] + Hw[K] * (2 * W(Rng) - 1);
      slrt_vec3 G = slrt_noise3_grad(slrt_v3(T[0], T[1], T[2]));
      double Gk[3] = {G.x, G.y, G.z};
      for (int M = 0; M < 3; ++M)
        for (int K = 0; K < 3; ++K) {
          ++Checked;
          if (!inside(Gk[K], R[M][K]) && Violations++ < 5)
            ADD_FAILURE() << "mode " << M << " axis " << K << ": " << Gk[K] << " outside ["
                          << R[M][K].lo << ", " << R[M][K].hi << "]";
        }
    }
  }
  EXPECT_EQ(Violations, 0);
  EXPECT_EQ(Checked, 1000L * 24 * 9);
}

TEST(NoiseGradient, WideBoxesAreEntire) {
  slrt_interval3 Box = slrt_ia3_make(slrt_ia_make(0.2, 5.7), slrt_ia_make(0.1, 0.2),
                                     slrt_ia_make(0.3, 0.4));
  slrt_interval3 G = slrt_ia_noise3_grad(Box);
  EXPECT_EQ(G.x.lo, -SLRT_INF);
  EXPECT_EQ(G.x.hi, SLRT_INF);
  slrt_interval G1 = slrt_ia_noise1_grad(slrt_ia_make(-3.0, 3.0));
  EXPECT_EQ(G1.lo, -SLRT_INF);
}

} // namespace
