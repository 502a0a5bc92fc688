# Runtime arithmetic tests: rounding, soundness against MPFR (IA, bounded, full and
# mixed AA),
# tightness. SLC_FULL_TESTS=1 in the environment raises every property test to 10^6
# cases per function.
slc_add_unittest(runtime_arith_tests
  SOURCES RefMath.cpp RoundingTest.cpp SoundnessIATest.cpp SoundnessAATest.cpp
          SoundnessMixedTest.cpp
          TightnessTest.cpp AffineKTest.cpp TriplesTest.cpp TrigKernelTest.cpp
  LIBS slrt PkgConfig::MPFR)

# AffineKNames.c once per affine type of slrt/affine_k.h (name: SLRT_AA_K SLRT_AA_MIXED),
# compiled as emitted code is; AffineKTest.cpp calls each slrt_affine_k_names_<name>.
foreach(variant "k2:2:0" "k4:4:0" "k8:8:0" "m2:2:1" "m4:4:1" "m8:8:1" "full:0:0")
  string(REPLACE ":" ";" fields ${variant})
  list(GET fields 0 name)
  list(GET fields 1 k)
  list(GET fields 2 mixed)
  add_library(affine_k_names_${name} OBJECT AffineKNames.c)
  target_link_libraries(affine_k_names_${name} PRIVATE slrt)
  target_compile_definitions(affine_k_names_${name} PRIVATE SLRT_AA_K=${k}
    SLRT_AA_MIXED=${mixed} SLRT_AFFINE_K_NAMES_FN=slrt_affine_k_names_${name})
  target_compile_options(affine_k_names_${name} PRIVATE -std=c99 -Wall -Wextra -Werror)
  target_sources(runtime_arith_tests PRIVATE $<TARGET_OBJECTS:affine_k_names_${name}>)
endforeach()
