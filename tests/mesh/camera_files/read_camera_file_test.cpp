// read_camera_file: format detection, Sightline's own camera JSON, I/O errors, and every file in
// fixtures/cameras/bad/ refused with a FileFormat error naming it.
#include <sightline/camera_files.hpp>

#include <gtest/gtest.h>
#include <map>

#include <sightline/error.hpp>
#include "tests/mesh/camera_files/camera_files_test_util.hpp"

namespace sightline {
namespace {

using testing::camera_fixture;
using testing::TempDir;

TEST(ReadCameraFile, SightlineCameraJsonIsOneCameraNamedByTheStem) {
  const std::vector<NamedCamera> cameras = read_camera_file(camera_fixture("viewpoint.json"));
  ASSERT_EQ(cameras.size(), 1u);
  EXPECT_EQ(cameras[0].name, "viewpoint");
  EXPECT_EQ(cameras[0].spec.camera.eye, glm::dvec3(0, 0, 5));
  EXPECT_EQ(cameras[0].spec.camera.fov_y_deg, 40.0);
  EXPECT_FALSE(cameras[0].spec.camera.pinhole.has_value());
  EXPECT_TRUE(cameras[0].spec.has_size);   // as the file gives them
  EXPECT_FALSE(cameras[0].spec.has_clip);
}

TEST(ReadCameraFile, AByteOrderMarkBeforeTheJsonIsSkipped) {
  TempDir dir;
  const auto file = dir.write("bom.json", "\xEF\xBB\xBF{\"eye\": [0, 0, 5], \"target\": [0, 0, 0]}");
  const std::vector<NamedCamera> cameras = read_camera_file(file);
  ASSERT_EQ(cameras.size(), 1u);
  EXPECT_EQ(cameras[0].spec.camera.eye, glm::dvec3(0, 0, 5));
}

TEST(ReadCameraFile, MissingFilesAreFileIoErrors) {
  TempDir dir;
  SL_EXPECT_ERROR_KIND(read_camera_file(dir.path() / "absent.json"), ErrorKind::FileIo,
                       (dir.path() / "absent.json").string() + ": file not found");
}

TEST(ReadCameraFile, TextThatIsNotJsonIsRefusedWithAHintAboutColmapNames) {
  TempDir dir;
  const auto path = dir.write("my_cameras.txt", "1 PINHOLE 640 480 500 500 320 240\n");
  SL_EXPECT_ERROR_KIND(read_camera_file(path), ErrorKind::FileFormat,
                       path.string() + ": not a camera file: expected a JSON object");
  SL_EXPECT_ERROR(read_camera_file(path), "a file named cameras.txt, images.txt, cameras.bin or images.bin");
}

TEST(ReadCameraFile, JsonSyntaxErrorsNameTheLine) {
  TempDir dir;
  const auto path = dir.write("t.json", "{\"frames\": [\n  {\"file_path\": \"a\",}\n]}");
  SL_EXPECT_ERROR_KIND(read_camera_file(path), ErrorKind::FileFormat, path.string() + ": line 2, column");
}

TEST(ReadCameraFile, AFileWithoutCamerasIsRefused) {
  TempDir dir;
  const auto path = dir.write("t.json", R"({"fl_x": 100, "w": 4, "h": 4, "frames": []})");
  SL_EXPECT_ERROR_KIND(read_camera_file(path), ErrorKind::FileFormat, path.string() + ": the file holds no cameras");
  dir.write("m/cameras.txt", "# no cameras\n");
  dir.write("m/images.txt", "# no images\n");
  SL_EXPECT_ERROR_KIND(read_camera_file(dir.path() / "m"), ErrorKind::FileFormat, "the file holds no cameras");
}

// Each bad fixture with what its message must say beyond the file's name.
TEST(ReadCameraFile, EveryBadFixtureIsAFileFormatErrorNamingTheFile) {
  const std::map<std::string, std::string> fragments = {
      {"colmap_distorted", "image 'a.jpg': camera model OPENCV (camera 1), k1 = -2, k2 = 0, p1 = 0, p2 = 0: lens "
                           "distortion refused: the distortion folds the image"},
      {"colmap_duplicate_name", "image 'a.jpg': the name is used by images 1 and 2"},
      {"colmap_fisheye_wide", "image 'fish.jpg': camera model OPENCV_FISHEYE (camera 1), k1 = 0, k2 = 0, k3 = 0, "
                              "k4 = 0: lens distortion refused: the fisheye image reaches 90 degrees off axis"},
      {"colmap_missing_camera", "image 'b.jpg': image 2 uses camera 7"},
      {"colmap_nan_focal", "cameras.txt: line 1: camera 1 parameter 1 must be a finite number, got 'nan'"},
      {"colmap_no_points_lines", "images.txt: line 2: image 'a.jpg': expected its POINTS2D line"},
      {"colmap_unknown_model", "cameras.txt: line 1: camera 1: unknown camera model 'PINHOLE_PLUS'"},
      {"colmap_zero_focal", "images.txt: image 'z.jpg': "},
      {"not_a_camera.json", "not a camera file this reader knows"},
      {"open3d_reflection.json", "open3d_reflection.json: camera '1': "},
      {"open3d_short_matrix.json", "intrinsic_matrix: expected 9 numbers, got 8"},
      {"transforms_distorted.json", "frame 'images/0001.png': camera model OPENCV, k1 = -2, k2 = 0, k3 = 0, p1 = 0, "
                                    "p2 = 0: lens distortion refused: the distortion folds the image"},
      {"transforms_fisheye_wide.json", "frame 'images/0001.png': camera model OPENCV_FISHEYE, k1 = 0, k2 = 0, k3 = 0, "
                                       "k4 = 0: lens distortion refused: the fisheye image reaches 90 degrees"},
      {"transforms_negative_focal.json", "frame 'images/0002.png': "},
      {"transforms_no_matrix.json", "frame 'images/0002.png': frames[1]: missing required key 'transform_matrix'"},
      {"transforms_scaled_pose.json", "frame 'images/0001.png': "},
  };
  std::size_t seen = 0;
  for (const auto& entry : std::filesystem::directory_iterator(camera_fixture("bad"))) {
    const std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    ++seen;
    const auto fragment = fragments.find(name);
    ASSERT_NE(fragment, fragments.end()) << "a bad fixture without an expected message: add it to the table";
    SL_EXPECT_ERROR_KIND(read_camera_file(entry.path()), ErrorKind::FileFormat, entry.path().string());
    SL_EXPECT_ERROR_KIND(read_camera_file(entry.path()), ErrorKind::FileFormat, fragment->second);
  }
  EXPECT_EQ(seen, fragments.size());
}

}  // namespace
}  // namespace sightline
