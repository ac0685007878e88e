sightline_test_executable(mesh
  SOURCES
    camera_test.cpp
  DEPS sightline::mesh)
