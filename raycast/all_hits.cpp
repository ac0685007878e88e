#include "raycast/all_hits.hpp"
#include "core/clock.hpp"

#include <algorithm>
#include <chrono>
#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include "core/invariant.hpp"
#include "core/composite.hpp"
#include "core/shading.hpp"
#include "raycast/embree_device_p.hpp"
#include "raycast/ray_range_p.hpp"

namespace sightline::raycast {
namespace {

using Clock = StageClock;


struct RawHit {
  unsigned geom_id, prim_id;
  float t;
  unsigned ray;  // the ray's id: its lane in a packet
};

// The intersection context handed to Embree, extended with where the filter records hits
// (Embree passes our context pointer back to the filter).
struct GatherContext {
  RTCIntersectContext context;
  std::vector<RawHit>* hits;
  // With `skipped`: per ray (by its id), the one primitive not to record (given as a global id).
  const std::uint32_t* skipped = nullptr;
  const std::uint32_t* first_id_of_geometry = nullptr;
};

void record_and_reject(const RTCFilterFunctionNArguments* args) {
  auto* gather = reinterpret_cast<GatherContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] == 0) continue;
    args->valid[i] = 0;  // reject: traversal continues past this hit
    const unsigned geom = RTCHitN_geomID(args->hit, args->N, i), prim = RTCHitN_primID(args->hit, args->N, i);
    const unsigned ray = RTCRayN_id(args->ray, args->N, i);
    if (gather->skipped && gather->first_id_of_geometry[geom] + prim == gather->skipped[ray]) continue;
    gather->hits->push_back({geom, prim, RTCRayN_tfar(args->ray, args->N, i), ray});
  }
}

}  // namespace

struct AllHitsCaster::Impl {
  EmbreeErrors errors;
  EmbreeMemory memory;  // outlives the device, whose monitor points at it
  DeviceHandle device;
  SceneHandle scene;
  glm::dvec3 local_origin{0.0};
  EmbreeRange range;  // what Embree's float32 can take of this scene's rays
  std::vector<std::uint32_t> first_id_of_geometry;
  const Scene* source = nullptr;
  double build_ms = 0.0;

  // Depth where the ray meets the triangle's plane, in double (as the primary caster refines it).
  double depth_of(std::uint32_t id, const ViewTransform& view, const glm::dvec3& origin, const glm::dvec3& direction,
                  float embree_t) const {
    const Triangle& t = source->triangles[id];
    const glm::dvec3 a = source->vertices[t[0]], b = source->vertices[t[1]], c = source->vertices[t[2]];
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double denominator = glm::dot(n, direction);
    if (denominator == 0.0) return embree_t;
    return glm::dot(n, a - origin) / denominator * glm::dot(direction, view.forward);
  }
};

AllHitsCaster::AllHitsCaster(const Scene& scene, MemoryLedger* ledger) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.source = &scene;
  create_device(m.device, m.errors, m.memory);
  const auto start = Clock::now();
  m.range = measure_scene_range(scene);  // refused before a BVH is built for it
  m.local_origin = m.range.origin;
  build_embree_scene(scene, m.local_origin, RTC_BUILD_QUALITY_HIGH, RTC_SCENE_FLAG_ROBUST, &record_and_reject, m.device,
                     m.errors, m.memory, m.scene, m.first_id_of_geometry, ledger);
  m.build_ms = elapsed_ms(start);
}

AllHitsCaster::~AllHitsCaster() = default;

std::vector<LayerHit> AllHitsCaster::hits(const ViewTransform& view, int x, int y) const {
  return hits(view, view.pixel_ray_origin(x, y), view.pixel_ray_direction(x, y), view.near, view.far);
}

std::vector<LayerHit> AllHitsCaster::hits(const ViewTransform& view, const glm::dvec3& d, double t_near, double t_far) const {
  return hits(view, view.eye, d, t_near, t_far);
}

std::vector<LayerHit> AllHitsCaster::hits(const ViewTransform& view, const glm::dvec3& origin, const glm::dvec3& d,
                                          double t_near, double t_far) const {
  const Impl& m = *impl_;
  std::vector<RawHit> raw;
  GatherContext gather;
  rtcInitIntersectContext(&gather.context);
  gather.hits = &raw;
  require_ray_in_range(m.range, origin, d);
  const glm::dvec3 o = origin - m.local_origin;
  RTCRayHit rh{};
  rh.ray = {static_cast<float>(o.x), static_cast<float>(o.y), static_cast<float>(o.z), static_cast<float>(t_near),
            static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z), 0.0f,
            static_cast<float>(t_far), 0xFFFFFFFFu, 0, 0};
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(m.scene.scene, &gather.context, &rh);

  // One entry per primitive, nearest first, ties by id.
  std::vector<LayerHit> layers;
  layers.reserve(raw.size());
  for (const RawHit& h : raw) {
    const std::uint32_t id = m.first_id_of_geometry[h.geom_id] + h.prim_id;
    layers.push_back({id, m.depth_of(id, view, origin, d, h.t)});
  }
  std::sort(layers.begin(), layers.end(), [](const LayerHit& a, const LayerHit& b) { return a.id < b.id; });
  layers.erase(std::unique(layers.begin(), layers.end(), [](const LayerHit& a, const LayerHit& b) { return a.id == b.id; }),
               layers.end());
  std::stable_sort(layers.begin(), layers.end(), [](const LayerHit& a, const LayerHit& b) { return a.depth < b.depth; });
  return layers;
}

void AllHitsCaster::ids_in_windows16(const ViewTransform& view, const glm::dvec3 (&directions)[16], const double (&t_near)[16],
                                     const double (&t_far)[16], const bool (&valid)[16],
                                     std::vector<std::uint32_t> (&ids)[16], const glm::dvec3* origins,
                                     const std::uint32_t* skipped) const {
  const Impl& m = *impl_;
  thread_local std::vector<RawHit> raw;  // one packet per 4x4 pixels of a frame: kept, not allocated each time
  raw.clear();
  GatherContext gather;
  rtcInitIntersectContext(&gather.context);
  gather.context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  gather.hits = &raw;
  gather.skipped = skipped;
  gather.first_id_of_geometry = m.first_id_of_geometry.data();
  const glm::dvec3 o = view.eye - m.local_origin;
  alignas(64) RTCRayHit16 packet;
  alignas(64) int mask[16];
  for (int k = 0; k < 16; ++k) {
    mask[k] = valid[k] ? -1 : 0;
    ids[k].clear();
    if (valid[k]) require_ray_in_range(m.range, origins ? origins[k] : view.eye, directions[k]);
    set_packet_lane(packet, k, origins ? origins[k] - m.local_origin : o, directions[k], t_near[k], t_far[k]);
  }
  rtcIntersect16(mask, m.scene.scene, &gather.context, &packet);
  for (const RawHit& h : raw) {
    std::vector<std::uint32_t>& list = ids[h.ray];
    const std::uint32_t id = m.first_id_of_geometry[h.geom_id] + h.prim_id;
    if (std::find(list.begin(), list.end(), id) == list.end()) list.push_back(id);
  }
}

Frame AllHitsCaster::render(const Camera& camera, AllHitsStats* stats, MemoryLedger* ledger) const {
  const Impl& m = *impl_;
  const ViewTransform view = make_view_transform(camera);
  MemoryLedger own(0);
  Frame frame = make_frame(camera.width, camera.height, ledger ? *ledger : own);
  const glm::vec3 background = background_linear();
  struct Counts {
    std::uint64_t hits = 0, max_layers = 0;
  };
  tbb::combinable<Counts> counts;
  const auto start = Clock::now();
  tbb::parallel_for(tbb::blocked_range<int>(0, camera.height), [&](const tbb::blocked_range<int>& rows) {
    Counts& c = counts.local();
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < camera.width; ++x) {
        const std::vector<LayerHit> layers = hits(view, x, y);
        c.hits += layers.size();
        c.max_layers = std::max<std::uint64_t>(c.max_layers, layers.size());
        if (layers.empty()) continue;
        // Back to front: an opaque layer replaces what is behind it, a translucent one blends over.
        glm::vec3 color = background;
        for (auto it = layers.rbegin(); it != layers.rend(); ++it) {
          const glm::vec3 shade = shade_primitive(*m.source, it->id, camera.eye);
          const float opacity = m.source->mesh_of(it->id).opacity;
          color = opacity < 1.0f ? composite_over(color, shade, opacity) : shade;
        }
        const std::size_t i = frame.index(x, y);
        frame.color[i] = color;
        frame.id[i] = layers.front().id;
        frame.depth[i] = static_cast<float>(layers.front().depth);
      }
  });
  if (stats) {
    stats->build_ms = m.build_ms;
    stats->trace_ms = elapsed_ms(start);
    stats->rays = frame.pixel_count();
    const Counts total = counts.combine([](Counts a, const Counts& b) {
      a.hits += b.hits;
      a.max_layers = std::max(a.max_layers, b.max_layers);
      return a;
    });
    stats->hits = total.hits;
    stats->max_layers = total.max_layers;
  }
  return frame;
}

}  // namespace sightline::raycast
