// sightline.Camera: the one camera every method takes (conventions: sightline/camera.hpp), from
// look-at parameters, from OpenCV-style intrinsics and extrinsics, or framing a scene.
#include <string>

#include <pybind11/stl.h>

#include <sightline/camera.hpp>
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

Camera from_intrinsics(py::handle k, py::handle extrinsic, int width, int height, double near, double far) {
  CameraIntrinsics intrinsics;
  intrinsics.k = mat3_from(k, "K");
  intrinsics.world_to_camera = mat4_from(extrinsic, "extrinsic");
  return camera_from_intrinsics(intrinsics, width, height, near, far);
}

std::string vec_text(const glm::dvec3& v) {
  return "(" + py::repr(py::float_(v.x)).cast<std::string>() + ", " + py::repr(py::float_(v.y)).cast<std::string>() +
         ", " + py::repr(py::float_(v.z)).cast<std::string>() + ")";
}

bool same(const Camera& a, const Camera& b) {
  return a.eye == b.eye && a.target == b.target && a.up == b.up && a.fov_y_deg == b.fov_y_deg && a.width == b.width &&
         a.height == b.height && a.near == b.near && a.far == b.far;
}

py::tuple state_of(const Camera& c) {
  return py::make_tuple(to_numpy(c.eye), to_numpy(c.target), to_numpy(c.up), c.fov_y_deg, c.width, c.height, c.near, c.far);
}

const char* const kCameraDoc = R"(A pinhole camera looking from `eye` towards `target`.

Right-handed world, glm::lookAt's view space (looks down -Z, +Y up), OpenGL-style perspective with
vertical field of view `fov_y_deg` and aspect width/height. Pixel (x, y): x right, y down, row 0
at the top, sampled at its centre. Depth is linear view depth; near/far clip in view depth.
Raises InvalidArgumentError (a ValueError) when it cannot make an image (eye == target, up
parallel to the view, fov outside (0, 180), near <= 0, far <= near, a side outside [1, 16384],
non-finite values).)";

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

void bind_camera(py::module_& m) {
  py::class_<Camera>(m, "Camera", kCameraDoc)
      .def(py::init(&make_camera), py::arg("eye"), py::arg("target"), py::arg("up") = py::make_tuple(0.0, 1.0, 0.0),
           py::arg("fov_y_deg") = 45.0, py::arg("width") = 1024, py::arg("height") = 768, py::arg("near") = 0.01,
           py::arg("far") = 100.0)
      .def_static("from_intrinsics", &from_intrinsics, py::arg("K"), py::arg("extrinsic"), py::arg("width"),
                  py::arg("height"), py::arg("near"), py::arg("far"),
                  "The camera of OpenCV / Open3D intrinsics and extrinsics. K: 3x3 [[fx, 0, cx], [0, fy, cy], [0, 0, 1]] "
                  "in pixels, (0, 0) the centre of the top-left pixel; extrinsic: 4x4 world-to-camera [R | t] (camera +X "
                  "right, +Y down, +Z forward). Both numpy row-major, as written. Sightline's pinhole needs fx == fy and "
                  "(cx, cy) == ((width - 1) / 2, (height - 1) / 2); InvalidArgumentError (a ValueError) names what differs.")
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
          "(K, extrinsic): the inverse of from_intrinsics, as numpy row-major 3x3 and 4x4 float64 arrays.")
      .def_property_readonly(
          "eye", [](const Camera& c) { return to_numpy(c.eye); }, "Eye position, float64 [3] (a new array).")
      .def_property_readonly(
          "target", [](const Camera& c) { return to_numpy(c.target); }, "Point looked at, float64 [3].")
      .def_property_readonly(
          "up", [](const Camera& c) { return to_numpy(c.up); }, "Up direction, float64 [3].")
      .def_readonly("fov_y_deg", &Camera::fov_y_deg, "Vertical field of view in degrees.")
      .def_readonly("width", &Camera::width, "Image width in pixels.")
      .def_readonly("height", &Camera::height, "Image height in pixels.")
      .def_readonly("near", &Camera::near, "Near clip plane (view depth).")
      .def_readonly("far", &Camera::far, "Far clip plane (view depth).")
      .def("__eq__", [](const Camera& a, const Camera& b) { return same(a, b); }, py::is_operator())
      .def("__repr__",
           [](const Camera& c) {
             return "sightline.Camera(eye=" + vec_text(c.eye) + ", target=" + vec_text(c.target) + ", up=" + vec_text(c.up) +
                    ", fov_y_deg=" + py::repr(py::float_(c.fov_y_deg)).cast<std::string>() + ", width=" +
                    std::to_string(c.width) + ", height=" + std::to_string(c.height) +
                    ", near=" + py::repr(py::float_(c.near)).cast<std::string>() +
                    ", far=" + py::repr(py::float_(c.far)).cast<std::string>() + ")";
           })
      .def(py::pickle(&state_of, [](const py::tuple& s) {
        if (s.size() != 8) raise_invalid_argument("Camera", "bad pickle state");
        return make_camera(s[0], s[1], s[2], s[3].cast<double>(), s[4].cast<int>(), s[5].cast<int>(), s[6].cast<double>(),
                           s[7].cast<double>());
      }));
  // An __eq__ without __hash__ leaves cameras unhashable, as mutable-looking values should be.
}

}  // namespace sightline::python
