// scene_camera and frame_scene: a scene's named cameras completed as the command completes them,
// and the automatic camera that frames the whole scene.
#include <sightline/scene.hpp>

#include <array>
#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <string>
#include <vector>

#include <sightline/error.hpp>

namespace sightline {
namespace {

// Two triangles spanning the box [-1, 4] x [-2, 5] x [-3, 6]: cameras are fitted to the bounds.
Scene box_scene() {
  const std::vector<glm::dvec3> positions = {{-1, -2, -3}, {4, -2, -3}, {4, 5, -3}, {-1, 5, 6}};
  const std::vector<Triangle> triangles = {{0, 1, 2}, {0, 2, 3}};
  MeshArrays mesh;
  mesh.vertices = positions;
  mesh.triangles = triangles;
  const std::array<MeshArrays, 1> meshes = {mesh};
  return scene_from_meshes(meshes, "box");
}

CameraSpec spec_looking_at_box(bool has_size, bool has_clip) {
  CameraSpec spec;
  spec.camera.eye = {10, 8, 20};
  spec.camera.target = {1.5, 1.5, 1.5};
  spec.camera.fov_y_deg = 50;
  spec.camera.width = 320;
  spec.camera.height = 200;
  spec.camera.near = 0.5;
  spec.camera.far = 80;
  spec.has_size = has_size;
  spec.has_clip = has_clip;
  return spec;
}

std::array<glm::dvec3, 8> corners(const Bounds& b) {
  std::array<glm::dvec3, 8> out;
  for (int i = 0; i < 8; ++i)
    out[i] = {(i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z};
  return out;
}

TEST(SceneCamera, CompleteSpecIsReturnedAsWritten) {
  Scene scene = box_scene();
  scene.cameras.push_back({"main", spec_looking_at_box(true, true)});
  const Camera c = scene_camera(scene, "main");
  EXPECT_EQ(c.eye, glm::dvec3(10, 8, 20));
  EXPECT_EQ(c.target, glm::dvec3(1.5, 1.5, 1.5));
  EXPECT_EQ(c.fov_y_deg, 50);
  EXPECT_EQ(c.width, 320);
  EXPECT_EQ(c.height, 200);
  EXPECT_EQ(c.near, 0.5);
  EXPECT_EQ(c.far, 80);
}

TEST(SceneCamera, MissingClipPlanesAreFittedSoTheWholeBoxIsBetweenThem) {
  Scene scene = box_scene();
  scene.cameras.push_back({"fit", spec_looking_at_box(true, false)});
  const Camera c = scene_camera(scene, "fit");
  EXPECT_NE(c.near, 0.5);
  const glm::dvec3 forward = glm::normalize(c.target - c.eye);
  for (const glm::dvec3& p : corners(scene.bounds)) {
    const double depth = glm::dot(p - c.eye, forward);
    EXPECT_GE(depth, c.near);
    EXPECT_LE(depth, c.far);
  }
}

TEST(SceneCamera, SizeOverrideReplacesTheSpecsSize) {
  Scene scene = box_scene();
  scene.cameras.push_back({"main", spec_looking_at_box(true, true)});
  const Camera c = scene_camera(scene, "main", 64, 48);
  EXPECT_EQ(c.width, 64);
  EXPECT_EQ(c.height, 48);
}

TEST(SceneCamera, UnknownNameIsAnErrorListingTheScenesCameras) {
  Scene scene = box_scene();
  scene.cameras.push_back({"main", spec_looking_at_box(true, true)});
  scene.cameras.push_back({"top", spec_looking_at_box(true, true)});
  try {
    (void)scene_camera(scene, "side");
    FAIL() << "no error for an unknown camera";
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), "box");
    EXPECT_EQ(e.detail(), "no camera 'side' (cameras: main, top)");
    EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument);
  }
}

TEST(SceneCamera, InvalidCompletedCameraNamesSceneAndCamera) {
  Scene scene = box_scene();
  CameraSpec spec = spec_looking_at_box(true, true);
  spec.camera.target = spec.camera.eye;
  scene.cameras.push_back({"broken", spec});
  try {
    (void)scene_camera(scene, "broken");
    FAIL() << "no error for eye == target";
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), "box: camera 'broken'");
    EXPECT_EQ(e.kind(), ErrorKind::FileFormat);  // a scene's cameras are read from its file
  }
}

TEST(SceneCamera, ABadSizeOverrideIsTheCallersFaultAndABadSpecStaysTheFiles) {
  Scene scene = box_scene();
  scene.cameras.push_back({"main", spec_looking_at_box(true, true)});
  CameraSpec wide = spec_looking_at_box(true, true);
  wide.camera.fov_y_deg = 180;
  scene.cameras.push_back({"wide", wide});
  try {
    (void)scene_camera(scene, "main", 0, 48);
    FAIL() << "no error for a zero width";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument) << e.what();
  }
  try {
    (void)scene_camera(scene, "wide", 64, 48);
    FAIL() << "no error for fov_y_deg 180";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::FileFormat) << e.what();
  }
}

TEST(FrameScene, EveryCornerOfTheBoundsProjectsInsideTheImageAndTheClipRange) {
  const Scene scene = box_scene();
  for (const auto& [w, h] : {std::pair{640, 480}, std::pair{200, 600}}) {
    const Camera c = frame_scene(scene, w, h, 40.0);
    EXPECT_EQ(c.width, w);
    EXPECT_EQ(c.fov_y_deg, 40.0);
    const glm::dmat4 view = glm::lookAt(c.eye, c.target, c.up);
    const glm::dmat4 projection = glm::perspective(glm::radians(c.fov_y_deg), double(w) / h, c.near, c.far);
    for (const glm::dvec3& p : corners(scene.bounds)) {
      const glm::dvec4 clip = projection * view * glm::dvec4(p, 1.0);
      EXPECT_GE(clip.w, c.near);
      EXPECT_LE(clip.w, c.far);
      EXPECT_LE(std::abs(clip.x / clip.w), 1.0) << w << "x" << h;
      EXPECT_LE(std::abs(clip.y / clip.w), 1.0) << w << "x" << h;
    }
  }
}

TEST(FrameScene, EmptySceneIsAnErrorNamingTheScene) {
  Scene scene;
  scene.source = "nothing.json";
  try {
    (void)frame_scene(scene);
    FAIL() << "no error for an empty scene";
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), "nothing.json");
    EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument);
  }
}

TEST(FrameScene, BadImageSizeIsRejectedByCameraValidation) {
  EXPECT_THROW((void)frame_scene(box_scene(), 0, 480), Error);
}

}  // namespace
}  // namespace sightline
