// `sightline bench aa SCENE`: every anti-aliasing method at rising sample counts, time per frame
// beside its error against the exact area-sampled image with the same filter (RMSE over all
// pixels, max, RMSE over edge pixels: those no single surface covers), with log-log slopes of
// error against samples and against time, compared with the theory (random N^-1/2, jittered
// about N^-3/4 on edge pixels).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/pixel_filter.hpp"

namespace sightline::bench {

struct AaBenchOptions {
  std::string scene, camera;
  std::string bsp_file;  // the BSP cache for exact coverage ("" = next to the scene)
  std::optional<int> width, height;
  PixelFilter filter;
  std::vector<int> samples{1, 4, 16, 64, 256};  // per pixel; grid and jitter skip non-squares
  std::vector<std::string> patterns{"grid", "jitter", "random", "halton"};
  int repeat = 3;
  std::uint64_t seed = 1;
};

struct AaPoint {
  std::string pattern;  // grid, jitter, random, halton, exact
  int samples = 0;
  std::string visibility;  // zbuffer, raycast, bsp
  double frame_ms = 0.0;   // median over repeat
  double rmse = 0.0, max_error = 0.0, rmse_edge = 0.0;
};

struct AaBenchResult {
  std::vector<AaPoint> points;
  int width = 0, height = 0;
  std::size_t edge_pixels = 0, triangles = 0;
  std::string camera;
  std::vector<std::string> skipped;  // pattern:N pairs that do not exist (grid and jitter need a square N)
};

AaBenchResult run_aa_bench(const AaBenchOptions& options);

// Writes aa.csv, aa.md (table, slopes against theory) and the plots aa_error_samples.png,
// aa_edge_error_samples.png, aa_error_time.png into dir; returns the markdown.
std::string write_aa_report(const AaBenchResult& result, const AaBenchOptions& options, const std::filesystem::path& dir);

}  // namespace sightline::bench
