sightline_test_executable(app
  SOURCES
    bsp_command_test.cpp
    aliasing/spectrum_test.cpp
    antialias_test.cpp
    bench/plot_test.cpp
    bench/umbrella_report_test.cpp
    cli_test.cpp
    draw/drawing_test.cpp
    gltf_cli_test.cpp
    render_wireframe_test.cpp
  DEPS sightline::app_commands)

sightline_test_executable(stress
  LABEL stress
  SOURCES
    stress/stress_runner_test.cpp
  DEPS sightline::app_commands)
