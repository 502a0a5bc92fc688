# All tests run through CTest: lit (compiler behaviour, FileCheck) and GoogleTest
# (runtime, sampler). `ctest --preset default` prints the summary line.
# The paper's shaders as published (The RenderMan Companion's listings) live next
# to the checkout, not in it (../shared/corpus/companion): the tests that use the
# originals (lit feature `companion`, the sampler tests' companion cases) run only
# when the folder is found or given.
set(SLC_COMPANION_DIR "" CACHE PATH
    "Folder of the Companion's original shaders (dented.sl, ...); empty: look next to the checkout")
if(NOT SLC_COMPANION_DIR)
  foreach(Dir "${CMAKE_SOURCE_DIR}/../shared/corpus/companion" "/work/shared/corpus/companion")
    if(EXISTS "${Dir}/dented.sl")
      get_filename_component(SLC_COMPANION_DIR_FOUND "${Dir}" REALPATH)
      break()
    endif()
  endforeach()
else()
  set(SLC_COMPANION_DIR_FOUND "${SLC_COMPANION_DIR}")
endif()
if(SLC_COMPANION_DIR_FOUND)
  message(STATUS "Companion originals for the tests: ${SLC_COMPANION_DIR_FOUND}")
else()
  message(STATUS "Companion originals not found: their tests are skipped")
  set(SLC_COMPANION_DIR_FOUND "")
endif()

add_subdirectory(unit)
add_subdirectory(lit)

# The layers of docs/architecture.md: no include against them, no cycle; and the
# check itself catches a bad include.
add_test(NAME layering
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check-layering.py
          ${CMAKE_SOURCE_DIR})
add_test(NAME layering-self-test
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check-layering.py --self-test)

# slrt/affine_k_names.h is what scripts/gen-affine-k.py makes of the affine headers
# (a function added to them and not to the mapping fails here).
add_test(NAME affine-k-names
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/gen-affine-k.py --check
          ${CMAKE_SOURCE_DIR}/runtime/include/slrt)

# The installed package: a program built against `cmake --install` alone.
add_test(NAME install-package
  COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/test-install.sh ${CMAKE_BINARY_DIR}
          ${CMAKE_SOURCE_DIR})
set_tests_properties(install-package PROPERTIES TIMEOUT 600)
