//===- bench/compile/CompileBench.cpp - slc compile time per shader --------===//
//
// For each of the paper's five shaders: preprocess once, then time, per
// iteration, a fresh session's parse, semantic check, lowering, point pipeline
// and C emission into a string (driver::compileToC), i.e. everything slc does in
// process. Reported as time per compile.
//
//===----------------------------------------------------------------------===//

#include "driver/Backend.h"
#include "driver/Driver.h"
#include "frontend/Sema.h"

#include <benchmark/benchmark.h>

#include <string>

namespace {

void compile(benchmark::State &State, const char *Name) {
  std::string Path = std::string(SLC_EXAMPLES_DIR) + "/" + Name + ".sl";
  std::string Text;
  {
    slc::CompilerSession Pre;
    slc::PreprocessorOptions PO;
    if (!slc::preprocessFile(Pre, Path, PO)) {
      State.SkipWithError("preprocessing failed");
      return;
    }
    Text = Pre.Preprocessed->getBuffer().str();
  }
  size_t Bytes = 0;
  for (auto _ : State) {
    std::string Diag;
    llvm::raw_string_ostream DiagOS(Diag);
    slc::CompilerSession S(DiagOS);
    std::string C;
    llvm::raw_string_ostream Out(C);
    slc::SemaInfo Info;
    bool Ok = slc::parsePreprocessed(S, Text) &&
              slc::checkTranslationUnit(*S.TU, S.Diags, &Info) &&
              slc::driver::compileToC(*S.TU, Info, S.Diags, {}, Out);
    if (!Ok) {
      State.SkipWithError("compilation failed");
      return;
    }
    Bytes = Out.str().size();
    benchmark::DoNotOptimize(Bytes);
  }
  State.counters["C_bytes"] = double(Bytes);
}

} // namespace

BENCHMARK_CAPTURE(compile, screen, "screen")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(compile, wood, "wood")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(compile, bluemarble, "bluemarble")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(compile, bumpmap, "bumpmap")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(compile, eroded, "eroded")->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
