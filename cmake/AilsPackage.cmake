# The CMake package of the install: lib/cmake/ails/ailsConfig.cmake, its version file and the
# exported targets (those declared with ails_public_library, and the facade ails::ails).
include(CMakePackageConfigHelpers)

set(ails_package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/ails)
install(EXPORT ailsTargets NAMESPACE ails:: DESTINATION ${ails_package_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ailsConfig.cmake.in
  ${PROJECT_BINARY_DIR}/ailsConfig.cmake INSTALL_DESTINATION ${ails_package_dir})
# 0.x: a minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ailsConfigVersion.cmake VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ailsConfig.cmake ${PROJECT_BINARY_DIR}/ailsConfigVersion.cmake
        DESTINATION ${ails_package_dir})
