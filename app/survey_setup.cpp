#include "app/scene_input.hpp"
#include "app/survey_setup.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <sstream>

#include <sightline/error.hpp>

#include "app/bsp_cache.hpp"
#include "app/render_flags.hpp"
#include "app/survey_report.hpp"
#include "app/usage_error.hpp"

namespace sightline::app {
namespace {

std::vector<double> parse_numbers(const std::string& text, const std::string& flag, std::size_t count) {
  std::vector<double> values;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(v)) throw UsageError(fmt::format("{}: '{}' is not a number", flag, item));
    values.push_back(v);
  }
  if (values.size() != count) throw UsageError(fmt::format("{}: give {} comma-separated numbers, got '{}'", flag, count, text));
  return values;
}

// "zbuffer,bsp" or "all" (every method but the ray caster), each once, in the order given: the
// first is the one whose visible sets make faces and pvs.
std::vector<Method> survey_methods(const std::string& list) {
  std::vector<Method> methods;
  auto add = [&](Method m) {
    if (std::find(methods.begin(), methods.end(), m) == methods.end()) methods.push_back(m);
  };
  std::stringstream in(list);
  for (std::string name; std::getline(in, name, ',');) {
    if (name.empty()) continue;
    if (name == "all") {
      for (const Method m : all_methods())
        if (m != Method::RayCast) add(m);
    } else {
      add(method_from_name(name, "--methods"));
    }
  }
  if (methods.empty()) throw UsageError("--methods: give at least one method");
  return methods;
}

}  // namespace

survey::SurveyPlan plan_from_args(const SurveyArgs& args) {
  using survey::ViewSource;
  const int sources = args.views.has_value() + !args.cameras.empty() + !args.cells.empty();
  if (sources != 1) throw UsageError("give exactly one of --views N, --cameras FILE.jsonl and --cells NX,NY,NZ");
  if (args.width.has_value() != args.height.has_value()) throw UsageError("--width and --height go together");
  if (args.cells.empty() && (!args.region.empty() || args.samples_per_cell))
    throw UsageError("--region and --samples-per-cell go with --cells");
  if (args.options.depth_format != DepthFormat::InverseW)
    throw UsageError("--depth-format: a survey uses the engine's depth buffer (inverse-w)");

  survey::SurveyPlan plan;
  plan.methods = survey_methods(args.methods);
  plan.check = args.check;
  plan.exact = args.exact;
  plan.render = args.options;
  plan.render.color = false;
  plan.size_given = args.width.has_value();
  if (args.views) {
    plan.source = ViewSource::Sphere;
    if (*args.views == 0 || *args.views > survey::kMaxSurveyViews)
      throw UsageError(fmt::format("--views: give 1 to {} views", survey::kMaxSurveyViews));
    plan.sphere_views = *args.views;
  } else if (!args.cameras.empty()) {
    plan.source = ViewSource::Cameras;
    plan.cameras_file = args.cameras;
  } else {
    plan.source = ViewSource::Cells;
    const std::vector<double> n = parse_numbers(args.cells, "--cells", 3);
    for (int i = 0; i < 3; ++i) {
      if (n[i] < 1 || n[i] > 1e6 || n[i] != std::floor(n[i]))
        throw UsageError(fmt::format("--cells: '{}' needs three whole numbers from 1 to 1000000", args.cells));
      plan.cells[static_cast<std::size_t>(i)] = static_cast<std::uint32_t>(n[i]);
    }
    if (!args.samples_per_cell) throw UsageError("--cells needs --samples-per-cell K");
    plan.samples_per_cell = *args.samples_per_cell;
    plan.test_points = args.test_points;
    plan.seed = args.seed;
    if (!args.region.empty()) {
      const std::vector<double> r = parse_numbers(args.region, "--region", 6);
      plan.region.min = {r[0], r[1], r[2]};
      plan.region.max = {r[3], r[4], r[5]};
      if (!(r[0] < r[3] && r[1] < r[4] && r[2] < r[5])) throw UsageError("--region: needs xmin < xmax, ymin < ymax, zmin < zmax");
    }
    if (args.width && *args.width != *args.height)
      throw UsageError(fmt::format("--width/--height: cube faces are square, got {}x{}", *args.width, *args.height));
  }
  const int default_side = plan.source == ViewSource::Cells ? 256 : 0;
  plan.width = args.width.value_or(default_side ? default_side : 640);
  plan.height = args.height.value_or(default_side ? default_side : 480);
  return plan;
}

PreparedSurvey prepare_survey(const SurveyArgs& args) {
  PreparedSurvey p;
  p.plan = plan_from_args(args);
  auto scene = std::make_shared<Scene>(load_input_scene(args.scene));
  if (p.plan.source == survey::ViewSource::Cameras)
    p.plan.camera_lines = survey::read_camera_lines(args.cameras, &p.plan.cameras_hash);
  if (p.plan.exact || std::find(p.plan.methods.begin(), p.plan.methods.end(), Method::Bsp) != p.plan.methods.end()) {
    // An explicit file must be this scene's: a stale one is refused rather than rebuilt behind the
    // user's back (the cache next to the scene is rebuilt when stale, as render does).
    p.bsp = args.bsp_file.empty() ? BspCache().tree_for(*scene) : BspTree::load(args.bsp_file, *scene);
  } else if (!args.bsp_file.empty()) {
    throw UsageError("--bsp goes with the bsp method (--methods ...,bsp) or --exact");
  }
  survey::bind_plan_to_scene(p.plan, *scene, survey::bsp_digest(p.bsp));
  survey::validate_plan(p.plan);
  p.scene = std::move(scene);
  return p;
}

int finish_survey(const SurveyArgs& args, const PreparedSurvey& prepared, const survey::SurveyResult& result) {
  const survey::SurveySummary& s = result.summary;
  const survey::RunStats& run = result.run;
  write_survey_report(args.out, prepared, result);
  fmt::print("survey {}: {} views ({} recorded before, {} run now on {} process{} x {} thread{}) in {:.1f} s, {:.1f} views/s\n",
             args.out, s.views, run.recorded_before, run.run, run.processes, run.processes == 1 ? "" : "es", run.threads,
             run.threads == 1 ? "" : "s", run.views_ms / 1000.0, run.views_ms > 0 ? 1000.0 * static_cast<double>(run.run) / run.views_ms : 0.0);
  fmt::print("faces: {} of {} triangles seen by at least one of {} views\n", s.faces_seen, s.face_counts.size(), s.counted_views);
  if (s.cells) fmt::print("pvs: {} cells, {:.0f} triangles per cell on average (largest {})\n", s.cells, s.mean_pvs_triangles, s.max_pvs_triangles);
  if (!s.accuracy.empty())
    fmt::print("pvs accuracy: {:.4f}% of what a test point sees is missing from its cell's PVS (mean over {} test points)\n",
               100.0 * s.accuracy.back().mean_missed, s.accuracy.back().test_points);
  int status = 0;
  if (s.failed > 0) {
    fmt::print(stderr, "sightline: {} of {} views failed (error records in {}/views.jsonl), the first: {}\n", s.failed, s.views,
               args.out, s.failures.front());
    status = 1;
  }
  std::uint64_t error_pixels = 0;
  for (const survey::MethodTotals& m : s.methods) error_pixels += m.check.error;
  if (error_pixels > 0) {
    fmt::print(stderr, "sightline: {} error pixels against the ray caster (per view in views.jsonl)\n", error_pixels);
    status = 1;
  }
  return status;
}

}  // namespace sightline::app
