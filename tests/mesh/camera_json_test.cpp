// Camera JSON: fields, defaults, the width/height and near/far pairs, type errors with their
// JSON path, and writing a camera back out.
#include "mesh/camera_json.hpp"
#include "mesh/camera_fit.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "tests/mesh/mesh_test_util.hpp"

namespace sightline {
namespace {

using testing::TempDir;

TEST(CameraJson, ParsesEveryField) {
  const CameraSpec spec = parse_camera_json(
      R"({"eye":[1,2,3],"target":[0,0.5,0],"up":[0,0,1],"fov_y_deg":30,"width":640,"height":480,"near":0.5,"far":50})",
      "cam.json");
  EXPECT_EQ(spec.camera.eye, glm::dvec3(1, 2, 3));
  EXPECT_EQ(spec.camera.target, glm::dvec3(0, 0.5, 0));
  EXPECT_EQ(spec.camera.up, glm::dvec3(0, 0, 1));
  EXPECT_EQ(spec.camera.fov_y_deg, 30.0);
  EXPECT_EQ(spec.camera.width, 640);
  EXPECT_EQ(spec.camera.height, 480);
  EXPECT_EQ(spec.camera.near, 0.5);
  EXPECT_EQ(spec.camera.far, 50.0);
  EXPECT_TRUE(spec.has_size);
  EXPECT_TRUE(spec.has_clip);
}

TEST(CameraJson, DefaultsUpFovSizeAndClip) {
  const CameraSpec spec = parse_camera_json(R"({"eye":[0,0,5],"target":[0,0,0]})", "cam.json");
  EXPECT_EQ(spec.camera.up, glm::dvec3(0, 1, 0));
  EXPECT_EQ(spec.camera.fov_y_deg, 45.0);
  EXPECT_FALSE(spec.has_size);
  EXPECT_FALSE(spec.has_clip);
}

TEST(CameraJson, AcceptsIntegralNumbersWrittenWithAFraction) {
  const CameraSpec spec = parse_camera_json(R"({"eye":[0,0,5],"target":[0,0,0],"width":64.0,"height":48})", "c");
  EXPECT_EQ(spec.camera.width, 64);
}

TEST(CameraJson, RoundTripsThroughCameraToJson) {
  Camera c;
  c.eye = {0.1, -2.5e-7, 3.0 / 7.0};
  c.target = {1e10, 2, 3};
  c.up = {0, 0, 1};
  c.fov_y_deg = 33.3;
  c.width = 17;
  c.height = 19;
  c.near = 1.0 / 3.0;
  c.far = 12345.678;
  const CameraSpec back = parse_camera_json(camera_to_json(c), "round trip");
  EXPECT_EQ(back.camera.eye, c.eye);
  EXPECT_EQ(back.camera.target, c.target);
  EXPECT_EQ(back.camera.up, c.up);
  EXPECT_EQ(back.camera.fov_y_deg, c.fov_y_deg);
  EXPECT_EQ(back.camera.width, c.width);
  EXPECT_EQ(back.camera.height, c.height);
  EXPECT_EQ(back.camera.near, c.near);
  EXPECT_EQ(back.camera.far, c.far);
  EXPECT_TRUE(back.has_size && back.has_clip);
}

TEST(CameraJson, RejectsHalfPairs) {
  SL_EXPECT_ERROR_KIND(parse_camera_json(R"({"eye":[0,0,5],"target":[0,0,0],"width":64})", "cam.json"),
                       ErrorKind::FileFormat, "cam.json: width given without height");
  SL_EXPECT_ERROR_KIND(parse_camera_json(R"({"eye":[0,0,5],"target":[0,0,0],"far":9})", "cam.json"),
                       ErrorKind::FileFormat, "cam.json: far given without near");
}

TEST(CameraJson, RejectsWrongTypesNamingTheField) {
  SL_EXPECT_ERROR_KIND(parse_camera_json(R"({"eye":[0,0],"target":[0,0,0]})", "c.json"), ErrorKind::FileFormat,
                       "c.json: eye: expected 3 numbers, got 2");
  SL_EXPECT_ERROR_KIND(parse_camera_json(R"({"eye":[0,"0",5],"target":[0,0,0]})", "c.json"), ErrorKind::FileFormat,
                       "c.json: eye[1]: expected a number, got string");
  SL_EXPECT_ERROR_KIND(parse_camera_json(R"({"eye":[0,0,5],"target":{}})", "c.json"), ErrorKind::FileFormat,
                       "target: expected an array of 3 numbers, got object");
  SL_EXPECT_ERROR_KIND(parse_camera_json(R"({"eye":[0,0,5],"target":[0,0,0],"fov_y_deg":"wide"})", "c.json"),
                       ErrorKind::FileFormat, "fov_y_deg: expected a number, got string");
  SL_EXPECT_ERROR_KIND(parse_camera_json(R"({"eye":[0,0,5],"target":[0,0,0],"width":640.5,"height":480})", "c.json"),
                       ErrorKind::FileFormat, "width: expected an integer, got 640.5");
  SL_EXPECT_ERROR_KIND(parse_camera_json(R"({"eye":[0,0,5],"target":[0,0,0],"width":true,"height":480})", "c.json"),
                       ErrorKind::FileFormat, "width: expected an integer, got boolean");
  SL_EXPECT_ERROR_KIND(parse_camera_json(R"({"eye":[0,0,5],"target":[0,0,0],"width":1e12,"height":480})", "c.json"),
                       ErrorKind::FileFormat, "width: 1000000000000.0 is out of the integer range");
  SL_EXPECT_ERROR_KIND(parse_camera_json(R"([1,2])", "c.json"), ErrorKind::FileFormat,
                       "c.json: expected a JSON object at the top level, got array");
}

TEST(CameraJson, RejectsMissingAndUnknownKeys) {
  SL_EXPECT_ERROR_KIND(parse_camera_json(R"({"target":[0,0,0]})", "c.json"), ErrorKind::FileFormat,
                       "c.json: missing required key 'eye'");
  SL_EXPECT_ERROR_KIND(
      parse_camera_json(R"({"eye":[0,0,5],"target":[0,0,0],"fov":40})", "c.json"), ErrorKind::FileFormat,
      "c.json: unknown top-level key 'fov' (expected eye, target, up, world_to_camera, camera_to_world, fov_y_deg, fx, "
      "fy, cx, cy, pixel_centers, distortion, orthographic, width, height, near or far)");
}

TEST(CameraJson, ParsesACalibratedKWithItsConventionAndDefaultCentre) {
  const CameraSpec half = parse_camera_json(
      R"({"eye":[0,0,5],"target":[0,0,0],"fx":500,"fy":510,"cx":330.25,"cy":200,"pixel_centers":"half","width":640,"height":480})",
      "c.json");
  ASSERT_TRUE(half.camera.pinhole.has_value());
  EXPECT_EQ(*half.camera.pinhole, (Pinhole{500, 510, 330.25, 200, PixelCenters::Half}));
  // Without cx and cy the principal point is the image centre, in the convention stated.
  const CameraSpec centred =
      parse_camera_json(R"({"eye":[0,0,5],"target":[0,0,0],"fx":500,"fy":500,"width":640,"height":480})", "c.json");
  EXPECT_EQ(*centred.camera.pinhole, (Pinhole{500, 500, 319.5, 239.5, PixelCenters::Integer}));
  SL_EXPECT_ERROR_KIND(parse_camera_json(R"({"eye":[0,0,5],"target":[0,0,0],"fx":500,"fy":500})", "c.json"),
                       ErrorKind::FileFormat, "c.json: fx and fy are in pixels of an image: give width and height with them");
  SL_EXPECT_ERROR_KIND(
      parse_camera_json(R"({"eye":[0,0,5],"target":[0,0,0],"fx":5,"fy":5,"width":6,"height":4,"pixel_centers":"centre"})", "c.json"),
      ErrorKind::FileFormat, "c.json: pixel_centers: expected \"integer\" or \"half\", got \"centre\"");
  SL_EXPECT_ERROR_KIND(parse_camera_json(R"({"eye":[0,0,5],"target":[0,0,0],"cx":3})", "c.json"), ErrorKind::FileFormat,
                       "c.json: cx: given without fx and fy");
}

TEST(CameraJson, ParsesAPoseMatrixInEitherAxes) {
  // The OpenCV identity looks down +Z with y down; the OpenGL identity looks down -Z with y up.
  const CameraSpec cv = parse_camera_json(
      R"({"world_to_camera":[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]],"fx":5,"fy":5,"width":8,"height":8})", "c.json");
  EXPECT_EQ(cv.camera.eye, glm::dvec3(0.0));
  EXPECT_EQ(glm::normalize(cv.camera.target - cv.camera.eye), glm::dvec3(0, 0, 1));
  EXPECT_EQ(cv.camera.up, glm::dvec3(0, -1, 0));
  const CameraSpec gl = parse_camera_json(R"({"camera_to_world":[[1,0,0,2],[0,1,0,3],[0,0,1,4],[0,0,0,1]]})", "c.json");
  EXPECT_EQ(gl.camera.eye, glm::dvec3(2, 3, 4));
  EXPECT_NEAR(glm::length(glm::normalize(gl.camera.target - gl.camera.eye) - glm::dvec3(0, 0, -1)), 0.0, 1e-15);
  EXPECT_EQ(gl.camera.up, glm::dvec3(0, 1, 0));
  SL_EXPECT_ERROR_KIND(parse_camera_json(R"({"camera_to_world":[[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]})", "c.json"),
                       ErrorKind::FileFormat, "c.json: camera_to_world: camera_to_world's rotation part is not orthonormal");
  SL_EXPECT_ERROR_KIND(
      parse_camera_json(R"({"eye":[0,0,1],"target":[0,0,0],"camera_to_world":[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]})", "c.json"),
      ErrorKind::FileFormat, "c.json: give one pose: eye and target, world_to_camera, or camera_to_world");
  SL_EXPECT_ERROR_KIND(parse_camera_json(R"({"world_to_camera":[[1,0,0],[0,1,0],[0,0,1]]})", "c.json"),
                       ErrorKind::FileFormat, "c.json: world_to_camera: expected 4 rows of 4 numbers");
}

TEST(CameraJson, ParsesALensDistortionWithOpenCvsNames) {
  const CameraSpec spec = parse_camera_json(
      R"({"eye":[0,0,5],"target":[0,0,0],"fx":500,"fy":500,"width":640,"height":480,
          "distortion":{"model":"opencv","k1":-0.1,"k2":0.01,"p1":0.001,"p2":-0.002,"k3":0.003}})",
      "c.json");
  ASSERT_TRUE(spec.camera.distortion.has_value());
  EXPECT_EQ(spec.camera.distortion->k1, -0.1);
  EXPECT_EQ(spec.camera.distortion->p2, -0.002);
  EXPECT_EQ(spec.camera.distortion->k4, 0.0);
  SL_EXPECT_ERROR_KIND(
      parse_camera_json(R"({"eye":[0,0,5],"target":[0,0,0],"distortion":{"model":"opencv","k1":0.1}})", "c.json"),
      ErrorKind::FileFormat, "c.json: distortion: a lens distortion needs fx and fy");
  SL_EXPECT_ERROR_KIND(
      parse_camera_json(R"({"eye":[0,0,5],"target":[0,0,0],"fx":5,"fy":5,"width":8,"height":8,"distortion":{"model":"fisheye","p1":0.1}})",
                        "c.json"),
      ErrorKind::FileFormat, "c.json: distortion.p1: not a coefficient of the fisheye model (k1..k4)");
  SL_EXPECT_ERROR_KIND(
      parse_camera_json(R"({"eye":[0,0,5],"target":[0,0,0],"fx":5,"fy":5,"width":8,"height":8,"distortion":{"model":"brown"}})",
                        "c.json"),
      ErrorKind::FileFormat, "c.json: distortion.model: expected \"opencv\" or \"fisheye\", got \"brown\"");
}

TEST(CameraJson, ACalibratedCameraRoundTripsThroughCameraToJson) {
  Camera c;
  c.eye = {0.1, -2.5e-7, 3.0 / 7.0};
  c.target = {1, 2, 3};
  c.width = 33;
  c.height = 21;
  c.pinhole = Pinhole{40.25, 41.0 / 3.0, 17.125, -2.0, PixelCenters::Half};
  const CameraSpec back = parse_camera_json(camera_to_json(c), "round trip");
  EXPECT_EQ(back.camera, c);
  c.distortion = Distortion{Distortion::Model::OpenCv, -0.1, 0.02, 1.0 / 3.0, 0.0, 0.001, -0.002, 0.003, 0.004};
  EXPECT_EQ(parse_camera_json(camera_to_json(c), "round trip").camera, c);
  c.distortion = Distortion{Distortion::Model::Fisheye, 0.01, -0.002, 0.0003, 1e-5};
  EXPECT_EQ(parse_camera_json(camera_to_json(c), "round trip").camera, c);
}

TEST(CameraJson, AnOrthographicCameraParsesRoundTripsAndRefusesAPinholeBesideIt) {
  const CameraSpec spec =
      parse_camera_json(R"({"eye":[0,0,5],"target":[0,0,0],"orthographic":{"pixel_size":0.125},"width":64,"height":48})",
                        "c.json");
  ASSERT_TRUE(spec.camera.orthographic.has_value());
  EXPECT_EQ(spec.camera.orthographic->pixel_size, 0.125);
  Camera c = spec.camera;
  c.orthographic->pixel_size = 1.0 / 3.0;
  EXPECT_EQ(parse_camera_json(camera_to_json(c), "round trip").camera, c);
  // Rendered at another size it shows the same view: 6 units high at 48 or at 96 pixels.
  const Bounds bounds{glm::dvec3(-1.0), glm::dvec3(1.0)};
  EXPECT_EQ(resolve_camera(spec, bounds, "c.json").orthographic->pixel_size, 0.125);
  const Camera twice = resolve_camera(spec, bounds, "c.json", 128, 96);
  EXPECT_EQ(twice.orthographic->pixel_size, 0.0625);
  EXPECT_EQ(twice.width, 128);
  SL_EXPECT_ERROR_KIND(parse_camera_json(R"({"eye":[0,0,5],"target":[0,0,0],"fov_y_deg":40,"orthographic":{"pixel_size":1}})",
                                         "c.json"),
                       ErrorKind::FileFormat, "c.json: fov_y_deg: given with \"orthographic\"");
  SL_EXPECT_ERROR_KIND(parse_camera_json(R"({"eye":[0,0,5],"target":[0,0,0],"orthographic":{"size":1}})", "c.json"),
                       ErrorKind::FileFormat, "size");
  SL_EXPECT_ERROR_KIND(parse_camera_json(R"({"eye":[0,0,5],"target":[0,0,0],"orthographic":{"pixel_size":"1"}})", "c.json"),
                       ErrorKind::FileFormat, "pixel_size");
}

TEST(CameraJson, ReportsSyntaxErrorsWithLineAndColumn) {
  SL_EXPECT_ERROR_KIND(parse_camera_json("{\n  \"eye\": [0, 0, 5],\n  \"target\": [0, 0 0]\n}", "c.json"),
                       ErrorKind::FileFormat, "c.json: line 3, column 19: JSON syntax error");
}

TEST(CameraJson, RejectsAKeyWrittenTwice) {
  SL_EXPECT_ERROR_KIND(parse_camera_json(R"({"eye": [0, 0, 5], "target": [0, 0, 0], "fov_y_deg": 40, "fov_y_deg": 60})", "c.json"),
                       ErrorKind::FileFormat, "c.json: the key 'fov_y_deg' appears twice in one object");
}

TEST(CameraJson, LoadCameraFileNamesTheFile) {
  TempDir dir;
  const auto path = dir.write("view.json", R"({"eye":[0,0,5],"target":[0,0,0],"near":0.1,"far":10})");
  EXPECT_EQ(load_camera_file(path).camera.far, 10.0);
  SL_EXPECT_ERROR_KIND(load_camera_file(dir.path() / "nope.json"), ErrorKind::FileIo, "nope.json: file not found");
  SL_EXPECT_ERROR_KIND(load_camera_file(dir.write("bad.json", "{")), ErrorKind::FileFormat,
                       "bad.json: line 1, column 2: JSON syntax error");
}

}  // namespace
}  // namespace sightline
