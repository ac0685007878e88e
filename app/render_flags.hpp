// The command-line spelling of the engine's options: flags bound to RenderOptions fields, method
// names, and the environment variables the command maps onto options.
#pragma once

#include <cstdint>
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

// "zbuffer,bsp" (each once, in the order given) or "all" (every method but raycast, the check's
// reference); throws UsageError.
std::vector<Method> methods_to_check(const std::string& list, const std::string& flag);

// The environment's settings applied to options: SIGHTLINE_MEMORY_LIMIT_MB (memory budget),
// SIGHTLINE_RASTER_ISA (scalar|avx2|avx512|auto). Throws Error(InvalidArgument, ...) naming the
// variable for a bad value.
void apply_environment(RenderOptions& options);

// Adds --memory-limit MIB (the memory budget; overrides SIGHTLINE_MEMORY_LIMIT_MB) to a command.
void add_memory_flag(CLI::App& command, double& mib);

// The budget in bytes from --memory-limit (when > 0) or else the environment (0: the default).
std::uint64_t memory_budget_bytes(double flag_mib);

// The flag an option field is spelled as on the command line ("RenderOptions::subpixel_bits" ->
// "--subpixel-bits"), or "" when the field has no flag.
std::string flag_of_field(const std::string& field);

}  // namespace sightline::app
