// sightline info SCENE: the per-mesh report (counts, defects, topology) and the scene's cameras.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <future>
#include <memory>

#include "app/heap_warm_up.hpp"
#include "app/scene_input.hpp"
#include "app/commands.hpp"
#include "mesh/mesh_report.hpp"
#include <sightline/method.hpp>
#include <sightline/scene.hpp>

namespace sightline::app {
namespace {

void print_report(const Scene& scene) {
  fmt::print("scene {}: {} meshes, {} vertices, {} triangles\n", scene.source.string(), scene.meshes.size(),
             scene.vertices.size(), scene.triangles.size());
  fmt::print("bounds min ({:.6g}, {:.6g}, {:.6g}) max ({:.6g}, {:.6g}, {:.6g}), diagonal {:.6g}\n", scene.bounds.min.x,
             scene.bounds.min.y, scene.bounds.min.z, scene.bounds.max.x, scene.bounds.max.y, scene.bounds.max.z,
             scene.bounds.diagonal());
  for (const SceneMesh& m : scene.meshes) {
    const MeshReport& r = m.report;
    fmt::print("\nmesh '{}' ({}, {})\n", m.name, m.file.string(), r.format);
    fmt::print("  ids {}..{}: {} vertices, {} polygons (max degree {}), {} triangles\n", m.first_triangle,
               m.triangle_count ? m.first_triangle + m.triangle_count - 1 : m.first_triangle, r.vertices, r.polygons,
               r.max_polygon_degree, r.triangles);
    fmt::print("  {}, {}; signed volume {:.6g}\n", r.closed ? "closed" : "open",
               r.consistently_oriented ? "consistently oriented" : "NOT consistently oriented", r.signed_volume);
    fmt::print("  defects: {} degenerate triangles, {} duplicate triangles, {} boundary edges, {} non-manifold edges, "
               "{} inconsistent edges, {} unreferenced vertices\n",
               r.degenerate_triangles, r.duplicate_triangles, r.boundary_edges, r.nonmanifold_edges,
               r.inconsistent_edges, r.unreferenced_vertices);
    const bool solid = is_solid(r);
    if (solid) fmt::print("  self-intersections: {}\n", self_intersection_name(r.self_intersection));
    fmt::print("  back-face culling: {}\n",
               !solid ? "never automatic (not a closed, oriented solid)"
               : r.self_intersection == SelfIntersection::None
                   ? "automatic when the eye is outside the mesh"
                   : r.self_intersection == SelfIntersection::Found
                         ? "never automatic (the surface passes through itself, so back faces can be nearest)"
                         : "never automatic (too many overlapping triangles to prove the surface embedded)");
  }
  if (!scene.notes.empty()) {  // what the input had that Sightline ignored or skipped (glTF)
    fmt::print("\nnotes:\n");
    for (const std::string& note : scene.notes) fmt::print("  {}\n", note);
  }
  if (!scene.cameras.empty()) {
    fmt::print("\ncameras:");
    for (const NamedCamera& c : scene.cameras) fmt::print(" {}", c.name);
    fmt::print("\n");
  }
}

}  // namespace

void add_methods_command(CLI::App& root) {
  CLI::App* cmd = root.add_subcommand("methods", "List the renderers, one per line (raycast is the check's reference)");
  cmd->callback([] {
    for (const Method m : all_methods()) fmt::print("{}\n", method_name(m));
  });
}

void add_info_command(CLI::App& root, CommandContext& /*context*/) {
  add_methods_command(root);
  auto scene_path = std::make_shared<std::string>();
  CLI::App* cmd = root.add_subcommand("info", "Print the mesh report of a scene");
  cmd->add_option("scene", *scene_path, "Scene JSON or mesh file")->required();
  cmd->callback([scene_path] {
    std::future<void> warm = warm_heap_for_loading(*scene_path, 0);
    const Scene scene = load_input_scene(*scene_path);
    if (warm.valid()) warm.get();
    print_report(scene);
  });
}

}  // namespace sightline::app
