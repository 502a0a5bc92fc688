# ir: the slc IR (IR.h states its semantics), Ops.def, builder, printer, parser, verifier.
add_library(slcIR
  ArithConfig.cpp
  ArithMode.cpp
  IR.cpp
  IRBuilder.cpp
  Interpreter.cpp
  Lexer.cpp
  Parser.cpp
  Printer.cpp
  TypeRules.cpp
  Verifier.cpp
)
target_include_directories(slcIR PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/slc>)
target_link_libraries(slcIR PUBLIC slc_llvm)
target_compile_options(slcIR PRIVATE ${SLC_CXX_WARNINGS})
