// Supersampling with samples drawn per pixel (jitter, random; any pattern works): one Embree ray
// per sample through its exact sub-pixel position, then the reconstruction filter across pixel
// borders as in raster/supersample.hpp. Why rays: a per-pixel pattern has no sample index shared
// by all pixels, so it cannot be one z-buffer frame per index; the ray caster takes any position.
//
// Rows are done in bands of 16: the samples of the band's rows and of the rows the filter reaches
// are cast (on all threads), then each pixel gathers its neighbours' samples, so the result is a
// pure function of the scene, camera, pattern and seed.
#pragma once

#include "mesh/camera.hpp"
#include "mesh/scene.hpp"
#include "raster/pixel_filter.hpp"
#include "raster/sample_pattern.hpp"
#include "raster/supersample.hpp"
#include "raycast/ray_caster.hpp"

namespace sightline::raycast {

// Renders with any pattern and the filter. Throws Error for an invalid filter.
// Precondition: validate_camera(camera) passed; the caster was built from this scene.
raster::LinearImage render_supersampled_raycast(const Scene& scene, const RayCaster& caster, const Camera& camera,
                                                const raster::SamplingSpec& spec, const raster::PixelFilter& filter,
                                                raster::SupersampleStats* stats = nullptr);

}  // namespace sightline::raycast
