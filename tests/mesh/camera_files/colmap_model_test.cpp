// COLMAP sparse models: the text fixture read by hand-checked values, text and binary giving the
// same cameras, projection in COLMAP's convention worked by hand, the accepted zero-distortion
// models, and every malformed input refused with an error naming the file and the image.
#include <sightline/camera_files.hpp>

#include <gtest/gtest.h>
#include <limits>

#include <sightline/error.hpp>
#include "tests/mesh/camera_files/camera_files_test_util.hpp"

namespace sightline {
namespace {

using testing::camera_fixture;
using testing::colmap_cameras_bin;
using testing::colmap_images_bin;
using testing::ColmapTestCamera;
using testing::ColmapTestImage;
using testing::fixture_cameras;
using testing::fixture_images;
using testing::TempDir;

// A model folder holding the binary pair of these cameras and images.
std::filesystem::path write_binary_model(const TempDir& dir, const std::vector<ColmapTestCamera>& cameras,
                                         const std::vector<ColmapTestImage>& images, const std::string& folder = "bin") {
  dir.write(folder + "/cameras.bin", colmap_cameras_bin(cameras));
  dir.write(folder + "/images.bin", colmap_images_bin(images));
  return dir.path() / folder;
}

std::filesystem::path write_text_model(const TempDir& dir, const std::string& cameras, const std::string& images,
                                       const std::string& folder = "txt") {
  dir.write(folder + "/cameras.txt", cameras);
  dir.write(folder + "/images.txt", images);
  return dir.path() / folder;
}

TEST(ColmapModel, TextFixtureGivesOneCameraPerImageInFileOrder) {
  const std::vector<NamedCamera> cameras = read_camera_file(camera_fixture("colmap"));
  ASSERT_EQ(cameras.size(), 3u);
  EXPECT_EQ(cameras[0].name, "front.jpg");
  EXPECT_EQ(cameras[1].name, "side.jpg");
  EXPECT_EQ(cameras[2].name, "top.png");
  for (const NamedCamera& c : cameras) {
    EXPECT_TRUE(c.spec.has_size) << c.name;
    EXPECT_FALSE(c.spec.has_clip) << c.name;
    ASSERT_TRUE(c.spec.camera.pinhole.has_value()) << c.name;
    EXPECT_EQ(c.spec.camera.pinhole->pixel_centers, PixelCenters::Half) << c.name;
  }
  const Camera& front = cameras[0].spec.camera;
  EXPECT_EQ(front.width, 640);
  EXPECT_EQ(front.height, 480);
  EXPECT_EQ(*front.pinhole, (Pinhole{520.5, 515.25, 320.5, 240.75, PixelCenters::Half}));
  // Identity rotation, t = (0, 0, 5): the eye is -R^T t, looking down +Z of the world.
  EXPECT_NEAR(front.eye.x, 0.0, 1e-12);
  EXPECT_NEAR(front.eye.y, 0.0, 1e-12);
  EXPECT_NEAR(front.eye.z, -5.0, 1e-12);
  const Camera& side = cameras[1].spec.camera;
  EXPECT_EQ(side.width, 320);
  EXPECT_EQ(*side.pinhole, (Pinhole{300, 300, 160, 120, PixelCenters::Half}));  // SIMPLE_PINHOLE: one f
}

TEST(ColmapModel, TextAndBinaryOfTheSameModelGiveIdenticalCameras) {
  TempDir dir;
  const std::vector<NamedCamera> text = read_camera_file(camera_fixture("colmap"));
  const std::vector<NamedCamera> binary = read_camera_file(write_binary_model(dir, fixture_cameras(), fixture_images()));
  ASSERT_EQ(text.size(), binary.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    EXPECT_EQ(text[i].name, binary[i].name);
    EXPECT_TRUE(text[i].spec.camera == binary[i].spec.camera) << text[i].name;
    EXPECT_EQ(text[i].spec.has_size, binary[i].spec.has_size);
  }
}

TEST(ColmapModel, ReadsTheModelFromItsFolderOrAnyOfItsFiles) {
  TempDir dir;
  const auto bin = write_binary_model(dir, fixture_cameras(), fixture_images());
  const std::vector<NamedCamera> from_folder = read_camera_file(camera_fixture("colmap"));
  for (const auto& path : {camera_fixture("colmap/cameras.txt"), camera_fixture("colmap/images.txt"),
                           bin / "cameras.bin", bin / "images.bin", bin}) {
    const std::vector<NamedCamera> cameras = read_camera_file(path);
    ASSERT_EQ(cameras.size(), from_folder.size()) << path;
    for (std::size_t i = 0; i < cameras.size(); ++i)
      EXPECT_TRUE(cameras[i].spec.camera == from_folder[i].spec.camera) << path << " " << cameras[i].name;
  }
}

TEST(ColmapModel, AFolderWithBothPairsReadsTheBinaryOneAsColmapDoes) {
  TempDir dir;
  auto cameras = fixture_cameras();
  cameras[0].params[0] = 999.0;  // only the binary pair has this focal length
  write_binary_model(dir, cameras, fixture_images(), "model");
  for (const char* name : {"cameras.txt", "images.txt"})
    std::filesystem::copy_file(camera_fixture(std::string("colmap/") + name), dir.path() / "model" / name);
  EXPECT_EQ(read_camera_file(dir.path() / "model")[0].spec.camera.pinhole->fx, 999.0);
  EXPECT_EQ(read_camera_file(dir.path() / "model" / "images.txt")[0].spec.camera.pinhole->fx, 520.5);
}

TEST(ColmapModel, ProjectionMatchesTheHandComputationInColmapsConvention) {
  const std::vector<NamedCamera> cameras = read_camera_file(camera_fixture("colmap"));
  // front: R = I, t = (0, 0, 5); world (0.3, -0.2, 1) is camera (0.3, -0.2, 6):
  // u = 520.5 * 0.3 / 6 + 320.5 = 346.525, v = 515.25 * -0.2 / 6 + 240.75 = 223.575.
  const std::vector<glm::dvec3> front_points{{0.3, -0.2, 1.0}};
  const auto front = project_points(cameras[0].spec.camera, front_points);
  EXPECT_NEAR(front[0].x, 346.525, 1e-9);
  EXPECT_NEAR(front[0].y, 223.575, 1e-9);
  // top: q = (0.5, 0.5, 0.5, 0.5) is R = [[0, 0, 1], [1, 0, 0], [0, 1, 0]], t = (0.25, -0.5, 6);
  // world (1, 2, 3) is camera (3.25, 0.5, 8): u = 700 * 3.25 / 8 + 400 = 684.375,
  // v = 700 * 0.5 / 8 + 300 = 343.75.
  const std::vector<glm::dvec3> top_points{{1.0, 2.0, 3.0}};
  const auto top = project_points(cameras[2].spec.camera, top_points);
  EXPECT_NEAR(top[0].x, 684.375, 1e-9);
  EXPECT_NEAR(top[0].y, 343.75, 1e-9);
}

TEST(ColmapModel, ZeroDistortionModelsGiveThePinholeCamera) {
  TempDir dir;
  const std::string images = "1 1 0 0 0 0 0 5 1 a.jpg\n\n";
  const Camera pinhole =
      read_camera_file(write_text_model(dir, "1 PINHOLE 640 480 500 500 320 240\n", images, "pinhole"))[0].spec.camera;
  for (const char* line : {"1 SIMPLE_PINHOLE 640 480 500 320 240", "1 SIMPLE_RADIAL 640 480 500 320 240 0",
                           "1 RADIAL 640 480 500 320 240 0 0", "1 OPENCV 640 480 500 500 320 240 0 0 0 0",
                           "1 FULL_OPENCV 640 480 500 500 320 240 0 0 0 0 0 0 0 0", "1 FOV 640 480 500 500 320 240 0"}) {
    TempDir model;
    const Camera camera = read_camera_file(write_text_model(model, std::string(line) + "\n", images))[0].spec.camera;
    EXPECT_TRUE(camera == pinhole) << line;
  }
}

TEST(ColmapModel, KeepsTheWholeImageNameAsColmapWroteIt) {
  TempDir dir;
  const auto cameras = read_camera_file(
      write_text_model(dir, "1 PINHOLE 640 480 500 500 320 240\n", "1 1 0 0 0 0 0 5 1 my photo 01.jpg  \r\n\r\n"));
  EXPECT_EQ(cameras[0].name, "my photo 01.jpg");
}

// The message names the file and, when the fault is one image's, the image.
TEST(ColmapModel, RefusesLensDistortionNamingTheImageAndTheCoefficient) {
  TempDir dir;
  const auto model = write_text_model(dir, "1 OPENCV 640 480 500 500 320 240 0 0 0.25 0\n",
                                      "1 1 0 0 0 0 0 5 1 a.jpg\n\n");
  SL_EXPECT_ERROR_KIND(read_camera_file(model), ErrorKind::FileFormat,
                       (model / "images.txt").string() +
                           ": image 'a.jpg': camera model OPENCV (camera 1) with p1 = 0.25: lens distortion is not "
                           "supported yet");
}

TEST(ColmapModel, RefusesFisheyeModelsEvenWithZeroCoefficients) {
  TempDir dir;
  const auto model = write_text_model(dir, "4 OPENCV_FISHEYE 640 480 500 500 320 240 0 0 0 0\n",
                                      "1 1 0 0 0 0 0 5 4 fish.jpg\n\n");
  SL_EXPECT_ERROR_KIND(read_camera_file(model), ErrorKind::FileFormat, "image 'fish.jpg': camera model OPENCV_FISHEYE");
}

TEST(ColmapModel, RefusesUnknownModelNamesAndIds) {
  TempDir dir;
  const auto text = write_text_model(dir, "# c\n1 PINHOLE_PLUS 640 480 1 2 3 4\n", "1 1 0 0 0 0 0 5 1 a.jpg\n\n");
  SL_EXPECT_ERROR_KIND(read_camera_file(text), ErrorKind::FileFormat,
                       (text / "cameras.txt").string() + ": line 2: camera 1: unknown camera model 'PINHOLE_PLUS'");
  auto cameras = fixture_cameras();
  cameras[1].model_id = 99;
  const auto bin = write_binary_model(dir, cameras, fixture_images());
  SL_EXPECT_ERROR_KIND(read_camera_file(bin), ErrorKind::FileFormat,
                       (bin / "cameras.bin").string() + ": camera record 2 of 3: camera 2: unknown camera model id 99");
}

TEST(ColmapModel, RefusesAParameterCountThatDoesNotMatchTheModel) {
  TempDir dir;
  const auto model = write_text_model(dir, "1 PINHOLE 640 480 500 500 320\n", "1 1 0 0 0 0 0 5 1 a.jpg\n\n");
  SL_EXPECT_ERROR_KIND(read_camera_file(model), ErrorKind::FileFormat,
                       "line 1: camera 1: camera model PINHOLE has 4 parameters, got 3");
}

TEST(ColmapModel, RefusesAnImageWhoseCameraIsMissing) {
  TempDir dir;
  const auto model = write_text_model(dir, "1 PINHOLE 640 480 500 500 320 240\n",
                                      "1 1 0 0 0 0 0 5 1 a.jpg\n\n2 1 0 0 0 0 0 6 7 b.jpg\n\n");
  SL_EXPECT_ERROR_KIND(read_camera_file(model), ErrorKind::FileFormat, "images.txt: image 'b.jpg': image 2 uses camera 7");
  auto images = fixture_images();
  images[2].camera_id = 42;
  SL_EXPECT_ERROR_KIND(read_camera_file(write_binary_model(dir, fixture_cameras(), images)), ErrorKind::FileFormat,
                       "images.bin: image 'top.png': image 5 uses camera 42");
}

TEST(ColmapModel, RefusesNonPositiveAndNonFiniteFocalLengths) {
  for (const char* focal : {"0", "-500"}) {
    TempDir dir;
    const auto model = write_text_model(dir, std::string("1 PINHOLE 640 480 ") + focal + " 500 320 240\n",
                                        "1 1 0 0 0 0 0 5 1 z.jpg\n\n");
    SL_EXPECT_ERROR_KIND(read_camera_file(model), ErrorKind::FileFormat,
                         (model / "images.txt").string() + ": image 'z.jpg': ");
  }
  TempDir dir;
  const auto text = write_text_model(dir, "1 PINHOLE 640 480 nan 500 320 240\n", "1 1 0 0 0 0 0 5 1 n.jpg\n\n");
  SL_EXPECT_ERROR_KIND(read_camera_file(text), ErrorKind::FileFormat,
                       "cameras.txt: line 1: camera 1 parameter 1 must be a finite number, got 'nan'");
  auto cameras = fixture_cameras();
  cameras[0].params[1] = std::numeric_limits<double>::quiet_NaN();
  SL_EXPECT_ERROR_KIND(read_camera_file(write_binary_model(dir, cameras, fixture_images())), ErrorKind::FileFormat,
                       "cameras.bin: camera record 1 of 3: a parameter at byte 40 is not a finite number");
}

TEST(ColmapModel, RefusesAZeroQuaternion) {
  auto images = fixture_images();
  images[1].q = {0, 0, 0, 0};
  TempDir dir;
  SL_EXPECT_ERROR_KIND(read_camera_file(write_binary_model(dir, fixture_cameras(), images)), ErrorKind::FileFormat,
                       "images.bin: image 'side.jpg': the rotation quaternion (0, 0, 0, 0) has zero length");
}

TEST(ColmapModel, RefusesDuplicateImageNamesAndIds) {
  TempDir dir;
  const std::string cameras = "1 PINHOLE 640 480 500 500 320 240\n";
  SL_EXPECT_ERROR_KIND(
      read_camera_file(write_text_model(dir, cameras, "1 1 0 0 0 0 0 5 1 a.jpg\n\n2 1 0 0 0 0 0 6 1 a.jpg\n\n", "names")),
      ErrorKind::FileFormat, "image 'a.jpg': the name is used by images 1 and 2");
  SL_EXPECT_ERROR_KIND(
      read_camera_file(write_text_model(dir, cameras, "1 1 0 0 0 0 0 5 1 a.jpg\n\n1 1 0 0 0 0 0 6 1 b.jpg\n\n", "ids")),
      ErrorKind::FileFormat, "images.txt: line 3: image id 1 appears twice");
  SL_EXPECT_ERROR_KIND(read_camera_file(write_text_model(dir, cameras + cameras, "1 1 0 0 0 0 0 5 1 a.jpg\n\n", "cams")),
                       ErrorKind::FileFormat, "cameras.txt: line 2: camera id 1 appears twice");
}

TEST(ColmapModel, RefusesImagesWrittenWithoutTheirPoints2DLines) {
  TempDir dir;
  const auto model = write_text_model(dir, "1 PINHOLE 640 480 500 500 320 240\n",
                                      "1 1 0 0 0 0 0 5 1 a.jpg\n2 1 0 0 0 0 0 6 1 b.jpg\n");
  SL_EXPECT_ERROR_KIND(read_camera_file(model), ErrorKind::FileFormat,
                       "images.txt: line 2: image 'a.jpg': expected its POINTS2D line");
}

TEST(ColmapModel, RefusesImageSizesBeyondTheLimit) {
  auto cameras = fixture_cameras();
  cameras[2].width = std::uint64_t{1} << 40;
  TempDir dir;
  SL_EXPECT_ERROR_KIND(read_camera_file(write_binary_model(dir, cameras, fixture_images())), ErrorKind::FileFormat,
                       "images.bin: image 'top.png': camera 3: the image size 1099511627776x600 is beyond");
  cameras[2].width = kMaxImageSide + 1;  // fits an int: validate_camera's range check speaks
  SL_EXPECT_ERROR_KIND(read_camera_file(write_binary_model(dir, cameras, fixture_images(), "b2")), ErrorKind::FileFormat,
                       "images.bin: image 'top.png': ");
}

TEST(ColmapModel, MissingFilesAreFileIoErrorsNamingThem) {
  TempDir dir;
  dir.write("only_cameras/cameras.txt", "1 PINHOLE 640 480 500 500 320 240\n");
  SL_EXPECT_ERROR_KIND(read_camera_file(dir.path() / "only_cameras"), ErrorKind::FileIo, "not a COLMAP model folder");
  SL_EXPECT_ERROR_KIND(read_camera_file(dir.path() / "only_cameras" / "cameras.txt"), ErrorKind::FileIo,
                       (dir.path() / "only_cameras" / "images.txt").string() + ": file not found");
  SL_EXPECT_ERROR_KIND(read_camera_file(dir.path() / "nowhere" / "images.bin"), ErrorKind::FileIo,
                       (dir.path() / "nowhere" / "images.bin").string() + ": file not found");
}

// Every prefix of either file is refused with FileFormat: no crash, no read past the end.
TEST(ColmapModel, BinaryFilesTruncatedAtEveryByteAreRefused) {
  TempDir dir;
  auto images = fixture_images();
  const std::string cameras_bin = colmap_cameras_bin(fixture_cameras()), images_bin = colmap_images_bin(images);
  for (const bool cut_cameras : {true, false}) {
    const std::string& whole = cut_cameras ? cameras_bin : images_bin;
    for (std::size_t n = 0; n < whole.size(); ++n) {
      dir.write("cut/cameras.bin", cut_cameras ? whole.substr(0, n) : cameras_bin);
      dir.write("cut/images.bin", cut_cameras ? images_bin : whole.substr(0, n));
      const std::string file = (dir.path() / "cut" / (cut_cameras ? "cameras.bin" : "images.bin")).string();
      SL_EXPECT_ERROR_KIND(read_camera_file(dir.path() / "cut"), ErrorKind::FileFormat, file + ": ");
    }
  }
}

TEST(ColmapModel, TruncationErrorsNameTheRecordAndTheByte) {
  TempDir dir;
  // One image, so that the header's count still fits what is left: the record's own fields speak.
  const std::string images_bin = colmap_images_bin({fixture_images()[0]});
  dir.write("cut/cameras.bin", colmap_cameras_bin(fixture_cameras()));
  // The record runs from byte 8 to 8 + 4 + 56 + 4 + 10 ("front.jpg\0") + 8 + 24 = 114: cut in its point.
  dir.write("cut/images.bin", images_bin.substr(0, 100));
  SL_EXPECT_ERROR_KIND(read_camera_file(dir.path() / "cut"), ErrorKind::FileFormat,
                       "images.bin: image record 1 of 1: truncated: POINTS2D (1 entries of 24 bytes from byte 90) "
                       "runs past the end of the file (100 bytes)");
  // Cut inside the name: no NUL byte is left.
  dir.write("cut/images.bin", images_bin.substr(0, 81));
  SL_EXPECT_ERROR_KIND(read_camera_file(dir.path() / "cut"), ErrorKind::FileFormat,
                       "images.bin: image record 1 of 1: truncated: NAME (no NUL byte from byte 72 on)");
  // And inside a camera's parameters.
  dir.write("cut/images.bin", images_bin);
  dir.write("cut/cameras.bin", colmap_cameras_bin({fixture_cameras()[0]}).substr(0, 60));
  SL_EXPECT_ERROR_KIND(read_camera_file(dir.path() / "cut"), ErrorKind::FileFormat,
                       "cameras.bin: camera record 1 of 1: truncated: a parameter (8 bytes at byte 56) runs past the "
                       "end of the file (60 bytes)");
}

TEST(ColmapModel, AbsurdCountsAreRefusedBeforeAnyAllocation) {
  TempDir dir;
  if (std::endian::native != std::endian::little) GTEST_SKIP() << "the byte patching assumes a little-endian machine";
  std::string cameras_bin = colmap_cameras_bin(fixture_cameras());
  const std::uint64_t huge = std::uint64_t{1} << 62;
  std::memcpy(cameras_bin.data(), &huge, sizeof huge);
  dir.write("m/cameras.bin", cameras_bin);
  dir.write("m/images.bin", colmap_images_bin(fixture_images()));
  SL_EXPECT_ERROR_KIND(read_camera_file(dir.path() / "m"), ErrorKind::FileFormat,
                       "cameras.bin: the header counts 4611686018427387904 camera records, but the file's 200 bytes "
                       "hold at most 4");
  // A POINTS2D count near 2^64 must not overflow the bounds check.
  auto images = fixture_images();
  images[0].points2d = 0;
  std::string images_bin = colmap_images_bin(images);
  const std::uint64_t all_ones = ~std::uint64_t{0};
  std::memcpy(images_bin.data() + 8 + 4 + 56 + 4 + 10, &all_ones, sizeof all_ones);
  dir.write("m/cameras.bin", colmap_cameras_bin(fixture_cameras()));
  dir.write("m/images.bin", images_bin);
  SL_EXPECT_ERROR_KIND(read_camera_file(dir.path() / "m"), ErrorKind::FileFormat,
                       "images.bin: image record 1 of 3: truncated: POINTS2D (18446744073709551615 entries");
}

TEST(ColmapModel, RefusesBytesAfterTheLastRecord) {
  TempDir dir;
  dir.write("m/cameras.bin", colmap_cameras_bin(fixture_cameras()) + "xyz");
  dir.write("m/images.bin", colmap_images_bin(fixture_images()));
  SL_EXPECT_ERROR_KIND(read_camera_file(dir.path() / "m"), ErrorKind::FileFormat,
                       "cameras.bin: 3 bytes after the last camera record");
}

}  // namespace
}  // namespace sightline
