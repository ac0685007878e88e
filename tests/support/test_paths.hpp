// Test-only helpers on top of tests/support/shared_paths.hpp: the randomized-case scale and a skip
// for tests that need the shared meshes.
#pragma once

#include <filesystem>
#include <gtest/gtest.h>
#include <string>
#include <unistd.h>

#include "tests/support/shared_paths.hpp"

namespace sightline::testing {

// Scales randomized case counts (SIGHTLINE_TEST_SCALE at configure time).
inline int test_scale() { return SIGHTLINE_TEST_SCALE; }

// A path in the temporary directory named for this process, so that two test runs on one machine
// (or CTest's parallel processes) never share a file or folder.
inline std::filesystem::path process_temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
}

}  // namespace sightline::testing

// Skips the current test with a message when the shared meshes are not there.
#define SL_REQUIRE_SHARED_MESHES()                                                        \
  do {                                                                                    \
    if (::sightline::testing::shared_meshes_dir().empty())                                \
      GTEST_SKIP() << "../shared/meshes not found (set SIGHTLINE_SHARED_MESHES); skipped"; \
  } while (false)
