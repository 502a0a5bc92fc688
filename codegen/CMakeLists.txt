# slcCodegen: the C emitter driven by arithmetic-mode descriptors (ModeDescriptor.h).
# It reads the IR only (the driver, driver/Backend.h, runs it after the passes).
slc_add_library(slcCodegen SOURCES
  AffineMode.cpp
  EmitC.cpp
  EmitCDescriptor.cpp
  EmitCOps.cpp
  EmitCRange.cpp
  IntervalMode.cpp
  PointMode.cpp
  RangeTemplates.cpp
  LIBS slcIR slc_llvm)
