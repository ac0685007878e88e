// Plots: drawn when gnuplot is there, and a message on stderr (not a silent omission) when not;
// either way the data as CSV beside it, and nothing else (gnuplot's files go elsewhere).
#include "app/bench/plot.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <vector>
#include <filesystem>
#include <gtest/gtest.h>
#include "tests/support/test_paths.hpp"

namespace sightline::bench {
namespace {

namespace fs = std::filesystem;

PlotSpec two_points() { return {"t", "x", "y", false, false, {{"s", {1, 2}, {3, 4}}}}; }

TEST(Plot, WithoutGnuplotNothingIsDrawnAndStderrSaysWhy) {
  const fs::path dir = sightline::testing::process_temp_path("sightline_plot_missing");
  fs::create_directories(dir / "empty_path");
  const std::string saved = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", (dir / "empty_path").c_str(), 1);  // no gnuplot anywhere on it
  ::testing::internal::CaptureStderr();
  const bool drawn = plot_png(two_points(), dir / "p.png");
  const std::string err = ::testing::internal::GetCapturedStderr();
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_FALSE(drawn);
  EXPECT_FALSE(fs::exists(dir / "p.png"));
  EXPECT_NE(err.find("gnuplot not found"), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(plot_csv_path(dir / "p.png")));
  fs::remove_all(dir);
}

TEST(Plot, WithGnuplotThePngIsWritten) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot not installed";
  const fs::path dir = sightline::testing::process_temp_path("sightline_plot_present");
  fs::create_directories(dir);
  EXPECT_TRUE(plot_png(two_points(), dir / "p.png"));
  EXPECT_GT(fs::file_size(dir / "p.png"), 100u);
  // The PNG and its data, nothing of gnuplot's.
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"p.png", "p_plot.csv"}));
  std::ifstream csv(plot_csv_path(dir / "p.png"));
  const std::string text((std::istreambuf_iterator<char>(csv)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "series,x,y\ns,1,3\ns,2,4\n");
  fs::remove_all(dir);
}

TEST(Plot, CsvFieldsWithCommasOrQuotesAreQuoted) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("a, b"), "\"a, b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
}

}  // namespace
}  // namespace sightline::bench
