//===- driver/CompileFile.h - .sl to C inside the process --------*- C++ -*-===//
//
// The in-process path from a .sl file to C text, through the slc libraries the
// way the slc tool does it: preprocess (driver/Driver.h), parse, check
// (frontend/Sema.h), lower, run the mode's passes and emit (driver/Backend.h).
// Diagnostics are printed to stderr in slc's format (file:line:col, source line,
// caret). The sampler's shader loader compiles .sl files through this.
//
//===----------------------------------------------------------------------===//

#ifndef SLC_DRIVER_COMPILEFILE_H
#define SLC_DRIVER_COMPILEFILE_H

#include "ir/ArithConfig.h"

#include "llvm/Support/Error.h"

#include <string>
#include <vector>

namespace slc::driver {

/// What to compile for: slc's command-line options, as strings (empty: slc's
/// default).
struct FileCompileOptions {
  /// "point", "ia" or "aa".
  std::string Mode = "point";
  /// AA: "mixed", "bounded" or "full".
  std::string AAPolicy;
  /// AA: the bounded policy's slot count K (2, 4 or 8; 0: the default).
  int AASymbols = 0;
  /// AA bounded: "fanout" or "none".
  std::string AASlots;
  /// "dd" or "ad" (empty: dd).
  std::string Deriv;
  /// IA and AA: the loop cap (slc -loop-cap).
  unsigned LoopCap = ir::ArithConfig::DefaultLoopCap;
  /// -I directories and -D macros for the preprocessor.
  std::vector<std::string> IncludeDirs, Defines;
};

/// Compiles \p SlPath to C text; an error (after slc's diagnostics on stderr) when
/// an option is invalid or the shader does not compile.
llvm::Expected<std::string> compileFileToC(const std::string &SlPath,
                                           const FileCompileOptions &Opts);

} // namespace slc::driver

#endif // SLC_DRIVER_COMPILEFILE_H
