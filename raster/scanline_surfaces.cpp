#include "raster/scanline_surfaces.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <chrono>

#include "raster/depth_tie.hpp"
#include "raster/render_zbuffer.hpp"
#include "raster/row_span.hpp"
#include "core/shading.hpp"
#include "raster/surface_list.hpp"

#include "core/clock.hpp"

namespace sightline::raster {
namespace {

using Clock = StageClock;

// A run end on the current row: the surface enters at x (enter) or leaves before x.
struct Event {
  int x;
  std::uint32_t surface;
  bool enter;
};

class RowSweep {
 public:
  RowSweep(const std::vector<Surface>& surfaces, const ScreenMapping& mapping, const DepthTieResolver& ties, Frame& frame,
           std::vector<float>& inv_w, ScanlineStats& stats)
      : surfaces_(surfaces), mapping_(mapping), frame_(frame), ties_(ties), inv_w_(inv_w), stats_(stats),
        inside_(surfaces.size(), false) {}

  void scan(int y, const std::vector<std::uint32_t>& active);

 private:
  void fill(int y, int x0, int x1, std::uint32_t s);
  void resolve_overlap(int y, int x0, int x1);
  void write(int x, int y, std::uint32_t s, float z) {
    const std::size_t i = frame_.index(x, y);
    inv_w_[i] = z;
    frame_.id[i] = surfaces_[s].id;
  }

  const std::vector<Surface>& surfaces_;
  const ScreenMapping& mapping_;
  Frame& frame_;
  const DepthTieResolver& ties_;
  std::uint64_t exact_ties_ = 0;
  std::vector<float>& inv_w_;
  ScanlineStats& stats_;
  std::vector<bool> inside_;          // in/out flag per surface
  std::vector<std::uint32_t> open_;   // surfaces whose flag is in, in id order
  std::vector<Event> events_;
};

void RowSweep::fill(int y, int x0, int x1, std::uint32_t s) {
  // Edge coherence: step the edge functions along the run instead of re-evaluating them.
  const TriangleSetup& t = surfaces_[s].setup;
  const std::int64_t px = sample_x(x0, mapping_), py = sample_y(y, mapping_);
  const std::int64_t step = std::int64_t{1} << mapping_.subpixel_bits;
  std::int64_t e0 = t.edge(0, px, py), e1 = t.edge(1, px, py), e2 = t.edge(2, px, py);
  for (int x = x0; x <= x1; ++x, e0 += t.a[0] * step, e1 += t.a[1] * step, e2 += t.a[2] * step)
    write(x, y, s, t.inv_w_at(e0, e1, e2));
}

void RowSweep::resolve_overlap(int y, int x0, int x1) {
  ++stats_.overlap_segments;
  const std::int64_t py = sample_y(y, mapping_);
  // The nearest at both ends, ahead of every other by the margin there, is nearest in between:
  // 1/w is affine along the row.
  const auto leader = [&](int x) {
    const std::int64_t px = sample_x(x, mapping_);
    std::uint32_t best = open_.front();
    double best_value = plane_inv_w(surfaces_[best].setup, px, py), runner_up = -1.0;
    for (std::size_t k = 1; k < open_.size(); ++k) {
      const double v = plane_inv_w(surfaces_[open_[k]].setup, px, py);
      if (v > best_value) {
        runner_up = best_value;
        best_value = v;
        best = open_[k];
      } else {
        runner_up = std::max(runner_up, v);
      }
    }
    const bool clear = best_value - runner_up > kDepthOrderMargin * best_value;
    return std::pair{best, clear};
  };
  const auto [left, left_clear] = leader(x0);
  const auto [right, right_clear] = leader(x1);
  if (left == right && left_clear && right_clear) {
    ++stats_.coherent_segments;
    fill(y, x0, x1, left);
    return;
  }
  // Otherwise pixel by pixel, exactly as the z-buffer decides: largest 1/w, and within float32's
  // tie bound the exact order along the pixel-centre ray (raster/depth_tie.hpp).
  for (int x = x0; x <= x1; ++x) {
    ++stats_.pixel_compares;
    const std::int64_t px = sample_x(x, mapping_);
    std::uint32_t best = 0;
    float best_z = 0.0f;
    bool any = false;
    for (const std::uint32_t s : open_) {
      const TriangleSetup& t = surfaces_[s].setup;
      const float z = t.inv_w_at(t.edge(0, px, py), t.edge(1, px, py), t.edge(2, px, py));
      if (!any || depth_test_wins(z, best_z, surfaces_[s].id, surfaces_[best].id, x, y, ties_, &exact_ties_)) {
        best = s;
        best_z = z;
        any = true;
      }
    }
    write(x, y, best, best_z);
  }
}

void RowSweep::scan(int y, const std::vector<std::uint32_t>& active) {
  // Runs of the active surfaces become enter/leave events.
  events_.clear();
  for (const std::uint32_t s : active) {
    int x0 = 0, x1 = 0;
    if (!row_span(surfaces_[s].setup, mapping_, y, x0, x1)) continue;
    ++stats_.runs;
    events_.push_back({x0, s, true});
    events_.push_back({x1 + 1, s, false});
  }
  std::sort(events_.begin(), events_.end(), [](const Event& a, const Event& b) { return a.x < b.x; });
  // Sweep: between consecutive event positions the set of open surfaces is constant.
  for (std::size_t e = 0; e < events_.size();) {
    const int x = events_[e].x;
    for (; e < events_.size() && events_[e].x == x; ++e) {
      const std::uint32_t s = events_[e].surface;
      inside_[s] = events_[e].enter;
      if (events_[e].enter)
        open_.insert(std::lower_bound(open_.begin(), open_.end(), s), s);
      else
        open_.erase(std::lower_bound(open_.begin(), open_.end(), s));
    }
    if (open_.empty() || e == events_.size()) continue;
    const int x_end = events_[e].x - 1;
    ++stats_.segments;
    if (open_.size() == 1)
      fill(y, x, x_end, open_.front());
    else
      resolve_overlap(y, x, x_end);
  }
}

}  // namespace

Frame render_scanline(const Scene& scene, const Camera& camera, const SurfaceOptions& options, ScanlineStats* stats) {
  ScanlineStats local;
  ScanlineStats& s = stats ? *stats : local;
  s = {};
  MemoryLedger own(0);
  MemoryLedger& ledger = options.ledger ? *options.ledger : own;
  Frame frame = make_frame(camera.width, camera.height, ledger);
  ledger.reserve(frame.pixel_count() * sizeof(float), "scanline's 1/w buffer");
  auto start = Clock::now();
  const PreparedView prepared = prepare_view(scene, camera, options.subpixel_bits, options.cull, &ledger);
  ledger.reserve(scene.triangles.size() * (sizeof(Surface) + sizeof(std::uint32_t)),
                 fmt::format("scanline's {} surfaces", scene.triangles.size()));
  const std::vector<Surface> surfaces = make_surface_list(scene, prepared, s.primitives);
  // Edge table: surfaces by first row, in id order within a row.
  std::vector<std::vector<std::uint32_t>> starting(static_cast<std::size_t>(camera.height));
  for (std::uint32_t k = 0; k < surfaces.size(); ++k) starting[static_cast<std::size_t>(surfaces[k].setup.min_y)].push_back(k);
  s.setup_ms = elapsed_ms(start);

  start = Clock::now();
  std::vector<float> inv_w(frame.pixel_count(), 0.0f);
  const DepthTieResolver ties(scene, prepared.view);
  RowSweep sweep(surfaces, prepared.mapping, ties, frame, inv_w, s);
  std::vector<std::uint32_t> active;
  for (int y = 0; y < camera.height; ++y) {
    // Active list: add the surfaces starting here, drop those that ended.
    const auto& fresh = starting[static_cast<std::size_t>(y)];
    active.insert(active.end(), fresh.begin(), fresh.end());
    std::erase_if(active, [&](std::uint32_t k) { return surfaces[k].setup.max_y < y; });
    sweep.scan(y, active);
  }
  s.scan_ms = elapsed_ms(start);

  start = Clock::now();
  inverse_depth_to_linear(inv_w, frame.depth, depth_readout(prepared.mapping));
  resolve_colors(scene, camera, frame);
  s.resolve_ms = elapsed_ms(start);
  return frame;
}

}  // namespace sightline::raster
