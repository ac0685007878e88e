// The rival renderers of the z-buffer benchmarks, one file each, registered on the same scenes
// (bench/bench_registry.hpp) so every figure is a ratio measured in the same run.
#pragma once

namespace sightline::bench {

// embree_packets/<scene>/threads:N: the Embree ray caster (raycast/ray_caster.hpp), coherent
// 16-ray packets, BVH built once outside the timing.
void register_embree_benchmarks();

// llvmpipe/<scene>: Mesa's llvmpipe through OSMesa, GL 4.5 core, a 32-bit float depth buffer and a
// 32-bit primitive-id colour buffer, both read back every frame.
void register_llvmpipe_benchmarks();

// embree_plain/<scene>/threads:N: a plain Embree program as a user writes it (its own device,
// float vertices, rtcIntersect16 over 4x4 packets, coherent, ids and float depth only).
void register_plain_embree_benchmarks();

}  // namespace sightline::bench
