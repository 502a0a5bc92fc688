# Unit and property tests of the sampler library (surfaces, scene, sampling,
# outputs, shader loading), compiled light shaders in range runs, and baked range
# textures against Monte Carlo point sampling.
slc_add_unittest(sampler_tests
  SOURCES SurfaceTest.cpp SceneTest.cpp SamplerTest.cpp OutputTest.cpp
          ShaderLoaderTest.cpp RangeLightTest.cpp RandomLightTest.cpp
          BakeConsistencyTest.cpp DisplacementTest.cpp DifferenceTest.cpp
  LIBS slcSampler)
# The loader tests build the hand-written ABI shaders of the slsample lit tests.
target_compile_definitions(sampler_tests PRIVATE
  SLC_SAMPLER_TEST_INPUTS="${CMAKE_SOURCE_DIR}/testsuite/lit/slsample/Inputs"
  SLC_SAMPLER_EXAMPLES="${CMAKE_SOURCE_DIR}/examples"
  SLC_COMPANION_DIR="${SLC_COMPANION_DIR_FOUND}")
target_include_directories(sampler_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
