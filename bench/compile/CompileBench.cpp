//===- bench/compile/CompileBench.cpp - slc compile time per shader --------===//
//
// For every shader of examples/ and each arithmetic (point, ia, aa): preprocess
// once, then time, per iteration, a fresh session's parse, semantic check,
// lowering, the mode's pipeline and C emission into a string
// (driver::compileToC), i.e. everything slc does in process. Reported as time
// per compile, as compile/SHADER/MODE. scripts/compare-compile-time.sh runs this
// benchmark of two revisions side by side and prints their ratios.
//
//===----------------------------------------------------------------------===//

#include "driver/Backend.h"
#include "driver/Driver.h"
#include "frontend/Sema.h"

#include "ir/ArithConfig.h"

#include "llvm/Support/Error.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace {

void compile(benchmark::State &State, const std::string &Path, const char *Mode) {
  auto Arith = slc::ir::ArithConfig::parse(Mode, "", 0, "", "");
  if (!Arith) {
    State.SkipWithError(llvm::toString(Arith.takeError()).c_str());
    return;
  }
  slc::driver::BackendOptions Opts;
  Opts.Arith = *Arith;
  std::string Text;
  {
    slc::CompilerSession Pre;
    slc::PreprocessorOptions PO;
    PO.IncludeDirs.push_back(std::string(SLC_EXAMPLES_DIR) + "/include");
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
              slc::driver::compileToC(*S.TU, Info, S.Diags, Opts, Out);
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

int main(int argc, char **argv) {
  std::vector<std::string> Shaders;
  for (const auto &E : std::filesystem::directory_iterator(SLC_EXAMPLES_DIR))
    if (E.path().extension() == ".sl")
      Shaders.push_back(E.path().string());
  std::sort(Shaders.begin(), Shaders.end());
  for (const std::string &Path : Shaders)
    for (const char *Mode : {"point", "ia", "aa"})
      benchmark::RegisterBenchmark(("compile/" + std::filesystem::path(Path).stem().string() +
                                    "/" + Mode)
                                       .c_str(),
                                   compile, Path, Mode)
          ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
    return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
