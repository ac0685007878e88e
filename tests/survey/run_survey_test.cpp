// Whole surveys of the default scene on this machine's threads: the result does not depend on the
// thread count, holds what the renderer sees, and a survey cut off anywhere and resumed ends with
// the files of an uninterrupted one.
#include "survey/run_survey.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <random>
#include <span>
#include <sstream>

#include <sightline/error.hpp>
#include <sightline/visibility.hpp>

#include "survey/survey_dir.hpp"
#include "survey/survey_files.hpp"
#include "survey/view_set.hpp"
#include "tests/support/survey_outputs.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline::survey {
namespace {

namespace fs = std::filesystem;

const Renderer& default_renderer() {
  static const Renderer renderer(load_scene(testing::data_dir() / "default" / "scene.json"));
  return renderer;
}

SurveyPlan cells_plan() {
  SurveyPlan p;
  p.source = ViewSource::Cells;
  p.cells = {2, 1, 2};
  p.samples_per_cell = 2;
  p.test_points = 1;
  p.width = p.height = 24;
  bind_plan_to_scene(p, default_renderer().scene(), 0);
  return p;
}

SurveyPlan sphere_plan() {
  SurveyPlan p;
  p.sphere_views = 24;
  p.width = 48;
  p.height = 36;
  bind_plan_to_scene(p, default_renderer().scene(), 0);
  return p;
}

std::string read_text(const fs::path& path) {
  std::stringstream s;
  s << std::ifstream(path, std::ios::binary).rdbuf();
  return s.str();
}

using testing::canonical_survey_files;

class RunSurvey : public ::testing::Test {
 protected:
  void SetUp() override {
    base_ = fs::temp_directory_path() / (std::string("sightline_run_survey_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(base_);
  }
  void TearDown() override { fs::remove_all(base_); }
  fs::path dir(const std::string& name) const { return base_ / name; }
  fs::path base_;
};

TEST_F(RunSurvey, ThreadCountDoesNotChangeTheFiles) {
  const SurveyPlan plan = cells_plan();
  const SurveyResult one = run_survey(default_renderer(), plan, dir("one"), 1);
  const SurveyResult three = run_survey(default_renderer(), plan, dir("three"), 3);
  EXPECT_EQ(one.run.run, view_count(plan));
  EXPECT_EQ(three.run.threads, 3);
  const auto a = canonical_survey_files(dir("one")), b = canonical_survey_files(dir("three"));
  EXPECT_EQ(a.size(), 6u);
  for (const auto& [name, text] : a) EXPECT_TRUE(text == b.at(name)) << name << " differs";
}

TEST_F(RunSurvey, RecordsHoldWhatTheRendererSees) {
  const SurveyPlan plan = sphere_plan();
  const SurveyResult result = run_survey(default_renderer(), plan, dir("s"), 2);
  const ViewSet views(plan);
  std::ifstream in(dir("s") / kJournalFile);
  std::vector<std::uint32_t> counts(plan.triangles, 0);
  std::uint64_t i = 0;
  for (std::string line; std::getline(in, line); ++i) {
    const ViewRecord r = record_from_line(line, "t");
    ASSERT_EQ(r.index, i);
    RenderOptions options;
    options.color = false;
    const Frame frame = default_renderer().render(views.view(i).camera, Method::ZBuffer, options).frame;
    const std::vector<std::uint32_t> expected = visible_triangles(frame);
    EXPECT_EQ(r.methods.front().ids, expected) << "view " << i;
    EXPECT_EQ(r.methods.front().covered_pixels, covered_pixels(frame));
    for (const std::uint32_t id : expected) ++counts[id];
  }
  EXPECT_EQ(i, plan.sphere_views);
  EXPECT_EQ(read_faces_file(dir("s") / kFacesFile).counts, counts);
  EXPECT_EQ(result.summary.face_counts, counts);
}

TEST_F(RunSurvey, ResumedAfterACutAnywhereEndsAsUninterrupted) {
  const SurveyPlan plan = cells_plan();
  run_survey(default_renderer(), plan, dir("whole"), 2);
  const auto expected = canonical_survey_files(dir("whole"));
  // The journal as a run might have left it: records in some finishing order, cut at any byte.
  std::vector<std::string> lines;
  {
    std::ifstream in(dir("whole") / kJournalFile);
    for (std::string line; std::getline(in, line);) lines.push_back(line + "\n");
  }
  std::shuffle(lines.begin(), lines.end(), std::mt19937_64(5));
  std::string journal;
  for (const std::string& l : lines) journal += l;
  std::mt19937_64 rng(11);
  std::vector<std::size_t> cuts{0, 1, lines.front().size(), lines.front().size() + 1, journal.size() - 1, journal.size()};
  for (int k = 0; k < 4; ++k) cuts.push_back(rng() % journal.size());
  for (const std::size_t cut : cuts) {
    const fs::path d = dir("cut" + std::to_string(cut));
    fs::create_directories(d);
    fs::copy_file(dir("whole") / kPlanFile, d / kPlanFile);
    std::ofstream(d / kJournalFile, std::ios::binary) << journal.substr(0, cut);
    const SurveyResult r = run_survey(default_renderer(), plan, d, 2);
    const std::uint64_t complete = static_cast<std::uint64_t>(std::count(journal.begin(), journal.begin() + static_cast<std::ptrdiff_t>(cut), '\n'));
    EXPECT_EQ(r.run.recorded_before, complete);
    EXPECT_EQ(r.run.run, view_count(plan) - complete);
    const auto got = canonical_survey_files(d);
    for (const auto& [name, text] : expected) EXPECT_TRUE(text == got.at(name)) << name << " differs after a cut at byte " << cut;
  }
}

TEST_F(RunSurvey, CancelledSurveyKeepsItsJournalAndResumes) {
  // Views slow enough (a check each) that the first progress report comes before the end.
  SurveyPlan plan = sphere_plan();
  plan.sphere_views = 100;
  plan.width = 240;
  plan.height = 180;
  plan.check = true;
  EXPECT_THROW(run_survey(default_renderer(), plan, dir("cancelled"), 1, [&](std::uint64_t, std::uint64_t) { return false; }),
               Cancelled);
  const JournalScan scan = scan_journal(dir("cancelled") / kJournalFile, view_count(plan));
  EXPECT_LT(scan.records, view_count(plan));
  const SurveyResult resumed = run_survey(default_renderer(), plan, dir("cancelled"), 2);
  EXPECT_EQ(resumed.run.recorded_before, scan.records);
  run_survey(default_renderer(), plan, dir("whole"), 2);
  EXPECT_EQ(canonical_survey_files(dir("cancelled")), canonical_survey_files(dir("whole")));
}

TEST_F(RunSurvey, AnotherPlanInTheSameDirectoryIsRefused) {
  run_survey(default_renderer(), sphere_plan(), dir("s"), 1);
  const std::string before = read_text(dir("s") / kJournalFile);
  SurveyPlan other = sphere_plan();
  other.methods = {Method::ZBuffer, Method::Scanline};
  try {
    run_survey(default_renderer(), other, dir("s"), 1);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), (dir("s") / kPlanFile).string());
    EXPECT_NE(e.detail().find("methods"), std::string::npos) << e.detail();
    EXPECT_EQ(e.kind(), ErrorKind::FileStale);
  }
  EXPECT_EQ(read_text(dir("s") / kJournalFile), before);  // nothing lost, nothing mixed in
}

TEST_F(RunSurvey, CheckedSurveyCountsTheClasses) {
  SurveyPlan plan = sphere_plan();
  plan.sphere_views = 4;
  plan.methods = {Method::ZBuffer, Method::Scanline};
  plan.check = true;
  const SurveyResult r = run_survey(default_renderer(), plan, dir("c"), 2);
  ASSERT_EQ(r.summary.methods.size(), 2u);
  for (const MethodTotals& m : r.summary.methods) {
    EXPECT_TRUE(m.checked);
    EXPECT_EQ(m.check.error, 0u);
    EXPECT_GT(m.check.agree, 0u);
    EXPECT_EQ(m.check.agree + m.check.edge + m.check.depth_tie + m.check.error, 4u * 48 * 36);
  }
}

// Exact sets: each record holds what the exact visible_faces gives its camera (ids, and areas to
// float32), the pixel-centre set of every method is inside it, and the files do not depend on
// the thread count.
TEST_F(RunSurvey, ExactSurveyRecordsTheExactSetsAndTheirAreas) {
  SurveyPlan plan = sphere_plan();
  plan.sphere_views = 8;
  plan.exact = true;
  plan.check = true;
  plan.methods = {Method::ZBuffer, Method::Scanline};
  const SurveyResult result = run_survey(default_renderer(), plan, dir("e"), 2);
  const ViewSet views(plan);
  std::ifstream in(dir("e") / kJournalFile);
  std::vector<std::uint32_t> counts(plan.triangles, 0);
  std::vector<double> sums(plan.triangles, 0.0);
  std::uint64_t i = 0, only_exact = 0;
  for (std::string line; std::getline(in, line); ++i) {
    const ViewRecord r = record_from_line(line, "t");
    ASSERT_TRUE(r.exact) << "view " << i;
    const Camera camera = views.view(i).camera;
    FaceVisibilityOptions exact;
    exact.mode = FaceMode::Exact;
    exact.per_view = true;
    const FaceVisibility truth = visible_faces(default_renderer(), std::span<const Camera>(&camera, 1), exact);
    ASSERT_EQ(r.exact->ids, truth.per_view[0]) << "view " << i;
    double covered = 0.0;
    for (std::size_t k = 0; k < r.exact->ids.size(); ++k) {
      EXPECT_EQ(r.exact->areas_px2[k], static_cast<float>(truth.per_view_area[0][k]));
      covered += truth.per_view_area[0][k];
      ++counts[r.exact->ids[k]];
      sums[r.exact->ids[k]] += r.exact->areas_px2[k];
    }
    EXPECT_EQ(r.exact->visible_px2, covered);
    EXPECT_EQ(r.exact->error_bound_px2, truth.error_bound_px2[0]);
    // Total visible area is the covered image area (the frame's pixel count, to within its edges).
    EXPECT_NEAR(r.exact->visible_px2, static_cast<double>(r.methods[0].covered_pixels), 0.1 * r.exact->visible_px2 + 20);
    for (const MethodResult& m : r.methods) {
      // An id a method shows that has no visible area comes from its vertex snapping (subpixel
      // bits) handing it a pixel centre within the snap of an edge: the check's `edge` class.
      ASSERT_TRUE(m.check);
      EXPECT_EQ(m.check->error, 0u);
      EXPECT_LE(m.only_here, m.check->edge) << method_name(m.method) << " shows an id with no visible area, view " << i;
      EXPECT_EQ(m.only_first, r.exact->ids.size() - m.visible_triangles);
    }
    only_exact += r.methods[0].only_first;
  }
  EXPECT_EQ(i, plan.sphere_views);
  EXPECT_GT(only_exact, 0u);  // at 48x36 many triangles with visible area win no pixel centre
  const FacesFile faces = read_faces_file(dir("e") / kFacesFile);
  EXPECT_EQ(faces.method, "exact");
  EXPECT_EQ(faces.counts, counts);
  EXPECT_EQ(result.summary.area_sum, sums);
  EXPECT_EQ(result.summary.exact.views, plan.sphere_views);
  // face_areas.csv: one row per triangle seen, its views and summed area.
  std::ifstream csv(dir("e") / kFaceAreasCsvFile);
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header, "triangle,views,area_sum_px2,area_max_px2,area_max_view");
  std::uint64_t rows = 0;
  while (std::getline(csv, row)) {
    std::stringstream fields(row);
    std::uint64_t t = 0, n = 0;
    double sum = 0;
    char comma = 0;
    fields >> t >> comma >> n >> comma >> sum;
    ASSERT_LT(t, counts.size());
    EXPECT_EQ(n, counts[t]);
    EXPECT_NEAR(sum, sums[t], 1e-8 * sums[t]);
    ++rows;
  }
  EXPECT_EQ(rows, result.summary.faces_seen);

  run_survey(default_renderer(), plan, dir("one"), 1);
  EXPECT_EQ(canonical_survey_files(dir("one")), canonical_survey_files(dir("e")));
}

// Cells with exact sets: each cell's PVS holds its sampled PVS (an exact set holds every id that
// wins an exact pixel centre), and a survey cut off midway resumes to the same files. With 16
// subpixel bits the z-buffer's vertex snap is 1/65536 px; at the default 8 a pixel centre within
// the snap of an edge can go to a triangle with no exact visible area (q3_20kdm2, 64 samples in
// 192 cells: 1,431 such ids of 352k; each disappears at 12 bits).
TEST_F(RunSurvey, ExactPvsHoldsTheSampledOneAndResumes) {
  SurveyPlan sampled = cells_plan();
  sampled.render.subpixel_bits = 16;
  SurveyPlan exact = sampled;
  exact.exact = true;
  run_survey(default_renderer(), sampled, dir("sampled"), 2);
  const SurveyResult whole = run_survey(default_renderer(), exact, dir("exact"), 2);
  const PvsFile a = read_pvs_file(dir("sampled") / kPvsFile), b = read_pvs_file(dir("exact") / kPvsFile);
  ASSERT_EQ(a.sets.size(), b.sets.size());
  std::uint64_t larger = 0;
  for (std::size_t c = 0; c < a.sets.size(); ++c) {
    EXPECT_TRUE(std::includes(b.sets[c].begin(), b.sets[c].end(), a.sets[c].begin(), a.sets[c].end())) << "cell " << c;
    larger += b.sets[c].size() > a.sets[c].size();
  }
  EXPECT_GT(larger, 0u);
  EXPECT_FALSE(whole.summary.accuracy.empty());

  const std::string journal = read_text(dir("exact") / kJournalFile);
  const std::size_t cut = journal.size() / 2;
  fs::create_directories(dir("cut"));
  fs::copy_file(dir("exact") / kPlanFile, dir("cut") / kPlanFile);
  std::ofstream(dir("cut") / kJournalFile, std::ios::binary) << journal.substr(0, cut);
  const SurveyResult resumed = run_survey(default_renderer(), exact, dir("cut"), 2);
  EXPECT_GT(resumed.run.recorded_before, 0u);
  EXPECT_EQ(canonical_survey_files(dir("cut")), canonical_survey_files(dir("exact")));
  // The sampled survey's directory refuses the exact plan, naming the field.
  try {
    run_survey(default_renderer(), exact, dir("sampled"), 1);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(e.detail().find("exact"), std::string::npos) << e.detail();
  }
}

}  // namespace
}  // namespace sightline::survey
