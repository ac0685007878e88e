// sightline.Renderer (made once per scene: BVH, BSP tree and buffers reused between calls) and the
// frames it renders: numpy views of the engine's buffers (python/frame_arrays.hpp), one camera or
// a batch of cameras per call, the GIL released while the engine works.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include <sightline/renderer.hpp>

#include "bindings.hpp"
#include "errors.hpp"
#include "frame_arrays.hpp"
#include "options.hpp"
#include "progress.hpp"
#include "stats_dict.hpp"

namespace sightline::python {
namespace {

// sightline.Frame: one view's buffers and what rendering it cost.
struct PyFrame {
  FrameArrays arrays;
  Camera camera;
  py::dict stats;
  bool composited = false;
};

// sightline.FrameBatch: B views of one size in [B, H, W] buffers.
struct PyFrameBatch {
  FrameArrays arrays;
  std::vector<Camera> cameras;
  py::list stats;
  std::vector<bool> composited;

  PyFrame frame(py::ssize_t index) const {
    const auto n = static_cast<py::ssize_t>(cameras.size());
    if (index < 0) index += n;
    if (index < 0 || index >= n) throw py::index_error("FrameBatch index out of range");
    const py::int_ i(index);
    return {{arrays.depth[i], arrays.id[i], arrays.color.is_none() ? py::none() : py::object(arrays.color[i])},
            cameras[static_cast<std::size_t>(index)],
            stats[i].cast<py::dict>(),
            composited[static_cast<std::size_t>(index)]};
  }
};

py::object render(const Renderer& renderer, py::handle cameras, const std::string& method_name, const py::kwargs& kwargs) {
  const Method method = method_from(method_name);
  const RenderOptions options = render_options_from(kwargs, "render");
  if (py::isinstance<Camera>(cameras)) {
    const Camera camera = cameras.cast<Camera>();
    RenderResult result;
    Frame buffers = take_recycled_frame();
    {
      py::gil_scoped_release release;
      if (buffers.depth.empty()) {
        result = renderer.render(camera, method, options);  // prepare's spare frame, if any
      } else {
        result.frame = std::move(buffers);
        renderer.render(camera, method, options, result);
      }
    }
    return py::cast(PyFrame{frame_arrays(std::move(result.frame)), camera, stats_dict(result.stats), result.composited});
  }
  PyFrameBatch batch;
  batch.cameras = cameras_from(cameras, true);
  const Camera& first = batch.cameras.front();
  std::vector<RenderStats> stats(batch.cameras.size());
  batch.composited.resize(batch.cameras.size());
  std::optional<FrameBatchBuffers> buffers;
  // The batch's buffers are made without the GIL too: faulting in hundreds of MB takes as long as
  // several frames. Then views one after another, each on all the engine's threads, each frame
  // copied into the batch; between views the bridge looks for Ctrl-C (KeyboardInterrupt).
  ProgressBridge bridge{py::none()};
  bridge.run([&](const Progress& keep_going) {
    buffers.emplace(batch.cameras.size(), first.width, first.height, options.color, options.memory_budget_bytes);
    RenderResult result;  // one for the batch: its buffers faulted in once, not once per view
    for (std::size_t i = 0; i < batch.cameras.size(); ++i) {
      renderer.render(batch.cameras[i], method, options, result);
      buffers->store(i, result.frame);
      stats[i] = result.stats;
      batch.composited[i] = result.composited;
      if (!keep_going(i + 1, batch.cameras.size())) throw Cancelled("render");
    }
    return 0;
  });
  batch.arrays = buffers->release();
  for (const RenderStats& s : stats) batch.stats.append(stats_dict(s));
  return py::cast(std::move(batch));
}

std::unique_ptr<Renderer> make_renderer(const std::shared_ptr<Scene>& scene, const std::optional<BspHandle>& bsp,
                                        std::uint32_t bsp_candidates, std::uint64_t bsp_seed,
                                        double bsp_max_fragment_ratio, const std::string& bvh_quality) {
  RendererOptions options;
  options.bsp.candidates = bsp_candidates;
  options.bsp.seed = bsp_seed;
  options.bsp.max_fragment_ratio = bsp_max_fragment_ratio;
  options.ray_cast.quality = bvh_quality_from(bvh_quality);
  auto renderer = std::make_unique<Renderer>(std::shared_ptr<const Scene>(scene), options);
  // Only here, before anyone else can use it: set_bsp must not overlap other calls.
  if (bsp) renderer->set_bsp(bsp->tree);
  return renderer;
}

std::shared_ptr<Scene> scene_of(const Renderer& r) { return std::const_pointer_cast<Scene>(r.shared_scene()); }

py::tuple state_of(const Renderer& r) {
  const RendererOptions& o = r.options();
  const py::object bsp = r.has_bsp() ? py::cast(BspHandle{r.bsp(), scene_of(r)}) : py::none();
  return py::make_tuple(scene_of(r), bsp, o.bsp.candidates, o.bsp.seed, o.bsp.max_fragment_ratio,
                        bvh_quality_name(o.ray_cast.quality));
}

std::unique_ptr<Renderer> from_state(const py::tuple& s) {
  if (s.size() != 6) raise_invalid_argument("Renderer", "bad pickle state");
  const std::optional<BspHandle> bsp = s[1].is_none() ? std::nullopt : std::optional(s[1].cast<BspHandle>());
  return make_renderer(s[0].cast<std::shared_ptr<Scene>>(), bsp, s[2].cast<std::uint32_t>(), s[3].cast<std::uint64_t>(),
                       s[4].cast<double>(), s[5].cast<std::string>());
}

void bind_frames(py::module_& m) {
  py::class_<PyFrame>(m, "Frame",
                      "One rendered view. depth, id and color are numpy views of the engine's buffers (no copy); their "
                      "base is a capsule that owns the frame, so they outlive the Frame and the Renderer.")
      .def_property_readonly(
          "depth", [](const PyFrame& f) { return f.arrays.depth; },
          "float32 [H, W]: linear view depth, inf where nothing is hit.")
      .def_property_readonly(
          "id", [](const PyFrame& f) { return f.arrays.id; },
          "uint32 [H, W]: primitive id (index into Scene.triangles), 0xFFFFFFFF (NO_HIT) where nothing is hit.")
      .def_property_readonly(
          "color", [](const PyFrame& f) { return f.arrays.color; },
          "float32 [H, W, 3]: linear RGB (light, not sRGB codes), flat Lambert shading with a head light; None "
          "when rendered with color=False.")
      .def_readonly("camera", &PyFrame::camera, "The camera of the view.")
      .def_property_readonly(
          "width", [](const PyFrame& f) { return f.camera.width; }, "Image width in pixels.")
      .def_property_readonly(
          "height", [](const PyFrame& f) { return f.camera.height; }, "Image height in pixels.")
      .def_readonly("stats", &PyFrame::stats,
                    "What rendering cost: {'method', 'ms' (the whole call), the method's counters and stage times}.")
      .def_readonly("composited", &PyFrame::composited,
                    "True when the colour blends translucent meshes back to front (bsp); else all are drawn opaque.")
      .def("__repr__", [](const PyFrame& f) {
        return "<sightline.Frame " + f.stats["method"].cast<std::string>() + " " + std::to_string(f.camera.width) + "x" +
               std::to_string(f.camera.height) + ">";
      });

  py::class_<PyFrameBatch>(m, "FrameBatch",
                           "B views of one size: depth, id and color are [B, H, W] (color [B, H, W, 3]) arrays, one "
                           "allocation each, owned by a capsule; batch[i] is view i as a Frame (views of these arrays).")
      .def_property_readonly(
          "depth", [](const PyFrameBatch& b) { return b.arrays.depth; }, "float32 [B, H, W], inf where nothing is hit.")
      .def_property_readonly(
          "id", [](const PyFrameBatch& b) { return b.arrays.id; }, "uint32 [B, H, W], 0xFFFFFFFF where nothing is hit.")
      .def_property_readonly(
          "color", [](const PyFrameBatch& b) { return b.arrays.color; }, "float32 [B, H, W, 3] linear RGB, or None.")
      .def_readonly("cameras", &PyFrameBatch::cameras, "The cameras, in order.")
      .def_readonly("stats", &PyFrameBatch::stats, "Per view, as Frame.stats.")
      .def("__len__", [](const PyFrameBatch& b) { return b.cameras.size(); }, "Number of views.")
      .def("__getitem__", &PyFrameBatch::frame, py::arg("index"), "View `index` as a Frame.")
      .def("__repr__", [](const PyFrameBatch& b) {
        return "<sightline.FrameBatch " + std::to_string(b.cameras.size()) + " x " + std::to_string(b.cameras[0].width) +
               "x" + std::to_string(b.cameras[0].height) + ">";
      });
}

const char* const kRendererDoc = R"(Renders a scene with any method from any camera.

Made once per scene: it keeps the Embree BVH, the BSP tree (given, or built on first use with the
bsp_* options) and working buffers between calls. Every method may be called from several Python
threads at once (the GIL is released while the engine works). Pickled as its scene, its BSP tree
(when it has one) and its options.)";

}  // namespace

void bind_renderer(py::module_& m) {
  bind_frames(m);
  static const std::string render_doc =
      std::string("Renders `cameras` (a Camera -> Frame, a list -> FrameBatch of [B, H, W] arrays; one image size) with "
                  "`method` (") +
      "zbuffer, raycast, bsp, depthsort, scanline, warnock). Options: " + kRenderOptionsDoc +
      " Raises InvalidArgumentError (a ValueError) for a bad camera or option, BudgetExceededError (a MemoryError) "
      "for a frame or batch beyond the memory budget; Ctrl-C stops a batch between views (KeyboardInterrupt).";
  py::class_<Renderer>(m, "Renderer", kRendererDoc)
      .def(py::init(&make_renderer), py::arg("scene"), py::arg("bsp") = py::none(), py::kw_only(),
           py::arg("bsp_candidates") = 5u, py::arg("bsp_seed") = 1u, py::arg("bsp_max_fragment_ratio") = 16.0,
           py::arg("bvh_quality") = "high")
      .def_property_readonly("scene", &scene_of, "The scene (shared, not copied).")
      .def_property_readonly("has_bsp", &Renderer::has_bsp, "True once the renderer has a BSP tree (given or built).")
      .def(
          "bsp",
          [](const Renderer& r, py::object progress) {
            ProgressBridge bridge(std::move(progress));
            return BspHandle{bridge.run([&](const Progress& p) { return r.bsp(p); }), scene_of(r)};
          },
          py::arg("progress") = py::none(),
          "The BSP tree: the one given, else built now with the bsp_* options (progress as build_bsp).")
      .def(
          "prepare",
          [](const Renderer& r, const std::string& method, py::object progress, py::object typical_view,
             const py::kwargs& kwargs) {
            const Method which = method_from(method);
            const RenderOptions options = render_options_from(kwargs, "prepare");
            std::optional<Camera> view;
            if (!typical_view.is_none()) {
              if (!py::isinstance<Camera>(typical_view))
                throw py::type_error("prepare: typical_view must be a sightline.Camera, not " +
                                     py::str(py::type::of(typical_view).attr("__name__")).cast<std::string>());
              view = typical_view.cast<Camera>();
              // Frames become numpy arrays, and numpy is imported on first use (`import sightline`
              // stays light): import it now, not in the first frame (about 100 ms here).
              (void)py::module_::import("numpy");
            }
            ProgressBridge bridge(std::move(progress));
            bridge.run([&](const Progress& p) {
              if (!view) {
                r.prepare(which, p);
                return 0;
              }
              r.prepare(which, *view, options, p);
              // The engine keeps that frame for the first render; one more, kept here, serves the
              // second (Python still holds the first then), after which frames take turns.
              RenderResult second;
              r.render(*view, which, options, second);
              offer_recycled_frame(std::move(second.frame));
              return 0;
            });
          },
          py::arg("method"), py::arg("progress") = py::none(), py::kw_only(), py::arg("typical_view") = py::none(),
          "Builds what `method` needs before its first frame (the BVH for raycast and check, the BSP tree for bsp), "
          "so that frames can be timed alone; progress as build_bsp. With `typical_view` (a Camera, and render's "
          "options as keywords), also renders one frame from it and keeps its buffers for the next render, so the "
          "first frame costs what later ones do.")
      .def("render", &render, py::arg("cameras"), py::arg("method") = "zbuffer", render_doc.c_str())
      .def("__repr__",
           [](const Renderer& r) {
             return "<sightline.Renderer of '" + r.scene().source.string() + "' (" + std::to_string(r.scene().triangles.size()) +
                    " triangles" + (r.has_bsp() ? ", with BSP tree" : "") + ")>";
           })
      .def(py::pickle(&state_of, &from_state));
}

}  // namespace sightline::python
