// Helpers for the camera file tests: the COLMAP fixture's contents as data, an independent writer
// of COLMAP's binary files and of transforms.json / Open3D JSON made from the same cameras (the
// conversions nerfstudio and Open3D do, written out here without the readers' code), and the
// camera-to-world matrices they need.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/mesh/mesh_test_util.hpp"

namespace sightline::testing {

inline std::filesystem::path camera_fixture(const std::string& name) {
  return std::filesystem::path(SIGHTLINE_SOURCE_DIR) / "tests/mesh/fixtures/cameras" / name;
}

struct ColmapTestCamera {
  std::uint32_t id;
  std::int32_t model_id;  // 0 SIMPLE_PINHOLE, 1 PINHOLE, 4 OPENCV, ...
  std::uint64_t width, height;
  std::vector<double> params;
};

struct ColmapTestImage {
  std::uint32_t id;
  std::array<double, 4> q;  // w, x, y, z
  std::array<double, 3> t;
  std::uint32_t camera_id;
  std::string name;
  std::uint64_t points2d = 0;  // written as (x, y, -1) entries
};

// tests/mesh/fixtures/cameras/colmap/{cameras,images}.txt, value for value.
inline std::vector<ColmapTestCamera> fixture_cameras() {
  return {{1, 1, 640, 480, {520.5, 515.25, 320.5, 240.75}},
          {2, 0, 320, 240, {300, 160, 120}},
          {3, 4, 800, 600, {700, 700, 400, 300, 0, 0, 0, 0}}};
}
inline std::vector<ColmapTestImage> fixture_images() {
  return {{1, {1, 0, 0, 0}, {0, 0, 5}, 1, "front.jpg", 1},
          {2, {0.92387953251128674, 0, 0.38268343236508978, 0}, {-1, 0.5, 4}, 2, "side.jpg", 0},
          {5, {0.5, 0.5, 0.5, 0.5}, {0.25, -0.5, 6}, 3, "top.png", 2}};
}

// cameras.bin / images.bin bytes, laid out as COLMAP's WriteCamerasBinary / WriteImagesBinary.
inline std::string colmap_cameras_bin(const std::vector<ColmapTestCamera>& cameras) {
  Bytes b;
  b.put<std::uint64_t>(cameras.size());
  for (const auto& c : cameras) {
    b.put<std::uint32_t>(c.id).put<std::int32_t>(c.model_id).put<std::uint64_t>(c.width).put<std::uint64_t>(c.height);
    for (const double p : c.params) b.put<double>(p);
  }
  return b.str();
}
inline std::string colmap_images_bin(const std::vector<ColmapTestImage>& images) {
  Bytes b;
  b.put<std::uint64_t>(images.size());
  for (const auto& im : images) {
    b.put<std::uint32_t>(im.id);
    for (const double v : im.q) b.put<double>(v);
    for (const double v : im.t) b.put<double>(v);
    b.put<std::uint32_t>(im.camera_id).text(im.name).put<char>('\0').put<std::uint64_t>(im.points2d);
    for (std::uint64_t p = 0; p < im.points2d; ++p)
      b.put<double>(10.0 * static_cast<double>(p)).put<double>(20.0).put<std::uint64_t>(~std::uint64_t{0});
  }
  return b.str();
}

// Row-major 4x4 as nested arrays, the way transforms.json writes matrices.
inline nlohmann::json rows_of(const glm::dmat4& m, int rows = 4) {
  nlohmann::json out = nlohmann::json::array();
  for (int r = 0; r < rows; ++r) out.push_back({m[0][r], m[1][r], m[2][r], m[3][r]});
  return out;
}

// cam_from_world of an image, from the unit quaternion by the textbook formula.
inline glm::dmat4 world_to_camera(const ColmapTestImage& im) {
  const auto [w, x, y, z] = im.q;
  const glm::dmat3 r_rows(1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),   //
                          2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),   //
                          2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y));  // rows as columns
  glm::dmat4 m(glm::transpose(r_rows));
  m[3] = glm::dvec4(im.t[0], im.t[1], im.t[2], 1.0);
  return m;
}

// nerfstudio's colmap_to_json (process_data/colmap_utils.py), step by step: c2w = inv(w2c); flip
// the y and z camera axes (OpenCV to OpenGL); then the world's rows [0, 2, 1] with row 2 negated,
// the matrix it also writes as "applied_transform".
inline glm::dmat4 nerfstudio_applied_transform() {
  glm::dmat4 a(0.0);
  a[0][0] = 1;   // row 0 = x
  a[2][1] = 1;   // row 1 = z
  a[1][2] = -1;  // row 2 = -y
  a[3][3] = 1;
  return a;
}
inline glm::dmat4 nerfstudio_transform_matrix(const ColmapTestImage& im) {
  glm::dmat4 c2w = glm::inverse(world_to_camera(im));
  c2w[1] = -c2w[1];
  c2w[2] = -c2w[2];
  return nerfstudio_applied_transform() * c2w;
}

// f, cx, cy of a fixture camera whatever its model (SIMPLE_PINHOLE, SIMPLE_RADIAL and RADIAL have one f).
inline std::array<double, 4> fx_fy_cx_cy(const ColmapTestCamera& c) {
  if (c.model_id == 0 || c.model_id == 2 || c.model_id == 3) return {c.params[0], c.params[0], c.params[1], c.params[2]};
  return {c.params[0], c.params[1], c.params[2], c.params[3]};
}

// The camera_model and distortion keys colmap_to_json (nerfstudio process_data/colmap_utils.py,
// parse_colmap_camera_params) writes for a COLMAP camera: SIMPLE_RADIAL (k), RADIAL (k1, k2) and
// OPENCV (k1, k2, p1, p2) as OPENCV's k1, k2, p1, p2; OPENCV_FISHEYE as its k1..k4.
inline const char* nerfstudio_camera_model(const ColmapTestCamera& c) {
  return c.model_id == 5 ? "OPENCV_FISHEYE" : "OPENCV";
}
inline nlohmann::json nerfstudio_distortion(const ColmapTestCamera& c) {
  const std::vector<double>& p = c.params;
  switch (c.model_id) {
    case 2: return {{"k1", p[3]}, {"k2", 0.0}, {"p1", 0.0}, {"p2", 0.0}};
    case 3: return {{"k1", p[3]}, {"k2", p[4]}, {"p1", 0.0}, {"p2", 0.0}};
    case 4: return {{"k1", p[4]}, {"k2", p[5]}, {"p1", p[6]}, {"p2", p[7]}};
    case 5: return {{"k1", p[4]}, {"k2", p[5]}, {"k3", p[6]}, {"k4", p[7]}};
    default: return {{"k1", 0.0}, {"k2", 0.0}, {"p1", 0.0}, {"p2", 0.0}};
  }
}

inline const ColmapTestCamera& camera_of(const std::vector<ColmapTestCamera>& cameras, const ColmapTestImage& im) {
  for (const auto& c : cameras)
    if (c.id == im.camera_id) return c;
  throw std::logic_error("no such camera");
}

// transforms.json for the model, as ns-process-data writes it: per-frame intrinsics and distortion,
// and one camera_model for the file (the first image's camera's: the cameras must share it).
inline std::string nerfstudio_transforms_json(const std::vector<ColmapTestCamera>& cameras,
                                              const std::vector<ColmapTestImage>& images) {
  nlohmann::json j;
  j["camera_model"] = nerfstudio_camera_model(camera_of(cameras, images.at(0)));
  for (const auto& im : images) {
    const auto [fx, fy, cx, cy] = fx_fy_cx_cy(camera_of(cameras, im));
    const ColmapTestCamera& c = camera_of(cameras, im);
    nlohmann::json frame = {{"file_path", "./images/" + im.name},
                            {"transform_matrix", rows_of(nerfstudio_transform_matrix(im))},
                            {"colmap_im_id", im.id},
                            {"fl_x", fx}, {"fl_y", fy}, {"cx", cx}, {"cy", cy},
                            {"w", c.width}, {"h", c.height}};
    frame.update(nerfstudio_distortion(c));
    j["frames"].push_back(frame);
  }
  j["applied_transform"] = rows_of(nerfstudio_applied_transform(), 3);
  return j.dump(2);
}

// An Open3D PinholeCameraTrajectory of the model: K and extrinsic column-major, the principal
// point moved by half a pixel into Open3D's integer-centred convention.
inline std::string open3d_trajectory_json(const std::vector<ColmapTestCamera>& cameras,
                                          const std::vector<ColmapTestImage>& images) {
  nlohmann::json j = {{"class_name", "PinholeCameraTrajectory"}, {"version_major", 1}, {"version_minor", 0}};
  j["parameters"] = nlohmann::json::array();
  for (const auto& im : images) {
    const ColmapTestCamera& c = camera_of(cameras, im);
    const auto [fx, fy, cx, cy] = fx_fy_cx_cy(c);
    const glm::dmat4 e = world_to_camera(im);
    nlohmann::json extrinsic = nlohmann::json::array();
    for (int col = 0; col < 4; ++col)
      for (int row = 0; row < 4; ++row) extrinsic.push_back(e[col][row]);
    j["parameters"].push_back(
        {{"class_name", "PinholeCameraParameters"},
         {"version_major", 1},
         {"version_minor", 0},
         {"extrinsic", extrinsic},
         {"intrinsic",
          {{"width", c.width}, {"height", c.height}, {"intrinsic_matrix", {fx, 0, 0, 0, fy, 0, cx - 0.5, cy - 0.5, 1}}}}});
  }
  return j.dump(1, '\t');
}

}  // namespace sightline::testing
