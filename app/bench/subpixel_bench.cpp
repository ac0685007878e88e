#include "app/scene_input.hpp"
#include "app/bench/subpixel_bench.hpp"

#include <algorithm>
#include <fmt/format.h>

#include "app/bench/measure.hpp"
#include "app/bench/plot.hpp"
#include <sightline/checker.hpp>
#include <sightline/renderer.hpp>

#include "app/output_file.hpp"
#include "check/check_views.hpp"

namespace sightline::bench {

SubpixelBenchResult run_subpixel_bench(const SubpixelBenchOptions& options) {
  const Renderer renderer(app::load_input_scene(options.scene));
  const Scene& scene = renderer.scene();
  const Checker checker(renderer);
  const std::vector<Camera> cameras = check::sphere_views(scene.bounds, options.views, options.width, options.height);
  std::vector<Frame> references;
  for (const Camera& c : cameras) references.push_back(checker.reference(c));
  SubpixelBenchResult result{{}, scene.triangles.size()};
  for (const int bits : options.bits) {
    SubpixelPoint p;
    p.bits = bits;
    for (std::size_t v = 0; v < cameras.size(); ++v) {
      RenderOptions render_options;
      render_options.subpixel_bits = bits;
      RenderResult frame;
      std::vector<double> runs;
      for (int k = 0; k < options.repeat; ++k) {
        runs.push_back(time_ms([&] { frame = renderer.render(cameras[v], Method::ZBuffer, render_options); }));
      }
      p.frame_ms += median(runs);
      const ZBufferStats& stats = std::get<ZBufferStats>(frame.stats.detail);
      for (int t = 0; t < 3; ++t) p.kernel_tier[t] += stats.binning.kernel_tier[t];
      const FrameComparison c = checker.compare(cameras[v], frame.frame, bits, &references[v], 0);
      p.covered += c.stats.covered_reference;
      p.edge += c.stats.all().edge;
      p.depth_tie += c.stats.all().depth_tie;
      p.error += c.stats.all().error;
    }
    result.points.push_back(p);
  }
  return result;
}

std::string write_subpixel_section(const SubpixelBenchResult& result, const SubpixelBenchOptions& options,
                                   const std::filesystem::path& dir) {
  std::string csv = "subpixel_bits,frame_ms,covered_px,edge_px,depth_tie_px,error_px,tier_int32,tier_double,tier_int64\n";
  for (const SubpixelPoint& p : result.points)
    csv += fmt::format("{},{:.4f},{},{},{},{},{},{},{}\n", p.bits, p.frame_ms, p.covered, p.edge, p.depth_tie, p.error,
                       p.kernel_tier[0], p.kernel_tier[1], p.kernel_tier[2]);
  app::write_text_file(dir / "subpixel.csv", csv);

  std::string md = fmt::format(
      "## Sub-pixel bits against disagreement with the ray caster\n\n"
      "{} ({} triangles), {} sphere views at {}x{}, fast z-buffer, frame time summed over the views (median of {} "
      "frames each). Disagreeing = pixels whose triangle differs from the ray caster's (`edge`: centre within the snap "
      "bound of an edge; `error`: anything the bounds do not explain). Edge lanes: set-up triangles whose edge "
      "functions fit int32 / need double / need int64 lanes.\n\n"
      "| sub-pixel bits | frame ms | disagreeing px | % of covered | edge px | depth_tie px | error px | edge lanes int32/double/int64 |\n"
      "|---:|---:|---:|---:|---:|---:|---:|---|\n",
      options.scene, result.triangles, options.views, options.width, options.height, options.repeat);
  PlotSeries disagree{"disagreeing pixels (% of covered)", {}, {}}, time{"frame ms", {}, {}};
  for (const SubpixelPoint& p : result.points) {
    const std::uint64_t total = p.edge + p.depth_tie + p.error;
    const double percent = p.covered ? 100.0 * double(total) / double(p.covered) : 0.0;
    md += fmt::format("| {} | {:.2f} | {} | {:.4f} | {} | {} | {} | {}/{}/{} |\n", p.bits, p.frame_ms, total, percent, p.edge,
                      p.depth_tie, p.error, p.kernel_tier[0], p.kernel_tier[1], p.kernel_tier[2]);
    disagree.x.push_back(p.bits), disagree.y.push_back(std::max(percent, 1e-6));
    time.x.push_back(p.frame_ms), time.y.push_back(std::max(percent, 1e-6));
  }
  if (plot_png({"disagreement with the ray caster against sub-pixel bits", "sub-pixel bits", "% of covered pixels", false,
                true, {disagree}},
               dir / "subpixel_bits.png"))
    md += "\n![disagreement against sub-pixel bits](subpixel_bits.png)\n";
  if (plot_png({"disagreement against frame time (one point per sub-pixel precision)", "frame ms (all views)",
                "% of covered pixels", false, true, {time}},
               dir / "subpixel_time.png"))
    md += "\n![disagreement against frame time](subpixel_time.png)\n";
  return md;
}

}  // namespace sightline::bench
