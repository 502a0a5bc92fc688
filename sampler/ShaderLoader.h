//===- sampler/ShaderLoader.h - compile, cache and load shaders ---*- C++ -*-===//
//
// Turns a shader into something the sampler can call:
//   x.sl   -> C through the slc libraries, -> shared object through clang, cached
//            by content hash
//   x.c    -> shared object (C emitted by `slc --mode=...` earlier)
//   x.so   -> loaded as it is
// then dlopen and the descriptor `slc_shader_<name>` of slrt/abi.h.
//
// The .sl -> C step runs in-process (compileInProcess, through the driver's
// driver::compileFileToC: preprocess, parse, check, lower, passes, emit -- the
// steps slc takes; diagnostics go to stderr in slc's format). With LoaderOptions::SlcPath set it instead runs that
// compiler as a subprocess (`SLC --mode=M x.sl -o tmp.c`), e.g. to test a
// different build of slc.
//
// The C is compiled with clang-19 -std=c99 -O2 -fPIC -shared -ffp-contract=off
// -fno-fast-math [-march=LEVEL] -I <runtime/include>, linked with libslrt.a (built
// with position-independent code). Shaders run where they are compiled, so by default
// (LoaderOptions::TargetCpu "host") they use the running CPU's instruction set: on
// x86-64 the highest of -march=x86-64-v3 / x86-64-v2 it supports (hostTargetCpuFlag;
// no flag on other hosts); "generic" adds no -march. -ffp-contract=off stays: FMA
// instructions may be used for the runtime's explicit fma() calls, never to fuse a
// multiply and an add, so values do not depend on the setting (ShaderLoaderTest
// checks point and range outputs are identical in both). The cache key
// hashes the C text, the compiler, the flags (the -march level included: a cache
// shared by different machines never hands one the other's instructions), every
// runtime header and libslrt.a, so a rebuilt runtime invalidates it.
// Cache directory: $SLC_CACHE_DIR, else $XDG_CACHE_HOME/slc, else ~/.cache/slc.
//
// Parameters (`-p name=value`): the parameter block is the C struct the shader
// declares (float -> double, colour/point/vector/normal -> slrt_vec3, matrix ->
// slrt_matrix, string -> const char *, arrays -> struct { T a[N]; }), laid out at
// the descriptor's offsets. Values: a number for float; "x,y,z" or one number
// (all three components) for triples; 16 numbers or one (times the identity) for
// matrices; the text itself for strings; arrays take all elements
// comma-separated.
//
//===----------------------------------------------------------------------===//

#ifndef SLC_SAMPLER_SHADERLOADER_H
#define SLC_SAMPLER_SHADERLOADER_H

#include "driver/CompileFile.h"
#include "slrt/abi.h"

#include "llvm/ADT/StringRef.h"
#include "llvm/Support/Error.h"

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace slc::sampler {

/// Where the tools are and how to build. The compile options (Mode, AAPolicy,
/// AASymbols, AASlots, Deriv, IncludeDirs, Defines) are the driver's
/// (driver/CompileFile.h): Mode is also checked against the built descriptor;
/// light shaders for range surfaces use AASlots "none" (sampler/RangeLight.h); an
/// empty Deriv is dd.
struct LoaderOptions : driver::FileCompileOptions {
  /// Compile .sl files with this slc binary (a subprocess) instead of in-process.
  std::string SlcPath;
  /// Extra arguments for a subprocess slc.
  std::vector<std::string> SlcArgs;
  /// clang for the emitted C; empty: the one slc was configured with.
  std::string ClangPath;
  /// Instruction set of the compiled C: "host" (the running CPU's level,
  /// hostTargetCpuFlag) or "generic" (no -march); anything else is an error.
  std::string TargetCpu = "host";
  /// Runtime headers and library; empty: the ones of this build (of its
  /// installation when the build tree is gone).
  std::string RuntimeInclude, RuntimeLibrary;
  /// Cache directory; empty: the default described above.
  std::string CacheDir;
  /// Descriptor symbol for a prebuilt .so; empty: slc_shader_<file stem>.
  std::string SymbolName;
};

/// A shader's parameter block with owned storage for string values.
class ParamBlock {
public:
  explicit ParamBlock(size_t Size);
  void *data() { return Storage.data(); }
  const void *data() const { return Storage.data(); }
  size_t size() const { return Size; }
  /// Keeps \p S alive as long as the block and returns its C string.
  const char *keepString(std::string S);
  /// Copies the block's bytes into \p Buffer (grown as needed) and returns its
  /// data: a private copy for one evaluation, whose string pointers still point
  /// into this block (which owns them).
  void *copyTo(std::vector<std::max_align_t> &Buffer) const;

private:
  size_t Size;
  std::vector<std::max_align_t> Storage;
  std::vector<std::unique_ptr<std::string>> Strings;
};

/// A loaded shader: the dlopen handle and its descriptor.
class ShaderModule {
public:
  ~ShaderModule();
  ShaderModule(const ShaderModule &) = delete;
  ShaderModule &operator=(const ShaderModule &) = delete;

  /// Loads \p Path (.sl, .c or .so) as described at the top of this file.
  static llvm::Expected<std::unique_ptr<ShaderModule>> load(const std::string &Path,
                                                            const LoaderOptions &Opts);

  const slrt_shader_desc &desc() const { return *Desc; }
  /// Another symbol of the loaded object (null when absent), e.g. the range entry
  /// `slcd_range_<name>` of sampler/RangeAbiDraft.h.
  const void *symbol(const std::string &Name) const;
  /// The shared object that was loaded (in the cache for .sl and .c inputs).
  const std::string &objectPath() const { return ObjectPath; }
  /// Whether the object came from the cache without compiling.
  bool fromCache() const { return FromCache; }

  /// A block holding every default (init_params).
  ParamBlock defaultParams() const;
  /// Sets parameter \p Name from \p Value (see the top of this file).
  llvm::Error setParam(ParamBlock &Block, llvm::StringRef Name,
                       llvm::StringRef Value) const;
  /// Applies "name=value".
  llvm::Error setParamAssignment(ParamBlock &Block, llvm::StringRef Assignment) const;

private:
  ShaderModule() = default;
  void *Handle = nullptr;
  const slrt_shader_desc *Desc = nullptr;
  std::string ObjectPath;
  bool FromCache = false;
};

/// A loaded shader with its own parameter block (a light or displacement shader of
/// a scene).
struct ShaderBuild {
  std::shared_ptr<const ShaderModule> Module;
  ParamBlock Params;
  const slrt_shader_desc &desc() const { return Module->desc(); }
};

/// Loads \p Path as ShaderModule::load does, checks that it is a shader of kind
/// \p Kind (an error "'Path' is not a KindName shader" otherwise), and gives it its
/// defaults with \p Assignments ("name=value") applied.
llvm::Expected<ShaderBuild> loadShaderBuild(const std::string &Path,
                                            const std::vector<std::string> &Assignments,
                                            const LoaderOptions &Opts, slrt_shader_kind Kind,
                                            const char *KindName);

/// The default cache directory.
std::string defaultCacheDir();

/// The -march flag LoaderOptions::TargetCpu "host" adds on this machine:
/// "-march=x86-64-v3" or "-march=x86-64-v2", the highest the running CPU supports;
/// "" when neither, on a non-x86-64 host, or when this compiler cannot ask the CPU.
std::string hostTargetCpuFlag();

/// The clang flags of a target CPU level ("host" or "generic"); an error naming the
/// accepted values for anything else.
llvm::Expected<std::vector<std::string>> targetCpuFlags(llvm::StringRef Level);

/// Compiles C text to a cached shared object; returns its path. \p FromCache tells
/// whether it was already there. Compiler errors are returned with clang's output.
llvm::Expected<std::string> buildSharedObject(llvm::StringRef CText,
                                              const LoaderOptions &Opts, bool &FromCache);

/// Runs the slc binary Opts.SlcPath on \p SlPath and returns the C text
/// (diagnostics go to stderr).
llvm::Expected<std::string> compileWithSlc(const std::string &SlPath,
                                           const LoaderOptions &Opts);

/// Compiles \p SlPath to C with the slc libraries (diagnostics go to stderr).
llvm::Expected<std::string> compileInProcess(const std::string &SlPath,
                                             const LoaderOptions &Opts);

} // namespace slc::sampler

#endif // SLC_SAMPLER_SHADERLOADER_H
