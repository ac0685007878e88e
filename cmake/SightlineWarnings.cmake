# Compile settings of Sightline's own code: one interface target every Sightline target links
# privately, so neither the warnings nor the sanitizer flags reach a program that uses the package.
add_library(sightline_build_settings INTERFACE)
target_compile_options(sightline_build_settings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  # No fused multiply-add contraction: the fast and reference rasterizers must round identically.
  -ffp-contract=off
  # Calls between the engine's own functions stay direct inside the shared library.
  -fno-semantic-interposition)
# glm: radians everywhere, no experimental warnings.
target_compile_definitions(sightline_build_settings INTERFACE GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)
# Internal headers are named from the source tree ("raster/zbuffer_renderer.hpp"), public ones as
# <sightline/...> from include/.
configure_file(${PROJECT_SOURCE_DIR}/include/sightline/version.hpp.in ${PROJECT_BINARY_DIR}/include/sightline/version.hpp @ONLY)
target_include_directories(sightline_build_settings INTERFACE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include
                                                              ${PROJECT_BINARY_DIR}/include)

if(SIGHTLINE_FUZZ)
  # Coverage for libFuzzer in every library; the fuzz executables add -fsanitize=fuzzer (main).
  target_compile_options(sightline_build_settings INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                                            -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(sightline_build_settings INTERFACE -fsanitize=address,undefined)
elseif(SIGHTLINE_SANITIZE)
  target_compile_definitions(sightline_build_settings INTERFACE SIGHTLINE_SANITIZED=1)
  # -fno-sanitize=vptr: CGAL's arrangement DCEL (used by the 2D clipping oracle) downcasts its
  # in-place list nodes to derived face types; UBSan's vptr check reports that as a bad downcast
  # though the object is the derived type CGAL allocated. Every other UBSan check stays on.
  target_compile_options(sightline_build_settings INTERFACE -fsanitize=address,undefined -fno-sanitize=vptr
                                                            -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(sightline_build_settings INTERFACE -fsanitize=address,undefined)
endif()

# Helper: the sources of one layer (a top-level folder) as an object library; the objects of every
# layer make up the one shared library, sightline::sightline (see the top-level CMakeLists.txt).
# DEPS are the third-party libraries the layer's sources compile against; they are linked into
# the shared library privately.
set_property(GLOBAL PROPERTY SIGHTLINE_LAYERS "")
set_property(GLOBAL PROPERTY SIGHTLINE_LAYER_DEPS "")
function(sightline_layer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(sightline_${name} OBJECT ${ARG_SOURCES})
  target_link_libraries(sightline_${name} PRIVATE sightline_build_settings glm::glm ${ARG_DEPS})
  # Hidden unless marked SL_API (include/sightline/export.hpp): the shared library exports the
  # public API alone. The static sightline_internal made of the same objects serves the command,
  # the tests and the benchmarks, which use the layers' internals.
  set_target_properties(sightline_${name} PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  set_property(GLOBAL APPEND PROPERTY SIGHTLINE_LAYERS sightline_${name})
  set_property(GLOBAL APPEND PROPERTY SIGHTLINE_LAYER_DEPS ${ARG_DEPS})
endfunction()
