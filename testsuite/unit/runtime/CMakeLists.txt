# Runtime arithmetic tests: rounding, soundness against MPFR (IA, bounded, full and
# mixed AA),
# tightness. SLC_FULL_TESTS=1 in the environment raises every property test to 10^6
# cases per function.
slc_add_unittest(runtime_arith_tests
  SOURCES RefMath.cpp RoundingTest.cpp SoundnessIATest.cpp SoundnessAATest.cpp
          SoundnessMixedTest.cpp
          TightnessTest.cpp AffineKTest.cpp TriplesTest.cpp TrigKernelTest.cpp
  LIBS slrt PkgConfig::MPFR)
