//===- sampler/Soundness.h - dense point checks of range shaders --*- C++ -*-===//
//
// The end-to-end soundness property of slc: over any cell of the parameter domain,
// the point value of the shader at every point of the cell lies inside the range
// the IA or AA build of the same shader computes for that cell.
//
// checkSoundness draws random cells (full widths du, dv log-uniform between
// MinSize and MaxSize of the domain, independently in u and v) and compares the
// range shader's Ci and Oi over each cell with the point build's Ci and Oi at the
// cell's four corners and PointsPerCell uniformly random points, with du and dv
// the cell's widths (so divided differences in the point build are those of the
// same streams). There is no tolerance: a point value outside [lo, hi] counts as
// a violation.
//
// Cells are dyadic: du = m 2^-20 and the centre is a multiple of 2^-21, so the
// corners u0 +- du/2 are doubles and every sample point, u0 + (du/2) x rounded to
// nearest, lies inside the cell the range shader was given (rounding is monotone
// and the cell's ends are representable). The point build's own rounding error is
// NOT compensated: the comparison is with the double the point build returns. A
// violation therefore means the range excludes the point build's value; whether
// the real value is excluded too is for the investigation of that violation (see
// docs/sampler.md, "Soundness test").
//
// A point value that is NaN (the real value is undefined there, e.g. normalize of
// a zero vector) is counted separately and is not a violation.
//
// checkLitSoundness runs the same check for a surface lit by compiled light
// shaders (their point builds for the point surface, their builds in the range
// surface's arithmetic for the range one, sampler/RangeLight.h).
// checkDisplacedSoundness does the same with a displacement shader before the
// surface (both builds, as for the lights).
// checkBakeConsistency compares a range bake with a Monte Carlo bake of the same
// grid: every pixel's Monte Carlo min and max must lie inside its range bounds.
//
//===----------------------------------------------------------------------===//

#ifndef SLC_SAMPLER_SOUNDNESS_H
#define SLC_SAMPLER_SOUNDNESS_H

#include "sampler/CompiledShader.h"
#include "sampler/Displacement.h"
#include "sampler/RangeShader.h"

#include <functional>
#include <string>

namespace slc::sampler {

/// How many cells and points.
struct SoundnessOptions {
  unsigned Cells = 200;
  unsigned PointsPerCell = 64;
  double MinSize = 1.0 / 1024, MaxSize = 0.25;
  uint64_t Seed = 1;
};

/// The outcome of one run.
struct SoundnessResult {
  uint64_t Cells = 0, PointValues = 0, Violations = 0, NaNPointValues = 0;
  /// Cells whose Ci range has an infinite or NaN bound.
  uint64_t UnboundedCells = 0;
  /// Mean over the bounded cells of the widest Ci channel's width, and of Oi's.
  double MeanCiWidth = 0, MeanOiWidth = 0;
  /// The widest Ci channel's width of every cell, in cell order (+inf when a
  /// bound is infinite or NaN). The cells depend only on the options, so two runs
  /// with the same options (IA and AA) can be compared cell by cell.
  std::vector<double> CiWidths;
  /// Loop-cap hits reported by the range shader.
  uint64_t LoopCapHits = 0;
  /// The first few violations, one line each (cell, point, output, value, range).
  std::vector<std::string> Examples;
};

/// Point outputs at (U, V) with du = \p Du, dv = \p Dv.
using PointOutputsFn = std::function<PointOutputs(double U, double V, double Du,
                                                  double Dv)>;

/// Runs the check described at the top of this file.
SoundnessResult checkSoundness(const RangeAreaShader &Range, const PointOutputsFn &Point,
                               const SoundnessOptions &Opts);

// ---- lit by compiled light shaders ----------------------------------------------

/// A compiled light shader for checkLitSoundness: its file and "name=value"
/// parameter assignments.
struct CompiledLightFile {
  std::string Path;
  std::vector<std::string> Assignments;
};

/// The end-to-end check with compiled lights: builds the surface shader
/// \p SurfacePath in point mode and in \p Mode ("ia" or "aa", with \p Base's AA
/// options), each light of \p Lights in point mode and in the range build's
/// arithmetic (loadCompiledLight, sampler/RangeLight.h), appends the lights to
/// \p Sc's own, and runs checkSoundness: the point surface lit by the point lights
/// against the range surface lit by the range lights. An error when a build fails.
llvm::Expected<SoundnessResult>
checkLitSoundness(const std::string &SurfacePath, const std::string &Mode, Scene Sc,
                  const std::vector<CompiledLightFile> &Lights, const LoaderOptions &Base,
                  const SoundnessOptions &Opts);

/// A displacement shader for checkDisplacedSoundness: its file, "name=value"
/// parameter assignments and what the surface keeps of it.
struct DisplacementFile {
  std::string Path;
  std::vector<std::string> Assignments;
  DisplacementMode Mode = DisplacementMode::Geometry;
};

/// checkLitSoundness with the displacement shader \p Disp run before the surface
/// (sampler/Displacement.h): its point build before the point surface, its build
/// in the range surface's arithmetic before the range one. An error when a build
/// fails or the scene cannot use the displacement (displacementError).
llvm::Expected<SoundnessResult>
checkDisplacedSoundness(const std::string &SurfacePath, const std::string &Mode,
                        Scene Sc, const DisplacementFile &Disp,
                        const std::vector<CompiledLightFile> &Lights,
                        const LoaderOptions &Base, const SoundnessOptions &Opts);

// ---- baked textures against Monte Carlo point sampling -------------------------

/// The outcome of comparing a range bake with a Monte Carlo bake of the same grid.
struct BakeConsistency {
  uint64_t Pixels = 0, Values = 0, Violations = 0;
  /// Channels where the Monte Carlo min or max is NaN (not violations).
  uint64_t NaNValues = 0;
  /// Pixels whose range has an infinite bound.
  uint64_t UnboundedPixels = 0;
  /// The first few violations (pixel, channel, Monte Carlo min/max, range).
  std::vector<std::string> Examples;
};

/// Checks that in every pixel and channel the Monte Carlo min and max of \p MC
/// (point samples, MonteCarloShader) lie inside the bounds of \p Range (a range
/// shader's bake of the same grid). No tolerance. \p Range and \p MC must have the
/// same size.
BakeConsistency checkBakeConsistency(const SampleResult &Range, const SampleResult &MC);

} // namespace slc::sampler

#endif // SLC_SAMPLER_SOUNDNESS_H
