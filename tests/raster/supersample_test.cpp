// Supersampling: the sample patterns' contracts, the one-sample box filter reproducing the aliased
// z-buffer image bit for bit, and every method converging to the exact area-sampled image
// (bsp/exact_coverage.hpp) as the samples grow, on a fixed-seed scene, for every filter.
#include <cmath>
#include <gtest/gtest.h>
#include <set>

#include "bsp/build_tree.hpp"
#include "bsp/exact_coverage.hpp"
#include <sightline/error.hpp>
#include "raster/render_zbuffer.hpp"
#include "raster/supersample.hpp"
#include "raycast/supersample_raycast.hpp"
#include "tests/support/calibrated_camera.hpp"
#include "tests/support/random_scenes.hpp"

namespace sightline::raster {
namespace {

TEST(SamplePattern, ParsesNamesAndRejectsBadCounts) {
  EXPECT_EQ(parse_sampling("none").pattern, SamplePattern::Center);
  EXPECT_EQ(parse_sampling("jitter:16").samples, 16);
  EXPECT_EQ(parse_sampling("halton:7").pattern, SamplePattern::Halton);
  EXPECT_THROW(parse_sampling("grid:8"), Error);      // not a square
  EXPECT_THROW(parse_sampling("random:0"), Error);
  EXPECT_THROW(parse_sampling("random:4x"), Error);
  EXPECT_THROW(parse_sampling("poisson:4"), Error);
  EXPECT_THROW(parse_sampling("grid"), Error);
  EXPECT_EQ(sampling_name(parse_sampling("grid:9")), "grid:9");
}

TEST(SamplePattern, GridAndJitterPutOneSampleInEveryCell) {
  for (const char* name : {"grid:16", "jitter:16"}) {
    const SamplingSpec spec = parse_sampling(name);
    std::set<int> cells;
    for (int k = 0; k < 16; ++k) {
      const glm::dvec2 o = sample_offset(spec, 5, 9, k);
      ASSERT_TRUE(o.x >= 0.0 && o.x < 1.0 && o.y >= 0.0 && o.y < 1.0);
      cells.insert(static_cast<int>(o.x * 4) + 4 * static_cast<int>(o.y * 4));
    }
    EXPECT_EQ(cells.size(), 16u) << name;
  }
}

TEST(SamplePattern, DeterministicPerSeedAndSharedOnlyWhereStated) {
  SamplingSpec a = parse_sampling("random:8"), b = a;
  b.seed = 2;
  EXPECT_EQ(sample_offset(a, 3, 4, 5), sample_offset(a, 3, 4, 5));
  EXPECT_NE(sample_offset(a, 3, 4, 5), sample_offset(b, 3, 4, 5));
  EXPECT_NE(sample_offset(a, 3, 4, 5), sample_offset(a, 4, 4, 5));  // drawn per pixel
  const SamplingSpec h = parse_sampling("halton:8");
  EXPECT_EQ(sample_offset(h, 3, 4, 5), sample_offset(h, 40, 1, 5));  // shared
  EXPECT_TRUE(pattern_is_shared(SamplePattern::Halton));
  EXPECT_FALSE(pattern_is_shared(SamplePattern::Jitter));
}

TEST(Supersample, OneCentreSampleWithTheBoxFilterIsTheAliasedImage) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Scene scene = testing::random_soup(seed, 60);
    const Camera camera = testing::random_camera(seed, 96, 64);
    const Frame aliased = render_zbuffer(scene, camera);
    const LinearImage image = render_supersampled_zbuffer(scene, camera, {}, default_filter(FilterKind::Box));
    Frame frame = make_frame(camera.width, camera.height);
    write_linear_colors(image, frame);
    EXPECT_EQ(frame.color, aliased.color) << "seed " << seed;
  }
}

TEST(Supersample, TapWeightsOfEverySampleIntegrateTheFilter) {
  // Over a dense shared grid, the taps a pixel receives sum to the filter's integral: one.
  for (const FilterKind kind : {FilterKind::Box, FilterKind::Tent, FilterKind::Gaussian}) {
    const SamplingSpec spec = parse_sampling("grid:4096");
    double total = 0.0;
    for (int k = 0; k < spec.samples; ++k)
      for (const SampleTap& t : sample_taps(default_filter(kind), sample_offset(spec, 0, 0, k))) total += t.w;
    EXPECT_NEAR(total / spec.samples, 1.0, 1e-3) << filter_name(kind);
  }
}

double rmse(const LinearImage& a, const std::vector<glm::dvec3>& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i)
    for (int c = 0; c < 3; ++c) sum += (a.color[i][c] - b[i][c]) * (a.color[i][c] - b[i][c]);
  return std::sqrt(sum / (3.0 * static_cast<double>(b.size())));
}

void expect_convergence_to_the_exact_coverage(const Camera& camera) {
  const Scene scene = testing::random_soup(11, 40);
  bsp::Tree tree = bsp::build_tree(scene, {});
  const raycast::RayCaster caster(scene);
  for (const FilterKind kind : {FilterKind::Box, FilterKind::Tent, FilterKind::Gaussian}) {
    const PixelFilter filter = default_filter(kind);
    // Back faces are drawn everywhere (open soup): the same surfaces as the ray caster's.
    ZBufferOptions options;
    options.cull = CullMode::Off;
    const std::vector<glm::dvec3> exact = bsp::render_exact_coverage(scene, tree, camera, {filter, CullMode::Off}).color;
    for (const char* pattern : {"grid", "jitter", "random", "halton"}) {
      std::vector<double> errors;
      for (const int n : {1, 16, 256}) {
        const SamplingSpec spec = parse_sampling(std::string(pattern) + ":" + std::to_string(n));
        const LinearImage image = pattern_is_shared(spec.pattern)
                                      ? render_supersampled_zbuffer(scene, camera, spec, filter, options)
                                      : raycast::render_supersampled_raycast(scene, caster, camera, spec, filter);
        errors.push_back(rmse(image, exact));
      }
      EXPECT_LT(errors[1], errors[0]) << pattern << " " << filter_name(kind);
      EXPECT_LT(errors[2], errors[1]) << pattern << " " << filter_name(kind);
      // Measured at 256 samples: random 2.1e-3 .. 3.4e-3 (its N^-1/2 from 5.5e-2 at one sample),
      // the stratified and low-discrepancy patterns 3.7e-4 .. 1.0e-3.
      const bool random = std::string(pattern) == "random";
      EXPECT_LT(errors[2], random ? 5e-3 : 1.5e-3) << pattern << " " << filter_name(kind);
      EXPECT_LT(errors[2], (random ? 0.1 : 0.05) * errors[0]) << pattern << " " << filter_name(kind);
    }
  }
}

TEST(Supersample, EveryMethodConvergesToTheExactCoverage) { expect_convergence_to_the_exact_coverage(testing::random_camera(11, 64, 48)); }

TEST(Supersample, EveryMethodConvergesToTheExactCoverageThroughAnOrthographicCamera) {
  // Parallel rays: the z-buffer's samples by translating the scene, the ray caster's from each
  // sample's own origin, the exact coverage from the tree ordered by the viewer's direction.
  expect_convergence_to_the_exact_coverage(testing::orthographic_variant(testing::random_camera(11, 64, 48)));
}

}  // namespace
}  // namespace sightline::raster
