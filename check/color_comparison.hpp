// Per-pixel colour error of a compositing renderer (the BSP painter) against the ray-cast
// reference that blends every hit (raycast/all_hits.hpp), for scenes with translucent meshes.
//
// Errors are measured on the 8-bit sRGB output, per channel, in units of one level (1/255). A
// pixel differing by more than one level is explained by an edge when its centre lies within the
// edge tolerance (PixelClassifier::triangle_tolerance_px) of an edge of a triangle either renderer
// drew there (any layer of the method's or of the reference's ray), and by a tie when two
// consecutive layers of the reference are a depth tie (PixelClassifier); anything else is
// "unexplained": a blending or ordering bug.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <sightline/camera.hpp>
#include <sightline/scene.hpp>
#include <sightline/frame.hpp>
#include <sightline/checker.hpp>
#include "raycast/all_hits.hpp"

namespace sightline::check {

// Compares the colour of `method` with `reference` (the caster's composite of the same camera).
// method_layers: what the method drew at each pixel (empty: only its top id is known).
ColorStats compare_colors(const Scene& scene, const Camera& camera, const Frame& method,
                          const std::vector<std::vector<std::uint32_t>>& method_layers, const Frame& reference,
                          const raycast::AllHitsCaster& caster, int subpixel_bits, const glm::dvec3& local_origin);

}  // namespace sightline::check
