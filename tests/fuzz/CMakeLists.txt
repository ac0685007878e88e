# libFuzzer targets, one per input parser (configure with CXX=clang++ -DSIGHTLINE_FUZZ=ON; see
# .ci/fuzz). Every library is built with ASan + UBSan and fuzzer coverage in this configuration.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SIGHTLINE_FUZZ needs clang: configure with CXX=clang++")
endif()

function(sightline_fuzzer name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_DEPS} sightline_internal sightline_build_settings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

sightline_fuzzer(obj DEPS nlohmann_json::nlohmann_json)
sightline_fuzzer(off DEPS nlohmann_json::nlohmann_json)
sightline_fuzzer(ply DEPS nlohmann_json::nlohmann_json)
sightline_fuzzer(stl DEPS nlohmann_json::nlohmann_json)
sightline_fuzzer(camera_json DEPS nlohmann_json::nlohmann_json)
sightline_fuzzer(scene_json DEPS nlohmann_json::nlohmann_json)
sightline_fuzzer(gltf DEPS nlohmann_json::nlohmann_json)
sightline_fuzzer(drawing_json DEPS sightline::app_commands)
sightline_fuzzer(frame_file DEPS nlohmann_json::nlohmann_json)
sightline_fuzzer(bsp DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(fuzz_bsp PRIVATE SIGHTLINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
