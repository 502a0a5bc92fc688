# Unit tests of the code generator's tables and emitter, and the back end's small
# test driver slc-be (kept for tools that still look for it; tools/slc has the same
# options now).
slc_add_unittest(codegen_tests SOURCES ModeDescriptorTest.cpp RangeModeTest.cpp
                 GlobalsTableTest.cpp BuiltinTableTest.cpp
                 LIBS slcCodegen slcFrontend slcPasses slrt)

add_executable(slc-be slc-be.cpp)
target_link_libraries(slc-be PRIVATE slcDriver)
target_compile_options(slc-be PRIVATE ${SLC_CXX_WARNINGS})
set_target_properties(slc-be PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
