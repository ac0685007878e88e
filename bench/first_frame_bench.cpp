// A library user's first frame against its steady frames, in a fresh process: load the mesh, make
// a Renderer, prepare the z-buffer (with or without a typical view), time the first render() that
// returns a new result, then `repeat` more into one kept result. A first frame happens once per
// process, so this is a plain program run several times, not a Google Benchmark loop:
//   for i in 1 2 3 4 5; do build/bench/first_frame_bench MESH [--hint|--hint-other] [--width W --height H]; done
// --hint-other prepares with the view from the opposite side of the scene (same image size).
// Prints one JSON line: first_ms, steady_ms (median), ratio.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <sightline/renderer.hpp>
#include <sightline/scene.hpp>

namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sightline;
  if (argc < 2) {
    std::fprintf(stderr, "usage: first_frame_bench MESH [--hint] [--width W] [--height H] [--repeat N]\n");
    return 2;
  }
  bool hint = false, other = false;
  int width = 1920, height = 1080, repeat = 21;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--hint") hint = true;
    else if (a == "--hint-other") hint = other = true;
    else if (a == "--width" && i + 1 < argc) width = std::stoi(argv[++i]);
    else if (a == "--height" && i + 1 < argc) height = std::stoi(argv[++i]);
    else if (a == "--repeat" && i + 1 < argc) repeat = std::stoi(argv[++i]);
    else {
      std::fprintf(stderr, "first_frame_bench: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  try {
    const Renderer renderer(load_scene(argv[1]));
    const Camera camera = frame_scene(renderer.scene(), width, height);
    RenderOptions options;
    options.color = false;
    Camera typical = camera;
    if (other) {
      const glm::dvec3 centre = 0.5 * (renderer.scene().bounds.min + renderer.scene().bounds.max);
      typical.eye = centre - (camera.eye - centre);
      typical.target = centre;
    }
    if (hint) renderer.prepare(Method::ZBuffer, typical, options);
    else renderer.prepare(Method::ZBuffer);

    auto start = std::chrono::steady_clock::now();
    RenderResult result = renderer.render(camera, Method::ZBuffer, options);
    const double first_ms = ms_since(start);
    std::vector<double> steady;
    for (int i = 0; i < repeat; ++i) {
      start = std::chrono::steady_clock::now();
      renderer.render(camera, Method::ZBuffer, options, result);
      steady.push_back(ms_since(start));
    }
    std::nth_element(steady.begin(), steady.begin() + steady.size() / 2, steady.end());
    const double steady_ms = steady[steady.size() / 2];
    std::printf("{\"mesh\": \"%s\", \"hint\": \"%s\", \"first_ms\": %.2f, \"steady_ms\": %.2f, \"ratio\": %.2f}\n", argv[1],
                other ? "other" : hint ? "same" : "none", first_ms, steady_ms, first_ms / steady_ms);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "first_frame_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
