#include "app/scene_input.hpp"
#include "app/bench/umbrella_report.hpp"
#include "core/clock.hpp"

#include <chrono>
#include <ctime>
#include <fmt/format.h>
#include <fstream>

#include "app/bench/aa_bench.hpp"
#include "app/bench/bsp_knobs_bench.hpp"
#include "app/bench/depth_format_bench.hpp"
#include "app/bench/machine_description.hpp"
#include "app/bench/subpixel_bench.hpp"
#include "app/output_file.hpp"
#include <sightline/scene.hpp>

namespace sightline::bench {
namespace {

using Clock = StageClock;

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return one.empty() ? "unknown" : fmt::format("{} / {} / {} (1, 5, 15 min)", one, five, fifteen);
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  return text;
}

// Runs one section, timing it and saying so on stderr.
template <class F>
std::string section(const char* name, F&& run) {
  fmt::print(stderr, "sightline bench: {} ...\n", name);
  const auto start = Clock::now();
  std::string md = run();
  const double s = std::chrono::duration<double>(Clock::now() - start).count();
  fmt::print(stderr, "sightline bench: {} done in {:.1f} s\n", name, s);
  return md + fmt::format("\n(section measured in {:.1f} s)\n\n", s);
}

}  // namespace

std::filesystem::path run_umbrella_bench(const UmbrellaOptions& options) {
  const std::filesystem::path& dir = options.out;
  const std::string bsp_scene = options.bsp_scene.empty() ? options.scene : options.bsp_scene;
  const bool q = options.quick;
  // Refuse a bad scene before minutes of the other sections are spent.
  (void)app::load_input_scene(options.scene);
  if (bsp_scene != options.scene) (void)app::load_input_scene(bsp_scene);
  std::filesystem::create_directories(dir);
  std::string md = fmt::format(
      "# Sightline: run time against error, every knob\n\n"
      "Machine: {}.\n\nLoad average at the start: {}. Started {}. Mode: {}. Every row below was measured in this run; "
      "compare rows within a table (the machine may be shared), not against other runs.\n\n"
      "Reproduce: `sightline bench --scene {} --bsp-scene {} --repeat {}{} --out {}`\n\n",
      describe_machine(), load_average(), utc_now(), q ? "quick (small images, few settings)" : "full", options.scene, bsp_scene,
      options.repeat, q ? " --quick" : "", dir.string());

  md += section("anti-aliasing", [&] {
    AaBenchOptions aa;
    aa.scene = options.scene;
    aa.bsp_file = (dir / "aa_scene.bsp").string();  // the exact coverage's tree, kept with the report
    aa.width = q ? 96 : 320;
    aa.height = q ? 54 : 180;
    aa.samples = q ? std::vector<int>{1, 4, 16} : std::vector<int>{1, 4, 16, 64, 256};
    aa.repeat = options.repeat;
    return write_aa_report(run_aa_bench(aa), aa, dir);
  });
  md += section("sub-pixel bits", [&] {
    SubpixelBenchOptions s;
    s.scene = options.scene;
    if (q) s.bits = {2, 8, 16}, s.views = 1, s.width = 320, s.height = 180;
    s.repeat = options.repeat;
    return write_subpixel_section(run_subpixel_bench(s), s, dir);
  });
  md += section("depth formats", [&] {
    DepthFormatBenchOptions d;
    if (q) d.width = 240, d.height = 180, d.gaps = {1e-3, 1e-5}, d.stress_scenes = false;
    d.repeat = options.repeat;
    return write_depth_format_section(run_depth_format_bench(d), d, dir);
  });
  md += section("BSP knobs", [&] {
    BspKnobsOptions b;
    b.scene = bsp_scene;
    if (q) b.candidates = {1, 5}, b.views = 2, b.stress_scenes = false;
    b.repeat = options.repeat;
    return write_bsp_knobs_sections(run_bsp_knobs_bench(b), b, dir);
  });

  const std::filesystem::path report = dir / "report.md";
  app::write_text_file(report, md);
  return report;
}

}  // namespace sightline::bench
