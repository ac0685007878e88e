// Reconstruction of an image from visibility samples, shared by the supersampling paths (the
// z-buffer's in raster/supersample.hpp, the ray caster's in raycast/supersample_raycast.hpp):
// the linear image they accumulate, the taps through which a sample reaches its neighbouring
// pixels' filters, and the shades the samples take.
#pragma once

#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include <sightline/camera.hpp>
#include <sightline/frame.hpp>
#include <sightline/scene.hpp>
#include "core/pixel_filter.hpp"
#include <sightline/stats.hpp>

namespace sightline {

// Shade of every primitive as seen from the eye (linear RGB), and the background.
std::vector<glm::dvec3> primitive_shades(const Scene& scene, const Camera& camera);

// Pixel p takes the sample of pixel p + (dx, dy) with weight w.
struct SampleTap {
  int dx = 0, dy = 0;
  double w = 0.0;
};

// The taps of a sample at `offset` inside its pixel for the filter (w != 0 only).
std::vector<SampleTap> sample_taps(const PixelFilter& filter, glm::dvec2 offset);

// The image's colours into a frame's colour buffer, as linear float (sizes must match).
void write_linear_colors(const LinearImage& image, Frame& frame);

}  // namespace sightline
