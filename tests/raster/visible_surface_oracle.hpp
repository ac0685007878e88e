// The oracle for visible-surface tests: a frame must have zero `error` pixels against the Embree
// ray caster (app/check's exact classification).
#pragma once

#include <gtest/gtest.h>
#include <string>

#include "check/frame_comparison.hpp"
#include "raster/fixed_point.hpp"
#include "raycast/ray_caster.hpp"

namespace sightline::raster::testing {

inline void expect_no_error_pixels(const Scene& scene, const Camera& camera, const Frame& frame, const std::string& what,
                                   int subpixel_bits = kDefaultSubpixelBits) {
  const raycast::RayCaster caster(scene);
  const Frame reference = caster.render(camera);
  const FrameComparison c = check::compare_frames(scene, camera, frame, reference, subpixel_bits, caster.local_origin());
  EXPECT_EQ(c.stats.all().error, 0u) << what << (c.errors.empty() ? "" : ": " + c.errors[0].reason);
  EXPECT_GT(c.stats.covered_reference, 0u) << what;
}

}  // namespace sightline::raster::testing
