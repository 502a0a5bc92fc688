# Unit and property tests of the point-mode shading library and of noise (point,
# interval and affine). SLC_FULL_TESTS=1 in the environment selects the long runs.
slc_add_unittest(slrt_point_tests
  SOURCES PointMathTest.cpp SplineShadingTest.cpp
  LIBS slrt)
slc_add_unittest(slrt_noise_tests
  SOURCES NoisePointTest.cpp NoiseRangeTest.cpp NoiseEntryPointTest.cpp NoiseGradientTest.cpp
          NoiseAreaTest.cpp
  LIBS slrt PkgConfig::MPFR)
