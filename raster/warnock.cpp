#include "raster/warnock.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <array>
#include <chrono>

#include "raster/depth_tie.hpp"
#include "raster/render_zbuffer.hpp"
#include "core/shading.hpp"
#include "raster/surface_list.hpp"

#include "core/clock.hpp"

namespace sightline::raster {
namespace {

using Clock = StageClock;

struct Area {
  int x0, y0, x1, y1;  // inclusive pixel bounds
  bool single_pixel() const { return x0 == x1 && y0 == y1; }
};

enum class Relation { Disjoint, Surrounding, Partial };

class Subdivision {
 public:
  Subdivision(const std::vector<Surface>& surfaces, const ScreenMapping& mapping, const DepthTieResolver& ties,
              Frame& frame, std::vector<float>& inv_w, WarnockStats& stats)
      : surfaces_(surfaces), mapping_(mapping), frame_(frame), ties_(ties), inv_w_(inv_w), stats_(stats) {}

  void process(const Area& area, const std::vector<std::uint32_t>& candidates, int level);

 private:
  std::array<std::array<std::int64_t, 2>, 4> corners(const Area& a) const {
    const std::int64_t x0 = sample_x(a.x0, mapping_), x1 = sample_x(a.x1, mapping_);
    const std::int64_t y0 = sample_y(a.y0, mapping_), y1 = sample_y(a.y1, mapping_);
    return {{{x0, y0}, {x1, y0}, {x0, y1}, {x1, y1}}};
  }
  Relation classify(const TriangleSetup& t, const Area& a) const;
  void draw_in_area(std::uint32_t s, const Area& a);
  void resolve_pixel(const Area& a, const std::vector<std::uint32_t>& present);
  bool in_front_of_all(std::uint32_t s, const std::vector<std::uint32_t>& present, const Area& a) const;

  const std::vector<Surface>& surfaces_;
  const ScreenMapping& mapping_;
  Frame& frame_;
  const DepthTieResolver& ties_;
  std::uint64_t exact_ties_ = 0;
  std::vector<float>& inv_w_;
  WarnockStats& stats_;
};

Relation Subdivision::classify(const TriangleSetup& t, const Area& a) const {
  if (t.max_x < a.x0 || t.min_x > a.x1 || t.max_y < a.y0 || t.min_y > a.y1) return Relation::Disjoint;
  // Edge functions are affine, so over the area's samples they are extreme at its corners.
  bool all_inside = true;
  for (int i = 0; i < 3; ++i) {
    int inside = 0;
    for (const auto& c : corners(a)) inside += t.edge(i, c[0], c[1]) >= t.bias[i] ? 1 : 0;
    if (inside == 0) return Relation::Disjoint;  // this edge rejects every sample of the area
    all_inside = all_inside && inside == 4;
  }
  return all_inside ? Relation::Surrounding : Relation::Partial;
}

void Subdivision::draw_in_area(std::uint32_t s, const Area& a) {
  const TriangleSetup& t = surfaces_[s].setup;
  for (int y = std::max(a.y0, t.min_y); y <= std::min(a.y1, t.max_y); ++y)
    for (int x = std::max(a.x0, t.min_x); x <= std::min(a.x1, t.max_x); ++x) {
      const std::int64_t px = sample_x(x, mapping_), py = sample_y(y, mapping_);
      const std::int64_t e0 = t.edge(0, px, py), e1 = t.edge(1, px, py), e2 = t.edge(2, px, py);
      if (!t.covers(e0, e1, e2)) continue;
      const std::size_t i = frame_.index(x, y);
      inv_w_[i] = t.inv_w_at(e0, e1, e2);
      frame_.id[i] = surfaces_[s].id;
    }
}

void Subdivision::resolve_pixel(const Area& a, const std::vector<std::uint32_t>& present) {
  // The pixel centre decides: the largest 1/w among the triangles covering it, and within
  // float32's tie bound the exact order along the pixel-centre ray (raster/depth_tie.hpp).
  ++stats_.pixels;
  const std::int64_t px = sample_x(a.x0, mapping_), py = sample_y(a.y0, mapping_);
  bool any = false;
  float best_z = 0.0f;
  std::uint32_t best = 0;
  for (const std::uint32_t s : present) {
    const TriangleSetup& t = surfaces_[s].setup;
    const std::int64_t e0 = t.edge(0, px, py), e1 = t.edge(1, px, py), e2 = t.edge(2, px, py);
    if (!t.covers(e0, e1, e2)) continue;
    const float z = t.inv_w_at(e0, e1, e2);
    if (!any || depth_test_wins(z, best_z, surfaces_[s].id, surfaces_[best].id, a.x0, a.y0, ties_, &exact_ties_)) {
      any = true;
      best_z = z;
      best = s;
    }
  }
  if (!any) return;
  const std::size_t i = frame_.index(a.x0, a.y0);
  inv_w_[i] = best_z;
  frame_.id[i] = surfaces_[best].id;
}

bool Subdivision::in_front_of_all(std::uint32_t s, const std::vector<std::uint32_t>& present, const Area& a) const {
  // S's nearest-to-far 1/w over the area against each other plane's largest there, at the corners.
  double lowest = 0.0;
  bool first = true;
  for (const auto& c : corners(a)) {
    const double v = plane_inv_w(surfaces_[s].setup, c[0], c[1]);
    lowest = first ? v : std::min(lowest, v);
    first = false;
  }
  for (const std::uint32_t o : present) {
    if (o == s) continue;
    for (const auto& c : corners(a))
      if (plane_inv_w(surfaces_[o].setup, c[0], c[1]) >= lowest * (1.0 - kDepthOrderMargin)) return false;
  }
  return true;
}

void Subdivision::process(const Area& area, const std::vector<std::uint32_t>& candidates, int level) {
  ++stats_.areas;
  stats_.max_level = std::max(stats_.max_level, level);
  // Classify every candidate against the area.
  std::vector<std::uint32_t> present, surrounding;
  for (const std::uint32_t s : candidates) {
    ++stats_.classified;
    const Relation r = classify(surfaces_[s].setup, area);
    if (r == Relation::Disjoint) continue;
    present.push_back(s);
    if (r == Relation::Surrounding) surrounding.push_back(s);
  }
  // Decide the area when it is simple enough.
  if (present.empty()) {
    ++stats_.empty;
    return;
  }
  if (present.size() == 1) {
    ++stats_.single;
    draw_in_area(present.front(), area);
    return;
  }
  for (const std::uint32_t s : surrounding)
    if (in_front_of_all(s, present, area)) {
      ++stats_.surrounder;
      draw_in_area(s, area);
      return;
    }
  if (area.single_pixel()) {
    resolve_pixel(area, present);
    return;
  }
  // Otherwise split in four (in two along a side one pixel wide).
  const int xm = (area.x0 + area.x1) / 2, ym = (area.y0 + area.y1) / 2;
  const bool split_x = area.x1 > area.x0, split_y = area.y1 > area.y0;
  for (const Area& child : {Area{area.x0, area.y0, xm, ym}, Area{xm + 1, area.y0, area.x1, ym}, Area{area.x0, ym + 1, xm, area.y1},
                            Area{xm + 1, ym + 1, area.x1, area.y1}}) {
    if ((!split_x && child.x0 > area.x1) || (!split_y && child.y0 > area.y1)) continue;
    if (child.x0 > child.x1 || child.y0 > child.y1) continue;
    process(child, present, level + 1);
  }
}

}  // namespace

Frame render_warnock(const Scene& scene, const Camera& camera, const SurfaceOptions& options, WarnockStats* stats) {
  WarnockStats local;
  WarnockStats& s = stats ? *stats : local;
  s = {};
  MemoryLedger own(0);
  MemoryLedger& ledger = options.ledger ? *options.ledger : own;
  Frame frame = make_frame(camera.width, camera.height, ledger);
  ledger.reserve(frame.pixel_count() * sizeof(float), "Warnock's 1/w buffer");
  auto start = Clock::now();
  const PreparedView prepared = prepare_view(scene, camera, options.subpixel_bits, options.cull, &ledger);
  ledger.reserve(scene.triangles.size() * (sizeof(Surface) + sizeof(std::uint32_t)),
                 fmt::format("Warnock's {} surfaces", scene.triangles.size()));
  const std::vector<Surface> surfaces = make_surface_list(scene, prepared, s.primitives);
  std::vector<std::uint32_t> all(surfaces.size());
  for (std::uint32_t k = 0; k < all.size(); ++k) all[k] = k;
  s.setup_ms = elapsed_ms(start);

  start = Clock::now();
  std::vector<float> inv_w(frame.pixel_count(), 0.0f);
  const DepthTieResolver ties(scene, prepared.view);
  Subdivision(surfaces, prepared.mapping, ties, frame, inv_w, s).process({0, 0, camera.width - 1, camera.height - 1}, all, 0);
  s.subdivide_ms = elapsed_ms(start);

  start = Clock::now();
  inverse_depth_to_linear(inv_w, frame.depth, depth_readout(prepared.mapping));
  resolve_colors(scene, camera, frame);
  s.resolve_ms = elapsed_ms(start);
  return frame;
}

}  // namespace sightline::raster
