# The `sightline` command: a thin main over the libraries. The visibility check and the commands
# are libraries so the tests can drive them in-process.
sightline_library(check
  SOURCES
    check/check_report.cpp
    check/check_views.cpp
    check/color_comparison.cpp
    check/diff_image.cpp
    check/frame_comparison.cpp
    check/pixel_classifier.cpp
  PUBLIC_DEPS sightline::raster sightline::raycast nlohmann_json::nlohmann_json
  PRIVATE_DEPS sightline::bsp fmt::fmt)

sightline_library(app_commands
  SOURCES
    aliasing/aliasing_scenes.cpp
    aliasing/spectrum.cpp
    aliasing_command.cpp
    antialias.cpp
    bench/aa_bench.cpp
    bench/bsp_knobs_bench.cpp
    bench/depth_format_bench.cpp
    bench/generated_scenes.cpp
    bench/machine_description.cpp
    bench/methods_bench.cpp
    bench/plot.cpp
    bench/subpixel_bench.cpp
    bench/umbrella_report.cpp
    bench_command.cpp
    bsp_cache.cpp
    bsp_command.cpp
    check_command.cpp
    cli.cpp
    draw/drawing_json.cpp
    draw/render_drawing.cpp
    draw_command.cpp
    info_command.cpp
    output_file.cpp
    progress_bar.cpp
    render_command.cpp
    render_methods.cpp
    scene_input.cpp
    stress/stress_cases.cpp
    stress/stress_runner.cpp
    stress_command.cpp
  PUBLIC_DEPS sightline::raster sightline::raycast sightline::bsp nlohmann_json::nlohmann_json
  PRIVATE_DEPS sightline::check CLI11::CLI11 fmt::fmt TBB::tbb PkgConfig::FFTW)

add_executable(sightline main.cpp)
target_link_libraries(sightline PRIVATE sightline::app_commands)
