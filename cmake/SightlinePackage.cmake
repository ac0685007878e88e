# `cmake --install`: the library, its public headers, the `sightline` command and a CMake package
# (find_package(sightline) -> sightline::sightline) with a version file.
include(CMakePackageConfigHelpers)

install(TARGETS sightline_library EXPORT sightlineTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/sightline DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_BINARY_DIR}/include/sightline/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sightline)
install(TARGETS sightline RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The image I/O module, beside the library that opens it (raster/image_io_module_p.hpp).
install(TARGETS sightline_image_io LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

set(SIGHTLINE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/sightline)
install(EXPORT sightlineTargets NAMESPACE sightline:: DESTINATION ${SIGHTLINE_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/sightlineConfig.cmake.in
  ${PROJECT_BINARY_DIR}/sightlineConfig.cmake INSTALL_DESTINATION ${SIGHTLINE_CMAKE_DIR})
# 0.x: a minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/sightlineConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/sightlineConfig.cmake ${PROJECT_BINARY_DIR}/sightlineConfigVersion.cmake
  DESTINATION ${SIGHTLINE_CMAKE_DIR})
