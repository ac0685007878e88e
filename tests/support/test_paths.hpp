// Where tests find their inputs: data/ in the source tree, and the optional shared meshes beside it.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <gtest/gtest.h>
#include <string>

namespace sightline::testing {

inline std::filesystem::path source_dir() { return SIGHTLINE_SOURCE_DIR; }
inline std::filesystem::path data_dir() { return source_dir() / "data"; }

// ../shared/meshes next to the checkout, or $SIGHTLINE_SHARED_MESHES. Empty when absent.
inline std::filesystem::path shared_meshes_dir() {
  if (const char* env = std::getenv("SIGHTLINE_SHARED_MESHES"); env && *env) return env;
  const auto dir = source_dir().parent_path() / "shared" / "meshes";
  return std::filesystem::is_directory(dir) ? dir : std::filesystem::path{};
}

// Scales randomized case counts (SIGHTLINE_TEST_SCALE at configure time).
inline int test_scale() { return SIGHTLINE_TEST_SCALE; }

}  // namespace sightline::testing

// Skips the current test with a message when the shared meshes are not there.
#define SL_REQUIRE_SHARED_MESHES()                                                        \
  do {                                                                                    \
    if (::sightline::testing::shared_meshes_dir().empty())                                \
      GTEST_SKIP() << "../shared/meshes not found (set SIGHTLINE_SHARED_MESHES); skipped"; \
  } while (false)
