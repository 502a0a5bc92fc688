//===- bench/frontend/BenchFrontend.cpp - lexer and parser speed -------------===//
//
// Measures, for every shader in examples/*.sl (found at run time; a missing
// directory just means no benchmarks), the time to lex, parse and check (semantic
// analysis) its preprocessed text, to lex and parse it, and to lex it alone. Preprocessing (a clang child process) runs
// once per file outside the timed loop: it is measured by `slc -E`, not here.
//
//   bench_frontend [--benchmark_filter=wood] [examples-dir]
//
//===----------------------------------------------------------------------===//

#include "driver/Driver.h"
#include "frontend/Lexer.h"
#include "frontend/Parser.h"
#include "frontend/Sema.h"

#include "llvm/ADT/SmallString.h"
#include "llvm/Support/FileSystem.h"
#include "llvm/Support/Path.h"
#include "llvm/Support/raw_ostream.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

namespace {

/// One example, preprocessed once.
struct Example {
  std::string Name;
  std::string Path;
  std::string Preprocessed;
};

std::vector<std::string> findExamples(llvm::StringRef Dir) {
  std::vector<std::string> Paths;
  std::error_code EC;
  for (llvm::sys::fs::directory_iterator It(Dir, EC), End; It != End && !EC;
       It.increment(EC))
    if (llvm::sys::path::extension(It->path()) == ".sl")
      Paths.push_back(It->path());
  std::sort(Paths.begin(), Paths.end());
  return Paths;
}

bool preprocessExample(const std::string &Path, llvm::StringRef Dir, Example &Out) {
  slc::CompilerSession Session(llvm::nulls());
  slc::PreprocessorOptions Opts;
  llvm::SmallString<256> Include(Dir);
  llvm::sys::path::append(Include, "include");
  Opts.IncludeDirs.push_back(std::string(Include));
  if (!slc::preprocessFile(Session, Path, Opts))
    return false;
  Out.Name = llvm::sys::path::stem(Path).str();
  Out.Path = Path;
  Out.Preprocessed = Session.Preprocessed->getBuffer().str();
  return true;
}

void benchLexParse(benchmark::State &State, const Example *E) {
  for (auto _ : State) {
    slc::CompilerSession Session(llvm::nulls());
    bool Ok = slc::parsePreprocessed(Session, E->Preprocessed);
    benchmark::DoNotOptimize(Session.TU.get());
    if (!Ok)
      State.SkipWithError("parse errors");
  }
  State.SetBytesProcessed(int64_t(State.iterations()) * E->Preprocessed.size());
}

void benchParseCheck(benchmark::State &State, const Example *E) {
  for (auto _ : State) {
    slc::CompilerSession Session(llvm::nulls());
    bool Ok = slc::parsePreprocessed(Session, E->Preprocessed) &&
              slc::runSemanticAnalysis(*Session.TU, Session);
    benchmark::DoNotOptimize(Session.TU.get());
    if (!Ok)
      State.SkipWithError("parse or semantic errors");
  }
  State.SetBytesProcessed(int64_t(State.iterations()) * E->Preprocessed.size());
}

void benchLexOnly(benchmark::State &State, const Example *E) {
  for (auto _ : State) {
    slc::CompilerSession Session(llvm::nulls());
    slc::Lexer Lex(E->Preprocessed, Session.Files, Session.Diags);
    size_t Count = 0;
    while (Lex.lex().Kind != slc::TokenKind::Eof)
      ++Count;
    benchmark::DoNotOptimize(Count);
  }
  State.SetBytesProcessed(int64_t(State.iterations()) * E->Preprocessed.size());
}

} // namespace

int main(int Argc, char **Argv) {
  benchmark::Initialize(&Argc, Argv);
  std::string Dir = Argc > 1 ? Argv[1] : SLC_EXAMPLES_DIR;
  static std::vector<std::unique_ptr<Example>> Examples;
  for (const std::string &Path : findExamples(Dir)) {
    auto E = std::make_unique<Example>();
    if (!preprocessExample(Path, Dir, *E)) {
      llvm::errs() << "bench_frontend: skipping " << Path << " (preprocessing failed)\n";
      continue;
    }
    benchmark::RegisterBenchmark(("ParseCheck/" + E->Name).c_str(), benchParseCheck,
                                 E.get());
    benchmark::RegisterBenchmark(("LexParse/" + E->Name).c_str(), benchLexParse,
                                 E.get());
    benchmark::RegisterBenchmark(("Lex/" + E->Name).c_str(), benchLexOnly, E.get());
    Examples.push_back(std::move(E));
  }
  if (Examples.empty())
    llvm::errs() << "bench_frontend: no shaders found in " << Dir << "\n";
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
