#include "survey/view_record.hpp"

#include <gtest/gtest.h>
#include <limits>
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

ViewRecord exact_record() {
  ViewRecord r = sample_record();
  ExactResult e;
  e.ids = {0, 1, 2, 10, 11, 12, 4000000};
  e.areas_px2 = {0.5f, 1e-12f, 3.25f, 1.0f, 7e-30f, 2.0f, 0.125f};
  e.visible_triangles = e.ids.size();
  e.visible_px2 = 6.875000000001;
  e.error_bound_px2 = 4.4e-6;
  e.ms = 12.5;
  r.exact = e;
  r.methods[0].only_here = 0;
  r.methods[0].only_first = 1;  // 12 has area but wins no pixel centre
  return r;
}

TEST(ViewRecord, ExactSetRoundTripsWithItsAreasBitForBit) {
  const ViewRecord r = exact_record();
  const std::string line = record_to_line(r);
  const nlohmann::json j = nlohmann::json::parse(line);
  ASSERT_TRUE(j.contains("exact"));
  EXPECT_FALSE(j.at("methods")[0].contains("ids"));  // the exact set is the one faces and pvs count
  EXPECT_EQ(j.at("methods")[0].at("only_first"), 1);
  EXPECT_EQ(j.at("timing").at("exact_ms"), 12.5);
  const ViewRecord back = record_from_line(line, "t");
  ASSERT_TRUE(back.exact);
  EXPECT_EQ(back.exact->ids, r.exact->ids);
  EXPECT_EQ(back.exact->areas_px2, r.exact->areas_px2);
  EXPECT_EQ(back.exact->visible_px2, r.exact->visible_px2);
  EXPECT_EQ(back.exact->error_bound_px2, 4.4e-6);
  EXPECT_EQ(counted_ids(back), r.exact->ids);
  EXPECT_TRUE(back.methods[0].ids.empty());
  EXPECT_EQ(record_to_line(back), line);
  EXPECT_EQ(counted_ids(sample_record()), sample_record().methods[0].ids);
  const ViewRecord counts_only = record_from_line(line, "t", false);
  EXPECT_TRUE(counts_only.exact->ids.empty() && counts_only.exact->areas_px2.empty());
  EXPECT_EQ(counts_only.exact->visible_triangles, 7u);
}

TEST(ViewRecord, BrokenExactSetsAreErrors) {
  // The writer does not validate, so it makes the broken lines: an area short, a negative area, a NaN.
  ViewRecord r = exact_record();
  r.exact->areas_px2.pop_back();
  EXPECT_THROW(record_from_line(record_to_line(r), "t"), Error);
  for (const float bad : {-1.0f, 0.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    r = exact_record();
    r.exact->areas_px2[2] = bad;
    try {
      record_from_line(record_to_line(r), "views.jsonl:3");
      FAIL() << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.subject(), "views.jsonl:3");
      EXPECT_NE(e.detail().find("not a positive number"), std::string::npos) << e.detail();
    }
  }
  const nlohmann::ordered_json good = nlohmann::ordered_json::parse(record_to_line(exact_record()));
  nlohmann::ordered_json j = good;
  j["exact"]["visible_triangles"] = 8;
  EXPECT_THROW(record_from_line(j.dump(), "t"), Error);
  j = nlohmann::ordered_json::parse(record_to_line(sample_record()));
  j["methods"][0]["areas"] = "AACAPw==";
  EXPECT_NO_THROW(record_from_line(record_to_line(sample_record()), "t"));
  EXPECT_THROW(record_from_line(j.dump(), "t"), Error);  // areas without an exact set
}

}  // namespace
}  // namespace sightline::survey
