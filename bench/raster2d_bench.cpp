// The 2D raster algorithms: throughput (pixels per second) for lines, circles, polygon spans and
// flood fills, with the error counters beside it (DDA pixels that differ from the exact line).
//   build/bench/raster2d_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <type_traits>
#include <random>
#include <vector>

#include "raster/canvas.hpp"
#include "raster/circle_midpoint.hpp"
#include "raster/line_dda.hpp"
#include "raster/line_midpoint.hpp"
#include "raster/polygon_fill.hpp"
#include "raster/span_fill.hpp"

namespace sightline::raster {
namespace {

constexpr Rgba8 kBlack{0, 0, 0, 255}, kWhite{255, 255, 255, 255}, kRed{255, 0, 0, 255};

struct Segment {
  int x0, y0, x1, y1;
};

// Random lines with both ends on a side x side canvas.
std::vector<Segment> random_lines(int side, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> c(0, side - 1);
  std::vector<Segment> lines(static_cast<std::size_t>(count));
  for (Segment& s : lines) s = {c(rng), c(rng), c(rng), c(rng)};
  return lines;
}

void set_pixel_rate(benchmark::State& state, std::uint64_t pixels_per_iteration) {
  const auto total = static_cast<double>(pixels_per_iteration) * static_cast<double>(state.iterations());
  state.counters["px_per_s"] = benchmark::Counter(total, benchmark::Counter::kIsRate);
  state.counters["time_per_px"] = benchmark::Counter(total, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Lines ---------------------------------------------------------------------------------------

// Random lines on a side x side canvas: 256 fits in L2, 4096 (64 MiB) is far past the L3, where
// every pixel of a steep line is a new cache line and page.
void BM_LineMidpointCanvas(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  Canvas canvas = make_canvas(side, side, kBlack);
  const auto lines = random_lines(side, 4096, 1);
  std::uint64_t pixels = 0;
  for (auto _ : state) {
    pixels = 0;
    for (const Segment& s : lines) pixels += draw_line_midpoint(canvas, s.x0, s.y0, s.x1, s.y1, kWhite);
    benchmark::DoNotOptimize(canvas.pixels.data());
  }
  set_pixel_rate(state, pixels);
}
BENCHMARK(BM_LineMidpointCanvas)->Arg(256)->Arg(1024)->Arg(4096);

template <class Real>
void BM_LineDdaCanvas(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  Canvas canvas = make_canvas(side, side, kBlack);
  const auto lines = random_lines(side, 4096, 1);
  const DdaPrecision precision = std::is_same_v<Real, float> ? DdaPrecision::Float32 : DdaPrecision::Float64;
  std::uint64_t pixels = 0;
  for (auto _ : state) {
    pixels = 0;
    for (const Segment& s : lines) pixels += draw_line_dda(canvas, s.x0, s.y0, s.x1, s.y1, kWhite, precision);
    benchmark::DoNotOptimize(canvas.pixels.data());
  }
  set_pixel_rate(state, pixels);
}
BENCHMARK_TEMPLATE(BM_LineDdaCanvas, float)->Arg(256)->Arg(1024);
BENCHMARK_TEMPLATE(BM_LineDdaCanvas, double)->Arg(256)->Arg(1024);

// Long lines of a given length in random directions, walked without a canvas (the stepping cost
// alone), with the number of pixels where the DDA differs from the exact midpoint line. Lines
// start within 1000 pixels of the origin, or (far) within 10^6, where float32 has 1/16 pixel left.
std::vector<Segment> long_lines(int length, int count, bool far, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
  std::uniform_int_distribution<int> start(far ? -1000000 : -1000, far ? 1000000 : 1000);
  std::vector<Segment> lines;
  for (int i = 0; i < count; ++i) {
    const double a = angle(rng);
    const int x0 = start(rng), y0 = start(rng);
    lines.push_back({x0, y0, x0 + static_cast<int>(std::lround(length * std::cos(a))),
                     y0 + static_cast<int>(std::lround(length * std::sin(a)))});
  }
  return lines;
}

template <class Real>
std::uint64_t dda_mismatches(const Segment& s) {
  std::vector<std::pair<int, int>> exact, dda;
  for_each_midpoint_line_pixel(s.x0, s.y0, s.x1, s.y1, [&](int x, int y) { exact.emplace_back(x, y); });
  for_each_dda_line_pixel<Real>(s.x0, s.y0, s.x1, s.y1, [&](int x, int y) { dda.emplace_back(x, y); });
  std::uint64_t wrong = 0;
  for (std::size_t k = 0; k < exact.size(); ++k) wrong += exact[k] != dda[k];
  return wrong;
}

// kind 0: midpoint, 1: DDA float32, 2: DDA float64.
void BM_LongLine(benchmark::State& state) {
  const int kind = static_cast<int>(state.range(0));
  const bool far = state.range(2) != 0;
  const auto lines = long_lines(static_cast<int>(state.range(1)), 64, far, 2);
  std::uint64_t pixels = 0, wrong = 0;
  for (const Segment& s : lines) {
    for_each_midpoint_line_pixel(s.x0, s.y0, s.x1, s.y1, [&](int, int) { ++pixels; });
    wrong += kind == 1 ? dda_mismatches<float>(s) : kind == 2 ? dda_mismatches<double>(s) : 0;
  }
  for (auto _ : state) {
    std::int64_t sum = 0;
    for (const Segment& s : lines) {
      const auto plot = [&](int x, int y) { sum += x ^ y; };
      if (kind == 0) for_each_midpoint_line_pixel(s.x0, s.y0, s.x1, s.y1, plot);
      if (kind == 1) for_each_dda_line_pixel<float>(s.x0, s.y0, s.x1, s.y1, plot);
      if (kind == 2) for_each_dda_line_pixel<double>(s.x0, s.y0, s.x1, s.y1, plot);
    }
    benchmark::DoNotOptimize(sum);
  }
  set_pixel_rate(state, pixels);
  state.counters["mismatch_px"] = static_cast<double>(wrong);
  state.counters["mismatch_frac"] = static_cast<double>(wrong) / static_cast<double>(pixels);
  state.SetLabel(std::string(kind == 0 ? "midpoint" : kind == 1 ? "dda float32" : "dda float64") +
                 (far ? ", far from the origin" : ""));
}
BENCHMARK(BM_LongLine)->ArgsProduct({{0, 1, 2}, {1000, 10000, 100000}, {0}})->ArgsProduct({{0, 1, 2}, {1000}, {1}});

// Circles -------------------------------------------------------------------------------------

void BM_Circle(benchmark::State& state) {
  const bool filled = state.range(0) != 0;
  const int side = static_cast<int>(state.range(1));
  Canvas canvas = make_canvas(side, side, kBlack);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> centre(0, side - 1), radius(1, side / 3);
  std::vector<std::array<int, 3>> circles(1024);
  for (auto& c : circles) c = {centre(rng), centre(rng), radius(rng)};
  std::uint64_t pixels = 0;
  for (auto _ : state) {
    pixels = 0;
    for (const auto& [x, y, r] : circles)
      pixels += filled ? fill_circle(canvas, x, y, r, kWhite) : draw_circle(canvas, x, y, r, kWhite);
    benchmark::DoNotOptimize(canvas.pixels.data());
  }
  set_pixel_rate(state, pixels);
  state.SetLabel(filled ? "filled" : "outline");
}
BENCHMARK(BM_Circle)->ArgsProduct({{0, 1}, {256, 1024}});

// Spans ---------------------------------------------------------------------------------------

// The bandwidth ceiling for span fills: std::fill over the whole canvas.
void BM_FillCanvasBaseline(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  Canvas canvas = make_canvas(side, side, kBlack);
  for (auto _ : state) {
    std::fill(canvas.pixels.begin(), canvas.pixels.end(), kWhite);
    benchmark::DoNotOptimize(canvas.pixels.data());
  }
  set_pixel_rate(state, canvas.pixels.size());
}
BENCHMARK(BM_FillCanvasBaseline)->Arg(1024)->Arg(4096);

// A convex 64-gon covering most of the canvas (long spans), or 256 random star polygons (short
// spans, many edges, both rules).
void BM_PolygonFill(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  const bool stars = state.range(1) != 0;
  Canvas canvas = make_canvas(side, side, kBlack);
  std::vector<std::vector<glm::dvec2>> polygons;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  if (!stars) {
    std::vector<glm::dvec2> p;
    for (int k = 0; k < 64; ++k) {
      const double a = 2.0 * std::numbers::pi * k / 64;
      p.push_back({side * (0.5 + 0.49 * std::cos(a)), side * (0.5 + 0.49 * std::sin(a))});
    }
    polygons.push_back(p);
  } else {
    for (int i = 0; i < 256; ++i) {
      std::vector<glm::dvec2> p;
      const double cx = side * unit(rng), cy = side * unit(rng), r = side * 0.1 * (0.2 + unit(rng));
      for (int k = 0; k < 11; ++k) {
        const double a = 2.0 * std::numbers::pi * 4 * k / 11;  // a self-intersecting 11-point star
        p.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
      }
      polygons.push_back(p);
    }
  }
  std::uint64_t pixels = 0;
  for (auto _ : state) {
    pixels = 0;
    for (std::size_t i = 0; i < polygons.size(); ++i)
      pixels += fill_polygon(canvas, polygons[i], i % 2 ? FillRule::NonZero : FillRule::EvenOdd, kWhite).pixels;
    benchmark::DoNotOptimize(canvas.pixels.data());
  }
  set_pixel_rate(state, pixels);
  state.SetLabel(stars ? "256 stars" : "one 64-gon");
}
BENCHMARK(BM_PolygonFill)->ArgsProduct({{1024, 4096}, {0, 1}});

// Flood fill ----------------------------------------------------------------------------------

Canvas serpentine(int side) {
  Canvas canvas = make_canvas(side, side, kWhite);
  for (int y = 0; y < side; y += 2)
    for (int x = 0; x < side; ++x) canvas.at(x, y) = kBlack;
  for (int y = 1; y < side; y += 2) canvas.at((y / 2) % 2 ? 0 : side - 1, y) = kBlack;
  return canvas;
}

Canvas binary_tree_maze(int side) {
  std::mt19937 rng(5);
  Canvas canvas = make_canvas(side, side, kWhite);
  for (int cy = 1; cy < side - 1; cy += 2)
    for (int cx = 1; cx < side - 1; cx += 2) {
      canvas.at(cx, cy) = kBlack;
      const bool north = cy > 1, east = cx + 2 < side - 1;
      if (north && (!east || (rng() & 1)))
        canvas.at(cx, cy - 1) = kBlack;
      else if (east)
        canvas.at(cx + 1, cy) = kBlack;
    }
  return canvas;
}

// scene 0: empty canvas, 1: serpentine corridor, 2: binary-tree maze. Each iteration refills
// the region with the other colour, so no reset is needed.
void BM_FloodFill(benchmark::State& state) {
  const int side = 4096;
  const int scene = static_cast<int>(state.range(0));
  const Connectivity c = state.range(1) == 8 ? Connectivity::Eight : Connectivity::Four;
  Canvas canvas = scene == 0 ? make_canvas(side, side, kBlack) : scene == 1 ? serpentine(side) : binary_tree_maze(side);
  const int seed = scene == 2 ? 1 : 0;
  bool red = true;
  FillStats stats;
  for (auto _ : state) {
    stats = flood_fill(canvas, seed, seed, red ? kRed : kBlack, c);
    red = !red;
  }
  set_pixel_rate(state, stats.pixels);
  state.counters["spans"] = static_cast<double>(stats.spans);
  state.counters["max_stack"] = static_cast<double>(stats.max_stack);
  state.SetLabel(scene == 0 ? "empty 4096^2" : scene == 1 ? "serpentine 4096^2" : "maze 4096^2");
}
BENCHMARK(BM_FloodFill)->ArgsProduct({{0, 1, 2}, {4, 8}})->Unit(benchmark::kMillisecond);

void BM_BoundaryFill(benchmark::State& state) {
  const int side = 4096;
  Canvas canvas = state.range(0) == 0 ? make_canvas(side, side, kBlack) : binary_tree_maze(side);
  const int seed = state.range(0) == 0 ? 0 : 1;
  FillStats stats;
  for (auto _ : state) stats = boundary_fill(canvas, seed, seed, kRed, kWhite, Connectivity::Four);
  set_pixel_rate(state, stats.pixels);
  state.SetLabel(state.range(0) == 0 ? "empty 4096^2" : "maze 4096^2");
}
BENCHMARK(BM_BoundaryFill)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sightline::raster

BENCHMARK_MAIN();
