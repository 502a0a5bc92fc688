// Soundness and tightness of the range noise (runtime/src/noise_ia.c, noise_aa.c).
//
// Soundness: for random boxes of every kind (tiny, sub-cell, straddling one lattice
// line, straddling lines in two axes, huge) the long double reference of the noise
// polynomial at dense sample points must lie inside the IA and AA results: zero
// violations, no tolerance. Box bounds are dyadic so that the affine input forms
// mid + rad e_k describe exactly the sampled box. Tightness: the width of the
// result over small boxes divided by the sampled width (a lower bound of the true
// width, so the printed factors are upper bounds of the true overestimation).
#include "NoiseRangeSupport.h"
#include "NoiseTestSupport.h"

#include "slrt/noise_aa.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

namespace {

double snap(double X) { return std::ldexp(std::round(std::ldexp(X, 40)), -40); }

Box snapBox(Box B, int Dims) {
  for (int K = 0; K < Dims; ++K) {
    B.Lo[K] = snap(B.Lo[K]);
    B.Hi[K] = std::max(snap(B.Hi[K]), B.Lo[K]);
  }
  return B;
}

/// Affine inputs for a box: axis k is mid_k + rad_k e_k (slot k).
std::vector<slrt_aa4> boxForms(const Box &B, int Dims) {
  std::vector<slrt_aa4> X(Dims);
  for (int K = 0; K < Dims; ++K)
    X[K] = slrt_aa4_input(0.5 * (B.Lo[K] + B.Hi[K]), 0.5 * (B.Hi[K] - B.Lo[K]), K);
  return X;
}

std::vector<slrt_interval> boxIntervals(const Box &B, int Dims) {
  std::vector<slrt_interval> X(Dims);
  for (int K = 0; K < Dims; ++K)
    X[K] = slrt_ia_make(B.Lo[K], B.Hi[K]);
  return X;
}

struct Tally {
  long Boxes = 0, Samples = 0, Violations = 0;
};

bool inside(slrt_interval R, long double V) { return R.lo <= V && V <= R.hi; }

const BoxKind AllKinds[] = {BoxKind::Tiny,        BoxKind::SubCell,
                            BoxKind::StraddleOne, BoxKind::StraddleTwo,
                            BoxKind::ThreeCells,  BoxKind::Huge};

// One soundness sweep: signed noise in IA and in AA with each method, plus the
// mapped (RSL) noise in IA and AA, against the long double reference.
void soundnessSweep(const double *Period, unsigned Seed) {
  std::mt19937_64 Rng(Seed);
  int BoxesPerKind = slcFullTests() ? 3000 : 150;
  int SamplesPerBox = slcFullTests() ? 400 : 120;
  const slrt_noise_aa_method Methods[] = {SLRT_NOISE_AA_BEST, SLRT_NOISE_AA_PAPER,
                                          SLRT_NOISE_AA_MEAN_VALUE};
  for (int Dims = 1; Dims <= 4; ++Dims) {
    for (BoxKind Kind : AllKinds) {
      if (Kind == BoxKind::StraddleTwo && Dims < 2)
        continue;
      Tally T;
      for (int I = 0; I < BoxesPerKind; ++I) {
        Box B = snapBox(randomBox(Rng, Dims, Kind), Dims);
        int Channel = I % 3;
        std::vector<slrt_interval> XI = boxIntervals(B, Dims);
        std::vector<slrt_aa4> XA = boxForms(B, Dims);
        slrt_interval Ranges[5];
        Ranges[0] = slrt_ia_noise_signed(Dims, XI.data(), Period, Channel);
        for (int M = 0; M < 3; ++M)
          Ranges[1 + M] = slrt_aa4_range(
              slrt_aa4_noise_signed(Dims, XA.data(), Period, Channel, Methods[M]));
        slrt_interval MappedIA = slrt_ia_noise_map(Dims, Ranges[0]);
        ++T.Boxes;
        for (const std::vector<double> &P : boxSamples(Rng, Dims, B, SamplesPerBox)) {
          long double S = refSigned(Dims, P.data(), Period, Channel);
          long double M = refMapped(Dims, P.data(), Period, Channel);
          ++T.Samples;
          for (int R = 0; R < 4; ++R)
            T.Violations += !inside(Ranges[R], S);
          T.Violations += !inside(MappedIA, M);
          if (T.Violations != 0) {
            ADD_FAILURE() << "violation dims " << Dims << " kind " << boxKindName(Kind)
                          << " box [" << B.Lo[0] << ", " << B.Hi[0] << "] value "
                          << (double)S;
            return;
          }
        }
      }
      std::printf("%s dims %d %-28s boxes %ld samples %ld violations %ld\n",
                  Period ? "pnoise" : "noise", Dims, boxKindName(Kind), T.Boxes,
                  T.Samples, T.Violations);
      EXPECT_EQ(T.Violations, 0);
    }
  }
}

TEST(NoiseRange, SoundnessIAandAA) { soundnessSweep(nullptr, 101); }

TEST(NoiseRange, SoundnessPeriodic) {
  const double Period[4] = {3, 2, 5, 1};
  soundnessSweep(Period, 102);
}

// The RSL entry points (mapped, triple channels, aa2/aa8/aaf variants) on surface-like
// inputs: a 3D parallelogram c + a e_u + b e_v with dyadic coefficients, sampled at
// dyadic (e_u, e_v) so that the sample points are exact.
TEST(NoiseRange, SoundnessSurfaceInputsAllTypes) {
  std::mt19937_64 Rng(103);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int Cases = slcFullTests() ? 20000 : 1500;
  long Samples = 0, Violations = 0;
  for (int I = 0; I < Cases; ++I) {
    double Scale = std::pow(10.0, -4 + 4.5 * (U(Rng) + 1) / 2);
    double C[3], A[3], Bv[3];
    for (int K = 0; K < 3; ++K) {
      C[K] = std::ldexp(std::round(std::ldexp(20 * U(Rng), 30)), -30);
      A[K] = std::ldexp(std::round(std::ldexp(Scale * U(Rng), 30)), -30);
      Bv[K] = std::ldexp(std::round(std::ldexp(Scale * U(Rng), 30)), -30);
    }
    slrt_aa2_3 P2;
    slrt_aa8_3 P8;
    slrt_aaf_3 PF;
    slrt_aa2 *C2[3] = {&P2.x, &P2.y, &P2.z};
    slrt_aa8 *C8[3] = {&P8.x, &P8.y, &P8.z};
    slrt_aaf *CF[3] = {&PF.x, &PF.y, &PF.z};
    slrt_aaf_reset(SLRT_AAF_FIRST_FRESH);
    for (int K = 0; K < 3; ++K) {
      *C2[K] = slrt_aa2_add(slrt_aa2_input(C[K], A[K], 0), slrt_aa2_input(0, Bv[K], 1));
      *C8[K] = slrt_aa8_add(slrt_aa8_input(C[K], A[K], 0), slrt_aa8_input(0, Bv[K], 1));
      *CF[K] = slrt_aaf_add(slrt_aaf_input(C[K], A[K], 0), slrt_aaf_input(0, Bv[K], 1));
    }
    slrt_interval R2 = slrt_aa2_range(slrt_aa2_noise3(P2));
    slrt_interval RF = slrt_aaf_range(slrt_aaf_noise3(PF));
    slrt_aa8_3 V8 = slrt_aa8_vnoise3(P8);
    slrt_interval R8[3] = {slrt_aa8_range(V8.x), slrt_aa8_range(V8.y),
                           slrt_aa8_range(V8.z)};
    for (int S = 0; S < 64; ++S) {
      double Eu = std::ldexp(std::round(std::ldexp(U(Rng), 10)), -10);
      double Ev = std::ldexp(std::round(std::ldexp(U(Rng), 10)), -10);
      if (S < 4) {
        Eu = S & 1 ? 1 : -1;
        Ev = S & 2 ? 1 : -1;
      }
      double X[3];
      for (int K = 0; K < 3; ++K)
        X[K] = C[K] + A[K] * Eu + Bv[K] * Ev; // exact: dyadic, < 53 bits
      ++Samples;
      Violations += !inside(R2, refMapped(3, X, nullptr, 0));
      Violations += !inside(RF, refMapped(3, X, nullptr, 0));
      for (int Ch = 0; Ch < 3; ++Ch)
        Violations += !inside(R8[Ch], refMapped(3, X, nullptr, Ch));
    }
  }
  std::printf("surface inputs: %d cases, %ld samples, %ld violations\n", Cases, Samples,
              Violations);
  EXPECT_EQ(Violations, 0);
}

TEST(NoiseRange, HugeBoxesGiveTheFullRange) {
  slrt_interval X[3] = {slrt_ia_make(0.5, 4.5), slrt_ia_make(0, 0.5),
                        slrt_ia_make(0, 0.5)};
  slrt_interval R = slrt_ia_noise_map(3, slrt_ia_noise_signed(3, X, nullptr, 0));
  EXPECT_EQ(R.lo, 0.0);
  EXPECT_EQ(R.hi, 1.0);
  slrt_interval Inf[1] = {slrt_ia_make(0, INFINITY)};
  EXPECT_EQ(slrt_ia_noise_signed(1, Inf, nullptr, 0).hi, slrt_noise_bound(1));
  slrt_aa4 Wide = slrt_aa4_input(10, 3, 0);
  slrt_interval RA = slrt_aa4_range(slrt_aa4_noise1(Wide));
  EXPECT_LE(RA.lo, 0.0);
  EXPECT_GE(RA.hi, 1.0);
}

// DESIGN 11: noise must not collapse to its full range when an area touches or
// crosses a lattice line (the Sh arithmetic branch did).
TEST(NoiseRange, LatticeLinesDoNotCollapseToFullRange) {
  const double Corners[][2] = {{0.99, 1.01}, {1.0, 1.02}, {0.98, 1.0}, {-0.01, 0.01}};
  for (const auto &C : Corners) {
    slrt_aa4_3 P = {slrt_aa4_input(0.5 * (C[0] + C[1]), 0.5 * (C[1] - C[0]), 0),
                    slrt_aa4_input(3.5, 0.01, 1), slrt_aa4_input(-2.25, 0.01, 2)};
    slrt_interval3 Q = {slrt_ia_make(C[0], C[1]), slrt_ia_make(3.49, 3.51),
                        slrt_ia_make(-2.26, -2.24)};
    slrt_interval RA = slrt_aa4_range(slrt_aa4_noise3(P));
    slrt_interval RI = slrt_ia_noise3(Q);
    EXPECT_LT(RA.hi - RA.lo, 0.05) << C[0];
    EXPECT_LT(RI.hi - RI.lo, 0.1) << C[0];
    EXPECT_NE(P.x.x[0], 0.0);
    // The default keeps the dependence on the input symbol across the line.
    EXPECT_NE(slrt_aa4_noise3(P).x[0], 0.0) << C[0];
  }
}

// Sampled width of the mapped noise over a box (a lower bound of the true width).
double sampledWidth(std::mt19937_64 &Rng, int Dims, const Box &B, int N) {
  double Lo = 2, Hi = -1;
  for (const std::vector<double> &P : boxSamples(Rng, Dims, B, N)) {
    double V = (double)refMapped(Dims, P.data(), nullptr, 0);
    Lo = std::min(Lo, V);
    Hi = std::max(Hi, V);
  }
  return Hi - Lo;
}

double median(std::vector<double> V) {
  std::sort(V.begin(), V.end());
  return V[V.size() / 2];
}

// Factors (result width / sampled width) for small boxes inside one cell.
TEST(NoiseRange, TightnessInsideOneCell) {
  std::mt19937_64 Rng(104);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (double W : {1e-4, 1e-3, 1e-2, 1e-1}) {
    std::vector<double> FIA, FAA;
    for (int I = 0; I < 200; ++I) {
      Box B;
      for (int K = 0; K < 3; ++K) {
        B.Lo[K] = snap(std::floor(40 * U(Rng)) + (1 - W) * U(Rng));
        B.Hi[K] = snap(B.Lo[K] + W);
      }
      double True = sampledWidth(Rng, 3, B, 2000);
      if (True <= 0)
        continue;
      std::vector<slrt_interval> XI = boxIntervals(B, 3);
      std::vector<slrt_aa4> XA = boxForms(B, 3);
      slrt_interval RI =
          slrt_ia_noise_map(3, slrt_ia_noise_signed(3, XI.data(), nullptr, 0));
      slrt_aa4_3 P = {XA[0], XA[1], XA[2]};
      slrt_interval RA = slrt_aa4_range(slrt_aa4_noise3(P));
      FIA.push_back((RI.hi - RI.lo) / True);
      FAA.push_back((RA.hi - RA.lo) / True);
    }
    double MIA = median(FIA), MAA = median(FAA);
    std::printf("one cell, box width %g: median factor IA %.3f, AA %.3f\n", W, MIA, MAA);
    if (W <= 1e-3) {
      EXPECT_LT(MAA, 1.2) << "AA should be nearly exact on small boxes";
      EXPECT_LT(MIA, 1.2) << "IA uses the same Taylor form: nearly exact on small boxes";
    }
    // On an axis-aligned box both see the same set (IA cuts its two widest axes, AA
    // its two heaviest symbols, the same ones here): equal up to rounding.
    EXPECT_LE(MAA, MIA * (1 + 1e-9));
    EXPECT_LT(MIA, W <= 1e-2 ? 1.05 : 1.35) << "the interval noise of a box in one cell";
  }
}

// Boxes straddling a lattice line: the paper's join against the mean-value form,
// for the value and for a divided difference (noise(x + h) - noise(x)) / h, which is
// what Du/Dv compute and where the join loses the correlation (paper, 3.3).
TEST(NoiseRange, StraddlingBoxesPaperVersusMeanValue) {
  std::mt19937_64 Rng(105);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (double W : {1e-3, 1e-2, 1e-1}) {
    std::vector<double> FPaper, FMv, FBest, DPaper, DMv, DBest;
    for (int I = 0; I < 200; ++I) {
      Box B;
      for (int K = 0; K < 3; ++K) {
        double Base = std::floor(40 * U(Rng)) + (K == 0 ? 0.0 : 0.2 + 0.5 * U(Rng));
        B.Lo[K] = snap(Base - W * (0.1 + 0.8 * U(Rng)) * (K == 0));
        B.Hi[K] = snap(B.Lo[K] + W);
      }
      double True = sampledWidth(Rng, 3, B, 2000);
      std::vector<slrt_aa4> XA = boxForms(B, 3);
      const double H = 0x1p-7;
      std::vector<slrt_aa4> XH = XA;
      XH[0] = slrt_aa4_addc(XH[0], H);
      double Width[3], DWidth[3];
      const slrt_noise_aa_method Methods[3] = {
          SLRT_NOISE_AA_PAPER, SLRT_NOISE_AA_MEAN_VALUE, SLRT_NOISE_AA_BEST};
      for (int M = 0; M < 3; ++M) {
        slrt_aa4 N0 = slrt_aa4_noise_signed(3, XA.data(), nullptr, 0, Methods[M]);
        slrt_aa4 N1 = slrt_aa4_noise_signed(3, XH.data(), nullptr, 0, Methods[M]);
        slrt_interval R = slrt_aa4_range(N0);
        slrt_interval D = slrt_aa4_range(slrt_aa4_scale(slrt_aa4_sub(N1, N0), 1 / H));
        Width[M] = (R.hi - R.lo) / (2 * slrt_noise_bound(3));
        DWidth[M] = D.hi - D.lo;
      }
      if (True > 0) {
        FPaper.push_back(Width[0] / True);
        FMv.push_back(Width[1] / True);
        FBest.push_back(Width[2] / True);
      }
      DPaper.push_back(DWidth[0]);
      DMv.push_back(DWidth[1]);
      DBest.push_back(DWidth[2]);
    }
    std::printf("straddling, box width %g: median value factor paper %.3f, mean-value "
                "%.3f, default %.3f; median divided-difference width paper %.4f, "
                "mean-value %.4f, default %.4f\n",
                W, median(FPaper), median(FMv), median(FBest), median(DPaper),
                median(DMv), median(DBest));
    if (W <= 1e-2) {
      EXPECT_LT(median(DMv), 0.5 * median(DPaper));
      EXPECT_LT(median(DBest), 0.5 * median(DPaper));
      EXPECT_LT(median(FBest), 1.25 * median(FPaper));
    }
  }
}

TEST(NoiseRange, CellnoiseJoin) {
  std::mt19937_64 Rng(106);
  std::uniform_real_distribution<double> U(-20.0, 20.0), W(0.0, 2.5);
  for (int I = 0; I < 2000; ++I) {
    slrt_interval X[3];
    for (int K = 0; K < 3; ++K) {
      double Lo = U(Rng);
      X[K] = slrt_ia_make(Lo, Lo + W(Rng));
    }
    slrt_interval R = slrt_ia_cellnoise_nd(3, X, 0);
    // The join is exactly the extreme values over the covered cells.
    double Lo = 1, Hi = 0;
    for (double A = std::floor(X[0].lo); A <= X[0].hi; ++A)
      for (double B = std::floor(X[1].lo); B <= X[1].hi; ++B)
        for (double C = std::floor(X[2].lo); C <= X[2].hi; ++C) {
          double V = slrt_cellnoise3(slrt_v3(A, B, C));
          Lo = std::min(Lo, V);
          Hi = std::max(Hi, V);
        }
    EXPECT_EQ(R.lo, Lo);
    EXPECT_EQ(R.hi, Hi);
    slrt_aa4_3 P = {
        slrt_aa4_input(0.5 * (X[0].lo + X[0].hi), 0.5 * (X[0].hi - X[0].lo), 0),
        slrt_aa4_from_interval(X[1]), slrt_aa4_from_interval(X[2])};
    slrt_interval RA = slrt_aa4_range(slrt_aa4_cellnoise3(P));
    EXPECT_LE(RA.lo, Lo);
    EXPECT_GE(RA.hi, Hi);
  }
  slrt_interval Many[1] = {slrt_ia_make(0, 100)};
  slrt_interval R = slrt_ia_cellnoise_nd(1, Many, 0);
  EXPECT_EQ(R.lo, 0.0);
  EXPECT_EQ(R.hi, 1.0);
}

TEST(NoiseRange, FilterstepRangeIsSound) {
  std::mt19937_64 Rng(107);
  std::uniform_real_distribution<double> U(-1.0, 2.0), W(0.0, 0.3);
  for (int I = 0; I < 5000; ++I) {
    double E0 = U(Rng), S0 = U(Rng), Width = I % 5 == 0 ? 0.0 : W(Rng);
    slrt_interval E = slrt_ia_make(E0, E0 + W(Rng) * (I % 2));
    slrt_interval S = slrt_ia_make(S0, S0 + W(Rng));
    slrt_interval R = slrt_ia_filterstep_box(E, S, Width);
    for (int J = 0; J <= 20; ++J)
      for (int K = 0; K <= 4; ++K) {
        double Sv = S.lo + (S.hi - S.lo) * J / 20, Ev = E.lo + (E.hi - E.lo) * K / 4;
        double V = slrt_filterstep_box(Ev, Sv, Width);
        ASSERT_TRUE(R.lo <= V && V <= R.hi) << Ev << " " << Sv << " " << Width;
      }
  }
}

} // namespace
