#include "survey/journal.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

#include <sightline/error.hpp>

#include "survey/view_record.hpp"

namespace sightline::survey {
namespace {

namespace fs = std::filesystem;

std::string line_of(std::uint64_t index, bool failed = false) {
  ViewRecord r;
  r.index = index;
  r.name = "sphere" + std::to_string(index);
  if (failed) {
    r.error = "broken";
  } else {
    MethodResult m;
    m.ids = {static_cast<std::uint32_t>(index)};
    m.visible_triangles = 1;
    r.methods = {m};
  }
  return record_to_line(r) + "\n";
}

class Journal : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = fs::temp_directory_path() / (std::string("sightline_journal_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove(path_);
  }
  void TearDown() override { fs::remove(path_); }
  void write(const std::string& text) { std::ofstream(path_, std::ios::binary) << text; }
  std::string read() const {
    std::stringstream s;
    s << std::ifstream(path_, std::ios::binary).rdbuf();
    return s.str();
  }
  fs::path path_;
};

TEST_F(Journal, MissingFileIsEmpty) {
  const JournalScan scan = scan_journal(path_, 5);
  EXPECT_EQ(scan.records, 0u);
  EXPECT_EQ(scan.done, std::vector<bool>(5, false));
}

TEST_F(Journal, TornLastLineIsIgnoredAndCutBeforeAppending) {
  const std::string a = line_of(3), b = line_of(1, true), c = line_of(0);
  for (std::size_t cut = 0; cut < c.size(); ++cut) {  // killed after any byte of the last record
    write(a + b + c.substr(0, cut));
    const JournalScan scan = scan_journal(path_, 4);
    EXPECT_EQ(scan.records, 2u);
    EXPECT_EQ(scan.failed, 1u);
    EXPECT_EQ(scan.done, (std::vector<bool>{false, true, false, true}));
    EXPECT_EQ(scan.valid_bytes, a.size() + b.size());
    EXPECT_EQ(scan.torn_bytes, cut);
    {
      JournalWriter writer(path_, scan.valid_bytes);
      writer.append(c);
    }
    ASSERT_EQ(read(), a + b + c);
  }
}

TEST_F(Journal, DamageInsideIsAnErrorNamingTheLine) {
  write(line_of(0) + "{\"view\":1,\"kind\":\"sphere\"}\n" + line_of(2));
  try {
    scan_journal(path_, 3);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), path_.string() + ":2");
    EXPECT_EQ(e.kind(), ErrorKind::FileFormat);
  }
  // A line that is no JSON: the parser's column, without its internal tag.
  write(line_of(0) + "{\"view\": 1, garbage\n");
  try {
    scan_journal(path_, 3);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), path_.string() + ":2");
    EXPECT_NE(std::string(e.what()).find("not a JSON record: column 13: syntax error"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("json.exception"), std::string::npos) << e.what();
  }
  write(line_of(0) + line_of(0));
  EXPECT_THROW(scan_journal(path_, 3), Error);  // recorded twice
  write(line_of(7));
  EXPECT_THROW(scan_journal(path_, 3), Error);  // beyond the survey
}

TEST_F(Journal, MappedFileSeesTheWholeFile) {
  write("abc\ndef");
  const MappedFile file(path_);
  EXPECT_EQ(file.text(), "abc\ndef");
  write("");
  EXPECT_EQ(MappedFile(path_).text(), "");
}

}  // namespace
}  // namespace sightline::survey
