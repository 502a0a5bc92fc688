# passes: one file pair per pass (contract in the header), the pass manager
# (registry in Passes.def) and the per-mode pipeline.
slc_add_library(slcPasses SOURCES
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
  LIBS slcIR slc_llvm)
