// Clusters: spatially close triangles of one mesh, grouped once per scene, with a box and a cone
// of normals, so that a frame skips whole groups before any of their triangles is set up.
//
// Built by sorting each mesh's triangles along a Morton curve of their centroids and cutting the
// curve into groups of kClusterSize; a cluster lists its primitive ids as 64-bit words of the
// per-frame drawn bits (bit i % 64 of word i / 64), so that marking a drawn cluster is a few ORs. The fast z-buffer still draws the
// surviving triangles in primitive-id order, so skipping a cluster changes nothing but the work.
//
// Per frame a cluster is culled when one of these proves that none of its triangles could write
// a pixel:
// - frustum: its box lies wholly beyond one side of the view (with two pixels to spare), before
//   the near plane or past the far plane;
// - back faces: on a mesh whose faces may be culled (raster/backface.hpp), every triangle of the
//   cluster is turned away from the eye, shown by the cone of normals and the box's bounding
//   sphere with a margin larger than the rounding error of the per-triangle facing test.
// A drawn cluster whose triangles all face the eye by the same margin is marked so that its
// triangles skip the per-triangle facing test (none of them would be culled).
// Both tests are conservative by construction, and the margins are relative to the scene's
// scale; tests/raster/clusters_test.cpp checks them against the per-triangle decisions.
#pragma once

#include <cstdint>
#include <vector>

#include <sightline/scene.hpp>
#include "core/view_transform.hpp"
#include "raster/backface.hpp"

namespace sightline::raster {

inline constexpr std::uint32_t kClusterSize = 128;
inline constexpr std::uint32_t kVertexBlock = 64;

// Primitive ids 64 word + b for the set bits b of `bits`.
struct IdWord {
  std::uint64_t bits = 0;
  std::uint32_t word = 0;
};

struct Cluster {
  float box_min[3], box_max[3];  // holds every vertex of the cluster exactly (rounded outward)
  float axis[3];                 // direction of the cone of normals (normalized in double when used)
  float cone_cos = -1.0f;        // cos, sin of the cone's half angle, margins included (cone_cos <= 0:
  float cone_sin = 1.0f;         //   no cone; the cluster is never culled as back faces)
  float facing_slack = 0.0f;     // relative margin the facing test's rounding needs (see clusters.cpp)
  std::uint32_t mesh = 0;
  std::uint32_t first_word = 0, word_count = 0;  // into ClusterSet::words
  std::uint32_t first_vertex_word = 0, vertex_word_count = 0;  // into ClusterSet::vertex_words
  std::uint32_t triangle_count = 0;
};

struct ClusterSet {
  std::size_t triangle_count = 0, mesh_count = 0;  // of the scene it was built from
  std::vector<Cluster> clusters;   // mesh by mesh, along each mesh's curve
  std::vector<IdWord> words;
  // Per cluster, the blocks of kVertexBlock consecutive vertices its triangles use, as bits of
  // words (block b: bit b % 64 of word b / 64), so a frame transforms only drawn clusters' blocks.
  std::size_t vertex_count = 0;
  std::vector<IdWord> vertex_words;

  std::size_t bytes() const {
    return clusters.size() * sizeof(Cluster) + (words.size() + vertex_words.size()) * sizeof(IdWord);
  }
};

// Groups every triangle of the scene into clusters (threads; the result does not depend on them).
ClusterSet build_clusters(const Scene& scene);

// What the cluster test decided for one cluster in one frame.
enum class ClusterFate : std::uint8_t {
  Drawn = 0,
  OutsideView = 1,  // culled: wholly outside the view volume
  TurnedAway = 2,   // culled: every triangle a culled face
  Facing = 3,       // drawn; no triangle would be culled as a face
  Occluded = 4,     // culled: behind what nearer clusters drew (raster/occlusion.hpp)
};

inline bool is_drawn(ClusterFate f) { return f == ClusterFate::Drawn || f == ClusterFate::Facing; }

// What one frame's cluster test skipped.
struct ClusterCulling {
  std::uint64_t clusters = 0, frustum_culled = 0, backface_culled = 0, facing = 0;
  std::uint64_t triangles_frustum = 0, triangles_backface = 0;  // their triangles
};

// One bit per primitive id (bit i % 64 of word i / 64) in `drawn`: set for the triangles of every
// cluster that passes the tests for `view`, with `culling` per mesh; in `facing`: set for those of
// drawn clusters wholly turned towards the eye on meshes that cull. Both are resized and
// overwritten, and so is `fates` (one per cluster) when given. Precondition: `set` was built from
// a scene with these meshes and triangle count.
ClusterCulling cull_clusters(const ClusterSet& set, const ViewTransform& view, const std::vector<CulledFaces>& culling,
                             std::vector<std::uint64_t>& drawn, std::vector<std::uint64_t>& facing,
                             std::vector<ClusterFate>* fates = nullptr);

// Overwrites `bits` (resized to `size` words) with the OR of the selected clusters' words, the
// range (c.*first, c.*count) of `words`. One thread: words are shared between clusters, and
// atomic updates would cost more than the whole serial pass.
template <class Keep>
void mark_cluster_words(const ClusterSet& set, Keep keep, const std::vector<IdWord>& words,
                        std::uint32_t Cluster::*first, std::uint32_t Cluster::*count, std::size_t size,
                        std::vector<std::uint64_t>& bits) {
  bits.assign(size, 0);
  for (std::size_t k = 0; k < set.clusters.size(); ++k) {
    if (!keep(k)) continue;
    const Cluster& c = set.clusters[k];
    for (std::uint32_t w = c.*first; w < c.*first + c.*count; ++w) bits[words[w].word] |= words[w].bits;
  }
}

// Overwrites `bits` (resized) with the triangles of the clusters for which keep(k) holds.
template <class Keep>
void mark_clusters(const ClusterSet& set, Keep keep, std::vector<std::uint64_t>& bits) {
  mark_cluster_words(set, keep, set.words, &Cluster::first_word, &Cluster::word_count, (set.triangle_count + 63) / 64,
                     bits);
}

// Overwrites `blocks` (one bit per kVertexBlock vertices, resized) with the vertex blocks of the
// clusters for which keep(k) holds.
template <class Keep>
void mark_vertex_blocks(const ClusterSet& set, Keep keep, std::vector<std::uint64_t>& blocks) {
  mark_cluster_words(set, keep, set.vertex_words, &Cluster::first_vertex_word, &Cluster::vertex_word_count,
                     (set.vertex_count + 64 * kVertexBlock - 1) / (64 * kVertexBlock), blocks);
}

// The tests alone, for one cluster (exposed for tests).
bool cluster_outside_view(const Cluster& c, const ViewTransform& view);
bool cluster_turned_away(const Cluster& c, const glm::dvec3& eye, CulledFaces culled);
// True when no triangle of the cluster is culled under `culled` (each faces the eye for sure).
bool cluster_turned_towards(const Cluster& c, const glm::dvec3& eye, CulledFaces culled);

}  // namespace sightline::raster
