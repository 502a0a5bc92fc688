# runtime: the C99 library `slrt` linked by emitted shaders (interval and affine
# arithmetic, rounding, noise, splines, point-mode shading). Public headers are in
# include/slrt; every src/*.c is picked up, so new files need no edit here.
file(GLOB slrt_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.c)
file(GLOB slrt_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/slrt/*.h)
add_library(slrt STATIC ${slrt_sources} ${slrt_headers})
set_target_properties(slrt PROPERTIES OUTPUT_NAME slrt C_STANDARD 99 C_EXTENSIONS OFF)
target_include_directories(slrt PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_options(slrt PRIVATE $<$<COMPILE_LANGUAGE:C>:-std=c99 -Wall -Wextra -Werror>)
# The error model assumes every operation is rounded once: no fused multiply-add
# contraction, no fast-math, in the runtime and in everything that includes it.
# -fno-math-errno only drops errno writes, so the compiler may inline sqrt and share
# repeated libm calls (values are unchanged).
target_compile_options(slrt PUBLIC -ffp-contract=off -fno-fast-math -fno-math-errno)
find_library(SLRT_LIBM m)
if(SLRT_LIBM)
  target_link_libraries(slrt PUBLIC ${SLRT_LIBM})
endif()
