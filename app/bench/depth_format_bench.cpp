#include "app/bench/depth_format_bench.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <memory>
#include <numbers>
#include <variant>

#include "app/bench/measure.hpp"
#include "app/bench/plot.hpp"
#include <sightline/checker.hpp>
#include <sightline/renderer.hpp>

#include "app/output_file.hpp"
#include "app/stress/stress_cases.hpp"
#include "mesh/scene_builder.hpp"
#include "raster/depth_format.hpp"

namespace sightline::bench {
namespace {

using V = glm::dvec3;

constexpr double kLadderNear = 0.1, kLadderFar = 1000.0, kLadderFovDeg = 50.0;
constexpr double kTiltsDeg[] = {0.0, 40.0, 70.0};

void append_quad(Scene& scene, V centre, V u, V v, const std::string& name) {
  append_mesh(scene, {centre - u - v, centre + u - v, centre + u + v, centre - u + v}, {{0, 1, 2}, {0, 2, 3}}, name);
}

// A named test: one scene, or a ladder's rows, seen by one camera.
struct SceneUnderTest {
  std::string name;
  std::vector<Scene> parts;
  Camera camera;
  bool ladder = false;
};

std::vector<SceneUnderTest> scenes_under_test(const DepthFormatBenchOptions& options) {
  std::vector<SceneUnderTest> out;
  for (const double gap : options.gaps) {
    Ladder l = make_coplanar_ladder(gap, options.width, options.height);
    out.push_back({fmt::format("ladder g={:g}", gap), std::move(l.rows), l.camera, true});
  }
  // From the stress set: the stacks with gaps above and at float32's reach (the finer ones only
  // tie, as these do already), and exact duplicates.
  if (options.stress_scenes)
    for (stress::StressCase& c : stress::make_stress_cases(1))
      if ((c.family == "near_coplanar" && (c.severity == "0.001" || c.severity == "1e-06")) ||
          c.family == "duplicates_back_to_back")
        for (std::size_t k = 0; k < c.cameras.size(); ++k)
          out.push_back({fmt::format("{} {} cam{}", c.family, c.severity, k), {c.scene}, c.cameras[k], false});
  return out;
}

}  // namespace

const std::vector<double>& ladder_depths() {
  static const std::vector<double> depths{1.0, 4.0, 16.0, 64.0, 256.0, 900.0};
  return depths;
}

Ladder make_coplanar_ladder(double gap, int width, int height) {
  Ladder l;
  l.camera.eye = V(0.0);
  l.camera.target = V(0, 0, -1);
  l.camera.up = V(0, 1, 0);
  l.camera.fov_y_deg = kLadderFovDeg;
  l.camera.width = width;
  l.camera.height = height;
  l.camera.near = kLadderNear;
  l.camera.far = kLadderFar;

  // Cell (row, column) of the screen holds one pair at depth ladder_depths()[row] and tilt column.
  const double ty = std::tan(0.5 * kLadderFovDeg * std::numbers::pi / 180.0);
  const double tx = ty * static_cast<double>(width) / static_cast<double>(height);
  const auto rows = static_cast<int>(ladder_depths().size()), columns = static_cast<int>(std::size(kTiltsDeg));
  for (int r = 0; r < rows; ++r) {
    Scene& row = l.rows.emplace_back();
    row.source = fmt::format("coplanar ladder row {} (relative gap {:g})", r, gap);
    for (int c = 0; c < columns; ++c) {
      const double d = ladder_depths()[static_cast<std::size_t>(r)];
      const double u = -1.0 + (2.0 * c + 1.0) / columns, v = 1.0 - (2.0 * r + 1.0) / rows;  // cell centre in NDC
      const double a = kTiltsDeg[c] * std::numbers::pi / 180.0;
      const V centre(u * tx * d, v * ty * d, -d);
      const V normal(std::sin(a), 0.0, std::cos(a)), across(std::cos(a), 0.0, -std::sin(a)), upward(0, 1, 0);
      const double half_w = 0.8 * tx * d / columns, half_h = 0.8 * ty * d / rows;
      // The back quad first: on a tie the first-drawn wins, so a format that cannot separate the
      // pair shows the back one.
      append_quad(row, centre, across * half_w, upward * half_h, fmt::format("back r{}c{}", r, c));
      append_quad(row, centre + normal * (gap * d), across * (0.7 * half_w), upward * (0.7 * half_h),
                  fmt::format("front r{}c{}", r, c));
    }
  }
  return l;
}

std::vector<DepthFormatPoint> run_depth_format_bench(const DepthFormatBenchOptions& options) {
  std::vector<DepthFormatPoint> points;
  for (const SceneUnderTest& s : scenes_under_test(options)) {
    std::vector<std::unique_ptr<Renderer>> renderers;  // one per part, each with its own ray-cast reference
    std::vector<Frame> references;
    for (const Scene& part : s.parts) {
      renderers.push_back(std::make_unique<Renderer>(part));
      references.push_back(Checker(*renderers.back()).reference(s.camera));
    }
    for (const DepthFormat format : raster::depth_formats()) {
      RenderOptions render_options;
      render_options.experimental.raster = RasterPath::Reference;  // every format on the same path, so times compare
      render_options.depth_format = format;
      DepthFormatPoint p{s.name, format, 0.0, 0, 0, 0, 0, 0.0, {}};
      if (s.ladder) p.errors_by_row.assign(s.parts.size(), 0);
      for (std::size_t part = 0; part < s.parts.size(); ++part) {
        RenderResult frame;
        std::vector<double> runs;
        for (int k = 0; k < options.repeat; ++k) {
          runs.push_back(time_ms([&] { frame = renderers[part]->render(s.camera, Method::ZBuffer, render_options); }));
        }
        const FrameComparison c =
            Checker(*renderers[part]).compare(s.camera, frame.frame, render_options.subpixel_bits, &references[part], 0);
        p.frame_ms += median(runs);
        if (const auto* z = std::get_if<ZBufferStats>(&frame.stats.detail)) p.exact_ties += z->exact_depth_ties;
        p.covered += c.stats.covered_reference;
        p.error += c.stats.all().error;
        p.depth_tie += c.stats.all().depth_tie;
        p.edge += c.stats.all().edge;
        p.depth_rel_max = std::max(p.depth_rel_max, c.stats.depth_rel_max);
        if (s.ladder) p.errors_by_row[part] = c.stats.all().error;
      }
      points.push_back(std::move(p));
    }
  }
  return points;
}

std::string write_depth_format_section(const std::vector<DepthFormatPoint>& points, const DepthFormatBenchOptions& options,
                                       const std::filesystem::path& dir) {
  std::string csv = "scene,format,frame_ms,covered_px,error_px,depth_tie_px,edge_px,depth_rel_max\n";
  for (const DepthFormatPoint& p : points)
    csv += fmt::format("{},{},{:.4f},{},{},{},{},{:.6e}\n", p.scene, raster::depth_format_name(p.format), p.frame_ms, p.covered,
                       p.error, p.depth_tie, p.edge, p.depth_rel_max);
  app::write_text_file(dir / "depth_formats.csv", csv);

  std::string md = fmt::format(
      "## Depth formats against wrong visibility\n\n"
      "Nearly coplanar pairs, the back quad drawn first, judged per pixel against the Embree ray caster "
      "(`error` = the farther surface shown where the depths differ by more than the float32 tie bound). "
      "Ladder: {}x{}, near {:g}, far {:g}, pair depths {} (one image row band each, each row its own scene so the "
      "ray caster stays precise), tilts 0/40/70 degrees; frame ms summed over the rows. "
      "Every format runs on the reference rasterizer (median of {} frames), so times compare formats only; "
      "`inverse-w` is the engine's buffer (float32 1/w). Depth is computed in double and rounded to the format "
      "(fixed24 and float32 store nearly the same values: near z = 1 a float32 has 24 significant bits). "
      "`inverse-w` decides depth tests within float32's tie bound (2^-20 relative) exactly along the pixel-centre ray "
      "(raster/depth_tie.hpp); `exact ties` counts those tests in one frame (0 where float32 separates every pair, "
      "so the frame time there is the plain test's); the other formats keep the plain strict test.\n\n"
      "| scene | format | frame ms | error px | depth_tie px | edge px | covered px | depth rel. max | first depth with errors | exact ties |\n"
      "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n",
      options.width, options.height, kLadderNear, kLadderFar, fmt::join(ladder_depths(), ", "), options.repeat);
  for (const DepthFormatPoint& p : points) {
    std::string first = "-";
    for (std::size_t r = 0; r < p.errors_by_row.size(); ++r)
      if (p.errors_by_row[r]) {
        first = fmt::format("{:g}", ladder_depths()[r]);
        break;
      }
    md += fmt::format("| {} | {} | {:.2f} | {} | {} | {} | {} | {:.2e} | {} | {} |\n", p.scene,
                      raster::depth_format_name(p.format), p.frame_ms, p.error, p.depth_tie, p.edge, p.covered,
                      p.depth_rel_max, first, p.exact_ties);
  }

  // Wrong pixels against the gap, one line per format (ladder scenes).
  PlotSpec plot{"wrong-visibility pixels on the coplanar ladder", "relative gap", "error pixels + 1", true, true, {}};
  for (const DepthFormat f : raster::depth_formats()) {
    PlotSeries s{raster::depth_format_name(f), {}, {}};
    for (std::size_t g = 0; g < options.gaps.size(); ++g)
      for (const DepthFormatPoint& p : points)
        if (p.format == f && p.scene == fmt::format("ladder g={:g}", options.gaps[g]))
          s.x.push_back(options.gaps[g]), s.y.push_back(double(p.error) + 1.0);  // +1: zero on a log axis
    plot.series.push_back(s);
  }
  if (plot_png(plot, dir / "depth_formats.png")) md += "\n![wrong-visibility pixels on the coplanar ladder](depth_formats.png)\n";
  return md;
}

}  // namespace sightline::bench
