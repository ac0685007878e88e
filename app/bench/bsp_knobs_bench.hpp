// `sightline bench` sections on the BSP builder's knobs:
// - split candidates K against fragments, build time and back-to-front traversal time;
// - exact predicates against plain double (bsp/build_baseline.hpp): build time against fragments
//   on the wrong side of an ancestor's plane (bsp/audit_tree.hpp, exact constructions) and the
//   painter's error pixels against the ray caster.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sightline::bench {

struct BspKnobsOptions {
  std::string scene;
  std::vector<std::uint32_t> candidates{1, 2, 3, 5, 8, 16, 24};
  int views = 8;      // traversal: sphere views around the scene
  int repeat = 3;     // builds per K (median); traversals per view
  bool stress_scenes = true;  // exact against double also on the stress set's scenes
};

struct CandidatesPoint {
  std::uint32_t k = 0;
  double build_ms = 0.0;         // median over repeat
  double traversal_ms = 0.0;     // median per view, frustum culling on
  std::uint64_t fragments = 0, splits = 0, nodes = 0, max_depth = 0;
  double fragment_ratio = 0.0;
};

struct ArithmeticPoint {
  std::string scene, arithmetic;  // "exact" or "double"
  std::uint64_t triangles = 0, fragments = 0;
  double build_ms = 0.0;  // median over repeat
  std::uint64_t side_tests = 0, wrong_side = 0, off_plane = 0, unconstructible = 0, lost = 0;
  std::uint64_t painter_error_px = 0;  // over the scene's views, against the ray caster
  std::string first_violation;
};

struct BspKnobsResult {
  std::vector<CandidatesPoint> candidates;
  std::vector<ArithmeticPoint> arithmetic;
  std::size_t triangles = 0;
};

BspKnobsResult run_bsp_knobs_bench(const BspKnobsOptions& options);

// Writes bsp_candidates.csv, bsp_arithmetic.csv and bsp_candidates.png into dir; returns the
// report sections (markdown).
std::string write_bsp_knobs_sections(const BspKnobsResult& result, const BspKnobsOptions& options,
                                     const std::filesystem::path& dir);

}  // namespace sightline::bench
