#include "survey/view_record.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sightline/error.hpp>

namespace sightline::survey {
namespace {

ViewRecord sample_record() {
  ViewRecord r;
  r.index = 4242;
  r.kind = ViewKind::Sample;
  r.name = "cell7/s1/-y";
  r.cell = 7;
  r.point = 1;
  r.face = 3;
  r.camera.eye = {0.1, 1.0 / 3.0, -2e-17};
  r.camera.target = {1, 2, 3};
  r.camera.fov_y_deg = 90;
  r.camera.width = r.camera.height = 64;
  r.camera.near = 1e-3;
  r.camera.far = 123.456;
  MethodResult z;
  z.method = Method::ZBuffer;
  z.ids = {0, 1, 2, 10, 11, 4000000};
  z.visible_triangles = z.ids.size();
  z.covered_pixels = 99;
  z.check = CheckCounts{1, 2, 3, 4, 2.5e-7};
  z.ms = 1.5;
  MethodResult b;
  b.method = Method::Bsp;
  b.visible_triangles = 5;
  b.covered_pixels = 98;
  b.only_here = 1;
  b.only_first = 2;
  b.ms = 2.5;
  r.methods = {z, b};
  r.ms = 4.25;
  r.reference_ms = 0.5;
  return r;
}

TEST(ViewRecord, LineRoundTripsExactly) {
  const ViewRecord r = sample_record();
  const std::string line = record_to_line(r);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const ViewRecord back = record_from_line(line, "t");
  EXPECT_EQ(record_to_line(back), line);
  EXPECT_EQ(back.camera.eye, r.camera.eye);  // doubles read back bit for bit
  EXPECT_EQ(back.methods[0].ids, r.methods[0].ids);
  EXPECT_EQ(back.methods[1].only_first, 2u);
  EXPECT_EQ(back.methods[0].check->depth_rel_max, 2.5e-7);
  EXPECT_EQ(back.face, 3);
}

TEST(ViewRecord, IdsKeyInsideAnotherStringDoesNotFoolTheParser) {
  ViewRecord r = sample_record();
  r.name = R"(cell "ids":"AAAA" \")";  // quotes inside a string are escaped in the line
  const std::string line = record_to_line(r);
  const ViewRecord back = record_from_line(line, "t");
  EXPECT_EQ(back.name, r.name);
  EXPECT_EQ(back.methods[0].ids, r.methods[0].ids);
  r.methods[0].ids.clear();
  r.methods[0].visible_triangles = 0;
  EXPECT_TRUE(record_from_line(record_to_line(r), "t").methods[0].ids.empty());
}

TEST(ViewRecord, TimingIsOneFieldApart) {
  ViewRecord a = sample_record(), b = sample_record();
  b.ms = 99;
  b.methods[1].ms = 0.01;
  b.reference_ms = 7;
  nlohmann::json ja = nlohmann::json::parse(record_to_line(a)), jb = nlohmann::json::parse(record_to_line(b));
  EXPECT_NE(ja, jb);
  ja.erase("timing");
  jb.erase("timing");
  EXPECT_EQ(ja, jb);
}

TEST(ViewRecord, ErrorRecordsHaveNoCameraNorMethods) {
  ViewRecord r;
  r.index = 3;
  r.kind = ViewKind::Camera;
  r.line = 9;
  r.name = "c.jsonl:9";
  r.error = "c.jsonl:9: missing field 'eye'";
  const std::string line = record_to_line(r);
  const nlohmann::json j = nlohmann::json::parse(line);
  EXPECT_FALSE(j.contains("camera"));
  EXPECT_FALSE(j.contains("methods"));
  EXPECT_EQ(j.at("line"), 9);
  const ViewRecord back = record_from_line(line, "t");
  EXPECT_TRUE(back.failed());
  EXPECT_EQ(back.error, r.error);
}

TEST(ViewRecord, IndexIsReadFromTheFirstField) {
  EXPECT_EQ(record_index(record_to_line(sample_record())), 4242u);
  EXPECT_EQ(record_index("{\"view\":12}"), 12u);
  EXPECT_FALSE(record_index("{\"view\":12"));
  EXPECT_FALSE(record_index("{\"kind\":1,\"view\":12}"));
  EXPECT_FALSE(record_index("{\"view\":-1,"));
}

TEST(ViewRecord, TornOrInconsistentLinesAreErrors) {
  const std::string line = record_to_line(sample_record());
  for (std::size_t cut : {std::size_t{1}, line.size() / 3, line.size() / 2, line.size() - 1})
    EXPECT_THROW(record_from_line(line.substr(0, cut), "t"), Error) << cut;
  nlohmann::json j = nlohmann::json::parse(line);
  j["methods"][0]["visible_triangles"] = 7;  // 6 ids
  EXPECT_THROW(record_from_line(j.dump(), "t"), Error);
  j = nlohmann::json::parse(line);
  j["methods"][0]["ids"] = "!!!!";
  EXPECT_THROW(record_from_line(j.dump(), "t"), Error);
  EXPECT_NO_THROW(record_from_line(j.dump(), "t", false));  // the ids are only decoded when asked for
}

}  // namespace
}  // namespace sightline::survey
