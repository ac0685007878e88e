// The cliff suite: scenes made to hurt, each beside a compact sphere of as many triangles, every
// method timed per frame at 1920x1080 through the public Renderer (ids and depth, culling off, all
// threads). A method's frame on a cliff scene should stay within 10x of its frame on the sphere
// beside it; depth sort, quadratic by nature, is run only up to kDepthSortLimit triangles.
//
// Scenes:
// - needle_fan: 200,000 needles around one shared vertex, the unit disc seen from 3 units;
// - degenerate_flood: one quad and 1,000,000 zero-area triangles (repeated and collinear vertices);
// - stacked_coplanar: a 5,000-triangle grid drawn 4 times in exactly one plane, split both ways;
// - slivers: 100,000 triangles thousands of times longer than wide, in every direction;
// - near_giants: 2,000 triangles tens of thousands of units wide crossing the near plane.
//
// Run: build/bench/cliff_bench --benchmark_min_time=0.5 --benchmark_out=cliffs.json --benchmark_out_format=json
//      (or --benchmark_filter=zbuffer for one method)
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <random>

#include <sightline/error.hpp>
#include <sightline/renderer.hpp>

#include "bench/bench_scenes.hpp"
#include "mesh/scene_builder.hpp"

namespace sightline::bench {
namespace {

constexpr std::size_t kDepthSortLimit = 20'000;

BenchScene needle_fan(int needles) {
  std::vector<glm::dvec3> v{{0, 0, 0}};
  for (int k = 0; k <= needles; ++k) {
    const double a = 2.0 * std::numbers::pi * k / needles;
    v.push_back({std::cos(a), std::sin(a), 0});
  }
  std::vector<Triangle> t;
  for (int k = 0; k < needles; ++k) t.push_back({0, static_cast<std::uint32_t>(k + 1), static_cast<std::uint32_t>(k + 2)});
  BenchScene b{"needle_fan", {}, look_at({0, 0, 3}, {0, 0, 0}, 1920, 1080, 0.1, 10)};
  append_mesh(b.scene, v, t, "fan");
  return b;
}

BenchScene degenerate_flood(int degenerate) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<glm::dvec3> v{{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  std::vector<Triangle> t{{0, 1, 2}, {0, 2, 3}};
  for (int k = 0; k < degenerate; ++k) {
    const auto first = static_cast<std::uint32_t>(v.size());
    const glm::dvec3 p{unit(rng), unit(rng), 0.5 * unit(rng)}, d{unit(rng), unit(rng), unit(rng)};
    v.insert(v.end(), {p, p + 0.1 * d, p + 0.05 * d});                  // collinear: exactly zero area
    t.push_back(k % 2 ? Triangle{first, first + 1, first + 2} : Triangle{first, first, first + 1});  // or a repeated index
  }
  BenchScene b{"degenerate_flood", {}, look_at({0, 0, 3}, {0, 0, 0}, 1920, 1080, 0.1, 10)};
  append_mesh(b.scene, v, t, "flood");
  return b;
}

BenchScene stacked_coplanar(int side, int copies) {
  BenchScene b{"stacked_coplanar", {}, look_at({0.2, 0.3, 2.4}, {0, 0, 0}, 1920, 1080, 0.1, 10)};
  std::vector<glm::dvec3> v;
  for (int j = 0; j <= side; ++j)
    for (int i = 0; i <= side; ++i) v.push_back({-1.0 + 2.0 * i / side, -1.0 + 2.0 * j / side, 0});
  const auto at = [&](int i, int j) { return static_cast<std::uint32_t>(j * (side + 1) + i); };
  for (int c = 0; c < copies; ++c) {
    std::vector<Triangle> t;
    for (int j = 0; j < side; ++j)
      for (int i = 0; i < side; ++i) {
        if (c % 2 == 0) {
          t.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
          t.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        } else {  // the other diagonal
          t.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
          t.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
        }
      }
    append_mesh(b.scene, v, t, "copy " + std::to_string(c));
  }
  return b;
}

// `count` separate triangles, each from `corners(unit)` (unit: uniform in [-1, 1] from `seed`),
// seen by `camera`.
template <class Corners>
BenchScene soup(const std::string& name, int count, unsigned seed, const Camera& camera, Corners&& corners) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const auto unit = [&] { return uniform(rng); };
  std::vector<glm::dvec3> v;
  std::vector<Triangle> t;
  for (int k = 0; k < count; ++k) {
    const auto first = static_cast<std::uint32_t>(v.size());
    const std::array<glm::dvec3, 3> c = corners(unit);
    v.insert(v.end(), c.begin(), c.end());
    t.push_back({first, first + 1, first + 2});
  }
  BenchScene b{name, {}, camera};
  append_mesh(b.scene, v, t, name);
  return b;
}

BenchScene slivers(int count) {
  return soup("slivers", count, 9, look_at({0, 0, 3}, {0, 0, 0}, 1920, 1080, 0.1, 10), [](auto&& unit) {
    const glm::dvec3 c{unit(), unit(), 0.3 * unit()};
    const double a = std::numbers::pi * unit();
    const glm::dvec3 along{std::cos(a), std::sin(a), 0.2 * unit()}, across{-std::sin(a), std::cos(a), 0};
    return std::array<glm::dvec3, 3>{c - 0.8 * along, c + 0.8 * along, c + 2e-4 * across};
  });
}

// Reaching from far behind the eye to far ahead of it: every one is cut by the near plane.
BenchScene near_giants(int count) {
  return soup("near_giants", count, 13, look_at({0, 0, 3}, {0, 0, 0}, 1920, 1080, 0.1, 1e5), [](auto&& unit) {
    const glm::dvec3 c{unit(), unit(), -2.0 + unit()};
    const double y0 = unit(), y1 = unit(), x2 = unit(), y2 = 2e4 * unit();
    return std::array<glm::dvec3, 3>{c + glm::dvec3{-3e4, y0, 4e4}, c + glm::dvec3{3e4, y1, 4e4}, c + glm::dvec3{x2, y2, -4e4}};
  });
}

struct Entry {
  BenchScene view;
  std::unique_ptr<Renderer> renderer;
};

// The scene named (a cliff, or "<cliff>/compact": the sphere of as many triangles), built once.
Entry& entry(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Entry>> cache;
  std::unique_ptr<Entry>& slot = cache[name];
  if (!slot) {
    slot = std::make_unique<Entry>();
    const std::string cliff = name.substr(0, name.find('/'));
    BenchScene b = cliff == "needle_fan"         ? needle_fan(200'000)
                   : cliff == "degenerate_flood" ? degenerate_flood(1'000'000)
                   : cliff == "stacked_coplanar" ? stacked_coplanar(50, 4)
                   : cliff == "slivers"          ? slivers(100'000)
                                                 : near_giants(2'000);
    if (name.find("/compact") != std::string::npos) b = sphere_scene(b.scene.triangles.size());
    slot->view = std::move(b);
    slot->renderer = std::make_unique<Renderer>(slot->view.scene);
  }
  return *slot;
}

void frame(benchmark::State& state, const std::string& name, Method method) {
  Entry& e = entry(name);
  if (method == Method::DepthSort && e.view.scene.triangles.size() > kDepthSortLimit)
    return state.SkipWithError("depth sort is quadratic: run only up to 20,000 triangles");
  RenderOptions options;
  options.color = false;
  options.cull = CullMode::Off;
  RenderResult result;
  try {
    e.renderer->prepare(method);  // BVH, BSP tree and clusters before the clock
    e.renderer->render(e.view.camera, method, options, result);
  } catch (const Error& error) {  // a refusal is a result of the suite (the BSP build's fragment bound, say)
    return state.SkipWithError(error.what());
  }
  for (auto _ : state) {
    e.renderer->render(e.view.camera, method, options, result);
    benchmark::DoNotOptimize(result.frame.id.data());
  }
  std::uint64_t covered = 0;
  for (const std::uint32_t id : result.frame.id) covered += id != kNoHit;
  state.counters["triangles"] = double(e.view.scene.triangles.size());
  state.counters["covered_px"] = double(covered);
}

const int kRegistered = [] {
  for (const char* cliff : {"needle_fan", "degenerate_flood", "stacked_coplanar", "slivers", "near_giants"})
    for (const std::string variant : {"", "/compact"})
      for (const Method m : all_methods()) {
        const std::string name = std::string(cliff) + variant;
        benchmark::RegisterBenchmark((name + "/" + std::string(method_name(m))).c_str(), frame, name, m)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime()
            ->MinTime(0.2);
      }
  return 0;
}();

}  // namespace
}  // namespace sightline::bench

BENCHMARK_MAIN();
