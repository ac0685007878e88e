// sightline bench [--scene S] [--bsp-scene S] [--quick] [--out DIR]: one report on every knob.
// sightline bench methods [--out DIR] [...]: run time beside error for every renderer.
// sightline bench aa SCENE [--camera CAM] [--out DIR] [...]: anti-aliasing time against error.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <memory>
#include <optional>
#include <sstream>
#include <cstdlib>

#include "app/bench/aa_bench.hpp"
#include "app/bench/methods_bench.hpp"
#include "app/bench/umbrella_report.hpp"
#include "app/commands.hpp"
#include "app/number_checks.hpp"
#include "app/render_flags.hpp"
#include <sightline/error.hpp>
#include "app/usage_error.hpp"
#include "core/pixel_filter.hpp"
#include "core/sample_pattern.hpp"

namespace sightline::app {
namespace {

struct MethodsArgs {
  std::string out = "out/bench";
  std::string methods;
  bench::MethodsBenchOptions options;
};

void run_methods(const MethodsArgs& args) {
  bench::MethodsBenchOptions options = args.options;
  std::stringstream in(args.methods);
  for (std::string m; std::getline(in, m, ',');) {
    const std::vector<std::string> known = bench::bench_method_names();
    if (std::find(known.begin(), known.end(), m) == known.end())
      throw UsageError(fmt::format("--methods: unknown method '{}'", m));
    options.methods.push_back(m);
  }
  if (options.min_triangles > options.max_triangles) throw UsageError("--min-triangles is above --max-triangles");
  const auto points = bench::run_methods_bench(options);
  fmt::print("{}", bench::write_methods_report(points, options, args.out));
}

struct AaArgs {
  std::string out = "out/bench";
  std::string filter = "box";
  std::optional<double> filter_radius;
  std::string samples = "1,4,16,64,256";
  std::string patterns = "grid,jitter,random,halton";
  bench::AaBenchOptions options;
};

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) items.push_back(item);
  return items;
}

void run_aa(const AaArgs& args) {
  bench::AaBenchOptions options = args.options;
  options.filter = default_filter(parse_filter_kind(args.filter));
  if (args.filter_radius) options.filter.radius = *args.filter_radius;
  validate_filter(options.filter);
  options.samples.clear();
  for (const std::string& s : split_list(args.samples)) {
    char* end = nullptr;
    const long n = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || n < 1 || n > kMaxSamplesPerPixel)
      throw UsageError(fmt::format("--samples: '{}' is not a sample count in 1..{}", s, kMaxSamplesPerPixel));
    options.samples.push_back(static_cast<int>(n));
  }
  options.patterns = split_list(args.patterns);
  for (const std::string& p : options.patterns)
    if (p != "grid" && p != "jitter" && p != "random" && p != "halton")
      throw UsageError(fmt::format("--patterns: unknown pattern '{}' (grid, jitter, random, halton)", p));
  if ((args.options.width.has_value()) != (args.options.height.has_value())) throw UsageError("--width and --height go together");
  const bench::AaBenchResult result = bench::run_aa_bench(options);
  fmt::print("{}", bench::write_aa_report(result, options, args.out));
}

}  // namespace

void add_bench_command(CLI::App& root, CommandContext& /*context*/) {
  CLI::App* bench = root.add_subcommand(
      "bench", "Run-time-against-error reports (written under out/bench); alone: out/bench/report.md on every knob");
  bench->require_subcommand(0, 1);
  auto umbrella = std::make_shared<bench::UmbrellaOptions>();
  bench->add_option("--scene", umbrella->scene, "Scene of the anti-aliasing and sub-pixel sections")->capture_default_str();
  bench->add_option("--bsp-scene", umbrella->bsp_scene, "Scene of the BSP sections (default: --scene)");
  bench->add_option("--out", umbrella->out, "Output folder")->capture_default_str();
  bench->add_option("--repeat", umbrella->repeat, "Runs per measurement (median)")->check(CLI::Range(1, 1000))->capture_default_str();
  bench->add_flag("--quick", umbrella->quick, "Small images and few settings (a smoke run)");
  bench->callback([bench, umbrella] {
    if (!bench->get_subcommands().empty()) return;
    fmt::print("wrote {}\n", bench::run_umbrella_bench(*umbrella).string());
  });
  auto args = std::make_shared<MethodsArgs>();
  CLI::App* methods = bench->add_subcommand("methods", "Every renderer on scenes of rising size: time, error pixels, growth");
  methods->add_option("--out", args->out, "Output folder")->capture_default_str();
  methods->add_option("--methods", args->methods, "Comma-separated methods (default: all, and zbuffer-reference for the scalar z-buffer)");
  methods->add_option("--min-triangles", args->options.min_triangles, "Smallest scene")
      ->check(whole_number(1, 100'000'000))
      ->capture_default_str();
  methods->add_option("--max-triangles", args->options.max_triangles, "Largest scene")
      ->check(whole_number(1, 100'000'000))
      ->capture_default_str();
  methods->add_option("--width", args->options.width, "Image width")->check(CLI::Range(16, 8192))->capture_default_str();
  methods->add_option("--height", args->options.height, "Image height")->check(CLI::Range(16, 8192))->capture_default_str();
  methods->add_option("--repeat", args->options.repeat, "Frames per measurement (median)")->check(CLI::Range(1, 1000))->capture_default_str();
  methods->add_option("--budget", args->options.budget_s, "Seconds a method may take at one size before it stops")
      ->check(finite_above(0.0))
      ->capture_default_str();
  methods->callback([args] { run_methods(*args); });

  auto aa = std::make_shared<AaArgs>();
  CLI::App* aa_cmd = bench->add_subcommand("aa", "Anti-aliasing methods and sample counts: time against error to exact coverage");
  aa_cmd->add_option("scene", aa->options.scene, "Scene JSON or mesh file")->required();
  aa_cmd->add_option("--camera", aa->options.camera, "Camera JSON file or scene camera name (default: the scene's first)");
  aa_cmd->add_option("--out", aa->out, "Output folder")->capture_default_str();
  aa_cmd->add_option("--bsp", aa->options.bsp_file, "BSP tree file for exact coverage (default: the scene file with extension .bsp)");
  aa_cmd->add_option("--filter", aa->filter, "box, tent or gaussian")->capture_default_str();
  aa_cmd->add_option("--filter-radius", aa->filter_radius, "Support radius of the tent or Gaussian, in pixels");
  aa_cmd->add_option("--samples", aa->samples, "Comma-separated samples per pixel")->capture_default_str();
  aa_cmd->add_option("--patterns", aa->patterns, "Comma-separated patterns")->capture_default_str();
  aa_cmd->add_option("--width", aa->options.width, "Image width (overrides the camera)")->check(CLI::Range(1, 8192));
  aa_cmd->add_option("--height", aa->options.height, "Image height (overrides the camera)")->check(CLI::Range(1, 8192));
  aa_cmd->add_option("--repeat", aa->options.repeat, "Frames per measurement (median)")->check(CLI::Range(1, 1000))->capture_default_str();
  aa_cmd->add_option("--seed", aa->options.seed, "Seed of the jitter, random and halton patterns")
      ->check(whole_number(0, UINT64_MAX))
      ->capture_default_str();
  aa_cmd->callback([aa] { run_aa(*aa); });
}

}  // namespace sightline::app
