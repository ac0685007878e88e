// One set of cameras written as a COLMAP model, as the transforms.json nerfstudio makes of it and as
// an Open3D trajectory: every reader must put the same world points on the same pixels (to 1e-9 px),
// positions compared in one convention after each camera's own `pixel_centers` (so a reader that
// labels its K with the wrong convention fails too: Open3D's K is half a pixel less).
#include <sightline/camera_files.hpp>

#include <gtest/gtest.h>
#include <random>

#include "tests/mesh/camera_files/camera_files_test_util.hpp"

namespace sightline {
namespace {

using testing::camera_fixture;
using testing::fixture_cameras;
using testing::fixture_images;
using testing::TempDir;

constexpr double kTolerancePx = 1e-9;

// Points in front of every fixture camera: camera-space points mapped to the world through the
// camera's own pose (the test's inverse of cam_from_world, not the readers').
std::vector<glm::dvec3> points_in_front(const testing::ColmapTestImage& image) {
  std::mt19937 rng(1234 + image.id);
  std::uniform_real_distribution<double> side(-0.4, 0.4), depth(1.0, 20.0);
  const glm::dmat4 camera_to_world = glm::inverse(testing::world_to_camera(image));
  std::vector<glm::dvec3> points;
  for (int i = 0; i < 50; ++i) {
    const double z = depth(rng);
    points.push_back(glm::dvec3(camera_to_world * glm::dvec4(side(rng) * z, side(rng) * z, z, 1.0)));
  }
  return points;
}

// Positions measured from the image's top-left corner (PixelCenters::Half), whatever convention
// the camera's K is stated in.
std::vector<glm::dvec2> project_from_corner(const Camera& camera, std::span<const glm::dvec3> points) {
  std::vector<glm::dvec2> uv = project_points(camera, points);
  const double shift = camera.pinhole->pixel_centers == PixelCenters::Integer ? 0.5 : 0.0;
  for (glm::dvec2& p : uv) p += shift;
  return uv;
}

void expect_same_pixels(const Camera& reference, const Camera& other, std::span<const glm::dvec3> points,
                        const std::string& what) {
  const auto expected = project_from_corner(reference, points);
  const auto got = project_from_corner(other, points);
  ASSERT_EQ(expected.size(), got.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_NEAR(got[i].x, expected[i].x, kTolerancePx) << what << " point " << i;
    EXPECT_NEAR(got[i].y, expected[i].y, kTolerancePx) << what << " point " << i;
  }
}

TEST(CameraFilesAgreement, ColmapNerfstudioAndOpen3dPutPointsOnTheSamePixels) {
  TempDir dir;
  const auto colmap = read_camera_file(camera_fixture("colmap"));
  const auto nerfstudio = read_camera_file(
      dir.write("transforms.json", testing::nerfstudio_transforms_json(fixture_cameras(), fixture_images())));
  const auto open3d =
      read_camera_file(dir.write("trajectory.json", testing::open3d_trajectory_json(fixture_cameras(), fixture_images())));
  const auto images = fixture_images();
  ASSERT_EQ(colmap.size(), images.size());
  ASSERT_EQ(nerfstudio.size(), images.size());
  ASSERT_EQ(open3d.size(), images.size());
  for (std::size_t i = 0; i < images.size(); ++i) {
    const std::vector<glm::dvec3> points = points_in_front(images[i]);
    EXPECT_EQ(nerfstudio[i].name, "./images/" + images[i].name);
    expect_same_pixels(colmap[i].spec.camera, nerfstudio[i].spec.camera, points, "nerfstudio " + images[i].name);
    expect_same_pixels(colmap[i].spec.camera, open3d[i].spec.camera, points, "open3d " + images[i].name);
    EXPECT_EQ(colmap[i].spec.camera.width, open3d[i].spec.camera.width);
    EXPECT_EQ(colmap[i].spec.camera.height, nerfstudio[i].spec.camera.height);
  }
}

// The hand-written fixtures describe the COLMAP fixture's front.jpg and top.png.
TEST(CameraFilesAgreement, HandWrittenFixturesMatchTheColmapFixture) {
  const auto colmap = read_camera_file(camera_fixture("colmap"));
  const auto nerfstudio = read_camera_file(camera_fixture("transforms.json"));
  const auto open3d = read_camera_file(camera_fixture("open3d_trajectory.json"));
  const auto images = fixture_images();
  const std::size_t colmap_index[] = {0, 2};  // front.jpg, top.png
  for (std::size_t i = 0; i < 2; ++i) {
    const std::size_t c = colmap_index[i];
    const std::vector<glm::dvec3> points = points_in_front(images[c]);
    expect_same_pixels(colmap[c].spec.camera, nerfstudio[i].spec.camera, points, "transforms.json " + colmap[c].name);
    expect_same_pixels(colmap[c].spec.camera, open3d[i].spec.camera, points, "open3d " + colmap[c].name);
  }
}

}  // namespace
}  // namespace sightline
