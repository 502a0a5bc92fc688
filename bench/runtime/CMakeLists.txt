# bench_runtime: ns per operation of the runtime arithmetic (double, IA, AA full,
# AA bounded K = 2, 4, 8) per function family and for x*x - x + sin(y)*x.
# ExprKernels.c is the expression as a shader: the flags of sampler/ShaderLoader.cpp
# (C99, -O2, -ffp-contract=off -fno-fast-math; -fmath-errno undoes the library's
# -fno-math-errno, as shaders are compiled without it).
add_executable(bench_runtime RuntimeBench.cpp ExprKernels.c)
target_link_libraries(bench_runtime PRIVATE slrt benchmark::benchmark)
target_compile_options(bench_runtime PRIVATE ${SLC_CXX_WARNINGS} -O2)
set_source_files_properties(ExprKernels.c PROPERTIES COMPILE_OPTIONS
  "-std=c99;-O2;-ffp-contract=off;-fno-fast-math;-fmath-errno")
