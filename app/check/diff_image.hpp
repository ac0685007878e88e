// The picture of a comparison: the reference image dimmed to grey, disagreements coloured by class
// (edge yellow, depth_tie cyan, error red).
#pragma once

#include <vector>

#include "app/check/pixel_classifier.hpp"
#include "raster/frame.hpp"

namespace sightline::check {

inline constexpr Rgba8 kEdgeColor{255, 210, 0, 255};
inline constexpr Rgba8 kDepthTieColor{0, 200, 255, 255};
inline constexpr Rgba8 kErrorColor{255, 0, 40, 255};

std::vector<Rgba8> make_diff_image(const Frame& reference, const std::vector<PixelClass>& classes);

}  // namespace sightline::check
