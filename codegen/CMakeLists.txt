# slcCodegen: the C emitter driven by arithmetic-mode descriptors (ModeDescriptor.h).
# It reads the IR only (the driver, driver/Backend.h, runs it after the passes).
add_library(slcCodegen STATIC
  AffineMode.cpp
  EmitC.cpp
  EmitCDescriptor.cpp
  EmitCOps.cpp
  EmitCRange.cpp
  IntervalMode.cpp
  PointMode.cpp
  RangeTemplates.cpp
)
target_include_directories(slcCodegen PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/slc>)
target_link_libraries(slcCodegen PUBLIC slcIR slc_llvm)
target_compile_options(slcCodegen PRIVATE ${SLC_CXX_WARNINGS})
