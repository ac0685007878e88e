// The benchmark scenes by key, built once per process and shared by the z-buffer benchmarks and
// the peers (bench/peers/), so every renderer sees exactly the same triangles and camera.
#pragma once

#include <benchmark/benchmark.h>
#include <string>
#include <vector>

#include "bench/bench_scenes.hpp"

namespace sightline::bench {

// Keys of the scenes every renderer is compared on (generated, then real meshes).
const std::vector<std::string>& comparison_scene_keys();

// Keys of the spheres of growing triangle count (z-buffer with and without clusters, Embree).
const std::vector<std::string>& scaling_scene_keys();

// Keys of the fill-rate and small-triangle throughput scenes (z-buffer only).
const std::vector<std::string>& throughput_scene_keys();

// The scene of `key` (see bench_registry.cpp for the list); throws Error(InvalidArgument, ...) for
// an unknown key, Error(FileIo, ...) for a real mesh when ../shared/meshes is absent. Built on
// first use, then cached.
const BenchScene& bench_scene(const std::string& key);

// bench_scene(key), or nullptr with the benchmark skipped naming why (a missing ../shared mesh);
// an Internal error is rethrown, never skipped.
const BenchScene* scene_or_skip(benchmark::State& state, const std::string& key);

}  // namespace sightline::bench
