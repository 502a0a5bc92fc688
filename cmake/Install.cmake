# cmake --install: the tools, the runtime (headers and libslrt), the compiler and
# sampler libraries with their headers, and an exported CMake package, so that
#   find_package(slc REQUIRED)
#   target_link_libraries(app PRIVATE slc::slcSampler)   # or slc::slcDriver
# builds a program that compiles and samples shaders through the API
# (examples/api, tested by the CTest entry install-package).
include(CMakePackageConfigHelpers)

install(TARGETS slc slc-opt slsample RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

set(SLC_EXPORTED_TARGETS slrt slc_llvm slcIR slcFrontend slcPasses slcCodegen slcDriver
    slcSampler)
install(TARGETS ${SLC_EXPORTED_TARGETS} EXPORT slcTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

# Runtime headers as emitted shaders include them ("slrt/abi.h"); the libraries'
# headers as the project spells them ("sampler/Scene.h") under include/slc.
install(DIRECTORY ${CMAKE_SOURCE_DIR}/runtime/include/slrt
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(dir ir frontend passes codegen driver sampler)
  install(DIRECTORY ${CMAKE_SOURCE_DIR}/${dir} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/slc
    FILES_MATCHING PATTERN "*.h" PATTERN "*.def")
endforeach()

install(EXPORT slcTargets NAMESPACE slc:: FILE slcTargets.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/slc)
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/slcConfig.cmake.in
  ${CMAKE_BINARY_DIR}/slcConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/slc PATH_VARS CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/slcConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/slcConfig.cmake ${CMAKE_BINARY_DIR}/slcConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/slc)
