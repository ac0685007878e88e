// analyze_mesh: degenerate and duplicate triangles, edge topology, unreferenced vertices, volume.
//
// Edges are found by sorting, not by a map: each triangle with three distinct indices gives three
// 64-bit keys (smaller index << 32 | larger index << 1 | direction bit); after one sort, equal
// edges are adjacent and their direction bits tell how they are traversed.
#include "mesh/mesh_report.hpp"
#include "mesh/self_intersection.hpp"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <limits>
#include <tbb/task_group.h>
#include <utility>
#include <vector>

#include "core/invariant.hpp"

namespace sightline {
namespace {

bool has_repeated_index(const Triangle& t) { return t[0] == t[1] || t[1] == t[2] || t[0] == t[2]; }

// Directed edge a -> b as a key: edges compare equal (key >> 1) whatever their direction.
std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  return a < b ? (std::uint64_t{a} << 32 | std::uint64_t{b} << 1)
               : (std::uint64_t{b} << 32 | std::uint64_t{a} << 1 | 1u);
}

// LSD radix sort, 16 bits per pass, skipping passes in which every key has the same digit
// (edge keys of a mesh with few vertices have empty high digits). O(n) against std::sort's
// O(n log n): it is most of analyze_mesh's time on a 10M-triangle mesh.
void radix_sort(std::vector<std::uint64_t>& keys) {
  std::vector<std::uint64_t> buffer(keys.size());
  std::vector<std::size_t> count(1u << 16);
  for (int shift = 0; shift < 64; shift += 16) {
    std::fill(count.begin(), count.end(), 0);
    for (const std::uint64_t k : keys) ++count[(k >> shift) & 0xFFFFu];
    if (std::find(count.begin(), count.end(), keys.size()) != count.end()) continue;
    std::size_t sum = 0;
    for (std::size_t& c : count) sum += std::exchange(c, sum);
    for (const std::uint64_t k : keys) buffer[count[(k >> shift) & 0xFFFFu]++] = k;
    keys.swap(buffer);
  }
}

// Counts triangles whose sorted index triple equals an earlier triangle's. Below 2^21 vertices a
// triple packs into one 64-bit key for the radix sort (a 100k-triangle scan: 1 ms against 3.5 ms
// for std::sort of the triples).
std::size_t count_duplicates(std::span<const Triangle> triangles, std::size_t vertex_count) {
  const auto sorted_triple = [](Triangle t) {
    std::sort(t.begin(), t.end());
    return t;
  };
  std::size_t duplicates = 0;
  if (vertex_count <= (std::size_t{1} << 21)) {
    std::vector<std::uint64_t> keys;
    keys.reserve(triangles.size());
    for (const Triangle& t : triangles) {
      const Triangle s = sorted_triple(t);
      keys.push_back(std::uint64_t{s[0]} << 42 | std::uint64_t{s[1]} << 21 | s[2]);
    }
    radix_sort(keys);
    for (std::size_t i = 1; i < keys.size(); ++i) duplicates += keys[i] == keys[i - 1];
    return duplicates;
  }
  std::vector<Triangle> sorted;
  sorted.reserve(triangles.size());
  for (const Triangle& t : triangles) sorted.push_back(sorted_triple(t));
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 1; i < sorted.size(); ++i) duplicates += sorted[i] == sorted[i - 1];
  return duplicates;
}

void analyze_edges(std::span<const Triangle> triangles, MeshReport& report) {
  std::vector<std::uint64_t> keys;
  keys.reserve(3 * triangles.size());
  for (const Triangle& t : triangles) {
    if (has_repeated_index(t)) continue;
    keys.push_back(edge_key(t[0], t[1]));
    keys.push_back(edge_key(t[1], t[2]));
    keys.push_back(edge_key(t[2], t[0]));
  }
  radix_sort(keys);

  std::size_t edges = 0;
  for (std::size_t i = 0; i < keys.size();) {
    // One group per undirected edge; keys sort backward-traversals (bit 1) after forward ones.
    std::size_t j = i;
    std::size_t backward = 0;
    for (; j < keys.size() && (keys[j] >> 1) == (keys[i] >> 1); ++j) backward += keys[j] & 1u;
    const std::size_t incident = j - i;
    ++edges;
    if (incident == 1)
      ++report.boundary_edges;
    else if (incident > 2)
      ++report.nonmanifold_edges;
    else if (backward != 1)
      ++report.inconsistent_edges;
    i = j;
  }
  report.closed = edges > 0 && report.boundary_edges == 0 && report.nonmanifold_edges == 0;
  report.consistently_oriented = report.inconsistent_edges == 0;
}

}  // namespace

MeshReport analyze_mesh(std::span<const glm::dvec3> positions, std::span<const Triangle> triangles) {
  // Edge keys hold an index in 31 bits (readers keep meshes below 2^31 vertices).
  SL_CHECK(positions.size() < (std::size_t{1} << 31));
  MeshReport report;
  report.triangles = triangles.size();

  // The volume (about the origin, as usual for open meshes) is summed about the centre p of the
  // mesh's box and moved back: det(a, b, c) = det(a-p, b-p, c-p) + p . ((b-a) x (c-a)). Summed
  // directly, det(a, b, c) of vertices far from the origin cancels catastrophically (a unit box
  // at 1e6 loses every digit), and a wrong sign would cull the faces that are in fact visible;
  // for a closed, consistently oriented mesh the area vectors sum to zero and no correction is
  // needed.
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const Triangle& t : triangles) {
    SL_CHECK(t[0] < positions.size() && t[1] < positions.size() && t[2] < positions.size());
    for (const std::uint32_t v : t) {
      lo = glm::min(lo, positions[v]);
      hi = glm::max(hi, positions[v]);
    }
  }
  const glm::dvec3 centre = triangles.empty() ? glm::dvec3(0.0) : 0.5 * (lo + hi);
  double magnitude = 0.0;       // sum of |det| / 6 about p: scales the rounding error of the sum
  glm::dvec3 area_vectors(0.0);  // sum of (b-a) x (c-a)

  // The duplicates and the edges on one core while this one sums the volume (each part writes its
  // own fields of the report).
  tbb::task_group topology;
  topology.run([&] {
    report.duplicate_triangles = count_duplicates(triangles, positions.size());
    analyze_edges(triangles, report);
  });
  // Degenerate triangles, signed volume and referenced vertices.
  std::vector<bool> referenced(positions.size(), false);
  for (const Triangle& t : triangles) {
    for (const std::uint32_t v : t) referenced[v] = true;
    const glm::dvec3& a = positions[t[0]];
    const glm::dvec3& b = positions[t[1]];
    const glm::dvec3& c = positions[t[2]];
    const glm::dvec3 area_vector = glm::cross(b - a, c - a);
    if (has_repeated_index(t) || area_vector == glm::dvec3(0.0)) {
      ++report.degenerate_triangles;
      continue;
    }
    const double det = glm::dot(a - centre, glm::cross(b - centre, c - centre));
    report.signed_volume += det / 6.0;
    magnitude += std::abs(det) / 6.0;
    area_vectors += area_vector;
  }
  // A volume lost in the rounding of its terms has no trustworthy sign: report it as zero (the
  // mesh is then not treated as a solid and nothing is culled). Each term is within ~4 ulp, the
  // sum adds one rounding per term.
  if (std::abs(report.signed_volume) <= 8.0 * static_cast<double>(triangles.size() + 1) *
                                            std::numeric_limits<double>::epsilon() * magnitude)
    report.signed_volume = 0.0;
  report.unreferenced_vertices = static_cast<std::size_t>(std::count(referenced.begin(), referenced.end(), false));

  topology.wait();
  // Closed and consistently oriented: the area vectors sum to zero exactly, so only their
  // rounding noise would be added.
  if (!(report.closed && report.consistently_oriented)) report.signed_volume += glm::dot(centre, area_vectors) / 6.0;
  // Only a solid can be culled, and only an embedded one exactly.
  if (is_solid(report))
    report.self_intersection = find_self_intersection(positions, triangles);
  return report;
}

}  // namespace sightline
