# The layers' objects make two libraries:
# - sightline::sightline (libsightline.so): the public API of include/sightline/ and nothing else.
#   Its public headers need only the standard library and GLM; everything it uses (Embree, CGAL,
#   OpenMesh, TBB, ...) is linked privately. The layers are compiled with hidden visibility and
#   only SL_API declarations are exported; the version script keeps every other symbol (third-party
#   templates whose headers force default visibility) local. tests/package checks the export list.
# - sightline_internal (static): the same objects with every layer's interface, for the command,
#   the tests and the benchmarks, which reach into the layers.
get_property(layers GLOBAL PROPERTY SIGHTLINE_LAYERS)
get_property(layer_deps GLOBAL PROPERTY SIGHTLINE_LAYER_DEPS)
list(REMOVE_DUPLICATES layer_deps)
add_library(sightline_library SHARED)
add_library(sightline::sightline ALIAS sightline_library)
target_link_libraries(sightline_library PRIVATE ${layers} sightline_build_settings ${layer_deps} Threads::Threads)
target_link_libraries(sightline_library PUBLIC glm::glm)
target_link_options(sightline_library PRIVATE
  "-Wl,--version-script=${PROJECT_SOURCE_DIR}/cmake/sightline_exports.map" -Wl,--exclude-libs,ALL)
set_property(TARGET sightline_library APPEND PROPERTY LINK_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/sightline_exports.map)
target_include_directories(sightline_library PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(sightline_library PUBLIC cxx_std_20)
# SOVERSION: while the version is 0.x every minor release may change the ABI, so the soname is
# libsightline.so.0.<minor>; from 1.0 on it is libsightline.so.<major> (docs/cpp-api.md).
set_target_properties(sightline_library PROPERTIES
  OUTPUT_NAME sightline
  EXPORT_NAME sightline
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  # Make the library find nothing but system libraries at run time, wherever it is installed.
  INSTALL_RPATH "")

add_library(sightline_internal STATIC)
target_link_libraries(sightline_internal PRIVATE ${layers})
target_link_libraries(sightline_internal PUBLIC sightline_build_settings ${layer_deps} Threads::Threads glm::glm)
# Programs linked with it find the image I/O module (raster/image_io.cpp) in the build tree.
set(CMAKE_BUILD_RPATH ${PROJECT_BINARY_DIR})
