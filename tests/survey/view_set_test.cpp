#include "survey/view_set.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <random>
#include <set>

#include "check/check_views.hpp"
#include "core/view_transform.hpp"

namespace sightline::survey {
namespace {

SurveyPlan cells_plan(std::uint32_t samples, std::uint32_t tests) {
  SurveyPlan p;
  p.source = ViewSource::Cells;
  p.cells = {3, 2, 2};
  p.region.min = {0, 0, 0};
  p.region.max = {3, 4, 8};
  p.scene_bounds = p.region;
  p.samples_per_cell = samples;
  p.test_points = tests;
  p.width = p.height = 16;
  p.seed = 7;
  return p;
}

TEST(ViewSet, SphereViewsAreCheckViews) {
  SurveyPlan p;
  p.sphere_views = 9;
  p.scene_bounds.min = {-1, -1, -1};
  p.scene_bounds.max = {1, 2, 3};
  const ViewSet views(p);
  const std::vector<Camera> expected = check::sphere_views(p.scene_bounds, 9, 640, 480);
  ASSERT_EQ(views.size(), 9u);
  for (std::uint64_t i = 0; i < 9; ++i) {
    const ViewSpec v = views.view(i);
    EXPECT_EQ(v.kind, ViewKind::Sphere);
    EXPECT_EQ(v.camera.eye, expected[i].eye);
    EXPECT_EQ(v.camera.far, expected[i].far);
  }
  EXPECT_EQ(views.view(3).name, "sphere00003");
}

TEST(ViewSet, CellIndicesAreCellThenPointThenFace) {
  const SurveyPlan p = cells_plan(2, 1);
  const ViewSet views(p);
  ASSERT_EQ(views.size(), 12u * 3 * 6);
  std::uint64_t i = 0;
  for (std::uint64_t cell = 0; cell < 12; ++cell)
    for (std::uint32_t point = 0; point < 3; ++point)
      for (int face = 0; face < 6; ++face, ++i) {
        const ViewSpec v = views.view(i);
        ASSERT_EQ(v.cell, cell);
        ASSERT_EQ(v.point, point);
        ASSERT_EQ(v.face, face);
        ASSERT_EQ(v.kind, point < 2 ? ViewKind::Sample : ViewKind::Test);
        ASSERT_TRUE(views.cell_box(cell).contains(v.position));
        ASSERT_EQ(v.camera.eye, v.position);
      }
  EXPECT_EQ(views.view(6 * 3 * 5 + 6 * 2 + 4).name, "cell5/t0/+z");
  EXPECT_EQ(views.cell_coordinates(5), (std::array<std::uint32_t, 3>{2, 1, 0}));
  EXPECT_EQ(views.cell_coordinates(7), (std::array<std::uint32_t, 3>{1, 0, 1}));
}

TEST(ViewSet, PointsDependOnSeedCellAndNumberOnly) {
  const ViewSet two(cells_plan(2, 3)), five(cells_plan(5, 3));
  for (std::uint64_t cell = 0; cell < 12; ++cell) {
    for (std::uint32_t k = 0; k < 2; ++k) EXPECT_EQ(two.point_position(cell, false, k), five.point_position(cell, false, k));
    for (std::uint32_t k = 0; k < 3; ++k) EXPECT_EQ(two.point_position(cell, true, k), five.point_position(cell, true, k));
    EXPECT_NE(two.point_position(cell, false, 0), two.point_position(cell, true, 0));  // tests are not samples
  }
  SurveyPlan other = cells_plan(2, 3);
  other.seed = 8;
  EXPECT_NE(ViewSet(other).point_position(0, false, 0), two.point_position(0, false, 0));
}

TEST(ViewSet, SixCubeFacesSeeEveryDirection) {
  Bounds bounds;
  bounds.min = {-10, -10, -10};
  bounds.max = {10, 10, 10};
  const glm::dvec3 eye{0.5, -0.25, 1.0};
  std::vector<Camera> faces;
  for (int f = 0; f < kCubeFaces; ++f) faces.push_back(cube_face_camera(eye, f, 64, bounds));
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n;
  for (int trial = 0; trial < 2000; ++trial) {
    const glm::dvec3 d = glm::normalize(glm::dvec3(n(rng), n(rng), n(rng)));
    int seen_by = 0;
    for (const Camera& c : faces) {
      const glm::dvec4 clip = projection_matrix(c) * view_matrix(c) * glm::dvec4(eye + 5.0 * d, 1.0);
      if (clip.w > 0 && std::abs(clip.x) <= clip.w && std::abs(clip.y) <= clip.w) ++seen_by;
    }
    ASSERT_GE(seen_by, 1) << "direction " << d.x << " " << d.y << " " << d.z;
  }
}

// An eye far from the origin (a region of +-1e30) still has a view direction along each axis.
TEST(ViewSet, CubeFacesFarFromTheOriginLookAlongTheirAxes) {
  Bounds bounds;
  bounds.min = {-1, -1, -1};
  bounds.max = {1, 1, 1};
  for (const glm::dvec3& eye : {glm::dvec3(-8.6e29, 8.9e29, 9.2e29), glm::dvec3(3e15, 0.5, -1.0)})
    for (int f = 0; f < kCubeFaces; ++f) {
      const Camera c = cube_face_camera(eye, f, 16, bounds);
      EXPECT_NO_THROW(validate_camera(c, "face")) << f;
      const glm::dvec3 forward = make_view_transform(c).forward;
      EXPECT_EQ((forward.x == 0.0) + (forward.y == 0.0) + (forward.z == 0.0), 2) << f;  // along one axis
      EXPECT_NEAR(glm::length(forward), 1.0, 1e-15) << f;
    }
}

TEST(ViewSet, BadCameraLinesCarryAnErrorNamingTheLine) {
  SurveyPlan p;
  p.source = ViewSource::Cameras;
  p.cameras_file = "cams.jsonl";
  p.scene_bounds.min = {-1, -1, -1};
  p.scene_bounds.max = {1, 1, 1};
  p.camera_lines = {{1, R"({"eye":[0,0,5],"target":[0,0,0],"width":20,"height":10})", ""},
                    {2, R"({"eye":[0,0,5],"target":[0,0,0]})", ""},
                    {4, R"({"eye":[0,0,5]})", ""},
                    {5, R"({"eye":[0,0,5],"target":[0,0,5]})", ""},
                    {7, R"({"eye":[0,0,5], nonsense)", ""}};
  const ViewSet views(p);
  EXPECT_TRUE(views.view(0).error.empty());
  EXPECT_EQ(views.view(0).camera.width, 20);  // the line's size, as no --width was given
  EXPECT_EQ(views.view(1).camera.width, 640);
  for (std::uint64_t i = 2; i < 5; ++i) {
    const ViewSpec v = views.view(i);
    EXPECT_EQ(v.error.rfind("cams.jsonl:" + std::to_string(v.line) + ":", 0), 0u) << v.error;
  }
  p.size_given = true;
  p.width = 33;
  p.height = 22;
  EXPECT_EQ(ViewSet(p).view(0).camera.width, 33);
}

}  // namespace
}  // namespace sightline::survey
