// analyze_mesh: degenerate and duplicate triangles, edge topology, unreferenced vertices, volume.
//
// Edges are found by sorting, not by a map: each triangle with three distinct indices gives three
// 64-bit keys (smaller index << 32 | larger index << 1 | direction bit); after one sort, equal
// edges are adjacent and their direction bits tell how they are traversed.
#include "mesh/mesh_report.hpp"

#include <algorithm>
#include <utility>
#include <glm/geometric.hpp>
#include <vector>

#include "mesh/error.hpp"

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

// Counts triangles whose sorted index triple equals an earlier triangle's.
std::size_t count_duplicates(std::span<const Triangle> triangles) {
  std::vector<Triangle> sorted(triangles.begin(), triangles.end());
  for (Triangle& t : sorted) std::sort(t.begin(), t.end());
  std::sort(sorted.begin(), sorted.end());
  std::size_t duplicates = 0;
  for (std::size_t i = 1; i < sorted.size(); ++i)
    if (sorted[i] == sorted[i - 1]) ++duplicates;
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

  // Degenerate triangles, signed volume and referenced vertices.
  std::vector<bool> referenced(positions.size(), false);
  for (const Triangle& t : triangles) {
    SL_CHECK(t[0] < positions.size() && t[1] < positions.size() && t[2] < positions.size());
    for (const std::uint32_t v : t) referenced[v] = true;
    const glm::dvec3& a = positions[t[0]];
    const glm::dvec3& b = positions[t[1]];
    const glm::dvec3& c = positions[t[2]];
    if (has_repeated_index(t) || glm::cross(b - a, c - a) == glm::dvec3(0.0)) {
      ++report.degenerate_triangles;
      continue;
    }
    report.signed_volume += glm::dot(a, glm::cross(b, c)) / 6.0;  // det(a, b, c) / 6
  }
  report.unreferenced_vertices = static_cast<std::size_t>(std::count(referenced.begin(), referenced.end(), false));

  report.duplicate_triangles = count_duplicates(triangles);
  analyze_edges(triangles, report);
  return report;
}

}  // namespace sightline
