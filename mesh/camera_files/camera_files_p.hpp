// The camera file readers behind read_camera_file (include/sightline/camera_files.hpp), one per
// format, and the one place a calibrated camera is made and checked. Private to mesh/.
#pragma once

#include <filesystem>
#include <glm/mat4x4.hpp>
#include <optional>
#include <string>
#include <vector>

#include <sightline/camera.hpp>
#include <sightline/scene.hpp>
#include "mesh/json_read_p.hpp"

namespace sightline::camera_files {

// Placeholder clip planes: resolve_camera / scene_camera replace them (has_clip = false).
inline constexpr double kPlaceholderNear = 0.01;
inline constexpr double kPlaceholderFar = 100.0;

// A lens distortion as a file states it, with the words that name it in errors
// ("camera model OPENCV (camera 1), k1 = -2, k2 = 0, p1 = 0, p2 = 0").
struct FileLens {
  Distortion distortion;
  std::string source;
};

// The camera `name` from intrinsics, an image of width x height and the lens (none: a pinhole),
// checked by camera_from_intrinsics and then, with the distortion set, by validate_camera. Their
// Error(InvalidArgument, ...) comes back as Error(FileFormat, subject, detail), subject naming the
// file and the image ("cams.json: frame 'a.png'"); a refused distortion's detail starts with
// "<lens.source>: lens distortion refused: ".
NamedCamera calibrated_camera(const std::string& subject, std::string name, const CameraIntrinsics& intrinsics,
                              int width, int height, const std::optional<FileLens>& lens = std::nullopt);
// The same through camera_from_pose: `camera_to_world` in OpenGL axes.
NamedCamera posed_camera(const std::string& subject, std::string name, const glm::dmat4& camera_to_world,
                         const Pinhole& k, int width, int height, const std::optional<FileLens>& lens = std::nullopt);

// "<file>: image 'a.jpg'" and the like, for errors about one camera of a file.
std::string item_subject(const std::string& file, const char* what, const std::string& name);

// COLMAP sparse model: `path` is the model folder or one of its cameras/images files
// (colmap_model.cpp). Throws Error(FileIo, ...) when no model is there.
std::vector<NamedCamera> read_colmap_model(const std::filesystem::path& path);
// True when `path` names a COLMAP model file (cameras.txt, images.bin, ...).
bool is_colmap_model_file(const std::filesystem::path& path);

// nerfstudio / instant-ngp transforms.json, already parsed (nerfstudio_transforms.cpp).
std::vector<NamedCamera> read_nerfstudio_transforms(const Json& json, const std::string& subject);
// True when the document looks like one: an object with "frames".
bool is_nerfstudio_transforms(const Json& json);

// Open3D PinholeCameraParameters or PinholeCameraTrajectory JSON (open3d_camera.cpp); a lone
// PinholeCameraParameters is named `stem`.
std::vector<NamedCamera> read_open3d_camera(const Json& json, const std::string& subject, const std::string& stem);
// True when the document's "class_name" is one of Open3D's two camera classes.
bool is_open3d_camera(const Json& json);

}  // namespace sightline::camera_files
