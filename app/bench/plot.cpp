#include "app/bench/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <fstream>
#include <limits>
#include <mutex>
#include <atomic>
#include <iterator>
#include <unistd.h>

#include <sightline/error.hpp>

#include "app/output_file.hpp"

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

namespace {

namespace fs = std::filesystem;

// The plot's data for people: one row per point, the series named in the first column.
void write_plot_csv(const PlotSpec& spec, const fs::path& csv) {
  std::string text = "series," + csv_field(spec.x_label) + "," + csv_field(spec.y_label) + "\n";
  for (const PlotSeries& s : spec.series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      text += fmt::format("{},{:.10g},{:.10g}\n", csv_field(s.title), s.x[i], s.y[i]);
  app::write_text_file(csv, text);
}

// Where gnuplot's script, data and log go: SIGHTLINE_PLOT_SCRIPTS when it names a folder (kept
// there, for whoever wants to redraw a plot), else a temporary folder removed afterwards.
struct ScriptFolder {
  fs::path path;
  bool keep = false;
  ScriptFolder() {
    if (const char* dir = std::getenv("SIGHTLINE_PLOT_SCRIPTS"); dir != nullptr && *dir != '\0') {
      path = dir;
      keep = true;
      fs::create_directories(path);
      return;
    }
    static std::atomic<int> count{0};
    path = fs::temp_directory_path() / fmt::format("sightline_plot_{}_{}", ::getpid(), count++);
    fs::create_directories(path);
  }
  ~ScriptFolder() {
    std::error_code ignored;
    if (!keep) fs::remove_all(path, ignored);
  }
};

std::string read_tail(const fs::path& path, std::size_t max_bytes) {
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return text.size() > max_bytes ? text.substr(text.size() - max_bytes) : text;
}

}  // namespace

std::filesystem::path plot_csv_path(const std::filesystem::path& png) {
  return png.parent_path() / (png.stem().string() + "_plot.csv");
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

bool plot_png(const PlotSpec& spec, const std::filesystem::path& png) {
  write_plot_csv(spec, plot_csv_path(png));
  // No points (a survey whose every view failed): gnuplot would fail on an empty range.
  if (std::all_of(spec.series.begin(), spec.series.end(), [](const PlotSeries& s) { return s.x.empty(); })) return false;
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    // Said once per run, so a report with many plots does not repeat it.
    static std::once_flag said;
    std::call_once(said, [] {
      fmt::print(stderr, "sightline: gnuplot not found: the reports' plots are not drawn (install gnuplot-nox)\n");
    });
    return false;
  }
  const ScriptFolder folder;
  const std::string stem = png.stem().string();
  const fs::path data = folder.path / (stem + ".dat"), script = folder.path / (stem + ".gp"), log = folder.path / (stem + ".log");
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
  const std::string command = fmt::format("gnuplot '{}' 2>'{}'", script.string(), log.string());
  if (std::system(command.c_str()) != 0)
    throw Error(ErrorKind::FileIo, png.string(), "gnuplot failed: " + read_tail(log, 2000));
  return true;
}

}  // namespace sightline::bench
