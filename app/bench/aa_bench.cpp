#include "app/bench/aa_bench.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <map>
#include <sstream>

#include <sightline/renderer.hpp>

#include "app/antialias.hpp"
#include "app/bench/measure.hpp"
#include "app/bench/plot.hpp"
#include "app/bsp_cache.hpp"
#include "app/output_file.hpp"
#include "app/scene_input.hpp"
#include "bsp/bsp_file.hpp"
#include "bsp/exact_coverage.hpp"
#include "core/sample_pattern.hpp"
#include <sightline/scene.hpp>

namespace sightline::bench {
namespace {

bool is_square(int n) {
  const int r = static_cast<int>(std::lround(std::sqrt(static_cast<double>(n))));
  return r * r == n;
}

// Errors per colour channel in linear RGB: over all pixels, the largest, and over edge pixels.
void measure(const LinearImage& image, const bsp::CoverageImage& exact, AaPoint& p) {
  double sum = 0.0, edge_sum = 0.0;
  std::size_t edge = 0;
  for (std::size_t i = 0; i < exact.color.size(); ++i) {
    double pixel = 0.0;
    for (int c = 0; c < 3; ++c) {
      const double e = image.color[i][c] - exact.color[i][c];
      pixel += e * e;
      p.max_error = std::max(p.max_error, std::abs(e));
    }
    sum += pixel;
    if (exact.edge[i]) edge_sum += pixel, ++edge;
  }
  p.rmse = std::sqrt(sum / (3.0 * static_cast<double>(exact.color.size())));
  p.rmse_edge = edge ? std::sqrt(edge_sum / (3.0 * static_cast<double>(edge))) : 0.0;
}

}  // namespace

AaBenchResult run_aa_bench(const AaBenchOptions& options) {
  Renderer renderer(app::load_input_scene(options.scene));
  const Scene& scene = renderer.scene();
  const app::ChosenCamera chosen = app::choose_camera(scene, options.camera, "", options.width, options.height);
  const Camera& camera = chosen.camera;
  app::BspCache cache(options.bsp_file);
  renderer.set_bsp(cache.tree_for(scene));
  AaBenchResult result{{}, camera.width, camera.height, 0, scene.triangles.size(), chosen.name, {}};

  // The ground truth, timed like the others (its edge mask is the exact coverage's own).
  // The exact coverage is the layer's own function (for its edge mask), so it takes the layer's
  // tree: the public handle's bytes read back, once and untimed.
  const std::vector<std::uint8_t> bytes = renderer.bsp().to_bytes();
  std::istringstream in(std::string(bytes.begin(), bytes.end()), std::ios::binary);
  const bsp::Tree tree = bsp::read_bsp(in, bytes.size(), "BSP bytes", &scene);
  bsp::CoverageImage exact;
  std::vector<double> runs;
  for (int r = 0; r < options.repeat; ++r) {
    runs.push_back(time_ms([&] { exact = bsp::render_exact_coverage(scene, tree, camera, {options.filter, CullMode::Auto}); }));
  }
  result.edge_pixels = static_cast<std::size_t>(std::count(exact.edge.begin(), exact.edge.end(), 1));
  result.points.push_back({"exact", 0, "bsp", median(runs), 0.0, 0.0, 0.0});

  for (const std::string& pattern : options.patterns)
    for (const int n : options.samples) {
      if ((pattern == "grid" || pattern == "jitter") && !is_square(n)) {
        result.skipped.push_back(fmt::format("{}:{}", pattern, n));
        continue;
      }
      AntiAliasing aa = app::parse_aa_method(fmt::format("{}:{}", pattern, n));
      aa.sampling.seed = options.seed;
      aa.filter = options.filter;
      AaPoint p{pattern, n, pattern_is_shared(aa.sampling.pattern) ? "zbuffer" : "raycast", 0.0, 0.0, 0.0, 0.0};
      LinearImage image;
      runs.clear();
      for (int r = 0; r < options.repeat; ++r) {
        runs.push_back(time_ms([&] { image = renderer.antialias(camera, aa).image; }));
      }
      p.frame_ms = median(runs);
      measure(image, exact, p);
      result.points.push_back(p);
    }
  return result;
}

std::string write_aa_report(const AaBenchResult& result, const AaBenchOptions& options, const std::filesystem::path& dir) {
  std::string csv = "pattern,samples,visibility,frame_ms,rmse,max_error,rmse_edge\n";
  for (const AaPoint& p : result.points)
    csv += fmt::format("{},{},{},{:.4f},{:.6e},{:.6e},{:.6e}\n", p.pattern, p.samples, p.visibility, p.frame_ms, p.rmse,
                       p.max_error, p.rmse_edge);
  app::write_text_file(dir / "aa.csv", csv);

  std::string md = fmt::format(
      "## Anti-aliasing: time against error ({}, {} triangles, camera {}, {}x{}, filter {} radius {}, {} edge pixels; "
      "median of {} frames; error in linear RGB against exact area sampling)\n\n"
      "| pattern | samples | visibility | frame ms | RMSE | max | RMSE edge px |\n|---|---:|---|---:|---:|---:|---:|\n",
      options.scene, result.triangles, result.camera, result.width, result.height, filter_name(options.filter.kind),
      options.filter.radius, result.edge_pixels, options.repeat);
  for (const AaPoint& p : result.points)
    md += fmt::format("| {} | {} | {} | {:.2f} | {:.3e} | {:.3e} | {:.3e} |\n", p.pattern, p.samples, p.visibility, p.frame_ms,
                      p.rmse, p.max_error, p.rmse_edge);

  if (!result.skipped.empty())
    md += fmt::format("\nNot run (grid and jitter need a square sample count): {}.\n", fmt::join(result.skipped, ", "));

  // Slopes over N >= 4 (one sample per pixel is before any asymptotic regime).
  std::map<std::string, PlotSeries> by_samples, by_samples_edge, by_time;
  for (const AaPoint& p : result.points) {
    if (p.pattern == "exact" || p.samples < 4) continue;
    for (auto* m : {&by_samples, &by_samples_edge, &by_time}) (*m)[p.pattern].title = p.pattern;
    by_samples[p.pattern].x.push_back(p.samples), by_samples[p.pattern].y.push_back(p.rmse);
    by_samples_edge[p.pattern].x.push_back(p.samples), by_samples_edge[p.pattern].y.push_back(p.rmse_edge);
    by_time[p.pattern].x.push_back(p.frame_ms), by_time[p.pattern].y.push_back(p.rmse);
  }
  const std::map<std::string, std::string> theory{{"random", "-0.50 (N^-1/2)"}, {"jitter", "-0.75 on edges (N^-3/4)"},
                                                  {"grid", "-0.50 on edges (error ~ 1/n)"}, {"halton", "-0.5 .. -1 (low discrepancy)"}};
  md += "\n| pattern | slope RMSE vs N | slope edge RMSE vs N | slope RMSE vs time | theory (edge pixels) | reached |\n"
        "|---|---:|---:|---:|---|---|\n";
  for (const auto& [name, s] : by_samples) {
    const double slope = log_log_slope(s.x, s.y), edge = log_log_slope(by_samples_edge[name].x, by_samples_edge[name].y);
    const double time = log_log_slope(by_time[name].x, by_time[name].y);
    std::string reached = "-";
    if (name == "random") reached = std::abs(edge + 0.5) <= 0.1 ? "yes" : "no";
    if (name == "jitter") reached = std::abs(edge + 0.75) <= 0.1 ? "yes" : "no";
    md += fmt::format("| {} | {:.3f} | {:.3f} | {:.3f} | {} | {} |\n", name, slope, edge, time,
                      theory.count(name) ? theory.at(name) : "", reached);
  }
  md += "\n(\"reached\": the fitted edge-pixel slope within 0.1 of the theory.)\n";
  const auto plot = [&](const std::string& title, const std::string& x, const std::string& y,
                        const std::map<std::string, PlotSeries>& series, const std::string& file) {
    PlotSpec spec{title, x, y, true, true, {}};
    for (const auto& [name, s] : series) spec.series.push_back(s);
    if (plot_png(spec, dir / file)) md += fmt::format("\n![{}]({})\n", title, file);
  };
  plot("RMSE against samples per pixel", "samples per pixel", "RMSE (linear RGB)", by_samples, "aa_error_samples.png");
  plot("edge-pixel RMSE against samples per pixel", "samples per pixel", "RMSE on edge pixels", by_samples_edge, "aa_edge_error_samples.png");
  plot("RMSE against frame time", "frame ms", "RMSE (linear RGB)", by_time, "aa_error_time.png");
  app::write_text_file(dir / "aa.md", md);
  return md;
}

}  // namespace sightline::bench
