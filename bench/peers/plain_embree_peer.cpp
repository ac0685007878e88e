// Peer: Embree 3 as a user's own program would use it, beside embree_packets (which times the
// engine's RayCaster, raycast/ray_caster.cpp, with its double-precision depth refinement). Nothing
// from raycast/ or core/ here: its own device, one triangle geometry per scene mesh with float32
// world-space vertices copied from Scene::vertices, RTC_SCENE_FLAG_ROBUST, build quality high; the
// build (buffers and rtcCommitScene) is not timed.
//
// A frame (timed): 4x4-pixel packets of rays through the pixel centres of the bench camera
// (Camera's convention, include/sightline/camera.hpp), rtcIntersect16 with a coherent context,
// rows of packets spread over TBB tasks; every pixel gets a uint32 id (the scene's triangle id,
// 0xFFFFFFFF for a miss) and a float linear view depth (+inf for a miss) in buffers allocated once.
#include <benchmark/benchmark.h>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <embree3/rtcore.h>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <limits>
#include <numbers>
#include <string>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <vector>

#include <sightline/error.hpp>
#include <sightline/frame.hpp>

#include "bench/bench_accuracy.hpp"
#include "bench/bench_registry.hpp"
#include "bench/peers/peers.hpp"

namespace sightline::bench {
namespace {

constexpr std::uint32_t kMiss = 0xFFFFFFFFu;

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

// The pinhole camera as a ray generator: the ray of pixel (x, y) is eye + t * dir with
// dir = corner + (x + 0.5) du + (y + 0.5) dv, whose component along `forward` is 1.
struct PixelRays {
  glm::vec3 eye, forward, corner, du, dv;
  float near, far;
};

PixelRays pixel_rays(const Camera& c) {
  const glm::dvec3 f = glm::normalize(c.target - c.eye);
  const glm::dvec3 r = glm::normalize(glm::cross(f, c.up));
  const glm::dvec3 u = glm::cross(r, f);
  const double half_h = std::tan(0.5 * c.fov_y_deg * std::numbers::pi / 180.0);
  const double half_w = half_h * static_cast<double>(c.width) / static_cast<double>(c.height);
  // Pixel centre (x + 0.5, y + 0.5) lies at right * (-half_w + 2 half_w (x + 0.5) / width) and
  // up * (half_h - 2 half_h (y + 0.5) / height) on the plane one unit ahead; row 0 is the top.
  return {glm::vec3(c.eye),
          glm::vec3(f),
          glm::vec3(f - half_w * r + half_h * u),
          glm::vec3(r * (2.0 * half_w / c.width)),
          glm::vec3(u * (-2.0 * half_h / c.height)),
          static_cast<float>(c.near),
          static_cast<float>(c.far)};
}

// One frame: ids and linear view depths of every pixel.
void trace(const EmbreeScene& es, const PixelRays& cam, int width, int height, std::uint32_t* ids, float* depths) {
  const int packets_x = (width + 3) / 4, packets_y = (height + 3) / 4;
  tbb::parallel_for(tbb::blocked_range<int>(0, packets_y), [&](const tbb::blocked_range<int>& rows) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    alignas(64) RTCRayHit16 rh;
    alignas(64) int valid[16];
    for (int py = rows.begin(); py != rows.end(); ++py)
      for (int px = 0; px < packets_x; ++px) {
        for (int k = 0; k < 16; ++k) {
          const int x = 4 * px + (k & 3), y = 4 * py + (k >> 2);
          valid[k] = x < width && y < height ? -1 : 0;
          const glm::vec3 d = cam.corner + (static_cast<float>(x) + 0.5f) * cam.du + (static_cast<float>(y) + 0.5f) * cam.dv;
          rh.ray.org_x[k] = cam.eye.x;
          rh.ray.org_y[k] = cam.eye.y;
          rh.ray.org_z[k] = cam.eye.z;
          rh.ray.dir_x[k] = d.x;
          rh.ray.dir_y[k] = d.y;
          rh.ray.dir_z[k] = d.z;
          rh.ray.tnear[k] = cam.near;  // t is the depth: the near and far planes, as the z-buffer clips
          rh.ray.tfar[k] = cam.far;
          rh.ray.time[k] = 0.0f;
          rh.ray.mask[k] = 0xFFFFFFFFu;
          rh.ray.id[k] = static_cast<unsigned>(k);
          rh.ray.flags[k] = 0;
          rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
          rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect16(valid, es.scene, &context, &rh);
        for (int k = 0; k < 16; ++k) {
          if (!valid[k]) continue;
          const int x = 4 * px + (k & 3), y = 4 * py + (k >> 2);
          const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
          if (rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) {
            ids[i] = kMiss;
            depths[i] = std::numeric_limits<float>::infinity();
          } else {
            ids[i] = es.first_triangle[rh.hit.geomID[k]] + rh.hit.primID[k];
            const float along = rh.ray.dir_x[k] * cam.forward.x + rh.ray.dir_y[k] * cam.forward.y + rh.ray.dir_z[k] * cam.forward.z;
            depths[i] = rh.ray.tfar[k] * along;
          }
        }
      }
  });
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
  const PixelRays cam = pixel_rays(b->camera);
  trace(es, cam, width, height, ids.data(), depths.data());  // warm up
  for (auto _ : state) {
    trace(es, cam, width, height, ids.data(), depths.data());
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
