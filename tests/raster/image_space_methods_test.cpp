// Scanline (Watkins) and Warnock resolve visibility their own way on the z-buffer's snapped
// triangles, so their frames must equal the reference z-buffer's bit for bit.
#include <gtest/gtest.h>

#include "raster/render_zbuffer.hpp"
#include "raster/scanline_surfaces.hpp"
#include "raster/warnock.hpp"
#include "tests/support/random_scenes.hpp"
#include "tests/support/scene_builder.hpp"
#include "tests/support/test_paths.hpp"
#include "visible_surface_oracle.hpp"

namespace sightline::raster {
namespace {

void expect_equal_to_zbuffer(const Scene& scene, const Camera& camera, int bits, const std::string& what) {
  ZBufferOptions z_options;
  z_options.subpixel_bits = bits;
  const Frame z = render_zbuffer_reference(scene, camera, z_options);
  const SurfaceOptions options{bits, CullMode::Auto};
  ScanlineStats scan_stats;
  WarnockStats warnock_stats;
  const Frame scan = render_scanline(scene, camera, options, &scan_stats);
  const Frame warnock = render_warnock(scene, camera, options, &warnock_stats);
  EXPECT_EQ(scan.id, z.id) << "scanline, " << what;
  EXPECT_EQ(scan.depth, z.depth) << "scanline, " << what;
  EXPECT_EQ(warnock.id, z.id) << "warnock, " << what;
  EXPECT_EQ(warnock.depth, z.depth) << "warnock, " << what;
}

TEST(ImageSpaceMethods, ScanlineAndWarnockEqualTheZBufferOnRandomScenes) {
  const int cases = 10 * sightline::testing::test_scale();
  for (int seed = 1; seed <= cases; ++seed)
    for (int bits : {4, 8, 16}) {
      const Scene scene = sightline::testing::random_soup(static_cast<unsigned>(seed), 250);
      const Camera camera = sightline::testing::random_camera(static_cast<unsigned>(seed), 97, 71);
      expect_equal_to_zbuffer(scene, camera, bits, "seed " + std::to_string(seed) + " bits " + std::to_string(bits));
    }
}

TEST(ImageSpaceMethods, CoplanarDuplicatesKeepTheFirstTriangleLikeTheZBuffer) {
  Scene scene;
  scene.source = "dup";
  sightline::testing::append_mesh(scene, {{-1, -1, -3}, {1, -1, -3}, {0, 1, -3}}, {{0, 1, 2}}, "a");
  sightline::testing::append_mesh(scene, {{-1, -1, -3}, {1, -1, -3}, {0, 1, -3}}, {{0, 1, 2}}, "b");
  Camera c;
  c.eye = {0, 0, 0};
  c.target = {0, 0, -1};
  c.width = c.height = 48;
  c.near = 0.5;
  c.far = 10;
  expect_equal_to_zbuffer(scene, c, 8, "duplicates");
  const Frame warnock = render_warnock(scene, c, {});
  for (std::uint32_t id : warnock.id) EXPECT_NE(id, 1u);
}

TEST(ImageSpaceMethods, WarnockDecidesLargeAreasWithoutGoingToPixels) {
  Scene scene;
  scene.source = "quads";
  sightline::testing::append_mesh(scene, {{-9, -9, -6}, {9, -9, -6}, {9, 9, -6}, {-9, 9, -6}}, {{0, 1, 2}, {0, 2, 3}}, "back");
  sightline::testing::append_mesh(scene, {{-1, -1, -3}, {1, -1, -3}, {1, 1, -3}, {-1, 1, -3}}, {{0, 1, 2}, {0, 2, 3}}, "front");
  Camera c;
  c.eye = {0, 0, 0};
  c.target = {0, 0, -1};
  c.width = c.height = 256;
  c.near = 0.5;
  c.far = 10;
  WarnockStats stats;
  render_warnock(scene, c, {}, &stats);
  EXPECT_GT(stats.surrounder, 0u);
  EXPECT_LT(stats.pixels, 256u * 256u / 4);  // most of the image is decided above pixel level
}

}  // namespace
}  // namespace sightline::raster
