// Limits that turn impossible work into clear errors before anything large is allocated.
#pragma once

#include <cstdint>
#include <string>

#include "mesh/scene.hpp"

namespace sightline {

// Coordinates may be at most this many times the scene's bounding-box diagonal away from the
// origin. Beyond it a double no longer resolves the geometry to 2^-22 of its size (~4e-7: under a
// thousandth of a pixel for a scene filling a 4K image), and results would silently degrade.
inline constexpr double kMaxOffsetToExtent = 0x1p30;  // ~1.07e9

// Throws Error(subject, ...) when the scene is too far from the origin for its size (see above),
// or has no extent at all.
void check_scene_precision(const Scene& scene, const std::string& subject);

// The memory Sightline allows itself: SIGHTLINE_MEMORY_LIMIT_MB if set, else 80% of physical RAM.
std::uint64_t memory_budget_bytes();

// Throws Error(subject, "needs about N MiB for <what>, more than the M MiB budget") when an
// allocation of `bytes` would exceed memory_budget_bytes(). Call it before allocating.
void check_memory_estimate(std::uint64_t bytes, const std::string& what, const std::string& subject);

}  // namespace sightline
