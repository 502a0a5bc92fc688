# slc-opt: IR text in, passes, IR text out (the FileCheck driver of ir/ and passes/).
add_executable(slc-opt slc-opt.cpp)
target_link_libraries(slc-opt PRIVATE slcDriver slcPasses slcIR slc_llvm)
target_compile_options(slc-opt PRIVATE ${SLC_CXX_WARNINGS})
