// certified_vertex_stars: each vertex's triangles gathered by a counting sort, then the star seen
// along its normal's largest axis first (where a smooth surface's star is seen best), then the
// others.
#include "mesh/vertex_stars_p.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/exact_predicates.hpp"

namespace sightline {
namespace {

// A triangle of the star seen from its vertex: the other two corners, in the triangle's order.
struct Wedge {
  std::uint32_t a, b;
};

// Stars larger than this are left uncertified (their pairs are then tested one by one).
constexpr std::size_t kLargestStar = 64;

struct Point2 {
  double x, y;
};

// The point seen along coordinate axis k (dropped).
Point2 drop(const glm::dvec3& p, int k) {
  if (k == 0) return {p.y, p.z};
  if (k == 1) return {p.z, p.x};
  return {p.x, p.y};
}

int orient(const Point2& a, const Point2& b, const Point2& c) { return orient2d(a.x, a.y, b.x, b.y, c.x, c.y); }

// Every edge from the vertex starts one wedge and ends one: the star is closed, one fan or several.
bool is_closed(std::span<const Wedge> wedges) {
  std::array<std::uint32_t, kLargestStar> starts, ends;
  for (std::size_t i = 0; i < wedges.size(); ++i) starts[i] = wedges[i].a, ends[i] = wedges[i].b;
  std::sort(starts.begin(), starts.begin() + static_cast<std::ptrdiff_t>(wedges.size()));
  std::sort(ends.begin(), ends.begin() + static_cast<std::ptrdiff_t>(wedges.size()));
  return std::equal(starts.begin(), starts.begin() + static_cast<std::ptrdiff_t>(wedges.size()), ends.begin());
}

// Seen along axis k, every wedge turns the same way (none edge-on), and exactly one wedge holds
// the direction of the first wedge's start (each wedge holding its start, not its end). A closed
// star's wedges form cycles, each going round a whole number of times, at least once; one wedge
// there means one cycle going round once: the wedges tile the turn around the vertex.
bool is_one_to_one_along(std::span<const Wedge> wedges, const glm::dvec3& vertex, std::span<const glm::dvec3> positions, int k) {
  const Point2 v = drop(vertex, k);
  int turn = 0;
  for (const Wedge& w : wedges) {
    const int s = orient(v, drop(positions[w.a], k), drop(positions[w.b], k));
    if (s == 0 || (turn != 0 && s != turn)) return false;
    turn = s;
  }
  // The direction is that of a vertex of the star: where a wedge starts or ends at it, the
  // orientation is zero without being computed (an exact zero costs the multiprecision fallback).
  const std::uint32_t r_index = wedges[0].a;
  const Point2 r = drop(positions[r_index], k);
  int holding = 0;
  for (const Wedge& w : wedges) {
    const int from_start = w.a == r_index ? 0 : orient(v, drop(positions[w.a], k), r) * turn;
    if (from_start < 0) continue;
    const int to_end = w.b == r_index ? 0 : orient(v, r, drop(positions[w.b], k)) * turn;
    holding += to_end > 0;
  }
  return holding == 1;
}

bool is_certified(std::span<const Wedge> wedges, const glm::dvec3& vertex, std::span<const glm::dvec3> positions) {
  if (!is_closed(wedges)) return false;
  glm::dvec3 normal(0.0);
  for (const Wedge& w : wedges) normal += glm::cross(positions[w.a] - vertex, positions[w.b] - vertex);
  std::array<int, 3> axes{0, 1, 2};
  const glm::dvec3 size = glm::abs(normal);
  std::sort(axes.begin(), axes.end(), [&](int p, int q) { return size[p] > size[q]; });
  return std::any_of(axes.begin(), axes.end(), [&](int k) { return is_one_to_one_along(wedges, vertex, positions, k); });
}

}  // namespace

std::vector<std::uint8_t> certified_vertex_stars(std::span<const glm::dvec3> positions, std::span<const Triangle> triangles) {
  // Each vertex's triangles: start[v] counts up to the end of v's list, then the fill counts it
  // down to the beginning (so v's list is [start[v], start[v + 1])).
  const std::size_t vertex_count = positions.size();
  std::vector<std::uint32_t> start(vertex_count + 1, 0);
  for (const Triangle& t : triangles)
    for (const std::uint32_t v : t) ++start[v];
  for (std::size_t v = 1; v <= vertex_count; ++v) start[v] += start[v - 1];
  std::vector<std::uint32_t> around(3 * triangles.size());
  for (std::uint32_t t = static_cast<std::uint32_t>(triangles.size()); t-- > 0;)
    for (const std::uint32_t v : triangles[t]) around[--start[v]] = t;

  std::vector<std::uint8_t> certified(vertex_count, 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, vertex_count, 1024), [&](const tbb::blocked_range<std::size_t>& r) {
    std::array<Wedge, kLargestStar> wedges;
    for (std::size_t v = r.begin(); v != r.end(); ++v) {
      const std::size_t size = start[v + 1] - start[v];
      if (size < 3 || size > kLargestStar) continue;
      bool repeated = false;
      for (std::size_t i = 0; i < size; ++i) {
        const Triangle& t = triangles[around[start[v] + i]];
        const int at = t[0] == v ? 0 : t[1] == v ? 1 : 2;
        wedges[i] = {t[(at + 1) % 3], t[(at + 2) % 3]};
        repeated = repeated || wedges[i].a == v || wedges[i].b == v || wedges[i].a == wedges[i].b;
      }
      if (!repeated) certified[v] = is_certified(std::span<const Wedge>(wedges.data(), size), positions[v], positions);
    }
  });
  return certified;
}

}  // namespace sightline
