# The include graph goes one way, bottom to top (tests/layering/check_layers.cmake).
add_test(NAME Layering.EveryIncludeGoesDownTheLayers
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set_tests_properties(Layering.EveryIncludeGoesDownTheLayers PROPERTIES LABELS unit)
