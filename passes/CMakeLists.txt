# passes: one file pair per pass (contract in the header), the pass manager
# (registry in Passes.def) and the per-mode pipeline.
add_library(slcPasses
  CSE.cpp
  ConstantFold.cpp
  DCE.cpp
  DerivativeAnalysis.cpp
  DerivativeExpansion.cpp
  DerivativeExpansionAD.cpp
  IfConversion.cpp
  LoopConversion.cpp
  Inline.cpp
  PassManager.cpp
  Pipeline.cpp
  Schedule.cpp
  SimplifyBranches.cpp
  Uniformity.cpp
)
target_include_directories(slcPasses PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/slc>)
target_link_libraries(slcPasses PUBLIC slcIR slc_llvm)
target_compile_options(slcPasses PRIVATE ${SLC_CXX_WARNINGS})
