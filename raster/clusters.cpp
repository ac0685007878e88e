#include "raster/clusters.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include "core/morton.hpp"

namespace sightline::raster {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// Rounding error of facing() and of a computed normal's direction, in units of eps times
// |e1| |e2| / |e1 x e2| of the triangle (about 10 at most for either; 32 to spare).
constexpr double kRoundingFactor = 32.0;
// A triangle thinner than this (|e1| |e2| / |e1 x e2|) leaves its cluster without a cone.
constexpr double kMaxSliverness = 1e6;

float round_down(double x) {
  float f = static_cast<float>(x);
  return static_cast<double>(f) > x ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}

float round_up(double x) {
  float f = static_cast<float>(x);
  return static_cast<double>(f) < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

glm::dvec3 centroid(const Scene& scene, const Triangle& t) {
  return (scene.vertices[t[0]] + scene.vertices[t[1]] + scene.vertices[t[2]]) / 3.0;
}

// The primitive ids grouped by mesh (Scene::triangle_mesh, which the set-up's culling reads, not
// the meshes' triangle ranges), each group along the Morton curve of its centroids; begin[m] is
// where mesh m's group starts (begin[meshes] = the triangle count).
std::vector<std::uint32_t> curve_order(const Scene& scene, std::vector<std::uint32_t>& begin) {
  const std::size_t triangles = scene.triangles.size(), meshes = scene.meshes.size();
  begin.assign(meshes + 1, 0);
  for (const std::uint32_t m : scene.triangle_mesh) ++begin[m + 1];
  for (std::size_t m = 0; m < meshes; ++m) begin[m + 1] += begin[m];
  std::vector<std::uint32_t> order(triangles), cursor(begin.begin(), begin.end() - 1);
  for (std::uint32_t id = 0; id < triangles; ++id) order[cursor[scene.triangle_mesh[id]]++] = id;
  // Orders one mesh's ids; large meshes use threads within, small ones are ordered one per task
  // (a scene of thousands of small meshes would otherwise pay a parallel sort per mesh).
  constexpr std::uint32_t kSmallMesh = 8192;
  const auto order_mesh = [&](std::size_t m, std::vector<std::uint64_t>& keys) {
    std::uint32_t* ids = order.data() + begin[m];
    const std::uint32_t n = begin[m + 1] - begin[m];
    if (n == 0) return;
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (std::uint32_t i = 0; i < n; ++i) {
      const glm::dvec3 c = centroid(scene, scene.triangles[ids[i]]);
      lo = glm::min(lo, c);
      hi = glm::max(hi, c);
    }
    const glm::dvec3 extent = hi - lo;
    const double cell = std::max({extent.x, extent.y, extent.z}) / 1023.0;
    const double per_cell = cell > 0.0 ? 1.0 / cell : 0.0;
    keys.resize(n);
    const auto key_of = [&](std::uint32_t i) {
      const glm::dvec3 q = (centroid(scene, scene.triangles[ids[i]]) - lo) * per_cell;
      const auto quantize = [](double v) { return static_cast<std::uint32_t>(std::clamp(v, 0.0, 1023.0)); };
      const std::uint64_t code = morton_30(quantize(q.x), quantize(q.y), quantize(q.z));
      keys[i] = code << 32 | ids[i];  // unique keys: the order does not depend on the sort
    };
    if (n < kSmallMesh) {
      for (std::uint32_t i = 0; i < n; ++i) key_of(i);
      std::sort(keys.begin(), keys.end());
    } else {
      tbb::parallel_for(std::uint32_t{0}, n, key_of);
      tbb::parallel_sort(keys.begin(), keys.end());
    }
    for (std::uint32_t i = 0; i < n; ++i) ids[i] = static_cast<std::uint32_t>(keys[i]);
  };
  std::vector<std::uint64_t> keys;
  for (std::size_t m = 0; m < meshes; ++m)
    if (begin[m + 1] - begin[m] >= kSmallMesh) order_mesh(m, keys);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, meshes, 16), [&](const tbb::blocked_range<std::size_t>& r) {
    std::vector<std::uint64_t> local;
    for (std::size_t m = r.begin(); m < r.end(); ++m)
      if (begin[m + 1] - begin[m] < kSmallMesh) order_mesh(m, local);
  });
  return order;
}

// How many 64-bit words the sorted indices v[0..n) touch (index i: bit i % 64 of word i / 64).
std::uint32_t words_spanned(const std::uint32_t* v, std::size_t n) {
  std::uint32_t words = n == 0 ? 0 : 1;
  for (std::size_t i = 1; i < n; ++i) words += v[i] / 64 != v[i - 1] / 64;
  return words;
}

// Writes the sorted indices v[0..n) as words_spanned(v, n) words from `out`.
void write_words(const std::uint32_t* v, std::size_t n, IdWord* out) {
  if (n == 0) return;
  *out = {0, v[0] / 64};
  for (std::size_t i = 0; i < n; ++i) {
    if (v[i] / 64 != out->word) *++out = {0, v[i] / 64};
    out->bits |= std::uint64_t{1} << (v[i] % 64);
  }
}

// Box and cone of normals of the triangles `ids` (sorted in place).
void describe(const Scene& scene, std::uint32_t* ids, std::uint32_t count, Cluster& c) {
  std::sort(ids, ids + count);
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  glm::dvec3 sum(0.0);
  double sliverness = 1.0;  // max |e1| |e2| / |e1 x e2|
  bool has_cone = true;
  glm::dvec3 unit_normal[kClusterSize];
  for (std::uint32_t k = 0; k < count; ++k) {
    const Triangle& t = scene.triangles[ids[k]];
    const glm::dvec3 &p0 = scene.vertices[t[0]], &p1 = scene.vertices[t[1]], &p2 = scene.vertices[t[2]];
    lo = glm::min(lo, glm::min(p0, glm::min(p1, p2)));
    hi = glm::max(hi, glm::max(p0, glm::max(p1, p2)));
    const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0, n = glm::cross(e1, e2);
    const double area2 = glm::length(n), spread = glm::length(e1) * glm::length(e2);
    if (!(area2 > 0.0) || !(spread <= kMaxSliverness * area2)) {
      has_cone = false;
      continue;
    }
    sliverness = std::max(sliverness, spread / area2);
    unit_normal[k] = n / area2;
    sum += unit_normal[k];
  }
  for (int i = 0; i < 3; ++i) {
    c.box_min[i] = round_down(lo[i]);
    c.box_max[i] = round_up(hi[i]);
  }
  c.cone_cos = -1.0f;
  c.cone_sin = 1.0f;
  c.facing_slack = 0.0f;
  const double sum_length = glm::length(sum);
  if (!has_cone || !(sum_length > 1e-3 * count)) {
    c.axis[0] = c.axis[1] = c.axis[2] = 0.0f;
    return;
  }
  for (int i = 0; i < 3; ++i) c.axis[i] = static_cast<float>(sum[i] / sum_length);
  // The half angle against the stored axis exactly as the frame test normalizes it.
  const glm::dvec3 axis = glm::normalize(glm::dvec3(c.axis[0], c.axis[1], c.axis[2]));
  double half_angle = 0.0;
  for (std::uint32_t k = 0; k < count; ++k)
    half_angle = std::max(half_angle, std::acos(std::clamp(glm::dot(axis, unit_normal[k]), -1.0, 1.0)));
  // The computed normals' directions may be off by about eps * sliverness radians.
  half_angle += kRoundingFactor * kEps * sliverness + 1e-9;
  if (half_angle >= 0.5 * std::acos(-1.0) - 1e-6) return;
  c.cone_cos = round_down(std::cos(half_angle));
  c.cone_sin = round_up(std::sin(half_angle));
  c.facing_slack = round_up(kRoundingFactor * kEps * sliverness);
}

struct Sphere {
  glm::dvec3 centre;
  glm::dvec3 half;  // the box's half extents
  double radius;    // of a sphere holding the box
};

Sphere sphere_of(const Cluster& c) {
  const glm::dvec3 lo(c.box_min[0], c.box_min[1], c.box_min[2]), hi(c.box_max[0], c.box_max[1], c.box_max[2]);
  const glm::dvec3 half = 0.5 * (hi - lo);
  return {0.5 * (lo + hi), half, glm::length(half) * (1.0 + 1e-12)};
}

// The six planes of the view, as w . (p - eye) + b < 0 outside, computed once per frame.
struct ViewPlanes {
  glm::dvec3 eye;
  glm::dvec3 w[6];
  double b[6], w_length[6];
};

ViewPlanes view_planes(const ViewTransform& v) {
  ViewPlanes p;
  p.eye = v.eye;
  // Two pixels beyond the image's edges: no snapped vertex there can reach a pixel centre.
  const double mx = 1.0 + 4.0 / v.width, my = 1.0 + 4.0 / v.height;
  p.w[0] = v.clip_x_axis() + mx * v.forward;
  p.w[1] = -v.clip_x_axis() + mx * v.forward;
  p.w[2] = v.clip_y_axis() + my * v.forward;
  p.w[3] = -v.clip_y_axis() + my * v.forward;
  p.w[4] = v.forward;   // nearer than the near plane
  p.w[5] = -v.forward;  // beyond the far plane
  for (int i = 0; i < 4; ++i) p.b[i] = 0.0;
  p.b[4] = -v.near;
  p.b[5] = v.far;
  for (int i = 0; i < 6; ++i) p.w_length[i] = glm::length(p.w[i]);
  return p;
}

// True when, for one plane, w . (p - eye) + b < 0 at every point p of the box, with room for
// rounding.
bool outside(const Sphere& s, const ViewPlanes& p) {
  const glm::dvec3 offset = s.centre - p.eye;
  const double reach = glm::length(offset) + s.radius;
  for (int i = 0; i < 6; ++i) {
    const glm::dvec3& w = p.w[i];
    const double highest = glm::dot(w, offset) + std::abs(w.x) * s.half.x + std::abs(w.y) * s.half.y + std::abs(w.z) * s.half.z + p.b[i];
    if (highest < -1e-9 * (p.w_length[i] * reach + std::abs(p.b[i]))) return true;
  }
  return false;
}

// Which way every triangle of the cluster faces the eye, for sure.
struct ConeSides {
  bool away = false;     // facing() < 0 for all: culled as back faces
  bool towards = false;  // facing() > 0 for all: culled as front faces
};

ConeSides cone_sides(const Sphere& s, const Cluster& c, const glm::dvec3& eye) {
  if (!(c.cone_cos > 0.0f)) return {};
  // For p in the sphere (centre C, radius r) and unit normals n within angle theta of axis a,
  // n . (p - eye) >= |d| cos(phi + theta) - r with d = C - eye and phi the angle between d and a
  // (and the same with -a for -n). facing() is n . (eye - p0), unnormalized; its rounding needs
  // the margin facing_slack |p0 - eye| (see describe).
  const glm::dvec3 d = s.centre - eye;
  const glm::dvec3 axis = glm::normalize(glm::dvec3(c.axis[0], c.axis[1], c.axis[2]));
  const double along = glm::dot(d, axis) * c.cone_cos, across = glm::length(glm::cross(d, axis)) * c.cone_sin + s.radius;
  const double margin = (glm::length(d) + s.radius) * (static_cast<double>(c.facing_slack) + 1e-9);
  return {along - across > margin, -along - across > margin};
}

bool turned_away(const ConeSides& sides, CulledFaces culled) {
  return (culled == CulledFaces::Back && sides.away) || (culled == CulledFaces::Front && sides.towards);
}

bool turned_towards(const ConeSides& sides, CulledFaces culled) {
  return (culled == CulledFaces::Back && sides.towards) || (culled == CulledFaces::Front && sides.away);
}

}  // namespace

bool cluster_outside_view(const Cluster& c, const ViewTransform& v) { return outside(sphere_of(c), view_planes(v)); }

bool cluster_turned_away(const Cluster& c, const glm::dvec3& eye, CulledFaces culled) {
  return turned_away(cone_sides(sphere_of(c), c, eye), culled);
}

bool cluster_turned_towards(const Cluster& c, const glm::dvec3& eye, CulledFaces culled) {
  return turned_towards(cone_sides(sphere_of(c), c, eye), culled);
}

ClusterSet build_clusters(const Scene& scene) {
  ClusterSet set;
  set.triangle_count = scene.triangles.size();
  set.mesh_count = scene.meshes.size();
  std::vector<std::uint32_t> begin;
  std::vector<std::uint32_t> order = curve_order(scene, begin);
  // Clusters mesh by mesh: consecutive kClusterSize stretches of each mesh's curve.
  std::vector<std::uint32_t> first;  // into order
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    for (std::uint32_t i = begin[m]; i < begin[m + 1]; i += kClusterSize) {
      Cluster c{};
      c.mesh = static_cast<std::uint32_t>(m);
      c.triangle_count = std::min(kClusterSize, begin[m + 1] - i);
      first.push_back(i);
      set.clusters.push_back(c);
    }
  }
  const std::size_t count = set.clusters.size();
  std::vector<std::uint32_t> words_of(count + 1, 0), vertex_words_of(count + 1, 0);
  std::vector<std::vector<std::uint32_t>> blocks_of(count);  // sorted vertex blocks
  tbb::parallel_for(std::size_t{0}, count, [&](std::size_t k) {
    Cluster& c = set.clusters[k];
    std::uint32_t* ids = order.data() + first[k];
    describe(scene, ids, c.triangle_count, c);
    words_of[k + 1] = words_spanned(ids, c.triangle_count);  // ids are sorted
    std::vector<std::uint32_t>& blocks = blocks_of[k];
    for (std::uint32_t i = 0; i < c.triangle_count; ++i)
      for (const std::uint32_t v : scene.triangles[ids[i]]) blocks.push_back(v / kVertexBlock);
    std::sort(blocks.begin(), blocks.end());
    blocks.erase(std::unique(blocks.begin(), blocks.end()), blocks.end());
    vertex_words_of[k + 1] = words_spanned(blocks.data(), blocks.size());
  });
  set.vertex_count = scene.vertices.size();
  for (std::size_t k = 0; k < count; ++k) {
    words_of[k + 1] += words_of[k];
    vertex_words_of[k + 1] += vertex_words_of[k];
  }
  set.words.resize(words_of[count]);
  set.vertex_words.resize(vertex_words_of[count]);
  tbb::parallel_for(std::size_t{0}, count, [&](std::size_t k) {
    Cluster& c = set.clusters[k];
    c.first_word = words_of[k];
    c.word_count = words_of[k + 1] - words_of[k];
    write_words(order.data() + first[k], c.triangle_count, set.words.data() + c.first_word);
    c.first_vertex_word = vertex_words_of[k];
    c.vertex_word_count = vertex_words_of[k + 1] - vertex_words_of[k];
    write_words(blocks_of[k].data(), blocks_of[k].size(), set.vertex_words.data() + c.first_vertex_word);
  });
  return set;
}

ClusterCulling cull_clusters(const ClusterSet& set, const ViewTransform& view, const std::vector<CulledFaces>& culling,
                             std::vector<std::uint64_t>& drawn, std::vector<std::uint64_t>& facing,
                             std::vector<ClusterFate>* fates) {
  const std::size_t count = set.clusters.size();
  std::vector<ClusterFate> own;
  std::vector<ClusterFate>& fate = fates ? *fates : own;
  fate.resize(count);
  const ViewPlanes planes = view_planes(view);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 256), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t k = range.begin(); k < range.end(); ++k) {
      const Cluster& c = set.clusters[k];
      const Sphere s = sphere_of(c);
      const CulledFaces culled = culling[c.mesh];
      const ConeSides sides = culled == CulledFaces::None ? ConeSides{} : cone_sides(s, c, view.eye);
      if (outside(s, planes)) {
        fate[k] = ClusterFate::OutsideView;
      } else if (turned_away(sides, culled)) {
        fate[k] = ClusterFate::TurnedAway;
      } else {
        fate[k] = turned_towards(sides, culled) ? ClusterFate::Facing : ClusterFate::Drawn;
      }
    }
  });
  mark_clusters(set, [&](std::size_t k) { return is_drawn(fate[k]); }, drawn);
  mark_clusters(set, [&](std::size_t k) { return fate[k] == ClusterFate::Facing; }, facing);
  ClusterCulling out;
  out.clusters = count;
  for (std::size_t k = 0; k < count; ++k) {
    const std::uint64_t n = set.clusters[k].triangle_count;
    if (fate[k] == ClusterFate::OutsideView) {
      ++out.frustum_culled;
      out.triangles_frustum += n;
    } else if (fate[k] == ClusterFate::TurnedAway) {
      ++out.backface_culled;
      out.triangles_backface += n;
    } else if (fate[k] == ClusterFate::Facing) {
      ++out.facing;
    }
  }
  return out;
}

}  // namespace sightline::raster
