// Plots for the bench reports, drawn by gnuplot (Debian's gnuplot-nox) from CSV data.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sightline::bench {

struct PlotSeries {
  std::string title;
  std::vector<double> x, y;
};

struct PlotSpec {
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  std::vector<PlotSeries> series;
};

// Writes <png>'s data beside it (<png>.dat) and renders it with gnuplot. Returns false (writes
// nothing, and says so on stderr once per run) when gnuplot is not installed; throws Error when
// gnuplot fails.
bool plot_png(const PlotSpec& spec, const std::filesystem::path& png);

// Least-squares slope of log(y) against log(x) (the growth exponent); NaN with fewer than 2 points.
double log_log_slope(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace sightline::bench
