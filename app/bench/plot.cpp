#include "app/bench/plot.hpp"

#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <fstream>
#include <limits>
#include <mutex>

#include <sightline/error.hpp>

namespace sightline::bench {

double log_log_slope(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (!(x[i] > 0) || !(y[i] > 0)) continue;
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
    ++n;
  }
  if (n < 2) return std::numeric_limits<double>::quiet_NaN();
  const double nn = static_cast<double>(n);
  const double denominator = nn * sxx - sx * sx;
  return denominator == 0 ? std::numeric_limits<double>::quiet_NaN() : (nn * sxy - sx * sy) / denominator;
}

bool plot_png(const PlotSpec& spec, const std::filesystem::path& png) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    // Said once per run, so a report with many plots does not repeat it.
    static std::once_flag said;
    std::call_once(said, [] {
      fmt::print(stderr, "sightline: gnuplot not found: the reports' plots are not drawn (install gnuplot-nox)\n");
    });
    return false;
  }
  const std::filesystem::path data = png.string() + ".dat", script = png.string() + ".gp";
  {
    std::ofstream out(data);
    for (const PlotSeries& s : spec.series) {
      out << "# " << s.title << "\n";
      for (std::size_t i = 0; i < s.x.size(); ++i) out << fmt::format("{:.10g} {:.10g}\n", s.x[i], s.y[i]);
      out << "\n\n";  // gnuplot data blocks: one index per series
    }
  }
  {
    std::ofstream out(script);
    out << "set terminal pngcairo size 960,640 noenhanced\n";
    out << "set output '" << png.string() << "'\n";
    out << "set title '" << spec.title << "'\nset xlabel '" << spec.x_label << "'\nset ylabel '" << spec.y_label << "'\n";
    if (spec.log_x) out << "set logscale x\n";
    if (spec.log_y) out << "set logscale y\n";
    out << "set key outside right\nset grid\nplot ";
    for (std::size_t i = 0; i < spec.series.size(); ++i)
      out << (i ? ", " : "") << "'" << data.string() << "' index " << i << " with linespoints title '" << spec.series[i].title << "'";
    out << "\n";
  }
  const std::string command = fmt::format("gnuplot '{}' 2>'{}.log'", script.string(), png.string());
  if (std::system(command.c_str()) != 0) throw Error(png.string(), "gnuplot failed (see " + png.string() + ".log)");
  return true;
}

}  // namespace sightline::bench
