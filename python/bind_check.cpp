// Renderer.check: every method judged pixel by pixel against the Embree reference
// (sightline/checker.hpp), with its per-view reports as Python objects: pixel classes, depth
// errors, the first error pixels, colour errors of compositing methods, and the class of every
// pixel as a numpy view.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/stl.h>

#include <sightline/checker.hpp>
#include <sightline/renderer.hpp>

#include "arrays.hpp"
#include "bindings.hpp"
#include "errors.hpp"
#include "options.hpp"
#include "progress.hpp"
#include "stats_dict.hpp"

namespace sightline::python {
namespace {

// sightline.MethodReport: one method from one view, with the view's image size for `classes`.
struct MethodReport {
  MethodCheck check;
  int width = 0, height = 0;
};

// sightline.ViewReport.
struct ViewReport {
  std::string name;
  Camera camera;
  double reference_ms = 0.0;
  ReferenceStats reference_stats;
  std::vector<std::shared_ptr<MethodReport>> methods;
};

ViewReport report_of(ViewCheck&& view) {
  ViewReport r{view.name, view.camera, view.reference_ms, view.reference_stats, {}};
  for (MethodCheck& m : view.methods)
    r.methods.push_back(std::make_shared<MethodReport>(MethodReport{std::move(m), view.camera.width, view.camera.height}));
  return r;
}

py::object check(const Renderer& renderer, py::handle cameras, py::handle methods, py::object names,
                 std::size_t max_listed_errors, bool compare_colors, py::object progress, const py::kwargs& kwargs) {
  const bool single = py::isinstance<Camera>(cameras);
  const std::vector<Camera> list = single ? std::vector<Camera>{cameras.cast<Camera>()} : cameras_from(cameras, false);
  std::vector<std::pair<std::string, Camera>> views;
  std::vector<std::string> given;
  if (!names.is_none()) given = names.cast<std::vector<std::string>>();
  if (!given.empty() && given.size() != list.size())
    raise_invalid_argument("names", std::to_string(given.size()) + " names for " + std::to_string(list.size()) + " cameras");
  for (std::size_t i = 0; i < list.size(); ++i)
    views.emplace_back(given.empty() ? "view" + std::to_string(i) : given[i], list[i]);
  CheckOptions options;
  options.render = render_options_from(kwargs, "check");
  options.max_listed_errors = max_listed_errors;
  options.compare_colors = compare_colors;
  const std::vector<Method> method_list = methods_from(methods);
  ProgressBridge bridge(std::move(progress));
  std::vector<ViewCheck> checked = bridge.run([&](const Progress& p) {
    const Checker checker(renderer);
    return checker.check_views(views, method_list, options, p);
  });
  py::list reports;
  for (ViewCheck& v : checked) reports.append(report_of(std::move(v)));
  return single ? reports[0] : py::object(reports);
}

}  // namespace

py::dict reference_dict(const ReferenceStats& r) {
  py::dict d;
  d["decided"] = r.decided;
  d["corrected"] = r.corrected;
  d["near_edge"] = r.near_edge;
  d["near_tie"] = r.near_tie;
  d["candidates"] = r.candidates;
  d["trace_ms"] = r.trace_ms;
  d["certify_ms"] = r.certify_ms;
  return d;
}

namespace {

void bind_counts(py::module_& m) {
  py::class_<ClassCounts>(m, "ClassCounts", "Disagreeing pixels by class: edge, depth_tie, error.")
      .def_readonly("edge", &ClassCounts::edge, "Pixel centre within the snapping tolerance of an edge.")
      .def_readonly("depth_tie", &ClassCounts::depth_tie, "Both triangles cover the centre at (nearly) equal depth.")
      .def_readonly("error", &ClassCounts::error, "Anything else: a bug in one of the two renderers.")
      .def_property_readonly("total", &ClassCounts::total, "edge + depth_tie + error.")
      .def("__repr__", [](const ClassCounts& c) {
        return "ClassCounts(edge=" + std::to_string(c.edge) + ", depth_tie=" + std::to_string(c.depth_tie) +
               ", error=" + std::to_string(c.error) + ")";
      });

  py::class_<ComparisonStats>(m, "Comparison", "A method's frame against the reference, pixel by pixel.")
      .def_readonly("pixels", &ComparisonStats::pixels, "Pixels compared.")
      .def_readonly("covered_reference", &ComparisonStats::covered_reference, "Pixels the reference hit.")
      .def_readonly("agree", &ComparisonStats::agree, "Pixels with the same id (hit or miss).")
      .def_readonly("id_mismatch", &ComparisonStats::id_mismatch, "Both hit, different triangles (ClassCounts).")
      .def_readonly("hit_miss", &ComparisonStats::hit_miss, "One hit, the other missed (ClassCounts).")
      .def_property_readonly("all", &ComparisonStats::all, "id_mismatch + hit_miss (ClassCounts).")
      .def_readonly("depth_rel_max", &ComparisonStats::depth_rel_max, "Largest |d_method - d_ref| / d_ref on agreeing hits.")
      .def_property_readonly("depth_rel_rms", &ComparisonStats::depth_rel_rms, "RMS of the relative depth difference.")
      .def_readonly("depth_samples", &ComparisonStats::depth_samples, "Agreeing hits the depth figures are over.");

  py::class_<ErrorPixel>(m, "ErrorPixel", "An `error` pixel: where, both triangles and both depths, and why.")
      .def_readonly("x", &ErrorPixel::x, "Column.")
      .def_readonly("y", &ErrorPixel::y, "Row (0 at the top).")
      .def_readonly("method_id", &ErrorPixel::method_id, "The method's primitive id (0xFFFFFFFF: miss).")
      .def_readonly("reference_id", &ErrorPixel::reference_id, "The reference's primitive id (0xFFFFFFFF: miss).")
      .def_readonly("method_depth", &ErrorPixel::method_depth, "The method's depth.")
      .def_readonly("reference_depth", &ErrorPixel::reference_depth, "The reference's depth.")
      .def_readonly("reason", &ErrorPixel::reason, "Why neither edge nor depth_tie explains it.");

  py::class_<ColorStats>(m, "ColorStats",
                         "A compositing method's colour against the all-hits reference, in 8-bit sRGB levels.")
      .def_readonly("pixels", &ColorStats::pixels, "Pixels compared.")
      .def_property_readonly(
          "max_levels", [](const ColorStats& c) { return py::make_tuple(c.max_levels[0], c.max_levels[1], c.max_levels[2]); },
          "Largest |method - reference| per channel (R, G, B).")
      .def_property_readonly(
          "rms_levels", [](const ColorStats& c) { return py::make_tuple(c.rms_levels(0), c.rms_levels(1), c.rms_levels(2)); },
          "RMS difference per channel.")
      .def_readonly("above_one_level", &ColorStats::above_one_level, "Pixels with a channel off by more than 1/255.")
      .def_readonly("explained", &ColorStats::explained, "... of which lie on an edge of a layer or at a depth tie.")
      .def_property_readonly("unexplained", &ColorStats::unexplained, "above_one_level - explained.")
      .def_property_readonly(
          "first_unexplained",
          [](const ColorStats& c) { return c.unexplained_x < 0 ? py::object(py::none()) : py::make_tuple(c.unexplained_x, c.unexplained_y); },
          "(x, y) of the first unexplained pixel, row-major, or None.");
}

void bind_reports(py::module_& m) {
  py::class_<MethodReport, std::shared_ptr<MethodReport>>(m, "MethodReport", "One method from one view, against the reference.")
      .def_property_readonly(
          "method", [](const MethodReport& r) { return std::string(method_name(r.check.method)); }, "The method's name.")
      .def_property_readonly(
          "comparison", [](const MethodReport& r) { return r.check.comparison.stats; }, "Pixel counts by class, depth errors.")
      .def_property_readonly(
          "error_pixels", [](const MethodReport& r) { return r.check.comparison.stats.all().error; },
          "Number of `error` pixels (id mismatches and hit/miss).")
      .def_property_readonly(
          "errors", [](const MethodReport& r) { return r.check.comparison.errors; },
          "The first `error` pixels, row-major (up to max_listed_errors), as ErrorPixel.")
      .def_property_readonly(
          "classes",
          [](py::object self) {
            const MethodReport& r = self.cast<const MethodReport&>();
            static_assert(sizeof(PixelClass) == 1);
            return view_of(reinterpret_cast<const std::uint8_t*>(r.check.comparison.classes.data()),
                           {r.height, r.width}, self, false);
          },
          "uint8 [H, W]: each pixel's class, 0 agree, 1 edge, 2 depth_tie, 3 error (a read-only view).")
      .def_property_readonly(
          "color", [](const MethodReport& r) { return r.check.color; },
          "ColorStats for compositing methods on scenes with translucent meshes, else None.")
      .def_property_readonly(
          "frame_ms", [](const MethodReport& r) { return r.check.frame_ms; }, "The method's render call, ms.")
      .def_property_readonly(
          "render_stats", [](const MethodReport& r) { return stats_dict(r.check.render_stats); }, "As Frame.stats.")
      .def("__repr__", [](const MethodReport& r) {
        return "<sightline.MethodReport " + std::string(method_name(r.check.method)) + ": " +
               std::to_string(r.check.comparison.stats.all().error) + " error pixels>";
      });

  py::class_<ViewReport>(m, "ViewReport", "Every method checked from one camera against one reference frame.")
      .def_readonly("name", &ViewReport::name, "The view's name (names=..., else 'view<i>').")
      .def_readonly("camera", &ViewReport::camera, "The camera.")
      .def_readonly("reference_ms", &ViewReport::reference_ms, "The reference frame's time, ms.")
      .def_property_readonly(
          "reference", [](const ViewReport& v) { return reference_dict(v.reference_stats); },
          "The certified reference: {'decided': pixels decided exactly, 'corrected': where Embree alone was wrong, "
          "'near_edge', 'near_tie', 'candidates', 'trace_ms', 'certify_ms'}.")
      .def_property_readonly(
          "methods",
          [](const ViewReport& v) {
            py::dict d;
            for (const auto& r : v.methods) d[py::str(std::string(method_name(r->check.method)))] = r;
            return d;
          },
          "{method name: MethodReport}, in the order checked.")
      .def_property_readonly(
          "error_pixels",
          [](const ViewReport& v) {
            std::uint64_t n = 0;
            for (const auto& r : v.methods) n += r->check.comparison.stats.all().error;
            return n;
          },
          "`error` pixels over every method.")
      .def("__repr__", [](const ViewReport& v) {
        return "<sightline.ViewReport '" + v.name + "': " + std::to_string(v.methods.size()) + " methods>";
      });
}

}  // namespace

void bind_check(py::module_& m) {
  bind_counts(m);
  bind_reports(m);
  auto renderer = py::reinterpret_borrow<py::class_<Renderer>>(m.attr("Renderer"));
  static const std::string doc = std::string(
      "Checks `methods` (a list of names, or 'all'; default zbuffer) from `cameras` (a Camera -> ViewReport, a list "
      "-> list of ViewReport) against the Embree reference, pixel by pixel. names: one per camera (default "
      "'view<i>'); max_listed_errors: ErrorPixels kept per method and view; compare_colors: compositing methods "
      "also against the all-hits colour reference; progress: callable(done_views, total) (False cancels: "
      "sightline.Cancelled; Ctrl-C stops between views: KeyboardInterrupt). Render options: ") + kRenderOptionsDoc;
  renderer.def("check", &check, py::arg("cameras"), py::arg("methods") = std::vector<std::string>{"zbuffer"},
               py::kw_only(), py::arg("names") = py::none(), py::arg("max_listed_errors") = 32,
               py::arg("compare_colors") = true, py::arg("progress") = py::none(), doc.c_str());
}

}  // namespace sightline::python
