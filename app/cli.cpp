#include "app/cli.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/render_flags.hpp"
#include "app/scene_input.hpp"
#include <sightline/error.hpp>
#include <sightline/version.hpp>
#include "app/usage_error.hpp"
#include "raster/image_io.hpp"

namespace sightline::app {

int run_cli(int argc, char** argv) {
  // The environment is the command's to read: packagers (and the test of a missing module) name
  // the OpenImageIO module to open.
  if (const char* module = std::getenv("SIGHTLINE_IMAGE_IO_MODULE"); module != nullptr && *module != '\0')
    raster::set_image_io_module(module);
  CLI::App root{"Sightline: what does a viewer see? Z-buffer, BSP painter and Embree ray caster, checked per pixel."};
  root.name("sightline");
  root.require_subcommand(1);
  root.set_version_flag("--version", std::string("sightline ") + kVersion);
  CommandContext context;
  add_render_command(root, context);
  add_info_command(root, context);
  add_check_command(root, context);
  add_bsp_command(root, context);
  add_stress_command(root, context);
  add_bench_command(root, context);
  add_draw_command(root, context);
  add_aliasing_command(root, context);
  add_survey_command(root, context);
  for (CLI::App* command : {root.get_subcommand("render"), root.get_subcommand("check"), root.get_subcommand("info"),
                            root.get_subcommand("survey"), root.get_subcommand("bsp")->get_subcommand("build")})
    add_scene_load_flags(*command);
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
    if (e.kind() == ErrorKind::Internal) {  // InternalError, SL_CHECK, an unexpected Embree error
      std::fprintf(stderr, "sightline: internal error (a bug in Sightline): %s\n", e.what());
      return 1;
    }
    // The library names option fields; the command speaks in its own flags.
    const std::string flag = flag_of_field(e.subject());
    const std::string message = flag.empty() ? e.what() : flag + ": " + e.detail();
    std::fprintf(stderr, "sightline: error: %s\n", message.c_str());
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
