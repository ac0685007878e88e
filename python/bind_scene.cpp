// sightline.Scene (immutable, shared with every Renderer made from it), sightline.Mesh (arrays to
// make a scene from) and sightline.MeshInfo (what the scene knows about each of its meshes).
#include <array>
#include <memory>
#include <string>
#include <vector>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <sightline/scene.hpp>

#include "arrays.hpp"
#include "bindings.hpp"
#include "errors.hpp"

namespace sightline::python {
namespace {

// sightline.Mesh: one mesh's arrays, checked and converted once, when it is made.
struct MeshInput {
  std::string name;
  std::vector<glm::dvec3> vertices;
  std::vector<Triangle> triangles;
  glm::dmat4 transform{1.0};
  glm::vec3 color{0.8f, 0.8f, 0.8f};
  float opacity = 1.0f;

  MeshArrays arrays() const {
    MeshArrays m;
    m.name = name;
    m.vertices = vertices;
    m.triangles = triangles;
    m.transform = transform;
    m.color = color;
    m.opacity = opacity;
    return m;
  }
};

// The triangles argument, also taken under its old name `faces` (deprecated: a DeprecationWarning).
py::handle triangles_argument(py::handle triangles, py::handle faces) {
  if (faces.is_none()) {
    if (triangles.is_none()) raise_invalid_argument("triangles", "missing: an integer array [M, 3] of vertex indices");
    return triangles;
  }
  if (!triangles.is_none()) raise_invalid_argument("triangles", "given twice (as triangles and as its old name faces)");
  if (PyErr_WarnEx(PyExc_DeprecationWarning, "the 'faces' argument is now 'triangles'; 'faces' goes in the next release", 2) != 0)
    throw py::error_already_set();
  return faces;
}

MeshInput mesh_input(py::handle vertices, py::handle triangles, py::handle transform, py::handle color, float opacity,
                     std::string name, py::handle faces) {
  MeshInput m;
  m.name = std::move(name);
  m.vertices = points_from(vertices, "vertices");
  m.triangles = triangles_from(triangles_argument(triangles, faces), "triangles");
  if (!transform.is_none()) m.transform = mat4_from(transform, "transform");
  if (!color.is_none()) m.color = glm::vec3(vec3_from(color, "color"));
  m.opacity = opacity;
  return m;
}

py::array triangles_view(py::object self) {
  const Scene& s = self.cast<const Scene&>();
  return view_of(s.triangles.front().data(), {static_cast<py::ssize_t>(s.triangles.size()), 3}, self, false);
}

std::shared_ptr<Scene> scene_of(const std::vector<MeshInput>& inputs, const std::string& name) {
  std::vector<MeshArrays> meshes;
  for (const MeshInput& input : inputs) meshes.push_back(input.arrays());
  py::gil_scoped_release release;
  return std::make_shared<Scene>(scene_from_meshes(meshes, name));
}

std::shared_ptr<Scene> scene_from(const py::bytes& data, const std::string& subject) {
  return std::make_shared<Scene>(scene_from_bytes(span_of(data), subject));
}

py::tuple bounds_of(const Bounds& b) { return py::make_tuple(to_numpy(b.min), to_numpy(b.max)); }

py::dict report_of(const MeshReport& r) {
  py::dict d;
  d["format"] = r.format;
  d["vertices"] = r.vertices;
  d["polygons"] = r.polygons;
  d["faces"] = r.polygons;  // the old name of polygons, kept for one release
  d["triangles"] = r.triangles;
  d["max_polygon_degree"] = r.max_polygon_degree;
  d["max_face_degree"] = r.max_polygon_degree;  // the old name, kept for one release
  d["degenerate_triangles"] = r.degenerate_triangles;
  d["duplicate_triangles"] = r.duplicate_triangles;
  d["boundary_edges"] = r.boundary_edges;
  d["nonmanifold_edges"] = r.nonmanifold_edges;
  d["inconsistent_edges"] = r.inconsistent_edges;
  d["unreferenced_vertices"] = r.unreferenced_vertices;
  d["closed"] = r.closed;
  d["consistently_oriented"] = r.consistently_oriented;
  d["signed_volume"] = r.signed_volume;
  d["self_intersection"] = self_intersection_name(r.self_intersection);
  return d;
}

const char* const kMeshDoc = R"(One mesh given as arrays, checked when it is made.

vertices: float32 or float64 (or integer) array [N, 3] in object space; triangles: integer array [M, 3] of
vertex indices (counter-clockwise = front); transform: 4x4 object-to-world matrix as written (row-major,
affine; default identity); color: linear RGB in [0, 1] (default 0.8 grey); opacity in [0, 1]
(1 = opaque). Shape and dtype errors are raised here; index range, NaN and colour errors when the
scene is made (Scene.from_meshes); all are InvalidArgumentError, a ValueError.)";

void bind_mesh_input(py::module_& m) {
  py::class_<MeshInput>(m, "Mesh", kMeshDoc)
      .def(py::init(&mesh_input), py::arg("vertices"), py::arg("triangles") = py::none(), py::kw_only(),
           py::arg("transform") = py::none(), py::arg("color") = py::none(), py::arg("opacity") = 1.0f,
           py::arg("name") = "mesh", py::arg("faces") = py::none())
      .def_readonly("name", &MeshInput::name, "The mesh's name, used in error messages.")
      .def_property_readonly(
          "vertex_count", [](const MeshInput& mi) { return mi.vertices.size(); }, "Number of vertices.")
      .def_property_readonly(
          "triangle_count", [](const MeshInput& mi) { return mi.triangles.size(); }, "Number of triangles.")
      .def("__repr__", [](const MeshInput& mi) {
        return "<sightline.Mesh '" + mi.name + "': " + std::to_string(mi.vertices.size()) + " vertices, " +
               std::to_string(mi.triangles.size()) + " triangles>";
      });
}

void bind_mesh_info(py::module_& m) {
  py::class_<SceneMesh>(m, "MeshInfo", "A mesh of a scene: its name, file, transform, look, id range and report.")
      .def_readonly("name", &SceneMesh::name, "The mesh's name.")
      .def_property_readonly(
          "file", [](const SceneMesh& s) { return s.file.string(); }, "The mesh file ('' for arrays).")
      .def_property_readonly(
          "transform", [](const SceneMesh& s) { return to_numpy(s.transform); },
          "Object-to-world 4x4 matrix, row-major (a new array).")
      .def_property_readonly(
          "color", [](const SceneMesh& s) { return py::make_tuple(s.color.x, s.color.y, s.color.z); },
          "Linear RGB in [0, 1].")
      .def_readonly("opacity", &SceneMesh::opacity, "Opacity in [0, 1]; 1 = opaque.")
      .def_readonly("first_vertex", &SceneMesh::first_vertex, "Index of its first vertex in Scene.vertices.")
      .def_readonly("vertex_count", &SceneMesh::vertex_count, "Number of its vertices.")
      .def_readonly("first_triangle", &SceneMesh::first_triangle, "Primitive id of its first triangle.")
      .def_readonly("triangle_count", &SceneMesh::triangle_count, "Number of its triangles (ids first_triangle ...).")
      .def_readonly("gltf_node", &SceneMesh::gltf_node, "From a glTF file: the node that places it (-1 otherwise).")
      .def_readonly("gltf_mesh", &SceneMesh::gltf_mesh, "From a glTF file: its glTF mesh index (-1 otherwise).")
      .def_readonly("gltf_primitive", &SceneMesh::gltf_primitive,
                    "From a glTF file: the primitive of that mesh (-1 otherwise); its triangle k is primitive id "
                    "first_triangle + k.")
      .def_property_readonly(
          "bounds", [](const SceneMesh& s) { return bounds_of(s.bounds); }, "(min, max) corners in world space.")
      .def_property_readonly(
          "report", [](const SceneMesh& s) { return report_of(s.report); },
          "What was found in the mesh: counts, defects, closed, oriented, signed volume (a dict).")
      .def("__repr__", [](const SceneMesh& s) {
        return "<sightline.MeshInfo '" + s.name + "': ids " + std::to_string(s.first_triangle) + ".." +
               std::to_string(s.first_triangle + s.triangle_count) + ">";
      });
}

const char* const kSceneDoc = R"(A static scene: every triangle in world space, in scene order.

Primitive id = index into `triangles`: meshes in scene order, triangles in file order, polygons fanned
in order. Immutable: every Renderer made from it shares it. Pickled as its bytes (to_bytes).)";

void bind_scene_class(py::module_& m) {
  py::class_<Scene, std::shared_ptr<Scene>>(m, "Scene", kSceneDoc)
      .def_static(
          "load",
          [](const std::filesystem::path& path, bool allow_outside_uris) {
            py::gil_scoped_release release;
            return std::make_shared<Scene>(load_scene(path, SceneLoadOptions{.allow_outside_uris = allow_outside_uris}));
          },
          py::arg("path"), py::kw_only(), py::arg("allow_outside_uris") = false,
          "Loads a scene JSON, a mesh file (.obj .off .ply .stl) or a glTF scene (.gltf .glb). Raises FileIoError when "
          "a file cannot be read and FileFormatError (also a ValueError) when its content is wrong, both OSError, the "
          "engine's message naming the file at fault (subject). A glTF's buffer files are read only from its own "
          "folder unless allow_outside_uris=True.")
      .def_static(
          "from_arrays",
          [](py::handle vertices, py::handle triangles, py::handle transform, py::handle color, float opacity,
             std::string name, py::handle faces) {
            return scene_of({mesh_input(vertices, triangles, transform, color, opacity, std::move(name), faces)}, "arrays");
          },
          py::arg("vertices"), py::arg("triangles") = py::none(), py::kw_only(), py::arg("transform") = py::none(),
          py::arg("color") = py::none(), py::arg("opacity") = 1.0f, py::arg("name") = "mesh", py::arg("faces") = py::none(),
          "A one-mesh scene from arrays (see Mesh for the arguments). Raises InvalidArgumentError (a ValueError) for "
          "wrong shapes or dtypes, an index out of range, a NaN or infinite coordinate, no triangles, a bad transform, "
          "colour or opacity.")
      .def_static("from_meshes", &scene_of, py::arg("meshes"), py::arg("name") = "arrays",
                  "A scene of several meshes (a list of Mesh), ids continuing from mesh to mesh; `name` is the scene's "
                  "source in messages. Raises as from_arrays does.")
      .def_static("from_bytes", &scene_from, py::arg("data"), py::arg("subject") = "scene bytes",
                  "The scene written by to_bytes. Raises FileFormatError (also a ValueError: 'not a Sightline scene', "
                  "'truncated', 'corrupted', ...) naming `subject`.")
      .def(
          "to_bytes", [](const Scene& s) { return bytes_of(scene_to_bytes(s)); },
          "The whole scene as bytes (versioned, checksummed), for other processes.")
      .def_property_readonly(
          "source", [](const Scene& s) { return s.source.string(); }, "The scene file, or the name given to arrays.")
      .def_property_readonly(
          "vertices",
          [](py::object self) {
            const Scene& s = self.cast<const Scene&>();
            return view_of(&s.vertices.front().x, {static_cast<py::ssize_t>(s.vertices.size()), 3}, self, false);
          },
          "World-space vertices, float64 [N, 3] (a read-only view of the scene).")
      .def_property_readonly("triangles", &triangles_view,
                             "Triangles as vertex indices, uint32 [M, 3]; row i is primitive id i (a read-only view).")
      .def_property_readonly(
          "faces",
          [](py::object self) {
            if (PyErr_WarnEx(PyExc_DeprecationWarning, "Scene.faces is now Scene.triangles; faces goes in the next release", 1) != 0)
              throw py::error_already_set();
            return triangles_view(self);
          },
          "Deprecated: the old name of triangles.")
      .def_property_readonly(
          "triangle_mesh",
          [](py::object self) {
            const Scene& s = self.cast<const Scene&>();
            return view_of(s.triangle_mesh.data(), {static_cast<py::ssize_t>(s.triangle_mesh.size())}, self, false);
          },
          "The mesh index of each triangle, uint32 [M] (a read-only view).")
      .def_property_readonly(
          "triangle_face",
          [](const Scene& s) {
            py::array_t<std::uint32_t> faces(static_cast<py::ssize_t>(s.triangles.size()));
            std::uint32_t* out = faces.mutable_data();
            for (std::size_t t = 0; t < s.triangles.size(); ++t) out[t] = s.face_of(static_cast<std::uint32_t>(t));
            return faces;
          },
          "The file face of each triangle, uint32 [M] (a new array): faces as the mesh files hold them, meshes in "
          "order; a polygon of degree d is d - 2 consecutive triangles.")
      .def_property_readonly("face_count", &Scene::face_count, "Faces in all the mesh files (polygons of any degree).")
      .def_property_readonly(
          "triangle_count", [](const Scene& s) { return s.triangles.size(); }, "Number of triangles (ids 0 .. M-1).")
      .def_property_readonly(
          "vertex_count", [](const Scene& s) { return s.vertices.size(); }, "Number of vertices.")
      .def_readonly("meshes", &Scene::meshes, "The meshes, in scene order (a list of MeshInfo).")
      .def_property_readonly(
          "cameras",
          [](const Scene& s) {
            py::dict cameras;
            for (const NamedCamera& named : s.cameras) cameras[py::str(named.name)] = scene_camera(s, named.name);
            return cameras;
          },
          "The scene's cameras by name, in file order, completed as the command completes them (size 1024x768 "
          "and clip planes fitted to the scene when the file gives none).")
      .def_property_readonly(
          "bounds", [](const Scene& s) { return bounds_of(s.bounds); }, "(min, max) corners of every referenced vertex.")
      .def_readonly("notes", &Scene::notes, "What the readers ignored or skipped (glTF input), one line each.")
      .def("__repr__",
           [](const Scene& s) {
             return "<sightline.Scene '" + s.source.string() + "': " + std::to_string(s.meshes.size()) + " meshes, " +
                    std::to_string(s.triangles.size()) + " triangles>";
           })
      .def(py::pickle([](const Scene& s) { return py::make_tuple(bytes_of(scene_to_bytes(s))); },
                      [](const py::tuple& state) {
                        if (state.size() != 1) raise_invalid_argument("Scene", "bad pickle state");
                        return scene_from(state[0].cast<py::bytes>(), "pickled scene");
                      }));
}

}  // namespace

void bind_scene(py::module_& m) {
  bind_mesh_input(m);
  bind_mesh_info(m);
  bind_scene_class(m);
}

}  // namespace sightline::python
