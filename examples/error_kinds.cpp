// Errors handled by kind, not by message: a BSP file made for another scene (rebuild it), a frame
// beyond the memory budget (render smaller), and an impossible camera (fix the input). Prints one
// line per case and exits 1 unless each error arrives with the kind the program branches on.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sightline/sightline.hpp>

namespace {

using namespace sightline;

Scene square_scene(const char* name, double z) {
  const std::vector<glm::dvec3> square{{-1, -1, z}, {1, -1, z}, {1, 1, z}, {-1, 1, z}};
  const std::vector<Triangle> triangles{{0, 1, 2}, {0, 2, 3}};
  const MeshArrays mesh{.name = name, .vertices = square, .triangles = triangles};
  return scene_from_meshes(std::span(&mesh, 1), name);
}

// Runs `f`; returns the kind of the sightline::Error it throws (std::nullopt when none).
template <class F>
std::optional<ErrorKind> kind_thrown(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    std::printf("  caught %s: %s\n", std::string(error_kind_name(e.kind())).c_str(), e.what());
    return e.kind();
  }
  return std::nullopt;
}

}  // namespace

int main() {
  const Camera camera{.eye = {0.0, 0.0, 5.0}, .width = 320, .height = 240, .near = 0.1, .far = 20.0};
  int failures = 0;
  auto expect = [&](const char* what, std::optional<ErrorKind> got, ErrorKind want) {
    const bool ok = got == want;
    std::printf("%-12s %s\n", what, ok ? "handled by kind" : "WRONG KIND");
    failures += ok ? 0 : 1;
  };

  // A tree saved for one scene, loaded for another: FileStale, so the program rebuilds it.
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "sightline_error_kinds_example.bsp";
  BspTree::build(square_scene("near square", 0.0)).save(file);
  const Scene other = square_scene("far square", -1.0);
  const auto stale = kind_thrown([&] { BspTree::load(file, other); });
  expect("stale BSP", stale, ErrorKind::FileStale);
  if (stale == ErrorKind::FileStale) BspTree::build(other).save(file);  // what a program does about it
  std::filesystem::remove(file);

  // A frame beyond the memory budget: BudgetExceeded, so the program would render a smaller one.
  const Renderer renderer(other);
  Camera huge = camera;
  huge.width = huge.height = 16384;
  const auto budget = kind_thrown([&] { renderer.render(huge, Method::ZBuffer, {.memory_budget_bytes = 64u << 20}); });
  expect("budget", budget, ErrorKind::BudgetExceeded);

  // An impossible camera (a NaN eye): InvalidArgument, the input is wrong.
  Camera broken = camera;
  broken.eye.x = std::numeric_limits<double>::quiet_NaN();
  expect("bad camera", kind_thrown([&] { renderer.render(broken, Method::ZBuffer); }), ErrorKind::InvalidArgument);

  std::printf("sightline %s: %d wrong kinds\n", version(), failures);
  return failures == 0 ? 0 : 1;
}
