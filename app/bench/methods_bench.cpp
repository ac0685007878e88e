#include "app/bench/methods_bench.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>

#include "mesh/generated_scenes.hpp"
#include "app/bench/measure.hpp"
#include "app/bench/plot.hpp"
#include <sightline/checker.hpp>
#include <sightline/error.hpp>
#include <sightline/renderer.hpp>

#include "app/output_file.hpp"
#include "app/render_flags.hpp"

namespace sightline::bench {
namespace {

std::vector<std::size_t> sizes(const MethodsBenchOptions& o) {
  std::vector<std::size_t> out;
  for (std::size_t n = o.min_triangles; n <= o.max_triangles; n *= 4) out.push_back(n);
  if (out.empty() || out.back() != o.max_triangles) out.push_back(o.max_triangles);
  return out;
}

// A bench method is a renderer name, or "zbuffer-reference" for the z-buffer's scalar path.
Method method_and_options(const std::string& bench_method, RenderOptions& options) {
  if (bench_method == kZBufferReference) {
    options.experimental.raster = RasterPath::Reference;
    return Method::ZBuffer;
  }
  return app::method_from_name(bench_method, "--methods");
}

const char* precomputed_what(const std::string& method) {
  if (method == "bsp") return "tree";
  if (method == "raycast") return "BVH";
  return "clusters";
}

}  // namespace

std::vector<std::string> bench_method_names() {
  std::vector<std::string> names;
  for (const Method m : all_methods()) {
    names.emplace_back(method_name(m));
    if (m == Method::ZBuffer) names.push_back(kZBufferReference);
  }
  return names;
}

std::vector<MethodPoint> run_methods_bench(const MethodsBenchOptions& options) {
  std::vector<std::string> methods = options.methods;
  if (methods.empty()) methods = bench_method_names();
  const Camera camera = generated_scene_camera(options.width, options.height);
  std::vector<MethodPoint> points;
  for (const std::string family : {"sphere", "soup"}) {
    std::map<std::string, std::pair<std::size_t, double>> last;  // method -> (triangles, ms) of its last run
    for (const std::size_t n : sizes(options)) {
      Renderer renderer(family == std::string("sphere") ? make_sphere_scene(n) : make_soup_scene(n));
      const Scene& scene = renderer.scene();
      // Per-scene work, once, reported apart from the frames: the ray caster's BVH (the
      // checker's reference uses it too) and the z-buffer's clusters.
      const double bvh_ms = time_ms([&] { renderer.prepare(Method::RayCast); });
      const Checker checker(renderer);
      const Frame reference = checker.reference(camera);
      for (const std::string& method : methods) {
        MethodPoint p{family, method, scene.triangles.size(), 0.0, 0.0, 0, 0, 0, 0, {}, {}};
        // Predict from the last size with an exponent of 2 (the worst of the object-space methods).
        if (const auto it = last.find(method); it != last.end()) {
          const double predicted_s = it->second.second * 1e-3 * std::pow(double(p.triangles) / double(it->second.first), 2.0);
          if (predicted_s > options.budget_s) {
            p.skipped = fmt::format("predicted {:.0f} s > {:.0f} s budget", predicted_s, options.budget_s);
            points.push_back(p);
            last[method] = {p.triangles, predicted_s * 1e3};
            continue;
          }
        }
        RenderOptions render_options;
        const Method renderer_method = method_and_options(method, render_options);
        std::vector<double> runs;
        RenderResult outcome;
        try {
          // The tree is precomputed for a static scene: built once here, its time reported apart.
          if (renderer_method == Method::Bsp) p.precompute_ms = time_ms([&] { renderer.prepare(Method::Bsp); });
          if (renderer_method == Method::RayCast) p.precompute_ms = bvh_ms;
          if (renderer_method == Method::ZBuffer && render_options.experimental.raster == RasterPath::Fast)
            p.precompute_ms = time_ms([&] { renderer.prepare(Method::ZBuffer); });
          for (int r = 0; r < options.repeat; ++r) {
            runs.push_back(time_ms([&] { outcome = renderer.render(camera, renderer_method, render_options); }));
            if (runs.back() > 1e3 * options.budget_s) break;  // one slow run is measurement enough
          }
        } catch (const Error& e) {
          if (e.kind() == ErrorKind::Internal) throw;  // a bug is not a limit
          // A documented limit (e.g. the BSP's fragment-explosion guard) ends this method's series.
          p.skipped = e.detail();
          points.push_back(p);
          last[method] = {p.triangles, std::numeric_limits<double>::infinity()};
          continue;
        }
        p.frame_ms = median(runs);
        const FrameComparison c = checker.compare(camera, outcome.frame, render_options.subpixel_bits, &reference);
        p.covered = c.stats.covered_reference;
        p.edge = c.stats.all().edge;
        p.depth_tie = c.stats.all().depth_tie;
        p.error = c.stats.all().error;
        if (!c.errors.empty()) p.first_error = c.errors.front().reason;
        last[method] = {p.triangles, p.frame_ms};
        points.push_back(p);
      }
    }
  }
  return points;
}

std::string write_methods_report(const std::vector<MethodPoint>& points, const MethodsBenchOptions& options,
                                 const std::filesystem::path& dir) {
  std::string csv = "family,method,triangles,frame_ms,precompute_ms,covered_px,edge_px,depth_tie_px,error_px,skipped\n";
  for (const MethodPoint& p : points)
    csv += fmt::format("{},{},{},{:.4f},{:.4f},{},{},{},{},{}\n", p.family, p.method, p.triangles, p.frame_ms, p.precompute_ms,
                       p.covered, p.edge, p.depth_tie, p.error, p.skipped);
  app::write_text_file(dir / "methods.csv", csv);

  // Table and fitted exponents.
  std::string md = fmt::format("## Methods against triangle count ({}x{}, median of {} frames; error pixels against the "
                               "Embree ray caster; per-scene work done once beforehand, its time in the note: bsp tree, raycast BVH, zbuffer clusters)\n\n| family | method | triangles | "
                               "frame ms | error px | edge px | depth_tie px | note |\n|---|---|---:|---:|---:|---:|---:|---|\n",
                               options.width, options.height, options.repeat);
  for (const MethodPoint& p : points)
    md += p.skipped.empty() ? fmt::format("| {} | {} | {} | {:.2f} | {} | {} | {} | {} |\n", p.family, p.method, p.triangles,
                                          p.frame_ms, p.error, p.edge, p.depth_tie,
                                          p.precompute_ms > 0.0 ? fmt::format("{} built in {:.0f} ms", precomputed_what(p.method), p.precompute_ms)
                                                                : p.first_error)
                            : fmt::format("| {} | {} | {} | | | | | stopped: {} |\n", p.family, p.method, p.triangles, p.skipped);
  md += "\n| family | method | fitted exponent of time in triangles (t ~ n^k) |\n|---|---|---:|\n";
  PlotSpec plot{"frame time against triangle count", "triangles", "frame ms", true, true, {}};
  std::map<std::pair<std::string, std::string>, PlotSeries> series;
  for (const MethodPoint& p : points) {
    if (!p.skipped.empty()) continue;
    PlotSeries& s = series[{p.family, p.method}];
    s.title = p.method + " (" + p.family + ")";
    s.x.push_back(double(p.triangles));
    s.y.push_back(std::max(p.frame_ms, 1e-3));
  }
  for (auto& [key, s] : series) {
    if (s.x.size() >= 2) md += fmt::format("| {} | {} | {:.2f} |\n", key.first, key.second, log_log_slope(s.x, s.y));
    plot.series.push_back(s);
  }
  if (plot_png(plot, dir / "methods_time.png"))
    md += "\n![frame time against triangle count](methods_time.png)\n";
  else
    md += "\n(gnuplot not installed: no plot)\n";
  app::write_text_file(dir / "methods.md", md);
  return md;
}

}  // namespace sightline::bench
