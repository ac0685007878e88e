// sightline stress [--out DIR] [--seed S] [--methods ...]: adversarial scenes through every method
// and the per-pixel check; report.json and report.md in DIR; exit 1 when a case fails.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <memory>
#include <sstream>

#include "app/commands.hpp"
#include "app/number_checks.hpp"
#include "app/output_file.hpp"
#include "app/render_flags.hpp"
#include "app/stress/stress_runner.hpp"
#include <sightline/error.hpp>
#include "app/usage_error.hpp"

namespace sightline::app {
namespace {

struct StressArgs {
  std::string out = "out/stress";
  unsigned seed = 1;
  int size = 192;
  std::string methods;
};

int run_stress_command(const StressArgs& args) {
  const std::vector<Method> methods = methods_to_check(args.methods.empty() ? "all" : args.methods, "--methods");
  const auto outcomes = stress::run_stress(stress::make_stress_cases(args.seed, args.size), methods);
  const std::filesystem::path dir(args.out);
  write_text_file(dir / "report.json", stress::stress_report_json(outcomes, args.seed).dump(2) + "\n");
  const std::string table = stress::stress_report_table(outcomes);
  write_text_file(dir / "report.md", "# sightline stress (seed " + std::to_string(args.seed) + ")\n\n" + table);
  fmt::print("{}", table);
  std::size_t failed = 0;
  for (const auto& o : outcomes) failed += o.passed ? 0 : 1;
  fmt::print("{} of {} stress cases passed; report in {}\n", outcomes.size() - failed, outcomes.size(), dir.string());
  return failed == 0 ? 0 : 1;
}

}  // namespace

void add_stress_command(CLI::App& root, CommandContext& context) {
  auto args = std::make_shared<StressArgs>();
  CLI::App* cmd = root.add_subcommand("stress", "Adversarial scenes through every method and the check (exit 1 on failure)");
  cmd->add_option("--out", args->out, "Output folder for report.json and report.md")->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of the random families")->check(whole_number(0, UINT32_MAX))->capture_default_str();
  cmd->add_option("--size", args->size, "Image side in pixels")->check(CLI::Range(16, 4096))->capture_default_str();
  cmd->add_option("--methods", args->methods, "Comma-separated methods (default: all but raycast, the reference)");
  cmd->callback([args, &context] { context.exit_status = run_stress_command(*args); });
}

}  // namespace sightline::app
