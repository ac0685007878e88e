// finalize_survey on a hand-made journal of a tiny cells plan: the reductions against the sets
// worked out by hand.
#include "survey/finalize.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>
#include <map>
#include <random>
#include <sstream>

#include <sightline/error.hpp>

#include "survey/survey_dir.hpp"
#include "survey/survey_files.hpp"
#include "tests/support/scene_builder.hpp"

namespace sightline::survey {
namespace {

namespace fs = std::filesystem;

Scene ten_triangles() {
  std::vector<glm::dvec3> v;
  std::vector<Triangle> t;
  for (std::uint32_t i = 0; i < 10; ++i) {
    const double x = i;
    v.insert(v.end(), {{x, 0, 0}, {x + 1, 0, 0}, {x, 1, 0}});
    t.push_back({3 * i, 3 * i + 1, 3 * i + 2});
  }
  return testing::scene_from_triangles(v, t);
}

SurveyPlan tiny_plan(const Scene& scene) {
  SurveyPlan p;
  p.source = ViewSource::Cells;
  p.cells = {2, 1, 1};
  p.samples_per_cell = 2;
  p.test_points = 1;
  p.width = p.height = 8;
  bind_plan_to_scene(p, scene, 0);
  p.region.min.z -= 1;  // the scene is flat: give the cells some depth
  p.region.max.z += 1;
  return p;
}

// ids per (cell, point, face); everything else sees nothing.
const std::map<std::array<int, 3>, std::vector<std::uint32_t>> kSeen{
    {{0, 0, 0}, {0, 1}}, {{0, 1, 0}, {2}}, {{0, 1, 3}, {1, 3}}, {{0, 2, 1}, {0, 2, 3, 4}},
    {{1, 0, 2}, {5, 6}}, {{1, 2, 0}, {5}}, {{1, 2, 4}, {6, 7}}};

class Finalize : public ::testing::Test {
 protected:
  void SetUp() override {
    // One directory per process: CTest runs this fixture's tests at once, each in its own process.
    dir_ = fs::temp_directory_path() / ("sightline_finalize_test-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Writes the journal in a shuffled (finishing) order.
  void write_journal(const ViewSet& views, std::uint64_t seed) {
    std::vector<std::string> lines;
    for (std::uint64_t i = 0; i < views.size(); ++i) {
      const ViewSpec v = views.view(i);
      ViewRecord r;
      r.index = i;
      r.kind = v.kind;
      r.name = v.name;
      r.cell = v.cell;
      r.point = v.point;
      r.face = v.face;
      r.camera = v.camera;
      MethodResult m;
      const auto it = kSeen.find({static_cast<int>(v.cell), static_cast<int>(v.point), v.face});
      if (it != kSeen.end()) m.ids = it->second;
      m.visible_triangles = m.ids.size();
      r.methods = {m};
      r.ms = 1.0 + static_cast<double>(v.point);  // sample 0: 1 ms a view, sample 1: 2 ms
      lines.push_back(record_to_line(r) + "\n");
    }
    std::shuffle(lines.begin(), lines.end(), std::mt19937_64(seed));
    std::ofstream out(dir_ / kJournalFile, std::ios::binary);
    for (const std::string& l : lines) out << l;
  }

  fs::path dir_;
};

TEST_F(Finalize, ReductionsMatchTheSetsWorkedByHand) {
  const Scene scene = ten_triangles();
  const ViewSet views(tiny_plan(scene));
  write_journal(views, 1);
  const SurveySummary s = finalize_survey(dir_, views, scene);

  // Faces: sample views only (the test points measure, they are not part of the survey).
  EXPECT_EQ(s.face_counts, (std::vector<std::uint32_t>{1, 2, 1, 1, 0, 1, 1, 0, 0, 0}));
  EXPECT_EQ(s.counted_views, 2u * 2 * 6);
  EXPECT_EQ(s.test_views, 2u * 6);
  EXPECT_EQ(read_faces_file(dir_ / kFacesFile).counts, s.face_counts);

  // PVS: the union over each cell's samples.
  const PvsFile pvs = read_pvs_file(dir_ / kPvsFile);
  EXPECT_EQ(pvs.sets, (std::vector<std::vector<std::uint32_t>>{{0, 1, 2, 3}, {5, 6}}));

  // Accuracy. Cell 0's test point sees {0,2,3,4}: with sample 0 ({0,1}) 3 of 4 are missing, with
  // both samples ({0,1,2,3}) 1 of 4. Cell 1's sees {5,6,7}: 1 of 3 missing either way.
  ASSERT_EQ(s.accuracy.size(), 2u);
  EXPECT_EQ(s.accuracy[0].samples, 1u);
  EXPECT_EQ(s.accuracy[0].test_points, 2u);
  EXPECT_DOUBLE_EQ(s.accuracy[0].mean_missed, (0.75 + 1.0 / 3.0) / 2);
  EXPECT_DOUBLE_EQ(s.accuracy[0].max_missed, 0.75);
  EXPECT_DOUBLE_EQ(s.accuracy[0].pooled_missed, 4.0 / 7.0);
  EXPECT_DOUBLE_EQ(s.accuracy[0].mean_pvs_triangles, 2.0);
  EXPECT_DOUBLE_EQ(s.accuracy[1].mean_missed, (0.25 + 1.0 / 3.0) / 2);
  EXPECT_DOUBLE_EQ(s.accuracy[1].max_missed, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.accuracy[1].pooled_missed, 2.0 / 7.0);
  EXPECT_DOUBLE_EQ(s.accuracy[1].mean_pvs_triangles, 3.0);
  // Time with K samples: every cell's sample views of points < K (6 faces, 1 and 2 ms).
  EXPECT_DOUBLE_EQ(s.accuracy[0].sample_view_ms, 2 * 6 * 1.0);
  EXPECT_DOUBLE_EQ(s.accuracy[1].sample_view_ms, 2 * 6 * 3.0);

  // The journal is now in index order.
  std::ifstream in(dir_ / kJournalFile);
  std::uint64_t expected = 0;
  for (std::string line; std::getline(in, line); ++expected) ASSERT_EQ(record_index(line), expected);
  EXPECT_EQ(expected, views.size());
}

TEST_F(Finalize, FinishingOrderDoesNotChangeAnyFile) {
  const Scene scene = ten_triangles();
  const ViewSet views(tiny_plan(scene));
  std::map<std::string, std::vector<std::uint8_t>> first;
  for (std::uint64_t seed : {1, 2, 3}) {
    write_journal(views, seed);
    finalize_survey(dir_, views, scene);
    for (const char* name : {kJournalFile, kFacesFile, kFacesCsvFile, kPvsFile, kPvsCsvFile}) {
      const std::vector<std::uint8_t> bytes = read_file_bytes(dir_ / name);
      if (seed == 1) first[name] = bytes;
      EXPECT_EQ(bytes, first[name]) << name << " with seed " << seed;
    }
  }
}

TEST_F(Finalize, AMissingViewIsAnErrorNotAShortResult) {
  const Scene scene = ten_triangles();
  const ViewSet views(tiny_plan(scene));
  write_journal(views, 1);
  std::stringstream all;
  all << std::ifstream(dir_ / kJournalFile).rdbuf();
  std::string text = all.str();
  text.erase(0, text.find('\n') + 1);  // drop one record
  std::ofstream(dir_ / kJournalFile, std::ios::binary) << text;
  try {
    finalize_survey(dir_, views, scene);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is not recorded yet"), std::string::npos) << e.what();
    EXPECT_EQ(e.kind(), ErrorKind::FileFormat);
  }
}

}  // namespace
}  // namespace sightline::survey
