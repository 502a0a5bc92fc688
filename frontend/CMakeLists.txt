# slcFrontend: preprocessing, lexer, parser, AST, diagnostics, semantic analysis and
# the builtin table. Sources are globbed so that every part of the frontend (the
# parser's and sema's files alike) joins the library without editing this file.
file(GLOB SLC_FRONTEND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(slcFrontend STATIC ${SLC_FRONTEND_SOURCES})
target_include_directories(slcFrontend PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/slc>)
target_link_libraries(slcFrontend PUBLIC slcIR slc_llvm)
target_compile_options(slcFrontend PRIVATE ${SLC_CXX_WARNINGS})
target_compile_definitions(slcFrontend PRIVATE SLC_CLANG_PATH="${SLC_CLANG}"
  SLC_VERSION_STRING="${PROJECT_VERSION}")
