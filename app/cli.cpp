#include "app/cli.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <fmt/format.h>

#include "app/commands.hpp"
#include <sightline/error.hpp>
#include "app/usage_error.hpp"

namespace sightline::app {

int run_cli(int argc, char** argv) {
  CLI::App root{"Sightline: what does a viewer see? Z-buffer, BSP painter and Embree ray caster, checked per pixel."};
  root.name("sightline");
  root.require_subcommand(1);
  root.set_version_flag("--version", "sightline 0.1.0");
  CommandContext context;
  add_render_command(root, context);
  add_info_command(root, context);
  add_check_command(root, context);
  add_bsp_command(root, context);
  add_stress_command(root, context);
  add_bench_command(root, context);
  add_draw_command(root, context);
  add_aliasing_command(root, context);
  try {
    root.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return root.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "sightline: usage error: %s\nRun 'sightline --help' for the commands.\n", e.what());
    return 2;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sightline: usage error: %s\n", e.what());
    return 2;
  } catch (const Error& e) {
    std::fprintf(stderr, "sightline: error: %s\n", e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "sightline: error: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sightline: error: %s\n", e.what());
    return 1;
  }
  return context.exit_status;
}

}  // namespace sightline::app
