// `sightline survey` end to end, in-process: the outputs, failures as records, refusals and errors.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "survey/id_codec.hpp"
#include "survey/survey_files.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/survey_outputs.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline::app {
namespace {

namespace fs = std::filesystem;
using sightline::testing::CliResult;
using sightline::testing::data_dir;
using sightline::testing::survey_differences;

const std::string kScene = (data_dir() / "default" / "scene.json").string();

CliResult run(std::vector<std::string> args) { return sightline::testing::run_sightline(std::move(args)); }

class SurveyCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / (std::string("sightline_survey_cli_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::vector<nlohmann::json> records(const std::string& out) const {
    std::vector<nlohmann::json> r;
    std::ifstream in(dir_ / out / "views.jsonl");
    for (std::string line; std::getline(in, line);) r.push_back(nlohmann::json::parse(line));
    return r;
  }
  fs::path dir_;
};

TEST_F(SurveyCli, SphereSurveyWritesEveryDocumentedFile) {
  const CliResult r = run({"survey", kScene, "--out", path("s"), "--views", "12", "--width", "64", "--height", "48", "--methods",
                           "zbuffer,scanline", "--check"});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"survey.json", "views.jsonl", "faces", "faces.csv", "report.md"}) EXPECT_TRUE(fs::exists(dir_ / "s" / f)) << f;
  EXPECT_FALSE(fs::exists(dir_ / "s" / "pvs"));
  const auto recs = records("s");
  ASSERT_EQ(recs.size(), 12u);
  for (std::size_t i = 0; i < recs.size(); ++i) {
    EXPECT_EQ(recs[i].at("view"), i);  // canonical order at the end
    EXPECT_EQ(recs[i].at("methods").size(), 2u);
    EXPECT_EQ(recs[i].at("methods")[1].at("method"), "scanline");
    EXPECT_EQ(recs[i].at("methods")[0].at("check").at("error"), 0);
    EXPECT_TRUE(recs[i].at("timing").contains("scanline_ms"));
  }
  const survey::FacesFile faces = survey::read_faces_file(dir_ / "s" / "faces");
  EXPECT_EQ(faces.views, 12u);
  EXPECT_EQ(faces.method, "zbuffer");
  std::uint64_t visible = 0, sum = 0;
  for (const auto& rec : recs) visible += rec.at("methods")[0].at("visible_triangles").get<std::uint64_t>();
  for (const std::uint32_t c : faces.counts) sum += c;
  EXPECT_EQ(sum, visible);  // each view adds one to every triangle it sees
  EXPECT_NE(r.out.find("12 views"), std::string::npos);
}

TEST_F(SurveyCli, CellsSurveyWritesPvsAndItsAccuracy) {
  const CliResult r = run({"survey", kScene, "--out", path("c"), "--cells", "2,1,2", "--samples-per-cell", "3", "--test-points", "2",
                           "--width", "16", "--height", "16"});
  ASSERT_EQ(r.status, 0) << r.err;
  const survey::PvsFile pvs = survey::read_pvs_file(dir_ / "c" / "pvs");
  EXPECT_EQ(pvs.sets.size(), 4u);
  EXPECT_EQ(pvs.samples_per_cell, 3u);
  // A cell's PVS is the union of what its sample views saw.
  std::vector<std::vector<std::uint32_t>> unions(4);
  for (const auto& rec : records("c")) {
    if (rec.at("kind") != "sample") continue;
    const std::vector<std::uint8_t> bytes = survey::base64_decode(rec.at("methods")[0].at("ids").get<std::string>(), "t");
    for (const std::uint32_t id : survey::decode_ids(bytes, "t")) unions[rec.at("cell").get<std::size_t>()].push_back(id);
  }
  for (std::size_t c = 0; c < 4; ++c) {
    std::sort(unions[c].begin(), unions[c].end());
    unions[c].erase(std::unique(unions[c].begin(), unions[c].end()), unions[c].end());
    EXPECT_EQ(pvs.sets[c], unions[c]) << "cell " << c;
  }
  const std::string report = [&] { std::stringstream s; s << std::ifstream(dir_ / "c" / "report.md").rdbuf(); return s.str(); }();
  EXPECT_NE(report.find("| samples per cell K |"), std::string::npos);
  EXPECT_NE(r.out.find("pvs accuracy"), std::string::npos);
}

TEST_F(SurveyCli, ThreadCountsGiveByteIdenticalFiles) {
  const std::vector<std::string> common{"survey", kScene, "--cells", "2,2,1", "--samples-per-cell", "2", "--width", "16", "--height", "16"};
  std::vector<std::string> one = common, two = common;
  one.insert(one.end(), {"--out", path("t1"), "--threads", "1"});
  two.insert(two.end(), {"--out", path("t3"), "--threads", "3"});
  ASSERT_EQ(run(one).status, 0);
  ASSERT_EQ(run(two).status, 0);
  EXPECT_EQ(survey_differences(dir_ / "t1", dir_ / "t3"), "");
}

TEST_F(SurveyCli, BadCameraLinesBecomeErrorRecordsAndTheRestGoesOn) {
  std::ofstream(path("cams.jsonl")) << R"({"eye":[6,4,6],"target":[0,0.5,0],"width":40,"height":30})" "\n"
                                    << R"({"eye":[6,4,6], "target": )" "\n"
                                    << "\n"
                                    << R"({"eye":[1,1,1],"target":[1,1,1]})" "\n"
                                    << R"({"target":[0,0,0]})" "\n"
                                    << R"({"eye":[-6,3,5],"target":[0,0.5,0]})" "\n";
  const CliResult r = run({"survey", kScene, "--out", path("k"), "--cameras", path("cams.jsonl")});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("3 of 5 views failed"), std::string::npos) << r.err;
  const auto recs = records("k");
  ASSERT_EQ(recs.size(), 5u);
  const std::vector<int> lines{1, 2, 4, 5, 6};
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(recs[i].at("line"), lines[i]);
    const bool bad = i == 1 || i == 2 || i == 3;
    ASSERT_EQ(recs[i].contains("error"), bad) << recs[i].dump();
    if (bad) {
      EXPECT_EQ(recs[i].at("error").get<std::string>().rfind(path("cams.jsonl") + ":" + std::to_string(lines[i]) + ":", 0), 0u)
          << recs[i].at("error");
    } else {
      EXPECT_GT(recs[i].at("methods")[0].at("visible_triangles").get<int>(), 0);
    }
  }
  EXPECT_EQ(recs[0].at("camera").at("width"), 40);
  EXPECT_EQ(survey::read_faces_file(dir_ / "k" / "faces").views, 2u);
  // Run again: the failures are records, so nothing is redone, and the status is the same.
  const CliResult again = run({"survey", kScene, "--out", path("k"), "--cameras", path("cams.jsonl")});
  EXPECT_EQ(again.status, 1);
  EXPECT_NE(again.out.find("5 recorded before, 0 run now"), std::string::npos) << again.out;
}

TEST_F(SurveyCli, ACameraModelSurveysEveryCameraItHoldsByName) {
  const std::string model = (sightline::testing::source_dir() / "tests/mesh/fixtures/cameras/colmap").string();
  const CliResult r = run({"survey", kScene, "--out", path("m"), "--cameras", model, "--width", "64", "--height", "48"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto recs = records("m");
  ASSERT_EQ(recs.size(), 3u);
  EXPECT_EQ(recs[0].at("name"), model + ": camera 'front.jpg'");
  EXPECT_EQ(recs[2].at("name"), model + ": camera 'top.png'");
  for (const auto& rec : recs) {
    EXPECT_EQ(rec.at("camera").at("pixel_centers"), "half") << rec.dump();
    EXPECT_EQ(rec.at("camera").at("width"), 64);
  }
  // Resumed: the same cameras, nothing to redo.
  const CliResult again = run({"survey", kScene, "--out", path("m"), "--cameras", model, "--width", "64", "--height", "48"});
  EXPECT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.out.find("3 recorded before, 0 run now"), std::string::npos) << again.out;
}

TEST_F(SurveyCli, ChangedCommandIsRefusedAndNothingIsMixed) {
  ASSERT_EQ(run({"survey", kScene, "--out", path("s"), "--views", "5", "--width", "32", "--height", "24"}).status, 0);
  const auto before = sightline::testing::canonical_survey_files(dir_ / "s");
  auto refused = [&](std::vector<std::string> args, const std::string& field) {
    const CliResult r = run(std::move(args));
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("holds a survey made with another command"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(field), std::string::npos) << r.err;
  };
  refused({"survey", kScene, "--out", path("s"), "--views", "6", "--width", "32", "--height", "24"}, "sphere_views");
  refused({"survey", kScene, "--out", path("s"), "--views", "5", "--width", "32", "--height", "24", "--methods", "zbuffer,scanline"},
          "methods");
  refused({"survey", kScene, "--out", path("s"), "--views", "5"}, "width");
  std::ofstream(path("tri.obj")) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  refused({"survey", path("tri.obj"), "--out", path("s"), "--views", "5", "--width", "32", "--height", "24"}, "scene_hash");
  EXPECT_EQ(sightline::testing::canonical_survey_files(dir_ / "s"), before);
}

// A record spliced in from another survey (same command, another scene's views) was counted as
// this one's view: each record's camera must be its view's.
TEST_F(SurveyCli, ARecordWhoseCameraIsNotItsViewsIsRefusedOnResume) {
  const std::vector<std::string> args{"survey", kScene, "--out", path("s"), "--views", "4", "--width", "16", "--height", "16"};
  ASSERT_EQ(run(args).status, 0);
  std::string journal;
  {
    std::ifstream in(dir_ / "s" / "views.jsonl");
    journal.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::size_t eye = journal.find("\"eye\":[");
  ASSERT_NE(eye, std::string::npos);
  journal.insert(eye + 7, "1");  // the first coordinate gains a leading digit: another eye
  std::ofstream(dir_ / "s" / "views.jsonl", std::ios::trunc) << journal;
  const CliResult r = run(args);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("views.jsonl:1: view "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("a record of another survey?"), std::string::npos) << r.err;
}

TEST_F(SurveyCli, FinishedSurveyRunAgainChangesNothing) {
  const std::vector<std::string> args{"survey", kScene, "--out", path("s"), "--views", "6", "--width", "32", "--height", "24"};
  ASSERT_EQ(run(args).status, 0);
  const auto before = sightline::testing::canonical_survey_files(dir_ / "s");
  const CliResult again = run(args);
  ASSERT_EQ(again.status, 0);
  EXPECT_NE(again.out.find("6 recorded before, 0 run now"), std::string::npos) << again.out;
  EXPECT_EQ(sightline::testing::canonical_survey_files(dir_ / "s"), before);
}

TEST_F(SurveyCli, UnreadableSceneIsAClearErrorAndTouchesNothing) {
  const CliResult missing = run({"survey", path("no_such.ply"), "--out", path("s"), "--views", "4"});
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("sightline: error: " + path("no_such.ply")), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(dir_ / "s"));
  const std::string bad = (data_dir() / "bad" / "scene_syntax_error.json").string();
  const CliResult syntax = run({"survey", bad, "--out", path("s"), "--views", "4"});
  EXPECT_EQ(syntax.status, 1);
  EXPECT_NE(syntax.err.find(bad), std::string::npos) << syntax.err;
  EXPECT_FALSE(fs::exists(dir_ / "s"));
  const CliResult cameras = run({"survey", kScene, "--out", path("s"), "--cameras", path("none.jsonl")});
  EXPECT_EQ(cameras.status, 1);
  EXPECT_NE(cameras.err.find(path("none.jsonl")), std::string::npos) << cameras.err;
}

TEST_F(SurveyCli, StaleBspIsAClearError) {
  std::ofstream(path("tri.obj")) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  ASSERT_EQ(run({"bsp", "build", path("tri.obj"), "-o", path("tri.bsp")}).status, 0);
  const CliResult r = run({"survey", kScene, "--out", path("s"), "--views", "3", "--methods", "zbuffer,bsp", "--bsp", path("tri.bsp")});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(path("tri.bsp")), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("stale"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "s"));
  const CliResult exact = run({"survey", kScene, "--out", path("s"), "--views", "3", "--exact", "--bsp", path("tri.bsp")});
  EXPECT_EQ(exact.status, 1);
  EXPECT_NE(exact.err.find("stale"), std::string::npos) << exact.err;
  EXPECT_FALSE(fs::exists(dir_ / "s"));
}

TEST_F(SurveyCli, ExactSurveyWritesTheExactSetsAndTheirAreas) {
  ASSERT_EQ(run({"bsp", "build", kScene, "-o", path("scene.bsp")}).status, 0);
  const CliResult r = run({"survey", kScene, "--out", path("e"), "--views", "6", "--width", "40", "--height", "30", "--exact",
                           "--check", "--bsp", path("scene.bsp")});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"survey.json", "views.jsonl", "faces", "faces.csv", "face_areas.csv", "report.md"})
    EXPECT_TRUE(fs::exists(dir_ / "e" / f)) << f;
  EXPECT_EQ(survey::read_faces_file(dir_ / "e" / "faces").method, "exact");
  std::uint64_t exact_ids = 0, pixel_ids = 0;
  for (const auto& rec : records("e")) {
    ASSERT_TRUE(rec.contains("exact"));
    exact_ids += rec.at("exact").at("visible_triangles").get<std::uint64_t>();
    pixel_ids += rec.at("methods")[0].at("visible_triangles").get<std::uint64_t>();
    // Ids without visible area only where the z-buffer's vertex snap hands it a pixel centre: `edge` pixels.
    EXPECT_LE(rec.at("methods")[0].at("only_here").get<std::uint64_t>(),
              rec.at("methods")[0].at("check").at("edge").get<std::uint64_t>());
    EXPECT_EQ(rec.at("methods")[0].at("check").at("error"), 0);
  }
  EXPECT_GT(exact_ids, pixel_ids);  // at 40x30, many triangles with visible area win no pixel centre
  const std::string report = sightline::testing::read_whole_file(dir_ / "e" / "report.md");
  EXPECT_NE(report.find("## Exact visible sets"), std::string::npos);
  EXPECT_NE(report.find("faces and pvs from the exact visible sets"), std::string::npos);
  // The same survey without --exact in this directory is another survey.
  const CliResult sampled = run({"survey", kScene, "--out", path("e"), "--views", "6", "--width", "40", "--height", "30"});
  EXPECT_EQ(sampled.status, 1);
  EXPECT_NE(sampled.err.find("exact"), std::string::npos) << sampled.err;
}

TEST_F(SurveyCli, FlagsThatDoNotGoTogetherAreUsageErrors) {
  EXPECT_EQ(run({"survey", kScene, "--out", path("s")}).status, 2);
  EXPECT_EQ(run({"survey", kScene, "--out", path("s"), "--views", "3", "--cells", "1,1,1", "--samples-per-cell", "1"}).status, 2);
  EXPECT_EQ(run({"survey", kScene, "--out", path("s"), "--views", "3", "--region", "0,0,0,1,1,1"}).status, 2);
  EXPECT_EQ(run({"survey", kScene, "--out", path("s"), "--cells", "2,2,2"}).status, 2);
  EXPECT_EQ(run({"survey", kScene, "--out", path("s"), "--cells", "2,2", "--samples-per-cell", "1"}).status, 2);
  EXPECT_EQ(run({"survey", kScene, "--out", path("s"), "--cells", "1,1,1", "--samples-per-cell", "1", "--width", "20", "--height", "10"}).status, 2);
  EXPECT_EQ(run({"survey", kScene, "--out", path("s"), "--views", "3", "--methods", "magic"}).status, 2);
  EXPECT_EQ(run({"survey", kScene, "--out", path("s"), "--views", "3", "--bsp", path("x.bsp")}).status, 2);
  EXPECT_FALSE(fs::exists(dir_ / "s"));
}

TEST_F(SurveyCli, ASurveyWhoseEveryViewFailsStillWritesItsReport) {
  std::ofstream(path("bad.jsonl")) << R"({"eye":[1,1,1],"target":[1,1,1],"width":40,"height":30})" "\n";
  const CliResult r = run({"survey", kScene, "--out", path("s"), "--cameras", path("bad.jsonl")});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("1 of 1 views failed"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("gnuplot"), std::string::npos) << r.err;  // no empty plot for it to fail on
  const std::string report = sightline::testing::read_whole_file(dir_ / "s" / "report.md");
  EXPECT_NE(report.find("No view saw a triangle"), std::string::npos) << report;
}

TEST_F(SurveyCli, ImpossibleViewCountsAreClearErrorsNotAllocations) {
  for (const char* views : {"-3", "0", "100000001", "18446744073709551615"}) {
    const CliResult r = run({"survey", kScene, "--out", path("s"), "--views", views});
    EXPECT_EQ(r.status, 2) << views;
    EXPECT_NE(r.err.find("--views"), std::string::npos) << views << ": " << r.err;
  }
  const CliResult cells =
      run({"survey", kScene, "--out", path("s"), "--cells", "1000000,1000000,1000000", "--samples-per-cell", "1000000"});
  EXPECT_EQ(cells.status, 1);
  EXPECT_NE(cells.err.find("more than the 100000000 one survey runs"), std::string::npos) << cells.err;
  EXPECT_FALSE(fs::exists(dir_ / "s"));
}

}  // namespace
}  // namespace sightline::app
