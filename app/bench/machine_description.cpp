#include "app/bench/machine_description.hpp"

#include <fmt/format.h>
#include <fstream>
#include <tbb/info.h>
#include <thread>

#include "raster/raster_isa.hpp"

namespace sightline::bench {
namespace {

// The value after "key" and its separator on the first line of `path` that starts with key.
std::string read_field(const char* path, const std::string& key, char separator) {
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key, 0) != 0) continue;
    const std::size_t at = line.find(separator);
    if (at == std::string::npos) continue;
    std::string value = line.substr(at + 1);
    value.erase(0, value.find_first_not_of(" \t\""));
    value.erase(value.find_last_not_of(" \t\"") + 1);
    return value;
  }
  return "unknown";
}

}  // namespace

std::string describe_machine() {
  const std::string memory = read_field("/proc/meminfo", "MemTotal", ':');  // "24600000 kB"
  const double gib = std::strtod(memory.c_str(), nullptr) / (1024.0 * 1024.0);
#ifdef NDEBUG
  const char* build = "optimised (NDEBUG)";
#else
  const char* build = "debug assertions on";
#endif
  const std::string mhz = read_field("/proc/cpuinfo", "cpu MHz", ':');
  return fmt::format("{} ({} MHz); {} logical cores, TBB uses {} threads; {:.1f} GiB; {}; rasterizer kernels {}; {} {}; {}",
                     read_field("/proc/cpuinfo", "model name", ':'), mhz, std::thread::hardware_concurrency(),
                     tbb::info::default_concurrency(), gib, read_field("/etc/os-release", "PRETTY_NAME", '='),
                     raster::isa_name(raster::resolve_isa(RasterIsa::Auto)),
#if defined(__clang__)
                     "clang", __clang_version__,
#else
                     "gcc", __VERSION__,
#endif
                     build);
}

}  // namespace sightline::bench
