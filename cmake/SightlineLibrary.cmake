# sightline::sightline — the one shared library made of every layer's objects. Its public headers
# (include/sightline/) need only the standard library and GLM; everything else it uses (Embree,
# CGAL, OpenMesh, OpenImageIO, TBB, ...) is linked privately.
get_property(layers GLOBAL PROPERTY SIGHTLINE_LAYERS)
get_property(layer_deps GLOBAL PROPERTY SIGHTLINE_LAYER_DEPS)
list(REMOVE_DUPLICATES layer_deps)
add_library(sightline_library SHARED)
add_library(sightline::sightline ALIAS sightline_library)
target_link_libraries(sightline_library PRIVATE ${layers} sightline_build_settings ${layer_deps} Threads::Threads)
target_link_libraries(sightline_library PUBLIC glm::glm)
target_include_directories(sightline_library PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(sightline_library PUBLIC cxx_std_20)
set_target_properties(sightline_library PROPERTIES
  OUTPUT_NAME sightline
  EXPORT_NAME sightline
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  # Make the library find nothing but system libraries at run time, wherever it is installed.
  INSTALL_RPATH "")
