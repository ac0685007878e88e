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

#include <sightline/camera.hpp>
#include <sightline/scene.hpp>
#include <sightline/frame.hpp>
#include "core/pixel_filter.hpp"
#include "core/reconstruction.hpp"
#include "raster/render_zbuffer.hpp"
#include "core/sample_pattern.hpp"

namespace sightline::raster {

// Renders with a shared pattern (pattern_is_shared(spec.pattern)) and the filter. Throws
// InvalidArgument errors for an invalid filter or z-buffer options, and when the pattern is not
// shared (BudgetExceeded when the memory budget refuses).
// Precondition: validate_camera(camera) passed.
LinearImage render_supersampled_zbuffer(const Scene& scene, const Camera& camera, const SamplingSpec& spec,
                                        const PixelFilter& filter, const ZBufferOptions& options = {},
                                        SupersampleStats* stats = nullptr);

}  // namespace sightline::raster
