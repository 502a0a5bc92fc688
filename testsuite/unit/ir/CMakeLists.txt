# Unit tests of the IR API (builder, verifier, printer/parser round trip), of the op
# table's columns, of the pass entry points called from C++, and of the arithmetic
# configuration value.
slc_add_unittest(ir_tests
  SOURCES ArithConfigTest.cpp BuilderTest.cpp OpsTableTest.cpp ParserTest.cpp
          PassApiTest.cpp VerifierTest.cpp
  LIBS slcPasses slcIR)
