#include "survey/view_set.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include <sightline/error.hpp>

#include "check/check_views.hpp"
#include "mesh/camera_fit.hpp"
#include "mesh/camera_json.hpp"

namespace sightline::survey {
namespace {

// SplitMix64's finaliser: a counter-based generator, so a point depends on (seed, cell, point)
// alone and never on how many other points were drawn before it.
std::uint64_t mix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// A double in [0, 1) from the top 53 bits.
double unit(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

constexpr std::array<glm::dvec3, kCubeFaces> kFaceDirections{
    glm::dvec3{1, 0, 0}, glm::dvec3{-1, 0, 0}, glm::dvec3{0, 1, 0},
    glm::dvec3{0, -1, 0}, glm::dvec3{0, 0, 1}, glm::dvec3{0, 0, -1}};

}  // namespace

const char* view_kind_name(ViewKind kind) {
  switch (kind) {
    case ViewKind::Sphere: return "sphere";
    case ViewKind::Camera: return "camera";
    case ViewKind::Sample: return "sample";
    case ViewKind::Test: return "test";
  }
  return "?";
}

const char* cube_face_name(int face) {
  static constexpr std::array<const char*, kCubeFaces> names{"+x", "-x", "+y", "-y", "+z", "-z"};
  return face >= 0 && face < kCubeFaces ? names[static_cast<std::size_t>(face)] : "?";
}

Camera cube_face_camera(const glm::dvec3& eye, int face, int size, const Bounds& scene_bounds) {
  const glm::dvec3 direction = kFaceDirections[static_cast<std::size_t>(face)];
  Camera c;
  c.eye = eye;
  // A step as long as the eye's largest coordinate (exact: the direction is an axis), so that the
  // target differs from an eye far from the origin; the view direction is the axis either way.
  c.target = eye + direction * std::max({1.0, std::abs(eye.x), std::abs(eye.y), std::abs(eye.z)});
  // Up must not be parallel to the view: +Z for the two faces looking along Y.
  c.up = direction.y != 0.0 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
  c.fov_y_deg = 90.0;  // with a square image the six faces tile the sphere of directions
  c.width = c.height = size;
  fit_clip_planes(c, scene_bounds);
  return c;
}

ViewSet::ViewSet(const SurveyPlan& plan) : plan_(plan), count_(view_count(plan)) {}

std::array<std::uint32_t, 3> ViewSet::cell_coordinates(std::uint64_t cell) const {
  const std::uint64_t nx = plan_.cells[0], ny = plan_.cells[1];
  return {static_cast<std::uint32_t>(cell % nx), static_cast<std::uint32_t>(cell / nx % ny),
          static_cast<std::uint32_t>(cell / (nx * ny))};
}

Bounds ViewSet::cell_box(std::uint64_t cell) const {
  const auto c = cell_coordinates(cell);
  const glm::dvec3 size = plan_.region.extent() / glm::dvec3(plan_.cells[0], plan_.cells[1], plan_.cells[2]);
  Bounds b;
  b.min = plan_.region.min + glm::dvec3(c[0], c[1], c[2]) * size;
  b.max = b.min + size;
  return b;
}

glm::dvec3 ViewSet::point_position(std::uint64_t cell, bool test, std::uint32_t k) const {
  const Bounds box = cell_box(cell);
  const std::uint64_t key = mix64(mix64(mix64(mix64(plan_.seed) ^ cell) ^ (test ? 1u : 0u)) ^ k);
  const glm::dvec3 u{unit(mix64(key ^ 1)), unit(mix64(key ^ 2)), unit(mix64(key ^ 3))};
  return box.min + u * box.extent();
}

ViewSpec ViewSet::view(std::uint64_t i) const {
  if (i >= count_) throw InternalError(fmt::format("survey view {} of {}", i, count_));
  ViewSpec v;
  v.index = i;
  switch (plan_.source) {
    case ViewSource::Sphere:
      v.kind = ViewKind::Sphere;
      v.name = fmt::format("sphere{:05}", i);
      v.camera = check::sphere_view(plan_.scene_bounds, i, count_, plan_.width, plan_.height);
      break;
    case ViewSource::Cameras: {
      const CameraLine& line = plan_.camera_lines[i];
      v.kind = ViewKind::Camera;
      v.line = line.line;
      v.name = line.name.empty() ? fmt::format("{}:{}", plan_.cameras_file, line.line)
                                 : fmt::format("{}: camera '{}'", plan_.cameras_file, line.name);
      try {
        const CameraSpec spec = parse_camera_json(line.text, v.name);
        std::optional<int> w, h;
        if (plan_.size_given || !spec.has_size) {
          w = plan_.width;
          h = plan_.height;
        }
        v.camera = resolve_camera(spec, plan_.scene_bounds, v.name, w, h);
      } catch (const Error& e) {
        if (e.kind() == ErrorKind::Internal) throw;  // a bug, not a bad camera line
        v.error = e.what();  // "cameras.jsonl:7: ..." names the line
      }
      break;
    }
    case ViewSource::Cells: {
      const std::uint64_t points = plan_.samples_per_cell + plan_.test_points;
      v.face = static_cast<int>(i % kCubeFaces);
      v.point = static_cast<std::uint32_t>(i / kCubeFaces % points);
      v.cell = i / kCubeFaces / points;
      const bool sample = v.point < plan_.samples_per_cell;
      v.kind = sample ? ViewKind::Sample : ViewKind::Test;
      v.name = fmt::format("cell{}/{}{}/{}", v.cell, sample ? "s" : "t", sample ? v.point : v.point - plan_.samples_per_cell,
                           cube_face_name(v.face));
      v.position = sample ? point_position(v.cell, false, v.point) : point_position(v.cell, true, v.point - plan_.samples_per_cell);
      v.camera = cube_face_camera(v.position, v.face, plan_.width, plan_.scene_bounds);
      break;
    }
  }
  return v;
}

}  // namespace sightline::survey
