// Per-pixel comparison of a renderer's frame with the ray-cast reference frame.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <sightline/checker.hpp>
#include "check/pixel_classifier.hpp"
#include "core/pixel_ray_table.hpp"
#include <sightline/camera.hpp>
#include <sightline/scene.hpp>
#include <sightline/frame.hpp>

namespace sightline::check {

// Compares method and reference frames of the same camera. Throws InternalError when their sizes
// differ. local_origin is the ray caster's (RayCaster's bounding-box centre); `lens` its points for
// a distorted camera (else each classified pixel is undistorted on its own).
FrameComparison compare_frames(const Scene& scene, const Camera& camera, const Frame& method, const Frame& reference,
                               int subpixel_bits, const glm::dvec3& local_origin, std::size_t max_listed_errors = 32,
                               std::shared_ptr<const LensPoints> lens = nullptr);

}  // namespace sightline::check
