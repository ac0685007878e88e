// A COLMAP sparse model as Sightline cameras: finds the cameras/images pair, reads it (text or
// binary) and makes one camera per image from its camera's K, lens distortion and cam_from_world pose.
#include <climits>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <system_error>

#include <sightline/error.hpp>

#include "mesh/camera_files/camera_files_p.hpp"
#include "mesh/camera_files/colmap_model_p.hpp"
#include "mesh/read_file_p.hpp"

namespace sightline::camera_files {
namespace {

namespace fs = std::filesystem;

struct ModelFiles {
  fs::path cameras, images;
  bool binary = false;
};

bool is_file(const fs::path& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

// The pair to read: a folder's binary pair first, as COLMAP's Reconstruction::Read prefers it; a
// file's own kind and its sibling otherwise.
ModelFiles locate_model(const fs::path& path) {
  std::error_code ec;
  ModelFiles files;
  if (fs::is_directory(path, ec)) {
    files.binary = is_file(path / "cameras.bin") && is_file(path / "images.bin");
    if (!files.binary && !(is_file(path / "cameras.txt") && is_file(path / "images.txt")))
      throw Error(ErrorKind::FileIo, path.string(),
                  "not a COLMAP model folder: it holds neither cameras.bin and images.bin nor cameras.txt and "
                  "images.txt");
    files.cameras = path / (files.binary ? "cameras.bin" : "cameras.txt");
    files.images = path / (files.binary ? "images.bin" : "images.txt");
    return files;
  }
  if (!is_file(path)) (void)read_file_bytes(path);  // throws Error(FileIo, path, ...) naming the file asked for
  files.binary = path.extension() == ".bin";
  const fs::path folder = path.parent_path();
  files.cameras = folder / (files.binary ? "cameras.bin" : "cameras.txt");
  files.images = folder / (files.binary ? "images.bin" : "images.txt");
  return files;
}

// cam_from_world as [R | t] from COLMAP's Hamilton quaternion (w, x, y, z), normalised first as
// COLMAP normalises it on reading (files keep only the digits they were written with).
glm::dmat4 world_to_camera_of(const ColmapImage& image, const std::string& subject) {
  const auto [w0, x0, y0, z0] = image.q;
  const double norm = std::sqrt(w0 * w0 + x0 * x0 + y0 * y0 + z0 * z0);
  if (!(norm > 1e-12))
    throw Error(ErrorKind::FileFormat, subject,
                fmt::format("the rotation quaternion ({}, {}, {}, {}) has zero length", w0, x0, y0, z0));
  const double w = w0 / norm, x = x0 / norm, y = y0 / norm, z = z0 / norm;
  glm::dmat4 m(1.0);  // column-major: m[column][row]
  m[0][0] = 1 - 2 * (y * y + z * z);
  m[1][0] = 2 * (x * y - w * z);
  m[2][0] = 2 * (x * z + w * y);
  m[0][1] = 2 * (x * y + w * z);
  m[1][1] = 1 - 2 * (x * x + z * z);
  m[2][1] = 2 * (y * z - w * x);
  m[0][2] = 2 * (x * z - w * y);
  m[1][2] = 2 * (y * z + w * x);
  m[2][2] = 1 - 2 * (x * x + y * y);
  m[3] = glm::dvec4(image.t[0], image.t[1], image.t[2], 1.0);
  return m;
}

NamedCamera camera_of_image(const ColmapImage& image, const ColmapCamera& camera, const std::string& subject) {
  const ColmapIntrinsics lens_and_k = colmap_intrinsics(camera, subject);
  const Pinhole& k = lens_and_k.k;
  if (camera.width > INT_MAX || camera.height > INT_MAX)
    throw Error(ErrorKind::FileFormat, subject,
                fmt::format("camera {}: the image size {}x{} is beyond the largest accepted side {}", camera.id,
                            camera.width, camera.height, kMaxImageSide));
  CameraIntrinsics intrinsics;
  intrinsics.k = glm::dmat3(1.0);
  intrinsics.k[0][0] = k.fx;
  intrinsics.k[1][1] = k.fy;
  intrinsics.k[2][0] = k.cx;
  intrinsics.k[2][1] = k.cy;
  intrinsics.world_to_camera = world_to_camera_of(image, subject);
  intrinsics.pixel_centers = k.pixel_centers;
  return calibrated_camera(subject, image.name, intrinsics, static_cast<int>(camera.width),
                           static_cast<int>(camera.height), lens_and_k.lens);
}

}  // namespace

bool is_colmap_model_file(const fs::path& path) {
  const fs::path name = path.filename();
  return name == "cameras.txt" || name == "images.txt" || name == "cameras.bin" || name == "images.bin";
}

std::vector<NamedCamera> read_colmap_model(const fs::path& path) {
  // Read both files.
  const ModelFiles files = locate_model(path);
  const std::string cameras_subject = files.cameras.string(), images_subject = files.images.string();
  const std::string camera_bytes = read_file_bytes(files.cameras);
  const std::string image_bytes = read_file_bytes(files.images);
  const std::vector<ColmapCamera> cameras = files.binary ? parse_colmap_cameras_binary(camera_bytes, cameras_subject)
                                                         : parse_colmap_cameras_text(camera_bytes, cameras_subject);
  const std::vector<ColmapImage> images = files.binary ? parse_colmap_images_binary(image_bytes, images_subject)
                                                       : parse_colmap_images_text(image_bytes, images_subject);

  // One camera per image, in file order; names are how a scene asks for a camera, so unique.
  std::map<std::uint32_t, const ColmapCamera*> camera_by_id;
  for (const ColmapCamera& camera : cameras) camera_by_id[camera.id] = &camera;
  std::map<std::string, std::uint32_t> image_id_by_name;
  std::vector<NamedCamera> out;
  out.reserve(images.size());
  for (const ColmapImage& image : images) {
    const std::string subject = item_subject(images_subject, "image", image.name);
    const auto camera = camera_by_id.find(image.camera_id);
    if (camera == camera_by_id.end())
      throw Error(ErrorKind::FileFormat, subject,
                  fmt::format("image {} uses camera {}, which {} does not hold", image.id, image.camera_id,
                              cameras_subject));
    const auto [earlier, inserted] = image_id_by_name.emplace(image.name, image.id);
    if (!inserted)
      throw Error(ErrorKind::FileFormat, subject,
                  fmt::format("the name is used by images {} and {}", earlier->second, image.id));
    out.push_back(camera_of_image(image, *camera->second, subject));
  }
  return out;
}

}  // namespace sightline::camera_files
