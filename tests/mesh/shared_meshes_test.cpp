// Integration: every PLY in ../shared/meshes loads, and its report matches the facts in the
// corpus's manifest.json (computed by an independent checker); the original OBJ/OFF/STL/PLY
// files the PLYs were converted from load with the same counts. Skipped without the corpus.
#include <chrono>
#include <cmath>
#include <fstream>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <map>
#include <nlohmann/json.hpp>

#include "mesh/mesh_file.hpp"
#include "mesh/mesh_report.hpp"
#include <sightline/scene.hpp>
#include "tests/support/test_paths.hpp"

namespace sightline {
namespace {

using nlohmann::json;

std::map<std::string, json> manifest_by_file() {
  std::ifstream in(sightline::testing::shared_meshes_dir() / "manifest.json");
  const json manifest = json::parse(in);
  std::map<std::string, json> entries;
  for (const json& entry : manifest) entries[entry.at("file").get<std::string>()] = entry;
  return entries;
}

TEST(MeshSharedCorpus, EveryPlyReportMatchesTheManifest) {
  SL_REQUIRE_SHARED_MESHES();
  const auto root = sightline::testing::shared_meshes_dir();
  const auto manifest = manifest_by_file();
  std::size_t checked = 0, edges_checked = 0;
  const auto start = std::chrono::steady_clock::now();
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (entry.path().extension() != ".ply") continue;
    const std::string file = entry.path().lexically_relative(root).generic_string();
    const auto it = manifest.find(file);
    if (it == manifest.end()) continue;  // an original kept beside its converted PLY (see the next test)
    SCOPED_TRACE(file);
    const json& stats = it->second.at("stats");
    const Scene scene = load_scene(entry.path());
    const MeshReport& r = scene.meshes.at(0).report;
    EXPECT_EQ(r.format, "ply-binary-le");
    EXPECT_EQ(r.vertices, stats.at("vertices").get<std::size_t>());
    EXPECT_EQ(r.polygons, stats.at("faces").get<std::size_t>());
    EXPECT_EQ(r.triangles, stats.at("triangles").get<std::size_t>());
    EXPECT_EQ(r.max_polygon_degree, stats.at("max_face_degree").get<std::size_t>());
    EXPECT_EQ(r.unreferenced_vertices, stats.at("unreferenced_vertices").get<std::size_t>());
    const double volume = stats.at("signed_volume").get<double>();
    EXPECT_NEAR(r.signed_volume, volume,
                1e-6 * std::max(std::abs(volume), std::pow(stats.at("diag").get<double>(), 3)));
    ++checked;

    // The manifest's edges are polygon edges, including the distinct-vertex edges of faces that
    // repeat a vertex; ours are edges of the triangles we render, and a triangle repeating a
    // vertex takes no part (it never covers a pixel). So only triangle meshes without such faces
    // are compared (49 of the 60 today); of the 11 others, 8 differ, e.g. beast.ply, whose
    // hexagons fan into back-to-back triangle pairs at valence-2 vertices.
    if (stats.at("max_face_degree").get<std::size_t>() != 3 ||
        stats.at("faces_with_repeated_vertex").get<std::size_t>() != 0)
      continue;
    ++edges_checked;
    EXPECT_EQ(r.closed, stats.at("closed").get<bool>());
    EXPECT_EQ(r.boundary_edges, stats.at("boundary_edges").get<std::size_t>());
    EXPECT_EQ(r.nonmanifold_edges, stats.at("nonmanifold_edges").get<std::size_t>());
    EXPECT_EQ(r.inconsistent_edges, stats.at("inconsistently_oriented_edges").get<std::size_t>());
    EXPECT_EQ(r.duplicate_triangles, stats.at("duplicate_faces").get<std::size_t>());
  }
  EXPECT_EQ(checked, manifest.size());
  EXPECT_GE(edges_checked, 40u);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  RecordProperty("seconds", std::to_string(seconds));
  std::cout << "[          ] loaded " << checked << " shared meshes (" << edges_checked << " with edge statistics) in "
            << seconds << " s\n";
}

TEST(MeshSharedCorpus, OriginalFilesLoadWithTheCountsOfTheirConversions) {
  SL_REQUIRE_SHARED_MESHES();
  const auto root = sightline::testing::shared_meshes_dir();
  std::size_t checked = 0;
  for (const auto& [file, entry] : manifest_by_file()) {
    if (!entry.contains("original_file") || !entry.at("original_file").is_string()) continue;
    SCOPED_TRACE(entry.at("original_file").get<std::string>());
    const json& stats = entry.at("stats");
    const MeshData mesh = read_mesh_file(root / entry.at("original_file").get<std::string>());
    // STL originals were converted by merging exactly equal float positions, as our reader does.
    EXPECT_EQ(mesh.positions.size(), stats.at("vertices").get<std::size_t>());
    EXPECT_EQ(mesh.face_count(), stats.at("faces").get<std::size_t>());
    EXPECT_EQ(triangulate_faces(mesh).size(), stats.at("triangles").get<std::size_t>());
    ++checked;
  }
  EXPECT_GE(checked, 15u);
}

// tm_wallhole has non-convex n-gons: each must be ear-clipped into triangles that tile it, which
// a fan from the first vertex does not.
TEST(MeshSharedCorpus, WallholeNgonsAreEarClippedWithinTheirArea) {
  SL_REQUIRE_SHARED_MESHES();
  const MeshData mesh = read_mesh_file(sightline::testing::shared_meshes_dir() / "defects" / "tm_wallhole.ply");
  const std::vector<Triangle> triangles = triangulate_faces(mesh);
  std::size_t next = 0, concave = 0;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const std::uint32_t* face = mesh.face_indices.data() + mesh.face_starts[f];
    const std::size_t n = mesh.face_starts[f + 1] - mesh.face_starts[f];
    // Polygon area vector (Newell) against the sum of its triangles' area vectors and areas:
    // equal sums of areas mean no triangle overlaps another or leaves the polygon's plane region.
    glm::dvec3 newell(0.0);
    for (std::size_t i = 0; i < n; ++i)
      newell += glm::cross(mesh.positions[face[i]], mesh.positions[face[(i + 1) % n]]);
    const double polygon_area = 0.5 * glm::length(newell);
    const glm::dvec3 normal = glm::normalize(newell);
    double sum = 0.0, fan_sum = 0.0;
    for (std::size_t k = 0; k + 2 < n; ++k, ++next) {
      const Triangle& t = triangles[next];
      const double area = 0.5 * glm::dot(glm::cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                                                    mesh.positions[t[2]] - mesh.positions[t[0]]),
                                         normal);
      EXPECT_GE(area, -1e-9 * polygon_area);
      sum += std::abs(area);
      fan_sum += std::abs(0.5 * glm::dot(glm::cross(mesh.positions[face[k + 1]] - mesh.positions[face[0]],
                                                    mesh.positions[face[k + 2]] - mesh.positions[face[0]]),
                                         normal));
    }
    EXPECT_NEAR(sum, polygon_area, 1e-9 * polygon_area) << "face " << f;
    if (fan_sum > polygon_area * (1 + 1e-9)) ++concave;
  }
  EXPECT_EQ(next, triangles.size());
  EXPECT_GT(concave, 0u);  // the file really has faces a fan would get wrong
}

}  // namespace
}  // namespace sightline
