// `sightline bench methods`: every renderer on generated scenes of rising size and depth
// complexity, time beside error pixels (against the ray caster), with the growth exponent of time
// in the triangle count fitted per method, and where each method stops being practical.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sightline::bench {

struct MethodsBenchOptions {
  std::size_t min_triangles = 1000;
  std::size_t max_triangles = 1'000'000;
  int width = 640, height = 480;
  int repeat = 3;
  double budget_s = 60.0;  // a method stops once its next size is predicted to take longer
  std::vector<std::string> methods;  // empty: every method
};

struct MethodPoint {
  std::string family, method;
  std::size_t triangles = 0;
  double frame_ms = 0.0;       // median over repeat
  double precompute_ms = 0.0;  // bsp: building the tree, once per scene (not in frame_ms)
  std::uint64_t covered = 0, edge = 0, depth_tie = 0, error = 0;
  std::string skipped;    // why the method was not run at this size
  std::string first_error;  // the check's explanation of the first error pixel, if any
};

// The z-buffer's scalar reference path, measured beside the fast one.
inline constexpr const char* kZBufferReference = "zbuffer-reference";

// Every renderer, plus kZBufferReference.
std::vector<std::string> bench_method_names();

std::vector<MethodPoint> run_methods_bench(const MethodsBenchOptions& options);

// Writes methods.csv, methods.md (table, fitted slopes) and methods_time.png into dir; returns the
// markdown.
std::string write_methods_report(const std::vector<MethodPoint>& points, const MethodsBenchOptions& options,
                                 const std::filesystem::path& dir);

}  // namespace sightline::bench
