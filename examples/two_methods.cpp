// A scene from arrays, its BSP tree, one view by two methods, and the per-pixel check of both
// against the ray caster. Exits 1 if either method has an error pixel.
#include <cstdio>
#include <sightline/sightline.hpp>

int main() {
  using namespace sightline;
  // Two squares facing the camera, the second in front of the first and half over it.
  const std::vector<glm::dvec3> square{{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  const std::vector<Triangle> two_triangles{{0, 1, 2}, {0, 2, 3}};
  MeshArrays back{"back", square, two_triangles};
  MeshArrays front = back;
  front.name = "front";
  front.transform = glm::dmat4(glm::dvec4(0.5, 0, 0, 0), glm::dvec4(0, 0.5, 0, 0), glm::dvec4(0, 0, 1, 0), glm::dvec4(0.5, 0.5, 1, 1));
  front.color = {0.9f, 0.3f, 0.2f};
  const std::vector<MeshArrays> meshes{back, front};

  Renderer renderer(scene_from_meshes(meshes, "two squares"));
  renderer.set_bsp(BspTree::build(renderer.scene()));
  const Camera camera{{0.3, 0.2, 5.0}, {0, 0, 0}, {0, 1, 0}, 40.0, 320, 240, 0.1, 20.0};

  const Checker checker(renderer);
  const Method methods[] = {Method::ZBuffer, Method::Bsp};
  const ViewCheck view = checker.check_view("example", camera, methods);
  for (const MethodCheck& m : view.methods)
    std::printf("%-8s %6.2f ms  %llu covered  %llu edge  %llu error pixels\n", std::string(method_name(m.method)).c_str(),
                m.frame_ms, static_cast<unsigned long long>(m.comparison.stats.covered_reference),
                static_cast<unsigned long long>(m.comparison.stats.all().edge),
                static_cast<unsigned long long>(m.comparison.stats.all().error));
  return view.error_pixels() == 0 ? 0 : 1;
}
