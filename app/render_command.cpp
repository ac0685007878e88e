// sightline render SCENE [--camera CAM] [--method M] [--out PNG] [--aov EXR] [--repeat N]
//                  [--stats stats.json] [--threads N] [--width W --height H] [--subpixel-bits S] [--cull C]
//                  [--wireframe] [--raster fast|reference] [--bsp FILE.bsp]
//                  [--aa none|grid:N|jitter:N|random:N|halton:N|exact] [--filter box|tent|gaussian]
//                  [--filter-radius R] [--seed S]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <fmt/format.h>
#include <future>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <vector>

#include <sightline/error.hpp>
#include <sightline/renderer.hpp>

#include "app/antialias.hpp"
#include "app/bench/measure.hpp"
#include "app/bsp_cache.hpp"
#include "app/commands.hpp"
#include "app/heap_warm_up.hpp"
#include "app/number_checks.hpp"
#include "app/output_file.hpp"
#include "app/render_flags.hpp"
#include "app/scene_input.hpp"
#include "app/stats_json.hpp"
#include "app/usage_error.hpp"
#include "core/large_buffer.hpp"
#include "core/pixel_filter.hpp"
#include "core/reconstruction.hpp"
#include "raster/image_io.hpp"
#include "raster/wireframe.hpp"

namespace sightline::app {
namespace {

struct RenderArgs {
  std::string scene;
  std::string camera, camera_name;
  std::string method = "zbuffer";
  std::string out, aov, stats;
  std::string aov_channels = "R,G,B,Z,id";
  int repeat = 1;
  int threads = 0;
  std::optional<int> width, height;
  RenderOptions options;
  bool wireframe = false;
  std::string bsp_file;
  std::string aa = "none", filter = "box";
  std::optional<double> filter_radius;
  std::uint64_t seed = 1;
  double memory_mib = 0.0;
};

using bench::median;

// --aov-channels: a comma-separated list of R, G, B (together), Z and id.
raster::AovChannels parse_aov_channels(const std::string& list) {
  raster::AovChannels c{false, false, false};
  int rgb = 0;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t end = std::min(list.find(',', start), list.size());
    const std::string name = list.substr(start, end - start);
    if (name == "R" || name == "G" || name == "B")
      ++rgb;
    else if (name == "Z")
      c.depth = true;
    else if (name == "id")
      c.id = true;
    else
      throw UsageError("--aov-channels: unknown channel '" + name + "' (the channels are R, G, B, Z and id)");
    start = end + 1;
  }
  if (rgb != 0 && rgb != 3) throw UsageError("--aov-channels: R, G and B go together");
  c.color = rgb == 3;
  return c;
}

// The anti-aliasing the flags ask for (none when they ask for nothing). A value the flags cannot
// take is a usage error (exit 2), as CLI11's own range checks are.
AntiAliasing aa_of(const RenderArgs& args) {
  try {
    AntiAliasing aa = parse_aa_method(args.aa);
    aa.sampling.seed = args.seed;
    aa.filter = default_filter(parse_filter_kind(args.filter, "--filter"));
    if (args.filter_radius) aa.filter.radius = *args.filter_radius;
    validate_filter(aa.filter);
    return aa;
  } catch (const Error& e) {
    if (e.kind() != ErrorKind::InvalidArgument) throw;
    const std::string flag = flag_of_field(e.subject());
    throw UsageError((flag.empty() ? e.subject() : flag) + ": " + e.detail());
  }
}

void run_render(const RenderArgs& args) {
  if (args.width.has_value() != args.height.has_value()) throw UsageError("--width and --height go together");
  const Method method = method_from_name(args.method, "--method");
  const int threads = args.threads > 0 ? args.threads : tbb::info::default_concurrency();
  tbb::global_control thread_limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  RenderOptions options = args.options;
  options.memory_budget_bytes = memory_budget_bytes(args.memory_mib);
  apply_environment(options);
  const AntiAliasing aa = aa_of(args);
  const bool antialiased = is_antialiased(aa);
  const raster::AovChannels aov_channels = parse_aov_channels(args.aov_channels);
  // Colour is shaded only when an output shows it: --out, the AOV's R,G,B, the wireframe overlay
  // (ids and depth alone, or --stats alone, skip the resolve). Anti-aliasing makes colour only,
  // so it keeps it (--aa with --stats alone times it).
  if (args.out.empty() && (args.aov.empty() || !aov_channels.color) && !args.wireframe && !antialiased) options.color = false;
  // A depth format is the z-buffer's storage: refused where it would be silently ignored.
  if (options.depth_format != DepthFormat::InverseW && (method != Method::ZBuffer || antialiased))
    throw UsageError("--depth-format applies to the plain z-buffer (--method zbuffer, no --aa or --filter)");

  // The heap the loader and the first frame's set-up allocate from, grown once and faulted in by
  // the other core while this one reads the file (app/heap_warm_up.hpp; 1080p nefertiti's one-shot
  // render: 199 to 128 ms).
  const HeapSpan heap = grow_heap_for_loading(args.scene, options.memory_budget_bytes);
  // With the size known up front, the other core also faults in the frame's buffers while this
  // one reads the mesh: the first frame then writes into memory already touched (1080p nefertiti:
  // a first frame of 30 ms against 5 ms steady became 11 ms). Only for frames far inside the
  // memory budget: a larger one is refused by the renderer's ledger before anything is allocated.
  RenderResult result;
  std::future<void> warm;
  const std::size_t pixels = args.width && args.height ? static_cast<std::size_t>(*args.width) * static_cast<std::size_t>(*args.height) : 0;
  const std::uint64_t frame_bytes = pixels * (sizeof(float) + sizeof(std::uint32_t) + sizeof(glm::vec3));
  constexpr std::uint64_t kWarmFrameBytes = std::uint64_t{256} << 20;
  const std::uint64_t budget = options.memory_budget_bytes ? options.memory_budget_bytes : kWarmFrameBytes * 4;
  const bool warm_frame = pixels && !antialiased && frame_bytes <= kWarmFrameBytes && frame_bytes * 4 <= budget;
  if (warm_frame || heap.data)
    warm = std::async(std::launch::async, [&result, n = warm_frame ? pixels : 0, color = options.color, heap] {
      if (heap.data) prefault_pages_here(heap.data, heap.bytes);
      if (n == 0) return;
      resize_large(result.frame.depth, n);
      resize_large(result.frame.id, n);
      if (color) resize_large(result.frame.color, n);
    });
  Renderer renderer(load_input_scene(args.scene, options.memory_budget_bytes));
  if (warm.valid()) warm.get();
  const Scene& scene = renderer.scene();
  const ChosenCamera chosen = choose_camera(scene, args.camera, args.camera_name, args.width, args.height);
  // The BSP tree is loaded (or built) once, before the frames are timed.
  BspBuildOptions build;
  build.memory_budget_bytes = options.memory_budget_bytes;
  BspCache cache(args.bsp_file, build);
  if (method == Method::Bsp || aa.exact) renderer.set_bsp(cache.tree_for(scene));

  // Render --repeat times; frame_ms is the median of whole frames (file I/O excluded). With
  // anti-aliasing the colour comes from the AA method; depth and ids stay the method's pixel-centre
  // ones (rendered once, untimed).
  // The scene's own structures for the method (the z-buffer's clusters, the ray caster's BVH) are
  // built before the frames are timed too, as the tree is: prepare_ms in --stats.
  const double prepare_ms = bench::time_ms([&] { renderer.prepare(method); });
  std::vector<double> frame_ms;
  AntialiasResult aa_result;
  if (antialiased) renderer.render(chosen.camera, method, options, result);
  for (int r = 0; r < args.repeat; ++r) {
    frame_ms.push_back(bench::time_ms([&] {
      if (antialiased)
        aa_result = renderer.antialias(chosen.camera, aa, options);
      else
        renderer.render(chosen.camera, method, options, result);  // into the last frame's buffers
    }));
  }
  if (antialiased) write_linear_colors(aa_result.image, result.frame);
  // The overlay goes on the colour image after timing: it is a view of the frame, not rendering.
  raster::WireframeStats wireframe;
  if (args.wireframe) wireframe = raster::draw_wireframe(scene, chosen.camera, result.frame);
  const Frame& frame = result.frame;

  if (!args.out.empty()) raster::write_color_image(frame, args.out);
  if (!args.aov.empty()) raster::write_aov_exr(frame, args.aov, raster::AovColorFormat::Half, aov_channels);
  const double median_ms = median(frame_ms);
  const std::size_t covered = covered_pixels(frame);
  if (!args.stats.empty()) {
    nlohmann::json stats = render_stats_json(result.stats, options);
    if (method == Method::Bsp) {
      stats["tree"] = cache.report();
      const BspInfo info = renderer.bsp().info();
      stats["bsp"] = bsp_stats_json(info.stats, info.options);
      stats["stages_ms"]["tree"] = cache.report().value("ms", 0.0);
    }
    if (antialiased) stats["antialiasing"] = antialias_stats_json(aa_result.stats, aa);
    stats["frame_ms"] = median_ms;
    stats["frame_ms_runs"] = frame_ms;
    stats["prepare_ms"] = prepare_ms;
    stats["method"] = args.method;
    stats["camera"] = chosen.name;
    stats["width"] = frame.width;
    stats["height"] = frame.height;
    stats["threads"] = threads;
    stats["color"] = options.color;  // shaded: only when an output shows it
    stats["repeat"] = args.repeat;
    stats["pixels"]["covered"] = covered;
    if (args.wireframe)
      stats["wireframe"] = {{"triangles", wireframe.triangles},     {"edges", wireframe.edges},
                            {"near_clipped", wireframe.near_clipped}, {"behind_near", wireframe.behind_near},
                            {"off_screen", wireframe.off_screen},   {"pixels", wireframe.pixels}};
    stats["scene"] = {{"file", scene.source.string()}, {"triangles", scene.triangles.size()},
                      {"meshes", scene.meshes.size()}};
    write_text_file(args.stats, stats.dump(2) + "\n");
  }
  const std::string what = antialiased ? fmt::format("--aa {} --filter {} (radius {})", aa_method_name(aa),
                                                      filter_name(aa.filter.kind), aa.filter.radius)
                                        : args.method;
  fmt::print("{}: {}x{} with {} from camera '{}': {:.3f} ms per frame (median of {}), {} pixels covered\n",
             args.scene, frame.width, frame.height, what, chosen.name, median_ms, args.repeat, covered);
}

}  // namespace

void add_render_command(CLI::App& root, CommandContext& /*context*/) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = root.add_subcommand("render", "Render a scene from one camera");
  cmd->add_option("scene", args->scene, "Scene JSON, mesh file (.obj .off .ply .stl) or glTF scene (.gltf .glb)")->required();
  cmd->add_option("--camera", args->camera,
                  "Camera file (Sightline camera JSON, a COLMAP model folder or file, transforms.json, Open3D JSON) or "
                  "the name of a camera in the scene (default: the scene's first camera, else automatic framing)");
  cmd->add_option("--camera-name", args->camera_name,
                  "Which camera of a --camera file holding several (a COLMAP image name, a transforms.json file_path, "
                  "an Open3D trajectory index)");
  cmd->add_option("--method", args->method, "Renderer")->check(CLI::IsMember(method_names()))->capture_default_str();
  cmd->add_option("--out", args->out, "Colour image (PNG, or any extension OpenImageIO writes)");
  cmd->add_option("--aov", args->aov, "OpenEXR with R,G,B (half), Z (float32 linear depth) and id (uint32)");
  cmd->add_option("--aov-channels", args->aov_channels,
                  "The AOV's channels, comma-separated: R,G,B (together), Z, id; without R,G,B (and no --out) no colour "
                  "is shaded")
      ->capture_default_str();
  cmd->add_option("--repeat", args->repeat, "Render N times; frame_ms is the median")->check(CLI::Range(1, 100000));
  cmd->add_option("--stats", args->stats, "Write timings and counters as JSON");
  cmd->add_option("--threads", args->threads, "Worker threads (default: all cores)")->check(CLI::Range(1, kMaxThreads));
  cmd->add_option("--width", args->width, "Image width (overrides the camera)")->check(CLI::Range(1, kMaxImageSide));
  cmd->add_option("--height", args->height, "Image height (overrides the camera)")->check(CLI::Range(1, kMaxImageSide));
  add_render_flags(*cmd, args->options);
  cmd->add_flag("--wireframe", args->wireframe, "Overlay the visible triangle edges on the colour (depth and ids are unchanged)");
  cmd->add_option("--bsp", args->bsp_file,
                  "BSP tree file for --method bsp (default: the scene file with extension .bsp; built and written "
                  "when missing or out of date)");
  cmd->add_option("--aa", args->aa,
                  "Anti-aliasing: none, grid:N, jitter:N, random:N, halton:N (N samples per pixel; grid and jitter "
                  "take squares), or exact (exact area sampling on the BSP tree)")
      ->capture_default_str();
  cmd->add_option("--filter", args->filter, "Reconstruction / pre-filter: box (the pixel), tent (cone, radius 1), "
                                            "gaussian (radius 1.5, sigma = radius / 3)")
      ->capture_default_str();
  cmd->add_option("--filter-radius", args->filter_radius, "Support radius of the tent or Gaussian, in pixels");
  cmd->add_option("--seed", args->seed, "Seed of the jitter, random and halton patterns")
      ->check(whole_number(0, UINT64_MAX))
      ->capture_default_str();
  add_memory_flag(*cmd, args->memory_mib);
  cmd->callback([args] { run_render(*args); });
}

}  // namespace sightline::app
