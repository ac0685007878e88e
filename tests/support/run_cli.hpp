// Running the sightline command in-process for end-to-end tests, capturing its output.
#pragma once

#include <gtest/gtest.h>
#include <string>
#include <vector>

#include "app/cli.hpp"

namespace sightline::testing {

struct CliResult {
  int status = 0;
  std::string out, err;
};

// run_cli({"render", "scene.json", ...}): argv[0] is added.
inline CliResult run_sightline(std::vector<std::string> args) {
  args.insert(args.begin(), "sightline");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  CliResult r;
  r.status = app::run_cli(static_cast<int>(argv.size()), argv.data());
  r.out = ::testing::internal::GetCapturedStdout();
  r.err = ::testing::internal::GetCapturedStderr();
  return r;
}

}  // namespace sightline::testing
