//===- sampler/Soundness.cpp - dense point checks of range shaders ---------===//
//
// See Soundness.h.
//
//===----------------------------------------------------------------------===//

#include "sampler/Soundness.h"

#include "sampler/RangeLight.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

namespace slc::sampler {

namespace {

/// A dyadic cell: centre and full width in one axis.
struct Axis {
  double Centre, Width;
};

Axis randomAxis(std::mt19937_64 &Rng, const SoundnessOptions &Opts) {
  const double Unit = std::ldexp(1.0, -20); // width quantum; centres use half of it
  std::uniform_real_distribution<double> LogSize(std::log2(Opts.MinSize),
                                                 std::log2(Opts.MaxSize));
  double M = std::round(std::exp2(LogSize(Rng)) / Unit);
  M = std::fmax(2.0, M);
  double Width = M * Unit;
  // Centre = Width / 2 + k 2^-21 with the cell inside [0, 1].
  double Steps = std::floor((1.0 - Width) / (Unit / 2));
  std::uniform_int_distribution<uint64_t> K(0, uint64_t(Steps));
  return {Width / 2 + double(K(Rng)) * (Unit / 2), Width};
}

struct Checker {
  SoundnessResult &Res;
  const Cell &C;
  const RangeOutputs &R;

  void check(const char *What, const std::array<slrt_interval, 3> &Range,
             const std::array<double, 3> &Value, double U, double V) {
    for (int I = 0; I < 3; ++I) {
      ++Res.PointValues;
      double X = Value[I];
      if (std::isnan(X)) {
        ++Res.NaNPointValues;
        continue;
      }
      if (X >= Range[I].lo && X <= Range[I].hi)
        continue;
      ++Res.Violations;
      if (Res.Examples.size() < 8) {
        char Buf[320];
        std::snprintf(Buf, sizeof Buf,
                      "cell u %.17g +- %.17g, v %.17g +- %.17g; point (%.17g, %.17g): "
                      "%s[%d] = %.17g not in [%.17g, %.17g]",
                      C.U0, C.HU, C.V0, C.HV, U, V, What, I, X, Range[I].lo,
                      Range[I].hi);
        Res.Examples.push_back(Buf);
      }
    }
  }
};

double widest(const std::array<slrt_interval, 3> &R) {
  double W = 0;
  for (const slrt_interval &X : R)
    W = std::fmax(W, X.hi - X.lo);
  return W;
}

} // namespace

SoundnessResult checkSoundness(const RangeAreaShader &Range, const PointOutputsFn &Point,
                               const SoundnessOptions &Opts) {
  SoundnessResult Res;
  std::mt19937_64 Rng(Opts.Seed);
  std::uniform_real_distribution<double> Unit(-1.0, 1.0);
  double SumCi = 0, SumOi = 0;
  for (unsigned N = 0; N < Opts.Cells; ++N) {
    Axis AU = randomAxis(Rng, Opts), AV = randomAxis(Rng, Opts);
    Cell C{AU.Centre, AV.Centre, AU.Width / 2, AV.Width / 2};
    SampleContext Ctx;
    RangeOutputs R = Range.evalCell(C, AU.Width, AV.Width, Ctx);
    Res.LoopCapHits += Ctx.LoopCapHits;
    ++Res.Cells;
    double WCi = widest(R.Ci), WOi = widest(R.Oi);
    Res.CiWidths.push_back(std::isfinite(WCi) ? WCi
                                              : std::numeric_limits<double>::infinity());
    if (std::isfinite(WCi) && std::isfinite(WOi)) {
      SumCi += WCi;
      SumOi += WOi;
    } else {
      ++Res.UnboundedCells;
    }
    Checker Chk{Res, C, R};
    for (unsigned P = 0; P < Opts.PointsPerCell + 4; ++P) {
      double EU, EV;
      if (P < 4) {
        EU = (P & 1) ? 1.0 : -1.0;
        EV = (P & 2) ? 1.0 : -1.0;
      } else {
        EU = Unit(Rng);
        EV = Unit(Rng);
      }
      double U = C.U0 + C.HU * EU, V = C.V0 + C.HV * EV;
      PointOutputs O = Point(U, V, AU.Width, AV.Width);
      Chk.check("Ci", R.Ci, O.Ci, U, V);
      Chk.check("Oi", R.Oi, O.Oi, U, V);
    }
  }
  uint64_t Bounded = Res.Cells - Res.UnboundedCells;
  if (Bounded) {
    Res.MeanCiWidth = SumCi / double(Bounded);
    Res.MeanOiWidth = SumOi / double(Bounded);
  }
  return Res;
}

/// checkLitSoundness and checkDisplacedSoundness (\p Disp null: no displacement).
static llvm::Expected<SoundnessResult>
checkSceneSoundness(const std::string &SurfacePath, const std::string &Mode, Scene Sc,
                    const DisplacementFile *Disp,
                    const std::vector<CompiledLightFile> &Lights, const LoaderOptions &Base,
                    const SoundnessOptions &Opts) {
  LoaderOptions PO = Base, RO = Base;
  PO.Mode = "point";
  RO.Mode = Mode;
  auto PointM = ShaderModule::load(SurfacePath, PO);
  if (!PointM)
    return PointM.takeError();
  auto RangeM = ShaderModule::load(SurfacePath, RO);
  if (!RangeM)
    return RangeM.takeError();
  for (const CompiledLightFile &F : Lights) {
    auto L = loadCompiledLight(F.Path, F.Assignments, Base, Sc, &(*RangeM)->desc(),
                               /*AlsoPoint=*/true);
    if (!L)
      return L.takeError();
    Sc.Lights.push_back(std::move(*L));
  }
  if (Disp) {
    auto D = loadDisplacement(Disp->Path, Disp->Assignments, Disp->Mode, Base,
                              &(*RangeM)->desc(), /*AlsoPoint=*/true);
    if (!D)
      return D.takeError();
    Sc.Displace = std::move(*D);
    std::string Why = displacementError(Sc, (*PointM)->desc());
    if (!Why.empty())
      return llvm::createStringError(llvm::inconvertibleErrorCode(), Why);
  }
  ParamBlock PP = (*PointM)->defaultParams(), RP = (*RangeM)->defaultParams();
  PointCompiledShader Point(**PointM, PP, Sc);
  auto Range = makeRangeShader(**RangeM, RP, Sc);
  if (!Range)
    return Range.takeError();
  return checkSoundness(
      **Range,
      [&](double U, double V, double Du, double Dv) {
        return Point.shadeOutputs(U, V, Du, Dv);
      },
      Opts);
}

llvm::Expected<SoundnessResult>
checkLitSoundness(const std::string &SurfacePath, const std::string &Mode, Scene Sc,
                  const std::vector<CompiledLightFile> &Lights, const LoaderOptions &Base,
                  const SoundnessOptions &Opts) {
  return checkSceneSoundness(SurfacePath, Mode, std::move(Sc), nullptr, Lights, Base, Opts);
}

llvm::Expected<SoundnessResult>
checkDisplacedSoundness(const std::string &SurfacePath, const std::string &Mode,
                        Scene Sc, const DisplacementFile &Disp,
                        const std::vector<CompiledLightFile> &Lights,
                        const LoaderOptions &Base, const SoundnessOptions &Opts) {
  return checkSceneSoundness(SurfacePath, Mode, std::move(Sc), &Disp, Lights, Base, Opts);
}

BakeConsistency checkBakeConsistency(const SampleResult &Range, const SampleResult &MC) {
  BakeConsistency Res;
  size_t N = std::min(Range.Pixels.size(), MC.Pixels.size());
  for (size_t I = 0; I < N; ++I) {
    const ColourRange &R = Range.Pixels[I], &M = MC.Pixels[I];
    ++Res.Pixels;
    bool Unbounded = false;
    for (int C = 0; C < 3; ++C) {
      Unbounded |= std::isinf(R.Lo[C]) || std::isinf(R.Hi[C]);
      ++Res.Values;
      if (std::isnan(M.Lo[C]) || std::isnan(M.Hi[C])) {
        ++Res.NaNValues;
        continue;
      }
      if (M.Lo[C] >= R.Lo[C] && M.Hi[C] <= R.Hi[C])
        continue;
      ++Res.Violations;
      if (Res.Examples.size() < 8) {
        char Buf[256];
        std::snprintf(Buf, sizeof Buf,
                      "pixel (%zu, %zu) channel %d: Monte Carlo [%.17g, %.17g] not in "
                      "[%.17g, %.17g]",
                      I % Range.Width, I / Range.Width, C, M.Lo[C], M.Hi[C], R.Lo[C],
                      R.Hi[C]);
        Res.Examples.push_back(Buf);
      }
    }
    Res.UnboundedPixels += Unbounded;
  }
  return Res;
}

} // namespace slc::sampler
