// Renderer.check_frame: a depth and/or id frame made by another renderer, as numpy arrays, checked
// per pixel against the reference (Checker::check_frame, sightline/frame_check.hpp); and
// sightline.PixelClass, the classes' codes.
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <sightline/checker.hpp>
#include <sightline/renderer.hpp>

#include "arrays.hpp"
#include "bindings.hpp"
#include "errors.hpp"

namespace sightline::python {
namespace {

// An [H, W] array of the camera's size, as a flat row-major vector (empty for None).
template <class T>
std::vector<T> pixels_from(py::handle obj, const char* name, const Camera& camera) {
  if (obj.is_none()) return {};
  const py::array array = as_array(obj, name);
  if (array.ndim() != 2 || array.shape(0) != camera.height || array.shape(1) != camera.width)
    raise_invalid_argument(name, "must have shape [" + std::to_string(camera.height) + ", " + std::to_string(camera.width) +
                                     "] (the camera's height and width)");
  if constexpr (std::is_same_v<T, std::uint32_t>) {
    if (array.dtype().kind() != 'u' && array.dtype().kind() != 'i')
      raise_invalid_argument(name, "must be an integer array (the frame's triangle ids)");
    const auto ids = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(array);
    std::vector<T> out(static_cast<std::size_t>(ids.size()));
    const std::int64_t* p = ids.data();
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (p[i] < 0 || p[i] > 0xFFFFFFFFll) raise_invalid_argument(name, "ids must be in [0, 2^32 - 1]");
      out[i] = static_cast<T>(p[i]);
    }
    return out;
  } else {
    if (array.dtype().kind() != 'f' && array.dtype().kind() != 'u' && array.dtype().kind() != 'i')
      raise_invalid_argument(name, "must be a real array (the frame's stored depth)");
    if (array.dtype().kind() == 'f' && array.dtype().itemsize() < 4)
      raise_invalid_argument(name, "is float16, whose 11 bits the check would take for float32's: pass float32 or float64");
    const auto values = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
    return std::vector<T>(values.data(), values.data() + values.size());
  }
}

// A non-negative int argument that must fit T: InvalidArgumentError naming it otherwise (pybind
// would raise a TypeError listing the whole signature).
template <class T>
T unsigned_arg(py::handle value, const char* name) {
  // Python ints and what stands for one (numpy's integers: __index__); not bools, not floats.
  if (py::isinstance<py::bool_>(value) || !PyIndex_Check(value.ptr()))
    raise_invalid_argument(name, "expected an int, got " + py::str(py::type::of(value).attr("__name__")).cast<std::string>());
  const py::int_ v = py::reinterpret_steal<py::int_>(PyNumber_Index(value.ptr()));
  if (!v) throw py::error_already_set();
  if (v < py::int_(0) || v > py::int_(std::numeric_limits<T>::max()))
    raise_invalid_argument(name, "expected an int in 0.." + std::to_string(std::numeric_limits<T>::max()) + ", got " +
                                     py::repr(value).cast<std::string>());
  return v.cast<T>();
}

// sightline.FrameReport: the check of one frame.
struct FrameReport {
  FrameCheck check;
};

py::object check_frame(const Renderer& renderer, const Camera& camera, py::handle depth, py::handle id,
                       const std::string& depth_kind, std::optional<double> depth_scale, std::optional<double> near, std::optional<double> far,
                       int depth_bits, std::optional<double> no_hit_depth, const std::string& ids, py::handle id_offset_arg,
                       py::handle no_hit_id_arg, int subpixel_bits, double edge_px, py::handle max_listed_arg) {
  const auto id_offset = unsigned_arg<std::uint32_t>(id_offset_arg, "id_offset");
  const auto no_hit_id = unsigned_arg<std::uint32_t>(no_hit_id_arg, "no_hit_id");
  const auto max_listed = unsigned_arg<std::uint32_t>(max_listed_arg, "max_listed");
  const std::optional<DepthKind> kind = depth_kind_from_name(depth_kind);
  if (!kind) raise_invalid_argument("depth_kind", "must be 'z', 'distance', 'window' or 'reversed', got '" + depth_kind + "'");
  const std::optional<FrameIds> id_kind = frame_ids_from_name(ids);
  if (!id_kind) raise_invalid_argument("ids", "must be 'triangle' or 'face', got '" + ids + "'");
  ExternalFrame frame;
  frame.width = camera.width;
  frame.height = camera.height;
  frame.depth = pixels_from<double>(depth, "depth", camera);
  frame.id = pixels_from<std::uint32_t>(id, "id", camera);
  FrameConvention convention;
  convention.depth_kind = *kind;
  convention.depth_scale = depth_scale.value_or(1.0);
  convention.near = near;
  convention.far = far;
  convention.depth_bits = depth_bits;
  convention.no_hit_depth = no_hit_depth;
  convention.ids = *id_kind;
  convention.id_offset = id_offset;
  convention.no_hit_id = no_hit_id;
  convention.subpixel_bits = subpixel_bits;
  convention.edge_tolerance_px = edge_px;
  // Integer depth as the command reads integer images: z and distance need their scale (the
  // quantum is one stored unit), window and reversed their bits (the integers are normalized).
  if (!depth.is_none() && (as_array(depth).dtype().kind() == 'u' || as_array(depth).dtype().kind() == 'i')) {
    if (*kind == DepthKind::Window || *kind == DepthKind::Reversed) {
      if (depth_bits == 0)
        raise_invalid_argument("depth_bits", "integer window depth needs depth_bits (16, 24 or 32: the integers are divided by 2^bits - 1)");
      if (depth_bits >= 8 && depth_bits <= 32) {
        const double full = std::ldexp(1.0, depth_bits) - 1.0;
        for (double& d : frame.depth)
          if (!(no_hit_depth && d == *no_hit_depth)) d /= full;
        if (convention.no_hit_depth) convention.no_hit_depth = *convention.no_hit_depth / full;
      }
    } else {
      if (!depth_scale)
        raise_invalid_argument("depth_scale", "integer depth needs depth_scale (scene units per stored unit: 0.001 for millimetres in metres)");
      if (depth_bits == 0) convention.depth_bits = 16;  // any bits > 0: the quantum is one stored unit
    }
  }
  FrameCheck result;
  {
    py::gil_scoped_release release;
    result = Checker(renderer).check_frame(camera, frame, convention, "frame", max_listed);
  }
  return py::cast(std::make_shared<FrameReport>(FrameReport{std::move(result)}));
}

py::object number_or_none(double v) { return std::isfinite(v) ? py::object(py::float_(v)) : py::object(py::none()); }
py::object id_or_none(std::uint32_t id) { return id == kNoHit ? py::object(py::none()) : py::object(py::int_(id)); }

}  // namespace

void bind_check_frame(py::module_& m) {
  py::enum_<PixelClass>(m, "PixelClass", "The class of a checked pixel; FrameReport.classes holds their values.")
      .value("agree", PixelClass::Agree, "The reference's surface (or both background), depth within its precision.")
      .value("edge", PixelClass::Edge, "The centre is within the rasterization tolerance of an edge.")
      .value("depth_tie", PixelClass::DepthTie, "Another surface, within float32 reach of the reference's.")
      .value("error", PixelClass::Error, "Another surface, away from edges and ties.")
      .value("depth", PixelClass::Depth, "The right surface, its depth off by more than the depth's precision.")
      .value("coverage", PixelClass::Coverage, "A hit where the exact answer is background, or the reverse, away from edges.")
      .def_property_readonly(
          "value", [](PixelClass c) { return static_cast<int>(c); }, "The class's code, as FrameReport.classes holds it.");

  py::class_<FramePixel>(m, "FramePixel", "A wrong pixel of a checked frame: where, both surfaces, both depths and why.")
      .def_readonly("x", &FramePixel::x, "Column.")
      .def_readonly("y", &FramePixel::y, "Row (0 at the top).")
      .def_property_readonly("cls", [](const FramePixel& p) { return std::string(pixel_class_name(p.cls)); }, "Its class name.")
      .def_property_readonly("frame_id", [](const FramePixel& p) { return id_or_none(p.frame_id); },
                             "The frame's triangle (a depth-only frame's: the candidate chosen), or None.")
      .def_property_readonly("reference_id", [](const FramePixel& p) { return id_or_none(p.reference_id); },
                             "The reference's triangle, or None.")
      .def_property_readonly("frame_depth", [](const FramePixel& p) { return number_or_none(p.frame_depth); },
                             "The frame's linear view depth, or None.")
      .def_property_readonly("reference_depth", [](const FramePixel& p) { return number_or_none(p.reference_depth); },
                             "The reference's linear view depth, or None.")
      .def_readonly("depth_tolerance", &FramePixel::depth_tolerance, "The frame depth's precision there.")
      .def_property_readonly("edge_distance_px", [](const FramePixel& p) { return number_or_none(p.edge_distance_px); },
                             "Pixels from the centre to the nearest edge of either triangle, or None.")
      .def_readonly("reason", &FramePixel::reason, "What was found.");

  py::class_<FrameReport, std::shared_ptr<FrameReport>>(m, "FrameReport", "A frame made elsewhere, checked pixel by pixel.")
      .def_property_readonly(
          "counts",
          [](const FrameReport& r) {
            py::dict d;
            for (std::size_t c = 0; c < kPixelClassCount; ++c) d[pixel_class_name(static_cast<PixelClass>(c))] = r.check.counts[c];
            return d;
          },
          "{class name: pixels}.")
      .def_property_readonly(
          "classes",
          [](py::object self) {
            const FrameReport& r = self.cast<const FrameReport&>();
            static_assert(sizeof(PixelClass) == 1);
            return view_of(reinterpret_cast<const std::uint8_t*>(r.check.classes.data()), {r.check.height, r.check.width},
                           self, false);
          },
          "uint8 [H, W]: each pixel's sightline.PixelClass value (a read-only view).")
      .def_property_readonly("listed", [](const FrameReport& r) { return r.check.listed; },
                             "The worst wrong pixels, worst first (error, coverage, then depth), as FramePixel.")
      .def_property_readonly("wrong_pixels", [](const FrameReport& r) { return r.check.wrong_pixels(); },
                             "Pixels classed depth, coverage or error.")
      .def_property_readonly("reference", [](const FrameReport& r) { return reference_dict(r.check.reference); },
                             "The certified reference's work, as ViewReport.reference.")
      .def_property_readonly("diagnosis", [](const FrameReport& r) { return r.check.diagnosis; },
                             "A likely cause of many wrong pixels (a frame flipped vertically), or ''.")
      .def("__repr__", [](const FrameReport& r) {
        return "<sightline.FrameReport " + std::to_string(r.check.width) + "x" + std::to_string(r.check.height) + ": " +
               std::to_string(r.check.wrong_pixels()) + " wrong pixels>";
      });

  auto renderer = py::reinterpret_borrow<py::class_<Renderer>>(m.attr("Renderer"));
  renderer.def("check_frame", &check_frame, py::arg("camera"), py::arg("depth") = py::none(), py::arg("id") = py::none(),
               py::arg("depth_kind") = "z", py::kw_only(), py::arg("depth_scale") = py::none(), py::arg("near") = py::none(),
               py::arg("far") = py::none(), py::arg("depth_bits") = 0, py::arg("no_hit_depth") = py::none(),
               py::arg("ids") = "triangle", py::arg("id_offset") = 0, py::arg("no_hit_id") = 0xFFFFFFFFu, py::arg("subpixel_bits") = 8,
               py::arg("edge_px") = 0.0, py::arg("max_listed") = 32,
               "Checks a frame made by another renderer from `camera` against the reference, pixel by pixel: `depth` "
               "and/or `id`, numpy [H, W] arrays (row 0 at the top). depth_kind: 'z' (linear along the optical axis, "
               "times depth_scale, default 1; integer arrays must give it), 'distance' (along the pixel's ray), 'window' "
               "(OpenGL's [0, 1] buffer) or 'reversed' (reversed-Z), the last two with the near and far they were made "
               "with; depth_bits: 16 or 24 for fixed-point window depth (integer arrays are divided by 2^bits - 1), "
               "or an integer array's bits (0: float); no_hit_depth: a stored depth meaning no hit besides inf and 0 (1 for "
               "window); ids: what the ids count, 'triangle' (primitive ids) or 'face' (the mesh files' faces, "
               "Scene.face_of); id_offset: the frame's id of triangle (or face) 0; no_hit_id: its id for no hit; subpixel_bits or "
               "edge_px: the edge tolerance. Returns a FrameReport.");
}

}  // namespace sightline::python
