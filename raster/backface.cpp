#include "raster/backface.hpp"
#include "raster/clip_homogeneous.hpp"
#include "core/view_transform.hpp"
#include "mesh/mesh_report.hpp"

#include <cmath>
#include <limits>
#include <glm/geometric.hpp>
#include <numbers>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

namespace sightline::raster {
namespace {

// Distance from the eye to the farthest point of the near-plane rectangle: any point of the near
// plane inside the frustum is at most this far from the eye.
double near_rectangle_radius(const Camera& camera) {
  const ViewTransform view = make_view_transform(camera);
  if (view.orthographic) {
    // The rays start on the eye's plane across the image's extent and are clipped at depth near.
    const double half_x = 1.0 / view.scale_x, half_y = 1.0 / view.scale_y;
    return std::sqrt(camera.near * camera.near + half_x * half_x + half_y * half_y) * (1.0 + 1e-12);
  }
  // The rectangle's corners are at NDC (+-1, +-1); an off-centre principal point moves the farthest.
  const double tan_x = (1.0 + std::abs(view.shift_x)) / view.scale_x;
  const double tan_y = (1.0 + std::abs(view.shift_y)) / view.scale_y;
  return camera.near * std::sqrt(1.0 + tan_x * tan_x + tan_y * tan_y) * (1.0 + 1e-12);
}

// Smallest view depth of the box's eight corners (the box is beyond the near plane when this is).
double nearest_corner_depth(const Bounds& box, const Camera& camera) {
  const glm::dvec3 forward = glm::normalize(camera.target - camera.eye);
  double nearest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 corner{(i & 1) ? box.max.x : box.min.x, (i & 2) ? box.max.y : box.min.y, (i & 4) ? box.max.z : box.min.z};
    nearest = std::min(nearest, glm::dot(corner - camera.eye, forward));
  }
  return nearest;
}

// Per mesh: whether a vertex of one of its triangles (Scene::triangle_mesh) is nearer than the
// near plane. One pass over the triangles, in parallel.
std::vector<std::uint8_t> meshes_before_near(const Scene& scene, std::span<const std::uint8_t> outcodes) {
  using Flags = std::vector<std::uint8_t>;
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, scene.triangles.size(), 1 << 16), Flags(scene.meshes.size(), 0),
      [&](const tbb::blocked_range<std::size_t>& r, Flags flags) {
        for (std::size_t t = r.begin(); t < r.end(); ++t) {
          const Triangle& tri = scene.triangles[t];
          if ((outcodes[tri[0]] | outcodes[tri[1]] | outcodes[tri[2]]) & kClipNear) flags[scene.triangle_mesh[t]] = 1;
        }
        return flags;
      },
      [](Flags a, const Flags& b) {
        for (std::size_t m = 0; m < a.size(); ++m) a[m] |= b[m];
        return a;
      });
}

}  // namespace

double facing(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2, const glm::dvec3& eye) {
  return glm::dot(glm::cross(p1 - p0, p2 - p0), eye - p0);
}

double facing(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2, const ViewTransform& view) {
  // setup_lanes_impl_p.hpp cull_lanes computes the same, operation for operation.
  if (view.orthographic) return glm::dot(glm::cross(p1 - p0, p2 - p0), -view.forward);
  return facing(p0, p1, p2, view.eye);
}

namespace {

// A solid that does not pass through itself: seen from outside, its nearest faces face the eye.
bool is_cullable(const SceneMesh& mesh) {
  return is_solid(mesh.report) && mesh.report.self_intersection == SelfIntersection::None;
}

// Either the whole box lies beyond the near plane, or no point of the near rectangle reaches it;
// both leave the eye outside. The margins keep the decision safe against rounding.
bool box_leaves_eye_outside(const SceneMesh& mesh, const Camera& camera, double near_radius) {
  const bool beyond_near = nearest_corner_depth(mesh.bounds, camera) > camera.near * (1.0 + 1e-9);
  const bool out_of_reach =
      mesh.bounds.distance_to(camera.eye) > near_radius * (1.0 + 1e-6) + 1e-12 * mesh.bounds.diagonal();
  return beyond_near || out_of_reach;
}

}  // namespace

std::vector<CulledFaces> decide_culling(const Scene& scene, const Camera& camera, CullMode mode,
                                        std::span<const std::uint8_t> outcodes) {
  std::vector<CulledFaces> decisions(scene.meshes.size(), CulledFaces::None);
  if (mode == CullMode::Off) return decisions;
  const double near_radius = near_rectangle_radius(camera);
  std::vector<std::uint8_t> before_near;  // computed when a solid mesh's box does not decide
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    const SceneMesh& mesh = scene.meshes[m];
    const CulledFaces oriented = mesh.report.signed_volume < 0.0 ? CulledFaces::Front : CulledFaces::Back;
    if (mode == CullMode::On) {
      decisions[m] = oriented;
      continue;
    }
    if (!is_cullable(mesh)) continue;
    if (box_leaves_eye_outside(mesh, camera, near_radius)) {
      decisions[m] = oriented;
    } else if (!outcodes.empty()) {
      if (before_near.empty()) before_near = meshes_before_near(scene, outcodes);
      if (!before_near[m]) decisions[m] = oriented;
    }
  }
  return decisions;
}

bool culling_needs_outcodes(const Scene& scene, const Camera& camera, CullMode mode) {
  if (mode != CullMode::Auto) return false;
  const double near_radius = near_rectangle_radius(camera);
  for (const SceneMesh& mesh : scene.meshes)
    if (is_cullable(mesh) && !box_leaves_eye_outside(mesh, camera, near_radius)) return true;
  return false;
}

}  // namespace sightline::raster
