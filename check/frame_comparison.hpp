// Per-pixel comparison of a renderer's frame with the ray-cast reference frame.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "check/pixel_classifier.hpp"
#include <sightline/camera.hpp>
#include <sightline/scene.hpp>
#include <sightline/frame.hpp>

namespace sightline::check {

struct ErrorPixel {
  int x = 0, y = 0;
  std::uint32_t method_id = kNoHit, reference_id = kNoHit;
  float method_depth = 0.0f, reference_depth = 0.0f;
  std::string reason;
};

struct ClassCounts {
  std::uint64_t edge = 0, depth_tie = 0, error = 0;
  std::uint64_t total() const { return edge + depth_tie + error; }
  ClassCounts& operator+=(const ClassCounts& o) {
    edge += o.edge;
    depth_tie += o.depth_tie;
    error += o.error;
    return *this;
  }
};

struct ComparisonStats {
  std::uint64_t pixels = 0;
  std::uint64_t covered_reference = 0;  // pixels the reference hit
  std::uint64_t agree = 0;              // same id (hit or miss)
  ClassCounts id_mismatch;              // both hit, different triangles
  ClassCounts hit_miss;                 // one hit, the other missed
  double depth_rel_max = 0.0;           // |d_m - d_r| / d_r over agreeing hits
  double depth_rel_sum_sq = 0.0;
  std::uint64_t depth_samples = 0;

  ClassCounts all() const {
    ClassCounts c = id_mismatch;
    c += hit_miss;
    return c;
  }
  double depth_rel_rms() const { return depth_samples ? std::sqrt(depth_rel_sum_sq / static_cast<double>(depth_samples)) : 0.0; }
  ComparisonStats& operator+=(const ComparisonStats& o);
};

struct FrameComparison {
  ComparisonStats stats;
  std::vector<PixelClass> classes;     // per pixel
  std::vector<ErrorPixel> errors;      // the first max_listed_errors error pixels, row-major
};

// Compares method and reference frames of the same camera. Throws InternalError when their sizes
// differ. local_origin is the ray caster's (RayCaster's bounding-box centre).
FrameComparison compare_frames(const Scene& scene, const Camera& camera, const Frame& method, const Frame& reference,
                               int subpixel_bits, const glm::dvec3& local_origin, std::size_t max_listed_errors = 32);

}  // namespace sightline::check
