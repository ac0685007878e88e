// The fast z-buffer's SIMD front end (vertex pass and lane setup, per instruction set) against
// the scalar setup of raster/primitive_setup.hpp, record by record: same primitives kept, same
// snapped vertices, depth weights, bounds, coarse depth bound and kernel tier.
#include <cstring>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "raster/binning_p.hpp"
#include "raster/fast_setup_p.hpp"
#include "raster/raster_isa.hpp"
#include "tests/support/random_scenes.hpp"
#include "tests/support/scene_builder.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline::raster {
namespace {

lanes::Functions kernels_for(RasterIsa isa) {
  switch (isa) {
    case RasterIsa::Avx512: return lanes::functions_avx512();
    case RasterIsa::Avx2: return lanes::functions_avx2();
    default: return lanes::functions_scalar();
  }
}

// Records the scalar path makes: setup_primitive, then make_record, in id order.
std::vector<binned::Triangle> scalar_records(const Scene& scene, const PreparedView& prepared, const TileGrid& grid,
                                             PrimitiveStats& stats) {
  std::vector<binned::Triangle> records;
  SetupBatch batch;
  for (std::uint32_t id = 0; id < scene.triangles.size(); ++id) {
    const std::size_t n = setup_primitive(scene, prepared, id, batch, stats);
    for (std::size_t k = 0; k < n; ++k) records.push_back(make_record(batch[k], id, grid));
  }
  return records;
}

// Returns the number of records compared (per instruction set).
std::size_t expect_same_setup(const Scene& scene, const Camera& camera, int subpixel_bits, CullMode cull,
                              const std::string& what) {
  const PreparedView prepared = prepare_view(scene, camera, subpixel_bits, cull);
  const TileGrid grid = make_tile_grid(camera.width, camera.height, subpixel_bits);
  PrimitiveStats expected_stats;
  const std::vector<binned::Triangle> expected = scalar_records(scene, prepared, grid, expected_stats);
  for (RasterIsa isa : {RasterIsa::Scalar, RasterIsa::Avx2, RasterIsa::Avx512}) {
    if (!isa_supported(isa)) continue;
    FrontEnd front;
    prepare_front_end(scene, camera, subpixel_bits, cull, kernels_for(isa), front);
    SetupChunk chunk;
    chunk.begin = 0;
    chunk.end = static_cast<std::uint32_t>(scene.triangles.size());
    setup_chunk(scene, front, grid, nullptr, nullptr, chunk);
    const std::string where = fmt::format("{} (S={}, {})", what, subpixel_bits, isa_name(isa));
    EXPECT_EQ(chunk.primitives.rasterized, expected_stats.rasterized) << where;
    EXPECT_EQ(chunk.primitives.culled_backface, expected_stats.culled_backface) << where;
    EXPECT_EQ(chunk.primitives.degenerate, expected_stats.degenerate) << where;
    EXPECT_EQ(chunk.record_count, expected.size()) << where;
    if (chunk.record_count != expected.size()) continue;
    for (std::size_t k = 0; k < expected.size(); ++k) {
      const binned::Triangle &got = chunk.records[k], &want = expected[k];
      EXPECT_EQ(got.id, want.id) << where << " record " << k;
      if (got.id != want.id) break;
      EXPECT_EQ(std::memcmp(got.head, want.head, sizeof got.head), 0) << where << " id " << want.id;
      EXPECT_EQ(std::memcmp(got.dw, want.dw, sizeof got.dw), 0) << where << " id " << want.id;
      EXPECT_EQ(got.z_bound, want.z_bound) << where << " id " << want.id;
      EXPECT_EQ(got.min_x_tier, want.min_x_tier) << where << " id " << want.id;
      EXPECT_EQ(got.max_x, want.max_x) << where << " id " << want.id;
      EXPECT_EQ(got.min_y, want.min_y) << where << " id " << want.id;
      EXPECT_EQ(got.max_y, want.max_y) << where << " id " << want.id;
    }
  }
  return expected.size();
}

TEST(FastSetup, LaneSetupEqualsTheScalarSetupOnRandomSoups) {
  const int cases = 8 * sightline::testing::test_scale();
  std::size_t compared = 0;
  for (int seed = 1; seed <= cases; ++seed) {
    const Scene scene = sightline::testing::random_soup(static_cast<unsigned>(seed), 500);
    const Camera camera = sightline::testing::random_camera(static_cast<unsigned>(seed), 317, 211);
    for (int s : {1, 4, 8, 16}) compared += expect_same_setup(scene, camera, s, CullMode::Off, fmt::format("soup {}", seed));
  }
  EXPECT_GT(compared, 1000u * static_cast<std::size_t>(cases));
}

TEST(FastSetup, LaneSetupEqualsTheScalarSetupOnHugeTrianglesAndClosedMeshes) {
  for (int seed = 1; seed <= 4; ++seed) {
    const Scene scene = sightline::testing::huge_triangle_soup(static_cast<unsigned>(seed), 200, 1e5);
    const Camera camera = sightline::testing::random_camera(static_cast<unsigned>(seed) + 50, 640, 480);
    for (int s : {4, 16}) expect_same_setup(scene, camera, s, CullMode::Off, fmt::format("huge {}", seed));
  }
  // Back-face culling in the lanes: boxes seen from outside, culling forced on and automatic.
  Scene boxes;
  boxes.source = "boxes";
  for (int i = 0; i < 20; ++i)
    sightline::testing::append_box(boxes, {-3.0 + 0.3 * i, -0.5, -4.0 - 0.2 * i}, {-2.8 + 0.3 * i, 0.4, -3.7 - 0.2 * i});
  Camera camera = sightline::testing::random_camera(3, 300, 200);
  camera.eye = {0.2, 0.3, 1.0};
  camera.target = {0, 0, -4};
  for (CullMode cull : {CullMode::Auto, CullMode::On}) {
    const PreparedView prepared = prepare_view(boxes, camera, 8, cull);
    PrimitiveStats stats;
    scalar_records(boxes, prepared, make_tile_grid(camera.width, camera.height, 8), stats);
    EXPECT_GT(stats.culled_backface, 100u);
    EXPECT_GT(expect_same_setup(boxes, camera, 8, cull, "boxes"), 50u);
  }
}

}  // namespace
}  // namespace sightline::raster
