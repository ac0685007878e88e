// Supersampling with samples drawn per pixel (jitter, random; any pattern works): one Embree ray
// per sample through its exact sub-pixel position, then the reconstruction filter across pixel
// borders as in raster/supersample.hpp. Why rays: a per-pixel pattern has no sample index shared
// by all pixels, so it cannot be one z-buffer frame per index; the ray caster takes any position.
//
// Rows are done in bands of 16: the samples of the band's rows and of the rows the filter reaches
// are cast (on all threads), then each pixel gathers its neighbours' samples, so the result is a
// pure function of the scene, camera, pattern and seed.
#pragma once

#include <sightline/camera.hpp>
#include <sightline/scene.hpp>
#include "core/pixel_filter.hpp"
#include "core/sample_pattern.hpp"
#include "core/reconstruction.hpp"
#include "raycast/ray_caster.hpp"

namespace sightline::raycast {

// Renders with any pattern and the filter. Throws an InvalidArgument Error for an invalid filter.
// Precondition: validate_camera(camera) passed; the caster was built from this scene.
LinearImage render_supersampled_raycast(const Scene& scene, const RayCaster& caster, const Camera& camera,
                                                const SamplingSpec& spec, const PixelFilter& filter,
                                                SupersampleStats* stats = nullptr, MemoryLedger* ledger = nullptr);

}  // namespace sightline::raycast
