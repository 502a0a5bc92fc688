# bench_frontend: lex+parse time per example shader (Google Benchmark).
add_executable(bench_frontend BenchFrontend.cpp)
target_link_libraries(bench_frontend PRIVATE slcDriver benchmark::benchmark)
target_compile_options(bench_frontend PRIVATE ${SLC_CXX_WARNINGS})
target_compile_definitions(bench_frontend PRIVATE
  SLC_EXAMPLES_DIR="${CMAKE_SOURCE_DIR}/examples")
