#include "app/survey_report.hpp"

#include <fmt/format.h>

#include "app/bench/machine_description.hpp"
#include "app/bench/plot.hpp"
#include "app/output_file.hpp"
#include "survey/survey_dir.hpp"
#include "survey/view_set.hpp"

namespace sightline::app {
namespace {

double per(double value, std::uint64_t n) { return n ? value / static_cast<double>(n) : 0.0; }

std::string source_line(const survey::SurveyPlan& p) {
  switch (p.source) {
    case survey::ViewSource::Sphere: return fmt::format("{} views on a sphere around the scene, {}x{}", p.sphere_views, p.width, p.height);
    case survey::ViewSource::Cameras: return fmt::format("{} cameras from {}", p.camera_lines.size(), p.cameras_file);
    case survey::ViewSource::Cells:
      return fmt::format("{}x{}x{} cells over [{:.4g}, {:.4g}, {:.4g}]..[{:.4g}, {:.4g}, {:.4g}], {} samples and {} test points "
                         "per cell, each a cube of six {}x{} 90-degree views (seed {})",
                         p.cells[0], p.cells[1], p.cells[2], p.region.min.x, p.region.min.y, p.region.min.z, p.region.max.x,
                         p.region.max.y, p.region.max.z, p.samples_per_cell, p.test_points, p.width, p.height, p.seed);
  }
  return "";
}

std::string run_section(const survey::SurveyResult& r) {
  const survey::RunStats& run = r.run;
  std::string out = "## Run\n\n";
  out += fmt::format("- {} process{} x {} worker thread{}; machine: {}\n", run.processes, run.processes == 1 ? "" : "es",
                     run.threads, run.threads == 1 ? "" : "s", bench::describe_machine());
  out += fmt::format("- views: {} in the survey, {} found in the journal (resumed), {} run now ({} failed)\n", run.views,
                     run.recorded_before, run.run, run.failed_this_run);
  if (run.torn_bytes) out += fmt::format("- a torn last record of {} bytes was cut off the journal and redone\n", run.torn_bytes);
  out += fmt::format("- wall time of the views: {:.2f} s, {:.1f} views/s; finalizing (sorting the journal, reductions, "
                     "files): {:.2f} s\n",
                     run.views_ms / 1000.0, 1000.0 * static_cast<double>(run.run) / std::max(run.views_ms, 1e-9),
                     run.finalize_ms / 1000.0);
  out += fmt::format("- chunks handed out: {}; journal {:.1f} MB ({:.0f} bytes per record, largest {})\n", run.chunks,
                     static_cast<double>(r.summary.journal_bytes) / 1e6,
                     per(static_cast<double>(r.summary.journal_bytes), r.summary.views), r.summary.max_record_bytes);
  if (run.processes > 1)
    out += fmt::format("- bytes between processes while the views ran: {} ({:.0f} per view run; requests, chunks and records); "
                       "broadcast at the start: {} (scene, BSP tree and plan to {} processes)\n",
                       run.bytes_sent, per(static_cast<double>(run.bytes_sent), run.run), run.broadcast_bytes, run.processes - 1);
  return out + "\n";
}

std::string methods_section(const survey::SurveySummary& s, bool exact) {
  std::string out = "## Totals per method\n\n";
  if (exact)
    out += "Each method's visible set (pixel centres) against the exact one. Ids only in the method's set are few: pixel "
           "centres its vertex snapping (subpixel bits) hands to a triangle with no exact visible area, within the snap of "
           "an edge (the check's `edge` class). Ids only in the exact set are the triangles with visible area that win no "
           "pixel centre.\n\n";
  out += fmt::format("| method | views | covered px / view | visible triangles / view | ids only here / only in the {} | ms / view |",
                     exact ? "exact set" : "first");
  bool checked = false;
  for (const survey::MethodTotals& m : s.methods) checked = checked || m.checked;
  out += checked ? " edge px | depth_tie px | error px | max rel. depth diff |\n" : "\n";
  out += checked ? "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n" : "|---|---:|---:|---:|---:|---:|\n";
  for (std::size_t i = 0; i < s.methods.size(); ++i) {
    const survey::MethodTotals& m = s.methods[i];
    out += fmt::format("| {} | {} | {:.0f} | {:.0f} | {} | {:.2f} |", method_name(m.method), m.views,
                       per(static_cast<double>(m.covered_pixels), m.views), per(static_cast<double>(m.visible_triangles), m.views),
                       i == 0 && !exact ? std::string("(first)") : fmt::format("{} / {}", m.only_here, m.only_first), per(m.ms, m.views));
    out += checked ? fmt::format(" {} | {} | {} | {:.2e} |\n", m.check.edge, m.check.depth_tie, m.check.error, m.check.depth_rel_max)
                   : "\n";
  }
  if (s.failed) {
    out += fmt::format("\n{} of {} views failed; the first:\n\n", s.failed, s.views);
    for (const std::string& f : s.failures) out += "- `" + f + "`\n";
  }
  return out + "\n";
}

std::string exact_section(const survey::SurveySummary& s) {
  const survey::ExactTotals& e = s.exact;
  std::string out = "## Exact visible sets\n\n";
  out += fmt::format("Every triangle with visible area in a view, however small, from the BSP tree (object precision). Over "
                     "the {} counted views: {:.0f} visible triangles and {:.1f} px^2 of visible area per view; the largest "
                     "view error bound on an area is {:.3g} px^2; {:.2f} ms per view. Per triangle, area summed and "
                     "largest in `face_areas.csv`.\n\n",
                     e.views, per(static_cast<double>(e.visible_triangles), e.views), per(e.visible_px2, e.views),
                     e.error_bound_px2_max, per(e.ms, e.views));
  return out;
}

std::string faces_section(const std::filesystem::path& dir, const survey::SurveySummary& s, const std::string& source, bool* plotted) {
  std::string out = "## Per-face visibility\n\n";
  out += fmt::format("{} of {} triangles are seen by at least one of the {} counted views ({}; per-triangle counts in "
                     "`faces`, per mesh in `faces.csv`).\n\n",
                     s.faces_seen, s.face_counts.size(), s.counted_views, source);
  // Histogram of the views seeing a triangle: never, then up to 20 equal bins from 1 to the most.
  std::uint32_t most = 0;
  for (const std::uint32_t c : s.face_counts) most = std::max(most, c);
  const std::uint32_t width = std::max<std::uint32_t>(1, (most + 19) / 20);
  std::vector<std::uint64_t> bins((most + width - 1) / width + 1, 0);
  for (const std::uint32_t c : s.face_counts) ++bins[c == 0 ? 0 : 1 + (c - 1) / width];
  out += "| views seeing the triangle | share of the views | triangles |\n|---|---|---:|\n";
  out += fmt::format("| 0 | 0 | {} |\n", bins[0]);
  bench::PlotSeries series{"triangles", {}, {}};
  const double views = static_cast<double>(std::max<std::uint64_t>(1, s.counted_views));
  for (std::size_t b = 1; b < bins.size(); ++b) {
    const std::uint64_t lo = 1 + (b - 1) * width, hi = std::min<std::uint64_t>(most, b * width);
    out += fmt::format("| {}-{} | {:.1f}%-{:.1f}% | {} |\n", lo, hi, 100.0 * static_cast<double>(lo) / views,
                       100.0 * static_cast<double>(hi) / views, bins[b]);
    series.x.push_back(0.5 * static_cast<double>(lo + hi));
    series.y.push_back(static_cast<double>(bins[b]));
  }
  if (series.x.empty()) {  // no view saw a triangle (every view failed, say): nothing to plot, nothing missing
    *plotted = true;
    return out + "\nNo view saw a triangle: no histogram.\n\n";
  }
  *plotted = bench::plot_png({"Per-face visibility", "views seeing the triangle", "triangles", false, false, {series}},
                             dir / "faces.png");
  if (*plotted) out += "\n![per-face visibility](faces.png)\n";
  return out + "\n";
}

std::string pvs_section(const std::filesystem::path& dir, const survey::SurveySummary& s, bool* plotted) {
  std::string out = "## Sampled potentially visible sets\n\n";
  out += fmt::format("{} cells; PVS size {:.0f} triangles on average, largest {}; `pvs` is {} bytes ({:.1f} per cell; per "
                     "cell in `pvs.csv`).\n\n",
                     s.cells, s.mean_pvs_triangles, s.max_pvs_triangles, s.pvs_bytes, per(static_cast<double>(s.pvs_bytes), s.cells));
  if (s.accuracy.empty()) return out + "No test points (--test-points 0): accuracy not measured.\n\n";
  out += "Accuracy: for test points drawn in each cell (not the samples), the share of the triangles a test point sees "
         "(its six faces together) that are missing from the cell's PVS made of its first K samples. Sample view time is "
         "the views' own time summed over cells (work, not wall time).\n\n";
  out += "| samples per cell K | test points | mean missed | max missed | pooled missed | PVS triangles / cell | sample view time (s) |\n";
  out += "|---:|---:|---:|---:|---:|---:|---:|\n";
  bench::PlotSeries mean{"mean missed", {}, {}}, max{"max missed", {}, {}}, by_time{"mean missed", {}, {}};
  for (const survey::AccuracyRow& a : s.accuracy) {
    out += fmt::format("| {} | {} | {:.4f}% | {:.4f}% | {:.4f}% | {:.0f} | {:.2f} |\n", a.samples, a.test_points,
                       100 * a.mean_missed, 100 * a.max_missed, 100 * a.pooled_missed, a.mean_pvs_triangles, a.sample_view_ms / 1000.0);
    mean.x.push_back(a.samples);
    mean.y.push_back(100 * a.mean_missed);
    max.x.push_back(a.samples);
    max.y.push_back(100 * a.max_missed);
    by_time.x.push_back(a.sample_view_ms / 1000.0);
    by_time.y.push_back(100 * a.mean_missed);
  }
  *plotted = bench::plot_png({"Sampled PVS: missed share against samples per cell", "samples per cell", "missed (%)", false, false,
                              {mean, max}},
                             dir / "pvs_accuracy.png") &&
             bench::plot_png({"Sampled PVS: missed share against run time", "sample view time (s)", "missed (%)", false, false,
                              {by_time}},
                             dir / "pvs_accuracy_time.png");
  if (*plotted) out += "\n![missed share against samples](pvs_accuracy.png)\n![missed share against time](pvs_accuracy_time.png)\n";
  return out + "\n";
}

}  // namespace

void write_survey_report(const std::filesystem::path& dir, const PreparedSurvey& prepared, const survey::SurveyResult& result) {
  const survey::SurveyPlan& plan = prepared.plan;
  const survey::SurveySummary& s = result.summary;
  std::string out = "# Visibility survey\n\n";
  out += fmt::format("- scene: `{}` ({} triangles, geometry digest {:016x})\n", prepared.scene->source.string(), plan.triangles,
                     plan.scene_hash);
  out += fmt::format("- views: {}\n", source_line(plan));
  std::string methods;
  for (const Method m : plan.methods) methods += (methods.empty() ? "" : ", ") + std::string(method_name(m));
  const std::string source = plan.exact ? "the exact visible sets" : std::string(method_name(plan.methods.front()));
  out += fmt::format("- methods: {}{}; faces and pvs from {}\n\n", methods, plan.check ? ", each checked against the ray caster" : "",
                     source);
  out += run_section(result);
  if (plan.exact) out += exact_section(s);
  out += methods_section(s, plan.exact);
  bool faces_plotted = false, pvs_plotted = true;
  out += faces_section(dir, s, source, &faces_plotted);
  if (plan.source == survey::ViewSource::Cells) out += pvs_section(dir, s, &pvs_plotted);
  if (!faces_plotted || !pvs_plotted) {
    out += "(No plots: gnuplot is not installed.)\n\n";
    fmt::print(stderr, "sightline: gnuplot not found: {}/report.md has its tables but no plots\n", dir.string());
  }
  out += "## Files\n\n"
         "Canonical (byte-identical whatever the processes, threads or interruptions): `survey.json`, `faces`, `faces.csv`, "
         "`face_areas.csv` (exact), "
         "`pvs`, `pvs.csv`, and `views.jsonl` without its `timing` fields (sorted by view index). Not canonical: this "
         "report and its plots (wall-clock figures). Formats: README, \"Surveys\".\n";
  write_text_file(dir / "report.md", out);
}

}  // namespace sightline::app
