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

// A plot is its PNG with its data beside it as CSV (plot_csv_path: series, x, y). The CSV is always
// written; the PNG is drawn by gnuplot, whose script, data and log go to a temporary folder (or
// to SIGHTLINE_PLOT_SCRIPTS when that names a folder, and are kept there). Returns false (and says
// so on stderr once per run) when gnuplot is not installed or no series has a point; throws Error(FileIo, png, ...) when
// gnuplot fails, with the end of its log.
bool plot_png(const PlotSpec& spec, const std::filesystem::path& png);

// <dir>/<stem>_plot.csv for <dir>/<stem>.png (apart from the reports' own CSV tables).
std::filesystem::path plot_csv_path(const std::filesystem::path& png);

// `text` as one CSV field (quoted when it holds a comma, a quote or a newline).
std::string csv_field(const std::string& text);

// Least-squares slope of log(y) against log(x) (the growth exponent); NaN with fewer than 2 points.
double log_log_slope(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace sightline::bench
