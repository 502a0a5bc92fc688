// bench_noise: the cost of one 3D noise call in point mode, interval arithmetic and
// affine arithmetic over boxes of 1/16, 1/4, 1, 2 and 4 lattice cells (the argument:
// the box width in 1/16 cells), the methods before the subdivided Taylor form beside
// it. Inputs cycle through a fixed table of random surface-like boxes (x, y, z
// depending on two symbols e_u, e_v) so that the lattice data is not always in the
// same cache lines; the figures to compare are the ratios to the point call, measured
// in one run (docs/noise.md, "Cost").
//
//   Point                 slrt_noise3 at the box centres
//   IA / IASplit          slrt_ia_noise3 (Taylor form) / the split interval evaluation
//   AA / AASplitBest      slrt_aa4 Taylor form / the split-and-choose method before it
//   AAPaper               the paper's method (one-cell AA, split and join across)
//   Mixed / MixedBefore   slrt_am4 (what shaders run by default): the Taylor form with
//                         its own hull / the split-and-choose form plus the interval
//                         noise as hull (what slrt_am4_noise3 computed before)
#include "slrt/noise.h"
#include "slrt/noise_aa.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

constexpr int TableSize = 1024;

struct Inputs {
  std::vector<slrt_vec3> Points;
  std::vector<slrt_interval3> Boxes;
  std::vector<slrt_aa4_3> Forms;
  std::vector<slrt_am4_3> Mixed;
};

// Surface-like boxes of width W lattice cells around random points.
const Inputs &inputs(int Sixteenths) {
  static std::vector<Inputs> Cache(65);
  Inputs &In = Cache[Sixteenths];
  if (!In.Points.empty())
    return In;
  double W = Sixteenths / 16.0, H = W / 2;
  std::mt19937_64 Rng(1);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int I = 0; I < TableSize; ++I) {
    double C[3], A[3][2];
    slrt_aa4 F[3];
    slrt_am4 M[3];
    for (int K = 0; K < 3; ++K) {
      double Ang = 6.283185307179586 * U(Rng);
      C[K] = 100 * U(Rng);
      A[K][0] = 0.8 * H * std::cos(Ang);
      A[K][1] = 0.8 * H * std::sin(Ang);
      F[K] = slrt_aa4_add(slrt_aa4_input(C[K], A[K][0], 0), slrt_aa4_input(0, A[K][1], 1));
      M[K] = slrt_am4_add(slrt_am4_input(C[K], A[K][0], 0), slrt_am4_input(0, A[K][1], 1));
    }
    In.Points.push_back(slrt_v3(C[0], C[1], C[2]));
    In.Forms.push_back(slrt_aa4_3{F[0], F[1], F[2]});
    In.Mixed.push_back(slrt_am4_3{M[0], M[1], M[2]});
    In.Boxes.push_back(slrt_ia3_make(slrt_aa4_range(F[0]), slrt_aa4_range(F[1]),
                                     slrt_aa4_range(F[2])));
  }
  return In;
}

#define NOISE_BENCH(Name, Expr)                                                          \
  void BM_##Name(benchmark::State &State) {                                              \
    const Inputs &In = inputs((int)State.range(0));                                      \
    int I = 0;                                                                           \
    for (auto _ : State) {                                                               \
      benchmark::DoNotOptimize(Expr);                                                    \
      I = (I + 1) & (TableSize - 1);                                                     \
    }                                                                                    \
  }                                                                                      \
  BENCHMARK(BM_##Name)->Arg(1)->Arg(4)->Arg(16)->Arg(32)->Arg(64);

NOISE_BENCH(Point, slrt_noise3(In.Points[I]))
NOISE_BENCH(IA, slrt_ia_noise3(In.Boxes[I]))
NOISE_BENCH(IASplit, ([&] {
              slrt_interval X[3] = {In.Boxes[I].x, In.Boxes[I].y, In.Boxes[I].z};
              return slrt_ia_noise_split_signed(3, X, nullptr, 0);
            })())
NOISE_BENCH(AA, slrt_aa4_noise3(In.Forms[I]))
NOISE_BENCH(AASplitBest, ([&] {
              slrt_aa4 X[3] = {In.Forms[I].x, In.Forms[I].y, In.Forms[I].z};
              return slrt_aa4_noise_signed(3, X, nullptr, 0, SLRT_NOISE_AA_SPLIT_BEST);
            })())
NOISE_BENCH(AAPaper, ([&] {
              slrt_aa4 X[3] = {In.Forms[I].x, In.Forms[I].y, In.Forms[I].z};
              return slrt_aa4_noise_signed(3, X, nullptr, 0, SLRT_NOISE_AA_PAPER);
            })())
NOISE_BENCH(Mixed, slrt_am4_noise3(In.Mixed[I]))
NOISE_BENCH(MixedBefore, ([&] {
              slrt_aa4 X[3] = {In.Forms[I].x, In.Forms[I].y, In.Forms[I].z};
              slrt_interval B[3] = {In.Boxes[I].x, In.Boxes[I].y, In.Boxes[I].z};
              slrt_aa4 F = slrt_aa4_noise_signed(3, X, nullptr, 0, SLRT_NOISE_AA_SPLIT_BEST);
              return slrt_ia_intersect(slrt_aa4_range(F),
                                       slrt_ia_noise_split_signed(3, B, nullptr, 0));
            })())

} // namespace

BENCHMARK_MAIN();
