// sightline bench methods [--out DIR] [...]: run time beside error for every renderer.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <memory>
#include <sstream>

#include "app/bench/methods_bench.hpp"
#include "app/commands.hpp"
#include "app/render_methods.hpp"
#include "mesh/error.hpp"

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

}  // namespace

void add_bench_command(CLI::App& root, CommandContext& /*context*/) {
  CLI::App* bench = root.add_subcommand("bench", "Run-time-against-error reports (written under out/bench)");
  bench->require_subcommand(1);
  auto args = std::make_shared<MethodsArgs>();
  CLI::App* methods = bench->add_subcommand("methods", "Every renderer on scenes of rising size: time, error pixels, growth");
  methods->add_option("--out", args->out, "Output folder")->capture_default_str();
  methods->add_option("--methods", args->methods, "Comma-separated methods (default: all, and zbuffer-reference for the scalar z-buffer)");
  methods->add_option("--min-triangles", args->options.min_triangles, "Smallest scene")->capture_default_str();
  methods->add_option("--max-triangles", args->options.max_triangles, "Largest scene")->capture_default_str();
  methods->add_option("--width", args->options.width, "Image width")->check(CLI::Range(16, 8192))->capture_default_str();
  methods->add_option("--height", args->options.height, "Image height")->check(CLI::Range(16, 8192))->capture_default_str();
  methods->add_option("--repeat", args->options.repeat, "Frames per measurement (median)")->check(CLI::Range(1, 1000))->capture_default_str();
  methods->add_option("--budget", args->options.budget_s, "Seconds a method may take at one size before it stops")
      ->capture_default_str();
  methods->callback([args] { run_methods(*args); });
}

}  // namespace sightline::app
