// Open3D camera JSON: PinholeCameraParameters (one camera) and PinholeCameraTrajectory (a list of
// them), as Open3D's ConvertToJsonValue writes them (cpp/open3d/camera/PinholeCameraParameters.cpp,
// PinholeCameraTrajectory.cpp).
//
// What Open3D's source says:
// - intrinsic_matrix (9 numbers) and extrinsic (16) are Eigen matrices stored in Eigen's default
//   column-major order (utility/IJsonConvertible.cpp: mat.coeffRef(i) = value[i]), the same order
//   as glm's; extrinsic is world to camera (PointCloudFactory.cpp takes its inverse as the pose).
// - Pixel centres are integers, PixelCenters::Integer: the depth unprojection
//   (geometry/PointCloudFactory.cpp, CreatePointCloudFromFloatDepthImage) computes
//   x = (j - cx) z / fx with j the integer column index; the presets put the principal point at
//   the centre that way (camera/PinholeCameraIntrinsic.cpp, PrimeSenseDefault: 640x480 with
//   cx = 319.5, cy = 239.5); and the visualizer's ViewControl writes cx = width / 2 - 0.5.
// - A class_name other than these, or a version other than 1.0, is refused, as Open3D refuses it.
#include <fmt/format.h>
#include <string>

#include <sightline/error.hpp>

#include "mesh/camera_files/camera_files_p.hpp"

namespace sightline::camera_files {
namespace {

constexpr const char* kParameters = "PinholeCameraParameters";
constexpr const char* kTrajectory = "PinholeCameraTrajectory";

void check_class(const JsonField& field, const char* class_name) {
  if (field.has("class_name") && field["class_name"].json() != class_name)
    field["class_name"].fail(fmt::format("expected \"{}\"", class_name));
  const int major = field.has("version_major") ? field["version_major"].integer() : 1;
  const int minor = field.has("version_minor") ? field["version_minor"].integer() : 0;
  if (major != 1 || minor != 0)
    field.fail(fmt::format("version {}.{} is not supported (Open3D reads version 1.0)", major, minor));
}

// `count` numbers in file order.
std::vector<double> numbers(const JsonField& field, std::size_t count) {
  field.expect_array();
  if (field.size() != count) field.fail(fmt::format("expected {} numbers, got {}", count, field.size()));
  std::vector<double> v;
  for (std::size_t i = 0; i < count; ++i) v.push_back(field.at(i).number());
  return v;
}

// One PinholeCameraParameters object; `field` and `subject` name the file and the camera.
NamedCamera parameters_camera(const JsonField& field, const std::string& subject, std::string name) {
  field.expect_object({"class_name", "version_major", "version_minor", "intrinsic", "extrinsic"});
  check_class(field, kParameters);
  const JsonField intrinsic = field.required("intrinsic");
  intrinsic.expect_object({"width", "height", "intrinsic_matrix"});
  const int width = intrinsic.required("width").integer(), height = intrinsic.required("height").integer();
  const std::vector<double> k = numbers(intrinsic.required("intrinsic_matrix"), 9);
  const std::vector<double> e = numbers(field.required("extrinsic"), 16);

  // Both column-major, as glm's matrices are: entry i is column i / n, row i % n.
  CameraIntrinsics intrinsics;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) intrinsics.k[c][r] = k[3 * c + r];
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) intrinsics.world_to_camera[c][r] = e[4 * c + r];
  intrinsics.pixel_centers = PixelCenters::Integer;
  return calibrated_camera(subject, std::move(name), intrinsics, width, height);
}

}  // namespace

bool is_open3d_camera(const Json& json) {
  if (!json.is_object() || !json.contains("class_name")) return false;
  const Json& name = json["class_name"];
  return name == kParameters || name == kTrajectory;
}

std::vector<NamedCamera> read_open3d_camera(const Json& json, const std::string& subject, const std::string& stem) {
  if (json["class_name"] == kParameters) {
    const std::string camera_subject = item_subject(subject, "camera", stem);
    return {parameters_camera(JsonField(json, "", camera_subject), camera_subject, stem)};
  }
  const JsonField root(json, "", subject);
  root.expect_object({"class_name", "version_major", "version_minor", "parameters"});
  check_class(root, kTrajectory);
  const JsonField parameters = root.required("parameters");
  parameters.expect_array();
  std::vector<NamedCamera> cameras;
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const std::string name = std::to_string(i);
    const std::string camera_subject = item_subject(subject, "camera", name);
    cameras.push_back(parameters_camera(JsonField(parameters.at(i).json(), parameters.at(i).path(), camera_subject),
                                        camera_subject, name));
  }
  return cameras;
}

}  // namespace sightline::camera_files
