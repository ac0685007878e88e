// Plane groups (raster/plane_groups.hpp): a shared group means exactly one plane (checked against
// the exact coplanarity test on every pair), coplanar overlaps built to be grouped are grouped,
// degenerate triangles never are, and the z-buffer gives the same frame (ids, depth and tie
// count) with the groups as without, in the reference and on every instruction set.
#include <gtest/gtest.h>
#include <random>

#include "core/view_transform.hpp"
#include "raster/depth_tie.hpp"
#include "raster/plane_groups.hpp"
#include "raster/raster_isa.hpp"
#include "raster/render_zbuffer.hpp"
#include "tests/support/scene_builder.hpp"

namespace sightline::raster {
namespace {

using V = glm::dvec3;

// A point of the plane z = x/2 + y/4 + c from dyadic x, y and c: exact in double.
V on_plane(double x, double y, double c) { return {x, y, x / 2 + y / 4 + c}; }

// Quads in three exactly planar layers (c = 0, 1/8 and, tilted, z = -x/4 + 1/2), overlapping in
// each, split along either diagonal; some duplicated; some only nearly in a plane (off by 2^-40);
// some degenerate (collinear, repeated vertices).
Scene coplanar_scene(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> corner(-48, 40), size(2, 16), kind(0, 9);
  Scene scene;
  for (int k = 0; k < 300; ++k) {
    const double x = corner(rng) / 64.0, y = corner(rng) / 64.0, w = size(rng) / 64.0, h = size(rng) / 64.0;
    const int layer = k % 3, what = kind(rng);
    const auto at = [&](double px, double py) {
      if (layer == 2) return V{px, py, -px / 4 + 0.5};
      return on_plane(px, py, layer == 0 ? 0.0 : 0.125);
    };
    std::vector<V> q{at(x, y), at(x + w, y), at(x + w, y + h), at(x, y + h)};
    if (what == 0) q[2].z += 0x1p-40;  // nearly, not exactly, in the layer's plane
    if (what == 1) q[1] = (q[0] + q[2]) * 0.5;  // q0, q1, q2 collinear: the first triangle degenerate
    std::vector<Triangle> t = k % 2 ? std::vector<Triangle>{{0, 1, 2}, {0, 2, 3}} : std::vector<Triangle>{{0, 1, 3}, {1, 2, 3}};
    if (what == 2) t.push_back(t.front());  // a duplicated face
    if (what == 3) t.push_back({0, 0, 1});  // repeated vertex
    testing::append_mesh(scene, q, t);
  }
  return scene;
}

TEST(PlaneGroups, ASharedGroupMeansExactlyOnePlane) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Scene scene = coplanar_scene(seed);
    const PlaneGroups g = build_plane_groups(scene);
    ASSERT_EQ(g.group.size(), scene.triangles.size());
    const auto n = static_cast<std::uint32_t>(scene.triangles.size());
    std::uint64_t coplanar_pairs = 0, grouped_pairs = 0;
    for (std::uint32_t a = 0; a < n; ++a)
      for (std::uint32_t b = a + 1; b < n; ++b) {
        const bool same = g.group[a] == g.group[b], exact = exactly_coplanar(scene, a, b);
        if (same) {
          ASSERT_TRUE(exact) << "seed " << seed << ": " << a << " and " << b << " grouped but not in one plane";
        }
        coplanar_pairs += exact;
        grouped_pairs += same;
      }
    // Three layers of exactly coplanar quads: nearly every coplanar pair shares a group. Not all:
    // the nearly-planar quads start groups of their own in the layer's bucket, and past
    // kMaxGroupsTried of them two that happen to share a plane stay apart (seed 1: one pair).
    EXPECT_GT(coplanar_pairs, 10000u);
    EXPECT_GE(static_cast<double>(grouped_pairs), 0.999 * static_cast<double>(coplanar_pairs)) << "seed " << seed;
    EXPECT_GT(g.grouped, scene.triangles.size() / 2);
  }
}

TEST(PlaneGroups, DegenerateTrianglesAreNeverGrouped) {
  const Scene scene = coplanar_scene(4);
  const PlaneGroups g = build_plane_groups(scene);
  for (std::uint32_t t = 0; t < scene.triangles.size(); ++t) {
    const Triangle& tri = scene.triangles[t];
    const bool degenerate = tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2] ||
                            !exactly_coplanar(scene, t, t);  // exactly_coplanar refuses a degenerate triangle
    if (degenerate) {
      EXPECT_EQ(g.group[t], t) << t;
    }
  }
}

TEST(PlaneGroups, ZBufferFramesAreTheSameWithAndWithoutThem) {
  const Scene scene = coplanar_scene(5);
  const PlaneGroups g = build_plane_groups(scene);
  Camera camera;
  camera.eye = {0.2, -0.3, 2.5};
  camera.target = {0, 0, 0.1};
  camera.width = 320;
  camera.height = 240;
  camera.near = 0.1;
  camera.far = 10;
  ZBufferOptions plain;
  plain.cull = CullMode::Off;
  plain.resolve_colors = false;
  plain.path = RasterPath::Reference;
  ZBufferStats reference_stats;
  const Frame reference = render_zbuffer(scene, camera, plain, &reference_stats);
  ASSERT_GT(reference_stats.exact_depth_ties, 10000u);  // a scene of ties
  for (const RasterPath path : {RasterPath::Reference, RasterPath::Fast})
    for (const RasterIsa isa : {RasterIsa::Scalar, RasterIsa::Avx2, RasterIsa::Avx512}) {
      if (path == RasterPath::Reference && isa != RasterIsa::Scalar) continue;
      if (!isa_supported(isa)) continue;
      ZBufferOptions grouped = plain;
      grouped.path = path;
      grouped.isa = isa;
      grouped.planes = &g;
      ZBufferStats stats;
      const Frame f = render_zbuffer(scene, camera, grouped, &stats);
      EXPECT_EQ(f.id, reference.id) << isa_name(isa);
      EXPECT_EQ(f.depth, reference.depth) << isa_name(isa);
      EXPECT_EQ(stats.exact_depth_ties, reference_stats.exact_depth_ties) << isa_name(isa);
    }
  // The benchmark switch: float32's > alone changes the frame on this scene, and counts no ties.
  ZBufferOptions loose = plain;
  loose.path = RasterPath::Fast;
  loose.exact_depth_ties = false;
  ZBufferStats loose_stats;
  const Frame f = render_zbuffer(scene, camera, loose, &loose_stats);
  EXPECT_NE(f.id, reference.id);
  EXPECT_EQ(loose_stats.exact_depth_ties, 0u);
}

}  // namespace
}  // namespace sightline::raster
