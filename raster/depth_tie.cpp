// Exact tie-breaking of the z-buffer depth test (raster/depth_tie.hpp).
#include "raster/depth_tie.hpp"

#include <algorithm>
#include <array>

#include <sightline/stats.hpp>

#include "core/exact_predicates.hpp"
#include "raster/plane_groups.hpp"

namespace sightline::raster {
namespace {

// A per-thread memo of pair coplanarity, direct-mapped: an entry counts only for the resolver
// (frame) and the pair it was made for, so a collision or an old frame's entry is recomputed,
// never trusted.
struct PairEntry {
  std::uint64_t resolver = 0;  // serial of the resolver that made it; 0: empty
  std::uint32_t low = 0, high = 0;
  bool coplanar = false;
};
constexpr std::size_t kPairMemoSize = 1024;  // a power of two
thread_local std::array<PairEntry, kPairMemoSize> pair_memo;
std::atomic<std::uint64_t> next_serial{1};

std::size_t memo_slot(std::uint32_t low, std::uint32_t high) {
  return ((low * 0x9E3779B1u) ^ (high * 0x85EBCA77u)) & (kPairMemoSize - 1);
}

}  // namespace

DepthTieResolver::DepthTieResolver(const Scene& scene, const ViewTransform& view, bool exact, const PlaneGroups* planes)
    : scene_(&scene), view_(view), serial_(next_serial.fetch_add(1, std::memory_order_relaxed)), exact_(exact),
      groups_(exact && planes && planes->group.size() == scene.triangles.size() ? planes->group.data() : nullptr) {}

bool DepthTieResolver::coplanar(std::uint32_t a, std::uint32_t b) const {
  const std::uint32_t low = std::min(a, b), high = std::max(a, b);
  PairEntry& entry = pair_memo[memo_slot(low, high)];
  if (entry.resolver == serial_ && entry.low == low && entry.high == high) return entry.coplanar;
  const bool same = exactly_coplanar(*scene_, low, high);
  entry = {serial_, low, high, same};
  return same;
}

bool DepthTieResolver::candidate_wins(std::uint32_t candidate, std::uint32_t stored, int x, int y) const {
  // One plane: the ray meets both at the same point wherever it meets them, so the id rule. A
  // shared plane group says so at once; other pairs are tested (and memoised) here.
  if ((groups_ && groups_[candidate] == groups_[stored]) || coplanar(candidate, stored)) return candidate < stored;
  const auto plane = [&](std::uint32_t id) {
    const Triangle& t = scene_->triangles[id];
    return PlanePoints{scene_->vertices[t[0]], scene_->vertices[t[1]], scene_->vertices[t[2]]};
  };
  PredicateStats stats;
  const int order = nearer_plane_along_pixel_ray(view_, x, y, plane(candidate), plane(stored), &stats);
  if (stats.multiprecision != 0) multiprecision_.fetch_add(stats.multiprecision, std::memory_order_relaxed);
  return order > 0 || (order == 0 && candidate < stored);
}

}  // namespace sightline::raster
