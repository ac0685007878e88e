// Real glTF files: shared meshes (the Stanford bunny, a Quake 3 level) written as OBJ with 9
// significant digits (every float32 reads back exactly), packed by Debian's gltfpack, read back
// and drawn by the z-buffer from the manifest's camera beside the PLY original.
//
// What gltfpack 0.18 does, measured on these files (and asserted below):
// - It keeps each triangle's vertex order but reorders the triangles (vertex-cache optimisation)
//   and the vertices (fetch optimisation), merges bitwise-equal vertices, drops unreferenced ones,
//   and drops triangles with two equal corners (81 in q3_20kdm2; they never win a pixel anyway).
//   So ids are compared through each triangle's corner positions, not by number.
// - -noq writes float positions bit for bit: depth buffers equal, ids equal after that mapping.
// - By default it quantizes positions to 14-bit unsigned shorts, dequantized by the node's
//   translation and scale (KHR_mesh_quantization); -vpn writes them normalized instead. The vertex
//   and index order is the same as with -noq. A dequantized vertex is within half a step of the
//   original plus gltfpack's float32 rounding (0.502 steps measured on the bunny).
#include <array>
#include <chrono>
#include <cstdlib>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "mesh/camera_fit.hpp"
#include "mesh/scene_builder.hpp"
#include <sightline/scene.hpp>
#include "raster/render_zbuffer.hpp"
#include "tests/mesh/mesh_test_util.hpp"
#include "tests/support/shared_meshes.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct PackCase {
  const char* file;    // in the shared meshes folder
  const char* camera;  // a camera of its manifest entry
};

const PackCase kCases[] = {{"objects/stanford_bunny.ply", "overview"}, {"scenes/q3_20kdm2.ply", "inside_spawn"}};

fs::path find_gltfpack() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && fs::exists(fs::path(dir) / "gltfpack")) return fs::path(dir) / "gltfpack";
  return {};
}

#define SL_REQUIRE_GLTFPACK() \
  SL_REQUIRE_SHARED_MESHES(); \
  if (find_gltfpack().empty()) GTEST_SKIP() << "gltfpack not on PATH (Debian package gltfpack); skipped"

// The scene's vertices and triangles as OBJ; %.9g round-trips every float32 exactly.
void write_obj(const Scene& scene, const fs::path& path) {
  std::ofstream out(path);
  for (const glm::dvec3& v : scene.vertices) out << fmt::format("v {:.9g} {:.9g} {:.9g}\n", v.x, v.y, v.z);
  for (const Triangle& t : scene.triangles) out << fmt::format("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
}

fs::path pack(const fs::path& obj, const std::string& name, const std::string& flags) {
  const fs::path out = obj.parent_path() / name;
  const std::string command = fmt::format("'{}' -i '{}' -o '{}' {} >'{}.log' 2>&1", find_gltfpack().string(),
                                          obj.string(), out.string(), flags, out.string());
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return out;
}

Camera manifest_camera(const PackCase& c, const Scene& scene) {
  for (const auto& view : testing::shared_mesh_views(testing::shared_meshes_dir()))
    if (view.file == c.file && view.camera_name == c.camera)
      return resolve_camera(view.spec, scene.bounds, c.file, 640, 480);
  throw Error(ErrorKind::InvalidArgument, c.file, std::string("no manifest camera ") + c.camera);
}

raster::ZBufferOptions ids_and_depth() {
  raster::ZBufferOptions options;
  options.resolve_colors = false;
  return options;
}

// A triangle's corners in its vertex order: its identity across files that renumber vertices and
// reorder triangles.
using Corners = std::array<std::array<double, 3>, 3>;
Corners corners_of(const Scene& scene, std::uint32_t id) {
  Corners c;
  for (int k = 0; k < 3; ++k) {
    const glm::dvec3& p = scene.vertices[scene.triangles[id][static_cast<std::size_t>(k)]];
    c[static_cast<std::size_t>(k)] = {p.x, p.y, p.z};
  }
  return c;
}

std::map<Corners, std::uint32_t> first_id_by_corners(const Scene& scene) {
  std::map<Corners, std::uint32_t> ids;
  for (std::uint32_t id = 0; id < scene.triangle_count(); ++id) ids.emplace(corners_of(scene, id), id);
  return ids;
}

double median_load_ms(const fs::path& path) {
  std::vector<double> ms;
  for (int run = 0; run < 3; ++run) {
    const auto start = std::chrono::steady_clock::now();
    (void)load_scene(path);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[1];
}

// Pixels whose 3x3 neighbourhood in `frame` holds more than one id (or a hit and a miss).
bool near_an_edge(const Frame& frame, int x, int y) {
  const std::uint32_t id = frame.id[frame.index(x, y)];
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int nx = x + dx, ny = y + dy;
      if (nx >= 0 && ny >= 0 && nx < frame.width && ny < frame.height && frame.id[frame.index(nx, ny)] != id)
        return true;
    }
  return false;
}

class GltfpackRoundTrip : public ::testing::TestWithParam<PackCase> {};

TEST_P(GltfpackRoundTrip, NoqKeepsEveryFloatAndEveryProperTriangleAndRendersTheSameDepthAndSurfaces) {
  SL_REQUIRE_GLTFPACK();
  const PackCase c = GetParam();
  testing::TempDir dir;
  const fs::path ply = testing::shared_meshes_dir() / c.file;
  const Scene original = load_scene(ply);
  write_obj(original, dir.path() / "mesh.obj");
  const fs::path glb = pack(dir.path() / "mesh.obj", "noq.glb", "-noq");
  const Scene packed = load_scene(glb);
  ASSERT_EQ(packed.meshes.size(), 1u);
  EXPECT_EQ(packed.meshes[0].report.format, "glb");

  // Geometry: every packed vertex is an original float; every packed triangle an original one,
  // corners in the same order; the only triangles missing are those with two equal corners.
  std::set<std::array<double, 3>> original_points;
  for (const glm::dvec3& v : original.vertices) original_points.insert({v.x, v.y, v.z});
  for (const glm::dvec3& v : packed.vertices) ASSERT_TRUE(original_points.contains({v.x, v.y, v.z}));
  const auto original_ids = first_id_by_corners(original);
  std::size_t proper = 0, moved = 0;
  for (std::uint32_t id = 0; id < original.triangle_count(); ++id) {
    const Corners k = corners_of(original, id);
    proper += k[0] != k[1] && k[1] != k[2] && k[0] != k[2];
  }
  for (std::uint32_t id = 0; id < packed.triangle_count(); ++id) {
    const auto it = original_ids.find(corners_of(packed, id));
    ASSERT_NE(it, original_ids.end()) << "packed triangle " << id << " is not an original triangle";
    moved += it->second != id;
  }
  EXPECT_EQ(packed.triangle_count(), proper);

  // Rendering: depth bit for bit, and the same surface (by corners) at every pixel.
  const Camera camera = manifest_camera(c, original);
  const Frame a = raster::render_zbuffer(original, camera, ids_and_depth());
  const Frame b = raster::render_zbuffer(packed, camera, ids_and_depth());
  ASSERT_EQ(a.depth.size(), b.depth.size());
  EXPECT_EQ(std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)), 0);
  std::size_t covered = 0, different = 0;
  for (std::size_t i = 0; i < a.pixel_count(); ++i) {
    ASSERT_EQ(a.hit(i), b.hit(i)) << "pixel " << i;
    if (!a.hit(i)) continue;
    ++covered;
    different += corners_of(original, a.id[i]) != corners_of(packed, b.id[i]);
  }
  EXPECT_EQ(different, 0u);
  EXPECT_GT(covered, a.pixel_count() / 10);
  std::cout << fmt::format(
      "[          ] {}: gltfpack -noq kept {} of {} triangles, {} at a new id; {} px covered, "
      "load {:.1f} ms (.glb) vs {:.1f} ms (.ply)\n",
      c.file, packed.triangle_count(), original.triangle_count(), moved, covered, median_load_ms(glb),
      median_load_ms(ply));
}

// The positions of a packed file computed here from its bytes, by glTF's formulas: world =
// translation + scale * q (q / 65535 when normalized), for the one node gltfpack writes.
Scene dequantize_independently(const fs::path& glb) {
  std::ifstream in(glb, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto u32 = [&](std::size_t at) {
    std::uint32_t v;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
  };
  const std::uint32_t json_length = u32(12);
  const json doc = json::parse(bytes.substr(20, json_length));
  const char* bin = bytes.data() + 20 + json_length + 8;
  const auto element = [&](int accessor, std::size_t i, int component) -> std::uint32_t {
    const json& a = doc["accessors"][accessor];
    const json& v = doc["bufferViews"][a["bufferView"].get<int>()];
    const std::size_t size = a["componentType"] == 5125 ? 4 : 2;  // unsigned int or short
    const std::size_t stride = v.value("byteStride", size);
    const char* p = bin + v.value("byteOffset", 0) + a.value("byteOffset", 0) + i * stride +
                    size * static_cast<std::size_t>(component);
    std::uint32_t value = 0;
    std::memcpy(&value, p, size);
    return value;
  };
  const json& primitive = doc["meshes"][0]["primitives"][0];
  const int positions = primitive["attributes"]["POSITION"], indices = primitive["indices"];
  EXPECT_EQ(doc["accessors"][positions]["componentType"], 5123);
  const bool normalized = doc["accessors"][positions].value("normalized", false);
  const json& node = doc["nodes"][0];
  EXPECT_FALSE(node.contains("rotation") || node.contains("matrix"));
  std::vector<glm::dvec3> vertices;
  for (std::size_t i = 0; i < doc["accessors"][positions]["count"].get<std::size_t>(); ++i) {
    glm::dvec3 p;
    for (int k = 0; k < 3; ++k) {
      const double q = element(positions, i, k);
      p[k] = node["translation"][k].get<double>() + node["scale"][k].get<double>() * (normalized ? q / 65535.0 : q);
    }
    vertices.push_back(p);
  }
  std::vector<Triangle> triangles;
  for (std::size_t t = 0; t < doc["accessors"][indices]["count"].get<std::size_t>() / 3; ++t)
    triangles.push_back({element(indices, 3 * t, 0), element(indices, 3 * t + 1, 0), element(indices, 3 * t + 2, 0)});
  Scene scene;
  append_mesh(scene, vertices, triangles);
  return scene;
}

TEST_P(GltfpackRoundTrip, QuantizedPositionsFollowTheGltfFormulasAndStayWithinHalfAStepOfTheOriginals) {
  SL_REQUIRE_GLTFPACK();
  const PackCase c = GetParam();
  testing::TempDir dir;
  const Scene original = load_scene(testing::shared_meshes_dir() / c.file);
  write_obj(original, dir.path() / "mesh.obj");
  const Scene exact = load_scene(pack(dir.path() / "mesh.obj", "noq.glb", "-noq"));
  const Camera camera = manifest_camera(c, original);
  const Frame reference = raster::render_zbuffer(original, camera, ids_and_depth());
  const auto original_ids = first_id_by_corners(original);

  for (const char* flags : {"", "-vpn"}) {
    SCOPED_TRACE(std::string("gltfpack ") + flags);
    const fs::path glb = pack(dir.path() / "mesh.obj", std::string("q") + flags + ".glb", flags);
    const Scene packed = load_scene(glb);

    // 1. The reader computes exactly what the formulas give: same vertices, same frame.
    const Scene expected = dequantize_independently(glb);
    ASSERT_EQ(packed.vertices, expected.vertices);
    ASSERT_EQ(packed.triangles, expected.triangles);
    const Frame got = raster::render_zbuffer(packed, camera, ids_and_depth());
    const Frame want = raster::render_zbuffer(expected, camera, ids_and_depth());
    EXPECT_EQ(got.id, want.id);
    EXPECT_EQ(std::memcmp(got.depth.data(), want.depth.data(), got.depth.size() * sizeof(float)), 0);

    // 2. Same triangles in the same order as -noq; each vertex within 0.51 steps of its float
    // (half a step of rounding plus gltfpack's float32 arithmetic).
    ASSERT_EQ(packed.triangles, exact.triangles);
    const glm::dmat4& world = packed.meshes[0].transform;
    const double step = world[0][0] / (std::string(flags) == "-vpn" ? 65535.0 : 1.0);
    double worst = 0.0;
    for (std::size_t v = 0; v < packed.vertices.size(); ++v)
      for (int k = 0; k < 3; ++k)
        worst = std::max(worst, std::abs(packed.vertices[v][k] - exact.vertices[v][k]) / step);
    EXPECT_LE(worst, 0.51);

    // 3. Drawn against the original: a pixel may change surface only next to an edge of the
    // original image (vertices move by a fraction of a pixel here); counted and bounded.
    std::size_t changed = 0, changed_inside = 0;
    for (int y = 0; y < got.height; ++y)
      for (int x = 0; x < got.width; ++x) {
        const std::size_t i = got.index(x, y);
        const std::uint32_t mapped = got.hit(i) ? original_ids.at(corners_of(exact, got.id[i])) : kNoHit;
        const bool same =
            mapped == reference.id[i] || (mapped != kNoHit && reference.hit(i) &&
                                          corners_of(original, mapped) == corners_of(original, reference.id[i]));
        if (same) continue;
        ++changed;
        changed_inside += !near_an_edge(reference, x, y);
      }
    std::cout << fmt::format("[          ] {} {}: {:.3g} step max error, {} px changed surface, {} away from edges, "
                             "load {:.1f} ms\n",
                             c.file, flags, worst, changed, changed_inside, median_load_ms(glb));
    EXPECT_EQ(changed_inside, 0u);
    EXPECT_LT(changed, reference.pixel_count() / 100);
  }
}

INSTANTIATE_TEST_SUITE_P(SharedMeshes, GltfpackRoundTrip, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<PackCase>& param) {
                           return std::string(param.param.file).find("bunny") != std::string::npos ? "bunny"
                                                                                                   : "q3_20kdm2";
                         });

}  // namespace
}  // namespace sightline
