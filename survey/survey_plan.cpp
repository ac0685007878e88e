#include "survey/survey_plan.hpp"

#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include <sightline/error.hpp>

#include "mesh/camera_json.hpp"
#include "mesh/scene_hash.hpp"
#include "survey/json_message.hpp"
#include <sightline/camera_files.hpp>

namespace sightline::survey {
namespace {

using Json = nlohmann::ordered_json;

const char* source_name(ViewSource s) {
  switch (s) {
    case ViewSource::Sphere: return "sphere";
    case ViewSource::Cameras: return "cameras";
    case ViewSource::Cells: return "cells";
  }
  return "?";
}

const char* cull_name(CullMode c) { return c == CullMode::Auto ? "auto" : c == CullMode::On ? "on" : "off"; }

std::string hex64(std::uint64_t v) { return fmt::format("{:016x}", v); }

std::uint64_t parse_hex64(const Json& j, const std::string& subject, const char* field) {
  const std::string s = j.get<std::string>();
  std::size_t used = 0;
  std::uint64_t v = 0;
  try {
    v = std::stoull(s, &used, 16);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || s.empty())
    throw Error(ErrorKind::FileFormat, subject, fmt::format("{}: '{}' is not a hexadecimal digest", field, s));
  return v;
}

Json bounds_json(const Bounds& b) { return Json::array({b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z}); }

Bounds bounds_from(const Json& j) {
  Bounds b;
  b.min = {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
  b.max = {j.at(3).get<double>(), j.at(4).get<double>(), j.at(5).get<double>()};
  return b;
}

}  // namespace

std::uint64_t cell_count(const SurveyPlan& plan) {
  return std::uint64_t{plan.cells[0]} * plan.cells[1] * plan.cells[2];
}

std::uint64_t view_count(const SurveyPlan& plan) {
  switch (plan.source) {
    case ViewSource::Sphere: return plan.sphere_views;
    case ViewSource::Cameras: return plan.camera_lines.size();
    case ViewSource::Cells: return cell_count(plan) * (plan.samples_per_cell + plan.test_points) * kCubeFaces;
  }
  return 0;
}

namespace {

// A camera model rather than JSON Lines: a folder, COLMAP's files, or a JSON document.
bool is_camera_model(const std::filesystem::path& path) {
  const std::string name = path.filename().string();
  return std::filesystem::is_directory(path) || name == "cameras.txt" || name == "images.txt" || name == "cameras.bin" ||
         name == "images.bin" || path.extension() == ".json";
}

std::vector<CameraLine> model_camera_lines(const std::filesystem::path& path, std::uint64_t* content_hash) {
  std::vector<CameraLine> lines;
  ContentHasher hasher;
  std::uint32_t number = 0;
  for (const NamedCamera& camera : read_camera_file(path)) {
    lines.push_back({++number, camera_spec_to_json(camera.spec), camera.name});
    hasher.add_bytes(camera.name.data(), camera.name.size() + 1);
    hasher.add_bytes(lines.back().text.data(), lines.back().text.size() + 1);
  }
  if (content_hash) *content_hash = hasher.digest();
  return lines;
}

}  // namespace

std::vector<CameraLine> read_camera_lines(const std::filesystem::path& path, std::uint64_t* content_hash) {
  if (is_camera_model(path)) return model_camera_lines(path, content_hash);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorKind::FileIo, path.string(), "cannot open the camera file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw Error(ErrorKind::FileIo, path.string(), "cannot read the camera file");
  const std::string text = buffer.str();
  if (content_hash) {
    ContentHasher hasher;
    hasher.add_bytes(text.data(), text.size());
    *content_hash = hasher.digest();
  }
  std::vector<CameraLine> lines;
  std::uint32_t number = 0;
  for (std::size_t at = 0; at < text.size();) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    ++number;
    std::string line = text.substr(at, end - at);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") != std::string::npos) lines.push_back({number, std::move(line), {}});
    at = end + 1;
  }
  if (lines.empty()) throw Error(ErrorKind::FileFormat, path.string(), "no camera lines (one camera JSON per line)");
  return lines;
}

void bind_plan_to_scene(SurveyPlan& plan, const Scene& scene, std::uint64_t bsp_digest) {
  plan.scene_hash = scene_content_hash(scene);
  plan.triangles = scene.triangles.size();
  plan.scene_bounds = scene.bounds;
  if (plan.source == ViewSource::Cells && plan.region.empty()) plan.region = scene.bounds;
  plan.bsp_hash = bsp_digest;
}

void validate_plan(const SurveyPlan& plan) {
  if (plan.methods.empty()) throw Error(ErrorKind::InvalidArgument, "survey", "methods: give at least one method");
  if (plan.width < 1 || plan.height < 1 || plan.width > kMaxImageSide || plan.height > kMaxImageSide)
    throw Error(ErrorKind::InvalidArgument, "survey",
                fmt::format("image size: {}x{} is outside 1..{}", plan.width, plan.height, kMaxImageSide));
  if (plan.source == ViewSource::Cells) {
    if (cell_count(plan) == 0) throw Error(ErrorKind::InvalidArgument, "survey", "cells: every count must be at least 1");
    if (plan.samples_per_cell == 0) throw Error(ErrorKind::InvalidArgument, "survey", "samples_per_cell: must be at least 1");
    const Bounds& r = plan.region;
    if (r.empty() || !(r.min.x < r.max.x && r.min.y < r.max.y && r.min.z < r.max.z))
      throw Error(ErrorKind::InvalidArgument, "survey", "region: needs xmin < xmax, ymin < ymax and zmin < zmax");
    // As a scene's coordinates: past that, the cube views' eyes and clip planes lose their meaning.
    for (const glm::dvec3& corner : {r.min, r.max})
      for (int k = 0; k < 3; ++k)
        if (!(std::abs(corner[k]) <= 1e100))
          throw Error(ErrorKind::InvalidArgument, "survey",
                      fmt::format("region: coordinates must be within +-1e100 (as a scene's), got {}", corner[k]));
    if (plan.width != plan.height)
      throw Error(ErrorKind::InvalidArgument, "survey",
                  fmt::format("image size: cube faces are square, got {}x{}", plan.width, plan.height));
  }
  // In floating point: cells and samples are each up to a million, and their product overflows.
  const double views = plan.source == ViewSource::Cells
                           ? static_cast<double>(cell_count(plan)) *
                                 (static_cast<double>(plan.samples_per_cell) + static_cast<double>(plan.test_points)) * kCubeFaces
                           : static_cast<double>(view_count(plan));
  if (views > static_cast<double>(kMaxSurveyViews))
    throw Error(ErrorKind::InvalidArgument, "survey",
                fmt::format("{:.4g} views: more than the {} one survey runs; split it into several (by region or camera file)",
                            views, kMaxSurveyViews));
  if (view_count(plan) == 0) throw Error(ErrorKind::InvalidArgument, "survey", "no views to survey");
}

Json plan_to_json(const SurveyPlan& plan, bool with_lines) {
  Json j;
  j["source"] = source_name(plan.source);
  switch (plan.source) {
    case ViewSource::Sphere: j["sphere_views"] = plan.sphere_views; break;
    case ViewSource::Cameras: {
      j["cameras_file"] = plan.cameras_file;
      j["cameras_hash"] = hex64(plan.cameras_hash);
      j["camera_lines"] = plan.camera_lines.size();
      if (with_lines) {
        Json lines = Json::array();
        for (const CameraLine& l : plan.camera_lines)
          lines.push_back(l.name.empty() ? Json::array({l.line, l.text}) : Json::array({l.line, l.text, l.name}));
        j["lines"] = std::move(lines);
      }
      break;
    }
    case ViewSource::Cells:
      j["cells"] = plan.cells;
      j["region"] = bounds_json(plan.region);
      j["samples_per_cell"] = plan.samples_per_cell;
      j["test_points"] = plan.test_points;
      j["seed"] = plan.seed;
      break;
  }
  j["width"] = plan.width;
  j["height"] = plan.height;
  j["size_given"] = plan.size_given;
  Json methods = Json::array();
  for (const Method m : plan.methods) methods.push_back(std::string(method_name(m)));
  j["methods"] = std::move(methods);
  j["check"] = plan.check;
  if (plan.exact) j["exact"] = true;
  j["subpixel_bits"] = plan.render.subpixel_bits;
  j["cull"] = cull_name(plan.render.cull);
  j["raster"] = plan.render.experimental.raster == RasterPath::Fast ? "fast" : "reference";
  j["scene_hash"] = hex64(plan.scene_hash);
  j["triangles"] = plan.triangles;
  j["scene_bounds"] = bounds_json(plan.scene_bounds);
  j["bsp_hash"] = hex64(plan.bsp_hash);
  return j;
}

SurveyPlan plan_from_json(const Json& j, const std::string& subject) {
  SurveyPlan p;
  try {
    const std::string source = j.at("source").get<std::string>();
    if (source == "sphere") {
      p.source = ViewSource::Sphere;
      p.sphere_views = j.at("sphere_views").get<std::uint64_t>();
    } else if (source == "cameras") {
      p.source = ViewSource::Cameras;
      p.cameras_file = j.at("cameras_file").get<std::string>();
      p.cameras_hash = parse_hex64(j.at("cameras_hash"), subject, "cameras_hash");
      if (j.contains("lines"))
        for (const Json& l : j.at("lines"))
          p.camera_lines.push_back({l.at(0).get<std::uint32_t>(), l.at(1).get<std::string>(),
                                    l.size() > 2 ? l.at(2).get<std::string>() : std::string()});
      else
        p.camera_lines.resize(j.at("camera_lines").get<std::size_t>());  // counted, not kept
    } else if (source == "cells") {
      p.source = ViewSource::Cells;
      p.cells = j.at("cells").get<std::array<std::uint32_t, 3>>();
      p.region = bounds_from(j.at("region"));
      p.samples_per_cell = j.at("samples_per_cell").get<std::uint32_t>();
      p.test_points = j.at("test_points").get<std::uint32_t>();
      p.seed = j.at("seed").get<std::uint64_t>();
    } else {
      throw Error(ErrorKind::FileFormat, subject, fmt::format("source: unknown view source '{}'", source));
    }
    p.width = j.at("width").get<int>();
    p.height = j.at("height").get<int>();
    p.size_given = j.at("size_given").get<bool>();
    p.methods.clear();
    for (const Json& m : j.at("methods")) {
      const auto method = parse_method(m.get<std::string>());
      if (!method) throw Error(ErrorKind::FileFormat, subject, fmt::format("methods: unknown method '{}'", m.get<std::string>()));
      p.methods.push_back(*method);
    }
    p.check = j.at("check").get<bool>();
    p.exact = j.contains("exact") && j.at("exact").get<bool>();
    p.render.subpixel_bits = j.at("subpixel_bits").get<int>();
    const std::string cull = j.at("cull").get<std::string>();
    p.render.cull = cull == "on" ? CullMode::On : cull == "off" ? CullMode::Off : CullMode::Auto;
    p.render.experimental.raster = j.at("raster").get<std::string>() == "reference" ? RasterPath::Reference : RasterPath::Fast;
    p.scene_hash = parse_hex64(j.at("scene_hash"), subject, "scene_hash");
    p.triangles = j.at("triangles").get<std::uint64_t>();
    p.scene_bounds = bounds_from(j.at("scene_bounds"));
    p.bsp_hash = parse_hex64(j.at("bsp_hash"), subject, "bsp_hash");
  } catch (const nlohmann::json::exception& e) {
    throw Error(ErrorKind::FileFormat, subject, "not a survey plan: " + without_json_tag(e));
  }
  return p;
}

std::string plan_difference(const SurveyPlan& before, const SurveyPlan& now) {
  // Exact or not first: it changes the BSP tree's digest too, and is the difference to name.
  if (before.exact != now.exact) return fmt::format("exact: {} before, {} now", before.exact, now.exact);
  const Json a = plan_to_json(before, false), b = plan_to_json(now, false);
  // Keys in the order plan_to_json writes them: the first difference is the most telling one.
  for (const auto& [key, value] : b.items()) {
    if (!a.contains(key)) return fmt::format("{}: absent before, {} now", key, value.dump());
    if (a.at(key) != value) return fmt::format("{}: {} before, {} now", key, a.at(key).dump(), value.dump());
  }
  for (const auto& [key, value] : a.items())
    if (!b.contains(key)) return fmt::format("{}: {} before, absent now", key, value.dump());
  return "";
}

}  // namespace sightline::survey
