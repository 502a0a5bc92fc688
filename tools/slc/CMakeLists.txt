# slc: the compiler driver (a thin main over slcDriver's runDriver, with the
# driver's back end installed as its output stage).
add_executable(slc slc.cpp)
target_link_libraries(slc PRIVATE slcDriver)
target_compile_options(slc PRIVATE ${SLC_CXX_WARNINGS})
target_compile_definitions(slc PRIVATE SLC_VERSION_STRING="${PROJECT_VERSION}")
