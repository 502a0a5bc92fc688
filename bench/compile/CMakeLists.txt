# bench_compile: slc's compile time per shader, in process: parse + check + lower +
# the point pipeline + C emission (the clang -E preprocessing step runs once per
# shader outside the timed loop; it is a separate process).
add_executable(bench_compile CompileBench.cpp)
target_link_libraries(bench_compile PRIVATE slcDriver benchmark::benchmark)
target_compile_options(bench_compile PRIVATE ${SLC_CXX_WARNINGS})
target_compile_definitions(bench_compile PRIVATE
  SLC_EXAMPLES_DIR="${CMAKE_SOURCE_DIR}/examples")
