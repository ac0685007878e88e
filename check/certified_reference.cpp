#include "check/certified_reference.hpp"
#include "check/pixel_classifier.hpp"
#include "check/plane_samples.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <memory>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <utility>
#include <vector>

#include "core/clock.hpp"
#include "core/exact_predicates.hpp"
#include "core/pixel_ray_table.hpp"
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
// clipping interpolates clip points directly), projected to pixel coordinates: up to five points,
// none when it is outside the depth range.
struct ScreenPolygon {
  std::array<ScreenPoint, 5> points;
  int size = 0;
};

ScreenPoint projected(const ViewTransform& view, const ClipPoint& p) {
  return {(p.x / p.w + 1.0) * 0.5 * view.width, (1.0 - p.y / p.w) * 0.5 * view.height, p.w};
}

bool within_depth_range(const ViewTransform& view, const ClipPoint& p) {
  return p.depth - view.near >= 0.0 && view.far - p.depth >= 0.0;  // as clipped_projection's tests
}

ScreenPolygon clipped_projection(const ViewTransform& view, const std::array<ClipPoint, 3>& clip) {
  std::array<ClipPoint, 5> polygon{clip[0], clip[1], clip[2]}, next;
  int size = 3;
  for (const int side : {0, 1}) {
    // On depth: w itself for a pinhole; an orthographic view's w is 1.
    const auto distance = [&](const ClipPoint& p) { return side == 0 ? p.depth - view.near : view.far - p.depth; };
    bool all_inside = true;
    for (int i = 0; i < size; ++i) all_inside = all_inside && distance(polygon[i]) >= 0.0;
    if (all_inside) continue;
    int count = 0;
    for (int i = 0; i < size; ++i) {
      const ClipPoint& a = polygon[i];
      const ClipPoint& b = polygon[(i + 1) % size];
      const double da = distance(a), db = distance(b);
      if (da >= 0.0) next[count++] = a;
      if ((da >= 0.0) != (db >= 0.0)) {
        const double t = da / (da - db);
        next[count++] = {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.w + t * (b.w - a.w), a.depth + t * (b.depth - a.depth)};
      }
    }
    polygon = next;
    size = count;
    if (size == 0) return {};
  }
  ScreenPolygon out;
  out.size = size;
  for (int i = 0; i < size; ++i) out.points[i] = projected(view, polygon[i]);
  return out;
}

double squared_distance_to_segment(double px, double py, const ScreenPoint& a, const ScreenPoint& b) {
  const double ex = b.x - a.x, ey = b.y - a.y, length2 = ex * ex + ey * ey;
  const double t = length2 > 0.0 ? std::clamp(((px - a.x) * ex + (py - a.y) * ey) / length2, 0.0, 1.0) : 0.0;
  const double dx = px - (a.x + t * ex), dy = py - (a.y + t * ey);
  return dx * dx + dy * dy;
}

// Every pixel centre within reach of segment ab, along its major axis (a few centres per step). The
// reach at a point of the segment is scale / w + extra: a float32 error in world space grows on
// screen as one over the depth, and 1 / w is affine along the projected segment, so the reach of the
// part of the segment near a column is its larger value at either end of that part.
template <class Mark>
void sweep_segment(const ScreenPoint& a, const ScreenPoint& b, double scale, double extra, int width, int height, Mark&& mark) {
  const bool x_major = std::abs(b.x - a.x) >= std::abs(b.y - a.y);
  const double a_major = x_major ? a.x : a.y, b_major = x_major ? b.x : b.y;
  const double a_minor = x_major ? a.y : a.x, b_minor = x_major ? b.y : b.x;
  const int major_size = x_major ? width : height, minor_size = x_major ? height : width;
  const double lo = std::min(a_major, b_major), hi = std::max(a_major, b_major);
  const double inv_a = 1.0 / a.w, inv_b = 1.0 / b.w;
  const double widest = scale * std::max(inv_a, inv_b) + extra;
  // Centres i + 0.5 within [lo - widest, hi + widest] along the major axis; across it, those within
  // reach of the line there (reach sec(angle)), plus the reach again for the end caps, where the
  // minor position is the end point's rather than the extended line's.
  // Clamped as doubles: a far-projected end (a focal length of 1e12 pixels) is past any int.
  const auto index = [](double v, int size) { return static_cast<int>(std::clamp(v, -1.0, static_cast<double>(size))); };
  const int first = std::max(0, index(std::ceil(lo - widest - 0.5), major_size));
  const int last = std::min(major_size - 1, index(std::floor(hi + widest - 0.5), major_size));
  const double span = b_major - a_major;
  const double slope = hi > lo ? (b_minor - a_minor) / span : 0.0;  // |slope| <= 1
  const double secant = std::sqrt(1.0 + slope * slope) + 1.0;
  // The segment's parameter within (1 + widest) pixels of a column (the part whose points can be
  // nearest to one of its centres), and the reach there.
  const double window = hi > lo ? (1.0 + widest) / std::abs(span) : 1.0;
  const auto reach_near = [&](double u) {
    const double u0 = std::clamp(u - window, 0.0, 1.0), u1 = std::clamp(u + window, 0.0, 1.0);
    return scale * std::max(inv_a + u0 * (inv_b - inv_a), inv_a + u1 * (inv_b - inv_a)) + extra;
  };
  // No radius exceeds the widest, so a column none of whose centres is within widest * secant of
  // the line there has no centre within reach: most columns of most edges (the reach is a small
  // fraction of a pixel), dismissed before the reach near them is worked out.
  const double column_bound = widest * secant * (1.0 + 0x1p-40) + 2e-9;
  for (int i = first; i <= last; ++i) {
    const double centre = i + 0.5;
    const double along = std::clamp(centre, lo, hi);
    const double minor = hi > lo ? a_minor + (along - a_major) * slope : a_minor;
    const double row = minor - 0.5;  // centres j + 0.5: the nearest is at j = round(row)
    if (std::abs(row - std::floor(row + 0.5)) > column_bound) continue;
    const double u = hi > lo ? (along - a_major) / span : 0.0;
    const double radius = hi > lo ? reach_near(u) : widest;
    const double reach = radius * secant + 1e-9;
    const int j0 = std::max(0, index(std::ceil(minor - reach - 0.5), minor_size));
    const int j1 = std::min(minor_size - 1, index(std::floor(minor + reach - 0.5), minor_size));
    for (int j = j0; j <= j1; ++j) {
      const int x = x_major ? i : j, y = x_major ? j : i;
      if (squared_distance_to_segment(x + 0.5, y + 0.5, a, b) <= radius * radius) mark(x, y);
    }
  }
}

// Calls visit(pixel) for every sample in the box [lo_x, hi_x] x [lo_y, hi_y] and returns true, when
// the box covers at most 16 cells; else returns false without a call (a large box is swept).
template <class Visit>
bool visit_samples_in_small_box(const PlaneSamples& s, double lo_x, double hi_x, double lo_y, double hi_y, Visit&& visit) {
  const auto cell = [&](double v, double lo, int n) { return static_cast<int>(std::clamp(std::floor((v - lo) / s.cell), -1.0, double(n))); };
  const int i0 = std::max(0, cell(lo_x, s.lo_x, s.columns)), i1 = std::min(s.columns - 1, cell(hi_x, s.lo_x, s.columns));
  const int j0 = std::max(0, cell(lo_y, s.lo_y, s.rows)), j1 = std::min(s.rows - 1, cell(hi_y, s.lo_y, s.rows));
  if (i0 > i1 || j0 > j1) return true;
  if ((i1 - i0 + 1) * (j1 - j0 + 1) > 16) return false;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * static_cast<std::size_t>(s.columns) + static_cast<std::size_t>(i);
      for (std::uint32_t k = s.start[c]; k < s.start[c + 1]; ++k) {
        const std::uint32_t pixel = s.pixels[k];
        const glm::dvec2 p = s.position[pixel];
        if (p.x >= lo_x && p.x <= hi_x && p.y >= lo_y && p.y <= hi_y) visit(pixel);
      }
    }
  return true;
}

// Whether some sample lies in the box (true, without looking, for a box over more than 16 cells).
bool any_sample_in(const PlaneSamples& s, double lo_x, double hi_x, double lo_y, double hi_y) {
  bool any = false;
  return !visit_samples_in_small_box(s, lo_x, hi_x, lo_y, hi_y, [&](std::uint32_t) { any = true; }) || any;
}

// Every sample within reach of segment ab (as sweep_segment's, in plane pixels): the cells within
// reach plus their half diagonal are swept, and each of their samples is measured.
template <class Mark>
void sweep_segment_samples(const PlaneSamples& s, const ScreenPoint& a, const ScreenPoint& b, double scale, double extra,
                           Mark&& mark) {
  const auto in_cells = [&](const ScreenPoint& p) { return ScreenPoint{(p.x - s.lo_x) / s.cell, (p.y - s.lo_y) / s.cell, p.w}; };
  const double ex = b.x - a.x, ey = b.y - a.y, length2 = ex * ex + ey * ey;
  const double inv_a = 1.0 / a.w, inv_b = 1.0 / b.w;
  const double widest = scale * std::max(inv_a, inv_b) + extra;
  const double window = length2 > 0.0 ? (1.0 + widest) / std::sqrt(length2) : 1.0;
  const auto inv_at = [&](double u) { return inv_a + std::clamp(u, 0.0, 1.0) * (inv_b - inv_a); };
  const auto measure = [&](std::uint32_t pixel) {
    const glm::dvec2 p = s.position[pixel];
    const double u = length2 > 0.0 ? ((p.x - a.x) * ex + (p.y - a.y) * ey) / length2 : 0.0;
    const double radius = scale * std::max(inv_at(u - window), inv_at(u + window)) + extra;
    if (squared_distance_to_segment(p.x, p.y, a, b) <= radius * radius) mark(pixel);
  };
  // A short segment: the samples in its box grown by the reach (most are not, and cost a compare).
  if (visit_samples_in_small_box(s, std::min(a.x, b.x) - widest, std::max(a.x, b.x) + widest, std::min(a.y, b.y) - widest,
                                 std::max(a.y, b.y) + widest, measure))
    return;
  sweep_segment(in_cells(a), in_cells(b), scale / s.cell, extra / s.cell + 0.7072, s.columns, s.rows, [&](int i, int j) {
    const std::size_t c = static_cast<std::size_t>(j) * static_cast<std::size_t>(s.columns) + static_cast<std::size_t>(i);
    for (std::uint32_t k = s.start[c]; k < s.start[c + 1]; ++k) measure(s.pixels[k]);
  });
}

PlanePoints plane_of(const Scene& scene, std::uint32_t id) {
  const Triangle& t = scene.triangles[id];
  return {scene.vertices[t[0]], scene.vertices[t[1]], scene.vertices[t[2]]};
}

// Whether triangles a and b lie in exactly one plane, decided once per pair and row (`memo`); a
// vertex they share is on both planes and is not tested (an exactly zero orientation is the
// expensive kind).
class CoplanarMemo {
 public:
  CoplanarMemo(const Scene& scene, const raster::PlaneGroups* planes) : scene_(scene), planes_(planes) {}
  bool operator()(std::uint32_t a, std::uint32_t b) {
    if (planes_ && planes_->group[a] == planes_->group[b]) return true;  // one exact plane, known once per scene
    const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
    for (const auto& [k, v] : memo_)
      if (k == key) return v;
    const Triangle& ta = scene_.triangles[a];
    const Triangle& tb = scene_.triangles[b];
    bool same = true;
    for (std::uint32_t v : tb) {
      if (v == ta[0] || v == ta[1] || v == ta[2]) continue;
      const glm::dvec3& p = scene_.vertices[v];
      if (scene_.vertices[ta[0]] == p || scene_.vertices[ta[1]] == p || scene_.vertices[ta[2]] == p) continue;
      if (orient3d(scene_.vertices[ta[0]], scene_.vertices[ta[1]], scene_.vertices[ta[2]], p) != 0) {
        same = false;
        break;
      }
    }
    if (memo_.size() >= 64) memo_.erase(memo_.begin());
    memo_.emplace_back(key, same);
    return same;
  }

 private:
  const Scene& scene_;
  const raster::PlaneGroups* planes_;
  std::vector<std::pair<std::uint64_t, bool>> memo_;  // the row's recent pairs
};

// Depth of a triangle's plane on the ray origin + t direction (direction's forward component 1),
// from its normal and first vertex, kept for the last few triangles asked: a band of pixels meets
// the same few again and again.
class PlaneDepths {
 public:
  explicit PlaneDepths(const Scene& scene) : scene_(scene) {}
  double operator()(std::uint32_t id, const glm::dvec3& origin, const glm::dvec3& direction) {
    Entry& e = entries_[id % kEntries];
    if (e.id != id) {
      const PlanePoints p = plane_of(scene_, id);
      e = {id, glm::cross(p[1] - p[0], p[2] - p[0]), p[0]};
    }
    return glm::dot(e.normal, e.point - origin) / glm::dot(e.normal, direction);
  }

 private:
  static constexpr std::uint32_t kEntries = 16;
  struct Entry {
    std::uint32_t id = kNoHit;
    glm::dvec3 normal{0.0}, point{0.0};
  };
  const Scene& scene_;
  std::array<Entry, kEntries> entries_{};
};

}  // namespace

ReferenceStats certify_reference(const Scene& scene, const Camera& camera, const raycast::AllHitsCaster& all_hits,
                                 const glm::dvec3& local_origin, Frame& frame, std::shared_ptr<const LensPoints> lens,
                                 std::shared_ptr<const PlaneSamples> samples, const raster::PlaneGroups* planes) {
  const auto start = StageClock::now();
  ReferenceStats stats;
  ViewTransform view = make_view_transform(camera);
  if (view.distortion && !(lens && lens->fit(view))) lens = std::make_shared<const LensPoints>(make_lens_points(view));
  view = with_lens(std::move(view), std::move(lens));
  const int width = frame.width, height = frame.height;
  // A distorted view's centres are samples on the pinhole plane, where its edges are swept.
  if (view.distortion && !(samples && samples->fit(view))) samples = std::make_shared<const PlaneSamples>(bin_plane_samples(view));
  const PlaneSamples* plane_samples = view.distortion ? samples.get() : nullptr;
  // The focal length in pixels, times how much more a float32 error moves the widest ray's image.
  const double focal_px = std::max(0.5 * width * view.scale_x, 0.5 * height * view.scale_y) * float_reach_spread(view);
  // An orthographic view's rays start across the image's extent (up to its half diagonal from the
  // eye), and its float32 reach on screen does not shrink with depth: every depth divisor is 1.
  const bool ortho = view.orthographic;
  const double eye_offset = glm::length(view.eye - local_origin) + (ortho ? std::hypot(1.0 / view.scale_x, 1.0 / view.scale_y) : 0.0);
  const double depth_floor = ortho ? 1.0 : view.near;

  // 1. Edges: (pixel, triangle) wherever a centre is within the triangle's float32 reach of an edge.
  std::vector<ClipPoint> clip_of(scene.vertices.size());
  std::vector<double> extent_of(scene.vertices.size());  // |v - o|
  // Each vertex projected once where it lies within the depth range (a NaN w marks the rest): a
  // triangle of three such vertices needs no clipping, and most triangles are one.
  std::vector<ScreenPoint> screen_of(scene.vertices.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, scene.vertices.size(), 8192), [&](const auto& range) {
    for (std::size_t v = range.begin(); v != range.end(); ++v) {
      clip_of[v] = view.to_clip(scene.vertices[v]);
      extent_of[v] = glm::length(scene.vertices[v] - local_origin);
      screen_of[v] = within_depth_range(view, clip_of[v]) ? projected(view, clip_of[v])
                                                           : ScreenPoint{0.0, 0.0, std::numeric_limits<double>::quiet_NaN()};
    }
  });
  double largest_extent = 0.0;
  for (const double e : extent_of) largest_extent = std::max(largest_extent, e);
  const bool cull_beside = !view.distortion && focal_px * kFloatRelative * (1.0 + (largest_extent + eye_offset) / depth_floor) < 0.25;
  tbb::enumerable_thread_specific<std::vector<EdgePair>> local_pairs;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, scene.triangles.size(), 4096), [&](const auto& range) {
    std::vector<EdgePair>& pairs = local_pairs.local();
    for (std::size_t id = range.begin(); id != range.end(); ++id) {
      const Triangle& t = scene.triangles[id];
      const std::array<ClipPoint, 3> clip{clip_of[t[0]], clip_of[t[1]], clip_of[t[2]]};
      // Wholly beside the view (all three vertices past one side plane of the frustum): its
      // projection is off the image, more than half a pixel from every centre (when the reach is less).
      const auto beyond = [&](auto&& outside) { return outside(clip[0]) && outside(clip[1]) && outside(clip[2]); };
      const double margin = 1e-6;  // in clip units relative to w: far more than any float32 reach
      if (cull_beside && (beyond([&](const ClipPoint& c) { return c.x > c.w * (1 + margin) + margin; }) ||
          beyond([&](const ClipPoint& c) { return c.x < -c.w * (1 + margin) - margin; }) ||
          beyond([&](const ClipPoint& c) { return c.y > c.w * (1 + margin) + margin; }) ||
          beyond([&](const ClipPoint& c) { return c.y < -c.w * (1 + margin) - margin; })))
        continue;
      const double extent = std::max({extent_of[t[0]], extent_of[t[1]], extent_of[t[2]]});
      ScreenPolygon polygon;
      if (!std::isnan(screen_of[t[0]].w) && !std::isnan(screen_of[t[1]].w) && !std::isnan(screen_of[t[2]].w)) {
        polygon.points = {screen_of[t[0]], screen_of[t[1]], screen_of[t[2]]};
        polygon.size = 3;
      } else {
        polygon = clipped_projection(view, clip);
        if (polygon.size == 0) continue;
      }
      double lo_x = 1e300, hi_x = -1e300, lo_y = 1e300, hi_y = -1e300, nearest = view.far;
      for (int k = 0; k < polygon.size; ++k) {
        const ScreenPoint& p = polygon.points[k];
        nearest = std::min(nearest, p.w);
        lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x), lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
      }
      // The float32 reach at a point of depth w: focal 2^-21 (1 + (max_v |v - o| + |eye - o|) / w).
      const double scale = focal_px * kFloatRelative * (extent + eye_offset), extra = focal_px * kFloatRelative + 1e-7;
      const double widest = scale / (ortho ? 1.0 : std::max(nearest, view.near)) + extra;
      const auto pair_with = [&](std::size_t pixel) {
        pairs.push_back({static_cast<std::uint32_t>(pixel), static_cast<std::uint32_t>(id)});
      };
      if (plane_samples) {
        const PlaneSamples& s = *plane_samples;
        // As below: every edge lies in the box, so no sample is within reach unless one is in the
        // box grown by the reach.
        if (!any_sample_in(s, lo_x - widest, hi_x + widest, lo_y - widest, hi_y + widest)) continue;
        for (int k = 0; k < polygon.size; ++k)
          sweep_segment_samples(s, polygon.points[k], polygon.points[(k + 1) % polygon.size], scale, extra, pair_with);
        continue;
      }
      if (hi_x < -widest || lo_x > width + widest || hi_y < -widest || lo_y > height + widest) continue;  // off the image
      // Every edge lies in the box, so no centre is within reach of one unless a centre column and
      // a centre row (i + 0.5) cross the box grown by the reach: most small triangles fall between.
      if (std::ceil(lo_x - widest - 0.5) > std::floor(hi_x + widest - 0.5) ||
          std::ceil(lo_y - widest - 0.5) > std::floor(hi_y + widest - 0.5))
        continue;
      for (int k = 0; k < polygon.size; ++k)
        sweep_segment(polygon.points[k], polygon.points[(k + 1) % polygon.size], scale, extra, width, height,
                      [&](int x, int y) { pair_with(frame.index(x, y)); });
    }
  });
  std::vector<EdgePair> pairs;
  for (const std::vector<EdgePair>& p : local_pairs) pairs.insert(pairs.end(), p.begin(), p.end());
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());

  // 2. Ties, a 4x4 tile of rays at a time: another surface within float32 reach of the hit in depth
  //    (or a clip plane that close). 3. Every uncertain pixel decided exactly among its candidates.
  enum : std::uint8_t { kCertain = 0, kNearEdge = 1, kNearTie = 2, kAtClip = 3 };
  std::vector<std::uint8_t> uncertain(frame.pixel_count(), kCertain);
  for (const EdgePair& p : pairs) uncertain[p.pixel] = kNearEdge;
  const double radius_term = kFloatRelative * (glm::length(scene.bounds.max - scene.bounds.min) * 0.5 + eye_offset);
  const auto reach_at = [&](double depth) { return kTieRelative * depth + radius_term; };
  struct BandResult {
    std::uint64_t decided = 0, corrected = 0, candidates = 0;
  };
  tbb::enumerable_thread_specific<BandResult> results;
  const int bands = (height + 3) / 4;
  const PixelRayTable rays(view);
  tbb::parallel_for(0, bands, [&](int band) {
    BandResult& r = results.local();
    CoplanarMemo coplanar(scene, planes);
    PlaneDepths plane_depth(scene);
    std::vector<std::uint32_t> candidates;
    std::vector<std::uint32_t> window_ids[16];
    glm::dvec3 directions[16], origins[16];
    double t_near[16], t_far[16];
    bool valid[16];
    std::uint32_t hits[16];  // each ray's own hit, left out of its window's ids
    // The exact winner at pixel (x, y) among `candidates` (their coverage decided exactly when
    // `exact_coverage`; else float32's is exact there), written into the frame.
    const auto decide = [&](int x, int y, const glm::dvec3& origin, const glm::dvec3& direction, bool exact_coverage) {
      const std::size_t i = frame.index(x, y);
      const std::uint32_t embree = frame.id[i];
      if (embree != kNoHit) candidates.push_back(embree);
      std::sort(candidates.begin(), candidates.end());
      candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
      std::uint32_t best = kNoHit;
      PlanePoints best_plane{};
      for (const std::uint32_t c : candidates) {
        const PlanePoints plane = plane_of(scene, c);
        if (exact_coverage && pixel_ray_coverage(view, x, y, plane[0], plane[1], plane[2]) == RayCoverage::Outside) continue;
        // Candidates come in id order, so a coincident plane keeps the smaller id.
        if (best == kNoHit || (!coplanar(best, c) && nearer_plane_along_pixel_ray(view, x, y, plane, best_plane) > 0)) {
          best = c;
          best_plane = plane;
        }
      }
      ++r.decided;
      r.candidates += candidates.size();
      if (best != embree) ++r.corrected;
      frame.id[i] = best;
      frame.depth[i] = best == kNoHit ? kNoDepth : static_cast<float>(plane_depth(best, origin, direction));
    };
    // A tie whose candidates all lie in the hit's plane group: float32's coverage is exact there
    // (no edge is near) and the planes are one, so the smallest id wins without a test. False
    // (nothing written) when some candidate lies in another plane.
    const auto decide_in_one_plane = [&](std::size_t i, const std::vector<std::uint32_t>& window, const glm::dvec3& origin,
                                         const glm::dvec3& direction) {
      const std::uint32_t embree = frame.id[i], group = planes->group[embree];
      std::uint32_t best = embree;
      for (const std::uint32_t c : window) {
        if (planes->group[c] != group) return false;
        best = std::min(best, c);
      }
      ++r.decided;
      r.candidates += window.size() + 1;  // the window's ids are distinct and leave the hit out
      if (best != embree) {
        ++r.corrected;
        frame.id[i] = best;
      }
      frame.depth[i] = static_cast<float>(plane_depth(best, origin, direction));
      return true;
    };
    for (int x0 = 0; x0 < width; x0 += 4) {
      for (int k = 0; k < 16; ++k) {
        const int x = x0 + k % 4, y = band * 4 + k / 4;
        valid[k] = false;
        hits[k] = kNoHit;
        directions[k] = view.forward, t_near[k] = t_far[k] = 0.0;  // masked lanes still pass through the packet
        origins[k] = view.eye;
        if (x >= width || y >= height) continue;
        const std::size_t i = frame.index(x, y);
        // Only the rays traced below or decided need a direction (most of a frame is certain background).
        if (frame.id[i] == kNoHit && !uncertain[i]) continue;
        directions[k] = rays(x, y);
        if (ortho) origins[k] = view.pixel_ray_origin(x, y);
        if (frame.id[i] == kNoHit || uncertain[i]) continue;
        const double t = frame.depth[i], reach = reach_at(t);
        if (t - view.near <= reach || view.far - t <= reach) {
          uncertain[i] = kAtClip;  // decided below with exact coverage
          continue;
        }
        valid[k] = true;
        hits[k] = frame.id[i];
        t_near[k] = t - reach;
        t_far[k] = t + reach;
      }
      if (std::find(std::begin(valid), std::end(valid), true) != std::end(valid))
        all_hits.ids_in_windows16(view, directions, t_near, t_far, valid, window_ids, ortho ? origins : nullptr, hits);
      for (int k = 0; k < 16; ++k) {
        const int x = x0 + k % 4, y = band * 4 + k / 4;
        if (x >= width || y >= height) continue;
        const std::size_t i = frame.index(x, y);
        candidates.clear();
        if (valid[k]) {
          // Near a tie only: no edge is within float32 reach, so float32 coverage is exact, and the
          // triangles within reach of the hit in depth are all the candidates.
          if (window_ids[k].empty()) continue;  // the hit alone (decide adds it back)
          uncertain[i] = kNearTie;
          if (planes && decide_in_one_plane(i, window_ids[k], origins[k], directions[k])) continue;
          candidates = window_ids[k];
          decide(x, y, origins[k], directions[k], false);
        } else if (uncertain[i] == kNearEdge || uncertain[i] == kAtClip) {
          // Near an edge or a clip plane: every triangle whose edge is near, and every triangle on
          // the ray (behind a hit whose own coverage is in doubt, too), their coverage decided exactly.
          auto p = std::lower_bound(pairs.begin(), pairs.end(), EdgePair{static_cast<std::uint32_t>(i), 0});
          for (; p != pairs.end() && p->pixel == i; ++p) candidates.push_back(p->triangle);
          const std::uint32_t hit = frame.id[i];
          double farthest = view.far;
          if (uncertain[i] == kNearEdge && hit != kNoHit && std::find(candidates.begin(), candidates.end(), hit) == candidates.end()) {
            // The hit is no edge's: float32's coverage of it is exact, so the ray meets it, at its
            // depth d (from its plane in double). The winner is then no farther than d; if it is
            // not an edge's, float32 covers it too, and Embree's distance to it is within the tie
            // reach of its depth: at most d + 2 reach(d). Twice that bounds the layers to gather.
            const double d = frame.depth[i];
            farthest = std::min(view.far, d + 4.0 * reach_at(d));
          }
          for (const raycast::LayerHit& h : all_hits.hits(view, origins[k], directions[k], view.near, farthest))
            candidates.push_back(h.id);
          decide(x, y, origins[k], directions[k], true);
        }
      }
    }
  });
  for (const BandResult& r : results) {
    stats.decided += r.decided;
    stats.corrected += r.corrected;
    stats.candidates += r.candidates;
  }
  for (const std::uint8_t u : uncertain) {
    stats.near_edge += u == kNearEdge;
    stats.near_tie += u == kNearTie || u == kAtClip;
  }
  if (stats.corrected > 0 && !frame.color.empty()) resolve_colors_parallel(scene, camera, frame);
  stats.certify_ms = elapsed_ms(start);
  return stats;
}

}  // namespace sightline::check
