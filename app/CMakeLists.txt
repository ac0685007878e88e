# The `sightline` command: flags into option structs, the environment, printing. The commands are a
# static library so the tests can drive them in-process.
add_library(sightline_app_commands STATIC
    aliasing/aliasing_scenes.cpp
    aliasing/spectrum.cpp
    aliasing_command.cpp
    antialias.cpp
    bench/aa_bench.cpp
    bench/bsp_knobs_bench.cpp
    bench/depth_format_bench.cpp
    bench/machine_description.cpp
    bench/methods_bench.cpp
    bench/plot.cpp
    bench/subpixel_bench.cpp
    bench/umbrella_report.cpp
    bench_command.cpp
    bsp_cache.cpp
    bsp_command.cpp
    check_command.cpp
    check_frames.cpp
    check_report.cpp
    cli.cpp
    draw/drawing_json.cpp
    draw/render_drawing.cpp
    draw_command.cpp
    heap_warm_up.cpp
    info_command.cpp
    number_checks.cpp
    output_file.cpp
    progress_bar.cpp
    render_command.cpp
    render_flags.cpp
    scene_input.cpp
    stats_json.cpp
    stress/stress_cases.cpp
    stress/stress_runner.cpp
    stress_command.cpp
    survey_command.cpp
    survey_mpi_launch.cpp
    survey_report.cpp
    view_file_names.cpp
    survey_setup.cpp
)
add_library(sightline::app_commands ALIAS sightline_app_commands)
target_link_libraries(sightline_app_commands
  PUBLIC sightline_internal sightline_build_settings nlohmann_json::nlohmann_json
  PRIVATE CLI11::CLI11 fmt::fmt TBB::tbb PkgConfig::FFTW)

# The survey's MPI transport: only this file uses MPI (its C API).
if(SIGHTLINE_MPI)
  target_sources(sightline_app_commands PRIVATE survey_mpi.cpp)
  target_link_libraries(sightline_app_commands PRIVATE MPI::MPI_CXX)
  target_compile_definitions(sightline_app_commands PRIVATE SIGHTLINE_HAVE_MPI=1)
else()
  target_compile_definitions(sightline_app_commands PRIVATE SIGHTLINE_HAVE_MPI=0)
endif()

add_executable(sightline main.cpp)
target_link_libraries(sightline PRIVATE sightline::app_commands)
set_target_properties(sightline PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
