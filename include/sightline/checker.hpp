// The Checker: every method, and any frame made elsewhere (check_frame), judged pixel by pixel
// against the Embree ray caster, with exact arithmetic deciding what a disagreement is.
//
// Classes of a pixel where a method and the reference chose different triangles (decided in this
// order, on the input vertices, with exact predicates):
// - edge: the pixel centre lies within the snapping tolerance (sqrt(2) 2^-(S+1) (1 + 2^-10) px for
//   S sub-pixel bits, plus the ray caster's float32 bound) of an edge of either triangle, or the
//   hit lies on the near/far clip boundary;
// - depth_tie: both triangles cover the centre and their depths there differ by no more than a
//   float32-derived bound (coplanar or intersecting surfaces);
// - error: anything else: a bug in one of the two renderers.
// Methods that blend translucent meshes (bsp) are also compared, in colour, with a reference that
// composites every hit along each ray.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <sightline/camera.hpp>
#include <sightline/export.hpp>
#include <sightline/frame.hpp>
#include <sightline/frame_check.hpp>
#include <sightline/method.hpp>
#include <sightline/options.hpp>
#include <sightline/progress.hpp>
#include <sightline/stats.hpp>

namespace sightline {

class Renderer;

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

struct SL_API ComparisonStats {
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

// Per-pixel colour error of a compositing method against the all-hits reference, in units of one
// 8-bit sRGB level (1/255), per channel. A pixel off by more than one level is explained by an
// edge of a triangle either drew there or by a depth tie between consecutive layers; anything else
// is unexplained (a blending or ordering bug).
struct SL_API ColorStats {
  std::uint64_t pixels = 0;
  std::array<double, 3> max_levels{};     // largest |method - reference| per channel (R, G, B)
  std::array<double, 3> sum_sq_levels{};
  std::uint64_t above_one_level = 0;      // pixels with some channel off by more than 1/255
  std::uint64_t explained = 0;            // ... of which lie on an edge of a layer or at a depth tie
  int unexplained_x = -1, unexplained_y = -1;  // the first unexplained pixel, row-major (-1: none)
  std::uint64_t unexplained() const { return above_one_level - explained; }
  double rms_levels(int channel) const;
  ColorStats& operator+=(const ColorStats& o);
};

struct MethodCheck {
  Method method = Method::ZBuffer;
  FrameComparison comparison;
  std::optional<ColorStats> color;  // compositing methods on scenes with translucent meshes
  double frame_ms = 0.0;            // the method's render call
  RenderStats render_stats;
};

struct SL_API ViewCheck {
  std::string name;
  Camera camera;
  double reference_ms = 0.0;
  ReferenceStats reference_stats;
  std::vector<MethodCheck> methods;
  Frame reference;  // kept when CheckOptions::keep_reference (e.g. for difference images)

  std::uint64_t error_pixels() const;
};

struct CheckOptions {
  RenderOptions render;               // how the methods are rendered; subpixel_bits also sets the edge tolerance
  std::size_t max_listed_errors = 32;  // FrameComparison::errors per method and view
  bool compare_colors = true;          // compositing methods against the all-hits reference (translucent scenes)
  bool keep_reference = false;         // ViewCheck::reference
};

class SL_API Checker {
 public:
  // Uses the renderer's scene and ray caster (its BVH is built on first use). The renderer must
  // outlive the checker. Every const member function may run on several threads at once.
  explicit Checker(const Renderer& renderer);

  // The reference frame: one Embree ray per pixel centre, depth refined in double, then certified:
  // wherever float32 could be wrong, decided exactly (check/certified_reference.hpp), so every
  // pixel holds the exact answer at its centre; `stats` says where. Without `color` the frame's
  // colour is left empty (only difference images show it). Throws Error(BudgetExceeded,
  // "image" or "memory budget", ...) when the frame (and the BVHs, on first use) would pass the budget
  // (0: the default budget, sightline/memory.hpp).
  Frame reference(const Camera& camera, std::uint64_t memory_budget_bytes = 0, ReferenceStats* stats = nullptr,
                  bool color = true) const;

  // Classifies `frame` (rendered from `camera` with `subpixel_bits` of snapping) against
  // `reference`, or against the reference frame rendered now when it is null.
  FrameComparison compare(const Camera& camera, const Frame& frame, int subpixel_bits = kDefaultSubpixelBits,
                          const Frame* reference = nullptr, std::size_t max_listed_errors = 32) const;

  // Renders `method` and classifies its frame (and its colour, for compositing methods on scenes
  // with translucent meshes).
  MethodCheck check(const Camera& camera, Method method, const CheckOptions& options = {},
                    const Frame* reference = nullptr) const;

  // Every method from one camera against one reference frame.
  ViewCheck check_view(const std::string& name, const Camera& camera, std::span<const Method> methods,
                       const CheckOptions& options = {}) const;

  // Many views, in order; progress counts views. Throws Cancelled when progress returns false.
  std::vector<ViewCheck> check_views(std::span<const std::pair<std::string, Camera>> views, std::span<const Method> methods,
                                     const CheckOptions& options = {}, const Progress& progress = {}) const;

  // Classifies a frame made by another renderer (sightline/frame_check.hpp) from `camera` against
  // the reference rendered now: every pixel gets a class, the max_listed worst wrong ones are
  // listed. Throws Error(InvalidArgument, subject, ...) naming the problem: a frame of another size
  // than the camera's, neither depth nor ids, a NaN or negative depth, an id beyond the scene's
  // triangles, window or reversed depth without near and far; and for the camera what
  // validate_camera throws (distorted cameras are refused, as for the other checks). `reference`,
  // when given, receives the reference frame (for difference images).
  FrameCheck check_frame(const Camera& camera, const ExternalFrame& frame, const FrameConvention& convention,
                         const std::string& subject = "frame", std::size_t max_listed = 32,
                         Frame* reference = nullptr) const;

  // The edge tolerance's snapping term in pixels for `subpixel_bits` (the classes above).
  static double snap_tolerance_px(int subpixel_bits);

 private:
  const Renderer* renderer_;
};

}  // namespace sightline
