#include "survey/survey_plan.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

#include <sightline/error.hpp>
#include "tests/support/test_paths.hpp"

namespace sightline::survey {
namespace {

SurveyPlan cells_plan() {
  SurveyPlan p;
  p.source = ViewSource::Cells;
  p.cells = {2, 3, 1};
  p.region.min = {-1, -2, -3};
  p.region.max = {1, 2, 0.5};
  p.samples_per_cell = 4;
  p.test_points = 2;
  p.seed = 99;
  p.width = p.height = 32;
  p.methods = {Method::ZBuffer, Method::Bsp};
  p.check = true;
  p.render.subpixel_bits = 10;
  p.render.cull = CullMode::Off;
  p.scene_hash = 0x0123456789abcdefull;
  p.triangles = 1234;
  p.scene_bounds = p.region;
  p.bsp_hash = 0xfedcba9876543210ull;
  return p;
}

TEST(SurveyPlan, CountsViewsOfEverySource) {
  SurveyPlan p = cells_plan();
  EXPECT_EQ(cell_count(p), 6u);
  EXPECT_EQ(view_count(p), 6u * (4 + 2) * 6);
  p.source = ViewSource::Sphere;
  p.sphere_views = 17;
  EXPECT_EQ(view_count(p), 17u);
  p.source = ViewSource::Cameras;
  p.camera_lines = {{1, "{}", ""}, {3, "{}", ""}};
  EXPECT_EQ(view_count(p), 2u);
}

TEST(SurveyPlan, JsonRoundTripKeepsEveryField) {
  const SurveyPlan p = cells_plan();
  const SurveyPlan q = plan_from_json(plan_to_json(p, true), "t");
  EXPECT_EQ(plan_difference(p, q), "");
  EXPECT_EQ(plan_to_json(q, true).dump(), plan_to_json(p, true).dump());
  EXPECT_EQ(q.region.max.z, 0.5);
  EXPECT_EQ(q.render.cull, CullMode::Off);
  EXPECT_EQ(q.methods, p.methods);
}

TEST(SurveyPlan, ExactIsWrittenOnlyWhenTrueAndOlderPlansReadAsSampled) {
  SurveyPlan p = cells_plan();
  EXPECT_FALSE(plan_to_json(p, false).contains("exact"));  // survey.json of a sampled survey is as before
  EXPECT_FALSE(plan_from_json(plan_to_json(p, false), "t").exact);
  SurveyPlan q = p;
  q.exact = true;
  EXPECT_EQ(plan_to_json(q, false).at("exact"), true);
  EXPECT_TRUE(plan_from_json(plan_to_json(q, false), "t").exact);
  EXPECT_EQ(plan_difference(p, q), "exact: false before, true now");
  q.bsp_hash = 77;  // an exact plan has the BSP tree's digest: exact is still the difference named
  EXPECT_EQ(plan_difference(q, p), "exact: true before, false now");
  nlohmann::ordered_json j = plan_to_json(q, false);
  j["exact"] = "yes";
  EXPECT_THROW(plan_from_json(j, "t"), Error);
}

TEST(SurveyPlan, DifferenceNamesTheFirstChangedField) {
  const SurveyPlan p = cells_plan();
  SurveyPlan q = p;
  q.methods = {Method::ZBuffer};
  EXPECT_EQ(plan_difference(p, q), "methods: [\"zbuffer\",\"bsp\"] before, [\"zbuffer\"] now");
  q = p;
  q.samples_per_cell = 5;
  EXPECT_NE(plan_difference(p, q).find("samples_per_cell: 4 before, 5 now"), std::string::npos);
  q = p;
  q.scene_hash ^= 1;
  EXPECT_NE(plan_difference(p, q).find("scene_hash"), std::string::npos);
  q = p;
  q.source = ViewSource::Sphere;
  q.sphere_views = 10;
  EXPECT_NE(plan_difference(p, q).find("source"), std::string::npos);
}

TEST(SurveyPlan, CameraLinesAreComparedByTheirDigest) {
  SurveyPlan p;
  p.source = ViewSource::Cameras;
  p.cameras_file = "c.jsonl";
  p.camera_lines = {{1, "a", ""}};
  p.cameras_hash = 5;
  SurveyPlan q = p;
  q.camera_lines = {{1, "b", ""}};  // same digest (as if): the lines themselves are not in survey.json
  EXPECT_EQ(plan_difference(p, q), "");
  q.cameras_hash = 6;
  EXPECT_NE(plan_difference(p, q).find("cameras_hash"), std::string::npos);
}

TEST(SurveyPlan, ValidationNamesTheField) {
  SurveyPlan p = cells_plan();
  p.width = 40;
  EXPECT_THROW(validate_plan(p), Error);
  p = cells_plan();
  p.cells[1] = 0;
  EXPECT_THROW(validate_plan(p), Error);
  p = cells_plan();
  p.region.max.x = p.region.min.x;
  try {
    validate_plan(p);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("region"), std::string::npos);
    EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument);
  }
  p = cells_plan();
  p.methods.clear();
  EXPECT_THROW(validate_plan(p), Error);
  // A region out where no scene can be (its views all failed one by one, "eye equals target").
  p = cells_plan();
  p.region.min = {1e300, 1e300, 1e300};
  p.region.max = {1e301, 1e301, 1e301};
  try {
    validate_plan(p);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("region: coordinates must be within +-1e100"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(validate_plan(cells_plan()));
}

TEST(SurveyPlan, MoreViewsThanOneSurveyRunsAreRefusedWithoutOverflow) {
  SurveyPlan p = cells_plan();
  p.cells = {1000000, 1000000, 1000000};  // 10^18 cells: times the samples, past 2^64
  p.samples_per_cell = 1000000;
  try {
    validate_plan(p);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("6e+24 views"), std::string::npos) << e.what();
  }
  p = cells_plan();
  p.cells = {1, 1, 1};
  p.samples_per_cell = static_cast<std::uint32_t>(kMaxSurveyViews / kCubeFaces);
  p.test_points = 0;
  EXPECT_NO_THROW(validate_plan(p));
  p.test_points = 1;
  EXPECT_THROW(validate_plan(p), Error);
}

TEST(SurveyPlan, BadJsonIsAnErrorNamingTheSubject) {
  nlohmann::ordered_json j = plan_to_json(cells_plan(), false);
  j.erase("methods");
  try {
    plan_from_json(j, "dir/survey.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), "dir/survey.json");
    EXPECT_EQ(e.kind(), ErrorKind::FileFormat);
    EXPECT_EQ(e.detail(), "not a survey plan: key 'methods' not found");  // without nlohmann's "[json.exception...]" tag
  }
  j = plan_to_json(cells_plan(), false);
  j["methods"] = {"zbuffer", "magic"};
  EXPECT_THROW(plan_from_json(j, "t"), Error);
}

TEST(SurveyPlan, CameraFileLinesSkipBlanksAndKeepTheirNumbers) {
  const auto path = sightline::testing::process_temp_path("sightline_survey_plan_lines") += ".jsonl";
  std::ofstream(path) << "{\"eye\":[1,2,3],\"target\":[0,0,0]}\n\n   \r\n{\"eye\":[4,5,6],\"target\":[0,0,0]}\r\nlast";
  std::uint64_t hash = 0;
  const std::vector<CameraLine> lines = read_camera_lines(path, &hash);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].line, 1u);
  EXPECT_EQ(lines[1].line, 4u);
  EXPECT_EQ(lines[1].text, "{\"eye\":[4,5,6],\"target\":[0,0,0]}");
  EXPECT_EQ(lines[2].line, 5u);
  EXPECT_NE(hash, 0u);
  std::ofstream(path) << "\n \n";
  EXPECT_THROW(read_camera_lines(path), Error);
  std::filesystem::remove(path);
  EXPECT_THROW(read_camera_lines(path), Error);
}

}  // namespace
}  // namespace sightline::survey
