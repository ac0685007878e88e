# Shared compile settings: one interface target every Sightline target links.
add_library(sightline_warnings INTERFACE)
target_compile_options(sightline_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  # No fused multiply-add contraction: the fast and reference rasterizers must round identically.
  -ffp-contract=off)
# glm: radians everywhere, no experimental warnings.
target_compile_definitions(sightline_warnings INTERFACE GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)

if(SIGHTLINE_FUZZ)
  # Coverage for libFuzzer in every library; the fuzz executables add -fsanitize=fuzzer (main).
  target_compile_options(sightline_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                                                      -fno-sanitize-recover=undefined)
  target_link_options(sightline_warnings INTERFACE -fsanitize=address,undefined)
elseif(SIGHTLINE_SANITIZE)
  target_compile_definitions(sightline_warnings INTERFACE SIGHTLINE_SANITIZED=1)
  # -fno-sanitize=vptr: CGAL's arrangement DCEL (used by the 2D clipping oracle) downcasts its
  # in-place list nodes to derived face types; UBSan's vptr check reports that as a bad downcast
  # though the object is the derived type CGAL allocated. Every other UBSan check stays on.
  target_compile_options(sightline_warnings INTERFACE -fsanitize=address,undefined -fno-sanitize=vptr
                                                      -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(sightline_warnings INTERFACE -fsanitize=address,undefined)
endif()

# Helper: a static library per top-level folder, aliased as sightline::<name>.
function(sightline_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(sightline_${name} STATIC ${ARG_SOURCES})
  add_library(sightline::${name} ALIAS sightline_${name})
  target_include_directories(sightline_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(sightline_${name} PUBLIC sightline_warnings ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
endfunction()
