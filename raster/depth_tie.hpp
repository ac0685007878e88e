// The z-buffer depth test with exact tie-breaking: float32 1/w decides wherever it can, and where
// two depths are within its error bound of each other the triangles' planes are compared exactly
// along the pixel-centre ray (core/exact_predicates.hpp). Only surfaces exactly coincident at the
// pixel centre are left to the id rule: the smaller id (the one drawn first) keeps the pixel.
//
// Why 2^-20: each float 1/w is within a few ulps (~2^-22, raster/triangle_setup.hpp) of the exact
// 1/w of its plane at the sample, so depths further apart than 2^-20 * max order the planes as
// exact arithmetic would; it is also the relative term of the check's depth_tie bound
// (check/pixel_classifier.hpp). The reference and every tile kernel apply this one rule.
#pragma once

#include <atomic>
#include <cstdint>

#include <sightline/scene.hpp>
#include <sightline/frame.hpp>
#include "core/view_transform.hpp"

namespace sightline::raster {

struct PlaneGroups;  // raster/plane_groups.hpp

inline constexpr float kDepthTieRelative = 0x1p-20f;

// True when 1/w values a and b (both > 0) are too close for float32 to order them. Exact in
// float: a - b is exact when they are this close (Sterbenz), the scaling by 2^-20 is exact.
inline bool within_depth_tie(float a, float b) {
  const float d = a > b ? a - b : b - a;
  return d <= (a > b ? a : b) * kDepthTieRelative;
}

// The factor a coarse depth bound must be raised by before it may reject: a triangle whose every
// depth is below block_min / (1 + 2^-18) can neither beat nor tie any stored depth.
inline constexpr float kCoarseTieMargin = 1.0f + 0x1p-18f;

// Exact decisions for one frame: the scene's double vertices and the view's pixel-centre rays.
// Safe to share between threads (each keeps its own memo of coplanar pairs, see candidate_wins).
class DepthTieResolver {
 public:
  // exact false: every tie goes to float32's > (a benchmark's measure of what exactness costs).
  // planes: the scene's plane groups, when built (raster/plane_groups.hpp): a tie within a group
  // is decided by the id rule at once. The decisions are the same with or without them.
  DepthTieResolver(const Scene& scene, const ViewTransform& view, bool exact = true, const PlaneGroups* planes = nullptr);
  DepthTieResolver(const DepthTieResolver&) = delete;
  DepthTieResolver& operator=(const DepthTieResolver&) = delete;

  // True when triangle `candidate` should replace `stored` at pixel (x, y): its plane is nearer
  // along the pixel-centre ray, exactly; when both planes meet the ray at the same point, when
  // candidate < stored. Deterministic: a function of its arguments only.
  //
  // Two triangles in exactly one plane tie at every pixel they share and always go to the id rule
  // (the ray test's determinant is exactly zero, which only multiprecision can show); so a pair is
  // first tested for coplanarity, exactly and once per thread and frame (three orientations, the
  // answer memoised), and only pairs in different planes pay the ray test.
  bool candidate_wins(std::uint32_t candidate, std::uint32_t stored, int x, int y) const;

  // True when both triangles are non-degenerate and every vertex of one lies exactly in the
  // other's plane (memoised per thread for this resolver).
  bool coplanar(std::uint32_t a, std::uint32_t b) const;

  // Ray tests that needed multiprecision (Mpzf) so far: the cost coplanar pairs no longer pay.
  std::uint64_t multiprecision_evaluations() const { return multiprecision_.load(std::memory_order_relaxed); }

  bool exact() const { return exact_; }

  // Per triangle, its plane group when the groups were given and ties are exact, else null: two
  // triangles of one group tie by the id rule (what candidate_wins decides for them).
  const std::uint32_t* group_table() const { return groups_; }

 private:
  const Scene* scene_;
  ViewTransform view_;
  std::uint64_t serial_;  // tags this resolver's entries in the per-thread memo
  bool exact_ = true;
  const std::uint32_t* groups_ = nullptr;  // the plane groups' table, when given and ties are exact
  mutable std::atomic<std::uint64_t> multiprecision_{0};
};

// The depth test: does sample depth z (1/w, larger is nearer) of triangle `candidate` replace
// stored depth z_stored of triangle `stored` (kNoHit: nothing drawn, z_stored = 0)?
// *exact_ties counts the tests decided exactly.
inline bool depth_test_wins(float z, float z_stored, std::uint32_t candidate, std::uint32_t stored, int x, int y,
                            const DepthTieResolver& resolver, std::uint64_t* exact_ties) {
  if (stored == kNoHit || !within_depth_tie(z, z_stored) || !resolver.exact()) return z > z_stored;
  ++*exact_ties;
  return resolver.candidate_wins(candidate, stored, x, y);
}

}  // namespace sightline::raster
