// Cohen-Sutherland against Liang-Barsky, nanoseconds per segment by case mix, and
// Sutherland-Hodgman polygon clipping.
#include <benchmark/benchmark.h>

#include <numbers>
#include <random>
#include <vector>

#include "raster/clip_line.hpp"
#include "raster/clip_polygon_2d.hpp"

namespace sightline::raster {
namespace {

const ClipRect kWindow{0.0, 0.0, 1023.0, 767.0};

// mix 0: both ends inside; 1: both outside and missing the window (mostly a shared outcode bit,
// some crossing the corner regions); 2: crossing (one end in, one out); 3: both outside, passing
// through the window; 4: an even mix of all four.
std::vector<std::pair<glm::dvec2, glm::dvec2>> segments(int mix, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> in_x(0.0, 1023.0), in_y(0.0, 767.0), out(-3000.0, 4000.0);
  const auto inside = [&] { return glm::dvec2{in_x(rng), in_y(rng)}; };
  const auto outside = [&] {
    for (;;) {
      const glm::dvec2 p{out(rng), out(rng)};
      if (clip_outcode(p, kWindow) != 0) return p;
    }
  };
  std::vector<std::pair<glm::dvec2, glm::dvec2>> result;
  while (result.size() < 4096) {
    const int kind = mix == 4 ? static_cast<int>(result.size() % 4) : mix;
    std::pair<glm::dvec2, glm::dvec2> s;
    if (kind == 0) s = {inside(), inside()};
    if (kind == 2) s = {inside(), outside()};
    if (kind == 1 || kind == 3) {
      s = {outside(), outside()};
      const bool hits = clip_line_liang_barsky(s.first, s.second, kWindow).has_value();
      if (hits != (kind == 3)) continue;
    }
    result.push_back(s);
  }
  return result;
}

const char* mix_name(int mix) {
  static const char* names[] = {"all inside", "all outside", "crossing", "outside through", "mixed"};
  return names[mix];
}

template <bool kCohenSutherland>
void BM_ClipLine(benchmark::State& state) {
  const int mix = static_cast<int>(state.range(0));
  const auto input = segments(mix, 7);
  for (auto _ : state) {
    std::size_t kept = 0;
    for (const auto& [a, b] : input)
      kept += (kCohenSutherland ? clip_line_cohen_sutherland(a, b, kWindow) : clip_line_liang_barsky(a, b, kWindow))
                  .has_value();
    benchmark::DoNotOptimize(kept);
  }
  const auto total = static_cast<double>(input.size()) * static_cast<double>(state.iterations());
  state.counters["time_per_segment"] =
      benchmark::Counter(total, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel(mix_name(mix));
}
BENCHMARK_TEMPLATE(BM_ClipLine, true)->DenseRange(0, 4);
BENCHMARK_TEMPLATE(BM_ClipLine, false)->DenseRange(0, 4);

// Sutherland-Hodgman: 1024 random star polygons of `n` vertices against the window.
void BM_ClipPolygonToRect(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::vector<glm::dvec2>> polygons;
  for (int i = 0; i < 1024; ++i) {
    std::vector<glm::dvec2> p;
    const double cx = -200 + 1400 * unit(rng), cy = -200 + 1200 * unit(rng), r = 50 + 400 * unit(rng);
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * std::numbers::pi * k / n, radius = r * (k % 2 ? 0.5 : 1.0);
      p.push_back({cx + radius * std::cos(a), cy + radius * std::sin(a)});
    }
    polygons.push_back(p);
  }
  for (auto _ : state)
    for (const auto& p : polygons) benchmark::DoNotOptimize(clip_polygon_to_rect(p, kWindow).size());
  const auto total = static_cast<double>(polygons.size()) * static_cast<double>(state.iterations());
  state.counters["time_per_polygon"] =
      benchmark::Counter(total, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ClipPolygonToRect)->Arg(4)->Arg(16)->Arg(64);

}  // namespace
}  // namespace sightline::raster
