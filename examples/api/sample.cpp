//===- examples/api/sample.cpp - slc as a library ---------------------------===//
//
// Compiles a surface shader to C with the driver (driver/CompileFile.h), then
// loads its AA build and samples it over the default sphere on a 16x16 grid with
// the sampler (sampler/*.h), and prints what it got:
//   slc-api-sample SHADER.sl [INCLUDE_DIR]
//
//===----------------------------------------------------------------------===//

#include "driver/CompileFile.h"
#include "sampler/RangeShader.h"
#include "sampler/Sampler.h"
#include "sampler/ShaderLoader.h"

#include <algorithm>
#include <cstdio>
#include <limits>

using namespace slc;

int main(int Argc, char **Argv) {
  if (Argc < 2) {
    std::fprintf(stderr, "usage: slc-api-sample SHADER.sl [INCLUDE_DIR]\n");
    return 2;
  }
  sampler::LoaderOptions L;
  L.Mode = "aa";
  if (Argc > 2)
    L.IncludeDirs = {Argv[2]};
  // The C text, as slc --mode=aa would write it.
  llvm::Expected<std::string> C = driver::compileFileToC(Argv[1], L);
  if (!C) {
    std::fprintf(stderr, "error: %s\n", llvm::toString(C.takeError()).c_str());
    return 1;
  }
  // The same through the loader: compiled, built against the runtime, loaded.
  auto M = sampler::ShaderModule::load(Argv[1], L);
  if (!M) {
    std::fprintf(stderr, "error: %s\n", llvm::toString(M.takeError()).c_str());
    return 1;
  }
  sampler::Scene Sc = sampler::Scene::defaults();
  sampler::ParamBlock P = (*M)->defaultParams();
  auto S = sampler::makeRangeShader(**M, P, Sc);
  if (!S) {
    std::fprintf(stderr, "error: %s\n", llvm::toString(S.takeError()).c_str());
    return 1;
  }
  sampler::SamplerOptions O;
  O.Width = O.Height = 16;
  O.Threads = 1;
  O.Progress = false;
  sampler::SampleResult R = sampler::runSampler(**S, O);
  double Lo = std::numeric_limits<double>::infinity(), Hi = -Lo;
  for (const sampler::ColourRange &Px : R.Pixels)
    for (int I = 0; I < 3; ++I) {
      Lo = std::min(Lo, Px.Lo[I]);
      Hi = std::max(Hi, Px.Hi[I]);
    }
  std::printf("%s: %zu bytes of C, %zu cells in %s, Ci in [%.4g, %.4g]\n",
              (*M)->desc().name, C->size(), R.Pixels.size(), (*S)->arithName(), Lo, Hi);
  return 0;
}
