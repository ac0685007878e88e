#include "raycast/ray_caster.hpp"

#include <algorithm>
#include <chrono>
#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <limits>
#include <memory>
#include <mutex>
#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>
#include <vector>

#include "core/clock.hpp"
#include "core/invariant.hpp"
#include "core/shading.hpp"
#include "core/pixel_ray_table.hpp"
#include "core/recent_values.hpp"
#include "core/view_transform.hpp"
#include "raycast/embree_device_p.hpp"
#include "raycast/ray_range_p.hpp"

namespace sightline::raycast {
namespace {

using Clock = StageClock;


RTCBuildQuality embree_quality(BvhQuality q) {
  switch (q) {
    case BvhQuality::Low: return RTC_BUILD_QUALITY_LOW;
    case BvhQuality::Medium: return RTC_BUILD_QUALITY_MEDIUM;
    case BvhQuality::High: return RTC_BUILD_QUALITY_HIGH;
  }
  return RTC_BUILD_QUALITY_MEDIUM;
}

// Packet shape over the image: 16 rays = 4x4 pixels, 8 = 4x2, 4 = 2x2, 1 = 1x1.
struct TileShape {
  int width, height;
};

TileShape tile_shape(int packet_size) {
  switch (packet_size) {
    case 1: return {1, 1};
    case 4: return {2, 2};
    case 8: return {4, 2};
    case 16: return {4, 4};
  }
  throw Error(ErrorKind::InvalidArgument, "RayCastOptions::packet_size",
              fmt::format("packet size must be 1, 4, 8 or 16, got {}", packet_size));
}

}  // namespace

struct RayCaster::Impl {
  EmbreeErrors errors;
  EmbreeMemory memory;  // outlives the device, whose monitor points at it
  DeviceHandle device;
  SceneHandle scene;
  glm::dvec3 local_origin{0.0};
  EmbreeRange range;  // what Embree's float32 can take of this scene's rays
  std::vector<std::uint32_t> first_id_of_geometry;  // geomID -> first global primitive id
  RayCastOptions options;
  const Scene* source = nullptr;
  double build_ms = 0.0;
  // The undistorted points of the last few lenses cast through (a calibrated camera's frames, a
  // rig's): a Newton solve per pixel otherwise, about the cost of the whole trace.
  RecentValues<LensPoints> lenses{4};

  std::uint32_t global_id(unsigned geom_id, unsigned prim_id) const { return first_id_of_geometry[geom_id] + prim_id; }

  // Depth of the pixel ray's intersection with the plane of triangle id, in double; the float32
  // distance from Embree when the ray is parallel to the plane.
  float refined_depth(std::uint32_t id, const glm::dvec3& origin, const glm::dvec3& direction, float embree_t) const {
    const Triangle& t = source->triangles[id];
    const glm::dvec3 a = source->vertices[t[0]], b = source->vertices[t[1]], c = source->vertices[t[2]];
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double denominator = glm::dot(n, direction);
    if (denominator == 0.0) return embree_t;
    return static_cast<float>(glm::dot(n, a - origin) / denominator);
  }

  template <int N, class RayHitN, class IntersectN>
  void trace_tile(const ViewTransform& view, const PixelRayTable& rays, int x0, int y0, TileShape shape, Frame& frame,
                  std::uint64_t& hits, IntersectN&& intersect_n) const;
};

RayCaster::RayCaster(const Scene& scene, const RayCastOptions& options, MemoryLedger* ledger, BuildMonitor* monitor)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.options = options;
  m.source = &scene;
  tile_shape(options.packet_size);  // validates
  create_device(m.device, m.errors, m.memory);
  const auto start = Clock::now();
  m.range = measure_scene_range(scene);  // refused before a BVH is built for it
  m.local_origin = m.range.origin;
  build_embree_scene(scene, m.local_origin, embree_quality(options.quality),
                     options.robust ? RTC_SCENE_FLAG_ROBUST : RTC_SCENE_FLAG_NONE, nullptr, m.device, m.errors, m.memory,
                     m.scene, m.first_id_of_geometry, ledger, monitor);
  m.build_ms = elapsed_ms(start);
}

RayCaster::~RayCaster() = default;

double RayCaster::build_ms() const { return impl_->build_ms; }

glm::dvec3 RayCaster::local_origin() const { return impl_->local_origin; }

template <int N, class RayHitN, class IntersectN>
void RayCaster::Impl::trace_tile(const ViewTransform& view, const PixelRayTable& rays, int x0, int y0, TileShape shape,
                                 Frame& frame, std::uint64_t& hits, IntersectN&& intersect_n) const {
  alignas(64) RayHitN packet;
  alignas(64) int valid[N];
  // Kept for the depth refinement: a distorted camera's direction costs a Newton solve.
  glm::dvec3 directions[N], origins[N];
  for (int k = 0; k < N; ++k) {
    const int x = x0 + k % shape.width, y = y0 + k / shape.width;
    valid[k] = (x < frame.width && y < frame.height) ? -1 : 0;
    const int cx = std::min(x, frame.width - 1), cy = std::min(y, frame.height - 1);
    const glm::dvec3 d = directions[k] = rays(cx, cy);
    origins[k] = view.orthographic ? view.pixel_ray_origin(cx, cy) : view.eye;  // parallel rays start per pixel
    set_packet_lane(packet, k, origins[k] - local_origin, d, view.near, view.far);
  }
  intersect_n(valid, packet);
  for (int k = 0; k < N; ++k) {
    if (!valid[k] || packet.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) continue;
    const int x = x0 + k % shape.width, y = y0 + k / shape.width;
    const std::size_t i = frame.index(x, y);
    frame.id[i] = global_id(packet.hit.geomID[k], packet.hit.primID[k]);
    // The direction's forward component is 1, so the ray parameter is the linear depth.
    frame.depth[i] = options.refine_depth ? refined_depth(frame.id[i], origins[k], directions[k], packet.ray.tfar[k])
                                          : packet.ray.tfar[k];
    ++hits;
  }
}

std::shared_ptr<const LensPoints> RayCaster::lens_points(const ViewTransform& view) const {
  if (!view.distortion) return nullptr;
  return impl_->lenses.find_or_make([&](const LensPoints& l) { return l.fit(view); }, [&] { return make_lens_points(view); });
}

Frame RayCaster::render(const Camera& camera, RayCastStats* stats, MemoryLedger* ledger, bool color) const {
  const Impl& m = *impl_;
  const ViewTransform view = make_view_transform(camera);
  MemoryLedger own(0);
  Frame frame = make_frame(camera.width, camera.height, ledger ? *ledger : own, color);
  const TileShape shape = tile_shape(m.options.packet_size);
  const int tiles_x = (camera.width + shape.width - 1) / shape.width;
  const int tiles_y = (camera.height + shape.height - 1) / shape.height;
  tbb::combinable<std::uint64_t> hit_counts([] { return std::uint64_t{0}; });

  // Trace: tile rows in parallel; each pixel is written by the one task that owns its tile.
  const auto start = Clock::now();
  const std::shared_ptr<const LensPoints> lens = lens_points(view);
  const PixelRayTable rays(view, lens.get());
  require_view_in_range(m.range, view, rays);
  tbb::parallel_for(tbb::blocked_range<int>(0, tiles_y), [&](const tbb::blocked_range<int>& rows) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = m.options.coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    std::uint64_t& hits = hit_counts.local();
    for (int ty = rows.begin(); ty != rows.end(); ++ty)
      for (int tx = 0; tx < tiles_x; ++tx) {
        const int x0 = tx * shape.width, y0 = ty * shape.height;
        switch (m.options.packet_size) {
          case 16:
            m.trace_tile<16, RTCRayHit16>(view, rays, x0, y0, shape, frame, hits, [&](int* valid, RTCRayHit16& p) {
              rtcIntersect16(valid, m.scene.scene, &context, &p);
            });
            break;
          case 8:
            m.trace_tile<8, RTCRayHit8>(view, rays, x0, y0, shape, frame, hits, [&](int* valid, RTCRayHit8& p) {
              rtcIntersect8(valid, m.scene.scene, &context, &p);
            });
            break;
          case 4:
            m.trace_tile<4, RTCRayHit4>(view, rays, x0, y0, shape, frame, hits, [&](int* valid, RTCRayHit4& p) {
              rtcIntersect4(valid, m.scene.scene, &context, &p);
            });
            break;
          default:
            m.trace_tile<1, RTCRayHit16>(view, rays, x0, y0, shape, frame, hits, [&](int*, RTCRayHit16& p) {
              RTCRayHit single{};
              single.ray = {p.ray.org_x[0], p.ray.org_y[0], p.ray.org_z[0], p.ray.tnear[0], p.ray.dir_x[0],
                            p.ray.dir_y[0], p.ray.dir_z[0], 0.0f, p.ray.tfar[0], 0xFFFFFFFFu, 0, 0};
              single.hit.geomID = RTC_INVALID_GEOMETRY_ID;
              single.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
              rtcIntersect1(m.scene.scene, &context, &single);
              p.ray.tfar[0] = single.ray.tfar;
              p.hit.geomID[0] = single.hit.geomID;
              p.hit.primID[0] = single.hit.primID;
            });
        }
      }
  });
  const double trace_ms = elapsed_ms(start);

  const auto resolve_start = Clock::now();
  if (color) resolve_colors_parallel(*m.source, camera, frame);
  if (stats) {
    stats->build_ms = m.build_ms;
    stats->trace_ms = trace_ms;
    stats->resolve_ms = elapsed_ms(resolve_start);
    stats->rays = frame.pixel_count();
    stats->hits = hit_counts.combine(std::plus<>());
  }
  return frame;
}

std::optional<RayHit> RayCaster::intersect(const glm::dvec3& origin, const glm::dvec3& direction, double t_near,
                                           double t_far) const {
  const Impl& m = *impl_;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  require_ray_in_range(m.range, origin, direction);
  const glm::dvec3 o = origin - m.local_origin;
  RTCRayHit rh{};
  rh.ray = {static_cast<float>(o.x), static_cast<float>(o.y), static_cast<float>(o.z), static_cast<float>(t_near),
            static_cast<float>(direction.x), static_cast<float>(direction.y), static_cast<float>(direction.z), 0.0f,
            static_cast<float>(t_far), 0xFFFFFFFFu, 0, 0};
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(m.scene.scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  return RayHit{m.global_id(rh.hit.geomID, rh.hit.primID), rh.ray.tfar, rh.hit.u, rh.hit.v};
}

Frame render_raycast(const Scene& scene, const Camera& camera, const RayCastOptions& options, RayCastStats* stats) {
  const RayCaster caster(scene, options);
  return caster.render(camera, stats);
}

}  // namespace sightline::raycast
