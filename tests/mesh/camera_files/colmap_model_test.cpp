// COLMAP sparse models: the text fixture read by hand-checked values, text and binary giving the
// same cameras, projection in COLMAP's convention worked by hand, each lens model's parameters in
// their Distortion fields, zero-distortion models as pinholes, and every malformed input (a folding
// distortion, an unsupported model) refused with an error naming the file and the image.
#include <sightline/camera_files.hpp>

#include <gtest/gtest.h>
#include <limits>
#include <sstream>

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
  EXPECT_FALSE(pinhole.distortion.has_value());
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

// Each model's parameters after the principal point, in the order models.h lists them, land in the
// Distortion field of the same name; text and binary give the same camera.
TEST(ColmapModel, LensParametersLandInTheirDistortionFieldsInTextAndBinary) {
  using M = Distortion::Model;
  struct Case {
    const char* model;
    ColmapTestCamera camera;
    Pinhole k;
    Distortion distortion;
  };
  const Case cases[] = {
      {"SIMPLE_RADIAL", {1, 2, 640, 480, {500, 320, 240, 0.05}}, {500, 500, 320, 240}, {.model = M::OpenCv, .k1 = 0.05}},
      {"RADIAL",
       {1, 3, 640, 480, {500, 320, 240, 0.05, -0.01}},
       {500, 500, 320, 240},
       {.model = M::OpenCv, .k1 = 0.05, .k2 = -0.01}},
      {"OPENCV",
       {1, 4, 640, 480, {500, 510, 320, 240, 0.05, -0.01, 0.001, -0.002}},
       {500, 510, 320, 240},
       {.model = M::OpenCv, .k1 = 0.05, .k2 = -0.01, .p1 = 0.001, .p2 = -0.002}},
      {"FULL_OPENCV",
       {1, 6, 640, 480, {500, 510, 320, 240, 0.05, -0.01, 0.001, -0.002, 0.003, 0.02, -0.004, 0.0005}},
       {500, 510, 320, 240},
       {.model = M::OpenCv, .k1 = 0.05, .k2 = -0.01, .k3 = 0.003, .k4 = 0.02, .k5 = -0.004, .k6 = 0.0005, .p1 = 0.001,
        .p2 = -0.002}},
      {"OPENCV_FISHEYE",
       {1, 5, 640, 480, {500, 510, 320, 240, 0.05, -0.01, 0.002, -0.001}},
       {500, 510, 320, 240},
       {.model = M::Fisheye, .k1 = 0.05, .k2 = -0.01, .k3 = 0.002, .k4 = -0.001}},
  };
  const ColmapTestImage image{1, {1, 0, 0, 0}, {0, 0, 5}, 1, "a.jpg"};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.model);
    std::ostringstream line;
    line.precision(17);
    line << "1 " << c.model << " 640 480";
    for (const double p : c.camera.params) line << ' ' << p;
    TempDir dir;
    const Camera text =
        read_camera_file(write_text_model(dir, line.str() + "\n", "1 1 0 0 0 0 0 5 1 a.jpg\n\n"))[0].spec.camera;
    const Camera binary = read_camera_file(write_binary_model(dir, {c.camera}, {image}))[0].spec.camera;
    Pinhole k = c.k;
    k.pixel_centers = PixelCenters::Half;
    EXPECT_EQ(*text.pinhole, k);
    ASSERT_TRUE(text.distortion.has_value());
    EXPECT_TRUE(*text.distortion == c.distortion);
    EXPECT_TRUE(text == binary);
  }
}

// Points through the fixture's distorted cameras, by the formulas of sightline/camera.hpp.
TEST(ColmapModel, DistortedProjectionMatchesTheHandComputation) {
  const std::vector<NamedCamera> cameras = read_camera_file(camera_fixture("colmap_lens"));
  ASSERT_EQ(cameras.size(), 2u);
  // a.jpg: R = I, t = (0, 0, 5); world (0.6, 0.3, -3) is camera (0.6, 0.3, 2): x = 0.3, y = 0.15,
  // r^2 = 0.1125, radial = 1 + 0.1 r^2 - 0.02 r^4 = 1.010996875,
  // x_d = 0.3 radial + 2 (0.001) x y - 0.002 (r^2 + 2 x^2) = 0.3028040625,
  // y_d = 0.15 radial + 0.001 (r^2 + 2 y^2) + 2 (-0.002) x y = 0.15162703125:
  // u = 500 x_d + 320 = 471.40203125, v = 510 y_d + 240 = 317.3297859375.
  const std::vector<glm::dvec3> a_points{{0.6, 0.3, -3.0}};
  const auto a = project_points(cameras[0].spec.camera, a_points);
  EXPECT_NEAR(a[0].x, 471.40203125, 1e-9);
  EXPECT_NEAR(a[0].y, 317.3297859375, 1e-9);
  // fish.jpg: R = [[0, 0, 1], [1, 0, 0], [0, 1, 0]], t = (0.25, -0.5, 6); world (0, -4, 0.5) is
  // camera (0.75, -0.5, 2): r = |(0.375, -0.25)| = 0.450693909433, a = atan(r) = 0.423430831922,
  // a_d = a (1 + 0.05 a^2 - 0.01 a^4 + 0.002 a^6 - 0.001 a^8) = 0.427095081715:
  // u = 400 (a_d / r) 0.375 + 320.5, v = 400 (a_d / r) (-0.25) + 240.5.
  const std::vector<glm::dvec3> fish_points{{0.0, -4.0, 0.5}};
  const auto fish = project_points(cameras[1].spec.camera, fish_points);
  EXPECT_NEAR(fish[0].x, 462.645835380476, 1e-9);
  EXPECT_NEAR(fish[0].y, 145.736109746350, 1e-9);
}

TEST(ColmapModel, FisheyeWithZeroCoefficientsIsStillAFisheye) {
  TempDir dir;
  const auto cameras = read_camera_file(
      write_text_model(dir, "4 OPENCV_FISHEYE 640 480 500 500 320 240 0 0 0 0\n", "1 1 0 0 0 0 0 5 4 fish.jpg\n\n"));
  const Camera& c = cameras[0].spec.camera;
  EXPECT_EQ(*c.pinhole, (Pinhole{500, 500, 320, 240, PixelCenters::Half}));
  ASSERT_TRUE(c.distortion.has_value());
  EXPECT_TRUE(*c.distortion == Distortion{.model = Distortion::Model::Fisheye});
}

// The message names the file and, when the fault is one image's, the image.
TEST(ColmapModel, RefusesAFoldingDistortionNamingTheFileAndTheImage) {
  const auto model = camera_fixture("bad/colmap_distorted");
  SL_EXPECT_ERROR_KIND(read_camera_file(model), ErrorKind::FileFormat,
                       (model / "images.txt").string() +
                           ": image 'a.jpg': camera model OPENCV (camera 1), k1 = -2, k2 = 0, p1 = 0, p2 = 0: lens "
                           "distortion refused: the distortion folds the image");
  TempDir dir;
  const auto bin = write_binary_model(dir, {{1, 4, 640, 480, {300, 300, 320, 240, -2, 0, 0, 0}}},
                                      {{1, {1, 0, 0, 0}, {0, 0, 5}, 1, "a.jpg"}});
  SL_EXPECT_ERROR_KIND(read_camera_file(bin), ErrorKind::FileFormat,
                       (bin / "images.bin").string() +
                           ": image 'a.jpg': camera model OPENCV (camera 1), k1 = -2, k2 = 0, p1 = 0, p2 = 0: lens "
                           "distortion refused: the distortion folds the image");
}

TEST(ColmapModel, RefusesAFisheyeReaching90DegreesOffAxis) {
  const auto model = camera_fixture("bad/colmap_fisheye_wide");
  SL_EXPECT_ERROR_KIND(read_camera_file(model), ErrorKind::FileFormat,
                       (model / "images.txt").string() +
                           ": image 'fish.jpg': camera model OPENCV_FISHEYE (camera 1), k1 = 0, k2 = 0, k3 = 0, k4 = 0: "
                           "lens distortion refused: the fisheye image reaches 90 degrees off axis");
}

TEST(ColmapModel, RefusesModelsNoDistortionMatchesNamingThem) {
  const std::string zeros8 = " 0 0 0 0 0 0 0 0", zeros12 = zeros8 + " 0 0 0 0";
  const std::pair<std::string, std::string> cases[] = {
      {"FOV 640 480 500 500 320 240 0.1", "camera model FOV (camera 1) with omega = 0.1 is not supported"},
      {"SIMPLE_RADIAL_FISHEYE 640 480 500 320 240 0", "camera model SIMPLE_RADIAL_FISHEYE (camera 1) is not supported"},
      {"RADIAL_FISHEYE 640 480 500 320 240 0 0", "camera model RADIAL_FISHEYE (camera 1) is not supported"},
      {"THIN_PRISM_FISHEYE 640 480 500 500 320 240" + zeros8,
       "camera model THIN_PRISM_FISHEYE (camera 1) is not supported"},
      {"RAD_TAN_THIN_PRISM_FISHEYE 640 480 500 500 320 240" + zeros12,
       "camera model RAD_TAN_THIN_PRISM_FISHEYE (camera 1) is not supported"},
  };
  for (const auto& [line, fragment] : cases) {
    TempDir dir;
    const auto model = write_text_model(dir, "1 " + line + "\n", "1 1 0 0 0 0 0 5 1 a.jpg\n\n");
    SL_EXPECT_ERROR_KIND(read_camera_file(model), ErrorKind::FileFormat,
                         (model / "images.txt").string() + ": image 'a.jpg': " + fragment);
  }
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
