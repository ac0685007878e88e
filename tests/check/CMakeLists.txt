sightline_test_executable(check
  SOURCES
    certified_reference_test.cpp
    data_agreement_test.cpp
    diff_image_test.cpp
    frame_check_test.cpp
    frame_face_ids_test.cpp
    frame_comparison_test.cpp
    stored_depth_test.cpp
  DEPS sightline::app_commands)

# A renderer nobody here wrote: Mesa's llvmpipe through OSMesa draws the frames check_frame judges.
# Its own executable, so that only it links OSMesa (libosmesa6-dev); left out when that is missing.
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
if(OSMESA_FOUND)
  sightline_test_executable(llvmpipe_frame
    LABEL agreement
    SOURCES
      llvmpipe_frame_test.cpp
      ${PROJECT_SOURCE_DIR}/tests/support/osmesa_frame.cpp
    DEPS PkgConfig::OSMESA nlohmann_json::nlohmann_json)
else()
  message(STATUS "osmesa not found (pkg-config): llvmpipe_frame_tests, the check of OpenGL frames, is not built")
endif()
