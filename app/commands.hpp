// Each command registers itself on the root CLI11 app; its callback does the work and throws
// sightline::Error / UsageError on failure. Exit status from a callback goes to *exit_status.
#pragma once

namespace CLI {
class App;
}

namespace sightline::app {

struct CommandContext {
  int exit_status = 0;
};

void add_render_command(CLI::App& root, CommandContext& context);
void add_info_command(CLI::App& root, CommandContext& context);
void add_check_command(CLI::App& root, CommandContext& context);
void add_bsp_command(CLI::App& root, CommandContext& context);
void add_stress_command(CLI::App& root, CommandContext& context);
void add_bench_command(CLI::App& root, CommandContext& context);
void add_draw_command(CLI::App& root, CommandContext& context);
void add_aliasing_command(CLI::App& root, CommandContext& context);
void add_survey_command(CLI::App& root, CommandContext& context);

}  // namespace sightline::app
