# A program that compiles and samples a shader through slc's installed package:
#   cmake -S examples/api -B build-api -DCMAKE_PREFIX_PATH=<slc's install prefix>
#   cmake --build build-api && build-api/slc-api-sample examples/matte.sl
# (the CTest entry install-package builds it against a fresh `cmake --install`).
cmake_minimum_required(VERSION 3.25)
project(slc_api_sample LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(slc 0.1 REQUIRED)
add_executable(slc-api-sample sample.cpp)
target_link_libraries(slc-api-sample PRIVATE slc::slcSampler slc::slcDriver)
