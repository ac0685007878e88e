// Exact area sampling: hand-worked cases to 1e-12 (a half-plane through pixels, a triangle inside
// one pixel, a front triangle hiding half of a back one), and the brute-force oracle: the
// z-buffer at 16 x 16 times the resolution, filtered down, on random fixed-seed soups.
#include <cmath>
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "bsp/build_tree.hpp"
#include "bsp/exact_coverage.hpp"
#include "core/composite.hpp"
#include "raster/render_zbuffer.hpp"
#include "core/shading.hpp"
#include "core/view_transform.hpp"
#include "tests/bsp/screen_scene.hpp"
#include "tests/support/random_scenes.hpp"
#include "tests/support/scene_builder.hpp"

namespace sightline::bsp {
namespace {

using testing::screen_camera;

Camera small_camera() { return screen_camera(); }

void append_screen_polygon(Scene& scene, const std::vector<glm::dvec2>& screen, double w, glm::vec3 color, const std::string& name) {
  testing::append_screen_polygon(scene, small_camera(), screen, w, color, name);
}

CoverageImage exact(const Scene& scene, const Camera& camera, PixelFilter filter = {}) {
  Tree tree = build_tree(scene, {});
  return render_exact_coverage(scene, tree, camera, {filter, CullMode::Off});
}

double at(const std::vector<double>& v, int x, int y) { return v[static_cast<std::size_t>(y * 4 + x)]; }

TEST(ExactCoverage, HalfPlaneThroughPixelsCoversTheAreaLeftOfItsEdge) {
  // Everything left of the line x = 1 + y / 4 (in pixels), reaching far beyond the image.
  Scene scene;
  append_screen_polygon(scene, {{-6, -8}, {-6, 12}, {4, 12}, {-1, -8}}, 1.0, {0.8f, 0.8f, 0.8f}, "half");
  const CoverageImage image = exact(scene, small_camera());
  for (int y = 0; y < 4; ++y) {
    EXPECT_NEAR(at(image.coverage, 0, y), 1.0, 1e-12);
    EXPECT_NEAR(at(image.coverage, 1, y), 0.125 + 0.25 * y, 1e-12) << y;  // mean of x - 1 over the row
    EXPECT_NEAR(at(image.coverage, 2, y), 0.0, 1e-12);
    EXPECT_NEAR(at(image.coverage, 3, y), 0.0, 1e-12);
  }
  // Colour: area x shade plus the uncovered area x background, in linear RGB.
  // Pixel (1, 1) lies in the fan's second triangle (the one along the slanted edge).
  const glm::dvec3 shade(shade_primitive(scene, 1, small_camera().eye)), bg(background_linear());
  const glm::dvec3 expected = 0.375 * shade + 0.625 * bg;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(image.color[1 * 4 + 1][c], expected[c], 1e-12);
  EXPECT_EQ(image.edge[1 * 4 + 1], 1);
  EXPECT_EQ(image.edge[0], 0);
}

TEST(ExactCoverage, TriangleInsideOnePixelCoversItsOwnArea) {
  Scene scene;
  append_screen_polygon(scene, {{1.2, 1.1}, {1.9, 1.3}, {1.4, 1.8}}, 3.0, {0.8f, 0.8f, 0.8f}, "small");
  const CoverageImage image = exact(scene, small_camera());
  const double area = 0.5 * std::abs((1.9 - 1.2) * (1.8 - 1.1) - (1.3 - 1.1) * (1.4 - 1.2));
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) EXPECT_NEAR(at(image.coverage, x, y), (x == 1 && y == 1) ? area : 0.0, 1e-12) << x << "," << y;
}

TEST(ExactCoverage, FrontTriangleHidesHalfOfTheBackOne) {
  // Back (green, depth 2): the triangle (0.5, 0.5), (3.5, 0.5), (0.5, 3.5), area 4.5. Front (red,
  // depth 1): everything left of x = c, where c is chosen so it hides exactly half the back one:
  // int_0.5^c (3.5 - x) dx = 2.25  =>  c = 3.5 - sqrt(4.5).
  const double c = 3.5 - std::sqrt(4.5);
  Scene scene;
  append_screen_polygon(scene, {{0.5, 0.5}, {3.5, 0.5}, {0.5, 3.5}}, 2.0, {0.0f, 1.0f, 0.0f}, "back");
  append_screen_polygon(scene, {{-1, -1}, {c, -1}, {c, 5}, {-1, 5}}, 1.0, {1.0f, 0.0f, 0.0f}, "front");
  const CoverageImage image = exact(scene, small_camera());
  const glm::dvec3 back(shade_primitive(scene, 0, small_camera().eye)), bg(background_linear());
  ASSERT_EQ(shade_primitive(scene, 1, small_camera().eye).y, 0.0f);
  // The back triangle's visible area, from the green channel (the front one has none).
  double back_visible = 0.0;
  for (int i = 0; i < 16; ++i) back_visible += (image.color[static_cast<std::size_t>(i)].y - (1.0 - image.coverage[static_cast<std::size_t>(i)]) * bg.y) / back.y;
  EXPECT_NEAR(back_visible, 2.25, 1e-12);
  // Pixel (1, 0): the front covers x in [1, c], the back shows in [c, 2] x [0.5, 1].
  EXPECT_NEAR(at(image.coverage, 1, 0), (c - 1.0) + 0.5 * (2.0 - c), 1e-12);
  EXPECT_NEAR(image.color[1].y, 0.5 * (2.0 - c) * back.y + (1.0 - at(image.coverage, 1, 0)) * bg.y, 1e-12);
  // Pixel (0, 0) is wholly the front's; the overlap never adds up past one.
  EXPECT_NEAR(at(image.coverage, 0, 0), 1.0, 1e-12);
  for (double v : image.coverage) EXPECT_LE(v, 1.0 + 1e-12);
}

// The oracle: the z-buffer at k x k samples per pixel (a k-times larger image, same field of view),
// each sample's shade weighted by the filter at its offset from the pixel centre.
std::vector<glm::dvec3> brute_force(const Scene& scene, const Camera& camera, const PixelFilter& filter, int k,
                                    std::vector<double>* coverage) {
  Camera big = camera;
  big.width *= k;
  big.height *= k;
  raster::ZBufferOptions options;
  options.cull = CullMode::Off;
  const Frame frame = raster::render_zbuffer(scene, big, options);
  const glm::dvec3 bg(background_linear());
  const std::size_t n = static_cast<std::size_t>(camera.width) * static_cast<std::size_t>(camera.height);
  std::vector<glm::dvec3> color(n, glm::dvec3(0.0));
  std::vector<double> weight(n, 0.0);
  if (coverage) coverage->assign(n, 0.0);
  const int reach = static_cast<int>(std::ceil(filter.radius));
  for (int sy = 0; sy < big.height; ++sy)
    for (int sx = 0; sx < big.width; ++sx) {
      const std::uint32_t id = frame.id[frame.index(sx, sy)];
      const glm::dvec3 shade = id == kNoHit ? bg : glm::dvec3(shade_primitive(scene, id, camera.eye));
      const double px = (sx + 0.5) / k, py = (sy + 0.5) / k;  // in output pixels
      for (int y = static_cast<int>(py) - reach; y <= static_cast<int>(py) + reach; ++y)
        for (int x = static_cast<int>(px) - reach; x <= static_cast<int>(px) + reach; ++x) {
          if (x < 0 || y < 0 || x >= camera.width || y >= camera.height) continue;
          const double w = filter_value(filter, px - (x + 0.5), py - (y + 0.5));
          const std::size_t i = static_cast<std::size_t>(y * camera.width + x);
          color[i] += w * shade;
          weight[i] += w;
          if (coverage && id != kNoHit && w > 0.0 && filter.kind == FilterKind::Box) (*coverage)[i] += 1.0 / (k * k);
        }
    }
  for (std::size_t i = 0; i < n; ++i) color[i] /= weight[i];
  return color;
}

TEST(ExactCoverage, AgreesWithDenseSupersamplingOnRandomSoups) {
  // 16 x 16 samples per pixel: a pixel's area error is at most the sub-cells its edges cross,
  // about 2 * 16 per pixel of edge length out of 256; the RMSE over the image is far smaller.
  // Measured on these seeds: RMSE 1.2e-4 .. 7.5e-4, max 1.8e-3 .. 1.3e-2, coverage max <= 2.3e-2.
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const Scene scene = testing::random_soup(seed, 30);
    const Camera camera = testing::random_camera(seed, 40, 30);
    Tree tree = build_tree(scene, {});
    for (const FilterKind kind : {FilterKind::Box, FilterKind::Tent, FilterKind::Gaussian}) {
      const PixelFilter filter = default_filter(kind);
      const CoverageImage image = render_exact_coverage(scene, tree, camera, {filter, CullMode::Off});
      std::vector<double> coverage;
      const std::vector<glm::dvec3> oracle = brute_force(scene, camera, filter, 16, &coverage);
      double sum = 0.0, max = 0.0, coverage_max = 0.0;
      for (std::size_t i = 0; i < oracle.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
          const double e = std::abs(image.color[i][c] - oracle[i][c]);
          sum += e * e;
          max = std::max(max, e);
        }
        if (kind == FilterKind::Box) coverage_max = std::max(coverage_max, std::abs(image.coverage[i] - coverage[i]));
      }
      const double rmse = std::sqrt(sum / (3.0 * static_cast<double>(oracle.size())));
      EXPECT_LT(rmse, 1.5e-3) << "seed " << seed << " " << filter_name(kind);
      EXPECT_LT(max, 0.03) << "seed " << seed << " " << filter_name(kind);
      EXPECT_LT(coverage_max, 0.05) << "seed " << seed;
    }
  }
}

TEST(ExactCoverage, CoverageOfClosedBoxesIsOneInsideAndResultIsThreadIndependent) {
  Scene scene;
  append_box(scene, {-1, -1, -1}, {1, 1, 1});
  append_box(scene, {-0.5, -0.5, 0.5}, {0.5, 0.5, 1.5}, "front", {0.9f, 0.2f, 0.1f});
  Camera camera;
  camera.eye = {2.5, 1.8, 4.0};
  camera.target = {0, 0, 0};
  camera.width = 64;
  camera.height = 48;
  camera.near = 0.1;
  Tree tree = build_tree(scene, {});
  ExactCoverageStats stats;
  const CoverageImage a = render_exact_coverage(scene, tree, camera, {}, &stats);
  EXPECT_GT(stats.fragments_culled, 0u);  // closed boxes: back faces culled as in the z-buffer
  // A pixel whose centre the z-buffer finds inside a face, with no neighbour showing anything
  // else, is fully covered.
  const Frame z = raster::render_zbuffer(scene, camera);
  int interior = 0;
  for (int y = 1; y + 1 < camera.height; ++y)
    for (int x = 1; x + 1 < camera.width; ++x) {
      bool same = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) same &= z.id[z.index(x + dx, y + dy)] != kNoHit;
      if (!same) continue;
      ++interior;
      EXPECT_NEAR(a.coverage[z.index(x, y)], 1.0, 1e-12);
    }
  EXPECT_GT(interior, 100);
  tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  const CoverageImage b = render_exact_coverage(scene, tree, camera, {});
  EXPECT_EQ(a.color, b.color);
  EXPECT_EQ(a.coverage, b.coverage);
}

}  // namespace
}  // namespace sightline::bsp
