// sightline check SCENE [--camera CAM | --views N] [--methods zbuffer,...] [--report report.json]
//                 [--diff-dir DIR] [--raster fast|reference] [--bsp FILE.bsp]: every method against the
//                 Embree ray caster, per pixel; methods that blend translucent meshes also against the
//                 all-hits composite.
#include <CLI/CLI.hpp>
#include <chrono>
#include <fmt/format.h>
#include <memory>
#include <optional>
#include <sstream>
#include <tbb/global_control.h>
#include <tbb/info.h>

#include "app/bsp_cache.hpp"
#include "core/clock.hpp"
#include "app/check_report.hpp"
#include "check/color_comparison.hpp"
#include "check/check_views.hpp"
#include "check/diff_image.hpp"
#include "check/frame_comparison.hpp"
#include "app/commands.hpp"
#include "app/output_file.hpp"
#include "app/render_methods.hpp"
#include "app/scene_input.hpp"
#include <sightline/error.hpp>
#include "app/usage_error.hpp"
#include "mesh/scene_loader.hpp"
#include "raster/image_io.hpp"
#include "bsp/render_painter.hpp"
#include "raycast/all_hits.hpp"
#include "raycast/ray_caster.hpp"

namespace sightline::app {
namespace {

struct CheckArgs {
  std::string scene, camera, methods = "zbuffer", report, diff_dir;
  int views = 0;
  int threads = 0;
  std::optional<int> width, height;
  RenderSettings settings;
  std::string bsp_file;
};

std::vector<std::string> split_methods(const std::string& list) {
  std::vector<std::string> methods;
  if (list == "all") {
    for (const std::string& m : method_names())
      if (m != "raycast") methods.push_back(m);
    return methods;
  }
  std::stringstream in(list);
  for (std::string m; std::getline(in, m, ',');) {
    if (m.empty()) continue;
    if (m == "raycast") throw UsageError("--methods: raycast is the reference every method is checked against");
    if (std::find(method_names().begin(), method_names().end(), m) == method_names().end())
      throw UsageError(fmt::format("--methods: unknown method '{}' (known: {})", m, fmt::join(method_names(), ", ")));
    methods.push_back(m);
  }
  if (methods.empty()) throw UsageError("--methods: give at least one method");
  return methods;
}


int run_check(const CheckArgs& args) {
  if (args.width.has_value() != args.height.has_value()) throw UsageError("--width and --height go together");
  if (args.views > 0 && !args.camera.empty()) throw UsageError("--camera and --views exclude each other");
  const std::vector<std::string> methods = split_methods(args.methods);
  const int threads = args.threads > 0 ? args.threads : tbb::info::default_concurrency();
  tbb::global_control thread_limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));

  const Scene scene = load_scene(args.scene);
  std::vector<std::pair<std::string, Camera>> cameras;
  if (args.views > 0) {
    const auto views = check::sphere_views(scene.bounds, args.views, args.width.value_or(640), args.height.value_or(480));
    for (std::size_t i = 0; i < views.size(); ++i) cameras.emplace_back(fmt::format("sphere{:02}", i), views[i]);
  } else {
    const ChosenCamera chosen = choose_camera(scene, args.camera, args.width, args.height);
    cameras.emplace_back(chosen.name, chosen.camera);
  }

  // The reference: one BVH for all views (and one tree for the BSP painter).
  const raycast::RayCaster caster(scene, args.settings.raycast);
  RenderSettings settings = args.settings;
  settings.bsp = std::make_shared<BspCache>(args.bsp_file);
  settings.record_layers = bsp::has_translucency(scene);
  std::unique_ptr<raycast::AllHitsCaster> all_hits;  // built on first use, for blending methods
  std::vector<check::ViewResult> results;
  for (const auto& [name, camera] : cameras) {
    check::ViewResult view{name, camera, 0.0, {}};
    auto start = std::chrono::steady_clock::now();
    const Frame reference = caster.render(camera);
    view.reference_ms = elapsed_ms(start);
    for (const std::string& method : methods) {
      start = std::chrono::steady_clock::now();
      const RenderOutcome outcome = render_with(method, scene, camera, settings);
      const double frame_ms = elapsed_ms(start);
      check::FrameComparison comparison = check::compare_frames(scene, camera, outcome.frame, reference,
                                                                args.settings.subpixel_bits, caster.local_origin());
      std::optional<check::ColorStats> color;
      if (outcome.composited && bsp::has_translucency(scene)) {
        if (!all_hits) all_hits = std::make_unique<raycast::AllHitsCaster>(scene);
        color = check::compare_colors(scene, camera, outcome.frame, outcome.layers, all_hits->render(camera), *all_hits,
                                      args.settings.subpixel_bits, caster.local_origin());
      }
      if (!args.diff_dir.empty())
        raster::write_rgba8_image(camera.width, camera.height, check::make_diff_image(reference, comparison.classes),
                                  std::filesystem::path(args.diff_dir) / fmt::format("{}_{}.png", name, method));
      view.methods.push_back({method, std::move(comparison), frame_ms, color});
    }
    results.push_back(std::move(view));
  }

  const ViewTransform first_view = make_view_transform(cameras.front().second);
  const double snap_px = check::PixelClassifier(scene, first_view, args.settings.subpixel_bits, caster.local_origin()).snap_tolerance_px();
  if (!args.report.empty())
    write_text_file(args.report, check::check_report_json(args.scene, args.settings.subpixel_bits, snap_px, results).dump(2) + "\n");
  fmt::print("{}", check::check_summary(results));
  std::uint64_t errors = 0;
  for (const auto& v : results)
    for (const auto& m : v.methods) errors += m.comparison.stats.all().error;
  fmt::print("{}: {} error pixels in {} views\n", args.scene, errors, results.size());
  return errors == 0 ? 0 : 1;
}

}  // namespace

void add_check_command(CLI::App& root, CommandContext& context) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* cmd = root.add_subcommand("check", "Compare renderers with the Embree ray caster per pixel (exit 1 on error pixels)");
  cmd->add_option("scene", args->scene, "Scene JSON or mesh file")->required();
  cmd->add_option("--camera", args->camera, "Camera JSON file or scene camera name (default: first scene camera or auto)");
  cmd->add_option("--views", args->views, "Check N deterministic views on a sphere around the scene")->check(CLI::Range(1, 10000));
  cmd->add_option("--methods", args->methods, "Comma-separated methods to check, or 'all'")->capture_default_str();
  cmd->add_option("--report", args->report, "Write the JSON report here");
  cmd->add_option("--diff-dir", args->diff_dir, "Write one PNG per view and method with disagreements coloured by class");
  cmd->add_option("--threads", args->threads, "Worker threads (default: all cores)")->check(CLI::Range(1, 4096));
  cmd->add_option("--width", args->width, "Image width")->check(CLI::Range(1, kMaxImageSide));
  cmd->add_option("--height", args->height, "Image height")->check(CLI::Range(1, kMaxImageSide));
  cmd->add_option("--subpixel-bits", args->settings.subpixel_bits, "Rasterizer sub-pixel precision (1..16)")
      ->check(CLI::Range(1, raster::kMaxSubpixelBits))
      ->capture_default_str();
  add_raster_option(*cmd, args->settings);
  cmd->add_option("--bsp", args->bsp_file, "BSP tree file for the bsp method (default: next to the scene)");
  cmd->callback([args, &context] { context.exit_status = run_check(*args); });
}

}  // namespace sightline::app
