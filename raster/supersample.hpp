// Post-filtering: supersampling with a reconstruction filter that reaches across pixel borders.
//
// Each sample at image position s (pixel units) adds filter(s - c_p) * colour to every pixel p
// whose filter it falls in (c_p = p + (0.5, 0.5)), and the pixel is divided by the sum of the
// weights it received (so the image border and any pattern are normalised; raster/pixel_filter.hpp).
//
// Visibility for patterns shared by all pixels (center, grid, halton) comes from the z-buffer:
// one full frame per sample index, rendered from the scene sheared in view space so that the
// sample position lands on the pixel centre (x_v += w * shift: a pure sub-pixel translation of
// the image that keeps linear depth, the winding and the fill rule), and filtered by gathering
// (each pixel reads its neighbours' samples; no two tasks write one pixel). The one-sample centre
// pattern renders the unsheared scene, so it is the aliased z-buffer image bit for bit. Patterns
// drawn per pixel (jitter, random) need a ray per sample: raycast/supersample_raycast.hpp.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "mesh/camera.hpp"
#include "mesh/scene.hpp"
#include "raster/frame.hpp"
#include "raster/pixel_filter.hpp"
#include "raster/render_zbuffer.hpp"
#include "raster/sample_pattern.hpp"

namespace sightline::raster {

// A linear-RGB image (double), the currency of anti-aliasing and its error measures.
struct LinearImage {
  int width = 0, height = 0;
  std::vector<glm::dvec3> color;
};

struct SupersampleStats {
  int frames = 0;                 // z-buffer frames rendered (shared patterns)
  std::uint64_t samples = 0;      // visibility samples taken
  double visibility_ms = 0.0;     // rendering / ray casting
  double filter_ms = 0.0;         // weighting and normalising
};

// Shade of every primitive as seen from the eye (linear RGB), and the background.
std::vector<glm::dvec3> primitive_shades(const Scene& scene, const Camera& camera);

// Pixel p takes the sample of pixel p + (dx, dy) with weight w.
struct SampleTap {
  int dx = 0, dy = 0;
  double w = 0.0;
};

// The taps of a sample at `offset` inside its pixel for the filter (w != 0 only).
std::vector<SampleTap> sample_taps(const PixelFilter& filter, glm::dvec2 offset);

// Renders with a shared pattern (pattern_is_shared(spec.pattern)) and the filter. Throws Error
// for an invalid filter or z-buffer options, and when the pattern is not shared.
// Precondition: validate_camera(camera) passed.
LinearImage render_supersampled_zbuffer(const Scene& scene, const Camera& camera, const SamplingSpec& spec,
                                        const PixelFilter& filter, const ZBufferOptions& options = {},
                                        SupersampleStats* stats = nullptr);

// Linear -> sRGB8 colours into a frame's colour buffer (sizes must match).
void write_linear_colors(const LinearImage& image, Frame& frame);

}  // namespace sightline::raster
