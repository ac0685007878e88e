// Classifying a pixel where a renderer and the ray-cast reference chose different triangles.
//
// Classes (decided in this order):
// - edge: the pixel centre lies within the edge tolerance of an edge of either triangle, decided
//   exactly (bsp/exact_geometry.hpp) on the input vertices; or the hit lies on the near/far clip
//   boundary of one of them. The tolerance is the documented snapping bound plus the ray
//   caster's float32 representation bound (see EdgeTolerance).
// - depth_tie: both triangles cover the centre (exact test), their depths there differ by no
//   more than the float32 bound of DepthTieBound, and the method's plane is not exactly farther
//   along the pixel-centre ray (nearer_plane_along_pixel_ray): coincident surfaces, the centre
//   exactly on an intersection line, or the method exactly right where the float32 ray caster
//   could not separate the two. For a frame made elsewhere, also any two surfaces within that
//   bound plus the precision of the renderer's own depth test (a 24-bit window depth buffer ties
//   surfaces centimetres apart at a level's far end).
// - error: anything else; a bug in one of the two renderers. Inside the tie bound that is the
//   method showing the exactly farther surface.
// A hit against a miss is classified the same way, with only one triangle to examine.
#pragma once

#include <cstdint>
#include <string>

#include <sightline/checker.hpp>
#include <sightline/scene.hpp>
#include "core/view_transform.hpp"

namespace sightline::check {

// Edge tolerance in pixels for a triangle:
//   snap = sqrt(2) * 2^-(S+1) * (1 + 2^-10): the farthest a snapped vertex (and so any point of a
//          snapped edge) moves from its exact position, with a margin for the rounding of the
//          projection itself;
//   ray  = f * 2^-22 * (1 + max_v |v - o| / depth_v + |eye - o| / depth_min): the screen-space
//          effect of handing the ray caster float32 vertices and rays relative to its local origin o
//          (four half-ulps of float32), f = focal length in pixels, times float_reach_spread.
// A distorted view's snap term is doubled (its samples are snapped too), and its distances are in
// pixels of the pinhole plane, where it is rasterized.
struct EdgeTolerance {
  double snap_px = 0.0;
  double ray_scale = 0.0;  // f * 2^-22
};

// Depth tie bound at a pixel: |d_a - d_b| <= 2^-20 * max(d_a, d_b)          (float32 1/w and t, a few ulps)
//                                          + (|grad d_a| + |grad d_b|) * snap_px (snapping moves the planes)
//                                          + 2^-22 * max_v |v - o|           (float32 vertices in the caster)
struct Classification {
  PixelClass cls = PixelClass::Agree;
  std::string reason;  // for errors and in reports: what was found
};

// How much farther a float32 error moves the image of the view's widest ray on the pinhole plane
// than the image of a ray 45 degrees off axis, at least 1: max(1, (1 + t)^2 / 4), t the widest ray's
// tangent (widest_ray_tangent). A direction's error e |d| moves its image by up to e (1 + t)^2
// focal pixels; the ray terms below hold to 45 degrees and grow by this past it.
double float_reach_spread(const ViewTransform& view);

class PixelClassifier {
 public:
  // subpixel_bits: the rasterizer's snapping precision. local_origin: the ray caster's.
  PixelClassifier(const Scene& scene, const ViewTransform& view, int subpixel_bits, const glm::dvec3& local_origin);

  // Classifies pixel (x, y) where the method chose `method_id` and the reference `reference_id`
  // (either may be kNoHit; they differ). `frame_tie_slack` (depth units, for frames made
  // elsewhere): how far apart two surfaces can be and still tie in the renderer's own depth test
  // (its depth buffer's precision and its float32 arithmetic); within the tie bound plus that,
  // either surface is the renderer's to choose, and the pixel is a depth tie.
  Classification classify(int x, int y, std::uint32_t method_id, std::uint32_t reference_id, double frame_tie_slack = 0.0) const;

  // For frames made by another renderer: `snap_px` in place of the rasterizer's snapping term, and
  // the float32 error of a renderer transforming world-space vertices (relative to the world
  // origin) added to the ray caster's.
  void use_external_renderer(double snap_px);

  // For frames whose ids are file faces: the edges a polygon's triangles share among themselves
  // (the diagonals Sightline added) are no edges of the frame's surfaces.
  void use_face_edges() { face_edges_ = true; }

  double snap_tolerance_px() const { return tolerance_.snap_px; }
  double triangle_tolerance_px(std::uint32_t id) const;
  bool near_an_edge(int x, int y, std::uint32_t id) const;

  // Depth where the pixel-centre ray meets the triangle's plane (double: a bound, not a decision),
  // and its change per pixel (gradient_px); +inf when the ray is parallel to the plane.
  double plane_depth(int x, int y, std::uint32_t id, double* gradient_px) const;
  // True when the pixel centre is within tolerance of where the near or far plane cuts the triangle.
  bool on_clip_boundary(int x, int y, std::uint32_t id) const;

 private:
  bool inside_its_face(std::uint32_t id, std::uint32_t a, std::uint32_t b) const;

  const Scene& scene_;
  ViewTransform view_;
  glm::dvec3 local_origin_;
  EdgeTolerance tolerance_;
  bool external_ = false;
  bool face_edges_ = false;
  const char* renderer_ = "method";  // who drew the frame, in reasons
};

}  // namespace sightline::check
