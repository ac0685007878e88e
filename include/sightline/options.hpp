// Typed options of the engine: how a frame is rendered, anti-aliased and ray cast. Every field has
// a default that gives the documented behaviour; errors about a field name it
// ("RenderOptions::subpixel_bits: must be in 1..16, got 0").
#pragma once

#include <cstdint>

#include <sightline/experimental.hpp>

namespace sightline {

// Back-face culling. Auto: only for closed, consistently oriented meshes the eye is outside of
// (then it cannot change the image); On: the user asserts that for every mesh; Off: never.
enum class CullMode { Auto, On, Off };

// What the z-buffer's depth buffer stores. InverseW (the engine's) is float32 1/w with larger =
// nearer; the others model other pipelines (fixed-point and float32 z/w, float32 reversed z) and
// run on the reference path.
enum class DepthFormat { InverseW, Fixed16, Fixed24, Float32Standard, Float32Reversed };

// Sample positions inside a pixel for supersampling: the centre (aliased), a regular grid,
// jittered grid cells, uniform random, or a Halton sequence (grid and halton are the same in every
// pixel; jitter and random are drawn per pixel).
enum class SamplePattern { Center, Grid, Jitter, Random, Halton };

// Reconstruction / pre-filter, normalised to integrate to one: the pixel square, a radial cone, or
// a truncated Gaussian (sigma = radius / 3).
enum class FilterKind { Box, Tent, Gaussian };

inline constexpr int kDefaultSubpixelBits = 8;
inline constexpr int kMaxSubpixelBits = 16;
inline constexpr int kMaxSamplesPerPixel = 4096;

struct PixelFilter {
  FilterKind kind = FilterKind::Box;
  double radius = 0.5;  // support radius in pixels: box 0.5 (always), tent 1, Gaussian 1.5 by default
};

struct SamplingSpec {
  SamplePattern pattern = SamplePattern::Center;
  int samples = 1;         // per pixel, 1..kMaxSamplesPerPixel; a square for grid and jitter
  std::uint64_t seed = 1;  // jitter, random, halton
};

// Anti-aliased colour (Renderer::antialias): exact area sampling on the BSP tree, or
// supersampling with a pattern, reconstructed with a filter across pixel borders.
struct AntiAliasing {
  bool exact = false;     // exact area sampling; else `sampling`
  SamplingSpec sampling;  // supersampling pattern (ignored when exact)
  PixelFilter filter;
};

// The most worker threads any option may ask for (each costs a stack and per-thread buffers).
inline constexpr int kMaxThreads = 4096;

// How a frame is rendered. One struct for every method; a method ignores what it has no use for.
struct RenderOptions {
  int subpixel_bits = kDefaultSubpixelBits;         // 1..16: fixed-point snapping of the rasterizers
  CullMode cull = CullMode::Auto;
  DepthFormat depth_format = DepthFormat::InverseW;  // z-buffer
  bool color = true;                                // false: ids and depth only (Frame::color left empty)
  bool record_layers = false;                       // bsp: every primitive drawn at each pixel, in order
  int threads = 0;                                  // worker threads, 0..kMaxThreads; 0: all cores
  std::uint64_t memory_budget_bytes = 0;            // what the work may allocate; 0: the default budget (sightline/memory.hpp)
  ExperimentalRenderOptions experimental;           // benchmark and test knobs: never change a frame
};

// The ray caster (Embree): how the BVH is built and how primary rays are traced.
enum class BvhQuality { Low, Medium, High };

struct RayCastOptions {
  BvhQuality quality = BvhQuality::High;
  bool robust = true;    // watertight traversal and intersection
  bool coherent = true;  // hint that primary rays in a packet are coherent
  int packet_size = 16;  // rays per Embree call: 1, 4, 8 or 16 (16 = 4x4 pixel tiles)
  // Embree decides which triangle is hit; with refine_depth the depth is recomputed in double from
  // the hit triangle's plane and the exact pixel ray (Embree's float32 distance is off by up to
  // ~2e-5 relative at grazing angles).
  bool refine_depth = true;
};

// A BSP tree's build (BspTree::build): each node takes the best of `candidates` planes sampled
// from its fragments; the tree depends on the scene, candidates and seed only.
struct BspBuildOptions {
  std::uint32_t candidates = 5;      // K >= 1
  std::uint64_t seed = 1;
  double max_fragment_ratio = 16.0;  // fragments / input triangles before the build gives up
  std::uint64_t memory_budget_bytes = 0;  // what the build may allocate; 0: the default budget (sightline/memory.hpp)
};

}  // namespace sightline
