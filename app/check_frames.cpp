#include "app/check_frames.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <map>
#include <nlohmann/json.hpp>

#include <sightline/checker.hpp>
#include <sightline/error.hpp>

#include "app/number_checks.hpp"
#include "app/output_file.hpp"
#include "app/usage_error.hpp"
#include "app/view_file_names.hpp"
#include "check/diff_image.hpp"
#include "raster/image_io.hpp"

namespace sightline::app {
namespace {

namespace fs = std::filesystem;

// The frame of a camera in --frames DIR: the file named after the camera with a frame extension,
// the first that exists in this order, by its whole name first (a COLMAP image "left/0001.jpg":
// DIR/left/0001.exr, ...), then by its base name (DIR/0001.exr, ...).
fs::path frame_in_dir(const fs::path& dir, const std::string& camera_name) {
  const fs::path name(camera_name);
  std::vector<std::string> stems;
  if (name.is_relative() && name.has_parent_path()) stems.push_back((name.parent_path() / name.stem()).string());
  stems.push_back(name.stem().string());
  for (const std::string& stem : stems)
    for (const char* ext : {".exr", ".pfm", ".npy", ".png", ".tif", ".tiff"}) {
      const fs::path candidate = dir / (stem + ext);
      if (fs::exists(candidate)) return candidate;
    }
  throw Error(ErrorKind::FileIo, dir.string(),
              fmt::format("no frame for camera '{}' (looked for {}.exr, .pfm, .npy, .png, .tif, .tiff)", camera_name,
                          fmt::join(stems, " and ")));
}

// The convention of one frame file: integer-valued depth needs its scale (z, distance) or its
// bits (window, reversed; the stored integers are then normalized to [0, 1]).
FrameConvention convention_for(const FrameCheckArgs& args, int subpixel_bits, ExternalFrame& frame, bool integer,
                               const fs::path& path) {
  FrameConvention c;
  c.depth_kind = *depth_kind_from_name(args.depth_kind);
  c.near = args.near;
  c.far = args.far;
  c.no_hit_depth = args.no_hit_depth;
  c.ids = *frame_ids_from_name(args.ids);
  c.id_offset = args.id_offset;
  if (args.no_hit_id) c.no_hit_id = *args.no_hit_id;
  c.subpixel_bits = subpixel_bits;
  c.edge_tolerance_px = args.edge_px;
  if (args.depth_bits) c.depth_bits = *args.depth_bits;
  if (args.depth_scale) c.depth_scale = *args.depth_scale;
  if (!integer || frame.depth.empty()) return c;
  const bool window = c.depth_kind == DepthKind::Window || c.depth_kind == DepthKind::Reversed;
  if (window) {
    if (!args.depth_bits)
      throw Error(ErrorKind::InvalidArgument, path.string(),
                  "integer window depth needs --depth-bits (16, 24 or 32: the stored integers are divided by 2^bits - 1)");
    const double full = std::ldexp(1.0, *args.depth_bits) - 1.0;
    for (double& d : frame.depth)
      if (!(args.no_hit_depth && d == *args.no_hit_depth)) d /= full;
    if (c.no_hit_depth) c.no_hit_depth = *c.no_hit_depth / full;
  } else {
    if (!args.depth_scale)
      throw Error(ErrorKind::InvalidArgument, path.string(),
                  "integer depth needs --depth-scale (scene units per stored unit: 0.001 for millimetres in metres)");
    if (!args.depth_bits) c.depth_bits = 16;  // any bits > 0: the quantum is one stored unit
  }
  return c;
}

nlohmann::json counts_json(const FrameCheck& check) {
  nlohmann::json counts = nlohmann::json::object();
  for (std::size_t c = 0; c < kPixelClassCount; ++c) counts[pixel_class_name(static_cast<PixelClass>(c))] = check.counts[c];
  return counts;
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json id_or_null(std::uint32_t id) { return id == kNoHit ? nlohmann::json(nullptr) : nlohmann::json(id); }

nlohmann::json frame_json(const std::string& view, const fs::path& path, const FrameCheck& check) {
  nlohmann::json listed = nlohmann::json::array();
  for (const FramePixel& p : check.listed)
    listed.push_back({{"x", p.x},
                      {"y", p.y},
                      {"class", pixel_class_name(p.cls)},
                      {"frame_id", id_or_null(p.frame_id)},
                      {"reference_id", id_or_null(p.reference_id)},
                      {"frame_depth", number_or_null(p.frame_depth)},
                      {"reference_depth", number_or_null(p.reference_depth)},
                      {"depth_tolerance", p.depth_tolerance},
                      {"edge_distance_px", number_or_null(p.edge_distance_px)},
                      {"reason", p.reason}});
  return {{"view", view},       {"frame", path.string()}, {"width", check.width},       {"height", check.height},
          {"counts", counts_json(check)}, {"wrong_pixels", check.wrong_pixels()}, {"listed", listed},
          {"diagnosis", check.diagnosis},
          {"reference", {{"decided", check.reference.decided}, {"corrected", check.reference.corrected}}}};
}

std::string summary_line(const fs::path& path, const FrameCheck& c) {
  return fmt::format("{}: {}x{}: agree {}, edge {}, depth_tie {}, depth {}, coverage {}, error {} (reference: {} pixels "
                     "decided exactly, {} corrected)\n",
                     path.string(), c.width, c.height, c.count(PixelClass::Agree), c.count(PixelClass::Edge),
                     c.count(PixelClass::DepthTie), c.count(PixelClass::Depth), c.count(PixelClass::Coverage),
                     c.count(PixelClass::Error), c.reference.decided, c.reference.corrected);
}

std::string listed_lines(const FrameCheck& c, std::size_t most) {
  std::string out;
  for (std::size_t i = 0; i < c.listed.size() && i < most; ++i) {
    const FramePixel& p = c.listed[i];
    out += fmt::format("  ({}, {}) {}: {}\n", p.x, p.y, pixel_class_name(p.cls), p.reason);
  }
  if (!c.diagnosis.empty()) out += "  " + c.diagnosis + "\n";
  return out;
}

}  // namespace

void add_frame_check_flags(CLI::App& command, FrameCheckArgs& args) {
  command.add_option("--frame", args.frame,
                     "A frame made elsewhere to check instead of the methods: .exr (Z and/or id channels, as render --aov "
                     "writes) or a depth map (.pfm, .npy, 16-bit or float .png/.tif)");
  command.add_option("--frames", args.frames_dir,
                     "A folder with one frame per camera of --camera, named after the camera (its stem)");
  command.add_option("--depth-kind", args.depth_kind, "What the frame's depth is: z, distance, window or reversed")
      ->check(CLI::IsMember({"z", "distance", "window", "reversed"}))
      ->capture_default_str();
  command.add_option("--depth-scale", args.depth_scale, "Scene units per stored depth unit (0.001: millimetres)")
      ->check(finite_above(0.0));
  command.add_option("--near", args.near, "Window or reversed depth: the near plane it was made with");
  command.add_option("--far", args.far, "Window or reversed depth: the far plane it was made with");
  command.add_option("--depth-bits", args.depth_bits, "Stored depth resolution in bits (8..32): fixed-point window depth, or integer images (default: float)")
      ->check(CLI::Range(8, 32));
  command.add_option("--no-hit-depth", args.no_hit_depth, "A stored depth meaning no hit, besides inf, 0 (and 1 for window)");
  command.add_option("--ids", args.ids,
                     "What the frame's ids count: triangle (the scene's primitive ids) or face (the mesh files' faces, "
                     "before polygons are split into triangles)")
      ->check(CLI::IsMember({"triangle", "face"}))
      ->capture_default_str();
  command.add_option("--id-offset", args.id_offset, "The frame's id of triangle (or face) 0 (1 for renderers counting from 1)")
      ->capture_default_str();
  command.add_option("--no-hit-id", args.no_hit_id, "The frame's id for no hit (default 4294967295)");
  command.add_option("--edge-px", args.edge_px, "Edge tolerance in pixels, in place of --subpixel-bits' snapping")
      ->check(finite_above(0.0));
}

void reject_flags_without_effect(const CLI::App& command, const FrameCheckArgs& args) {
  const auto given = [&](const char* flag) { return command.get_option(flag)->count() > 0; };
  if (!args.given()) {
    for (const char* flag : {"--depth-kind", "--depth-scale", "--near", "--far", "--depth-bits", "--no-hit-depth", "--ids",
                             "--id-offset", "--no-hit-id", "--edge-px"})
      if (given(flag)) throw UsageError(fmt::format("{} describes a frame made elsewhere: it goes with --frame or --frames", flag));
    return;
  }
  for (const char* flag : {"--methods", "--bsp", "--raster", "--depth-format"})
    if (given(flag))
      throw UsageError(fmt::format("{} is for checking Sightline's own methods; --frame and --frames check the frame instead", flag));
  const bool window = args.depth_kind == "window" || args.depth_kind == "reversed";
  for (const char* flag : {"--near", "--far"})
    if (given(flag) && !window)
      throw UsageError(fmt::format("{} goes with --depth-kind window or reversed ({} depth needs no clip planes)", flag, args.depth_kind));
}

int run_frame_checks(const Renderer& renderer, const std::vector<ChosenCamera>& cameras, const FrameCheckArgs& args,
                     const FrameCheckOutputs& outputs) {
  if (!args.frame.empty() && !args.frames_dir.empty()) throw UsageError("--frame and --frames exclude each other");
  if (std::error_code ignored; !args.frames_dir.empty() && !fs::is_directory(args.frames_dir, ignored))
    throw Error(ErrorKind::FileIo, args.frames_dir,
                "is not a folder: --frames takes a folder holding one frame per camera, named after the camera");
  if (!args.frame.empty() && cameras.size() != 1)
    throw UsageError(fmt::format("--frame checks one camera, the camera file holds {}: use --frames DIR or --camera-name",
                                 cameras.size()));
  // Every camera's frame found first: two cameras finding one file would check one against the
  // other's view.
  std::vector<fs::path> paths;
  std::vector<std::string> relative;  // as the difference images are named
  std::map<std::string, std::size_t> camera_of_frame;  // a model may hold thousands of cameras
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    paths.push_back(args.frame.empty() ? frame_in_dir(args.frames_dir, cameras[i].name) : fs::path(args.frame));
    relative.push_back(args.frame.empty() ? paths.back().lexically_relative(args.frames_dir).string() : paths.back().string());
    if (const auto [at, fresh] = camera_of_frame.emplace(paths.back().string(), i); !fresh)
      throw Error(ErrorKind::InvalidArgument, paths.back().string(),
                  fmt::format("cameras '{}' and '{}' both find this frame: put each camera's frame at its whole name "
                              "inside {} (its folders included)",
                              cameras[at->second].name, cameras[i].name, args.frames_dir));
  }
  const std::vector<std::string> diff_names = distinct_view_file_names(relative);
  const Checker checker(renderer);
  nlohmann::json frames = nlohmann::json::array();
  std::uint64_t wrong = 0;
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    const ChosenCamera& chosen = cameras[i];
    const fs::path& path = paths[i];
    bool integer = false;
    ExternalFrame frame = read_frame_file(path, &integer);
    const FrameConvention convention = convention_for(args, outputs.subpixel_bits, frame, integer, path);
    Frame reference;
    const FrameCheck check = checker.check_frame(chosen.camera, frame, convention, path.string(), 32,
                                                 outputs.diff_dir.empty() ? nullptr : &reference);
    if (!outputs.diff_dir.empty())
      raster::write_rgba8_image(check.width, check.height, check::make_diff_image(reference, check.classes),
                                fs::path(outputs.diff_dir) / (diff_names[i] + "_diff.png"));
    fmt::print("{}{}", summary_line(path, check), listed_lines(check, 5));
    frames.push_back(frame_json(chosen.name, path, check));
    wrong += check.wrong_pixels();
  }
  if (!outputs.report.empty()) {
    const nlohmann::json report = {{"scene", outputs.scene},
                                   {"depth_kind", args.depth_kind},
                                   {"subpixel_bits", outputs.subpixel_bits},
                                   {"edge_px", args.edge_px},
                                   {"frames", frames}};
    write_text_file(outputs.report, report.dump(2) + "\n");
  }
  fmt::print("{}: {} wrong pixels (depth, coverage, error) in {} frames\n", outputs.scene, wrong, cameras.size());
  return wrong == 0 ? 0 : 1;
}

}  // namespace sightline::app
