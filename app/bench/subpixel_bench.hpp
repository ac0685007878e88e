// `sightline bench` section: the rasterizer's sub-pixel precision (bits of the fixed-point snap)
// against pixels that disagree with the Embree ray caster, and against frame time.
//
// Snapping moves every vertex by up to 2^-(S+1) pixels, so pixels whose centre lies that close
// to an edge may go to the neighbouring triangle: the check calls them `edge`. Fewer bits, more
// such pixels; more bits, wider integers in the edge functions (the fast path's lanes move from
// int32 to double to int64 as edge values grow).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sightline::bench {

struct SubpixelBenchOptions {
  std::string scene;
  std::vector<int> bits{1, 2, 4, 6, 8, 10, 12, 14, 16};
  int views = 4;  // cameras: this many sphere views around the scene (check/check_views.hpp)
  int width = 960, height = 540;
  int repeat = 3;
};

struct SubpixelPoint {
  int bits = 0;
  double frame_ms = 0.0;  // fast z-buffer, median over repeat, summed over views
  std::uint64_t covered = 0, edge = 0, depth_tie = 0, error = 0;  // summed over views
  std::uint64_t kernel_tier[3] = {0, 0, 0};                       // set-up triangles per edge-lane width
};

struct SubpixelBenchResult {
  std::vector<SubpixelPoint> points;
  std::size_t triangles = 0;
};

SubpixelBenchResult run_subpixel_bench(const SubpixelBenchOptions& options);

// Writes subpixel.csv, subpixel_bits.png and subpixel_time.png into dir; returns the report section (markdown).
std::string write_subpixel_section(const SubpixelBenchResult& result, const SubpixelBenchOptions& options,
                                   const std::filesystem::path& dir);

}  // namespace sightline::bench
