sightline_test_executable(check
  SOURCES
    data_agreement_test.cpp
    diff_image_test.cpp
    frame_check_test.cpp
    frame_comparison_test.cpp
    stored_depth_test.cpp
  DEPS sightline::app_commands)
