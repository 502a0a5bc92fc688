# slcSampler: the host library that evaluates compiled shaders over areas of
# parametric surfaces (surfaces, scene and lights, area sampling, adaptive
# subdivision, Monte Carlo point sampling, image and statistics output, shader
# loading).
find_package(Threads REQUIRED)
add_library(slcSampler STATIC
  CompiledShader.cpp
  RangeLight.cpp
  RangeShader.cpp
  Output.cpp
  Sampler.cpp
  Scene.cpp
  Soundness.cpp
  ShaderLoader.cpp
  ShaderParams.cpp
  Surface.cpp)
target_include_directories(slcSampler PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/slc>)
target_link_libraries(slcSampler PUBLIC slrt slc_llvm PkgConfig::OIIO Threads::Threads
  ${CMAKE_DL_LIBS})
# In-process .sl -> C through the driver (driver/CompileFile.h, whose options the
# loader's extend).
target_link_libraries(slcSampler PUBLIC slcDriver)
target_compile_options(slcSampler PRIVATE ${SLC_CXX_WARNINGS})
# The shader loader builds emitted C against this build's runtime.
target_compile_definitions(slcSampler PRIVATE
  SLC_SAMPLER_CLANG="${SLC_CLANG}"
  SLC_SAMPLER_RUNTIME_INCLUDE="${CMAKE_SOURCE_DIR}/runtime/include"
  SLC_SAMPLER_RUNTIME_LIBRARY="$<TARGET_FILE:slrt>"
  SLC_SAMPLER_INSTALLED_RUNTIME_INCLUDE="${CMAKE_INSTALL_FULL_INCLUDEDIR}"
  SLC_SAMPLER_INSTALLED_RUNTIME_LIBRARY="${CMAKE_INSTALL_FULL_LIBDIR}/$<TARGET_FILE_NAME:slrt>")
