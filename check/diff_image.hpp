// The picture of a comparison: the reference image dimmed to grey, disagreements coloured by class
// (edge yellow, depth_tie cyan, depth orange, coverage magenta, error red), and each region of disagreement outlined so that even
// a single pixel stands out.
//
// Regions are the 8-connected components of non-agreeing pixels (span flood fill,
// raster/span_fill.hpp). A small region (bounding box up to kRingMaxSide pixels) gets a midpoint
// circle around it, a larger one a box of midpoint lines two pixels outside its bounding box, in
// the colour of its worst class (error over coverage over depth over depth_tie over edge). Outlines are drawn only over
// agreeing pixels: they never hide a disagreement.
#pragma once

#include <cstddef>
#include <vector>

#include "check/pixel_classifier.hpp"
#include <sightline/frame.hpp>

namespace sightline::check {

inline constexpr Rgba8 kEdgeColor{255, 210, 0, 255};
inline constexpr Rgba8 kDepthTieColor{0, 200, 255, 255};
inline constexpr Rgba8 kErrorColor{255, 0, 40, 255};
inline constexpr Rgba8 kDepthColor{255, 120, 0, 255};     // frames from elsewhere: the right surface, depth off
inline constexpr Rgba8 kCoverageColor{230, 0, 230, 255};  // ... a hit on background or the reverse
inline constexpr int kRingMaxSide = 6;

struct DiffImageStats {
  std::size_t regions = 0;  // 8-connected regions of disagreement, each outlined
};

std::vector<Rgba8> make_diff_image(const Frame& reference, const std::vector<PixelClass>& classes,
                                   DiffImageStats* stats = nullptr);

}  // namespace sightline::check
