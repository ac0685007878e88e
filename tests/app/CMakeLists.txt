sightline_test_executable(app
  SOURCES
    bsp_command_test.cpp
    aliasing/spectrum_test.cpp
    antialias_test.cpp
    bench/plot_test.cpp
    bench/umbrella_report_test.cpp
    camera_files_cli_test.cpp
    cli_test.cpp
    draw/drawing_test.cpp
    gltf_cli_test.cpp
    number_checks_test.cpp
    render_wireframe_test.cpp
    survey_cli_test.cpp
    view_file_names_test.cpp
  DEPS sightline::app_commands)

sightline_test_executable(stress
  LABEL stress
  SOURCES
    stress/stress_runner_test.cpp
  DEPS sightline::app_commands)

# The survey run as separate processes (killed midway, under mpirun): needs the sightline binary.
# Labelled `process`, not `unit`: the sanitizer pass (-L unit) does not run mpirun.
sightline_test_executable(survey_process
  LABEL process
  SOURCES
    survey_process_test.cpp
  DEPS sightline::app_commands nlohmann_json::nlohmann_json)
add_dependencies(survey_process_tests sightline)
if(SIGHTLINE_MPI AND MPIEXEC_EXECUTABLE)
  set(SIGHTLINE_TEST_MPIEXEC ${MPIEXEC_EXECUTABLE})
else()
  set(SIGHTLINE_TEST_MPIEXEC "")
endif()
target_compile_definitions(survey_process_tests PRIVATE SIGHTLINE_BINARY="$<TARGET_FILE:sightline>"
                                                        SIGHTLINE_MPIEXEC="${SIGHTLINE_TEST_MPIEXEC}")

# The command run without its image I/O module.
sightline_test_executable(image_module_process
  LABEL process
  SOURCES
    image_module_process_test.cpp)
add_dependencies(image_module_process_tests sightline)
target_compile_definitions(image_module_process_tests PRIVATE SIGHTLINE_BINARY="$<TARGET_FILE:sightline>")
