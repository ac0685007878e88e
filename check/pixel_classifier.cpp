#include "check/pixel_classifier.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "core/exact_predicates.hpp"
#include "core/pixel_ray_table.hpp"

namespace sightline::check {
namespace {

constexpr double kDepthRelativeBound = 0x1p-20;
constexpr double kFloatVertexBound = 0x1p-22;

std::string describe(std::uint32_t id) { return id == kNoHit ? "miss" : fmt::format("triangle {}", id); }

}  // namespace

PixelClassifier::PixelClassifier(const Scene& scene, const ViewTransform& view, int subpixel_bits,
                                 const glm::dvec3& local_origin)
    : scene_(scene), view_(view), local_origin_(local_origin) {
  // A distorted view's samples are snapped to the grid as well as the vertices.
  tolerance_.snap_px = (view.distortion ? 2.0 : 1.0) * std::sqrt(2.0) * std::ldexp(1.0, -(subpixel_bits + 1)) * (1.0 + 0x1p-10);
  const double focal_px = 0.5 * view.height * view.scale_y;
  tolerance_.ray_scale = focal_px * 0x1p-22 * float_reach_spread(view);
}

double float_reach_spread(const ViewTransform& view) {
  const double tangent = widest_ray_tangent(view);
  return std::max(1.0, 0.25 * (1.0 + tangent) * (1.0 + tangent));
}

double PixelClassifier::triangle_tolerance_px(std::uint32_t id) const {
  const Triangle& t = scene_.triangles[id];
  // A world-space error e is e focal / depth pixels on screen for a pinhole; for an orthographic
  // view it is e / pixel_size whatever the depth (every depth below is 1), and its rays start up
  // to the image's half diagonal away from the eye.
  const bool ortho = view_.orthographic;
  double worst = 0.0, min_depth = ortho ? 1.0 : view_.far;
  for (std::uint32_t v : t) {
    const glm::dvec3& p = scene_.vertices[v];
    const double depth = ortho ? 1.0 : std::max(view_.depth_of(p), view_.near);
    min_depth = std::min(min_depth, depth);
    worst = std::max(worst, glm::length(p - local_origin_) / depth);
  }
  const double origin_spread = ortho ? std::hypot(1.0 / view_.scale_x, 1.0 / view_.scale_y) : 0.0;
  const double eye_term = (glm::length(view_.eye - local_origin_) + origin_spread) / min_depth;
  double tolerance = tolerance_.snap_px + tolerance_.ray_scale * (1.0 + worst + eye_term);
  if (external_) {
    double world = 0.0;
    for (std::uint32_t v : t) world = std::max(world, glm::length(scene_.vertices[v]));
    tolerance += tolerance_.ray_scale * (1.0 + (world + glm::length(view_.eye)) / min_depth);
  }
  return tolerance;
}

void PixelClassifier::use_external_renderer(double snap_px) {
  tolerance_.snap_px = snap_px;
  external_ = true;
  renderer_ = "frame";
}

bool PixelClassifier::near_an_edge(int x, int y, std::uint32_t id) const {
  const Triangle& t = scene_.triangles[id];
  const double tolerance = triangle_tolerance_px(id);
  for (int e = 0; e < 3; ++e) {
    const std::uint32_t a = t[e], b = t[(e + 1) % 3];
    if (face_edges_ && inside_its_face(id, a, b)) continue;
    if (pixel_centre_near_segment(view_, x, y, scene_.vertices[a], scene_.vertices[b], tolerance)) return true;
  }
  return false;
}

// Whether another triangle of triangle `id`'s file face also has the edge (a, b): linear in the
// polygon's degree.
bool PixelClassifier::inside_its_face(std::uint32_t id, std::uint32_t a, std::uint32_t b) const {
  if (scene_.triangle_face.empty()) return false;
  const auto [first, end] = face_triangles(scene_, scene_.face_of(id));
  for (std::uint32_t other = first; other < end; ++other) {
    if (other == id) continue;
    const Triangle& t = scene_.triangles[other];
    const auto has = [&](std::uint32_t v) { return t[0] == v || t[1] == v || t[2] == v; };
    if (has(a) && has(b)) return true;
  }
  return false;
}

double PixelClassifier::plane_depth(int x, int y, std::uint32_t id, double* gradient_px) const {
  const Triangle& t = scene_.triangles[id];
  const glm::dvec3 a = scene_.vertices[t[0]], b = scene_.vertices[t[1]], c = scene_.vertices[t[2]];
  const glm::dvec3 n = glm::cross(b - a, c - a);
  // The ray through the image point (x + dx, y + dy) in pixels: from the eye along an interpolated
  // direction, or for an orthographic view from an interpolated origin along forward.
  // A distorted view's steps are one pixel of the pinhole plane, where its samples are snapped.
  const glm::dvec3 centre = view_.pixel_ray_direction(x, y);
  const glm::dvec3 step_x = view_.distortion ? view_.right * (2.0 / (view_.width * view_.scale_x))
                                             : view_.pixel_ray_direction(x + 1, y) - centre;
  const glm::dvec3 step_y = view_.distortion ? -view_.up * (2.0 / (view_.height * view_.scale_y))
                                             : view_.pixel_ray_direction(x, y + 1) - centre;
  const auto depth = [&](double dx, double dy) {
    const glm::dvec3 d = centre + dx * step_x + dy * step_y;
    const glm::dvec3 o = view_.pixel_ray_origin(x, y) + dx * (view_.pixel_ray_origin(x + 1, y) - view_.pixel_ray_origin(x, y)) +
                         dy * (view_.pixel_ray_origin(x, y + 1) - view_.pixel_ray_origin(x, y));
    const double denominator = glm::dot(n, d);
    return denominator == 0.0 ? std::numeric_limits<double>::infinity()
                              : glm::dot(n, a - o) / denominator * glm::dot(d, view_.forward);
  };
  const double d0 = depth(0, 0);
  if (gradient_px) {
    const double gx = depth(1, 0) - d0, gy = depth(0, 1) - d0;
    *gradient_px = std::isfinite(gx) && std::isfinite(gy) ? std::hypot(gx, gy) : std::numeric_limits<double>::infinity();
  }
  return d0;
}

bool PixelClassifier::on_clip_boundary(int x, int y, std::uint32_t id) const {
  // The near/far planes cut triangles along lines that are edges of the clipped polygon.
  double gradient = 0.0;
  const double d = plane_depth(x, y, id, &gradient);
  if (!std::isfinite(d)) return false;
  const double slack = gradient * tolerance_.snap_px + kDepthRelativeBound * d;
  return std::abs(d - view_.near) <= slack || std::abs(d - view_.far) <= slack;
}

Classification PixelClassifier::classify(int x, int y, std::uint32_t method_id, std::uint32_t reference_id,
                                         double frame_tie_slack) const {
  // Edge: the centre is within tolerance of an edge (or clip boundary) of either triangle.
  for (std::uint32_t id : {method_id, reference_id})
    if (id != kNoHit && (near_an_edge(x, y, id) || on_clip_boundary(x, y, id))) return {PixelClass::Edge, ""};

  // Away from every edge the exact coverage test is decisive.
  const auto covers = [&](std::uint32_t id) {
    const Triangle& t = scene_.triangles[id];
    return pixel_ray_coverage(view_, x, y, scene_.vertices[t[0]], scene_.vertices[t[1]], scene_.vertices[t[2]]) !=
           RayCoverage::Outside;
  };
  const bool method_covers = method_id != kNoHit && covers(method_id);
  const bool reference_covers = reference_id != kNoHit && covers(reference_id);
  if (method_id != kNoHit && !method_covers)
    return {PixelClass::Error, fmt::format("the {} shows {} where it does not cover the pixel centre", renderer_, describe(method_id))};
  if (reference_id != kNoHit && !reference_covers)
    return {PixelClass::Error,
            fmt::format("reference hit {} where it does not cover the pixel centre", describe(reference_id))};
  if (method_id == kNoHit || reference_id == kNoHit) {
    const std::uint32_t hit = method_id == kNoHit ? reference_id : method_id;
    return {PixelClass::Error, fmt::format("{} covers the pixel centre but the {} missed it", describe(hit),
                                           method_id == kNoHit ? renderer_ : "reference")};
  }

  // Both cover: a tie when their depths agree to float32 precision.
  double gradient_m = 0.0, gradient_r = 0.0;
  const double dm = plane_depth(x, y, method_id, &gradient_m), dr = plane_depth(x, y, reference_id, &gradient_r);
  double vertex_extent = 0.0;
  for (std::uint32_t id : {method_id, reference_id})
    for (std::uint32_t v : scene_.triangles[id]) vertex_extent = std::max(vertex_extent, glm::length(scene_.vertices[v] - local_origin_));
  const double bound = kDepthRelativeBound * std::max(dm, dr) + (gradient_m + gradient_r) * tolerance_.snap_px +
                       kFloatVertexBound * vertex_extent;
  // The renderer's own depth test could not tell the two apart: either is its answer.
  if (frame_tie_slack > 0.0 && std::abs(dm - dr) <= bound + frame_tie_slack) return {PixelClass::DepthTie, ""};
  if (std::abs(dm - dr) <= bound) {
    // Within float32's reach of a tie: the exact order along the pixel-centre ray decides. The
    // method showing the farther surface is an error; coincident surfaces stay a tie, and so does
    // the method showing the exactly nearer one where the float32 ray caster could not tell.
    const auto plane = [&](std::uint32_t id) {
      const Triangle& t = scene_.triangles[id];
      return PlanePoints{scene_.vertices[t[0]], scene_.vertices[t[1]], scene_.vertices[t[2]]};
    };
    if (nearer_plane_along_pixel_ray(view_, x, y, plane(method_id), plane(reference_id)) >= 0)
      return {PixelClass::DepthTie, ""};
    return {PixelClass::Error,
            fmt::format("within the float32 tie bound ({:.3g}) but not coincident: the {} chose {}, and {} is exactly "
                        "nearer along the pixel-centre ray",
                        bound, renderer_, describe(method_id), describe(reference_id))};
  }
  return {PixelClass::Error, fmt::format("both cover the centre; the {} chose {} at depth {:.9g}, reference {} at depth "
                                         "{:.9g} (difference {:.3g} > tie bound {:.3g})",
                                         renderer_, describe(method_id), dm, describe(reference_id), dr, std::abs(dm - dr), bound)};
}

}  // namespace sightline::check
