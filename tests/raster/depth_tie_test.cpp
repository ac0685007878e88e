// Exact depth ties in the z-buffer (raster/depth_tie.hpp): on stacks of parallel layers at gaps
// from 1e-3 down to 1e-12 of their size, drawn in both orders, the reference and the fast path
// (every instruction set, one and two threads, bit-identical to the reference) show the front
// layer in every pixel whose centre it covers away from its edges; exactly coincident duplicates
// stay ties, won by the smaller id.
#include <cmath>
#include <cstring>
#include <random>
#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <glm/vec2.hpp>

#include "core/exact_predicates.hpp"
#include "core/view_transform.hpp"
#include "raster/depth_tie.hpp"
#include "raster/render_zbuffer.hpp"
#include "tests/support/scene_builder.hpp"

namespace sightline::raster {
namespace {

using V = glm::dvec3;
constexpr int kLayers = 8;
constexpr int kSubpixelBits = 8;

// The stacks of `sightline stress` (app/stress/stress_cases.cpp, near_coplanar): eight tilted
// parallel quads `gap` apart along their normal, shifted so each is in front somewhere, moved by
// `offset`. Reversed: the front layer's triangles come first. layer_of[id] is the triangle's layer.
struct Stack {
  Scene scene;
  std::vector<int> layer_of;
  std::vector<std::array<V, 4>> quads;  // by layer
};

Stack make_stack(double gap, const V& offset, bool reversed) {
  Stack s;
  const V n = glm::normalize(V(0.2, 0.3, 1.0)), u = glm::normalize(glm::cross(n, V(0, 1, 0))), v = glm::cross(n, u);
  s.quads.resize(kLayers);
  for (int k = 0; k < kLayers; ++k) {
    const V o = offset + n * (gap * k);
    const double shift = 0.07 * k;
    s.quads[k] = {o - u + v * shift - v, o + u + v * shift - v, o + u + v * shift + v, o - u + v * shift + v};
  }
  for (int j = 0; j < kLayers; ++j) {
    const int k = reversed ? kLayers - 1 - j : j;
    const auto& q = s.quads[k];
    sightline::testing::append_mesh(s.scene, {q[0], q[1], q[2], q[3]}, {{0, 1, 2}, {0, 2, 3}});
    s.layer_of.push_back(k);
    s.layer_of.push_back(k);
  }
  return s;
}

Camera look(const V& eye, const V& target) {
  Camera c;
  c.eye = eye;
  c.target = target;
  c.fov_y_deg = 50;
  c.width = c.height = 160;
  c.near = 0.05;
  c.far = 100.0;
  return c;
}

// Pixels where the frame shows a layer behind another one whose quad covers the pixel centre
// farther than the snapping tolerance (plus a margin for double rounding) from its outline, or
// shows nothing there. The quads are convex and wholly in front of the eye, so screen-space edge
// distances in double decide this far from the edges.
std::size_t pixels_not_showing_the_front(const Stack& s, const Camera& camera, const Frame& frame) {
  const ViewTransform view = make_view_transform(camera);
  const double tolerance = std::sqrt(2.0) * std::ldexp(1.0, -(kSubpixelBits + 1)) + 1e-3;
  std::vector<std::array<glm::dvec2, 4>> screen(kLayers);
  for (int k = 0; k < kLayers; ++k)
    for (int i = 0; i < 4; ++i) {
      const ClipPoint c = view.to_clip(s.quads[k][i]);
      screen[k][i] = {(c.x / c.w + 1.0) * 0.5 * view.width, (1.0 - c.y / c.w) * 0.5 * view.height};
    }
  const auto covers_inside = [&](int k, int x, int y) {
    const glm::dvec2 p(x + 0.5, y + 0.5);
    int sign = 0;
    for (int e = 0; e < 4; ++e) {
      const glm::dvec2 a = screen[k][e], b = screen[k][(e + 1) % 4];
      const double distance = ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) / glm::length(b - a);
      if (std::abs(distance) <= tolerance) return false;
      const int side = distance > 0 ? 1 : -1;
      if (sign != 0 && side != sign) return false;
      sign = side;
    }
    return true;
  };
  std::size_t wrong = 0;
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) {
      const std::uint32_t id = frame.id[frame.index(x, y)];
      const int shown = id == kNoHit ? -1 : s.layer_of[id];
      for (int k = kLayers - 1; k > shown; --k)  // larger k is nearer both cameras
        if (covers_inside(k, x, y)) {
          ++wrong;
          break;
        }
    }
  return wrong;
}

std::vector<RasterIsa> available_isas() {
  std::vector<RasterIsa> isas;
  for (RasterIsa isa : {RasterIsa::Scalar, RasterIsa::Avx2, RasterIsa::Avx512})
    if (isa_supported(isa)) isas.push_back(isa);
  return isas;
}

bool same_bits(const Frame& a, const Frame& b) {
  return a.id == b.id && a.depth.size() == b.depth.size() &&
         std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)) == 0;
}

// Reference, then fast on every instruction set at 1 and 2 threads: the front layer everywhere,
// bit-identical frames. Returns the reference's exact tie decisions.
std::uint64_t expect_front_layer_everywhere(const Stack& s, const Camera& camera, const std::string& what) {
  ZBufferOptions options;
  options.subpixel_bits = kSubpixelBits;
  options.cull = CullMode::Off;
  options.resolve_colors = false;
  options.path = RasterPath::Reference;
  ZBufferStats reference_stats;
  const Frame reference = render_zbuffer(s.scene, camera, options, &reference_stats);
  EXPECT_EQ(pixels_not_showing_the_front(s, camera, reference), 0u) << what << " (reference)";
  options.path = RasterPath::Fast;
  for (RasterIsa isa : available_isas())
    for (int threads : {1, 2}) {
      const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
      options.isa = isa;
      ZBufferStats stats;
      const Frame fast = render_zbuffer(s.scene, camera, options, &stats);
      const std::string where = fmt::format("{} ({}, {} thread(s))", what, isa_name(isa), threads);
      EXPECT_TRUE(same_bits(fast, reference)) << where;
      EXPECT_EQ(stats.pixels_written, reference_stats.pixels_written) << where;
      EXPECT_EQ(pixels_not_showing_the_front(s, camera, fast), 0u) << where;
    }
  return reference_stats.exact_depth_ties;
}

TEST(DepthTie, WithinTieBoundIsTheRelativeFloatBound) {
  EXPECT_TRUE(within_depth_tie(1.0f, 1.0f));
  EXPECT_TRUE(within_depth_tie(1.0f, 1.0f - 0x1p-21f));
  EXPECT_TRUE(within_depth_tie(1.0f - 0x1p-20f, 1.0f));   // exactly at the bound
  EXPECT_FALSE(within_depth_tie(1.0f - 0x1p-19f, 1.0f));
  EXPECT_FALSE(within_depth_tie(0.5f, 0.0f));             // nothing drawn yet: never a tie
  EXPECT_TRUE(within_depth_tie(3e-30f, 3e-30f * (1.0f + 0x1p-22f)));
}

TEST(DepthTie, StressStacksShowTheFrontLayerAtEveryGapInBothOrders) {
  const std::vector<Camera> cameras{look(V(0.4, 0.5, 3.0), V(0, 0, 0)), look(V(-2.5, 0.2, 1.0), V(0, 0, 0))};
  for (double gap : {1e-3, 1e-6, 1e-9, 1e-12})
    for (bool reversed : {false, true}) {
      const Stack s = make_stack(gap, V(0.0), reversed);
      std::uint64_t ties = 0;
      for (std::size_t c = 0; c < cameras.size(); ++c)
        ties += expect_front_layer_everywhere(s, cameras[c], fmt::format("gap {:g}{} camera {}", gap, reversed ? " reversed" : "", c));
      // Below float32's resolution the exact decision is what keeps the front layer in front.
      if (gap <= 1e-9) {
        EXPECT_GT(ties, 1000u) << gap;
      }
      if (gap >= 1e-3) {
        EXPECT_EQ(ties, 0u) << gap;
      }
    }
}

TEST(DepthTie, StacksAMillionUnitsFromTheOriginShowTheFrontLayer) {
  // The case: a relative gap of 1e-7 (and neighbours), far from the origin.
  const V offset(1e6, -1e6, 1e6);
  const Camera camera = look(offset + V(0.4, 0.5, 3.0), offset);
  for (double gap : {1e-5, 3e-7, 1e-7})
    for (bool reversed : {false, true})
      expect_front_layer_everywhere(make_stack(gap, offset, reversed), camera,
                                    fmt::format("offset 1e6 gap {:g}{}", gap, reversed ? " reversed" : ""));
}

TEST(DepthTie, ExactlyCoincidentDuplicatesStayTiesWonByTheSmallerId) {
  // One quad, then the same quad with its vertices rotated, then a bigger coplanar triangle
  // (z = 0.5 exactly): all the same plane, so the first drawn keeps every pixel.
  const Scene scene = [] {
    Scene sc;
    const std::vector<V> quad{V(-1, -1, 0.5), V(1, -1, 0.5), V(1, 1, 0.5), V(-1, 1, 0.5)};
    sightline::testing::append_mesh(sc, quad, {{0, 1, 2}, {0, 2, 3}});
    sightline::testing::append_mesh(sc, {quad[1], quad[2], quad[3], quad[0]}, {{0, 1, 2}, {0, 2, 3}});
    sightline::testing::append_mesh(sc, {V(-3, -3, 0.5), V(3, -3, 0.5), V(0, 3, 0.5)}, {{0, 1, 2}});
    return sc;
  }();
  const Camera camera = look(V(0.3, 0.2, 3.0), V(0, 0, 0.5));
  ZBufferOptions options;
  options.cull = CullMode::Off;
  options.resolve_colors = false;
  options.path = RasterPath::Reference;
  ZBufferStats stats;
  const Frame reference = render_zbuffer(scene, camera, options, &stats);
  std::size_t first_quad = 0;
  for (std::uint32_t id : reference.id) {
    EXPECT_TRUE(id == kNoHit || id <= 1 || id == 4) << id;  // the rotated duplicate never wins
    first_quad += id <= 1;
  }
  EXPECT_GT(first_quad, 1000u);
  EXPECT_GT(stats.exact_depth_ties, 1000u);
  EXPECT_EQ(stats.exact_tie_multiprecision, 0u);  // every tie is a coplanar pair: no ray test at all
  options.path = RasterPath::Fast;
  for (RasterIsa isa : available_isas()) {
    options.isa = isa;
    EXPECT_TRUE(same_bits(render_zbuffer(scene, camera, options), reference)) << isa_name(isa);
  }
}

// Triangles with vertices o + s u + t v for small integers s, t: every coordinate is exact in
// double, so they lie exactly in one (tilted) plane.
std::vector<V> points_in_plane(std::mt19937& random, int count) {
  const V o(0.25, -0.5, 2.0), u(1.0, 0.5, -0.25), v(-0.125, 1.0, 0.75);
  std::uniform_int_distribution<int> st(-64, 64);
  std::vector<V> points;
  for (int i = 0; i < count; ++i) points.push_back(o + double(st(random)) * u + double(st(random)) * v);
  return points;
}

TEST(DepthTie, CoplanarPairsAreTheExactlyCoplanarOnes) {
  std::mt19937 random(5);
  const std::vector<V> plane = points_in_plane(random, 300);
  std::vector<V> vertices = plane;
  std::vector<Triangle> triangles;
  for (std::uint32_t i = 0; i + 2 < 300; i += 3) triangles.push_back({i, i + 1, i + 2});
  // The same triangles with one vertex moved off the plane by one ulp of its z.
  const std::uint32_t moved_first = static_cast<std::uint32_t>(triangles.size());
  for (std::uint32_t i = 0; i + 2 < 300; i += 3) {
    V off = plane[i];
    off.z = std::nextafter(off.z, 1e9);
    vertices.push_back(off);
    const std::uint32_t n = static_cast<std::uint32_t>(vertices.size()) - 1;
    triangles.push_back({n, i + 1, i + 2});
  }
  Scene scene;
  sightline::testing::append_mesh(scene, vertices, triangles);
  const ViewTransform view = make_view_transform(look(V(0.3, 0.2, 9.0), V(0, 0, 2.0)));
  const DepthTieResolver resolver(scene, view);
  int coplanar = 0;
  for (std::uint32_t a = 0; a < moved_first; ++a)
    for (std::uint32_t b = a + 1; b < moved_first; ++b) {
      const glm::dvec3 n = glm::cross(vertices[triangles[a][1]] - vertices[triangles[a][0]],
                                      vertices[triangles[a][2]] - vertices[triangles[a][0]]);
      const glm::dvec3 m = glm::cross(vertices[triangles[b][1]] - vertices[triangles[b][0]],
                                      vertices[triangles[b][2]] - vertices[triangles[b][0]]);
      const bool degenerate = n == glm::dvec3(0.0) || m == glm::dvec3(0.0);
      EXPECT_EQ(resolver.coplanar(a, b), !degenerate) << a << " " << b;
      EXPECT_EQ(resolver.coplanar(b, a), resolver.coplanar(a, b));
      coplanar += resolver.coplanar(a, b);
    }
  EXPECT_GT(coplanar, 4000);
  // One ulp off the plane is another plane; the memo (asked twice) never mixes pairs up.
  for (int round = 0; round < 2; ++round)
    for (std::uint32_t a = 0; a < moved_first; ++a) EXPECT_FALSE(resolver.coplanar(a, moved_first + a)) << a;
}

TEST(DepthTie, TheCoplanarShortcutDecidesAsTheRayTestDoes) {
  // Random pairs among coplanar, nearly coplanar and crossing triangles, at random pixels: the
  // resolver's answer is the exact ray test's, whatever the shortcut skipped.
  std::mt19937 random(9);
  std::vector<V> vertices = points_in_plane(random, 90);
  std::uniform_real_distribution<double> coordinate(-20.0, 20.0);
  for (int i = 0; i < 60; ++i) vertices.push_back(V(coordinate(random), coordinate(random), 2.0 + 0.01 * coordinate(random)));
  std::vector<Triangle> triangles;
  for (std::uint32_t i = 0; i + 2 < vertices.size(); i += 3) triangles.push_back({i, i + 1, i + 2});
  Scene scene;
  sightline::testing::append_mesh(scene, vertices, triangles);
  const ViewTransform view = make_view_transform(look(V(0.3, 0.2, 9.0), V(0, 0, 2.0)));
  const DepthTieResolver resolver(scene, view);
  std::uniform_int_distribution<std::uint32_t> pick(0, static_cast<std::uint32_t>(triangles.size()) - 1);
  std::uniform_int_distribution<int> px(0, 159), py(0, 89);
  const auto plane = [&](std::uint32_t id) {
    return PlanePoints{vertices[triangles[id][0]], vertices[triangles[id][1]], vertices[triangles[id][2]]};
  };
  int shortcut = 0;
  for (int i = 0; i < 4000; ++i) {
    const std::uint32_t a = pick(random), b = pick(random);
    const int x = px(random), y = py(random);
    const int order = nearer_plane_along_pixel_ray(view, x, y, plane(a), plane(b));
    EXPECT_EQ(resolver.candidate_wins(a, b, x, y), order > 0 || (order == 0 && a < b)) << a << " " << b;
    shortcut += resolver.coplanar(a, b);
  }
  EXPECT_GT(shortcut, 500);
}

}  // namespace
}  // namespace sightline::raster
