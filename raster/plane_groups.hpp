// Triangles in exactly one plane, grouped once per scene, so that a depth tie between two of them
// (which exact arithmetic always gives to the id rule) costs an integer compare.
//
// Candidates are bucketed by their plane rounded in double (unit normal with its largest
// component positive, and offset relative to the scene's size, each to 2^-20), then each is
// checked exactly against the first few triangles of its bucket that started a group. So equal
// groups mean exactly one plane; different groups mean nothing (two coplanar triangles whose
// rounded planes straddle a bucket boundary, or a bucket with many near-planes, keep their own),
// and the tie resolver then decides the pair as before. Degenerate triangles are never grouped.
#pragma once

#include <cstdint>
#include <vector>

#include <sightline/scene.hpp>

namespace sightline::raster {

struct PlaneGroups {
  std::vector<std::uint32_t> group;  // per triangle: its group (a triangle's own id when alone)
  std::uint64_t grouped = 0;         // triangles in a group with another
};

// O(n log n) plus one exact coplanarity test per triangle and group tried (at most kMaxGroupsTried
// in a bucket), 16 bytes a triangle while it sorts. Deterministic: the same groups at any thread
// count. The engine builds them once a frame meets 16,384 ties, for scenes up to 4M triangles
// (engine/renderer.cpp: note_depth_ties).
PlaneGroups build_plane_groups(const Scene& scene);

inline constexpr int kMaxGroupsTried = 8;

// Both triangles non-degenerate and every vertex of `b` exactly on the plane of `a`.
bool exactly_coplanar(const Scene& scene, std::uint32_t a, std::uint32_t b);

}  // namespace sightline::raster
