// `sightline bench` section: depth-buffer formats (raster/depth_format.hpp) against
// wrong-visibility pixels on nearly coplanar scenes.
//
// The main scene is a "coplanar ladder": pairs of parallel quads, the back one drawn first, the
// front one a relative gap g nearer along its normal, at view depths from 1 to 900 with near 0.1
// and far 1000, facing the camera and tilted 40 and 70 degrees. A format that cannot tell the two
// apart keeps the back quad (first drawn wins ties): those pixels are errors against the ray
// caster. The stress set's near-coplanar stacks and duplicates run too (ties there are ties).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <sightline/camera.hpp>
#include <sightline/scene.hpp>
#include "raster/depth_format.hpp"

namespace sightline::bench {

struct DepthFormatBenchOptions {
  int width = 480, height = 360;
  int repeat = 3;
  std::vector<double> gaps{1e-2, 1e-3, 1e-4, 1e-5};  // relative gaps of the ladder
  bool stress_scenes = true;                          // also the stress near-coplanar cases
};

// View depths of the ladder's rows, nearest first (rows from the top of the image).
const std::vector<double>& ladder_depths();

// One scene per row: the ray caster keeps its float32 vertices relative to a scene's centre, so
// a single scene from depth 1 to 900 would blur its own reference at the near rows (2^-22 of
// the distance to the centre is above the gaps there). Rendered with the same camera, the rows
// tile the image.
struct Ladder {
  std::vector<Scene> rows;  // rows[r]: the pairs at depth ladder_depths()[r]
  Camera camera;
};

// The ladder for one relative gap, with its camera (eye at the origin looking down -Z).
Ladder make_coplanar_ladder(double gap, int width, int height);

struct DepthFormatPoint {
  std::string scene;  // "ladder g=1e-4", "near_coplanar 1e-3", ...
  DepthFormat format = DepthFormat::InverseW;
  double frame_ms = 0.0;  // reference path, median over repeat
  std::uint64_t covered = 0, error = 0, depth_tie = 0, edge = 0;
  double depth_rel_max = 0.0;                 // stored depth read back against the caster's
  std::vector<std::uint64_t> errors_by_row;   // ladder only: error pixels per row of ladder_depths()
  std::uint64_t exact_ties = 0;               // inverse-w: depth tests decided exactly (raster/depth_tie.hpp), one frame
};

std::vector<DepthFormatPoint> run_depth_format_bench(const DepthFormatBenchOptions& options);

// Writes depth_formats.csv and depth_formats.png into dir; returns the report section (markdown).
std::string write_depth_format_section(const std::vector<DepthFormatPoint>& points, const DepthFormatBenchOptions& options,
                                       const std::filesystem::path& dir);

}  // namespace sightline::bench
