// The check of a frame made by another renderer (Checker::check_frame; the classes are in
// sightline/frame_check.hpp): its stored depth read by check/stored_depth.hpp, every pixel judged
// against the ray-cast reference with check/pixel_classifier.hpp's exact tests.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include <sightline/camera.hpp>
#include <sightline/frame.hpp>
#include <sightline/frame_check.hpp>
#include <sightline/scene.hpp>

#include "core/pixel_ray_table.hpp"
#include "raycast/all_hits.hpp"

namespace sightline::check {

struct ExternalFrameInputs {
  const Scene& scene;
  const Camera& camera;
  const Frame& reference;          // the ray-cast reference of `camera`
  glm::dvec3 local_origin{0.0};    // the reference ray caster's
  // Every triangle on a pixel-centre ray, for depth-only frames (called once, for them only).
  std::function<const raycast::AllHitsCaster&()> all_hits;
  // A distorted camera's undistorted points (else each judged pixel is undistorted on its own).
  std::shared_ptr<const LensPoints> lens = nullptr;
};

// Throws Error(InvalidArgument, subject, ...) for a frame of the wrong size, without depth or ids,
// with ids beyond the scene, or with depth the convention cannot read (check/stored_depth.hpp).
FrameCheck check_external_frame(const ExternalFrameInputs& inputs, const ExternalFrame& frame,
                                const FrameConvention& convention, const std::string& subject, std::size_t max_listed);

// Distance in pixels from the centre of pixel (x, y) to the nearest edge of the triangle's
// projection; +inf when a vertex is not in front of the near plane. Through a lens, from the
// pixel's sample on the pinhole plane (ViewTransform::pixel_sample), in that plane's pixels.
double edge_distance_px(const Scene& scene, const ViewTransform& view, int x, int y, std::uint32_t id);

}  // namespace sightline::check
