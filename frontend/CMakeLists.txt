# slcFrontend: preprocessing, lexer, parser, AST, diagnostics, semantic analysis and
# the builtin table. Sources are globbed so that every part of the frontend (the
# parser's and sema's files alike) joins the library without editing this file.
file(GLOB SLC_FRONTEND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
slc_add_library(slcFrontend SOURCES ${SLC_FRONTEND_SOURCES} LIBS slcIR slc_llvm)
target_compile_definitions(slcFrontend PRIVATE SLC_CLANG_PATH="${SLC_CLANG}"
  SLC_VERSION_STRING="${PROJECT_VERSION}")
