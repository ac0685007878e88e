// Every file in data/bad/ must fail with an Error naming the file, loaded as the CLI loads it
// (camera_*.json as a camera file completed by resolve_camera, everything else as a scene), and
// each must report its own defect. A new fixture without an entry below fails the table test.
#include <algorithm>
#include <cctype>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <set>
#include <sstream>

#include "mesh/camera_fit.hpp"
#include "mesh/camera_json.hpp"
#include <sightline/error.hpp>
#include <sightline/scene.hpp>
#include "tests/support/test_paths.hpp"

namespace sightline {
namespace {

std::filesystem::path bad_dir() { return sightline::testing::data_dir() / "bad"; }

// The defect each fixture must report (a fragment of the message after "<path>: ").
const std::map<std::string, std::string>& expected_problems() {
  static const std::map<std::string, std::string> problems = {
      {"camera_absurd_size.json", "image size 100000x100000 is outside 1..16384 per side"},
      {"camera_eye_equals_target.json", "camera eye equals target"},
      {"camera_far_before_near.json", "far must be > near (1), got 0.5"},
      {"camera_fov_out_of_range.json", "fov_y_deg must be in [1e-10, 180), got 180"},
      {"camera_missing_eye.json", "missing required key 'eye'"},
      {"camera_near_zero.json", "near must be > 0, got 0"},
      {"camera_non_integer_size.json", "width: expected an integer, got 640.5"},
      {"camera_syntax_error.json",
       "line 3, column 12: JSON syntax error while parsing object - unexpected string literal; expected '}'"},
      {"camera_unknown_key.json", "unknown top-level key 'fov'"},
      {"camera_up_parallel.json", "camera up vector is parallel to the view direction"},
      {"camera_width_without_height.json", "width given without height"},
      {"camera_zero_size.json", "image size 0x0 is outside 1..16384 per side"},
      {"empty_file.stl", "not an STL file: 0 bytes is too short for binary STL"},
      {"face_index_out_of_range.obj", "line 7: face 1 uses vertex 9 (mesh has 4)"},
      {"vertex_beyond_range.obj", "vertex 2 has the coordinate 1e+308, beyond the supported range of +-1e+100"},
      {"face_index_out_of_range.off", "line 9: face 1 uses vertex 4 (mesh has 4)"},
      {"face_index_out_of_range.ply", "line 16: face 1 uses vertex 7 (mesh has 4)"},
      {"gltf_accessor_out_of_range.gltf",
       "accessors[0] (meshes[0].primitives[0].attributes.POSITION): 4 elements of 12 bytes, 12 apart, "
       "from byte 0 run past the end of bufferViews[0] (36 bytes)"},
      {"gltf_container_version_1.glb", "malformed .glb: container version 1 (only glTF 2 is read)"},
      {"gltf_draco_required.gltf",
       "requires the extension KHR_draco_mesh_compression, which Sightline does not support (compressed "
       "geometry: export the file without compression)"},
      {"gltf_index_out_of_range.gltf",
       "meshes[0].primitives[0].indices: index 7 (entry 2) is beyond the 3 vertices of its POSITION"},
      {"gltf_lines_only.gltf",
       "no triangles: the 1 primitive placed in the scene was skipped (meshes[0].primitives[0]: mode "
       "LINES skipped (only triangles are drawn))"},
      {"gltf_missing_buffer.gltf", "buffer file 'gltf_missing_buffer.bin' not found"},
      {"gltf_nan_position.gltf", "meshes[0].primitives[0]: vertex 1 has a non-finite coordinate (nan)"},
      {"gltf_node_cycle.gltf",
       "nodes[1].children: node 0 is reached twice (glTF nodes form trees: one parent each, no cycles)"},
      {"gltf_short_buffer.gltf", "a buffer's data URI is not base64 of exactly its byteLength bytes"},
      {"gltf_truncated.glb", "truncated .glb: the header declares 552 bytes but the file has 542"},
      {"inf_vertex.ply", "line 12: vertex 2 has a non-finite coordinate (inf)"},
      {"nan_vertex.obj", "line 3: non-finite coordinate 'NaN'"},
      {"nan_vertex.off", "line 4: vertex 1 has a non-finite coordinate (nan)"},
      {"nan_vertex.stl", "facet 3 vertex 2 has a non-finite coordinate (nan)"},
      {"nan_vertex_binary.ply", "vertex 5 has a non-finite coordinate (nan)"},
      {"obj_face_two_vertices.obj", "line 4: face 0 has 2 vertices (at least 3 needed)"},
      {"obj_garbage_tokens.obj", "line 2: expected a number, got 'zero'"},
      {"obj_index_zero.obj", "line 4: vertex index 0 is invalid (OBJ indices start at 1)"},
      {"off_huge_count.off", "declares 1000000000 vertices but only 6 bytes of data follow"},
      {"off_truncated.off", "truncated: the file ends before face 1 of 2"},
      {"ply_huge_vertex_count.ply", "truncated: vertex 4 of 1000000000 ends past the end of the file (byte 263)"},
      {"ply_list_count_garbage.ply", "face 0 has a vertex count of 4294967295 (at most 65536): the data is corrupt"},
      {"ply_no_end_header.ply", "PLY header has no end_header line"},
      {"ply_texcoord_list.ply", "list property 'texcoord' of element 'face' is not supported"},
      {"ply_unsupported_property_type.ply", "header line 6: unsupported property type 'int64'"},
      {"scene_camera_wrong_type.json", "cameras.main.fov_y_deg: expected a number, got string"},
      {"scene_color_out_of_range.json", "meshes[0].color[1]: 1.5 is outside [0, 1]"},
      {"scene_missing_mesh.json", "meshes[0].file: mesh file 'does_not_exist.ply' not found"},
      {"scene_no_meshes.json", "meshes: the scene lists no meshes"},
      {"scene_singular_transform.json", "meshes[0].transform: the matrix is singular (determinant 0)"},
      {"scene_syntax_error.json",
       "line 3, column 75: JSON syntax error while parsing object key - unexpected '}'; expected string literal"},
      {"scene_unknown_key.json", "unknown top-level key 'mesh' (expected meshes or cameras)"},
      {"scene_wrong_types.json", "meshes[0].opacity: expected a number, got string"},
      {"stl_ascii_syntax_error.stl", "line 5: expected 'vertex' or 'endloop', got 'vertx'"},
      {"truncated_binary.ply", "truncated: face 7 of 12 ends past the end of the file (byte 399)"},
      {"truncated_binary.stl", "truncated: binary STL declares 12 facets (684 bytes) but the file has 334 bytes"},
      {"unknown_extension.xyz", "unknown mesh extension '.xyz' (expected .obj, .off, .ply, .stl, .gltf or .glb)"},
      {"zero_triangles.obj", "mesh has no faces"},
  };
  return problems;
}

// The kind of each fixture's error: FileIo when a file it names is missing, else FileFormat (a
// camera file's out-of-range values included: they are the file's fault).
ErrorKind expected_kind(const std::string& name) {
  return name == "scene_missing_mesh.json" || name == "gltf_missing_buffer.gltf" ? ErrorKind::FileIo
                                                                                 : ErrorKind::FileFormat;
}

std::vector<std::filesystem::path> fixtures() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(bad_dir()))
    if (entry.is_regular_file() && entry.path().filename() != "README.md") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

// Loads a fixture the way the CLI does; returns the Error's message, or "" if nothing was thrown,
// and its kind in *kind when given.
std::string load_like_the_cli(const std::filesystem::path& path, ErrorKind* kind = nullptr) {
  try {
    if (path.filename().string().starts_with("camera_")) {
      Bounds bounds;
      bounds.extend(glm::dvec3(-1.0));
      bounds.extend(glm::dvec3(1.0));
      resolve_camera(load_camera_file(path), bounds, path.string());
    } else {
      load_scene(path);
    }
  } catch (const Error& e) {
    if (kind) *kind = e.kind();
    return e.what();
  }
  return {};
}

TEST(BadInput, EveryFixtureFailsWithAnErrorNamingTheFile) {
  const auto files = fixtures();
  ASSERT_GE(files.size(), 30u);
  for (const auto& path : files) {
    const std::string message = load_like_the_cli(path);
    EXPECT_NE(message.find(path.filename().string()), std::string::npos)
        << path.filename() << " gave: " << (message.empty() ? "no error" : message);
  }
}

TEST(BadInput, EveryFixtureHasAnExpectedProblemAndAReadmeLine) {
  std::ifstream in(bad_dir() / "README.md");
  std::stringstream readme_lines;
  readme_lines << in.rdbuf();
  std::set<std::string> names;
  for (const auto& path : fixtures()) {
    const std::string name = path.filename().string();
    names.insert(name);
    EXPECT_TRUE(expected_problems().contains(name)) << name << " has no expected problem in bad_input_test.cpp";
    // The fixture's README row must quote the problem the test expects.
    std::string row;
    for (std::string line; std::getline(readme_lines, line);)
      if (line.starts_with("| `" + name + "`")) row = line;
    readme_lines.clear();
    readme_lines.seekg(0);
    EXPECT_FALSE(row.empty()) << name << " is not listed in data/bad/README.md";
    if (expected_problems().contains(name)) {
      EXPECT_NE(row.find(expected_problems().at(name)), std::string::npos) << "README row for " << name << ": " << row;
    }
  }
  for (const auto& [name, problem] : expected_problems()) EXPECT_TRUE(names.contains(name)) << name << " is missing";
}

class BadInputFixture : public ::testing::TestWithParam<std::string> {};

TEST_P(BadInputFixture, ReportsItsProblem) {
  const std::filesystem::path path = bad_dir() / GetParam();
  ErrorKind kind = ErrorKind::Internal;
  const std::string message = load_like_the_cli(path, &kind);
  const std::string& problem = expected_problems().at(GetParam());
  EXPECT_NE(message.find(problem), std::string::npos) << "expected: " << problem << "\n     got: " << message;
  EXPECT_EQ(kind, expected_kind(GetParam())) << error_kind_name(kind) << ": " << message;
}

std::vector<std::string> fixture_names() {
  std::vector<std::string> names;
  for (const auto& [name, problem] : expected_problems()) names.push_back(name);
  return names;
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(BadInput, BadInputFixture, ::testing::ValuesIn(fixture_names()), test_name);

TEST(BadInput, MissingFileIsReportedForScenesMeshesAndCameras) {
  for (const char* name : {"no_such_file.ply", "no_such_scene.json", "camera_none.json"}) {
    ErrorKind kind = ErrorKind::Internal;
    EXPECT_EQ(load_like_the_cli(bad_dir() / name, &kind), (bad_dir() / name).string() + ": file not found");
    EXPECT_EQ(kind, ErrorKind::FileIo) << name << ": " << error_kind_name(kind);
  }
}

}  // namespace
}  // namespace sightline
