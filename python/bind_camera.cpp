// sightline.Camera: the one camera every method takes (conventions: sightline/camera.hpp), from
// look-at parameters, from OpenCV-style intrinsics and extrinsics, or framing a scene.
#include <cmath>
#include <string>

#include <glm/matrix.hpp>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <sightline/camera.hpp>
#include <sightline/camera_files.hpp>
#include <sightline/scene.hpp>

#include "arrays.hpp"
#include "bindings.hpp"
#include "errors.hpp"

namespace sightline::python {
namespace {

Camera make_camera(py::handle eye, py::handle target, py::handle up, double fov_y_deg, int width, int height,
                   double near, double far) {
  Camera c;
  c.eye = vec3_from(eye, "eye");
  c.target = vec3_from(target, "target");
  c.up = vec3_from(up, "up");
  c.fov_y_deg = fov_y_deg;
  c.width = width;
  c.height = height;
  c.near = near;
  c.far = far;
  validate_camera(c, "camera");
  return c;
}

PixelCenters centers_from(const std::string& name) {
  const auto centers = pixel_centers_from_name(name);
  if (!centers) raise_invalid_argument("pixel_centers", "expected \"integer\" or \"half\", got \"" + name + "\"");
  return *centers;
}

constexpr const char* kCoefficients[] = {"k1", "k2", "k3", "k4", "k5", "k6", "p1", "p2"};

double* coefficient(Distortion& d, int i) {
  double* all[] = {&d.k1, &d.k2, &d.k3, &d.k4, &d.k5, &d.k6, &d.p1, &d.p2};
  return all[i];
}

// {"model": "opencv" | "fisheye", "k1": ..., ...}: absent coefficients are 0.
std::optional<Distortion> distortion_from(const py::object& value) {
  if (value.is_none()) return std::nullopt;
  if (!py::isinstance<py::dict>(value)) raise_invalid_argument("distortion", "expected a dict such as {\"model\": \"opencv\", \"k1\": ...}");
  const py::dict dict = value.cast<py::dict>();
  Distortion d;
  if (!dict.contains("model")) raise_invalid_argument("distortion", "missing \"model\" (\"opencv\" or \"fisheye\")");
  const std::string model = py::str(dict["model"]).cast<std::string>();
  if (model == "fisheye") d.model = Distortion::Model::Fisheye;
  else if (model != "opencv") raise_invalid_argument("distortion", "model: expected \"opencv\" or \"fisheye\", got \"" + model + "\"");
  for (const auto& [key, v] : dict) {
    const std::string name = py::str(key).cast<std::string>();
    if (name == "model") continue;
    int i = 0;
    while (i < 8 && name != kCoefficients[i]) ++i;
    if (i == 8 || (d.model == Distortion::Model::Fisheye && i >= 4))
      raise_invalid_argument("distortion", "unknown coefficient \"" + name + "\" for the " + model + " model");
    *coefficient(d, i) = v.cast<double>();
  }
  return d;
}

py::object distortion_dict(const Camera& c) {
  if (!c.distortion) return py::none();
  Distortion d = *c.distortion;
  py::dict out;
  out["model"] = distortion_model_name(d.model);
  const int count = d.model == Distortion::Model::Fisheye ? 4 : 8;
  for (int i = 0; i < count; ++i) out[kCoefficients[i]] = *coefficient(d, i);
  return out;
}

// The camera with `distortion` added, validated again.
Camera with_distortion(Camera camera, const py::object& distortion) {
  camera.distortion = distortion_from(distortion);
  if (camera.distortion) validate_camera(camera, "distortion");
  return camera;
}

// A required argument that follows optional ones in the signature (world_to_camera may be given
// by its older name instead).
template <class T>
T required(const py::object& value, const char* name) {
  if (value.is_none()) raise_invalid_argument(name, "missing (required)");
  return value.cast<T>();
}

Camera from_intrinsics(py::handle k, py::object world_to_camera, py::object width_arg, py::object height_arg,
                       py::object near_arg, py::object far_arg, const std::string& pixel_centers, py::object distortion,
                       py::object extrinsic) {
  const int width = required<int>(width_arg, "width"), height = required<int>(height_arg, "height");
  const double near = required<double>(near_arg, "near"), far = required<double>(far_arg, "far");
  if (world_to_camera.is_none() == extrinsic.is_none())
    raise_invalid_argument("world_to_camera", world_to_camera.is_none()
                                                  ? "missing: give world_to_camera (or its older name, extrinsic)"
                                                  : "given twice, as world_to_camera and as extrinsic");
  const bool old_name = world_to_camera.is_none();
  CameraIntrinsics intrinsics;
  intrinsics.k = mat3_from(k, "K");
  intrinsics.world_to_camera = old_name ? mat4_from(extrinsic, "extrinsic") : mat4_from(world_to_camera, "world_to_camera");
  intrinsics.pixel_centers = centers_from(pixel_centers);
  return with_distortion(camera_from_intrinsics(intrinsics, width, height, near, far), distortion);
}

Camera from_pose(py::handle camera_to_world, py::handle k, int width, int height, double near, double far,
                 const std::string& pixel_centers, py::object distortion) {
  const glm::dmat3 kk = mat3_from(k, "K");
  if (kk[1][0] != 0.0) raise_invalid_argument("K", "has a skew (K[0][1] != 0); only skew-free pinholes are supported");
  if (kk[0][1] != 0.0 || kk[0][2] != 0.0 || kk[1][2] != 0.0 || kk[2][2] != 1.0)
    raise_invalid_argument("K", "must be [[fx, 0, cx], [0, fy, cy], [0, 0, 1]]");
  const Pinhole pinhole{kk[0][0], kk[1][1], kk[2][0], kk[2][1], centers_from(pixel_centers)};
  return with_distortion(camera_from_pose(mat4_from(camera_to_world, "camera_to_world"), pinhole, width, height, near, far),
                         distortion);
}

// The OpenGL camera-to-world pose (x right, y up, looking down -z) of a camera.
// The pose alone, which an orthographic camera has too (intrinsics_of refuses it: it has no K).
glm::dmat4 world_to_camera_of(Camera c) {
  c.orthographic.reset();
  return intrinsics_of(c).world_to_camera;
}

glm::dmat4 camera_to_world_of(const Camera& c) {
  const glm::dmat4 e = world_to_camera_of(c);
  const glm::dmat3 rt = glm::transpose(glm::dmat3(e));
  glm::dmat4 m(1.0);
  m[0] = glm::dvec4(rt[0], 0.0);
  m[1] = glm::dvec4(-rt[1], 0.0);
  m[2] = glm::dvec4(-rt[2], 0.0);
  m[3] = glm::dvec4(c.eye, 1.0);
  return m;
}

py::array_t<double> project(const Camera& c, py::handle points) {
  const std::vector<glm::dvec3> p = points_from(points, "points");
  const std::vector<glm::dvec2> uv = project_points(c, p);
  py::array_t<double> out({static_cast<py::ssize_t>(uv.size()), py::ssize_t{2}});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < uv.size(); ++i) {
    view(i, 0) = uv[i].x;
    view(i, 1) = uv[i].y;
  }
  return out;
}

std::string vec_text(const glm::dvec3& v) {
  return "(" + py::repr(py::float_(v.x)).cast<std::string>() + ", " + py::repr(py::float_(v.y)).cast<std::string>() +
         ", " + py::repr(py::float_(v.z)).cast<std::string>() + ")";
}

py::object pixel_size_of(const Camera& c) {
  return c.orthographic ? py::object(py::float_(c.orthographic->pixel_size)) : py::object(py::none());
}

py::tuple state_of(const Camera& c) {
  py::object k = py::none();
  if (c.pinhole)
    k = py::make_tuple(c.pinhole->fx, c.pinhole->fy, c.pinhole->cx, c.pinhole->cy, pixel_centers_name(c.pinhole->pixel_centers));
  return py::make_tuple(to_numpy(c.eye), to_numpy(c.target), to_numpy(c.up), c.fov_y_deg, c.width, c.height, c.near, c.far,
                        k, distortion_dict(c), pixel_size_of(c));
}

Camera camera_of_state(const py::tuple& s) {
  if (s.size() != 10 && s.size() != 11) raise_invalid_argument("Camera", "bad pickle state");  // 10: before orthographic
  Camera c;
  c.eye = vec3_from(s[0], "eye");
  c.target = vec3_from(s[1], "target");
  c.up = vec3_from(s[2], "up");
  c.fov_y_deg = s[3].cast<double>();
  c.width = s[4].cast<int>();
  c.height = s[5].cast<int>();
  c.near = s[6].cast<double>();
  c.far = s[7].cast<double>();
  if (!s[8].is_none()) {
    const auto k = s[8].cast<py::tuple>();
    c.pinhole = Pinhole{k[0].cast<double>(), k[1].cast<double>(), k[2].cast<double>(), k[3].cast<double>(),
                        centers_from(k[4].cast<std::string>())};
  }
  c.distortion = distortion_from(s[9]);
  if (s.size() == 11 && !s[10].is_none()) c.orthographic = Orthographic{s[10].cast<double>()};
  validate_camera(c, "camera");
  return c;
}

std::string number_text(double v) { return py::repr(py::float_(v)).cast<std::string>(); }

const char* const kCameraDoc = R"(A camera: a look-at pinhole, a calibrated K with a pose, or orthographic.

Camera(eye, target, ...) looks from `eye` towards `target` with vertical field of view `fov_y_deg`,
square pixels and the principal point at the image centre. Camera.from_intrinsics and
Camera.from_pose take a calibrated K (any fx, fy, cx, cy) in either pixel-centre convention:
"integer" (OpenCV: the top-left pixel's centre is (0, 0)) or "half" (COLMAP, nerfstudio, OpenGL:
it is (0.5, 0.5)). Pixel (x, y): x right, y down, row 0 at the top, sampled at its centre. Depth is
linear view depth; near/far clip in view depth. Raises InvalidArgumentError (a ValueError) when it
cannot make an image (eye == target, up parallel to the view, fov outside (0, 180), fx or fy not
positive, near <= 0, far <= near, a side outside [1, 16384], non-finite values). Camera.orthographic
makes parallel rays along the view direction, each pixel pixel_size scene units wide; methods
"raycast", "zbuffer" and "bsp" render it so far.)";

}  // namespace

std::vector<Camera> cameras_from(py::handle cameras, bool same_size) {
  if (!py::isinstance<py::sequence>(cameras) || py::isinstance<py::str>(cameras))
    throw py::type_error("cameras: expected a Camera or a list of Camera, got " +
                         py::str(py::type::of(cameras).attr("__name__")).cast<std::string>());
  std::vector<Camera> out;
  for (const py::handle c : cameras) {
    if (!py::isinstance<Camera>(c))
      throw py::type_error("cameras[" + std::to_string(out.size()) + "]: expected a Camera, got " +
                           py::str(py::type::of(c).attr("__name__")).cast<std::string>());
    out.push_back(c.cast<Camera>());
    const Camera& first = out.front();
    if (same_size && (out.back().width != first.width || out.back().height != first.height))
      raise_invalid_argument("cameras[" + std::to_string(out.size() - 1) + "]",
                             std::to_string(out.back().width) + "x" + std::to_string(out.back().height) +
                                 ", but cameras[0] is " + std::to_string(first.width) + "x" + std::to_string(first.height) +
                                 " (the views of one call share an image size)");
  }
  if (out.empty()) raise_invalid_argument("cameras", "empty list");
  return out;
}

py::dict read_cameras_py(const std::filesystem::path& path, py::object scene, py::object near, py::object far) {
  if (!scene.is_none() && (!near.is_none() || !far.is_none()))
    raise_invalid_argument("read_cameras", "give the scene (clip planes fitted to it) or near and far, not both");
  if (scene.is_none() && (near.is_none() || far.is_none()))
    raise_invalid_argument("read_cameras", "camera files hold no clip planes: give scene= (fitted to it) or near= and far=");
  const std::vector<FileCamera> cameras = [&] {
    py::gil_scoped_release release;
    return scene.is_none() ? read_cameras(path, near.cast<double>(), far.cast<double>())
                           : read_cameras(path, scene.cast<const Scene&>());
  }();
  py::dict out;
  for (const FileCamera& c : cameras) out[py::str(c.name)] = c.camera;
  return out;
}

void bind_camera(py::module_& m) {
  m.def("read_cameras", &read_cameras_py, py::arg("path"), py::arg("scene") = py::none(), py::arg("near") = py::none(),
        py::arg("far") = py::none(),
        "Every camera of a camera file, {name: Camera} in file order: a COLMAP sparse model (its folder, or "
        "cameras/images .txt or .bin), a nerfstudio / instant-ngp transforms.json, an Open3D "
        "PinholeCameraParameters or PinholeCameraTrajectory JSON, or a Sightline camera JSON. Named by image name, "
        "frame file_path, trajectory index or file stem. These files hold no clip planes: pass `scene` to fit them to "
        "it, or `near` and `far`. Raises FileIoError, FileFormatError (naming the file and the image or frame).");
  py::class_<Camera>(m, "Camera", kCameraDoc)
      .def(py::init(&make_camera), py::arg("eye"), py::arg("target"), py::arg("up") = py::make_tuple(0.0, 1.0, 0.0),
           py::arg("fov_y_deg") = 45.0, py::arg("width") = 1024, py::arg("height") = 768, py::arg("near") = 0.01,
           py::arg("far") = 100.0)
      .def_static("from_intrinsics", &from_intrinsics, py::arg("K"), py::arg("world_to_camera") = py::none(),
                  py::arg("width") = py::none(), py::arg("height") = py::none(), py::arg("near") = py::none(),
                  py::arg("far") = py::none(),
                  py::arg("pixel_centers") = "integer", py::arg("distortion") = py::none(), py::arg("extrinsic") = py::none(),
                  "The camera of OpenCV intrinsics and extrinsics. K: 3x3 [[fx, 0, cx], [0, fy, cy], [0, 0, 1]] in "
                  "pixels (any fx, fy > 0 and principal point; no skew), stated in `pixel_centers`: \"integer\" "
                  "(OpenCV: (0, 0) is the top-left pixel's centre) or \"half\" (COLMAP: it is (0.5, 0.5)); "
                  "world_to_camera: 4x4 [R | t] (camera +X right, +Y down, +Z forward), R a rotation. Both numpy "
                  "row-major, as written. distortion: None, or OpenCV's models and names, {\"model\": \"opencv\", "
                  "\"k1\", \"k2\", \"p1\", \"p2\", \"k3\", \"k4\", \"k5\", \"k6\"} or {\"model\": \"fisheye\", \"k1\"..\"k4\"} "
                  "(absent coefficients 0; only method \"raycast\" renders it). `extrinsic` is world_to_camera's older name. "
                  "InvalidArgumentError (a ValueError) names what is wrong, a folding distortion too.")
      .def_static("from_pose", &from_pose, py::arg("camera_to_world"), py::arg("K"), py::arg("width"), py::arg("height"),
                  py::arg("near"), py::arg("far"), py::arg("pixel_centers") = "half", py::arg("distortion") = py::none(),
                  "The camera at an OpenGL camera-to-world pose (x right, y up, looking down -z: nerfstudio, Blender, "
                  "pyrender), a rigid 4x4 numpy matrix as written, with intrinsics K as in from_intrinsics. Those "
                  "tools state K with pixel centres at (x + 0.5, y + 0.5), hence the default \"half\".")
      .def_static(
          "orthographic",
          [](py::handle eye, py::handle target, py::handle up, double pixel_size, int width, int height, double near,
             double far) {
            return orthographic_camera(vec3_from(eye, "eye"), vec3_from(target, "target"), vec3_from(up, "up"), pixel_size,
                                       width, height, near, far);
          },
          py::arg("eye"), py::arg("target"), py::arg("up") = py::make_tuple(0.0, 1.0, 0.0), py::kw_only(), py::arg("pixel_size"),
          py::arg("width") = 1024, py::arg("height") = 768, py::arg("near") = 0.01, py::arg("far") = 100.0,
          "An orthographic camera looking from `eye` towards `target`: parallel rays along the view direction, "
          "starting on the plane through `eye` perpendicular to it, the image centred on the line of sight, each "
          "pixel `pixel_size` scene units wide and high. Depth is the distance along the view direction from that "
          "plane. It has no K (K and intrinsics() raise); methods \"raycast\", \"zbuffer\" and \"bsp\" render it so far.")
      .def_static(
          "framing",
          [](const Scene& scene, int width, int height, double fov_y_deg) { return frame_scene(scene, width, height, fov_y_deg); },
          py::arg("scene"), py::arg("width") = 1024, py::arg("height") = 768, py::arg("fov_y_deg") = 45.0,
          "A camera that sees the whole scene (the command's automatic camera): from the +X +Y +Z octant, +Y up, "
          "clip planes fitted to the scene.")
      .def(
          "intrinsics",
          [](const Camera& c) {
            const CameraIntrinsics i = intrinsics_of(c);
            return py::make_tuple(to_numpy(i.k), to_numpy(i.world_to_camera));
          },
          "(K, world_to_camera): the inverse of from_intrinsics, as numpy row-major 3x3 and 4x4 float64 arrays, K in "
          "the camera's pixel_centers convention.")
      .def_property_readonly(
          "K", [](const Camera& c) { return to_numpy(intrinsics_of(c).k); },
          "3x3 float64 K in the camera's pixel_centers convention (a look-at camera's too).")
      .def_property_readonly(
          "world_to_camera", [](const Camera& c) { return to_numpy(world_to_camera_of(c)); },
          "4x4 float64 world-to-camera [R | t] in OpenCV axes (x right, y down, z forward).")
      .def_property_readonly(
          "camera_to_world", [](const Camera& c) { return to_numpy(camera_to_world_of(c)); },
          "4x4 float64 camera-to-world pose in OpenGL axes (x right, y up, looking down -z).")
      .def_property_readonly(
          "pixel_centers",
          [](const Camera& c) { return std::string(pixel_centers_name(c.pinhole ? c.pinhole->pixel_centers : PixelCenters::Integer)); },
          "\"integer\" or \"half\": the convention K is stated in (\"integer\" for look-at cameras).")
      .def_property_readonly("distortion", &distortion_dict,
                             "The lens distortion as a dict ({\"model\": \"opencv\" or \"fisheye\", coefficients}), or None.")
      .def_property_readonly("pixel_size", &pixel_size_of,
                             "An orthographic camera's pixel size in scene units, None for a pinhole.")
      .def_property_readonly(
          "calibrated", [](const Camera& c) { return c.pinhole.has_value(); },
          "True when the camera holds a calibrated K (from_intrinsics, from_pose, camera files), False for look-at.")
      .def("project", &project, py::arg("points"),
           "(u, v) pixel positions of world points [N, 3], float64 [N, 2], in the camera's pixel_centers convention: "
           "what cv2.projectPoints (cv2.fisheye.projectPoints) gives with this camera's K, world_to_camera and "
           "distortion.")
      .def_property_readonly(
          "eye", [](const Camera& c) { return to_numpy(c.eye); }, "Eye position, float64 [3] (a new array).")
      .def_property_readonly(
          "target", [](const Camera& c) { return to_numpy(c.target); }, "Point looked at, float64 [3].")
      .def_property_readonly(
          "up", [](const Camera& c) { return to_numpy(c.up); }, "Up direction, float64 [3].")
      .def_property_readonly(
          "fov_y_deg",
          [](const Camera& c) {
            return c.pinhole ? 2.0 * std::atan(0.5 * c.height / c.pinhole->fy) * 180.0 / 3.14159265358979323846 : c.fov_y_deg;
          },
          "Vertical field of view in degrees (of the whole image height, for a calibrated K).")
      .def_readonly("width", &Camera::width, "Image width in pixels.")
      .def_readonly("height", &Camera::height, "Image height in pixels.")
      .def_readonly("near", &Camera::near, "Near clip plane (view depth).")
      .def_readonly("far", &Camera::far, "Far clip plane (view depth).")
      .def("__eq__", [](const Camera& a, const Camera& b) { return a == b; }, py::is_operator())
      .def("__repr__",
           [](const Camera& c) {
             const std::string projection =
                 c.orthographic ? ", pixel_size=" + number_text(c.orthographic->pixel_size)
                 : c.pinhole ? ", fx=" + number_text(c.pinhole->fx) + ", fy=" + number_text(c.pinhole->fy) +
                                 ", cx=" + number_text(c.pinhole->cx) + ", cy=" + number_text(c.pinhole->cy) +
                                 ", pixel_centers='" + pixel_centers_name(c.pinhole->pixel_centers) + "'"
                           : ", fov_y_deg=" + number_text(c.fov_y_deg);
             return "sightline.Camera(eye=" + vec_text(c.eye) + ", target=" + vec_text(c.target) + ", up=" + vec_text(c.up) +
                    projection + ", width=" +
                    std::to_string(c.width) + ", height=" + std::to_string(c.height) +
                    ", near=" + py::repr(py::float_(c.near)).cast<std::string>() +
                    ", far=" + py::repr(py::float_(c.far)).cast<std::string>() +
                    (c.distortion ? ", distortion=" + py::repr(distortion_dict(c)).cast<std::string>() : "") + ")";
           })
      .def(py::pickle(&state_of, &camera_of_state));
  // An __eq__ without __hash__ leaves cameras unhashable, as mutable-looking values should be.
}

}  // namespace sightline::python
