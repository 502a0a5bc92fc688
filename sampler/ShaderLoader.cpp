//===- sampler/ShaderLoader.cpp - slc, clang, cache, dlopen ---------------===//
//
// See ShaderLoader.h. Parameter parsing lives in ShaderParams.cpp.
//
//===----------------------------------------------------------------------===//

#include "sampler/ShaderLoader.h"

#include "llvm/ADT/StringExtras.h"
#include "llvm/Support/FileSystem.h"
#include "llvm/Support/MemoryBuffer.h"
#include "llvm/Support/Path.h"
#include "llvm/Support/Process.h"
#include "llvm/Support/Program.h"
#include "llvm/Support/SHA256.h"
#include "llvm/Support/raw_ostream.h"

#include <algorithm>
#include <dlfcn.h>
#include <map>
#include <mutex>
#include <optional>

#ifndef SLC_SAMPLER_CLANG
#define SLC_SAMPLER_CLANG "clang-19"
#endif
#ifndef SLC_SAMPLER_RUNTIME_INCLUDE
#define SLC_SAMPLER_RUNTIME_INCLUDE ""
#endif
#ifndef SLC_SAMPLER_RUNTIME_LIBRARY
#define SLC_SAMPLER_RUNTIME_LIBRARY ""
#endif
#ifndef SLC_SAMPLER_INSTALLED_RUNTIME_INCLUDE
#define SLC_SAMPLER_INSTALLED_RUNTIME_INCLUDE ""
#endif
#ifndef SLC_SAMPLER_INSTALLED_RUNTIME_LIBRARY
#define SLC_SAMPLER_INSTALLED_RUNTIME_LIBRARY ""
#endif

namespace slc::sampler {

static llvm::Error makeError(const llvm::Twine &Msg) {
  return llvm::createStringError(llvm::inconvertibleErrorCode(), Msg);
}

std::string defaultCacheDir() {
  if (auto D = llvm::sys::Process::GetEnv("SLC_CACHE_DIR"))
    return *D;
  llvm::SmallString<256> P;
  if (auto X = llvm::sys::Process::GetEnv("XDG_CACHE_HOME"); X && !X->empty()) {
    P = *X;
  } else if (auto H = llvm::sys::Process::GetEnv("HOME"); H && !H->empty()) {
    P = *H;
    llvm::sys::path::append(P, ".cache");
  } else {
    llvm::sys::path::system_temp_directory(true, P);
  }
  llvm::sys::path::append(P, "slc");
  return std::string(P);
}

static std::string orDefault(const std::string &S, const char *Default) {
  return S.empty() ? std::string(Default) : S;
}

/// Text of a file, or an error naming it.
static llvm::Expected<std::string> readText(const std::string &Path) {
  auto B = llvm::MemoryBuffer::getFile(Path);
  if (!B)
    return makeError("cannot read '" + Path + "': " + B.getError().message());
  return (*B)->getBuffer().str();
}

/// Hash of the runtime headers and library (computed once per process).
static std::string runtimeFingerprint(const std::string &Include,
                                      const std::string &Lib) {
  static std::mutex Mu;
  static std::map<std::string, std::string> Memo;
  std::lock_guard<std::mutex> Lock(Mu);
  std::string Key = Include + "\n" + Lib;
  if (auto It = Memo.find(Key); It != Memo.end())
    return It->second;
  llvm::SHA256 H;
  std::vector<std::string> Files;
  std::error_code EC;
  llvm::SmallString<256> Dir(Include);
  llvm::sys::path::append(Dir, "slrt");
  for (llvm::sys::fs::directory_iterator I(Dir, EC), E; I != E && !EC; I.increment(EC))
    Files.push_back(I->path());
  std::sort(Files.begin(), Files.end());
  Files.push_back(Lib);
  for (const std::string &F : Files) {
    H.update(F);
    if (auto T = readText(F))
      H.update(*T);
    else
      llvm::consumeError(T.takeError());
  }
  auto Digest = H.final();
  return Memo[Key] = llvm::toHex(Digest, true);
}

std::string hostTargetCpuFlag() {
  // The levels in order of preference, kept in step with SLRT_BENCH_HOST_LEVELS in
  // bench/runtime/CMakeLists.txt. x86-64-v4 (AVX-512) is left out: bench_runtime's
  // Expr/* measured no consistent gain over v3 (docs/sampler.md), and AVX-512 can
  // lower the clock on some CPUs. __builtin_cpu_supports takes level names from
  // clang 16 and GCC 12.
#if defined(__x86_64__) &&                                                             \
    ((defined(__clang__) && __clang_major__ >= 16) ||                                  \
     (!defined(__clang__) && defined(__GNUC__) && __GNUC__ >= 12))
  __builtin_cpu_init();
  if (__builtin_cpu_supports("x86-64-v3"))
    return "-march=x86-64-v3";
  if (__builtin_cpu_supports("x86-64-v2"))
    return "-march=x86-64-v2";
#endif
  return "";
}

llvm::Expected<std::vector<std::string>> targetCpuFlags(llvm::StringRef Level) {
  if (Level == "generic")
    return std::vector<std::string>{};
  if (Level == "host") {
    static const std::string Host = hostTargetCpuFlag();
    if (Host.empty())
      return std::vector<std::string>{};
    return std::vector<std::string>{Host};
  }
  return makeError("unknown target CPU level '" + Level + "' (expected host or generic)");
}

/// The clang flags for the emitted C; every one of them goes into the cache key.
static std::vector<std::string> clangFlags(const std::string &Include,
                                           const std::vector<std::string> &Target) {
  std::vector<std::string> F = {"-std=c99",          "-O2",
                                "-fPIC",             "-shared",
                                "-ffp-contract=off", "-fno-fast-math"};
  F.insert(F.end(), Target.begin(), Target.end());
  F.push_back("-I" + Include);
  return F;
}

/// Runs Program with Args; stderr goes to \p ErrFile when given. Returns the exit
/// code or an error when the program could not run.
static llvm::Expected<int> run(const std::string &Program,
                               const std::vector<std::string> &Args,
                               std::optional<llvm::StringRef> ErrFile) {
  std::vector<llvm::StringRef> Argv{Program};
  for (const std::string &A : Args)
    Argv.push_back(A);
  std::optional<llvm::StringRef> Redirects[] = {std::nullopt, std::nullopt, ErrFile};
  std::string Msg;
  bool Failed = false;
  int RC = llvm::sys::ExecuteAndWait(Program, Argv, std::nullopt, Redirects, 0, 0, &Msg,
                                     &Failed);
  if (Failed || RC < 0)
    return makeError("cannot run '" + Program + "': " + (Msg.empty() ? "failed" : Msg));
  return RC;
}

static std::string tempPath(llvm::StringRef Prefix, llvm::StringRef Suffix) {
  llvm::SmallString<256> P;
  int FD;
  if (llvm::sys::fs::createTemporaryFile(Prefix, Suffix, FD, P))
    return "";
  llvm::sys::Process::SafelyCloseFileDescriptor(FD);
  return std::string(P);
}

llvm::Expected<std::string>
buildSharedObject(llvm::StringRef CText, const LoaderOptions &Opts, bool &FromCache) {
  std::string Clang = orDefault(Opts.ClangPath, SLC_SAMPLER_CLANG);
  // The runtime of this build, or of its installation (cmake --install) when the
  // build tree is gone.
  bool BuildTree = llvm::sys::fs::exists(SLC_SAMPLER_RUNTIME_LIBRARY);
  std::string Include =
      orDefault(Opts.RuntimeInclude, BuildTree ? SLC_SAMPLER_RUNTIME_INCLUDE
                                               : SLC_SAMPLER_INSTALLED_RUNTIME_INCLUDE);
  std::string Lib =
      orDefault(Opts.RuntimeLibrary, BuildTree ? SLC_SAMPLER_RUNTIME_LIBRARY
                                               : SLC_SAMPLER_INSTALLED_RUNTIME_LIBRARY);
  std::string CacheDir = orDefault(Opts.CacheDir, defaultCacheDir().c_str());
  auto Target = targetCpuFlags(Opts.TargetCpu);
  if (!Target)
    return Target.takeError();
  const std::vector<std::string> Flags = clangFlags(Include, *Target);
  llvm::SHA256 H;
  H.update(CText);
  H.update(Clang);
  for (const std::string &F : Flags) {
    H.update(F);
    H.update(llvm::StringRef("\0", 1)); // "-a" "-b" and "-a-b" differ
  }
  H.update(runtimeFingerprint(Include, Lib));
  auto Digest = H.final();
  std::string Key = llvm::toHex(Digest, true).substr(0, 32);
  llvm::SmallString<256> Object(CacheDir);
  llvm::sys::path::append(Object, "shader-" + Key + ".so");
  FromCache = llvm::sys::fs::exists(Object);
  if (FromCache)
    return std::string(Object);
  if (std::error_code EC = llvm::sys::fs::create_directories(CacheDir))
    return makeError("cannot create the cache directory '" + CacheDir +
                     "': " + EC.message());
  std::string Src = tempPath("slsample", "c"), Log = tempPath("slsample", "log");
  llvm::SmallString<256> Partial(Object);
  Partial += ".tmp" + std::to_string(llvm::sys::Process::getProcessId());
  {
    std::error_code EC;
    llvm::raw_fd_ostream OS(Src, EC);
    if (EC)
      return makeError("cannot write '" + Src + "': " + EC.message());
    OS << CText;
  }
  std::vector<std::string> Args = Flags;
  Args.insert(Args.end(), {Src, Lib, "-lm", "-o", std::string(Partial)});
  auto RC = run(Clang, Args, llvm::StringRef(Log));
  std::string ClangOutput;
  if (auto T = readText(Log))
    ClangOutput = *T;
  else
    llvm::consumeError(T.takeError());
  llvm::sys::fs::remove(Src);
  llvm::sys::fs::remove(Log);
  if (!RC)
    return RC.takeError();
  if (*RC != 0) {
    llvm::sys::fs::remove(Partial);
    return makeError("the emitted C did not compile (" + Clang + " exited with " +
                     std::to_string(*RC) + "):\n" + ClangOutput);
  }
  // Rename is atomic: concurrent runs never load a half-written object.
  if (std::error_code EC = llvm::sys::fs::rename(Partial, Object))
    return makeError("cannot store '" + std::string(Object) + "': " + EC.message());
  return std::string(Object);
}

llvm::Expected<std::string> compileWithSlc(const std::string &SlPath,
                                           const LoaderOptions &Opts) {
  const std::string &Slc = Opts.SlcPath;
  if (!llvm::sys::fs::can_execute(Slc))
    return makeError("cannot run the slc compiler '" + Slc + "'");
  std::string Out = tempPath("slsample", "c");
  std::vector<std::string> Args{"--mode=" + Opts.Mode};
  if (!Opts.AAPolicy.empty())
    Args.push_back("--aa-policy=" + Opts.AAPolicy);
  if (Opts.AASymbols)
    Args.push_back("--aa-symbols=" + std::to_string(Opts.AASymbols));
  if (!Opts.AASlots.empty())
    Args.push_back("--aa-slots=" + Opts.AASlots);
  if (!Opts.Deriv.empty() && Opts.Deriv != "dd") // slc's default is dd
    Args.push_back("--deriv=" + Opts.Deriv);
  if (Opts.LoopCap != ir::ArithConfig::DefaultLoopCap)
    Args.push_back("--loop-cap=" + std::to_string(Opts.LoopCap));
  Args.insert(Args.end(), Opts.SlcArgs.begin(), Opts.SlcArgs.end());
  Args.insert(Args.end(), {SlPath, "-o", Out});
  auto RC = run(Slc, Args, std::nullopt); // diagnostics pass through to stderr
  if (!RC)
    return RC.takeError();
  auto Text = readText(Out);
  llvm::sys::fs::remove(Out);
  if (*RC != 0) {
    llvm::consumeError(Text.takeError());
    return makeError("shader '" + SlPath + "' did not compile (slc exited with " +
                     std::to_string(*RC) + ")");
  }
  return Text;
}

/// The descriptor symbol named in emitted C ("const slrt_shader_desc slc_shader_X").
static std::string symbolInC(llvm::StringRef C) {
  llvm::StringRef Type = "slrt_shader_desc ";
  size_t At = C.find("slrt_shader_desc slc_shader_");
  if (At == llvm::StringRef::npos)
    return "";
  llvm::StringRef Rest = C.substr(At + Type.size());
  return Rest.take_while([](char Ch) { return llvm::isAlnum(Ch) || Ch == '_'; }).str();
}

ShaderModule::~ShaderModule() {
  if (Handle)
    dlclose(Handle);
}

const void *ShaderModule::symbol(const std::string &Name) const {
  return Handle ? dlsym(Handle, Name.c_str()) : nullptr;
}

static std::optional<slrt_arith_mode> modeOf(llvm::StringRef M) {
  if (M == "point")
    return SLRT_MODE_POINT;
  if (M == "ia")
    return SLRT_MODE_IA;
  if (M == "aa")
    return SLRT_MODE_AA;
  return std::nullopt;
}

static llvm::Error checkDescriptor(const slrt_shader_desc &D, const std::string &Where,
                                   const LoaderOptions &Opts) {
  if (D.abi_version != SLRT_ABI_VERSION)
    return makeError("'" + Where + "' was built for shader ABI version " +
                     std::to_string(D.abi_version) + ", this slsample needs " +
                     std::to_string(SLRT_ABI_VERSION));
  auto M = modeOf(Opts.Mode);
  if (!M)
    return makeError("unknown mode '" + Opts.Mode + "' (point, ia or aa)");
  static const char *Names[] = {"point", "ia", "aa"};
  if (D.mode != *M)
    return makeError("'" + Where + "' is a " +
                     (D.mode >= 0 && D.mode <= 2 ? Names[D.mode] : "?") +
                     "-mode shader, but --mode=" + Opts.Mode + " was asked for");
  if (D.mode == SLRT_MODE_POINT && !D.eval)
    return makeError("'" + Where + "' has no point-mode entry point");
  return llvm::Error::success();
}

llvm::Expected<std::unique_ptr<ShaderModule>>
ShaderModule::load(const std::string &Path, const LoaderOptions &Opts) {
  if (auto Target = targetCpuFlags(Opts.TargetCpu); !Target)
    return Target.takeError();
  if (!llvm::sys::fs::exists(Path))
    return makeError("no such file: '" + Path + "'");
  llvm::StringRef Ext = llvm::sys::path::extension(Path);
  std::unique_ptr<ShaderModule> M(new ShaderModule());
  std::string Symbol = Opts.SymbolName;
  if (Ext == ".so") {
    M->ObjectPath = Path;
    if (Symbol.empty())
      Symbol = "slc_shader_" + llvm::sys::path::stem(Path).str();
  } else {
    std::string C;
    if (Ext == ".c") {
      auto T = readText(Path);
      if (!T)
        return T.takeError();
      C = std::move(*T);
    } else {
      auto T = Opts.SlcPath.empty() ? compileInProcess(Path, Opts)
                                    : compileWithSlc(Path, Opts);
      if (!T)
        return T.takeError();
      C = std::move(*T);
    }
    if (Symbol.empty())
      Symbol = symbolInC(C);
    if (Symbol.empty())
      return makeError("'" + Path + "' defines no shader descriptor (slc_shader_<name>)");
    auto Obj = buildSharedObject(C, Opts, M->FromCache);
    if (!Obj)
      return Obj.takeError();
    M->ObjectPath = *Obj;
  }
  M->Handle = dlopen(M->ObjectPath.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!M->Handle)
    return makeError("cannot load '" + M->ObjectPath + "': " + dlerror());
  M->Desc = static_cast<const slrt_shader_desc *>(dlsym(M->Handle, Symbol.c_str()));
  if (!M->Desc)
    return makeError("'" + M->ObjectPath + "' has no symbol '" + Symbol + "'");
  if (llvm::Error E = checkDescriptor(*M->Desc, Path, Opts))
    return std::move(E);
  return std::move(M);
}

llvm::Expected<std::string> compileInProcess(const std::string &SlPath,
                                             const LoaderOptions &Opts) {
  return driver::compileFileToC(SlPath, Opts);
}

} // namespace slc::sampler
