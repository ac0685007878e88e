// sightline.BspTree and sightline.build_bsp: the exact BSP tree of a scene, built (GIL released,
// with progress and cancellation), saved, loaded and pickled with its scene.
#include <filesystem>
#include <memory>
#include <string>

#include <pybind11/stl/filesystem.h>

#include <sightline/bsp.hpp>

#include "arrays.hpp"
#include "bindings.hpp"
#include "errors.hpp"
#include "progress.hpp"
#include "stats_dict.hpp"

namespace sightline::python {
namespace {

BspHandle tree_from(const py::bytes& data, const std::shared_ptr<Scene>& scene, const std::string& subject) {
  return {BspTree::from_bytes(span_of(data), *scene, subject), scene};
}

BspHandle build(const std::shared_ptr<Scene>& scene, std::uint32_t candidates, std::uint64_t seed,
                double max_fragment_ratio, py::object progress) {
  BspBuildOptions options;
  options.candidates = candidates;
  options.seed = seed;
  options.max_fragment_ratio = max_fragment_ratio;
  ProgressBridge bridge(std::move(progress));
  return {bridge.run([&](const Progress& p) { return BspTree::build(*scene, options, p); }), scene};
}

const char* const kBspDoc = R"(The exact BSP tree of a scene (auto-partition, exact predicates).

Belongs to the scene it was built from (its `scene`); loading it for other geometry is refused
as stale. Pickled as (scene, to_bytes()). Immutable; safe to share between threads.)";

}  // namespace

void bind_bsp(py::module_& m) {
  py::class_<BspHandle>(m, "BspTree", kBspDoc)
      .def_static(
          "load",
          [](const std::filesystem::path& path, const std::shared_ptr<Scene>& scene) {
            py::gil_scoped_release release;
            return BspHandle{BspTree::load(path, *scene), scene};
          },
          py::arg("path"), py::arg("scene"),
          "Reads a .bsp file (BspTree.save, `sightline bsp build`) for this scene. Raises FileIoError when the file "
          "cannot be read, FileFormatError ('not a Sightline BSP file', 'unsupported format version', 'truncated', "
          "'corrupted') and FileStaleError ('stale': built for another scene); all are OSError.")
      .def_static(
          "read_info",
          [](const std::filesystem::path& path) {
            return bsp_info_dict(BspTree::read_info(path));
          },
          py::arg("path"), "A .bsp file's header and counts (a dict), validated, without a scene. Raises as load.")
      .def_static("from_bytes", &tree_from, py::arg("data"), py::arg("scene"), py::arg("subject") = "BSP bytes",
                  "The tree written by to_bytes, for this scene. Raises FileFormatError or FileStaleError (also "
                  "ValueError) as load does, naming `subject`.")
      .def(
          "save",
          [](const BspHandle& t, const std::filesystem::path& path) {
            py::gil_scoped_release release;
            t.tree.save(path);
          },
          py::arg("path"),
          "Writes the tree atomically (a temporary file renamed into place). Raises FileIoError (an OSError).")
      .def(
          "to_bytes", [](const BspHandle& t) { return bytes_of(t.tree.to_bytes()); },
          "The tree as bytes (the .bsp format).")
      .def_readonly("scene", &BspHandle::scene, "The scene the tree was built from.")
      .def_property_readonly(
          "info", [](const BspHandle& t) { return bsp_info_dict(t.tree.info()); },
          "Counts, build options and build statistics (a dict).")
      .def("__repr__",
           [](const BspHandle& t) {
             const BspInfo i = t.tree.info();
             return "<sightline.BspTree: " + std::to_string(i.nodes) + " nodes, " + std::to_string(i.fragments) +
                    " fragments of " + std::to_string(i.scene_triangles) + " triangles>";
           })
      .def(py::pickle(
          [](const BspHandle& t) { return py::make_tuple(t.scene, bytes_of(t.tree.to_bytes())); },
          [](const py::tuple& s) {
            if (s.size() != 2) raise_invalid_argument("BspTree", "bad pickle state");
            return tree_from(s[1].cast<py::bytes>(), s[0].cast<std::shared_ptr<Scene>>(), "pickled BSP tree");
          }));

  m.def("build_bsp", &build, py::arg("scene"), py::kw_only(), py::arg("candidates") = 5u, py::arg("seed") = 1u,
        py::arg("max_fragment_ratio") = 16.0, py::arg("progress") = py::none(),
        "Builds the scene's BSP tree on all cores (the tree depends on scene, candidates and seed only). progress: "
        "None or a callable(done, total) reporting fragments (the total grows as fragments split); returning False "
        "cancels with sightline.Cancelled, Ctrl-C with KeyboardInterrupt. Raises InvalidArgumentError (a ValueError) "
        "for candidates 0, BudgetExceededError (a MemoryError) for a fragment explosion (more than max_fragment_ratio "
        "times the triangles) or a tree beyond the memory budget.");
}

}  // namespace sightline::python
