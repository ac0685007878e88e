// COLMAP sparse models as COLMAP stores them (cameras and images, text or binary), before they
// become Sightline cameras. The layouts are COLMAP's src/colmap/scene/reconstruction_io_text.cc and
// reconstruction_io_binary.cc; the models are src/colmap/sensor/models.h. Private to mesh/.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <sightline/camera.hpp>

namespace sightline::camera_files {

// One COLMAP camera model: its id (cameras.bin), name (cameras.txt) and parameter count.
struct ColmapModelInfo {
  int id;
  const char* name;
  std::size_t param_count;
  // A pinhole once its extra parameters are zero, with the parameters f, cx, cy (one_focal) or
  // fx, fy, cx, cy first. Fisheye models are not: they map angle to radius even when undistorted.
  bool pinhole;
  bool one_focal;
  std::array<const char*, 8> extra_names;  // the distortion parameters after the principal point
};

// The model with this id or name; nullptr when COLMAP has none this reader knows.
const ColmapModelInfo* colmap_model_by_id(std::int64_t id);
const ColmapModelInfo* colmap_model_by_name(std::string_view name);

struct ColmapCamera {
  std::uint32_t id = 0;
  const ColmapModelInfo* model = nullptr;
  std::uint64_t width = 0, height = 0;
  std::vector<double> params;  // model->param_count of them
};

struct ColmapImage {
  std::uint32_t id = 0;
  std::array<double, 4> q{};  // cam_from_world rotation, Hamilton (w, x, y, z), as stored
  std::array<double, 3> t{};  // cam_from_world translation
  std::uint32_t camera_id = 0;
  std::string name;
};

// The camera's K in COLMAP's convention (PixelCenters::Half). Throws Error(FileFormat, subject,
// "camera model <NAME> (camera <id>) ...") for a model that is not a pinhole and for a non-zero
// distortion parameter.
Pinhole colmap_pinhole(const ColmapCamera& camera, const std::string& subject);

// Parse one file's bytes; `subject` (the file's path) names it in errors. Throw Error(FileFormat,
// subject, ...) naming the line (text) or the record and byte offset (binary).
std::vector<ColmapCamera> parse_colmap_cameras_text(std::string_view text, const std::string& subject);
std::vector<ColmapImage> parse_colmap_images_text(std::string_view text, const std::string& subject);
std::vector<ColmapCamera> parse_colmap_cameras_binary(std::string_view bytes, const std::string& subject);
std::vector<ColmapImage> parse_colmap_images_binary(std::string_view bytes, const std::string& subject);

}  // namespace sightline::camera_files
