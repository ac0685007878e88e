#include "mesh/scene_faces_p.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <numeric>

#include <sightline/error.hpp>

namespace sightline {

std::pair<std::uint32_t, std::uint32_t> face_triangles(const Scene& scene, std::uint32_t face) {
  if (face >= scene.face_count())
    throw Error(ErrorKind::InvalidArgument, scene.source.string(),
                fmt::format("face {} does not exist (the scene has {} faces)", face, scene.face_count()));
  if (scene.triangle_face.empty()) return {face, face + 1};
  const auto [lo, hi] = std::equal_range(scene.triangle_face.begin(), scene.triangle_face.end(), face);
  return {static_cast<std::uint32_t>(lo - scene.triangle_face.begin()), static_cast<std::uint32_t>(hi - scene.triangle_face.begin())};
}

void append_face_ids(Scene& scene, std::size_t mesh_triangles, std::span<const std::uint32_t> face_starts) {
  bool polygons = false;
  for (std::size_t f = 0; f + 1 < face_starts.size(); ++f) polygons |= face_starts[f + 1] - face_starts[f] > 3;
  if (!polygons && scene.triangle_face.empty()) return;
  const std::size_t before = scene.triangles.size() - mesh_triangles;
  if (scene.triangle_face.empty()) {
    // Everything before this mesh was one face per triangle.
    scene.triangle_face.resize(before);
    std::iota(scene.triangle_face.begin(), scene.triangle_face.end(), 0u);
  }
  std::uint32_t next = before == 0 ? 0 : scene.triangle_face.back() + 1;
  scene.triangle_face.reserve(scene.triangles.size());
  if (!polygons) {
    for (std::size_t t = 0; t < mesh_triangles; ++t) scene.triangle_face.push_back(next++);
    return;
  }
  for (std::size_t f = 0; f + 1 < face_starts.size(); ++f, ++next)
    for (std::uint32_t k = 2; k < face_starts[f + 1] - face_starts[f]; ++k) scene.triangle_face.push_back(next);
}

void validate_face_ids(const Scene& scene, const std::string& subject) {
  const std::vector<std::uint32_t>& faces = scene.triangle_face;
  if (faces.empty()) return;
  if (faces.size() != scene.triangles.size())
    throw Error(ErrorKind::InvalidArgument, subject,
                fmt::format("{} triangles but {} triangle-to-face entries", scene.triangles.size(), faces.size()));
  for (std::size_t t = 0; t < faces.size(); ++t) {
    const std::uint32_t expected_low = t == 0 ? 0 : faces[t - 1];
    if (faces[t] < expected_low || faces[t] > (t == 0 ? 0 : expected_low + 1))
      throw Error(ErrorKind::InvalidArgument, subject,
                  fmt::format("triangle {} is given face {} after face {}: face ids must count up from 0 in steps of 1",
                              t, faces[t], t == 0 ? 0 : faces[t - 1]));
  }
}

}  // namespace sightline
