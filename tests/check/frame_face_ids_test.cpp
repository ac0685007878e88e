// Frames whose ids are file faces (FrameIds::Faces): a renderer that split the quads along the other
// diagonal wrote them, so its triangles are not Sightline's, but its faces are.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <algorithm>
#include <string>

#include <sightline/checker.hpp>
#include <sightline/error.hpp>
#include <sightline/renderer.hpp>

#include "tests/mesh/mesh_test_util.hpp"

namespace sightline {
namespace {

using testing::TempDir;

// A grid of planar but irregular quads on a tilted plane (so no two quads are alike and no edge is
// axis-aligned), each face written from corner `start` on: start 0 and start 1 split every quad
// along opposite diagonals.
std::string quad_grid_obj(int start) {
  constexpr int kSide = 7;
  std::string obj;
  for (int j = 0; j <= kSide; ++j)
    for (int i = 0; i <= kSide; ++i) {
      const double x = i + 0.23 * ((i * 7 + j * 3) % 5 - 2) / 2.0 * (i > 0 && i < kSide);
      const double y = j + 0.19 * ((i * 2 + j * 5) % 7 - 3) / 3.0 * (j > 0 && j < kSide);
      obj += fmt::format("v {} {} {}\n", x, y, 0.3 * x - 0.2 * y);
    }
  const auto at = [](int i, int j) { return j * (kSide + 1) + i + 1; };
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i) {
      const int corner[4] = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
      obj += fmt::format("f {} {} {} {}\n", corner[start % 4], corner[(start + 1) % 4], corner[(start + 2) % 4],
                         corner[(start + 3) % 4]);
    }
  return obj;
}

FrameConvention ids_as(FrameIds ids) {
  FrameConvention c;
  c.ids = ids;
  return c;
}

struct TwoSplits {
  TempDir dir;
  Renderer ours{load_scene(dir.write("ours.obj", quad_grid_obj(0)))};
  Renderer theirs{load_scene(dir.write("theirs.obj", quad_grid_obj(1)))};
  Camera camera = frame_scene(ours.scene(), 240, 180);

  // Their frame, ids as their faces.
  ExternalFrame their_faces() const {
    const Frame f = theirs.render(camera, Method::ZBuffer).frame;
    ExternalFrame out{.width = f.width, .height = f.height, .depth = {}, .id = f.id};
    for (std::uint32_t& id : out.id)
      if (id != kNoHit) id = theirs.scene().face_of(id);
    return out;
  }
};

TEST(FrameFaceIds, AnotherSplitOfTheSameFacesAgreesOnlyWhenTheIdsAreFaces) {
  const TwoSplits s;
  ASSERT_EQ(s.ours.scene().face_count(), 49u);
  ASSERT_EQ(s.ours.scene().triangle_count(), 98u);
  const ExternalFrame frame = s.their_faces();
  const Checker checker(s.ours);
  const FrameCheck as_faces = checker.check_frame(s.camera, frame, ids_as(FrameIds::Faces));
  EXPECT_EQ(as_faces.wrong_pixels(), 0u);
  EXPECT_GT(as_faces.count(PixelClass::Agree), frame.id.size() / 2);

  // Read as triangle ids the same numbers name other surfaces: the check must see that.
  const FrameCheck as_triangles = checker.check_frame(s.camera, frame, ids_as(FrameIds::Triangles));
  const auto covered = static_cast<std::uint64_t>(std::count_if(frame.id.begin(), frame.id.end(), [](std::uint32_t id) { return id != kNoHit; }));
  EXPECT_GT(as_triangles.count(PixelClass::Error), covered * 9 / 10);
}

TEST(FrameFaceIds, AWrongFaceIsAnErrorAndListedAsTheTriangleUnderThePixel) {
  const TwoSplits s;
  ExternalFrame frame = s.their_faces();
  const Checker checker(s.ours);
  const FrameCheck clean = checker.check_frame(s.camera, frame, ids_as(FrameIds::Faces));
  // Every pixel of face 24 (the middle quad) written as face 0.
  std::uint64_t changed = 0;
  for (std::uint32_t& id : frame.id)
    if (id == 24) id = 0, ++changed;
  ASSERT_GT(changed, 50u);
  const FrameCheck broken = checker.check_frame(s.camera, frame, ids_as(FrameIds::Faces), "frame", 1000);
  EXPECT_EQ(clean.wrong_pixels(), 0u);
  EXPECT_GT(broken.count(PixelClass::Error), changed / 2);
  EXPECT_LE(broken.wrong_pixels(), changed);
  ASSERT_FALSE(broken.listed.empty());
  for (const FramePixel& p : broken.listed) {
    EXPECT_EQ(s.ours.scene().face_of(p.reference_id), 24u);
    EXPECT_EQ(s.ours.scene().face_of(p.frame_id), 0u);
  }
}

TEST(FrameFaceIds, TheDiagonalsInsideAPolygonAreNoEdges) {
  // The middle quad drawn as face 0, with a wide edge tolerance: as face ids, the pixels along the
  // quad's diagonal are errors; the same wrong frame in triangle ids has the diagonal as an edge.
  const TwoSplits s;
  FrameConvention faces = ids_as(FrameIds::Faces), triangles = ids_as(FrameIds::Triangles);
  faces.edge_tolerance_px = triangles.edge_tolerance_px = 1.5;
  ExternalFrame as_faces = s.their_faces();
  for (std::uint32_t& id : as_faces.id)
    if (id == 24) id = 0;
  const Frame ours = s.ours.render(s.camera, Method::ZBuffer).frame;
  ExternalFrame as_triangles{.width = ours.width, .height = ours.height, .depth = {}, .id = ours.id};
  for (std::uint32_t& id : as_triangles.id)
    if (id != kNoHit && s.ours.scene().face_of(id) == 24) id = 0;
  const Checker checker(s.ours);
  const FrameCheck f = checker.check_frame(s.camera, as_faces, faces), t = checker.check_frame(s.camera, as_triangles, triangles);
  // The two frames differ only where the two splits disagree along the quads' outer edges.
  EXPECT_NEAR(double(f.wrong_pixels() + f.count(PixelClass::Edge)), double(t.wrong_pixels() + t.count(PixelClass::Edge)), 3.0);
  EXPECT_GT(f.count(PixelClass::Error), t.count(PixelClass::Error) + 20);
}

TEST(FrameFaceIds, FaceIdsBeyondTheScenesFacesAreRefusedNamingTheRange) {
  const TwoSplits s;
  ExternalFrame frame = s.their_faces();
  for (std::uint32_t& id : frame.id)
    if (id != kNoHit) {
      id = 60;  // a triangle id, but no face
      break;
    }
  const Checker checker(s.ours);
  EXPECT_NO_THROW(checker.check_frame(s.camera, frame, ids_as(FrameIds::Triangles)));
  try {
    checker.check_frame(s.camera, frame, ids_as(FrameIds::Faces));
    FAIL() << "face 60 of 49 was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("the scene's faces are ids 0..48"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sightline
