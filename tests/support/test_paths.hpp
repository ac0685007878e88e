// Test-only helpers on top of tests/support/shared_paths.hpp: the randomized-case scale and a skip
// for tests that need the shared meshes.
#pragma once

#include <gtest/gtest.h>
#include <string>

#include "tests/support/shared_paths.hpp"

namespace sightline::testing {

// Scales randomized case counts (SIGHTLINE_TEST_SCALE at configure time).
inline int test_scale() { return SIGHTLINE_TEST_SCALE; }

}  // namespace sightline::testing

// Skips the current test with a message when the shared meshes are not there.
#define SL_REQUIRE_SHARED_MESHES()                                                        \
  do {                                                                                    \
    if (::sightline::testing::shared_meshes_dir().empty())                                \
      GTEST_SKIP() << "../shared/meshes not found (set SIGHTLINE_SHARED_MESHES); skipped"; \
  } while (false)
