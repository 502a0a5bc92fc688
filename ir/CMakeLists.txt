# ir: the slc IR (IR.h states its semantics), Ops.def, builder, printer, parser, verifier.
slc_add_library(slcIR SOURCES
  ArithConfig.cpp
  ArithMode.cpp
  BuiltinTable.cpp
  IR.cpp
  IRBuilder.cpp
  Interpreter.cpp
  Lexer.cpp
  Parser.cpp
  Printer.cpp
  TypeRules.cpp
  Verifier.cpp
  LIBS slc_llvm)
