#include "app/scene_input.hpp"
#include "app/bench/bsp_knobs_bench.hpp"

#include <algorithm>
#include <fmt/format.h>

#include "app/bench/measure.hpp"
#include "app/bench/plot.hpp"
#include <sightline/checker.hpp>
#include <sightline/renderer.hpp>

#include "app/output_file.hpp"
#include "check/check_views.hpp"
#include "app/stress/stress_cases.hpp"
#include "bsp/audit_tree.hpp"
#include "bsp/build_baseline.hpp"
#include "bsp/build_tree.hpp"
#include "bsp/render_painter.hpp"
#include "bsp/traversal.hpp"
#include <sightline/error.hpp>
#include <sightline/scene.hpp>

namespace sightline::bench {
namespace {

CandidatesPoint measure_candidates(const Scene& scene, std::uint32_t k, const std::vector<Camera>& views, int repeat) {
  bsp::BuildOptions options;
  options.parameters.candidates = k;
  bsp::Tree tree;
  std::vector<double> builds;
  for (int r = 0; r < repeat; ++r) builds.push_back(time_ms([&] { tree = bsp::build_tree(scene, options); }));
  // Traversal: every view `repeat` times, the median per view.
  std::vector<double> walks;
  bsp::TraversalScratch scratch;
  TraversalStats stats;
  for (int r = 0; r < repeat; ++r)
    for (const Camera& c : views) {
      const bsp::ViewFrustum frustum = bsp::make_view_frustum(c);
      walks.push_back(time_ms([&] { bsp::compute_order(tree, c.eye, bsp::VisitOrder::BackToFront, &frustum, scratch, stats); }));
    }
  const BspBuildStats& s = tree.stats;
  return {k, median(builds), median(walks), s.fragments, s.splits, s.nodes, s.max_depth, s.fragment_ratio()};
}

// One build of `scene` in the given arithmetic, audited exactly and painted from `views`.
ArithmeticPoint measure_arithmetic(const std::string& name, const Scene& scene, const std::vector<Camera>& views,
                                   bool exact, int repeat) {
  ArithmeticPoint p{name, exact ? "exact" : "double", scene.triangles.size(), 0, 0.0, 0, 0, 0, 0, 0, 0, {}};
  bsp::Tree tree;
  std::vector<double> builds;
  try {
    for (int r = 0; r < repeat; ++r)
      builds.push_back(time_ms([&] { tree = exact ? bsp::build_tree(scene, {}) : bsp::build_tree_plain_double(scene, {}, &p.lost); }));
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::Internal) throw;
    p.first_violation = "build refused: " + e.detail();
    return p;
  }
  p.build_ms = median(builds);
  p.fragments = tree.fragments.size();
  const bsp::TreeAudit audit = bsp::audit_tree(scene, tree);
  p.side_tests = audit.side_tests;
  p.wrong_side = audit.wrong_side;
  p.off_plane = audit.off_plane;
  p.unconstructible = audit.unconstructible + audit.unplaced;
  p.first_violation = audit.first_violation;
  // The painter on this tree (exact or not) against the ray caster.
  const Renderer renderer(scene);
  const Checker checker(renderer);
  for (const Camera& camera : views) {
    const Frame painter = bsp::render_painter(scene, tree, camera, {});
    p.painter_error_px += checker.compare(camera, painter, kDefaultSubpixelBits, nullptr, 0).stats.all().error;
  }
  return p;
}

}  // namespace

BspKnobsResult run_bsp_knobs_bench(const BspKnobsOptions& options) {
  const Scene scene = app::load_input_scene(options.scene);
  const std::vector<Camera> views = check::sphere_views(scene.bounds, options.views, 960, 540);
  BspKnobsResult result{{}, {}, scene.triangles.size()};
  for (const std::uint32_t k : options.candidates) {
    result.candidates.push_back(measure_candidates(scene, k, views, options.repeat));
    fmt::print(stderr, "  K = {}: {:.0f} ms build, {} fragments\n", k, result.candidates.back().build_ms,
               result.candidates.back().fragments);
  }

  const std::vector<Camera> paint_views = check::sphere_views(scene.bounds, 3, 480, 360);
  for (const bool exact : {true, false})
    result.arithmetic.push_back(measure_arithmetic(options.scene, scene, paint_views, exact, options.repeat));
  if (options.stress_scenes)
    for (const stress::StressCase& c : stress::make_stress_cases(1)) {
      if (c.expect_refusal) continue;
      for (const bool exact : {true, false})
        result.arithmetic.push_back(
            measure_arithmetic(fmt::format("stress {} {}", c.family, c.severity), c.scene, c.cameras, exact, options.repeat));
    }
  return result;
}

std::string write_bsp_knobs_sections(const BspKnobsResult& result, const BspKnobsOptions& options,
                                     const std::filesystem::path& dir) {
  // Split candidates.
  std::string csv = "candidates,build_ms,traversal_ms,fragments,fragment_ratio,splits,nodes,max_depth\n";
  for (const CandidatesPoint& p : result.candidates)
    csv += fmt::format("{},{:.4f},{:.5f},{},{:.5f},{},{},{}\n", p.k, p.build_ms, p.traversal_ms, p.fragments, p.fragment_ratio,
                       p.splits, p.nodes, p.max_depth);
  app::write_text_file(dir / "bsp_candidates.csv", csv);
  std::string md = fmt::format(
      "## BSP split candidates K against fragments, build and traversal time\n\n"
      "{} ({} triangles); build: median of {} (all threads); traversal: back to front with frustum culling, median over "
      "{} sphere views x {}.\n\n"
      "| K | build ms | traversal ms/view | fragments | fragments/triangle | splits | nodes | max depth |\n"
      "|---:|---:|---:|---:|---:|---:|---:|---:|\n",
      options.scene, result.triangles, options.repeat, options.views, options.repeat);
  PlotSeries ratio{"fragments per triangle", {}, {}}, build{"build ms / fastest", {}, {}}, walk{"traversal ms / fastest", {}, {}};
  double fastest_build = 1e300, fastest_walk = 1e300;
  for (const CandidatesPoint& p : result.candidates)
    fastest_build = std::min(fastest_build, p.build_ms), fastest_walk = std::min(fastest_walk, p.traversal_ms);
  for (const CandidatesPoint& p : result.candidates) {
    md += fmt::format("| {} | {:.1f} | {:.3f} | {} | {:.3f} | {} | {} | {} |\n", p.k, p.build_ms, p.traversal_ms, p.fragments,
                      p.fragment_ratio, p.splits, p.nodes, p.max_depth);
    ratio.x.push_back(p.k), ratio.y.push_back(p.fragment_ratio);
    build.x.push_back(p.k), build.y.push_back(p.build_ms / fastest_build);
    walk.x.push_back(p.k), walk.y.push_back(p.traversal_ms / std::max(fastest_walk, 1e-9));
  }
  if (plot_png({"BSP split candidates K", "K (candidates per node)", "ratio", true, false, {ratio, build, walk}},
               dir / "bsp_candidates.png"))
    md += "\n![BSP split candidates](bsp_candidates.png)\n";

  // Exact against plain double.
  csv = "scene,arithmetic,triangles,fragments,build_ms,side_tests,wrong_side,off_plane,unconstructible,lost,painter_error_px\n";
  for (const ArithmeticPoint& p : result.arithmetic)
    csv += fmt::format("{},{},{},{},{:.4f},{},{},{},{},{},{}\n", p.scene, p.arithmetic, p.triangles, p.fragments, p.build_ms,
                       p.side_tests, p.wrong_side, p.off_plane, p.unconstructible, p.lost, p.painter_error_px);
  app::write_text_file(dir / "bsp_arithmetic.csv", csv);
  md += "\n## BSP builder: exact predicates against plain double\n\n"
        "Each tree audited with exact constructions (CGAL Epeck): `wrong side` = fragment vertices strictly on the other "
        "side of an ancestor's plane than the tree claims, `off plane` = not in their node's plane, `broken` = corner "
        "planes that no longer meet or fragments out of place, `lost` = splits the double build could not make (kept "
        "unsplit). Painter error pixels against the ray caster over the scene's views (3 sphere views for the main "
        "scene, the case's cameras for the stress scenes). Build: median of " +
        std::to_string(options.repeat) +
        ".\n\n| scene | arithmetic | triangles | fragments | build ms | exact side tests | wrong side | off plane | broken | lost | "
        "painter error px |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const ArithmeticPoint& p : result.arithmetic)
    md += p.fragments || p.first_violation.empty()
              ? fmt::format("| {} | {} | {} | {} | {:.2f} | {} | {} | {} | {} | {} | {} |\n", p.scene, p.arithmetic, p.triangles,
                            p.fragments, p.build_ms, p.side_tests, p.wrong_side, p.off_plane, p.unconstructible, p.lost,
                            p.painter_error_px)
              : fmt::format("| {} | {} | {} | | | | | | | | {} |\n", p.scene, p.arithmetic, p.triangles, p.first_violation);

  // Time against wrong sides, over every scene above.
  md += "\n| arithmetic | scenes | build ms (sum) | wrong side | off plane | broken | lost | painter error px | first violation |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (const char* arithmetic : {"exact", "double"}) {
    ArithmeticPoint sum{"", arithmetic, 0, 0, 0.0, 0, 0, 0, 0, 0, 0, {}};
    int scenes = 0;
    for (const ArithmeticPoint& p : result.arithmetic) {
      if (p.arithmetic != arithmetic) continue;
      ++scenes;
      sum.build_ms += p.build_ms, sum.wrong_side += p.wrong_side, sum.off_plane += p.off_plane;
      sum.unconstructible += p.unconstructible, sum.lost += p.lost, sum.painter_error_px += p.painter_error_px;
      if (sum.first_violation.empty() && !p.first_violation.empty()) sum.first_violation = p.scene + ": " + p.first_violation;
    }
    md += fmt::format("| {} | {} | {:.1f} | {} | {} | {} | {} | {} | {} |\n", arithmetic, scenes, sum.build_ms, sum.wrong_side,
                      sum.off_plane, sum.unconstructible, sum.lost, sum.painter_error_px,
                      sum.first_violation.empty() ? "-" : sum.first_violation);
  }
  return md;
}

}  // namespace sightline::bench
