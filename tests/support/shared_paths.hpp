// Where tests and benchmarks find their inputs: data/ in the source tree, and the optional shared
// meshes beside the checkout. No GoogleTest here, so the benchmarks use it too.
#pragma once

#include <cstdlib>
#include <filesystem>

namespace sightline::testing {

inline std::filesystem::path source_dir() { return SIGHTLINE_SOURCE_DIR; }
inline std::filesystem::path data_dir() { return source_dir() / "data"; }

// ../shared/meshes next to the checkout, or $SIGHTLINE_SHARED_MESHES. Empty when absent.
inline std::filesystem::path shared_meshes_dir() {
  if (const char* env = std::getenv("SIGHTLINE_SHARED_MESHES"); env && *env) return env;
  const auto dir = source_dir().parent_path() / "shared" / "meshes";
  return std::filesystem::is_directory(dir) ? dir : std::filesystem::path{};
}

}  // namespace sightline::testing
