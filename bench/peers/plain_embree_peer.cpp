// Peer: Embree 3 as a user's own program would use it, beside embree_packets (which times the
// engine's RayCaster, raycast/ray_caster.cpp, with its double-precision depth refinement). Nothing
// from raycast/ or core/ here: its own device, one triangle geometry per scene mesh with float32
// world-space vertices copied from Scene::vertices, RTC_SCENE_FLAG_ROBUST, build quality high; the
// build (buffers and rtcCommitScene) is not timed.
//
// A frame (timed): bench/peers/plain_embree_packets.hpp's 4x4 packets through the pixel centres
// of the bench camera (Camera's convention, include/sightline/camera.hpp), into buffers allocated
// once; ids are the scene's triangle ids.
#include <benchmark/benchmark.h>
#include <chrono>
#include <cstdint>
#include <embree3/rtcore.h>
#include <string>
#include <tbb/global_control.h>
#include <vector>

#include <sightline/error.hpp>
#include <sightline/frame.hpp>

#include "bench/bench_accuracy.hpp"
#include "bench/bench_registry.hpp"
#include "bench/peers/peers.hpp"
#include "bench/peers/plain_embree_packets.hpp"

namespace sightline::bench {
namespace {

struct EmbreeScene {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<std::uint32_t> first_triangle;  // geomID -> the scene's id of its primID 0
  double build_ms = 0.0;

  EmbreeScene() = default;
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;
  ~EmbreeScene() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

// The scene as an Embree scene; an empty string, or what Embree reported.
std::string build(const Scene& s, EmbreeScene& out) {
  out.device = rtcNewDevice(nullptr);
  if (!out.device) return "rtcNewDevice failed: " + std::to_string(rtcGetDeviceError(nullptr));
  const auto start = std::chrono::steady_clock::now();
  out.scene = rtcNewScene(out.device);
  rtcSetSceneFlags(out.scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(out.scene, RTC_BUILD_QUALITY_HIGH);
  for (const SceneMesh& mesh : s.meshes) {
    if (mesh.triangle_count == 0) continue;
    RTCGeometry g = rtcNewGeometry(out.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetGeometryBuildQuality(g, RTC_BUILD_QUALITY_HIGH);
    auto* v = static_cast<float*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.vertex_count));
    auto* t = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                  3 * sizeof(std::uint32_t), mesh.triangle_count));
    if (!v || !t) {
      rtcReleaseGeometry(g);
      return "rtcSetNewGeometryBuffer failed: " + std::to_string(rtcGetDeviceError(out.device));
    }
    for (std::uint32_t i = 0; i < mesh.vertex_count; ++i) {
      const glm::dvec3& p = s.vertices[mesh.first_vertex + i];
      v[3 * i + 0] = static_cast<float>(p.x);
      v[3 * i + 1] = static_cast<float>(p.y);
      v[3 * i + 2] = static_cast<float>(p.z);
    }
    for (std::uint32_t i = 0; i < mesh.triangle_count; ++i)
      for (int k = 0; k < 3; ++k) t[3 * i + k] = s.triangles[mesh.first_triangle + i][k] - mesh.first_vertex;
    rtcCommitGeometry(g);
    const unsigned geom_id = rtcAttachGeometry(out.scene, g);
    rtcReleaseGeometry(g);
    if (geom_id >= out.first_triangle.size()) out.first_triangle.resize(geom_id + 1, 0);
    out.first_triangle[geom_id] = mesh.first_triangle;
  }
  rtcCommitScene(out.scene);
  out.build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (const RTCError e = rtcGetDeviceError(out.device); e != RTC_ERROR_NONE)
    return "building the Embree scene failed: " + std::to_string(e);
  return "";
}

void BM_EmbreePlain(benchmark::State& state, const std::string& key) {
  const BenchScene* b = scene_or_skip(state, key);
  if (!b) return;
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(state.range(0)));
  EmbreeScene es;
  if (const std::string error = build(b->scene, es); !error.empty()) {
    state.SkipWithError(error.c_str());
    return;
  }
  const int width = b->camera.width, height = b->camera.height;
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  std::vector<std::uint32_t> ids(pixels);
  std::vector<float> depths(pixels);
  const Camera& c = b->camera;
  const plain::PacketCamera cam = plain::packet_camera(c.eye, c.target, c.up, c.fov_y_deg, width, height, c.near, c.far);
  plain::trace_packets(es.scene, cam, es.first_triangle.data(), ids.data(), depths.data());  // warm up
  for (auto _ : state) {
    plain::trace_packets(es.scene, cam, es.first_triangle.data(), ids.data(), depths.data());
    benchmark::DoNotOptimize(ids.data());
    benchmark::DoNotOptimize(depths.data());
    benchmark::ClobberMemory();
  }
  Frame frame;
  frame.width = width;
  frame.height = height;
  frame.id = std::move(ids);
  frame.depth = std::move(depths);
  state.counters["triangles"] = static_cast<double>(b->scene.triangles.size());
  state.counters["mrays_per_s"] = benchmark::Counter(static_cast<double>(pixels) * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["id_mismatch_vs_zbuffer"] = static_cast<double>(id_mismatches(frame, fast_frame(*b)));
  state.counters["bvh_build_ms"] = es.build_ms;
  state.counters["peak_rss_mb"] = peak_rss_mb();
  state.SetLabel(b->name);
}

}  // namespace

// embree_plain/<scene>/threads:N on the scenes and thread counts of embree_packets.
void register_plain_embree_benchmarks() {
  for (const std::string& key : comparison_scene_keys())
    for (int threads : {1, 2})
      benchmark::RegisterBenchmark(("embree_plain/" + key).c_str(), BM_EmbreePlain, key)
          ->Arg(threads)
          ->ArgName("threads")
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
}

}  // namespace sightline::bench
