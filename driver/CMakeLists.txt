# slcDriver: the one library that wires the phases (docs/architecture.md, "Layers"):
# preprocess, parse and check (frontend/), lower (frontend/Lower*.cpp), the mode's
# pass pipeline (passes/), C emission (codegen/); the slc tool's stage sequencing
# (Driver.h), the back end in one call (Backend.h), and .sl -> C in-process for
# the sampler and library users (CompileFile.h), and the arithmetic options the
# tools share (ToolOptions.h).
slc_add_library(slcDriver SOURCES
  Backend.cpp
  CompileFile.cpp
  Driver.cpp
  ToolOptions.cpp
  LIBS slcCodegen slcFrontend slcPasses slcIR slc_llvm)
