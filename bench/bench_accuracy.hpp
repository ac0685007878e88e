// Error counters shared by the benchmarks: each renderer's frame against the fast z-buffer (bit
// for bit) and against the Embree ray caster as judged by the exact pixel classifier of
// `sightline check` (app/check/frame_comparison.hpp). Reference frames are computed once per
// scene and cached.
#pragma once

#include <cstdint>

#include "bench/bench_scenes.hpp"
#include <sightline/frame.hpp>

namespace sightline::bench {

// Pixels whose id or depth bits differ (every pixel when the sizes differ).
std::uint64_t id_depth_mismatches(const Frame& a, const Frame& b);

// Pixels whose id differs.
std::uint64_t id_mismatches(const Frame& a, const Frame& b);

// The fast z-buffer's frame of b (cached).
const Frame& fast_frame(const BenchScene& b);

// The Embree ray caster's frame of b (cached).
const Frame& raycast_frame(const BenchScene& b);

// Pixels of `frame` the exact classifier calls errors against the ray caster (not edge or depth
// tie pixels, which a correct rasterizer may decide either way).
std::uint64_t errors_vs_raycast(const BenchScene& b, const Frame& frame);
// The same for a frame of another camera than the scene's own (its ray cast is not cached).
std::uint64_t errors_vs_raycast(const BenchScene& b, const Camera& camera, const Frame& frame);

// Process peak resident memory in MiB.
double peak_rss_mb();

}  // namespace sightline::bench
