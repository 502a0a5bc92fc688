# slc: a RenderMan Shading Language compiler to interval and affine arithmetic C.
# The layout follows ../shared/DESIGN.md section 2; data flows one way:
# frontend -> ir -> passes -> codegen -> runtime -> sampler -> tools.
cmake_minimum_required(VERSION 3.25)
project(slc VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(SLC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(SLC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# LLVM 19: the Support library (command line, SourceMgr diagnostics, ADTs) and the
# lit/FileCheck tools. Debian refuses "19" alone, so ask for 19.1.
find_package(LLVM 19.1 REQUIRED CONFIG PATHS /usr/lib/llvm-19/lib/cmake/llvm NO_DEFAULT_PATH)
message(STATUS "LLVM ${LLVM_PACKAGE_VERSION} in ${LLVM_DIR}")
separate_arguments(SLC_LLVM_DEFINITIONS NATIVE_COMMAND "${LLVM_DEFINITIONS}")
add_library(slc_llvm INTERFACE)
target_include_directories(slc_llvm SYSTEM INTERFACE ${LLVM_INCLUDE_DIRS})
target_compile_definitions(slc_llvm INTERFACE ${SLC_LLVM_DEFINITIONS})
target_link_libraries(slc_llvm INTERFACE LLVMSupport)
set(SLC_LLVM_TOOLS_DIR "${LLVM_TOOLS_BINARY_DIR}")
set(SLC_LIT "/usr/lib/llvm-19/build/utils/lit/lit.py")
find_program(SLC_CLANG NAMES clang-19 REQUIRED)

find_package(PkgConfig REQUIRED)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# Warnings for our own C++ code. (The runtime adds -Werror for its C99 code, which is
# what emitted shaders are compiled against.)
set(SLC_CXX_WARNINGS -Wall -Wextra -Wno-unused-parameter)

# slc_add_library(NAME SOURCES file... LIBS lib...): one of slc's C++ libraries (a
# static library; its headers included from the checkout's root as "folder/x.h",
# from include/slc of an installation; the project's warnings).
function(slc_add_library Name)
  cmake_parse_arguments(A "" "" "SOURCES;LIBS" ${ARGN})
  add_library(${Name} STATIC ${A_SOURCES})
  target_include_directories(${Name} PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/slc>)
  target_link_libraries(${Name} PUBLIC ${A_LIBS})
  target_compile_options(${Name} PRIVATE ${SLC_CXX_WARNINGS})
endfunction()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

include(GNUInstallDirs)

enable_testing()
set(SLC_TEST_TIMEOUT 1800)

add_subdirectory(runtime)
add_subdirectory(frontend)
add_subdirectory(ir)
add_subdirectory(passes)
add_subdirectory(codegen)
add_subdirectory(driver)
add_subdirectory(sampler)
add_subdirectory(tools)
add_subdirectory(testsuite)
include(cmake/Install.cmake)
add_subdirectory(bench)
