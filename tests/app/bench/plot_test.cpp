// Plots: drawn when gnuplot is there, and a message on stderr (not a silent omission) when not.
#include "app/bench/plot.hpp"

#include <cstdlib>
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
  fs::remove_all(dir);
}

TEST(Plot, WithGnuplotThePngIsWritten) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot not installed";
  const fs::path dir = sightline::testing::process_temp_path("sightline_plot_present");
  fs::create_directories(dir);
  EXPECT_TRUE(plot_png(two_points(), dir / "p.png"));
  EXPECT_GT(fs::file_size(dir / "p.png"), 100u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sightline::bench
