// The end of a survey: the journal sorted into its canonical order, and the reductions made from
// it alone (never from what this run happened to keep in memory), so a resumed survey ends with
// exactly the files of an uninterrupted one.
//
// Canonical (byte-identical whatever the processes, threads, chunking or interruptions): faces,
// faces.csv, face_areas.csv (exact surveys), pvs, pvs.csv, survey.json, and views.jsonl once its "timing" fields are removed (the
// lines are sorted by view index; timing is wall clock and differs from run to run).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <sightline/method.hpp>
#include <sightline/scene.hpp>

#include "survey/view_record.hpp"
#include "survey/view_set.hpp"

namespace sightline::survey {

struct MethodTotals {
  Method method = Method::ZBuffer;
  std::uint64_t views = 0;
  std::uint64_t covered_pixels = 0, visible_triangles = 0;
  std::uint64_t only_here = 0, only_first = 0;
  bool checked = false;
  CheckCounts check;  // summed (depth_rel_max: the largest)
  double ms = 0.0;    // timing, summed over views
};

// PVS accuracy with the first `samples` samples of every cell: over the test points, the share of
// the triangles a test point sees (its six faces together) that are missing from the cell's PVS.
struct AccuracyRow {
  std::uint32_t samples = 0;
  std::uint64_t test_points = 0;       // test points that saw something
  double mean_missed = 0.0;            // mean over test points of missed / seen
  double max_missed = 0.0;
  double pooled_missed = 0.0;          // all missed over all seen
  double mean_pvs_triangles = 0.0;     // PVS size per cell
  double sample_view_ms = 0.0;         // timing: the sample views' time, summed over cells
};

// An exact survey's sets, over the counted views.
struct ExactTotals {
  std::uint64_t views = 0, visible_triangles = 0;
  double visible_px2 = 0.0;          // summed over views
  double error_bound_px2_max = 0.0;  // the largest view bound
  double ms = 0.0;                   // timing, summed over views
};

struct SurveySummary {
  std::uint64_t views = 0, failed = 0;
  std::uint64_t counted_views = 0;  // views in the faces counts (ran; not test points)
  std::uint64_t test_views = 0;
  std::vector<std::string> failures;  // the first few error messages
  std::vector<MethodTotals> methods;
  double view_ms = 0.0, reference_ms = 0.0;  // timing, summed over views
  std::uint64_t journal_bytes = 0;
  std::uint64_t max_record_bytes = 0;

  std::vector<std::uint32_t> face_counts;  // per triangle: views seeing it (the faces file)
  std::uint64_t faces_seen = 0;            // triangles seen by at least one counted view

  // Exact surveys (else empty): per triangle, its visible area (pixels^2) summed over the counted
  // views and its largest in one, with the first view of that largest (face_areas.csv).
  ExactTotals exact;
  std::vector<double> area_sum;
  std::vector<float> area_max;
  std::vector<std::uint64_t> area_max_view;

  std::uint64_t cells = 0;
  std::uint64_t pvs_bytes = 0;
  double mean_pvs_triangles = 0.0;
  std::uint64_t max_pvs_triangles = 0;
  std::vector<AccuracyRow> accuracy;  // samples = 1..K (cells with test points)
};

// Sorts views.jsonl of `dir` by view index (atomically) and writes faces, faces.csv, for exact
// surveys face_areas.csv, and for cells pvs and pvs.csv. Precondition: every view of `views` is recorded. Throws Error(FileFormat, ...)
// naming the journal line for a record that does not decode (or the journal, for a view not
// recorded), and Error(FileIo, path, ...) for a file it cannot write.
SurveySummary finalize_survey(const std::filesystem::path& dir, const ViewSet& views, const Scene& scene);

}  // namespace sightline::survey
