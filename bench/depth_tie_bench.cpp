// What the z-buffer's exact depth ties cost: every frame twice, with the exact decision and with
// float32's > alone (ExperimentalRenderOptions::exact_depth_ties, a benchmark-only switch that
// changes frames where two surfaces are that close), at 1920x1080, ids and depth, all threads.
//
// Scenes: the shared levels from their spawn point (inside views, back faces culled as the engine
// does by default), and scenes built to be full of coplanar overlaps, culling off:
// - doubled_square: one square drawn twice, split along both diagonals, filling most of the view;
// - coplanar_decals: a tilted wall (a 40 x 40 grid) with 4,000 decal quads lying exactly in its
//   plane (dyadic coordinates on z = x/2 + y/4, so exactly coplanar), overlapping one another and
//   split along either diagonal, and every tenth wall cell duplicated.
//
// Counters: tie_px (depth tests within float32's tie bound, decided exactly), multiprecision (of
// them, ray tests that needed multiprecision), changed_px (pixels whose id differs from the exact
// frame: with the switch off, what exactness buys).
//
// Run: build/bench/depth_tie_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//      (SIGHTLINE_RASTER_ISA=avx2 or scalar for the other kernels, as for the command)
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <random>
#include <variant>

#include <sightline/error.hpp>
#include <sightline/renderer.hpp>

#include "bench/bench_registry.hpp"
#include "app/render_flags.hpp"
#include "bench/bench_scenes.hpp"

namespace sightline::bench {
namespace {

BenchScene doubled_square() {
  BenchScene b{"doubled_square", {}, look_at({0.1, 0.2, 2.2}, {0, 0, 0}, 1920, 1080, 0.1, 10)};
  const std::vector<glm::dvec3> v{{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  testing::append_mesh(b.scene, v, {{0, 1, 2}, {0, 2, 3}}, "square");
  testing::append_mesh(b.scene, v, {{0, 1, 3}, {1, 2, 3}}, "square, other diagonal");
  return b;
}

// A point of the plane z = x/2 + y/4 from dyadic x and y: exact in double, so every such point is
// exactly in one plane.
glm::dvec3 on_wall(double x, double y) { return {x, y, x / 2 + y / 4}; }

BenchScene coplanar_decals() {
  BenchScene b{"coplanar_decals", {}, look_at({0.3, -0.2, 3.0}, {0, 0, 0}, 1920, 1080, 0.1, 10)};
  constexpr int kSide = 40;
  constexpr double kCell = 2.0 / kSide;  // 1/20 is not dyadic: cells on a 1/64 lattice instead
  std::vector<glm::dvec3> v;
  std::vector<Triangle> t;
  const auto lattice = [](double u) { return std::round(u * 64.0) / 64.0; };
  for (int j = 0; j <= kSide; ++j)
    for (int i = 0; i <= kSide; ++i) v.push_back(on_wall(lattice(-1.0 + i * kCell), lattice(-1.0 + j * kCell)));
  const auto at = [](int i, int j) { return static_cast<std::uint32_t>(j * (kSide + 1) + i); };
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i) {
      t.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      t.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      if ((i + j * kSide) % 10 == 0) t.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});  // a duplicated face
    }
  testing::append_mesh(b.scene, v, t, "wall");
  std::mt19937 rng(17);
  std::uniform_int_distribution<int> corner(-60, 50), size(2, 10);
  v.clear();
  t.clear();
  for (int k = 0; k < 4000; ++k) {
    const double x = corner(rng) / 64.0, y = corner(rng) / 64.0, w = size(rng) / 64.0, h = size(rng) / 64.0;
    const auto first = static_cast<std::uint32_t>(v.size());
    v.insert(v.end(), {on_wall(x, y), on_wall(x + w, y), on_wall(x + w, y + h), on_wall(x, y + h)});
    if (k % 2)
      t.insert(t.end(), {{first, first + 1, first + 2}, {first, first + 2, first + 3}});
    else
      t.insert(t.end(), {{first, first + 1, first + 3}, {first + 1, first + 2, first + 3}});
  }
  testing::append_mesh(b.scene, v, t, "decals");
  return b;
}

struct Entry {
  BenchScene view;
  std::unique_ptr<Renderer> renderer;
  CullMode cull = CullMode::Auto;
  std::vector<std::uint32_t> exact_ids;  // the frame with exact ties, for changed_px
};

Entry* entry(benchmark::State& state, const std::string& name) {
  static std::map<std::string, std::unique_ptr<Entry>> cache;
  std::unique_ptr<Entry>& slot = cache[name];
  if (!slot) {
    auto e = std::make_unique<Entry>();
    if (name == "doubled_square" || name == "coplanar_decals") {
      e->view = name == "doubled_square" ? doubled_square() : coplanar_decals();
      e->cull = CullMode::Off;
    } else {
      const BenchScene* shared = scene_or_skip(state, name);
      if (!shared) return nullptr;
      e->view = *shared;
    }
    e->renderer = std::make_unique<Renderer>(e->view.scene);
    RenderOptions options;
    options.color = false;
    options.cull = e->cull;
    e->exact_ids = e->renderer->render(e->view.camera, Method::ZBuffer, options).frame.id;
    slot = std::move(e);
  }
  return slot.get();
}

void frame(benchmark::State& state, const std::string& name, bool exact) {
  Entry* e = entry(state, name);
  if (!e) return;
  RenderOptions options;
  options.color = false;
  options.cull = e->cull;
  options.experimental.exact_depth_ties = exact;
  try {
    app::apply_environment(options);  // SIGHTLINE_RASTER_ISA, as the command reads it
  } catch (const Error& error) {
    return state.SkipWithError(error.what());
  }
  RenderResult result;
  e->renderer->render(e->view.camera, Method::ZBuffer, options, result);  // buffers and clusters before the clock
  for (auto _ : state) {
    e->renderer->render(e->view.camera, Method::ZBuffer, options, result);
    benchmark::DoNotOptimize(result.frame.id.data());
  }
  std::uint64_t changed = 0;
  for (std::size_t p = 0; p < result.frame.id.size(); ++p) changed += result.frame.id[p] != e->exact_ids[p];
  const auto& z = std::get<ZBufferStats>(result.stats.detail);
  state.counters["tie_px"] = double(z.exact_depth_ties);
  state.counters["multiprecision"] = double(z.exact_tie_multiprecision);
  state.counters["changed_px"] = double(changed);
}

const int kRegistered = [] {
  for (const char* name : {"q3_20kdm2", "oa_sago2", "oa_ctf_inyard", "oa_dm1", "doubled_square", "coplanar_decals"})
    for (const bool exact : {true, false})
      benchmark::RegisterBenchmark((std::string(name) + (exact ? "/exact_ties" : "/float_ties")).c_str(), frame,
                                   std::string(name), exact)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
  return 0;
}();

}  // namespace
}  // namespace sightline::bench

BENCHMARK_MAIN();
