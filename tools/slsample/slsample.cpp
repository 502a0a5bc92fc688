//===- tools/slsample/slsample.cpp - bake a shader over a surface ---------===//
//
// Command line over slcSampler: load (compile) a shader, set up the scene,
// sample the (u, v) domain on a grid or adaptively, write the texture, bounds,
// error map, quadtree and statistics (docs/sampler.md). Every user error is one
// "slsample: error: ..." line (plus slc's own diagnostics) and exit status 1.
//
//===----------------------------------------------------------------------===//

#include "driver/ToolOptions.h"
#include "sampler/CompiledShader.h"
#include "sampler/Displacement.h"
#include "sampler/Output.h"
#include "sampler/RangeLight.h"
#include "sampler/RangeShader.h"

#include "llvm/Support/CommandLine.h"
#include "llvm/Support/InitLLVM.h"
#include "llvm/Support/Path.h"
#include "llvm/Support/WithColor.h"
#include "llvm/Support/raw_ostream.h"

#include <cstdio>

namespace cl = llvm::cl;
using namespace slc::sampler;

static cl::OptionCategory Cat("slsample options");

static cl::opt<std::string> Input(cl::Positional, cl::desc("<shader.sl|.c|.so>"),
                                  cl::Required, cl::cat(Cat));
static cl::opt<std::string> OutPrefix("o",
                                      cl::desc("Output prefix (files <prefix>.png, "
                                               "<prefix>-stats.json, ...)"),
                                      cl::value_desc("prefix"), cl::Required,
                                      cl::cat(Cat));
static cl::opt<std::string> Mode("mode", cl::desc("Arithmetic: point, ia or aa"),
                                 cl::init("point"), cl::cat(Cat));
static cl::opt<std::string>
    AAPolicy("aa-policy",
             cl::desc("AA: mixed (default), bounded or full, as slc --aa-policy"),
             cl::init(""), cl::cat(Cat));
static cl::opt<int> AASymbols("aa-symbols",
                              cl::desc("AA: symbol slots K (2, 4 or 8; slc's default 4)"),
                              cl::init(0), cl::cat(Cat));
static cl::opt<std::string> Res("res", cl::desc("Resolution WxH (or N for NxN)"),
                                cl::init("256x256"), cl::cat(Cat));
static cl::opt<bool> Adaptive("adaptive", cl::desc("Hierarchical subdivision"),
                              cl::cat(Cat));
static cl::opt<double> Tol("tol", cl::desc("Subdivision tolerance on the widest channel"),
                           cl::init(0.05), cl::cat(Cat));
static cl::opt<unsigned>
    MaxDepth("max-depth", cl::desc("Subdivision depth (0: as deep as --res allows)"),
             cl::init(0), cl::cat(Cat));
static cl::opt<unsigned> Spp("spp",
                             cl::desc("Point samples per cell (point mode): the "
                                      "Monte Carlo range estimate"),
                             cl::init(1), cl::cat(Cat));
static cl::list<std::string> Params("p", cl::desc("Set a shader parameter name=value"),
                                    cl::value_desc("name=value"), cl::cat(Cat));
static cl::list<std::string>
    Lights("light",
           cl::desc("A light (replaces the default): point:X,Y,Z[:I[:R,G,B]], "
                    "distant:F:T[:I[:RGB]], ambient[:I[:RGB]], or "
                    "shader:FILE[:name=value]..."),
           cl::cat(Cat));
static cl::opt<std::string>
    DisplacementFile("displacement",
                     cl::desc("A displacement shader run before the surface shader "
                              "(built in the surface's arithmetic)"),
                     cl::value_desc("shader.sl|.c|.so"), cl::init(""), cl::cat(Cat));
static cl::list<std::string>
    DisplacementParams("displacement-param",
                       cl::desc("Set a displacement shader parameter name=value"),
                       cl::value_desc("name=value"), cl::cat(Cat));
static cl::opt<std::string>
    DisplacementModeOpt("displacement-mode",
                        cl::desc("What the surface keeps of the displacement: geometry "
                                 "(P and N, the default) or bump (N only)"),
                        cl::init("geometry"), cl::cat(Cat));
static cl::opt<std::string> SurfaceName("surface",
                                        cl::desc("sphere, plane, cylinder or torus"),
                                        cl::init("sphere"), cl::cat(Cat));
static cl::opt<std::string> EyeOpt("eye", cl::desc("Eye position x,y,z"), cl::init(""),
                                   cl::cat(Cat));
static cl::opt<unsigned> Threads("threads", cl::desc("Threads (0: all cores)"),
                                 cl::init(0), cl::cat(Cat));
static cl::opt<unsigned long long> Seed("seed", cl::desc("Monte Carlo seed"), cl::init(0),
                                        cl::cat(Cat));
static cl::opt<std::string> SlcPath("slc",
                                    cl::desc("Compile .sl files with this slc binary "
                                             "instead of in-process"),
                                    cl::init(""), cl::cat(Cat));
static cl::list<std::string> IncludeDirs("I", cl::Prefix,
                                         cl::desc("Add <dir> to the shader include path"),
                                         cl::value_desc("dir"), cl::cat(Cat));
static cl::list<std::string> Defines("D", cl::Prefix,
                                     cl::desc("Define a preprocessor macro for shaders"),
                                     cl::value_desc("macro"), cl::cat(Cat));
static cl::opt<std::string> CacheDir("cache-dir", cl::desc("Compiled shader cache"),
                                     cl::init(""), cl::cat(Cat));
static cl::opt<std::string>
    TargetCpu("target-cpu",
              cl::desc("Instruction set of compiled shaders: host (the running CPU's "
                       "x86-64 level, the default) or generic"),
              cl::init("host"), cl::cat(Cat));
static cl::opt<bool> Quiet("quiet", cl::desc("No progress bar or summary"), cl::cat(Cat));

static int fail(const llvm::Twine &Msg) {
  llvm::WithColor::error(llvm::errs(), "slsample") << Msg << "\n";
  return 1;
}

static int fail(llvm::Error E) { return fail(llvm::toString(std::move(E))); }

static bool parseResolution(llvm::StringRef S, unsigned &W, unsigned &H) {
  auto [A, B] = S.split('x');
  if (B.empty() && S.find('x') == llvm::StringRef::npos)
    B = A;
  return !A.getAsInteger(10, W) && !B.getAsInteger(10, H) && W > 0 && H > 0;
}

static LoaderOptions loaderOptions() {
  LoaderOptions L;
  L.Mode = Mode;
  L.AAPolicy = AAPolicy;
  L.AASymbols = AASymbols;
  const slc::driver::ToolArithOptions &AO = slc::driver::toolArithOptions(Cat);
  L.Deriv = AO.derivName();
  L.LoopCap = AO.loopCap();
  L.SlcPath = SlcPath;
  L.CacheDir = CacheDir;
  L.TargetCpu = TargetCpu;
  L.IncludeDirs = IncludeDirs;
  L.Defines = Defines;
  for (const std::string &I : IncludeDirs)
    L.SlcArgs.push_back("-I" + I);
  for (const std::string &D : Defines)
    L.SlcArgs.push_back("-D" + D);
  return L;
}

/// "shader:FILE[:name=value]...": a compiled light, built in point mode or, for a
/// range surface (\p RangeSurface), in the surface's arithmetic (RangeLight.h).
static llvm::Expected<LightSpec> loadLightShader(llvm::StringRef Spec, const Scene &Sc,
                                                 const slrt_shader_desc *RangeSurface) {
  llvm::SmallVector<llvm::StringRef, 8> Parts;
  Spec.split(Parts, ':');
  if (Parts.size() < 2 || Parts[1].empty())
    return llvm::createStringError(llvm::inconvertibleErrorCode(),
                                   "bad --light '" + Spec + "': expected shader:FILE");
  std::vector<std::string> Assignments(Parts.begin() + 2, Parts.end());
  return loadCompiledLight(Parts[1].str(), Assignments, loaderOptions(), Sc,
                           RangeSurface);
}

static llvm::Error setUpScene(Scene &Sc, const slrt_shader_desc *RangeSurface) {
  auto Kind = parseSurfaceKind(SurfaceName);
  if (!Kind)
    return llvm::createStringError(llvm::inconvertibleErrorCode(),
                                   "unknown --surface '" + SurfaceName +
                                       "' (sphere, plane, cylinder or torus)");
  Sc.Surf.Kind = *Kind;
  if (!EyeOpt.empty()) {
    auto E = parseTriple(EyeOpt);
    if (!E)
      return llvm::createStringError(llvm::inconvertibleErrorCode(),
                                     "bad --eye: " + llvm::toString(E.takeError()));
    Sc.Eye = *E;
  }
  if (!DisplacementFile.empty()) {
    auto Mode = parseDisplacementMode(DisplacementModeOpt);
    if (!Mode)
      return Mode.takeError();
    std::vector<std::string> Assignments(DisplacementParams.begin(),
                                         DisplacementParams.end());
    auto Disp = loadDisplacement(DisplacementFile, Assignments, *Mode, loaderOptions(),
                                 RangeSurface);
    if (!Disp)
      return Disp.takeError();
    Sc.Displace = std::move(*Disp);
  } else if (DisplacementParams.getNumOccurrences() ||
             DisplacementModeOpt.getNumOccurrences()) {
    return llvm::createStringError(llvm::inconvertibleErrorCode(),
                                   "--displacement-param and --displacement-mode need "
                                   "--displacement FILE");
  }
  if (!Lights.empty())
    Sc.Lights.clear();
  for (const std::string &Spec : Lights) {
    auto L = llvm::StringRef(Spec).starts_with("shader:") ? loadLightShader(Spec, Sc, RangeSurface)
                                                          : parseLightSpec(Spec);
    if (!L)
      return L.takeError();
    Sc.Lights.push_back(std::move(*L));
  }
  std::string Why = Sc.validate();
  if (!Why.empty())
    return llvm::createStringError(llvm::inconvertibleErrorCode(), "bad scene: " + Why);
  return llvm::Error::success();
}

static void printSummary(const std::string &Shader, const SampleResult &R) {
  PixelStatistics S = computeStatistics(R);
  std::printf("slsample: %s --mode=%s %ux%u: %llu samples in %.3f s; %.1f %% of pixels "
              "under 5 %% error, %.1f %% under 1 %%, max error %g\n",
              Shader.c_str(), Mode.c_str(), R.Width, R.Height,
              (unsigned long long)R.SamplesEvaluated, R.Seconds,
              100 * S.ShareBelow5Percent, 100 * S.ShareBelow1Percent, S.MaxError);
}

int main(int Argc, char **Argv) {
  llvm::InitLLVM X(Argc, Argv);
  // -deriv and -loop-cap, passed on to the compiler (driver/ToolOptions.h).
  slc::driver::toolArithOptions(Cat);
  cl::HideUnrelatedOptions(Cat);
  cl::ParseCommandLineOptions(Argc, Argv,
                              "slsample: bake a shader over a surface with "
                              "area samples\n");
  if (Mode != "point" && Mode != "ia" && Mode != "aa")
    return fail("unknown --mode '" + Mode + "' (point, ia or aa)");
  if (TargetCpu != "host" && TargetCpu != "generic")
    return fail("unknown --target-cpu '" + TargetCpu + "' (expected host or generic)");
  SamplerOptions Opts;
  if (!parseResolution(Res, Opts.Width, Opts.Height))
    return fail("bad --res '" + Res + "': expected WxH or N");
  Opts.Adaptive = Adaptive;
  Opts.Tolerance = Tol;
  Opts.MaxDepth = MaxDepth;
  Opts.Threads = Threads;
  Opts.Progress = !Quiet;
  Opts.Seed = Seed;
  std::string Why = validateOptions(Opts);
  if (!Why.empty())
    return fail(Why);
  if (Spp == 0)
    return fail("--spp must be at least 1");
  if (Mode != "point" && Spp.getNumOccurrences())
    return fail("--spp is the point-mode Monte Carlo estimate; it cannot be used "
                "with --mode=" + Mode);
  if (llvm::Error E = checkOutputWritable(OutPrefix))
    return fail(std::move(E));
  auto Module = ShaderModule::load(Input, loaderOptions());
  if (!Module)
    return fail(Module.takeError());
  const slrt_shader_desc &D = (*Module)->desc();
  if (D.kind == SLRT_DISPLACEMENT)
    return fail("'" + Input + "' is a displacement shader: give a surface shader and "
                "pass this one with --displacement");
  if (D.kind != SLRT_SURFACE)
    return fail("'" + Input + "' is not a surface shader");
  // The lights after the surface: compiled lights of a range run are built in the
  // surface's arithmetic (its descriptor's mode, policy and K).
  Scene Sc = Scene::defaults();
  if (llvm::Error E = setUpScene(Sc, Mode == "point" ? nullptr : &D))
    return fail(std::move(E));
  std::string DispWhy = displacementError(Sc, D);
  if (!DispWhy.empty())
    return fail(DispWhy);
  ParamBlock Block = (*Module)->defaultParams();
  for (const std::string &P : Params)
    if (llvm::Error E = (*Module)->setParamAssignment(Block, P))
      return fail(std::move(E));
  SampleResult R;
  RunInfo Info{D.name, Mode, SurfaceName, 0, {}};
  if (Mode == "point") {
    PointCompiledShader Point(**Module, Block, Sc);
    MonteCarloShader Area(Point, Spp);
    R = runSampler(Area, Opts);
    Info.SamplesPerCell = Spp;
  } else {
    auto Range = makeRangeShader(**Module, Block, Sc);
    if (!Range)
      return fail(Range.takeError());
    R = runSampler(**Range, Opts);
    Info.Settings["arithmetic"] = (*Range)->arithName();
  }
  for (const std::string &P : Params)
    Info.Settings["p " + P.substr(0, P.find('='))] = P.substr(P.find('=') + 1);
  if (Sc.Displace) {
    Info.Settings["displacement"] = DisplacementFile;
    Info.Settings["displacement mode"] = DisplacementModeOpt;
    for (const std::string &P : DisplacementParams)
      Info.Settings["displacement p " + P.substr(0, P.find('='))] =
          P.substr(P.find('=') + 1);
  }
  if (llvm::Error E = writeOutputs(OutPrefix, R, Info))
    return fail(std::move(E));
  if (!Quiet)
    printSummary(D.name, R);
  return 0;
}
