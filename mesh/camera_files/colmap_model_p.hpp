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
#include "mesh/camera_files/camera_files_p.hpp"

namespace sightline::camera_files {

// How a COLMAP model's parameters after the principal point become a Distortion.
enum class ColmapLens : unsigned char {
  OpenCv,          // OpenCV's model: each parameter is the Distortion coefficient `extra_fields` names
  Fisheye,         // OpenCV's fisheye (Kannala-Brandt), likewise; a fisheye even with zero coefficients
  PinholeAtZero,   // FOV: a pinhole when its parameter is zero, refused otherwise
  Unsupported,     // no Distortion model matches it: refused
};

// One COLMAP camera model: its id (cameras.bin), name (cameras.txt) and parameter count, with the
// parameters f, cx, cy (one_focal) or fx, fy, cx, cy first.
struct ColmapModelInfo {
  int id;
  const char* name;
  std::size_t param_count;
  bool one_focal;
  ColmapLens lens;
  std::array<const char*, 8> extra_names;            // COLMAP's names of the parameters after the principal point
  std::array<double Distortion::*, 8> extra_fields;  // the coefficient each one is (OpenCv, Fisheye)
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

// A COLMAP camera as Sightline's intrinsics: K in COLMAP's convention (PixelCenters::Half) and the
// lens distortion (nullopt for a pinhole: an OpenCV-type model whose coefficients are all zero).
struct ColmapIntrinsics {
  Pinhole k;
  std::optional<FileLens> lens;  // named "camera model OPENCV (camera 1), k1 = -2, k2 = 0, p1 = 0, p2 = 0"
};

// Throws Error(FileFormat, subject, "camera model <NAME> (camera <id>) ...: not supported") for a
// model no Distortion matches (FOV with omega != 0 and the fisheyes other than OPENCV_FISHEYE).
// Whether the distortion folds the image is validate_camera's to say (calibrated_camera).
ColmapIntrinsics colmap_intrinsics(const ColmapCamera& camera, const std::string& subject);

// Parse one file's bytes; `subject` (the file's path) names it in errors. Throw Error(FileFormat,
// subject, ...) naming the line (text) or the record and byte offset (binary).
std::vector<ColmapCamera> parse_colmap_cameras_text(std::string_view text, const std::string& subject);
std::vector<ColmapImage> parse_colmap_images_text(std::string_view text, const std::string& subject);
std::vector<ColmapCamera> parse_colmap_cameras_binary(std::string_view bytes, const std::string& subject);
std::vector<ColmapImage> parse_colmap_images_binary(std::string_view bytes, const std::string& subject);

}  // namespace sightline::camera_files
