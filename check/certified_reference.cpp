#include "check/certified_reference.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <utility>
#include <vector>

#include "core/clock.hpp"
#include "core/exact_predicates.hpp"
#include "core/shading.hpp"

namespace sightline::check {
namespace {

constexpr double kFloatRelative = 0x1p-21;   // Embree's float32 reach, relative (twice the check's ray term)
constexpr double kTieRelative = 0x1p-19;     // ... in depth

// A pixel whose centre may lie within float32 reach of an edge of `triangle`.
struct EdgePair {
  std::uint32_t pixel, triangle;
  auto operator<=>(const EdgePair&) const = default;
};

struct ScreenPoint {
  double x, y, w;  // pixel coordinates (centre of pixel (i, j) at (i + 0.5, j + 0.5)), clip w
};

// The triangle clipped to near <= w <= far in clip space (w is affine in the world point, so
// clipping interpolates clip points directly), projected to pixel coordinates; empty when it is
// outside the depth range.
std::vector<ScreenPoint> clipped_projection(const ViewTransform& view, const std::array<ClipPoint, 3>& clip) {
  std::vector<ClipPoint> polygon(clip.begin(), clip.end()), next;
  for (const int side : {0, 1}) {
    const auto distance = [&](const ClipPoint& p) { return side == 0 ? p.w - view.near : view.far - p.w; };
    next.clear();
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const ClipPoint& a = polygon[i];
      const ClipPoint& b = polygon[(i + 1) % polygon.size()];
      const double da = distance(a), db = distance(b);
      if (da >= 0.0) next.push_back(a);
      if ((da >= 0.0) != (db >= 0.0)) {
        const double t = da / (da - db);
        next.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.w + t * (b.w - a.w)});
      }
    }
    polygon.swap(next);
    if (polygon.empty()) return {};
  }
  std::vector<ScreenPoint> out;
  out.reserve(polygon.size());
  for (const ClipPoint& p : polygon)
    out.push_back({(p.x / p.w + 1.0) * 0.5 * view.width, (1.0 - p.y / p.w) * 0.5 * view.height, p.w});
  return out;
}

double distance_to_segment(double px, double py, const ScreenPoint& a, const ScreenPoint& b) {
  const double ex = b.x - a.x, ey = b.y - a.y, length2 = ex * ex + ey * ey;
  const double t = length2 > 0.0 ? std::clamp(((px - a.x) * ex + (py - a.y) * ey) / length2, 0.0, 1.0) : 0.0;
  return std::hypot(px - (a.x + t * ex), py - (a.y + t * ey));
}

// Every pixel centre within `radius` of segment ab, along its major axis (a few centres per step).
template <class Mark>
void sweep_segment(const ScreenPoint& a, const ScreenPoint& b, double radius, int width, int height, Mark&& mark) {
  const bool x_major = std::abs(b.x - a.x) >= std::abs(b.y - a.y);
  const double a_major = x_major ? a.x : a.y, b_major = x_major ? b.x : b.y;
  const double a_minor = x_major ? a.y : a.x, b_minor = x_major ? b.y : b.x;
  const int major_size = x_major ? width : height, minor_size = x_major ? height : width;
  const double lo = std::min(a_major, b_major), hi = std::max(a_major, b_major);
  const int first = std::max(0, static_cast<int>(std::floor(lo - radius - 0.5)));
  const int last = std::min(major_size - 1, static_cast<int>(std::ceil(hi + radius - 0.5)));
  const double slope = hi > lo ? (b_minor - a_minor) / (b_major - a_major) : 0.0;  // |slope| <= 1
  const double reach = radius * std::sqrt(1.0 + slope * slope) + 1e-9;
  for (int i = first; i <= last; ++i) {
    const double centre = i + 0.5;
    const double along = std::clamp(centre, lo, hi);
    const double minor = hi > lo ? a_minor + (along - a_major) * slope : a_minor;
    const int j0 = std::max(0, static_cast<int>(std::floor(minor - reach - 0.5)));
    const int j1 = std::min(minor_size - 1, static_cast<int>(std::ceil(minor + reach - 0.5)));
    for (int j = j0; j <= j1; ++j) {
      const int x = x_major ? i : j, y = x_major ? j : i;
      if (distance_to_segment(x + 0.5, y + 0.5, a, b) <= radius) mark(x, y);
    }
  }
}

PlanePoints plane_of(const Scene& scene, std::uint32_t id) {
  const Triangle& t = scene.triangles[id];
  return {scene.vertices[t[0]], scene.vertices[t[1]], scene.vertices[t[2]]};
}

bool coplanar(const PlanePoints& p, const PlanePoints& q) {
  for (const glm::dvec3& v : q)
    if (orient3d(p[0], p[1], p[2], v) != 0) return false;
  return true;
}

double plane_depth(const Scene& scene, const ViewTransform& view, std::uint32_t id, const glm::dvec3& direction) {
  const PlanePoints p = plane_of(scene, id);
  const glm::dvec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
  return glm::dot(n, p[0] - view.eye) / glm::dot(n, direction);
}

}  // namespace

ReferenceStats certify_reference(const Scene& scene, const Camera& camera, const raycast::AllHitsCaster& all_hits,
                                 const glm::dvec3& local_origin, Frame& frame) {
  const auto start = StageClock::now();
  ReferenceStats stats;
  const ViewTransform view = make_view_transform(camera);
  const int width = frame.width, height = frame.height;
  const double focal_px = std::max(0.5 * width * view.scale_x, 0.5 * height * view.scale_y);
  const double eye_offset = glm::length(view.eye - local_origin);

  // 1. Edges: (pixel, triangle) wherever a centre is within the triangle's float32 reach of an edge.
  tbb::enumerable_thread_specific<std::vector<EdgePair>> local_pairs;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, scene.triangles.size(), 4096), [&](const auto& range) {
    std::vector<EdgePair>& pairs = local_pairs.local();
    for (std::size_t id = range.begin(); id != range.end(); ++id) {
      const Triangle& t = scene.triangles[id];
      std::array<ClipPoint, 3> clip;
      double extent = 0.0;
      for (int k = 0; k < 3; ++k) {
        clip[k] = view.to_clip(scene.vertices[t[k]]);
        extent = std::max(extent, glm::length(scene.vertices[t[k]] - local_origin));
      }
      const std::vector<ScreenPoint> polygon = clipped_projection(view, clip);
      if (polygon.empty()) continue;
      double nearest = view.far;
      for (const ScreenPoint& p : polygon) nearest = std::min(nearest, p.w);
      nearest = std::max(nearest, view.near);
      const double radius = focal_px * kFloatRelative * (1.0 + (extent + eye_offset) / nearest) + 1e-7;
      for (std::size_t k = 0; k < polygon.size(); ++k)
        sweep_segment(polygon[k], polygon[(k + 1) % polygon.size()], radius, width, height, [&](int x, int y) {
          pairs.push_back({static_cast<std::uint32_t>(frame.index(x, y)), static_cast<std::uint32_t>(id)});
        });
    }
  });
  std::vector<EdgePair> pairs;
  for (const std::vector<EdgePair>& p : local_pairs) pairs.insert(pairs.end(), p.begin(), p.end());
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());

  // 2. Ties: another surface (or a clip plane) within float32 reach of the hit in depth.
  std::vector<std::uint8_t> uncertain(frame.pixel_count(), 0);
  for (const EdgePair& p : pairs) uncertain[p.pixel] = 1;
  const double radius_term = kFloatRelative * (glm::length(scene.bounds.max - scene.bounds.min) * 0.5 + eye_offset);
  tbb::parallel_for(0, height, [&](int y) {
    for (int x = 0; x < width; ++x) {
      const std::size_t i = frame.index(x, y);
      const std::uint32_t hit = frame.id[i];
      if (hit == kNoHit || uncertain[i]) continue;
      const double t = frame.depth[i], reach = kTieRelative * t + radius_term;
      if (t - view.near <= reach || view.far - t <= reach) {
        uncertain[i] = 2;
        continue;
      }
      for (const raycast::LayerHit& other : all_hits.hits(view, view.pixel_ray_direction(x, y), t - reach, t + reach))
        if (other.id != hit) {
          uncertain[i] = 2;
          break;
        }
    }
  });

  // 3. Every uncertain pixel decided exactly among its candidates.
  struct RowResult {
    std::uint64_t decided = 0, corrected = 0, candidates = 0;
  };
  tbb::enumerable_thread_specific<RowResult> results;
  tbb::parallel_for(0, height, [&](int y) {
    RowResult& r = results.local();
    std::vector<std::uint32_t> candidates;
    auto pair_at = std::lower_bound(pairs.begin(), pairs.end(), EdgePair{static_cast<std::uint32_t>(frame.index(0, y)), 0});
    for (int x = 0; x < width; ++x) {
      const std::size_t i = frame.index(x, y);
      if (!uncertain[i]) continue;
      candidates.clear();
      while (pair_at != pairs.end() && pair_at->pixel < i) ++pair_at;
      for (auto p = pair_at; p != pairs.end() && p->pixel == i; ++p) candidates.push_back(p->triangle);
      if (frame.id[i] != kNoHit) candidates.push_back(frame.id[i]);
      const glm::dvec3 direction = view.pixel_ray_direction(x, y);
      for (const raycast::LayerHit& h : all_hits.hits(view, direction, view.near, view.far)) candidates.push_back(h.id);
      std::sort(candidates.begin(), candidates.end());
      candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
      std::uint32_t best = kNoHit;
      PlanePoints best_plane{};
      for (const std::uint32_t c : candidates) {
        const PlanePoints plane = plane_of(scene, c);
        if (pixel_ray_coverage(view, x, y, plane[0], plane[1], plane[2]) == RayCoverage::Outside) continue;
        // Candidates come in id order, so a coincident plane keeps the smaller id.
        if (best == kNoHit || (!coplanar(best_plane, plane) && nearer_plane_along_pixel_ray(view, x, y, plane, best_plane) > 0)) {
          best = c;
          best_plane = plane;
        }
      }
      ++r.decided;
      r.candidates += candidates.size();
      if (best != frame.id[i]) ++r.corrected;
      frame.id[i] = best;
      frame.depth[i] = best == kNoHit ? kNoDepth : static_cast<float>(plane_depth(scene, view, best, direction));
    }
  });
  for (const RowResult& r : results) {
    stats.decided += r.decided;
    stats.corrected += r.corrected;
    stats.candidates += r.candidates;
  }
  for (const std::uint8_t u : uncertain) {
    stats.near_edge += u == 1;
    stats.near_tie += u == 2;
  }
  if (stats.corrected > 0 && !frame.color.empty()) resolve_colors_parallel(scene, camera, frame);
  stats.certify_ms = elapsed_ms(start);
  return stats;
}

}  // namespace sightline::check
