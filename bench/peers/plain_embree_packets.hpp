// The frame of a plain Embree program, as a user would write it, shared by the two plain peers
// (plain_embree_peer.cpp in zbuffer_bench, plain_embree_oneshot.cpp alone): 4x4-pixel packets of
// rays through the pixel centres of a look-at pinhole camera, rtcIntersect16 with the coherent
// context flag, rows of packets spread over TBB tasks. Every pixel gets a uint32 id (the geometry's
// first id plus the primitive, 0xFFFFFFFF for a miss) and a float linear view depth (+inf for a
// miss). Nothing from Sightline: Embree, GLM and TBB only.
#pragma once

#include <cmath>
#include <cstdint>
#include <embree3/rtcore.h>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <limits>
#include <numbers>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace sightline::bench::plain {

inline constexpr std::uint32_t kMiss = 0xFFFFFFFFu;

// The ray of pixel (x, y) is eye + t * dir with dir = corner + (x + 0.5) du + (y + 0.5) dv, whose
// component along `forward` is 1; t runs over [near, far], the planes a z-buffer clips to.
struct PacketCamera {
  glm::vec3 eye, forward, corner, du, dv;
  float near = 0.0f, far = 0.0f;
  int width = 0, height = 0;
};

inline PacketCamera packet_camera(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up, double fov_y_deg,
                                  int width, int height, double near, double far) {
  const glm::dvec3 f = glm::normalize(target - eye);
  const glm::dvec3 r = glm::normalize(glm::cross(f, up));
  const glm::dvec3 u = glm::cross(r, f);
  const double half_h = std::tan(0.5 * fov_y_deg * std::numbers::pi / 180.0);
  const double half_w = half_h * static_cast<double>(width) / static_cast<double>(height);
  // Pixel centre (x + 0.5, y + 0.5) lies at right * (-half_w + 2 half_w (x + 0.5) / width) and
  // up * (half_h - 2 half_h (y + 0.5) / height) on the plane one unit ahead; row 0 is the top.
  return {glm::vec3(eye),
          glm::vec3(f),
          glm::vec3(f - half_w * r + half_h * u),
          glm::vec3(r * (2.0 * half_w / width)),
          glm::vec3(u * (-2.0 * half_h / height)),
          static_cast<float>(near),
          static_cast<float>(far),
          width,
          height};
}

// One frame into ids and depths (width * height each, row-major). first_id[g]: the id of
// geometry g's primitive 0.
inline void trace_packets(RTCScene scene, const PacketCamera& cam, const std::uint32_t* first_id, std::uint32_t* ids,
                          float* depths) {
  const int width = cam.width, height = cam.height;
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
          rh.ray.tnear[k] = cam.near;
          rh.ray.tfar[k] = cam.far;
          rh.ray.time[k] = 0.0f;
          rh.ray.mask[k] = 0xFFFFFFFFu;
          rh.ray.id[k] = static_cast<unsigned>(k);
          rh.ray.flags[k] = 0;
          rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
          rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect16(valid, scene, &context, &rh);
        for (int k = 0; k < 16; ++k) {
          if (!valid[k]) continue;
          const int x = 4 * px + (k & 3), y = 4 * py + (k >> 2);
          const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
          if (rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) {
            ids[i] = kMiss;
            depths[i] = std::numeric_limits<float>::infinity();
          } else {
            ids[i] = first_id[rh.hit.geomID[k]] + rh.hit.primID[k];
            const float along = rh.ray.dir_x[k] * cam.forward.x + rh.ray.dir_y[k] * cam.forward.y + rh.ray.dir_z[k] * cam.forward.z;
            depths[i] = rh.ray.tfar[k] * along;
          }
        }
      }
  });
}

}  // namespace sightline::bench::plain
