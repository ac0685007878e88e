// Renderer.visible_faces (per-face visibility over many views, sightline/visibility.hpp) and
// Renderer.cast_rays (Renderer::cast_rays over arrays of rays, in Open3D's RaycastingScene shape).
#include <memory>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include <sightline/renderer.hpp>
#include <sightline/visibility.hpp>

#include "arrays.hpp"
#include "bindings.hpp"
#include "errors.hpp"
#include "options.hpp"
#include "progress.hpp"

namespace sightline::python {
namespace {

// A uint32 [n] array that owns `values` (moved into a capsule, no copy).
py::array owned_ids(std::vector<std::uint32_t>&& values) {
  auto owned = std::make_unique<std::vector<std::uint32_t>>(std::move(values));
  const std::vector<std::uint32_t>& v = *owned;
  const py::capsule owner(owned.get(), [](void* p) { delete static_cast<std::vector<std::uint32_t>*>(p); });
  owned.release();
  return view_of(v.data(), {static_cast<py::ssize_t>(v.size())}, owner, true);
}

// A float64 [n] array that owns `values`.
py::array owned_values(std::vector<double>&& values) {
  auto owned = std::make_unique<std::vector<double>>(std::move(values));
  const std::vector<double>& v = *owned;
  const py::capsule owner(owned.get(), [](void* p) { delete static_cast<std::vector<double>*>(p); });
  owned.release();
  return view_of(v.data(), {static_cast<py::ssize_t>(v.size())}, owner, true);
}

FaceMode face_mode_from(const std::string& mode) {
  if (mode == "sampled") return FaceMode::Sampled;
  if (mode == "exact") return FaceMode::Exact;
  raise_invalid_argument("mode", "must be 'sampled' or 'exact', got '" + mode + "'");
}

py::object visible_faces(const Renderer& renderer, py::handle cameras, const std::string& method, bool per_view,
                         py::object progress, const std::string& mode, bool solid_angle, const py::kwargs& kwargs) {
  const std::vector<Camera> list = py::isinstance<Camera>(cameras) ? std::vector<Camera>{cameras.cast<Camera>()}
                                                                    : cameras_from(cameras, false);
  FaceVisibilityOptions options;
  options.mode = face_mode_from(mode);
  options.method = method_from(method);
  options.render = render_options_from(kwargs, "visible_faces");
  options.per_view = per_view;
  options.solid_angle = solid_angle;
  if (solid_angle && options.mode != FaceMode::Exact) raise_invalid_argument("solid_angle", "needs mode='exact'");
  ProgressBridge bridge(std::move(progress));
  FaceVisibility result = bridge.run([&](const Progress& p) { return sightline::visible_faces(renderer, list, options, p); });
  py::array counts = owned_ids(std::move(result.views_seeing));
  if (!per_view) return counts;
  py::list sets;
  for (std::vector<std::uint32_t>& seen : result.per_view) sets.append(owned_ids(std::move(seen)));
  if (options.mode == FaceMode::Sampled) return py::make_tuple(counts, sets);
  py::dict out;
  out["counts"] = counts;
  out["ids"] = sets;
  py::list areas, solid_angles;
  for (std::vector<double>& a : result.per_view_area) areas.append(owned_values(std::move(a)));
  out["area_px2"] = areas;
  if (solid_angle) {
    for (std::vector<double>& a : result.per_view_solid_angle) solid_angles.append(owned_values(std::move(a)));
    out["solid_angle_sr"] = solid_angles;
  }
  out["area_sum_px2"] = owned_values(std::move(result.area_sum));
  out["area_max_px2"] = owned_values(std::move(result.area_max));
  out["area_max_view"] = owned_ids(std::move(result.area_max_view));
  out["error_bound_px2"] = owned_values(std::move(result.error_bound_px2));
  return out;
}

py::dict cast_rays(const Renderer& renderer, py::handle rays_in) {
  const py::array a = as_array(rays_in);
  if (a.ndim() < 1 || a.shape(a.ndim() - 1) != 6)
    raise_invalid_argument("rays", "expected an array of shape [..., 6] (origin xyz, direction xyz), got " +
                                       py::repr(a.attr("shape")).cast<std::string>());
  if (const char kind = a.dtype().kind(); kind != 'f' && kind != 'i' && kind != 'u')
    raise_invalid_argument("rays", "expected real numbers (a float or integer dtype), got " + py::str(a.dtype()).cast<std::string>());
  const auto values = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  const std::size_t n = static_cast<std::size_t>(values.size() / 6);
  std::vector<Ray> rays(n);
  const double* v = values.data();
  for (std::size_t i = 0; i < n; ++i, v += 6) {
    rays[i].origin = {v[0], v[1], v[2]};
    rays[i].direction = {v[3], v[4], v[5]};
  }
  ProgressBridge bridge{py::none()};  // Ctrl-C stops a long batch of rays (KeyboardInterrupt)
  const std::vector<RayHit> hits = bridge.run([&](const Progress& p) { return renderer.cast_rays(rays, p); });
  // Open3D's RaycastingScene.cast_rays: t_hit float32 (inf for a miss), ids uint32 (0xFFFFFFFF for a miss).
  std::vector<py::ssize_t> shape(a.shape(), a.shape() + a.ndim() - 1);
  py::array_t<float> t_hit(shape);
  py::array_t<std::uint32_t> primitive_ids(shape), geometry_ids(shape);
  float* t = t_hit.mutable_data();
  std::uint32_t* prim = primitive_ids.mutable_data();
  std::uint32_t* geom = geometry_ids.mutable_data();
  const Scene& scene = renderer.scene();
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = static_cast<float>(hits[i].t);  // Embree's float32 distance, exactly
    prim[i] = hits[i].id;
    geom[i] = hits[i].id == kNoHit ? kNoHit : scene.triangle_mesh[hits[i].id];
  }
  py::dict out;
  out["t_hit"] = t_hit;
  out["primitive_ids"] = primitive_ids;
  out["geometry_ids"] = geometry_ids;
  return out;
}

}  // namespace

void bind_visibility(py::module_& m) {
  auto renderer = py::reinterpret_borrow<py::class_<Renderer>>(m.attr("Renderer"));
  static const std::string doc = std::string(
      "For every triangle, how many of `cameras` see it: uint32 [M]. mode='sampled' (a view sees a triangle that wins "
      "one of `method`'s pixel centres; with per_view=True, (counts, [the sorted visible ids of each view, uint32])) or "
      "'exact' (any visible area, however small, from the BSP tree; `method` is not used; with per_view=True a dict: "
      "'counts', 'ids' and 'area_px2' per view, 'solid_angle_sr' per view with solid_angle=True, 'area_sum_px2', "
      "'area_max_px2' and 'area_max_view' per triangle (0xFFFFFFFF: never seen), 'error_bound_px2' per view, the "
      "bound on each view's area error). Views render ids only, on all threads; progress: callable(done_views, total) "
      "(False cancels: sightline.Cancelled; Ctrl-C: KeyboardInterrupt). Render options: ") +
      kRenderOptionsDoc;
  renderer.def("visible_faces", &visible_faces, py::arg("cameras"), py::arg("method") = "zbuffer", py::kw_only(),
               py::arg("per_view") = false, py::arg("progress") = py::none(), py::arg("mode") = "sampled",
               py::arg("solid_angle") = false, doc.c_str());
  renderer.def("cast_rays", &cast_rays, py::arg("rays"),
               "The nearest hit of each ray (Embree, watertight), as Open3D's RaycastingScene.cast_rays returns it: "
               "rays [..., 6] (origin, direction; t in units of the direction's length, from 0 to inf) -> "
               "{'t_hit': float32 [...] (inf: miss), 'primitive_ids': uint32 [...] (0xFFFFFFFF: miss), "
               "'geometry_ids': uint32 [...] (the mesh index)}. InvalidArgumentError (a ValueError) for a bad shape, a "
               "non-finite or zero ray.");
}

}  // namespace sightline::python
