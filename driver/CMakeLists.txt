# slcDriver: the one library that wires the phases (docs/architecture.md, "Layers"):
# preprocess, parse and check (frontend/), lower (frontend/Lower*.cpp), the mode's
# pass pipeline (passes/), C emission (codegen/); the slc tool's stage sequencing
# (Driver.h), the back end in one call (Backend.h), and .sl -> C in-process for
# the sampler and library users (CompileFile.h), and the arithmetic options the
# tools share (ToolOptions.h).
add_library(slcDriver STATIC
  Backend.cpp
  CompileFile.cpp
  Driver.cpp
  ToolOptions.cpp
)
target_include_directories(slcDriver PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/slc>)
target_link_libraries(slcDriver PUBLIC slcCodegen slcFrontend slcPasses slcIR slc_llvm)
target_compile_options(slcDriver PRIVATE ${SLC_CXX_WARNINGS})
