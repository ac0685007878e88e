// The command-line spelling of the engine's options: flags bound to RenderOptions fields, method
// names, and the environment variables the command maps onto options.
#pragma once

#include <string>
#include <vector>

#include <sightline/method.hpp>
#include <sightline/options.hpp>

namespace CLI {
class App;
}

namespace sightline::app {

// Adds --subpixel-bits, --cull, --raster and --depth-format to a command, bound to `options`.
void add_render_flags(CLI::App& command, RenderOptions& options);

// Adds --raster and --depth-format only (commands that fix the rest).
void add_raster_flags(CLI::App& command, RenderOptions& options);

// The method names, in the engine's order (sightline methods).
std::vector<std::string> method_names();

// A method by name; throws UsageError naming `flag` and the known names.
Method method_from_name(const std::string& name, const std::string& flag);

// "zbuffer,bsp" or "all" (every method but raycast, the check's reference); throws UsageError.
std::vector<Method> methods_to_check(const std::string& list, const std::string& flag);

// The environment's settings applied to options: SIGHTLINE_MEMORY_LIMIT_MB (memory budget),
// SIGHTLINE_RASTER_ISA (scalar|avx2|avx512|auto). Throws Error naming the variable for a bad value.
void apply_environment(RenderOptions& options);

// The flag an option field is spelled as on the command line ("RenderOptions::subpixel_bits" ->
// "--subpixel-bits"), or "" when the field has no flag.
std::string flag_of_field(const std::string& field);

}  // namespace sightline::app
