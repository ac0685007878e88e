sightline_test_executable(app
  SOURCES
    cli_test.cpp
  DEPS sightline::app_commands)
