#include "app/render_flags.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdlib>
#include <fmt/format.h>
#include <map>
#include <sstream>

#include <sightline/error.hpp>

#include "app/number_checks.hpp"
#include "app/usage_error.hpp"
#include "raster/depth_format.hpp"
#include "raster/raster_isa.hpp"

namespace sightline::app {
namespace {

// An option taking one of the names in `choices` (case-insensitive), stored as its value. Only
// the names are accepted and shown in the help, never the enumerators' numbers.
template <class T>
CLI::Option* add_choice_option(CLI::App& command, const std::string& flag, T& target, const std::map<std::string, T>& choices,
                               const std::string& help) {
  std::vector<std::string> names;
  for (const auto& [name, value] : choices) names.push_back(name);
  return command
      .add_option_function<std::string>(flag, [&target, choices](const std::string& name) { target = choices.at(name); }, help)
      ->transform(CLI::IsMember(names, CLI::ignore_case));
}

}  // namespace

void add_raster_flags(CLI::App& command, RenderOptions& options) {
  add_choice_option(command, "--raster", options.experimental.raster, {{"fast", RasterPath::Fast}, {"reference", RasterPath::Reference}},
                    "Z-buffer path: fast (tiled, SIMD, threads) or reference (the exact scalar loop); "
                    "both give identical id and depth buffers")
      ->default_str("fast");
  std::map<std::string, DepthFormat> formats;
  for (const DepthFormat f : raster::depth_formats()) formats[raster::depth_format_name(f)] = f;
  add_choice_option(command, "--depth-format", options.depth_format, formats,
                    "Z-buffer depth storage: inverse-w (the engine's float32 1/w), or the experiments fixed16, fixed24, "
                    "float32 (standard z) and float32-reversed (run by the reference path)")
      ->default_str("inverse-w");
}

void add_render_flags(CLI::App& command, RenderOptions& options) {
  command.add_option("--subpixel-bits", options.subpixel_bits, "Rasterizer sub-pixel precision (1..16)")
      ->check(CLI::Range(1, kMaxSubpixelBits))
      ->capture_default_str();
  add_raster_flags(command, options);
  const std::map<std::string, CullMode> cull_modes{{"auto", CullMode::Auto}, {"on", CullMode::On}, {"off", CullMode::Off}};
  add_choice_option(command, "--cull", options.cull, cull_modes,
                    "Back-face culling: auto (closed, oriented meshes the eye is outside of), on, off")
      ->default_str("auto");
}

std::vector<std::string> method_names() {
  std::vector<std::string> names;
  for (const Method m : all_methods()) names.emplace_back(method_name(m));
  return names;
}

Method method_from_name(const std::string& name, const std::string& flag) {
  if (const std::optional<Method> m = parse_method(name)) return *m;
  throw UsageError(fmt::format("{}: unknown method '{}' (known: {})", flag, name, fmt::join(method_names(), ", ")));
}

std::vector<Method> methods_to_check(const std::string& list, const std::string& flag) {
  std::vector<Method> methods;
  if (list == "all") {
    for (const Method m : all_methods())
      if (m != Method::RayCast) methods.push_back(m);
    return methods;
  }
  std::stringstream in(list);
  for (std::string name; std::getline(in, name, ',');) {
    if (name.empty()) continue;
    if (name == "raycast") throw UsageError(flag + ": raycast is the reference every method is checked against");
    const Method m = method_from_name(name, flag);
    // Each once, in the order given: a method named twice would count its pixels twice.
    if (std::find(methods.begin(), methods.end(), m) == methods.end()) methods.push_back(m);
  }
  if (methods.empty()) throw UsageError(flag + ": give at least one method");
  return methods;
}

void add_memory_flag(CLI::App& command, double& mib) {
  command.add_option("--memory-limit", mib, "Memory budget in MiB (default: SIGHTLINE_MEMORY_LIMIT_MB, else 80% of RAM)")
      ->check(finite_in(1.0, 1e9));
}

std::uint64_t memory_budget_bytes(double flag_mib) {
  if (flag_mib > 0.0) return static_cast<std::uint64_t>(flag_mib * 1024.0 * 1024.0);
  if (const char* env = std::getenv("SIGHTLINE_MEMORY_LIMIT_MB"); env && *env) {
    char* end = nullptr;
    const double mb = std::strtod(env, &end);
    // The range of --memory-limit.
    if (end == env || *end != '\0' || !(mb >= 1.0) || mb > 1e9)
      throw Error(ErrorKind::InvalidArgument, "SIGHTLINE_MEMORY_LIMIT_MB",
                  fmt::format("'{}' is not a number of MiB from 1 to 1000000000", env));
    return static_cast<std::uint64_t>(mb * 1024.0 * 1024.0);
  }
  return 0;
}

void apply_environment(RenderOptions& options) {
  if (options.memory_budget_bytes == 0) options.memory_budget_bytes = memory_budget_bytes(0.0);
  if (const char* env = std::getenv("SIGHTLINE_RASTER_ISA"); env && *env) {
    const std::optional<RasterIsa> isa = raster::parse_isa(env);
    if (!isa)
      throw Error(ErrorKind::InvalidArgument, "SIGHTLINE_RASTER_ISA",
                  fmt::format("unknown instruction set '{}' (known: auto, scalar, avx2, avx512)", env));
    if (!raster::isa_supported(*isa))
      throw Error(ErrorKind::InvalidArgument, "SIGHTLINE_RASTER_ISA", fmt::format("this CPU cannot run the {} kernels", env));
    options.experimental.isa = *isa;
  }
}

std::string flag_of_field(const std::string& field) {
  static const std::map<std::string, std::string> flags{
      {"RenderOptions::subpixel_bits", "--subpixel-bits"}, {"RenderOptions::depth_format", "--depth-format"},
      {"RenderOptions::threads", "--threads"},             {"RenderOptions::memory_budget_bytes", "--memory-limit"},
      {"RenderOptions::isa", "SIGHTLINE_RASTER_ISA"},      {"PixelFilter::kind", "--filter"},
      {"PixelFilter::radius", "--filter-radius"},          {"SamplingSpec", "--aa"},
      {"AntiAliasing::sampling", "--aa"}};
  const auto it = flags.find(field);
  return it == flags.end() ? std::string{} : it->second;
}

}  // namespace sightline::app
