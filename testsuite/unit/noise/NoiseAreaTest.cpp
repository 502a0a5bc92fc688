//===- NoiseAreaTest.cpp - the subdivided Taylor noise over areas ---------===//
//
// Soundness of slrt_noise_area_signed (runtime/src/noise_taylor.c) against an MPFR
// reference (256-bit) of the noise polynomial and its gradient: random input sets
// c + a_0 e_0 + a_1 e_1 + d of every size (1e-7 to several lattice cells), dims 1-4,
// with and without residual box and period, sampled at the corners of the square and
// of the residual box, on lattice lines and at random points. For each sample the
// exact N(x) - b . (x - c) must lie in E and grad N(x) in the gradient enclosure: no
// tolerance. Tightness: the width of a divided difference of the affine noise over a
// box and its shifted copy (what Du computes), against the sampled true width, for the
// new default and the method before it. Seeded; SLC_FULL_TESTS=1 runs 10x more sets.
//
//===----------------------------------------------------------------------===//

#include "NoiseTestSupport.h"

#include "slrt/noise.h"
#include "slrt/noise_aa.h"
#include "slrt/noise_ia.h"

#include <gtest/gtest.h>
#include <mpfr.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace {

constexpr mpfr_prec_t Prec = 256;

/// An MPFR scalar with RAII.
struct Mp {
  mpfr_t V;
  Mp() { mpfr_init2(V, Prec); mpfr_set_zero(V, 1); }
  explicit Mp(double D) { mpfr_init2(V, Prec); mpfr_set_d(V, D, MPFR_RNDN); }
  Mp(const Mp &O) { mpfr_init2(V, Prec); mpfr_set(V, O.V, MPFR_RNDN); }
  Mp &operator=(const Mp &O) { mpfr_set(V, O.V, MPFR_RNDN); return *this; }
  ~Mp() { mpfr_clear(V); }
};
Mp operator+(const Mp &A, const Mp &B) { Mp R; mpfr_add(R.V, A.V, B.V, MPFR_RNDN); return R; }
Mp operator-(const Mp &A, const Mp &B) { Mp R; mpfr_sub(R.V, A.V, B.V, MPFR_RNDN); return R; }
Mp operator*(const Mp &A, const Mp &B) { Mp R; mpfr_mul(R.V, A.V, B.V, MPFR_RNDN); return R; }
bool operator<(const Mp &A, double B) { return mpfr_cmp_d(A.V, B) < 0; }
bool operator>(const Mp &A, double B) { return mpfr_cmp_d(A.V, B) > 0; }

/// N and grad N at the exact point X (dims coordinates), in MPFR: the cell polynomial
/// of docs/noise.md with forward-mode derivatives, on the lattice data of slrt.
void refNoise(int Dims, const Mp *X, const double *Period, int Channel, Mp &Value,
              Mp *Grad) {
  double Cell[4], G[16][4], D[16];
  Mp T[4];
  for (int K = 0; K < Dims; ++K) {
    Mp F;
    mpfr_floor(F.V, X[K].V);
    Cell[K] = mpfr_get_d(F.V, MPFR_RNDN); // an integer below 2^52: exact
    T[K] = X[K] - F;
  }
  slrt_noise_cell_data(Dims, Cell, Period, Channel, G, D);
  int N = 1 << Dims;
  std::vector<Mp> Vals(N);
  std::vector<std::vector<Mp>> Der(N, std::vector<Mp>(Dims));
  for (int V = 0; V < N; ++V) {
    Mp F(D[V]);
    for (int K = 0; K < Dims; ++K) {
      F = F + Mp(G[V][K]) * (T[K] - Mp((double)((V >> K) & 1)));
      Der[V][K] = Mp(G[V][K]);
    }
    Vals[V] = F;
  }
  for (int J = 0, Stride = 1; J < Dims; ++J, Stride <<= 1) {
    Mp W = T[J] * T[J] * (Mp(3.0) - Mp(2.0) * T[J]);
    Mp DW = Mp(6.0) * T[J] * (Mp(1.0) - T[J]);
    for (int V = 0; V < N; V += 2 * Stride) {
      int B = V + Stride;
      Mp Diff = Vals[B] - Vals[V];
      for (int K = 0; K < Dims; ++K) {
        Mp Dk = Der[V][K] + W * (Der[B][K] - Der[V][K]);
        if (K == J)
          Dk = Dk + DW * Diff;
        Der[V][K] = Dk;
      }
      Vals[V] = Vals[V] + W * Diff;
    }
  }
  Value = Vals[0];
  for (int K = 0; K < Dims; ++K)
    Grad[K] = Der[0][K];
}

double dyadic(double X, int Bits) { return std::ldexp(std::round(std::ldexp(X, Bits)), -Bits); }

struct Tally {
  long Sets = 0, Splittable = 0, Samples = 0, Violations = 0;
};

void areaSweep(int Dims, double Size, bool Residual, const double *Period, unsigned Seed,
               Tally &T) {
  std::mt19937_64 Rng(Seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int Sets = slcFullTests() ? 400 : 40;
  for (int S = 0; S < Sets; ++S) {
    slrt_noise_area A;
    A.dims = Dims;
    for (int K = 0; K < Dims; ++K) {
      A.c[K] = dyadic(50 * U(Rng), 36);
      A.a[K][0] = dyadic(0.5 * Size * U(Rng), 44);
      A.a[K][1] = S % 5 == 0 ? 0.0 : dyadic(0.5 * Size * U(Rng), 44);
      A.rho[K] = Residual ? dyadic(0.25 * Size * std::fabs(U(Rng)), 44) : 0.0;
    }
    // Some sets put the centre on a lattice line.
    if (S % 7 == 0)
      A.c[0] = std::round(A.c[0]);
    int Channel = S % 3;
    double B[4];
    slrt_interval E, G[4];
    ++T.Sets;
    if (!slrt_noise_area_signed(&A, Period, Channel, B, &E, G))
      continue;
    ++T.Splittable;
    std::vector<std::vector<double>> Es; // (e0, e1, d signs or fractions)
    for (int C = 0; C < 4; ++C)
      Es.push_back({C & 1 ? 1.0 : -1.0, C & 2 ? 1.0 : -1.0, 2.0});
    for (int I = 0; I < 60; ++I)
      Es.push_back({dyadic(U(Rng), 20), dyadic(U(Rng), 20), dyadic(U(Rng), 20)});
    for (const std::vector<double> &P : Es) {
      Mp X[4], Value, Grad[4], Lin;
      for (int K = 0; K < Dims; ++K) {
        // d_k: the corner sign pattern for the corner samples, a fraction otherwise
        double Dk = P[2] == 2.0 ? (((S + K) & 1) ? 1.0 : -1.0) : P[2] * (K & 1 ? -1 : 1);
        X[K] = Mp(A.c[K]) + Mp(A.a[K][0]) * Mp(P[0]) + Mp(A.a[K][1]) * Mp(P[1]) +
               Mp(A.rho[K]) * Mp(Dk);
      }
      refNoise(Dims, X, Period, Channel, Value, Grad);
      for (int K = 0; K < Dims; ++K)
        Lin = Lin + Mp(B[K]) * (X[K] - Mp(A.c[K]));
      Mp Rest = Value - Lin;
      ++T.Samples;
      bool Bad = Rest < E.lo || Rest > E.hi;
      for (int K = 0; K < Dims; ++K)
        Bad = Bad || Grad[K] < G[K].lo || Grad[K] > G[K].hi;
      if (Bad) {
        ++T.Violations;
        ADD_FAILURE() << "dims " << Dims << " size " << Size << " set " << S
                      << " E [" << E.lo << ", " << E.hi << "] value-minus-slope "
                      << mpfr_get_d(Rest.V, MPFR_RNDN);
        return;
      }
    }
  }
}

TEST(NoiseArea, SoundnessAgainstMpfr) {
  const double Period[4] = {3, 2, 5, 1};
  const double Sizes[] = {1e-7, 1e-3, 1.0 / 64, 1.0 / 16, 0.25, 0.7, 1.5, 3.0};
  unsigned Seed = 500;
  for (int Dims = 1; Dims <= 4; ++Dims) {
    Tally T;
    for (double Size : Sizes)
      for (int Residual = 0; Residual < 2; ++Residual)
        for (int Per = 0; Per < 2; ++Per)
          areaSweep(Dims, Size, Residual, Per ? Period : nullptr, Seed++, T);
    std::printf("area noise dims %d: %ld sets (%ld splittable), %ld samples, "
                "%ld violations\n",
                Dims, T.Sets, T.Splittable, T.Samples, T.Violations);
    EXPECT_EQ(T.Violations, 0);
    EXPECT_GT(T.Splittable, T.Sets / 2);
  }
}

/// Median over surface-like 3D boxes of width W (lattice units) of the width of
/// (noise(x + delta) - noise(x)) / |delta| (delta the box's own e_0 extent: the
/// shifted stream of a divided difference), divided by its sampled true width.
double dividedDifferenceFactor(double W, slrt_noise_aa_method Method, double *TrueOut) {
  std::mt19937_64 Rng(900);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::vector<double> F, Tw;
  for (int I = 0; I < 150; ++I) {
    double C[3], A[3][2], H = W / 2;
    slrt_aa4 X[3], XS[3];
    for (int K = 0; K < 3; ++K) {
      double Ang = 6.283185307179586 * U(Rng);
      C[K] = dyadic(100 * U(Rng) - 50, 36);
      A[K][0] = dyadic(0.8 * H * std::cos(Ang), 44);
      A[K][1] = dyadic(0.8 * H * std::sin(Ang), 44);
      X[K] = slrt_aa4_add(slrt_aa4_input(C[K], A[K][0], 0), slrt_aa4_input(0, A[K][1], 1));
      XS[K] = slrt_aa4_addc(X[K], 2 * A[K][0]);
    }
    double Lo = 1e300, Hi = -1e300;
    for (int P = 0; P <= 24; ++P)
      for (int Q = 0; Q <= 24; ++Q) {
        double E0 = -1 + P / 12.0, E1 = -1 + Q / 12.0, Pt[3], Ps[3];
        for (int K = 0; K < 3; ++K) {
          Pt[K] = C[K] + A[K][0] * E0 + A[K][1] * E1;
          Ps[K] = Pt[K] + 2 * A[K][0];
        }
        double D = (slrt_noise_signed(3, Ps, nullptr, 0) - slrt_noise_signed(3, Pt, nullptr, 0)) / W;
        Lo = std::min(Lo, D);
        Hi = std::max(Hi, D);
      }
    slrt_aa4 N = slrt_aa4_noise_signed(3, X, nullptr, 0, Method);
    slrt_aa4 NS = slrt_aa4_noise_signed(3, XS, nullptr, 0, Method);
    slrt_interval R = slrt_aa4_range(slrt_aa4_divc(slrt_aa4_sub(NS, N), W));
    if (Hi > Lo) {
      F.push_back((R.hi - R.lo) / (Hi - Lo));
      Tw.push_back(Hi - Lo);
    }
  }
  std::sort(F.begin(), F.end());
  std::sort(Tw.begin(), Tw.end());
  *TrueOut = Tw[Tw.size() / 2];
  return F[F.size() / 2];
}

TEST(NoiseArea, ShiftedStreamDifferenceStaysTight) {
  for (double W : {1.0 / 64, 1.0 / 16, 0.25}) {
    double TrueW, TrueOld;
    double New = dividedDifferenceFactor(W, SLRT_NOISE_AA_BEST, &TrueW);
    double Old = dividedDifferenceFactor(W, SLRT_NOISE_AA_SPLIT_BEST, &TrueOld);
    std::printf("divided difference over boxes of %.4f cells: true width %.4f, "
                "factor %.2f (split-and-choose method before: %.2f)\n",
                W, TrueW, New, Old);
    EXPECT_LT(New, 2.25) << "the shifted streams must stay correlated";
    EXPECT_LT(New * 2, Old) << "well below the split-and-choose method";
  }
}

} // namespace
