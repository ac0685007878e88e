// Scenes as bytes: the round trip keeps every field, and anything but intact bytes of this
// format is refused with a reason.
#include <sightline/scene.hpp>

#include <gtest/gtest.h>

#include <sightline/error.hpp>

#include "mesh/scene_hash.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline {
namespace {

Scene default_scene() { return load_scene(testing::data_dir() / "default" / "scene.json"); }

TEST(SceneBytes, TheRoundTripKeepsEveryField) {
  const Scene a = default_scene();
  const Scene b = scene_from_bytes(scene_to_bytes(a));
  EXPECT_EQ(b.source, a.source);
  EXPECT_EQ(b.vertices, a.vertices);
  EXPECT_EQ(b.triangles, a.triangles);
  EXPECT_EQ(b.triangle_mesh, a.triangle_mesh);
  ASSERT_EQ(b.meshes.size(), a.meshes.size());
  for (std::size_t m = 0; m < a.meshes.size(); ++m) {
    EXPECT_EQ(b.meshes[m].name, a.meshes[m].name);
    EXPECT_EQ(b.meshes[m].file, a.meshes[m].file);
    EXPECT_EQ(b.meshes[m].transform, a.meshes[m].transform);
    EXPECT_EQ(b.meshes[m].color, a.meshes[m].color);
    EXPECT_EQ(b.meshes[m].opacity, a.meshes[m].opacity);
    EXPECT_EQ(b.meshes[m].first_triangle, a.meshes[m].first_triangle);
    EXPECT_EQ(b.meshes[m].report.format, a.meshes[m].report.format);
    EXPECT_EQ(b.meshes[m].report.signed_volume, a.meshes[m].report.signed_volume);
    EXPECT_EQ(b.meshes[m].report.closed, a.meshes[m].report.closed);
  }
  ASSERT_EQ(b.cameras.size(), a.cameras.size());
  for (std::size_t c = 0; c < a.cameras.size(); ++c) {
    EXPECT_EQ(b.cameras[c].name, a.cameras[c].name);
    EXPECT_EQ(b.cameras[c].spec.camera.eye, a.cameras[c].spec.camera.eye);
    EXPECT_EQ(b.cameras[c].spec.has_clip, a.cameras[c].spec.has_clip);
  }
  EXPECT_EQ(b.bounds.min, a.bounds.min);
  EXPECT_EQ(scene_content_hash(b), scene_content_hash(a));
  EXPECT_EQ(scene_to_bytes(b), scene_to_bytes(a));
}

TEST(SceneBytes, EveryKindOfCameraRoundTrips) {
  Scene a = default_scene();
  Camera look_at = a.cameras.front().spec.camera;
  Camera calibrated = look_at, orthographic = look_at;
  calibrated.pinhole = Pinhole{400.5, 401.25, 300.0, 200.0, PixelCenters::Half};
  calibrated.distortion = Distortion{Distortion::Model::Fisheye, 0.01, -0.002, 0.0003, 1e-5};
  orthographic.orthographic = Orthographic{0.0625};
  a.cameras.clear();
  for (const Camera& c : {look_at, calibrated, orthographic}) a.cameras.push_back({"c" + std::to_string(a.cameras.size()), {c, true, true}});
  const Scene b = scene_from_bytes(scene_to_bytes(a));
  ASSERT_EQ(b.cameras.size(), 3u);
  for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(b.cameras[c].spec.camera, a.cameras[c].spec.camera) << c;
}

TEST(SceneBytes, DamagedBytesAreRefusedWithTheReason) {
  const std::vector<std::uint8_t> bytes = scene_to_bytes(default_scene());
  const auto refused_with = [](const std::vector<std::uint8_t>& b, const std::string& reason) {
    try {
      (void)scene_from_bytes(b, "pickle");
      ADD_FAILURE() << "accepted bytes that should say " << reason;
    } catch (const Error& e) {
      EXPECT_EQ(e.subject(), "pickle");
      EXPECT_NE(e.detail().find(reason), std::string::npos) << e.what();
      EXPECT_EQ(e.kind(), ErrorKind::FileFormat) << e.what();
    }
  };
  refused_with({}, "not a Sightline scene");
  refused_with(std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + 100), "corrupted");  // the checksum covers the cut
  std::vector<std::uint8_t> flipped = bytes;
  flipped[bytes.size() / 3] ^= 1;
  refused_with(flipped, "checksum");
  std::vector<std::uint8_t> version = bytes;
  version[8] = 9;
  refused_with(version, "unsupported format version 9");
  std::vector<std::uint8_t> junk(64, 0xAB);
  refused_with(junk, "not a Sightline scene");
}

}  // namespace
}  // namespace sightline
