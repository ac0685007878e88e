#include "raster/plane_groups.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include "core/exact_predicates.hpp"

namespace sightline::raster {
namespace {

struct Keyed {
  std::uint64_t key;
  std::uint32_t triangle;
  bool operator<(const Keyed& o) const { return key != o.key ? key < o.key : triangle < o.triangle; }
};

constexpr std::uint64_t kNoKey = ~std::uint64_t{0};

std::uint64_t mix(std::uint64_t h, std::int64_t v) {
  h ^= static_cast<std::uint64_t>(v) + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
  return h * 0xBF58476D1CE4E5B9ull;
}

// The triangle's plane rounded: unit normal (largest component positive) and offset / scale, each
// to 2^-20. kNoKey for a triangle without a plane in double.
std::uint64_t plane_key(const Scene& scene, std::uint32_t t, double scale) {
  const Triangle& tri = scene.triangles[t];
  const glm::dvec3 &a = scene.vertices[tri[0]], &b = scene.vertices[tri[1]], &c = scene.vertices[tri[2]];
  glm::dvec3 n = glm::cross(b - a, c - a);
  const double length = glm::length(n);
  if (!(length > 0.0) || !std::isfinite(length)) return kNoKey;
  n /= length;
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(n[i]) > std::abs(n[k])) k = i;
  if (n[k] < 0.0) n = -n;
  const double d = glm::dot(n, a) / scale;
  constexpr double kQuantum = 0x1p20;
  std::uint64_t h = 0x2545F4914F6CDD1Dull;
  for (const double v : {n.x, n.y, n.z, d}) h = mix(h, std::llround(v * kQuantum));
  return h == kNoKey ? h - 1 : h;
}

}  // namespace

bool exactly_coplanar(const Scene& scene, std::uint32_t a, std::uint32_t b) {
  const Triangle& ta = scene.triangles[a];
  const Triangle& tb = scene.triangles[b];
  const glm::dvec3 &a0 = scene.vertices[ta[0]], &a1 = scene.vertices[ta[1]], &a2 = scene.vertices[ta[2]];
  const glm::dvec3 &b0 = scene.vertices[tb[0]], &b1 = scene.vertices[tb[1]], &b2 = scene.vertices[tb[2]];
  if (collinear(a0, a1, a2) || collinear(b0, b1, b2)) return false;
  return orient3d(a0, a1, a2, b0) == 0 && orient3d(a0, a1, a2, b1) == 0 && orient3d(a0, a1, a2, b2) == 0;
}

PlaneGroups build_plane_groups(const Scene& scene) {
  const std::size_t n = scene.triangles.size();
  PlaneGroups g;
  g.group.resize(n);
  double scale = 1.0;
  if (!scene.bounds.empty())
    for (int i = 0; i < 3; ++i) scale = std::max({scale, std::abs(scene.bounds.min[i]), std::abs(scene.bounds.max[i])});
  std::vector<Keyed> keyed(n);
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t t) {
    g.group[t] = static_cast<std::uint32_t>(t);
    keyed[t] = {plane_key(scene, static_cast<std::uint32_t>(t), scale), static_cast<std::uint32_t>(t)};
  });
  tbb::parallel_sort(keyed.begin(), keyed.end());
  std::vector<std::uint32_t> starts;  // triangles that started a group in this bucket
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while (j < n && keyed[j].key == keyed[i].key) ++j;
    if (keyed[i].key != kNoKey && j - i > 1) {
      starts.clear();
      for (std::size_t k = i; k < j; ++k) {  // ascending ids: a group is named by its smallest
        const std::uint32_t t = keyed[k].triangle;
        bool joined = false;
        for (const std::uint32_t s : starts)
          if (exactly_coplanar(scene, s, t)) {
            g.group[t] = s;
            joined = true;
            break;
          }
        if (!joined && starts.size() < kMaxGroupsTried && !collinear(scene.vertices[scene.triangles[t][0]],
                                                                       scene.vertices[scene.triangles[t][1]],
                                                                       scene.vertices[scene.triangles[t][2]]))
          starts.push_back(t);
      }
    }
    i = j;
  }
  std::vector<std::uint32_t> members(n, 0);
  for (std::size_t t = 0; t < n; ++t) ++members[g.group[t]];
  for (std::size_t t = 0; t < n; ++t) g.grouped += members[g.group[t]] > 1;
  return g;
}

}  // namespace sightline::raster
