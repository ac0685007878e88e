// sightline check SCENE [--camera CAM | --views N] [--methods zbuffer,...] [--report report.json]
//                 [--diff-dir DIR] [--raster fast|reference] [--bsp FILE.bsp]: every method against the
//                 Embree ray caster, per pixel; methods that blend translucent meshes also against the
//                 all-hits composite. With --frame FILE (or --frames DIR), frames made elsewhere
//                 instead of the methods (app/check_frames.hpp).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <fmt/format.h>
#include <memory>
#include <optional>
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <sightline/checker.hpp>
#include <sightline/renderer.hpp>

#include "app/bsp_cache.hpp"
#include "app/check_frames.hpp"
#include "app/check_report.hpp"
#include "app/commands.hpp"
#include "app/output_file.hpp"
#include "app/progress_bar.hpp"
#include "app/render_flags.hpp"
#include "app/scene_input.hpp"
#include "app/usage_error.hpp"
#include "app/view_file_names.hpp"
#include "check/check_views.hpp"
#include "check/diff_image.hpp"
#include "raster/image_io.hpp"

namespace sightline::app {
namespace {

struct CheckArgs {
  std::string scene, camera, camera_name, methods = "zbuffer", report, diff_dir;
  int views = 0;
  int threads = 0;
  std::optional<int> width, height;
  RenderOptions options;
  std::string bsp_file;
  double memory_mib = 0.0;
  FrameCheckArgs frames;
};

int run_check(const CheckArgs& args) {
  if (args.width.has_value() != args.height.has_value()) throw UsageError("--width and --height go together");
  if (args.views > 0 && !args.camera.empty()) throw UsageError("--camera and --views exclude each other");
  if (!args.camera_name.empty() && args.camera.empty()) throw UsageError("--camera-name needs --camera FILE");
  const std::vector<Method> methods = methods_to_check(args.methods, "--methods");
  const int threads = args.threads > 0 ? args.threads : tbb::info::default_concurrency();
  tbb::global_control thread_limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  CheckOptions options;
  options.render = args.options;
  options.render.memory_budget_bytes = memory_budget_bytes(args.memory_mib);
  apply_environment(options.render);
  options.keep_reference = !args.diff_dir.empty();

  Renderer renderer(load_input_scene(args.scene, options.render.memory_budget_bytes));
  const Scene& scene = renderer.scene();
  if (args.frames.given()) {
    if (args.views > 0) throw UsageError("--frame and --frames check the cameras of --camera, not --views");
    return run_frame_checks(renderer, choose_cameras(scene, args.camera, args.camera_name, args.width, args.height), args.frames,
                            {args.scene, args.report, args.diff_dir, options.render.subpixel_bits});
  }
  std::vector<std::pair<std::string, Camera>> cameras;
  if (args.views > 0) {
    const auto views = check::sphere_views(scene.bounds, args.views, args.width.value_or(640), args.height.value_or(480));
    for (std::size_t i = 0; i < views.size(); ++i) cameras.emplace_back(fmt::format("sphere{:02}", i), views[i]);
  } else {
    for (const ChosenCamera& chosen : choose_cameras(scene, args.camera, args.camera_name, args.width, args.height))
      cameras.emplace_back(chosen.name, chosen.camera);
  }

  // One BVH for all views (the checker's reference), and one tree for the BSP painter.
  BspBuildOptions build;
  build.memory_budget_bytes = options.render.memory_budget_bytes;
  BspCache cache(args.bsp_file, build);
  if (std::find(methods.begin(), methods.end(), Method::Bsp) != methods.end()) renderer.set_bsp(cache.tree_for(scene));
  const Checker checker(renderer);
  ProgressBar bar("checking views");
  const Progress progress = bar.callback();
  std::vector<ViewCheck> results;
  // The difference images: files directly inside --diff-dir, one per view and method.
  std::vector<std::string> view_names;
  for (const auto& [name, camera] : cameras) view_names.push_back(name);
  const std::vector<std::string> file_names = distinct_view_file_names(view_names);
  for (const auto& [name, camera] : cameras) {
    ViewCheck view = checker.check_view(name, camera, methods, options);
    for (MethodCheck& m : view.methods) {
      if (!args.diff_dir.empty())
        raster::write_rgba8_image(camera.width, camera.height, check::make_diff_image(view.reference, m.comparison.classes),
                                  std::filesystem::path(args.diff_dir) /
                                      fmt::format("{}_{}.png", file_names[results.size()], method_name(m.method)));
      m.comparison.classes = {};  // the report keeps counts and the listed pixels, not the image
    }
    view.reference = {};
    results.push_back(std::move(view));
    if (progress) progress(results.size(), cameras.size());
  }
  const int bits = options.render.subpixel_bits;
  if (!args.report.empty())
    write_text_file(args.report, check_report_json(args.scene, bits, Checker::snap_tolerance_px(bits), results).dump(2) + "\n");
  fmt::print("{}", check_summary(results));
  std::uint64_t errors = 0;
  for (const ViewCheck& v : results) errors += v.error_pixels();
  fmt::print("{}: {} error pixels in {} views\n", args.scene, errors, results.size());
  return errors == 0 ? 0 : 1;
}

}  // namespace

void add_check_command(CLI::App& root, CommandContext& context) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* cmd = root.add_subcommand(
      "check", "Compare renderers, or frames made elsewhere (--frame), with the Embree ray caster per pixel (exit 1 on error pixels)");
  cmd->add_option("scene", args->scene, "Scene JSON or mesh file")->required();
  cmd->add_option("--camera", args->camera,
                  "Camera file (Sightline camera JSON, a COLMAP model, transforms.json, Open3D JSON: every camera it holds "
                  "is a view) or scene camera name (default: first scene camera or auto)");
  cmd->add_option("--camera-name", args->camera_name, "Check only this camera of the --camera file");
  cmd->add_option("--views", args->views, "Check N deterministic views on a sphere around the scene")->check(CLI::Range(1, 10000));
  cmd->add_option("--methods", args->methods, "Comma-separated methods to check, or 'all'")->capture_default_str();
  cmd->add_option("--report", args->report, "Write the JSON report here");
  cmd->add_option("--diff-dir", args->diff_dir, "Write one PNG per view and method with disagreements coloured by class");
  cmd->add_option("--threads", args->threads, "Worker threads (default: all cores)")->check(CLI::Range(1, kMaxThreads));
  cmd->add_option("--width", args->width, "Image width")->check(CLI::Range(1, kMaxImageSide));
  cmd->add_option("--height", args->height, "Image height")->check(CLI::Range(1, kMaxImageSide));
  cmd->add_option("--subpixel-bits", args->options.subpixel_bits, "Rasterizer sub-pixel precision (1..16)")
      ->check(CLI::Range(1, kMaxSubpixelBits))
      ->capture_default_str();
  add_raster_flags(*cmd, args->options);
  cmd->add_option("--bsp", args->bsp_file, "BSP tree file for the bsp method (default: next to the scene)");
  add_memory_flag(*cmd, args->memory_mib);
  add_frame_check_flags(*cmd, args->frames);
  cmd->callback([cmd, args, &context] {
    reject_flags_without_effect(*cmd, args->frames);
    context.exit_status = run_check(*args);
  });
}

}  // namespace sightline::app
