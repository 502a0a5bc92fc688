# slcSampler: the host library that evaluates compiled shaders over areas of
# parametric surfaces (surfaces, scene and lights, area sampling, adaptive
# subdivision, Monte Carlo point sampling, image and statistics output, shader
# loading).
find_package(Threads REQUIRED)
slc_add_library(slcSampler SOURCES
  CompiledShader.cpp
  Displacement.cpp
  RangeLight.cpp
  RangeShader.cpp
  Output.cpp
  Sampler.cpp
  Scene.cpp
  Soundness.cpp
  ShaderLoader.cpp
  ShaderParams.cpp
  Surface.cpp
  # In-process .sl -> C through the driver (driver/CompileFile.h, whose options the
  # loader's extend).
  LIBS slcDriver slrt slc_llvm PkgConfig::OIIO Threads::Threads ${CMAKE_DL_LIBS})
# The shader loader builds emitted C against this build's runtime.
target_compile_definitions(slcSampler PRIVATE
  SLC_SAMPLER_CLANG="${SLC_CLANG}"
  SLC_SAMPLER_RUNTIME_INCLUDE="${CMAKE_SOURCE_DIR}/runtime/include"
  SLC_SAMPLER_RUNTIME_LIBRARY="$<TARGET_FILE:slrt>"
  SLC_SAMPLER_INSTALLED_RUNTIME_INCLUDE="${CMAKE_INSTALL_FULL_INCLUDEDIR}"
  SLC_SAMPLER_INSTALLED_RUNTIME_LIBRARY="${CMAKE_INSTALL_FULL_LIBDIR}/$<TARGET_FILE_NAME:slrt>")
